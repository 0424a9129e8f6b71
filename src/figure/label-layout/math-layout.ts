/**
 * Math mode, second half: a math list turned into boxes by the rules of The TeXbook's
 * Appendix G. Rule numbers are the TeXbook's; sigma_n are the math symbol font's parameters
 * at the size of the current style, xi_n the extension font's (sizes.ts).
 */
import {
  hpack,
  kern,
  phantom,
  rule,
  scaledChar,
  shifted,
  vpack,
  type BoxNode,
  type CharNode,
  type Node,
} from './boxes.js';
import { bigOperator, delimiterBox, primeChar, radicalSign } from './delimiters.js';
import { D, S, SS, T, type Atom, type Field, type Fraction, type LeftRight, type MathItem } from './math-items.js';
import { mathList } from './math-list.js';
import type { FaceId } from './metrics.js';
import type { Setter, TextState } from './setter.js';
import { scriptSizes, sigma, xi } from './sizes.js';
import { Bin, Close, Inner, Op, Open, Ord, Punct, Rel, type MathClass } from './symbols.js';
import type { Token } from './tokens.js';

/**
 * Spacing between atoms (The TeXbook, chapter 18; tex.web's math_spacing): row the left class,
 * column the right (Ord Op Bin Rel Open Close Punct Inner); 0 none, 1 thin in non-script
 * styles only, 2 thin, 3 medium in non-script styles, 4 thick in non-script styles.
 */
const SPACING = ['02340001', '22*40001', '33**3**3', '44*04004', '00*00000', '02340001', '11*11111', '12341011'];

/** The classes after which a Bin is an Ord (rule 5), as a bit set. */
const NOT_BEFORE_BIN = (1 << Bin) | (1 << Op) | (1 << Rel) | (1 << Open) | (1 << Punct);

const SCRIPT_SPACE = 0.5; // \scriptspace
const DELIMITER_FACTOR = 901; // \delimiterfactor
const DELIMITER_SHORTFALL = 5; // \delimitershortfall, pt

/** Sizes of a formula: text, script and scriptscript, pt. */
type Sizes = readonly [number, number, number];

const sizeOf = (style: number, z: Sizes): number => z[Math.min(2, Math.max(0, (style >> 1) - 1))];
const cramp = (style: number): number => style | 1;
const supStyle = (style: number): number => (style < S ? S : SS) | (style & 1);
const subStyle = (style: number): number => cramp(supStyle(style));
const numStyle = (style: number): number => (style < T ? T : style < S ? S : SS) | (style & 1);
const denStyle = (style: number): number => cramp(numStyle(style));

interface Ctx {
  s: Setter;
  st: TextState;
  z: Sizes;
}

/** The box of a formula: `$...$` (text style) or `$$...$$` (display style). */
export function mathToBox(s: Setter, tokens: Token[], st: TextState, display: boolean): BoxNode {
  const [sc, ss] = scriptSizes(st.size);
  const c: Ctx = { s, st, z: [st.size, sc, ss] };
  return hpack(toHlist(c, mathList(s, tokens, st), display ? D : T));
}

/** One atom after the first pass: its class and its box. */
interface Done {
  cls: MathClass;
  box: BoxNode;
  style: number;
}

