/**
 * The web font's metrics table against what Chromium draws: once every KaTeX face of the page
 * loaded (the `.woff2` files), each (face, character) the table answers is measured with the
 * canvas as canvas-metrics.ts measures it, and the two glyphs must agree; so must the layouts
 * of the 50 comparison labels from both metrics. The page's own label-engine chunk supplies
 * both metrics, so the test runs the code the editor runs.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { browserAvailable, openEditor } from './browser.js';
import { importLabelEngine } from './page.js';
import { LABEL_CASES } from '../tex/real/label-cases.js';
import { MATH_FACES, TEXT_FACES } from '../../src/figure/label-layout/metrics-data.js';
import type { FaceId, Glyph, LabelMetrics } from '../../src/figure/label-layout/metrics.js';
import { canvasGlyph, FITTED, WEB_FACES } from '../../src/editor/view/label-faces.js';
import { webInk } from '../../src/editor/view/web-metrics.js';
import type * as LabelEngineChunk from '../../src/editor/label-engine.js';

type LabelEngineModule = typeof LabelEngineChunk;

const run = browserAvailable();

const FACES: readonly FaceId[] = ['rm', 'it', 'bf', 'sl', 'tt', 'sc', 'sf', 'math'];
const FIELDS = ['width', 'left', 'bottom', 'right', 'top', 'italic'] as const;

/**
 * How far the canvas's measurement may be from the table, em. `measureText` gives the ink box
 * at 100px in whole pixels of the hinted glyph: each side rounded outwards (up to 1/100 em) and
 * the vertical edges moved by the hinting (up to 1/100 em more); measured worst 0.018 em (the
 * top of the roman p). The advances are the fonts' own numbers in both: equal to float precision.
 */
const TOLERANCE = 0.02;
const ADVANCE = 1e-5;
/**
 * How far the ink the canvas draws at 256px (unhinted outlines, anti-aliased: a pixel is 1/256
 * em) may be from the table's box: a pixel and the off-curve points a header box may hold
 * beyond the curves (measured worst 0.0070 em, the left of ≰).
 */
const DRAWN = 0.008;

/** Every (face, character) the layout can ask for that the table answers, as [face, character]. */
function covered(): [FaceId, string][] {
  const out: [FaceId, string][] = [];
  for (const face of FACES)
    for (const ch of (face === 'math' ? MATH_FACES.math : TEXT_FACES[face]).chars)
      if (!(face === 'math' && FITTED.has(ch)) && webInk(canvasGlyph(face, ch))) out.push([face, ch]);
  return out;
}

/** Per label of LABEL_CASES: [width, height, depth] laid out by the editor and from the canvas's and the table's metrics. */
function boxesIn(page: Page) {
  return page.evaluate((cases) => {
    const m = (window as unknown as { labelEngine: LabelEngineModule }).labelEngine;
    const ctx = document.createElement('canvas').getContext('2d')!;
    const label = { align: 'right', x: 0, y: 0, rotate: 0, anchor: 'start', baseline: 'middle' };
    const boxes = (layout: (l: never) => { width: number; height: number; depth: number }) =>
      cases.map((tex: string) => {
        const l = layout({ ...label, tex } as never);
        return [l.width, l.height, l.depth];
      });
    const engine = (metrics: LabelMetrics) => m.labelEngine(metrics, true).layout;
    return {
      editor: boxes(window.pspictures!.editor.labels!.layout),
      canvas: boxes(engine(m.canvasMetrics(ctx))),
      web: boxes(engine(m.webFontMetrics(ctx))),
    };
  }, LABEL_CASES);
}

