/**
 * The question asked before a figure from someone else that holds raw code is opened: which
 * items hold what, and whether to open the figure without them (the default), with them, or
 * not at all. A plain `<dialog>` with buttons: it works inlined from a single file as well.
 */
import { describeRawCode } from '../../figure/raw-code.js';
import type { FoundRawCode, Origin, TrustChoice } from '../foreign.js';
import { dialog } from './dialogs.js';
import { h } from './dom.js';

const FROM: Record<Origin, string> = {
  link: 'The shared figure',
  paste: 'The pasted TeX',
  drop: 'The dropped file',
  import: 'The TeX to import',
  open: 'The document',
};

/**
 * Asks about the raw code found in a figure from `origin`, or in the pictures of a document
 * (findings with a `picture`); resolves with the choice (closing the dialog, or Escape, is a
 * cancel).
 */
export function askAboutRawCode(found: FoundRawCode[], origin: Origin): Promise<TrustChoice> {
  const inDocument = found.some((r) => r.picture !== undefined);
  return new Promise((resolve) => {
    let choice: TrustChoice = 'cancel';
    const choose = (c: TrustChoice) => () => {
      choice = c;
      d.close();
    };
    const without = h(
      'button',
      { type: 'button', class: 'btn primary', onclick: choose('without'), autofocus: true },
      found.length === 1 ? 'Open without it' : `Open without these ${found.length} items`,
    );
    const d = dialog(
      inDocument ? 'This document holds raw code' : 'This figure holds raw code',
      h(
        'p',
        { class: 'hint' },
        `${FROM[origin]} has \\PS PostScript or label TeX that does more than draw: it is copied into your TeX as it is, and runs when the document is compiled or printed.` +
          (inDocument
            ? ' Without it, those pictures open without these items, marked edited (saving writes them without it); the rest of the document stays as it is.'
            : ''),
      ),
      h(
        'ul',
        { class: 'diagnostics raw-code-list' },
        ...found.map((r) =>
          h(
            'li',
            { class: 'warning' },
            `${r.picture === undefined ? '' : `Picture ${r.picture + 1}, `}${describeRawCode(r)}`,
          ),
        ),
      ),
      h(
        'div',
        { class: 'dialog-row' },
        without,
        h('button', { type: 'button', class: 'btn', onclick: choose('anyway') }, 'Open anyway'),
        h('span', { class: 'tb-spacer' }),
        h('button', { type: 'button', class: 'btn', onclick: choose('cancel') }, 'Cancel'),
      ),
    );
    d.classList.add('trust-dialog');
    d.addEventListener('close', () => {
      d.remove();
      resolve(choice);
    });
    d.showModal();
    without.focus();
  });
}
