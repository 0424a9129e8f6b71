/**
 * TeX's boxes and glue for the label layout: characters, rules, glue, kerns, horizontal and
 * vertical boxes, packed as TeX packs them (The TeXbook, chapter 12: the glue is set by the
 * ratio of the needed stretch or shrink to the total of the highest order present).
 * All dimensions are in pt; y points up; a box's `shift` moves it down (TeX's \lower).
 *
 * Every node of a kind has every field of its kind (a character's scale, raise and flag, a
 * glue's leader), and a kern has a rule's fields: the lists then hold four object shapes,
 * which V8's inline caches keep polymorphic (up to four) rather than megamorphic where the
 * packing and flattening read them.
 */
import type { FaceId } from './metrics.js';

/** One character of a face at a size; `sx`, `sy` scale the drawn glyph (grown delimiters). */
export interface CharNode {
  t: 'char';
  face: FaceId;
  ch: string;
  size: number;
  width: number;
  height: number;
  depth: number;
  italic: number;
  sx: number;
  sy: number;
  /** Baseline of the drawn glyph above the node's own baseline (grown delimiters). */
  raise: number;
  /** An unknown command shown as its name. */
  unknown: boolean;
}

export interface RuleNode {
  t: 'rule';
  width: number;
  height: number;
  depth: number;
}

/** Glue: natural width, stretch and shrink with their orders (0 finite, 1 fil, 2 fill, 3 filll). */
export interface GlueNode {
  t: 'glue';
  width: number;
  stretch: number;
  stretchOrder: number;
  shrink: number;
  shrinkOrder: number;
  /** `\leaders\hrule`: the glue is filled by a rule of this height and depth; null for none. */
  leader: { height: number; depth: number } | null;
}

/** A kern: a fixed width (with a rule's fields, always 0). */
export interface KernNode {
  t: 'kern';
  width: number;
  height: 0;
  depth: 0;
}

export interface BoxNode {
  t: 'hbox' | 'vbox';
  width: number;
  height: number;
  depth: number;
  shift: number;
  list: Node[];
  /** The glue setting: ratio, sign (1 stretch, -1 shrink, 0 none) and order. */
  glueRatio: number;
  glueSign: number;
  glueOrder: number;
}

export type Node = CharNode | RuleNode | GlueNode | KernNode | BoxNode;

/**
 * `c` drawn scaled by `sx`, `sy` with its baseline `raise` above the node's, in a box of the
 * given size (grown delimiters, big operators, the prime, wide accents).
 */
export function scaledChar(
  c: CharNode,
  width: number,
  height: number,
  depth: number,
  italic: number,
  sx: number,
  sy: number,
  raise: number,
): CharNode {
  return {
    t: 'char',
    face: c.face,
    ch: c.ch,
    size: c.size,
    width,
    height,
    depth,
    italic,
    sx,
    sy,
    raise,
    unknown: false,
  };
}

/** A copy of box `b` moved down by `shift` (up when negative; right in a vlist). */
export function shifted(b: BoxNode, shift: number): BoxNode {
  return {
    t: b.t,
    width: b.width,
    height: b.height,
    depth: b.depth,
    shift,
    list: b.list,
    glueRatio: b.glueRatio,
    glueSign: b.glueSign,
    glueOrder: b.glueOrder,
  };
}

/** Glue of a fixed width. */
export function kern(width: number): KernNode {
  return { t: 'kern', width, height: 0, depth: 0 };
}

export function glue(width: number, stretch = 0, stretchOrder = 0, shrink = 0, shrinkOrder = 0): GlueNode {
  return { t: 'glue', width, stretch, stretchOrder, shrink, shrinkOrder, leader: null };
}

export function rule(width: number, height: number, depth: number): RuleNode {
  return { t: 'rule', width, height, depth };
}

/** The extent of a node along the list's direction (width in an hlist, height + depth in a vlist). */
function along(n: Node, vertical: boolean): number {
  if (n.t === 'glue' || n.t === 'kern') return n.width;
  return vertical ? n.height + n.depth : n.width;
}

