/**
 * The trust work in the single-file editor (dist/pspictures-editor.html from file://, under its
 * hash policy): a share link with raw code stops at the dialog, the shared figure is only shown
 * (Back to my figure, the autosave untouched), the zip bomb is answered with its message, and the
 * Recent figures dialog shows its previews. Nothing here needs a worker or a request: the reading
 * runs in slices on the page itself, so the one inlined script does it all.
 */
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { BrowserContext, Page } from 'playwright-core';
import { browserAvailable, launch, recordCspViolations } from './browser.js';
import { exportText } from './page.js';
import { buildEditorHtml } from '../../scripts/build-editor-html.js';
import { bombLink, linkOf } from '../editor/hostile-links.js';
import { parse } from '../../src/tex/index.js';

const run = browserAvailable();

const RAW = String.raw`\PSunit=1cm \PSpicture{4\PSunit}{3\PSunit}
\PScircle{2 1.5 1}
\PS{(/tmp/pspictures-e2e) (w) file}
\CTX{$x$}{2 0.2}
\endPSpicture`;

const saved = (page: Page) =>
  page.evaluate(() => {
    const s = localStorage.getItem('pspictures.editor.v1');
    return s === null ? null : JSON.stringify(JSON.parse(s).figure);
  });

describe.skipIf(!run)('share links in the single-file editor from file://', () => {
  let dir = '';
  let url = '';
  let browser: { context: BrowserContext; close: () => Promise<void> };
  let page: Page;
  let violations: () => Promise<string[]>;
  const errors: string[] = [];

  beforeAll(async () => {
    dir = mkdtempSync(join(tmpdir(), 'pspictures-single-links-'));
    const file = join(dir, 'pspictures-editor.html');
    await buildEditorHtml(file);
    url = pathToFileURL(file).href;
    browser = await launch();
    page = browser.context.pages()[0] ?? (await browser.context.newPage());
    page.on('pageerror', (e) => errors.push(e.message));
    violations = await recordCspViolations(page);
    await page.goto(url);
    await page.waitForSelector('html[data-ready]', { timeout: 30_000 });
    // the user's own figure, edited and saved
    await page.evaluate(() => window.pspictures!.editor.select({ items: [0], handles: [] }));
    await page.getByRole('img', { name: 'Figure' }).focus();
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('Escape');
    await page.waitForTimeout(700);
  }, 180_000);

  afterAll(async () => {
    await browser?.close();
    rmSync(dir, { recursive: true, force: true });
  });

  it('a link with raw code asks first; opened without it, the shared figure is only shown', async () => {
    const mine = await exportText(page);
    const mineSaved = await saved(page);
    expect(mineSaved).not.toBeNull();
    await page.evaluate((h) => (location.hash = h), linkOf(JSON.stringify(parse(RAW).figures[0])));
    const dialog = page.getByRole('dialog', { name: 'This figure holds raw code' });
    await dialog.waitFor();
    expect(await dialog.getByRole('listitem').allTextContents()).toEqual(['item 2 (\\PS code) uses a string and file']);
    await dialog.getByRole('button', { name: 'Open without it' }).click();
    await page.waitForFunction(() => /Opened the shared figure/.test(window.pspictures!.editor.ui.message));
    expect(await exportText(page)).toMatch(/\\PScircle\{2 1\.5 1\}/);
    expect(await exportText(page)).not.toMatch(/\(w\) file/);
    await page.waitForTimeout(700);
    expect(await saved(page)).toBe(mineSaved);
    await page.getByRole('button', { name: 'Back to my figure' }).click();
    expect(await exportText(page)).toBe(mine);
  });

  it('the zip bomb is answered with its message, the figure as it was', async () => {
    const before = await exportText(page);
    await page.evaluate((h) => (location.hash = h), bombLink());
    await page.waitForFunction(() => /could not be opened/.test(window.pspictures!.editor.ui.message), undefined, {
      timeout: 20_000,
    });
    expect(await page.evaluate(() => window.pspictures!.editor.ui.message)).toMatch(
      /larger than 32 MiB once unpacked.*Your figure is as it was/,
    );
    expect(await exportText(page)).toBe(before);
  });

  it('Recent figures shows its previews; no page error and no policy violation', async () => {
    await page.getByRole('combobox', { name: 'Examples' }).selectOption({ label: 'Closed splines on circles' });
    // the app's own question (not the browser's confirm()) before the figure is replaced
    await page.getByRole('alertdialog').getByRole('button', { name: 'Replace', exact: true }).click();
    await page.waitForFunction(() => /Example: /.test(window.pspictures!.editor.ui.message));
    await page.getByRole('button', { name: 'Recent figures' }).click();
    const preview = page.getByRole('dialog', { name: 'Recent figures' }).locator('img.history-preview').first();
    await preview.waitFor();
    await page.waitForFunction(
      () => (document.querySelector('img.history-preview') as HTMLImageElement).naturalWidth > 0,
    );
    await page.keyboard.press('Escape');
    expect(errors).toEqual([]);
    expect(await violations()).toEqual([]);
  });
});
