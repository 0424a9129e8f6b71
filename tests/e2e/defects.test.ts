/**
 * The six defects of issue 13, each as the user's steps in Chromium: what a new user did with
 * the mouse and keyboard, and what they must see afterwards.
 */
import { describe, it, expect, beforeAll, afterAll, beforeEach } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { browserAvailable, openEditor } from './browser.js';
import { exportText, pagePoint } from './page.js';

const run = browserAvailable();

type Probe = { kind?: string; guides?: number[]; points?: number[]; type: string; style: { fill: unknown } };

describe.skipIf(!run)('issue 13 defects, in Chromium', () => {
  let site: { url: string; close: () => Promise<void> };
  let browser: { context: BrowserContext; close: () => Promise<void> };
  let page: Page;
  let errors: string[] = [];

  const button = (name: string) => page.getByRole('button', { name, exact: true });
  const status = () => page.getByRole('status').first().textContent();
  const items = () => page.evaluate(() => window.pspictures!.editor.figure.items as unknown as Probe[]);
  const click = async (x: number, y: number) => {
    const s = await pagePoint(page, x, y);
    await page.mouse.click(s.x, s.y);
  };
  /** Clicks the points of a curve with the current tool, then Enter ends it. */
  const curve = async (...pts: [number, number][]) => {
    for (const [x, y] of pts) await click(x, y);
    await page.keyboard.press('Enter');
  };
  /** Set-up, not a step under test: an empty figure, the select tool, nothing selected. */
  const fresh = async () => {
    await page.evaluate(() => {
      const ed = window.pspictures!.editor;
      ed.setTool('select');
      ed.replaceFigure({ ...ed.figure, items: [] });
    });
  };

  beforeAll(async () => {
    ({ site, browser, page, errors } = await openEditor());
  }, 120_000);

  beforeEach(async () => {
    await page.keyboard.press('Escape');
    await page.keyboard.press('Escape');
  });

  afterAll(async () => {
    expect(errors).toEqual([]);
    await browser?.close();
    await site?.close();
  });

  it('1: Undo after an import restores the grid step, the view and the status', async () => {
    const before = await page.evaluate(() => {
      const ui = window.pspictures!.editor.ui;
      return { step: ui.grid.step, camera: { ...ui.camera }, tex: '' };
    });
    before.tex = await exportText(page);
    await button('Import').click();
    await page
      .getByRole('textbox', { name: 'TeX source' })
      .fill('\\PSunit=0.2pt\n\\PSpicture{400\\PSunit}{300\\PSunit}\n\\PScircle{200 150 100}\n\\endPSpicture');
    await page.getByRole('button', { name: 'Import picture' }).click();
    const imported = await page.evaluate(() => window.pspictures!.editor.ui.grid.step);
    expect(imported).not.toBe(before.step);
    await expect.poll(status).toMatch(/Imported/);
    await button('Undo').click();
    expect(await exportText(page)).toBe(before.tex);
    const after = await page.evaluate(() => {
      const ui = window.pspictures!.editor.ui;
      return { step: ui.grid.step, camera: { ...ui.camera } };
    });
    expect(after.step).toBe(before.step);
    expect(after.camera).toEqual(before.camera);
    await expect.poll(status).not.toMatch(/Imported/);
    // Redo brings the import back with its own grid.
    await button('Redo').click();
    expect(await page.evaluate(() => window.pspictures!.editor.ui.grid.step)).toBe(imported);
    await button('Undo').click();
    // A label placed now lands where it was clicked, snapped to the old grid, not at (0 0).
    await button('Label').click();
    await click(1.3, 0.55);
    await page.keyboard.press('Escape');
    const its = await items();
    const label = its[its.length - 1] as unknown as { type: string; x: number; y: number };
    expect(label.type).toBe('label');
    expect(Math.abs(label.x - 1.3)).toBeLessThanOrEqual(before.step);
    expect(Math.abs(label.y - 0.55)).toBeLessThanOrEqual(before.step);
  });

  it('2: Directed with nothing selected makes the next spline directed (guides on its end tangents)', async () => {
    await fresh();
    await button('Directed').click();
    await expect.poll(status).toMatch(/New splines will be directed/);
    await button('Spline').click();
    await curve([1, 1], [2, 2], [3, 1]);
    const [sp] = await items();
    expect(sp.kind).toBe('directed');
    expect(sp.guides).toHaveLength(4);
    expect(await exportText(page)).toMatch(/\\dspline\{/);
    await button('Natural').click();
  });

  it('3: finishing a spline leaves the tool ready for a new one; a kind button then sets the next kind', async () => {
    await fresh();
    await button('Spline').click();
    await curve([1, 0.4], [2, 1.6], [3, 0.4]);
    expect(await page.evaluate(() => window.pspictures!.editor.ui.selection.items.length)).toBe(0);
    // Closed now sets the next curve's kind: the finished one stays natural.
    await button('Closed').click();
    expect((await items())[0].kind).toBe('natural');
    // The next clicks start a second curve, they do not extend the first.
    await curve([4, 0.4], [5, 1.6], [6, 0.4]);
    const its = await items();
    expect(its).toHaveLength(2);
    expect(its[0].points).toHaveLength(6);
    expect(its[1].kind).toBe('closed');
    // Extending is explicit: a click on the end point of a curve continues it (the hint says so).
    expect(await page.evaluate(() => window.pspictures!.editor.tool.hint ?? '')).toMatch(/end point .*extend/i);
    await button('Natural').click();
    await click(3, 0.4);
    await click(3.4, 2);
    await page.keyboard.press('Enter');
    const ext = await items();
    expect(ext).toHaveLength(2);
    expect(ext[0].points).toEqual([1, 0.4, 2, 1.6, 3, 0.4, 3.4, 2]);
  });

  it('4: restyling a selected circle leaves the style of new items alone', async () => {
    await fresh();
    await button('Circle').click();
    const c = await pagePoint(page, 2, 2);
    const r = await pagePoint(page, 2.5, 2);
    await page.mouse.move(c.x, c.y);
    await page.mouse.down();
    await page.mouse.move(r.x, r.y, { steps: 4 });
    await page.mouse.up();
    await button('Select').click();
    const r0 = ((await items())[0] as unknown as { r: number }).r;
    await click(2 + r0, 2);
    expect(await page.evaluate(() => window.pspictures!.editor.ui.selection.items)).toEqual([0]);
    await page.getByRole('checkbox', { name: /^Fill/ }).first().check();
    expect((await items())[0].style.fill).not.toBeNull();
    // A new circle is not filled.
    await page.keyboard.press('Escape');
    await button('Circle').click();
    const c2 = await pagePoint(page, 4, 2);
    const r2 = await pagePoint(page, 4.5, 2);
    await page.mouse.move(c2.x, c2.y);
    await page.mouse.down();
    await page.mouse.move(r2.x, r2.y, { steps: 4 });
    await page.mouse.up();
    const its = await items();
    expect(its).toHaveLength(2);
    expect(its[1].style.fill).toBeNull();
    expect(await page.evaluate(() => window.pspictures!.editor.ui.style.fill)).toBeNull();
  });

  it('5: the inspector summary and the status follow the figure', async () => {
    await fresh();
    await button('Closed').click();
    await button('Spline').click();
    await curve([1, 1], [2, 2], [3, 1], [2, 0.5]);
    await button('Natural').click();
    await button('Select').click();
    await click(1, 1);
    const note = page.locator('.insp-note').first();
    await expect(note.textContent()).resolves.toMatch(/Closed, 4 points/);
    // Double-click on the curve inserts a point: the summary counts it.
    await page.keyboard.press('Escape');
    await click(1, 1);
    // the middle of the curve's first Bezier segment: (p0 + 3 c1 + 3 c2 + p1) / 8
    const mid = await page.evaluate(() => {
      const el = window.pspictures!.editor.scene.elements.find((e) => e.type === 'path' && e.role === 'curve');
      const c = el && el.type === 'path' ? el.coords : new Float64Array(8);
      return [(c[0] + 3 * c[2] + 3 * c[4] + c[6]) / 8, (c[1] + 3 * c[3] + 3 * c[5] + c[7]) / 8];
    });
    const m = await pagePoint(page, mid[0], mid[1]);
    await page.mouse.dblclick(m.x, m.y);
    await expect.poll(status).toMatch(/Point inserted/);
    await expect.poll(() => note.textContent()).toMatch(/Closed, 5 points/);
    await expect(page.locator('.points-table .pt-body [role=row]').count()).resolves.toBe(5);
    await page.keyboard.press('Delete');
    await expect.poll(status).not.toMatch(/Point inserted/);
    await button('Undo').click();
    await expect.poll(status).toMatch(/Undo/);
    await button('Redo').click();
    await expect.poll(status).toMatch(/Redo/);
    // An import with a warning and an error reports the error.
    const before = await exportText(page);
    await button('Import').click();
    await page
      .getByRole('textbox', { name: 'TeX source' })
      .fill('\\PSpicture{5\\PSunit}{5\\PSunit}\n\\unknownmacro\n\\PSline{1 2}\n\\endPSpicture');
    await page.getByRole('button', { name: 'Import picture' }).click();
    expect(await exportText(page)).toBe(before);
    await page.getByRole('button', { name: 'Close', exact: true }).click();
    await expect.poll(status).toMatch(/Import failed: line 3/);
  });

  it('6: the canvas shows a focus ring; the keyboard alone selects an item, a point, and places points', async () => {
    await fresh();
    // Tab from the toolbar reaches the canvas, which shows a ring.
    await button('Select').focus();
    const canvas = page.getByRole('img', { name: 'Figure' });
    for (let i = 0; i < 60 && !(await canvas.evaluate((el) => el === document.activeElement)); i++)
      await page.keyboard.press('Tab');
    expect(await canvas.evaluate((el) => el === document.activeElement)).toBe(true);
    const ring = await canvas.evaluate((el) => {
      const s = getComputedStyle(el.closest('.stage') ?? el);
      const c = getComputedStyle(el);
      return { own: c.outlineStyle, ownWidth: c.outlineWidth, stage: s.outlineStyle };
    });
    expect(ring.own === 'none' ? ring.stage : ring.own).not.toBe('none');
    // Place a spline's points by typing their coordinates.
    await page.keyboard.press('s');
    for (const p of ['1 1', '2 2', '3 1']) {
      await page.keyboard.type(p);
      await page.keyboard.press('Enter');
    }
    await page.keyboard.press('Enter');
    const its = await items();
    expect(its).toHaveLength(1);
    expect(its[0].points).toEqual([1, 1, 2, 2, 3, 1]);
    // Select it and its second point with the keyboard, and move the point with an arrow key.
    await page.keyboard.press('v');
    await page.keyboard.press('n');
    expect(await page.evaluate(() => window.pspictures!.editor.ui.selection.items)).toEqual([0]);
    await page.keyboard.press('.');
    await page.keyboard.press('.');
    expect(await page.evaluate(() => window.pspictures!.editor.ui.selection.handles)).toEqual([{ item: 0, h: 1 }]);
    await page.keyboard.press('ArrowUp');
    const step = await page.evaluate(() => window.pspictures!.editor.ui.grid.step);
    expect((await items())[0].points![3]).toBeCloseTo(2 + step, 9);
    // The shortcuts are listed in the ? dialog.
    await page.keyboard.press('?');
    const help = page.getByRole('dialog');
    await expect(help.textContent()).resolves.toMatch(/Next item/);
    await expect(help.textContent()).resolves.toMatch(/Next point of the item/);
    await page.keyboard.press('Escape');
  });
});
