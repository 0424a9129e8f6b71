/** SVG path data (`d`) of a BezierPath, printed with the library's one number format. */
import type { BezierPath } from './types.js';
import { checkPath } from './path-check.js';
import { POW10, bytesToString, checkPrecision, slowFormat, writeNumber } from './decimal.js';

/**
 * Options of `pathData()`.
 * @example const options: PathDataOptions = { precision: 2 }; pathData(spline([0, 0, 1, 1, 2, 0]), options)
 */
export interface PathDataOptions {
  /**
   * Decimals of the coordinates, an integer from 0 to 20; default 3 (a thousandth of a pixel).
   * Numbers are correctly rounded from the exact double (ties away from zero), with trailing
   * zeros dropped, no exponent and no `-0`, as every pspictures writer prints them.
   */
  precision?: number;
}

/** Bytes a number can take on the fast path (sign, 16 integer digits, point, 20 decimals), and a separator. */
const NUMBER_ROOM = 40;
/** The output buffer kept from one call to the next, up to this size (bytes). */
const KEEP = 1 << 20;
let scratch: Uint8Array<ArrayBuffer> = new Uint8Array(1 << 12);

/**
 * The SVG path data of a path: `M x0 y0`, then `C c1x c1y c2x c2y x y` for each segment, and
 * `Z` when it is closed; numbers separated by a space, the letters by nothing (`M0 1C1.262 ...`).
 * For an SVG `<path d>`, d3's `attr('d', ...)` or `new Path2D(d)`. The string is built in one
 * byte buffer and decoded once, so 10^5 points print several times faster than d3-path builds
 * the same path (docs/performance.md).
 *
 * @throws TypeError for a `path` that is not a BezierPath; RangeError for a `data` that does not
 *   hold 2 + 6m numbers, a coordinate that is NaN or infinite, or a precision outside 0 to 20
 * @example
 * pathData(spline([0, 0, 1, 1, 2, 0]), { precision: 2 }) // 'M0 0C0.33 0.5 0.67 1 1 1C1.33 1 1.67 0.5 2 0'
 * pathData(spline([1, 0, 0, 1, -1, 0, 0, -1], { kind: 'closed' })) // 'M1 0C1 0.5 0.5 1 0 1C-0.5 1 ... 1 0Z'
 */
export function pathData(path: BezierPath, options?: PathDataOptions): string {
  checkPath(path);
  const precision = options?.precision ?? 3;
  checkPrecision(precision, 'pathData: precision');
  const d = path.data;
  const scale = POW10[precision];
  const inverse = 1 / scale;
  // room for numbers of four integer digits: one allocation for most paths, no copies
  const estimate = d.length * (precision + 7) + NUMBER_ROOM;
  let buf = estimate <= scratch.length ? scratch : new Uint8Array(estimate);
  let len = 0;
  for (let k = 0; k < d.length; k++) {
    if (len + NUMBER_ROOM > buf.length) buf = grow(buf, len, NUMBER_ROOM);
    if (k === 0)
      buf[len++] = 77; // M
    else if (k % 6 === 2)
      buf[len++] = 67; // C, before each segment's first control point
    else buf[len++] = 32;
    const x = d[k];
    const end = writeNumber(buf, len, x, scale, inverse, precision);
    if (end >= 0) len = end;
    else {
      // the exact path: a near-tie, a large magnitude, or no number at all
      if (!Number.isFinite(x)) throw new RangeError(`pathData: path.data[${k}] must be finite, got ${x}`);
      const s = slowFormat(x, precision);
      if (len + s.length > buf.length) buf = grow(buf, len, s.length);
      for (let i = 0; i < s.length; i++) buf[len++] = s.charCodeAt(i);
    }
  }
  if (path.closed) {
    if (len + 1 > buf.length) buf = grow(buf, len, 1);
    buf[len++] = 90; // Z
  }
  if (buf.length <= KEEP) scratch = buf;
  return bytesToString(buf, len, true);
}

/** A buffer with room for `need` more bytes after the first `len` of `buf`, which it holds. */
function grow(buf: Uint8Array, len: number, need: number): Uint8Array<ArrayBuffer> {
  let size = buf.length * 2;
  while (size < len + need) size *= 2;
  const next = new Uint8Array(size);
  next.set(buf.subarray(0, len));
  return next;
}
