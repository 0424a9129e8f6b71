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

/**
 * The ink of `c` from the first web file of its stack that has its character, null when none
 * has (each character of a file is one UTF-16 unit: its index in `chars` is its glyph's).
 */
export function webInk(c: CanvasGlyph): Ink | null {
  if (c.text.length !== 1) return null;
  for (const file of c.web) {
    const data = WEB_FONT_METRICS[file];
    const i = data ? data.chars.indexOf(c.text) : -1;
    if (i < 0) continue;
    const m = data.m,
      k = 5 * i;
    return {
      width: m[k] / 1000,
      left: m[k + 1] / 1000,
      bottom: m[k + 2] / 1000,
      right: m[k + 3] / 1000,
      top: m[k + 4] / 1000,
    };
  }
  return null;
}

/** Metrics from the web font's table, measured with `ctx` where it has no answer; `fallback` as canvasMetrics. */
export function webFontMetrics(ctx: TextMeasurer, fallback: LabelMetrics = builtinMetrics): LabelMetrics {
  return inkMetrics((c) => webInk(c) ?? canvasInk(ctx, c), fallback);
}
