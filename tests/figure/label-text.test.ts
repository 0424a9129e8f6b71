import { describe, expect, it } from 'vitest';
import { texToText } from '../../src/figure/label-text.js';

describe('texToText', () => {
  const cases: [string, string][] = [
    ['$x$\\hss', 'x'],
    [' $t$\\hss', 't'],
    ['\\hss \\sl Square\\hss', 'Square'],
    ['$x^2+y^2=1$', 'x²+y²=1'],
    ['$a_{12}$', 'a₁₂'],
    ['$x^{n+1}$', 'xⁿ⁺¹'],
    ['$e^{i\\pi}$', 'e^(iπ)'],
    ['$\\alpha \\le \\beta$', 'α≤β'],
    ['\\$5 and 10\\%', '$5 and 10%'],
    ['\\{a\\}', '{a}'],
    ['$\\frac{1}{2}$', '1/2'],
    ['{\\bf bold} text', 'bold text'],
    ['\\textbf{x}~y', 'x y'],
    ['$2\\pi$', '2π'],
    ['pages 1--2', 'pages 1–2'],
    ['\\unknowncommand x', 'x'],
    ['$x=\\sin t$\\hss', 'x=sin t'],
    ['$\\sin\\alpha$ and $\\log x$', 'sin α and log x'],
    ['', ''],
    // TeX's accents, as in plain TeX (The TeXbook, appendix B)
    ["Sch\\\"on, \\'et\\'e, \\`a la, \\^ete", 'Schön, été, à la, ête'],
    ['Gar\\c{c}on, \\c c, \\v{s}, \\u{a}, \\H{o}, \\r{a}, \\~n, \\=a, \\.z', 'Garçon, ç, š, ă, ő, å, ñ, ā, ż'],
    ['na\\"\\i ve', 'naïve'],
    ["\\'{E}cole", 'École'],
    ['\\"{}x', 'x'],
  ];
  for (const [tex, text] of cases) {
    it(`${JSON.stringify(tex)} -> ${JSON.stringify(text)}`, () => expect(texToText(tex)).toBe(text));
  }

  it('survives deep nesting and unbalanced braces', () => {
    expect(texToText('{'.repeat(100000) + 'x' + '}'.repeat(100000))).toBe('x');
    expect(texToText('a}b{c')).toBe('abc');
    expect(() => texToText(3 as unknown as string)).toThrow(TypeError);
  });
});
