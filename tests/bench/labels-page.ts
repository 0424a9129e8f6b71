/**
 * The Chromium side of the label benchmarks (labels.bench.ts, labels-profile.ts): the editor's
 * page opened fresh with the label metrics measured from the web font, and one round of 1,000
 * fresh strings laid out by the editor's label engine, or measured by the canvas's own
 * measureText (the same strings, a context set to the web font's roman face).
 */
import type { CDPSession, Page } from 'playwright-core';
import { LABEL_CASES } from '../tex/real/label-cases.js';
import { buildAndServe, launch } from '../e2e/browser.js';

export const N = 1000;
/** The 1,000 labels: the 50 of the comparison with TeX, each with 20 endings. */
export const LABELS: readonly string[] = Array.from(
  { length: N },
  (_, i) => `${LABEL_CASES[i % LABEL_CASES.length]} ${Math.floor(i / 50)}`,
);

export interface LabelsPage {
  page: Page;
  cdp: CDPSession;
  /** The main thread's CPU time so far, ms (Chrome's ThreadTime metric). */
  threadMs(): Promise<number>;
  close(): Promise<void>;
}

export { buildAndServe };

/** Opens the editor of the served `siteUrl` in a fresh browser (Chromium switches `args`) and waits for the measured label metrics. */
export async function openLabelsPage(siteUrl: string, args: string[] = []): Promise<LabelsPage> {
  const b = await launch({ args });
  const page = b.context.pages()[0] ?? (await b.context.newPage());
  await page.goto(siteUrl);
  await page.waitForSelector('html[data-labels=measured]', { timeout: 60_000 });
  await page.evaluate('window.__name = (f) => f');
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  await page.evaluate(() => {
    const ctx = document.createElement('canvas').getContext('2d')!;
    ctx.font = '10px KaTeX_Main';
    (window as unknown as { benchCtx: CanvasRenderingContext2D }).benchCtx = ctx;
  });
  return {
    page,
    cdp,
    threadMs: async () => {
      const { metrics } = await cdp.send('Performance.getMetrics');
      return (metrics.find((m) => m.name === 'ThreadTime')?.value ?? NaN) * 1000;
    },
    close: async () => {
      await b.close();
    },
  };
}

/**
 * One round in the page: the labels with ` r<round>` appended (fresh strings each round, so
 * that neither the layout cache nor the canvas's word cache helps) laid out (`layout`) or
 * measured (`plain`); returns the wall time in the page, ms. `labels`: a part of the 1,000.
 */
export function round(
  page: Page,
  round: number,
  which: 'plain' | 'layout',
  labels: readonly string[] = LABELS,
): Promise<number> {
  return page.evaluate(
    ({ labels, round, which }) => {
      const set = labels.map((s: string) => `${s} r${round}`);
      const ctx = (window as unknown as { benchCtx: CanvasRenderingContext2D }).benchCtx;
      const ed = window.pspictures!.editor;
      let sink = 0;
      const t0 = performance.now();
      // a label as the Scene holds it (\RTX at the origin)
      const label = { align: 'right', x: 0, y: 0, rotate: 0, anchor: 'start', baseline: 'middle' };
      if (which === 'plain') for (const s of set) sink += ctx.measureText(s).width;
      else for (const tex of set) sink += ed.labels!.layout({ ...label, tex } as never).width;
      return performance.now() - t0 + (sink > 0 ? 0 : 1e-9);
    },
    { labels, round, which },
  );
}

/** The times of one fresh page's rounds, ms: wall clock and the main thread's CPU time, of the layout and of measureText. */
export interface PageRuns {
  plain: number[];
  layout: number[];
  plainCpu: number[];
  layoutCpu: number[];
}

/** `rounds` rounds in `p`, each measureText then the layout of that round's fresh strings. */
export async function runRounds(p: LabelsPage, rounds: number): Promise<PageRuns> {
  const runs: PageRuns = { plain: [], layout: [], plainCpu: [], layoutCpu: [] };
  for (let r = 0; r < rounds; r++) {
    for (const which of ['plain', 'layout'] as const) {
      const cpu0 = await p.threadMs();
      runs[which].push(await round(p.page, r, which));
      runs[`${which}Cpu`].push((await p.threadMs()) - cpu0);
    }
  }
  return runs;
}
