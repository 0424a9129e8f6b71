/**
 * Each construct of issue 12 against real TeX: macros with parameters (delimited too,
 * `\newcommand` with an optional argument, `\newenvironment`, `\let`), `\expandafter`,
 * `\edef` and `\csname`, registers with `\advance`, `\multiply`, `\divide`, `\setlength`,
 * bare arguments, the decimal comma, em, ex and true units, `\hsize` and LaTeX's widths,
 * groups, conditionals. All cases are pictures of one document per engine (tex and latex with
 * our pspictures.sty), each in a box whose size TeX writes to the log; dvips gives each
 * picture's special. For every case the reader's figure must have TeX's box size, TeX's unit
 * and TeX's curves (control points within TeX's fixed-point tolerance).
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { parse } from '../../../src/tex/index.js';
import { dimenToPt, dimenToSp } from '../../../src/figure/dimen.js';
import type { Figure } from '../../../src/figure/types.js';
import { curveData, curves, expectedCurves, maxDiff, specials } from './special.js';
import { dvips, runTex, toolsAvailable, workDir } from './tex-run.js';

/** One picture: the definitions it needs (global, before it) and its TeX (in a group of its own). */
interface Case {
  name: string;
  defs?: string;
  pic: string;
}

const PLAIN: Case[] = [
  {
    name: 'macro with parameters',
    defs: String.raw`\def\kurve#1#2{\spline{0 0 #1 #2 3 0}}`,
    pic: String.raw`\PSunit=1cm \PSpicture{4\PSunit}{2\PSunit}\kurve{1}{1.5}\kurve{2}{-1}\endPSpicture`,
  },
  {
    name: 'delimited parameters and \\edef',
    defs: String.raw`\def\pkt(#1,#2){#1 #2 }`,
    pic: String.raw`\PSunit=5mm \edef\liste{\pkt(0,0)\pkt(1,2)\pkt(3,1)\pkt(4,3)}%
\PSpicture{5\PSunit}{3\PSunit}\expandafter\spline\expandafter{\liste}\endPSpicture`,
  },
  {
    name: '\\expandafter with a list in a macro (the issue)',
    defs: String.raw`\def\graf{1.5 0 2.5 1.6 3.5 0}`,
    pic: String.raw`\PSunit=1cm \PSpicture{4\PSunit}{2\PSunit}\expandafter\spline\expandafter{\graf}\endPSpicture`,
  },
  {
    name: '\\csname and \\let',
    defs: String.raw`\expandafter\def\csname kurve a\endcsname{0 0 1 1 0 2 -1 1}\let\lukket=\cspline`,
    pic: String.raw`\PSunit=1cm \PSpicture{2\PSunit}{2\PSunit}\llcoords{-1 0}%
\expandafter\expandafter\expandafter\lukket\expandafter\expandafter\expandafter{\csname kurve a\endcsname}\endPSpicture`,
  },
  {
    name: 'registers: \\newdimen, \\advance, \\divide, \\multiply, a count in a point list',
    defs: String.raw`\newdimen\figbredde \figbredde=10cm \advance\figbredde by -1,5cm
\newdimen\figh \figh=\figbredde \divide\figh by 4 \newcount\n \n=3 \multiply\n by 2`,
    pic: String.raw`\PSunit=1cm \PSpicture{\figbredde}{\figh}\spline{0 0 1 1 2 0 3 \n}\endPSpicture`,
  },
  {
    name: '\\dimen registers, a register times a factor',
    defs: String.raw`\dimen3=2cm \advance\dimen3 by 0.5\figbredde`,
    pic: String.raw`\PSpicture{\dimen3}{0.25\dimen3}\spline{0 0 20 30 40 0}\endPSpicture`,
  },
  {
    name: 'bare arguments: \\PSpicture\\figbredde\\figh',
    pic: String.raw`\PSunit=1cm \PSpicture\figbredde\figh\spline{0 0 4 2 8 0}\endPSpicture`,
  },
  {
    name: "bare arguments: \\PSpicture\\hsize{3\\PSunit}, plain TeX's 6.5in",
    pic: String.raw`\PSunit=1cm \PSpicture\hsize{3\PSunit}\spline{0 0 5 3 10 0}\endPSpicture`,
  },
  {
    name: 'a fraction of \\hsize',
    pic: String.raw`\PSpicture{0.5\hsize}{1in}\spline{0 0 50 50 100 0 150 30}\endPSpicture`,
  },
  {
    name: 'the decimal comma (a Danish author)',
    pic: String.raw`\PSunit=0,5cm \PSpicture{7,5\PSunit}{2,5\PSunit}\spline{0 0 1,5 2 3 0,5 4,5 1}\endPSpicture`,
  },
  {
    name: 'em, ex and true units',
    pic: String.raw`\PSunit=1truecm \PSpicture{20em}{5ex}\spline{0 0 1 0,5 2 0 3 0,4}\endPSpicture`,
  },
  {
    name: 'true inches and a unit of em',
    pic: String.raw`\PSunit=1em \PSpicture{2truein}{0.5truein}\spline{0 0 4 1 8 0}\endPSpicture`,
  },
  {
    name: 'groups: \\PSunit set in a \\begingroup ends with it',
    pic: String.raw`\PSunit=1cm \begingroup\PSunit=3cm \endgroup\PSpicture{3\PSunit}{1\PSunit}{\PSunit=2cm}\spline{0 0 1 1 2 0}\endPSpicture`,
  },
  {
    name: 'a switch of \\newif and \\ifdim choose the curves',
    defs: String.raw`\newif\ifloesning \loesningtrue`,
    pic: String.raw`\PSunit=1cm \PSpicture{4\PSunit}{2\PSunit}\ifloesning\spline{0 0 1 1 2 0}\else\spline{0 0 1 2 2 0}\fi
\ifdim\figbredde>5cm \cspline{3 0 4 1 3 2 2 1}\fi\ifnum\n<2 \spline{0 0 4 4 8 0}\fi\endPSpicture`,
  },
];

