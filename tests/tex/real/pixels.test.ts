/**
 * The same figure drawn four ways, compared pixel by pixel at 300 dpi: our TeX through the
 * package, tex and dvips, rendered by Ghostscript, against our SVG in Chromium, our EPS in
 * Ghostscript and our TikZ through pdfLaTeX and pdftoppm. Label-free figures (TeX sets the
 * labels, the exporters approximate them). Every dark pixel of one rendering must lie within
 * 2 px of a dark pixel of the other, both ways (but for at most 0.01% of them, within 3 px).
 */
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Browser } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { resolve } from '../../../src/figure/resolve.js';
import type { Figure } from '../../../src/figure/types.js';
import { validateFigure } from '../../../src/figure/validate.js';
import { toEPS, toSVG, toTikZ } from '../../../src/export/index.js';
import { write } from '../../../src/tex/index.js';
import { EXAMPLES } from '../../export/examples.js';
import { randomFigure } from '../../export/random-figures.js';
import { compareRasters, renderSvg, type Comparison } from './pixels.js';
import { figureSizeBp, mulberry32, plainPage } from './special.js';
import { dvips, ghostscript, runTex, toolsAvailable, workDir, type Gray } from './tex-run.js';

const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const HAVE = toolsAvailable(['tex', 'dvips', 'gs', 'pdflatex', 'pdftoppm', CHROMIUM]);
const DPI = 300;
const dirs: Array<() => void> = [];
let browser: Browser | undefined;

const noLabels = (f: Figure): Figure => ({ ...f, items: f.items.filter((it) => it.type !== 'label') });
const named: [string, Figure][] = Object.entries(EXAMPLES)
  .filter(([n]) => n !== 'subpaths')
  .map(([n, f]) => [n, noLabels(f)]);
const rnd = mulberry32(300);
for (let i = 0; named.length < 20 && i < 40; i++) {
  const f = noLabels(randomFigure(rnd));
  if (f.items.length > 0 && validateFigure(f).length === 0) named.push([`random ${i}`, f]);
}

/** TeX's rendering of a figure: write(), plain TeX, dvips, Ghostscript. */
async function texRaster(dir: string, f: Figure): Promise<Gray> {
  const { w, h } = figureSizeBp(f);
  const r = await runTex('tex', dir, 'fig', plainPage(write(f), w, h));
  if (!r.ok) throw new Error(`tex failed:\n${r.errors}`);
  await dvips(dir, 'fig');
  return ghostscript(dir, 'fig.ps', DPI);
}

/** All TikZ pictures in one pdfLaTeX document, one page each, each page the picture's size. */
async function tikzRasters(figs: Figure[]): Promise<Gray[]> {
  const { dir, remove } = workDir();
  dirs.push(remove);
  const pages = figs.map((f) => {
    const { w, h } = figureSizeBp(f);
    return `\\pdfpagewidth=${w.toFixed(4)}bp \\pdfpageheight=${h.toFixed(4)}bp\n\\noindent ${toTikZ(resolve(f))}\\newpage`;
  });
  const src = [
    '\\documentclass{article}',
    '\\usepackage{tikz}',
    '\\pagestyle{empty}',
    '\\hoffset=-1in \\voffset=-1in \\oddsidemargin=0pt \\evensidemargin=0pt \\topmargin=0pt \\headheight=0pt \\headsep=0pt',
    '\\textwidth=2000bp \\textheight=2000bp \\parindent=0pt \\parskip=0pt \\topskip=0pt',
    '\\begin{document}',
    ...pages,
    '\\end{document}',
    '',
  ].join('\n');
  const r = await runTex('pdflatex', dir, 'tikz', src);
  if (!r.ok) throw new Error(`pdflatex failed on the TikZ:\n${r.errors}`);
  const out: Gray[] = [];
  for (let p = 1; p <= figs.length; p++) {
    out.push(await pdftoppmPage(dir, p));
  }
  return out;
}

