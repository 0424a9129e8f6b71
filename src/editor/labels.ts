/**
 * The labels' layout in the editor, loaded after the first paint (label-engine.ts and the
 * metrics table are a chunk of their own, the web font its own files): first the layout from
 * the built-in table, then, once the web font has loaded or failed, the layout from the faces
 * the canvas really draws with: the web font's metrics from its table when every face loaded,
 * else measured once with the canvas. Until the first step the canvas shows each
 * label's plain text.
 */
import type { LabelEngine } from './label-types.js';
import type { TextMeasurer } from './view/canvas-metrics.js';

export type { LabelEngine, LabelLayoutOf } from './label-types.js';

/**
 * Loads the label layout and the web font, calling `use` with the engine of the built-in
 * table, then with the measured one. `measurer` is a canvas context to measure with; `fonts` where the web
 * font's faces go (the page's `document.fonts`), or null for none.
 */
export async function loadLabels(
  use: (engine: LabelEngine) => void,
  measurer: TextMeasurer,
  fonts: FontFaceSet | null,
): Promise<void> {
  const m = await import('./label-engine.js');
  use(m.labelEngine(m.builtinMetrics, false));
  const loaded = fonts ? await m.loadWebFonts(fonts) : 0;
  use(m.labelEngine(m.pageMetrics(measurer, loaded), true));
}