describe.skipIf(!run)('the web font metrics table in Chromium', () => {
  let site: { url: string; close: () => Promise<void> };
  let browser: { context: BrowserContext; close: () => Promise<void> };
  let page: Page;
  let errors: string[] = [];

  beforeAll(async () => {
    ({ site, browser, page, errors } = await openEditor());
    await page.waitForSelector('html[data-labels=measured]', { timeout: 30_000 });
    await importLabelEngine(page);
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('every glyph of the table is the glyph the canvas measures from the loaded woff2 faces', async () => {
    const pairs = covered();
    // the table answers the letters and digits of every face but small caps (synthesised), and the math italic letters
    const has = new Set(pairs.map(([f, ch]) => f + ch));
    for (const f of ['rm', 'it', 'bf', 'sl', 'tt', 'sf'] as const)
      for (const ch of 'AZaz09') expect(has.has(f + ch), `${f} ${ch}`).toBe(true);
    for (const ch of '𝐴𝑍𝑎𝑧𝛼𝜔') expect(has.has('math' + ch), ch).toBe(true);
    expect(pairs.some(([f]) => f === 'sc')).toBe(false);
    const r = await page.evaluate(
      ({ pairs, glyphs }) => {
        const m = (window as unknown as { labelEngine: LabelEngineModule }).labelEngine;
        const faces = [...document.fonts].filter((f) => f.family.startsWith('KaTeX')).map((f) => f.status);
        const ctx = document.createElement('canvas').getContext('2d')!;
        const canvas = m.canvasMetrics(ctx),
          web = m.webFontMetrics(ctx);
        // each glyph drawn at 256px in the table's box with a margin: the drawn ink's box (null when
        // ink touches the margin's edge, so that it may go further), [left, bottom, right, top] em
        const PX = 256,
          M = 8;
        const drawn = glyphs.map(({ c, box }) => {
          const [l, b, r, t] = box.map((v) => v * PX);
          const x0 = Math.floor(l) - M,
            y0 = Math.floor(-t) - M;
          const w = Math.ceil(r) + M - x0,
            h = Math.ceil(-b) + M - y0;
          const cv = new OffscreenCanvas(w, h);
          const g = cv.getContext('2d', { willReadFrequently: true })!;
          g.font = `${c.before}${PX}${c.after}`;
          g.fillText(c.text, -x0, -y0);
          const d = new Uint32Array(g.getImageData(0, 0, w, h).data.buffer);
          let i0 = w,
            i1 = -1,
            j0 = h,
            j1 = -1;
          for (let y = 0; y < h; y++)
            for (let x = 0; x < w; x++)
              if (d[y * w + x] !== 0) {
                if (x < i0) i0 = x;
                if (x > i1) i1 = x;
                if (y < j0) j0 = y;
                if (y > j1) j1 = y;
              }
          if (i1 < 0 || i0 === 0 || j0 === 0 || i1 === w - 1 || j1 === h - 1) return null;
          return [(x0 + i0) / PX, -(y0 + j1 + 1) / PX, (x0 + i1 + 1) / PX, -(y0 + j0) / PX];
        });
        return {
          faces,
          canvas: pairs.map(([f, ch]) => canvas.glyph(f, ch)),
          web: pairs.map(([f, ch]) => web.glyph(f, ch)),
          drawn,
        };
      },
      {
        pairs,
        // the unsheared ink as the table has it, and the glyph as the canvas draws it (unsheared)
        glyphs: pairs.map(([f, ch]) => {
          const c = canvasGlyph(f, ch),
            i = webInk(c)!;
          return { c, box: [i.left, i.bottom, i.right, i.top] };
        }),
      },
    );
    expect(r.faces).toEqual(WEB_FACES.map(() => 'loaded'));
    const worst = (w: Record<string, [number, string]>, field: string, d: number, k: number) => {
      if (!w[field] || d > w[field][0]) w[field] = [d, `${pairs[k][0]} ${pairs[k][1]}`];
    };
    const measured: Record<string, [number, string]> = {},
      drawn: Record<string, [number, string]> = {};
    for (let k = 0; k < pairs.length; k++) {
      const web = r.web[k] as Glyph,
        canvas = r.canvas[k] as Glyph;
      for (const field of FIELDS) worst(measured, field, Math.abs(web[field] - canvas[field]), k);
      const ink = webInk(canvasGlyph(pairs[k][0], pairs[k][1]))!;
      const d = r.drawn[k];
      expect(d, `${pairs[k][0]} ${pairs[k][1]} drawn beyond its box`).not.toBeNull();
      (['left', 'bottom', 'right', 'top'] as const).forEach((field, j) =>
        worst(drawn, field, Math.abs(ink[field] - d![j]), k),
      );
    }
    const show = (w: Record<string, [number, string]>) =>
      Object.entries(w)
        .map(([f, [d, at]]) => `${f} ${d.toFixed(4)} (${at})`)
        .join(', ');
    console.log(`${pairs.length} glyphs; table - measureText at 100px, worst per field, em: ${show(measured)}`);
    console.log(`table - ink drawn at 256px, worst per side, em: ${show(drawn)}`);
    // the advances are the fonts' own numbers: the woff2 files the page loaded are the same fonts as the ttf files
    expect(measured.width[0]).toBeLessThan(ADVANCE);
    for (const field of FIELDS) expect(measured[field][0], field).toBeLessThanOrEqual(TOLERANCE);
    for (const field of Object.keys(drawn)) expect(drawn[field][0], field).toBeLessThanOrEqual(DRAWN);
    expect(errors).toEqual([]);
  });

  it('the 50 comparison labels lay out the same from the table and from the canvas', async () => {
    const r = await boxesIn(page);
    let most = 0,
      at = '';
    for (let i = 0; i < LABEL_CASES.length; i++)
      for (let j = 0; j < 3; j++) {
        // pt at 10pt: an em is 10pt
        const d = Math.abs(r.web[i][j] - r.canvas[i][j]) / 10;
        if (d > most) [most, at] = [d, `${LABEL_CASES[i]} ${['width', 'height', 'depth'][j]}`];
      }
    console.log(`labels: table - canvas, worst ${most.toFixed(4)} em (${at})`);
    expect(r.web.flat().every((v: number) => Number.isFinite(v))).toBe(true);
    // a box sums a few glyphs: the advances agree exactly, heights and depths within a glyph's tolerance
    expect(most).toBeLessThanOrEqual(TOLERANCE);
  });

  it('the editor lays out from the table when every face loaded, and measures with the canvas when one did not', async () => {
    const all = await boxesIn(page);
    expect(all.editor).toEqual(all.web);
    // the labels whose boxes differ between the two metrics tell them apart
    const differ = all.web.filter((b, i) => b.some((v, j) => v !== all.canvas[i][j])).length;
    expect(differ).toBeGreaterThan(0);
    const other = await browser.context.newPage();
    try {
      await other.route(/KaTeX_AMS-Regular[^/]*\.woff2$/, (r) => r.abort());
      await other.goto(site.url);
      await other.waitForSelector('html[data-labels=measured]', { timeout: 30_000 });
      const faces = await other.evaluate(() =>
        [...document.fonts].filter((f) => f.family.startsWith('KaTeX')).map((f) => f.status),
      );
      expect(faces.filter((s) => s === 'error')).toHaveLength(1);
      await importLabelEngine(other);
      const one = await boxesIn(other);
      expect(one.editor).toEqual(one.canvas);
      expect(one.editor).not.toEqual(one.web);
    } finally {
      await other.close();
    }
  });
});
