/**
 * The editor in real Chromium: frame time while dragging one point of a natural spline of 10,
 * 1,000 and 10,000 points, and of 1,000 points with 200 labels beside it (drawn from the label
 * layout), 3 rounds (cases interleaved), medians over the rounds.
 * - The frame, timed in the page per phase: the pointer event (the tool writes the figure), the
 *   re-solve into the Scene, the paint of each layer, the chrome (inspector with its points
 *   table, status line), the page's style and layout (forced), and the canvases' raster (a
 *   1-pixel read of each). Beside it a baseline in the same page: the same Bezier path stroked
 *   on a bare canvas and read back. The export text is off the frame path: the bench counts
 *   its updates during the drag (0) and times it once after.
 * - The rendered drag: real mouse events through CDP and the page's own animation frames;
 *   main-thread time per frame (input to the end of the frame's commit) and long frames. This
 *   includes what Chromium does beyond the page's code (with --disable-gpu it copies every canvas
 *   layer on every commit), and CDP's input delivery competing for the same two cores.
 * Also page load to first paint, and the production bundle size gzipped.
 * Run alone: `npx tsx tests/bench/editor.bench.ts`.
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import { buildAndServe, launch, CHROMIUM } from '../e2e/browser.js';
import { printTable } from './measure.js';

if (!existsSync(CHROMIUM)) {
  console.log(`editor bench skipped: Chromium not found at ${CHROMIUM}`);
  process.exit(process.env.CI === 'true' ? 1 : 0);
}

const FRAMES = 240;

const site = await buildAndServe({ isolate: true });
const b = await launch({ width: 1280, height: 800 });
const page = b.context.pages()[0] ?? (await b.context.newPage());

// Page load to first paint, over a few fresh loads (storage cleared so the example loads).
const loads: { fcp: number; ready: number }[] = [];
for (let i = 0; i < 5; i++) {
  await page.goto('about:blank');
  await page.goto(site.url);
  await page.waitForSelector('html[data-ready]');
  await page.waitForTimeout(100);
  loads.push(
    await page.evaluate(() => {
      const fcp = performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? NaN;
      const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming;
      return { fcp, ready: nav ? nav.domContentLoadedEventEnd : NaN };
    }),
  );
  await page.evaluate(() => localStorage.clear());
}

// The drag, measured ROUNDS times (fresh page state each time, the sizes interleaved so that a
// noisy neighbour slows all alike); each round times FRAMES frames after an untimed warm-up drag.
const ROUNDS = 3;
const PHASES = ['input', 'resolve', 'figure', 'overlay', 'chrome', 'layout', 'raster'] as const;
type Phase = (typeof PHASES)[number];
interface Round {
  total: number[];
  phase: Record<Phase, number[]>;
  base: number[];
  exportMs: number;
  exportUpdatesDuringDrag: number;
  rendered: number[];
  dropped: number;
  renderedFrames: number;
}
// The cases: spline points, and labels beside the spline (200 labels of the comparison with TeX,
// drawn from their layout once it has loaded).
// p95 targets, ms: the 1,000-point drag's budget, and a 60 Hz frame for the 10,000 points and for
// the labels (each label's glyphs are drawn on every frame of the drag).
const CASES: { name: string; points: number; labels: number; target?: number }[] = [
  { name: '10', points: 10, labels: 0 },
  { name: '1000', points: 1000, labels: 0, target: 4 },
  { name: '10000', points: 10000, labels: 0, target: 16 },
  { name: '1000 + 200 labels', points: 1000, labels: 200, target: 16.7 },
];
const rounds = new Map<string, Round[]>(CASES.map((c) => [c.name, []]));
await page.waitForSelector('html[data-labels=measured]', { timeout: 60_000 });
const { LABEL_CASES } = await import('../tex/real/label-cases.js');
// tsx (esbuild, keepNames) wraps named functions in __name(): give the page one.
await page.evaluate('window.__name = (f) => f');
for (let round = 0; round < ROUNDS; round++) {
  for (const c of CASES) {
    rounds.get(c.name)!.push(
      await page
        .evaluate(
          ({ n, labels, FRAMES, PHASES, LABEL_CASES }) => {
            const { editor: ed, view, exportPanel, syncChrome } = window.pspictures!;
            const pts: number[] = [];
            for (let k = 0; k < n; k++) {
              const t = (k / (n - 1)) * 7;
              pts.push(Number(t.toFixed(5)), Number((Math.sin(t * 3) * 0.9 + Math.sin(t * 37) * 0.05).toFixed(5)));
            }
            const fig = structuredClone(ed.figure);
            fig.items = [
              {
                type: 'spline',
                kind: 'natural',
                parameterization: 'uniform',
                points: pts,
                style: ed.ui.style,
              } as never,
            ];
            for (let k = 0; k < labels; k++)
              fig.items.push({
                type: 'label',
                align: 'right',
                text: LABEL_CASES[k % LABEL_CASES.length],
                x: (k % 10) * 0.7,
                y: -1.2 + Math.floor(k / 10) * 0.12,
                style: ed.ui.style,
              } as never);
            ed.replaceFigure(fig);
            ed.set({ grid: { ...ed.ui.grid, snap: false } });
            const mid = n >> 1;
            ed.select({ items: [0], handles: [{ item: 0, h: mid }] });
            view.frame();
            syncChrome();
            exportPanel.recompute();
            const s = ed.docToScreen(pts[2 * mid], pts[2 * mid + 1]);
            const fctx = view.figureCanvas.getContext('2d')!;
            const octx = view.overlayCanvas.getContext('2d')!;
            const ptr = (x: number, y: number) => ({ x, y, button: 0, pointerId: 1, pointerType: 'mouse' });
            // One frame as the page does it: the pointer event (the tool writes the figure), the
            // Scene resolved, the changed layers painted, the chrome synced (toolbar, inspector with
            // its points table, status line); then the forced style and layout of the page and a
            // 1-pixel read of each layer, which waits for the canvases' rasterisation.
            const phase = Object.fromEntries(PHASES.map((p) => [p, [] as number[]])) as Record<string, number[]>;
            const total: number[] = [];
            const frame = (x: number, y: number, record: boolean) => {
              const t0 = performance.now();
              ed.pointerMove(ptr(x, y));
              const t1 = performance.now();
              void ed.scene;
              const t2 = performance.now();
              view.frame();
              const t3 = performance.now();
              syncChrome();
              const t4 = performance.now();
              void document.body.offsetHeight;
              const t5 = performance.now();
              fctx.getImageData(0, 0, 1, 1);
              octx.getImageData(0, 0, 1, 1);
              const t6 = performance.now();
              if (!record) return;
              total.push(t6 - t0);
              phase.input.push(t1 - t0);
              phase.resolve.push(t2 - t1);
              phase.figure.push(view.stats.figureMs);
              phase.overlay.push(view.stats.overlayMs);
              // What view.frame() spent outside the two paints (the points-table hook) counts as chrome.
              phase.chrome.push(t4 - t3 + Math.max(0, t3 - t2 - view.stats.figureMs - view.stats.overlayMs));
              phase.layout.push(t5 - t4);
              phase.raster.push(t6 - t5);
            };
            // Warm-up: one drag of 40 frames, not timed (the first frames of a session compile code).
            ed.pointerDown(ptr(s.x, s.y));
            for (let f = 0; f < 40; f++) frame(s.x + f, s.y + f / 2, false);
            frame(s.x, s.y, false);
            ed.pointerUp(ptr(s.x, s.y));
            ed.store.undo();
            ed.select({ items: [0], handles: [{ item: 0, h: mid }] });
            view.frame();
            syncChrome();
            const updatesBefore = exportPanel.updates;
            ed.pointerDown(ptr(s.x, s.y));
            for (let f = 0; f < FRAMES; f++) {
              const a = (f / FRAMES) * Math.PI * 4;
              frame(s.x + 40 * Math.sin(a), s.y + 30 * (1 - Math.cos(a)), true);
            }
            ed.pointerUp(ptr(s.x, s.y));
            const exportUpdatesDuringDrag = exportPanel.updates - updatesBefore;
            const e0 = performance.now();
            exportPanel.recompute();
            const exportMs = performance.now() - e0;

            // Baseline: the same curve stroked on a bare canvas of the same size, nothing else, and
            // the same 1-pixel read.
            const c = document.createElement('canvas');
            const src = view.figureCanvas;
            c.width = src.width;
            c.height = src.height;
            // In the page like the editor's canvases (a canvas in the document is composited).
            c.style.cssText = `position:fixed;left:0;top:0;width:${src.style.width};height:${src.style.height};z-index:10;pointer-events:none`;
            document.body.append(c);
            const ctx = c.getContext('2d')!;
            const path = ed.scene.elements.find((e) => e.type === 'path' && e.role === 'curve') as {
              coords: Float64Array;
            };
            const z = ed.ui.camera.zoom * devicePixelRatio,
              cam = ed.ui.camera;
            const base: number[] = [];
            for (let f = 0; f < FRAMES; f++) {
              const t0 = performance.now();
              ctx.setTransform(1, 0, 0, 1, 0, 0);
              ctx.clearRect(0, 0, c.width, c.height);
              ctx.setTransform(z, 0, 0, -z, -cam.x * z, cam.y * z);
              const d = path.coords;
              ctx.beginPath();
              ctx.moveTo(d[0], d[1]);
              for (let k = 2; k + 5 < d.length; k += 6)
                ctx.bezierCurveTo(d[k], d[k + 1], d[k + 2], d[k + 3], d[k + 4], d[k + 5]);
              ctx.lineWidth = 0.0176;
              ctx.stroke();
              ctx.getImageData(0, 0, 1, 1);
              base.push(performance.now() - t0);
            }
            c.remove();
            // Back to the start for the rendered drag below (the same figure, the point selected).
            ed.store.undo();
            ed.select({ items: [0], handles: [{ item: 0, h: mid }] });
            view.frame();
            syncChrome();
            const r = view.overlayCanvas.getBoundingClientRect();
            return {
              total,
              phase: phase as Round['phase'],
              base,
              exportMs,
              exportUpdatesDuringDrag,
              start: { x: r.left + s.x, y: r.top + s.y },
              rendered: [] as number[],
              dropped: 0,
              renderedFrames: 0,
            };
          },
          { n: c.points, labels: c.labels, FRAMES, PHASES, LABEL_CASES },
        )
        .then(async (res) => {
          // The same drag as the page lives it: real mouse events (CDP), which Chromium aligns to the
          // animation frames, and the page's own requestAnimationFrame rendering. A probe measures
          // each frame's main-thread time from the first input or rAF callback of the frame to a
          // message posted from the rAF (delivered after the frame's style, layout, paint, canvas
          // flush and commit), and counts the frames that took longer than a 60 Hz interval.
          await page.evaluate(() => {
            const w = window as unknown as { probe: { on: boolean; frames: number[]; gaps: number[]; input: number } };
            const p = (w.probe = { on: true, frames: [] as number[], gaps: [] as number[], input: 0 });
            const onMove = () => {
              if (!p.input) p.input = performance.now();
            };
            addEventListener('pointermove', onMove, { capture: true });
            let last = 0;
            const loop = (ts: number) => {
              if (!p.on) {
                removeEventListener('pointermove', onMove, { capture: true });
                return;
              }
              const t0 = p.input || performance.now();
              p.input = 0;
              if (last) p.gaps.push(ts - last);
              last = ts;
              const ch = new MessageChannel();
              ch.port1.onmessage = () => p.frames.push(performance.now() - t0);
              ch.port2.postMessage(0);
              requestAnimationFrame(loop);
            };
            requestAnimationFrame(loop);
          });
          const { x, y } = res.start;
          await page.mouse.move(x, y);
          await page.mouse.down();
          const moves = 150;
          for (let f = 0; f < moves; f++) {
            const a = (f / moves) * Math.PI * 4;
            await page.mouse.move(x + 40 * Math.sin(a), y + 30 * (1 - Math.cos(a)));
          }
          await page.mouse.up();
          const probe = await page.evaluate(() => {
            const p = (window as unknown as { probe: { on: boolean; frames: number[]; gaps: number[] } }).probe;
            p.on = false;
            return { frames: p.frames, gaps: p.gaps };
          });
          // Skip the first frames (the press and the drag's first move, which prepares the patch).
          res.rendered = probe.frames.slice(3);
          res.renderedFrames = probe.gaps.length;
          res.dropped = probe.gaps.filter((g) => g > 1.5 * (1000 / 60)).length;
          return res;
        }),
    );
  }
}
const timerResolution = await page.evaluate(() => {
  let min = Infinity,
    t = performance.now();
  for (let i = 0; i < 1e5 && min > 0.001; i++) {
    const u = performance.now();
    if (u > t) {
      min = Math.min(min, u - t);
      t = u;
    }
  }
  return { min, isolated: crossOriginIsolated };
});

await b.close();
await site.close();

const q = (v: number[], p: number) => {
  const s = [...v].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))];
};
const med = (v: number[]) => [...v].sort((a, b) => a - b)[v.length >> 1];
/** The median over the rounds of a statistic of each round. */
const overRounds = (rs: Round[], pick: (r: Round) => number) => med(rs.map(pick));
const ms = (v: number) => (v < 10 ? v.toFixed(2) : v.toFixed(1));
const frameRows: string[][] = [
  [
    'points',
    'median',
    'p95',
    'p95 target',
    '',
    'baseline median',
    'baseline p95',
    'rendered median',
    'p95',
    'long frames',
    'export text after (updates in drag)',
  ],
];
for (const c of CASES) {
  const rs = rounds.get(c.name)!;
  const p95 = overRounds(rs, (r) => q(r.total, 0.95));
  const t = c.target;
  frameRows.push([
    c.name,
    ms(overRounds(rs, (r) => q(r.total, 0.5))),
    ms(p95),
    t ? `< ${t}` : '',
    t ? (p95 < t ? 'ok' : 'MISS') : '',
    ms(overRounds(rs, (r) => q(r.base, 0.5))),
    ms(overRounds(rs, (r) => q(r.base, 0.95))),
    ms(overRounds(rs, (r) => q(r.rendered, 0.5))),
    ms(overRounds(rs, (r) => q(r.rendered, 0.95))),
    `${overRounds(rs, (r) => r.dropped)}/${overRounds(rs, (r) => r.renderedFrames)}`,
    `${ms(overRounds(rs, (r) => r.exportMs))} (${Math.max(...rs.map((r) => r.exportUpdatesDuringDrag))})`,
  ]);
}
printTable(
  `Drag one point of a natural spline: ms per frame, ${FRAMES} frames x ${ROUNDS} rounds, medians over the rounds (Chromium --disable-gpu, software raster; timer ${timerResolution.isolated ? 'cross-origin isolated, ' : ''}${(timerResolution.min * 1000).toFixed(0)} us).
A frame: pointer event, re-solve, Scene, both layers painted, chrome (inspector, points table, status), page layout, raster (1-pixel read of each layer).
Baseline: the same curve stroked on a bare canvas in the same page, and the same read. Rendered: the drag with real mouse events and the page's own
animation frames, main-thread time per frame (input, rAF, style, layout, paint, canvas flush, commit); long frames: intervals over 1.5 x 16.7 ms.
The export text is off the frame path: recomputed once after the drag.`,
  frameRows,
);
const phaseRows: string[][] = [['points', ...PHASES.map((p) => `${p} p50/p95`)]];
for (const c of CASES) {
  const rs = rounds.get(c.name)!;
  phaseRows.push([
    c.name,
    ...PHASES.map(
      (p) => `${ms(overRounds(rs, (r) => q(r.phase[p], 0.5)))}/${ms(overRounds(rs, (r) => q(r.phase[p], 0.95)))}`,
    ),
  ]);
}
printTable(
  "Where a frame goes, ms (each phase's own median and 95th percentile; they do not add up to the frame's p95)",
  phaseRows,
);
console.log(
  `\nPage load: first contentful paint median ${med(loads.map((l) => l.fcp)).toFixed(0)} ms, DOMContentLoaded ${med(loads.map((l) => l.ready)).toFixed(0)} ms (local static server)`,
);

