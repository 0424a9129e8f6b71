/**
 * The page's side of the clipboard: text (and SVG, where the async clipboard takes it) onto the
 * clipboard, and pasted TeX handed to paste.ts with the page's answers to its questions (the
 * app's own dialogs, the Document panel). A chunk of its own, loaded on the first copy or paste.
 */
import type { Editor } from '../editor.js';
import type { ImportResult } from '../io.js';
import { loadReader } from '../io.js';
import { pasteTeX } from '../paste.js';
import type { PasteAnswers, PictureChoice } from '../paste.js';
import type { Ask } from './paper-panel.js';
import { ask } from './ask.js';
import type { Question } from './ask.js';
import { askAboutRawCode } from './lazy-dialogs.js';
import { h } from './dom.js';

/** What a paste needs of the page. */
export interface PastePage {
  editor: Editor;
  /** Where the Document panel goes. */
  side: HTMLElement;
  /** The question before saving a document that loses macros. */
  askSave: Ask;
  /** Lists a pasted picture's problems (the Import dialog). */
  showProblems(text: string, r: ImportResult): void;
}

/** The name a pasted document is saved (downloaded) under. */
const PASTED_NAME = 'pasted document.tex';

/** The question a pasted whole picture asks. */
function pictureQuestion(n: number): Question<PictureChoice> {
  return {
    title: 'Paste a whole picture',
    body: `The pasted TeX is a whole picture (${n === 1 ? '1 item' : `${n} items`}). Insert its items into this figure, or replace the figure with it? (Undo takes either back.)`,
    choices: [
      { value: 'insert', label: 'Insert into this figure', primary: true },
      { value: 'replace', label: 'Replace the figure' },
      { value: 'cancel', label: 'Cancel' },
    ],
    cancel: 'cancel',
  };
}

/** The page's answers to what a paste asks. */
function answers(page: PastePage): PasteAnswers {
  return {
    trust: (found) => askAboutRawCode(found, 'paste'),
    picture: (n) => ask(pictureQuestion(n)),
    document: (doc) =>
      void import('./paper-panel.js').then((p) =>
        p.openPaperBytes(page.editor, page.side, page.askSave, 'paste', PASTED_NAME, new TextEncoder().encode(doc)),
      ),
    failed: (text, r) => page.showProblems(text, r),
  };
}

/** Pastes TeX (paste.ts), once the TeX reader is there. */
export async function pasteText(page: PastePage, text: string): Promise<void> {
  try {
    await loadReader();
  } catch (e) {
    return page.editor.setMessage(`Paste failed: the TeX reader could not be loaded (${(e as Error).message})`);
  }
  await pasteTeX(page.editor, text, answers(page));
}

/** Paste chosen from a menu: the clipboard read through the async clipboard (the browser may ask). */
export async function pasteFromClipboard(page: PastePage): Promise<void> {
  let text: string;
  try {
    text = await navigator.clipboard.readText();
  } catch {
    return page.editor.setMessage('The browser did not let the page read the clipboard: press Ctrl+V to paste');
  }
  await pasteText(page, text);
}

/**
 * Text (and, where the async clipboard takes it, the same as SVG) onto the clipboard; without
 * the async clipboard or its permission, through a hidden text field and `execCommand`.
 * Resolves once the clipboard holds it: true, or false when the browser refused both ways.
 */
export async function copyToClipboard(text: string, svg?: string | null): Promise<boolean> {
  const clip = navigator.clipboard as Clipboard | undefined;
  try {
    if (!clip) throw new Error('no async clipboard');
    if (svg && typeof ClipboardItem !== 'undefined' && ClipboardItem.supports?.('image/svg+xml')) {
      const blob = (data: string, type: string) => new Blob([data], { type });
      await clip.write([
        new ClipboardItem({ 'text/plain': blob(text, 'text/plain'), 'image/svg+xml': blob(svg, 'image/svg+xml') }),
      ]);
      return true;
    }
    await clip.writeText(text);
    return true;
  } catch {
    const was = document.activeElement as HTMLElement | null;
    const area = h('textarea', { 'aria-hidden': 'true' });
    area.value = text;
    document.body.append(area);
    area.select();
    try {
      return document.execCommand('copy');
    } catch {
      return false;
    } finally {
      area.remove();
      was?.focus({ preventScroll: true });
    }
  }
}
