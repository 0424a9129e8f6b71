/**
 * A figure from someone else never costs the user their own, in Chromium: the user's story with
 * share links and the autosave (open a link in the tab by its `#`, reload, go back, edit the
 * shared figure, open the older figure from the history), then the hostile links (a million
 * points, ten million, a zip bomb) and a large allowed one that can be cancelled. Every case
 * ends with the user's figure intact at the base address.
 */
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { browserAvailable, openEditor } from './browser.js';
import { bombLink, linkOf, pointsLink } from '../editor/hostile-links.js';
import { exportText as tex } from './page.js';
import { defaultStyle } from '../../src/figure/style.js';

const run = browserAvailable();

/** The figure the autosave holds, as JSON text (null: none). */
async function saved(page: Page): Promise<string | null> {
  return page.evaluate(() => {
    const s = localStorage.getItem('pspictures.editor.v1');
    return s === null ? null : JSON.stringify(JSON.parse(s).figure);
  });
}

const message = (page: Page) => page.evaluate(() => window.pspictures!.editor.ui.message);

/** Pastes `hash` into the address bar of the tab: only the `#` changes, so the page stays. */
async function openInTab(page: Page, hash: string): Promise<void> {
  await page.evaluate((h) => {
    location.hash = h;
  }, hash);
}

/** A figure of someone else's: a circle and a label, as the editor's JSON. */
const OTHER = {
  version: 1,
  width: { value: 4, unit: 'PSunit' },
  height: { value: 3, unit: 'PSunit' },
  unit: { value: 1, unit: 'truecm' },
  origin: [0, 0],
  items: [
    {
      type: 'circle',
      x: 2,
      y: 1.5,
      r: 1,
      style: defaultStyle(),
    },
  ],
};

