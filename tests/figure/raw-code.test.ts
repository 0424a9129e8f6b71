import { describe, it, expect } from 'vitest';
import {
  describeRawCode,
  findRawCode,
  itemRawCode,
  SAFE_POSTSCRIPT,
  undoCaretNotation,
  withoutRawCode,
} from '../../src/figure/raw-code.js';
import { figureWarnings } from '../../src/figure/check.js';
import { parse } from '../../src/tex/index.js';
import { defaultStyle } from '../../src/figure/style.js';
import type { Item } from '../../src/figure/types.js';
import { EXAMPLES } from '../export/examples.js';
import * as lib from '../../src/index.js';

const ps = (code: string): Item => ({ type: 'ps', code, style: defaultStyle() });
const label = (text: string): Item => ({ type: 'label', align: 'center', text, x: 0, y: 0, style: defaultStyle() });

describe('raw code from someone else', () => {
  it('the path and state subset, with numbers, arrays and comments, is not reported', () => {
    for (const code of [
      'newpath 0 0 moveto 1 1 lineto 2 0 3 1 4 0 curveto closepath gsave 0.8 setgray fill grestore stroke',
      '[0.1 0.05] 0 setdash 2 setlinewidth 1 1 translate 2 2 scale 30 rotate 0 0 1 0 90 arc 0 0 1 90 0 arcn',
      '1 2 rmoveto 1 2 rlineto 1 2 3 4 5 6 rcurveto eofill -1.5e-3 .5 +2 16#ff % a comment with file in it',
    ])
      expect(itemRawCode(ps(code)), code).toEqual([]);
    expect([...SAFE_POSTSCRIPT].sort()).toEqual(
      [
        'newpath',
        'moveto',
        'rmoveto',
        'lineto',
        'rlineto',
        'curveto',
        'rcurveto',
        'closepath',
        'arc',
        'arcn',
        'stroke',
        'fill',
        'eofill',
        'setgray',
        'setlinewidth',
        'setdash',
        'gsave',
        'grestore',
        'translate',
        'scale',
        'rotate',
      ].sort(),
    );
    // the manual's examples (the dirty trick, the white cover) hold nothing to report; the
    // test figure that shows text with PostScript does
    for (const [name, f] of Object.entries(EXAMPLES))
      expect(findRawCode(f), name).toEqual(
        name === 'subpaths' ? [{ item: 5, type: 'ps', found: ['a string', 'show'] }] : [],
      );
  });

  it('PostScript file operators, strings, procedures, names and dictionaries are, each once', () => {
    expect(itemRawCode(ps('(/tmp/x) (w) file dup (hi) writestring closefile'))).toEqual([
      'a string',
      'file',
      'dup',
      'writestring',
      'closefile',
    ]);
    expect(itemRawCode(ps('(/etc/passwd) deletefile (x.ps) run'))).toEqual(['a string', 'deletefile', 'run']);
    expect(itemRawCode(ps('/x { 1 } def << /A 1 >> <414243> x'))).toEqual([
      'a name /x',
      'a procedure',
      'def',
      'a dictionary',
      'a name /A',
      'a hex string',
      'x',
    ]);
    // a comment ends at a form feed or a carriage return too: what follows is code
    expect(itemRawCode(ps('% harmless\f(/tmp/x) (w) file'))).toEqual(['a string', 'file']);
    expect(itemRawCode(ps('% harmless\r(/tmp/x) (w) file'))).toEqual(['a string', 'file']);
    // a string's parentheses nest and escape: nothing inside it is taken for an operator
    expect(itemRawCode(ps('(a (nested) \\) file) pop'))).toEqual(['a string', 'pop']);
    expect(itemRawCode(ps('\\input /etc/passwd'))).toEqual(['\\input', 'a name /etc', 'a name /passwd']);
  });

  it('label TeX that reads or writes files, runs code, defines commands or loops is reported', () => {
    const cases: [string, string[]][] = [
      ['$x$', []],
      ['$\\sin t$, \\bf bold \\hss', []],
      ['\\input /etc/hostname', ['\\input']],
      ['\\immediate\\write18{rm -rf ~}', ['\\immediate', '\\write']],
      ['\\openin1=/etc/passwd \\read1 to\\x \\x', ['\\openin', '\\read']],
      ['\\def\\a{\\a}\\a', ['\\def']],
      ['\\csname in\\string put\\endcsname', ['\\csname']],
      ['\\catcode`\\|=0 |input x', ['\\catcode']],
      ['\\loop\\iftrue\\repeat', ['\\loop', '\\repeat']],
      ['\\everypar{\\input x}', ['\\everypar', '\\input']],
      ['\\special{ps: (x) (w) file}', ['\\special']],
      ['\\directlua{os.remove("x")}', ['\\directlua']],
      ['\\newread\\r \\openout\\w=x', ['\\newread', '\\openout']],
      ['\\begin{filecontents}{x.tex}hi\\end{filecontents}', ['\\begin{filecontents}']],
      ['\\scantokens{\\input x}', ['\\scantokens', '\\input']],
      // ^^ notation spells a backslash (^^5c) or a letter (^^69 is i, ^^I is a tab: TeX looks again)
      ['^^5cinput /etc/passwd', ['\\input']],
      ['\\^^69nput x', ['\\input']],
      ['^^^^5c5cinput', []], // not TeX's notation (^^^^ is XeTeX's four-digit form): stays text
      // what only looks like it: the control symbol \\ then the word, \input in a % comment, \inputs
      ['a\\\\input b', []],
      ['% \\input x\nok', []],
      ['\\inputs \\definition \\loops', []],
    ];
    for (const [text, found] of cases) expect(itemRawCode(label(text)), text).toEqual(found);
    expect(undoCaretNotation('^^5c^^5c')).toBe('\\\\');
    expect(undoCaretNotation('^^I^^?')).toBe('\t\u007f');
  });

  it('findRawCode lists the items, describeRawCode says it, withoutRawCode drops just them', () => {
    const { figures } = parse(String.raw`\PSpicture{4cm}{2cm}
\spline{0 0 1 1 2 0}
\PS{(/tmp/x) (w) file}
\CTX{\input /etc/hostname}{1 1}
\CTX{$x$}{1 1}
\PS{newpath 0 0 moveto 1 1 lineto stroke}
\endPSpicture`);
    const f = figures[0];
    const found = findRawCode(f);
    expect(found).toEqual([
      { item: 1, type: 'ps', found: ['a string', 'file'] },
      { item: 2, type: 'label', found: ['\\input'] },
    ]);
    expect(describeRawCode(found[0])).toBe('item 2 (\\PS code) uses a string and file');
    expect(describeRawCode(found[1])).toBe('item 3 (label) uses \\input');
    expect(describeRawCode({ item: 0, type: 'ps', found: ['a', 'b', 'c', 'd'] }, 2)).toBe(
      'item 1 (\\PS code) uses a, b and 2 more',
    );
    const clean = withoutRawCode(f);
    expect(clean.items.map((i) => i.type)).toEqual(['spline', 'label', 'ps']);
    expect(findRawCode(clean)).toEqual([]);
    expect(withoutRawCode(clean)).toBe(clean);
    // check's warnings say the same, with why
    const w = figureWarnings(f).filter((x) => x.item !== undefined);
    expect(w.map((x) => x.item)).toEqual([1, 2]);
    expect(w[0].message).toMatch(/^\\PS code uses a string, file: PostScript beyond drawing paths/);
    expect(w[1].message).toBe(
      "the label's TeX uses \\input (reads or writes files, or runs programs); check it before running TeX",
    );
  });

  it('the library exports the analysis, the warnings, the drawn bounds and the limits', () => {
    expect(lib.findRawCode).toBe(findRawCode);
    expect(lib.withoutRawCode).toBe(withoutRawCode);
    expect(lib.figureWarnings).toBe(figureWarnings);
    expect(lib.SAFE_POSTSCRIPT.has('curveto')).toBe(true);
    expect(lib.UNSAFE_TEX.input).toMatch(/files/);
    expect(lib.FIGURE_LIMITS).toMatchObject({ points: 200_000, items: 10_000, decodedBytes: 32 * 1024 * 1024 });
    const scene = lib.resolve(parse(String.raw`\PSpicture{4cm}{2cm}\spline{0 0 1 3 2 0}\endPSpicture`).figures[0]);
    expect(lib.drawnBounds(scene)!.y1).toBeGreaterThan(2);
  });
});
