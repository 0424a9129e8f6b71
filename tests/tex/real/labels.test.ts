/**
 * The label layout against real TeX: 50 labels in one picture (each with `\RTX` in its own
 * cell), set by latex through pspictures.sty, dvips and Ghostscript; the same picture as our
 * SVG in Chromium and our EPS in Ghostscript, all at 300 dpi. In each cell, the ink box of each
 * rendering: ours within 15% of TeX's in width and height, and placed within 1 pt of it (its
 * left edge and its vertical middle, relative to the label's point). The picture's frame
 * registers the three rasters. Then `--labels tex` (TeX's glyph outlines placed in our SVG),
 * rendered with the page's margins so that it registers with TeX's page by geometry: within a
 * pixel of TeX's rendering (dvips and Ghostscript), and, rendered like with like (TeX's page
 * through dvisvgm, both in Chromium), every dark pixel of each on the other's ink. Prints the table.
 */
import { spawnSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium, type Browser } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { resolve } from '../../../src/figure/resolve.js';
import { toEPS, toSVG } from '../../../src/export/index.js';
import { typesetLabels } from '../../../src/export/typeset-labels.js';
import { parse } from '../../../src/tex/index.js';
import { LABEL_CASES } from './label-cases.js';
import { compareRasters, renderSvg } from './pixels.js';
import { dvips, ghostscript, runTex, toolsAvailable, workDir, type Gray } from './tex-run.js';

const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const HAVE = toolsAvailable(['latex', 'dvips', 'dvisvgm', 'gs', CHROMIUM]);
const DPI = 300;
const COLS = 2,
  ROWS = Math.ceil(LABEL_CASES.length / COLS);
const CELL_W = 7,
  CELL_H = 1.4; // cm
const W = COLS * CELL_W,
  H = ROWS * CELL_H;
const PT_PER_CM = 72.27 / 2.54;
/** The page's left and top margins (\oddsidemargin, \topmargin with the 1in offsets removed): where the picture's box starts. */
const MARGIN_PT = 2;

/** The label's point: 0.3 cm into its cell, at the cell's middle height (y up, cm). */
function point(i: number): [number, number] {
  return [(i % COLS) * CELL_W + 0.3, H - (Math.floor(i / COLS) + 0.5) * CELL_H];
}

const source = [
  '\\PSunit=1cm \\PSpicture{' + W + '\\PSunit}{' + H + '\\PSunit}',
  `\\PScline{0 0 ${W} 0 ${W} ${H} 0 ${H}}`,
  ...LABEL_CASES.map((t, i) => `\\RTX{${t}}{${point(i).join(' ')}}`),
  '\\endPSpicture',
].join('\n');

interface Ink {
  x0: number;
  x1: number;
  y0: number;
  y1: number;
}

/** The frame's outer box in pixels: the extreme dark pixels. */
function frame(g: Gray): Ink {
  let x0 = Infinity,
    x1 = -1,
    y0 = Infinity,
    y1 = -1;
  for (let y = 0; y < g.height; y++)
    for (let x = 0; x < g.width; x++)
      if (g.data[y * g.width + x] < 128) {
        x0 = Math.min(x0, x);
        x1 = Math.max(x1, x);
        y0 = Math.min(y0, y);
        y1 = Math.max(y1, y);
      }
  return { x0, x1, y0, y1 };
}

/** The ink box of cell `i` in pt relative to its label's point (y up). */
function cellInk(g: Gray, f: Ink, i: number): Ink | null {
  const sx = (f.x1 - f.x0) / W,
    sy = (f.y1 - f.y0) / H; // px per cm
  const col = i % COLS,
    row = Math.floor(i / COLS);
  const cx0 = Math.ceil(f.x0 + (col * CELL_W + 0.05) * sx),
    cx1 = Math.floor(f.x0 + ((col + 1) * CELL_W - 0.05) * sx);
  const cy0 = Math.ceil(f.y0 + (row * CELL_H + 0.05) * sy),
    cy1 = Math.floor(f.y0 + ((row + 1) * CELL_H - 0.05) * sy);
  let x0 = Infinity,
    x1 = -1,
    y0 = Infinity,
    y1 = -1;
  for (let y = cy0; y <= cy1; y++)
    for (let x = cx0; x <= cx1; x++)
      if (g.data[y * g.width + x] < 128) {
        x0 = Math.min(x0, x);
        x1 = Math.max(x1, x + 1);
        y0 = Math.min(y0, y);
        y1 = Math.max(y1, y + 1);
      }
  if (x1 < 0) return null;
  const [px, py] = point(i);
  const toX = (x: number) => ((x - f.x0) / sx - px) * PT_PER_CM;
  const toY = (y: number) => (H - (y - f.y0) / sy - py) * PT_PER_CM;
  return { x0: toX(x0), x1: toX(x1), y0: toY(y1), y1: toY(y0) };
}

