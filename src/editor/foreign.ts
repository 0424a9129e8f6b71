/**
 * Opening a figure that comes from someone else (a share link, TeX pasted or dropped or chosen in
 * the Import dialog): it must be within the limits of `FIGURE_LIMITS`, and when it holds raw code
 * (`findRawCode`) the user is asked first, with the list, whether to open it without those items,
 * with them, or not at all. Until the figure is opened, the current one is untouched.
 */
import type { Figure } from '../figure/types.js';
import { findRawCode, withoutRawCode } from '../figure/raw-code.js';
import type { RawCode } from '../figure/raw-code.js';
import { FIGURE_LIMITS, figureSize, formatBytes, sizeProblem } from '../figure/limits.js';
import type { Editor } from './editor.js';
import { importTeX } from './io.js';
import type { ImportResult } from './io.js';

/** The user's answer about raw code: open without those items, open anyway, or not at all. */
export type TrustChoice = 'without' | 'anyway' | 'cancel';

/** Asks the user about the raw code found (the page shows a dialog; tests answer directly). */
export type AskTrust = (found: RawCode[]) => Promise<TrustChoice>;

/** Where a figure comes from, for the messages. */
export type Origin = 'link' | 'paste' | 'drop' | 'import';

/**
 * The figure to open after the user has been asked about its raw code (if it holds any), or
 * null when the user cancelled; `dropped` is how many items were left out.
 */
export async function admit(figure: Figure, ask: AskTrust): Promise<{ figure: Figure; dropped: number } | null> {
  const found = findRawCode(figure);
  if (!found.length) return { figure, dropped: 0 };
  const choice = await ask(found);
  if (choice === 'cancel') return null;
  if (choice === 'anyway') return { figure, dropped: 0 };
  return { figure: withoutRawCode(figure), dropped: found.length };
}

/** `, without the 2 items of raw code` for the messages. */
export function droppedNote(dropped: number): string {
  return dropped ? `, without the ${dropped === 1 ? 'item' : `${dropped} items`} of raw code` : '';
}

/**
 * Imports TeX from someone else: picture `picture` of `source`, checked for size and raw code
 * before it replaces the current figure (one undo step). On any error, a figure past the limits
 * or a cancel, the current figure stays and the result says why (`cancelled` for a cancel).
 */
export async function importForeign(
  ed: Editor,
  source: string,
  picture: number,
  ask: AskTrust,
): Promise<ImportResult & { cancelled?: boolean }> {
  const fail = (message: string, r?: ImportResult): ImportResult => {
    ed.setMessage(`Import failed: ${message}`);
    return {
      figure: null,
      count: r?.count ?? 0,
      diagnostics: [...(r?.diagnostics ?? []), { severity: 'error', message, line: 1, column: 1, offset: 0 }],
    };
  };
  if (source.length > FIGURE_LIMITS.sourceChars)
    return fail(
      `the text is ${formatBytes(source.length)}, more than the ${formatBytes(FIGURE_LIMITS.sourceChars)} the editor reads`,
    );
  const r = importTeX(source, picture);
  if (!r.figure) {
    const d = r.diagnostics.find((x) => x.severity === 'error') ?? r.diagnostics[0];
    ed.setMessage(d ? `Import failed: line ${d.line}: ${d.message}` : 'Import failed');
    return r;
  }
  const tooBig = sizeProblem(figureSize(r.figure));
  if (tooBig) return fail(tooBig, r);
  const ok = await admit(r.figure, ask);
  if (!ok) {
    ed.setMessage('Import cancelled; the figure is as it was');
    return { ...r, figure: null, cancelled: true };
  }
  ed.replaceFigure(ok.figure);
  ed.setMessage(
    `${r.count > 1 ? `Imported picture ${picture + 1} of ${r.count}` : 'Imported'}${droppedNote(ok.dropped)}`,
  );
  return { ...r, figure: ok.figure };
}
