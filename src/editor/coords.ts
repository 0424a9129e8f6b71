/**
 * Screen and document coordinates, kept apart by branded types (as Excalidraw does).
 *
 * Screen points are CSS pixels from the canvas's top-left corner, y down. Document points are
 * picture units (multiples of `\PSunit`) in the figure's coordinate system, y up.
 */

import { tidy } from './rounding.js';

declare const space: unique symbol;
/** A point in CSS pixels of the canvas, y down. */
export type ScreenPoint = { readonly x: number; readonly y: number; readonly [space]: 'screen' };
/** A point in picture units, y up. */
export type DocPoint = { readonly x: number; readonly y: number; readonly [space]: 'doc' };

/** Brands a screen point. */
export const screenPoint = (x: number, y: number): ScreenPoint => ({ x, y }) as ScreenPoint;
/** Brands a document point. */
export const docPoint = (x: number, y: number): DocPoint => ({ x, y }) as DocPoint;

/**
 * The camera: the document point at the screen's top-left corner, and the zoom in CSS pixels
 * per picture unit. screen.x = (doc.x - x) * zoom, screen.y = (y - doc.y) * zoom.
 */
export interface Camera {
  readonly x: number;
  readonly y: number;
  readonly zoom: number;
}

/** Zoom limits, CSS pixels per picture unit. */
export const MIN_ZOOM = 0.05;
export const MAX_ZOOM = 20000;

/** The document point under a screen point. */
export function toDoc(cam: Camera, p: ScreenPoint): DocPoint {
  return docPoint(cam.x + p.x / cam.zoom, cam.y - p.y / cam.zoom);
}

/** The screen point of a document point. */
export function toScreen(cam: Camera, p: DocPoint): ScreenPoint {
  return screenPoint((p.x - cam.x) * cam.zoom, (cam.y - p.y) * cam.zoom);
}

/** Zoom by `factor` keeping the document point under `about` fixed on screen. */
export function zoomAbout(cam: Camera, about: ScreenPoint, factor: number): Camera {
  const zoom = Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, cam.zoom * factor));
  const d = toDoc(cam, about);
  return { zoom, x: d.x - about.x / zoom, y: d.y + about.y / zoom };
}

/** Move the camera so the content follows the pointer by (dx, dy) screen pixels. */
export function panBy(cam: Camera, dx: number, dy: number): Camera {
  return { zoom: cam.zoom, x: cam.x - dx / cam.zoom, y: cam.y + dy / cam.zoom };
}

/** The camera that shows a document rectangle centred in a viewport with a margin in pixels. */
export function fitCamera(
  box: { x: number; y: number; width: number; height: number },
  viewport: { width: number; height: number },
  margin = 40,
): Camera {
  const w = Math.max(box.width, 1e-9),
    h = Math.max(box.height, 1e-9);
  const availW = Math.max(viewport.width - 2 * margin, 10),
    availH = Math.max(viewport.height - 2 * margin, 10);
  const zoom = Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, Math.min(availW / w, availH / h)));
  const cx = box.x + box.width / 2,
    cy = box.y + box.height / 2;
  return { zoom, x: cx - viewport.width / 2 / zoom, y: cy + viewport.height / 2 / zoom };
}

/** Round to the nearest multiple of `step` (step > 0). */
export function snapTo(v: number, step: number): number {
  const r = Math.round(v / step) * step;
  // Keep printed coordinates short: 0.30000000000000004 becomes 0.3.
  return tidy(r);
}

/** A grid step near `bp` big points, on the 1-2-5 scale, in picture units. */
export function defaultGridStep(unitBp: number, bp = 5): number {
  const raw = bp / unitBp;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / p;
  return snapTo((m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p, p / 100);
}
