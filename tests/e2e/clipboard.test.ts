/**
 * The clipboard that speaks TeX, in Chromium, written as the user's steps: two tabs of one
 * browser with clipboard permissions; select a curve in tab A, Ctrl+C, Ctrl+V in tab B: B's
 * TeX holds the same curve's TeX. Pasting `\PScircle{1 1 0.5}` adds one circle that Undo
 * removes; a whole picture asks (insert or replace, both answered); a document opens in the
 * Document panel; TeX with raw code asks about it first; bad TeX is said with its line.
 */
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { browserAvailable, sharedSite, launch, recordCspViolations } from './browser.js';
import { exportText, pagePoint } from './page.js';

const run = browserAvailable();

const PICTURE = String.raw`{\PSunit=1bp\PSpicture{20bp}{20bp}
\PScircle{5 5 2}
\PSline{0 0 3 3}
\endPSpicture}`;

const DOCUMENT = String.raw`\documentclass{article}
\usepackage{pspictures}
\begin{document}
First: {\PSunit=1cm\PSpicture{3\PSunit}{2\PSunit}\PScircle{1 1 0.5}\endPSpicture}
Second: {\PSunit=1cm\PSpicture{3\PSunit}{2\PSunit}\PSline{0 0 2 1}\endPSpicture}
\end{document}
`;

/** The spline commands of a TeX text (a point list may span lines). */
const splines = (tex: string) => tex.match(/\\spline\{[^}]*\}/g) ?? [];

const itemCount = (page: Page) => page.evaluate(() => window.pspictures!.editor.figure.items.length);
const message = (page: Page) => page.evaluate(() => window.pspictures!.editor.ui.message);
/** The clipboard's text, as the page reads it. */
const clipboardText = (page: Page) => page.evaluate(() => navigator.clipboard.readText());
/**
 * Empties the clipboard, so that what a test reads from it afterwards was written by the step it
 * tests. (Playwright's waitForFunction does not await a promise, so a wait on the clipboard's
 * content would pass at once: the tests wait for the editor's message instead.)
 */
const clearClipboard = (page: Page) => page.evaluate(() => navigator.clipboard.writeText(''));

