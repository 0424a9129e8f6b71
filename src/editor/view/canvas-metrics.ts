/**
 * Glyph metrics in the browser: each (face, character) drawn as the canvas draws it
 * (label-faces.ts), its advance and ink box taken once, from `measureText` at 100px or from the
 * web font's table (web-metrics.ts), so the layout fits the face the CSS stack resolves to. A
 * character the built-in table lacks stays missing (the layout's stand-in and warning are the
 * same everywhere); one that cannot be measured, or that the canvas draws away from TeX's place
 * (FITTED), takes the table's numbers; the italic correction, which a canvas cannot measure, is
 * the table's for math and the ink beyond the advance for the sloped text faces.
 */
import { builtinMetrics, type FaceId, type Glyph, type LabelMetrics } from '../../figure/label-layout/metrics.js';
import { canvasGlyph, FITTED, type CanvasGlyph } from './label-faces.js';

/** What the metrics need of a canvas context. */
export interface TextMeasurer {
  font: string;
  measureText(
    text: string,
  ): Pick<
    TextMetrics,
    | 'width'
    | 'actualBoundingBoxLeft'
    | 'actualBoundingBoxRight'
    | 'actualBoundingBoxAscent'
    | 'actualBoundingBoxDescent'
  >;
}

const PX = 100;

/** A glyph's advance and ink box as its font gives them, em: before the \sl shear, without italic correction. */
export interface Ink {
  width: number;
  left: number;
  bottom: number;
  right: number;
  top: number;
}

/**
 * Metrics from `ink`, cached, which answers a glyph as the canvas draws it (label-faces.ts)
 * or null when it cannot; the built-in table `fallback` answers where that cannot help.
 */
export function inkMetrics(ink: (c: CanvasGlyph) => Ink | null, fallback: LabelMetrics = builtinMetrics): LabelMetrics {
  // per face, its glyphs by character (no key to build per lookup)
  const cache: Partial<Record<FaceId, Map<string, Glyph | null>>> = {};
  const measure = (face: FaceId, ch: string): Glyph | null => {
    const table = fallback.glyph(face, ch, 10);
    if (!table || (face === 'math' && FITTED.has(ch))) return table;
    const c = canvasGlyph(face, ch);
    const m = ink(c);
    if (!m || !(m.width > 0)) return table;
    // the shear of \sl moves the ink: right by its height above the baseline, left by its depth
    const left = m.left + c.slant * Math.min(0, m.bottom),
      right = m.right + c.slant * Math.max(0, m.top);
    const italic = face === 'math' ? table.italic : face === 'it' || face === 'sl' ? Math.max(0, right - m.width) : 0;
    return { width: m.width, left, bottom: m.bottom, right, top: m.top, italic };
  };
  return {
    kern: fallback.kern?.bind(fallback),
    skew: fallback.skew?.bind(fallback),
    glyph(face, ch) {
      const glyphs = (cache[face] ??= new Map());
      let g = glyphs.get(ch);
      if (g === undefined) glyphs.set(ch, (g = measure(face, ch)));
      return g;
    },
  };
}

/** The ink of `c` measured with `ctx` at 100px, null when the canvas measures nothing. */
export function canvasInk(ctx: TextMeasurer, c: CanvasGlyph): Ink | null {
  ctx.font = `${c.before}${PX}${c.after}`;
  const m = ctx.measureText(c.text);
  if (!Number.isFinite(m.actualBoundingBoxAscent)) return null;
  return {
    width: m.width / PX,
    left: -m.actualBoundingBoxLeft / PX,
    bottom: -m.actualBoundingBoxDescent / PX,
    right: m.actualBoundingBoxRight / PX,
    top: m.actualBoundingBoxAscent / PX,
  };
}

/** Metrics measured with `ctx` (a 2D canvas context), cached, with `fallback` (the built-in table) where measuring cannot help. */
export function canvasMetrics(ctx: TextMeasurer, fallback: LabelMetrics = builtinMetrics): LabelMetrics {
  return inkMetrics((c) => canvasInk(ctx, c), fallback);
}
