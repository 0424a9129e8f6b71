#!/usr/bin/env node
/**
 * The `pspictures` command line: `convert` PSpicture TeX to PostScript, EPS, SVG, TikZ or
 * TeX, and `check` it. Exit status 0 on success, 1 for errors in the input, 2 for bad usage
 * (unknown options, files that cannot be read or written, a choice of picture left to make).
 */
import { existsSync, readFileSync } from 'node:fs';
import { dirname, extname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parse } from './tex/index.js';
import { figureWarnings } from './figure/check.js';
import { EXPORT_FORMATS } from './export/index.js';
import { formatOptions, parseArgs, type OptionSpec } from './cli-args.js';
import { ENCODING_OPTION, checkedEncoding, convert } from './cli-convert.js';
import { format } from './cli-format.js';
import { Exit, INPUT_ERROR, USAGE_ERROR, err, out, printDiagnostics, readInput, watchStdout } from './cli-io.js';

const HELP = `pspictures: PSpicture TeX to PostScript, EPS, SVG, TikZ and back

Usage:
  pspictures convert FILE... [-t FORMAT] [-o OUT]   convert the pictures in FILE (- reads stdin)
  pspictures FILE... [-t FORMAT] [-o OUT]           the same: convert is the default command
  pspictures check FILE...                          print the diagnostics of each FILE
  pspictures format FILE... [--picture K] [--check] rewrite the pictures in FILE in place
  pspictures -h | --help                            this help
  pspictures -v | --version                         the version

Formats: ${EXPORT_FORMATS.join(', ')}
Run "pspictures convert --help", "pspictures check --help" or "pspictures format --help" for their options.
Exit status: 0 success, 1 errors in the input, 2 bad usage or a file that cannot be read or written.
`;

const CHECK_OPTIONS: OptionSpec[] = [ENCODING_OPTION, { name: 'help', short: 'h', help: 'show this help' }];

const CHECK_HELP = `Usage: pspictures check FILE...

Reads PSpicture TeX (- is standard input) and prints its diagnostics to standard error as
FILE:LINE:COL: message (warnings as FILE:LINE:COL: warning: message), then a summary line
for each FILE to standard output (and a total for several). It also warns (FILE: picture K,
item N: warning: ...) about raw code: \\PS PostScript beyond drawing paths, and labels whose
TeX reads or writes files, runs programs, defines commands or loops; and about a drawing that
reaches past its picture box. Exits with 1 when there are errors, 2 when a FILE cannot be read
(the others are still checked), 0 otherwise.

Options:
${formatOptions(CHECK_OPTIONS)}
`;

function usage(message: string, help: string): never {
  const command = help === CHECK_HELP ? ' check' : '';
  err(`pspictures: ${message}\n${help.split('\n')[0]}\nTry "pspictures${command} --help".\n`);
  throw new Exit(USAGE_ERROR);
}

/** The version in the package's own package.json (dist/lib/cli.js and src/cli.ts sit below it). */
function version(): string {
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

const plural = (n: number, w: string) => `${n} ${w}${n === 1 ? '' : 's'}`;
const summary = (pictures: number, errors: number, warnings: number) =>
  `${plural(pictures, 'picture')}, ${plural(errors, 'error')}, ${plural(warnings, 'warning')}`;

function check(argv: string[]): number {
  const a = parseArgs(argv, CHECK_OPTIONS);
  if (!a.ok) usage(a.error, CHECK_HELP);
  if (a.options.has('help')) return (out(CHECK_HELP), 0);
  if (a.positionals.length === 0) usage('check needs a FILE (or - for stdin)', CHECK_HELP);
  const encoding = a.options.has('encoding')
    ? checkedEncoding(a.options.get('encoding') as string, (m) => usage(m, CHECK_HELP))
    : undefined;
  const total = { files: 0, pictures: 0, errors: 0, warnings: 0, unreadable: 0 };
  let report = '';
  for (const file of a.positionals) {
    let input: { name: string; bytes: Uint8Array };
    try {
      input = readInput(file);
    } catch (e) {
      if (!(e instanceof Exit)) throw e;
      total.unreadable++;
      continue;
    }
    const { figures, diagnostics } = parse(input.bytes, { encoding });
    const errors = printDiagnostics(input.name, diagnostics);
    let warnings = diagnostics.length - errors;
    figures.forEach((f, k) =>
      figureWarnings(f).forEach((w) => {
        warnings++;
        err(
          `${input.name}: picture ${k + 1}${w.item === undefined ? '' : `, item ${w.item + 1}`}: warning: ${w.message}\n`,
        );
      }),
    );
    report += `${input.name}: ${summary(figures.length, errors, warnings)}\n`;
    total.files++;
    total.pictures += figures.length;
    total.errors += errors;
    total.warnings += warnings;
  }
  if (a.positionals.length > 1) {
    const unread = total.unreadable ? ` (${total.unreadable} more could not be read)` : '';
    report += `${plural(total.files, 'file')} checked${unread}: ${summary(total.pictures, total.errors, total.warnings)}\n`;
  }
  if (report) out(report);
  return total.unreadable ? USAGE_ERROR : total.errors ? INPUT_ERROR : 0;
}

function main(argv: string[]): number | Promise<number> {
  const [command, ...rest] = argv;
  if (command === undefined) usage('missing command', HELP);
  if (command === '--help' || command === '-h' || command === 'help') return (out(HELP), 0);
  if (command === '--version' || command === '-v' || command === '-V') return (out(`pspictures ${version()}\n`), 0);
  if (command === 'convert') return convert(rest);
  if (command === 'check') return check(rest);
  if (command === 'format') return format(rest);
  // As in pandoc, convert is the command when none is named: pspictures -t svg -o a.svg in.tex
  if (command.startsWith('-') || extname(command) !== '' || existsSync(command)) return convert(argv);
  usage(`unknown command "${command}"`, HELP);
}

watchStdout();
let status: number;
try {
  status = await main(process.argv.slice(2));
} catch (e) {
  if (!(e instanceof Exit)) throw e;
  status = e.status;
}
process.exitCode = status;
