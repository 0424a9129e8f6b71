/**
 * Splines the macros cannot compute (chordal, centripetal, parabolic, or more points than the
 * package holds), written as the computed Bezier curve inside the comment block of block.ts.
 */
import type { SplineItem } from '../figure/types.js';
import { spline } from '../spline/index.js';
import { BLOCK_END, BLOCK_GUIDES, BLOCK_POINTS, BLOCK_START } from './block.js';
import { pushList } from './write-lines.js';
import { TextBuffer } from '../figure/text-buffer.js';

/** @internal */
export function pushPrecomputed(out: string[], item: SplineItem, precision: number, wrap: number): void {
  const { kind, parameterization, points, guides } = item;
  out.push(`${BLOCK_START} kind=${kind} parameterization=${parameterization}`);
  pushList(
    out,
    BLOCK_POINTS + ' ',
    points,
    '',
    precision,
    Math.max(wrap, BLOCK_POINTS.length + 30),
    BLOCK_POINTS + ' ',
  );
  if (guides) pushList(out, BLOCK_GUIDES + ' ', guides, '', precision, 200);
  const coords = kind === 'directed' && guides ? [guides[0], guides[1], ...points, guides[2], guides[3]] : points;
  const path = spline(coords, { kind, parameterization });
  const d = path.data;
  // one segment a line, printed into bytes (a 10^5-point spline is 6 * 10^5 numbers)
  const b = new TextBuffer(precision);
  b.ascii('\\newpath\\PS{').num(d[0], 32).num(d[1]);
  b.ascii(item.style.connect ? ' lineto' : ' moveto');
  for (let k = 2; k + 6 <= d.length; k += 6) {
    b.char(10);
    for (let m = 0; m < 6; m++) b.num(d[k + m], 32);
    b.ascii('curveto');
  }
  b.ascii(path.closed ? ' closepath}\\stroke' : '}\\stroke');
  out.push(b.toString());
  if (item.style.marks !== 'none') {
    // the marks \dspline would set: every point of its list, the guides included
    pushList(out, item.style.marks === 'ps' ? '\\PSmark{' : '\\TeXmark{', coords, '}', precision, wrap);
  }
  out.push(BLOCK_END);
}
