/**
 * The overlay layer: what is not the figure. The selection outline, the control polygon and
 * curvature comb of selected curves, handles (squares for points, diamonds for a directed
 * spline's guides, the hovered one enlarged), the guide lines, drafts and the marquee.
 */
import type { Figure } from '../../figure/types.js';
import { forEachSegment } from '../../figure/scene.js';
import type { Scene, SceneArc, ScenePath, SegmentSink } from '../../figure/scene.js';
import type { Camera } from '../coords.js';
import { GUIDE0, GUIDE1, handleCoords, handlePos, itemOffset } from '../items.js';
import { tracePath } from '../../spline/index.js';
import { draftPath, splinePath } from '../lib.js';
import type { UiState } from '../state.js';
import type { ToolOverlay } from '../tools/tool.js';
import { combTeeth } from './comb.js';
import { labelQuad } from '../hit.js';
import type { LabelEngine } from '../labels.js';
import { sceneTransform } from './paint-figure.js';
import { traceScenePath } from './trace.js';
import { paintSnapMarker } from './paint-snap.js';

export interface OverlayColors {
  accent: string;
  accentSoft: string;
  control: string;
  comb: string;
}

export const OVERLAY_COLORS: OverlayColors = {
  accent: '#2563eb',
  accentSoft: 'rgba(37,99,235,0.35)',
  control: 'rgba(37,99,235,0.45)',
  comb: 'rgba(220,80,40,0.55)',
};

const pathsByItem = new WeakMap<Scene, Map<number, ScenePath[]>>();

/** The Scene's paths grouped by the item that drew them (cached per Scene). */
export function itemPaths(scene: Scene): Map<number, ScenePath[]> {
  let m = pathsByItem.get(scene);
  if (m) return m;
  m = new Map();
  for (const el of scene.elements) {
    if (el.type !== 'path') continue;
    let list = m.get(el.item);
    if (!list) m.set(el.item, (list = []));
    list.push(el);
  }
  pathsByItem.set(scene, m);
  return m;
}

/**
 * For an item with more points than can be told apart on screen (more than one per 6 pixels
 * of the viewport's perimeter-ish size), only the points near the selected ones get handles and
 * control lines: a test on point numbers, or null when every point is shown.
 */
function denseWindow(
  figure: Figure,
  i: number,
  handles: readonly { item: number; h: number }[],
  w: number,
  h: number,
  _zoom: number,
): ((h: number) => boolean) | null {
  const it = figure.items[i];
  if (!it || !('points' in it)) return null;
  const n = it.points.length / 2;
  if (n <= Math.max(200, (w + h) / 6)) return null;
  const mine = handles.filter((x) => x.item === i).map((x) => x.h);
  return (hn: number) => hn < 0 || mine.some((m) => Math.abs(m - hn) <= 3);
}

/** The selected handles of item `i` and their neighbours (three each side), with positions. */
function nearHandles(
  figure: Figure,
  i: number,
  handles: readonly { item: number; h: number }[],
): { hs: number[]; xy: number[] } {
  const it = figure.items[i];
  const [ox, oy] = itemOffset(figure, it);
  const n = 'points' in it ? it.points.length / 2 : 0;
  const want = new Set<number>();
  for (const s of handles) {
    if (s.item !== i) continue;
    if (s.h < 0) {
      want.add(s.h);
      continue;
    }
    for (let k = Math.max(0, s.h - 3); k <= Math.min(n - 1, s.h + 3); k++) want.add(k);
  }
  if (it.type === 'spline' && it.kind === 'directed' && it.guides) {
    want.add(GUIDE0);
    want.add(GUIDE1);
  }
  const hs = [...want];
  const xy: number[] = [];
  for (const hn of hs) {
    const [x, y] = handlePos(it, hn);
    xy.push(x - ox, y - oy);
  }
  return { hs, xy };
}

/**
 * The sink that draws the control polygon of a path's Bezier segments: a -> z, w -> b for each
 * (segment s joins points s, s+1), only near the selected points of a dense curve.
 */
class ControlTracer implements SegmentSink {
  private x = 0;
  private y = 0;
  private seg = 0;
  constructor(
    private readonly ctx: CanvasRenderingContext2D,
    private readonly near: ((h: number) => boolean) | null,
  ) {}
  moveTo(x: number, y: number): void {
    this.x = x;
    this.y = y;
  }
  lineTo(x: number, y: number): void {
    this.moveTo(x, y);
  }
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void {
    const near = this.near,
      ctx = this.ctx;
    if (!near || near(this.seg) || near(this.seg + 1)) {
      ctx.moveTo(this.x, this.y);
      ctx.lineTo(c1x, c1y);
      ctx.moveTo(c2x, c2y);
      ctx.lineTo(x, y);
    }
    this.seg++;
    this.moveTo(x, y);
  }
  bezierCurves(c: Float64Array, from: number, to: number): void {
    for (let k = from; k < to; k += 6) this.bezierCurveTo(c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4], c[k + 5]);
  }
  arc(a: SceneArc): void {
    this.moveTo(a.x1, a.y1);
  }
  closePath(): void {}
}

