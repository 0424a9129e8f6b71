/**
 * The reader reads as TeX does: macros with parameters (delimited too), \expandafter, \edef,
 * \let, \csname, LaTeX's \newcommand with an optional argument, groups; registers; bare
 * arguments; TeX's numbers and units; recovery inside arguments; the note on pictures read
 * through macros. (tests/tex/real/expansion.test.ts compiles the same constructs with TeX.)
 */
import { describe, expect, it } from 'vitest';
import { parse } from '../../src/tex/index.js';
import type { Figure } from '../../src/figure/types.js';

const errors = (src: string) => parse(src).diagnostics.filter((d) => d.severity === 'error');
const items = (f: Figure) => f.items.map(({ style: _s, ...rest }) => rest);
const one = (src: string) => {
  const r = parse(src);
  expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
  expect(r.figures).toHaveLength(1);
  return r.figures[0];
};
const P = (body: string) => `\\PSpicture{4cm}{3cm}${body}\\endPSpicture`;

describe('macros', () => {
  it('a macro with four parameters draws the axes (the issue: they vanished)', () => {
    const f = one(`\\def\\akser#1#2#3#4{\\PSarrow{#1 0 #2 0}\\PSarrow{0 #3 0 #4}}\n${P('\\akser{-1}{3}{-1}{2}')}`);
    expect(items(f)).toEqual([
      { type: 'arrow', points: [-1, 0, 3, 0] },
      { type: 'arrow', points: [0, -1, 0, 2] },
    ]);
  });

  it('\\expandafter\\spline\\expandafter{\\graf} reads the list of the macro', () => {
    const f = one(`\\def\\graf{1.5 0 2.5 1.6 3.5 0}${P('\\expandafter\\spline\\expandafter{\\graf}')}`);
    expect(f.items[0]).toMatchObject({ type: 'spline', points: [1.5, 0, 2.5, 1.6, 3.5, 0] });
  });

  it('delimited parameters, \\edef, \\let and \\csname', () => {
    const f = one(
      String.raw`\def\pt(#1,#2){#1 #2}\edef\list{\pt(0,0) \pt(1,2) \pt(2,0)}\let\line=\PSline
\expandafter\def\csname my curve\endcsname{0 0 1 1 2 2}` +
        P(
          String.raw`\expandafter\spline\expandafter{\list}\line{0 0 1 1}\expandafter\expandafter\expandafter\cspline\expandafter\expandafter\expandafter{\csname my curve\endcsname}`,
        ),
    );
    expect(items(f).map((i) => ('points' in i ? i.points : null))).toEqual([
      [0, 0, 1, 2, 2, 0],
      [0, 0, 1, 1],
      [0, 0, 1, 1, 2, 2],
    ]);
  });

  it("LaTeX's \\newcommand with an optional argument, \\renewcommand, \\providecommand", () => {
    const f = one(
      String.raw`\newcommand{\sq}[2][1]{\PSline{0 0 #1 0 #1 #2}}\providecommand\sq{x}\newcommand\u{}\renewcommand\u{\PSmark{0 0}}` +
        P(String.raw`\sq{3}\sq[2]{5}\u`),
    );
    expect(items(f)).toEqual([
      { type: 'polyline', closed: false, points: [0, 0, 1, 0, 1, 3] },
      { type: 'polyline', closed: false, points: [0, 0, 2, 0, 2, 5] },
      { type: 'marks', mark: 'ps', points: [0, 0] },
    ]);
    expect(errors(String.raw`\newcommand\a{1}\newcommand\a{2}`)[0].message).toMatch(/\\a is already defined/);
  });

  it('a definition in a group ends with it; \\global and \\gdef outlive it', () => {
    const src =
      String.raw`{\def\a{\PSline{0 0 1 1}}\gdef\b{\PSline{0 0 2 2}}}\begingroup\global\def\c{\PSmark{0 0}}\endgroup` +
      P(String.raw`\a\b\c`);
    const r = parse(src);
    expect(r.figures[0].items.map((i) => i.type)).toEqual(['polyline', 'marks']);
    expect(r.diagnostics.map((d) => d.message)).toContainEqual(expect.stringMatching(/unknown command \\a/));
  });

  it('LaTeX environments are groups: a \\PSunit set in one ends with it', () => {
    const r = parse(
      String.raw`\begin{center}\PSunit=1cm \PSpicture{2\PSunit}{1\PSunit}\endPSpicture\end{center}\PSpicture{2\PSunit}{1\PSunit}\endPSpicture`,
    );
    expect(r.figures.map((f) => f.unit)).toEqual([
      { value: 1, unit: 'cm' },
      { value: 1, unit: 'bp' },
    ]);
  });

  it('\\newenvironment: its begin and end code around the body', () => {
    const f = one(
      String.raw`\newenvironment{plot}[1]{\PSpicture{#1cm}{1cm}\PSline{0 0 #1 0}}{\PSmark{0 0}\endPSpicture}\begin{plot}{3}\spline{0 0 1 1 2 0}\end{plot}`,
    );
    expect(f.width).toEqual({ value: 3, unit: 'cm' });
    expect(f.items.map((i) => i.type)).toEqual(['polyline', 'spline', 'marks']);
  });

  it('\\def\\a{\\a}\\a ends fast with one error at the use, naming the definition', () => {
    const t = performance.now();
    const r = parse('\\def\\a{\\a}\n\\PSpicture{1pt}{1pt}\\a\\a\\PSline{0 0 1 1}\\endPSpicture');
    expect(performance.now() - t).toBeLessThan(5000);
    const e = r.diagnostics.filter((d) => d.severity === 'error');
    expect(e).toHaveLength(1);
    expect(e[0]).toMatchObject({ line: 2, column: 21, expansion: { macro: 'a', line: 1, column: 8 } });
    expect(e[0].message).toMatch(/^\\a: the expansion produced more than 10\^6 tokens/);
    expect(e[0].message).toMatch(
      /later uses of \\a are skipped \(in the expansion of \\a, defined at line 1, column 8\)$/,
    );
    expect(r.figures[0].items).toHaveLength(1);
  });

  it('growing and nesting recursions stop within the budget', () => {
    for (const src of [String.raw`\def\a{\a\a}\a`, String.raw`\def\a#1{\a{#1#1}}\a x`, String.raw`\def\a{x\a}\a`]) {
      const e = errors(src);
      expect(e).toHaveLength(1);
      expect(e[0].message).toMatch(/the expansion (produced|nests)/);
    }
  });

  it('a macro that uses itself with arguments runs in place: one error at the budget, the picture read on', () => {
    // \b\b gives \b\b again: TeX loops for ever in constant memory; each step's list takes the
    // room of the one read before it, so reaching the budget reads 10^6 tokens, not keeps them
    const r = parse(String.raw`\def\b#1{#1#1}\PSpicture{1pt}{1pt}\b\b[\PSline{0 0 1 1}\endPSpicture`);
    const e = r.diagnostics.filter((d) => d.severity === 'error');
    expect(e).toHaveLength(1);
    expect(e[0].message).toMatch(/^\\b: the expansion produced more than 10\^6 tokens/);
    expect(r.figures[0].items).toEqual([expect.objectContaining({ type: 'polyline', points: [0, 0, 1, 1] })]);
  });

  it('macros with arguments inside a point list that itself came from a macro read every item', () => {
    // the list lies among the expansion's tokens while each of its items expands \p: what the
    // items after it hold must not be overwritten by \p's expansions
    const f = one(
      String.raw`\def\p#1#2{#1#2}\def\q#1{#1}\def\ten#1{#1#1#1#1#1#1#1#1#1#1}\def\curve#1{\spline{#1}}` +
        P(
          String.raw`\curve{\ten{0} 1 \p{0}{.5} \q{1} \p{2}{\q{3}} 4 \ten{0}.\ten{0}1 \p{5}{,6} \q{\q{7}} \p{-}{8} 9 \ten{0}}`,
        ),
    );
    expect(f.items[0]).toMatchObject({ type: 'spline', points: [0, 1, 0.5, 1, 23, 4, 1e-11, 5.6, 7, -8, 9, 0] });
  });

  it('an error inside an expansion is at the use, with the line and column in the definition', () => {
    const r = parse('\\def\\ax{%\n  \\PSarrow{1 1 1 1}}\n\\PSpicture{1pt}{1pt}\n   \\ax\\endPSpicture');
    expect(r.diagnostics[0]).toMatchObject({
      severity: 'error',
      line: 4,
      column: 4,
      expansion: { macro: 'ax', line: 2, column: 3 },
    });
  });

  it('a use that does not match, a runaway argument, a missing argument: one error, read on', () => {
    for (const [src, msg] of [
      [String.raw`\def\p(#1){#1}${P('\\p{1}\\PSline{0 0 1 1}')}`, /use of \\p does not match its definition/],
      [String.raw`\def\p#1.{#1}${P('\\p{1}\\PSline{0 0 1 1}')}`, /runaway argument 1/],
      [String.raw`\def\p#1{#1}${P('\\PSline{0 0 1 1}\\p')}`, /missing argument 1/],
    ] as const) {
      const r = parse(src);
      expect(r.diagnostics.filter((d) => d.severity === 'error').map((d) => d.message)).toEqual([
        expect.stringMatching(msg),
      ]);
      expect(r.figures[0].items.map((i) => i.type)).toContain('polyline');
    }
  });

  it('a picture read through macros says so once, naming them', () => {
    const r = parse(String.raw`\def\a{\PSline{0 0 1 1}}\newdimen\w \w=2cm \PSpicture{\w}{1cm}\a\a\endPSpicture`);
    const notes = r.diagnostics.filter((d) => /read through/.test(d.message));
    expect(notes).toHaveLength(1);
    expect(notes[0].message).toMatch(/\(\\w, \\a\)/);
    expect(parse(P('\\PSline{0 0 1 1}')).diagnostics).toEqual([]);
  });
});