/** Rules 1-20: the list to an hlist in `style`. */
function toHlist(c: Ctx, list: MathItem[], style0: number): Node[] {
  let style = style0;
  const items: (Done | Node | { style: number })[] = [];
  let prev: Done | null = null;
  for (let i = 0; i < list.length; i++) {
    const item = list[i];
    if (item.k === 'style') {
      style = item.style;
      items.push({ style });
      continue;
    }
    if (item.k === 'glue') {
      if (item.nonscript && style >= S) continue;
      const mu = sigma(6, sizeOf(style, c.z)) / 18;
      const n = item.node;
      items.push(
        item.mu
          ? n.t === 'kern'
            ? kern(n.width * mu)
            : {
                ...n,
                width: n.width * mu,
                stretch: n.stretchOrder ? n.stretch : n.stretch * mu,
                shrink: n.shrinkOrder ? n.shrink : n.shrink * mu,
              }
          : n,
      );
      continue;
    }
    let cls: MathClass = item.k === 'atom' ? item.cls : item.k === 'leftright' && item.fixed ? item.fixed.cls : Inner;
    // Rules 5 and 6: a Bin with nothing binary about it is an Ord.
    if (cls === Bin && (!prev || ((1 << prev.cls) & NOT_BEFORE_BIN) !== 0)) cls = Ord;
    if (prev && prev.cls === Bin && (cls === Rel || cls === Close || cls === Punct)) prev.cls = Ord;
    let box: BoxNode;
    let fontKern = 0;
    if (item.k === 'atom') {
      // Rule 14: a character followed by one of its font is kerned with it
      const next = sameFontNext(item, list[i + 1]);
      box = atom(c, item, style, next !== null);
      if (next) fontKern = kernBetween(c, item.nucleus as Sym, next, style);
    } else box = item.k === 'frac' ? fraction(c, item, style) : leftRight(c, item, style);
    const d: Done = { cls, box, style };
    items.push(d);
    prev = d;
    if (fontKern !== 0) items.push(kern(fontKern));
  }
  if (prev && prev.cls === Bin) prev.cls = Ord;
  // Rule 20: the spacing between atoms, in the style where the right one stands.
  const out: Node[] = [];
  let left: MathClass | null = null;
  style = style0;
  for (const it of items) {
    if ('cls' in it) {
      const code = left === null ? '0' : SPACING[left][it.cls];
      if (code !== '0' && code !== '*') {
        const mu = sigma(6, sizeOf(style, c.z)) / 18;
        const script = style >= S;
        if (code === '2' || (code === '1' && !script)) out.push(kern(3 * mu));
        else if (code === '3' && !script)
          out.push({ t: 'glue', width: 4 * mu, stretch: 2 * mu, stretchOrder: 0, shrink: 4 * mu, shrinkOrder: 0 });
        else if (code === '4' && !script)
          out.push({ t: 'glue', width: 5 * mu, stretch: 5 * mu, stretchOrder: 0, shrink: 0, shrinkOrder: 0 });
      }
      out.push(it.box);
      left = it.cls;
    } else if ('t' in it) out.push(it);
    else style = it.style;
  }
  return out;
}

/** A math character: the nucleus of an atom that is one symbol. */
type Sym = Extract<Field, { k: 'sym' }>;

/** Whether atom `a` is a plain character, with nothing attached (an Ord of TeX's, not an accent, radical or over/underline noad). */
function plainChar(a: Atom): boolean {
  return a.nucleus?.k === 'sym' && !a.sup && !a.sub && !a.accent && !a.radical && !a.over && !a.big;
}

/**
 * Rule 14 (TeX's make_ord): when `a` is a plain Ord character and the next item an atom of
 * class Ord to Punct whose nucleus is a character of the same face, that character; else null.
 */
function sameFontNext(a: Atom, next: MathItem | undefined): Sym | null {
  if (a.cls !== Ord || !plainChar(a) || next?.k !== 'atom' || next.cls === Inner) return null;
  const n = next.nucleus;
  if (n?.k !== 'sym' || next.accent || next.radical || next.over || next.big) return null;
  return n.face === (a.nucleus as Sym).face ? n : null;
}

/** The font's kern between two characters of one face in `style`, pt. */
function kernBetween(c: Ctx, left: Sym, right: Sym, style: number): number {
  const size = sizeOf(style, c.z);
  return (c.s.metrics.kern?.(left.face, left.ch, right.ch, size) ?? 0) * size;
}

/** The box of a math symbol: the prime is TeX's (see primeChar), the others the face's. */
function symChar(c: Ctx, face: FaceId, ch: string, size: number): CharNode {
  return face === 'math' && ch === '\u2032' ? primeChar(c.s, size) : c.s.char(face, ch, size);
}

/** A field in a style as a box (TeX's clean_box). */
function fieldBox(c: Ctx, f: Field | null, style: number): BoxNode {
  if (!f) return hpack([]);
  const size = sizeOf(style, c.z);
  switch (f.k) {
    case 'sym': {
      const ch = symChar(c, f.face, f.ch, size);
      return hpack(ch.italic ? [ch, kern(ch.italic)] : [ch]);
    }
    case 'list': {
      const nodes = toHlist(c, f.list, style);
      // a box holding one box is that box (TeX's clean_box unwraps it)
      if (nodes.length === 1 && nodes[0].t === 'hbox' && nodes[0].shift === 0) return nodes[0];
      return hpack(nodes);
    }
    case 'text':
      return hpack(c.s.textList(f.tokens, f.scaled ? { ...f.st, size } : f.st));
    case 'phantom':
      return phantom(hpack(toHlist(c, f.list, style)), f.kind);
  }
}