export function paintOverlay(
  ctx: CanvasRenderingContext2D,
  figure: Figure,
  scene: Scene,
  ui: UiState,
  tool: ToolOverlay | null,
  w: number,
  h: number,
  dpr: number,
  col: OverlayColors,
  em = 0.35,
  dragging = false,
  labels: LabelEngine | null = null,
): void {
  const cam: Camera = ui.camera;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, w * dpr, h * dpr);
  const px = 1 / cam.zoom; // one CSS pixel in scene units
  const sel = ui.selection;
  const items = new Set(sel.items);
  for (const hnd of sel.handles) items.add(hnd.item);
  const byItem = itemPaths(scene);
  sceneTransform(ctx, cam, dpr);

  // Selected items: an accent outline over their curves.
  ctx.lineJoin = 'bevel';
  for (const i of items) {
    const paths = byItem.get(i);
    if (!paths) continue;
    const it = figure.items[i];
    const near = denseWindow(figure, i, sel.handles, w, h, cam.zoom);
    // The outline of a dense curve is left out while it is dragged: a wide translucent stroke
    // of thousands of segments is the costliest thing on the overlay, and the curve shows itself.
    if (!(near && dragging)) {
      ctx.beginPath();
      for (const p of paths) if (p.role === 'curve') traceScenePath(p, ctx, px / dpr);
      ctx.strokeStyle = col.accentSoft;
      ctx.lineWidth = 3 * px;
      ctx.stroke();
    }
    if (ui.showControlPolygon && it && it.type === 'spline') {
      ctx.beginPath();
      for (const p of paths) if (p.role === 'curve') forEachSegment(p, new ControlTracer(ctx, near));
      ctx.strokeStyle = col.control;
      ctx.lineWidth = px;
      ctx.stroke();
    }
    if (ui.showComb && it && it.type === 'spline') {
      ctx.beginPath();
      const [ox, oy] = itemOffset(figure, it);
      const teeth = combTeeth(
        splinePath(it),
        Math.max(1, Math.min(8, Math.floor(8000 / it.points.length))),
        40 * px,
        ox,
        oy,
      );
      for (let k = 0; k < teeth.length; k += 4) {
        ctx.moveTo(teeth[k], teeth[k + 1]);
        ctx.lineTo(teeth[k + 2], teeth[k + 3]);
      }
      ctx.strokeStyle = col.comb;
      ctx.lineWidth = px;
      ctx.stroke();
    }
    // A directed spline's guides: dashed lines from the end points out to a_0 and a_{n+1}.
    if (it && it.type === 'spline' && it.kind === 'directed' && it.guides) {
      const [ox, oy] = itemOffset(figure, it);
      const p = it.points,
        n = p.length / 2,
        g = it.guides;
      ctx.beginPath();
      ctx.moveTo(p[0] - ox, p[1] - oy);
      ctx.lineTo(g[0] - ox, g[1] - oy);
      ctx.moveTo(p[2 * n - 2] - ox, p[2 * n - 1] - oy);
      ctx.lineTo(g[2] - ox, g[3] - oy);
      ctx.setLineDash([4 * px, 3 * px]);
      ctx.strokeStyle = col.accent;
      ctx.lineWidth = px;
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }

  // Selected labels: a dashed outline 2 px outside their box.
  for (const el of scene.elements) {
    if (el.type !== 'label' || !items.has(el.item)) continue;
    const q = labelQuad(scene, el, em, labels);
    const ux = q[1][0] - q[0][0],
      uy = q[1][1] - q[0][1],
      vx = q[3][0] - q[0][0],
      vy = q[3][1] - q[0][1];
    const lu = Math.hypot(ux, uy) || 1,
      lv = Math.hypot(vx, vy) || 1;
    const pu = (2 * px) / lu,
      pv = (2 * px) / lv;
    ctx.beginPath();
    for (const [i, [a, b]] of [
      [0, [-pu, -pv]],
      [1, [pu, -pv]],
      [2, [pu, pv]],
      [3, [-pu, pv]],
    ] as const) {
      const x = q[i][0] + a * ux + b * vx,
        y = q[i][1] + a * uy + b * vy;
      if (i === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
    ctx.closePath();
    ctx.setLineDash([3 * px, 2 * px]);
    ctx.strokeStyle = col.accent;
    ctx.lineWidth = px;
    ctx.stroke();
    ctx.setLineDash([]);
  }

  // Handles of the selected items (culled to the viewport, one path for all).
  const x0 = cam.x - 10 * px,
    x1 = cam.x + (w + 10) * px,
    y1 = cam.y + 10 * px,
    y0 = cam.y - (h + 10) * px;
  const selected = new Set(sel.handles.map((hh) => `${hh.item}:${hh.h}`));
  const plain = new Path2D(),
    chosen = new Path2D(),
    guides = new Path2D();
  for (const i of items) {
    const it = figure.items[i];
    if (!it) continue;
    const near = denseWindow(figure, i, sel.handles, w, h, cam.zoom);
    // A dense curve shows only the handles near its selected points: no need to list them all.
    const { hs, xy } = near ? nearHandles(figure, i, sel.handles) : handleCoords(figure, it);
    const r = 3.5 * px;
    for (let k = 0; k < hs.length; k++) {
      const x = xy[2 * k],
        y = xy[2 * k + 1];
      if (x < x0 || x > x1 || y < y0 || y > y1) continue;
      const hnum = hs[k];
      if (hnum === GUIDE0 || hnum === GUIDE1) {
        const d = 5 * px;
        guides.moveTo(x, y + d);
        guides.lineTo(x + d, y);
        guides.lineTo(x, y - d);
        guides.lineTo(x - d, y);
        guides.closePath();
        if (selected.has(`${i}:${hnum}`)) chosen.rect(x - r, y - r, 2 * r, 2 * r);
        continue;
      }
      (selected.has(`${i}:${hnum}`) ? chosen : plain).rect(x - r, y - r, 2 * r, 2 * r);
    }
  }
  ctx.lineWidth = 1.25 * px;
  ctx.fillStyle = '#fff';
  ctx.strokeStyle = col.accent;
  ctx.fill(plain);
  ctx.stroke(plain);
  ctx.fill(guides);
  ctx.stroke(guides);
  ctx.fillStyle = col.accent;
  ctx.fill(chosen);
  ctx.stroke(chosen);

  // The hovered handle, of any item.
  if (ui.hover) {
    const it = figure.items[ui.hover.item];
    if (it) {
      const { hs, xy } = handleCoords(figure, it);
      const k = hs.indexOf(ui.hover.h);
      if (k >= 0) {
        ctx.beginPath();
        ctx.arc(xy[2 * k], xy[2 * k + 1], 6 * px, 0, 2 * Math.PI);
        ctx.strokeStyle = col.accent;
        ctx.lineWidth = 1.5 * px;
        ctx.stroke();
      }
    }
  }

  if (tool?.draft) paintDraft(ctx, tool.draft, px, col);
  if (tool?.marquee) {
    const [a, b, c, d] = tool.marquee;
    ctx.fillStyle = 'rgba(37,99,235,0.08)';
    ctx.fillRect(Math.min(a, c), Math.min(b, d), Math.abs(c - a), Math.abs(d - b));
    ctx.strokeStyle = col.accent;
    ctx.lineWidth = px;
    ctx.strokeRect(Math.min(a, c), Math.min(b, d), Math.abs(c - a), Math.abs(d - b));
  }
  paintSnapMarker(ctx, ui.snapTarget, cam, dpr);
}

function paintDraft(
  ctx: CanvasRenderingContext2D,
  d: NonNullable<ToolOverlay['draft']>,
  px: number,
  col: OverlayColors,
): void {
  const pts = d.cursor ? [...d.points, d.cursor[0], d.cursor[1]] : d.points;
  ctx.beginPath();
  if (d.type === 'spline' && pts.length >= 6) {
    tracePath(draftPath(pts, d.closed), ctx);
  } else if (d.type !== 'marks') {
    ctx.moveTo(pts[0], pts[1]);
    for (let k = 2; k + 1 < pts.length; k += 2) ctx.lineTo(pts[k], pts[k + 1]);
    if (d.closed) ctx.closePath();
  }
  ctx.strokeStyle = '#000';
  ctx.lineWidth = 1.25 * px;
  ctx.stroke();
  if (d.cursor && d.points.length >= 2) {
    ctx.beginPath();
    ctx.moveTo(d.points[d.points.length - 2], d.points[d.points.length - 1]);
    ctx.lineTo(d.cursor[0], d.cursor[1]);
    ctx.setLineDash([3 * px, 3 * px]);
    ctx.strokeStyle = col.accent;
    ctx.lineWidth = px;
    ctx.stroke();
    ctx.setLineDash([]);
  }
  const p = new Path2D();
  for (let k = 0; k + 1 < d.points.length; k += 2)
    p.rect(d.points[k] - 3 * px, d.points[k + 1] - 3 * px, 6 * px, 6 * px);
  ctx.fillStyle = '#fff';
  ctx.strokeStyle = col.accent;
  ctx.fill(p);
  ctx.stroke(p);
}
