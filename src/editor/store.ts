/**
 * The document store: the Figure and its history.
 *
 * Figures are immutable values (changes build a new Figure sharing the untouched items), so a
 * history entry is just the Figure as it was. As in tldraw, changes are recorded between marks:
 * `mark()` on pointer down, `set()` freely while dragging, `commit()` on pointer up makes the
 * whole drag one undo step, and `cancel()` (Escape) rolls back to the mark.
 */
import type { Figure } from '../figure/types.js';

/**
 * Called after each change: `figure` says whether the document changed; otherwise only the
 * history did (a transaction began or ended, so what Undo and Redo can do changed).
 */
export type StoreListener = (change: { figure: boolean }) => void;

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
    if (this.marked !== null) return;
    this.marked = this.current;
    this.emit(false);
  }

  /** Replace the document. Outside a transaction this is one undo step by itself. */
  set(figure: Figure): void {
    if (figure === this.current) return;
    if (this.marked === null) this.push(this.current);
    this.current = figure;
    this.emit(true);
  }

  /** End the transaction; returns whether it changed the document (and so made an undo step). */
  commit(): boolean {
    const before = this.marked;
    if (before === null) return false;
    this.marked = null;
    const changed = before !== this.current;
    if (changed) this.push(before);
    this.emit(false);
    return changed;
  }

  /** Roll back to the mark and end the transaction. */
  cancel(): void {
    const before = this.marked;
    if (before === null) return;
    this.marked = null;
    const changed = before !== this.current;
    this.current = before;
    this.emit(changed);
  }

  undo(): boolean {
    if (this.marked !== null) this.cancel();
    const prev = this.undoStack.pop();
    if (!prev) return false;
    this.redoStack.push(this.current);
    this.current = prev;
    this.emit(true);
    return true;
  }

  redo(): boolean {
    if (this.marked !== null) this.cancel();
    const next = this.redoStack.pop();
    if (!next) return false;
    this.undoStack.push(this.current);
    this.current = next;
    this.emit(true);
    return true;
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

  private emit(figure: boolean): void {
    for (const fn of this.listeners) fn({ figure });
  }
}
