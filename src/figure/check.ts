/**
 * Warnings about a figure that is valid but deserves a look before it is used: raw code from
 * someone else (see raw-code.ts), and a drawing that reaches past the picture box (TeX does not
 * clip, so it overlaps what surrounds the picture in the document). `pspictures check` prints them.
 */
import type { Figure } from './types.js';
import type { Scene } from './scene.js';
import { resolve } from './resolve.js';
import { findRawCode, UNSAFE_TEX } from './raw-code.js';
import { overhang } from './drawn-bounds.js';
import { formatNumber } from './number.js';

/** One warning; `item` is the index of the item it is about, if any. */
export interface FigureWarning {
  item?: number;
  message: string;
}

/** How far (in big points) the drawing may reach past the box unwarned: a line's own width at the edge. */
export const OVERHANG_TOLERANCE_BP = 1;

/**
 * The warnings of a figure: items holding raw code beyond the safe subsets, and the sides of the
 * picture box that the drawing reaches past by more than `OVERHANG_TOLERANCE_BP`.
 *
 * @example figureWarnings(figure)  // [{ item: 2, message: '\\PS code uses file and a string: ...' }]
 */
export function figureWarnings(figure: Figure, scene: Scene = resolve(figure)): FigureWarning[] {
  const out: FigureWarning[] = [];
  for (const r of findRawCode(figure)) {
    const list = r.found.join(', ');
    if (r.type === 'ps')
      out.push({
        item: r.item,
        message: `\\PS code uses ${list}: PostScript beyond drawing paths, which could read, write or delete files when the document is printed; check it`,
      });
    else {
      const why = [
        ...new Set(r.found.map((f) => UNSAFE_TEX[f.replace(/^\\(begin\{.*)?/, '')] ?? 'writes files or runs code')),
      ];
      out.push({
        item: r.item,
        message: `the label's TeX uses ${list} (${why.join('; ')}); check it before running TeX`,
      });
    }
  }
  const o = overhang(scene);
  const tol = OVERHANG_TOLERANCE_BP / scene.unitBp;
  const sides = (['left', 'bottom', 'right', 'top'] as const).filter((k) => o[k] > tol);
  if (sides.length) {
    const by = sides.map((k) => `${k} by ${formatNumber(o[k], 3)}`).join(', ');
    out.push({
      message: `the drawing reaches past the picture box (${by} \\PSunit): TeX does not clip it, so it overlaps what is around the picture; the SVG and EPS exports include it (or clip it to the box: --clip, or clip: true in the library)`,
    });
  }
  return out;
}