/**
 * Rules 9-18 for one atom: its nucleus (overline, underline, radical, accent, operator) with its
 * scripts. `textChar`: a character followed by one of its font (rule 14), which in a text face
 * takes no italic correction (TeX's math_text_char in a font with interword space).
 */
function atom(c: Ctx, a: Atom, style: number, textChar = false): BoxNode {
  const size = sizeOf(style, c.z);
  const theta = xi(8, c.z[0]);
  let delta = 0;
  let x: BoxNode;
  let charBox = false;
  if (a.over === 'overline') {
    // Rule 9: kern theta, rule theta, kern 3 theta above the nucleus in the cramped style
    const b = fieldBox(c, a.nucleus, cramp(style));
    x = vpack([kern(theta), rule(b.width, theta, 0), kern(3 * theta), b]);
  } else if (a.over === 'underline') {
    // Rule 10
    const b = fieldBox(c, a.nucleus, style);
    x = vpack([b, kern(3 * theta), rule(b.width, theta, 0), kern(theta)], true);
  } else if (a.radical) x = radical(c, a, style);
  else if (a.accent) x = accentBox(c, a, style);
  else if (a.cls === Op) {
    const r = operator(c, a, style);
    if (r.limits) return r.box;
    x = r.box;
    delta = r.delta;
  } else if (a.nucleus?.k === 'sym') {
    // Rule 17: a character; its italic correction goes after it when there is no subscript
    const ch = symChar(c, a.nucleus.face, a.nucleus.ch, size);
    if (textChar && a.nucleus.face !== 'math') ch.italic = 0;
    x = hpack(ch.italic && !a.sub ? [ch, kern(ch.italic)] : [ch]);
    if (a.sub) delta = ch.italic;
    charBox = true;
  } else x = fieldBox(c, a.nucleus, style);
  if (!a.sup && !a.sub) return x;
  return scripts(c, x, a, style, delta, charBox);
}

/** Rule 18: superscript and subscript attached to the nucleus box `x`. */
function scripts(c: Ctx, x: BoxNode, a: Atom, style: number, delta: number, charBox: boolean): BoxNode {
  const size = sizeOf(style, c.z);
  const scriptSize = sizeOf(supStyle(style), c.z);
  const s5 = Math.abs(sigma(5, size));
  const theta = xi(8, c.z[0]);
  // 18a: a character's scripts start from 0; a box's from its height and depth less the drops
  let u = charBox ? 0 : x.height - sigma(18, scriptSize);
  let v = charBox ? 0 : x.depth + sigma(19, scriptSize);
  const parts: Node[] = [x];
  if (!a.sup) {
    // 18b: subscript alone
    const sub = fieldBox(c, a.sub, subStyle(style));
    v = Math.max(v, sigma(16, size), sub.height - (4 / 5) * s5);
    parts.push(shifted(hpack([sub, kern(SCRIPT_SPACE)]), v));
    return hpack(parts);
  }
  // 18c: superscript
  const sup = fieldBox(c, a.sup, supStyle(style));
  const p = style === D ? sigma(13, size) : style & 1 ? sigma(15, size) : sigma(14, size);
  u = Math.max(u, p, sup.depth + s5 / 4);
  const supBox = hpack([sup, kern(SCRIPT_SPACE)]);
  if (!a.sub) {
    parts.push(shifted(supBox, -u));
    return hpack(parts);
  }
  // 18e: both, one above the other, at least 4 theta apart
  const sub = fieldBox(c, a.sub, subStyle(style));
  const subBox = hpack([sub, kern(SCRIPT_SPACE)]);
  v = Math.max(v, sigma(17, size));
  const gap = 4 * theta - (u - sup.depth - (sub.height - v));
  if (gap > 0) {
    v += gap;
    const psi = (4 / 5) * s5 - (u - sup.depth);
    if (psi > 0) {
      u += psi;
      v -= psi;
    }
  }
  // the superscript sits delta to the right of the subscript (the nucleus's italic correction)
  const stack = vpack([shifted(supBox, delta), kern(u - sup.depth - (sub.height - v)), subBox]);
  stack.height = u + sup.height;
  stack.depth = v + sub.depth;
  stack.width = Math.max(supBox.width + delta, subBox.width);
  parts.push(stack);
  return hpack(parts);
}

