/**
 * Test reference: the correctly rounded decimal of a double, computed with exact BigInt
 * arithmetic from its bits (value = mantissa * 2^exponent), ties away from zero, trailing
 * zeros dropped, no `-0`. Slow and obviously right; the fast formatters are checked against it.
 */
const view = new DataView(new ArrayBuffer(8));

export function exactFormat(x: number, precision: number): string {
  view.setFloat64(0, x);
  const bits = view.getBigUint64(0);
  const negative = bits >> 63n === 1n;
  const expBits = Number((bits >> 52n) & 0x7ffn);
  if (expBits === 0x7ff) throw new RangeError('not finite');
  let mantissa = bits & ((1n << 52n) - 1n);
  let exponent: number;
  if (expBits === 0) exponent = -1074;
  else {
    mantissa |= 1n << 52n;
    exponent = expBits - 1075;
  }
  // n = round(mantissa * 2^exponent * 10^precision), half away from zero (on the magnitude).
  const scaled = mantissa * 10n ** BigInt(precision);
  let n: bigint;
  if (exponent >= 0) n = scaled << BigInt(exponent);
  else {
    const d = 1n << BigInt(-exponent);
    const q = scaled / d;
    n = 2n * (scaled - q * d) >= d ? q + 1n : q;
  }
  if (n === 0n) return '0';
  let digits = n.toString();
  let out: string;
  if (precision === 0) out = digits;
  else {
    digits = digits.padStart(precision + 1, '0');
    const ip = digits.slice(0, digits.length - precision);
    const fp = digits.slice(digits.length - precision).replace(/0+$/, '');
    out = fp === '' ? ip : ip + '.' + fp;
  }
  return negative ? '-' + out : out;
}

export { mulberry32 } from '../seeded-random.js';

/** The double `steps` ulps away from x (towards +infinity for positive steps). */
export function nextDouble(x: number, steps: number): number {
  view.setFloat64(0, x);
  let bits = view.getBigInt64(0);
  if (x === 0) return steps === 0 ? x : Number.MIN_VALUE * steps;
  bits += BigInt(x > 0 ? steps : -steps);
  view.setBigInt64(0, bits);
  return view.getFloat64(0);
}
