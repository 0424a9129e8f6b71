/**
 * The editor on a phone (390 x 844 CSS pixels, touch, 3 device pixels each, as an iPhone 14 is
 * emulated): the toolbar is one row that scrolls sideways, and every one of its buttons can be
 * scrolled into view and tapped; the side panel is a bottom sheet whose handle opens and
 * closes it; the export panel's Copy button is in the viewport, sheet open or closed. The
 * screenshots in tests/e2e/out/ are for people to look at: the test checks boxes, not pixels.
 */
import { mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Locator, Page } from 'playwright-core';
import { browserAvailable, launch, recordCspViolations, sharedSite } from './browser.js';
import { exportText } from './page.js';
import { ACTIONS } from '../../src/editor/actions/index.js';
import type { ActionName } from '../../src/editor/actions/action.js';

const run = browserAvailable();
const W = 390,
  H = 844;
const OUT = fileURLToPath(new URL('./out/', import.meta.url));

const label = (name: ActionName) => ACTIONS.find((a) => a.name === name)!.label;

/** The toolbar's buttons by their accessible names, in the toolbar's order. */
const TOOLBAR: string[] = [
  ...(['select', 'spline', 'polyline', 'polygon', 'circle', 'arc', 'arrow', 'label', 'marks'] as const).map((t) =>
    label(`tool.${t}`),
  ),
  ...(['natural', 'closed', 'directed', 'parabolic'] as const).map((k) => label(`kind.${k}`)),
  label('undo'),
  label('redo'),
  label('zoomFit'),
  label('grid'),
  label('snap'),
  'Snap to other items',
  label('controlPolygon'),
  label('comb'),
  label('new'),
  label('import'),
  'Open a document',
  label('history'),
  label('share'),
  label('help'),
];

/** The toolbar's buttons that open a dialog. */
const OPENS_DIALOG = [label('new'), label('import'), label('history'), label('help')];

/** Whether a box lies inside the viewport. */
async function inViewport(l: Locator): Promise<boolean> {
  const b = await l.boundingBox();
  return !!b && b.width > 0 && b.x >= 0 && b.y >= 0 && b.x + b.width <= W + 0.5 && b.y + b.height <= H + 0.5;
}

