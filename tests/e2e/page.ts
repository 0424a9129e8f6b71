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
