#!/usr/bin/env node
/**
 * The `pspictures` command line: `convert` PSpicture TeX to PostScript, EPS, SVG, TikZ or
 * TeX, and `check` it. Exit status 0 on success, 1 for errors in the input, 2 for bad usage
 * (unknown options, unreadable files, a choice of picture left to make).
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, extname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parse } from './tex/index.js';
import type { Diagnostic } from './tex/index.js';
import { resolve } from './figure/resolve.js';
import { EXPORT_FORMATS, FORMAT_EXTENSIONS, exportScene, type ExportFormat } from './export/index.js';
import { write } from './tex/index.js';
import { parseArgs, parseDecimal, parseInteger, type OptionSpec } from './cli-args.js';
import { exportLabels } from './export/labels-option.js';

const HELP = `pspictures: PSpicture TeX to PostScript, EPS, SVG, TikZ and back

Usage:
  pspictures convert FILE|- --to FORMAT [options]   convert the pictures in FILE (- reads stdin)
  pspictures check FILE|-                           print the diagnostics of FILE
  pspictures --help | --version

Formats: ${EXPORT_FORMATS.join(', ')}
Run "pspictures convert --help" or "pspictures check --help" for their options.
Exit status: 0 success, 1 errors in the input, 2 bad usage.
`;

const CONVERT_HELP = `Usage: pspictures convert FILE|- --to ${EXPORT_FORMATS.join('|')} [options]

Reads PSpicture TeX (a whole document or a snippet) and writes one picture in FORMAT.

Options:
  --to FORMAT        output format: ${EXPORT_FORMATS.join(', ')} (required)
  -o, --output OUT   write to OUT instead of standard output (- is standard output); with
                     several pictures and no --picture, writes one file per picture:
                     OUT-1.ext, OUT-2.ext, ...
  --picture K        convert the K-th picture of the input (counting from 1)
  --precision N      decimals of the printed numbers, 0 to 20 (default 5)
  --scale S          size factor for eps, svg and tikz (default 1)
  --margin M         space around the picture box in picture units for eps, svg, tikz (default 0)
  --labels layout|tex  how svg sets labels: our layout (default), or real TeX's glyph
                     outlines (runs latex and dvisvgm)
  -h, --help         show this help
`;

const CHECK_HELP = `Usage: pspictures check FILE|-

Reads PSpicture TeX and prints its diagnostics to standard error as FILE:LINE:COL: message
(warnings as FILE:LINE:COL: warning: message), then a summary to standard output.
Exits with 1 when there are errors, 0 otherwise.

Options:
  -h, --help   show this help
`;

const CONVERT_OPTIONS: OptionSpec[] = [
  { name: 'to', value: true },
  { name: 'output', short: 'o', value: true },
  { name: 'picture', value: true },
  { name: 'precision', value: true },
  { name: 'scale', value: true },
  { name: 'margin', value: true },
  { name: 'labels', value: true },
  { name: 'help', short: 'h', value: false },
];
const CHECK_OPTIONS: OptionSpec[] = [{ name: 'help', short: 'h', value: false }];

/** Thrown to end the command with an exit status (the message has been printed). */
class Exit extends Error {
  constructor(readonly status: number) {
    super(`exit ${status}`);
  }
}

const out = (s: string) => process.stdout.write(s);
const err = (s: string) => process.stderr.write(s);

function usage(message: string, help: string): never {
  const command = help === CONVERT_HELP ? ' convert' : help === CHECK_HELP ? ' check' : '';
  err(`pspictures: ${message}\n${help.split('\n')[0]}\nTry "pspictures${command} --help".\n`);
  throw new Exit(2);
}

function version(): string {
  // dist/lib/cli.js and src/cli.ts both sit below the package root.
  let dir = dirname(fileURLToPath(import.meta.url));
  for (let i = 0; i < 4; i++) {
    const p = join(dir, 'package.json');
    if (existsSync(p)) {
      const pkg = JSON.parse(readFileSync(p, 'utf8')) as { name?: string; version?: string };
      if (pkg.name === 'pspictures' && pkg.version) return pkg.version;
    }
    dir = dirname(dir);
  }
  return 'unknown';
}

