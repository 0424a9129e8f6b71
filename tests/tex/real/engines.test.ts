/**
 * pspictures.sty under every engine a user has: the manual's examples, the fill idioms, the
 * writer's examples and seeded random figures, one page each, in one document per pipeline (tex +
 * dvips, pdftex, pdflatex, lualatex, latex + dvipdfmx, xelatex), two compiling at a time. Each
 * page of each PDF must put the same ink as dvips's PostScript within a pixel at 300 dpi, labels
 * included, and the curves in its content stream must be the very numbers of dvips's special,
 * which are the solver's within TeX's tolerance.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Figure } from '../../../src/figure/types.js';
import { validateFigure } from '../../../src/figure/validate.js';
import { write } from '../../../src/tex/index.js';
import { EXAMPLES } from '../../export/examples.js';
import { randomFigure } from '../../export/random-figures.js';
import { compile, limited, pagesDocument, PIPELINES, type Page, type Pipeline } from './engines.js';
import { IDIOMS } from './idioms.js';
import { MANUAL_EXAMPLES } from './manual-examples.js';
import { contentOps, pageContents, pdfCurves } from './pdf-content.js';
import { compareInk, inkRaster, type InkRaster } from './pixels.js';
import {
  curveData,
  curves,
  expectedCurves,
  figureSizeBp,
  maxDiff,
  mulberry32,
  specials,
  type PsCurve,
} from './special.js';
import { renderPages, toolsAvailable, workDir, type Gray } from './tex-run.js';

const HAVE = toolsAvailable([
  'tex',
  'dvips',
  'gs',
  'pdftex',
  'pdflatex',
  'lualatex',
  'latex',
  'dvipdfmx',
  'xelatex',
  'pdftoppm',
]);
const DPI = 300;

interface Named extends Page {
  name: string;
  figure?: Figure;
}
const hand = (e: { name: string; tex: string; w: number; h: number }): Named => ({
  name: e.name,
  body: e.tex,
  w: e.w,
  h: e.h,
});
const written = (name: string, f: Figure): Named => ({ name, body: write(f), figure: f, ...figureSizeBp(f) });
const rnd = mulberry32(9);
const randoms: Named[] = [];
for (let i = 0; randoms.length < 12; i++) {
  const f = randomFigure(rnd);
  for (const it of f.items) if (it.type === 'label' && it.align !== 'rotate') delete it.angle;
  const { w, h } = figureSizeBp(f);
  // pages up to about 4.5 inches: rasters of about 1400 x 1400 pixels
  if (validateFigure(f).length === 0 && w < 330 && h < 330) randoms.push(written(`random ${i}`, f));
}
const PAGES: Named[] = [
  ...MANUAL_EXAMPLES.map(hand),
  ...IDIOMS.map(hand),
  // 'subpaths' shows text with PostScript, which the PDF back ends drop (tests/tex/real/ps-translator)
  ...Object.entries(EXAMPLES)
    .filter(([n]) => n !== 'subpaths')
    .map(([n, f]) => written(n, f)),
  ...randoms,
];

interface Result {
  ms: number;
  pages: Gray[];
  /** dvips: each page's special; PDF: each page's content stream. */
  streams: string[];
  log: string;
}
const results = new Map<Pipeline, Result>();
const dirs: (() => void)[] = [];