describe('registers and layout parameters', () => {
  it('\\newdimen, assignments, \\advance, \\multiply, \\divide, \\setlength', () => {
    const r = parse(
      String.raw`\newdimen\b \b=10cm \newdimen\h \h=\b \divide\h by 4 \advance\h by -0.5cm \newcount\n \n=3 \multiply\n 2
\newlength{\l}\setlength{\l}{2\b}\addtolength{\l}{1cm}\PSpicture{\b}{\h}\PSline{0 0 1 \n}\endPSpicture\PSpicture{\l}{\n pt}\endPSpicture`,
    );
    expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    const [f, g] = r.figures;
    expect(f.width).toEqual({ value: 10, unit: 'cm' });
    expect(f.height.value).toBeCloseTo(2 * 28.45274, 3);
    expect(f.items[0]).toMatchObject({ points: [0, 0, 1, 6] });
    expect(g.width.value).toBeCloseTo(21 * 28.45274, 2);
    expect(g.height).toEqual({ value: 6, unit: 'pt' });
  });

  it('\\figbredde=10cm then \\PSpicture{\\figbredde}{3\\PSunit} (the issue: "expected a unit")', () => {
    const f = one(
      String.raw`\newdimen\figbredde \figbredde=10cm \PSunit=1cm \PSpicture{\figbredde}{3\PSunit}\endPSpicture`,
    );
    expect([f.width, f.height]).toEqual([
      { value: 10, unit: 'cm' },
      { value: 3, unit: 'PSunit' },
    ]);
  });

  it('a register set to a \\PSunit multiple keeps its value when \\PSunit changes, as in TeX', () => {
    const f = one(String.raw`\newdimen\w \PSunit=1cm \w=3\PSunit \PSunit=2cm \PSpicture{\w}{\w}\endPSpicture`);
    expect(f.width).toEqual({ value: 3, unit: 'cm' });
  });

  it('\\dimen0, \\count and \\dimendef', () => {
    const f = one(
      String.raw`\dimen0=2cm \dimendef\x=5 \x=\dimen0 \advance\x 1cm \count3=4 \PSpicture{\x}{\count3pt}\endPSpicture`,
    );
    expect(f.width.unit).toBe('pt');
    expect(f.width.value).toBeCloseTo(3 * 28.45274, 3);
    expect(f.height).toEqual({ value: 4, unit: 'pt' });
  });

  it("\\hsize and \\textwidth read as plain TeX's 6.5in, LaTeX's 345pt, with a warning saying so", () => {
    const plain = parse(String.raw`\PSpicture\hsize{3\PSunit}\endPSpicture`);
    expect(plain.figures[0].width).toEqual({ value: 6.5, unit: 'in' });
    expect(plain.diagnostics[0].message).toMatch(/^\\hsize is read as 6.5in, plain TeX's value/);
    const latex = parse(
      String.raw`\documentclass{article}\begin{document}\PSpicture{0.5\linewidth}{1cm}\endPSpicture\PSpicture\textwidth{1cm}\endPSpicture`,
    );
    expect(latex.figures.map((f) => f.width)).toEqual([
      { value: 172.5, unit: 'pt' },
      { value: 345, unit: 'pt' },
    ]);
    expect(latex.diagnostics.filter((d) => /is read as 345pt, LaTeX's/.test(d.message))).toHaveLength(2);
    const set = parse(String.raw`\hsize=12cm \PSpicture\hsize{1cm}\endPSpicture`);
    expect(set.figures[0].width).toEqual({ value: 12, unit: 'cm' });
    expect(set.diagnostics.filter((d) => /is read as/.test(d.message))).toEqual([]);
  });
});

describe('arguments, numbers and units as TeX reads them', () => {
  it("bare arguments: one token each, as the package's #1#2", () => {
    const f = one(String.raw`\newdimen\fb \fb=4cm \PSpicture\fb\fb\TX x{0 0}\endPSpicture`);
    expect([f.width, f.height]).toEqual([
      { value: 4, unit: 'cm' },
      { value: 4, unit: 'cm' },
    ]);
    expect(f.items[0]).toMatchObject({ type: 'label', text: 'x' });
  });

  it('a decimal comma, signs, integers in hex and octal, a count register alone', () => {
    const f = one(String.raw`\newcount\n \n=7 ` + P(String.raw`\spline{0 0 1,5 1 ,5 --2 +3 "A '10 \n}`));
    expect(f.items[0]).toMatchObject({ points: [0, 0, 1.5, 1, 0.5, 2, 3, 10, 8, 7] });
  });

  it('em and ex of 10pt Computer Modern, true units, \\PSunit multiples', () => {
    const f = one(String.raw`\PSunit=1truecm \PSpicture{20em}{5ex}\setPSlinewidth{0.1\PSunit}\endPSpicture`);
    // TeX: 20em = 20 x 655361sp = 200.0003pt, 5ex = 5 x 282168sp = 21.52771pt
    expect([f.width, f.height, f.unit]).toEqual([
      { value: 200.0003, unit: 'pt' },
      { value: 21.52771, unit: 'pt' },
      { value: 1, unit: 'truecm' },
    ]);
  });

  it("the issue's broken point list gives exactly one error, and the rest of the picture is read", () => {
    const r = parse(String.raw`\PSpicture{20pt}{5pt}\spline{0 0 \a 1 3 0}\PSline{0 0 1 1}\endPSpicture`);
    expect(r.diagnostics).toEqual([
      expect.objectContaining({
        severity: 'error',
        column: 34,
        message: '\\spline: undefined control sequence \\a in the point list',
      }),
    ]);
    expect(r.figures[0].items.map((i) => i.type)).toEqual(['polyline']);
  });

  it('a macro in a point list is read as the package reads the item (\\a1 is one item)', () => {
    // TeX splits the list at spaces before expanding: "\a 1" is the item \a1, which is 21
    const f = one(String.raw`\def\a{2}` + P(String.raw`\spline{0 0 \a 1 3 0 5}`));
    expect(f.items[0]).toMatchObject({ points: [0, 0, 21, 3, 0, 5] });
  });
});
