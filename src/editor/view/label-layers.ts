/**
 * The label engine's runs of labels on the canvas. A run (labels consecutive in the Scene) is
 * painted directly the first time; seen again with the same labels, zoom and canvas it is
 * painted once into a layer of its own, the view and a margin around it, and the layer is
 * reused: copied as it is while another item is dragged (the view still), copied shifted while
 * the view pans by whole device pixels, until the pan leaves the margin (a pan by fractions of a
 * pixel paints directly: a copy there would blur). A figure's hundreds of labels are hundreds of
 * glyphs each frame otherwise. A run painted directly paints only the labels the view shows.
 */
import type { Scene, SceneLabel } from '../../figure/scene.js';
import type { Camera } from '../coords.js';
import type { LabelEngine, LabelView } from '../label-types.js';
import { paintLabel } from './paint-labels.js';
import { layoutOnCanvas } from './paint-layout.js';

/** What a run of labels' pixels depend on, but for a pan: the engine, the zoom, the canvas and the label elements themselves. */
type RunKey = readonly unknown[];

interface RunLayer {
  key: RunKey;
  /** The camera the layer was painted with (or the run seen with, before it was painted). */
  cam: Camera;
  /** The layer holds the run painted for `key` at `cam` (else the key was only seen once). */
  painted: boolean;
  canvas: OffscreenCanvas | null;
  /** The layer's margin around the view, device pixels. */
  margin: number;
}

const layers = new WeakMap<CanvasRenderingContext2D, Map<number, RunLayer>>();

const sameKey = (a: RunKey, b: RunKey) => a.length === b.length && a.every((v, i) => v === b[i]);

/** Whether `v` is a whole number of device pixels (a pan by the mouse is; a layer copied at a fraction would blur). */
const whole = (v: number) => Math.abs(v - Math.round(v)) < 1e-6;

/**
 * Paints the labels `els` (consecutive in the Scene, from element `start`) with `engine` as
 * `view` shows them: directly, or from their layer. Leaves the transform at device pixels.
 */
export function paintRun(
  engine: LabelEngine,
  ctx: CanvasRenderingContext2D,
  scene: Scene,
  els: readonly SceneLabel[],
  start: number,
  view: LabelView,
): void {
  const { cam, w, h, dpr, em } = view;
  /** The run through camera `c` onto a canvas of CSS size `cw` x `ch`: the labels it shows. */
  const paintAll = (
    c: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D,
    at: Camera,
    cw: number,
    ch: number,
  ) => {
    for (const el of els)
      if (layoutOnCanvas(scene, el, engine.layout(el), at, cw, ch, em))
        paintLabel(c as CanvasRenderingContext2D, scene, el, at, dpr, em, engine);
  };
  if (els.length < 8 || typeof OffscreenCanvas === 'undefined') return paintAll(ctx, cam, w, h);
  let runs = layers.get(ctx);
  if (!runs) layers.set(ctx, (runs = new Map()));
  const key: RunKey = [engine, scene.unitBp, cam.zoom, w, h, dpr, ...els];
  const W = Math.round(w * dpr),
    H = Math.round(h * dpr);
  const run = runs.get(start);
  if (!run || !sameKey(run.key, key)) {
    // seen for the first time: painted directly (a zoom changes the key every frame)
    runs.set(start, { key, cam, painted: false, canvas: run?.canvas ?? null, margin: 0 });
    return paintAll(ctx, cam, w, h);
  }
  // the same run at the same zoom: the view may have moved by (dx, dy) device pixels since the layer
  const k = cam.zoom * dpr;
  let dx = (cam.x - run.cam.x) * k,
    dy = (run.cam.y - cam.y) * k;
  if (!whole(dx) || !whole(dy)) {
    // a pan by a fraction of a pixel (a trackpad, a finger): painted directly, as a run seen anew
    Object.assign(run, { cam, painted: false });
    return paintAll(ctx, cam, w, h);
  }
  const m = run.margin;
  if (!run.painted || Math.abs(dx) > m || Math.abs(dy) > m) {
    // the layer: the view and a quarter of its shorter side around it, at this camera
    const margin = Math.round(Math.min(W, H) / 4);
    const LW = W + 2 * margin,
      LH = H + 2 * margin;
    if (!run.canvas || run.canvas.width !== LW || run.canvas.height !== LH) run.canvas = new OffscreenCanvas(LW, LH);
    const lc = run.canvas.getContext('2d');
    if (!lc) return paintAll(ctx, cam, w, h);
    lc.setTransform(1, 0, 0, 1, 0, 0);
    lc.clearRect(0, 0, LW, LH);
    paintAll(lc, { x: cam.x - margin / k, y: cam.y + margin / k, zoom: cam.zoom }, LW / dpr, LH / dpr);
    Object.assign(run, { cam, painted: true, margin });
    dx = dy = 0;
  }
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(run.canvas!, -run.margin - Math.round(dx), -run.margin - Math.round(dy));
}