const LATEX: Case[] = [
  {
    name: '\\newcommand with an optional argument',
    defs: String.raw`\newcommand{\kurve}[2][1]{\spline{0 0 #1 #2 3 0}}`,
    pic: String.raw`\PSunit=1cm \PSpicture{4\PSunit}{3\PSunit}\kurve{2}\kurve[0.5]{2,5}\endPSpicture`,
  },
  {
    name: '\\newenvironment around a picture, \\renewcommand, \\providecommand',
    defs: String.raw`\newenvironment{figur}[1]{\PSunit=1cm \PSpicture{#1\PSunit}{2\PSunit}}{\endPSpicture}
\newcommand\bue{\spline{0 0 1 1 2 0}}\renewcommand\bue{\spline{0 0 1 2 2 0}}\providecommand\bue{x}`,
    pic: String.raw`\begin{figur}{3}\bue\end{figur}`,
  },
  {
    name: '\\setlength, \\addtolength and \\linewidth',
    defs: String.raw`\newlength{\bredde}\setlength{\bredde}{0.5\linewidth}\addtolength{\bredde}{1cm}`,
    pic: String.raw`\PSunit=1cm \PSpicture{\bredde}{2\PSunit}\spline{0 0 3 2 6 0}\endPSpicture`,
  },
  {
    name: "\\textwidth and \\columnwidth, the article class's 345pt",
    pic: String.raw`\PSunit=1mm \PSpicture{0.3\textwidth}{0.1\columnwidth}\spline{0 0 10 10 20 0 30 5}\endPSpicture`,
  },
  {
    name: 'the environment form with bare arguments',
    pic: String.raw`\begin{PSpicture}\bredde{1,5cm}\spline{0 0 50 40 100 0}\end{PSpicture}`,
  },
  {
    name: 'em and ex in LaTeX, \\makeatletter macros',
    defs: String.raw`\makeatletter\def\my@bue#1{\spline{0 0 #1 1 2 0}}\def\bue{\my@bue{1}}\makeatother`,
    pic: String.raw`\PSunit=1em \PSpicture{3em}{1ex}\bue\endPSpicture`,
  },
];