/** The glue setting that brings `natural` to `size` (TeX's \hbox to / \vbox to). */
function setGlue(list: Node[], natural: number, size: number | undefined, box: BoxNode): void {
  if (size === undefined || size === natural) return;
  const excess = size - natural;
  const totals = [0, 0, 0, 0];
  for (let i = 0; i < list.length; i++) {
    const n = list[i];
    if (n.t !== 'glue') continue;
    if (excess > 0) totals[n.stretchOrder] += n.stretch;
    else totals[n.shrinkOrder] += n.shrink;
  }
  let order = 3;
  while (order > 0 && totals[order] === 0) order--;
  if (totals[order] === 0) return; // no glue to set: an underfull or overfull box, as TeX leaves it
  box.glueSign = excess > 0 ? 1 : -1;
  box.glueOrder = order;
  // Finite shrink never goes below the glue's shrink (TeX: overfull); infinite shrink does.
  box.glueRatio = Math.abs(excess) / totals[order];
  if (excess < 0 && order === 0) box.glueRatio = Math.min(1, box.glueRatio);
}

/** The width of glue `g` as set in `box`. */
export function setWidth(g: GlueNode, box: BoxNode): number {
  if (box.glueSign > 0 && g.stretchOrder === box.glueOrder) return g.width + box.glueRatio * g.stretch;
  if (box.glueSign < 0 && g.shrinkOrder === box.glueOrder) return g.width - box.glueRatio * g.shrink;
  return g.width;
}

/** `\hbox{list}` or `\hbox to size{list}`. */
export function hpack(list: Node[], size?: number): BoxNode {
  let w = 0,
    h = 0,
    d = 0;
  for (let i = 0; i < list.length; i++) {
    const n = list[i];
    w += n.width;
    if (n.t === 'char' || n.t === 'rule') {
      h = Math.max(h, n.height);
      d = Math.max(d, n.depth);
    } else if (n.t === 'hbox' || n.t === 'vbox') {
      h = Math.max(h, n.height - n.shift);
      d = Math.max(d, n.depth + n.shift);
    } else if (n.t === 'glue' && n.leader) {
      h = Math.max(h, n.leader.height);
      d = Math.max(d, n.leader.depth);
    }
  }
  const box: BoxNode = {
    t: 'hbox',
    width: size ?? w,
    height: h,
    depth: d,
    shift: 0,
    list,
    glueRatio: 0,
    glueSign: 0,
    glueOrder: 0,
  };
  setGlue(list, w, size, box);
  return box;
}

/**
 * `\vbox{list}` (`top` false: the baseline is the last box's) or `\vtop{list}` (the first's).
 * In the list, a box's `shift` moves it right (TeX's \moveright).
 */
export function vpack(list: Node[], top = false): BoxNode {
  let total = 0,
    w = 0,
    lastDepth = 0;
  for (let i = 0; i < list.length; i++) {
    const n = list[i];
    total += along(n, true);
    if (n.t === 'hbox' || n.t === 'vbox' || n.t === 'rule') {
      w = Math.max(w, n.width + (n.t === 'rule' ? 0 : n.shift));
      lastDepth = n.depth;
    } else lastDepth = 0;
  }
  // \vbox: depth is the last item's (0 after glue or a kern); \vtop: height is the first box's.
  const box: BoxNode = {
    t: 'vbox',
    width: w,
    height: total - lastDepth,
    depth: lastDepth,
    shift: 0,
    list,
    glueRatio: 0,
    glueSign: 0,
    glueOrder: 0,
  };
  if (top) {
    const first = list[0];
    const h = first && (first.t === 'hbox' || first.t === 'vbox' || first.t === 'rule') ? first.height : 0;
    box.height = h;
    box.depth = total - h;
  }
  return box;
}

/**
 * Lines stacked as TeX stacks boxes in vertical mode: the interline glue makes baselines
 * `baselineskip` apart, or leaves `lineskip` between the boxes when they would come closer
 * than `lineskiplimit` (0pt).
 */
export function stackLines(lines: BoxNode[], baselineskip: number, lineskip: number, top: boolean): BoxNode {
  const list: Node[] = [];
  let prevDepth: number | null = null;
  for (const l of lines) {
    if (prevDepth !== null) {
      const gap = baselineskip - prevDepth - l.height;
      list.push(kern(gap >= 0 ? gap : lineskip));
    }
    list.push(l);
    prevDepth = l.depth;
  }
  return vpack(list, top);
}

/** A box's dimensions without its ink (`\phantom`), or with some of them zero (`\hphantom`, `\vphantom`, `\smash`). */
export function phantom(b: BoxNode, kind: string): BoxNode {
  if (kind === 'smash') return { ...b, height: 0, depth: 0 };
  const empty = hpack([]);
  return {
    ...empty,
    width: kind === 'vphantom' ? 0 : b.width,
    height: kind === 'hphantom' ? 0 : b.height,
    depth: kind === 'hphantom' ? 0 : b.depth,
  };
}
