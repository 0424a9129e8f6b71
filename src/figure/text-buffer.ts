import { POW10, bytesToString, checkPrecision, slowFormat, writeNumber } from '../spline/decimal.js';

/**
 * The most bytes written before they are turned into a string. A string this large is made in
 * V8's large-object space, which the young-generation collector never copies; a rope of small
 * strings is live young memory that every scavenge copies again (docs/performance.md).
 */
const CHUNK = 1 << 20;

const encoder = new TextEncoder();

/**
 * A growing byte buffer for writing long outputs (path data) fast: numbers are printed
 * digit by digit into bytes, exactly as `formatNumber` prints them, and the text is decoded
 * once at the end. Strings pass through unchanged (UTF-8).
 *
 * @example new TextBuffer(3).num(1.23456).ascii(' ').num(-0.0001).toString() === '1.235 0'
 */
export class TextBuffer {
  private buf: Uint8Array;
  private len = 0;
  /** Whether a byte above 127 was written (then the text is decoded as UTF-8). */
  private wide = false;
  /**
   * Text already decoded from full buffers (a rope of chunks of up to CHUNK bytes: V8 joins
   * strings without copying them), and its length in bytes.
   */
  private head = '';
  private flushed = 0;
  private readonly scale: number;
  private readonly inverse: number;
  /** The decimals `num` prints. */
  readonly precision: number;

  constructor(precision = 5, capacity = 1 << 14) {
    checkPrecision(precision);
    this.precision = precision;
    this.scale = POW10[precision];
    this.inverse = 1 / this.scale;
    this.buf = new Uint8Array(Math.max(64, Math.min(capacity, CHUNK)));
  }

  /**
   * Makes room for n bytes. A full buffer is turned into a string and emptied, so that the
   * memory held for bytes stays at most CHUNK however long the output; a buffer smaller than
   * CHUNK is replaced by one four times as large first, so that a long output made from a small
   * starting capacity is still turned into text in few large strings (writes are whole numbers
   * or strings, so a UTF-8 character is never cut in two).
   */
  private reserve(n: number): void {
    if (this.len + n <= this.buf.length) return;
    if (this.len > 0) {
      this.head += this.decode();
      this.flushed += this.len;
      this.len = 0;
      this.wide = false;
    }
    let size = Math.max(this.buf.length, Math.min(CHUNK, 4 * this.buf.length));
    while (size < n) size *= 2;
    if (size > this.buf.length) this.buf = new Uint8Array(size);
  }

  private decode(): string {
    return bytesToString(this.buf, this.len, !this.wide);
  }

  /** Appends a string made of ASCII characters only (no check: use `text` for anything else). */
  ascii(s: string): this {
    const n = s.length;
    this.reserve(n);
    const buf = this.buf;
    let len = this.len;
    for (let i = 0; i < n; i++) buf[len++] = s.charCodeAt(i);
    this.len = len;
    return this;
  }

  /** Appends any string (encoded as UTF-8). */
  text(s: string): this {
    this.reserve(s.length * 3);
    const start = this.len;
    this.len += encoder.encodeInto(s, this.buf.subarray(this.len)).written;
    if (!this.wide) for (let i = start; i < this.len; i++) if (this.buf[i] >= 128) this.wide = true;
    return this;
  }

  /** Appends one character code below 128. */
  char(code: number): this {
    this.reserve(1);
    this.buf[this.len++] = code;
    return this;
  }

  /**
   * Appends `x` printed as `formatNumber(x, precision)` would print it, then the character
   * `after` if one is given (a separator: one call instead of two on the hot path).
   */
  num(x: number, after = -1): this {
    if (this.len + 48 > this.buf.length) this.reserve(48);
    let len = writeNumber(this.buf, this.len, x, this.scale, this.inverse, this.precision);
    if (len < 0) return this.slow(x, after);
    if (after >= 0) this.buf[len++] = after;
    this.len = len;
    return this;
  }

  private slow(x: number, after: number): this {
    if (!Number.isFinite(x)) throw new RangeError(`TextBuffer.num: x must be finite, got ${x}`);
    this.ascii(slowFormat(x, this.precision));
    return after >= 0 ? this.char(after) : this;
  }

  /** Appends `x y` (two numbers and a space between). */
  pair(x: number, y: number): this {
    return this.num(x, 32).num(y);
  }

  /**
   * Makes room for n more bytes now, so that what the next n bytes write stays in the part not
   * yet turned into text and `replaceAt` can still reach it.
   */
  room(n: number): this {
    this.reserve(n);
    return this;
  }

  /**
   * Replaces the one byte at position `at` (counted as `length` counts) by the ASCII string s,
   * moving what follows: how a writer turns the space before an item into a line break once it
   * knows the item's width. Fast when `at` lies in what was written since a `room` that made
   * space for it; otherwise (the text in between was very long) the text already made is cut
   * and joined, which needs it to be ASCII, as the writers' output is.
   */
  replaceAt(at: number, s: string): this {
    if (!(at >= 0 && at < this.length))
      throw new RangeError(`replaceAt: position ${at} is outside the text (length ${this.length})`);
    const i = at - this.flushed;
    if (i < 0) {
      this.head = this.head.slice(0, at) + s + this.head.slice(at + 1);
      this.flushed += s.length - 1;
      return this;
    }
    const grow = s.length - 1;
    if (this.len + grow > this.buf.length) {
      const next = new Uint8Array(Math.max(2 * this.buf.length, this.len + grow));
      next.set(this.buf.subarray(0, this.len));
      this.buf = next;
    }
    this.buf.copyWithin(i + s.length, i + 1, this.len);
    for (let k = 0; k < s.length; k++) this.buf[i + k] = s.charCodeAt(k);
    this.len += grow;
    return this;
  }

  /** The number of bytes written so far. */
  get length(): number {
    return this.flushed + this.len;
  }

  /** Everything written, as a string. */
  toString(): string {
    return this.head + this.decode();
  }
}
