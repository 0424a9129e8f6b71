import { describe, expect, it } from 'vitest';
import { builtinMetrics, labelOffset, layoutLabel } from '../../src/figure/label-layout/index.js';

const L = (tex: string, zeroWidth = false) => layoutLabel(tex, { zeroWidth });

describe('label layout', () => {
  it('raises a superscript and lowers a subscript by the font parameters', () => {
    const x = L('$x$'),
      sup = L('$x^2$'),
      sub = L('$x_1$');
    expect(sup.height).toBeGreaterThan(x.height + 3);
    expect(sub.depth).toBeGreaterThan(1.2);
    const two = sup.glyphs.find((g) => g.ch === '2')!;
    expect(two.size).toBe(7);
    expect(two.y).toBeCloseTo(3.63, 1); // sigma_14 of the 10pt symbol font
  });

  it('stacks a fraction taller than its line, with a rule on the axis', () => {
    // Rule 15 in text style: the numerator raised by sigma_9 (3.94pt), the denominator lowered
    // by sigma_12 (3.45pt), both at least theta clear of the rule. latex gives \frac{a}{b} a
    // height of 6.95pt (sigma_9 + the height of a 7pt a) and a depth of 3.45pt (sigma_12): the
    // height of $ab$ (6.94pt, the b), but more than 10pt from top to bottom.
    const f = L('$\\frac{a}{b}$'),
      line = L('$ab$');
    expect(Math.abs(f.height - 6.95)).toBeLessThan(0.1);
    expect(Math.abs(f.depth - 3.45)).toBeLessThan(0.1);
    expect(f.height + f.depth).toBeGreaterThan(line.height + line.depth + 3);
    expect(f.rules).toHaveLength(1);
    expect(f.rules[0].y + f.rules[0].height / 2).toBeCloseTo(2.5, 1); // the axis height
  });

  it('sets operator names upright and letters italic, with TeX spacing', () => {
    const s = L('$\\sin x$');
    expect(s.glyphs.slice(0, 3).map((g) => [g.face, g.ch])).toEqual([
      ['rm', 's'],
      ['rm', 'i'],
      ['rm', 'n'],
    ]);
    expect(s.glyphs[3]).toMatchObject({ face: 'math', ch: '𝑥' });
    // a thin space (3mu = 1.667pt) between the Op and the Ord
    expect(s.glyphs[3].x - (s.glyphs[2].x + s.glyphs[2].width)).toBeCloseTo(10 / 6, 2);
    // a medium space around + and a thick one around =
    const p = L('$a+b=c$');
    const gap = (i: number) => p.glyphs[i + 1].x - (p.glyphs[i].x + p.glyphs[i].width);
    expect(gap(0)).toBeCloseTo(20 / 9, 2);
    expect(Math.abs(gap(2) - 25 / 9)).toBeLessThan(0.2); // b's italic correction comes first
  });

  it('sets glue: \\hskip, \\quad, \\hbox to with \\hss and \\hrulefill', () => {
    expect(L('\\hskip4pt x').glyphs[0].x).toBeCloseTo(4, 6);
    expect(L('a\\quad b').glyphs[1].x).toBeCloseTo(L('a').width + 10, 2);
    const rule = L('\\hbox to 1cm{\\hrulefill}');
    expect(rule.width).toBeCloseTo(28.45, 2);
    expect(rule.rules[0].width).toBeCloseTo(28.45, 2);
    // \TX: a box of width zero; \hss on both sides centres the text on the point
    const c = L('\\hss Square\\hss', true);
    expect(c.width).toBe(0);
    expect(c.glyphs[0].x).toBeCloseTo(-L('Square').width / 2, 6);
    expect(L('\\hss x', true).glyphs[0].x).toBeCloseTo(-L('x').width, 6);
  });

  it('stacks \\vbox lines with baselineskip and \\strut', () => {
    const v = L('\\vbox{\\hbox{ab}\\hbox{cd}}');
    const [a, c] = [v.glyphs[0], v.glyphs[2]];
    expect(a.y - c.y).toBeCloseTo(12, 6);
    const s = L('\\strut x');
    expect(s.height).toBeCloseTo(8.4, 6);
    expect(s.depth).toBeCloseTo(3.6, 6);
  });

  it('shows an unknown command as its name and warns', () => {
    const u = L('a \\foo{b}');
    expect(u.warnings).toEqual(['unknown command \\foo: shown as its name']);
    expect(
      u.glyphs
        .filter((g) => g.unknown)
        .map((g) => g.ch)
        .join(''),
    ).toBe('\\foo');
    expect(u.glyphs.at(-1)!.ch).toBe('b');
    expect(L('$\\frac{1}$').warnings).toEqual([]);
    expect(L('$x^$').warnings[0]).toMatch(/missing its argument/);
    expect(L('$x').warnings[0]).toMatch(/\$ is missing/);
    expect(L('\\hskip x').warnings[0]).toMatch(/dimension is missing/);
    expect(() => layoutLabel(3 as unknown as string)).toThrow(TypeError);
  });

  it('grows \\left( \\right) and sets display limits above and below', () => {
    const small = L('$(x)$');
    const big = L('$\\left(\\frac{a}{b}\\right)$');
    expect(big.height + big.depth).toBeGreaterThan(small.height + small.depth + 1.5);
    const t = L('$\\sum_{i=1}^n$'),
      d = L('$\\displaystyle\\sum_{i=1}^n$');
    expect(d.height).toBeGreaterThan(t.height + 5);
    expect(d.width).toBeLessThan(t.width);
  });

  it('kerns text as TeX does, and sets \\sf in the sans serif face', () => {
    // latex: \hbox{AV} is 13.8889pt (A and V, 7.5pt each, kerned by -1.1111pt), \hbox{To} 11.3889pt
    expect(L('AV').width).toBeCloseTo(13.889, 2);
    expect(L('To').width).toBeCloseTo(11.389, 2);
    expect(L('AV').width).toBeCloseTo(L('A').width + L('V').width - 1.111, 2);
    // no kern across a font change or in the typewriter face
    expect(L('A{\\bf V}').width).toBeCloseTo(L('A').width + L('\\bf V').width, 6);
    expect(L('\\tt AV').width).toBeCloseTo(2 * L('\\tt A').width, 6);
    // latex: \hbox{\sf Sans serif} 39.8334pt, \hbox{\textsf{Fig. 1}} 25.3056pt
    expect(L('\\sf Sans serif').width).toBeCloseTo(39.833, 1);
    expect(L('\\textsf{Fig. 1}').width).toBeCloseTo(25.306, 1);
    expect(new Set(L('\\sf Sans').glyphs.map((g) => g.face))).toEqual(new Set(['sf']));
    expect(L('$\\mathsf{A}x$').glyphs.map((g) => g.face)).toEqual(['sf', 'math']);
  });

  it('skews an accent over a math italic letter by its kern with the skewchar; \\widehat grows', () => {
    // latex: the ^ of $\hat{A}$ starts 2.639pt in (centred on the 7.5pt A, then 1.389pt right), so
    // its 5pt box is centred at 5.139pt; of $\hat x$ at 3.135pt
    const hat = builtinMetrics.glyph('math', 'ˆ')!;
    const centre = (tex: string) => {
      const g = L(tex).glyphs.find((u) => u.ch === 'ˆ')!;
      return g.x + (10 * (hat.left + hat.right) * (g.sx ?? 1)) / 2;
    };
    expect(Math.abs(centre('$\\hat{A}$') - 5.139)).toBeLessThan(0.05);
    expect(Math.abs(centre('$\\hat x$') - 3.135)).toBeLessThan(0.05);
    expect(L('$\\hat{AB}$').glyphs.find((u) => u.ch === 'ˆ')!.sx).toBeUndefined();
    expect(L('$\\widehat{AB}$').glyphs.find((u) => u.ch === 'ˆ')!.sx).toBeGreaterThan(1.5);
  });

  it("sets a prime as TeX's \\prime: its box and its ink where latex puts them", () => {
    // latex: $f'(x)$ is 7.518pt high (the prime's box: 0.556em of cmsy7 raised 3.63pt) and
    // $f'$ 8.778pt wide, $f$ 5.972pt: the 7pt prime adds 2.306pt and \scriptspace
    const l = L("$f'(x)$");
    expect(Math.abs(l.height - 7.518)).toBeLessThan(0.02);
    expect(Math.abs(L("$f'$").width - L('$f$').width - (8.778 - 5.972))).toBeLessThan(0.02);
    const g = l.glyphs.find((u) => u.ch === '\u2032')!;
    const ink = builtinMetrics.glyph('math', '\u2032', 7)!;
    // the drawn ink spans cmsy7's prime ink, 0.041 to 0.559em above the superscript's baseline
    expect(g.y + ink.bottom * 7 * g.sy! - 3.63).toBeCloseTo(0.041 * 7, 2);
    expect(g.y + ink.top * 7 * g.sy! - 3.63).toBeCloseTo(0.559 * 7, 2);
  });

  it('places boxes as \\LTX \\RTX \\CTX \\TX and \\rotateRTX do', () => {
    const box = { width: 10, height: 7, depth: 3 };
    expect(labelOffset(box, 'left')).toEqual({ dx: -10, dy: -2 });
    expect(labelOffset(box, 'right')).toEqual({ dx: 0, dy: -2 });
    expect(labelOffset(box, 'center')).toEqual({ dx: -5, dy: -2 });
    expect(labelOffset(box, 'rotate')).toEqual({ dx: 0, dy: 0 });
  });
});
