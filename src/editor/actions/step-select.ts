/**
 * Selecting from the keyboard: the next or previous item of the figure (N, Shift+N), and the
 * next or previous point of the selected item (. and ,), so that the arrow keys, Delete and the
 * inspector reach every item and point without a pointer.
 */
import { handlesOf } from '../items.js';
import { plain } from './action.js';
import type { ActionContext, AnyAction } from './action.js';

/** Select the item `step` places after the selected one (wrapping around), or the first/last. */
function stepItem(ed: ActionContext, step: 1 | -1): void {
  const n = ed.figure.items.length;
  if (!n) return ed.setMessage('The figure has no items');
  const cur = ed.ui.selection.items;
  const from = cur.length ? cur[cur.length - 1] : step > 0 ? -1 : n;
  const i = (((from + step) % n) + n) % n;
  ed.select({ items: [i], handles: [] });
  ed.setMessage(`Item ${i + 1} of ${n}: ${ed.figure.items[i].type}`);
}

/** Select the point `step` places after the selected one within the selected item. */
function stepPoint(ed: ActionContext, step: 1 | -1): void {
  const sel = ed.ui.selection;
  const item = sel.handles.length ? sel.handles[sel.handles.length - 1].item : sel.items[sel.items.length - 1];
  const it = item === undefined ? undefined : ed.figure.items[item];
  if (item === undefined || !it) return ed.setMessage('Select an item first (N)');
  const hs = handlesOf(it);
  if (!hs.length) return ed.setMessage('This item has no points');
  const now = sel.handles.find((r) => r.item === item);
  const k = now ? hs.indexOf(now.h) : step > 0 ? -1 : hs.length;
  const h = hs[(((k + step) % hs.length) + hs.length) % hs.length];
  ed.select({ items: [item], handles: [{ item, h }] });
  ed.setMessage(h < 0 ? `Guide ${h === -1 ? 'a0' : 'a(n+1)'}` : `Point ${h + 1} of ${hs.filter((x) => x >= 0).length}`);
}

export const STEP_SELECT_ACTIONS: readonly AnyAction[] = [
  {
    name: 'selectNext',
    label: 'Next item',
    keys: 'N',
    group: 'Edit',
    perform: (ed) => stepItem(ed, 1),
    keyTest: (k) => plain(k, 'n') && !k.shiftKey,
  },
  {
    name: 'selectPrevious',
    label: 'Previous item',
    keys: 'Shift+N',
    group: 'Edit',
    perform: (ed) => stepItem(ed, -1),
    keyTest: (k) => plain(k, 'n') && !!k.shiftKey,
  },
  {
    name: 'pointNext',
    label: 'Next point of the item',
    keys: '.',
    group: 'Edit',
    perform: (ed) => stepPoint(ed, 1),
    keyTest: (k) => plain(k, '.'),
  },
  {
    name: 'pointPrevious',
    label: 'Previous point of the item',
    keys: ',',
    group: 'Edit',
    perform: (ed) => stepPoint(ed, -1),
    keyTest: (k) => plain(k, ','),
  },
];
