/**
 * The interface every tool implements (a small state machine fed with pointer and key events),
 * and `ToolContext`, the part of the editor a tool sees.
 */
import type { Figure } from '../../figure/types.js';
import type { DocPoint, ScreenPoint } from '../coords.js';
import type { EditorHost } from '../host.js';
import type { HandleRef, Selection, ToolName, UiState } from '../state.js';

/** A pointer event as the editor receives it (screen coordinates in CSS pixels of the canvas). */
export interface PointerInput {
  x: number;
  y: number;
  /** 0 main, 1 middle, 2 secondary. */
  button?: number;
  shiftKey?: boolean;
  altKey?: boolean;
  ctrlKey?: boolean;
  metaKey?: boolean;
  pointerId?: number;
  pointerType?: 'mouse' | 'pen' | 'touch' | string;
}

/** A key event (a subset of KeyboardEvent's fields). */
export interface KeyInput {
  key: string;
  code?: string;
  shiftKey?: boolean;
  altKey?: boolean;
  ctrlKey?: boolean;
  metaKey?: boolean;
  repeat?: boolean;
}

/** A pointer event with its point in both coordinate systems. */
export interface ToolEvent extends PointerInput {
  screen: ScreenPoint;
  doc: DocPoint;
}

/** What a tool wants drawn on the overlay while it works. */
export interface ToolOverlay {
  /** A curve being drawn, in figure coordinates, with the pointer as its tentative next point. */
  draft?: { type: 'spline' | 'polyline' | 'marks'; points: number[]; closed: boolean; cursor: [number, number] | null };
  /** A marquee rectangle in figure coordinates. */
  marquee?: [number, number, number, number];
}

/**
 * What a tool may see and do: read the figure and the UI state it depends on, change the
 * figure (inside a transaction for a drag: `mark`, `setFigure`s, `commit` or
 * `cancelTransaction`), the selection and the status line, and ask the geometry questions of
 * the view. The editor implements it; tools never see the whole editor.
 */
export interface ToolContext {
  readonly figure: Figure;
  readonly ui: Readonly<Pick<UiState, 'selection' | 'kind' | 'parameterization' | 'style'>>;
  /** The text the next label starts with (the last one typed). */
  readonly lastLabelText: string;
  readonly host: Pick<EditorHost, 'editLabel'>;
  /** Replace the figure: one undo step, or part of the transaction in progress. */
  setFigure(f: Figure): void;
  /** Start a transaction (a drag): its changes become one undo step. */
  mark(): void;
  /** End the transaction; returns whether it changed the figure. */
  commit(): boolean;
  /** Roll the transaction back. */
  cancelTransaction(): void;
  select(sel: Selection): void;
  setMessage(message: string): void;
  /** The tool's own overlay (its draft, its marquee) changed: repaint the overlay. */
  overlayChanged(): void;
  /** The pointer moved without a press: the hover handle and the coordinate readout follow it. */
  hover(e: ToolEvent): void;
  /** A document point snapped to the grid (unless snapping is off or Alt is held). */
  snapXY(x: number, y: number, e?: PointerInput): [number, number];
  docToScreen(x: number, y: number): ScreenPoint;
  /** The handle under a screen point, or null. */
  hitHandle(p: ScreenPoint, e?: PointerInput): HandleRef | null;
  /** The index of the topmost item under a screen point, or -1. */
  hitItem(p: ScreenPoint, e?: PointerInput): number;
}

/** A tool: a state machine over pointer and key events. */
export interface Tool {
  readonly name: ToolName;
  /** CSS cursor over the canvas. */
  readonly cursor: string;
  /** What the status line says when the tool is chosen. */
  readonly hint?: string;
  /** The state machine's state, for tests and the status line. */
  readonly state: string;
  /** Whether the tool is taking typed text now (a typed point): Space is then a character, not a pan. */
  readonly typing?: boolean;
  /** Called when the tool becomes active. */
  enter?(ed: ToolContext): void;
  /** Called when another tool is chosen: finish or drop drafts. */
  exit?(ed: ToolContext): void;
  down(ed: ToolContext, e: ToolEvent): void;
  move(ed: ToolContext, e: ToolEvent): void;
  up(ed: ToolContext, e: ToolEvent): void;
  doubleClick?(ed: ToolContext, e: ToolEvent): void;
  /** Returns true when the tool used the key. */
  key?(ed: ToolContext, k: KeyInput): boolean;
  /** Escape: abandon what is in progress; returns true if there was something. */
  cancel(ed: ToolContext): boolean;
  overlay?(): ToolOverlay | null;
}

/** Pixels the pointer must travel before a press becomes a drag. */
export const DRAG_THRESHOLD = 3;

/** Whether the pointer has moved far enough from its press to be a drag. */
export function dragged(a: ScreenPoint, b: ScreenPoint): boolean {
  return Math.hypot(a.x - b.x, a.y - b.y) > DRAG_THRESHOLD;
}
