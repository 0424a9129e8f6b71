/**
 * The PSpicture reader's face: `parse(source)` finds every `\PSpicture ... \endPSpicture` in a
 * TeX source and reads its commands (the manual's "The Macros") into Figures, with
 * diagnostics. It reads as TeX does (reader.ts): the document's macros are expanded, its
 * registers hold values, and braces, `\begingroup` and environments save and restore what they
 * set (`\PSunit`, `\PSlinewidth`, the path macros, definitions); a picture is a group of its
 * own. Text with no macro in it is read straight from the characters, so a plain document
 * costs no expansion.
 */
import type { Figure } from '../figure/types.js';
import type { Diagnostic } from './diagnostics.js';
import { decodeTex, type Encoding } from './encoding.js';
import { Reader } from './reader.js';

/** What `parse` returns: the pictures in source order, and every problem found. */
export interface ParseResult {
  figures: Figure[];
  diagnostics: Diagnostic[];
  /** How bytes were read (`parse(bytes)`), so a writer can keep the file's encoding; 'utf8' for a string. */
  encoding: Encoding;
}

/** Options of `parse`. */
export interface ParseOptions {
  /** How to read bytes: by default UTF-8 if they are valid UTF-8 (or as the document declares), else Latin-1. */
  encoding?: Encoding;
}

/**
 * Reads every PSpicture of a TeX source, given as text or as the file's bytes (read as UTF-8,
 * or Latin-1 when they are not valid UTF-8 or the document declares it; `options.encoding`
 * chooses). Never throws on any input: faults become diagnostics (with 1-based line and
 * column) and reading goes on after them.
 *
 * @example parse('\\PSpicture{10pt}{10pt}\\PSline{0 0 10 10}\\endPSpicture').figures[0].items[0].type === 'polyline'
 */
export function parse(source: string | Uint8Array, options: ParseOptions = {}): ParseResult {
  let text: string;
  let encoding: Encoding = 'utf8';
  let note: { message: string; offset: number } | null = null;
  if (typeof source === 'string') text = source;
  else if (source instanceof Uint8Array) {
    const d = decodeTex(source, options.encoding);
    ({ text, encoding, note } = d);
  } else throw new TypeError(`parse: source must be a string or a Uint8Array, got ${typeof source}`);
  const r = new Reader(text);
  if (note) r.warn(note.message, note.offset);
  r.run();
  return { figures: r.figures, diagnostics: r.diags.finish(), encoding };
}

/**
 * The first picture of a source (and all diagnostics), or null when there is none.
 * @example parseFirst(tex).figure?.items.length
 */
export function parseFirst(source: string | Uint8Array): { figure: Figure | null; diagnostics: Diagnostic[] } {
  const { figures, diagnostics } = parse(source);
  return { figure: figures[0] ?? null, diagnostics };
}

/**
 * The one picture of a source, for callers that want an exception: throws a SyntaxError
 * quoting the first error (with line and column) or saying that there is no picture.
 */
export function parseFigure(source: string | Uint8Array): Figure {
  const { figures, diagnostics } = parse(source);
  const err = diagnostics.find((d) => d.severity === 'error');
  if (err) throw new SyntaxError(`parseFigure: line ${err.line}, column ${err.column}: ${err.message}`);
  if (figures.length === 0) throw new SyntaxError('parseFigure: no \\PSpicture in the source');
  return figures[0];
}
