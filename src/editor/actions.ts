/**
 * Every user command as an action object (as in Excalidraw): toolbar buttons, keyboard
 * shortcuts, menus and the inspector all dispatch these, so each has one implementation.
 */
import type { Figure, Item, LabelItem, Parameterization, SplineKind, Style } from '../figure/types.js';
import type { Editor } from './editor.js';
import {
  deleteSelection,
  duplicate,
  moveSelection,
  selectedItems,
  setKind,
  setParameterization,
  setStyle,
  updateItem,
} from './ops.js';
import { setHandle, itemOffset } from './items.js';
import { EXPORT_FORMATS, TOOL_NAMES } from './state.js';
import type { ToolName } from './state.js';
import type { KeyInput } from './tools/tool.js';
import { newFigure } from './lib.js';
import { validateFigure, validateStyle } from '../figure/validate.js';
import { sineExample } from './example.js';
import { BackendLoading } from './io.js';
import { checkSetting } from './settings.js';

/** A user command: what buttons, shortcuts and menus dispatch. */
export interface Action {
  name: string;
  label: string;
  /** The shortcut as shown to the user, if any. */
  keys?: string;
  /** Group for the shortcut list. */
  group: 'Tools' | 'Curve' | 'Edit' | 'View' | 'File';
  perform(ed: Editor, arg?: unknown): void;
  keyTest?(k: KeyInput, ed: Editor): boolean;
  /** For toggles: whether it is on now. */
  checked?(ed: Editor): boolean;
  enabled?(ed: Editor): boolean;
}

const mod = (k: KeyInput) => !!(k.ctrlKey || k.metaKey);
const plain = (k: KeyInput, key: string) => !mod(k) && !k.altKey && k.key.toLowerCase() === key;

const TOOL_KEYS: Record<ToolName, string> = {
  select: 'v',
  spline: 's',
  polyline: 'l',
  polygon: 'p',
  circle: 'o',
  arc: 'a',
  arrow: 'r',
  label: 't',
  marks: 'm',
};
const TOOL_LABELS: Record<ToolName, string> = {
  select: 'Select',
  spline: 'Spline',
  polyline: 'Polyline',
  polygon: 'Polygon',
  circle: 'Circle',
  arc: 'Arc',
  arrow: 'Arrow',
  label: 'Label',
  marks: 'Marks',
};

const toolActions: Action[] = TOOL_NAMES.map((t) => ({
  name: `tool.${t}`,
  label: TOOL_LABELS[t],
  keys: TOOL_KEYS[t].toUpperCase(),
  group: 'Tools',
  perform: (ed) => ed.setTool(t),
  keyTest: (k) => plain(k, TOOL_KEYS[t]) && !k.shiftKey,
  checked: (ed) => ed.ui.tool === t,
}));

const KINDS: [SplineKind, string][] = [
  ['natural', 'Natural'],
  ['closed', 'Closed'],
  ['directed', 'Directed'],
  ['parabolic', 'Parabolic'],
];

/** The selected splines, or none. */
export function selectedSplines(ed: Editor): number[] {
  return selectedItems(ed.ui.selection).filter((i) => ed.figure.items[i]?.type === 'spline');
}

const kindActions: Action[] = KINDS.map(([kind, label], n) => ({
  name: `kind.${kind}`,
  label,
  keys: String(n + 1),
  group: 'Curve',
  perform: (ed) => {
    const sel = selectedSplines(ed);
    // With splines selected the kind is theirs; with none it is the kind of new splines.
    if (!sel.length) ed.set({ kind }, { chrome: true });
    if (sel.length) {
      ed.setFigure(setKind(ed.figure, sel, kind));
      ed.setMessage(`${label} spline`);
    } else ed.setMessage(`New splines will be ${label.toLowerCase()}`);
  },
  keyTest: (k) => !mod(k) && !k.altKey && k.key === String(n + 1),
  checked: (ed) => {
    const sel = selectedSplines(ed);
    if (!sel.length) return ed.ui.kind === kind;
    return sel.every((i) => (ed.figure.items[i] as { kind: SplineKind }).kind === kind);
  },
}));

function nudge(ed: Editor, k: KeyInput): void {
  const step = (k.shiftKey ? 10 : 1) * ed.ui.grid.step;
  const dx = k.key === 'ArrowLeft' ? -step : k.key === 'ArrowRight' ? step : 0;
  const dy = k.key === 'ArrowDown' ? -step : k.key === 'ArrowUp' ? step : 0;
  ed.setFigure(moveSelection(ed.figure, ed.ui.selection, dx, dy));
}

const hasSelection = (ed: Editor) => ed.ui.selection.items.length > 0 || ed.ui.selection.handles.length > 0;

/**
 * Apply a typed edit (a number in the inspector or the points table) unless it makes a figure
 * the package cannot take (a coordinate beyond 2^15 - 1, a dimension too large for TeX, a
 * negative size or radius): then say why and leave the figure, and the fields, as they were.
 */
