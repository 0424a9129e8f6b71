/**
 * What the rules of Appendix G share: the styles (D, T, S, SS and their cramped forms) and the
 * sizes they set in, the context of a formula being set, and a field set as a box (TeX's
 * clean_box). The list-to-hlist conversion (math-layout.ts) is given in the context, so that
 * the constructs (math-constructs.ts) set their parts without importing it back.
 */
import { hpack, kern, phantom, type BoxNode, type CharNode, type Node } from './boxes.js';
import { primeChar } from './delimiters.js';
import { S, SS, T, type Field, type MathItem } from './math-items.js';
import type { FaceId } from './metrics.js';
import type { Setter, TextState } from './setter.js';

/** Sizes of a formula: text, script and scriptscript, pt. */
export type Sizes = readonly [number, number, number];

export const sizeOf = (style: number, z: Sizes): number => z[Math.min(2, Math.max(0, (style >> 1) - 1))];
export const cramp = (style: number): number => style | 1;
export const supStyle = (style: number): number => (style < S ? S : SS) | (style & 1);
export const subStyle = (style: number): number => cramp(supStyle(style));
export const numStyle = (style: number): number => (style < T ? T : style < S ? S : SS) | (style & 1);
export const denStyle = (style: number): number => cramp(numStyle(style));

/** A formula being set: the setter, the text state, its three sizes, and the rules' list-to-hlist conversion. */
export interface Ctx {
  s: Setter;
  st: TextState;
  z: Sizes;
  hlist: (c: Ctx, list: MathItem[], style: number) => Node[];
}

/** The box of a math symbol: the prime is TeX's (see primeChar), the others the face's. */
export function symChar(c: Ctx, face: FaceId, ch: string, size: number): CharNode {
  return face === 'math' && ch === '\u2032' ? primeChar(c.s, size) : c.s.char(face, ch, size);
}

/** A field in a style as a box (TeX's clean_box). */
export function fieldBox(c: Ctx, f: Field | null, style: number): BoxNode {
  if (!f) return hpack([]);
  const size = sizeOf(style, c.z);
  switch (f.k) {
    case 'sym': {
      const ch = symChar(c, f.face, f.ch, size);
      return hpack(ch.italic ? [ch, kern(ch.italic)] : [ch]);
    }
    case 'list': {
      const nodes = c.hlist(c, f.list, style);
      // a box holding one box is that box (TeX's clean_box unwraps it)
      if (nodes.length === 1 && nodes[0].t === 'hbox' && nodes[0].shift === 0) return nodes[0];
      return hpack(nodes);
    }
    case 'text':
      return hpack(c.s.textList(f.tokens, f.scaled ? { ...f.st, size } : f.st));
    case 'phantom':
      return phantom(hpack(c.hlist(c, f.list, style)), f.kind);
  }
}
