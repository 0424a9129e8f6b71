/**
 * A growing byte buffer for the long parts of the TeX output (point lists, precomputed
 * curves): numbers are printed digit by digit, exactly as `formatNumber` prints them (its own
 * fast path, and its exact `slowFormat` for near-ties and huge values), and the text is
 * decoded once. Building such text from millions of small strings spends most of its time
 * collecting them. ASCII only.
 *
 * @internal
 */
import { POW10, slowFormat } from '../figure/number.js';

const decoder = new TextDecoder();

export class ByteOut {
  buf = new Uint8Array(1 << 12);
  len = 0;
  private readonly scale: number;

  constructor(readonly precision: number) {
    this.scale = POW10[precision];
  }

  reserve(n: number): void {
    if (this.len + n <= this.buf.length) return;
    let size = this.buf.length * 2;
    while (size < this.len + n) size *= 2;
    const next = new Uint8Array(size);
    next.set(this.buf.subarray(0, this.len));
    this.buf = next;
  }

  ascii(s: string): void {
    this.reserve(s.length);
    for (let i = 0; i < s.length; i++) this.buf[this.len++] = s.charCodeAt(i);
  }

  char(c: number): void {
    this.reserve(1);
    this.buf[this.len++] = c;
  }

  /** Replaces the byte at `at` by the string `s`, moving what follows. */
  replaceAt(at: number, s: string): void {
    this.reserve(s.length - 1);
    this.buf.copyWithin(at + s.length, at + 1, this.len);
    for (let i = 0; i < s.length; i++) this.buf[at + i] = s.charCodeAt(i);
    this.len += s.length - 1;
  }

  /** Appends `formatNumber(x, precision)`. */
  num(x: number): void {
    this.reserve(40);
    const buf = this.buf;
    if (x === 0) {
      buf[this.len++] = 48;
      return;
    }
    if (!Number.isFinite(x)) throw new RangeError(`formatNumber: x must be finite, got ${x}`);
    const neg = x < 0;
    const a = neg ? -x : x;
    const scale = this.scale;
    const s = a * scale;
    // formatNumber's argument: below 2^50 the scaled product is off by less than 1/4, so only
    // a fractional part within rounding error of 1/2 is in doubt (and goes the exact way)
    if (s >= 1125899906842624) return this.ascii(slowFormat(x, this.precision));
    let n = Math.floor(s);
    const d = s - n - 0.5;
    const tol = s * 2.3e-16;
    if (d > tol) n += 1;
    else if (d >= -tol) return this.ascii(slowFormat(x, this.precision));
    if (n === 0) {
      buf[this.len++] = 48;
      return;
    }
    let len = this.len;
    if (neg) buf[len++] = 45;
    const ip = Math.floor(n / scale);
    let f = n - ip * scale;
    // the integer part
    let digits = 1;
    for (let t = ip; t >= 10; t = Math.floor(t / 10)) digits++;
    let v = ip;
    for (let i = len + digits - 1; i >= len; i--) {
      const q = Math.floor(v / 10);
      buf[i] = 48 + (v - q * 10);
      v = q;
    }
    len += digits;
    if (f !== 0) {
      let places = this.precision;
      while (f % 10 === 0) {
        f /= 10;
        places--;
      }
      buf[len++] = 46;
      for (let i = len + places - 1; i >= len; i--) {
        const q = Math.floor(f / 10);
        buf[i] = 48 + (f - q * 10);
        f = q;
      }
      len += places;
    }
    this.len = len;
  }

  toString(): string {
    return decoder.decode(this.buf.subarray(0, this.len));
  }
}