async function pdftoppmPage(dir: string, page: number): Promise<Gray> {
  const { execFileSync } = await import('node:child_process');
  execFileSync(
    'pdftoppm',
    ['-gray', '-r', String(DPI), '-f', String(page), '-l', String(page), '-singlefile', 'tikz.pdf', 'page'],
    { cwd: dir },
  );
  const { readFileSync } = await import('node:fs');
  const { readPgm } = await import('./tex-run.js');
  return readPgm(readFileSync(join(dir, 'page.pgm')));
}

const results: string[] = [];
const failures: string[] = [];
let compared = 0;
/** Records a comparison; the test fails at the end, listing every one outside the tolerance. */
function expectClose(what: string, c: Comparison): void {
  const line = `${what.padEnd(36)} dark px ${String(c.darkA).padStart(7)} / ${String(c.darkB).padStart(7)}  max dist ${c.maxDist.toFixed(2)} px  beyond 1 px ${(100 * c.beyond1).toFixed(3)}%, 2 px ${(100 * c.beyond2).toFixed(4)}%`;
  results.push(line);
  // within a pixel: the dark pixels of one lie within one pixel (in x and in y) of the other's,
  // but for stray antialiasing pixels: at most 0.5% need the diagonal (sqrt 2), at most 0.01%
  // (one pixel in 10,000: pdftoppm and Chromium round stroke edges their own way) are up to
  // 2.5 px off. Measured worst: 0.24% beyond 1 px, one pixel at 2.24 px in a TikZ rendering.
  if (c.darkA < 50 || c.darkB < 50 || c.maxDist > 2.5 || c.beyond1 > 5e-3 || c.beyond2 > 1e-4)
    failures.push(`${line} ${JSON.stringify(c.worst)}`);
  compared++;
}

describe.skipIf(!HAVE)('pixels: TeX + dvips + Ghostscript against SVG, EPS and TikZ at 300 dpi', () => {
  beforeAll(async () => {
    browser = await chromium.launch({ executablePath: CHROMIUM, args: ['--no-sandbox', '--disable-gpu'] });
  });
  afterAll(async () => {
    await browser?.close();
    dirs.forEach((r) => r());
    if (results.length) console.log(results.join('\n'));
  });

  it('every figure matches within a pixel', async () => {
    const tikz = tikzRasters(named.map(([, f]) => f));
    // TeX and EPS rasters, two figures at a time
    const tex: Gray[] = [],
      eps: Gray[] = [];
    for (let i = 0; i < named.length; i += 2) {
      await Promise.all(
        named.slice(i, i + 2).map(async ([, f], j) => {
          const { dir, remove } = workDir();
          dirs.push(remove);
          tex[i + j] = await texRaster(dir, f);
          // TeX's page is the picture box, which cuts what overshoots it: the exports clipped to it
          writeFileSync(join(dir, 'fig.eps'), toEPS(resolve(f), { clip: true }));
          eps[i + j] = await ghostscript(dir, 'fig.eps', DPI, true);
        }),
      );
    }
    const tk = await tikz;
    for (let i = 0; i < named.length; i++) {
      const [name, f] = named[i];
      const { w, h } = figureSizeBp(f);
      const a = tex[i];
      // random figures may lie outside their box: nothing to compare
      if (name.startsWith('random') && a.data.every((v) => v >= 96)) continue;
      const svg = await renderSvg(browser!, toSVG(resolve(f), { clip: true }), w, h, a.width, a.height, DPI / 72);
      expectClose(`${name}: SVG (Chromium)`, compareRasters(a, svg));
      // Ghostscript crops the EPS to its %%HiResBoundingBox: with clip, the picture box itself
      expectClose(`${name}: EPS (Ghostscript)`, compareRasters(a, eps[i]));
      expectClose(`${name}: TikZ (pdfLaTeX, pdftoppm)`, compareRasters(a, tk[i]));
    }
    expect(failures, 'renderings farther than a pixel apart').toEqual([]);
    expect(compared).toBeGreaterThanOrEqual(3 * 14);
  }, 240_000);
});
