/**
 * The zoom as the user reads it: 100% draws the picture at the size it prints, one inch of
 * paper on 96 CSS pixels (the CSS inch), so the per cent is the camera's pixels per picture unit
 * over `\PSunit` in CSS pixels (unitBp bp = unitBp * 96/72 px).
 */
import type { Scene } from '../figure/scene.js';

/** CSS pixels per picture unit at 100%. */
export const actualZoom = (scene: Pick<Scene, 'unitBp'>): number => (scene.unitBp * 96) / 72;

/** The zoom in per cent. */
export const zoomPercent = (zoom: number, scene: Pick<Scene, 'unitBp'>): number => (100 * zoom) / actualZoom(scene);

/** The per cent as the zoom control shows it: whole numbers, one decimal below 10%. */
export function formatPercent(p: number): string {
  const shown = p < 9.95 ? Math.round(p * 10) / 10 : Math.round(p);
  return `${shown}%`;
}
