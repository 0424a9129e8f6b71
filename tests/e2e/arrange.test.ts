/**
 * Arranging in Chromium, as the user's steps: the stacking order by keys (the TeX order
 * changes, Undo brings it back), align from the inspector, snapping a dragged point onto
 * another item's end (and with Alt not), and the context menu by right-click and by keyboard.
 */
import { describe, it, expect, beforeAll, afterAll, beforeEach } from 'vitest';
import type { Page } from 'playwright-core';
import { browserAvailable, openEditor } from './browser.js';
import type { EditorSession } from './browser.js';
import { exportText, pagePoint } from './page.js';

const run = browserAvailable();

type Probe = { type: string; x?: number; y?: number; r?: number; points?: number[] };

describe.skipIf(!run)('arranging, in Chromium', () => {
  let session: EditorSession;
  let page: Page;

  const items = () => page.evaluate(() => window.pspictures!.editor.figure.items as unknown as Probe[]);
  const at = (x: number, y: number) => pagePoint(page, x, y);
  const click = async (x: number, y: number, shift = false) => {
    const s = await at(x, y);
    if (shift) await page.keyboard.down('Shift');
    await page.mouse.click(s.x, s.y);
    if (shift) await page.keyboard.up('Shift');
  };
  /** The drawing commands of the TeX, in order. */
  const texOrder = async () =>
    [...(await exportText(page)).matchAll(/\\(PScircle|PSline|spline)\{([^}]*)\}/g)].map((m) => `${m[1]} ${m[2]}`);
  /** Set-up, not a step under test: two circles, a line ending off the grid, a spline; the select tool. */
  const setup = async () => {
    await page.evaluate(() => {
      const ed = window.pspictures!.editor;
      ed.setTool('select');
      const style = ed.ui.style;
      ed.replaceFigure({
        ...ed.figure,
        width: { value: 10, unit: 'PSunit' },
        height: { value: 6, unit: 'PSunit' },
        origin: [0, 0],
        items: [
          { type: 'circle', x: 2, y: 2, r: 1, style },
          { type: 'circle', x: 6, y: 3.2, r: 0.5, style },
          { type: 'polyline', closed: false, points: [1, 5, 3.137, 4.071], style },
          { type: 'spline', kind: 'natural', parameterization: 'uniform', points: [5, 5, 6, 5.6, 7, 5], style },
        ],
      });
    });
  };

  beforeAll(async () => {
    session = await openEditor();
    page = session.page;
  }, 120_000);

  beforeEach(async () => {
    await page.keyboard.press('Escape');
    await page.keyboard.press('Escape');
    await setup();
  });

  afterAll(async () => {
    expect(session.errors).toEqual([]);
    expect(await session.violations()).toEqual([]);
    await session.browser.close();
  });

  it('select two items, Ctrl+] and see the TeX order change; Undo brings it back', async () => {
    const before = await texOrder();
    expect(before).toEqual(['PScircle 2 2 1', 'PScircle 6 3.2 0.5', 'PSline 1 5 3.137 4.071', 'spline 5 5 6 5.6 7 5']);
    await click(3, 2);
    await click(6.5, 3.2, true);
    expect(await page.evaluate(() => window.pspictures!.editor.ui.selection.items)).toEqual([0, 1]);
    await page.keyboard.press('Control+BracketRight');
    expect(await texOrder()).toEqual([
      'PSline 1 5 3.137 4.071',
      'PScircle 2 2 1',
      'PScircle 6 3.2 0.5',
      'spline 5 5 6 5.6 7 5',
    ]);
    expect(await page.evaluate(() => window.pspictures!.editor.ui.selection.items)).toEqual([1, 2]);
    // to the front (Ctrl+Shift+]), then the inspector's Send to back
    await page.keyboard.press('Control+Shift+BracketRight');
    expect((await texOrder()).slice(2)).toEqual(['PScircle 2 2 1', 'PScircle 6 3.2 0.5']);
    await page.getByRole('button', { name: 'Send to back', exact: true }).click();
    expect(await texOrder()).toEqual(before);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    expect(await texOrder()).toEqual(before);
    // the shortcuts are in the ? list
    await page.keyboard.press('Shift+Slash');
    const help = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
    await expect.poll(() => help.textContent()).toMatch(/Bring forward/);
    expect(await help.textContent()).toMatch(/Align left edges/);
    await page.keyboard.press('Escape');
  });

  it('align left from the inspector: the left edges are equal; one Undo takes it back', async () => {
    await click(3, 2);
    await click(6.5, 3.2, true);
    await page.getByRole('button', { name: 'Align left edges', exact: true }).click();
    const [a, b] = await items();
    expect(a.x! - a.r!).toBeCloseTo(b.x! - b.r!, 9);
    expect(b).toMatchObject({ x: 1.5, y: 3.2 });
    // distribute needs three: not offered for two
    expect(await page.getByRole('button', { name: /Distribute horizontally/ }).count()).toBe(0);
    await page.keyboard.press('Control+z');
    expect((await items())[1]).toMatchObject({ x: 6, y: 3.2 });
  });

  it('drag a point near another item\u2019s end: it lands exactly on it, the marker says so; with Alt it does not', async () => {
    const drag = async (alt: boolean) => {
      const from = await at(7, 5);
      const to = await at(3.137, 4.071);
      if (alt) await page.keyboard.down('Alt');
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      for (let k = 1; k <= 8; k++)
        await page.mouse.move(from.x + ((to.x + 4 - from.x) * k) / 8, from.y + ((to.y - 3 - from.y) * k) / 8);
      // the last move has arrived when the dragged point is within a few pixels of the end
      await page.waitForFunction(
        ([x, y]) => {
          const p = (window.pspictures!.editor.figure.items[3] as unknown as { points: number[] }).points;
          return Math.hypot(p[4] - x, p[5] - y) < 0.25;
        },
        [3.137, 4.071] as const,
      );
      const marker = await page.evaluate(() => window.pspictures!.editor.ui.snapTarget);
      await page.mouse.up();
      if (alt) await page.keyboard.up('Alt');
      return marker;
    };
    const marker = await drag(false);
    expect(marker).toEqual({ x: 3.137, y: 4.071, what: 'end of polyline 3' });
    expect((await items())[3].points!.slice(4)).toEqual([3.137, 4.071]);
    expect(await exportText(page)).toContain('\\spline{5 5 6 5.6 3.137 4.071}');
    expect(await page.evaluate(() => window.pspictures!.editor.ui.snapTarget)).toBeNull();
    await page.keyboard.press('Control+z');
    expect((await items())[3].points!.slice(4)).toEqual([7, 5]);
    expect(await drag(true)).toBeNull();
    const [x, y] = (await items())[3].points!.slice(4);
    expect([x, y]).not.toEqual([3.137, 4.071]);
    expect(Math.abs(x - 3.137)).toBeLessThan(0.2);
    expect(Math.abs(y - 4.071)).toBeLessThan(0.2);
    // the toolbar's toggle turns it off (the grid still snaps); pressed again, on
    await page.keyboard.press('Control+z');
    const toggle = page.getByRole('button', { name: 'Snap to other items', exact: true });
    expect(await toggle.getAttribute('aria-pressed')).toBe('true');
    await toggle.click();
    await expect.poll(() => toggle.getAttribute('aria-pressed')).toBe('false');
    expect(await drag(false)).toBeNull();
    expect((await items())[3].points!.slice(4)).not.toEqual([3.137, 4.071]);
    await toggle.click();
    await expect.poll(() => toggle.getAttribute('aria-pressed')).toBe('true');
  });

  it('the context menu by right-click: the selection\u2019s actions, arrow keys and Enter run one; on nothing, the figure\u2019s; Escape closes', async () => {
    const s = await at(3, 2);
    await page.mouse.click(s.x, s.y, { button: 'right' });
    const menu = page.getByRole('menu', { name: 'Selection actions' });
    await menu.waitFor();
    expect(await page.evaluate(() => window.pspictures!.editor.ui.selection.items)).toEqual([0]);
    const labels = await menu.getByRole('menuitem').allTextContents();
    expect(labels.join('|')).toMatch(/Duplicate.*Delete.*Bring to front.*Bring forward/);
    // the bottom item cannot go further back: not listed
    expect(labels.join('|')).not.toMatch(/Send to back/);
    const focused = () => page.evaluate(() => document.activeElement?.querySelector('.cm-label')?.textContent);
    // the first entry has the focus; arrow keys walk down to Bring to front
    const names = await menu.locator('.cm-label').allTextContents();
    expect(await focused()).toBe(names[0]);
    for (let k = names.indexOf('Bring to front'); k > 0; k--) await page.keyboard.press('ArrowDown');
    expect(await focused()).toBe('Bring to front');
    await page.keyboard.press('Enter');
    await menu.waitFor({ state: 'detached' });
    expect((await texOrder()).at(-1)).toBe('PScircle 2 2 1');
    // the keys are the canvas's again
    expect(await page.evaluate(() => document.activeElement?.classList.contains('overlay-layer'))).toBe(true);
    // on nothing: the figure's menu; Escape closes it without doing anything
    const empty = await at(9.5, 0.5);
    await page.mouse.click(empty.x, empty.y, { button: 'right' });
    const fig = page.getByRole('menu', { name: 'Figure actions' });
    await fig.waitFor();
    expect(await fig.getByRole('menuitem', { name: /Select all/ }).count()).toBe(1);
    await page.keyboard.press('Escape');
    await fig.waitFor({ state: 'detached' });
    expect(await page.evaluate(() => window.pspictures!.editor.store.undoDepth)).toBeGreaterThan(0);
    // a click elsewhere closes it too
    await page.mouse.click(empty.x, empty.y, { button: 'right' });
    await fig.waitFor();
    await page.mouse.click(empty.x, empty.y);
    await fig.waitFor({ state: 'detached' });
  });

  it('the context menu by keyboard: Shift+F10 on the focused canvas, align for several, the kinds of a spline', async () => {
    await click(9.5, 0.5); // the canvas has the focus, nothing selected
    await page.keyboard.press('Control+a');
    await page.keyboard.press('Shift+F10');
    const menu = page.getByRole('menu', { name: 'Selection actions' });
    await menu.waitFor();
    expect(await menu.getByRole('menuitem', { name: /Align left edges/ }).count()).toBe(1);
    expect(await menu.getByRole('menuitem', { name: /Distribute horizontally/ }).count()).toBe(1);
    // a spline is among them: its kind, checked
    const natural = menu.getByRole('menuitemradio', { name: /Natural/ });
    expect(await natural.getAttribute('aria-checked')).toBe('true');
    await page.keyboard.press('End');
    expect(await page.evaluate(() => document.activeElement?.getAttribute('role'))).toBe('menuitemradio');
    await page.keyboard.press('Escape');
    await menu.waitFor({ state: 'detached' });
    // N selects the spline alone; the ContextMenu key opens its menu; Closed from it
    await page.keyboard.press('Escape');
    await page.evaluate(() => window.pspictures!.editor.select({ items: [3], handles: [] }));
    await page.keyboard.press('ContextMenu');
    await menu.waitFor();
    await menu.getByRole('menuitemradio', { name: /Closed/ }).click();
    await menu.waitFor({ state: 'detached' });
    expect(await exportText(page)).toMatch(/\\cspline\{5 5 6 5.6 7 5\}/);
  });
});
