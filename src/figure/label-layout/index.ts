/**
 * The label layout: a small TeX that sets the label language (text and math) into boxes from
 * glyph metrics, for every back end to draw. Pure: no DOM; the metrics come in through
 * `LabelMetrics` (the built-in Latin Modern model by default).
 */
export { layoutLabel, cachedLayout } from './layout.js';
export { labelOffset, labelFrame, labelAlign, ptToUnits } from './geometry.js';
export { layoutScene, labelLayoutOf } from './scene-labels.js';
export type { LabelLayout, PlacedGlyph, PlacedRule, LayoutOptions } from './layout.js';
export { builtinMetrics, builtinCharacters } from './metrics.js';
export type { FaceId, Glyph, LabelMetrics } from './metrics.js';
