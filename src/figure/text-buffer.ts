import {
  POW10,
  TEXT_CHUNK as CHUNK,
  bytesToString,
  checkPrecision,
  slowFormat,
  writeNumber,
} from '../spline/decimal.js';

/** The largest buffer a `bytes` TextBuffer starts with; it grows past it as needed. */
const MAX_START = 1 << 30;

/**
 * The size of a streaming TextBuffer's one buffer, and so the longest chunk it hands to its
 * sink: 64 KiB, what a Linux pipe holds, few calls of the sink a megabyte, and small enough to
 * stay in the processor's cache between being filled and being written.
 */
export const STREAM_CHUNK = 1 << 16;

/**
 * The buffer of the last streaming TextBuffer that ended, for the next one: a writer called
 * again and again fills memory already mapped, never fresh pages. A buffer in use is never
 * here, so a sink that calls a writer itself gets a buffer of its own.
 */
let spare: Uint8Array | null = null;

const encoder = new TextEncoder();

/** What a streaming TextBuffer hands each chunk to: the chunk is its buffer, valid only during the call. */
export type ChunkSink = (chunk: Uint8Array) => void;

/**
 * What a TextBuffer is made for: `text` (a string in the end: full buffers are turned into
 * strings on the way, so the bytes held stay small), `bytes` (UTF-8 bytes in the end: one
 * buffer, grown as needed, and no string at all), or a sink (streaming: one buffer of
 * STREAM_CHUNK bytes, handed to the sink each time it is full, then filled again). `text` and
 * `bytes` can give the other form too.
 */
export type TextBufferMode = 'text' | 'bytes' | ChunkSink;

/**
 * A growing byte buffer for writing long outputs (path data) fast: numbers are printed
 * digit by digit into bytes, exactly as `formatNumber` prints them, and the text is decoded
 * once at the end (or handed over as bytes). Strings pass through unchanged (UTF-8).
 *
 * @example new TextBuffer(3).num(1.23456).ascii(' ').num(-0.0001).toString() === '1.235 0'
 */
export class TextBuffer {
  private buf: Uint8Array;
  /** Whether everything stays in `buf` (mode `bytes`): it is never turned into text on the way. */
  private readonly whole: boolean;
  /** The sink of a streaming TextBuffer (null otherwise). */
  private readonly sink: ChunkSink | null;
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

  /**
   * @param capacity the bytes the output is expected to take: the first buffer's size (in mode
   *   `text` at most 1 MB, the largest piece turned into text at once; a streaming buffer is
   *   always STREAM_CHUNK bytes)
   */
  constructor(precision = 5, capacity = 1 << 14, mode: TextBufferMode = 'text') {
    checkPrecision(precision);
    this.precision = precision;
    this.scale = POW10[precision];
    this.inverse = 1 / this.scale;
    this.whole = mode === 'bytes';
    this.sink = typeof mode === 'function' ? mode : null;
    if (this.sink) {
      this.buf = spare ?? new Uint8Array(STREAM_CHUNK);
      spare = null;
    } else this.buf = new Uint8Array(Math.max(64, Math.min(capacity, this.whole ? MAX_START : CHUNK)));
  }

