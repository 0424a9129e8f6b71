/**
 * The label layout's face: a label's TeX set in a box as the package sets it (`\hbox{...}`,
 * or `\hbox to0pt{...}` for `\TX`), flattened into positioned glyphs and rules that every back
 * end draws, with the box's width, height and depth for placing it.
 */
import { hpack, setWidth, type BoxNode, type Node } from './boxes.js';
import { builtinMetrics, type FaceId, type LabelMetrics } from './metrics.js';
import { Setter } from './setter.js';
import { NORMAL_SIZE } from './sizes.js';
import { textList } from './text.js';
import { tokenize } from './tokens.js';

/** A glyph placed at (x, y): the left end of its baseline, pt from the box's reference point, y up. */
export interface PlacedGlyph {
  x: number;
  y: number;
  face: FaceId;
  ch: string;
  /** Font size, pt. */
  size: number;
  /** Its advance in the layout, pt. */
  width: number;
  /** Horizontal and vertical scale of the drawn glyph (grown delimiters, display operators); 1 when absent. */
  sx?: number;
  sy?: number;
  /** An unknown command's name: drawn in a distinct colour. */
  unknown?: boolean;
}

/** A filled rectangle: lower-left corner and size, pt, y up. */
export interface PlacedRule {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** A label's layout: its box (pt, from the reference point on its baseline) and what to draw. */
export interface LabelLayout {
  width: number;
  height: number;
  depth: number;
  glyphs: PlacedGlyph[];
  rules: PlacedRule[];
  /** Problems found while setting it (unknown commands, missing arguments), one message each. */
  warnings: string[];
}

/** Options of `layoutLabel`: the metrics, the text size, and `\TX`'s zero-width box. */
export interface LayoutOptions {
  /** Where glyph metrics come from; default the built-in Latin Modern model. */
  metrics?: LabelMetrics;
  /** `\TX`'s box of width zero (`\hbox to0pt`): the TeX's glue places it. */
  zeroWidth?: boolean;
  /** The text size, pt; default 10 (`\normalsize` of a 10pt document). */
  size?: number;
}

/**
 * Lays out the TeX of a label as TeX would set it in an `\hbox` at 10pt.
 *
 * @example layoutLabel('$x_1$').width  // 10.2 (pt), as latex sets it
 */
export function layoutLabel(tex: string, options: LayoutOptions = {}): LabelLayout {
  if (typeof tex !== 'string') throw new TypeError(`layoutLabel: tex must be a string, got ${typeof tex}`);
  const { metrics = builtinMetrics, zeroWidth = false, size = NORMAL_SIZE } = options;
  if (!(size > 0 && size < 1000))
    throw new RangeError(`layoutLabel: options.size must be a size in pt above 0, got ${size}`);
  const s = new Setter(metrics, textList);
  const box = hpack(textList(s, tokenize(tex), { face: 'rm', size }), zeroWidth ? 0 : undefined);
  const out: LabelLayout = {
    width: box.width,
    height: box.height,
    depth: box.depth,
    glyphs: [],
    rules: [],
    warnings: s.warnings,
  };
  flatten(box, 0, 0, out);
  return out;
}

/** Draws box `b` with its reference point at (x, y) into `out`. */
function flatten(b: BoxNode, x: number, y: number, out: LabelLayout): void {
  if (b.t === 'hbox') {
    let cx = x;
    const list = b.list;
    for (let i = 0; i < list.length; i++) {
      const n = list[i];
      place(n, cx, y, b, out, false);
      cx += n.t === 'glue' ? setWidth(n, b) : n.width;
    }
    return;
  }
  let cy = y + b.height;
  const list = b.list;
  for (let i = 0; i < list.length; i++) {
    const n = list[i];
    if (n.t === 'glue' || n.t === 'kern') {
      cy -= n.t === 'glue' ? setWidth(n, b) : n.width;
      continue;
    }
    cy -= n.height;
    place(n, x, cy, b, out, true);
    cy -= n.depth;
  }
}

function place(n: Node, x: number, y: number, parent: BoxNode, out: LabelLayout, vertical: boolean): void {
  switch (n.t) {
    case 'char': {
      if (n.ch === ' ') return;
      const g: PlacedGlyph = { x, y: y + n.raise, face: n.face, ch: n.ch, size: n.size, width: n.width };
      if (n.sx !== 1) g.sx = n.sx;
      if (n.sy !== 1) g.sy = n.sy;
      if (n.unknown) g.unknown = true;
      out.glyphs.push(g);
      return;
    }
    case 'rule':
      if (n.width > 0 && n.height + n.depth > 0)
        out.rules.push({ x, y: y - n.depth, width: n.width, height: n.height + n.depth });
      return;
    case 'glue':
      if (n.leader) {
        const w = setWidth(n, parent);
        if (w > 0) out.rules.push({ x, y: y - n.leader.depth, width: w, height: n.leader.height + n.leader.depth });
      }
      return;
    case 'kern':
      return;
    case 'hbox':
    case 'vbox':
      // in an hlist a box's shift moves it down; in a vlist, right
      if (vertical) flatten(n, x + n.shift, y, out);
      else flatten(n, x, y - n.shift, out);
  }
}

/**
 * The layouts remembered per metrics, in two generations: a layout is looked up in both and
 * kept in the newer; when the newer fills, it becomes the older and the older is dropped. So
 * between 2,500 and 5,000 labels stay, the least recently used go first, and no lookup or
 * eviction costs more than a few map operations (a Map's oldest key is slow to find after
 * many deletions: its iteration steps over the holes they leave). Each generation keeps the
 * `\TX` boxes (width zero) and the others in two maps keyed by the text itself, so that a
 * lookup builds no key string.
 */
interface Generations {
  /** The newer generation's maps: [zero width, natural width]. */
  newer: [Map<string, LabelLayout>, Map<string, LabelLayout>];
  older: [Map<string, LabelLayout>, Map<string, LabelLayout>];
}
const GENERATION = 2500;
/** How many of the labels laid out last `cachedLayout` keeps for sure (a generation's worth). */
export const REMEMBERED = GENERATION;
const caches = new WeakMap<LabelMetrics, Generations>();

/** `layoutLabel` remembered per metrics, text and box (up to 5,000 labels; the least recently used go first). */
export function cachedLayout(tex: string, zeroWidth: boolean, metrics: LabelMetrics = builtinMetrics): LabelLayout {
  let c = caches.get(metrics);
  if (!c) caches.set(metrics, (c = { newer: [new Map(), new Map()], older: [new Map(), new Map()] }));
  const box = zeroWidth ? 0 : 1;
  let l = c.newer[box].get(tex);
  if (l) return l;
  l = c.older[box].get(tex) ?? layoutLabel(tex, { metrics, zeroWidth });
  if (c.newer[0].size + c.newer[1].size >= GENERATION) {
    c.older = c.newer;
    c.newer = [new Map(), new Map()];
  }
  c.newer[box].set(tex, l);
  return l;
}
