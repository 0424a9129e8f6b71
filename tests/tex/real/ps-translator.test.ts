/**
 * \PS{...} under the PDF back ends: the PostScript subset translated in TeX to PDF operators
 * (read back from pdfLaTeX's content stream), and everything else: a warning naming the word and
 * the input line, the whole \PS dropped, the document compiled, on odd and long input too. Under
 * dvips the same \PS is copied verbatim.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { compile, pagesDocument } from './engines.js';
import { contentOps, pageContents, type PdfOp } from './pdf-content.js';
import { specials } from './special.js';
import { toolsAvailable, workDir } from './tex-run.js';

const HAVE = toolsAvailable(['pdflatex', 'tex', 'dvips']);

/** \PS code and the PDF operators it becomes (after the picture's unit and width). */
const TRANSLATED: [string, string][] = [
  ['newpath 1 2 moveto 3 4 lineto 5 6 7 8 9 10 curveto closepath stroke', '1 2 m 3 4 l 5 6 7 8 9 10 c h S'],
  // relative to the current point, added in TeX
  [
    'newpath 1 1 moveto 2 0 rlineto 0 2 rlineto -2 0 rmoveto 1 1 1 2 2 2 rcurveto fill',
    '1 1 m 3.0 1.0 l 3.0 3.0 l 1.0 3.0 m 2.0 4.0 2.0 5.0 3.0 5.0 c f',
  ],
  ['newpath 0 0 moveto 10 10 lineto 10 0 lineto closepath eofill', '0 0 m 10 10 l 10 0 l h f*'],
  ['0.5 setgray 2 setlinewidth [3 1.5] 0.5 setdash [] 0 setdash', '0.5 g 0.5 G 2 w [3 1.5] 0.5 d [] 0 d'],
  ['[0.1 0.05]0 setdash [ 1 ] 0 setdash', '[0.1 0.05] 0 d [1] 0 d'],
  // a gray beyond [0, 1] is taken to its end, a negative width as its size (as PostScript does)
  ['1.5 setgray -1 setgray 10 setgray -10 setgray -2 setlinewidth', '1 g 1 G 0 g 0 G 1 g 1 G 0 g 0 G 2 w'],
  ['gsave 10 20 translate 2 3 scale 90 rotate grestore', 'q 1 0 0 1 10 20 cm 2 0 0 3 0 0 cm 0 1 -1 0 0 0 cm Q'],
  // the manual's \stroke: gsave keeps the path, so it is filled and then stroked
  [
    'newpath 0 0 moveto 10 10 lineto 10 0 lineto gsave 0.8 setgray fill grestore stroke',
    'q 0.8 g 0.8 G 0 0 m 10 10 l 10 0 l f Q 0 0 m 10 10 l 10 0 l S',
  ],
  // a translate while the path is built: the path stays where it was on the page
  [
    'newpath 0 0 moveto 1 1 translate 1 0 lineto stroke -1 -1 translate',
    '1 0 0 1 1 1 cm -1.0 -1.0 m 1 0 l S 1 0 0 1 -1 -1 cm',
  ],
  [
    'newpath 0 0 moveto 2 2 scale 1 1 lineto stroke 0.5 0.5 scale',
    '2 0 0 2 0 0 cm 0.0 0.0 m 1 1 l S 0.5 0 0 0.5 0 0 cm',
  ],
  // numbers as PostScript and PDF write them; nothing to paint, nothing painted
  ['+1 -.5 moveto 2. 0 lineto stroke newpath stroke closepath fill', '+1 -.5 m 2. 0 l S'],
  ['', ''],
];

/** \PS code that does not translate: the word the warning must name, and why. */
const DROPPED: [string, string, string][] = [
  ['0.2 0.2 moveto (hello) show', '(hello)', 'is not in the PostScript translated for PDF'],
  ['0 0 moveto 1 1 lineto stroke 1 2 add', 'add', 'is not in the PostScript translated for PDF'],
  ['/x 1 def', '/x', 'is not in the PostScript translated for PDF'],
  ['{0 0 moveto} repeat', '{0', 'is not in the PostScript translated for PDF'],
  ['\\relax 0 0 moveto', '\\relax', 'is not in the PostScript translated for PDF'],
  ['1e3 0 moveto', '1e3', 'is not a number'],
  ['1.2.3 0 moveto', '1.2.3', 'is not a number'],
  ['- 0 moveto', '-', 'is not a number'],
  ['1 lineto', 'lineto', 'needs 2 operand(s)'],
  ['newpath 1 1 lineto', 'lineto', 'has no current point'],
  ['newpath 1 1 2 2 3 3 curveto', 'curveto', 'has no current point'],
  ['1 rlineto', 'rlineto', 'needs 2 operand(s)'],
  ['1 1 rlineto', 'rlineto', 'has no current point'],
  ['1 2', '2', 'is left on the stack with 2 operand(s) in all'],
  ['1 [2] moveto', 'moveto', 'needs numbers'],
  [']', ']', 'has no [ before it'],
  ['[1 -2] 0 setdash', 'setdash', 'has a negative dash'],
  ['[0 0] 0 setdash', 'setdash', 'has a dash array of zeros'],
  ['1 setdash', 'setdash', 'needs an array and a number'],
  ['0 0 scale', 'scale', 'scales by 0'],
  ['100000 0 moveto 0 0 rlineto', 'rlineto', 'needs numbers below 100000'],
  ['0 0 1 0 99999 arc', 'arc', 'needs angles below 10000 degrees'],
  [`${'gsave '.repeat(33)}`, 'gsave', 'nests more than 32 deep'],
  // odd and long input ends, and fast: 10000 marks, a 100000-character word, 600 numbers
  ['[ '.repeat(10_000), '[', 'makes more than 500 operands'],
  [`${'x'.repeat(100_000)} 0 moveto`, 'x'.repeat(100_000), 'is not in the PostScript translated for PDF'],
  ['1 '.repeat(600), '1', 'makes more than 500 operands'],
];

