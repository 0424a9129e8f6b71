/**
 * Random macro programs, seeded: definitions that recurse, double, nest and delimit, groups,
 * conditionals, registers and the package's commands, in random order. Whatever a program
 * does, parse never throws and ends (an endless one at the budget, with its error), every
 * diagnostic points into the source, and every picture read is a valid figure that the writer
 * writes as plain TeX and parse reads back as it was.
 */
import { describe, expect, it } from 'vitest';
import { MAX_DIAGNOSTICS, parse } from '../../src/tex/index.js';
import { mulberry32 } from './random-figure.js';
import { expectWrittenBack } from './written-back.js';

const PIECES = [
  // definitions: recursive, doubling, delimited, growing, an optional argument, \edef, \let
  '\\def\\a{\\b\\a}',
  '\\def\\b#1{#1#1}',
  '\\def\\c#1.#2;{\\a#2#1}',
  '\\def\\g#1{\\g{#1#1}}',
  '\\edef\\d{\\b{x}}',
  '\\let\\e=\\a',
  '\\newcommand\\f[2][1]{\\f{#2}#1}',
  '\\def\\p#1#2{#1 #2}',
  '\\def\\q{0 0 1 1 2 0}',
  '\\long\\def\\h#1\\par{#1}',
  '\\newenvironment{w}{\\begingroup}{\\endgroup}',
  '\\newif\\ifs',
  // uses
  '\\a',
  '\\b',
  '\\c',
  '\\d',
  '\\e',
  '\\f',
  '\\g',
  '\\h',
  '\\p{1}{2}',
  '\\stru',
  '\\sfalse',
  '\\begin{w}',
  '\\end{w}',
  // structure and primitives
  '{',
  '}',
  '\\begingroup',
  '\\endgroup',
  '\\expandafter',
  '\\csname a\\endcsname',
  '\\noexpand',
  '\\global',
  '\\ifs',
  '\\ifnum\\n>1 ',
  '\\ifdim\\w<2cm ',
  '\\ifx\\a\\e',
  '\\else',
  '\\fi',
  '[',
  ']',
  '.',
  ';',
  ',',
  '#',
  '##',
  ' ',
  '\n',
  '%',
  '\\par',
  // registers
  '\\newdimen\\w',
  '\\newcount\\n',
  '\\w=1cm',
  '\\n=3 ',
  '\\advance\\w\\w',
  '\\multiply\\n 2 ',
  '\\the\\w',
  '\\number\\n',
  '\\PSunit=2em',
  // the package
  '\\PSpicture{1pt}{1pt}',
  '\\PSpicture\\w\\w',
  '\\PSpicture{\\n\\PSunit}{1,5ex}',
  '\\endPSpicture',
  '\\spline{0 0 \\a 1 1 2 2}',
  '\\spline{0 0 1,5 1 3 0}',
  '\\expandafter\\spline\\expandafter{\\q}',
  '\\PSline{0 0 \\p{1}{1}}',
  '\\PSline{0 0 1 1}',
  '\\TX{$x$}{\\p00}',
];

/** Programs per run: enough to meet each piece many times in many orders, a few seconds in all. */
const PROGRAMS = 600;

describe('the expander on random macro programs', () => {
  it(`${PROGRAMS} programs: no throw, each ends, diagnostics point into the source, pictures round-trip`, () => {
    const rand = mulberry32(2026);
    let pictures = 0,
      budgetErrors = 0;
    for (let k = 0; k < PROGRAMS; k++) {
      let src = '';
      const n = 5 + Math.floor(rand() * 40);
      for (let j = 0; j < n; j++) src += PIECES[Math.floor(rand() * PIECES.length)];
      const r = parse(src);
      expect(r.diagnostics.length, src).toBeLessThanOrEqual(MAX_DIAGNOSTICS + 1);
      for (const d of r.diagnostics) {
        expect(d.offset, src).toBeGreaterThanOrEqual(0);
        expect(d.offset, src).toBeLessThanOrEqual(src.length);
        expect(d.line >= 1 && d.column >= 1, src).toBe(true);
        if (/the expansion (produced more than|nests more than)/.test(d.message)) budgetErrors++;
      }
      for (const f of r.figures) {
        pictures++;
        expectWrittenBack(f, src);
      }
    }
    // the programs explore: many draw, and many run away and are stopped by the budget
    expect(pictures).toBeGreaterThan(PROGRAMS / 2);
    expect(budgetErrors).toBeGreaterThan(PROGRAMS / 20);
  }, 120_000);
});
