import { describe, it, expect } from 'vitest';
import { DocStore, HISTORY_LIMIT } from '../../src/editor/store.js';
import { createFigure } from '../../src/figure/index.js';
import type { Figure } from '../../src/figure/types.js';

const fig = (w: number): Figure => createFigure({ width: { value: w, unit: 'PSunit' } });

describe('DocStore', () => {
  it('records one undo step per set outside a transaction', () => {
    const s = new DocStore(fig(1));
    s.set(fig(2));
    s.set(fig(3));
    expect(s.undoDepth).toBe(2);
    s.undo();
    expect(s.figure.width.value).toBe(2);
    s.undo();
    expect(s.figure.width.value).toBe(1);
    expect(s.undo()).toBe(false);
    s.redo();
    s.redo();
    expect(s.figure.width.value).toBe(3);
    expect(s.redo()).toBe(false);
  });

  it('makes all changes between mark and commit one step', () => {
    const s = new DocStore(fig(1));
    s.mark();
    for (let w = 2; w <= 10; w++) s.set(fig(w));
    expect(s.canUndo).toBe(false); // not while the transaction is open
    expect(s.commit()).toBe(true);
    expect(s.undoDepth).toBe(1);
    s.undo();
    expect(s.figure.width.value).toBe(1);
  });

  it('cancel rolls back to the mark and records nothing', () => {
    const s = new DocStore(fig(1));
    s.mark();
    s.set(fig(5));
    s.cancel();
    expect(s.figure.width.value).toBe(1);
    expect(s.undoDepth).toBe(0);
    expect(s.inTransaction).toBe(false);
  });

  it('a transaction without change makes no step; a new change clears redo', () => {
    const s = new DocStore(fig(1));
    s.mark();
    expect(s.commit()).toBe(false);
    s.set(fig(2));
    s.undo();
    expect(s.canRedo).toBe(true);
    s.set(fig(3));
    expect(s.canRedo).toBe(false);
  });

  it('keeps at most HISTORY_LIMIT steps and notifies listeners', () => {
    const s = new DocStore(fig(0));
    let calls = 0;
    s.subscribe(() => calls++);
    for (let i = 1; i <= HISTORY_LIMIT + 20; i++) s.set(fig(i));
    expect(s.undoDepth).toBe(HISTORY_LIMIT);
    expect(calls).toBe(HISTORY_LIMIT + 20);
  });
});

describe('DocStore notifications', () => {
  it('tell a change of the document from a change of the history alone', () => {
    const s = new DocStore(fig(1));
    const got: boolean[] = [];
    s.subscribe((c) => got.push(c.figure));
    s.mark(); // Undo is off during a transaction
    s.set(fig(2));
    s.commit(); // and on again
    s.mark();
    s.cancel(); // nothing changed since the mark
    s.undo();
    expect(got).toEqual([false, true, false, false, false, true]);
  });
});
