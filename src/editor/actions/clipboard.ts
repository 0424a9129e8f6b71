/**
 * The clipboard's actions: Copy (Ctrl+C) and Cut (Ctrl+X) of the selected items as PSpicture
 * TeX (and SVG, where the clipboard takes it), and Paste (Ctrl+V), which the page performs on
 * its `paste` event (paste.ts) and the action asks of the host when chosen from a menu.
 */
import { FORMATS } from '../../export/formats.js';
import { copiedSVG, copiedTeX } from '../clipboard.js';
import { deleteSelection, selectedItems } from '../ops.js';
import { mod } from './action.js';
import type { ActionContext, AnyAction } from './action.js';
import { exportOrSay } from './file.js';

const items = (n: number) => `${n} item${n === 1 ? '' : 's'}`;

/**
 * Copies the items touched by the selection (a selected point copies its whole item); returns
 * how many, 0 with nothing selected.
 */
function copySelected(ed: ActionContext): number {
  const sel = selectedItems(ed.ui.selection);
  if (!sel.length) return 0;
  ed.host.copyText(copiedTeX(ed.figure, sel, ed.ui.precision), copiedSVG(ed.figure, sel, ed.ui.precision));
  return sel.length;
}

/** The clipboard actions. */
export const CLIPBOARD_ACTIONS: readonly AnyAction[] = [
  {
    name: 'copySelection',
    label: 'Copy the selection as TeX (nothing selected: the export text)',
    keys: 'Ctrl+C',
    group: 'Edit',
    perform: (ed) => {
      const n = copySelected(ed);
      if (n) return ed.setMessage(`Copied ${items(n)} as PSpicture TeX: Ctrl+V pastes them into any figure`);
      // nothing selected: what the export panel's Copy gives, said as such
      const text = exportOrSay(ed);
      if (text === null) return;
      ed.host.copyText(text);
      ed.setMessage(`Nothing selected: copied the whole figure as ${FORMATS[ed.ui.exportFormat].label}`);
    },
    keyTest: (k) => mod(k) && !k.shiftKey && !k.altKey && k.key.toLowerCase() === 'c',
  },
  {
    name: 'cut',
    label: 'Cut the selection',
    keys: 'Ctrl+X',
    group: 'Edit',
    enabled: (ed) => selectedItems(ed.ui.selection).length > 0,
    perform: (ed) => {
      const sel = selectedItems(ed.ui.selection);
      copySelected(ed);
      ed.setFigure(deleteSelection(ed.figure, { items: sel, handles: [] }).figure);
      ed.select({ items: [], handles: [] });
      ed.setMessage(`Cut ${items(sel.length)}: Ctrl+V pastes them, Undo puts them back`);
    },
    keyTest: (k) => mod(k) && !k.shiftKey && !k.altKey && k.key.toLowerCase() === 'x',
  },
  {
    name: 'paste',
    label: 'Paste TeX: items, a picture, or a document',
    keys: 'Ctrl+V',
    group: 'Edit',
    // Ctrl+V itself is the browser's paste event, which the page reads (no key test here)
    perform: (ed) => (ed.host.paste ? ed.host.paste() : ed.setMessage('Paste with Ctrl+V')),
  },
];