describe.skipIf(!run)('the editor at phone width (390 x 844, touch)', () => {
  let browser: { context: BrowserContext; close: () => Promise<void> };
  let page: Page;
  let url: string;
  const errors: string[] = [];
  let violations: () => Promise<string[]>;

  beforeAll(async () => {
    url = (await sharedSite()).url;
    browser = await launch({ width: W, height: H, hasTouch: true, isMobile: true, deviceScaleFactor: 3 });
    await browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(url).origin });
    page = browser.context.pages()[0] ?? (await browser.context.newPage());
    page.on('pageerror', (e) => errors.push(e.message));
    violations = await recordCspViolations(page);
    await page.goto(url);
    await page.waitForSelector('html[data-ready]');
    mkdirSync(OUT, { recursive: true });
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
  });

  it('lays the page out in the phone viewport: no sideways scroll, the toolbar one scrolling row', async () => {
    expect(await page.evaluate(() => [innerWidth, innerHeight])).toEqual([W, H]);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(W);
    const bar = page.getByRole('toolbar', { name: 'Tools' });
    const geo = await bar.evaluate((el) => ({
      scroll: el.scrollWidth,
      client: el.clientWidth,
      tops: [...el.querySelectorAll('button')].map((b) => Math.round(b.getBoundingClientRect().top)),
      height: el.getBoundingClientRect().height,
    }));
    // more buttons than fit: the row scrolls rather than wraps, all buttons on one line
    expect(geo.scroll).toBeGreaterThan(geo.client);
    expect(geo.client).toBeLessThanOrEqual(W);
    expect(new Set(geo.tops).size).toBe(1);
    expect(geo.height).toBeLessThan(60);
    // the figure keeps most of the screen
    const stage = await page.locator('main.stage').boundingBox();
    expect(stage!.height).toBeGreaterThan(H / 2);
    await page.screenshot({ path: `${OUT}phone-390x844.png` });
  });

  it('scrolls every toolbar button into view and taps it', async () => {
    // something to undo, so Undo and then Redo are enabled
    await page.evaluate(() => {
      const ed = window.pspictures!.editor;
      ed.dispatch('selectAll');
      ed.dispatch('nudge', { dx: 1, dy: 0 });
      ed.dispatch('deselect');
    });
    // the document picker is answered as a user who cancels it; the page counts the asks
    await page.evaluate(() => {
      const w = window as unknown as { picks: number; showOpenFilePicker: unknown };
      w.picks = 0;
      w.showOpenFilePicker = () => {
        w.picks++;
        return Promise.reject(new DOMException('cancelled', 'AbortError'));
      };
    });
    const bar = page.getByRole('toolbar', { name: 'Tools' });
    expect(await bar.getByRole('button').count()).toBe(TOOLBAR.length);
    const start = await bar.evaluate((el) => el.scrollLeft);
    expect(start).toBe(0);
    let scrolled = false;
    for (const name of TOOLBAR) {
      const b = bar.getByRole('button', { name, exact: true });
      await b.scrollIntoViewIfNeeded();
      expect(await inViewport(b), name).toBe(true);
      scrolled ||= (await bar.evaluate((el) => el.scrollLeft)) > 0;
      await b.tap();
      // a dialog the button opens (a chunk loaded on first use) is closed again; New asks
      // first, and Escape keeps the figure
      if (OPENS_DIALOG.includes(name)) {
        await page.locator('dialog[open]').waitFor();
        await page.keyboard.press('Escape');
        await expect.poll(() => page.locator('dialog[open]').count()).toBe(0);
      }
      // a tool's button shows it chosen
      if (TOOLBAR.indexOf(name) < 9)
        await expect.poll(() => b.getAttribute('aria-pressed'), { message: name }).toBe('true');
    }
    // the last buttons were reached by scrolling the row
    expect(scrolled).toBe(true);
    expect(await page.evaluate(() => (window as unknown as { picks: number }).picks)).toBe(1);
    // Undo then Redo: the nudge is back
    expect(await page.evaluate(() => window.pspictures!.editor.store.canUndo)).toBe(true);
    const examples = bar.getByRole('combobox');
    await examples.scrollIntoViewIfNeeded();
    expect(await inViewport(examples)).toBe(true);
  });

  it('keeps Copy in the viewport, the sheet closed or open, and the handle opens and closes the sheet', async () => {
    await page.evaluate(() => window.pspictures!.editor.dispatch('tool.select'));
    const copy = page.getByRole('button', { name: 'Copy', exact: true });
    const handle = page.getByRole('button', { name: 'Inspector and export text', exact: true });
    const text = page.getByRole('textbox', { name: 'Export', exact: true });
    expect(await handle.getAttribute('aria-expanded')).toBe('false');
    expect(await inViewport(copy)).toBe(true);
    expect(await text.isVisible()).toBe(false);
    // Copy copies the whole export text from the closed sheet
    await copy.tap();
    const tex = await page.evaluate(() => window.pspictures!.editor.exportText());
    await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).toBe(tex);

    await handle.tap();
    expect(await handle.getAttribute('aria-expanded')).toBe('true');
    expect(await text.isVisible()).toBe(true);
    expect(await inViewport(copy)).toBe(true);
    expect(await inViewport(handle)).toBe(true);
    expect(await exportText(page)).toBe(tex);
    // with a curve selected the inspector is long: it scrolls inside the sheet, Copy stays put
    await page.evaluate(() => window.pspictures!.editor.set({ selection: { items: [2], handles: [] } }));
    // the canvas is shorter now: Fit brings the figure back into it, the curve's badge over it
    await page.getByRole('button', { name: 'Fit the figure', exact: true }).tap();
    await expect.poll(() => page.locator('.kind-badge').textContent()).toBe('Natural');
    await expect.poll(() => page.getByRole('heading', { name: /points/i }).count()).toBeGreaterThan(0);
    expect(await inViewport(copy)).toBe(true);
    const stage = await page.locator('main.stage').boundingBox();
    expect(stage!.height).toBeGreaterThan(150);
    await page.screenshot({ path: `${OUT}phone-390x844-sheet-open.png` });

    await handle.tap();
    expect(await handle.getAttribute('aria-expanded')).toBe('false');
    expect(await text.isVisible()).toBe(false);
    expect(await inViewport(copy)).toBe(true);
  });

  it('shows the zoom control on the canvas above the sheet', async () => {
    const zoom = page.getByRole('group', { name: 'Zoom' });
    const box = (await zoom.boundingBox())!;
    const stage = (await page.locator('main.stage').boundingBox())!;
    expect(box.y + box.height).toBeLessThanOrEqual(stage.y + stage.height);
    expect(box.x + box.width).toBeLessThanOrEqual(W);
    const before = await page.evaluate(() => window.pspictures!.editor.ui.camera.zoom);
    await zoom.getByRole('button', { name: 'Zoom in', exact: true }).tap();
    expect(await page.evaluate(() => window.pspictures!.editor.ui.camera.zoom)).toBeCloseTo(before * 1.25, 6);
  });

  it('had no page errors and no CSP violations', async () => {
    expect(errors).toEqual([]);
    expect(await violations()).toEqual([]);
  });
});
