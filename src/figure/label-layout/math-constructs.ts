/**
 * The constructs of a formula, by the rules of The TeXbook's Appendix G: big operators and
 * operator names with their limits (rule 13), radicals (11), accents (12), generalized fractions
 * (15) and `\left ... \right` (19). sigma_n are the math symbol font's parameters at the size
 * of the current style, xi_n the extension font's (sizes.ts).
 */
import { hpack, kern, rule, scaledChar, shifted, vpack, type BoxNode, type Node } from './boxes.js';
import { bigOperator, delimiterBox, radicalSign } from './delimiters.js';
import { SS, T, type Atom, type Field, type Fraction, type LeftRight } from './math-items.js';
import { cramp, denStyle, fieldBox, numStyle, sizeOf, subStyle, supStyle, type Ctx } from './math-style.js';
import { sigma, xi } from './sizes.js';

const DELIMITER_FACTOR = 901; // \delimiterfactor
const DELIMITER_SHORTFALL = 5; // \delimitershortfall, pt

/** Rule 13: a big operator or an operator name, centred on the axis; with limits above and below (13a). */
export function operator(c: Ctx, a: Atom, style: number): { box: BoxNode; delta: number; limits: boolean } {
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
export function radical(c: Ctx, a: Atom, style: number): BoxNode {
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
  const r = hpack(c.hlist(c, degree, SS));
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
export function accentBox(c: Ctx, a: Atom, style: number): BoxNode {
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
export function fraction(c: Ctx, f: Fraction, style0: number): BoxNode {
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
export function leftRight(c: Ctx, lr: LeftRight, style: number): BoxNode {
  const size = sizeOf(style, c.z);
  const axis = sigma(22, size);
  const inner = lr.fixed ? hpack([rule(0, lr.fixed.height * (c.z[0] / 10), 0)]) : hpack(c.hlist(c, lr.list, style));
  const half = Math.max(inner.height - axis, inner.depth + axis);
  const needed = Math.max((half / 500) * DELIMITER_FACTOR, 2 * half - DELIMITER_SHORTFALL);
  const left = delimiterBox(c.s, lr.left, size, c.z[0], needed);
  if (lr.fixed) return hpack([left]);
  const right = delimiterBox(c.s, lr.right, size, c.z[0], needed);
  // the inner list's atoms are spaced as an Inner atom's contents: Open ... Close
  return hpack([left, ...inner.list, right]);
}
