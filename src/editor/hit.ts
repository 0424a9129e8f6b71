/**
 * Hit testing in document coordinates: handles (points) and item bodies (paths, labels).
 * Paths are flattened once per Scene (cached) so a click on a 10,000-point curve stays cheap.
 */
import type { Figure } from '../figure/types.js';
import { labelFrame } from '../figure/label-layout/geometry.js';
import { forEachSegment } from '../figure/scene.js';
import type { Scene, SceneArc, SceneLabel, ScenePath, SegmentSink } from '../figure/scene.js';
import { handleCoords } from './items.js';
import type { LabelEngine } from './labels.js';
import type { HandleRef, Selection } from './state.js';

/** Squared distance from (px, py) to the segment (ax, ay)-(bx, by), and the parameter there. */
export function segmentDistance2(
  px: number,
  py: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
): [number, number] {
  const dx = bx - ax,
    dy = by - ay;
  const l2 = dx * dx + dy * dy;
  let t = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const ex = ax + t * dx - px,
    ey = ay + t * dy - py;
  return [ex * ex + ey * ey, t];
}

/** A path flattened into polylines (one per subpath), in scene coordinates. */
export type Flat = Float64Array[];

const CURVE_STEPS = 12;

const DEG = Math.PI / 180;

/**
 * The sink that flattens a path: each subpath a polyline, curves sampled at CURVE_STEPS points,
 * arcs every 10 degrees (at least 4 pieces), a closed subpath ending where it began.
 */
class Flattener implements SegmentSink {
  readonly out: Float64Array[] = [];
  private cur: number[] = [];
  /** The current point and the start of the subpath. */
  private x = 0;
  private y = 0;
  private sx = 0;
  private sy = 0;

  /** Ends the polyline being built (a single point is not one). */
  flush(): void {
    if (this.cur.length >= 4) this.out.push(Float64Array.from(this.cur));
    this.cur = [];
  }

  /** Starts a new polyline at the current point when the last one was ended by a close. */
  private from(): number[] {
    if (this.cur.length === 0) this.cur.push(this.x, this.y);
    return this.cur;
  }

  moveTo(x: number, y: number): void {
    this.flush();
    this.x = this.sx = x;
    this.y = this.sy = y;
    this.cur.push(x, y);
  }

  lineTo(x: number, y: number): void {
    this.from().push(x, y);
    this.x = x;
    this.y = y;
  }

  bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x3: number, y3: number): void {
    const cur = this.from(),
      x0 = this.x,
      y0 = this.y;
    for (let i = 1; i <= CURVE_STEPS; i++) {
      const t = i / CURVE_STEPS,
        u = 1 - t;
      const a = u * u * u,
        b = 3 * u * u * t,
        d = 3 * u * t * t,
        e = t * t * t;
      cur.push(a * x0 + b * x1 + d * x2 + e * x3, a * y0 + b * y1 + d * y2 + e * y3);
    }
    this.x = x3;
    this.y = y3;
  }

  closePath(): void {
    this.cur.push(this.sx, this.sy);
    this.x = this.sx;
    this.y = this.sy;
    this.flush();
  }

  arc(a: SceneArc): void {
    // Without a current point the arc starts the subpath (as PostScript's arc does).
    const cur = a.connected ? this.from() : this.cur;
    if (!a.connected) {
      this.sx = a.x0;
      this.sy = a.y0;
    }
    const n = Math.max(4, Math.ceil(Math.abs(a.sweep) / 10));
    for (let i = 0; i <= n; i++) {
      const t = (a.a1 + (a.sweep * i) / n) * DEG;
      cur.push(a.cx + a.r * Math.cos(t), a.cy + a.r * Math.sin(t));
    }
    this.x = cur[cur.length - 2];
    this.y = cur[cur.length - 1];
  }
}

/** Flattens a ScenePath into polylines. */
export function flattenPath(p: ScenePath): Flat {
  const f = new Flattener();
  forEachSegment(p, f);
  f.flush();
  return f.out;
}

const flatCache = new WeakMap<ScenePath, Flat>();

function flatOf(p: ScenePath): Flat {
  let f = flatCache.get(p);
  if (!f) {
    f = flattenPath(p);
    flatCache.set(p, f);
  }
  return f;
}

function inside(flat: Flat, px: number, py: number): boolean {
  let odd = false;
  for (const poly of flat) {
    const n = poly.length / 2;
    for (let i = 0, j = n - 1; i < n; j = i++) {
      const xi = poly[2 * i],
        yi = poly[2 * i + 1],
        xj = poly[2 * j],
        yj = poly[2 * j + 1];
      if (yi > py !== yj > py && px < ((xj - xi) * (py - yi)) / (yj - yi) + xi) odd = !odd;
    }
  }
  return odd;
}

