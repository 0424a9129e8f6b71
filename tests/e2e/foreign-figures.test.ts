/**
 * Figures from someone else holding raw code, in Chromium: a share link, pasted TeX and a dropped
 * file with \PS file operators or a label that reads a file are stopped with a dialog listing
 * them before anything changes; the user opens it without them, anyway, or not at all; the
 * inspector marks such an item.
 */
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { browserAvailable, openEditor } from './browser.js';
import { exportText as tex } from './page.js';
import { linkOf } from '../editor/hostile-links.js';
import { parse } from '../../src/tex/index.js';

const run = browserAvailable();

const RAW = String.raw`\PSunit=1cm \PSpicture{4\PSunit}{3\PSunit}
\PScircle{2 1.5 1}
\PS{(/tmp/pspictures-e2e) (w) file}
\CTX{\input /etc/hostname}{2 2.7}
\CTX{$x$}{2 0.2}
\endPSpicture`;

/** Pastes `text` on the page, as Ctrl+V over the figure does. */
async function paste(page: Page, text: string): Promise<void> {
  await page.evaluate((t) => {
    const dt = new DataTransfer();
    dt.setData('text/plain', t);
    document.body.dispatchEvent(new ClipboardEvent('paste', { clipboardData: dt, bubbles: true, cancelable: true }));
  }, text);
}

