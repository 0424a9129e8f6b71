/** Reading the writer's comment block for a precomputed spline (see block.ts). */
import { MAX_COORDINATE } from '../figure/validate.js';
import { BLOCK_END, BLOCK_GUIDES, BLOCK_POINTS, BLOCK_START, readBlockHeader, readCommentNumbers } from './block.js';
import type { BareItem, Picture } from './reader-state.js';

/** What reading a block needs: the source around it, and the picture. */
export interface BlockContext {
  readonly src: string;
  readonly n: number;
  readonly pic: Picture | null;
  error(message: string, at: number): void;
  warn(message: string, at: number): void;
  addItem(bare: BareItem): void;
  skipSpaces(i: number): number;
  indexFrom(needle: string, from: number): number;
}

/**
 * Reads the `%pspictures-...` comment starting at `i` (its line ends at `end`). Returns the
 * offset after the block, or -1 when the comment is to be skipped as a plain comment (and, for
 * a broken block, the code inside read as ordinary TeX, so the drawing is not lost).
 */
export function readBlock(r: BlockContext, i: number, end: number): number {
  const s = r.src;
  const pic = r.pic!;
  if (s.startsWith(BLOCK_GUIDES, i)) {
    const g: number[] = [];
    if (readCommentNumbers(s, i + BLOCK_GUIDES.length, end, g) && g.length === 4 && inRange(g)) {
      pic.pendingGuides = [g[0], g[1], g[2], g[3]];
    } else {
      r.warn(`${BLOCK_GUIDES} needs 4 numbers (x0 y0 x1 y1); ignored`, i);
    }
    return end + 1;
  }
  if (!s.startsWith(BLOCK_START, i)) return -1;
  const header = readBlockHeader(s.slice(i + BLOCK_START.length, end));
  if (typeof header === 'string') {
    r.error(`${BLOCK_START}: ${header}; the code that follows is read instead`, i);
    return -1;
  }
  const points: number[] = [];
  let guides: number[] | null = null;
  let p = end + 1;
  let ok = true;
  for (;;) {
    const q = r.skipSpaces(p);
    const isPoints = s.startsWith(BLOCK_POINTS, q);
    const isGuides = !isPoints && s.startsWith(BLOCK_GUIDES, q);
    if (!isPoints && !isGuides) break;
    let e = s.indexOf('\n', q);
    if (e < 0) e = r.n;
    if (isPoints) ok = readCommentNumbers(s, q + BLOCK_POINTS.length, e, points) && ok;
    else ok = readCommentNumbers(s, q + BLOCK_GUIDES.length, e, (guides = [])) && ok;
    p = e + 1;
  }
  const close = r.indexFrom(BLOCK_END, p);
  const endPicture = close < 0 ? -1 : firstFound(r.indexFrom('\\endPSpicture', p), r.indexFrom('\\end{PSpicture}', p));
  let fault = '';
  if (!ok) fault = 'a malformed number in its comments';
  else if (close < 0 || (endPicture >= 0 && endPicture < close))
    fault = `no ${BLOCK_END} before the end of the picture`;
  else if (points.length % 2 !== 0) fault = `an odd number of coordinates (${points.length})`;
  else if (points.length < (header.kind === 'directed' ? 4 : 6)) fault = `too few points (${points.length / 2})`;
  else if (guides && guides.length !== 4) fault = `${BLOCK_GUIDES} with ${guides.length} numbers instead of 4`;
  else if (!guides && header.kind === 'directed') fault = `a directed spline without ${BLOCK_GUIDES}`;
  else if (!inRange(points) || (guides && !inRange(guides))) fault = `a coordinate beyond 2^15 - 1 = ${MAX_COORDINATE}`;
  if (fault) {
    r.error(`${BLOCK_START} block with ${fault}; the code inside is read instead`, i);
    return -1;
  }
  const item: BareItem = { type: 'spline', kind: header.kind, parameterization: header.parameterization, points };
  if (guides) item.guides = [guides[0], guides[1], guides[2], guides[3]];
  r.addItem(item);
  const e = s.indexOf('\n', close);
  return e < 0 ? r.n : e + 1;
}

function firstFound(a: number, b: number): number {
  return a < 0 ? b : b < 0 ? a : Math.min(a, b);
}

function inRange(a: number[]): boolean {
  for (const v of a) if (!(Math.abs(v) <= MAX_COORDINATE)) return false;
  return true;
}
