/**
 * SVG labels from the label layout: each label a group placed and turned at its point, scaled
 * from pt to picture units, holding one `<text>` per glyph at the position the layout gave it
 * (so the layout holds whatever face the viewer substitutes) and a `<rect>` per rule; or, with
 * labels typeset by TeX (`typesetLabels`), TeX's own glyph outlines as paths.
 * @internal
 */
import { FACE_CSS, UNKNOWN_COLOR } from '../figure/label-layout/faces.js';
import type { LabelLayout, PlacedGlyph } from '../figure/label-layout/layout.js';
import { builtinMetrics, designOf, type FaceId } from '../figure/label-layout/metrics.js';
import { labelFrame, labelKey } from '../figure/label-layout/geometry.js';
import { labelLayoutOf } from '../figure/label-layout/scene-labels.js';
import type { Scene, SceneLabel } from '../figure/scene.js';
import type { TextBuffer } from '../figure/text-buffer.js';
import { formatNumber } from '../figure/number.js';
import { styleFormat } from './options.js';
import type { TypesetLabels } from './typeset-labels.js';

/** Writes the labels (nothing without labels). */
export function writeSvgLabels(
  scene: Scene,
  b: TextBuffer,
  escape: (s: string) => string,
  typeset?: TypesetLabels,
): void {
  const labels = scene.elements.filter((e): e is SceneLabel => e.type === 'label');
  if (labels.length === 0) return;
  const f = styleFormat(b.precision);
  if (typeset) writeTypesetDefs(typeset, b);
  b.ascii('<g fill="#000000" font-size="10"')
    .ascii(typeset ? ' xmlns:xlink="http://www.w3.org/1999/xlink"' : '')
    .ascii('>\n');
  for (const l of labels) {
    const tex = typeset?.labels.get(labelKey(l));
    const layout: LabelLayout = tex ?? labelLayoutOf(l);
    const { k, dx, dy } = labelFrame(l, layout, scene.unitBp);
    // Outside the flipped group: y is negated; SVG's rotate() turns clockwise on screen.
    b.ascii('<g transform="translate(').pair(l.x, -l.y).char(41);
    if (l.rotate !== 0) b.ascii(' rotate(').num(l.rotate).char(41);
    b.ascii(' scale(')
      .ascii(formatNumber(k, 10))
      .ascii(') translate(')
      .ascii(f(dx))
      .char(32)
      .ascii(f(-dy))
      .ascii(')">\n');
    if (tex) {
      // TeX's glyphs and rules, in bp with y down from the reference point
      b.ascii('<g transform="scale(')
        .ascii(f(72.27 / 72))
        .ascii(')">\n');
      for (const u of tex.uses)
        b.ascii('<use xlink:href="#')
          .ascii(u.id)
          .ascii('" x="')
          .ascii(f(u.x))
          .ascii('" y="')
          .ascii(f(u.y))
          .ascii('"/>\n');
      for (const r of tex.rects) {
        b.ascii('<rect x="').ascii(f(r.x)).ascii('" y="').ascii(f(r.y)).ascii('" width="').ascii(f(r.width));
        b.ascii('" height="').ascii(f(r.height)).ascii('"/>\n');
      }
      b.ascii('</g>\n');
    } else writeGlyphs(layout, b, f, escape);
    for (const r of layout.rules) {
      b.ascii('<rect x="')
        .ascii(f(r.x))
        .ascii('" y="')
        .ascii(f(-(r.y + r.height)));
      b.ascii('" width="').ascii(f(r.width)).ascii('" height="').ascii(f(r.height)).ascii('"/>\n');
    }
    b.ascii('</g>\n');
  }
  b.ascii('</g>\n');
}

function writeGlyphs(
  layout: LabelLayout,
  b: TextBuffer,
  f: (x: number) => string,
  escape: (s: string) => string,
): void {
  let face: FaceId | null = null;
  for (const g of layout.glyphs) {
    if (g.face !== face) {
      if (face !== null) b.ascii('</g>\n');
      face = g.face;
      const css = FACE_CSS[face];
      b.ascii('<g font-family="').text(escape(css.family)).char(34);
      if (css.style !== 'normal') b.ascii(' font-style="').ascii(css.style).char(34);
      if (css.weight !== 'normal') b.ascii(' font-weight="').ascii(css.weight).char(34);
      b.ascii('>\n');
    }
    b.ascii('<text');
    if (g.sx !== undefined || g.sy !== undefined) {
      const [a, d, ex, ey] = scaledGlyph(g);
      b.ascii(' transform="translate(')
        .ascii(f(g.x + ex))
        .char(32)
        .ascii(f(-(g.y + ey)))
        .ascii(') scale(');
      b.ascii(f(a)).char(32).ascii(f(d)).ascii(')"');
    } else b.ascii(' x="').ascii(f(g.x)).ascii('" y="').ascii(f(-g.y)).char(34);
    if (g.size !== 10) b.ascii(' font-size="').ascii(f(g.size)).char(34);
    if (g.unknown) b.ascii(' fill="').ascii(UNKNOWN_COLOR).char(34);
    b.ascii('>').text(escape(g.ch)).ascii('</text>\n');
  }
  if (face !== null) b.ascii('</g>\n');
}

/**
 * The scale and offset (pt, y up) that draw a scaled math glyph (a grown delimiter, a prime)
 * into its ink box. The box is the table's ink at the glyph's size, which at script sizes is
 * Latin Modern Math's script design (ssty); SVG text draws the base design, so its ink is
 * fitted into the box. At 10pt they are one glyph: the scale is the glyph's own.
 */
function scaledGlyph(g: PlacedGlyph): [number, number, number, number] {
  const sx = g.sx ?? 1,
    sy = g.sy ?? 1;
  const want = g.face === 'math' && designOf(g.size) !== 0 ? builtinMetrics.glyph('math', g.ch, g.size) : null;
  const drawn = want ? builtinMetrics.glyph('math', g.ch, 10) : null;
  if (!want || !drawn || !(drawn.right > drawn.left && drawn.top > drawn.bottom)) return [sx, sy, 0, 0];
  const a = (sx * (want.right - want.left)) / (drawn.right - drawn.left),
    d = (sy * (want.top - want.bottom)) / (drawn.top - drawn.bottom);
  return [a, d, (sx * want.left - a * drawn.left) * g.size, (sy * want.bottom - d * drawn.bottom) * g.size];
}

function writeTypesetDefs(t: TypesetLabels, b: TextBuffer): void {
  b.ascii('<defs xmlns:xlink="http://www.w3.org/1999/xlink">\n');
  for (const [id, d] of t.glyphs) b.ascii('<path id="').ascii(id).ascii('" d="').ascii(d).ascii('"/>\n');
  b.ascii('</defs>\n');
}
