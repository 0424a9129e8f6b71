import { describe, expect, it } from 'vitest';
import { texToText } from '../../src/figure/label-text.js';
import {
  BIG_OPERATORS,
  MATH_SYMBOLS,
  OPERATOR_NAMES,
  TEXT_SYMBOLS,
} from '../../src/figure/label-layout/symbol-names.js';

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

  // the names are the label layout's (symbol-names.ts): what the figure typesets, the text shows
  it('shows every symbol, big operator, operator name and text symbol the layout knows', () => {
    const words = (t: object) => Object.keys(t).filter((n) => /^[A-Za-z]+$/.test(n));
    for (const n of words(MATH_SYMBOLS)) expect(texToText(`$\\${n}$`), n).not.toBe('');
    for (const n of words(BIG_OPERATORS)) expect(texToText(`$\\${n}$`)).toBe(BIG_OPERATORS[n][0]);
    for (const n of words(OPERATOR_NAMES)) expect(texToText(`$\\${n} x$`)).toBe(`${n} x`);
    for (const n of words(TEXT_SYMBOLS)) expect(texToText(`\\${n}`)).toBe(TEXT_SYMBOLS[n]);
  });

  it('writes math italic Greek as the ordinary letters, and TeX\u2019s \\deg as the operator', () => {
    expect(texToText('$\\alpha\\omega\\varsigma\\epsilon\\varepsilon\\phi\\varphi\\vartheta\\imath$')).toBe(
      'αωςεεφφϑı',
    );
    expect(texToText('$a\\cdot b\\oplus c$')).toBe('a·b⊕c');
    expect(texToText('$\\deg p$')).toBe('deg p');
    expect(texToText('$\\det A$')).toBe('det A');
  });

  it('survives deep nesting and unbalanced braces', () => {
    expect(texToText('{'.repeat(100000) + 'x' + '}'.repeat(100000))).toBe('x');
    expect(texToText('a}b{c')).toBe('abc');
    expect(() => texToText(3 as unknown as string)).toThrow(TypeError);
  });
});
