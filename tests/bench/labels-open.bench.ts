/**
 * Opening the editor on a figure of 1,000 labels in a fresh page: what a user who comes back
 * to a label-heavy figure (the page restores its autosave) waits for. The figure is the 1,000 labels of
 * labels.bench.ts (the 50 of the comparison with TeX, 20 endings each) on a 20 x 50 grid,
 * put in the page's storage as its autosave, the editor opened in a fresh Chromium each time. Printed, medians over the
 * pages (ms from navigation start): the first paint (the labels as plain text), the first frame
 * painted with each label engine the page installs (the built-in table's, then the web font's
 * measured or tabled metrics), the main thread's CPU time until that last frame, and the long
 * tasks (over 50 ms) before it: the longest, and their sum past 50 ms each (Total Blocking
 * Time); then the page's own frame while the view pans and zooms, fitted and zoomed in. Beside
 * it, the same page opening a figure of 1,000 points and no labels; with
 * `--against DIR`, the same cases on another checkout's site, alternating page by page.
 * Run: npx tsx tests/bench/labels-open.bench.ts [pages] [--against DIR]
 */
import { existsSync } from 'node:fs';
import { serialize, STORAGE_KEY } from '../../src/editor/persist.js';
import { createFigure, defaultStyle, type Figure, type Item } from '../../src/index.js';
import { CHROMIUM, launch } from '../e2e/browser.js';
import { buildAndServe, LABELS } from './labels-page.js';
import { fmt, median, pageArgs, printTable } from './measure.js';

function figureOf(labels: readonly string[], points: number): Figure {
  const style = defaultStyle();
  const items: Item[] = [];
  if (points > 0) {
    const pts: number[] = [];
    for (let k = 0; k < points; k++) pts.push((40 * k) / points, 12 + 10 * Math.sin(k / 10));
    items.push({ type: 'spline', kind: 'natural', parameterization: 'uniform', points: pts, style });
  }
  // 20 columns of 2 cm, 50 rows of 0.5 cm: every label readable, none on another
  labels.forEach((text, k) =>
    items.push({ type: 'label', align: 'right', text, x: (k % 20) * 2, y: Math.floor(k / 20) * 0.5, style }),
  );
  return {
    ...createFigure({
      width: { value: 40, unit: 'PSunit' },
      height: { value: 25, unit: 'PSunit' },
      unit: { value: 1, unit: 'truecm' },
      origin: [0, 0],
    }),
    items,
  };
}

/** The autosave that the page restores on load: the figure, as the editor saves it. */
const savedOf = (f: Figure) => serialize({ figure: f });

/** What the page records (an init script): each label engine's first painted frame, the long tasks. */
const RECORDER = () => {
  const w = window as unknown as { benchOpen: { engines: [string, number][]; long: [number, number][] } };
  w.benchOpen = { engines: [], long: [] };
  new PerformanceObserver((l) => {
    for (const e of l.getEntries()) w.benchOpen.long.push([e.startTime, e.duration]);
  }).observe({ type: 'longtask', buffered: true });
  new MutationObserver(() => {
    const kind = document.documentElement.dataset.labels;
    // the editor's frame was requested when the engine was set: this frame callback runs after it
    if (kind) requestAnimationFrame(() => w.benchOpen.engines.push([kind, performance.now()]));
    // the document, not its root: an init script runs before the root element exists
  }).observe(document, { attributes: true, subtree: true, attributeFilter: ['data-labels'] });
};

interface Open {
  firstPaint: number;
  engines: Record<string, number>;
  cpu: number;
  longest: number;
  blocking: number;
  /** Median ms of the page's own frame (`view.frame()`) while the view pans, and while it zooms: at the fitted zoom and at 4 times it. */
  pan: number;
  zoom: number;
  pan4: number;
  zoom4: number;
  /** The slowest frame of the pan at the fitted zoom (the layer painted again when the pan leaves its margin). */
  panMax: number;
}

/** In the page: 40 frames of a pan and 40 of a zoom from `zoomBy` times the fitted zoom, each frame's ms: medians, and the pan's slowest. */
function moving(zoomBy: number): { pan: number; zoom: number; panMax: number } {
  const { editor: ed, view } = window.pspictures!;
  const fitted = ed.ui.camera,
    cam = { ...fitted, zoom: fitted.zoom * zoomBy };
  const med = (t: number[]) => t.sort((a, b) => a - b)[t.length >> 1];
  const frames = (step: (f: number) => typeof cam) => {
    const t: number[] = [];
    for (let f = 0; f < 40; f++) {
      ed.setCamera(step(f));
      const t0 = performance.now();
      view.frame();
      t.push(performance.now() - t0);
    }
    return t;
  };
  const pan = frames((f) => ({ ...cam, x: cam.x + (f * 5) / cam.zoom }));
  const out = {
    pan: med(pan),
    zoom: med(frames((f) => ({ ...cam, zoom: cam.zoom * (1 + f * 0.01) }))),
    panMax: Math.max(...pan),
  };
  ed.setCamera(fitted);
  return out;
}

