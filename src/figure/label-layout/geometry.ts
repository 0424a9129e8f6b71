/**
 * Where a label's box goes: its reference point relative to the label's point for each of the
 * package's label commands, and the box's corners in picture units, turned with the label.
 * Small and table-free, so the editor's first download holds it while the layout (and its
 * metrics) load later.
 */
import type { SceneLabel } from '../scene.js';
import type { LabelItem } from '../types.js';

/** The box of a label and what it draws, as far as placing it needs: pt, y up. */
export interface LabelBox {
  width: number;
  height: number;
  depth: number;
  glyphs: readonly { x: number; width: number }[];
  rules: readonly { x: number; width: number }[];
}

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

/** A label's key for its layout: its TeX and whether its box has width zero (`\TX`). */
export function labelKey(l: SceneLabel): string {
  return (labelAlign(l) === 'zero' ? '0' : '1') + l.tex;
}

/** Offset of the box's reference point from the label's point, pt: where `\LTX`, `\RTX`, `\CTX`, `\TX`, `\rotateRTX` put it. */
export function labelOffset(
  layout: Pick<LabelBox, 'width' | 'height' | 'depth'>,
  align: LabelItem['align'],
): { dx: number; dy: number } {
  if (align === 'rotate') return { dx: 0, dy: 0 };
  // the box centred vertically on the point (pspictures.sty's \PS@place)
  const dy = -(layout.height - layout.depth) / 2;
  const dx = align === 'left' ? -layout.width : align === 'center' ? -layout.width / 2 : 0;
  return { dx, dy };
}

/**
 * The corners of a label's box in picture units (turned with the label), the extent of what it
 * draws (for a `\TX` box of width zero, whose text lies beside it), and the transform from the
 * layout's pt (y up, from the box's reference point) to picture units.
 */
export function labelFrame(l: SceneLabel, layout: LabelBox, unitBp: number) {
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
  const quad = (x0: number, x1: number) => [
    map(x0, -layout.depth),
    map(x1, -layout.depth),
    map(x1, layout.height),
    map(x0, layout.height),
  ];
  let x0 = 0,
    x1 = layout.width;
  for (const g of [...layout.glyphs, ...layout.rules]) {
    x0 = Math.min(x0, g.x);
    x1 = Math.max(x1, g.x + g.width);
  }
  return { k, dx, dy, map, corners: quad(0, layout.width), extent: quad(x0, x1) };
}
