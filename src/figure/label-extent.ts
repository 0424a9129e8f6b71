/**
 * Where a label's text lies, as the SVG and EPS exports set it: in a 10pt Times-like font, its
 * point at the start, middle or end of the text, centred vertically (or on the baseline for
 * `\rotateRTX`), turned by its rotation. The text's width is estimated from its characters,
 * since no font is at hand here: `labelExtent` is the one function the exported bounds (the SVG
 * viewBox, the EPS %%BoundingBox, `check`'s warning) ask, so a real TeX-like layout can replace it.
 */
import { labelFontSize } from './scene.js';
import type { SceneLabel } from './scene.js';

/**
 * Where a label's baseline starts, before rotation, relative to its point: text centred
 * vertically (the package's `\LTX`, `\RTX`, `\CTX`, `\TX`) has its baseline 0.3 em below the
 * point, about the middle of a lowercase-and-capitals line.
 */
export function labelBaselineShift(label: Pick<SceneLabel, 'baseline'>, fontSize: number): number {
  return label.baseline === 'middle' ? -0.3 * fontSize : 0;
}

/** The fraction of the text's width that lies before the anchor point. */
export function anchorFraction(anchor: SceneLabel['anchor']): number {
  return anchor === 'start' ? 0 : anchor === 'middle' ? 0.5 : 1;
}

/** Heights above and below the baseline, in em: a Times-like font's ascenders and descenders. */
const ASCENT = 0.75;
const DESCENT = 0.25;

/**
 * The estimated width of a text in em, a little more than Times-Roman sets it: narrow letters
 * and punctuation 0.33, wide letters (m, w, M, W) 0.9, capitals 0.72, other letters and digits
 * 0.5, a space 0.25, anything else (Greek, symbols) 0.65.
 */
export function estimateTextWidth(text: string): number {
  let w = 0;
  for (const ch of text) {
    if (ch === ' ') w += 0.25;
    else if (/[fijlrtI.,;:!|'`()[\]]/.test(ch)) w += 0.33;
    else if (/[mwMW]/.test(ch)) w += 0.9;
    else if (/[A-Z]/.test(ch)) w += 0.72;
    else if (/[a-z0-9]/.test(ch)) w += 0.5;
    else w += 0.65;
  }
  return w;
}

/**
 * The box a label's text covers, in picture units (a Scene's coordinates): the estimated text
 * box placed at the label's point by its anchor and baseline, turned by its rotation (clockwise,
 * as `\rotateRTX` turns), as the axis-aligned box of the turned corners.
 *
 * @example labelExtent(label, scene)  // { x0, y0, x1, y1 }
 */
export function labelExtent(
  label: Pick<SceneLabel, 'x' | 'y' | 'text' | 'anchor' | 'baseline' | 'rotate'>,
  scene: { unitBp: number },
): { x0: number; y0: number; x1: number; y1: number } {
  const em = labelFontSize(scene);
  const w = estimateTextWidth(label.text) * em;
  const left = -anchorFraction(label.anchor) * w;
  const base = labelBaselineShift(label, em);
  const corners = [
    [left, base - DESCENT * em],
    [left + w, base - DESCENT * em],
    [left + w, base + ASCENT * em],
    [left, base + ASCENT * em],
  ];
  const a = (-label.rotate * Math.PI) / 180; // clockwise on the page is negative in y-up coordinates
  const cos = Math.cos(a),
    sin = Math.sin(a);
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  for (const [u, v] of corners) {
    const x = label.x + u * cos - v * sin;
    const y = label.y + u * sin + v * cos;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  return { x0, y0, x1, y1 };
}