describe.skipIf(!run)('share links and the autosave in Chromium', () => {
  let site: { url: string; close: () => Promise<void> };
  let browser: { context: BrowserContext; close: () => Promise<void> };
  let page: Page;
  let violations: () => Promise<string[]>;
  let errors: string[] = [];
  let mine = '';
  let mineSaved: string | null = null;

  beforeAll(async () => {
    ({ site, browser, page, errors, violations } = await openEditor());
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('the user draws: the autosave holds their figure', async () => {
    await page.getByRole('button', { name: 'Spline', exact: true }).click();
    const box = (await page.getByRole('img', { name: 'Figure' }).boundingBox())!;
    for (const [dx, dy] of [
      [0.3, 0.7],
      [0.4, 0.8],
      [0.5, 0.7],
      [0.6, 0.85],
    ])
      await page.mouse.click(box.x + box.width * dx, box.y + box.height * dy);
    await page.keyboard.press('Enter');
    mine = await tex(page);
    expect(mine.match(/\\spline\{/g)).toHaveLength(2);
    await page.waitForTimeout(700); // the autosave runs when the edits pause
    mineSaved = await saved(page);
    expect(mineSaved).not.toBeNull();
  });

  it("a link pasted into the tab's address bar (only the # changes) opens the shared figure; nothing is saved over the user's", async () => {
    await openInTab(page, linkOf(JSON.stringify(OTHER)));
    await page.waitForFunction(() => /Opened the shared figure/.test(window.pspictures!.editor.ui.message));
    expect(await tex(page)).toMatch(/\\PScircle\{2 1\.5 1\}/);
    await expect(page.getByRole('button', { name: 'Back to my figure' }).isVisible()).resolves.toBe(true);
    await page.waitForTimeout(700);
    expect(await saved(page)).toBe(mineSaved);
  });

  it('a reload with the link opens it again, and the autosave still holds the user\u2019s figure', async () => {
    await page.reload();
    await page.waitForSelector('html[data-ready]');
    await page.waitForFunction(() => /Opened the shared figure/.test(window.pspictures!.editor.ui.message));
    expect(await tex(page)).toMatch(/\\PScircle/);
    await page.waitForTimeout(700);
    expect(await saved(page)).toBe(mineSaved);
  });

  it('"Back to my figure" brings the user\u2019s figure back and takes the link out of the address bar', async () => {
    await page.getByRole('button', { name: 'Back to my figure' }).click();
    expect(await tex(page)).toBe(mine);
    expect(new URL(page.url()).hash).toBe('');
    await expect(page.getByRole('button', { name: 'Back to my figure' }).count()).resolves.toBe(0);
  });

  it('editing the shared figure keeps the user\u2019s in the history first, then saves the edit', async () => {
    await openInTab(page, linkOf(JSON.stringify(OTHER)));
    await page.waitForFunction(() => /Opened the shared figure/.test(window.pspictures!.editor.ui.message));
    await page.evaluate(() => window.pspictures!.editor.select({ items: [0], handles: [] }));
    await page.getByRole('img', { name: 'Figure' }).focus();
    await page.keyboard.press('ArrowRight');
    const edited = await tex(page);
    expect(edited).toMatch(/\\PScircle\{2\.\d+ 1\.5 1\}/);
    await page.waitForTimeout(700);
    expect(await saved(page)).not.toBe(mineSaved);
    const history = await page.evaluate(() => localStorage.getItem('pspictures.editor.history.v1'));
    expect(JSON.stringify(JSON.parse(history!)[0].figure)).toBe(mineSaved);
    expect(new URL(page.url()).hash).toBe(''); // the stale link left the address bar
    // at the base address the edited figure is the user's now
    await page.goto(site.url);
    await page.waitForSelector('html[data-ready]');
    expect(await tex(page)).toBe(edited);
  });

  it('Recent lists the user\u2019s earlier figure; opening it keeps the current one there in its place', async () => {
    const edited = await tex(page);
    await page.getByRole('button', { name: 'Recent figures' }).click();
    const list = page.getByRole('list', { name: 'Recent figures' });
    await list.waitFor();
    const first = list.getByRole('listitem').first();
    await expect(first.textContent()).resolves.toMatch(/2 splines.*kept just now/s);
    await first.getByRole('button', { name: /^Open/ }).click();
    expect(await tex(page)).toBe(mine);
    await page.waitForTimeout(700);
    expect(await saved(page)).toBe(mineSaved);
    await page.getByRole('button', { name: 'Recent figures' }).click();
    await expect(list.getByRole('listitem').first().textContent()).resolves.toMatch(/1 circle/);
    await page.keyboard.press('Escape');
    expect(edited).toMatch(/\\PScircle/);
  });

  it('hostile links answer within 2 s with a message naming the limit, and the figure stays', async () => {
    const cases: [string, string, RegExp][] = [
      ['the zip bomb (272 KB inflating to 200 MiB)', bombLink(), /larger than 32 MiB once unpacked/],
      ['10^7 points (888 KB)', pointsLink(1e7), /more than 200,000 points; the editor opens at most 200,000/],
      ['10^6 points (92 KB)', pointsLink(1e6), /more than 200,000 points; the editor opens at most 200,000/],
    ];
    const sizes = cases.map(([, hash]) => Math.round(hash.length / 1000));
    expect(sizes[0]).toBeGreaterThan(260);
    expect(sizes[0]).toBeLessThan(285);
    expect(sizes[1]).toBeGreaterThan(850);
    expect(sizes[1]).toBeLessThan(950);
    expect(sizes[2]).toBeGreaterThan(85);
    expect(sizes[2]).toBeLessThan(100);
    for (const [name, hash, want] of cases) {
      const before = await tex(page);
      // The editor's answer, from the link handed to it (what the page does on a hashchange) to
      // the message; the browser's own handling of a URL of up to a megabyte is not the page's.
      // The median of three, on a machine shared with other work.
      const runs: number[] = [];
      for (let r = 0; r < 3; r++) {
        runs.push(
          await page.evaluate(async (h) => {
            const t0 = performance.now();
            await window.pspictures!.links.open(h);
            return performance.now() - t0;
          }, hash),
        );
        expect(await message(page), name).toMatch(want);
        expect(await message(page), name).toMatch(/Your figure is as it was/);
      }
      const ms = runs.sort((a, b) => a - b)[1];
      expect(ms, name).toBeLessThan(2000);
      console.log(`${name}: the editor answered in ${Math.round(ms)} ms (median; ${runs.map(Math.round).join(', ')})`);
      expect(await tex(page), name).toBe(before);
      // pasted into the address bar, the same answer (after the browser's own work on the URL)
      const total = await page.evaluate(async (h) => {
        const ed = window.pspictures!.editor;
        ed.setMessage('');
        const t0 = performance.now();
        location.hash = h;
        while (!/could not be opened/.test(ed.ui.message)) await new Promise((r) => setTimeout(r, 10));
        return performance.now() - t0;
      }, hash);
      expect(await message(page), name).toMatch(want);
      // beside it, Chromium's own work on the same # in a page of the site that runs no script
      const blank = await browser.context.newPage();
      await blank.goto(`${site.url}no-such-page`);
      const bare = await blank.evaluate(async (h) => {
        const t0 = performance.now();
        const changed = new Promise((r) => addEventListener('hashchange', r, { once: true }));
        location.hash = h;
        await changed;
        return performance.now() - t0;
      }, hash);
      await blank.close();
      console.log(
        `${name}: through the address bar, ${Math.round(total)} ms; a page without script takes ${Math.round(bare)} ms for the same # alone`,
      );
      expect(await tex(page), name).toBe(before);
      await openInTab(page, '');
    }
    // and at the base address the user's figure is intact
    await page.goto(site.url);
    await page.waitForSelector('html[data-ready]');
    expect(await tex(page)).toBe(mine);
  });

  it('a large allowed figure shows its progress and can be cancelled; let through, it opens', async () => {
    const before = await tex(page);
    const hash = pointsLink(150_000);
    const cdp = await browser.context.newCDPSession(page);
    // a slow machine: the reading takes seconds, time to see the progress and press Cancel
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: 8 });
    try {
      await openInTab(page, hash);
      // Cancel is pressed from inside the page once the banner says how much is read: Playwright's
      // own click takes round trips to the busy page, and on a loaded machine the reading could end first
      const pressed = await page.evaluate(
        () =>
          new Promise<{ shown: boolean; busy: boolean; text: string }>((done) => {
            const look = () => {
              const banner = document.querySelector<HTMLElement>('.banner');
              const bar = banner?.querySelector<HTMLProgressElement>('progress');
              const button = [...(banner?.querySelectorAll<HTMLButtonElement>('button') ?? [])].find(
                (b) => b.textContent === 'Cancel',
              );
              if (!banner || !bar || !button) return void setTimeout(look, 2);
              const r = button.getBoundingClientRect();
              const shown = r.width > 0 && r.height > 0 && !banner.hidden && !bar.hidden;
              // a deflated link's size is known only at its end: the bar is busy, the text counts
              const busy = !bar.hasAttribute('value');
              const text = banner.querySelector('.banner-text')!.textContent!;
              button.click();
              done({ shown, busy, text });
            };
            look();
          }),
      );
      expect(pressed).toMatchObject({ shown: true, busy: true });
      expect(pressed.text).toMatch(/^Opening the shared figure\u2026 \d+(\.\d)? (KB|MiB) read$/);
      await page.waitForFunction(() => /cancelled/.test(window.pspictures!.editor.ui.message), undefined, {
        timeout: 20_000,
      });
    } finally {
      await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
    }
    expect(await message(page)).toBe('Opening the shared figure was cancelled; your figure is as it was');
    expect(await tex(page)).toBe(before);
    await openInTab(page, '');
    await openInTab(page, hash);
    await page.waitForFunction(() => /Opened the shared figure/.test(window.pspictures!.editor.ui.message), undefined, {
      timeout: 60_000,
    });
    const n = await page.evaluate(
      () => (window.pspictures!.editor.figure.items[0] as { points: number[] }).points.length,
    );
    expect(n).toBe(300_000);
    // the panel shows the start of the long text and says so
    await page.waitForFunction(() => window.pspictures!.exportPanel.isCurrent(), undefined, { timeout: 60_000 });
    await expect(page.locator('.export-info').textContent()).resolves.toMatch(/^Showing the first 128 KB of \d/);
    await page.getByRole('button', { name: 'Back to my figure' }).click();
    expect(await tex(page)).toBe(before);
  }, 240_000);

  it('no page error and no Content-Security-Policy violation all along', async () => {
    expect(errors).toEqual([]);
    expect(await violations()).toEqual([]);
  });
});
