/**
 * Glyph metrics measured in the browser: each (face, character) drawn as the canvas draws it
 * (label-faces.ts) measured once with `measureText` at 100px (advance and ink box), so the
 * layout fits the face the CSS stack resolves to. A character the built-in table lacks stays
 * missing (the layout's stand-in and warning are the same everywhere); one the canvas cannot
 * measure, or draws away from TeX's place (FITTED), takes the table's numbers; the italic correction, which a canvas cannot measure, is
 * the table's for math and the ink beyond the advance for the sloped text faces.
 */
import { builtinMetrics, type FaceId, type Glyph, type LabelMetrics } from '../../figure/label-layout/metrics.js';
import { canvasGlyph, FITTED } from './label-faces.js';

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

/** Metrics measured with `ctx` (a 2D canvas context), cached, with `fallback` (the built-in table) where measuring cannot help. */
export function canvasMetrics(ctx: TextMeasurer, fallback: LabelMetrics = builtinMetrics): LabelMetrics {
  // per face, its glyphs by character (no key to build per lookup)
  const cache: Partial<Record<FaceId, Map<string, Glyph | null>>> = {};
  const measure = (face: FaceId, ch: string): Glyph | null => {
    const table = fallback.glyph(face, ch, 10);
    if (!table || (face === 'math' && FITTED.has(ch))) return table;
    const c = canvasGlyph(face, ch);
    ctx.font = `${c.before}${PX}${c.after}`;
    const m = ctx.measureText(c.text);
    if (!(m.width > 0) || !Number.isFinite(m.actualBoundingBoxAscent)) return table;
    const width = m.width / PX,
      top = m.actualBoundingBoxAscent / PX,
      bottom = -m.actualBoundingBoxDescent / PX;
    // the shear of \sl moves the ink: right by its height above the baseline, left by its depth
    const left = -m.actualBoundingBoxLeft / PX + c.slant * Math.min(0, bottom),
      right = m.actualBoundingBoxRight / PX + c.slant * Math.max(0, top);
    const italic = face === 'math' ? table.italic : face === 'it' || face === 'sl' ? Math.max(0, right - width) : 0;
    return { width, left, bottom, right, top, italic };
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
