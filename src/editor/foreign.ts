/**
 * Opening a figure that comes from someone else (a share link, TeX pasted or dropped or chosen in
 * the Import dialog): it must be within the limits of `FIGURE_LIMITS`, and when it holds raw code
 * (`findRawCode`) the user is asked first, with the list, whether to open it without those items,
 * with them, or not at all. Until the figure is opened, the current one is untouched.
 */
import type { Figure } from '../figure/types.js';
import type { RawCode } from '../figure/raw-code.js';
import type * as RawCodeTables from '../figure/raw-code.js';
import { FIGURE_LIMITS, figureSize, formatBytes, sizeProblem } from '../figure/limits.js';
import type { Editor } from './editor.js';
import { importTeX } from './io.js';
import type { ImportResult } from './io.js';

/** The user's answer about raw code: open without those items, open anyway, or not at all. */
export type TrustChoice = 'without' | 'anyway' | 'cancel';

/** Raw code found in a figure, or (with `picture`, counted from 0) in a picture of a document. */
export type FoundRawCode = RawCode & { picture?: number };

/** Asks the user about the raw code found (the page shows a dialog; tests answer directly). */
export type AskTrust = (found: FoundRawCode[]) => Promise<TrustChoice>;

let rawCode: typeof RawCodeTables | null = null;

/**
 * Loads the raw-code tables (once): they are not in the first download; the page loads them
 * after the first paint, before it says it is ready, so a figure that arrives finds them here.
 */
export async function loadRawCode(): Promise<typeof RawCodeTables> {
  return (rawCode ??= await import('../figure/raw-code.js'));
}

/** Whether TeX is a whole document (opened in the Document panel) rather than a picture or items. */
export const isDocument = (text: string): boolean => /\\begin\s*\{document\}/.test(text);

/** Where a figure comes from, for the messages. */
export type Origin = 'link' | 'paste' | 'drop' | 'import' | 'open';

/**
 * The figure to open after the user has been asked about its raw code (if it holds any), or
 * null when the user cancelled; `dropped` is how many items were left out.
 */
export async function admit(figure: Figure, ask: AskTrust): Promise<{ figure: Figure; dropped: number } | null> {
  const { findRawCode, withoutRawCode } = rawCode ?? (await loadRawCode());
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

/** Foreign TeX read and let in (`figure`), or why not (`message`, or a cancel). */
export type Admitted =
  | { figure: Figure; dropped: number; result: ImportResult }
  | { figure: null; cancelled: boolean; message: string; result: ImportResult };

/**
 * Reads TeX from someone else with `read` and checks it before anything changes: the text
 * within `FIGURE_LIMITS.sourceChars`, no error (the message names the first one's line), the
 * figure within the limits, and the user asked about its raw code. Changes nothing itself.
 */
export async function readForeign(
  source: string,
  read: (source: string) => ImportResult,
  ask: AskTrust,
): Promise<Admitted> {
  const fail = (message: string, r?: ImportResult): Admitted => ({
    figure: null,
    cancelled: false,
    message,
    result: {
      figure: null,
      count: r?.count ?? 0,
      diagnostics: [...(r?.diagnostics ?? []), { severity: 'error', message, line: 1, column: 1, offset: 0 }],
    },
  });
  if (source.length > FIGURE_LIMITS.sourceChars)
    return fail(
      `the text is ${formatBytes(source.length)}, more than the ${formatBytes(FIGURE_LIMITS.sourceChars)} the editor reads`,
    );
  const r = read(source);
  if (!r.figure) {
    // the failure is the first error; a warning before it is not why the import failed
    const d = r.diagnostics.find((x) => x.severity === 'error') ?? r.diagnostics[0];
    return { figure: null, cancelled: false, message: d ? `line ${d.line}: ${d.message}` : '', result: r };
  }
  const tooBig = sizeProblem(figureSize(r.figure));
  if (tooBig) return fail(tooBig, r);
  const ok = await admit(r.figure, ask);
  if (!ok) return { figure: null, cancelled: true, message: '', result: { ...r, figure: null } };
  return { figure: ok.figure, dropped: ok.dropped, result: { ...r, figure: ok.figure } };
}

/**
 * Imports TeX from someone else: picture `picture` of `source`, checked for size and raw code
 * (`readForeign`) before it replaces the current figure (one undo step). On any error, a figure
 * past the limits or a cancel, the current figure stays and the result says why (`cancelled`
 * for a cancel).
 */
export async function importForeign(
  ed: Editor,
  source: string,
  picture: number,
  ask: AskTrust,
): Promise<ImportResult & { cancelled?: boolean }> {
  const a = await readForeign(source, (s) => importTeX(s, picture), ask);
  if (!a.figure) {
    if (a.cancelled) {
      ed.setMessage('Import cancelled; the figure is as it was');
      return { ...a.result, cancelled: true };
    }
    ed.setMessage(a.message ? `Import failed: ${a.message}` : 'Import failed');
    return a.result;
  }
  const r = a.result;
  ed.replaceFigure(a.figure);
  ed.setMessage(
    `${r.count > 1 ? `Imported picture ${picture + 1} of ${r.count}` : 'Imported'}${droppedNote(a.dropped)}`,
  );
  return r;
}
