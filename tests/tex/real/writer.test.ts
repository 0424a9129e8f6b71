/**
 * What our TeX writer emits, compiled by real TeX with our package: the examples and seeded
 * random figures, with plain TeX and LaTeX through dvips. Every curve in the special is the
 * solver's: the splines TeX solves within TeX's fixed-point tolerance, the precomputed form
 * (chordal, centripetal, parabolic, too many points) to the printed digits.
 */
import { afterAll, describe, expect, it } from 'vitest';
import type { Figure } from '../../../src/figure/types.js';
import { validateFigure } from '../../../src/figure/validate.js';
import { write } from '../../../src/tex/index.js';
import { EXAMPLES, style } from '../../export/examples.js';
import { randomFigure } from '../../export/random-figures.js';
import {
  curveData,
  curves,
  expectedCurves,
  figureSizeBp,
  latexPage,
  maxDiff,
  mulberry32,
  plainPage,
  specials,
  texTolerance,
} from './special.js';
import { dvips, runTex, toolsAvailable, workDir, type Engine } from './tex-run.js';

const HAVE = toolsAvailable(['tex', 'etex', 'latex', 'dvips']);
const dirs: Array<() => void> = [];
afterAll(() => dirs.forEach((r) => r()));

/** Writes, compiles and reads back each figure: one page per figure. */
async function roundTrip(engine: Engine, figs: Figure[], opts: { maxSplinePoints?: number } = {}): Promise<string[]> {
  const { dir, remove } = workDir();
  dirs.push(remove);
  const w = Math.max(...figs.map((f) => figureSizeBp(f).w)),
    h = Math.max(...figs.map((f) => figureSizeBp(f).h));
  const body = figs.map((f) => write(f, opts)).join('\n\\vfill\\eject\n');
  const r = await runTex(engine, dir, 'w', engine === 'latex' ? latexPage(body, w, h) : plainPage(body, w, h));
  if (!r.ok) throw new Error(`${engine} failed on the writer's TeX:\n${r.errors}`);
  return specials(await dvips(dir, 'w'));
}

function check(figs: Figure[], codes: string[], maxSplinePoints?: number): string {
  expect(codes.length).toBe(figs.length);
  let worst = 0,
    macro = 0,
    pre = 0;
  figs.forEach((f, k) => {
    const want = expectedCurves(f, maxSplinePoints);
    const got = curves(codes[k]);
    expect(got.length, `figure ${k}: curves`).toBe(want.length);
    want.forEach((w, i) => {
      const err = maxDiff(curveData(got[i]), w.data);
      expect(err, `figure ${k}, ${w.what}`).toBeLessThanOrEqual(w.tol);
      worst = Math.max(worst, err / w.tol);
      if (w.what.includes('precomputed')) pre = Math.max(pre, err);
      else if (w.what.includes('spline')) macro = Math.max(macro, err);
    });
  });
  return `worst error / tolerance ${worst.toFixed(3)}; largest error of a spline solved by TeX ${macro.toExponential(2)}, precomputed ${pre.toExponential(2)}`;
}

const examples = Object.entries(EXAMPLES)
  .filter(([name]) => name !== 'subpaths')
  .map(([, f]) => f);
const rnd = mulberry32(6);
/** The export tests' random figures, made valid for the writer (angles only on \\rotateRTX). */
function randomValidFigure(): Figure {
  for (;;) {
    const f = randomFigure(rnd);
    for (const it of f.items) if (it.type === 'label' && it.align !== 'rotate') delete it.angle;
    if (validateFigure(f).length === 0) return f;
  }
}
const randoms = Array.from({ length: 16 }, randomValidFigure);
// a long spline: the writer precomputes it (more than 48 points)
const long: Figure = {
  version: 1,
  width: { value: 12, unit: 'PSunit' },
  height: { value: 6, unit: 'PSunit' },
  unit: { value: 1, unit: 'cm' },
  origin: [0, -3],
  items: [
    {
      type: 'spline',
      kind: 'natural',
      parameterization: 'uniform',
      style: style(),
      points: Array.from({ length: 120 }, (_, i) => [i / 10, 2 * Math.sin(i / 7)])
        .flat()
        .map((v) => Number(v.toFixed(4))),
    },
  ],
};

describe.skipIf(!HAVE)("the writer's TeX in real TeX", () => {
  it.each(['tex', 'latex'] as const)(
    "examples and random figures: every curve is the solver's (%s)",
    async (engine) => {
      const figs = [...examples, ...randoms, long];
      const worst = check(figs, await roundTrip(engine, figs));
      console.log(`${engine}: writer round trip: ${worst}`);
    },
  );

  it('a long spline written for the macros (e-TeX) and precomputed draw the same curve', async () => {
    const [macro] = curves((await roundTrip('etex', [long], { maxSplinePoints: 1000 }))[0]);
    const [pre] = curves((await roundTrip('etex', [long]))[0]);
    const pts = (long.items[0] as { points: number[] }).points;
    expect(maxDiff(curveData(macro), curveData(pre))).toBeLessThan(texTolerance(pts));
  });
});
