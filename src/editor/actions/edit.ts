/**
 * The actions that change the document: undo and redo, delete, duplicate, nudge, a spline's
 * kind and parameterization, style, and the numbers typed into the inspector and points table.
 */
import type { Figure, Item, SplineKind, Style } from '../../figure/types.js';
import { validateFigure, validateStyle } from '../../figure/validate.js';
import {
  deleteSelection,
  duplicate,
  moveSelection,
  selectedItems,
  setKind,
  setParameterization,
  setStyle,
  updateItem,
} from '../ops.js';
import { setHandle, itemOffset } from '../items.js';
import { EMPTY_SELECTION } from '../state.js';
import { mod } from './action.js';
import type { Action, ActionContext, AnyAction } from './action.js';

/** The spline kinds with their labels, in the order of their keys (1-4) and of the toolbar. */
export const KINDS: readonly [SplineKind, string][] = [
  ['natural', 'Natural'],
  ['closed', 'Closed'],
  ['directed', 'Directed'],
  ['parabolic', 'Parabolic'],
];

/** The selected splines, or none. */
function selectedSplines(ed: ActionContext): number[] {
  return selectedItems(ed.ui.selection).filter((i) => ed.figure.items[i]?.type === 'spline');
}

const kindAction = ([kind, label]: [SplineKind, string], n: number): Action<`kind.${SplineKind}`> => ({
  name: `kind.${kind}`,
  label,
  keys: String(n + 1),
  group: 'Curve',
  perform: (ed) => {
    const sel = selectedSplines(ed);
    // With splines selected the kind is theirs; with none it is the kind of new splines.
    if (sel.length) {
      ed.setFigure(setKind(ed.figure, sel, kind));
      ed.setMessage(`${label} spline`);
    } else {
      ed.set({ kind });
      ed.setMessage(`New splines will be ${label.toLowerCase()}`);
    }
  },
  keyTest: (k) => !mod(k) && !k.altKey && k.key === String(n + 1),
  checked: (ed) => {
    const sel = selectedSplines(ed);
    if (!sel.length) return ed.ui.kind === kind;
    return sel.every((i) => {
      const it = ed.figure.items[i];
      return it.type === 'spline' && it.kind === kind;
    });
  },
});

const hasSelection = (ed: ActionContext) => ed.ui.selection.items.length > 0 || ed.ui.selection.handles.length > 0;

/**
 * Apply a typed edit (a number in the inspector or the points table) unless it makes a figure
 * the package cannot take (a coordinate beyond 2^15 - 1, a dimension too large for TeX, a
 * negative size or radius): then say why and leave the figure, and the fields, as they were.
 */
function applyTyped(ed: ActionContext, f: Figure): boolean {
  const p =
    validateFigure(f)[0] ??
    (f.width.value < 0 || f.height.value < 0 ? { message: 'the picture size must not be negative' } : undefined);
  if (!p) {
    ed.setFigure(f);
    return true;
  }
  notApplied(ed, p.message);
  return false;
}

function notApplied(ed: ActionContext, why: string): void {
  ed.setMessage(`Not applied: ${why}`);
}

/** Apply a style patch to the selection, or to the style of new items when nothing is selected. */
function applyStyle(ed: ActionContext, patch: Partial<Style>): void {
  const items = selectedItems(ed.ui.selection);
  const style = { ...ed.ui.style, ...patch };
  const next = items.length ? setStyle(ed.figure, items, patch) : null;
  const problem = next ? validateFigure(next)[0] : validateStyle(style, ed.figure.unit)[0];
  if (problem) {
    notApplied(ed, problem.message);
    return;
  }
  // restyling the selection leaves the style of new items as it is
  if (next) ed.setFigure(next);
  else ed.set({ style });
}

/** The arrow keys' directions, in grid steps. */
const ARROWS = new Map<string, [number, number]>([
  ['ArrowLeft', [-1, 0]],
  ['ArrowRight', [1, 0]],
  ['ArrowDown', [0, -1]],
  ['ArrowUp', [0, 1]],
]);

