/**
 * Sizes and font parameters: LaTeX's size commands in a 10pt document (size10.clo: the font
 * size and its \baselineskip), the math sizes that go with each (fontmath.ltx's
 * \DeclareMathSizes: text, script, scriptscript), and TeX's math font parameters (sigma of the
 * symbol font at its nearest design size, xi of the extension font) in pt at a given size.
 */
import { SIGMA, TEXT_PARAMS, XI } from './metrics-data.js';
import { glue, type GlueNode } from './boxes.js';
import { designOf, type FaceId } from './metrics.js';

/** The size of normal text, pt: a 10pt document, as the labels of a paper are set. */
export const NORMAL_SIZE = 10;

/** `\tiny` ... `\Huge`: font size and baselineskip in pt. */
export const SIZE_COMMANDS: Readonly<Record<string, readonly [number, number]>> = {
  tiny: [5, 6],
  scriptsize: [7, 8],
  footnotesize: [8, 9.5],
  small: [9, 11],
  normalsize: [10, 12],
  large: [12, 14],
  Large: [14.4, 18],
  LARGE: [17.28, 22],
  huge: [20.74, 25],
  Huge: [24.88, 30],
};

/** Script and scriptscript size for a text size (LaTeX's math sizes). */
export function scriptSizes(size: number): [number, number] {
  if (size <= 5) return [5, 5];
  if (size <= 7) return [5, 5];
  if (size <= 8) return [6, 5];
  if (size <= 9) return [6, 5];
  if (size <= 10) return [7, 5];
  if (size <= 12) return [8, 6];
  if (size <= 14.4) return [10, 7];
  if (size <= 17.28) return [12, 10];
  if (size <= 20.74) return [14.4, 12];
  return [20.74, 14.4];
}

/** The baselineskip of a font size: LaTeX's for its own sizes, 1.2 times the size otherwise. */
export function baselineSkip(size: number): number {
  for (const [s, b] of Object.values(SIZE_COMMANDS)) if (Math.abs(s - size) < 0.01) return b;
  return 1.2 * size;
}

/**
 * The interword glue of a text face at a size, pt; after a character of space factor `sf`
 * (TeX's rules: the stretch grows and the shrink shrinks by sf / 1000, and from 2000 on the
 * extra space is added), or the plain glue (`\ `, `~` in math) when `sf` is absent.
 */
export function interwordGlue(face: FaceId, size: number, sf?: number): GlueNode {
  const p = TEXT_PARAMS[face === 'math' ? 'rm' : face];
  const space = (p[0] / 1000) * size,
    stretch = (p[1] / 1000) * size,
    shrink = (p[2] / 1000) * size;
  if (sf === undefined) return glue(space, stretch, 0, shrink, 0);
  return glue(space + (sf >= 2000 ? (p[5] / 1000) * size : 0), (stretch * sf) / 1000, 0, (shrink * 1000) / sf, 0);
}

/** The quad (em) of a text face at a size, pt. */
export function emOf(face: FaceId, size: number): number {
  return (TEXT_PARAMS[face === 'math' ? 'rm' : face][4] / 1000) * size;
}

/** x-height and quad (em) of a text face at a size, pt. */
export function exEm(face: FaceId, size: number): { ex: number; em: number } {
  const p = TEXT_PARAMS[face === 'math' ? 'rm' : face];
  return { ex: (p[3] / 1000) * size, em: (p[4] / 1000) * size };
}

/** sigma_n (1..22) of the math symbol font at `size`, pt (from the 10, 7 or 5 pt design nearest the size). */
export function sigma(n: number, size: number): number {
  const row = SIGMA[designOf(size)];
  return (row[n - 1] / 1000) * size;
}

/** xi_n (8..13) of the math extension font at `size`, pt. */
export function xi(n: number, size: number): number {
  return (XI[n - 8] / 1000) * size;
}
