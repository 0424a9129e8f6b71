/**
 * The page in Chromium under its Content-Security-Policy (no inline script, no eval) and with a
 * hostile autosave: it works, it reports no violation in normal use, and it refuses what the
 * policy forbids.
 */
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { browserAvailable, launch, openEditor, sharedSite } from './browser.js';
import { exportText as tex } from './page.js';

const run = browserAvailable();

describe.skipIf(!run)('the page under its Content-Security-Policy', () => {
  let site: { url: string; close: () => Promise<void> };
  let browser: { context: BrowserContext; close: () => Promise<void> };
  let page: Page;
  let violations: () => Promise<string[]>;
  let errors: string[] = [];

  beforeAll(async () => {
    ({ site, browser, page, errors, violations } = await openEditor());
  }, 120_000);

  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('the policy is the one of index.html: script-src self, no unsafe-eval, object-src none', async () => {
    const csp = await page.evaluate(
      () => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.getAttribute('content') ?? '',
    );
    expect(csp).toMatch(/(^|; )script-src 'self'(;|$)/);
    expect(csp).not.toMatch(/unsafe-eval|unsafe-inline/);
    expect(csp).toMatch(/object-src 'none'/);
    expect(csp).toMatch(/base-uri 'none'/);
  });

  it('the editor works under it: draw, every export tab, the dialogs, an example, a share link, no violation', async () => {
    await page.getByRole('button', { name: 'Spline', exact: true }).click();
    const box = (await page.getByRole('img', { name: 'Figure' }).boundingBox())!;
    for (const [dx, dy] of [
      [0.3, 0.3],
      [0.5, 0.4],
      [0.7, 0.3],
    ])
      await page.mouse.click(box.x + box.width * dx, box.y + box.height * dy);
    await page.keyboard.press('Enter');
    for (const [name, re] of [
      ['PostScript', /curveto/],
      ['EPS', /%%BoundingBox/],
      ['SVG', /<svg /],
      ['TikZ', /tikzpicture/],
      ['PSpicture TeX', /\\spline\{/],
    ] as const) {
      await page.getByRole('tab', { name, exact: true }).click();
      expect(await tex(page), name).toMatch(re);
    }
    await page.keyboard.press('?');
    await page.getByRole('dialog', { name: 'Keyboard shortcuts' }).waitFor();
    await page.getByRole('dialog', { name: 'Keyboard shortcuts' }).getByRole('button', { name: 'Close' }).click();
    await page.getByRole('combobox', { name: 'Examples' }).selectOption({ label: 'Closed splines on circles' });
    // the app's own question (not the browser's confirm()) before the figure is replaced
    await page.getByRole('alertdialog').getByRole('button', { name: 'Replace', exact: true }).click();
    await page.waitForFunction(() => /Example: /.test(window.pspictures!.editor.ui.message));
    await page.getByRole('button', { name: 'Recent figures' }).click();
    await page.getByRole('dialog', { name: 'Recent figures' }).locator('img.history-preview').first().waitFor();
    await page.keyboard.press('Escape');
    await browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(site.url).origin });
    await page.getByRole('button', { name: 'Share link' }).click();
    await page.waitForFunction(() => location.hash.length > 3);
    expect(errors).toEqual([]);
    expect(await violations()).toEqual([]);
  });

  it('injected inline script and a blob: script are refused, and reported as violations', async () => {
    // (the test's own page.evaluate runs outside the policy, as DevTools does, so it cannot try eval)
    await page.evaluate(() => {
      const s = document.createElement('script');
      s.textContent = 'window.__injected = true';
      document.body.append(s);
      const b = document.createElement('script');
      b.src = URL.createObjectURL(new Blob(['window.__blob = true'], { type: 'text/javascript' }));
      document.body.append(b);
    });
    await page.waitForFunction(() => (window as unknown as { __cspViolations: string[] }).__cspViolations.length >= 2);
    expect(await page.evaluate(() => (window as unknown as { __injected?: boolean }).__injected)).toBeUndefined();
    expect(await page.evaluate(() => (window as unknown as { __blob?: boolean }).__blob)).toBeUndefined();
    const v = await violations();
    expect(v.filter((x) => x.startsWith('script-src'))).toHaveLength(2);
  });
});

describe.skipIf(!run)('a hostile autosave', () => {
  it('loads: each bad setting falls back to its default with a message, the figure is there, nothing hangs', async () => {
    const site = await sharedSite();
    const b = await launch();
    try {
      const page = b.context.pages()[0] ?? (await b.context.newPage());
      const errors: string[] = [];
      page.on('pageerror', (e) => errors.push(e.message));
      await page.goto(site.url);
      await page.waitForSelector('html[data-ready]');
      const good = await tex(page);
      await page.evaluate(() => {
        const fig = JSON.parse(JSON.stringify(window.pspictures!.editor.figure));
        const text = `{"figure": ${JSON.stringify(fig)}, "gridStep": -1, "precision": "9999", "snap": "yes",
          "exportFormat": "<img src=x onerror=alert(1)>", "__proto__": {"precision": 2}}`;
        localStorage.setItem('pspictures.editor.v1', text);
      });
      await page.reload();
      await page.waitForSelector('html[data-ready]', { timeout: 10_000 });
      const ui = await page.evaluate(() => {
        const u = window.pspictures!.editor.ui;
        return {
          step: u.grid.step,
          snap: u.grid.snap,
          precision: u.precision,
          format: u.exportFormat,
          message: u.message,
        };
      });
      expect(ui.step).toBeGreaterThan(0);
      expect(ui).toMatchObject({ snap: true, precision: 5, format: 'tex' });
      expect(ui.message).toMatch(/^Restored your last figure \(the saved exportFormat .* using the default\)$/);
      for (const k of ['exportFormat', 'precision', 'gridStep', 'snap']) expect(ui.message).toContain(`the saved ${k}`);
      expect(await tex(page)).toBe(good);
      expect(await page.locator('img[src="x"]').count()).toBe(0);
      expect(errors).toEqual([]);
    } finally {
      await b.close();
    }
  });
});
