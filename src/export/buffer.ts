import { POW10, checkPrecision, slowFormat } from '../figure/number.js';

const decoder = new TextDecoder();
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
  private readonly scale: number;
  /** The decimals `num` prints. */
  readonly precision: number;

  constructor(precision = 5, capacity = 1 << 14) {
    checkPrecision(precision);
    this.precision = precision;
    this.scale = POW10[precision];
    this.buf = new Uint8Array(capacity);
  }

  private reserve(n: number): void {
    if (this.len + n <= this.buf.length) return;
    let size = this.buf.length * 2;
    while (size < this.len + n) size *= 2;
    const next = new Uint8Array(size);
    next.set(this.buf.subarray(0, this.len));
    this.buf = next;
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
    this.len += encoder.encodeInto(s, this.buf.subarray(this.len)).written;
    return this;
  }

  /** Appends one character code below 128. */
  char(code: number): this {
    this.reserve(1);
    this.buf[this.len++] = code;
    return this;
  }

  /** Appends `x` printed as `formatNumber(x, precision)` would print it. */
  num(x: number): this {
    this.reserve(48);
    const buf = this.buf;
    if (x === 0) {
      buf[this.len++] = 48;
      return this;
    }
    if (!Number.isFinite(x)) throw new RangeError(`formatNumber: x must be finite, got ${x}`);
    const neg = x < 0;
    const a = neg ? -x : x;
    const scale = this.scale;
    const s = a * scale;
    // Same argument as formatNumber: below 2^50 only a near-tie is in doubt.
    if (s >= 1125899906842624) return this.ascii(slowFormat(x, this.precision));
    let n = Math.floor(s);
    const d = s - n - 0.5;
    const tol = s * 2.3e-16;
    if (d > tol) n += 1;
    else if (d >= -tol) return this.ascii(slowFormat(x, this.precision));
    if (n === 0) {
      buf[this.len++] = 48;
      return this;
    }
    let len = this.len;
    if (neg) buf[len++] = 45;
    const ip = Math.floor(n / scale);
    let f = n - ip * scale;
    len = writeInt(buf, len, ip);
    if (f !== 0) {
      let digits = this.precision;
      while (f % 10 === 0) {
        f /= 10;
        digits--;
      }
      buf[len++] = 46;
      // The digits of f, right-aligned in `digits` places, leading zeros included.
      const end = len + digits;
      for (let i = end - 1; i >= len; i--) {
        const q = Math.floor(f / 10);
        buf[i] = 48 + (f - q * 10);
        f = q;
      }
      len = end;
    }
    this.len = len;
    return this;
  }

  /** Appends `x y` (two numbers and a space between). */
  pair(x: number, y: number): this {
    return this.num(x).char(32).num(y);
  }

  /** The number of bytes written so far. */
  get length(): number {
    return this.len;
  }

  /** Everything written, as a string. */
  toString(): string {
    return decoder.decode(this.buf.subarray(0, this.len));
  }
}

/** Writes the decimal digits of a non-negative integer below 2^53; returns the new length. */
function writeInt(buf: Uint8Array, len: number, v: number): number {
  if (v < 10) {
    buf[len] = 48 + v;
    return len + 1;
  }
  let digits = 1;
  for (let t = v; t >= 10; t = Math.floor(t / 10)) digits++;
  const end = len + digits;
  if (v < 2147483648) {
    let w = v | 0;
    for (let i = end - 1; i >= len; i--) {
      const q = (w / 10) | 0;
      buf[i] = 48 + (w - q * 10);
      w = q;
    }
  } else {
    for (let i = end - 1; i >= len; i--) {
      const q = Math.floor(v / 10);
      buf[i] = 48 + (v - q * 10);
      v = q;
    }
  }
  return end;
}
