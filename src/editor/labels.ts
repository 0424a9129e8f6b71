/**
 * The labels' layout in the editor, loaded after the first paint (label-engine.ts and the
 * metrics table are a chunk of their own, the web font its own files): first the layout from
 * the built-in table, then, once the web font has loaded or failed, the layout from the faces
 * the canvas really draws with: the web font's metrics from its table when every face loaded,
 * else measured once with the canvas. Until the first step the canvas shows each label's plain
 * text. Each engine lays out the figure's labels in slices before it is installed (the page
 * stays responsive meanwhile); the built-in table's is left out when the web font settles first.
 */
import type { Scene } from '../figure/scene.js';
import type { LabelEngine } from './label-types.js';
import type { TextMeasurer } from './view/canvas-metrics.js';

export type { LabelEngine, LabelLayoutOf } from './label-types.js';

/**
 * Loads the label layout and the web font, calling `use` with the engine of the built-in
 * table, then with the measured one. `measurer` is a canvas context to measure with; `fonts` where the web
 * font's faces go (the page's `document.fonts`), or null for none; `scene` the figure's Scene
 * now, whose labels are laid out before each engine is installed.
 */
export async function loadLabels(
  use: (engine: LabelEngine) => void,
  measurer: TextMeasurer,
  fonts: FontFaceSet | null,
  scene: () => Scene,
): Promise<void> {
  const m = await import('./label-engine.js');
  let settled = false;
  const loading = (fonts ? m.loadWebFonts(fonts) : Promise.resolve(0)).finally(() => {
    settled = true;
  });
  const table = m.labelEngine(m.builtinMetrics, false);
  if (await m.prepareLayouts(table, scene, () => settled)) use(table);
  const measured = m.labelEngine(m.pageMetrics(measurer, await loading), true);
  await m.prepareLayouts(measured, scene, () => false);
  use(measured);
}
