/** The check the fuzzers make of every figure they read: valid, and written back as it was. */
import { expect } from 'vitest';
import { parse, write } from '../../src/tex/index.js';
import { validateFigure } from '../../src/figure/validate.js';
import type { Figure } from '../../src/figure/types.js';

/** `f` is a valid figure, and its TeX from the writer reads back to `f`; `source` names the case. */
export function expectWrittenBack(f: Figure, source: string): void {
  expect(validateFigure(f), source).toEqual([]);
  const again = parse(write(f));
  // (the one warning the TeX of a valid figure can earn: curves joined after \longpath with \newpath on)
  expect(
    again.diagnostics.filter((d) => !/ after \\longpath starts with \\newpath/.test(d.message)),
    source,
  ).toEqual([]);
  expect(again.figures[0], source).toEqual(f);
}
