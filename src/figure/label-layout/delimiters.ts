/**
 * Characters that grow: delimiters and radical signs chosen as TeX's var_delimiter chooses them
 * (The TeXbook, Appendix G, rule 19, and \S 706-717 of tex.web: the small character, then each
 * larger size of the extension font, then an extensible one built to the size needed), and the
 * big operators in their text and display sizes. A grown glyph is drawn as the base glyph
 * scaled into the size's box.
 */
import { hpack, kern, scaledChar, type BoxNode, type CharNode } from './boxes.js';
import { BIG_OPS, DELIMITERS } from './metrics-data.js';
import type { Setter } from './setter.js';
import { designOf } from './metrics.js';
import { sigma } from './sizes.js';

/** The base glyph of `ch` scaled to fill a box of width `w`, height `h`, depth `d` (pt). */
function grown(s: Setter, ch: string, size: number, w: number, h: number, d: number, uniform: boolean): CharNode {
  const base = s.char('math', ch, size);
  const g = s.metrics.glyph('math', ch, size);
  const inkTop = (g?.top ?? 0.75) * size,
    inkBottom = (g?.bottom ?? -0.25) * size;
  const sy = (h + d) / Math.max(1e-6, inkTop - inkBottom);
  const sx = uniform ? sy : Math.max(1, w / Math.max(1e-6, base.width));
  // the scaled ink runs from -d to h: its baseline sits `raise` above the box's
  const raise = h - sy * inkTop;
  return scaledChar(base, Math.max(w, base.width * sx), h, d, 0, sx, sy, raise);
}

/**
 * A delimiter box at least `needed` pt in height plus depth (or the largest there is), centred
 * on the axis of `size`; '.' is the null delimiter (\nulldelimiterspace, 1.2pt).
 * `extSize` is the size of the extension font (the text size: TeX's cmex10 at every style).
 */
export function delimiterBox(s: Setter, ch: string, size: number, extSize: number, needed: number): BoxNode {
  if (ch === '.') return hpack([kern(1.2)]);
  const small = s.char('math', ch, size);
  let best: CharNode = small;
  const spec = DELIMITERS[ch];
  if (small.height + small.depth < needed && spec) {
    const { sizes } = spec;
    const k = extSize / 1000;
    // the first size tall enough, else the largest (or, for an extensible one, built to the need)
    let i = 0;
    while (i + 3 < sizes.length && (sizes[i + 1] + sizes[i + 2]) * k < needed) i += 3;
    const enough = i < sizes.length && (sizes[i + 1] + sizes[i + 2]) * k >= needed;
    if (enough || !spec.ext) {
      if (i < sizes.length) best = grown(s, ch, size, sizes[i] * k, sizes[i + 1] * k, sizes[i + 2] * k, false);
    } else {
      const [w, hl] = sizes.length
        ? [sizes[sizes.length - 3] * k, sizes[sizes.length - 2] * k]
        : [small.width, small.height];
      const h = Math.min(hl, needed / 2);
      best = grown(s, ch, size, w, h, needed - h, false);
    }
  }
  const b = hpack([best]);
  // centred on the axis: (height - depth) / 2 is the axis height
  b.shift = (b.height - b.depth) / 2 - sigma(22, size);
  return b;
}

/** A radical sign for a body of `needed` pt (height plus depth): not shifted (the radical rule places it). */
export function radicalSign(s: Setter, size: number, extSize: number, needed: number): CharNode {
  const b = delimiterBox(s, '√', size, extSize, needed);
  return b.list[0] as CharNode;
}

/** A big operator at the text or display size of the extension font, or null if it is not one. */
export function bigOperator(s: Setter, ch: string, display: boolean, extSize: number): CharNode | null {
  const m = BIG_OPS[ch];
  if (!m) return null;
  const o = display ? 4 : 0;
  const w = (m[o] / 1000) * extSize,
    h = (m[o + 1] / 1000) * extSize,
    d = (m[o + 2] / 1000) * extSize,
    ic = (m[o + 3] / 1000) * extSize;
  const g = grown(s, ch, extSize, w, h, d, true);
  // the drawn glyph spans the operator's width and its italic correction
  const base = s.char('math', ch, extSize).width;
  return scaledChar(g, w, g.height, g.depth, ic, (w + ic) / Math.max(1e-6, base), g.sy, g.raise);
}

/** TeX's \prime (cmsy, from its AFM files): the advance at the 10, 7 and 5pt designs, and its ink's bottom and top (em). */
const PRIME = { width: [0.275, 0.329, 0.44], bottom: 0.041, top: 0.559 };

/**
 * The prime of `f'`: TeX's \prime is a tall glyph made for superscripts, the Unicode prime
 * (U+2032) a small one already raised for the base line. The box is TeX's (its advance, height
 * 0.556em, no depth); the drawn glyph is the face's prime scaled and lowered so that its ink
 * fills TeX's ink.
 */
export function primeChar(s: Setter, size: number): CharNode {
  const base = s.char('math', '\u2032', size);
  const g = s.metrics.glyph('math', '\u2032', size);
  if (!g || !(g.top > g.bottom)) return base;
  const k = (PRIME.top - PRIME.bottom) / (g.top - g.bottom);
  return scaledChar(
    base,
    PRIME.width[designOf(size)] * size,
    0.556 * size,
    0,
    0,
    k,
    k,
    (PRIME.bottom - k * g.bottom) * size,
  );
}
