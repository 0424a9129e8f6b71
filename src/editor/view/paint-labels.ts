/**
 * Labels on the canvas: drawn by the label engine (paint-layout.ts, and label-layers.ts for the
 * layers of a figure's many labels) once it has loaded after the first paint; before, each
 * label is its plain text in an italic serif at its point.
 */
import type { Scene, SceneLabel } from '../../figure/scene.js';
import type { Camera } from '../coords.js';
import type { LabelEngine, LabelView } from '../label-types.js';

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

/**
 * Paints the labels `els` (consecutive in the Scene, from element `start`) as `view` shows them:
 * with the label engine's runs and layers once it has loaded (label-layers.ts), else each as
 * its plain text. Leaves the transform at device pixels.
 */
export function paintLabelRun(
  ctx: CanvasRenderingContext2D,
  scene: Scene,
  els: readonly SceneLabel[],
  start: number,
  view: LabelView,
  labels: LabelEngine | null,
): void {
  if (labels) return labels.paintRun(ctx, scene, els, start, view);
  for (const el of els) paintLabel(ctx, scene, el, view.cam, view.dpr, view.em, null);
}
