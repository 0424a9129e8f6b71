/**
 * The editor in real Chromium: the built site from a static server, driven with the mouse and
 * keyboard through the controls' accessible names.
 */
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { readFileSync } from 'node:fs';
import type { BrowserContext, Page } from 'playwright-core';
import { browserAvailable, launch, openEditor, sharedSite } from './browser.js';
import { darkestNear, decodePng, lumaAt } from './png.js';
import { exportText, pagePoint, pinchApart } from './page.js';

const run = browserAvailable();
const circles = readFileSync(new URL('../../public/examples/circles.tex', import.meta.url), 'utf8');

async function splinePoints(page: Page, item = 2): Promise<number[]> {
  return page.evaluate((i) => (window.pspictures!.editor.figure.items[i] as { points: number[] }).points.slice(), item);
}

describe.skipIf(!run)('editor in Chromium', () => {
  let site: { url: string; close: () => Promise<void> };
  let browser: { context: BrowserContext; close: () => Promise<void> };
  let page: Page;
  let errors: string[] = [];

  beforeAll(async () => {
    ({ site, browser, page, errors } = await openEditor({ clipboard: true }));
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('loads with the sine example, its curve painted where it must be', async () => {
    await expect(page.getByRole('img', { name: 'Figure' }).isVisible()).resolves.toBe(true);
    const tex = await exportText(page);
    expect(tex).toMatch(/\\PSpicture\{7\.2\\PSunit\}\{2\.4\\PSunit\}/);
    expect(tex).toMatch(/\\spline\{0 0 0\.6981 0\.6428/);
    expect(await page.getByRole('button', { name: 'Natural', exact: true }).getAttribute('aria-pressed')).toBe('true');
    for (const name of ['Undo', 'Redo', 'Copy', 'Download', 'Import']) {
      expect(await page.getByRole('button', { name, exact: true }).count(), name).toBe(1);
    }
    for (const name of ['PSpicture TeX', 'PostScript', 'EPS', 'SVG', 'TikZ']) {
      expect(await page.getByRole('tab', { name, exact: true }).count(), name).toBe(1);
    }
    // PostScript, EPS and TikZ come in a chunk fetched after the first paint: their tabs show them
    const starts: [string, RegExp][] = [
      ['EPS', /^%!PS-Adobe-3\.0 EPSF-3\.0/],
      ['TikZ', /\\begin\{tikzpicture\}/],
      ['PostScript', /curveto/],
      ['SVG', /<svg /],
    ];
    for (const [name, re] of starts) {
      await page.getByRole('tab', { name, exact: true }).click();
      expect(await exportText(page), name).toMatch(re);
    }
    await page.getByRole('tab', { name: 'PSpicture TeX', exact: true }).click();
    // The curve passes through its points: dark pixels there; the paper between is white.
    const img = decodePng(await page.screenshot());
    const p = await splinePoints(page);
    for (let k = 0; k < p.length; k += 2) {
      const s = await pagePoint(page, p[k], p[k + 1]);
      expect(darkestNear(img, s.x, s.y, 2), `point ${k / 2}`).toBeLessThan(90);
    }
    // Between the curve's peak and the picture's top edge there is only paper.
    const blank = await pagePoint(page, 1.0, 1.15);
    expect(lumaAt(img, blank.x, blank.y)).toBeGreaterThan(200);
    expect(errors).toEqual([]);
  });

  it('dragging a point changes the PSpicture TeX, and Undo takes it back', async () => {
    const before = await splinePoints(page);
    const a = await pagePoint(page, before[6], before[7]);
    const b = await pagePoint(page, before[6] + 0.4, before[7] - 0.6);
    await page.mouse.move(a.x, a.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(a.x + ((b.x - a.x) * i) / 8, a.y + ((b.y - a.y) * i) / 8);
    await page.mouse.up();
    const after = await splinePoints(page);
    expect(after[6]).toBeCloseTo(before[6] + 0.4, 0);
    const tex = await exportText(page);
    expect(tex).toContain(`${after[6]} ${after[7]}`);
    expect(tex).not.toContain(`${before[6]} ${before[7]}`);
    // The curve now passes through the new point on screen (handles hidden: nothing selected).
    await page.keyboard.press('Escape');
    await page.waitForTimeout(50);
    const img = decodePng(await page.screenshot());
    const s = await pagePoint(page, after[6], after[7]);
    expect(darkestNear(img, s.x, s.y, 2)).toBeLessThan(90);
    await page.getByRole('button', { name: 'Undo', exact: true }).click();
    expect(await splinePoints(page)).toEqual(before);
    expect(await exportText(page)).toContain(`${before[6]} ${before[7]}`);
  });

  it('Closed switches the selected curve to \\cspline; Undo returns to \\spline', async () => {
    const p = await splinePoints(page);
    const s = await pagePoint(page, p[2], p[3]);
    await page.mouse.click(s.x, s.y);
    await page.getByRole('button', { name: 'Closed', exact: true }).click();
    await page.waitForFunction(
      () => document.querySelector('button[aria-label=Closed]')?.getAttribute('aria-pressed') === 'true',
    );
    expect(await exportText(page)).toMatch(/\\cspline\{/);
    await page.getByRole('button', { name: 'Undo', exact: true }).click();
    const tex = await exportText(page);
    expect(tex).toMatch(/\\spline\{/);
    expect(tex).not.toMatch(/\\cspline/);
    await page.getByRole('button', { name: 'Redo', exact: true }).click();
    expect(await exportText(page)).toMatch(/\\cspline\{/);
    await page.keyboard.press('Control+z');
    expect(await exportText(page)).not.toMatch(/\\cspline/);
  });

  it('adds points with the spline tool and deletes one with Delete', async () => {
    await page.keyboard.press('Escape'); // with a spline selected the tool would extend it
    await page.getByRole('button', { name: 'Spline', exact: true }).click();
    for (const [x, y] of [
      [1, -0.8],
      [2, -0.2],
      [3, -0.8],
      [4, 1],
    ]) {
      const s = await pagePoint(page, x, y);
      await page.mouse.click(s.x, s.y);
    }
    await page.keyboard.press('Enter');
    let tex = await exportText(page);
    expect(tex.match(/\\spline\{/g)).toHaveLength(2);
    expect(tex).toContain('1 -0.8 2 -0.2 3 -0.8 4 1');
    await page.keyboard.press('v');
    const s = await pagePoint(page, 2, -0.2);
    await page.mouse.click(s.x, s.y);
    await page.keyboard.press('Delete');
    tex = await exportText(page);
    expect(tex).toContain('1 -0.8 3 -0.8 4 1');
    // Double-click on the sine curve inserts a point.
    const n = (await splinePoints(page)).length;
    const q = await splinePoints(page);
    const mid = await pagePoint(page, (q[8] + q[10]) / 2, (q[9] + q[11]) / 2);
    // Aim at the curve itself: its midpoint between two points on screen may be off by a few px,
    // so find the darkest pixel nearby first.
    const img = decodePng(await page.screenshot());
    let best = { x: mid.x, y: mid.y, l: 255 };
    for (let dy = -8; dy <= 8; dy++) {
      const l = lumaAt(img, mid.x, mid.y + dy);
      if (l < best.l) best = { x: mid.x, y: mid.y + dy, l };
    }
    await page.mouse.dblclick(best.x, best.y);
    expect((await splinePoints(page)).length).toBe(n + 2);
  });

  it('imports a manual example pasted into the Import dialog; a bad one shows line numbers', async () => {
    await page.getByRole('button', { name: 'Import', exact: true }).click();
    const source = page.getByRole('textbox', { name: 'TeX source' });
    await source.fill('\\PSpicture{5\\PSunit}{5\\PSunit}\n\\PSline{1 2}\n\\endPSpicture');
    const before = await exportText(page);
    await page.getByRole('button', { name: 'Import picture' }).click();
    await expect(page.locator('.diagnostics li.error').first().textContent()).resolves.toMatch(/Line 2/);
    expect(await exportText(page)).toBe(before);
    await source.fill(circles);
    await page.getByRole('button', { name: 'Import picture' }).click();
    const tex = await exportText(page);
    expect(tex.match(/\\cspline\{/g)).toHaveLength(2);
    expect(await page.locator('dialog[open]').count()).toBe(0);
  });

  it('TeX with two pictures: the dialog stays open to pick the second one, also when reopened', async () => {
    const before = await exportText(page);
    await page.getByRole('button', { name: 'Import', exact: true }).click();
    const two =
      '\\PSunit=1cm\n\\PSpicture{4\\PSunit}{2\\PSunit}\n\\spline{0 0 1 1 2 0}\n\\endPSpicture\n' +
      '\\PSpicture{3\\PSunit}{3\\PSunit}\n\\PScircle{1 1 1}\n\\endPSpicture\n';
    await page.getByRole('textbox', { name: 'TeX source' }).fill(two);
    await page.getByRole('button', { name: 'Import picture' }).click();
    expect(await exportText(page)).toMatch(/\\spline\{0 0 1 1 2 0\}/);
    const pick = page.getByRole('combobox', { name: 'Picture' });
    await expect(pick.isVisible()).resolves.toBe(true);
    await page.getByRole('button', { name: 'Close', exact: true }).click();
    await page.getByRole('button', { name: 'Import', exact: true }).click();
    await pick.selectOption('1');
    await page.getByRole('button', { name: 'Import picture' }).click();
    expect(await exportText(page)).toMatch(/\\PScircle\{1 1 1\}/);
    await page.getByRole('button', { name: 'Close', exact: true }).click();
    await page.waitForFunction(
      () => !document.querySelector('dialog[open]') && !document.activeElement?.closest('dialog'),
    );
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    expect(await exportText(page)).toBe(before);
  });

  it('the Examples menu loads an example (its TeX fetched from the site)', async () => {
    const before = await exportText(page);
    await page.getByRole('combobox', { name: 'Examples' }).selectOption({ label: 'Cosine, natural and directed' });
    await page.getByRole('alertdialog').getByRole('button', { name: 'Replace', exact: true }).click();
    await page.waitForFunction(() => /Example: /.test(window.pspictures!.editor.ui.message));
    expect(await exportText(page)).toMatch(/\\dspline\{/);
    await page.keyboard.press('Control+z');
    expect(await exportText(page)).toBe(before);
  });

  it('TeX pasted into the export panel asks, and replaces the figure', async () => {
    const square = readFileSync(new URL('../../public/examples/square.tex', import.meta.url), 'utf8');
    await page.getByRole('textbox', { name: 'Export', exact: true }).focus();
    await page.evaluate((text) => {
      const dt = new DataTransfer();
      dt.setData('text/plain', text);
      document.activeElement!.dispatchEvent(
        new ClipboardEvent('paste', { clipboardData: dt, bubbles: true, cancelable: true }),
      );
    }, square);
    // a whole picture asks whether to insert its items or replace the figure
    await page
      .getByRole('alertdialog', { name: 'Paste a whole picture' })
      .getByRole('button', { name: 'Replace the figure' })
      .click();
    expect(await exportText(page)).toMatch(/\\PScline\{0 0 4 0 4\.5 4 0\.5 4\}/);
    await page.getByRole('button', { name: 'Undo', exact: true }).click();
    expect((await exportText(page)).match(/\\cspline\{/g)).toHaveLength(2);
  });

  it('copies the export text to the clipboard', async () => {
    await page.getByRole('tab', { name: 'SVG', exact: true }).click();
    await page.waitForFunction(() => document.querySelector('[role=tab][aria-selected=true]')?.textContent === 'SVG');
    const svg = await exportText(page);
    expect(svg).toMatch(/<svg/);
    await page.getByRole('button', { name: 'Copy', exact: true }).click();
    await page.waitForTimeout(100);
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(svg);
    await page.getByRole('tab', { name: 'PSpicture TeX', exact: true }).click();
  });

  it('reload restores the work', async () => {
    const tex = await exportText(page);
    await page.waitForTimeout(600); // autosave runs when the edits pause
    await page.reload();
    await page.waitForSelector('html[data-ready]');
    expect(await exportText(page)).toBe(tex);
    expect(tex.match(/\\cspline\{/g)).toHaveLength(2);
  });

  it('a share link opens the same figure in a fresh page', async () => {
    await page.getByRole('button', { name: 'Share link' }).click();
    await page.waitForFunction(() => location.hash.length > 3);
    const url = page.url();
    const tex = await exportText(page);
    const other = await browser.context.newPage();
    await other.evaluate(() => localStorage.clear()).catch(() => undefined);
    await other.goto(url);
    await other.waitForSelector('html[data-ready]');
    await other.waitForTimeout(300);
    expect(await exportText(other)).toBe(tex);
    await other.close();
  });

  it('after Share, further edits survive a reload (the stale link leaves the address bar)', async () => {
    await page.getByRole('button', { name: 'Share link' }).click();
    await page.waitForFunction(() => location.hash.length > 3);
    await page.evaluate(() => window.pspictures!.editor.select({ items: [0], handles: [] }));
    await page.getByRole('img', { name: 'Figure' }).focus();
    await page.keyboard.press('ArrowRight');
    const edited = await exportText(page);
    await page.waitForTimeout(600); // autosave
    await page.reload();
    await page.waitForSelector('html[data-ready]');
    await page.waitForTimeout(300); // a share link in the hash would be opened by now
    expect(await exportText(page)).toBe(edited);
    expect(new URL(page.url()).hash).toBe('');
  });

  it('New asks first, and shows the empty state', async () => {
    await page.getByRole('button', { name: 'New', exact: true }).click();
    // the app's own dialog, focused on its answer: Escape would keep the figure
    const ask = page.getByRole('alertdialog');
    await expect(ask.textContent()).resolves.toMatch(/Discard the current figure/);
    await expect(
      ask.getByRole('button', { name: 'Discard', exact: true }).evaluate((b) => b === document.activeElement),
    ).resolves.toBe(true);
    await page.keyboard.press('Escape');
    expect(await page.getByRole('alertdialog').count()).toBe(0);
    expect((await exportText(page)).match(/\\cspline\{/g)).toHaveLength(2);
    await page.getByRole('button', { name: 'New', exact: true }).click();
    await page.getByRole('alertdialog').getByRole('button', { name: 'Discard', exact: true }).click();
    await page.waitForFunction(() => !(document.querySelector('.canvas-empty') as HTMLElement).hidden);
    await expect(page.getByText('An empty picture').isVisible()).resolves.toBe(true);
    await page.keyboard.press('Control+z');
    expect((await exportText(page)).match(/\\cspline\{/g)).toHaveLength(2);
  });

  it("a number emptied or out of range in the points table reverts; Enter in a label's TeX gives the keys back", async () => {
    const item = await page.evaluate(() => {
      const ed = window.pspictures!.editor;
      const i = ed.figure.items.findIndex((it) => it.type === 'spline');
      ed.select({ items: [i], handles: [] });
      return i;
    });
    const before = await splinePoints(page, item);
    const cell = page.getByRole('spinbutton', { name: 'Point 2 x' });
    await cell.fill('');
    await cell.press('Tab');
    expect(await cell.inputValue()).toBe(String(before[2]));
    await cell.fill('1e9');
    await cell.press('Enter');
    expect(await cell.inputValue()).toBe(String(before[2]));
    expect(await page.evaluate(() => window.pspictures!.editor.ui.message)).toMatch(/^Not applied: .*32767/);
    expect(await splinePoints(page, item)).toEqual(before);
    const digits = page.getByRole('spinbutton', { name: 'Digits' });
    await digits.fill('12'); // more than the 10 the exporters take
    await digits.press('Enter');
    await expect(digits.inputValue()).resolves.toBe('5');

    await page.keyboard.press('Escape');
    await page.keyboard.press('t');
    const p = await pagePoint(page, 0.5, 0.5);
    await page.mouse.click(p.x, p.y);
    const tex = page.getByRole('textbox', { name: 'TeX', exact: true });
    await tex.waitFor();
    await page.keyboard.type('$y$');
    await page.keyboard.press('Enter');
    await page.keyboard.press('v'); // a shortcut again, not a letter of the label
    expect(await page.evaluate(() => window.pspictures!.editor.ui.tool)).toBe('select');
    expect(await exportText(page)).toMatch(/\\CTX\{\$y\$\}/);
    // TeX the package cannot take stays in the field, marked, for the user to put right
    await tex.fill('$\\frac{1$');
    await page.keyboard.press('Enter');
    expect(await page.evaluate(() => window.pspictures!.editor.ui.message)).toMatch(/^Not applied: .*braces/);
    await expect(tex.inputValue()).resolves.toBe('$\\frac{1$');
    await expect(tex.getAttribute('aria-invalid')).resolves.toBe('true');
    await page.keyboard.type('}');
    await page.keyboard.press('Enter');
    await expect(tex.getAttribute('aria-invalid')).resolves.toBe('false');
    expect(await exportText(page)).toMatch(/\\CTX\{\$\\frac\{1\$\}\}/);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
  });

  it('fits an 800 px wide window: nothing sticks out sideways (the export tabs included)', async () => {
    await page.setViewportSize({ width: 800, height: 700 });
    try {
      const sticking = () =>
        [...document.querySelectorAll('body *')]
          .filter((el) => el.getBoundingClientRect().right > innerWidth + 0.5)
          .map((el) => `${el.tagName}.${el.className}`);
      // the canvases follow the new size a frame or two later (ResizeObserver)
      await page
        .waitForFunction(`innerWidth === 800 && (${sticking})().length === 0`, undefined, { timeout: 2000 })
        .catch(() => undefined);
      const out = await page.evaluate(sticking);
      expect(out).toEqual([]);
      await expect(page.getByRole('tab', { name: 'TikZ' }).isVisible()).resolves.toBe(true);
    } finally {
      await page.setViewportSize({ width: 1280, height: 800 });
    }
  });

  it('keyboard only: Space presses a toolbar button or a checkbox reached with Tab (it pans only over the figure)', async () => {
    const item = await page.evaluate(() => {
      const ed = window.pspictures!.editor;
      const i = ed.figure.items.findIndex((it) => it.type === 'spline');
      ed.setFigure({
        ...ed.figure,
        items: ed.figure.items.map((it, k) => (k === i ? { ...it, kind: 'natural' } : it)) as never,
      });
      ed.select({ items: [i], handles: [] });
      return i;
    });
    await page.getByRole('button', { name: 'Natural', exact: true }).focus();
    await page.keyboard.press('Tab');
    await page.keyboard.press(' ');
    expect(await page.evaluate((i) => (window.pspictures!.editor.figure.items[i] as { kind: string }).kind, item)).toBe(
      'closed',
    );
    expect(await page.evaluate(() => window.pspictures!.editor.ui.spaceDown)).toBe(false);
    await page.keyboard.press('Escape');
    const snap = page.getByRole('checkbox', { name: 'Snap to grid (Alt bypasses)' });
    await snap.waitFor();
    const was = await snap.isChecked();
    await page.getByRole('spinbutton', { name: 'Step', exact: true }).focus();
    await page.keyboard.press('Tab');
    await page.keyboard.press(' ');
    await expect(snap.isChecked()).resolves.toBe(!was);
    await page.keyboard.press(' ');
    await expect(snap.isChecked()).resolves.toBe(was);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
  });
});

describe.skipIf(!run)('editor in Chromium, touch and pen', () => {
  it('a tap selects a point, a pen drags it, two fingers pinch-zoom', async () => {
    const site = await sharedSite();
    const b = await launch({ hasTouch: true });
    try {
      const page = b.context.pages()[0] ?? (await b.context.newPage());
      await page.goto(site.url);
      await page.waitForSelector('html[data-ready]');
      const p = await splinePoints(page);
      const s = await pagePoint(page, p[4], p[5]);
      await page.touchscreen.tap(s.x, s.y);
      await page.waitForFunction(() => window.pspictures!.editor.ui.selection.handles.length === 1);
      // A pen drag, as the browser delivers it: Pointer Events with pointerType "pen".
      const t = await pagePoint(page, p[4] + 0.4, p[5] - 0.4);
      await page.evaluate(
        ([a, b]) => {
          const el = window.pspictures!.view.overlayCanvas;
          const ev = (type: string, x: number, y: number) =>
            el.dispatchEvent(
              new PointerEvent(type, {
                pointerId: 7,
                pointerType: 'pen',
                clientX: x,
                clientY: y,
                button: 0,
                buttons: 1,
                bubbles: true,
                isPrimary: true,
              }),
            );
          ev('pointerdown', a.x, a.y);
          for (let i = 1; i <= 5; i++) ev('pointermove', a.x + ((b.x - a.x) * i) / 5, a.y + ((b.y - a.y) * i) / 5);
          ev('pointerup', b.x, b.y);
        },
        [s, t] as const,
      );
      const q = await splinePoints(page);
      expect(Math.abs(q[4] - (p[4] + 0.4))).toBeLessThan(0.11); // on the 0.2 grid
      expect(await page.evaluate(() => window.pspictures!.editor.store.undoDepth)).toBe(1);
      // Two touch pointers moving apart zoom in about their midpoint.
      const z0 = await page.evaluate(() => window.pspictures!.editor.ui.camera.zoom);
      await pinchApart(page);
      const z1 = await page.evaluate(() => window.pspictures!.editor.ui.camera.zoom);
      expect(z1 / z0).toBeCloseTo(2, 1);
      expect(await page.evaluate(() => window.pspictures!.editor.store.undoDepth)).toBe(1);
    } finally {
      await b.close();
      await site.close();
    }
  });
});

describe.skipIf(!run)('editor in Chromium, dark mode', () => {
  it('darkens the chrome and keeps the paper white', async () => {
    const site = await sharedSite();
    const b = await launch({ colorScheme: 'dark' });
    try {
      const page = b.context.pages()[0] ?? (await b.context.newPage());
      await page.goto(site.url);
      await page.waitForSelector('html[data-ready]');
      await page.waitForTimeout(200);
      const img = decodePng(await page.screenshot());
      const paper = await pagePoint(page, 1.0, 1.15);
      expect(lumaAt(img, paper.x, paper.y)).toBeGreaterThan(200);
      const side = await page.locator('aside.side').boundingBox();
      expect(lumaAt(img, side!.x + 5, side!.y + side!.height - 5)).toBeLessThan(80);
    } finally {
      await b.close();
      await site.close();
    }
  });
});
