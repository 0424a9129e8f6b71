/**
 * The arranging actions: the stacking order (Ctrl+] and Ctrl+[ one place, with Shift to the
 * front or back, as in Figma), aligning edges and centres (Alt+A, H, D, W, V, S as in Figma),
 * distributing (Alt+Shift+H, Alt+Shift+V), and the toggle of snapping to other items.
 */
import { aligner, canReorder, reorder } from '../arrange.js';
import type { AlignEdge, Arranged, Axis, OrderMove } from '../arrange.js';
import { selectedItems } from '../ops.js';
import { mod, plain } from './action.js';
import type { Action, ActionContext, AnyAction } from './action.js';
import type { KeyInput } from '../tools/tool.js';

const ORDER: [OrderMove, string, boolean, 'BracketRight' | 'BracketLeft'][] = [
  ['front', 'Bring to front', true, 'BracketRight'],
  ['forward', 'Bring forward', false, 'BracketRight'],
  ['backward', 'Send backward', false, 'BracketLeft'],
  ['back', 'Send to back', true, 'BracketLeft'],
];

/** Ctrl+] or Ctrl+[ (with or without Shift): by the key's code, or its character ([ ] { } on US layouts). */
function bracket(k: KeyInput, code: 'BracketRight' | 'BracketLeft', shift: boolean): boolean {
  if (!mod(k) || k.altKey || !!k.shiftKey !== shift) return false;
  const chars = code === 'BracketRight' ? [']', '}'] : ['[', '{'];
  return k.code === code || chars.includes(k.key);
}

const count = (n: number, what = 'item') => `${n} ${what}${n === 1 ? '' : 's'}`;

const orderAction = ([move, label, shift, code]: (typeof ORDER)[number]): Action<`order.${OrderMove}`> => ({
  name: `order.${move}`,
  label,
  keys: `Ctrl+${shift ? 'Shift+' : ''}${code === 'BracketRight' ? ']' : '['}`,
  group: 'Arrange',
  enabled: (ed) => canReorder(ed.figure, ed.ui.selection, move),
  perform: (ed) => {
    const r = reorder(ed.figure, ed.ui.selection, move);
    ed.setFigure(r.figure);
    ed.select(r.selection);
    const at = r.selection.items.length ? Math.max(...r.selection.items) + 1 : 0;
    ed.setMessage(`${label}: ${count(r.selection.items.length)}, now drawn ${at} of ${r.figure.items.length}`);
  },
  keyTest: (k) => bracket(k, code, shift),
});

/** Apply an arrangement as one undo step, or say why it was not done (or that it is still loading). */
function arrange(ed: ActionContext, what: string, run: (m: NonNullable<ReturnType<typeof aligner>>) => Arranged): void {
  const m = aligner();
  if (!m) return ed.setMessage(`${what}: still loading; try again in a moment`);
  const r = run(m);
  if ('problem' in r) return ed.setMessage(`${what}: ${r.problem}`);
  ed.setFigure(r.figure);
  ed.setMessage(r.moved ? `${what}: moved ${count(r.moved)}` : `${what}: already so`);
}

const ALIGN: [AlignEdge, string, string][] = [
  ['left', 'Align left edges', 'A'],
  ['center', 'Align horizontal centres', 'H'],
  ['right', 'Align right edges', 'D'],
  ['top', 'Align top edges', 'W'],
  ['middle', 'Align vertical centres', 'V'],
  ['bottom', 'Align bottom edges', 'S'],
];

/** Alt with a letter, by its code (on a Mac, Alt changes the character) or its character. */
const altLetter = (k: KeyInput, letter: string, shift: boolean) =>
  !!k.altKey &&
  !mod(k) &&
  !!k.shiftKey === shift &&
  (k.code === `Key${letter}` || k.key.toLowerCase() === letter.toLowerCase());

const several = (min: number) => (ed: ActionContext) => selectedItems(ed.ui.selection).length >= min;

const alignAction = ([edge, label, letter]: (typeof ALIGN)[number]): Action<`align.${AlignEdge}`> => ({
  name: `align.${edge}`,
  label,
  keys: `Alt+${letter}`,
  group: 'Arrange',
  enabled: several(2),
  perform: (ed) => arrange(ed, label, (m) => m.alignItems(ed.figure, ed.scene, ed.ui.selection, edge)),
  keyTest: (k) => altLetter(k, letter, false),
});

const DISTRIBUTE: [Axis, string, string][] = [
  ['horizontal', 'Distribute horizontally (equal gaps)', 'H'],
  ['vertical', 'Distribute vertically (equal gaps)', 'V'],
];

const distributeAction = ([axis, label, letter]: (typeof DISTRIBUTE)[number]): Action<`distribute.${Axis}`> => ({
  name: `distribute.${axis}`,
  label,
  keys: `Alt+Shift+${letter}`,
  group: 'Arrange',
  enabled: several(3),
  perform: (ed) => arrange(ed, label, (m) => m.distributeItems(ed.figure, ed.scene, ed.ui.selection, axis)),
  keyTest: (k) => altLetter(k, letter, true),
});

/** The arranging actions, in the order the shortcut list and the context menu show them. */
export const ARRANGE_ACTIONS: readonly AnyAction[] = [
  ...ORDER.map(orderAction),
  ...ALIGN.map(alignAction),
  ...DISTRIBUTE.map(distributeAction),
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
    keyTest: (k) =>
      k.key === 'ContextMenu' || (k.key === 'F10' && !!k.shiftKey && !k.ctrlKey && !k.metaKey && !k.altKey),
  },
];