describe.skipIf(!run)('the clipboard that speaks TeX, in Chromium', () => {
  let site: { url: string; close: () => Promise<void> };
  let browser: { context: BrowserContext; close: () => Promise<void> };
  let a: Page;
  let b: Page;
  const errors: string[] = [];
  const violations: (() => Promise<string[]>)[] = [];

  /** A tab of the editor, ready. */
  async function tab(page: Page): Promise<Page> {
    page.on('pageerror', (e) => errors.push(e.message));
    violations.push(await recordCspViolations(page));
    await page.goto(site.url);
    await page.waitForSelector('html[data-ready]');
    return page;
  }

  /** Puts text on the clipboard (as another program would) and presses Ctrl+V over the figure. */
  async function pasteInto(page: Page, text: string): Promise<void> {
    await page.bringToFront();
    await page.evaluate((t) => navigator.clipboard.writeText(t), text);
    await page.getByRole('img', { name: 'Figure' }).focus();
    await page.keyboard.press('Control+v');
  }

  beforeAll(async () => {
    site = await sharedSite();
    browser = await launch();
    await browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(site.url).origin });
    a = await tab(browser.context.pages()[0] ?? (await browser.context.newPage()));
    b = await tab(await browser.context.newPage());
    // tab B starts from a new, empty figure
    await b.getByRole('button', { name: 'New', exact: true }).click();
    await b.getByRole('alertdialog').getByRole('button', { name: 'Discard', exact: true }).click();
    await b.waitForFunction(() => window.pspictures!.editor.figure.items.length === 0);
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('copy a curve in tab A (click it, Ctrl+C), paste it in tab B (Ctrl+V): B\u2019s TeX holds the same curve\u2019s TeX', async () => {
    await a.bringToFront();
    // click the sine curve between two of its points
    const p = await a.evaluate(() =>
      (window.pspictures!.editor.figure.items[2] as { points: number[] }).points.slice(),
    );
    const at = await pagePoint(a, p[8], p[9]);
    await a.mouse.click(at.x, at.y);
    await a.waitForFunction(() => window.pspictures!.editor.ui.selection.items.join() === '2');
    await clearClipboard(a);
    await a.keyboard.press('Control+c');
    // said once the clipboard holds the TeX, and the same as SVG for other programs (the page's
    // clipboard code is a chunk loaded on the first copy)
    await a.waitForFunction(() => /^Copied 1 item as PSpicture TeX/.test(window.pspictures!.editor.ui.message));
    expect(await clipboardText(a)).toMatch(/\\spline\{/);
    const kinds = await a.evaluate(async () => (await navigator.clipboard.read()).flatMap((i) => [...i.types]));
    expect(kinds).toEqual(expect.arrayContaining(['text/plain', 'image/svg+xml']));
    const copied = await clipboardText(a);
    const curve = splines(await exportText(a));
    expect(curve).toHaveLength(1);
    expect(splines(copied)).toEqual(curve);

    await b.bringToFront();
    await b.getByRole('img', { name: 'Figure' }).focus();
    await b.keyboard.press('Control+v');
    await b.waitForFunction(() => window.pspictures!.editor.figure.items.length === 1);
    expect(splines(await exportText(b))).toEqual(curve);
    // with the marks it was drawn with
    expect(await exportText(b)).toMatch(/\\putPSmarks\n\\spline\{/);
    expect(await message(b)).toBe('Pasted 1 item');
  });

  it('paste \\PScircle{1 1 0.5}: one circle more, selected; Undo removes it', async () => {
    const n = await itemCount(b);
    const before = await exportText(b);
    await pasteInto(b, String.raw`\PScircle{1 1 0.5}`);
    await b.waitForFunction((k) => window.pspictures!.editor.figure.items.length === k + 1, n);
    expect(await exportText(b)).toContain('\\PScircle{1 1 0.5}');
    expect(await b.evaluate(() => window.pspictures!.editor.ui.selection.items)).toEqual([n]);
    await b.keyboard.press('Control+z');
    await b.waitForFunction((k) => window.pspictures!.editor.figure.items.length === k, n);
    expect(await exportText(b)).toBe(before);
  });

  it('a whole picture asks: Insert into this figure adds its items, Replace the figure replaces it; Undo takes each back', async () => {
    const n = await itemCount(b);
    const before = await exportText(b);
    await pasteInto(b, PICTURE);
    const ask = b.getByRole('alertdialog', { name: 'Paste a whole picture' });
    await ask.waitFor();
    expect(await ask.textContent()).toMatch(/whole picture \(2 items\)/);
    await ask.getByRole('button', { name: 'Insert into this figure', exact: true }).click();
    await b.waitForFunction((k) => window.pspictures!.editor.figure.items.length === k + 2, n);
    expect(await exportText(b)).toMatch(/\\PSunit=1truecm/); // this figure's unit stays
    await b.keyboard.press('Control+z');
    expect(await exportText(b)).toBe(before);

    await pasteInto(b, PICTURE);
    await ask.getByRole('button', { name: 'Replace the figure', exact: true }).click();
    await b.waitForFunction(() => /replaces the figure/.test(window.pspictures!.editor.ui.message));
    expect(await exportText(b)).toMatch(
      /\\PSunit=1bp\n\\PSpicture\{20bp\}\{20bp\}\n\\PScircle\{5 5 2\}\n\\PSline\{0 0 3 3\}/,
    );
    await b.keyboard.press('Control+z');
    expect(await exportText(b)).toBe(before);

    // Cancel (Escape) leaves it as it was
    await pasteInto(b, PICTURE);
    await ask.waitFor();
    await b.keyboard.press('Escape');
    await b.waitForFunction(() => /^Paste cancelled/.test(window.pspictures!.editor.ui.message));
    expect(await exportText(b)).toBe(before);
  });

  it('a pasted document opens in the Document panel, which lists its pictures', async () => {
    const before = await exportText(b);
    await pasteInto(b, DOCUMENT);
    const list = b.getByRole('list', { name: 'Pictures of the document' });
    await list.waitFor();
    expect(await list.getByRole('listitem').count()).toBe(2);
    expect(await b.getByRole('button', { name: 'Save document' }).textContent()).toBe('Save (download)');
    // its first picture is in the editor; closing the panel and undoing brings the figure back
    await b.getByRole('button', { name: 'Close document' }).click();
    await b.keyboard.press('Control+z');
    expect(await exportText(b)).toBe(before);
  });

  it('a pasted document with raw code asks first, naming the picture; Cancel opens nothing, "Open anyway" marks the picture', async () => {
    const before = await exportText(b);
    const raw = DOCUMENT.replace('\\PSline{0 0 2 1}', '\\PSline{0 0 2 1}\\PS{(/tmp/pspictures-e2e) (w) file}');
    await pasteInto(b, raw);
    const dialog = b.getByRole('dialog', { name: 'This document holds raw code' });
    await dialog.waitFor();
    expect(await dialog.getByRole('listitem').allTextContents()).toEqual([
      'Picture 2, item 2 (\\PS code) uses a string and file',
    ]);
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await b.waitForFunction(() => /not opened: the figure is as it was/.test(window.pspictures!.editor.ui.message));
    expect(await b.getByRole('list', { name: 'Pictures of the document' }).count()).toBe(0);
    expect(await exportText(b)).toBe(before);

    await pasteInto(b, raw);
    await dialog.waitFor();
    await dialog.getByRole('button', { name: 'Open anyway' }).click();
    const list = b.getByRole('list', { name: 'Pictures of the document' });
    await list.waitFor();
    expect(await list.locator('.raw-note:not([hidden])').count()).toBe(1);
    expect(await list.getByRole('listitem').nth(1).textContent()).toContain('holds raw code');
    await b.getByRole('button', { name: 'Close document' }).click();
    await b.keyboard.press('Control+z');
    expect(await exportText(b)).toBe(before);
  });

  it('pasted TeX with raw code asks about it first; "Open without it" pastes the rest', async () => {
    const n = await itemCount(b);
    await pasteInto(b, '\\PScircle{2 2 1}\n\\PS{(/tmp/pspictures-e2e) (w) file}');
    const dialog = b.getByRole('dialog', { name: 'This figure holds raw code' });
    await dialog.waitFor();
    expect(await dialog.textContent()).toMatch(/The pasted TeX has \\PS PostScript/);
    await dialog.getByRole('button', { name: 'Open without it' }).click();
    await b.waitForFunction(() =>
      /^Pasted 1 item, without the item of raw code/.test(window.pspictures!.editor.ui.message),
    );
    expect(await itemCount(b)).toBe(n + 1);
    expect(await exportText(b)).not.toContain('file');
    await b.keyboard.press('Control+z');
  });

  it('bad TeX is said with its line; the figure is as it was', async () => {
    const before = await exportText(b);
    await pasteInto(b, '\\PScircle{1 1 0.5}\n\\PSline{0 0 1 1\n');
    await b.waitForFunction(() => /^Paste failed: line 2: /.test(window.pspictures!.editor.ui.message));
    // the status line shows it on its next frame
    await expect.poll(() => b.getByRole('status').first().textContent()).toMatch(/Paste failed: line 2/);
    expect(await exportText(b)).toBe(before);
  });

  it('Ctrl+X cuts the selection, Ctrl+V puts it back, and ? lists Copy, Cut and Paste', async () => {
    await b.bringToFront();
    const before = await exportText(b);
    const n = await itemCount(b);
    await b.getByRole('img', { name: 'Figure' }).focus();
    await b.keyboard.press('n'); // select the first item from the keyboard
    await clearClipboard(b);
    await b.keyboard.press('Control+x');
    await b.waitForFunction((k) => window.pspictures!.editor.figure.items.length === k - 1, n);
    expect(await message(b)).toMatch(/^Cut 1 item/);
    expect(await clipboardText(b)).toMatch(/\\spline\{/);
    await b.keyboard.press('Control+v');
    await b.waitForFunction((k) => window.pspictures!.editor.figure.items.length === k, n);
    expect(splines(await exportText(b))).toEqual(splines(before));
    await b.keyboard.press('?');
    const help = b.getByRole('dialog', { name: 'Keyboard shortcuts' });
    await help.waitFor();
    const text = await help.textContent();
    for (const label of ['Copy as TeX', 'Cut', 'Paste TeX']) expect(text).toContain(label);
    await help.getByRole('button', { name: 'Close' }).click();
  });

  it('no page error and no Content-Security-Policy violation in either tab', async () => {
    expect(errors).toEqual([]);
    for (const v of violations) expect(await v()).toEqual([]);
  });
});