const dirs: (() => void)[] = [];
let ops: PdfOp[][] = [];
let log = '';
let lines: number[] = [];
let dvipsCode: string[] = [];

/** The picture's operators between its width (`w`) and its closing `Q`, as text. */
function inner(o: PdfOp[]): string {
  const start = o.findIndex((x, i) => x.op === 'w' && o[i - 1]?.op === 'cm' && o[i - 2]?.op === 'q');
  let depth = 1,
    end = start + 1;
  for (; end < o.length; end++) {
    if (o[end].op === 'q') depth++;
    if (o[end].op === 'Q' && --depth === 0) break;
  }
  return o
    .slice(start + 1, end)
    .map((x) => x.text)
    .join(' ')
    .replace(/\[ /g, '[')
    .replace(/ \]/g, ']');
}

describe.skipIf(!HAVE)('\\PS under the PDF back ends', () => {
  beforeAll(async () => {
    const { dir, remove } = workDir();
    dirs.push(remove);
    const all = [...TRANSLATED.map(([c]) => c), ...DROPPED.map(([c]) => c)];
    // a picture per page: \PS with the code, one line each
    const pages = all.map((code) => ({
      body: `{\\PSunit=1pt \\PSpicture{100bp}{100bp}\n\\PS{${code}}\n\\endPSpicture}`,
      w: 100,
      h: 100,
    }));
    const src = pagesDocument('pdflatex', pages);
    const srcLines = src.split('\n');
    lines = all.map((code) => srcLines.indexOf(`\\PS{${code}}`) + 1);
    const t0 = performance.now();
    const c = await compile('pdflatex', dir, 'ps', src);
    console.log(`\\PS translator: ${all.length} pictures, pdflatex ${(performance.now() - t0).toFixed(0)} ms`);
    ops = pageContents(c.pdf!).map(contentOps);
    log = c.log.replace(/\n/g, '');
    const d = await compile('tex+dvips', dir, 'dv', pagesDocument('tex+dvips', pages));
    dvipsCode = specials(d.ps!);
  }, 120_000);
  afterAll(() => dirs.forEach((r) => r()));

  it.each(TRANSLATED.map(([code, pdf], k) => [code.slice(0, 60), pdf, k] as const))('translates %s', (_, pdf, k) => {
    expect(inner(ops[k])).toBe(pdf);
  });

  it.each(DROPPED.map(([code, word, why], k) => [code.slice(0, 40), word, why, k] as const))(
    'drops %s with a warning naming the word and the line',
    (_, word, why, k) => {
      const i = TRANSLATED.length + k;
      expect(inner(ops[i]), 'nothing of the \\PS is drawn').toBe('');
      const msg = `Package pspictures Warning: \\PS dropped: \`${word}' ${why} on input line ${lines[i]}.`;
      expect(log).toContain(msg);
    },
  );

  it('warns once for each dropped \\PS and for nothing else', () => {
    expect(log.match(/Package pspictures Warning/g)).toHaveLength(DROPPED.length);
  });

  it('under dvips copies each \\PS verbatim, without a warning', () => {
    expect(dvipsCode).toHaveLength(TRANSLATED.length + DROPPED.length);
    expect(dvipsCode[TRANSLATED.length].replace(/\s+/g, ' ')).toContain('0.2 0.2 moveto (hello) show');
    expect(dvipsCode[0].replace(/\s+/g, ' ')).toContain(TRANSLATED[0][0]);
  });

  it('leaves the picture as it was when a \\PS is dropped, and closes what gsave opened', async () => {
    const { dir, remove } = workDir();
    dirs.push(remove);
    const body = `{\\PSunit=1pt \\PSpicture{100bp}{100bp}
\\PS{gsave 0.5 setgray newpath 0 0 moveto}\\PS{grestore 5 5 lineto (x) show}\\PS{1 1 lineto stroke}
\\endPSpicture}`;
    const c = await compile('pdflatex', dir, 'st', pagesDocument('pdflatex', [{ body, w: 100, h: 100 }]));
    const o = contentOps(pageContents(c.pdf!)[0]);
    // the gsave stands (the grestore was in the dropped \PS), the path goes on; Q closes the q
    expect(inner(o)).toBe('q 0.5 g 0.5 G 0 0 m 1 1 l S Q');
  });
});