describe.skipIf(!HAVE)('every engine draws the same picture', () => {
  beforeAll(async () => {
    await limited(
      2,
      PIPELINES.map((p) => async () => {
        const t0 = performance.now();
        const { dir, remove } = workDir();
        dirs.push(remove);
        const c = await compile(p, dir, 'all', pagesDocument(p, PAGES));
        const pages = await renderPages(dir, c.file, DPI);
        const streams = c.ps ? specials(c.ps) : pageContents(c.pdf!);
        results.set(p, { ms: performance.now() - t0, pages, streams, log: c.log });
      }),
    );
    console.log(
      `engines: ${PAGES.length} pages; compile and render (ms): ` +
        PIPELINES.map((p) => `${p} ${results.get(p)!.ms.toFixed(0)}`).join(', '),
    );
  }, 400_000);
  afterAll(() => dirs.forEach((r) => r()));

  const BACKEND: Record<Pipeline, string> = {
    'tex+dvips': 'dvips',
    pdftex: 'pdftex',
    pdflatex: 'pdftex',
    lualatex: 'luatex',
    'latex+dvipdfmx': 'dvipdfmx', // the package option [dvipdfmx]
    xelatex: 'dvipdfmx',
  };
  it.each(PIPELINES)('%s compiles every page for its back end, warning of nothing', (p) => {
    const r = results.get(p)!;
    expect(r.pages.length).toBe(PAGES.length);
    expect(r.streams.length).toBe(PAGES.length);
    expect(r.log).not.toMatch(/PSpictures warning|Package pspictures Warning/);
    const said = [...r.log.replace(/\n/g, '').matchAll(/drawing for (\w+)/g)].map((m) => m[1]);
    expect(said).toEqual([BACKEND[p]]); // said once, in the log
  });

  const refs: InkRaster[] = [];
  it.each(PIPELINES.slice(1))("%s: every page's ink within a pixel of dvips's at 300 dpi", (p) => {
    const ref = results.get('tex+dvips')!.pages,
      got = results.get(p)!.pages;
    const bad: string[] = [];
    let dark = 0;
    PAGES.forEach((page, k) => {
      const w = Math.floor((page.w * DPI) / 72),
        h = Math.floor((page.h * DPI) / 72);
      const c = compareInk((refs[k] ??= inkRaster(ref[k], w, h)), got[k], w, h);
      dark += c.darkA;
      // a page whose figure lies outside its box is compared all the same (nothing against nothing)
      if (c.dark || c.ink || c.gray)
        bad.push(`${page.name}: ${c.dark} dark, ${c.ink} inked, ${c.gray} gray pixels off ${JSON.stringify(c.worst)}`);
    });
    expect(bad).toEqual([]);
    expect(dark).toBeGreaterThan(100_000); // the pages do hold ink
  });

  it.each(PIPELINES.slice(1))("%s: the PDF's curves are the numbers of dvips's special", (p) => {
    const ref = results.get('tex+dvips')!.streams,
      got = results.get(p)!.streams;
    let compared = 0;
    PAGES.forEach((page, k) => {
      const want = curves(ref[k]);
      const have = pdfCurves(contentOps(got[k]));
      // the PDF holds more curves (arcs and marks become cubics): dvips's appear among them in order
      let j = 0;
      for (const c of want) {
        while (j < have.length && !sameCurve(have[j], c)) j++;
        expect(j, `${page.name}: a curve of dvips's special is not in the PDF`).toBeLessThan(have.length);
        j++;
        compared++;
      }
    });
    expect(compared).toBeGreaterThan(30);
  });

  it.each(PIPELINES.slice(1))("%s: the splines in the PDF are the solver's within TeX's tolerance", (p) => {
    const got = results.get(p)!.streams;
    let worst = 0,
      n = 0;
    PAGES.forEach((page, k) => {
      if (!page.figure) return;
      const have = pdfCurves(contentOps(got[k]));
      let j = 0;
      for (const e of expectedCurves(page.figure)) {
        while (j < have.length && maxDiff(curveData(have[j]), e.data) > e.tol) j++;
        expect(j, `${page.name}, ${e.what}: not in the PDF within ${e.tol}`).toBeLessThan(have.length);
        worst = Math.max(worst, maxDiff(curveData(have[j]), e.data) / e.tol);
        j++;
        n++;
      }
    });
    console.log(`${p}: ${n} splines, worst error / tolerance ${worst.toFixed(3)}`);
    expect(n).toBeGreaterThan(20);
  });
});

function sameCurve(a: PsCurve, b: PsCurve): boolean {
  return maxDiff(curveData(a), curveData(b)) === 0;
}