/** The actions that change the document. */
export const EDIT_ACTIONS: readonly AnyAction[] = [
  ...KINDS.map(kindAction),
  {
    name: 'undo',
    label: 'Undo',
    keys: 'Ctrl+Z',
    group: 'Edit',
    perform: (ed) => {
      // Undo during a drag or a draft drops just that; the marks tool's list is in the document.
      if ((!ed.tool.cancel(ed) || ed.ui.tool === 'marks') && ed.store.undo()) ed.setMessage('Undone');
    },
    keyTest: (k) => mod(k) && !k.shiftKey && k.key.toLowerCase() === 'z',
    enabled: (ed) => ed.store.canUndo,
  },
  {
    name: 'redo',
    label: 'Redo',
    keys: 'Ctrl+Shift+Z',
    altKeys: ['Ctrl+Y'],
    group: 'Edit',
    perform: (ed) => {
      if (ed.store.redo()) ed.setMessage('Redone');
    },
    keyTest: (k) => mod(k) && ((k.shiftKey && k.key.toLowerCase() === 'z') || k.key.toLowerCase() === 'y'),
    enabled: (ed) => ed.store.canRedo,
  },
  {
    name: 'delete',
    label: 'Delete',
    keys: 'Delete',
    altKeys: ['Backspace'],
    group: 'Edit',
    enabled: hasSelection,
    perform: (ed) => {
      const sel = ed.ui.selection;
      const r = deleteSelection(ed.figure, sel);
      ed.setFigure(r.figure);
      ed.select(r.selection);
      const n = sel.handles.length || sel.items.length;
      const what = sel.handles.length ? 'point' : 'item';
      ed.setMessage(`Deleted ${n} ${what}${n === 1 ? '' : 's'}`);
    },
    keyTest: (k) => !mod(k) && (k.key === 'Delete' || k.key === 'Backspace'),
  },
  {
    name: 'selectAll',
    label: 'Select all',
    keys: 'Ctrl+A',
    group: 'Edit',
    perform: (ed) => ed.select({ items: ed.figure.items.map((_, i) => i), handles: [] }),
    keyTest: (k) => mod(k) && k.key.toLowerCase() === 'a',
  },
  {
    name: 'deselect',
    label: 'Select nothing',
    keys: 'Escape',
    group: 'Edit',
    perform: (ed) => {
      if (ed.ui.tool !== 'select') ed.setTool('select');
      else ed.select(EMPTY_SELECTION);
    },
    keyTest: (k) => k.key === 'Escape',
  },
  {
    name: 'duplicate',
    label: 'Duplicate',
    keys: 'Ctrl+D',
    group: 'Edit',
    enabled: hasSelection,
    perform: (ed) => {
      const s = ed.ui.grid.step * 2;
      const r = duplicate(ed.figure, ed.ui.selection, s, -s);
      ed.setFigure(r.figure);
      ed.select(r.selection);
    },
    keyTest: (k) => mod(k) && k.key.toLowerCase() === 'd',
  },
  {
    name: 'nudge',
    label: 'Nudge (Shift: 10 steps)',
    keys: 'Arrows',
    group: 'Edit',
    enabled: hasSelection,
    perform: (ed, { dx, dy }) => {
      const step = ed.ui.grid.step;
      ed.setFigure(moveSelection(ed.figure, ed.ui.selection, dx * step, dy * step));
    },
    keyTest: (k) => !mod(k) && ARROWS.has(k.key),
    keyArg: (k) => {
      const [dx, dy] = ARROWS.get(k.key) ?? [0, 0];
      const n = k.shiftKey ? 10 : 1;
      return { dx: dx * n, dy: dy * n };
    },
  },
  { name: 'style', label: 'Set style', group: 'Edit', perform: applyStyle },
  {
    name: 'parameterization',
    label: 'Parameterization',
    group: 'Curve',
    perform: (ed, p) => {
      const sel = selectedSplines(ed);
      if (sel.length) ed.setFigure(setParameterization(ed.figure, sel, p));
      else ed.set({ parameterization: p });
    },
  },
  {
    name: 'point.set',
    label: 'Set a point',
    group: 'Edit',
    perform: (ed, { item, h, x, y }) => {
      const it = ed.figure.items[item];
      if (!it || !Number.isFinite(x) || !Number.isFinite(y)) return;
      const [ox, oy] = itemOffset(ed.figure, it);
      applyTyped(
        ed,
        updateItem(ed.figure, item, (i) => setHandle(i, h, x + ox, y + oy)),
      );
    },
  },
  {
    name: 'item.set',
    label: 'Change an item',
    group: 'Edit',
    perform: (ed, { item, patch }) => {
      const it = ed.figure.items[item];
      if (!it) return;
      // the next label starts with this text only once it is taken (a refused one is not)
      const taken = applyTyped(
        ed,
        updateItem(ed.figure, item, () => ({ ...it, ...patch }) as Item),
      );
      if (taken && 'text' in patch && typeof patch.text === 'string') ed.lastLabelText = patch.text;
    },
  },
  {
    name: 'picture',
    label: 'Picture size, unit and origin',
    group: 'Edit',
    perform: (ed, patch) => {
      applyTyped(ed, { ...ed.figure, ...patch });
    },
  },
];
