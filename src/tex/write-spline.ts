/**
 * Splines the macros cannot compute (chordal, centripetal, parabolic, or more points than the
 * package holds), written as the computed Bezier curve inside the comment block of block.ts.
 */
import { formatNumber } from '../figure/number.js';
import type { SplineItem } from '../figure/types.js';
import { spline } from '../spline/index.js';
import { BLOCK_END, BLOCK_GUIDES, BLOCK_POINTS, BLOCK_START } from './block.js';
import { pushList } from './write-lines.js';

/** @internal */
export function pushPrecomputed(out: string[], item: SplineItem, precision: number, wrap: number): void {
  const { kind, parameterization, points, guides } = item;
  out.push(`${BLOCK_START} kind=${kind} parameterization=${parameterization}`);
  pushList(out, BLOCK_POINTS + ' ', points, '', precision, Math.max(wrap, BLOCK_POINTS.length + 30), BLOCK_POINTS + ' ');
  if (guides) pushList(out, BLOCK_GUIDES + ' ', guides, '', precision, 200);
  const coords = kind === 'directed' && guides
    ? [guides[0], guides[1], ...points, guides[2], guides[3]]
    : points;
  const path = spline(coords, { kind, parameterization });
  const d = path.data;
  const f = (x: number) => formatNumber(x, precision);
  // one segment a line; the code is built as one string (a rope V8 flattens once)
  let code = `\\newpath\\PS{${f(d[0])} ${f(d[1])} ${item.style.connect ? 'lineto' : 'moveto'}`;
  for (let k = 2; k + 6 <= d.length; k += 6) {
    code += '\n' + f(d[k]) + ' ' + f(d[k + 1]) + ' ' + f(d[k + 2]) + ' ' + f(d[k + 3]) + ' ' + f(d[k + 4]) + ' ' + f(d[k + 5]) + ' curveto';
  }
  out.push(code + (path.closed ? ' closepath}\\stroke' : '}\\stroke'));
  if (item.style.marks !== 'none') {
    // the marks \dspline would set: every point of its list, the guides included
    pushList(out, item.style.marks === 'ps' ? '\\PSmark{' : '\\TeXmark{', coords, '}', precision, wrap);
  }
  out.push(BLOCK_END);
}
