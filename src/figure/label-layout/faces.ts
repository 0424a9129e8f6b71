/**
 * How each face of the layout is named on a page (CSS and SVG font properties), one source for
 * the SVG back end and the editor's canvas: Latin Modern where the system has it, then CMU,
 * STIX Two and the common serif faces.
 */
import type { FaceId } from './metrics.js';

const SERIF = '"Latin Modern Roman", "CMU Serif", "STIX Two Text", "Times New Roman", Times, serif';

/** CSS `font-family`, `font-style` and `font-weight` of each face. */
export const FACE_CSS: Readonly<
  Record<FaceId, { family: string; style: 'normal' | 'italic' | 'oblique'; weight: 'normal' | 'bold' }>
> = {
  rm: { family: `"LM Roman 10", ${SERIF}`, style: 'normal', weight: 'normal' },
  it: { family: `"LM Roman 10", ${SERIF}`, style: 'italic', weight: 'normal' },
  bf: { family: `"LM Roman 10", ${SERIF}`, style: 'normal', weight: 'bold' },
  sl: {
    family: `"LM Roman Slanted 10", "Latin Modern Roman Slanted", "CMU Serif", ${SERIF}`,
    style: 'oblique',
    weight: 'normal',
  },
  tt: {
    family: '"LM Mono 10", "Latin Modern Mono", "CMU Typewriter Text", "Courier New", Courier, monospace',
    style: 'normal',
    weight: 'normal',
  },
  sc: { family: `"LM Roman Caps 10", "Latin Modern Roman Caps", ${SERIF}`, style: 'normal', weight: 'normal' },
  math: {
    family: '"Latin Modern Math", "STIX Two Math", "Cambria Math", "CMU Serif", "DejaVu Serif", serif',
    style: 'normal',
    weight: 'normal',
  },
};

/** The colour of an unknown command's name, shown where it stood. */
export const UNKNOWN_COLOR = '#c0003c';

/** A canvas `font` string for a face at `px` pixels. */
export function canvasFont(face: FaceId, px: number): string {
  const f = FACE_CSS[face];
  return `${f.style === 'normal' ? '' : f.style + ' '}${f.weight === 'bold' ? 'bold ' : ''}${px}px ${f.family}`;
}
