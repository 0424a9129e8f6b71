/**
 * The figure layer: the surround, the white paper, the grid, the picture box and the Scene,
 * black on white as it will print (dark mode changes only the surround).
 */
import { forEachSegment } from '../../figure/scene.js';
import type { Scene, SceneArc, SceneLabel, SegmentSink } from '../../figure/scene.js';
import type { Camera } from '../coords.js';
import type { GridState } from '../state.js';
import type { LabelEngine } from '../labels.js';
import { paintLabelRun } from './paint-labels.js';
import { traceScenePath } from './trace.js';
import { isHeavyPath } from './heavy-paths.js';

export interface Palette {
  surround: string;
  paper: string;
  grid: string;
  gridMajor: string;
  box: string;
}

export const LIGHT: Palette = {
  surround: '#eceef1',
  paper: '#ffffff',
  grid: 'rgba(40,60,90,0.07)',
  gridMajor: 'rgba(40,60,90,0.16)',
  box: '#8a93a3',
};
export const DARK: Palette = {
  surround: '#26282c',
  paper: '#ffffff',
  grid: 'rgba(40,60,90,0.09)',
  gridMajor: 'rgba(40,60,90,0.2)',
  box: '#8a93a3',
};

/** Marks filled as one path at most (a run of marks of one gray is filled in such pieces). */
const MARK_RUN = 256;

const boundsCache = new WeakMap<Scene, Bounds>();

