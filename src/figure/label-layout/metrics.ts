/**
 * Glyph metrics for the label layout, taken in through one small interface: in Node the
 * built-in model measured from Latin Modern (metrics-data.ts, written by
 * scripts/label-metrics.py), in the browser the real faces measured once with the canvas.
 */
import { KERNS, MATH_FACES, MATH_KERNS, SKEW, TEXT_FACES } from './metrics-data.js';

/**
 * A face of the layout: the text faces of LaTeX's default fonts (`rm` Computer Modern Roman,
 * `it` italic, `bf` bold extended, `sl` slanted, `tt` typewriter, `sc` small caps, `sf` sans
 * serif) and `math`,
 * a math face holding the italic letters, Greek and the symbols.
 */
export type FaceId = 'rm' | 'it' | 'bf' | 'sl' | 'tt' | 'sc' | 'sf' | 'math';

/** One glyph in em units of its face: advance, ink box (y up from the baseline), italic correction. */
export interface Glyph {
  width: number;
  left: number;
  bottom: number;
  right: number;
  top: number;
  italic: number;
}

/**
 * Where the layout gets its glyphs: null when the face has no such character. `size` (pt) lets
 * a model use a face's design for that size (Computer Modern's 7 and 5 pt designs are wider).
 */
export interface LabelMetrics {
  /** The glyph of `ch` in `face` at `size` pt (default 10), or null when the face has none. */
  glyph(face: FaceId, ch: string, size?: number): Glyph | null;
  /**
   * The kern TeX puts between `left` and `right` of a face (of the math face: between its math
   * italic characters) at `size` pt (default 10), em (0 for none); absent: no kerning.
   */
  kern?(face: FaceId, left: string, right: string, size?: number): number;
  /** How far right an accent over the math character `ch` moves (TeX's skew), em; absent: none. */
  skew?(ch: string): number;
}

/**
 * A face's glyphs at one design: each character's index into the packed numbers, and the
 * glyph objects made from them on first use (a label uses a few dozen of a face's hundreds).
 */
interface Table {
  index: Map<string, number>;
  glyphs: (Glyph | undefined)[];
  m: readonly number[];
  /** Numbers per glyph: 5 (text: advance, ink box) or 6 (math: and the italic correction). */
  n: number;
  /** The italic and slanted text faces, whose italic correction is the ink beyond the advance. */
  sloped: boolean;
}
const tables = new Map<string, Table>();

function table(key: string): Table | undefined {
  let t = tables.get(key);
  if (t) return t;
  const math = key.startsWith('math');
  const data = math ? MATH_FACES[key] : TEXT_FACES[key];
  if (!data) return undefined;
  const face = key.replace(/\d+$/, '');
  const index = new Map<string, number>();
  let i = 0;
  for (const ch of data.chars) index.set(ch, i++);
  t = {
    index,
    glyphs: new Array<Glyph | undefined>(i),
    m: data.m,
    n: math ? 6 : 5,
    sloped: face === 'it' || face === 'sl',
  };
  tables.set(key, t);
  return t;
}

/** The glyph of `ch` in table `t`, made once; undefined when the face has none. */
function glyphIn(t: Table, ch: string): Glyph | undefined {
  const i = t.index.get(ch);
  if (i === undefined) return undefined;
  let g = t.glyphs[i];
  if (g) return g;
  const m = t.m,
    k = i * t.n;
  g = {
    width: m[k] / 1000,
    left: m[k + 1] / 1000,
    bottom: m[k + 2] / 1000,
    right: m[k + 3] / 1000,
    top: m[k + 4] / 1000,
    // Text faces: the ink beyond the advance, which is what TeX's italic correction measures.
    italic: t.n === 6 ? m[k + 5] / 1000 : t.sloped ? Math.max(0, m[k + 3] - m[k]) / 1000 : 0,
  };
  t.glyphs[i] = g;
  return g;
}

/** Per face, its tables at the 10, 7 and 5 pt designs (null where Latin Modern has no such design), once built. */
const designs: Partial<Record<FaceId, (Table | null)[]>> = {};

function designsOf(face: FaceId): (Table | null)[] {
  return (designs[face] ??= [table(face)!, table(face + '7') ?? null, table(face + '5') ?? null]);
}

/** Kerning pairs in em by left character, then right. */
type KernTable = Map<string, Map<string, number>>;

/** The table of `pairs` (the two characters of each pair, one after the other) with kerns `k` (1/1000 em). */
function kernTable(pairs: string, k: readonly number[]): KernTable {
  const t: KernTable = new Map();
  const chars = [...pairs];
  for (let i = 0; i < k.length; i++) {
    const left = chars[2 * i];
    let row = t.get(left);
    if (!row) t.set(left, (row = new Map()));
    row.set(chars[2 * i + 1], k[i] / 1000);
  }
  return t;
}

/** Per text face, its kerning pairs, once built. */
const kernTables: Partial<Record<FaceId, KernTable>> = {};

function kernsOf(face: FaceId): KernTable {
  const data = KERNS[face];
  return (kernTables[face] ??= data ? kernTable(data.pairs, data.k) : new Map());
}

/** The math italic font's kerning pairs at its 10, 7 and 5pt designs, once built. */
const mathKernTables: KernTable[] = [];

function mathKernsOf(design: 0 | 1 | 2): KernTable {
  return (mathKernTables[design] ??= kernTable(MATH_KERNS.pairs, MATH_KERNS.k[design]));
}

/** Which of Computer Modern's designs sets a size: 0 the 10pt design, 1 the 7pt, 2 the 5pt (the nearest). */
export function designOf(size: number): 0 | 1 | 2 {
  return size <= 6 ? 2 : size <= 8.5 ? 1 : 0;
}

/** The built-in model: Latin Modern's glyphs, as measured by scripts/label-metrics.py, at the design (5, 7 or 10pt) nearest the size. */
export const builtinMetrics: LabelMetrics = {
  glyph(face, ch, size = 10) {
    const d = designsOf(face);
    const t = d[designOf(size)];
    return (t && glyphIn(t, ch)) ?? glyphIn(d[0]!, ch) ?? null;
  },
  kern(face, left, right, size = 10) {
    const t = face === 'math' ? mathKernsOf(designOf(size)) : kernsOf(face);
    return t.get(left)?.get(right) ?? 0;
  },
  skew(ch) {
    return skews().get(ch) ?? 0;
  },
};

let skewTable: Map<string, number> | null = null;

function skews(): Map<string, number> {
  if (!skewTable) {
    skewTable = new Map();
    [...SKEW.chars].forEach((ch, i) => skewTable!.set(ch, SKEW.k[i] / 1000));
  }
  return skewTable;
}

/** The characters of a face in the built-in model (what a browser measurement measures). */
export function builtinCharacters(face: FaceId): string[] {
  return [...table(face)!.index.keys()];
}