describe.skipIf(!run)('raw code from someone else in Chromium', () => {
  let site: { url: string; close: () => Promise<void> };
  let browser: { context: BrowserContext; close: () => Promise<void> };
  let page: Page;
  let violations: () => Promise<string[]>;
  let errors: string[] = [];

  beforeAll(async () => {
    ({ site, browser, page, errors, violations } = await openEditor());
    // the user's own figure: an edit, saved
    await page.evaluate(() => window.pspictures!.editor.select({ items: [0], handles: [] }));
    await page.getByRole('img', { name: 'Figure' }).focus();
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('Escape');
    await page.waitForTimeout(700);
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('a share link with raw code: the dialog lists it before anything opens; "without" drops just those items', async () => {
    const before = await tex(page);
    const figure = parse(RAW).figures[0];
    await page.evaluate((h) => (location.hash = h), linkOf(JSON.stringify(figure)));
    const dialog = page.getByRole('dialog', { name: 'This figure holds raw code' });
    await dialog.waitFor();
    const items = await dialog.getByRole('listitem').allTextContents();
    expect(items).toEqual(['item 2 (\\PS code) uses a string and file', 'item 3 (label) uses \\input']);
    expect(await tex(page)).toBe(before); // nothing opened yet
    await dialog.getByRole('button', { name: 'Open without these 2 items' }).click();
    await page.waitForFunction(() => /Opened the shared figure/.test(window.pspictures!.editor.ui.message));
    const opened = await tex(page);
    expect(opened).toMatch(/\\PScircle\{2 1\.5 1\}/);
    expect(opened).toMatch(/\\CTX\{\$x\$\}/);
    expect(opened).not.toMatch(/\(w\) file|\\input \/etc/);
    expect(await page.evaluate(() => window.pspictures!.editor.ui.message)).toBe(
      'Opened the shared figure, without the 2 items of raw code',
    );
    await expect(page.getByRole('button', { name: 'Back to my figure' }).isVisible()).resolves.toBe(true);
  });

  it('"Open anyway" opens it all, and the inspector marks the items that hold raw code', async () => {
    await page.evaluate(() => (location.hash = ''));
    const figure = parse(RAW).figures[0];
    await page.evaluate((h) => (location.hash = h), linkOf(JSON.stringify(figure)));
    const dialog = page.getByRole('dialog', { name: 'This figure holds raw code' });
    await dialog.getByRole('button', { name: 'Open anyway' }).click();
    await page.waitForFunction(() => /Opened the shared figure$/.test(window.pspictures!.editor.ui.message));
    expect(await tex(page)).toMatch(/\\PS\{\(\/tmp\/pspictures-e2e\) \(w\) file\}/);
    await page.evaluate(() => window.pspictures!.editor.select({ items: [2], handles: [] }));
    const note = page.locator('.inspector [role=note]');
    await expect(note.textContent()).resolves.toBe(
      'Raw code: uses \\input. It is copied into your TeX as it is and runs there.',
    );
    await page.evaluate(() => window.pspictures!.editor.select({ items: [3], handles: [] }));
    await page.waitForFunction(
      () =>
        !document.querySelector('.inspector [role=note]') ||
        (document.querySelector('.inspector [role=note]') as HTMLElement).hidden,
    );
    await page.getByRole('button', { name: 'Back to my figure' }).click();
  });

  it('pasted TeX with raw code asks first; Cancel leaves the figure as it was', async () => {
    const before = await tex(page);
    await paste(page, RAW);
    const dialog = page.getByRole('dialog', { name: 'This figure holds raw code' });
    await dialog.waitFor();
    await expect(dialog.textContent()).resolves.toMatch(/The pasted TeX has \\PS PostScript or label TeX/);
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await page.waitForFunction(() => /Paste cancelled/.test(window.pspictures!.editor.ui.message));
    expect(await tex(page)).toBe(before);
    expect(await page.locator('dialog[open]').count()).toBe(0);
  });

  it('a dropped file with raw code asks too; Escape is a cancel', async () => {
    const before = await tex(page);
    await page.evaluate((t) => {
      const dt = new DataTransfer();
      dt.items.add(new File([t], 'figure.tex', { type: 'text/x-tex' }));
      dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, RAW);
    const dialog = page.getByRole('dialog', { name: 'This figure holds raw code' });
    await dialog.waitFor();
    await expect(dialog.textContent()).resolves.toMatch(/The dropped file has/);
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => /Import cancelled/.test(window.pspictures!.editor.ui.message));
    expect(await tex(page)).toBe(before);
  });

  it('dropped text holding a document with raw code: the document question, naming the picture; "Open without it" opens the panel with that picture edited', async () => {
    const doc = `\\documentclass{article}\n\\begin{document}\n${RAW}\n\\end{document}\n`;
    await page.evaluate((t) => {
      const dt = new DataTransfer();
      dt.setData('text/plain', t);
      dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, doc);
    const dialog = page.getByRole('dialog', { name: 'This document holds raw code' });
    await dialog.waitFor();
    await expect(dialog.textContent()).resolves.toMatch(/The dropped file has .*Picture 1, item/s);
    await dialog.getByRole('button', { name: /^Open without/ }).click();
    const list = page.getByRole('list', { name: 'Pictures of the document' });
    await list.waitFor();
    await page.waitForFunction(() => /, without the 2 items of raw code$/.test(window.pspictures!.editor.ui.message));
    expect(await list.locator('.badge:not([hidden])').count()).toBe(1); // marked edited
    expect(await list.locator('.raw-note:not([hidden])').count()).toBe(0);
    expect(await tex(page)).not.toMatch(/\\input \/etc/);
    await page.getByRole('button', { name: 'Close document' }).click();
    await page.keyboard.press('Control+z');
  });

  it('the Import dialog asks too', async () => {
    await page.getByRole('button', { name: 'Import', exact: true }).click();
    const source = page.getByRole('textbox', { name: 'TeX source' });
    await source.fill(RAW);
    await page.getByRole('button', { name: 'Import picture' }).click();
    const ask = page.getByRole('dialog', { name: 'This figure holds raw code' });
    await ask.getByRole('button', { name: 'Open without these 2 items' }).click();
    await page.waitForFunction(() => /^Imported, without the 2 items/.test(window.pspictures!.editor.ui.message));
    expect(await tex(page)).toMatch(/\\PScircle\{2 1\.5 1\}/);
    expect(await tex(page)).not.toMatch(/\\input \/etc/);
    await page.keyboard.press('Control+z');
  });

  it('no page error and no Content-Security-Policy violation', async () => {
    expect(errors).toEqual([]);
    expect(await violations()).toEqual([]);
  });
});
