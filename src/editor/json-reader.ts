/**
 * An incremental JSON reader for a figure arriving from someone else: text goes in as chunks
 * (as a share link inflates), so the page can stop between chunks to paint, show progress and
 * let the user cancel, and the reading stops as soon as the figure has more items or points than
 * the editor opens, long before it is all in memory. It reads exactly RFC 8259 JSON, as
 * `JSON.parse` does (a `__proto__` key is an own property, never the object's prototype).
 */
import { FIGURE_LIMITS, sizeProblem } from '../figure/limits.js';

/** Thrown when the figure being read is past one of `FIGURE_LIMITS`. */
export class FigureLimitError extends RangeError {}

/** How deep the reader lets arrays and objects nest (a figure is 5 deep). */
const MAX_DEPTH = 64;
/** The longest number token (`JSON.parse` has no limit; a figure's numbers are short). */
const MAX_NUMBER = 512;
const NUMBER = /^-?(0|[1-9]\d*)(\.\d+)?([eE][+-]?\d+)?$/;
/** Where a run of white space ends (sticky), and the characters that stop a string's text. */
const SPACE_RUN = /[ \n\r\t]*/y;
// eslint-disable-next-line no-control-regex
const STRING_STOP = /["\\\u0000-\u001f]/g;

/** What a container counts toward the limits: nothing, the figure's items, or its coordinates. */
const enum Counts {
  None,
  Items,
  Coords,
}

interface Frame {
  value: unknown[] | Record<string, unknown>;
  array: boolean;
  /** The key whose value comes next (objects). */
  key: string;
  counts: Counts;
}

/** What the reader expects next. */
const enum Next {
  Value,
  ValueOrEnd,
  Key,
  KeyOrEnd,
  Colon,
  CommaOrEnd,
  Done,
}

const ESCAPES: Record<string, string> = { '"': '"', '\\': '\\', '/': '/', b: '\b', f: '\f', n: '\n', r: '\r', t: '\t' };

/**
 * Reads one JSON value from text given in pieces: `push(chunk)` as many times as needed, then
 * `end()` gives the value. Counts the items (`items[i]`) and coordinates (`items[i].points`,
 * `items[i].guides`) of a figure as they are read and throws `FigureLimitError` past the limits.
 *
 * @example const r = new JsonReader(); r.push('{"a": [1, '); r.push('2]}'); r.end()  // { a: [1, 2] }
 */
export class JsonReader {
  /** Items and coordinates read so far. */
  items = 0;
  coords = 0;
  private stack: Frame[] = [];
  private next: Next = Next.Value;
  private root: unknown = undefined;
  /** An incomplete token (number, literal, escape) carried to the next chunk. */
  private pending = '';
  private inString = false;
  private stringIsKey = false;
  private parts: string[] = [];
  /** Characters consumed, for the positions in error messages. */
  private offset = 0;

  push(chunk: string): void {
    const s = this.pending + chunk;
    const base = this.offset - this.pending.length;
    this.pending = '';
    const n = s.length;
    let i = 0;
    if (this.inString) {
      i = this.readString(s, 0, base);
      if (i < 0) return this.consumed(base, n);
    }
    while (i < n) {
      const c = s.charCodeAt(i);
      if (c === 32 || c === 10 || c === 13 || c === 9) {
        // a run of white space (a hostile text may be megabytes of it) is skipped in one search
        SPACE_RUN.lastIndex = i;
        i = SPACE_RUN.test(s) ? SPACE_RUN.lastIndex : n;
        continue;
      }
      switch (this.next) {
        case Next.Value:
        case Next.ValueOrEnd:
          if (c === 93 /* ] */ && this.next === Next.ValueOrEnd) {
            i = this.close(true, i + 1, base + i);
            break;
          }
          if (c === 123 /* { */) {
            this.open(false, base + i);
            i++;
          } else if (c === 91 /* [ */) {
            this.open(true, base + i);
            i++;
          } else if (c === 34 /* " */) {
            this.inString = true;
            this.stringIsKey = false;
            i = this.readString(s, i + 1, base);
            if (i < 0) return this.consumed(base, n);
          } else if (c === 45 || (c >= 48 && c <= 57)) {
            let j = i + 1;
            while (j < n && isNumberChar(s.charCodeAt(j))) j++;
            if (j === n) return this.carry(s, i, base);
            this.add(this.number(s, i, j, base + i));
            i = j;
          } else if (c === 116 /* t */ || c === 102 /* f */ || c === 110 /* n */) {
            const word = c === 116 ? 'true' : c === 102 ? 'false' : 'null';
            if (n - i < word.length && word.startsWith(s.slice(i))) return this.carry(s, i, base);
            if (!s.startsWith(word, i)) throw this.unexpected(s, i, base);
            this.add(c === 116 ? true : c === 102 ? false : null);
            i += word.length;
          } else throw this.unexpected(s, i, base);
          break;
        case Next.Key:
        case Next.KeyOrEnd:
          if (c === 125 /* } */ && this.next === Next.KeyOrEnd) {
            i = this.close(false, i + 1, base + i);
          } else if (c === 34) {
            this.inString = true;
            this.stringIsKey = true;
            i = this.readString(s, i + 1, base);
            if (i < 0) return this.consumed(base, n);
          } else throw this.unexpected(s, i, base);
          break;
        case Next.Colon:
          if (c !== 58 /* : */) throw this.unexpected(s, i, base);
          this.next = Next.Value;
          i++;
          break;
        case Next.CommaOrEnd: {
          const top = this.stack[this.stack.length - 1];
          if (c === 44 /* , */) {
            this.next = top.array ? Next.Value : Next.Key;
            i++;
          } else if (c === (top.array ? 93 : 125)) i = this.close(top.array, i + 1, base + i);
          else throw this.unexpected(s, i, base);
          break;
        }
        case Next.Done:
          throw this.unexpected(s, i, base);
      }
    }
    this.consumed(base, n);
  }

  /** The value read; throws a SyntaxError if the text ended before it did. */
  end(): unknown {
    if (this.pending) {
      // a number or literal that ends the text
      const s = this.pending;
      this.pending = '';
      this.push(s + ' ');
    }
    if (this.next !== Next.Done || this.inString)
      throw new SyntaxError(`the JSON ends early (at character ${this.offset}): the figure is cut short`);
    return this.root;
  }

  private consumed(base: number, n: number): void {
    this.offset = base + n;
  }

  private carry(s: string, i: number, base: number): void {
    if (s.length - i > MAX_NUMBER)
      throw new SyntaxError(`a number of more than ${MAX_NUMBER} characters at ${base + i}`);
    this.pending = s.slice(i);
    this.offset = base + s.length;
  }

  /** The number of `s` from `i` to `j`, checked against JSON's grammar. */
  private number(s: string, i: number, j: number, at: number): number {
    const v = simpleNumber(s, i, j);
    if (v !== undefined) return v;
    const t = s.slice(i, j);
    if (t.length > MAX_NUMBER || !NUMBER.test(t))
      throw new SyntaxError(`not a JSON number at character ${at}: ${t.slice(0, 40)}`);
    return Number(t);
  }

  private unexpected(s: string, i: number, base: number): SyntaxError {
    const what = this.next === Next.Done ? 'after the end of the figure' : 'where a JSON value or delimiter belongs';
    return new SyntaxError(`unexpected ${JSON.stringify(s.charAt(i))} at character ${base + i}, ${what}`);
  }

  /**
   * Reads string characters from `i` (just after the opening quote or within a string carried
   * over); returns the index after the closing quote, or -1 when the chunk ended first.
   */
  private readString(s: string, i: number, base: number): number {
    const n = s.length;
    let from = i;
    while (i < n) {
      // the next quote, backslash or control character, found by one native search
      STRING_STOP.lastIndex = i;
      if (!STRING_STOP.exec(s)) break;
      i = STRING_STOP.lastIndex - 1;
      const c = s.charCodeAt(i);
      if (c === 34) {
        this.parts.push(s.slice(from, i));
        const text = this.parts.length === 1 ? this.parts[0] : this.parts.join('');
        this.parts = [];
        this.inString = false;
        if (this.stringIsKey) {
          this.stack[this.stack.length - 1].key = text;
          this.next = Next.Colon;
        } else this.add(text);
        return i + 1;
      }
      if (c === 92) {
        this.parts.push(s.slice(from, i));
        const e = s.charAt(i + 1);
        if (e === '') {
          this.pending = '\\';
          return -1;
        }
        if (e === 'u') {
          if (n - i < 6) {
            this.pending = s.slice(i);
            return -1;
          }
          const hex = s.slice(i + 2, i + 6);
          if (!/^[0-9a-fA-F]{4}$/.test(hex)) throw new SyntaxError(`bad \\u escape at character ${base + i}`);
          this.parts.push(String.fromCharCode(parseInt(hex, 16)));
          i += 6;
        } else {
          const r = ESCAPES[e];
          if (r === undefined || !Object.prototype.hasOwnProperty.call(ESCAPES, e))
            throw new SyntaxError(`bad escape \\${e} at character ${base + i}`);
          this.parts.push(r);
          i += 2;
        }
        from = i;
        continue;
      }
      throw new SyntaxError(`a control character in a string at character ${base + i}`);
    }
    this.parts.push(s.slice(from));
    return -1;
  }

  private open(array: boolean, at: number): void {
    if (this.stack.length >= MAX_DEPTH)
      throw new SyntaxError(`arrays and objects nested more than ${MAX_DEPTH} deep at character ${at}`);
    const value: unknown[] | Record<string, unknown> = array ? [] : {};
    const parent = this.stack[this.stack.length - 1];
    // items: the array at the root's key "items"; coordinates: the points or guides of one of them
    let counts = Counts.None;
    if (array && parent && !parent.array) {
      if (this.stack.length === 1 && parent.key === 'items') counts = Counts.Items;
      else if (
        this.stack.length === 3 &&
        this.stack[1].counts === Counts.Items &&
        (parent.key === 'points' || parent.key === 'guides')
      )
        counts = Counts.Coords;
    }
    this.add(value);
    this.stack.push({ value, array, key: '', counts });
    this.next = array ? Next.ValueOrEnd : Next.KeyOrEnd;
  }

  private close(array: boolean, i: number, at: number): number {
    const top = this.stack.pop();
    if (!top || top.array !== array) throw new SyntaxError(`unexpected ${array ? ']' : '}'} at character ${at}`);
    this.next = this.stack.length ? Next.CommaOrEnd : Next.Done;
    return i;
  }

  /** Puts a value into the container being read (or makes it the root). */
  private add(v: unknown): void {
    const top = this.stack[this.stack.length - 1];
    if (!top) {
      this.root = v;
      this.next = Next.Done;
      return;
    }
    if (top.array) {
      (top.value as unknown[]).push(v);
      if (top.counts === Counts.Coords) {
        if (++this.coords > 2 * FIGURE_LIMITS.points) this.limit();
      } else if (top.counts === Counts.Items && ++this.items > FIGURE_LIMITS.items) this.limit();
    } else if (top.key === '__proto__') {
      Object.defineProperty(top.value, top.key, { value: v, enumerable: true, writable: true, configurable: true });
    } else (top.value as Record<string, unknown>)[top.key] = v;
    this.next = Next.CommaOrEnd;
  }

  private limit(): never {
    throw new FigureLimitError(sizeProblem({ items: this.items, points: Math.ceil(this.coords / 2) }, true)!);
  }
}

const POW10 = Array.from({ length: 16 }, (_, k) => 10 ** k);

/**
 * The common number quickly: `-?digits(.digits)?` of at most 15 digits and no leading zero,
 * as m / 10^k with m and 10^k exact doubles, so one correctly rounded division gives what
 * `Number` gives; undefined for anything else (the exact path then checks and converts it).
 */
function simpleNumber(s: string, i: number, j: number): number | undefined {
  let k = i;
  const neg = s.charCodeAt(k) === 45;
  if (neg) k++;
  const start = k;
  let m = 0;
  for (let c = s.charCodeAt(k); k < j && c >= 48 && c <= 57; c = s.charCodeAt(++k)) m = m * 10 + (c - 48);
  const whole = k - start;
  if (whole === 0 || (whole > 1 && s.charCodeAt(start) === 48)) return undefined;
  let frac = 0;
  if (k < j && s.charCodeAt(k) === 46) {
    const f = ++k;
    for (let c = s.charCodeAt(k); k < j && c >= 48 && c <= 57; c = s.charCodeAt(++k)) m = m * 10 + (c - 48);
    frac = k - f;
    if (frac === 0) return undefined;
  }
  if (k !== j || whole + frac > 15) return undefined;
  const v = frac ? m / POW10[frac] : m;
  return neg ? -v : v;
}

function isNumberChar(c: number): boolean {
  return (c >= 48 && c <= 57) || c === 46 || c === 101 || c === 69 || c === 43 || c === 45;
}
