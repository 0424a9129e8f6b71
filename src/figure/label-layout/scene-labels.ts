/**
 * The layout of the Scene's labels: each label's box and glyphs, its warnings in the Scene, and
 * where its box lies in picture units (for bounds, hit testing and the selection outline).
 */
import type { Scene, SceneLabel } from '../scene.js';
import type { LabelItem } from '../types.js';
import { cachedLayout, labelOffset, type LabelLayout } from './layout.js';
import { builtinMetrics, type LabelMetrics } from './metrics.js';

/** pt in picture units, for a `\PSunit` of `unitBp` bp. */
export function ptToUnits(unitBp: number): number {
  return 72 / 72.27 / unitBp;
}

/** The command that placed a label: the Scene's `align`, or what its anchor says for a Scene made by hand. */
export function labelAlign(l: SceneLabel): LabelItem['align'] {
  if (l.align) return l.align;
  if (l.baseline === 'baseline') return 'rotate';
  return l.anchor === 'start' ? 'right' : l.anchor === 'end' ? 'left' : 'center';
}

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

/**
 * The corners of a label's box in picture units (turned with the label), and the transform
 * from the layout's pt (y up, from the box's reference point) to picture units.
 */
export function labelFrame(l: SceneLabel, layout: LabelLayout, unitBp: number) {
  const k = ptToUnits(unitBp);
  const { dx, dy } = labelOffset(layout, labelAlign(l));
  const a = (-l.rotate * Math.PI) / 180; // clockwise on the page
  const cos = Math.cos(a),
    sin = Math.sin(a);
  /** A layout point (pt) in picture units. */
  const map = (x: number, y: number): [number, number] => {
    const u = (x + dx) * k,
      v = (y + dy) * k;
    return [l.x + u * cos - v * sin, l.y + u * sin + v * cos];
  };
  const corners = [
    map(0, -layout.depth),
    map(layout.width, -layout.depth),
    map(layout.width, layout.height),
    map(0, layout.height),
  ];
  // a \TX box of width zero: its content's extent, from the glyphs and rules placed
  let x0 = 0,
    x1 = layout.width;
  for (const g of layout.glyphs) {
    x0 = Math.min(x0, g.x);
    x1 = Math.max(x1, g.x + g.size * 0.6);
  }
  for (const r of layout.rules) {
    x0 = Math.min(x0, r.x);
    x1 = Math.max(x1, r.x + r.width);
  }
  const extent = [map(x0, -layout.depth), map(x1, -layout.depth), map(x1, layout.height), map(x0, layout.height)];
  return { k, dx, dy, map, corners, extent };
}