/** TeX's page (`name.dvi`) as SVG through dvisvgm, glyphs as paths, with its size in bp. */
async function dvisvgmPage(dir: string, name: string): Promise<{ svg: string; wBp: number; hBp: number }> {
  const r = spawnSync('dvisvgm', ['--no-fonts', '--bbox=papersize', '-o', `${name}-page.svg`, `${name}.dvi`], {
    cwd: dir,
    encoding: 'utf8',
  });
  if (r.status !== 0) throw new Error(`dvisvgm failed: ${r.stderr}`);
  const svg = readFileSync(join(dir, `${name}-page.svg`), 'utf8');
  const size = /<svg[^>]* width='([\d.]+)pt' height='([\d.]+)pt'/.exec(svg);
  if (!size) throw new Error(`dvisvgm's page has no size in pt: ${svg.slice(0, 300)}`);
  return { svg, wBp: Number(size[1]), hBp: Number(size[2]) };
}

let browser: Browser | undefined;
const cleanup: Array<() => void> = [];
beforeAll(async () => {
  if (HAVE) browser = await chromium.launch({ executablePath: CHROMIUM, args: ['--no-sandbox', '--disable-gpu'] });
});
afterAll(async () => {
  await browser?.close();
  for (const c of cleanup) c();
});

describe.skipIf(!HAVE)(
  'labels against real TeX (latex, dvips, Ghostscript; our SVG in Chromium, our EPS in Ghostscript)',
  () => {
    it(`${LABEL_CASES.length} labels: ink boxes within 15% in width and height, placed within 1 pt`, async () => {
      const { dir, remove } = workDir();
      cleanup.push(remove);
      const doc =
        '\\documentclass{article}\\usepackage{pspictures}\\pagestyle{empty}\n' +
        `\\hoffset=-1in \\voffset=-1in \\oddsidemargin=${MARGIN_PT}pt \\topmargin=${MARGIN_PT}pt \\headheight=0pt \\headsep=0pt \\topskip=0pt \\parindent=0pt\n` +
        `\\textheight=${H + 1}cm \\textwidth=${W + 1}cm\n` +
        `\\special{papersize=${W + 1}cm,${H + 1}cm}\\begin{document}\n${source}\n\\end{document}\n`;
      const tex = await runTex('latex', dir, 'labels', doc);
      expect(tex.ok, tex.errors).toBe(true);
      await dvips(dir, 'labels');
      const ref = await ghostscript(dir, 'labels.ps', DPI);
      const { figures, diagnostics } = parse(source);
      expect(diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
      const scene = resolve(figures[0]);
      writeFileSync(join(dir, 'ours.eps'), toEPS(scene, { margin: 0.2 }));
      const eps = await ghostscript(dir, 'ours.eps', DPI, true);
      const svgPt = [(W + 0.4) * PT_PER_CM * (72 / 72.27), (H + 0.4) * PT_PER_CM * (72 / 72.27)];
      const svg = await renderSvg(
        browser!,
        toSVG(scene, { margin: 0.2 }),
        svgPt[0],
        svgPt[1],
        Math.ceil((svgPt[0] * DPI) / 72),
        Math.ceil((svgPt[1] * DPI) / 72),
        DPI / 72,
      );
      const frames = [frame(ref), frame(svg), frame(eps)];
      const rows: string[] = [];
      const failures: string[] = [];
      const fmt = (x: number) => x.toFixed(1).padStart(6);
      rows.push('label | TeX w x h | SVG w x h | EPS w x h | max |d ref| SVG, EPS (pt)');
      LABEL_CASES.forEach((label, i) => {
        const [t, s, e] = [ref, svg, eps].map((g, k) => cellInk(g, frames[k], i));
        if (!t || !s || !e) {
          failures.push(`${label}: no ink (TeX ${!!t}, SVG ${!!s}, EPS ${!!e})`);
          return;
        }
        const dims = (b: Ink) => [b.x1 - b.x0, b.y1 - b.y0];
        const [tw, th] = dims(t);
        const cells = [fmt(tw) + ' x' + fmt(th)];
        const refs: string[] = [];
        for (const [name, o] of [
          ['SVG', s],
          ['EPS', e],
        ] as const) {
          const [w, h] = dims(o);
          cells.push(fmt(w) + ' x' + fmt(h));
          const dRef = Math.max(Math.abs(o.x0 - t.x0), Math.abs((o.y0 + o.y1) / 2 - (t.y0 + t.y1) / 2));
          refs.push(dRef.toFixed(2));
          // thin ink (a rule, a short label) gets a pixel's slack in the ratio
          const px = 72.27 / DPI;
          if (Math.abs(w - tw) > 0.15 * tw + px || Math.abs(h - th) > 0.15 * th + px)
            failures.push(
              `${name} ${label}: ink ${w.toFixed(2)} x ${h.toFixed(2)} pt, TeX ${tw.toFixed(2)} x ${th.toFixed(2)}`,
            );
          if (dRef > 1) failures.push(`${name} ${label}: placed ${dRef.toFixed(2)} pt from TeX's`);
        }
        rows.push(`${label} | ${cells.join(' | ')} | ${refs.join(', ')}`);
      });
      expect(failures, rows.join('\n')).toEqual([]);

      // --labels tex: TeX's own glyph outlines, no <text>; the rendering TeX's within a pixel.
      // Registered by geometry, not by a search for the frame: the SVG's margin is the page's, so
      // the picture's box lands where TeX put it on the page, to the fraction of a pixel.
      const margin = MARGIN_PT / PT_PER_CM;
      // the exported viewBox covers all that is drawn (tests/export/bounds.test.ts), which may
      // reach past the box; TeX's page is the box and the margin, so ours is shown as that page
      const pagePt = [(W + 2 * margin) * PT_PER_CM * (72 / 72.27), (H + 2 * margin) * PT_PER_CM * (72 / 72.27)];
      const typeset = toSVG(scene, { margin, labels: await typesetLabels(scene) }).replace(
        /width="[^"]*" height="[^"]*" viewBox="[^"]*"/,
        `width="${pagePt[0]}pt" height="${pagePt[1]}pt" viewBox="${-margin} ${-(H + margin)} ${W + 2 * margin} ${H + 2 * margin}"`,
      );
      expect(typeset).not.toContain('<text');
      expect((typeset.match(/<use /g) ?? []).length).toBeGreaterThan(300);
      const exact = await renderSvg(
        browser!,
        typeset,
        pagePt[0],
        pagePt[1],
        Math.ceil((pagePt[0] * DPI) / 72),
        Math.ceil((pagePt[1] * DPI) / 72),
        DPI / 72,
      );
      // Every dark pixel of each within 1 px of a pixel the other has inked (a quarter covered:
      // Ghostscript draws thin strokes darker than Chromium, see pixels.ts); a whole pixel's
      // displacement of a glyph fails this. The same comparison with dark pixels on both sides
      // is printed beside it.
      const c = compareRasters(ref, exact, 0, 6, 192);
      const strict = compareRasters(ref, exact);
      rows.push(
        `--labels tex against TeX (dvips, gs) at ${DPI} dpi: ${c.darkA} and ${c.darkB} dark px; ` +
          `beyond 1 px of the other's ink: ${(100 * c.beyond1).toFixed(3)}%, max ${c.maxDist.toFixed(2)} px ` +
          `(beyond 1 px of the other's dark pixels: ${(100 * strict.beyond1).toFixed(3)}%, max ${strict.maxDist.toFixed(2)} px)`,
      );
      // Like with like: TeX's page through dvisvgm (its glyphs, and the frame through its
      // PostScript specials), rendered in Chromium as ours, by the same measure.
      const page = await dvisvgmPage(dir, 'labels');
      const texInChromium = await renderSvg(
        browser!,
        page.svg,
        page.wBp,
        page.hBp,
        Math.ceil((page.wBp * DPI) / 72),
        Math.ceil((page.hBp * DPI) / 72),
        DPI / 72,
      );
      const same = compareRasters(texInChromium, exact, 0, 6, 192);
      const sameStrict = compareRasters(texInChromium, exact);
      rows.push(
        `--labels tex against TeX's page through dvisvgm, both in Chromium at ${DPI} dpi: ${same.darkA} and ${same.darkB} dark px; ` +
          `beyond 1 px of the other's ink: ${(100 * same.beyond1).toFixed(3)}%, max ${same.maxDist.toFixed(2)} px ` +
          `(beyond 1 px of the other's dark pixels: ${(100 * sameStrict.beyond1).toFixed(3)}%, max ${sameStrict.maxDist.toFixed(2)} px)`,
      );
      console.log(rows.join('\n'));
      expect(c.beyond1, JSON.stringify(c.worst)).toBe(0);
      expect(c.maxDist).toBeLessThanOrEqual(1);
      // (no renderer's difference here: every dark pixel of each lies on a pixel the other inked)
      expect(same.maxDist, JSON.stringify(same.worst)).toBe(0);
      // the measure sees a pixel: ours moved down by one row fails it (by far)
      expect(compareRasters(texInChromium, exact, 1, 6, 192).maxDist).toBeGreaterThanOrEqual(1);
    }, 180_000);
  },
);
