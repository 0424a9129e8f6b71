/**
 * Command-line argument parsing for `pspictures`: options with and without values
 * (`--to svg`, `--to=svg`, `-t svg`, `-tsvg`, `--help`), `--` ending the options, `-` as a file.
 * Each command's options are one table (`OptionSpec[]`) that both the parser and the help read.
 * @internal
 */

/** One option a command accepts. */
export interface OptionSpec {
  /** Long name without dashes: `to`. */
  name: string;
  /** One-letter alias without the dash: `t`. */
  short?: string;
  /** The value's placeholder in the help (`FORMAT`); an option without one takes no value. */
  value?: string;
  /** What the option does, for the help; `\n` starts an indented continuation line. */
  help: string;
}

/** The arguments read, or what was wrong with them. */
export type ParsedArgs =
  { ok: true; positionals: string[]; options: Map<string, string | true> } | { ok: false; error: string };

/**
 * Reads `argv` (without the command name) against the options of a command.
 *
 * @example parseArgs(['a.tex', '--to', 'svg'], [{ name: 'to', short: 't', value: 'FORMAT', help: '' }])
 */
export function parseArgs(argv: readonly string[], specs: readonly OptionSpec[]): ParsedArgs {
  const positionals: string[] = [];
  const options = new Map<string, string | true>();
  let onlyPositionals = false;
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (onlyPositionals || arg === '-' || !arg.startsWith('-')) {
      positionals.push(arg);
      continue;
    }
    if (arg === '--') {
      onlyPositionals = true;
      continue;
    }
    let name: string;
    let inline: string | undefined;
    let spec: OptionSpec | undefined;
    if (arg.startsWith('--')) {
      const eq = arg.indexOf('=');
      name = eq >= 0 ? arg.slice(2, eq) : arg.slice(2);
      inline = eq >= 0 ? arg.slice(eq + 1) : undefined;
      spec = specs.find((s) => s.name === name);
    } else {
      name = arg.slice(1, 2);
      inline = arg.length > 2 ? arg.slice(2).replace(/^=/, '') : undefined;
      spec = specs.find((s) => s.short === name);
    }
    if (!spec) return { ok: false, error: `unknown option ${arg.startsWith('--') ? '--' + name : '-' + name}` };
    if (options.has(spec.name)) return { ok: false, error: `option --${spec.name} given twice` };
    if (spec.value === undefined) {
      if (inline !== undefined) return { ok: false, error: `option --${spec.name} takes no value` };
      options.set(spec.name, true);
      continue;
    }
    let value = inline;
    if (value === undefined) {
      if (i + 1 >= argv.length) return { ok: false, error: `option --${spec.name} needs a value` };
      value = argv[++i];
    }
    options.set(spec.name, value);
  }
  return { ok: true, positionals, options };
}

/**
 * The help's option list: one line per option, `-t, --to FORMAT` padded to a column, and the
 * continuation lines of its text under that column.
 */
export function formatOptions(specs: readonly OptionSpec[]): string {
  const heads = specs.map((s) => `${s.short ? `-${s.short}, ` : '    '}--${s.name}${s.value ? ' ' + s.value : ''}`);
  const width = Math.max(...heads.map((h) => h.length)) + 2;
  return specs
    .map((s, i) => {
      const [first, ...rest] = s.help.split('\n');
      return [`  ${heads[i].padEnd(width)}${first}`, ...rest.map((l) => ' '.repeat(width + 2) + l)].join('\n');
    })
    .join('\n');
}

/**
 * A whole number from `min` to `max` given to an option, or an error message.
 *
 * @example parseInteger('5', 'precision', 0, 20) === 5
 */
export function parseInteger(text: string, option: string, min: number, max: number): number | string {
  if (!/^\d+$/.test(text)) return `--${option} needs a whole number from ${min} to ${max}, got "${text}"`;
  const n = Number(text);
  if (n < min || n > max) return `--${option} needs a whole number from ${min} to ${max}, got ${n}`;
  return n;
}

/** The range a decimal option accepts; `above` excludes `min` itself. */
export interface DecimalRange {
  min: number;
  max: number;
  above?: boolean;
}

/** How a range reads in a message and in the help: `above 0 and at most 1000`, `from 0 to 1000`. */
export function describeRange({ min, max, above }: DecimalRange): string {
  return above ? `above ${min} and at most ${max}` : `from ${min} to ${max}`;
}

/**
 * A decimal number (`2`, `0.5`, `1e-2`) inside `range` given to an option, or an error message
 * naming the range. `NaN`, `Infinity`, hexadecimal and empty text are not numbers here.
 *
 * @example parseDecimal('2', 'scale', { min: 0, max: 1000, above: true }) === 2
 */
export function parseDecimal(text: string, option: string, range: DecimalRange): number | string {
  const n = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(text) ? Number(text) : NaN;
  const inside = n <= range.max && (range.above ? n > range.min : n >= range.min);
  return inside ? n : `--${option} needs a number ${describeRange(range)}, got "${text}"`;
}

/** The encodings `--encoding` takes. */
export const ENCODINGS = ['utf8', 'latin1'] as const;

/**
 * The value of `--encoding` (`utf8`, `latin1`; `utf-8`, `latin-1`, `iso-8859-1` too), or an error message.
 *
 * @example parseEncoding('latin1') === 'latin1'
 */
export function parseEncoding(text: string): (typeof ENCODINGS)[number] | string {
  const t = text.toLowerCase();
  if (t === 'utf8' || t === 'utf-8') return 'utf8';
  if (t === 'latin1' || t === 'latin-1' || t === 'iso-8859-1' || t === 'iso8859-1') return 'latin1';
  return `--encoding needs utf8 or latin1, got "${text}"`;
}
