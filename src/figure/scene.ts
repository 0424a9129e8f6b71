/**
 * The Scene: what a Figure draws, resolved for the back ends.
 *
 * All coordinates are in picture units (multiples of `\PSunit`) in the figure's own coordinate
 * system (the one whose box lower-left corner is `figure.origin`); items drawn under another
 * `\llcoords` are translated into it by `resolve()`. y points up, as in the picture.
 * Every back end (canvas, SVG, PostScript, EPS, TikZ) draws a Scene and nothing else, so they
 * agree on geometry to the last printed digit.
 */
import type { LabelLayout } from './label-layout/layout.js';

/**
 * Path verbs, one per entry of `ScenePath.verbs`; each takes `VERB_ARITY[verb]` coords:
 * - `Move` x y; `Line` x y; `Curve` c1x c1y c2x c2y x y; `Close` (none);
 * - `Arc` cx cy r a1 a2: PostScript `arc` (counter-clockwise, degrees; a2 below a1 is raised
 *   by multiples of 360); like PostScript, it draws a line from the current point to the arc's
 *   start when there is a current point, and otherwise starts a subpath there;
 * - `ArcN` cx cy r a1 a2: PostScript `arcn`, the same clockwise (a2 above a1 is lowered by 360s).
 */
export const Verb = { Move: 0, Line: 1, Curve: 2, Close: 3, Arc: 4, ArcN: 5 } as const;
export type Verb = (typeof Verb)[keyof typeof Verb];

/** Number of coordinates each verb consumes. */
export const VERB_ARITY: readonly number[] = [2, 2, 6, 0, 5, 5];

export interface SceneStroke {
  /** Line width in picture units. */
  width: number;
  /** Dash pattern in picture units (PostScript `setdash` array), or null for solid. */
  dash: number[] | null;
  /** The `setdash` offset in picture units (absent means 0). */
  dashOffset?: number;
  /** Gray level, 0 black ... 1 white. */
  gray: number;
}

export interface SceneFill {
  gray: number;
  rule: 'nonzero' | 'evenodd';
}

/** A painted path. Fill (if any) is painted first, then the stroke (if any). */
export interface ScenePath {
  type: 'path';
  verbs: Uint8Array;
  coords: Float64Array;
  fill: SceneFill | null;
  stroke: SceneStroke | null;
  /** The index of the Figure item that made this (the last one, for a combined path). */
  item: number;
  /** What drew it: a curve, an arrowhead, a PS mark (filled circle) or a TeX mark (filled square). */
  role: 'curve' | 'arrowhead' | 'psmark' | 'texmark';
}

/** A text label, positioned as TeX would set it. */
export interface SceneLabel {
  type: 'label';
  x: number;
  y: number;
  /** The TeX material, verbatim. */
  tex: string;
  /** A readable plain-text rendering of it (math symbols as Unicode, commands dropped). */
  text: string;
  /** Where the anchor point lies along the text: its start, middle or end. */
  anchor: 'start' | 'middle' | 'end';
  /** Vertical placement: centred on the point, or baseline through it (`\rotateRTX`). */
  baseline: 'middle' | 'baseline';
  /** Clockwise rotation about the anchor point, in degrees. */
  rotate: number;
  item: number;
  /** The command that placed it (`\LTX` left, `\RTX` right, `\CTX` center, `\TX` zero, `\rotateRTX` rotate). */
  align?: 'left' | 'right' | 'center' | 'zero' | 'rotate';
  /** Its layout (box and glyphs, pt), once `layoutScene` has set it. */
  layout?: LabelLayout;
}

/** PostScript the resolver could not interpret: passed through to PostScript and EPS only. */
export interface SceneRaw {
  type: 'raw';
  code: string;
  /** Translation of the coordinates the code uses into the scene's. */
  dx: number;
  dy: number;
  item: number;
}

export type SceneElement = ScenePath | SceneLabel | SceneRaw;

export interface SceneWarning {
  item: number;
  message: string;
}

export interface Scene {
  /** The picture box: lower-left corner (x, y) and size, in picture units. */
  box: { x: number; y: number; width: number; height: number };
  /** `\PSunit` in PostScript points (bp). */
  unitBp: number;
  elements: SceneElement[];
  warnings: SceneWarning[];
}