function readInput(file: string): { name: string; text: string } {
  try {
    if (file === '-') return { name: '<stdin>', text: readFileSync(0, 'utf8') };
    return { name: file, text: readFileSync(file, 'utf8') };
  } catch (e) {
    err(`pspictures: cannot read ${file}: ${(e as NodeJS.ErrnoException).code ?? (e as Error).message}\n`);
    throw new Exit(2);
  }
}

function printDiagnostics(name: string, diagnostics: Diagnostic[]): number {
  let errors = 0;
  for (const d of diagnostics) {
    if (d.severity === 'error') errors++;
    err(`${name}:${d.line}:${d.column}: ${d.severity === 'error' ? '' : 'warning: '}${d.message}\n`);
  }
  return errors;
}

function check(argv: string[]): number {
  const a = parseArgs(argv, CHECK_OPTIONS);
  if (!a.ok) usage(a.error, CHECK_HELP);
  if (a.options.has('help')) return (out(CHECK_HELP), 0);
  if (a.positionals.length !== 1)
    usage(a.positionals.length ? 'check takes one FILE' : 'check needs a FILE (or - for stdin)', CHECK_HELP);
  const { name, text } = readInput(a.positionals[0]);
  const { figures, diagnostics } = parse(text);
  const errors = printDiagnostics(name, diagnostics);
  const warnings = diagnostics.length - errors;
  const plural = (n: number, w: string) => `${n} ${w}${n === 1 ? '' : 's'}`;
  out(`${name}: ${plural(figures.length, 'picture')}, ${plural(errors, 'error')}, ${plural(warnings, 'warning')}\n`);
  return errors > 0 ? 1 : 0;
}