  /**
   * Makes room for n bytes. In mode `bytes` the buffer is replaced by one twice as large (or as
   * large as needed), what it holds copied. In mode `text` a full buffer is turned into a string
   * and emptied, so that the memory held for bytes stays at most CHUNK however long the output;
   * a buffer smaller than CHUNK is replaced by one four times as large first, so that a long
   * output made from a small starting capacity is still turned into text in few large strings
   * (writes are whole numbers or strings, so a UTF-8 character is never cut in two). A
   * streaming buffer hands what it holds to the sink and is filled again from its start; only
   * `room` asks it for more than it holds (then it grows).
   */
  private reserve(n: number): void {
    if (this.len + n <= this.buf.length) return;
    if (this.sink) {
      if (this.buf.length === 0) throw new Error('TextBuffer: written after end()');
      this.emit();
      if (n > this.buf.length) this.grow(n);
      return;
    }
    if (this.whole) {
      this.grow(Math.max(2 * this.buf.length, this.len + n));
      return;
    }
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

  /** Replaces the buffer by one of `size` bytes holding what it holds. */
  private grow(size: number): void {
    const next = new Uint8Array(size);
    next.set(this.buf.subarray(0, this.len));
    this.buf = next;
  }

  /** Hands what the buffer holds to the sink (a view of it, valid during the call) and empties it. */
  private emit(): void {
    const n = this.len;
    if (n === 0) return;
    this.len = 0;
    this.flushed += n;
    this.sink!(this.buf.subarray(0, n));
  }

  /**
   * Writes a string too long for a streaming buffer in pieces that each fit an empty one (a
   * UTF-16 code unit takes at most 3 bytes of UTF-8), never cutting a surrogate pair in two.
   */
  private pieces(s: string, write: (piece: string) => void): this {
    if (this.buf.length === 0) throw new Error('TextBuffer: written after end()');
    const step = Math.floor(this.buf.length / 3);
    for (let i = 0; i < s.length;) {
      let j = Math.min(s.length, i + step);
      const last = s.charCodeAt(j - 1);
      if (j < s.length && last >= 0xd800 && last < 0xdc00) j--;
      write(s.slice(i, j));
      i = j;
    }
    return this;
  }

  private decode(): string {
    return bytesToString(this.buf, this.len, !this.wide);
  }

  /** Appends a string made of ASCII characters only (no check: use `text` for anything else). */
  ascii(s: string): this {
    const n = s.length;
    if (this.sink && n > this.buf.length) return this.pieces(s, (p) => this.ascii(p));
    this.reserve(n);
    const buf = this.buf;
    let len = this.len;
    for (let i = 0; i < n; i++) buf[len++] = s.charCodeAt(i);
    this.len = len;
    return this;
  }

  /** Appends any string (encoded as UTF-8). */
  text(s: string): this {
    if (this.sink && s.length * 3 > this.buf.length) return this.pieces(s, (p) => this.text(p));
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
   * and joined, which needs it to be ASCII, as the writers' output is. A streaming buffer
   * cannot reach what it has handed to its sink.
   */
  replaceAt(at: number, s: string): this {
    if (!(at >= 0 && at < this.length))
      throw new RangeError(`replaceAt: position ${at} is outside the text (length ${this.length})`);
    const i = at - this.flushed;
    if (i < 0 && this.sink) throw new RangeError(`replaceAt: position ${at} was handed to the sink already`);
    if (i < 0) {
      this.head = this.head.slice(0, at) + s + this.head.slice(at + 1);
      this.flushed += s.length - 1;
      return this;
    }
    const grow = s.length - 1;
    if (this.len + grow > this.buf.length) this.grow(Math.max(2 * this.buf.length, this.len + grow));
    this.buf.copyWithin(i + s.length, i + 1, this.len);
    for (let k = 0; k < s.length; k++) this.buf[i + k] = s.charCodeAt(k);
    this.len += grow;
    return this;
  }

  /** The number of bytes written so far. */
  get length(): number {
    return this.flushed + this.len;
  }

  /**
   * Streaming: hands what is left to the sink and gives the buffer back for the next streaming
   * TextBuffer; nothing may be written after it.
   */
  end(): void {
    this.emit();
    if (this.buf.length === STREAM_CHUNK) spare = this.buf;
    this.buf = new Uint8Array(0);
  }

  /** Everything written, as a string (not for a streaming buffer: its text went to the sink). */
  toString(): string {
    if (this.sink) throw new TypeError('TextBuffer: a streaming buffer has handed its text to its sink');
    return this.head + this.decode();
  }

  /**
   * Everything written, as UTF-8 bytes. In mode `bytes`, a view of the buffer's first `length`
   * bytes when they fill at least half of it (no copy: the buffer then belongs to the result, so
   * write nothing more), else an exact copy, so that a result never holds much memory it does
   * not use. In mode `text`, the string encoded.
   */
  toBytes(): Uint8Array {
    if (this.sink) throw new TypeError('TextBuffer: a streaming buffer has handed its text to its sink');
    if (!this.whole) return encoder.encode(this.toString());
    const { buf, len } = this;
    return 2 * len >= buf.length ? buf.subarray(0, len) : buf.slice(0, len);
  }
}
