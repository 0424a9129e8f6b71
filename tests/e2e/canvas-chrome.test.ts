/**
 * On the canvas in Chromium, as a user works: the zoom control's per cent follows the wheel,
 * a pinch and the keys, its buttons zoom, reset to 100% and fit; the kind badge appears above a
 * selected curve, follows pan, zoom and a drag, switches the kind when clicked, and hides for
 * anything but one curve.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { browserAvailable, openEditor } from './browser.js';
import type { EditorSession } from './browser.js';
import { exportText, pagePoint, pinchApart } from './page.js';
import { formatPercent, zoomPercent } from '../../src/editor/zoom-level.js';

const run = browserAvailable();
const SPLINE = 2;

/** The per cent the page's editor is at, as the control must show it. */
async function expectedPercent(page: Page): Promise<string> {
  const [zoom, unitBp] = await page.evaluate(() => {
    const ed = window.pspictures!.editor;
    return [ed.ui.camera.zoom, ed.scene.unitBp];
  });
  return formatPercent(zoomPercent(zoom, { unitBp }));
}

describe.skipIf(!run)('the zoom control and the kind badge (Chromium)', () => {
  let s: EditorSession;
  let page: Page;
  const zoomButton = (name: string | RegExp) =>
    page.getByRole('group', { name: 'Zoom' }).getByRole('button', { name, exact: typeof name === 'string' });
  const percentShown = () => zoomButton(/^Zoom \d/).textContent();
  const badge = () => page.locator('.kind-badge');

  beforeAll(async () => {
    s = await openEditor();
    page = s.page;
  }, 120_000);

  afterAll(async () => {
    await s?.browser.close();
  });

  it('shows the zoom in per cent and follows the buttons, the wheel, a pinch and the keys', async () => {
    await expect.poll(percentShown).toBe(await expectedPercent(page));
    await zoomButton(/^Zoom \d/).click();
    await expect.poll(percentShown).toBe('100%');
    expect(await zoomButton(/^Zoom \d/).getAttribute('aria-label')).toBe('Zoom 100%: actual size (100%)');
    await zoomButton('Zoom in').click();
    await expect.poll(percentShown).toBe('125%');
    await zoomButton('Zoom out').click();
    await zoomButton('Zoom out').click();
    await expect.poll(percentShown).toBe('80%');
    // the wheel over the canvas
    const c = await pagePoint(page, 3, 0);
    await page.mouse.move(c.x, c.y);
    await page.mouse.wheel(0, -200);
    await expect.poll(percentShown).not.toBe('80%');
    await expect.poll(percentShown).toBe(await expectedPercent(page));
    // a pinch: two touch pointers moving apart double the zoom
    const before = await page.evaluate(() => window.pspictures!.editor.ui.camera.zoom);
    await pinchApart(page);
    expect(await page.evaluate(() => window.pspictures!.editor.ui.camera.zoom)).toBeCloseTo(before * 2, 6);
    await expect.poll(percentShown).toBe(await expectedPercent(page));
    // the keys, over the figure: Ctrl+0 is 100%, Ctrl+= zooms the figure, not the page
    await page.locator('canvas.overlay-layer').focus();
    await page.keyboard.press('Control+0');
    await expect.poll(percentShown).toBe('100%');
    await page.keyboard.press('Control+Equal');
    await expect.poll(percentShown).toBe('125%');
    expect(await page.evaluate(() => [devicePixelRatio, visualViewport?.scale])).toEqual([1, 1]);
    // Fit and Shift+1 both fit the picture
    await page.keyboard.press('Shift+Digit1');
    const fitted = await expectedPercent(page);
    await zoomButton('Zoom in').click();
    await zoomButton('Fit the figure').click();
    await expect.poll(percentShown).toBe(fitted);
  });

  it('puts a kind badge above a selected curve that follows pan, zoom and a drag', async () => {
    // (the pinch's first finger may have selected something)
    await page.keyboard.press('Escape');
    await expect.poll(() => badge().isHidden()).toBe(true);
    const p = await page.evaluate(
      (i) => (window.pspictures!.editor.figure.items[i] as { points: number[] }).points.slice(),
      SPLINE,
    );
    // a click on the curve between two points selects it
    const on = await pagePoint(page, p[6], p[7]);
    await page.mouse.click(on.x, on.y);
    await page.waitForFunction(
      () =>
        window.pspictures!.editor.ui.selection.handles.length > 0 ||
        window.pspictures!.editor.ui.selection.items.length > 0,
    );
    await expect.poll(() => badge().isVisible()).toBe(true);
    expect(await badge().textContent()).toBe('Natural');
    const named = page.getByRole('button', { name: 'Natural spline: switch to Closed', exact: true });
    expect(await named.count()).toBe(1);
    // above the highest point of the curve, from its left end
    const place = async () => {
      const b = (await badge().boundingBox())!;
      const pts = await page.evaluate(
        (i) => (window.pspictures!.editor.figure.items[i] as { points: number[] }).points.slice(),
        SPLINE,
      );
      let top = Infinity,
        left = Infinity;
      for (let k = 0; k < pts.length; k += 2) {
        const q = await pagePoint(page, pts[k], pts[k + 1]);
        top = Math.min(top, q.y);
        left = Math.min(left, q.x);
      }
      expect(b.y + b.height).toBeLessThanOrEqual(top + 0.5);
      expect(b.y + b.height).toBeGreaterThan(top - 40);
      expect(Math.abs(b.x - left)).toBeLessThan(8);
      return b;
    };
    const a = await place();
    // pan with the middle button: the badge moves with the figure
    const from = await pagePoint(page, 3.5, -0.9);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down({ button: 'middle' });
    await page.mouse.move(from.x + 60, from.y + 25, { steps: 3 });
    await page.mouse.up({ button: 'middle' });
    await expect.poll(async () => (await badge().boundingBox())!.x).toBeCloseTo(a.x + 60, 0);
    expect((await badge().boundingBox())!.y).toBeCloseTo(a.y + 25, 0);
    await place();
    await zoomButton('Zoom out').click();
    await expect.poll(percentShown).toBe(await expectedPercent(page));
    await place();
    // drag the highest point up: the badge rises with it, during the drag and after
    const top = await pagePoint(page, p[4], p[5]);
    const b0 = (await badge().boundingBox())!;
    await page.mouse.move(top.x, top.y);
    await page.mouse.down();
    await page.mouse.move(top.x, top.y - 30, { steps: 4 });
    await expect.poll(async () => (await badge().boundingBox())!.y).toBeLessThan(b0.y - 20);
    await page.mouse.up();
    await place();
  });

  it('switches the curve to the next kind when clicked; Undo brings the kind back', async () => {
    await badge().click();
    await expect.poll(() => badge().textContent()).toBe('Closed');
    expect(await page.evaluate((i) => window.pspictures!.editor.figure.items[i], SPLINE)).toMatchObject({
      kind: 'closed',
    });
    expect(await exportText(page)).toContain('\\cspline');
    // the keyboard stays on the figure: Ctrl+Z undoes the switch
    await page.keyboard.press('Control+z');
    await expect.poll(() => badge().textContent()).toBe('Natural');
    // a chordal curve says so
    await page.evaluate(() => window.pspictures!.editor.dispatch('parameterization', 'chordal'));
    await expect.poll(() => badge().textContent()).toBe('Natural \u00b7 chordal');
  });

  it('hides the badge for an arrow, for several items and for nothing', async () => {
    await page.evaluate(() => window.pspictures!.editor.set({ selection: { items: [0], handles: [] } }));
    await expect.poll(() => badge().isHidden()).toBe(true);
    await page.evaluate((i) => window.pspictures!.editor.set({ selection: { items: [i], handles: [] } }), SPLINE);
    await expect.poll(() => badge().isVisible()).toBe(true);
    await page.keyboard.press('Control+a');
    await expect.poll(() => badge().isHidden()).toBe(true);
    await page.keyboard.press('Escape');
    await expect.poll(() => badge().isHidden()).toBe(true);
  });

  it('had no page errors and no CSP violations', async () => {
    expect(s.errors).toEqual([]);
    expect(await s.violations()).toEqual([]);
  });
});