/** Rule 13: a big operator or an operator name, centred on the axis; with limits above and below (13a). */
function operator(c: Ctx, a: Atom, style: number): { box: BoxNode; delta: number; limits: boolean } {
  const size = sizeOf(style, c.z);
  let x: BoxNode;
  let delta = 0;
  const sym = a.nucleus?.k === 'sym' ? a.nucleus : null;
  const big = sym && a.big ? bigOperator(c.s, sym.ch, style < T, c.z[0]) : null;
  if (big) {
    delta = big.italic;
    const body: Node[] = [big];
    if (delta && (!a.sub || a.limits === true || (a.limits === null && style < T))) body.push(kern(delta));
    x = hpack(body);
    x.shift = (x.height - x.depth) / 2 - sigma(22, size);
    x = hpack([x]);
  } else x = fieldBox(c, a.nucleus, style);
  const limits = a.limits === true || (a.limits === null && style < T);
  if (!limits || (!a.sup && !a.sub)) return { box: x, delta: limits ? 0 : delta, limits: false };
  // 13a: limits centred above and below, delta/2 apart
  const sup = a.sup ? fieldBox(c, a.sup, supStyle(style)) : null;
  const sub = a.sub ? fieldBox(c, a.sub, subStyle(style)) : null;
  const w = Math.max(x.width, sup?.width ?? 0, sub?.width ?? 0);
  const centred = (b: BoxNode, dx: number): BoxNode => shifted(b, (w - b.width) / 2 + dx);
  const ext = c.z[0];
  const list: Node[] = [];
  if (sup) list.push(kern(xi(13, ext)), centred(sup, delta / 2), kern(Math.max(xi(9, ext), xi(11, ext) - sup.depth)));
  list.push(centred(x, 0));
  let depth = x.depth;
  if (sub) {
    const gap = Math.max(xi(10, ext), xi(12, ext) - sub.height);
    list.push(kern(gap), centred(sub, -delta / 2), kern(xi(13, ext)));
    depth += gap + sub.height + sub.depth + xi(13, ext);
  }
  const box = vpack(list);
  box.width = w;
  // the vbox's baseline is the operator's: its height is all above, its depth all below
  let above = x.height;
  if (sup) above += xi(13, ext) + Math.max(xi(9, ext), xi(11, ext) - sup.depth) + sup.height + sup.depth;
  box.height = above;
  box.depth = depth;
  return { box: hpack([box]), delta: 0, limits: true };
}

/** Rule 11: a radical sign of the body's size with the rule above the body; plain TeX's `\root` for a degree. */
function radical(c: Ctx, a: Atom, style: number): BoxNode {
  const size = sizeOf(style, c.z);
  const x = fieldBox(c, a.nucleus, cramp(style));
  const theta = xi(8, c.z[0]);
  const phi = style < T ? Math.abs(sigma(5, size)) : theta;
  let clr = theta + phi / 4;
  const y = radicalSign(c.s, size, c.z[0], x.height + x.depth + clr + theta);
  const t = y.height; // the rule is as thick as the sign's height above its baseline
  const extra = y.depth - (x.height + x.depth + clr);
  if (extra > 0) clr += extra / 2;
  const sign = shifted(hpack([y]), -(x.height + clr));
  const body = vpack([kern(t), rule(x.width, t, 0), kern(clr), x]);
  const root = hpack([sign, body]);
  const degree = a.radical!.degree;
  if (!degree) return root;
  // \root: the degree in scriptscript style, raised by 0.6 of the radical's height less depth
  const mu = sigma(6, size) / 18;
  const r = hpack(toHlist(c, degree, SS));
  return hpack([kern(5 * mu), shifted(r, -0.6 * (root.height - root.depth)), kern(-10 * mu), root]);
}

/** The character of a field that is one symbol (`x`, `{x}`), else null. */
function singleSymbol(f: Field | null): string | null {
  if (f?.k === 'sym') return f.ch;
  if (f?.k !== 'list' || f.list.length !== 1) return null;
  const a = f.list[0];
  return a.k === 'atom' && !a.sup && !a.sub && !a.accent && !a.radical && !a.over ? singleSymbol(a.nucleus) : null;
}

