/**
 * The clipboard's actions: Copy (Ctrl+C) and Cut (Ctrl+X) of the selected items as PSpicture
 * TeX (and SVG, where the clipboard takes it), and Paste (Ctrl+V), which the page performs on
 * its `paste` event (paste.ts) and the action asks of the host when chosen from a menu. What
 * they do is in clipboard.ts, a chunk loaded on the first use: a first paint needs none of it.
 */
import { selectedItems } from '../ops.js';
import { mod } from './action.js';
import type { ActionContext, AnyAction } from './action.js';
import type { KeyInput } from '../tools/tool.js';

const clipboard = () => import('../clipboard.js');

/** The action's key with Ctrl or Cmd, and neither Shift nor Alt. */
const modKey = (k: KeyInput, key: string) => mod(k) && !k.shiftKey && !k.altKey && k.key.toLowerCase() === key;

/** Whether the selection touches an item. */
const anySelected = (ed: ActionContext) => selectedItems(ed.ui.selection).length > 0;

/** The clipboard actions. */
export const CLIPBOARD_ACTIONS: readonly AnyAction[] = [
  {
    name: 'copySelection',
    label: 'Copy as TeX',
    keys: 'Ctrl+C',
    group: 'Edit',
    perform: (ed) => void clipboard().then((m) => m.copySelection(ed)),
    keyTest: (k) => modKey(k, 'c'),
  },
  {
    name: 'cut',
    label: 'Cut',
    keys: 'Ctrl+X',
    group: 'Edit',
    enabled: anySelected,
    perform: (ed) => void clipboard().then((m) => m.cutSelection(ed)),
    keyTest: (k) => modKey(k, 'x'),
  },
  {
    name: 'paste',
    label: 'Paste TeX',
    keys: 'Ctrl+V',
    group: 'Edit',
    // Ctrl+V itself is the browser's paste event, which the page reads (no key test here)
    perform: (ed) => ed.host.paste?.(),
  },
];
