/**
 * The label metrics of the web font from its table (web-font-metrics-data.ts, derived from
 * the katex package's font files by scripts/web-font-metrics.ts): a glyph the canvas draws
 * from a KaTeX face takes that face's numbers, with no canvas work; any other (a character no
 * KaTeX face of its stack has, which the browser draws from the system faces; the small caps
 * the browser synthesises) is measured with the canvas as before. For a page where every
 * face of WEB_FACES loaded: otherwise the canvas would not draw what the table says.
 */
import { builtinMetrics, type LabelMetrics } from '../../figure/label-layout/metrics.js';
import { canvasInk, inkMetrics, type Ink, type TextMeasurer } from './canvas-metrics.js';
import type { CanvasGlyph } from './label-faces.js';
import { WEB_FONT_METRICS } from './web-font-metrics-data.js';

/** Per web file, its glyphs by character, read from the table on first use. */
const files = new Map<string, Map<string, Ink>>();

function fileInk(file: string): Map<string, Ink> {
  let glyphs = files.get(file);
  if (glyphs) return glyphs;
  glyphs = new Map();
  const data = WEB_FONT_METRICS[file];
  if (data) {
    const m = data.m.split(' ');
    let k = 0;
    for (const ch of data.chars) {
      glyphs.set(ch, {
        width: +m[k] / 1000,
        left: +m[k + 1] / 1000,
        bottom: +m[k + 2] / 1000,
        right: +m[k + 3] / 1000,
        top: +m[k + 4] / 1000,
      });
      k += 5;
    }
  }
  files.set(file, glyphs);
  return glyphs;
}

/** The ink of `c` from the first web file of its stack that has its character, null when none has. */
export function webInk(c: CanvasGlyph): Ink | null {
  for (const file of c.web) {
    const ink = fileInk(file).get(c.text);
    if (ink) return ink;
  }
  return null;
}

/** Metrics from the web font's table, measured with `ctx` where it has no answer; `fallback` as canvasMetrics. */
export function webFontMetrics(ctx: TextMeasurer, fallback: LabelMetrics = builtinMetrics): LabelMetrics {
  return inkMetrics((c) => webInk(c) ?? canvasInk(ctx, c), fallback);
}