/** Rule 12: an accent centred over the nucleus, lowered by the smaller of its height and the x-height. */
function accentBox(c: Ctx, a: Atom, style: number): BoxNode {
  const size = sizeOf(style, c.z);
  const x = fieldBox(c, a.nucleus, cramp(style));
  const acc = c.s.char('math', a.accent!, size);
  const g = c.s.metrics.glyph('math', a.accent!, size);
  const delta = Math.min(x.height, Math.abs(sigma(5, size)));
  // the accent's ink centred on the nucleus's (TeX centres the accent's box; the same for symmetric accents)
  const inkMid = g ? ((g.left + g.right) / 2) * size : acc.width / 2;
  const wide = a.wide ? Math.max(1, Math.min(3, (0.9 * x.width) / Math.max(1e-6, acc.width))) : 1;
  const accNode = wide > 1 ? scaledChar(acc, acc.width * wide, acc.height, acc.depth, acc.italic, wide, 1, 0) : acc;
  // over one character, TeX moves the accent right by the character's skew (its kern with the skewchar)
  const one = singleSymbol(a.nucleus);
  const skew = one ? (c.s.metrics.skew?.(one) ?? 0) * size : 0;
  const accBox = shifted(hpack([accNode]), x.width / 2 - inkMid * wide + skew);
  const box = vpack([accBox, kern(-delta), x]);
  box.width = x.width;
  return box;
}

/** Rule 15: a generalized fraction, with its delimiters (or null delimiters) on either side. */
function fraction(c: Ctx, f: Fraction, style0: number): BoxNode {
  const style = f.style ?? style0;
  const size = sizeOf(style, c.z);
  const theta = f.thickness ?? xi(8, c.z[0]);
  const x = fieldBox(c, { k: 'list', list: f.num }, numStyle(style));
  const z = fieldBox(c, { k: 'list', list: f.den }, denStyle(style));
  const display = style < T;
  let u = display ? sigma(8, size) : theta !== 0 ? sigma(9, size) : sigma(10, size);
  let v = display ? sigma(11, size) : sigma(12, size);
  const axis = sigma(22, size);
  if (theta === 0) {
    // 15c: no rule: numerator and denominator at least 7 or 3 xi_8 apart
    const phi = display ? 7 * xi(8, c.z[0]) : 3 * xi(8, c.z[0]);
    const psi = u - x.depth - (z.height - v);
    if (psi < phi) {
      u += (phi - psi) / 2;
      v += (phi - psi) / 2;
    }
  } else {
    // 15d: clearances of 3 theta (display) or theta from the rule on the axis
    const phi = display ? 3 * theta : theta;
    const up = u - x.depth - (axis + theta / 2);
    if (up < phi) u += phi - up;
    const down = axis - theta / 2 - (z.height - v);
    if (down < phi) v += phi - down;
  }
  const w = Math.max(x.width, z.width);
  const list: Node[] = [shifted(x, (w - x.width) / 2)];
  if (theta !== 0) {
    list.push(kern(u - x.depth - (axis + theta / 2)), rule(w, theta, 0), kern(axis - theta / 2 - (z.height - v)));
  } else list.push(kern(u - x.depth - (z.height - v)));
  list.push(shifted(z, (w - z.width) / 2));
  const stack = vpack(list);
  stack.height = u + x.height;
  stack.depth = v + z.depth;
  stack.width = w;
  // 15e: delimiters of size sigma_20 (display) or sigma_21
  const dsize = display ? sigma(20, size) : sigma(21, size);
  const left = delimiterBox(c.s, f.left ?? '.', size, c.z[0], dsize);
  const right = delimiterBox(c.s, f.right ?? '.', size, c.z[0], dsize);
  return hpack([left, stack, right]);
}

/** Rule 19: `\left ... \right`, the delimiters grown to cover the inner list around the axis. */
function leftRight(c: Ctx, lr: LeftRight, style: number): BoxNode {
  const size = sizeOf(style, c.z);
  const axis = sigma(22, size);
  const inner = lr.fixed ? hpack([rule(0, lr.fixed.height * (c.z[0] / 10), 0)]) : hpack(toHlist(c, lr.list, style));
  const half = Math.max(inner.height - axis, inner.depth + axis);
  const needed = Math.max((half / 500) * DELIMITER_FACTOR, 2 * half - DELIMITER_SHORTFALL);
  const left = delimiterBox(c.s, lr.left, size, c.z[0], needed);
  if (lr.fixed) return hpack([left]);
  const right = delimiterBox(c.s, lr.right, size, c.z[0], needed);
  // the inner list's atoms are spaced as an Inner atom's contents: Open ... Close
  return hpack([left, ...inner.list, right]);
}
