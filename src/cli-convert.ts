/**
 * `pspictures convert`: PSpicture TeX in, one format out, to standard output, a file, numbered
 * files for several pictures, or a folder for several inputs. Every picture is resolved (and
 * its labels set) before anything is written; then the writers stream each output into its
 * file (one 64 KiB buffer, no file's whole text in memory), all or none (cli-write.ts).
 * @internal
 */
import { realpathSync, statSync } from 'node:fs';
import { basename, extname, join, resolve as resolvePath } from 'node:path';
import { encodeTex, parse, write } from './tex/index.js';
import type { Encoding } from './tex/index.js';
import type { Figure } from './figure/types.js';
import { resolve } from './figure/resolve.js';
import { EXPORT_FORMATS, FORMAT_EXTENSIONS, type ExportFormat } from './export/index.js';
import { exportLabelled, setLabels, LABEL_CHOICES, type LabelChoice } from './export/labels-option.js';
import { TypesetError } from './export/typeset-labels.js';
import { describeRange, formatOptions, parseArgs, parseDecimal, parseEncoding, parseInteger } from './cli-args.js';
import type { DecimalRange, OptionSpec } from './cli-args.js';
import {
  ContentError,
  Exit,
  INPUT_ERROR,
  USAGE_ERROR,
  describeOSError,
  err,
  out,
  outProduct,
  printDiagnostics,
  readInput,
  type Content,
} from './cli-io.js';
import { WriteError, makeFolder, writeAllOrNone, writeTarget, type OutputFile } from './cli-write.js';

const SCALE: DecimalRange = { min: 0, max: 1000, above: true };
const MARGIN: DecimalRange = { min: 0, max: 1000 };
const PRECISION = { min: 0, max: 20 };
const FORMATS = EXPORT_FORMATS.join(', ');
const EXTENSIONS = EXPORT_FORMATS.map((f) => FORMAT_EXTENSIONS[f]).join(' ');

/** `--encoding`, which check takes too. */
export const ENCODING_OPTION: OptionSpec = {
  name: 'encoding',
  value: 'E',
  help:
    'read the input as utf8 or latin1 (default: UTF-8 when it is valid UTF-8 or as the\n' +
    'document declares with inputenc, else Latin-1); --to tex writes in the\n' +
    'encoding the input was read in',
};

export const CONVERT_OPTIONS: OptionSpec[] = [
  {
    name: 'to',
    short: 't',
    value: 'FORMAT',
    help: `output format: ${FORMATS} (any case); without it, the extension\nof -o's file (${EXTENSIONS}) says`,
  },
  {
    name: 'output',
    short: 'o',
    value: 'OUT',
    help:
      'write to the file OUT instead of standard output (- is standard output);\n' +
      'an existing folder or a name ending in / is a folder (see below)',
  },
  { name: 'picture', value: 'K', help: 'convert only the K-th picture of each input (counting from 1)' },
  {
    name: 'precision',
    value: 'N',
    help: `decimals of the coordinates, ${PRECISION.min} to ${PRECISION.max} (default 5)`,
  },
  { name: 'scale', value: 'S', help: `size factor for eps, svg and tikz, ${describeRange(SCALE)} (default 1)` },
  {
    name: 'margin',
    value: 'M',
    help: `space around the picture box for eps, svg and tikz, in picture units,\n${describeRange(MARGIN)} (default 0)`,
  },
  {
    name: 'clip',
    help: 'clip the drawing to the picture box (eps, svg, tikz); without it the eps\nand svg bounds cover everything drawn',
  },
  {
    name: 'labels',
    value: 'HOW',
    help: "how svg sets the labels: layout (default, self-contained) or tex\n(real TeX's glyph outlines: runs latex and dvisvgm)",
  },
  ENCODING_OPTION,
  { name: 'help', short: 'h', help: 'show this help' },
];

export const CONVERT_HELP = `Usage: pspictures convert FILE... [-t FORMAT] [-o OUT] [options]

Reads PSpicture TeX (a whole document or a snippet; - is standard input) and writes its
pictures in one of the formats ${FORMATS}.

Options:
${formatOptions(CONVERT_OPTIONS)}

Where the output goes:
  no -o, or -o -     standard output: one picture (with several, pick one with --picture)
  -o FILE            one picture to FILE; several to FILE-1.ext, FILE-2.ext, ...
  -o DIR/            each input's pictures into DIR (created if missing), named from the
                     input: fig.tex gives DIR/fig.ext, or DIR/fig-1.ext, DIR/fig-2.ext, ...
                     when it holds several pictures; several inputs need a folder
Two outputs of the same name (a/fig.tex and b/fig.tex into one folder) and an output that
would replace an input are refused before anything is written.

Files are written all or none: each to a temporary file in its folder, then renamed over
the old one, so an error leaves every old file whole and no new file. A symbolic link is
written through: the file it points to is replaced, and the link stays. A device or FIFO
(-o /dev/null) is written in place. A closed standard output is an error (exit 2).
`;

