/**
 * Decimal printing into bytes, the one number format of every writer (TeX, PostScript, SVG,
 * TikZ, and `pathData` here): `formatNumber` (figure/number.ts) is its string form, `TextBuffer`
 * (figure/text-buffer.ts) and `pathData` write with `writeNumber` into byte buffers. It lives at
 * the bottom layer so that pspictures/spline can print a path without the rest of the library.
 * @internal
 */

/** @internal Powers of ten, exact as doubles up to 10^22. */
export const POW10: readonly number[] = Array.from({ length: 23 }, (_, i) => Number('1e' + i));

/** @internal Throws a RangeError unless `precision` is an integer from 0 to 20 (`name` says whose). */
export function checkPrecision(precision: number, name = 'formatNumber: precision'): void {
  if (!Number.isInteger(precision) || precision < 0 || precision > 20) {
    throw new RangeError(`${name} must be an integer from 0 to 20, got ${precision}`);
  }
}

/**
 * @internal The exact path: `toFixed` rounds the exact value of the double (ECMAScript
 * Number.prototype.toFixed, step "n / 10^f - x is as close to zero as possible", ties to the
 * larger n, applied to |x|); from 1e21 on it would use exponent notation, but such doubles are
 * integers and BigInt prints them exactly.
 */
export function slowFormat(x: number, precision: number): string {
  let s = Math.abs(x) >= 1e21 ? BigInt(x).toString() : x.toFixed(precision);
  if (s.indexOf('.') >= 0) {
    let end = s.length;
    while (s.charCodeAt(end - 1) === 48 /* 0 */) end--;
    if (s.charCodeAt(end - 1) === 46 /* . */) end--;
    s = s.slice(0, end);
  }
  return s === '-0' ? '0' : s;
}

/**
 * @internal The most bytes a writer turns into one string: a string this large is made in V8's
 * large-object space, which the young-generation collector never copies, where a rope of small
 * strings is live young memory that every scavenge copies again (docs/performance.md). A
 * writer's buffer starts small and grows four times at a time up to this size.
 */
export const TEXT_CHUNK = 1 << 20;

/** Node's Buffer when there is one (it is not needed: TextDecoder does the same, slower). */
const NodeBuffer = (
  globalThis as unknown as {
    Buffer?: {
      from(b: ArrayBufferLike, offset: number, length: number): { latin1Slice(start: number, end: number): string };
    };
  }
).Buffer;
const decoder = new TextDecoder();

/** The first `len` bytes of `buf` as a string: UTF-8, or one byte a character when `ascii`. */
export function bytesToString(buf: Uint8Array, len: number, ascii: boolean): string {
  // Node's Buffer copies one-byte text into a string at memcpy speed; TextDecoder elsewhere.
  if (ascii && NodeBuffer) return NodeBuffer.from(buf.buffer, buf.byteOffset, len).latin1Slice(0, len);
  return decoder.decode(buf.subarray(0, len));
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
export function writeNumber(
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
