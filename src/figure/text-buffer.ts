import { POW10, checkPrecision, slowFormat } from './number.js';

const decoder = new TextDecoder();

/** Bytes written before they are turned into a string: small strings are cheap to make. */
const CHUNK = 1 << 14;

/** Node's Buffer when there is one (it is not needed: TextDecoder does the same, slower). */
const NodeBuffer = (
  globalThis as unknown as {
    Buffer?: {
      from(b: ArrayBufferLike, offset: number, length: number): { latin1Slice(start: number, end: number): string };
    };
  }
).Buffer;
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
   * Text already decoded from full buffers (a rope of small chunks: V8 allocates strings up to
   * 64 kB quickly and joins them without copying), and its length in bytes.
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
   * Makes room for n bytes. A full buffer is turned into a string and emptied rather than
   * grown, so the bytes being written stay in the processor's cache however long the output,
   * and no string is large (V8 makes strings over 64 kB several times more slowly)
   * (writes are whole numbers or strings, so a UTF-8 character is never cut in two).
   */
  private reserve(n: number): void {
    if (this.len + n <= this.buf.length) return;
    if (this.len > 0) {
      this.head += this.decode();
      this.flushed += this.len;
      this.len = 0;
      this.wide = false;
    }
    if (n > this.buf.length) {
      let size = this.buf.length * 2;
      while (size < n) size *= 2;
      this.buf = new Uint8Array(size);
    }
  }

  private decode(): string {
    // Node's Buffer copies one-byte text into a string at memcpy speed; TextDecoder elsewhere.
    if (!this.wide && NodeBuffer) return NodeBuffer.from(this.buf.buffer, 0, this.len).latin1Slice(0, this.len);
    return decoder.decode(this.buf.subarray(0, this.len));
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

/** "00" to "99" as character codes, two per number. */
const PAIRS = new Uint8Array(200);
for (let i = 0; i < 100; i++) {
  PAIRS[2 * i] = 48 + ((i / 10) | 0);
  PAIRS[2 * i + 1] = 48 + (i % 10);
}

/** Writes the `digits` last decimal digits of v (int32, zeros in front) ending before `end`; returns end. */
function writePairs(buf: Uint8Array, end: number, digits: number, v: number): number {
  let i = end;
  while (digits >= 2) {
    const q = (v / 100) | 0;
    const r = (v - q * 100) << 1;
    buf[--i] = PAIRS[r + 1];
    buf[--i] = PAIRS[r];
    v = q;
    digits -= 2;
  }
  if (digits > 0) buf[i - 1] = 48 + v;
  return end;
}

/**
 * The fast path of `num` as a plain function (V8 keeps its arguments in registers): writes x
 * at `len` and returns the new length, or -1 when the exact path must decide (a near-tie, or
 * |x| * 10^precision of 2^31 or more, or x not finite).
 */
function writeNumber(
  buf: Uint8Array,
  len: number,
  x: number,
  scale: number,
  inverse: number,
  precision: number,
): number {
  let a = x;
  if (a < 0) {
    a = -a;
    buf[len] = 45; // '-', kept only if the number is not 0
  }
  const s = a * scale;
  if (!(s < 2147483647))
    return s < 1125899906842624 && precision <= 9 ? writeLarge(buf, len, x, s, scale, precision) : -1;
  let n = s | 0; // s >= 0: truncation is floor
  const d = s - n - 0.5;
  const tol = s * 2.3e-16;
  if (d > tol) n += 1;
  else if (d >= -tol) return -1;
  if (n === 0) {
    buf[len] = 48;
    return len + 1;
  }
  if (x < 0) len++;
  // n / scale by a multiplication, corrected by one where the reciprocal's rounding shows
  let ip = (n * inverse) | 0;
  let f = n - ip * scale;
  if (f < 0) {
    ip--;
    f += scale;
  } else if (f >= scale) {
    ip++;
    f -= scale;
  }
  if (ip < 10) buf[len++] = 48 + ip;
  else if (ip < 100) {
    buf[len] = PAIRS[2 * ip];
    buf[len + 1] = PAIRS[2 * ip + 1];
    len += 2;
  } else {
    const digits =
      ip < 1000
        ? 3
        : ip < 10000
          ? 4
          : ip < 100000
            ? 5
            : ip < 1000000
              ? 6
              : ip < 10000000
                ? 7
                : ip < 100000000
                  ? 8
                  : ip < 1000000000
                    ? 9
                    : 10;
    len = writePairs(buf, len + digits, digits, ip);
  }
  return f === 0 ? len : writeFraction(buf, len, f, precision);
}

/**
 * `writeNumber` for 2^31 <= |x| * 10^precision < 2^50 (at 5 decimals: |x| from 21475, which
 * TeX's coordinates reach), in double arithmetic: below 2^50 the scaled product errs by less
 * than 1/4, as in formatNumber. The fraction (below 10^precision <= 10^9) fits an int32.
 */
function writeLarge(buf: Uint8Array, len: number, x: number, s: number, scale: number, precision: number): number {
  let n = Math.floor(s);
  const d = s - n - 0.5;
  const tol = s * 2.3e-16;
  if (d > tol) n += 1;
  else if (d >= -tol) return -1;
  if (x < 0) len++; // the '-' is already in place
  let ip = Math.floor(n / scale);
  let f = n - ip * scale;
  if (f < 0) {
    ip--;
    f += scale;
  } else if (f >= scale) {
    ip++;
    f -= scale;
  }
  let digits = 1;
  for (let t = ip; t >= 10; t = Math.floor(t / 10)) digits++;
  let v = ip;
  for (let i = len + digits - 1; i >= len; i--) {
    const q = Math.floor(v / 10);
    buf[i] = 48 + (v - q * 10);
    v = q;
  }
  len += digits;
  return f === 0 ? len : writeFraction(buf, len, f, precision);
}

/**
 * Writes `.` and the fraction f (0 < f < 10^precision, an int32: the digits after the point)
 * with its trailing zeros dropped; returns the new length.
 */
function writeFraction(buf: Uint8Array, len: number, f: number, precision: number): number {
  let places = precision;
  let q = (f / 10) | 0;
  while (f - q * 10 === 0) {
    f = q;
    q = (f / 10) | 0;
    places--;
  }
  buf[len++] = 46;
  return writePairs(buf, len + places, places, f);
}
