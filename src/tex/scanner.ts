/**
 * The character-level reading under the parser: control sequences, brace groups, point lists.
 * Hand-written over char codes (no regular expressions per token) and without recursion, so
 * the reader is linear in the input and deep nesting cannot overflow the stack.
 */
import { DiagnosticSink } from './diagnostics.js';

export const BACKSLASH = 92;
export const LBRACE = 123;
export const RBRACE = 125;
export const PERCENT = 37;
export const NEWLINE = 10;

/** A brace group read: its content is `src.slice(start, end)`, reading goes on at `next`. */
export interface Group {
  start: number;
  end: number;
  next: number;
}

const END_PICTURE = 'endPSpicture';
const ENVIRONMENT = '{PSpicture}';

export function isLetter(c: number): boolean {
  return (c >= 65 && c <= 90) || (c >= 97 && c <= 122);
}
export function isSpace(c: number): boolean {
  return c === 32 || c === 9 || c === 10 || c === 13 || c === 12;
}
function isDigit(c: number): boolean {
  return c >= 48 && c <= 57;
}

/** @internal */
export class Scanner {
  readonly n: number;
  readonly diags: DiagnosticSink;
  /** Whether a runaway group stops at `\endPSpicture` (true inside a picture). */
  protected stopAtEnd = false;

  constructor(readonly src: string) {
    this.n = src.length;
    this.diags = new DiagnosticSink(src);
  }

  error(message: string, offset: number): void {
    this.diags.add('error', message, offset);
  }
  warn(message: string, offset: number): void {
    this.diags.add('warning', message, offset);
  }

  /** The end of the control sequence name starting after the backslash at `i`. */
  nameEnd(i: number): number {
    const s = this.src;
    let j = i + 1;
    if (j < this.n && isLetter(s.charCodeAt(j))) {
      while (j < this.n && isLetter(s.charCodeAt(j))) j++;
      return j;
    }
    return Math.min(j + 1, this.n);
  }

  private readonly found = new Map<string, { from: number; at: number }>();

  /**
   * `src.indexOf(needle, from)`, remembered: a later call from a position between the last
   * `from` and the match reuses it, so repeated searches stay linear overall.
   */
  indexFrom(needle: string, from: number): number {
    const m = this.found.get(needle);
    if (m && m.from <= from && (m.at < 0 || m.at >= from)) return m.at;
    const at = this.src.indexOf(needle, from);
    this.found.set(needle, { from, at });
    return at;
  }

  /** Skips spaces, line breaks and `%` comments. */
  skipWs(i: number): number {
    const s = this.src;
    while (i < this.n) {
      const c = s.charCodeAt(i);
      if (isSpace(c)) i++;
      else if (c === PERCENT) {
        const e = s.indexOf('\n', i);
        i = e < 0 ? this.n : e + 1;
      } else break;
    }
    return i;
  }

  /** Skips spaces only (TeX skips them after a control word). */
  skipSpaces(i: number): number {
    const s = this.src;
    while (i < this.n && isSpace(s.charCodeAt(i))) i++;
    return i;
  }

  /**
   * Whether `\endPSpicture` (not followed by a letter), or LaTeX's `\end{PSpicture}`, starts at
   * the backslash `i`.
   */
  isEndPicture(i: number): boolean {
    const s = this.src;
    if (s.startsWith(END_PICTURE, i + 1)) {
      return !(i + 1 + END_PICTURE.length < this.n && isLetter(s.charCodeAt(i + 1 + END_PICTURE.length)));
    }
    return this.environmentEnd(i, 'end') >= 0;
  }

  /**
   * After `\begin` or `\end` at the backslash `i` (`word`), spaces, then `{PSpicture}`: the
   * offset after that `}`, or -1.
   */
  environmentEnd(i: number, word: 'begin' | 'end'): number {
    const s = this.src;
    const e = i + 1 + word.length;
    if (!s.startsWith(word, i + 1) || (e < this.n && isLetter(s.charCodeAt(e)))) return -1;
    const k = this.skipSpaces(e);
    return s.startsWith(ENVIRONMENT, k) ? k + ENVIRONMENT.length : -1;
  }

  /** How a message names the end of the picture at `at`. */
  endName(at: number): string {
    return this.src.startsWith(END_PICTURE, at + 1) ? '\\endPSpicture' : '\\end{PSpicture}';
  }

  /**
   * Reads the brace group at `i` (after spaces and comments) as the argument `what` of `cmd`.
   * On a fault it reports it and returns the offset to go on from.
   */
  readGroup(i: number, cmd: string, what = 'argument'): Group | number {
    const s = this.src;
    const open = this.skipWs(i);
    if (open >= this.n || s.charCodeAt(open) !== LBRACE) {
      this.error(`\\${cmd}: expected {${what}}`, open);
      return open;
    }
    const close = this.matchBrace(open + 1);
    if (close < 0) {
      const at = -close - 1;
      this.error(
        `\\${cmd}: runaway ${what}: no } before ${at >= this.n ? 'the end of the input' : this.endName(at)}`,
        open,
      );
      return at;
    }
    return { start: open + 1, end: close, next: close + 1 };
  }

