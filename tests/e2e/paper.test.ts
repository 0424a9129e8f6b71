/**
 * A paper's pictures edited in place, in Chromium: open a 200-line LaTeX document with three
 * pictures and the author's own macros, edit the second picture, save; the bytes differ from
 * the original only inside that picture. With the File System Access API (a handle standing in
 * for the file the user picked: Save writes to it), and without it (a file input, a download).
 */
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { readFileSync } from 'node:fs';
import type { BrowserContext, Page } from 'playwright-core';
import { browserAvailable, sharedSite, launch } from './browser.js';
import { exportText, pagePoint } from './page.js';
import { readPictures } from '../../src/tex/index.js';

const run = browserAvailable();
const original = readFileSync(new URL('../tex/fixtures/paper.tex', import.meta.url));
const spans = readPictures(original.toString('latin1'));

/** Whether `after` equals `original` outside `[start, end)` of the original. */
function sameOutside(after: Buffer, start: number, end: number): boolean {
  const tail = original.length - end;
  return (
    after.subarray(0, start).equals(original.subarray(0, start)) &&
    after.subarray(after.length - tail).equals(original.subarray(original.length - tail))
  );
}

/** Drag the second point of the picture's first curve up by one unit, as a user would. */
async function editSecondPicture(page: Page): Promise<void> {
  const p = await page.evaluate(() =>
    (window.pspictures!.editor.figure.items[0] as { points: number[] }).points.slice(),
  );
  const a = await pagePoint(page, p[2], p[3]);
  const b = await pagePoint(page, p[2], p[3] - 1);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 5 });
  await page.mouse.up();
}

describe.skipIf(!run)('a paper edited in place, in Chromium', () => {
  let site: { url: string; close: () => Promise<void> };
  let browser: { context: BrowserContext; close: () => Promise<void> };
  const errors: string[] = [];

  beforeAll(async () => {
    site = await sharedSite();
    browser = await launch();
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('with the File System Access API: Save writes the same file, changed only inside picture 2', async () => {
    const page = await browser.context.newPage();
    page.on('pageerror', (e) => errors.push(e.message));
    // The file the user picks: a handle whose writes the test reads back.
    await page.addInitScript((b64: string) => {
      const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const w = window as unknown as { written: number[][]; showOpenFilePicker: unknown };
      w.written = [];
      w.showOpenFilePicker = async () => [
        {
          name: 'paper.tex',
          getFile: async () => new File([bytes], 'paper.tex', { type: 'text/x-tex' }),
          createWritable: async () => {
            const parts: number[] = [];
            return {
              write: async (d: Uint8Array) => void parts.push(...d),
              close: async () => void w.written.push(parts),
            };
          },
        },
      ];
    }, original.toString('base64'));
    await page.goto(site.url);
    await page.waitForSelector('html[data-ready]');
    await page.getByRole('button', { name: 'Open a document', exact: true }).click();
    const list = page.getByRole('list', { name: 'Pictures of the document' });
    await list.waitFor();
    await expect(list.getByRole('button').count()).resolves.toBe(3);
    for (const [k, p] of spans.entries())
      await expect(list.getByRole('button', { name: `Picture ${k + 1}, line ${p.line}` }).count()).resolves.toBe(1);
    // thumbnails are drawn
    expect(
      await list
        .locator('img')
        .evaluateAll((els) => els.every((e) => (e as HTMLImageElement).src.startsWith('data:image/svg+xml'))),
    ).toBe(true);
    // Save with nothing edited writes nothing
    await page.getByRole('button', { name: 'Save document' }).click();
    await expect.poll(() => page.getByRole('status').first().textContent()).toMatch(/nothing to save/);
    await list.getByRole('button', { name: `Picture 2, line ${spans[1].line}` }).click();
    expect(await exportText(page)).toMatch(/\\cspline\{1 1 2 2\.5 4 2 3\.5 0\.5\}/);
    await editSecondPicture(page);
    const moved = await page.evaluate(() =>
      (window.pspictures!.editor.figure.items[0] as { points: number[] }).points.join(' '),
    );
    expect(moved).not.toBe('1 1 2 2.5 4 2 3.5 0.5');
    expect(await exportText(page)).toContain(`\\cspline{${moved}}`);
    await expect(list.locator('.badge:not([hidden])').count()).resolves.toBe(1);
    await page.getByRole('button', { name: 'Save document' }).click();
    await page.waitForFunction(() => (window as unknown as { written: unknown[] }).written.length === 1);
    const written = Buffer.from(await page.evaluate(() => (window as unknown as { written: number[][] }).written[0]));
    expect(written.equals(original)).toBe(false);
    expect(sameOutside(written, spans[1].start, spans[1].end)).toBe(true);
    const after = readPictures(written.toString('latin1'));
    expect(written.toString('latin1').slice(after[1].start, after[1].end)).toContain(`\\cspline{${moved}}`);
    await expect.poll(() => page.getByRole('status').first().textContent()).toMatch(/Saved paper\.tex \(picture 2\)/);
    expect(errors).toEqual([]);
    await page.close();
  });

  it('without the API: the file comes from a file input and Save downloads it; the macro picture asks first', async () => {
    const page = await browser.context.newPage();
    page.on('pageerror', (e) => errors.push(e.message));
    await page.addInitScript(() => {
      delete (window as unknown as { showOpenFilePicker?: unknown }).showOpenFilePicker;
      delete (Window.prototype as unknown as { showOpenFilePicker?: unknown }).showOpenFilePicker;
    });
    await page.goto(site.url);
    await page.waitForSelector('html[data-ready]');
    const chooser = page.waitForEvent('filechooser');
    await page.getByRole('button', { name: 'Open a document', exact: true }).click();
    await (await chooser).setFiles({ name: 'paper.tex', mimeType: 'text/x-tex', buffer: original });
    const list = page.getByRole('list', { name: 'Pictures of the document' });
    await list.waitFor();
    await expect(list.getByRole('button').count()).resolves.toBe(3);
    await expect(page.getByRole('button', { name: 'Save document' }).textContent()).resolves.toMatch(/download/);
    // the third picture draws through \myaxes: the list says so, and saving it asks first
    await list.getByRole('button', { name: `Picture 3, line ${spans[2].line}` }).click();
    await expect(list.locator('.paper-note:not([hidden])').allTextContents()).resolves.toEqual([
      'drawn through your macros',
    ]);
    await page.keyboard.press('Escape');
    await page.keyboard.press('n');
    await page.keyboard.press('ArrowUp');
    await page.getByRole('button', { name: 'Save document' }).click();
    const ask = page.getByRole('alertdialog');
    await expect(ask.textContent()).resolves.toMatch(
      /written expanded.*Picture 3 .*drawn through \\myaxes; saved expanded/s,
    );
    await ask.getByRole('button', { name: 'Cancel', exact: true }).click();
    await expect.poll(() => page.getByRole('status').first().textContent()).toMatch(/Not saved/);
    // undo the nudge, edit picture 2 instead, and download
    await page.keyboard.press('Control+z');
    await list.getByRole('button', { name: `Picture 2, line ${spans[1].line}` }).click();
    await editSecondPicture(page);
    const download = page.waitForEvent('download');
    await page.getByRole('button', { name: 'Save document' }).click();
    const d = await download;
    expect(d.suggestedFilename()).toBe('paper.tex');
    const bytes = readFileSync((await d.path())!);
    expect(sameOutside(bytes, spans[1].start, spans[1].end)).toBe(true);
    expect(bytes.equals(original)).toBe(false);
    expect(errors).toEqual([]);
    await page.close();
  });
});
