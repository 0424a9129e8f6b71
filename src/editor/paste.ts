/**
 * Pasting TeX into the editor. A bare snippet (`\PScircle{1 1 0.5}`, a `\spline{...}` line, or
 * what Copy wrote) inserts its items into the current figure as one undoable step and selects
 * them; a whole picture asks whether to insert its items or replace the figure; a whole
 * document (`\begin{document}`), or several pictures, opens in the Document panel, which lists
 * them all. Everything is read as TeX from
 * someone else (`readForeign`: the size bound, errors with their line, the raw-code question),
 * and until the user's last answer the figure is untouched.
 */
import type { Figure, Item } from '../figure/types.js';
import { deepEqual } from '../figure/equal.js';
import { formatDimen } from '../figure/dimen.js';
import { FIGURE_LIMITS, figureSize, formatBytes, sizeProblem } from '../figure/limits.js';
import type { ActionContext } from './actions/action.js';
import { importTeX } from './io.js';
import type { ImportResult } from './io.js';
import { droppedNote, isDocument, readForeign } from './foreign.js';
import type { AskTrust } from './foreign.js';
import { adoptItem, copiedUnit } from './clipboard.js';
import { translateItem } from './items.js';

/** The answer to a pasted whole picture. */
export type PictureChoice = 'insert' | 'replace' | 'cancel';

/** How the page answers what a paste asks (dialogs there; tests answer directly). */
export interface PasteAnswers {
  /** The raw-code question (asked first, before anything else). */
  trust: AskTrust;
  /** A whole picture: insert its items into this figure, replace the figure, or cancel. */
  picture(itemCount: number): Promise<PictureChoice>;
  /** Open a whole document in the Document panel (its size already checked). */
  document(text: string): void;
  /** A whole picture that did not read (the page lists its problems in the Import dialog). */
  failed?(text: string, result: ImportResult): void;
}

/** What a paste did. */
export type PasteOutcome = 'inserted' | 'replaced' | 'document' | 'cancelled' | 'failed' | 'nothing';

/** How many `\PSpicture`s pasted TeX holds: 0 for a snippet of one. */
const pictureCount = (text: string): number => text.match(/\\PSpicture(?![A-Za-z@])/g)?.length ?? 0;

/** What the editor reads before a pasted snippet: a picture with the current figure's unit and size. */
function prologue(fig: Figure): string {
  return `{\\PSunit=${formatDimen(fig.unit)}\\PSpicture{${formatDimen(fig.width)}}{${formatDimen(fig.height)}}\\llcoords{0 0}`;
}

/**
 * Reads a snippet inside a picture like the current figure's. The prologue is on the snippet's
 * first line, so the reader's line numbers are the snippet's; a fault in the epilogue (an
 * unclosed brace of the snippet) is said at the snippet's last line that is not blank.
 */
function readSnippet(fig: Figure, text: string): ImportResult {
  const lines = text.trimEnd().split(/\r\n?|\n/).length;
  const r = importTeX(`${prologue(fig)}${text}\n\\endPSpicture}`);
  const diagnostics = r.diagnostics.map((d) => {
    const message = /^missing \\endPSpicture before this \}/.test(d.message)
      ? 'unbalanced }: no { to close'
      : d.message;
    return { ...d, message, line: Math.min(d.line, lines) };
  });
  return { ...r, diagnostics, count: r.figure ? 1 : 0 };
}

/** The first warning, to say with a paste that went ahead. */
function warningNote(r: ImportResult): string {
  const w = r.diagnostics.filter((d) => d.severity === 'warning');
  if (!w.length) return '';
  const more = w.length > 1 ? ` (and ${w.length - 1} more)` : '';
  return `; line ${w[0].line}: ${w[0].message}${more}`;
}

/**
 * The pasted items, moved by twice the grid step (as Duplicate moves its copies) as often as
 * it takes for them not to lie exactly on items already in the figure: pasting what was just
 * copied, or the same items twice, shows each copy beside the last.
 */
function offsetCopies(fig: Figure, items: Item[], step: number): Item[] {
  const onTop = (xs: Item[]) => xs.every((it) => fig.items.some((f) => deepEqual(f, it)));
  let out = items;
  for (let k = 1; k <= 100 && items.length && onTop(out); k++)
    out = items.map((it) => translateItem(it, 2 * step * k, -2 * step * k, fig));
  return out;
}

