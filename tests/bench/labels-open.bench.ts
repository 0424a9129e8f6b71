/**
 * Opening a figure of 1,000 labels in a fresh page: what a user who opens a share link (or
 * reloads an autosave) of a label-heavy figure waits for. The figure is the 1,000 labels of
 * labels.bench.ts (the 50 of the comparison with TeX, 20 endings each) on a 10 x 100 grid,
 * opened through a `#j=` share link in a fresh Chromium each time. Printed, medians over the
 * pages (ms from navigation start): the first paint (the labels as plain text), the first frame
 * painted with each label engine the page installs (the built-in table's, then the web font's
 * measured or tabled metrics), the main thread's CPU time until that last frame, and the long
 * tasks (over 50 ms) before it: the longest, and their sum past 50 ms each (Total Blocking
 * Time). Beside it, the same page opening a figure of 1,000 points and no labels.
 * Run: npm run bench -- labels-open [pages]
 */
import { existsSync } from 'node:fs';
import { createFigure, defaultStyle, figureToJSON, type Figure, type Item } from '../../src/index.js';
import { CHROMIUM, launch } from '../e2e/browser.js';
import { buildAndServe, LABELS } from './labels-page.js';
import { fmt, median, printTable } from './measure.js';

function figureOf(labels: readonly string[], points: number): Figure {
  const style = defaultStyle();
  const items: Item[] = [];
  if (points > 0) {
    const pts: number[] = [];
    for (let k = 0; k < points; k++) pts.push((7 * k) / points, Math.sin(k / 10));
    items.push({ type: 'spline', kind: 'natural', parameterization: 'uniform', points: pts, style });
  }
  labels.forEach((text, k) =>
    items.push({ type: 'label', align: 'right', text, x: (k % 10) * 0.7, y: -1.2 + Math.floor(k / 10) * 0.024, style }),
  );
  return {
    ...createFigure({
      width: { value: 7.2, unit: 'PSunit' },
      height: { value: 2.4, unit: 'PSunit' },
      unit: { value: 1, unit: 'truecm' },
      origin: [0, -1.2],
    }),
    items,
  };
}

const hashOf = (f: Figure) => `#j=${Buffer.from(figureToJSON(f)).toString('base64url')}`;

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
}

async function openOnce(url: string): Promise<Open> {
  const b = await launch();
  const page = b.context.pages()[0] ?? (await b.context.newPage());
  await page.addInitScript(RECORDER);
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
  };
}

if (!existsSync(CHROMIUM)) {
  console.log(`labels-open skipped: Chromium not found at ${CHROMIUM}`);
  process.exit(process.env.CI === 'true' ? 1 : 0);
}
const PAGES = Number(process.argv[2] ?? 5);
const site = await buildAndServe();
const cases = {
  '1,000 labels': hashOf(figureOf(LABELS, 0)),
  '1,000 points, no labels': hashOf(figureOf([], 1000)),
};
const runs: Record<string, Open[]> = {};
// the cases alternate page by page, so that the machine's load falls on both alike
for (let k = 0; k < PAGES; k++)
  for (const [name, hash] of Object.entries(cases)) (runs[name] ??= []).push(await openOnce(site.url + hash));
await site.close();
const med = (name: string, f: (o: Open) => number) => fmt(median(runs[name].map(f)), 1);
printTable(
  `Opening a figure in a fresh Chromium page through a share link: ms from navigation start, medians over ${PAGES} pages`,
  [
    [
      'figure',
      'first paint',
      'table layout painted',
      'measured layout painted',
      'main thread CPU',
      'longest task',
      'blocking time',
    ],
    ...Object.keys(cases).map((name) => [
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
