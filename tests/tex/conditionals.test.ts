/**
 * Conditionals as TeX expands them (\ifnum, \ifdim, \ifodd, \ifx, \if, \ifcat, \ifcase,
 * \iftrue, \iffalse, \ifdefined, \ifcsname, \unless, \newif's switches), the text of the branch
 * not taken skipped unexpanded; and quantities the reader does not model (\the\year, \wd0):
 * TeX's business outside a picture, an error where a picture needs them.
 * (tests/tex/real/constructs.test.ts draws the same in real TeX.)
 */
import { describe, expect, it } from 'vitest';
import { parse } from '../../src/tex/index.js';

const P = (body: string) => `\\PSpicture{4cm}{3cm}${body}\\endPSpicture`;
/** The x of the second point of each item: which lines were drawn. */
const drawn = (src: string): number[] => {
  const r = parse(src);
  expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  return r.figures.flatMap((f) => f.items.map((i) => ('points' in i ? i.points[2] : NaN)));
};
const line = (k: number) => `\\PSline{0 0 ${k} ${k}}`;
const errors = (src: string) =>
  parse(src)
    .diagnostics.filter((d) => d.severity === 'error')
    .map((d) => d.message);

describe('conditionals', () => {
  it('\\newif: a switch chooses what is drawn, as a course with and without solutions does', () => {
    const doc = (set: string) =>
      `\\newif\\ifsolutions ${set}\n` + P(`\\ifsolutions ${line(1)}\\else ${line(2)}\\fi ${line(3)}`);
    expect(drawn(doc(''))).toEqual([2, 3]);
    expect(drawn(doc('\\solutionstrue'))).toEqual([1, 3]);
    expect(drawn(doc('\\solutionstrue\\solutionsfalse'))).toEqual([2, 3]);
    // the note names the switch: written back, the picture is what was drawn, without the test
    const notes = parse(doc('\\solutionstrue')).diagnostics.map((d) => d.message);
    expect(notes).toEqual([
      expect.stringMatching(/read through the document's macros and registers \(\\ifsolutions\)/),
    ]);
  });

  it('\\ifnum, \\ifdim and \\ifodd compare registers and constants', () => {
    const regs = '\\newcount\\n \\n=3 \\newdimen\\w \\w=5cm ';
    expect(
      drawn(
        regs +
          P(
            `\\ifnum\\n>2 ${line(1)}\\fi\\ifnum\\n<3 ${line(2)}\\fi\\ifnum\\n=3 ${line(3)}\\fi` +
              `\\ifdim\\w>4cm ${line(4)}\\fi\\ifdim 1in<2.54cm ${line(5)}\\fi\\ifdim\\w=50mm ${line(6)}\\fi` +
              `\\ifodd\\n ${line(7)}\\fi\\ifodd 4 ${line(8)}\\fi`,
          ),
      ),
    ).toEqual([1, 3, 4, 6, 7]);
  });

  it('\\ifx compares meanings: macros by their text, \\undefined, \\relax, characters', () => {
    const defs = '\\def\\a{x}\\def\\b{x}\\def\\c{y}\\def\\e{}\\let\\r=\\relax ';
    expect(
      drawn(
        defs +
          P(
            `\\ifx\\a\\b ${line(1)}\\fi\\ifx\\a\\c ${line(2)}\\fi\\ifx\\e\\empty ${line(3)}\\fi` +
              `\\ifx\\nothing\\undefined ${line(4)}\\fi\\ifx\\a\\undefined ${line(5)}\\fi` +
              `\\ifx\\r\\relax ${line(6)}\\fi\\ifx\\relax\\undefined ${line(7)}\\fi\\ifx aa${line(8)}\\fi\\ifx ab${line(9)}\\fi`,
          ),
      ),
    ).toEqual([1, 3, 4, 6, 8]);
  });

  it('\\if and \\ifcat compare characters after expansion; \\ifdefined and \\ifcsname ask for a meaning', () => {
    expect(
      drawn(
        '\\def\\x{a}' +
          P(
            `\\if\\x a${line(1)}\\fi\\if ab${line(2)}\\fi\\ifcat ab${line(3)}\\fi\\ifcat a1${line(4)}\\fi` +
              `\\ifdefined\\x ${line(5)}\\fi\\ifdefined\\y ${line(6)}\\fi\\ifcsname x\\endcsname ${line(7)}\\fi\\ifcsname y\\endcsname ${line(8)}\\fi`,
          ),
      ),
    ).toEqual([1, 3, 5, 7]);
  });

  it('\\ifcase picks the n-th case, \\else the rest; \\unless turns a test round', () => {
    const c = (n: number) =>
      `\\newcount\\n \\n=${n} ` + P(`\\ifcase\\n ${line(1)}\\or ${line(2)}\\or ${line(3)}\\else ${line(4)}\\fi`);
    expect([0, 1, 2, 3, -1].map((n) => drawn(c(n)))).toEqual([[1], [2], [3], [4], [4]]);
    expect(drawn(P(`\\unless\\ifnum 1>2 ${line(1)}\\fi\\unless\\iftrue ${line(2)}\\else ${line(3)}\\fi`))).toEqual([
      1, 3,
    ]);
  });

  it('a branch not taken is skipped unexpanded, its nested conditionals counted; in macros too', () => {
    expect(
      drawn(
        P(
          `\\iffalse \\ifnum\\undefinedcount>0 \\else ${line(1)}\\fi \\undefined{\\else ${line(2)}\\fi\\iftrue ${line(3)}\\fi`,
        ),
      ),
    ).toEqual([2, 3]);
    // a macro that draws according to its argument
    const m = '\\def\\kurve#1{\\ifnum#1>0 \\spline{0 0 1 #1 2 0}\\else\\PSline{0 0 2 0}\\fi}';
    const r = parse(m + P('\\kurve{1}\\kurve{-1}'));
    expect(r.figures[0].items.map((i) => i.type)).toEqual(['spline', 'polyline']);
  });

  it('stray \\else and \\fi are warnings; an unclosed conditional is an error at it', () => {
    const r = parse(P(`\\fi\\else${line(1)}`) + `\\iffalse ${P(line(2))}`);
    expect(r.diagnostics.map((d) => [d.severity, d.message])).toEqual([
      ['warning', 'extra \\fi: no conditional is open here; ignored'],
      ['warning', 'extra \\else: no conditional is open here; ignored'],
      [
        'error',
        '\\iffalse: incomplete conditional: no \\fi before the end of the input; the text after it was skipped',
      ],
    ]);
    expect(r.figures).toHaveLength(1);
  });

  it("TeX's modes and boxes are not the reader's: false, with one warning", () => {
    const r = parse(P(`\\ifmmode ${line(1)}\\fi\\ifvoid0 ${line(2)}\\else ${line(3)}\\fi\\ifmmode\\fi`));
    expect(r.figures[0].items.map((i) => ('points' in i ? i.points[2] : 0))).toEqual([3]);
    expect(r.diagnostics.filter((d) => /typesetting/.test(d.message)).map((d) => d.message)).toEqual([
      "\\ifmmode asks about TeX's typesetting, which the reader does not follow: it is taken as false",
      "\\ifvoid asks about TeX's typesetting, which the reader does not follow: it is taken as false",
    ]);
  });

  it('an endless recursion through a conditional stops within the budget, and the \\fi after it still closes', () => {
    const r = parse(`\\def\\a{\\iftrue\\a\\fi}\\iftrue\\a\\fi ${P(line(1))}`);
    expect(r.diagnostics.filter((d) => d.severity === 'error').map((d) => d.message)).toEqual([
      expect.stringMatching(/^\\a: the expansion nests more than 5000 expansions deep/),
    ]);
    expect(r.diagnostics.filter((d) => /extra \\fi/.test(d.message))).toEqual([]);
    expect(r.figures[0].items).toHaveLength(1);
  });
});

describe('quantities the reader does not model', () => {
  it("outside pictures they are TeX's business: \\the\\year, \\number\\day, \\count255=\\catcode`\\@", () => {
    const r = parse(
      'Today is \\the\\year, \\number\\day\\romannumeral\\count0. \\count255=\\catcode`\\@ \\setbox0\\hbox{x}\\message{\\the\\wd0}\n' +
        P(line(1)),
    );
    expect(r.diagnostics).toEqual([]);
  });

  it('a register set from one holds an unknown value: an error where a picture uses it, naming the line', () => {
    const src =
      '\\newdimen\\w\n\\w=\\wd0 \\newcount\\n \\n=\\inputlineno\n' +
      P(`\\PSline{0 0 \\n 1}`) +
      '\\PSpicture{\\w}{1cm}\\endPSpicture';
    expect(errors(src)).toEqual([
      '\\PSline: \\n holds a value the reader does not know: it was set at line 2 from what the reader cannot evaluate (expected a number, got \\inputlineno) in the point list',
      '\\PSpicture: \\w holds a value the reader does not know: it was set at line 2 from what the reader cannot evaluate (\\w=: expected a number, got \\wd)',
    ]);
    // set again from something known, it is known again
    expect(errors('\\newdimen\\w \\w=\\wd0 \\w=2cm ' + P('') + '\\PSpicture{\\w}{1cm}\\endPSpicture')).toEqual([]);
  });

  it('in a picture, what cannot be evaluated is an error at once', () => {
    // as TeX: one error, and \the gives 0
    const r = parse(P('\\PSline{0 0 1 \\the\\year}'));
    expect(r.diagnostics.filter((d) => d.severity === 'error').map((d) => d.message)).toEqual([
      '\\the: expected a register or a dimension parameter, got \\year',
    ]);
    expect(r.figures[0].items[0]).toMatchObject({ points: [0, 0, 1, 0] });
    expect(errors('\\PSpicture{\\wd0}{1cm}\\endPSpicture')).toEqual(['\\PSpicture: expected a number, got \\wd']);
  });
});
