/**
 * What an action is (as in Excalidraw: every user command is an object that toolbar buttons,
 * shortcuts, menus and the inspector all dispatch), the argument each takes, and
 * `ActionContext`, the part of the editor an action sees.
 */
import type { Figure, Item, Parameterization, SplineKind, Style } from '../../figure/types.js';
import type { Scene } from '../../figure/scene.js';
import type { EditorHost } from '../host.js';
import type { ImportResult } from '../io.js';
import type { ExportFormat, ToolName, UiState } from '../state.js';
import type { AlignEdge, Axis, OrderMove } from '../arrange-types.js';
import type { DocStore } from '../store.js';
import type { KeyInput, Tool, ToolContext } from '../tools/tool.js';

/** The argument of each action; `void`: it takes none. */
export type ActionArgs = { [T in ToolName as `tool.${T}`]: void } & { [K in SplineKind as `kind.${K}`]: void } & {
  [M in OrderMove as `order.${M}`]: void;
} & { [E in AlignEdge as `align.${E}`]: void } & { [A in Axis as `distribute.${A}`]: void } & {
  undo: void;
  redo: void;
  delete: void;
  selectAll: void;
  deselect: void;
  duplicate: void;
  selectNext: void;
  selectPrevious: void;
  pointNext: void;
  pointPrevious: void;
  /** Grid steps to move the selection by (an arrow key: one; with Shift: ten). */
  nudge: { dx: number; dy: number };
  /** A style change, for the selection or (nothing selected) the style of new items. */
  style: Partial<Style>;
  parameterization: Parameterization;
  /** A point typed into the points table, in figure coordinates. */
  'point.set': { item: number; h: number; x: number; y: number };
  /** Fields of one item typed into the inspector (a label's text, a circle's radius ...). */
  'item.set': { item: number; patch: Partial<Item> };
  picture: Partial<Pick<Figure, 'width' | 'height' | 'unit' | 'origin'>>;
  zoomFit: void;
  zoomIn: void;
  zoomOut: void;
  zoomActual: void;
  grid: void;
  snap: void;
  snapObjects: void;
  /** Open the context menu from the keyboard (at the selection, or the canvas's centre). */
  contextMenu: void;
  gridStep: number;
  controlPolygon: void;
  comb: void;
  new: void;
  /** An example: its name and TeX (null: the built-in sine curve). */
  example: { name: string; tex: string | null };
  import: void;
  openDocument: void;
  share: void;
  history: void;
  copy: void;
  copySelection: void;
  cut: void;
  paste: void;
  download: void;
  format: ExportFormat;
  precision: number;
  help: void;
};

/** The name of an action. */
export type ActionName = keyof ActionArgs;

/** The names of the actions that take no argument (toolbar buttons, shortcuts). */
export type PlainActionName = { [K in ActionName]: ActionArgs[K] extends void ? K : never }[ActionName];

/** What `dispatch(name, ...)` takes after the name: the argument, or nothing. */
export type ActionArgList<K extends ActionName> = ActionArgs[K] extends void ? [] : [arg: ActionArgs[K]];

/**
 * What an action may see and do: all a tool may, and the whole UI state, the history, the
 * current tool, the view, the host page, the whole figure replaced (New, Import, an example)
 * and the export text.
 */
export interface ActionContext extends ToolContext {
  readonly ui: Readonly<UiState>;
  readonly store: Pick<DocStore, 'undo' | 'redo' | 'canUndo' | 'canRedo'>;
  readonly tool: Tool;
  readonly scene: Scene;
  readonly host: EditorHost;
  /** Every action (the context menu lists some of them by name). */
  readonly actions: readonly AnyAction[];
  lastLabelText: string;
  /** Change the UI state (repainting what the change shows on). */
  set(patch: Partial<UiState>): void;
  setTool(name: ToolName): void;
  fit(): void;
  zoomBy(factor: number): void;
  /** Replace the whole figure as one undo step, and fit the view. */
  replaceFigure(f: Figure): void;
  /** Import PSpicture TeX; on any error the figure stays as it is. */
  importTeX(source: string): ImportResult;
  /** The export text in the panel's format. */
  exportText(): string;
}

/** A user command: what buttons, shortcuts and menus dispatch. */
export interface Action<K extends ActionName = ActionName> {
  readonly name: K;
  readonly label: string;
  /** The shortcut as shown to the user, if any. */
  readonly keys?: string;
  /** Other keys that do the same, listed beside `keys` in the shortcut list. */
  readonly altKeys?: readonly string[];
  /** Group for the shortcut list. */
  readonly group: 'Tools' | 'Curve' | 'Edit' | 'Arrange' | 'View' | 'File';
  perform(ed: ActionContext, arg: ActionArgs[K]): void;
  /** Whether a key is this action's shortcut. */
  keyTest?(k: KeyInput, ed: ActionContext): boolean;
  /** The argument the shortcut's key gives, for an action that takes one. */
  keyArg?(k: KeyInput): ActionArgs[K];
  /** For toggles: whether it is on now. */
  checked?(ed: ActionContext): boolean;
  enabled?(ed: ActionContext): boolean;
}

/** Any one action (the list of all holds these). */
export type AnyAction = { [K in ActionName]: Action<K> }[ActionName];

/** Ctrl or Cmd. */
export const mod = (k: KeyInput): boolean => !!(k.ctrlKey || k.metaKey);

/** A key pressed alone (Shift aside), case-insensitive. */
export const plain = (k: KeyInput, key: string): boolean => !mod(k) && !k.altKey && k.key.toLowerCase() === key;
