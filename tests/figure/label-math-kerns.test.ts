import { describe, expect, it } from 'vitest';
import { builtinMetrics, layoutLabel } from '../../src/figure/label-layout/index.js';

const W = (tex: string) => layoutLabel(tex).width;

// TeX's widths for comparison (plain TeX with Computer Modern, \setbox0\hbox{...}\showthe\wd0):
// $df$ 9.51045pt and $d{}f$ 11.17712pt (cmmi10 kerns d with f by -0.166667em);
// $x^{df}$ 13.77055pt and $x^{d{}f}$ 15.06223pt (cmmi7: -0.184525em of 7pt);
// $V,$ 9.16667pt and $V{},$ 10.83334pt; $d_1f$ and $d_1{}f$ both 15.66325pt.
describe('kerns in math (The TeXbook, Appendix G, rule 14)', () => {
  it('kerns two math italic characters as the math italic font does', () => {
    expect(builtinMetrics.kern!('math', '𝑑', '𝑓', 10)).toBeCloseTo(-0.167, 3);
    expect(W('$d{}f$') - W('$df$')).toBeCloseTo(1.667, 2);
    const df = layoutLabel('$df$').glyphs,
      apart = layoutLabel('$d{}f$').glyphs;
    expect(df.map((g) => g.ch)).toEqual(['𝑑', '𝑓']);
    // the f moves left by the kern; the d stays
    expect(df[0].x).toBe(apart[0].x);
    expect(apart[1].x - df[1].x).toBeCloseTo(1.667, 2);
  });

  it('uses the kern of the script design in a superscript', () => {
    expect(W('$x^{d{}f}$') - W('$x^{df}$')).toBeCloseTo(0.184525 * 7, 2);
  });

  it('kerns a letter with the punctuation of the math italic font', () => {
    expect(W('$V{},$') - W('$V,$')).toBeCloseTo(1.667, 2);
    expect(W('$x{}/$') - W('$x/$')).toBeCloseTo(0, 6); // x has no kern with the slash
  });

  it('does not kern across scripts, groups, spaces or faces', () => {
    expect(W('$d_1f$')).toBeCloseTo(W('$d_1{}f$'), 6);
    expect(W('$d\\,f$') - W('$d{}\\,f$')).toBeCloseTo(0, 6);
    expect(W('$d\\hat f$')).toBeGreaterThan(W('$df$') + 1); // an accent noad is not a character
    expect(W('$d\\mathrm{f}$')).toBeCloseTo(W('$d{}\\mathrm{f}$'), 6); // math italic, then roman
    expect(W('$\\sum f$')).toBeCloseTo(W('$\\sum{}f$'), 6); // a big operator is of another font
  });

  it('kerns two characters of one text face in math with that face', () => {
    // \mathrm{AV}: the roman face's kern, as TeX kerns two characters of one font
    expect(W('$\\mathrm{A}{}\\mathrm{V}$') - W('$\\mathrm{AV}$')).toBeCloseTo(
      -builtinMetrics.kern!('rm', 'A', 'V') * 10,
      6,
    );
    expect(builtinMetrics.kern!('rm', 'A', 'V')).toBeLessThan(0);
  });

  it('has no kerns with metrics that have none', () => {
    const plain = { glyph: builtinMetrics.glyph };
    expect(layoutLabel('$df$', { metrics: plain }).width).toBeCloseTo(W('$d{}f$'), 6);
  });
});
