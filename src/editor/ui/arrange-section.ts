/**
 * The inspector's Arrange controls for the selection: the stacking order, and with several
 * items aligning (two or more) and distributing (three or more). Each button runs its action by
 * name, is named by the action's label and shows its shortcut; `refresh` greys out a move that
 * would do nothing (Bring forward on the top item).
 */
import type { Editor } from '../editor.js';
import type { PlainActionName } from '../actions/action.js';
import { selectedItems } from '../ops.js';
import { h } from './dom.js';
import type { Field } from './fields.js';

/** The buttons: action name and the short text on the button. */
const ORDER: [PlainActionName, string][] = [
  ['order.front', 'To front'],
  ['order.forward', 'Forward'],
  ['order.backward', 'Backward'],
  ['order.back', 'To back'],
];
const ALIGN: [PlainActionName, string][] = [
  ['align.left', 'Left'],
  ['align.center', 'Centre'],
  ['align.right', 'Right'],
  ['align.top', 'Top'],
  ['align.middle', 'Middle'],
  ['align.bottom', 'Bottom'],
];
const DISTRIBUTE: [PlainActionName, string][] = [
  ['distribute.horizontal', 'Spread across'],
  ['distribute.vertical', 'Spread up'],
];

/** The Arrange controls for the current selection, as fields (refreshed with the inspector). */
export function arrangeFields(ed: Editor): Field[] {
  const n = selectedItems(ed.ui.selection).length;
  const row = (label: string, list: [PlainActionName, string][]): Field => {
    const buttons = list.map(([name, text]) => {
      const a = ed.action(name);
      const label = a?.label ?? name;
      return h(
        'button',
        {
          type: 'button',
          class: 'btn arrange-btn',
          'aria-label': label,
          title: a?.keys ? `${label} (${a.keys})` : label,
          'data-action': name,
          onclick: () => ed.dispatch(name),
        },
        text,
      );
    });
    const refresh = () => {
      for (const b of buttons) {
        const a = ed.action(b.dataset.action as PlainActionName);
        b.disabled = !(a?.enabled?.(ed) ?? true);
      }
    };
    refresh();
    return { el: h('div', { class: 'arrange-row', role: 'group', 'aria-label': label }, ...buttons), refresh };
  };
  const out = [row('Stacking order', ORDER)];
  if (n >= 2) out.push(row('Align', ALIGN));
  if (n >= 3) out.push(row('Distribute', DISTRIBUTE));
  return out;
}
