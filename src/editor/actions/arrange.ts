/**
 * The arranging actions: the stacking order (Ctrl+] and Ctrl+[ one place, with Shift to the
 * front or back, as in Figma), aligning edges and centres (Alt+A, H, D, W, V, S as in Figma),
 * distributing (Alt+Shift+H, Alt+Shift+V), the toggle of snapping to other items, and the
 * context menu from the keys. What the first twelve do is in arrange-ops.ts, a chunk loaded
 * after the page's first paint (arrange.ts): here are their names, labels and keys.
 */
import { arrangeOps } from '../arrange.js';
import type { ArrangeName } from '../arrange-types.js';
import { plain } from './action.js';
import type { Action, AnyAction } from './action.js';
import type { KeyInput } from '../tools/tool.js';

/** The arranging commands: name, label, shortcut (Ctrl, Shift, Alt and one key, as shown in `?`). */
const ARRANGE: [ArrangeName, string, string][] = [
  ['order.front', 'Bring to front', 'Ctrl+Shift+]'],
  ['order.forward', 'Bring forward', 'Ctrl+]'],
  ['order.backward', 'Send backward', 'Ctrl+['],
  ['order.back', 'Send to back', 'Ctrl+Shift+['],
  ['align.left', 'Align left edges', 'Alt+A'],
  ['align.center', 'Align horizontal centres', 'Alt+H'],
  ['align.right', 'Align right edges', 'Alt+D'],
  ['align.top', 'Align top edges', 'Alt+W'],
  ['align.middle', 'Align vertical centres', 'Alt+V'],
  ['align.bottom', 'Align bottom edges', 'Alt+S'],
  ['distribute.horizontal', 'Distribute horizontally (equal gaps)', 'Alt+Shift+H'],
  ['distribute.vertical', 'Distribute vertically (equal gaps)', 'Alt+Shift+V'],
];

/** The key's code for a shortcut's last key: ] and [ by their place, a letter as KeyA ... */
const CODES: Record<string, string> = { ']': 'BracketRight', '[': 'BracketLeft' };
/** What ] and [ type with Shift on a US keyboard. */
const SHIFTED: Record<string, string> = { ']': '}', '[': '{' };

/**
 * Whether a key is the shortcut `keys` (`Ctrl+Shift+]`): the modifiers exactly, the key by its
 * code (other layouts, and a Mac's Alt, change the character) or its character.
 */
export function isShortcut(k: KeyInput, keys: string): boolean {
  const parts = keys.split('+');
  const key = parts.pop()!;
  const ctrl = parts.includes('Ctrl'),
    shift = parts.includes('Shift'),
    alt = parts.includes('Alt');
  if (!!(k.ctrlKey || k.metaKey) !== ctrl || !!k.shiftKey !== shift || !!k.altKey !== alt) return false;
  const code = CODES[key] ?? `Key${key}`;
  return k.code === code || k.key.toLowerCase() === key.toLowerCase() || (shift && k.key === SHIFTED[key]);
}

const arrangeAction = ([name, label, keys]: (typeof ARRANGE)[number]): Action<ArrangeName> => ({
  name,
  label,
  keys,
  group: 'Arrange',
  enabled: (ed) => arrangeOps.get()?.canArrange(ed, name) ?? true,
  perform: (ed) => {
    const m = arrangeOps.get();
    if (m) m.arrange(ed, name, label);
    else ed.setMessage(`${label}: still loading; try again in a moment`);
  },
  keyTest: (k) => isShortcut(k, keys),
});

/** The arranging actions, in the order the shortcut list and the context menu show them. */
export const ARRANGE_ACTIONS: readonly AnyAction[] = [
  ...ARRANGE.map(arrangeAction),
  {
    name: 'snapObjects',
    label: 'Snap to other items\u2019 points, ends and centres (Alt bypasses)',
    keys: 'Shift+S',
    group: 'View',
    perform: (ed) => {
      const on = !ed.ui.grid.objects;
      ed.set({ grid: { ...ed.ui.grid, objects: on } });
      ed.setMessage(on ? 'Snapping to other items' : 'Not snapping to other items');
    },
    keyTest: (k) => plain(k, 's') && !!k.shiftKey,
    checked: (ed) => ed.ui.grid.objects,
  },
  {
    name: 'contextMenu',
    label: 'Menu of the selection\u2019s actions (or right-click)',
    keys: 'Shift+F10',
    group: 'Edit',
    perform: (ed) => ed.host.contextMenu?.(null),
    keyTest: (k) => k.key === 'ContextMenu' || isShortcut(k, 'Shift+F10'),
  },
];
