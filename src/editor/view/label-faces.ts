/**
 * How the canvas draws a glyph of the label layout: the character and the CSS font of each
 * (face, character), the KaTeX faces (the web font, Computer Modern's shapes) first and the
 * system stack of the SVG back end after them. KaTeX keeps its math italic letters at the plain
 * letters' code points (KaTeX_Math), its big operators in KaTeX_Size1, its calligraphic and
 * blackboard capitals at A-Z; a character the first family lacks falls through to the next.
 * The canvas measures exactly what it draws (canvas-metrics.ts), so the layout fits the face
 * the stack resolves to, web font or not.
 */
import { FACE_CSS, plainLetter } from '../../figure/label-layout/faces.js';
import type { FaceId } from '../../figure/label-layout/metrics.js';

/** What to draw for a glyph: the text, the CSS font without its size, and a slant (\sl). */
export interface CanvasGlyph {
  text: string;
  /** `style variant weight` and the family, around the size: `${before}${px}px${after}`. */
  before: string;
  after: string;
  /** Horizontal shear per unit of height (the slanted face is the roman one, sheared). */
  slant: number;
  /**
   * The web font's files (`WEB_FACES[].file`) the stack tries first, in its order: the browser
   * draws `text` from the first whose cmap has it, else from the system faces after them. Empty
   * when the browser synthesises the face (small caps).
   */
  web: readonly string[];
}

const KATEX: Record<FaceId, readonly string[]> = {
  rm: ['KaTeX_Main'],
  it: ['KaTeX_Main'],
  bf: ['KaTeX_Main'],
  sl: ['KaTeX_Main'],
  tt: ['KaTeX_Typewriter'],
  sc: ['KaTeX_Main'],
  sf: ['KaTeX_SansSerif'],
  math: ['KaTeX_Main', 'KaTeX_AMS'],
};

const BIG = new Set([...'∑∏∐∫∮⋃⋂⋁⋀⨁⨂⨀⨄']);

/**
 * The script and double-struck capitals Unicode keeps in Letterlike Symbols (the holes of the
 * mathematical alphanumeric blocks, `\mathcal{L}` is ℒ, `\mathbb{R}` is ℝ): KaTeX draws them,
 * like the rest of their alphabets, as the plain capital of its calligraphic or AMS face.
 */
const LETTERLIKE = new Map<string, [string, string]>([
  ...[...'ℬℰℱℋℐℒℳℛ'].map((ch, i): [string, [string, string]] => [ch, ['BEFHILMR'[i], 'KaTeX_Caligraphic']]),
  ...[...'ℂℍℕℙℚℝℤ'].map((ch, i): [string, [string, string]] => [ch, ['CHNPQRZ'[i], 'KaTeX_AMS']]),
]);

/**
 * Math characters whose place relative to the baseline is TeX's own (the radical sign hangs
 * below it, its height the thickness of the bar; KaTeX_Main's stands on it): the layout keeps
 * the built-in table's box for them and the canvas fits the drawn ink into it.
 */
export const FITTED: ReadonlySet<string> = new Set(['√']);

/**
 * The font of a glyph: the KaTeX families `katex`, then the system stack `system`. Its web
 * files are those of the families with a face of exactly this style and weight, up to the
 * first without one (the browser would synthesise that face from another of its faces).
 */
function font(
  katex: readonly string[],
  system: string,
  style: string,
  weight: string,
  variant = 'normal',
): Omit<CanvasGlyph, 'text' | 'slant'> {
  const web: string[] = [];
  for (const family of variant === 'normal' ? katex : []) {
    const f = WEB_FACES.find((w) => w.family === family && w.style === style && w.weight === weight);
    if (!f) break;
    web.push(f.file);
  }
  return { before: `${style} ${variant} ${weight} `, after: `px ${[...katex, system].join(', ')}`, web };
}

function canvasGlyphOf(face: FaceId, ch: string): CanvasGlyph {
  const css = FACE_CSS[face];
  if (face === 'math') {
    const plain = plainLetter(ch);
    if (plain !== null)
      return {
        text: plain,
        ...font(['KaTeX_Math'], (/[A-Za-z]/.test(plain) ? FACE_CSS.it : css).family, 'italic', 'normal'),
        slant: 0,
      };
    const c = ch.codePointAt(0)!;
    const upper = (base: number) => String.fromCharCode(65 + c - base);
    const hole = LETTERLIKE.get(ch);
    if (hole) return { text: hole[0], ...font([hole[1]], css.family, 'normal', 'normal'), slant: 0 };
    if (c >= 0x1d49c && c <= 0x1d4b5)
      return { text: upper(0x1d49c), ...font(['KaTeX_Caligraphic'], css.family, 'normal', 'normal'), slant: 0 };
    if (c >= 0x1d538 && c <= 0x1d551)
      return { text: upper(0x1d538), ...font(['KaTeX_AMS'], css.family, 'normal', 'normal'), slant: 0 };
    const first = BIG.has(ch) ? ['KaTeX_Size1'] : KATEX.math;
    return { text: ch, ...font(first, css.family, 'normal', 'normal'), slant: 0 };
  }
  // \sl: the roman face sheared (KaTeX has no slanted face, and a synthetic oblique would pick the italic one)
  const base = face === 'sl' ? FACE_CSS.rm : css;
  return {
    text: ch,
    ...font(
      KATEX[face],
      base.family,
      face === 'sl' ? 'normal' : base.style,
      base.weight,
      face === 'sc' ? 'small-caps' : 'normal',
    ),
    slant: face === 'sl' ? 1 / 6 : 0,
  };
}

const cache = new Map<string, CanvasGlyph>();

/** The canvas's way of drawing `ch` of `face` (cached). */
export function canvasGlyph(face: FaceId, ch: string): CanvasGlyph {
  const key = face + ch;
  let g = cache.get(key);
  if (!g) cache.set(key, (g = canvasGlyphOf(face, ch)));
  return g;
}

/** The KaTeX faces the canvas uses, as CSS font descriptors (family, style, weight) with their file's name. */
export const WEB_FACES: readonly { family: string; style: string; weight: string; file: string }[] = [
  { family: 'KaTeX_Main', style: 'normal', weight: 'normal', file: 'Main-Regular' },
  { family: 'KaTeX_Main', style: 'italic', weight: 'normal', file: 'Main-Italic' },
  { family: 'KaTeX_Main', style: 'normal', weight: 'bold', file: 'Main-Bold' },
  { family: 'KaTeX_Math', style: 'italic', weight: 'normal', file: 'Math-Italic' },
  { family: 'KaTeX_Typewriter', style: 'normal', weight: 'normal', file: 'Typewriter-Regular' },
  { family: 'KaTeX_Size1', style: 'normal', weight: 'normal', file: 'Size1-Regular' },
  { family: 'KaTeX_AMS', style: 'normal', weight: 'normal', file: 'AMS-Regular' },
  { family: 'KaTeX_Caligraphic', style: 'normal', weight: 'normal', file: 'Caligraphic-Regular' },
  { family: 'KaTeX_SansSerif', style: 'normal', weight: 'normal', file: 'SansSerif-Regular' },
];
