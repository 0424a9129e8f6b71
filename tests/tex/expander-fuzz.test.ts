/** Random macro programs: the expander never throws and always ends within its budget. */
import { describe, expect, it } from 'vitest';
import { parse } from '../../src/tex/index.js';
import { mulberry32 } from './random-figure.js';

const PIECES = [
  '\\def\\a{\\b\\a}',
  '\\def\\b#1{#1#1}',
  '\\def\\c#1.#2;{\\a#2#1}',
  '\\edef\\d{\\b{x}}',
  '\\let\\e=\\a',
  '\\a',
  '\\b',
  '\\c',
  '\\d',
  '\\e',
  '{',
  '}',
  '\\begingroup',
  '\\endgroup',
  '\\expandafter',
  '\\csname a\\endcsname',
  '\\newcommand\\f[2][1]{\\f{#2}#1}',
  '\\f',
  '[',
  ']',
  '.',
  ';',
  '#',
  '##',
  '\\PSpicture{1pt}{1pt}',
  '\\endPSpicture',
  '\\spline{0 0 \\a 1 1 2 2}',
  '\\PSline{0 0 1 1}',
  '\\newdimen\\w',
  '\\w=1cm',
  '\\advance\\w\\w',
  '\\the\\w',
  '\\number\\w',
  ' ',
  '\n',
  '%',
  '\\par',
  '\\noexpand',
  '\\global',
];

describe('the expander on random macro programs', () => {
  it('300 programs: no throw, each parse ends', () => {
    const rand = mulberry32(2026);
    for (let k = 0; k < 300; k++) {
      let src = '';
      const n = 5 + Math.floor(rand() * 40);
      for (let j = 0; j < n; j++) src += PIECES[Math.floor(rand() * PIECES.length)];
      const t = performance.now();
      const r = parse(src);
      expect(Array.isArray(r.diagnostics), src).toBe(true);
      expect(performance.now() - t, src).toBeLessThan(20_000);
    }
  }, 600_000);
});
