/**
 * Shared set-up of the browser tests: Debian's Chromium through playwright-core, a fresh user
 * data dir, and the site built by Vite into a temporary folder and served statically from a
 * sub-path (so relative asset paths are exercised). Without Chromium the tests skip locally
 * and fail under CI=true.
 */
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import type { BrowserContext, Page } from 'playwright-core';
import { serveStatic } from './server.js';

export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
export const HAVE_CHROMIUM = existsSync(CHROMIUM);
export const ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/** Whether the browser tests run; under CI a missing browser is a failure, not a skip. */
export function browserAvailable(): boolean {
  if (HAVE_CHROMIUM) return true;
  if (process.env.CI === 'true') throw new Error(`Chromium not found at ${CHROMIUM} (CI=true: browser tests must run)`);
  console.warn(`Skipping browser tests: Chromium not found at ${CHROMIUM}`);
  return false;
}

const root = fileURLToPath(new URL('../..', import.meta.url));

/**
 * Builds the site into a temporary folder and serves it at `<url>sub/` (`isolate`: see
 * serveStatic; `sourcemap`: with source maps, for a profile; `root`: another checkout's site,
 * for a benchmark's comparison).
 */
export async function buildAndServe(
  opts: { isolate?: boolean; sourcemap?: boolean; root?: string } = {},
): Promise<{ url: string; close: () => Promise<void>; dir: string }> {
  const out = mkdtempSync(join(tmpdir(), 'pspictures-site-'));
  const { build } = await import('vite');
  await build({
    configFile: join(opts.root ?? root, 'vite.config.ts'),
    logLevel: 'warn',
    build: { outDir: join(out, 'sub'), emptyOutDir: true, sourcemap: opts.sourcemap ?? false },
  });
  const srv = await serveStatic(out, opts);
  srv.server.unref();
  return {
    url: `${srv.url}sub/`,
    dir: join(out, 'sub'),
    close: async () => {
      rmSync(out, { recursive: true, force: true });
      await srv.close();
    },
  };
}

let shared: Promise<{ url: string; close: () => Promise<void> }> | null = null;

/** One built site for all the browser tests of a file (built on first use, removed at exit). */
export function sharedSite(): Promise<{ url: string; close: () => Promise<void> }> {
  if (!shared) {
    shared = buildAndServe().then((site) => {
      process.once('exit', () => {
        void site.close();
      });
      return { url: site.url, close: async () => {} };
    });
  }
  return shared;
}

/** A persistent context (a fresh user data dir: local storage survives reloads within it). */
export async function launch(
  opts: {
    colorScheme?: 'light' | 'dark';
    width?: number;
    height?: number;
    hasTouch?: boolean;
    /** A phone: the meta viewport honoured, touch events, `deviceScaleFactor` pixels per CSS pixel. */
    isMobile?: boolean;
    deviceScaleFactor?: number;
    /** More command-line switches for Chromium (a benchmark's `--js-flags=...`). */
    args?: string[];
  } = {},
): Promise<{ context: BrowserContext; close: () => Promise<void> }> {
  const dir = mkdtempSync(join(tmpdir(), 'pspictures-chromium-'));
  const context = await chromium.launchPersistentContext(dir, {
    executablePath: CHROMIUM,
    args: [...ARGS, ...(opts.args ?? [])],
    headless: true,
    viewport: { width: opts.width ?? 1280, height: opts.height ?? 800 },
    colorScheme: opts.colorScheme ?? 'light',
    hasTouch: opts.hasTouch ?? false,
    isMobile: opts.isMobile ?? false,
    deviceScaleFactor: opts.deviceScaleFactor ?? 1,
  });
  return {
    context,
    close: async () => {
      await context.close();
      rmSync(dir, { recursive: true, force: true });
    },
  };
}

/**
 * Records the page's Content-Security-Policy violations (from its first script on, every
 * navigation): the returned function reads them. The listener is installed by the test harness,
 * outside the page's policy.
 */
export async function recordCspViolations(page: Page): Promise<() => Promise<string[]>> {
  await page.addInitScript(() => {
    const w = window as unknown as { __cspViolations: string[] };
    w.__cspViolations = [];
    addEventListener('securitypolicyviolation', (e) =>
      w.__cspViolations.push(`${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`),
    );
  });
  return () => page.evaluate(() => (window as unknown as { __cspViolations: string[] }).__cspViolations.slice());
}

/** A browser on the editor at the shared site, with the page's errors and CSP violations recorded. */
export interface EditorSession {
  site: { url: string; close: () => Promise<void> };
  browser: { context: BrowserContext; close: () => Promise<void> };
  page: Page;
  /** The page's uncaught errors, as they come. */
  errors: string[];
  violations: () => Promise<string[]>;
}

/**
 * Opens the editor (the shared site) in a fresh browser and waits until it is ready; with
 * `clipboard`, the page may read and write the clipboard.
 */
export async function openEditor(opts: { clipboard?: boolean } = {}): Promise<EditorSession> {
  const site = await sharedSite();
  const browser = await launch();
  if (opts.clipboard)
    await browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(site.url).origin });
  const page = browser.context.pages()[0] ?? (await browser.context.newPage());
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const violations = await recordCspViolations(page);
  await page.goto(site.url);
  await page.waitForSelector('html[data-ready]');
  return { site, browser, page, errors, violations };
}
