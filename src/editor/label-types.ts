/**
 * What the editor needs of the labels once their layout has loaded: each label's layout and a
 * painter (label-engine.ts builds it; labels.ts loads it after the first paint).
 */
import type { LabelLayout } from '../figure/label-layout/layout.js';
import type { Scene, SceneLabel } from '../figure/scene.js';
import type { Camera } from './coords.js';

/** A label's layout (box, glyphs and rules, pt). */
export type LabelLayoutOf = (l: SceneLabel) => LabelLayout;

/** Where labels are painted: the camera, the canvas's CSS size, device pixels to a CSS pixel, and the label font size in scene units. */
export interface LabelView {
  cam: Camera;
  w: number;
  h: number;
  dpr: number;
  em: number;
}

/** The labels' layout and their painter, once loaded. */
export interface LabelEngine {
  layout: LabelLayoutOf;
  /** Paints a label; the context's transform has the label's point at the origin (device pixels), `px` device pixels per scene unit. */
  paint(ctx: CanvasRenderingContext2D, scene: Scene, el: SceneLabel, px: number): void;
  /**
   * Paints the labels `els` (consecutive in the Scene, from element `start`) as `view` shows
   * them; leaves the transform at device pixels.
   */
  paintRun(
    ctx: CanvasRenderingContext2D,
    scene: Scene,
    els: readonly SceneLabel[],
    start: number,
    view: LabelView,
  ): void;
  /** Whether the layout comes from the faces measured in the page (else the built-in table). */
  measured: boolean;
}
