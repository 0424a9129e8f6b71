/**
 * How the editor rounds numbers: the coordinates it makes (a snapped or placed point, a sum of
 * moves) and the numbers it shows. Writers and back ends have their own precision option; this
 * is only the editor's.
 */
import { formatNumber } from '../figure/number.js';

/**
 * Decimals a point keeps when the pointer places it off the grid (Alt, or snapping off), and a
 * radius or angle a tool makes: 4, a micrometre at 1cm units, short in the TeX.
 */
export const PLACED_DECIMALS = 4;

/** Decimals the inspector's fields and the points table show. */
export const SHOWN_DECIMALS = 6;

/** `v` rounded to `decimals` decimals (as `toFixed` rounds), never -0. */
export function roundTo(v: number, decimals: number): number {
  return Number(v.toFixed(decimals)) + 0;
}

/** A coordinate the pointer placed: `PLACED_DECIMALS` decimals. */
export function placed(v: number): number {
  return roundTo(v, PLACED_DECIMALS);
}

/** Drops the floating-point dust of a sum or a product (0.866 + -0.666 is 0.20000000000000007). */
export function tidy(v: number): number {
  return roundTo(v, 10);
}

/** The pointer's coordinate readout: always 3 decimals, so its width stays put as the pointer moves. */
export function readout(v: number): string {
  return Math.abs(v) < 1e-9 ? '0' : v.toFixed(3);
}

/** A number as the editor shows it: at most `decimals` decimals, no trailing zeros, no -0, no exponent. */
export function showNumber(v: number, decimals = SHOWN_DECIMALS): string {
  return Number.isFinite(v) ? formatNumber(v, decimals) : String(v);
}