/** A document of the cases, each picture in a box whose width, height and depth TeX writes out. */
function document(cases: Case[], latex: boolean): string {
  const body = cases.map(
    (c, k) =>
      `${c.defs ?? ''}\n\\setbox0=\\hbox{${c.pic}}%\n\\immediate\\write16{[CASE ${k} \\the\\wd0,\\the\\ht0,\\the\\dp0]}\\box0\n`,
  );
  return latex
    ? `\\documentclass{article}\\usepackage{pspictures}\n\\begin{document}\n${body.join('')}\\end{document}\n`
    : `\\input pspictures.sty\n${body.join('')}\\bye\n`;
}

/** The boxes TeX measured, in pt, by case. */
function boxes(log: string): Array<[number, number, number]> {
  const out: Array<[number, number, number]> = [];
  for (const m of log.matchAll(/\[CASE (\d+) (-?[\d.]+)pt,(-?[\d.]+)pt,(-?[\d.]+)pt\]/g))
    out[Number(m[1])] = [Number(m[2]), Number(m[3]), Number(m[4])];
  return out;
}

const HAVE = toolsAvailable(['tex', 'latex', 'dvips']);
const dirs: Array<() => void> = [];
afterAll(() => dirs.forEach((r) => r()));

for (const [engine, cases] of [
  ['tex', PLAIN],
  ['latex', LATEX],
] as const) {
  describe.skipIf(!HAVE)(`the constructs in real TeX (${engine})`, () => {
    const src = document(cases, engine === 'latex');
    let texBoxes: Array<[number, number, number]> = [];
    let codes: string[] = [];
    let figures: Figure[] = [];

    beforeAll(async () => {
      const { dir, remove } = workDir();
      dirs.push(remove);
      const r = await runTex(engine, dir, 'constructs', src);
      expect(r.errors).toBe('');
      texBoxes = boxes(r.log);
      // dvips may break a line between "@beginspecial" and "@setspecial", which specials() expects together
      codes = specials(
        (await dvips(dir, 'constructs')).replace(/@beginspecial\s+@setspecial/g, '@beginspecial @setspecial'),
      );
      const parsed = parse(src);
      expect(parsed.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
      figures = parsed.figures;
    }, 120_000);

    it('TeX drew every case, and the reader read one picture for each', () => {
      expect(texBoxes.filter(Boolean)).toHaveLength(cases.length);
      expect(codes).toHaveLength(cases.length);
      expect(figures).toHaveLength(cases.length);
    });

    it.each(cases.map((c, k) => [c.name, k] as const))("%s: the box, the unit and the curves are TeX's", (_name, k) => {
      const f = figures[k];
      const [w, h, d] = texBoxes[k];
      // TeX keeps dimensions in sp and prints them so that they read back exactly: the figure's
      // size, converted as TeX converts it, is TeX's to a few sp (a register times a factor is
      // rounded once more in TeX than the figure's one product)
      expect(Math.abs(dimenToSp(f.width, f.unit) - Math.round(w * 65536)), `width ${w}pt`).toBeLessThanOrEqual(4);
      expect(Math.abs(dimenToSp(f.height, f.unit) - Math.round(h * 65536)), `height ${h}pt`).toBeLessThanOrEqual(4);
      expect(d).toBe(0);
      // the special starts with the unit in pt: "<unit> 72 mul 72.27 div dup scale"
      const unit = Number(/^\s*(-?[\d.]+) 72 mul/.exec(codes[k])?.[1]);
      expect(Math.abs(unit - dimenToPt(f.unit)), 'unit').toBeLessThan(1e-4);
      const want = expectedCurves(f);
      const got = curves(codes[k]).map(curveData);
      expect(want.length, 'curves').toBeGreaterThan(0);
      expect(got.length, 'curves').toBe(want.length);
      want.forEach((c, j) => expect(maxDiff(got[j], c.data), `curve ${j + 1}: ${c.what}`).toBeLessThan(c.tol));
    });
  });
}