  /**
   * The offset of the `}` closing a group whose content starts at `i`; or `-(stop + 1)` where
   * `stop` is the `\endPSpicture` (inside a picture) or the end of input reached first.
   * `\{`, `\}` and comments do not count. Depth is a counter: no recursion.
   */
  matchBrace(i: number): number {
    const s = this.src;
    let depth = 1;
    while (i < this.n) {
      const c = s.charCodeAt(i);
      if (c === RBRACE) {
        if (--depth === 0) return i;
        i++;
      } else if (c === LBRACE) {
        depth++;
        i++;
      } else if (c === BACKSLASH) {
        if (this.stopAtEnd && this.isEndPicture(i)) return -(i + 1);
        i += 2;
      } else if (c === PERCENT) {
        const e = s.indexOf('\n', i);
        i = e < 0 ? this.n : e + 1;
      } else i++;
    }
    return -(this.n + 1);
  }

  /** The value of the number `numberEnd` found last. */
  protected lastValue = 0;

  /**
   * The end of a decimal number at `j` (`-1.5`, `.5`, `+3`, `2.`), or `j` if none; its value
   * goes to `lastValue`. Up to 15 digits the value is mantissa / 10^decimals, one correctly
   * rounded division of exact doubles, so it equals `Number(text)` without making the text.
   */
  numberEnd(j: number): number {
    const s = this.src;
    let k = j;
    let c = s.charCodeAt(k);
    let negative = false;
    if (c === 45 || c === 43) {
      negative = c === 45;
      c = s.charCodeAt(++k);
    }
    let digits = 0;
    let decimals = 0;
    let mantissa = 0;
    while (isDigit(c)) {
      mantissa = mantissa * 10 + (c - 48);
      digits++;
      c = s.charCodeAt(++k);
    }
    if (c === 46) {
      c = s.charCodeAt(++k);
      while (isDigit(c)) {
        mantissa = mantissa * 10 + (c - 48);
        digits++;
        decimals++;
        c = s.charCodeAt(++k);
      }
    }
    if (digits === 0) return j;
    // a number ends at a space, a comment or the closing brace
    if (k < this.n && !(isSpace(c) || c === RBRACE || c === PERCENT)) return j;
    const v =
      digits <= 15 ? mantissa / POW10[decimals] : Number(s.slice(negative || s.charCodeAt(j) === 43 ? j + 1 : j, k));
    this.lastValue = negative ? -v : v;
    return k;
  }
}

const POW10: readonly number[] = Array.from({ length: 23 }, (_, i) => Number('1e' + i));

/**
 * Characters that text pasted from a PDF or a web page holds where TeX wants an ASCII one (the
 * manual itself is a PDF): [name, what to write, whether the character can be shown].
 */
const LOOKALIKES: Readonly<Record<number, readonly [string, string, boolean]>> = {
  0x2212: ['MINUS SIGN', 'write - (the hyphen-minus)', true],
  0x2010: ['HYPHEN', 'write - (the hyphen-minus)', true],
  0x2011: ['NON-BREAKING HYPHEN', 'write - (the hyphen-minus)', true],
  0x2012: ['FIGURE DASH', 'write - (the hyphen-minus)', true],
  0x2013: ['EN DASH', 'write - (the hyphen-minus)', true],
  0x2014: ['EM DASH', 'write - (the hyphen-minus)', true],
  0x00a0: ['NO-BREAK SPACE', 'write a plain space', false],
  0x2007: ['FIGURE SPACE', 'write a plain space', false],
  0x2009: ['THIN SPACE', 'write a plain space', false],
  0x202f: ['NARROW NO-BREAK SPACE', 'write a plain space', false],
  0x200b: ['ZERO WIDTH SPACE', 'delete it', false],
  0xfeff: ['ZERO WIDTH NO-BREAK SPACE (a byte-order mark)', 'delete it', false],
};

/**
 * Names the first look-alike character in `text` (a Unicode minus or a no-break space where TeX
 * needs - or a space), or ''.
 * @example lookalike('\u22122') === '\u2212 is U+2212 MINUS SIGN; write - (the hyphen-minus)'
 */
export function lookalike(text: string): string {
  for (const ch of text) {
    const c = ch.codePointAt(0)!;
    const l = LOOKALIKES[c];
    if (l) {
      const code = 'U+' + c.toString(16).toUpperCase().padStart(4, '0');
      return l[2] ? `${ch} is ${code} ${l[0]}; ${l[1]}` : `${code} is a ${l[0]}; ${l[1]}`;
    }
  }
  return '';
}