async function openOnce(url: string, saved: string): Promise<Open> {
  const b = await launch();
  const page = b.context.pages()[0] ?? (await b.context.newPage());
  await page.addInitScript(RECORDER);
  // tsx names the functions it compiles through a helper: the page gets one that does nothing
  await page.addInitScript('window.__name = (f) => f');
  await page.addInitScript(({ key, saved }) => localStorage.setItem(key, saved), { key: STORAGE_KEY, saved });
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  await page.goto(url);
  await page.waitForFunction(
    () => {
      const o = (window as unknown as { benchOpen?: { engines: [string, number][] } }).benchOpen;
      return o?.engines.some(([k]) => k === 'measured');
    },
    null,
    { timeout: 120_000 },
  );
  const { metrics } = await cdp.send('Performance.getMetrics');
  const rec = await page.evaluate(() => {
    const o = (window as unknown as { benchOpen: { engines: [string, number][]; long: [number, number][] } }).benchOpen;
    const fp = performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? NaN;
    return { ...o, fp, now: performance.now() };
  });
  const fit = await page.evaluate(moving, 1);
  const in4 = await page.evaluate(moving, 4);
  await b.close();
  const end = rec.engines.find(([k]) => k === 'measured')![1];
  const long = rec.long.filter(([start]) => start < end);
  return {
    firstPaint: rec.fp,
    engines: Object.fromEntries(rec.engines),
    // the main thread's CPU from launch to now, less nothing: the page did nothing after `end`
    cpu: (metrics.find((m) => m.name === 'ThreadTime')?.value ?? NaN) * 1000,
    longest: Math.max(0, ...long.map(([, d]) => d)),
    blocking: long.reduce((s, [, d]) => s + Math.max(0, d - 50), 0),
    pan: fit.pan,
    zoom: fit.zoom,
    pan4: in4.pan,
    zoom4: in4.zoom,
    panMax: fit.panMax,
  };
}

if (!existsSync(CHROMIUM)) {
  console.log(`labels-open skipped: Chromium not found at ${CHROMIUM}`);
  process.exit(process.env.CI === 'true' ? 1 : 0);
}
const { pages: PAGES, against } = pageArgs(5);
// this checkout's site, and another checkout's to compare with (`--against DIR`)
const sites = {
  this: await buildAndServe(),
  ...(against ? { [against]: await buildAndServe({ root: against }) } : {}),
};
const cases = {
  '1,000 labels': savedOf(figureOf(LABELS, 0)),
  '1,000 points, no labels': savedOf(figureOf([], 1000)),
};
const runs: Record<string, Open[]> = {};
// the sites and cases alternate page by page, so that the machine's load falls on all alike
for (let k = 0; k < PAGES; k++)
  for (const [site, s] of Object.entries(sites))
    for (const [name, saved] of Object.entries(cases))
      (runs[`${name} (${site})`] ??= []).push(await openOnce(s.url, saved));
for (const s of Object.values(sites)) await s.close();
const med = (name: string, f: (o: Open) => number) => fmt(median(runs[name].map(f)), 1);
printTable(
  `Opening the editor in a fresh Chromium page on its autosave of a figure: ms from navigation start, medians over ${PAGES} pages`,
  [
    [
      'figure (site)',
      'first paint',
      'table layout painted',
      'measured layout painted',
      'main thread CPU',
      'longest task',
      'blocking time',
    ],
    ...Object.keys(runs).map((name) => [
      name,
      med(name, (o) => o.firstPaint),
      med(name, (o) => o.engines.table ?? NaN),
      med(name, (o) => o.engines.measured),
      med(name, (o) => o.cpu),
      med(name, (o) => o.longest),
      med(name, (o) => o.blocking),
    ]),
  ],
);
printTable(
  `Then, in the same pages: the page's own frame (view.frame()) while the view pans 5 CSS px a frame and while it zooms 1% a frame, at the fitted zoom and at 4 times it; ms, medians over 40 frames (and the pan's slowest), then over ${PAGES} pages (a frame's budget: 16.7)`,
  [
    [
      'figure (site)',
      'pan, fitted',
      'slowest pan frame, fitted',
      'zoom, fitted',
      'pan, zoomed in 4x',
      'zoom, zoomed in 4x',
    ],
    ...Object.keys(runs).map((name) => [
      name,
      med(name, (o) => o.pan),
      med(name, (o) => o.panMax),
      med(name, (o) => o.zoom),
      med(name, (o) => o.pan4),
      med(name, (o) => o.zoom4),
    ]),
  ],
);
