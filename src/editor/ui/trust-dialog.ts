/**
 * The question asked before a figure from someone else that holds raw code is opened: which
 * items hold what, and whether to open the figure without them (the default), with them, or
 * not at all. A plain `<dialog>` with buttons: it works inlined from a single file as well.
 */
import type { RawCode } from '../../figure/raw-code.js';
import { describeRawCode } from '../../figure/raw-code.js';
import type { Origin, TrustChoice } from '../foreign.js';
import { dialog } from './dialogs.js';
import { h } from './dom.js';

const FROM: Record<Origin, string> = {
  link: 'The shared figure',
  paste: 'The pasted TeX',
  drop: 'The dropped file',
  import: 'The TeX to import',
};

/**
 * Asks about the raw code found in a figure from `origin`; resolves with the choice (closing the
 * dialog, or Escape, is a cancel).
 */
export function askAboutRawCode(found: RawCode[], origin: Origin): Promise<TrustChoice> {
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
      'This figure holds raw code',
      h(
        'p',
        { class: 'hint' },
        `${FROM[origin]} has \\PS PostScript or label TeX that does more than draw: it is copied into your TeX as it is, and runs when the document is compiled or printed.`,
      ),
      h(
        'ul',
        { class: 'diagnostics raw-code-list' },
        ...found.map((r) => h('li', { class: 'warning' }, describeRawCode(r))),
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