interface Bounds {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** The sink that widens a box by every point of a path (a curve by its control points, an arc by its circle). */
class BoundsSink implements SegmentSink {
  constructor(private readonly b: Bounds) {}
  moveTo(x: number, y: number): void {
    const b = this.b;
    if (x < b.x0) b.x0 = x;
    if (x > b.x1) b.x1 = x;
    if (y < b.y0) b.y0 = y;
    if (y > b.y1) b.y1 = y;
  }
  lineTo(x: number, y: number): void {
    this.moveTo(x, y);
  }
  bezierCurveTo(c1x: number, c1y: number, c2x: number, c2y: number, x: number, y: number): void {
    this.moveTo(c1x, c1y);
    this.moveTo(c2x, c2y);
    this.moveTo(x, y);
  }
  bezierCurves(c: Float64Array, from: number, to: number): void {
    for (let k = from; k < to; k += 6) this.bezierCurveTo(c[k], c[k + 1], c[k + 2], c[k + 3], c[k + 4], c[k + 5]);
  }
  arc(a: SceneArc): void {
    this.moveTo(a.cx - a.r, a.cy - a.r);
    this.moveTo(a.cx + a.r, a.cy + a.r);
  }
  closePath(): void {}
}

/** The box and everything drawn, in scene coordinates (cached per Scene). */
export function sceneBounds(scene: Scene): Bounds {
  let b = boundsCache.get(scene);
  if (b) return b;
  const bx = scene.box;
  b = { x0: bx.x, y0: bx.y, x1: bx.x + bx.width, y1: bx.y + bx.height };
  const sink = new BoundsSink(b);
  for (const el of scene.elements) {
    if (el.type === 'path') forEachSegment(el, sink);
    else if (el.type === 'label') sink.moveTo(el.x, el.y);
  }
  boundsCache.set(scene, b);
  return b;
}

/** Grid lines every `step`, major lines every few steps, skipped when they would be too dense. */
function paintGrid(
  ctx: CanvasRenderingContext2D,
  cam: Camera,
  w: number,
  h: number,
  grid: GridState,
  pal: Palette,
  dpr: number,
): void {
  let step = grid.step;
  while (step * cam.zoom < 8) step *= 5;
  const m = Math.round(grid.step / Math.pow(10, Math.floor(Math.log10(grid.step))));
  const majorEvery = m === 5 ? 2 : m === 2 ? 5 : 10;
  const x0 = cam.x,
    x1 = cam.x + w / cam.zoom,
    y1 = cam.y,
    y0 = cam.y - h / cam.zoom;
  for (const major of [false, true]) {
    ctx.beginPath();
    const s = major ? grid.step * majorEvery : step;
    if (s * cam.zoom < 8) continue;
    for (let i = Math.ceil(x0 / s); i * s <= x1; i++) {
      const X = Math.round((i * s - cam.x) * cam.zoom * dpr) + 0.5;
      ctx.moveTo(X, 0);
      ctx.lineTo(X, h * dpr);
    }
    for (let i = Math.ceil(y0 / s); i * s <= y1; i++) {
      const Y = Math.round((cam.y - i * s) * cam.zoom * dpr) + 0.5;
      ctx.moveTo(0, Y);
      ctx.lineTo(w * dpr, Y);
    }
    ctx.strokeStyle = major ? pal.gridMajor : pal.grid;
    ctx.lineWidth = 1;
    ctx.stroke();
  }
}

/** Sets the transform that maps scene coordinates to device pixels. */
export function sceneTransform(ctx: CanvasRenderingContext2D, cam: Camera, dpr: number): void {
  const z = cam.zoom * dpr;
  ctx.setTransform(z, 0, 0, -z, -cam.x * z, cam.y * z);
}

/** What the background shows: the Scene's box and bounds seen through the camera, the canvas size, grid and colours. */
export interface BackgroundView {
  scene: Scene;
  cam: Camera;
  /** The canvas in CSS pixels, and device pixels per CSS pixel. */
  w: number;
  h: number;
  dpr: number;
  grid: GridState;
  pal: Palette;
}

/**
 * Paints the background layer: surround, paper, grid and the picture box. It changes only with
 * the view (camera, grid, box), so a drag never repaints it.
 */
export function paintBackground(ctx: CanvasRenderingContext2D, view: BackgroundView): void {
  const { scene, cam, w, h, dpr, grid, pal } = view;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = pal.surround;
  ctx.fillRect(0, 0, w * dpr, h * dpr);
  const b = sceneBounds(scene);
  const pad = 12 / cam.zoom;
  const z = cam.zoom * dpr;
  const X = (b.x0 - pad - cam.x) * z,
    Y = (cam.y - b.y1 - pad) * z;
  const W = (b.x1 - b.x0 + 2 * pad) * z,
    H = (b.y1 - b.y0 + 2 * pad) * z;
  // A soft edge drawn as two translucent rectangles (a blurred shadow is slow in software raster).
  ctx.fillStyle = 'rgba(0,0,0,0.06)';
  ctx.fillRect(X - dpr, Y, W + 2 * dpr, H + 2 * dpr);
  ctx.fillStyle = 'rgba(0,0,0,0.05)';
  ctx.fillRect(X, Y + dpr, W, H + 2 * dpr);
  ctx.fillStyle = pal.paper;
  ctx.fillRect(X, Y, W, H);
  if (grid.show) paintGrid(ctx, cam, w, h, grid, pal, dpr);
  // The picture box: a thin dashed line on the paper, where \PSpicture's box sits in the text.
  sceneTransform(ctx, cam, dpr);
  const box = scene.box;
  ctx.lineWidth = 1 / cam.zoom;
  ctx.setLineDash([4 / cam.zoom, 3 / cam.zoom]);
  ctx.strokeStyle = pal.box;
  ctx.strokeRect(box.x, box.y, box.width, box.height);
  ctx.setLineDash([]);
}

/** What the background depends on: repaint it when this changes. */
export function backgroundKey({ scene, cam, w, h, dpr, grid, pal }: BackgroundView): string {
  const b = sceneBounds(scene),
    x = scene.box;
  return `${cam.x},${cam.y},${cam.zoom},${w},${h},${dpr},${grid.show},${grid.step},${pal.surround},${b.x0},${b.y0},${b.x1},${b.y1},${x.x},${x.y},${x.width},${x.height}`;
}

/**
 * Paints the figure layer (transparent, over the background): the Scene, black on white as it
 * will print. `w`, `h` are CSS pixels; the canvas is `w * dpr` by `h * dpr`; `em` is the label
 * font size in scene units; `labels` the label engine (null until it has loaded).
 */
export function paintFigure(
  ctx: CanvasRenderingContext2D,
  scene: Scene,
  cam: Camera,
  w: number,
  h: number,
  dpr: number,
  em: number,
  labels: LabelEngine | null = null,
): void {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, w * dpr, h * dpr);
  sceneTransform(ctx, cam, dpr);
  const devicePixel = 1 / (cam.zoom * dpr);
  ctx.lineCap = 'butt';
  ctx.lineJoin = 'miter';
  const els = scene.elements;
  for (let i = 0; i < els.length; i++) {
    const el = els[i];
    if (el.type === 'path' && (el.role === 'psmark' || el.role === 'texmark') && el.fill && !el.stroke) {
      // Runs of marks of one gray are filled as one path: a 10,000-point curve with marks.
      const gray = el.fill.gray;
      ctx.beginPath();
      let j = i;
      // (in runs of at most MARK_RUN: Chromium's closePath costs the length of the path so far)
      for (; j < els.length && j - i < MARK_RUN; j++) {
        const m = els[j];
        if (
          m.type !== 'path' ||
          (m.role !== 'psmark' && m.role !== 'texmark') ||
          !m.fill ||
          m.stroke ||
          m.fill.gray !== gray
        )
          break;
        traceScenePath(m, ctx);
        ctx.closePath();
      }
      i = j - 1;
      const g = Math.round(gray * 255);
      ctx.fillStyle = `rgb(${g},${g},${g})`;
      ctx.fill('nonzero');
      continue;
    }
    if (el.type === 'path') {
      ctx.beginPath();
      traceScenePath(el, ctx, devicePixel);
      // a path that would take seconds to rasterize is drawn as a hairline outline (heavy-paths.ts)
      const heavy = isHeavyPath(el, cam.zoom * dpr, (w + h) * dpr);
      if (el.fill && !heavy) {
        const g = Math.round(el.fill.gray * 255);
        ctx.fillStyle = `rgb(${g},${g},${g})`;
        ctx.fill(el.fill.rule);
      }
      const stroke = el.stroke ?? (heavy && el.fill ? { gray: el.fill.gray, width: 0, dash: null } : null);
      if (stroke) {
        const g = Math.round(stroke.gray * 255);
        ctx.strokeStyle = `rgb(${g},${g},${g})`;
        // Never thinner than a device pixel, so hairlines stay visible when zoomed out.
        ctx.lineWidth = heavy ? devicePixel : Math.max(stroke.width, 0.75 / (cam.zoom * dpr));
        ctx.setLineDash(stroke.dash ?? []);
        ctx.lineDashOffset = el.stroke?.dashOffset ?? 0;
        ctx.stroke();
      }
    } else if (el.type === 'label') {
      // the run of labels from here, painted (or taken from its layer) in one go
      let j = i;
      while (j < els.length && els[j].type === 'label') j++;
      paintLabelRun(ctx, scene, els.slice(i, j) as SceneLabel[], i, { cam, w, h, dpr, em }, labels);
      i = j - 1;
      sceneTransform(ctx, cam, dpr);
    }
  }
  ctx.setLineDash([]);
}