/**
 * Inserts items into the current figure as one undo step and selects them; refused (the figure
 * as it was) when the figure would pass the editor's limits.
 */
function insertItems(ed: ActionContext, items: Item[], note: string): PasteOutcome {
  const fig = ed.figure;
  const copies = offsetCopies(fig, items, ed.ui.grid.step);
  const next: Figure = { ...fig, items: [...fig.items, ...copies] };
  const tooBig = sizeProblem(figureSize(next));
  if (tooBig) {
    ed.setMessage(`Paste failed: ${tooBig}`);
    return 'failed';
  }
  ed.tool.cancel(ed);
  ed.setTool('select');
  ed.setFigure(next);
  const n = fig.items.length;
  ed.select({ items: copies.map((_, k) => n + k), handles: [] });
  const moved = copies !== items ? ', beside the items they copy' : '';
  ed.setMessage(`Pasted ${copies.length} item${copies.length === 1 ? '' : 's'}${moved}${note}`);
  return 'inserted';
}

/** Says where the coordinates of copied TeX are when its `\PSunit` is not this figure's. */
function unitNote(text: string, fig: Figure): string {
  const from = copiedUnit(text);
  const here = formatDimen(fig.unit);
  if (!from || from === here) return '';
  return `; coordinates kept in picture units (copied with \\PSunit=${from}, this picture has ${here})`;
}

/**
 * Pastes TeX (see the file's comment). Resolves with what it did; every outcome is said in the
 * status line, a failure with the first error's line.
 */
export async function pasteTeX(ed: ActionContext, text: string, answers: PasteAnswers): Promise<PasteOutcome> {
  if (!text.trim()) {
    ed.setMessage('Nothing to paste: the clipboard holds no text');
    return 'nothing';
  }
  const pictures = pictureCount(text);
  if (isDocument(text) || pictures > 1) {
    if (text.length > FIGURE_LIMITS.sourceChars) {
      ed.setMessage(
        `Paste failed: the text is ${formatBytes(text.length)}, more than the ${formatBytes(FIGURE_LIMITS.sourceChars)} the editor reads`,
      );
      return 'failed';
    }
    answers.document(text);
    return 'document';
  }
  const picture = pictures === 1;
  const before = ed.figure;
  const a = await readForeign(text, picture ? (s) => importTeX(s) : (s) => readSnippet(before, s), answers.trust);
  if (!a.figure) {
    if (a.cancelled) ed.setMessage('Paste cancelled; the figure is as it was');
    else {
      ed.setMessage(a.message ? `Paste failed: ${a.message}` : 'Paste failed');
      if (picture) answers.failed?.(text, a.result);
    }
    return a.cancelled ? 'cancelled' : 'failed';
  }
  const got = a.figure;
  const count = a.result.count > 1 ? ` (picture 1 of ${a.result.count})` : '';
  const note = `${count}${droppedNote(a.dropped)}${warningNote(a.result)}`;
  if (!picture) {
    if (!got.items.length) {
      ed.setMessage(`Nothing to paste: no PSpicture items in the text${note}`);
      return 'nothing';
    }
    return insertItems(
      ed,
      got.items.map((it) => adoptItem(it, got, before.origin)),
      `${note}${unitNote(text, before)}`,
    );
  }
  const choice = await answers.picture(got.items.length);
  // (the figure cannot change behind the modal question; if it did, nothing is pasted over it)
  if (choice === 'cancel' || ed.figure !== before) {
    ed.setMessage('Paste cancelled; the figure is as it was');
    return 'cancelled';
  }
  if (choice === 'replace') {
    ed.replaceFigure(got);
    ed.setMessage(`The pasted picture replaces the figure${note}; Undo brings it back`);
    return 'replaced';
  }
  if (!got.items.length) {
    ed.setMessage(`Nothing to paste: the picture has no items${note}`);
    return 'nothing';
  }
  return insertItems(
    ed,
    got.items.map((it) => adoptItem(it, got, before.origin)),
    note,
  );
}
