/**
 * `pspictures format FILE... [--picture K] [--check] [--force]`: rewrites the pictures of a
 * document in place, in the form the writer gives them, and leaves every other byte of the file
 * as it was (`replacePictures`); the file keeps its encoding (UTF-8, or Latin-1 when it is not
 * valid UTF-8) and is replaced atomically. `--check` changes nothing and lists what would change.
 * @internal
 */
import { readFileSync } from 'node:fs';
import { decodeTex, encodeTex, readPictures, replacePictures } from './tex/index.js';
import type { DocumentPicture, PictureEdit } from './tex/index.js';
import { formatOptions, parseArgs, parseInteger, type OptionSpec } from './cli-args.js';
import { describeOSError, err, Exit, INPUT_ERROR, inputName, out, USAGE_ERROR } from './cli-io.js';
import { WriteError, writeAllOrNone } from './cli-write.js';

const FORMAT_OPTIONS: OptionSpec[] = [
  { name: 'picture', value: 'K', help: 'format only the K-th picture of each FILE (counting from 1)' },
  { name: 'check', help: 'change nothing: list the pictures that would change, exit 1 if any would' },
  {
    name: 'force',
    help: 'also rewrite pictures drawn through your macros (written expanded, without\nthem) and pictures with commands the reader ignores (left out)',
  },
  { name: 'help', short: 'h', help: 'show this help' },
];

export const FORMAT_HELP = `Usage: pspictures format FILE... [--picture K] [--check] [--force]

Rewrites the PSpictures of each FILE in place, as the editor and "convert -t tex" write them;
every byte outside the rewritten pictures stays as it was (comments, spacing, your macros,
line endings, the encoding). The file is replaced atomically. A picture with errors is left
alone. So is a picture drawn through your own macros or registers, unless --force: rewritten,
it is plain PSpicture TeX with their values (expanded), without the macros; and one with
commands the reader ignores, which the rewrite would leave out. - reads standard input and
writes the result to standard output.
Exits with 1 when --check finds a picture to change or a picture cannot be formatted, 2 for
bad usage or a FILE that cannot be read or written, 0 otherwise.

Options:
${formatOptions(FORMAT_OPTIONS)}
`;

function usage(message: string): never {
  err(`pspictures: ${message}\n${FORMAT_HELP.split('\n')[0]}\nTry "pspictures format --help".\n`);
  throw new Exit(USAGE_ERROR);
}

/** Why a picture is not rewritten, or null when it can be. */
function refusal(p: DocumentPicture, force: boolean): string | null {
  if (!p.closed) return 'it is never closed';
  if (p.shared) return 'it shares its source with another picture (one macro use draws both)';
  const e = p.diagnostics.find((d) => d.severity === 'error');
  if (e) return `it has errors (line ${e.line}:${e.column}: ${e.message})`;
  if (force) return null;
  if (p.through.length)
    return `it is drawn through your macros and registers (${p.through.map((x) => '\\' + x).join(', ')}); --force rewrites it expanded, as plain PSpicture TeX with their values`;
  const w = p.diagnostics[0];
  if (w)
    return `the rewrite would leave out what the reader ignores (line ${w.line}:${w.column}: ${w.message}); --force rewrites it`;
  return null;
}

/** Formats one input; returns whether it is (or, with --check, would be) unchanged and without refusals. */
function formatFile(file: string, picture: number | null, check: boolean, force: boolean): number {
  const name = inputName(file);
  let bytes: Buffer;
  try {
    bytes = readFileSync(file === '-' ? 0 : file);
  } catch (e) {
    err(`pspictures: cannot read ${name}: ${describeOSError(e)}\n`);
    return USAGE_ERROR;
  }
  const doc = decodeTex(bytes);
  const pictures = readPictures(doc.text);
  if (picture !== null && picture > pictures.length) {
    err(`${name}: no picture ${picture}: it has ${pictures.length}\n`);
    return INPUT_ERROR;
  }
  let status = 0;
  const edits: PictureEdit[] = [];
  for (const p of pictures) {
    if (picture !== null && p.index !== picture - 1) continue;
    const why = refusal(p, force);
    if (why) {
      err(`${name}:${p.line}: picture ${p.index + 1} not formatted: ${why}\n`);
      status = INPUT_ERROR;
    } else edits.push({ picture: p.index, figure: p.figure });
  }
  const r = replacePictures(doc.text, edits);
  const where = (k: number) => `picture ${k + 1} (line ${pictures[k].line})`;
  if (check) {
    for (const k of r.changed) out(`${name}: ${where(k)} would change\n`);
    if (!r.changed.length && !status) out(`${name}: ${pictures.length} picture(s), nothing to change\n`);
    return r.changed.length ? INPUT_ERROR : status;
  }
  if (file === '-') {
    out(r.text);
    return status;
  }
  if (!r.changed.length) {
    out(`${name}: nothing to change\n`);
    return status;
  }
  let encoded: Uint8Array;
  try {
    encoded = encodeTex(r.text, doc.encoding);
  } catch (e) {
    if (!(e instanceof RangeError)) throw e;
    err(`${name}: not written: the new pictures hold characters that Latin-1, the file's encoding, cannot hold\n`);
    return INPUT_ERROR;
  }
  try {
    writeAllOrNone([{ path: file, content: encoded }]);
  } catch (e) {
    if (!(e instanceof WriteError)) throw e;
    err(`pspictures: cannot write ${e.path}: ${describeOSError(e.cause)}\n`);
    return USAGE_ERROR;
  }
  out(`${name}: formatted ${r.changed.map(where).join(', ')}\n`);
  return status;
}

/** `pspictures format`. */
export function format(argv: string[]): number {
  const a = parseArgs(argv, FORMAT_OPTIONS);
  if (!a.ok) usage(a.error);
  if (a.options.has('help')) return (out(FORMAT_HELP), 0);
  if (a.positionals.length === 0) usage('format needs a FILE (or - for stdin)');
  let picture: number | null = null;
  const k = a.options.get('picture');
  if (k !== undefined) {
    const v = typeof k === 'string' ? parseInteger(k, 'picture', 1, 1e9) : '--picture needs a value';
    if (typeof v === 'string') usage(v);
    picture = v;
  }
  let worst = 0;
  for (const file of a.positionals) {
    const s = formatFile(file, picture, a.options.has('check'), a.options.has('force'));
    worst = Math.max(worst, s);
  }
  return worst;
}
