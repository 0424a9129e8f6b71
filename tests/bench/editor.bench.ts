/**
 * The editor in real Chromium: frame time while dragging one point of a natural spline of 10,
 * 1,000 and 10,000 points (pointer event -> re-solve -> Scene -> paint of both layers -> points
 * table; the export text is off the frame path, timed separately; after an untimed warm-up drag),
 * beside a baseline in the same page: stroking the same Bezier path on a bare canvas. Also page load to first paint, and the
 * production bundle size gzipped. Run alone: `npx tsx tests/bench/editor.bench.ts`.
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { buildAndServe, launch, CHROMIUM } from '../e2e/browser.js';

if (!existsSync(CHROMIUM)) {
  console.log(`editor bench skipped: Chromium not found at ${CHROMIUM}`);
  process.exit(process.env.CI === 'true' ? 1 : 0);
}

const FRAMES = 240;

const site = await buildAndServe();
const b = await launch({ width: 1280, height: 800 });
const page = b.context.pages()[0] ?? await b.context.newPage();

// Page load to first paint, over a few fresh loads (storage cleared so the example loads).
const loads: { fcp: number; ready: number }[] = [];
for (let i = 0; i < 5; i++) {
  await page.goto('about:blank');
  await page.goto(site.url);
  await page.waitForSelector('html[data-ready]');
  await page.waitForTimeout(100);
  loads.push(await page.evaluate(() => {
    const fcp = performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? NaN;
    const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming;
    return { fcp, ready: nav ? nav.domContentLoadedEventEnd : NaN };
  }));
  await page.evaluate(() => localStorage.clear());
}

interface Row { n: number; median: number; p95: number; workMedian: number; workP95: number; baseWorkMedian: number; baseWorkP95: number; figure: number; overlay: number; baseMedian: number; baseP95: number; exportMs: number; exportUpdatesDuringDrag: number }
const rows: Row[] = [];
for (const n of [10, 1000, 10000]) {
  const r = await page.evaluate(({ n, FRAMES }) => {
    const { editor: ed, view, exportPanel, syncChrome } = window.pspictures!;
    const pts: number[] = [];
    for (let k = 0; k < n; k++) {
      const t = (k / (n - 1)) * 7;
      pts.push(Number(t.toFixed(5)), Number((Math.sin(t * 3) * 0.9 + Math.sin(t * 37) * 0.05).toFixed(5)));
    }
    const fig = structuredClone(ed.figure);
    fig.items = [{ type: 'spline', kind: 'natural', parameterization: 'uniform', points: pts, style: ed.ui.style } as never];
    ed.replaceFigure(fig);
    ed.set({ grid: { ...ed.ui.grid, snap: false } });
    const mid = n >> 1;
    ed.select({ items: [0], handles: [{ item: 0, h: mid }] });
    view.frame();
    exportPanel.recompute();
    const s = ed.docToScreen(pts[2 * mid], pts[2 * mid + 1]);
    const times: number[] = [], work: number[] = [], fig_: number[] = [], ov: number[] = [];
    const fctx = view.figureCanvas.getContext('2d', { willReadFrequently: false })!;
    const octx = view.overlayCanvas.getContext('2d')!;
    // Warm-up: one drag of 40 frames, not timed (the first frames of a session compile code).
    ed.pointerDown({ x: s.x, y: s.y, button: 0, pointerId: 1, pointerType: 'mouse' });
    for (let f = 0; f < 40; f++) {
      ed.pointerMove({ x: s.x + f, y: s.y + f / 2, button: 0, pointerId: 1, pointerType: 'mouse' });
      view.frame();
      syncChrome();
    }
    ed.pointerMove({ x: s.x, y: s.y, button: 0, pointerId: 1, pointerType: 'mouse' });
    ed.pointerUp({ x: s.x, y: s.y, button: 0, pointerId: 1, pointerType: 'mouse' });
    ed.store.undo();
    ed.select({ items: [0], handles: [{ item: 0, h: mid }] });
    view.frame();
    const updatesBefore = exportPanel.updates;
    ed.pointerDown({ x: s.x, y: s.y, button: 0, pointerId: 1, pointerType: 'mouse' });
    for (let f = 0; f < FRAMES; f++) {
      const a = (f / FRAMES) * Math.PI * 4;
      const t0 = performance.now();
      ed.pointerMove({ x: s.x + 40 * Math.sin(a), y: s.y + 30 * (1 - Math.cos(a)), button: 0, pointerId: 1, pointerType: 'mouse' });
      view.frame();
      syncChrome(); // toolbar, inspector and status line, as the page's own frame does
      work.push(performance.now() - t0);
      // Then wait for the raster work of both layers (a 1-pixel read), as the baseline does.
      fctx.getImageData(0, 0, 1, 1);
      octx.getImageData(0, 0, 1, 1);
      times.push(performance.now() - t0);
      fig_.push(view.stats.figureMs);
      ov.push(view.stats.overlayMs);
    }
    ed.pointerUp({ x: s.x, y: s.y, button: 0, pointerId: 1, pointerType: 'mouse' });
    const exportUpdatesDuringDrag = exportPanel.updates - updatesBefore;
    const e0 = performance.now();
    exportPanel.recompute();
    const exportMs = performance.now() - e0;

    // Baseline: the same curve stroked on a bare canvas of the same size, nothing else.
    const c = document.createElement('canvas');
    const src = view.figureCanvas;
    c.width = src.width; c.height = src.height;
    // In the page like the editor's canvases (a canvas in the document is composited).
    c.style.cssText = `position:fixed;left:0;top:0;width:${src.style.width};height:${src.style.height};z-index:10;pointer-events:none`;
    document.body.append(c);
    const ctx = c.getContext('2d')!;
    const scene = ed.scene;
    const path = scene.elements.find((e) => e.type === 'path' && e.role === 'curve') as { coords: Float64Array };
    const z = ed.ui.camera.zoom * devicePixelRatio, cam = ed.ui.camera;
    const base: number[] = [], baseWork: number[] = [];
    for (let f = 0; f < FRAMES; f++) {
      const t0 = performance.now();
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.fillStyle = '#fff';
      ctx.fillRect(0, 0, c.width, c.height);
      ctx.setTransform(z, 0, 0, -z, -cam.x * z, cam.y * z);
      const d = path.coords;
      ctx.beginPath();
      ctx.moveTo(d[0], d[1]);
      for (let k = 2; k + 5 < d.length; k += 6) ctx.bezierCurveTo(d[k], d[k + 1], d[k + 2], d[k + 3], d[k + 4], d[k + 5]);
      ctx.lineWidth = 0.0176;
      ctx.stroke();
      baseWork.push(performance.now() - t0);
      ctx.getImageData(0, 0, 1, 1); // wait for the raster work, as a frame would
      base.push(performance.now() - t0);
    }
    c.remove();
    return { times, work, fig_, ov, base, baseWork, exportMs, exportUpdatesDuringDrag };
  }, { n, FRAMES });
  const q = (v: number[], p: number) => { const s = [...v].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(p * s.length))]; };
  rows.push({
    n, median: q(r.times, 0.5), p95: q(r.times, 0.95), workMedian: q(r.work, 0.5), workP95: q(r.work, 0.95),
    baseWorkMedian: q(r.baseWork, 0.5), baseWorkP95: q(r.baseWork, 0.95), figure: q(r.fig_, 0.5), overlay: q(r.ov, 0.5),
    baseMedian: q(r.base, 0.5), baseP95: q(r.base, 0.95), exportMs: r.exportMs, exportUpdatesDuringDrag: r.exportUpdatesDuringDrag,
  });
}

await b.close();
await site.close();

const f = (v: number) => v.toFixed(2).padStart(8);
console.log(`\nDrag one point of a natural spline, ${FRAMES} frames each, ms per frame (Chromium --disable-gpu: software raster).`);
console.log('"work": pointer event, re-solve, Scene, both layers painted, toolbar/inspector/points table/status. "+raster": then a 1-pixel read of each layer,');
console.log('which waits for the rasterisation. Baseline: the same curve stroked on a bare canvas, in the same page.');
console.log('  points | work median    p95 | +raster median    p95 | figure overlay | baseline work  p95 | +raster   p95 | export text once after (updates during drag)');
for (const r of rows) {
  console.log(`${String(r.n).padStart(8)} | ${f(r.workMedian)} ${f(r.workP95)} | ${f(r.median)} ${f(r.p95)} | ${f(r.figure)} ${f(r.overlay)} | ${f(r.baseWorkMedian)} ${f(r.baseWorkP95)} | ${f(r.baseMedian)} ${f(r.baseP95)} | ${f(r.exportMs)} ms (${r.exportUpdatesDuringDrag})`);
}
const med = (v: number[]) => [...v].sort((a, b) => a - b)[v.length >> 1];
console.log(`\nPage load: first contentful paint median ${med(loads.map((l) => l.fcp)).toFixed(0)} ms, DOMContentLoaded ${med(loads.map((l) => l.ready)).toFixed(0)} ms (local static server)`);

// Bundle size: the production site as built by `npm run build:site`.
const { mkdtempSync, rmSync } = await import('node:fs');
const { tmpdir } = await import('node:os');
const out = mkdtempSync(join(tmpdir(), 'pspictures-size-'));
const { build } = await import('vite');
await build({ configFile: new URL('../../vite.config.ts', import.meta.url).pathname, logLevel: 'silent', build: { outDir: out, emptyOutDir: true } });
let js = 0, css = 0, html = 0, raw = 0;
const walk = (d: string) => {
  for (const name of readdirSync(d)) {
    const p = join(d, name);
    if (statSync(p).isDirectory()) { walk(p); continue; }
    const body = readFileSync(p);
    const gz = gzipSync(body, { level: 9 }).length;
    if (name.endsWith('.js')) { js += gz; raw += body.length; } else if (name.endsWith('.css')) css += gz; else if (name.endsWith('.html')) html += gz;
  }
};
walk(out);
rmSync(out, { recursive: true, force: true });
console.log(`Bundle gzipped: JS ${(js / 1024).toFixed(1)} KB (${(raw / 1024).toFixed(1)} KB raw), CSS ${(css / 1024).toFixed(1)} KB, HTML ${(html / 1024).toFixed(1)} KB; total ${((js + css + html) / 1024).toFixed(1)} KB (target < 60 KB; pspictures.sty is a separate download)`);
