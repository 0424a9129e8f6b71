/**
 * The context menu's contents, headless: the selection's actions (or, with nothing under the
 * pointer, the figure's), built from the action list by name, so an action added elsewhere is
 * listed by adding its name here. A name with no action (yet) is left out, and so is an action
 * that cannot run now. The page draws the entries (ui/context-menu.ts); the tests read them.
 */
import type { ScreenPoint } from './coords.js';
import { screenPoint } from './coords.js';
import type { ActionContext, AnyAction } from './actions/action.js';
import { itemBounds } from './arrange.js';
import { selectedItems } from './ops.js';
import { EMPTY_SELECTION } from './state.js';
import type { KeyInput, ToolContext } from './tools/tool.js';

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
 * A right-click at a screen point: an item under it that is not selected becomes the selection
 * (as in Figma and Inkscape; one already selected keeps the whole selection, so several items
 * can be aligned from the menu), nothing under it selects nothing; then the menu opens there.
 */
export function openMenuAt(ed: MenuContext & Pick<ToolContext, 'hitHandle' | 'hitItem'>, p: ScreenPoint): void {
  const handle = ed.hitHandle(p);
  const hit = handle ? handle.item : ed.hitItem(p);
  if (hit < 0) ed.select(EMPTY_SELECTION);
  else if (!selectedItems(ed.ui.selection).includes(hit)) ed.select({ items: [hit], handles: [] });
  ed.host.openMenu?.(currentMenu(ed), p);
}

/**
 * The menu from the keyboard (the ContextMenu key, Shift+F10): it opens by the selection (the
 * centre of what its items draw, kept inside the viewport), or in the middle of the canvas.
 */
export function openMenuFromKeys(ed: MenuContext & Pick<ToolContext, 'docToScreen'>): void {
  const { width, height } = ed.ui.viewport;
  let at = screenPoint(width / 2, height / 2);
  const boxes = itemBounds(ed.scene, selectedItems(ed.ui.selection)).filter((b) => b !== null);
  if (boxes.length) {
    const x = (Math.min(...boxes.map((b) => b.x0)) + Math.max(...boxes.map((b) => b.x1))) / 2;
    const y = (Math.min(...boxes.map((b) => b.y0)) + Math.max(...boxes.map((b) => b.y1))) / 2;
    const s = ed.docToScreen(x, y);
    at = screenPoint(Math.min(Math.max(s.x, 0), width), Math.min(Math.max(s.y, 0), height));
  }
  ed.host.openMenu?.(currentMenu(ed), at);
}

/** Run a menu entry's action by name (if it still exists and can run); returns whether it ran. */
export function runEntry(ed: MenuContext, name: string): boolean {
  const a = ed.actions.find((x) => x.name === name);
  if (!a || !runnable(ed, a)) return false;
  // the menu lists actions that take no argument; one that takes one gets undefined and ignores it
  (a.perform as (ed: ActionContext, arg: undefined) => void)(ed, undefined);
  return true;
}

/** The keys that open the menu: the ContextMenu key, Shift+F10. */
export const menuKey = (k: KeyInput): boolean =>
  k.key === 'ContextMenu' || (k.key === 'F10' && !!k.shiftKey && !k.ctrlKey && !k.metaKey && !k.altKey);
