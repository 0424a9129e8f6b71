/**
 * The document store: the Figure and its history.
 *
 * Figures are immutable values (changes build a new Figure sharing the untouched items), so a
 * history entry is just the Figure as it was. As in tldraw, changes are recorded between marks:
 * `mark()` on pointer down, `set()` freely while dragging, `commit()` on pointer up makes the
 * whole drag one undo step, and `cancel()` (Escape) rolls back to the mark.
 */
import type { Figure } from '../figure/types.js';

/** Called after each change of the document. */
export type StoreListener = (figure: Figure) => void;

/** How many undo steps are kept. */
export const HISTORY_LIMIT = 500;

/** The document and its undo history, recorded between marks. */
export class DocStore {
  private current: Figure;
  private undoStack: Figure[] = [];
  private redoStack: Figure[] = [];
  private marked: Figure | null = null;
  private listeners = new Set<StoreListener>();

  constructor(figure: Figure) {
    this.current = figure;
  }

  /** The document now. */
  get figure(): Figure {
    return this.current;
  }

  /** Whether a transaction (mark ... commit/cancel) is open. */
  get inTransaction(): boolean {
    return this.marked !== null;
  }

  get canUndo(): boolean {
    return this.undoStack.length > 0 && this.marked === null;
  }

  get canRedo(): boolean {
    return this.redoStack.length > 0 && this.marked === null;
  }

  /** Start a transaction: changes until `commit()` become one undo step. */
  mark(): void {
    if (this.marked === null) this.marked = this.current;
  }

  /** Replace the document. Outside a transaction this is one undo step by itself. */
  set(figure: Figure): void {
    if (figure === this.current) return;
    if (this.marked === null) this.push(this.current);
    this.current = figure;
    this.emit();
  }

  /** End the transaction; returns whether it changed the document (and so made an undo step). */
  commit(): boolean {
    const before = this.marked;
    this.marked = null;
    if (before === null || before === this.current) return false;
    this.push(before);
    return true;
  }

  /** Roll back to the mark and end the transaction. */
  cancel(): void {
    const before = this.marked;
    this.marked = null;
    if (before !== null && before !== this.current) {
      this.current = before;
      this.emit();
    }
  }

  undo(): boolean {
    if (this.marked !== null) this.cancel();
    const prev = this.undoStack.pop();
    if (!prev) return false;
    this.redoStack.push(this.current);
    this.current = prev;
    this.emit();
    return true;
  }

  redo(): boolean {
    if (this.marked !== null) this.cancel();
    const next = this.redoStack.pop();
    if (!next) return false;
    this.undoStack.push(this.current);
    this.current = next;
    this.emit();
    return true;
  }

  /** Forget the history (used when a saved figure is restored at start-up). */
  clearHistory(): void {
    this.undoStack = [];
    this.redoStack = [];
  }

  /** Number of undo steps available (for tests and the status line). */
  get undoDepth(): number {
    return this.undoStack.length;
  }

  subscribe(fn: StoreListener): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  private push(figure: Figure): void {
    this.undoStack.push(figure);
    if (this.undoStack.length > HISTORY_LIMIT) this.undoStack.shift();
    this.redoStack = [];
  }

  private emit(): void {
    for (const fn of this.listeners) fn(this.current);
  }
}
