/** The interface every tool implements: a small state machine fed with pointer and key events. */
import type { DocPoint, ScreenPoint } from '../coords.js';
import type { Editor } from '../editor.js';
import type { ToolName } from '../state.js';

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

/** A tool: a state machine over pointer and key events. */
export interface Tool {
  readonly name: ToolName;
  /** CSS cursor over the canvas. */
  readonly cursor: string;
  /** What the status line says when the tool is chosen. */
  readonly hint?: string;
  /** The state machine's state, for tests and the status line. */
  readonly state: string;
  /** Called when the tool becomes active. */
  enter?(ed: Editor): void;
  /** Called when another tool is chosen: finish or drop drafts. */
  exit?(ed: Editor): void;
  down(ed: Editor, e: ToolEvent): void;
  move(ed: Editor, e: ToolEvent): void;
  up(ed: Editor, e: ToolEvent): void;
  doubleClick?(ed: Editor, e: ToolEvent): void;
  /** Returns true when the tool used the key. */
  key?(ed: Editor, k: KeyInput): boolean;
  /** Escape: abandon what is in progress; returns true if there was something. */
  cancel(ed: Editor): boolean;
  overlay?(): ToolOverlay | null;
}

/** Pixels the pointer must travel before a press becomes a drag. */
export const DRAG_THRESHOLD = 3;

/** Whether the pointer has moved far enough from its press to be a drag. */
export function dragged(a: ScreenPoint, b: ScreenPoint): boolean {
  return Math.hypot(a.x - b.x, a.y - b.y) > DRAG_THRESHOLD;
}
