/**
 * Labels in the editor in Chromium: the first download stays under 60 KB gzipped without the
 * label layout, which comes after the first paint with the web font (KaTeX's faces); then the
 * canvas draws each label's layout inside its box, the metrics measured from the faces agree
 * with the built-in table, and the SVG the editor exports is the library's.
 */
import { gzipSync } from 'node:zlib';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { browserAvailable, openEditor } from './browser.js';
import { LABEL_CASES } from '../tex/real/label-cases.js';
import { layoutLabel } from '../../src/figure/label-layout/index.js';
import { parse } from '../../src/tex/index.js';
import { resolve } from '../../src/figure/resolve.js';
import { toSVG } from '../../src/export/svg.js';
import { WEB_FACES } from '../../src/editor/view/label-faces.js';

const run = browserAvailable();

describe.skipIf(!run)('labels in the editor (Chromium)', () => {
  let site: { url: string; close: () => Promise<void> };
  let browser: { context: BrowserContext; close: () => Promise<void> };
  let page: Page;
  let errors: string[] = [];

  beforeAll(async () => {
    ({ site, browser, page, errors } = await openEditor());
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('the first download is under 60 KB gzipped and holds no label layout; it follows with the web font', async () => {
    const html = await (await fetch(site.url)).text();
    const refs = [...html.matchAll(/(?:src|href)="\.\/([^"]+\.(?:js|css))"/g)].map((m) => m[1]);
    expect(refs.some((r) => r.endsWith('.js'))).toBe(true);
    let total = gzipSync(html, { level: 9 }).length;
    for (const r of refs) {
      const body = Buffer.from(await (await fetch(site.url + r)).arrayBuffer());
      total += gzipSync(body, { level: 9 }).length;
      // the metrics table (its Latin Modern interword glue row) is not in the first download
      expect(body.includes('333,167,111,431,1e3') || body.includes('333, 167, 111, 431, 1000')).toBe(false);
    }
    expect(total).toBeLessThan(60 * 1024);
    await page.waitForSelector('html[data-labels=measured]', { timeout: 30_000 });
    const fonts = await page.evaluate(() =>
      [...document.fonts].filter((f) => f.family.startsWith('KaTeX')).map((f) => f.status),
    );
    expect(fonts.length).toBe(WEB_FACES.length);
    expect(fonts.every((s) => s === 'loaded')).toBe(true);
  });

  it('without the web font (its files refused), the labels are measured from the system faces and drawn', async () => {
    const other = await browser.context.newPage();
    const failed: string[] = [];
    try {
      await other.route(/\.woff2$/, (r) => {
        failed.push(r.request().url());
        return r.abort();
      });
      await other.goto(site.url);
      await other.waitForSelector('html[data-labels=measured]', { timeout: 30_000 });
      const r = await other.evaluate(() => {
        const { editor: ed, view } = window.pspictures!;
        const faces = [...document.fonts].filter((f) => f.family.startsWith('KaTeX')).map((f) => f.status);
        ed.importTeX('\\PSunit=1cm \\PSpicture{6\\PSunit}{3\\PSunit}\\RTX{$f(x)=\\sin x$}{1 1.5}\\endPSpicture');
        ed.fit();
        view.frame();
        const label = ed.scene.elements.find((e) => e.type === 'label')!;
        const c = view.figureCanvas;
        const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
        let ink = 0;
        for (let i = 3; i < d.length; i += 4) if (d[i] > 128) ink++;
        return { faces, width: ed.labels!.layout(label as never).width, ink };
      });
      expect(failed.length).toBe(WEB_FACES.length);
      expect(r.faces.every((s) => s === 'error')).toBe(true);
      // measured from whatever the system stack resolves to: within 10% of the table's width
      expect(Math.abs(r.width / layoutLabel('$f(x)=\\sin x$').width - 1)).toBeLessThan(0.1);
      expect(r.ink).toBeGreaterThan(200);
    } finally {
      await other.close();
    }
  });

  it('measured metrics agree with the built-in table: box widths of the 50 comparison labels', async () => {
    await page.waitForSelector('html[data-labels=measured]', { timeout: 30_000 });
    const widths = await page.evaluate((cases) => {
      const ed = window.pspictures!.editor;
      return cases.map(
        (tex) =>
          ed.labels!.layout({
            tex,
            align: 'right',
            x: 0,
            y: 0,
            rotate: 0,
            anchor: 'start',
            baseline: 'middle',
          } as never).width,
      );
    }, LABEL_CASES);
    const ratios = LABEL_CASES.map((t, i) => widths[i] / layoutLabel(t).width);
    const worst = Math.max(...ratios.map((r) => Math.abs(r - 1)));
    const median = [...ratios].sort((p, q) => p - q)[ratios.length >> 1];
    const worstLabel = LABEL_CASES[ratios.findIndex((r) => Math.abs(r - 1) === worst)];
    console.log(
      `measured (KaTeX in Chromium) / built-in (Latin Modern) label widths: median ${median.toFixed(4)}, worst ${(100 * worst).toFixed(1)}% (${worstLabel})`,
    );
    // text sizes agree to a fraction of a percent; script sizes less well: KaTeX has one design
    // for all sizes where the table has Latin Modern's wider 7 and 5 pt designs (\frac12: 7.6%)
    expect(worst).toBeLessThan(0.1);
    expect(Math.abs(ratios[LABEL_CASES.indexOf('Figure 2: the sine')] - 1)).toBeLessThan(0.01);
  });

  it('the canvas draws a label inside its box, the outline follows it; the exported SVG is the library’s', async () => {
    await page.waitForSelector('html[data-labels=measured]', { timeout: 30_000 });
    const tex =
      '\\PSunit=1cm \\PSpicture{6\\PSunit}{3\\PSunit}\\RTX{$\\displaystyle\\sum_{i=1}^n x_i^2$}{1 1.5}\\endPSpicture';
    const r = await page.evaluate(async (tex) => {
      const { editor: ed, view } = window.pspictures!;
      ed.importTeX(tex);
      ed.fit();
      view.frame();
      const label = ed.scene.elements.find((e) => e.type === 'label')!;
      const layout = ed.labels!.layout(label as never);
      // the box's corners on screen (CSS px) from the same geometry the outline uses
      const cam = ed.ui.camera;
      const k = 72 / 72.27 / ed.scene.unitBp;
      const dy = -(layout.height - layout.depth) / 2;
      const x0 = (1 - cam.x) * cam.zoom,
        x1 = (1 + layout.width * k - cam.x) * cam.zoom;
      const yTop = (cam.y - (1.5 + (layout.height + dy) * k)) * cam.zoom,
        yBot = (cam.y - (1.5 + (-layout.depth + dy) * k)) * cam.zoom;
      const c = view.figureCanvas;
      const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      const dpr = c.width / c.clientWidth;
      let ix0 = Infinity,
        ix1 = -1,
        iy0 = Infinity,
        iy1 = -1;
      for (let y = 0; y < c.height; y++)
        for (let x = 0; x < c.width; x++)
          if (d[4 * (y * c.width + x) + 3] > 128) {
            ix0 = Math.min(ix0, x);
            ix1 = Math.max(ix1, x + 1);
            iy0 = Math.min(iy0, y);
            iy1 = Math.max(iy1, y + 1);
          }
      ed.dispatch('format', 'svg');
      await new Promise((r) => setTimeout(r, 300));
      return {
        box: [x0, x1, yTop, yBot],
        ink: [ix0 / dpr, ix1 / dpr, iy0 / dpr, iy1 / dpr],
        svg: ed.exportText('svg'),
      };
    }, tex);
    const [x0, x1, y0, y1] = r.box,
      [i0, i1, j0, j1] = r.ink;
    // the ink lies in the box (a pixel of anti-aliasing) and fills most of its width and height
    expect(i0).toBeGreaterThanOrEqual(x0 - 2);
    expect(i1).toBeLessThanOrEqual(x1 + 2);
    expect(j0).toBeGreaterThanOrEqual(y0 - 2);
    expect(j1).toBeLessThanOrEqual(y1 + 2);
    expect(i1 - i0).toBeGreaterThan(0.8 * (x1 - x0));
    expect(j1 - j0).toBeGreaterThan(0.8 * (y1 - y0));
    // a run of labels drawn once into a layer and reused (a drag of another item) gives the same pixels
    const same = await page.evaluate(() => {
      const { editor: ed, view } = window.pspictures!;
      const cases = ['$x_1$', '\\bf Fig. 1', '$\\frac12$', 'time (s)'];
      let tex = '\\PSunit=1cm \\PSpicture{6\\PSunit}{3\\PSunit}\\spline{0 0 3 2 6 0}';
      for (let k = 0; k < 24; k++) tex += `\\RTX{${cases[k % 4]}}{${(k % 6) * 1} ${0.3 + Math.floor(k / 6) * 0.7}}`;
      ed.importTeX(tex + '\\endPSpicture');
      ed.fit();
      const c = view.figureCanvas;
      const shot = () => {
        ed.setLabels(ed.labels); // repaints the figure layer
        view.frame();
        return c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      };
      const direct = shot();
      shot(); // the same run a second time: painted into its layer
      const layered = shot(); // from the layer
      let most = 0,
        ink = 0;
      for (let i = 0; i < direct.length; i++) {
        most = Math.max(most, Math.abs(direct[i] - layered[i]));
        if (i % 4 === 3 && direct[i] > 128) ink++;
      }
      return { most, ink };
    });
    expect(same.ink).toBeGreaterThan(1000);
    // (where a glyph's edge lies on the curve, 8-bit compositing of the layer rounds once more)
    expect(same.most).toBeLessThanOrEqual(2);
    // the editor's SVG is the library's (built-in metrics): the same file from the same figure
    expect(r.svg).toBe(toSVG(resolve(parse(tex).figures[0]), { precision: 5 }));
    expect(errors).toEqual([]);
  });

  it('a pan by whole pixels copies the labels\u2019 layer shifted: the same pixels as painting them there afresh', async () => {
    await page.waitForSelector('html[data-labels=measured]', { timeout: 30_000 });
    const labels = Array.from(
      { length: 12 },
      (_, i) => `\\RTX{$x_${i}^2+\\frac{1}{${i + 2}}$}{${1 + (i % 4) * 1.4} ${0.5 + Math.floor(i / 4) * 0.9}}`,
    );
    const tex = `\\PSunit=1cm \\PSpicture{6\\PSunit}{3\\PSunit}${labels.join('')}\\endPSpicture`;
    const r = await page.evaluate(async (tex) => {
      const { editor: ed, view } = window.pspictures!;
      const pixels = () => {
        const c = view.figureCanvas;
        return Array.from(c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data);
      };
      ed.importTeX(tex);
      ed.fit();
      const cam = ed.ui.camera;
      // 12 device pixels right and 7 up, at whatever device pixel ratio
      const k = cam.zoom * devicePixelRatio;
      const panned = { ...cam, x: cam.x - 12 / k, y: cam.y - 7 / k };
      // the run seen twice at `cam` (the second time painted into its layer), then panned: a copy
      view.frame();
      ed.setCamera({ ...cam });
      view.frame();
      ed.setCamera(panned);
      view.frame();
      const copied = pixels();
      // painted afresh at the panned camera: the zoom changed and back, so the run is new to the layer cache
      ed.setCamera({ ...panned, zoom: cam.zoom * 1.5 });
      view.frame();
      ed.setCamera(panned);
      view.frame();
      const fresh = pixels();
      let differ = 0,
        ink = 0;
      for (let i = 3; i < fresh.length; i += 4) {
        if (fresh[i] > 0) ink++;
        if (Math.abs(fresh[i] - copied[i]) > 0 || Math.abs(fresh[i - 3] - copied[i - 3]) > 0) differ++;
      }
      return { differ, ink };
    }, tex);
    expect(r.ink).toBeGreaterThan(1000);
    expect(r.differ).toBe(0);
    expect(errors).toEqual([]);
  });
});