function applyTyped(ed: Editor, f: Figure): boolean {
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

function notApplied(ed: Editor, why: string): void {
  ed.setMessage(`Not applied: ${why}`);
}

/** The export text, or null (said in the status line) while its back end is still loading. */
function exportOrSay(ed: Editor): string | null {
  try {
    return ed.exportText();
  } catch (e) {
    if (!(e instanceof BackendLoading)) throw e;
    ed.setMessage('The exporter is still loading; try again in a moment');
    return null;
  }
}

/** Apply a style patch to the selection, or to the style of new items when nothing is selected. */
function applyStyle(ed: Editor, patch: Partial<Style>): void {
  const items = selectedItems(ed.ui.selection);
  const style = { ...ed.ui.style, ...patch };
  const next = items.length ? setStyle(ed.figure, items, patch) : null;
  const problem = next ? validateFigure(next)[0] : validateStyle(style, ed.figure.unit)[0];
  if (problem) {
    notApplied(ed, problem.message);
    return;
  }
  ed.set({ style }, { chrome: true });
  if (next) ed.setFigure(next);
}

const editActions: Action[] = [
  {
    name: 'undo',
    label: 'Undo',
    keys: 'Ctrl+Z',
    group: 'Edit',
    perform: (ed) => {
      // Undo during a drag or a draft drops just that; the marks tool's list is in the document.
      if (!ed.tool.cancel(ed) || ed.ui.tool === 'marks') ed.store.undo();
    },
    keyTest: (k) => mod(k) && !k.shiftKey && k.key.toLowerCase() === 'z',
    enabled: (ed) => ed.store.canUndo,
  },
  {
    name: 'redo',
    label: 'Redo',
    keys: 'Ctrl+Shift+Z',
    group: 'Edit',
    perform: (ed) => {
      ed.store.redo();
    },
    keyTest: (k) => mod(k) && ((k.shiftKey && k.key.toLowerCase() === 'z') || k.key.toLowerCase() === 'y'),
    enabled: (ed) => ed.store.canRedo,
  },
  {
    name: 'delete',
    label: 'Delete',
    keys: 'Delete',
    group: 'Edit',
    enabled: hasSelection,
    perform: (ed) => {
      const r = deleteSelection(ed.figure, ed.ui.selection);
      ed.setFigure(r.figure);
      ed.select(r.selection);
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
      else ed.select({ items: [], handles: [] });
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
    perform: (ed, k) => nudge(ed, k as KeyInput),
    keyTest: (k) => !mod(k) && k.key.startsWith('Arrow'),
  },
  { name: 'style', label: 'Set style', group: 'Edit', perform: (ed, patch) => applyStyle(ed, patch as Partial<Style>) },
  {
    name: 'parameterization',
    label: 'Parameterization',
    group: 'Curve',
    perform: (ed, p) => {
      const sel = selectedSplines(ed);
      if (!sel.length) ed.set({ parameterization: p as Parameterization }, { chrome: true });
      if (sel.length) ed.setFigure(setParameterization(ed.figure, sel, p as Parameterization));
    },
  },
  {
    name: 'point.set',
    label: 'Set a point',
    group: 'Edit',
    perform: (ed, a) => {
      const { item, h, x, y } = a as { item: number; h: number; x: number; y: number };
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
    perform: (ed, a) => {
      const { item, patch } = a as { item: number; patch: Partial<Item> | Partial<LabelItem> };
      if (!ed.figure.items[item]) return;
      // the next label starts with this text only once it is taken (a refused one is not)
      if (
        applyTyped(
          ed,
          updateItem(ed.figure, item, (i) => ({ ...i, ...patch }) as Item),
        ) &&
        'text' in patch &&
        typeof patch.text === 'string'
      )
        ed.lastLabelText = patch.text;
    },
  },
  {
    name: 'picture',
    label: 'Picture size, unit and origin',
    group: 'Edit',
    perform: (ed, patch) => {
      const p = patch as Partial<Pick<Figure, 'width' | 'height' | 'unit' | 'origin'>>;
      applyTyped(ed, { ...ed.figure, ...p });
    },
  },
];

const view = (
  name: string,
  label: string,
  keys: string,
  key: string,
  field: 'showControlPolygon' | 'showComb',
): Action => ({
  name,
  label,
  keys,
  group: 'View',
  perform: (ed) => ed.set({ [field]: !ed.ui[field] }, { overlay: true, chrome: true }),
  keyTest: (k) => plain(k, key) && !k.shiftKey,
  checked: (ed) => ed.ui[field],
});

const viewActions: Action[] = [
  { name: 'zoomFit', label: 'Fit', keys: 'F', group: 'View', perform: (ed) => ed.fit(), keyTest: (k) => plain(k, 'f') },
  {
    name: 'zoomIn',
    label: 'Zoom in',
    keys: '+',
    group: 'View',
    perform: (ed) => ed.zoomBy(1.25),
    keyTest: (k) => !mod(k) && (k.key === '+' || k.key === '='),
  },
  {
    name: 'zoomOut',
    label: 'Zoom out',
    keys: '-',
    group: 'View',
    perform: (ed) => ed.zoomBy(0.8),
    keyTest: (k) => !mod(k) && k.key === '-',
  },
  {
    name: 'zoomActual',
    label: 'Actual size',
    keys: '0',
    group: 'View',
    perform: (ed) => ed.zoomBy((ed.scene.unitBp * 96) / 72 / ed.ui.camera.zoom),
    keyTest: (k) => !mod(k) && k.key === '0',
  },
  {
    name: 'grid',
    label: 'Show grid',
    keys: 'G',
    group: 'View',
    perform: (ed) => ed.set({ grid: { ...ed.ui.grid, show: !ed.ui.grid.show } }),
    keyTest: (k) => plain(k, 'g') && !k.shiftKey,
    checked: (ed) => ed.ui.grid.show,
  },
  {
    name: 'snap',
    label: 'Snap to grid (Alt bypasses)',
    keys: 'Shift+G',
    group: 'View',
    perform: (ed) => ed.set({ grid: { ...ed.ui.grid, snap: !ed.ui.grid.snap } }, { chrome: true }),
    keyTest: (k) => plain(k, 'g') && !!k.shiftKey,
    checked: (ed) => ed.ui.grid.snap,
  },
  {
    name: 'gridStep',
    label: 'Grid step',
    group: 'View',
    perform: (ed, s) => {
      const step = checkSetting('gridStep', s);
      if (step !== null) ed.set({ grid: { ...ed.ui.grid, step } });
    },
  },
  view('controlPolygon', 'Control polygon', 'H', 'h', 'showControlPolygon'),
  view('comb', 'Curvature comb', 'K', 'k', 'showComb'),
];

const fileActions: Action[] = [
  {
    name: 'new',
    label: 'New',
    group: 'File',
    perform: (ed) => {
      if (
        ed.figure.items.length &&
        !ed.host.confirm('Discard the current figure and start a new one? (Undo brings it back.)')
      )
        return;
      ed.replaceFigure(newFigure());
      ed.setMessage('New figure');
    },
  },
  {
    name: 'example',
    label: 'Open an example',
    group: 'File',
    perform: (ed, a) => {
      const { name, tex } = a as { name: string; tex: string | null };
      if (
        ed.figure.items.length &&
        !ed.host.confirm('Replace the current figure with the example? (Undo brings it back.)')
      )
        return;
      if (tex === null) {
        ed.replaceFigure(sineExample());
        ed.setMessage(`Example: ${name}`);
      } else if (ed.importTeX(tex).figure) ed.setMessage(`Example: ${name}`);
    },
  },
  {
    name: 'import',
    label: 'Import',
    keys: 'Ctrl+O',
    group: 'File',
    perform: (ed) => ed.host.openImport(),
    keyTest: (k) => mod(k) && k.key.toLowerCase() === 'o',
  },
  { name: 'share', label: 'Share link', group: 'File', perform: (ed) => ed.host.share() },
  { name: 'history', label: 'Recent figures', group: 'File', perform: (ed) => ed.host.openHistory() },
  {
    name: 'copy',
    label: 'Copy',
    keys: 'Ctrl+Shift+C',
    group: 'File',
    perform: (ed) => {
      const text = exportOrSay(ed);
      if (text !== null) {
        ed.host.copyText(text);
        ed.setMessage('Copied to the clipboard');
      }
    },
    keyTest: (k) => mod(k) && !!k.shiftKey && k.key.toLowerCase() === 'c',
  },
  {
    name: 'download',
    label: 'Download',
    keys: 'Ctrl+S',
    group: 'File',
    perform: (ed) => {
      const f = EXPORT_FORMATS.find((x) => x.id === ed.ui.exportFormat)!;
      const name = ed.ui.exportFormat === 'tikz' ? 'figure-tikz' : 'figure';
      const text = exportOrSay(ed);
      if (text !== null) ed.host.download(`${name}.${f.ext}`, text, f.mime);
    },
    keyTest: (k) => mod(k) && k.key.toLowerCase() === 's',
  },
  {
    name: 'format',
    label: 'Export format',
    group: 'File',
    perform: (ed, f) => {
      const exportFormat = checkSetting('exportFormat', f);
      if (exportFormat !== null) ed.set({ exportFormat }, { chrome: true, doc: true });
    },
  },
  {
    name: 'precision',
    label: 'Precision',
    group: 'File',
    perform: (ed, p) => {
      const precision = checkSetting('precision', p);
      if (precision !== null) ed.set({ precision }, { chrome: true, doc: true });
    },
  },
  {
    name: 'help',
    label: 'Keyboard shortcuts',
    keys: '?',
    group: 'View',
    perform: (ed) => ed.host.showHelp(),
    keyTest: (k) => k.key === '?',
  },
];

/** Every action of the editor, in the order the shortcut list shows them. */
export const ACTIONS: readonly Action[] = [
  ...toolActions,
  ...kindActions,
  ...editActions,
  ...viewActions,
  ...fileActions,
];
