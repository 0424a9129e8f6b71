/** Reading the editor's page in the browser tests: document points on screen, the export text. */
import type { Page } from 'playwright-core';

/** Page coordinates of a document point. */
export async function pagePoint(page: Page, x: number, y: number): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ([x, y]) => {
      const ed = window.pspictures!.editor;
      const r = window.pspictures!.view.overlayCanvas.getBoundingClientRect();
      const s = ed.docToScreen(x, y);
      return { x: r.left + s.x, y: r.top + s.y };
    },
    [x, y] as const,
  );
}

/** The export text once it has settled (it is recomputed off the frame path). */
export async function exportText(page: Page): Promise<string> {
  await page.waitForFunction(
    () => window.pspictures!.exportPanel.isCurrent() && !window.pspictures!.editor.store.inTransaction,
  );
  return page.getByRole('textbox', { name: 'Export', exact: true }).inputValue();
}

/**
 * A pinch as Pointer Events: two touch pointers 100 px apart on the canvas (at y = 300) move
 * apart to 200 px, which doubles the zoom about their midpoint.
 */
export async function pinchApart(page: Page): Promise<void> {
  await page.evaluate(() => {
    const el = window.pspictures!.view.overlayCanvas;
    const r = el.getBoundingClientRect();
    const ev = (type: string, id: number, x: number) =>
      el.dispatchEvent(
        new PointerEvent(type, {
          pointerId: id,
          pointerType: 'touch',
          clientX: r.left + x,
          clientY: r.top + 300,
          button: 0,
          bubbles: true,
        }),
      );
    ev('pointerdown', 11, 400);
    ev('pointerdown', 12, 500);
    ev('pointermove', 12, 550);
    ev('pointermove', 11, 350);
    ev('pointerup', 12, 550);
    ev('pointerup', 11, 350);
  });
}

/**
 * Puts the page's label-engine chunk, the module the editor loaded, at `window.labelEngine`
 * (for a test or benchmark to call its metrics); the import is evaluated as a string, so that
 * the test runner's transform leaves it alone.
 */
export async function importLabelEngine(page: Page): Promise<void> {
  const url = await page.evaluate(() =>
    performance
      .getEntriesByType('resource')
      .map((e) => e.name)
      .find((n) => /\/label-engine-[^/]*\.js$/.test(n)),
  );
  if (!url) throw new Error('the page has not loaded its label-engine chunk');
  await page.evaluate(`import(${JSON.stringify(url)}).then((m) => { window.labelEngine = m; })`);
}
