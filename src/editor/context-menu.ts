/**
 * The context menu's contents, headless: the selection's actions (or, with nothing under the
 * pointer, the figure's), built from the action list by name, so an action added elsewhere is
 * listed by adding its name here. A name with no action (yet) is left out, and so is an action
 * that cannot run now. The page draws the entries (ui/context-menu.ts, a chunk loaded on the
 * first menu, with this file); the tests read them.
 */
import type { ScreenPoint } from './coords.js';
import { screenPoint } from './coords.js';
import type { ActionContext, AnyAction } from './actions/action.js';
import { handleCoords } from './items.js';
import { selectedItems } from './ops.js';
import { EMPTY_SELECTION } from './state.js';
import type { ToolContext } from './tools/tool.js';

/** One line of the menu: an action to run, or a separator. */
export type MenuEntry =
  | { readonly name: string; readonly label: string; readonly keys?: string; readonly checked?: boolean }
  | { readonly separator: true };

/** What the menu shows, and which of its two lists it is. */
export interface Menu {
  readonly title: 'Selection' | 'Figure';
  readonly entries: readonly MenuEntry[];
}

/** The clipboard's actions (the names the clipboard branch gives them). */
const CLIPBOARD = ['cut', 'copySelection', 'paste'];

/** The selection's menu, by action name; '-' separates groups. */
export const SELECTION_MENU: readonly string[] = [
  ...CLIPBOARD,
  'duplicate',
  'delete',
  '-',
  'order.front',
  'order.forward',
  'order.backward',
  'order.back',
  '-',
  'align.left',
  'align.center',
  'align.right',
  'align.top',
  'align.middle',
  'align.bottom',
  'distribute.horizontal',
  'distribute.vertical',
  '-',
  'kind.natural',
  'kind.closed',
  'kind.directed',
  'kind.parabolic',
];

/** The figure's menu, with nothing under the pointer. */
export const FIGURE_MENU: readonly string[] = ['paste', 'selectAll', '-', 'zoomFit', 'grid', 'snap', 'snapObjects'];

/** What the menu needs of the editor. */
export type MenuContext = ActionContext;

/** Whether an action can run now. */
const runnable = (ed: ActionContext, a: AnyAction) => a.enabled?.(ed) ?? true;

/** The kinds are the selection's only when a spline is selected (otherwise they set new curves' kind). */
function fits(ed: ActionContext, name: string): boolean {
  if (!name.startsWith('kind.')) return true;
  return selectedItems(ed.ui.selection).some((i) => ed.figure.items[i]?.type === 'spline');
}

/** The entries for a list of names: the actions that exist and can run, separators between groups. */
export function menuEntries(ed: MenuContext, names: readonly string[]): MenuEntry[] {
  const out: MenuEntry[] = [];
  for (const name of names) {
    if (name === '-') {
      if (out.length && !('separator' in out[out.length - 1])) out.push({ separator: true });
      continue;
    }
    const a = ed.actions.find((x) => x.name === name);
    if (!a || !runnable(ed, a) || !fits(ed, name)) continue;
    out.push({ name, label: a.label, keys: a.keys, checked: a.checked?.(ed) });
  }
  if (out.length && 'separator' in out[out.length - 1]) out.pop();
  return out;
}

/** The menu for the current selection (its actions), or the figure's when nothing is selected. */
export function currentMenu(ed: MenuContext): Menu {
  const any = ed.ui.selection.items.length > 0 || ed.ui.selection.handles.length > 0;
  return any
    ? { title: 'Selection', entries: menuEntries(ed, SELECTION_MENU) }
    : { title: 'Figure', entries: menuEntries(ed, FIGURE_MENU) };
}

/**
 * The menu to open and where. At a right-clicked point: an item under it that is not selected
 * becomes the selection (as in Figma and Inkscape; one already selected keeps the whole
 * selection, so several items can be aligned from the menu), nothing under it selects nothing.
 * From the keys (`at` null: the ContextMenu key, Shift+F10): by the selection (the centre of
 * its items' points, kept inside the viewport), or in the middle of the canvas.
 */
export function contextMenuFor(
  ed: MenuContext & Pick<ToolContext, 'hitHandle' | 'hitItem' | 'docToScreen'>,
  at: ScreenPoint | null,
): { menu: Menu; at: ScreenPoint } {
  if (at) {
    const handle = ed.hitHandle(at);
    const hit = handle ? handle.item : ed.hitItem(at);
    if (hit < 0) ed.select(EMPTY_SELECTION);
    else if (!selectedItems(ed.ui.selection).includes(hit)) ed.select({ items: [hit], handles: [] });
    return { menu: currentMenu(ed), at };
  }
  return { menu: currentMenu(ed), at: selectionCentre(ed) };
}

/** The middle of the selected items' points on screen (inside the viewport), or of the viewport. */
function selectionCentre(ed: MenuContext & Pick<ToolContext, 'docToScreen'>): ScreenPoint {
  const { width, height } = ed.ui.viewport;
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  for (const i of selectedItems(ed.ui.selection)) {
    const it = ed.figure.items[i];
    const xy = it ? handleCoords(ed.figure, it).xy : [];
    for (let k = 0; k < xy.length; k += 2) {
      x0 = Math.min(x0, xy[k]);
      x1 = Math.max(x1, xy[k]);
      y0 = Math.min(y0, xy[k + 1]);
      y1 = Math.max(y1, xy[k + 1]);
    }
  }
  if (!(x0 <= x1)) return screenPoint(width / 2, height / 2);
  const s = ed.docToScreen((x0 + x1) / 2, (y0 + y1) / 2);
  return screenPoint(Math.min(Math.max(s.x, 0), width), Math.min(Math.max(s.y, 0), height));
}

/** Run a menu entry's action by name (if it still exists and can run); returns whether it ran. */
export function runEntry(ed: MenuContext, name: string): boolean {
  const a = ed.actions.find((x) => x.name === name);
  if (!a || !runnable(ed, a)) return false;
  // the menu lists actions that take no argument; one that takes one gets undefined and ignores it
  (a.perform as (ed: ActionContext, arg: undefined) => void)(ed, undefined);
  return true;
}
