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
  sf: {
    family: '"LM Sans 10", "Latin Modern Sans", "CMU Sans Serif", "Helvetica Neue", Helvetica, Arial, sans-serif',
    style: 'normal',
    weight: 'normal',
  },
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

/** Greek of Unicode's mathematical italic block (U+1D6FC on), as plain letters. */
const ITALIC_GREEK = 'αβγδεζηθικλμνξοπρςστυφχψω∂ϵϑϰϕϱϖ';

/**
 * A math italic letter as the plain letter a text font has (`𝑥` to `x`, `𝛼` to `α`), for a back
 * end that draws it from an italic face; null for any other character.
 */
export function plainLetter(ch: string): string | null {
  const c = ch.codePointAt(0)!;
  if (c >= 0x1d434 && c <= 0x1d467) return String.fromCharCode((c - 0x1d434 < 26 ? 65 : 71) + c - 0x1d434);
  if (c === 0x210e) return 'h';
  if (c >= 0x1d6fc && c <= 0x1d71b) return ITALIC_GREEK[c - 0x1d6fc];
  return null;
}
