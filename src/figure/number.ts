import { POW10, checkPrecision, slowFormat } from '../spline/decimal.js';

export { POW10, checkPrecision, slowFormat };

/**
 * Numbers as every writer prints them (TeX, PostScript, SVG, TikZ): rounded to `precision`
 * decimals (correctly, from the exact value of the double, ties away from zero), trailing zeros
 * and a trailing dot dropped, never exponent notation (TeX cannot read it), never `-0`.
 *
 * Speed matters here (export time is mostly number printing), so the common case avoids
 * `toFixed`: the double is scaled by 10^precision, and when the scaled value is provably not
 * within rounding error of a tie, rounding it gives the correctly rounded integer. Only the
 * near-ties and the huge values go to the exact (and slow) `toFixed` / BigInt path.
 *
 * @example formatNumber(1.2619047, 5) === '1.2619'; formatNumber(-0.000001, 3) === '0'
 */
export function formatNumber(x: number, precision = 5): string {
  if (precision !== 5) checkPrecision(precision);
  if (x === 0 || x !== x || x === Infinity || x === -Infinity) {
    if (x === 0) return '0';
    throw new RangeError(`formatNumber: x must be finite, got ${x}`);
  }
  const neg = x < 0;
  const a = neg ? -x : x;
  const scale = POW10[precision];
  const s = a * scale;
  // The product is 10^p (exact up to p = 22) times a, rounded once: |s - exact| <= s * 2^-53.
  // Below 2^50 that error is under 1/4, so only a fractional part within it of 1/2 is in doubt.
  if (s < 1125899906842624) {
    let n = Math.floor(s);
    const d = s - n - 0.5;
    const tol = s * 2.3e-16;
    if (d > tol) n += 1;
    else if (d >= -tol) return slowFormat(x, precision);
    if (n === 0) return '0';
    const ip = Math.floor(n / scale);
    let f = n - ip * scale;
    const sign = neg ? '-' : '';
    if (f === 0) return sign + ip;
    let digits = precision;
    while (f % 10 === 0) {
      f /= 10;
      digits--;
    }
    const fs = '' + f;
    return sign + ip + '.' + ZEROS[digits - fs.length] + fs;
  }
  return slowFormat(x, precision);
}

const ZEROS: readonly string[] = Array.from({ length: 23 }, (_, i) => '0'.repeat(i));

/**
 * The decimals of the numbers that are not coordinates, in the TeX writer and every back end:
 * the picture's scale and size, bounding boxes, line widths, dashes, grays, font sizes.
 * `precision` rounds the coordinates; rounding these too would rescale the whole drawing
 * (`28 28 scale` for 1cm at precision 0), crop it, make `0.5pt` lines `1pt` or of width 0, or a
 * 0.8 gray fill white. At least 5 (the default precision), more when `precision` is higher.
 * @internal
 */
export function stylePrecision(precision: number): number {
  return Math.max(precision, 5);
}