async function convert(argv: string[]): Promise<number> {
  const a = parseArgs(argv, CONVERT_OPTIONS);
  if (!a.ok) usage(a.error, CONVERT_HELP);
  const o = a.options;
  if (o.has('help')) return (out(CONVERT_HELP), 0);
  if (a.positionals.length !== 1)
    usage(
      a.positionals.length
        ? `convert takes one FILE, got ${a.positionals.length}`
        : 'convert needs a FILE (or - for stdin)',
      CONVERT_HELP,
    );
  const to = o.get('to');
  if (to === undefined) usage(`convert needs --to ${EXPORT_FORMATS.join('|')}`, CONVERT_HELP);
  if (!(EXPORT_FORMATS as readonly string[]).includes(to as string)) {
    usage(`unknown format "${to}" (use one of ${EXPORT_FORMATS.join(', ')})`, CONVERT_HELP);
  }
  const format = to as ExportFormat;
  const num = (r: number | string): number => (typeof r === 'string' ? usage(r, CONVERT_HELP) : r);
  const precision = o.has('precision') ? num(parseInteger(o.get('precision') as string, 'precision', 0, 20)) : 5;
  const scale = o.has('scale') ? num(parseDecimal(o.get('scale') as string, 'scale', 0, true)) : 1;
  const margin = o.has('margin') ? num(parseDecimal(o.get('margin') as string, 'margin', 0, false)) : 0;
  const picture = o.has('picture') ? num(parseInteger(o.get('picture') as string, 'picture', 1, 1e9)) : null;
  // -o - is standard output, as the input - is standard input
  const output = o.get('output') === '-' ? undefined : (o.get('output') as string | undefined);
  for (const opt of ['scale', 'margin']) {
    if (o.has(opt) && (format === 'tex' || format === 'ps'))
      err(`pspictures: warning: --${opt} applies to eps, svg and tikz, not to --to ${format}; ignored\n`);
  }

  const { name, text } = readInput(a.positionals[0]);
  const { figures, diagnostics } = parse(text);
  if (printDiagnostics(name, diagnostics) > 0) return 1;
  if (figures.length === 0) {
    err(`${name}: no \\PSpicture ... \\endPSpicture found\n`);
    return 1;
  }
  let chosen: number[];
  if (picture !== null) {
    if (picture > figures.length) {
      usage(
        `--picture ${picture}: ${name} holds ${figures.length === 1 ? 'one picture' : `${figures.length} pictures`}`,
        CONVERT_HELP,
      );
    }
    chosen = [picture - 1];
  } else if (figures.length === 1) chosen = [0];
  else if (output !== undefined) chosen = figures.map((_, i) => i);
  else {
    err(
      `pspictures: ${name} holds ${figures.length} pictures: pick one with --picture K (1 to ${figures.length}),\n` +
        `or give -o OUT to write them all (OUT-1${FORMAT_EXTENSIONS[format]}, OUT-2${FORMAT_EXTENSIONS[format]}, ...)\n`,
    );
    return 2;
  }
  const results: string[] = [];
  for (const k of chosen) {
    const figure = figures[k];
    if (format === 'tex') {
      results.push(write(figure, { precision }));
      continue;
    }
    try {
      const scene = resolve(figure);
      const labelled = await exportLabels(scene, format, o.get('labels') as string | undefined, {
        precision,
        scale,
        margin,
      });
      for (const w of scene.warnings) err(`${name}: picture ${k + 1}, item ${w.item + 1}: warning: ${w.message}\n`);
      results.push(labelled ?? exportScene(scene, format, { precision, scale, margin }));
    } catch (e) {
      if (e instanceof Error && e.message.startsWith('--labels')) usage(e.message, CONVERT_HELP);
      if (!(
        e instanceof RangeError ||
        e instanceof TypeError ||
        (e instanceof Error && e.message.startsWith('typesetLabels'))
      ))
        throw e;
      err(`${name}: picture ${k + 1}: ${e.message}\n`);
      return 1;
    }
  }
  if (output === undefined) {
    out(results[0]);
    return 0;
  }
  const files = chosen.length === 1 ? [output] : chosen.map((k) => numbered(output, k + 1, FORMAT_EXTENSIONS[format]));
  files.forEach((file, i) => {
    try {
      writeFileSync(file, results[i]);
    } catch (e) {
      err(`pspictures: cannot write ${file}: ${(e as NodeJS.ErrnoException).code ?? (e as Error).message}\n`);
      throw new Exit(2);
    }
  });
  if (files.length > 1) err(`pspictures: wrote ${files.join(', ')}\n`);
  return 0;
}

/** `out.svg` -> `out-2.svg`; `out` -> `out-2.svg` (the format's extension when there is none). */
function numbered(file: string, k: number, ext: string): string {
  const e = extname(file);
  return e ? `${file.slice(0, -e.length)}-${k}${e}` : `${file}-${k}${ext}`;
}

function main(argv: string[]): number | Promise<number> {
  const [command, ...rest] = argv;
  if (command === undefined) usage('missing command', HELP);
  if (command === '--help' || command === '-h' || command === 'help') return (out(HELP), 0);
  if (command === '--version' || command === '-V') return (out(`pspictures ${version()}\n`), 0);
  if (command === 'convert') return convert(rest);
  if (command === 'check') return check(rest);
  usage(command.startsWith('-') ? `unknown option ${command}` : `unknown command "${command}"`, HELP);
}

// A reader that stops early (`pspictures convert ... | head`) closes the pipe: end quietly, as
// other command-line tools do, instead of a stack trace for the unhandled EPIPE.
process.stdout.on('error', (e: NodeJS.ErrnoException) => {
  if (e.code !== 'EPIPE') throw e;
  process.exit(typeof process.exitCode === 'number' ? process.exitCode : 0);
});

let status: number;
try {
  status = await main(process.argv.slice(2));
} catch (e) {
  if (!(e instanceof Exit)) throw e;
  status = e.status;
}
process.exitCode = status;
