/**
 * The single-file editor (dist/pspictures-editor.html) opened straight from disk, as a file://
 * URL: it must draw, export in every format (the exporters' chunk is inlined), open the
 * examples and offer pspictures.sty (inlined as data: URLs), set its labels with the web font
 * (inlined too), all under its own CSP, which allows its one script and style sheet by their
 * hashes, fonts from data: URLs, and nothing from anywhere else.
 */
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { BrowserContext, Page } from 'playwright-core';
import { browserAvailable, launch } from './browser.js';
import { exportText, pagePoint } from './page.js';
import { buildEditorHtml } from '../../scripts/build-editor-html.js';
import { WEB_FACES } from '../../src/editor/view/label-faces.js';

const run = browserAvailable();
const sty = readFileSync(new URL('../../public/pspictures.sty', import.meta.url), 'utf8');

describe.skipIf(!run)('the single-file editor from file://', () => {
  let dir = '';
  let file = '';
  let html = '';
  let browser: { context: BrowserContext; close: () => Promise<void> };
  let page: Page;
  const errors: string[] = [];
  const requests: string[] = [];

  beforeAll(async () => {
    dir = mkdtempSync(join(tmpdir(), 'pspictures-single-file-'));
    file = join(dir, 'pspictures-editor.html');
    await buildEditorHtml(file);
    html = readFileSync(file, 'utf8');
    browser = await launch();
    page = browser.context.pages()[0] ?? (await browser.context.newPage());
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(m.text());
    });
    page.on('request', (r) => requests.push(r.url()));
    await page.addInitScript(() => {
      document.addEventListener('securitypolicyviolation', (e) =>
        console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`),
      );
    });
    await page.goto(pathToFileURL(file).href);
    await page.waitForSelector('html[data-ready]', { timeout: 30_000 });
  }, 180_000);

  afterAll(async () => {
    await browser?.close();
    rmSync(dir, { recursive: true, force: true });
  });

  it('is one file: its script and style inline, allowed by hashes, no unsafe-inline or unsafe-eval for scripts', () => {
    const csp = /<meta http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(html)?.[1] ?? '';
    const directives = new Map(csp.split('; ').map((d) => [d.split(' ')[0], d.split(' ').slice(1)]));
    expect(directives.get('default-src')).toEqual(["'none'"]);
    expect(directives.get('font-src')).toEqual(['data:']);
    expect(directives.get('script-src')).toHaveLength(1);
    expect(directives.get('script-src')![0]).toMatch(/^'sha256-[A-Za-z0-9+/]+=*'$/);
    expect(csp).not.toContain('unsafe-eval');
    expect(html).not.toMatch(/<script[^>]*\ssrc=|<link[^>]*rel="(stylesheet|modulepreload)"/);
    expect(html.match(/<script\b/g)).toHaveLength(1);
    // one policy: the site's own (script-src 'self') would block the inlined script
    expect(html.match(/http-equiv="Content-Security-Policy"/g)).toHaveLength(1);
  });

  it('loads on the sine example and exports every format, with no request beyond the file itself', async () => {
    expect(await exportText(page)).toMatch(/\\spline\{0 0 0\.6981 0\.6428/);
    for (const [name, re] of [
      ['EPS', /^%!PS-Adobe-3\.0 EPSF-3\.0/],
      ['TikZ', /\\begin\{tikzpicture\}/],
      ['PostScript', /curveto/],
      ['SVG', /<svg /],
    ] as const) {
      await page.getByRole('tab', { name, exact: true }).click();
      expect(await exportText(page), name).toMatch(re);
    }
    await page.getByRole('tab', { name: 'PSpicture TeX', exact: true }).click();
    expect(requests.filter((u) => u !== pathToFileURL(file).href && !u.startsWith('data:'))).toEqual([]);
    expect(errors).toEqual([]);
  });

  it('sets the labels with the web font carried in the file, measured from its faces', async () => {
    await page.waitForSelector('html[data-labels=measured]', { timeout: 60_000 });
    const fonts = await page.evaluate(() =>
      [...document.fonts].filter((f) => f.family.startsWith('KaTeX')).map((f) => f.status),
    );
    expect(fonts).toEqual(WEB_FACES.map(() => 'loaded'));
    expect(requests.filter((u) => u !== pathToFileURL(file).href && !u.startsWith('data:'))).toEqual([]);
    expect(errors).toEqual([]);
  });

  it('draws a spline with the spline tool; the TeX tab shows it', async () => {
    await page.getByRole('button', { name: 'Spline', exact: true }).click();
    for (const [x, y] of [
      [1, -0.8],
      [2, -0.2],
      [3, -0.8],
    ]) {
      const s = await pagePoint(page, x, y);
      await page.mouse.click(s.x, s.y);
    }
    await page.keyboard.press('Enter');
    const tex = await exportText(page);
    expect(tex.match(/\\spline\{/g)).toHaveLength(2);
    expect(tex).toContain('1 -0.8 2 -0.2 3 -0.8');
    const download = page.waitForEvent('download');
    await page.getByRole('button', { name: 'Download', exact: true }).click();
    const saved = await (await download).path();
    expect(readFileSync(saved, 'utf8')).toBe(tex);
    expect(errors).toEqual([]);
  });

  it('opens an example and offers pspictures.sty, both carried in the file', async () => {
    await page.getByRole('combobox', { name: 'Examples' }).selectOption({ label: 'Cosine, natural and directed' });
    await page.getByRole('alertdialog').getByRole('button', { name: 'Replace', exact: true }).click();
    await page.waitForFunction(() => /Example: /.test(window.pspictures!.editor.ui.message));
    expect(await exportText(page)).toMatch(/\\dspline\{/);
    const download = page.waitForEvent('download');
    await page.getByRole('link', { name: /pspictures\.sty/ }).click();
    const d = await download;
    expect(d.suggestedFilename()).toBe('pspictures.sty');
    expect(readFileSync(await d.path(), 'utf8')).toBe(sty);
    expect(requests.filter((u) => u !== pathToFileURL(file).href && !u.startsWith('data:'))).toEqual([]);
    expect(errors).toEqual([]);
  });
});
