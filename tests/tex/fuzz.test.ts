/** Token soup: parse never throws, and whatever it reads, write() writes and parse() reads back. */
import { describe, expect, it } from 'vitest';
import { parse } from '../../src/tex/index.js';
import { mulberry32 } from './random-figure.js';
import { expectWrittenBack } from './written-back.js';

const TOKENS = [
  '\\PSpicture',
  '\\endPSpicture',
  '{',
  '}',
  '{10pt}',
  '{3\\PSunit}',
  '\\spline',
  '\\cspline',
  '{0 0 1 1 2 2}',
  '{1 2}',
  '{0 0 1 1}',
  '\\TX',
  '\\rotateRTX',
  '%',
  '%pspictures-spline kind=natural parameterization=chordal\n',
  '%pspictures-points 0 0 1 1 2 2\n',
  '%pspictures-end\n',
  '%pspictures-guides 1 2 3 4\n',
  '\n',
  ' 3 ',
  '\\PS{',
  '\\def\\stroke',
  '\\def',
  '\\let',
  '\\let\\newpath=\\relax',
  '\\llcoords{1 2}',
  'x',
  '\\putPSmarks',
  '\\putTeXmarks',
  '\\PSunit=',
  '\\PSunit',
  '\\PSlinewidth',
  '=',
  '2\\PSlinewidth',
  'true',
  'cm',
  '\\setdash',
  '\\setPSarrowheadlength',
  '\\setPSlinewidth',
  '\\dspline',
  '\\PSarc',
  '\\PSarrow',
  '\\PScircle',
  '{0 0 1}',
  '\\newpath',
  '\\stroke',
  '\\',
  '-',
  '.',
  '\\longpath',
  '\\subpaths',
  '\\normalpaths',
  '\\shortpaths',
  '\\endPSpicturex',
  '\\{',
  '{gsave 0.5 setgray fill grestore}',
];

describe('token soup', () => {
  it('5000 random sources: no throw; every figure read is valid and round trips through the writer', () => {
    const rand = mulberry32(2024);
    let figures = 0;
    for (let k = 0; k < 5000; k++) {
      let s = '';
      const len = 1 + Math.floor(rand() * 30);
      for (let i = 0; i < len; i++) s += TOKENS[Math.floor(rand() * TOKENS.length)];
      const r = parse(s);
      for (const d of r.diagnostics) {
        expect(d.offset).toBeGreaterThanOrEqual(0);
        expect(d.offset).toBeLessThanOrEqual(s.length);
      }
      for (const f of r.figures) {
        figures++;
        expectWrittenBack(f, s);
      }
    }
    expect(figures).toBeGreaterThan(500);
  });
});