/** The options of one conversion, read and checked. */
interface Settings {
  format: ExportFormat;
  precision: number;
  scale: number;
  margin: number;
  clip: boolean;
  picture: number | null;
  labels: LabelChoice;
  /** `--encoding`, if given. */
  encoding: Encoding | undefined;
}

function usage(message: string): never {
  err(`pspictures: ${message}\n${CONVERT_HELP.split('\n')[0]}\nTry "pspictures convert --help".\n`);
  throw new Exit(USAGE_ERROR);
}

const checked = (r: number | string): number => (typeof r === 'string' ? usage(r) : r);

/** The encoding `--encoding` names, or a usage error through `fail`. */
export function checkedEncoding(text: string, fail: (message: string) => never): Encoding {
  const e = parseEncoding(text);
  return e === 'utf8' || e === 'latin1' ? e : fail(e);
}

function isFolder(path: string): boolean {
  try {
    return statSync(path).isDirectory();
  } catch {
    return false;
  }
}

/** The format `--to` names, or `-o FILE`'s extension implies (both case-insensitive). */
function chooseFormat(to: string | undefined, file: string | undefined): ExportFormat {
  if (to !== undefined) {
    const name = to.toLowerCase();
    if (!(EXPORT_FORMATS as readonly string[]).includes(name)) usage(`unknown format "${to}" (use one of ${FORMATS})`);
    return name as ExportFormat;
  }
  if (file === undefined)
    usage(`convert needs --to FORMAT (${EXPORT_FORMATS.join('|')}), or -o FILE with its extension`);
  const ext = extname(file!).toLowerCase();
  const format = EXPORT_FORMATS.find((f) => FORMAT_EXTENSIONS[f] === ext);
  if (!format)
    usage(`cannot tell the format from "${file}": give --to FORMAT (${FORMATS}) or an extension ${EXTENSIONS}`);
  return format!;
}

/** `--labels`: one of LABEL_CHOICES, and `tex` for SVG only. */
function chooseLabels(value: string, format: ExportFormat): LabelChoice {
  if (!(LABEL_CHOICES as readonly string[]).includes(value))
    usage(`--labels must be ${LABEL_CHOICES.join(' or ')}, got "${value}"`);
  if (value === 'tex' && format !== 'svg') usage(`--labels tex applies to svg only, not to --to ${format}`);
  return value as LabelChoice;
}

function readSettings(o: Map<string, string | true>, file: string | undefined): Settings {
  const text = (name: string) => o.get(name) as string;
  const format = chooseFormat(o.get('to') as string | undefined, file);
  const settings: Settings = {
    format,
    precision: o.has('precision')
      ? checked(parseInteger(text('precision'), 'precision', PRECISION.min, PRECISION.max))
      : 5,
    scale: o.has('scale') ? checked(parseDecimal(text('scale'), 'scale', SCALE)) : 1,
    margin: o.has('margin') ? checked(parseDecimal(text('margin'), 'margin', MARGIN)) : 0,
    clip: o.has('clip'),
    picture: o.has('picture') ? checked(parseInteger(text('picture'), 'picture', 1, 1e9)) : null,
    labels: o.has('labels') ? chooseLabels(text('labels'), format) : 'layout',
    encoding: o.has('encoding') ? checkedEncoding(text('encoding'), usage) : undefined,
  };
  for (const opt of ['scale', 'margin', 'clip']) {
    if (o.has(opt) && (format === 'tex' || format === 'ps'))
      err(`pspictures: warning: --${opt} applies to eps, svg and tikz, not to --to ${format}; ignored\n`);
  }
  return settings;
}

/**
 * One picture in the chosen format, or null after printing why it cannot be drawn. A drawing
 * format is resolved and its labels set here, and then drawn as it is written: a function that
 * streams the writer's bytes into the sink it is given (no string, no whole text in memory; an
 * error of the writer's own, which resolve() leaves none of, is a ContentError). TeX goes back
 * into the author's file, so it is in the encoding the input was read in.
 */
async function render(
  name: string,
  k: number,
  figure: Figure,
  s: Settings,
  encoding: Encoding,
): Promise<Content | null> {
  const format = s.format;
  if (format === 'tex') {
    const tex = write(figure, { precision: s.precision });
    return encoding === 'utf8' ? tex : encodeTex(tex, encoding);
  }
  const failed = (e: unknown) => {
    if (!(e instanceof RangeError || e instanceof TypeError || e instanceof TypesetError)) throw e;
    return `${name}: picture ${k + 1}: ${e.message}`;
  };
  try {
    const scene = resolve(figure);
    const typeset = await setLabels(scene, format, s.labels);
    for (const w of scene.warnings) err(`${name}: picture ${k + 1}, item ${w.item + 1}: warning: ${w.message}\n`);
    const { precision, scale, margin, clip } = s;
    return (output) => {
      try {
        exportLabelled(scene, format, typeset, { precision, scale, margin, clip, output });
      } catch (e) {
        throw new ContentError(failed(e));
      }
    };
  } catch (e) {
    err(failed(e) + '\n');
    return null;
  }
}