/** Distance from a point to a scene path, or 0 inside its fill. */
export function pathDistance(p: ScenePath, px: number, py: number): number {
  const flat = flatOf(p);
  let best = Infinity;
  for (const poly of flat) {
    for (let i = 0; i + 3 < poly.length; i += 2) {
      const [d2] = segmentDistance2(px, py, poly[i], poly[i + 1], poly[i + 2], poly[i + 3]);
      if (d2 < best) best = d2;
    }
  }
  if (p.fill && inside(flat, px, py)) return 0;
  return Math.sqrt(best);
}

/** A label's box as its four corners in document units: lower left, lower right, upper right, upper left. */
export type Quad = [number, number][];

/**
 * Where a label is, in document units: with its layout, the box TeX sets it in (for a `\TX`
 * box of width zero, the extent of what it draws), turned with the label; without (before the
 * layout has loaded), a rough box of its plain text for a font of `em` document units.
 */
export function labelQuad(scene: Scene, el: SceneLabel, em: number, labels: LabelEngine | null): Quad {
  if (labels) return labelFrame(el, labels.layout(el), scene.unitBp).extent;
  const w = Math.max(1, el.text.length) * em * 0.55;
  const x0 = el.anchor === 'start' ? el.x : el.anchor === 'middle' ? el.x - w / 2 : el.x - w;
  const y0 = el.y - em * 0.6,
    y1 = el.y + em * 0.6;
  return [
    [x0, y0],
    [x0 + w, y0],
    [x0 + w, y1],
    [x0, y1],
  ];
}

/** Whether (px, py) lies within `tol` of the rectangle `q` (a box, possibly turned). */
export function insideQuad(q: Quad, px: number, py: number, tol: number): boolean {
  const [ox, oy] = q[0];
  const ux = q[1][0] - ox,
    uy = q[1][1] - oy,
    vx = q[3][0] - ox,
    vy = q[3][1] - oy;
  const lu = Math.hypot(ux, uy),
    lv = Math.hypot(vx, vy);
  // the point's coordinates along the box's sides, in document units
  const a = lu > 0 ? ((px - ox) * ux + (py - oy) * uy) / lu : 0;
  const b = lv > 0 ? ((px - ox) * vx + (py - oy) * vy) / lv : 0;
  return a >= -tol && a <= lu + tol && b >= -tol && b <= lv + tol;
}

/**
 * The topmost item whose drawing passes within `tol` of (px, py), or -1. `em` is the label font
 * size in document units, `labels` the label engine (null until it has loaded).
 */
export function hitItem(
  scene: Scene,
  px: number,
  py: number,
  tol: number,
  em: number,
  labels: LabelEngine | null = null,
): number {
  for (let i = scene.elements.length - 1; i >= 0; i--) {
    const el = scene.elements[i];
    if (el.type === 'path') {
      const w = el.stroke ? el.stroke.width / 2 : 0;
      if (pathDistance(el, px, py) <= tol + w) return el.item;
    } else if (el.type === 'label') {
      if (insideQuad(labelQuad(scene, el, em, labels), px, py, tol)) return el.item;
    }
  }
  return -1;
}

/**
 * The handle nearest to (px, py) within `tol`: the handles of selected items win over others,
 * later items over earlier ones.
 */
export function hitHandle(figure: Figure, sel: Selection, px: number, py: number, tol: number): HandleRef | null {
  const order: number[] = [...sel.items];
  for (let i = figure.items.length - 1; i >= 0; i--) if (!sel.items.includes(i)) order.push(i);
  const tol2 = tol * tol;
  for (const i of order) {
    const item = figure.items[i];
    if (!item) continue;
    const { hs, xy } = handleCoords(figure, item);
    let best = -1,
      bestD = tol2;
    for (let k = 0; k < hs.length; k++) {
      const dx = xy[2 * k] - px,
        dy = xy[2 * k + 1] - py;
      const d = dx * dx + dy * dy;
      if (d <= bestD) {
        bestD = d;
        best = k;
      }
    }
    if (best >= 0) return { item: i, h: hs[best] };
  }
  return null;
}

/** All handles inside a document rectangle. */
export function handlesInRect(figure: Figure, x0: number, y0: number, x1: number, y1: number): HandleRef[] {
  const lx = Math.min(x0, x1),
    hx = Math.max(x0, x1),
    ly = Math.min(y0, y1),
    hy = Math.max(y0, y1);
  const out: HandleRef[] = [];
  figure.items.forEach((item, i) => {
    const { hs, xy } = handleCoords(figure, item);
    for (let k = 0; k < hs.length; k++) {
      const x = xy[2 * k],
        y = xy[2 * k + 1];
      if (x >= lx && x <= hx && y >= ly && y <= hy) out.push({ item: i, h: hs[k] });
    }
  });
  return out;
}
