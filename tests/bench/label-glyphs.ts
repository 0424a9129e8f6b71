/**
 * The glyph stage of a fresh page alone: every distinct (face, character) the 1,000 labels of
 * labels.bench.ts ask the metrics for, looked up once, as round 1 looks them up, through the
 * canvas metrics (`measureText` of each) or through the web font's table (the canvas only for
 * what the web font does not draw), in fresh Chromium pages of this tree's site, the two kinds
 * alternating page by page; the main thread's CPU time and the wall clock, medians.
 * Run alone (not one of `npm run bench`'s): npx tsx tests/bench/label-glyphs.ts [pages]
 */
import { layoutLabel } from '../../src/figure/label-layout/index.js';
import { builtinMetrics, type FaceId, type LabelMetrics } from '../../src/figure/label-layout/metrics.js';
import type * as LabelEngineChunk from '../../src/editor/label-engine.js';
import { importLabelEngine } from '../e2e/page.js';
import { buildAndServe, LABELS, openLabelsPage } from './labels-page.js';
import { fmt, median, printTable } from './measure.js';

const PAGES = Number(process.argv[2] ?? 6);

// the pairs the layout asks for, in the order it first asks
const pairs = new Map<string, [FaceId, string]>();
const recorder: LabelMetrics = {
  kern: builtinMetrics.kern,
  skew: builtinMetrics.skew,
  glyph(face, ch, size) {
    pairs.set(face + ch, [face, ch]);
    return builtinMetrics.glyph(face, ch, size);
  },
};
for (const s of LABELS) layoutLabel(s, { metrics: recorder });
const asked = [...pairs.values()];

const site = await buildAndServe();
const runs = {
  canvas: { cpu: [] as number[], wall: [] as number[] },
  table: { cpu: [] as number[], wall: [] as number[] },
};
for (let k = 0; k < PAGES; k++)
  for (const kind of k % 2 ? (['table', 'canvas'] as const) : (['canvas', 'table'] as const)) {
    const p = await openLabelsPage(site.url);
    await importLabelEngine(p.page);
    const cpu0 = await p.threadMs();
    const wall = await p.page.evaluate(
      ({ asked, kind }) => {
        const m = (window as unknown as { labelEngine: typeof LabelEngineChunk }).labelEngine;
        const ctx = document.createElement('canvas').getContext('2d')!;
        const t0 = performance.now();
        const metrics = kind === 'canvas' ? m.canvasMetrics(ctx) : m.webFontMetrics(ctx);
        let sink = 0;
        for (const [face, ch] of asked) sink += metrics.glyph(face, ch)?.width ?? 0;
        return performance.now() - t0 + (sink > 0 ? 0 : 1e-9);
      },
      { asked, kind },
    );
    runs[kind].cpu.push((await p.threadMs()) - cpu0);
    runs[kind].wall.push(wall);
    await p.close();
  }
await site.close();
printTable(
  `The ${asked.length} (face, character) pairs of round 1, each looked up once in a fresh page: ms, medians over ${PAGES} pages each`,
  [
    ['', 'wall ms', 'main thread CPU ms', 'CPU per page'],
    ...(['canvas', 'table'] as const).map((kind) => [
      kind === 'canvas' ? 'canvas metrics (measureText)' : 'web font table',
      fmt(median(runs[kind].wall), 2),
      fmt(median(runs[kind].cpu), 2),
      runs[kind].cpu.map((v) => fmt(v, 1)).join(', '),
    ]),
  ],
);
