/**
 * The bounds of what a Scene draws: TeX does not clip a picture to its box, so curves that
 * overshoot their points, wide lines, arrowheads, marks and labels can reach past it, and the
 * exported SVG viewBox and EPS %%BoundingBox must cover them.
 *
 * A stroked path covers its geometry widened by half the line width (which holds the butt caps
 * and bevelled joins) plus, at each sharp join, the miter tip: at a corner where the path turns
 * by the angle between its incoming direction d1 and outgoing d2, PostScript's miter reaches
 * w/2 / sin(theta/2) from the corner along (d1 - d2), theta being the angle between -d1 and d2,
 * unless that ratio passes the miter limit (10, the default of PostScript, SVG and our exports),
 * where the join is bevelled. Curves count by their exact extrema (not their control points),
 * arcs by their end points and the quadrant points they sweep; labels by `labelExtent`.
 * Raw PostScript draws where it likes and is not counted.
 */
import { pathBounds } from '../spline/bezier-bounds.js';
import { Verb } from './scene.js';
import type { Scene, ScenePath } from './scene.js';
import { labelExtent } from './label-extent.js';

/** A box by its corners, in picture units. */
export interface Bounds {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** The miter limit every back end uses (PostScript's default). */
export const MITER_LIMIT = 10;

const DEG = Math.PI / 180;

/**
 * The box around everything a Scene draws (paths with their strokes, labels by their estimated
 * extent), or null when it draws nothing but raw PostScript.
 *
 * @example drawnBounds(resolve(figure))  // { x0: -0.01, y0: -1.02, x1: 7.21, y1: 1.02 }
 */
export function drawnBounds(scene: Scene): Bounds | null {
  const b: Bounds = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
  for (const e of scene.elements) {
    if (e.type === 'path') addPath(e, b);
    else if (e.type === 'label') union(b, labelExtent(e, scene));
  }
  return b.x0 <= b.x1 ? b : null;
}

/** The picture box of a Scene as Bounds. */
export function boxBounds(scene: Scene): Bounds {
  const { x, y, width, height } = scene.box;
  return { x0: x, y0: y, x1: x + width, y1: y + height };
}

/** How far the drawing reaches past each side of the picture box (0 where it stays inside). */
export function overhang(scene: Scene): { left: number; bottom: number; right: number; top: number } {
  const d = drawnBounds(scene);
  const box = boxBounds(scene);
  if (!d) return { left: 0, bottom: 0, right: 0, top: 0 };
  return {
    left: Math.max(0, box.x0 - d.x0),
    bottom: Math.max(0, box.y0 - d.y0),
    right: Math.max(0, d.x1 - box.x1),
    top: Math.max(0, d.y1 - box.y1),
  };
}

/** The picture box and everything drawn, together (what an unclipped export shows). */
export function exportBounds(scene: Scene, clip = false): Bounds {
  const box = boxBounds(scene);
  const d = clip ? null : drawnBounds(scene);
  if (d) union(box, d);
  return box;
}

function union(b: Bounds, o: Bounds): void {
  if (o.x0 < b.x0) b.x0 = o.x0;
  if (o.y0 < b.y0) b.y0 = o.y0;
  if (o.x1 > b.x1) b.x1 = o.x1;
  if (o.y1 > b.y1) b.y1 = o.y1;
}

function addPoint(b: Bounds, x: number, y: number, r: number): void {
  if (x - r < b.x0) b.x0 = x - r;
  if (x + r > b.x1) b.x1 = x + r;
  if (y - r < b.y0) b.y0 = y - r;
  if (y + r > b.y1) b.y1 = y + r;
}

/** One path's geometry, widened by half its stroke, with its miter tips. */
function addPath(p: ScenePath, b: Bounds): void {
  const { verbs, coords: c } = p;
  const half = p.stroke ? p.stroke.width / 2 : 0;
  const stroked = half > 0;
  // current point, subpath start, the direction arriving at the current point, the direction
  // leaving the subpath's start (for the join a closepath makes there)
  let cx = NaN,
    cy = NaN,
    sx = NaN,
    sy = NaN;
  let inX = 0,
    inY = 0,
    firstX = 0,
    firstY = 0;
  let k = 0;
  const join = (x: number, y: number, ox: number, oy: number) => {
    if (stroked && (inX !== 0 || inY !== 0)) miter(b, x, y, inX, inY, ox, oy, half);
    if (firstX === 0 && firstY === 0) {
      firstX = ox;
      firstY = oy;
    }
  };
  const lineTo = (x: number, y: number) => {
    const dx = x - cx,
      dy = y - cy;
    if (dx === 0 && dy === 0) return;
    join(cx, cy, dx, dy);
    inX = dx;
    inY = dy;
    cx = x;
    cy = y;
    addPoint(b, x, y, half);
  };
  const scratch = new Float64Array(8);
  const curve = { closed: false, data: scratch };
  for (let i = 0; i < verbs.length; i++) {
    switch (verbs[i]) {
      case Verb.Move:
        cx = sx = c[k];
        cy = sy = c[k + 1];
        inX = inY = firstX = firstY = 0;
        addPoint(b, cx, cy, half);
        k += 2;
        break;
      case Verb.Line:
        lineTo(c[k], c[k + 1]);
        k += 2;
        break;
      case Verb.Curve: {
        scratch[0] = cx;
        scratch[1] = cy;
        for (let j = 0; j < 6; j++) scratch[2 + j] = c[k + j];
        const r = pathBounds(curve);
        addPoint(b, r.minX, r.minY, half);
        addPoint(b, r.maxX, r.maxY, half);
        const [ax, ay] = firstNonZero(
          c[k] - cx,
          c[k + 1] - cy,
          c[k + 2] - cx,
          c[k + 3] - cy,
          c[k + 4] - cx,
          c[k + 5] - cy,
        );
        const x = c[k + 4],
          y = c[k + 5];
        const [ex, ey] = firstNonZero(x - c[k + 2], y - c[k + 3], x - c[k], y - c[k + 1], x - cx, y - cy);
        if (ax !== 0 || ay !== 0) {
          join(cx, cy, ax, ay);
          inX = ex;
          inY = ey;
        }
        cx = x;
        cy = y;
        k += 6;
        break;
      }
      case Verb.Close:
        if (cx === cx) {
          lineTo(sx, sy);
          join(sx, sy, firstX, firstY);
          inX = inY = firstX = firstY = 0;
        }
        break;
      case Verb.Arc:
      case Verb.ArcN: {
        const [ox, oy, r, a1, a2] = [c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4]];
        const ccw = verbs[i] === Verb.Arc;
        const sweep = arcSweep(a1, a2, !ccw);
        const x0 = ox + r * Math.cos(a1 * DEG),
          y0 = oy + r * Math.sin(a1 * DEG);
        // a line from the current point to the arc's start, or a new subpath there
        if (cx === cx) lineTo(x0, y0);
        else {
          cx = sx = x0;
          cy = sy = y0;
          inX = inY = firstX = firstY = 0;
        }
        addPoint(b, x0, y0, half);
        const end = a1 + sweep;
        addPoint(b, ox + r * Math.cos(end * DEG), oy + r * Math.sin(end * DEG), half);
        // the quadrant points (multiples of 90 degrees) the sweep passes
        const lo = Math.min(a1, end),
          hi = Math.max(a1, end);
        for (let q = Math.ceil(lo / 90) * 90; q <= hi && q < lo + 360; q += 90)
          addPoint(b, ox + r * Math.cos(q * DEG), oy + r * Math.sin(q * DEG), half);
        if (r > 0 && sweep !== 0) {
          const s = ccw ? 1 : -1;
          join(x0, y0, -Math.sin(a1 * DEG) * s, Math.cos(a1 * DEG) * s);
          inX = -Math.sin(end * DEG) * s;
          inY = Math.cos(end * DEG) * s;
        }
        cx = ox + r * Math.cos(end * DEG);
        cy = oy + r * Math.sin(end * DEG);
        k += 5;
        break;
      }
    }
  }
}

/** The miter tip at a corner (x, y) from direction d1 to d2, if the join is mitered. */
function miter(b: Bounds, x: number, y: number, ax: number, ay: number, bx: number, by: number, half: number): void {
  const la = Math.hypot(ax, ay),
    lb = Math.hypot(bx, by);
  const ux = ax / la,
    uy = ay / la,
    vx = bx / lb,
    vy = by / lb;
  // theta is the angle between -u and v: cos theta = -(u . v)
  const sinHalf = Math.sqrt(Math.max(0, (1 + (ux * vx + uy * vy)) / 2));
  if (sinHalf === 0 || 1 / sinHalf > MITER_LIMIT) return; // bevelled (or a reversal)
  const dx = ux - vx,
    dy = uy - vy;
  const d = Math.hypot(dx, dy);
  if (d < 1e-12) return; // straight on: no corner
  const reach = half / sinHalf;
  addPoint(b, x + (reach * dx) / d, y + (reach * dy) / d, 0);
}

function firstNonZero(...d: number[]): [number, number] {
  for (let i = 0; i < d.length; i += 2) if (d[i] !== 0 || d[i + 1] !== 0) return [d[i], d[i + 1]];
  return [0, 0];
}

/** The sweep of PostScript `arc` (ccw, >= 0) or `arcn` (cw, <= 0) from a1 to a2, in degrees. */
export function arcSweep(a1: number, a2: number, clockwise: boolean): number {
  let end = a2;
  if (!clockwise && end < a1) end += 360 * Math.ceil((a1 - end) / 360);
  else if (clockwise && end > a1) end -= 360 * Math.ceil((end - a1) / 360);
  return end - a1;
}
