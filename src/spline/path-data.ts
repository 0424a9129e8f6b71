/** SVG path data (`d`) of a BezierPath, printed with the library's one number format. */
import type { BezierPath } from './types.js';
import { checkPath } from './path-check.js';
import { POW10, TEXT_CHUNK, bytesToString, checkPrecision, slowFormat, writeNumber } from './decimal.js';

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
 * The byte buffer, reused from call to call: 16 KB at first, grown four times at a time (as a
 * TextBuffer grows) up to TEXT_CHUNK, the most bytes turned into one string, by a path whose text
 * needs more; so a long text is made of few large strings, and only a program that printed a
 * long path keeps the largest buffer.
 */
let scratch = new Uint8Array(1 << 14);

/** The buffer for `bytes` more bytes of text: the one there is, or one four times as large (at most TEXT_CHUNK). */
function bufferFor(bytes: number): Uint8Array {
  if (bytes > scratch.length && scratch.length < TEXT_CHUNK)
    scratch = new Uint8Array(Math.min(TEXT_CHUNK, 4 * scratch.length));
  return scratch;
}

/**
 * The SVG path data of a path: `M x0 y0`, then `C c1x c1y c2x c2y x y` for each segment, and
 * `Z` when it is closed; numbers separated by a space, the letters by nothing (`M0 1C1.262 ...`).
 * For an SVG `<path d>`, d3's `attr('d', ...)` or `new Path2D(d)`. The digits are written into a
 * reused byte buffer and turned into text up to 1 MB at a time, as the SVG back end writes them:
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
  let buf = bufferFor(d.length * (precision + 4));
  let text = '';
  let len = 0;
  for (let k = 0; k < d.length;) {
    // M x0 y0, then C and six numbers a segment, after one check for room
    if (len + 6 * NUMBER_ROOM > buf.length) {
      text += bytesToString(buf, len, true);
      len = 0;
      buf = bufferFor(2 * buf.length);
    }
    buf[len++] = k === 0 ? 77 : 67; // M, C
    for (const last = k === 0 ? 2 : k + 6; k < last; k++) {
      const x = d[k];
      const end = writeNumber(buf, len, x, scale, inverse, precision);
      if (end >= 0) len = end;
      else {
        // the exact path: a near-tie, a large magnitude, or no number at all
        if (!Number.isFinite(x)) throw new RangeError(`pathData: path.data[${k}] must be finite, got ${x}`);
        const s = slowFormat(x, precision); // up to 330 characters (1e308 printed in full)
        if (len + s.length + 6 * NUMBER_ROOM > buf.length) {
          text += bytesToString(buf, len, true);
          len = 0;
        }
        for (let i = 0; i < s.length; i++) buf[len++] = s.charCodeAt(i);
      }
      buf[len++] = 32;
    }
    len--; // no space before the next letter
  }
  text += bytesToString(buf, len, true);
  return path.closed ? text + 'Z' : text;
}
