/**
 * Math mode, second half: a math list turned into boxes by the rules of The TeXbook's
 * Appendix G: the classes and spacing of atoms (rules 5, 6, 20), font kerns (14), characters
 * (17), over- and underlines (9, 10) and scripts (18); the constructs (rules 11-13, 15, 19) are
 * in math-constructs.ts. sigma_n are the math symbol font's parameters at the size of the
 * current style, xi_n the extension font's (sizes.ts).
 */
import { glue, hpack, kern, rule, shifted, vpack, type BoxNode, type Node } from './boxes.js';
import { accentBox, fraction, leftRight, operator, radical } from './math-constructs.js';
import { D, S, T, type Atom, type Field, type MathItem } from './math-items.js';
import { mathList } from './math-list.js';
import { cramp, fieldBox, sizeOf, subStyle, supStyle, symChar, type Ctx } from './math-style.js';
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

/** The box of a formula: `$...$` (text style) or `$$...$$` (display style). */
export function mathToBox(s: Setter, tokens: Token[], st: TextState, display: boolean): BoxNode {
  const z = scriptSizes(st.size);
  const c: Ctx = { s, st, z: [st.size, z[0], z[1]], hlist: toHlist };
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
  for (let i = 0; i < items.length; i++) {
    const it = items[i];
    if ('cls' in it) {
      const code = left === null ? '0' : SPACING[left][it.cls];
      if (code !== '0' && code !== '*') {
        const mu = sigma(6, sizeOf(style, c.z)) / 18;
        const script = style >= S;
        if (code === '2' || (code === '1' && !script)) out.push(kern(3 * mu));
        else if (code === '3' && !script) out.push(glue(4 * mu, 2 * mu, 0, 4 * mu, 0));
        else if (code === '4' && !script) out.push(glue(5 * mu, 5 * mu, 0, 0, 0));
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
