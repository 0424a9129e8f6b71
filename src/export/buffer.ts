import { POW10, checkPrecision, slowFormat } from '../figure/number.js';

const decoder = new TextDecoder();

/** Node's Buffer when there is one (it is not needed: TextDecoder does the same, slower). */
const NodeBuffer = (globalThis as unknown as {
  Buffer?: { from(b: ArrayBufferLike, offset: number, length: number): { latin1Slice(start: number, end: number): string } };
}).Buffer;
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
  /** Text already decoded from full buffers, and its length in bytes. */
  private parts: string[] = [];
  private flushed = 0;
  private readonly scale: number;
  /** The decimals `num` prints. */
  readonly precision: number;

  constructor(precision = 5, capacity = 1 << 14) {
    checkPrecision(precision);
    this.precision = precision;
    this.scale = POW10[precision];
    this.buf = new Uint8Array(Math.max(64, Math.min(capacity, 1 << 18)));
  }

  /**
   * Makes room for n bytes. A full buffer is turned into a string and emptied rather than
   * grown, so the bytes being written stay in the processor's cache however long the output
   * (writes are whole numbers or strings, so a UTF-8 character is never cut in two).
   */
  private reserve(n: number): void {
    if (this.len + n <= this.buf.length) return;
    if (this.len > 0) {
      this.parts.push(this.decode());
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
    const buf = this.buf;
    let len = this.len;
    let a = x;
    if (a < 0) {
      a = -a;
      buf[len] = 45; // '-', kept only if the number is not 0
    }
    const scale = this.scale;
    const s = a * scale;
    // Below 2^31 the whole number fits int32 arithmetic (the common case: coordinates).
    if (s < 2147483647) {
      let n = Math.floor(s);
      const d = s - n - 0.5;
      const tol = s * 2.3e-16;
      if (d > tol) n += 1;
      else if (d >= -tol) return this.slow(x, after);
      if (n === 0) {
        buf[this.len++] = 48;
        if (after >= 0) buf[this.len++] = after;
        return this;
      }
      if (x < 0) len++;
      n |= 0;
      const ip = (n / scale) | 0;
      let f = n - ip * scale;
      // integer part, right to left
      let digits = ip < 10 ? 1 : ip < 100 ? 2 : ip < 1000 ? 3 : ip < 10000 ? 4 : ip < 100000 ? 5 : ip < 1000000 ? 6 : ip < 10000000 ? 7 : ip < 100000000 ? 8 : ip < 1000000000 ? 9 : 10;
      let end = len + digits;
      for (let i = end - 1, w = ip; i >= len; i--) {
        const q = (w / 10) | 0;
        buf[i] = 48 + w - q * 10;
        w = q;
      }
      len = end;
      if (f !== 0) {
        digits = this.precision;
        let q = (f / 10) | 0;
        while (f - q * 10 === 0) {
          f = q;
          q = (f / 10) | 0;
          digits--;
        }
        buf[len++] = 46;
        end = len + digits;
        for (let i = end - 1; i >= len; i--) {
          q = (f / 10) | 0;
          buf[i] = 48 + f - q * 10;
          f = q;
        }
        len = end;
      }
      if (after >= 0) buf[len++] = after;
      this.len = len;
      return this;
    }
    if (x !== x || a === Infinity) throw new RangeError(`formatNumber: x must be finite, got ${x}`);
    // Same argument as formatNumber: below 2^50 only a near-tie is in doubt.
    if (s >= 1125899906842624) return this.slow(x, after);
    let n = Math.floor(s);
    const d = s - n - 0.5;
    const tol = s * 2.3e-16;
    if (d > tol) n += 1;
    else if (d >= -tol) return this.slow(x, after);
    if (x < 0) len++;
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
      const end = len + digits;
      for (let i = end - 1; i >= len; i--) {
        const q = Math.floor(f / 10);
        buf[i] = 48 + (f - q * 10);
        f = q;
      }
      len = end;
    }
    if (after >= 0) buf[len++] = after;
    this.len = len;
    return this;
  }

  private slow(x: number, after: number): this {
    this.ascii(slowFormat(x, this.precision));
    return after >= 0 ? this.char(after) : this;
  }

  /** Appends `x y` (two numbers and a space between). */
  pair(x: number, y: number): this {
    return this.num(x, 32).num(y);
  }

  /** The number of bytes written so far. */
  get length(): number {
    return this.flushed + this.len;
  }

  /** Everything written, as a string. */
  toString(): string {
    const last = this.decode();
    return this.parts.length === 0 ? last : this.parts.join('') + last;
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
