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

/** Bytes a number takes on the fast path (sign, 10 integer digits, point, 20 decimals), with its separator. */
const NUMBER_ROOM = 34;
/**
 * The bytes written before they are turned into text: a small buffer, reused, stays in the
 * processor's cache, and V8 makes small one-byte strings and joins them (as a rope) fast.
 */
const CHUNK = 1 << 14;
const scratch = new Uint8Array(CHUNK);

/**
 * The SVG path data of a path: `M x0 y0`, then `C c1x c1y c2x c2y x y` for each segment, and
 * `Z` when it is closed; numbers separated by a space, the letters by nothing (`M0 1C1.262 ...`).
 * For an SVG `<path d>`, d3's `attr('d', ...)` or `new Path2D(d)`. The digits are written into a
 * small reused byte buffer, turned into text 16 KB at a time, as the SVG back end writes them:
 * no string per number.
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
  const buf = scratch;
  let text = '';
  let len = 0;
  for (let k = 0; k < d.length;) {
    // M x0 y0, then C and six numbers a segment, after one check for room
    if (len + 6 * NUMBER_ROOM > CHUNK) {
      text += bytesToString(buf, len, true);
      len = 0;
    }
    buf[len++] = k === 0 ? 77 : 67; // M, C
    for (const last = k === 0 ? 2 : k + 6; k < last; k++) {
      const x = d[k];
      const end = writeNumber(buf, len, x, scale, inverse, precision);
      if (end >= 0) len = end;
      else {
        // the exact path: a near-tie, a large magnitude, or no number at all
        if (!Number.isFinite(x)) throw new RangeError(`pathData: path.data[${k}] must be finite, got ${x}`);
        text += bytesToString(buf, len, true) + slowFormat(x, precision);
        len = 0;
      }
      buf[len++] = 32;
    }
    len--; // no space before the next letter
  }
  text += bytesToString(buf, len, true);
  return path.closed ? text + 'Z' : text;
}