/** One input's converted pictures, by their numbers (from 0). */
interface Converted {
  name: string;
  pictures: [number, Content][];
}

/** The pictures of one input converted, with their numbers (from 0), or null after errors. */
async function convertInput(file: string, s: Settings, many: boolean): Promise<Converted | null> {
  const { name, bytes } = readInput(file);
  const { figures, diagnostics, encoding } = parse(bytes, { encoding: s.encoding });
  if (printDiagnostics(name, diagnostics) > 0) return null;
  if (figures.length === 0) {
    err(`${name}: no \\PSpicture ... \\endPSpicture found\n`);
    return null;
  }
  let chosen = figures.map((_, k) => k);
  if (s.picture !== null) {
    if (s.picture > figures.length)
      usage(
        `--picture ${s.picture}: ${name} holds ${figures.length === 1 ? 'one picture' : `${figures.length} pictures`}`,
      );
    chosen = [s.picture - 1];
  } else if (figures.length > 1 && !many) {
    const ext = FORMAT_EXTENSIONS[s.format];
    err(
      `pspictures: ${name} holds ${figures.length} pictures: pick one with --picture K (1 to ${figures.length}),\n` +
        `or give -o OUT to write them all (OUT-1${ext}, OUT-2${ext}, ...)\n`,
    );
    throw new Exit(USAGE_ERROR);
  }
  const pictures: Converted['pictures'] = [];
  for (const k of chosen) {
    const result = await render(name, k, figures[k], s, encoding);
    if (result === null) return null;
    pictures.push([k, result]);
  }
  return { name, pictures };
}

/** `out.svg` -> `out-2.svg`; `out` -> `out-2.svg` (the format's extension when there is none). */
function numbered(file: string, k: number, ext: string): string {
  const e = extname(file);
  return e ? `${file.slice(0, -e.length)}-${k}${e}` : `${file}-${k}${ext}`;
}

/** The files to write: two outputs of one name, or an output over an input, are refused. */
function checkNames(files: OutputFile[], sources: string[], inputs: string[]): void {
  const real = (p: string) => {
    try {
      return realpathSync(p);
    } catch {
      return resolvePath(p);
    }
  };
  const inputPaths = new Map(inputs.filter((f) => f !== '-').map((f) => [real(f), f]));
  const seen = new Map<string, number>();
  files.forEach((f, i) => {
    const target = writeTarget(f.path);
    const input = inputPaths.get(target);
    if (input !== undefined) usage(`${f.path} would replace the input ${input}; choose another -o`);
    const before = seen.get(target);
    if (before !== undefined)
      usage(`${sources[before]} and ${sources[i]} both give ${f.path}; convert them into different folders`);
    seen.set(target, i);
  });
}

export async function convert(argv: string[]): Promise<number> {
  const a = parseArgs(argv, CONVERT_OPTIONS);
  if (!a.ok) usage(a.error);
  const o = a.options;
  if (o.has('help')) return (out(CONVERT_HELP), 0);
  const inputs = a.positionals;
  if (inputs.length === 0) usage('convert needs a FILE (or - for stdin)');
  const output = o.get('output') === '-' ? undefined : (o.get('output') as string | undefined);
  const folder = output !== undefined && (/[/\\]$/.test(output) || isFolder(output)) ? output : undefined;
  if (inputs.length > 1 && folder === undefined) usage(`${inputs.length} inputs need a folder to write into: -o DIR/`);
  if (folder !== undefined && inputs.includes('-'))
    usage('standard input (-) has no name to write into a folder; give -o FILE');
  const s = readSettings(o, folder === undefined ? output : undefined);

  const converted: (Converted | null)[] = [];
  for (const file of inputs) converted.push(await convertInput(file, s, output !== undefined));
  if (converted.some((c) => c === null)) return INPUT_ERROR;
  const done = converted as Converted[];
  if (output === undefined) return (outProduct(done[0].pictures[0][1]), 0);

  const ext = FORMAT_EXTENSIONS[s.format];
  const files: OutputFile[] = [];
  const sources: string[] = [];
  for (const { name, pictures } of done) {
    const stem = folder === undefined ? output : join(folder, basename(name, extname(name)) + ext);
    for (const [k, content] of pictures) {
      files.push({ path: pictures.length === 1 ? stem : numbered(stem, k + 1, ext), content });
      sources.push(pictures.length === 1 ? name : `${name} (picture ${k + 1})`);
    }
  }
  checkNames(files, sources, inputs);
  let undo = () => {};
  try {
    if (folder !== undefined) undo = makeFolder(folder);
    writeAllOrNone(files);
  } catch (e) {
    undo();
    if (e instanceof ContentError) return (err(e.message + '\n'), INPUT_ERROR);
    const [path, cause] = e instanceof WriteError ? [e.path, e.cause] : [folder!, e];
    err(`pspictures: cannot write ${path}: ${describeOSError(cause)}\n`);
    return USAGE_ERROR;
  }
  if (files.length > 1) err(`pspictures: wrote ${files.map((f) => f.path).join(', ')}\n`);
  return 0;
}
