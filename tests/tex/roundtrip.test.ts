import { describe, expect, it } from 'vitest';
import { parse, write } from '../../src/tex/index.js';
import { validateFigure } from '../../src/figure/validate.js';
import { mulberry32, randomFigure } from './random-figure.js';

function roundTrip(seed: number, decimals: number, precision?: number) {
  const f = randomFigure(mulberry32(seed), decimals);
  expect(validateFigure(f)).toEqual([]);
  const tex = write(f, precision === undefined ? {} : { precision });
  const r = parse(tex);
  // a random figure may join curves after \longpath while \newpath is on: a valid Figure whose
  // TeX dvips cannot run, which the reader says (the only diagnostic allowed here)
  expect(r.diagnostics.filter((d) => !/ after \\longpath starts with \\newpath/.test(d.message))).toEqual([]);
  expect(r.figures).toHaveLength(1);
  expect(r.figures[0]).toEqual(f);
  expect(write(r.figures[0], precision === undefined ? {} : { precision })).toBe(tex);
  for (const line of tex.split('\n')) expect(line.length).toBeLessThanOrEqual(100);
  return tex;
}

describe('parse(write(f)) round trips', () => {
  it('400 seeded random figures come back equal, and written again byte for byte', () => {
    let precomputed = 0;
    for (let seed = 1; seed <= 400; seed++) {
      const tex = roundTrip(seed, 3);
      if (tex.includes('%pspictures-spline')) precomputed++;
    }
    // the precomputed form was exercised, not only the macros
    expect(precomputed).toBeGreaterThan(50);
  });

  it('at precision 2, figures with 2 decimals round trip', () => {
    for (let seed = 1000; seed < 1100; seed++) roundTrip(seed, 2, 2);
  });

  it('several figures in one source come back in order', () => {
    const figs = [1, 2, 3].map((s) => randomFigure(mulberry32(s * 77), 3));
    const tex = 'Text before.\n' + figs.map((f) => write(f)).join('\nText between.\n') + 'Text after.\n';
    const r = parse(tex);
    expect(r.diagnostics).toEqual([]);
    expect(r.figures).toEqual(figs);
  });
});
