/**
 * The layout of the Scene's labels: each label's box and glyphs, and its warnings in the Scene.
 */
import type { Scene, SceneLabel } from '../scene.js';
import { labelAlign } from './geometry.js';
import { cachedLayout, type LabelLayout } from './layout.js';
import { builtinMetrics, type LabelMetrics } from './metrics.js';

/** The layout of a label: the Scene's, or set now with `metrics`. */
export function labelLayoutOf(l: SceneLabel, metrics: LabelMetrics = builtinMetrics): LabelLayout {
  if (l.layout && metrics === builtinMetrics) return l.layout;
  return cachedLayout(l.tex, labelAlign(l) === 'zero', metrics);
}

/**
 * Sets every label of the Scene (its `layout`) and adds their warnings to the Scene's, so a
 * caller lists them with the rest. Returns the same Scene.
 *
 * @example layoutScene(resolve(figure)).warnings // [{ item: 3, message: 'label: unknown command \\foo: shown as its name' }]
 */
export function layoutScene(scene: Scene, metrics: LabelMetrics = builtinMetrics): Scene {
  for (const e of scene.elements) {
    if (e.type !== 'label') continue;
    const layout = cachedLayout(e.tex, labelAlign(e) === 'zero', metrics);
    if (metrics === builtinMetrics) e.layout = layout;
    for (const message of layout.warnings) scene.warnings.push({ item: e.item, message: `label: ${message}` });
  }
  return scene;
}
