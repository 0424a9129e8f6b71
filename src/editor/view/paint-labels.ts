/**
 * Labels on the canvas: drawn by the label engine (paint-layout.ts) once it has loaded after the
 * first paint; before, each label is its plain text in an italic serif at its point. A run of
 * labels that stays as it was from one frame to the next (while another item is dragged) is
 * drawn once into a layer of its own and that layer is reused: a figure's hundreds of labels
 * are hundreds of glyphs each frame otherwise.
 */
import type { Scene, SceneLabel } from '../../figure/scene.js';
import type { Camera } from '../coords.js';
import type { LabelEngine } from '../labels.js';

export const LABEL_FONT = '"Latin Modern Roman", "CMU Serif", "Computer Modern", "Times New Roman", Times, serif';

/** The plain text of a label at its point: what the canvas shows before the layout is there. */
function paintPlainLabel(ctx: CanvasRenderingContext2D, el: SceneLabel, cam: Camera, em: number): void {
  ctx.font = `italic ${Math.max(1, em * cam.zoom)}px ${LABEL_FONT}`;
  ctx.textAlign = el.anchor === 'start' ? 'left' : el.anchor === 'end' ? 'right' : 'center';
  ctx.textBaseline = el.baseline === 'middle' ? 'middle' : 'alphabetic';
  ctx.fillStyle = '#000';
  ctx.fillText(el.text, 0, 0);
  ctx.textAlign = 'left';
  ctx.textBaseline = 'alphabetic';
}

/**
 * Paints one label: with the label engine once it has loaded, else its plain text. `em` is the
 * label font size (10pt) in scene units. Leaves the context's transform at device pixels.
 */
export function paintLabel(
  ctx: CanvasRenderingContext2D,
  scene: Scene,
  el: SceneLabel,
  cam: Camera,
  dpr: number,
  em: number,
  labels: LabelEngine | null,
): void {
  ctx.setTransform(1, 0, 0, 1, (el.x - cam.x) * cam.zoom * dpr, (cam.y - el.y) * cam.zoom * dpr);
  if (el.rotate) ctx.rotate((el.rotate * Math.PI) / 180); // clockwise on the page and on the screen
  if (labels) labels.paint(ctx, scene, el, cam.zoom * dpr);
  else {
    ctx.scale(dpr, dpr);
    paintPlainLabel(ctx, el, cam, em);
  }
}

/** What a run of labels' pixels depend on: the engine, the view and the label elements themselves. */
type RunKey = readonly unknown[];

interface RunLayer {
  key: RunKey;
  /** The layer holds the run painted for `key` (else the key was only seen once). */
  painted: boolean;
  canvas: OffscreenCanvas | null;
}

const layers = new WeakMap<CanvasRenderingContext2D, Map<number, RunLayer>>();

const sameKey = (a: RunKey, b: RunKey) => a.length === b.length && a.every((v, i) => v === b[i]);

/**
 * Paints the labels `els` (consecutive in the Scene, from element `start`): directly, or from
 * their layer when the same run was seen unchanged in the frame before. `w`, `h` are the
 * canvas's CSS size. Leaves the transform at device pixels.
 */
export function paintLabelRun(
  ctx: CanvasRenderingContext2D,
  scene: Scene,
  els: readonly SceneLabel[],
  start: number,
  cam: Camera,
  w: number,
  h: number,
  dpr: number,
  em: number,
  labels: LabelEngine | null,
): void {
  const paintAll = (c: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D) => {
    for (const el of els)
      if (!labels || labels.visible(scene, el, cam, w, h, em))
        paintLabel(c as CanvasRenderingContext2D, scene, el, cam, dpr, em, labels);
  };
  if (!labels || els.length < 8 || typeof OffscreenCanvas === 'undefined') return paintAll(ctx);
  let runs = layers.get(ctx);
  if (!runs) layers.set(ctx, (runs = new Map()));
  const key: RunKey = [labels, scene.unitBp, cam.x, cam.y, cam.zoom, w, h, dpr, ...els];
  const run = runs.get(start);
  if (!run || !sameKey(run.key, key)) {
    // seen for the first time: painted directly (a pan or zoom changes the key every frame)
    runs.set(start, { key, painted: false, canvas: run?.canvas ?? null });
    return paintAll(ctx);
  }
  const W = Math.round(w * dpr),
    H = Math.round(h * dpr);
  if (!run.painted) {
    if (!run.canvas || run.canvas.width !== W || run.canvas.height !== H) run.canvas = new OffscreenCanvas(W, H);
    const lc = run.canvas.getContext('2d');
    if (!lc) return paintAll(ctx);
    lc.setTransform(1, 0, 0, 1, 0, 0);
    lc.clearRect(0, 0, W, H);
    paintAll(lc);
    run.painted = true;
  }
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(run.canvas!, 0, 0);
}
