/**
 * Every Chromium on the machine shares one system clipboard (headless too), and vitest runs test
 * files side by side: a test that checks what it copied holds this lock (a folder, made
 * atomically), so two such tests never use the clipboard at the same time. Any other test that
 * presses Copy writes the clipboard too, so the two-tab test (clipboard.test.ts) runs on its own
 * after the rest (`npm test` runs it last). A lock older than two minutes is left from a run that
 * was killed, and is taken over.
 */
import { mkdirSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, beforeEach } from 'vitest';

const LOCK = join(tmpdir(), 'pspictures-e2e-clipboard.lock');
const STALE_MS = 120_000;

/** Waits for the clipboard, then holds it; the returned function lets it go. */
export async function lockClipboard(): Promise<() => void> {
  for (;;) {
    try {
      mkdirSync(LOCK);
      return () => rmSync(LOCK, { recursive: true, force: true });
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code !== 'EEXIST') throw e;
      try {
        if (Date.now() - statSync(LOCK).mtimeMs > STALE_MS) rmSync(LOCK, { recursive: true, force: true });
      } catch {
        /* let go meanwhile */
      }
      await new Promise((r) => setTimeout(r, 50));
    }
  }
}

/** Holds the clipboard during each test of this file whose name matches `names`. */
export function clipboardDuring(names: RegExp): void {
  let release: (() => void) | null = null;
  beforeEach(async (ctx) => {
    if (names.test(ctx.task.name)) release = await lockClipboard();
  }, STALE_MS);
  afterEach(() => {
    release?.();
    release = null;
  });
}
