/**
 * Numbers as every writer prints them (TeX, PostScript, SVG, TikZ): rounded to `precision`
 * decimals (correctly, from the exact value of the double, ties away from zero), trailing zeros
 * and a trailing dot dropped, never exponent notation (TeX cannot read it), never `-0`.
 *
 * @example formatNumber(1.2619047, 5) === '1.2619'; formatNumber(-0.000001, 3) === '0'
 */
export function formatNumber(x: number, precision = 5): string {
  if (!Number.isFinite(x)) throw new RangeError(`formatNumber: x must be finite, got ${x}`);
  if (!Number.isInteger(precision) || precision < 0 || precision > 20) {
    throw new RangeError(`formatNumber: precision must be an integer from 0 to 20, got ${precision}`);
  }
  // toFixed falls back to exponent notation from 1e21; such doubles are integers.
  let s = Math.abs(x) >= 1e21 ? BigInt(x).toString() : x.toFixed(precision);
  if (s.indexOf('.') >= 0) {
    let end = s.length;
    while (s.charCodeAt(end - 1) === 48 /* 0 */) end--;
    if (s.charCodeAt(end - 1) === 46 /* . */) end--;
    s = s.slice(0, end);
  }
  return s === '-0' ? '0' : s;
}