// Bundle size: the production site as built by `npm run build:site`.
const { mkdtempSync, rmSync } = await import('node:fs');
const { tmpdir } = await import('node:os');
const out = mkdtempSync(join(tmpdir(), 'pspictures-size-'));
const { build } = await import('vite');
await build({
  configFile: new URL('../../vite.config.ts', import.meta.url).pathname,
  logLevel: 'silent',
  build: { outDir: out, emptyOutDir: true },
});
// What the page downloads before its first paint (index.html and what it references), and the
// chunks it fetches after (the exporters and the label layout) and the web font counted apart.
const indexHtml = readFileSync(join(out, 'index.html'), 'utf8');
let js = 0,
  css = 0,
  html = 0,
  raw = 0,
  later = 0,
  fonts = 0;
const walk = (d: string) => {
  for (const name of readdirSync(d)) {
    const p = join(d, name);
    if (statSync(p).isDirectory()) {
      walk(p);
      continue;
    }
    const body = readFileSync(p);
    if (name.endsWith('.woff2')) {
      fonts += body.length; // compressed already
      continue;
    }
    const gz = gzipSync(body, { level: 9 }).length;
    if (name.endsWith('.js') && !indexHtml.includes(name)) later += gz;
    else if (name.endsWith('.js')) {
      js += gz;
      raw += body.length;
    } else if (name.endsWith('.css')) css += gz;
    else if (name.endsWith('.html')) html += gz;
  }
};
walk(out);
rmSync(out, { recursive: true, force: true });
console.log(
  `Bundle gzipped, before first paint: JS ${(js / 1024).toFixed(1)} KB (${(raw / 1024).toFixed(1)} KB raw), CSS ${(css / 1024).toFixed(1)} KB, HTML ${(html / 1024).toFixed(1)} KB; total ${((js + css + html) / 1024).toFixed(1)} KB (target < 60 KB); fetched after the first paint: ${(later / 1024).toFixed(1)} KB (SVG, PostScript, EPS and TikZ exporters, the label layout with its metrics) and the web font, ${(fonts / 1024).toFixed(1)} KB of woff2; pspictures.sty and the examples' TeX are separate downloads on demand`,
);
