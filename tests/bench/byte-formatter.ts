/**
 * The benchmarks' single-buffer byte formatter (issue 14's baseline): a path's numbers printed
 * with the writers' own `writeNumber` straight into a byte buffer the caller keeps, with no
 * scene, no sink object and no checks, as svgPathData prints them (`M x y C ...`) or as
 * PostScript lines (`... curveto`).
 */
import { POW10, slowFormat, writeNumber } from '../../src/spline/decimal.js';

const CURVETO = [...' curveto\n'].map((c) => c.charCodeAt(0));

/** The most a segment takes: 6 numbers of at most 48 bytes and ` curveto\n`. */
const SEGMENT_ROOM = 6 * 48 + 16;

/**
 * Prints `data` (x0 y0, then 6 numbers a Bezier segment) at 5 decimals into `buf` and returns
 * the length. Without `sink`, `buf` must hold the whole text (24 bytes a number do); with one,
 * `buf` is handed to it each time the next segment might not fit, and filled again from its
 * start (the rest is handed over at the end, and 0 returned).
 */
export function formatPath(
  data: Float64Array,
  buf: Uint8Array,
  ps: boolean,
  sink?: (chunk: Uint8Array) => void,
): number {
  const scale = POW10[5];
  const inverse = 1 / scale;
  let len = 0;
  for (let k = 0; k < data.length;) {
    if (sink && len + SEGMENT_ROOM > buf.length) {
      sink(buf.subarray(0, len));
      len = 0;
    }
    if (!ps) buf[len++] = k === 0 ? 77 : 67;
    for (const last = k === 0 ? 2 : k + 6; k < last; k++) {
      const end = writeNumber(buf, len, data[k], scale, inverse, 5);
      if (end >= 0) len = end;
      else for (const c of slowFormat(data[k], 5)) buf[len++] = c.charCodeAt(0);
      buf[len++] = 32;
    }
    len--;
    if (ps) for (const c of CURVETO) buf[len++] = c; // (moveto's line is as long: the same work)
  }
  if (!sink) return len;
  if (len > 0) sink(buf.subarray(0, len));
  return 0;
}

/** A buffer that holds `data`'s whole text. */
export const wholeBuffer = (data: Float64Array) => new Uint8Array(data.length * 24 + 64);
