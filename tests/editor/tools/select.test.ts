import { describe, it, expect } from 'vitest';
import { makeEditor, click, dblclick, drag, down, move, up, key, mulberry32 } from '../helpers.js';
import { sineExample } from '../../../src/editor/example.js';
import type { SplineItem, ArrowItem } from '../../../src/figure/types.js';
import { splinePath } from '../../../src/editor/lib.js';

const SPLINE = 2;
const pts = (ed: ReturnType<typeof makeEditor>['ed']) => (ed.figure.items[SPLINE] as SplineItem).points;

describe('select tool', () => {
  it('a click on a point selects the point; a click on a curve selects the curve; empty space clears', () => {
    const { ed } = makeEditor(sineExample());
    const p = pts(ed);
    click(ed, p[6], p[7]);
    expect(ed.ui.selection.handles).toEqual([{ item: SPLINE, h: 3 }]);
    const path = splinePath(ed.figure.items[SPLINE] as SplineItem).data;
    // A point on the curve between two points (segment 4, t = 0.5).
    const k = 2 + 6 * 4;
    const x = 0.125 * path[k - 2] + 0.375 * path[k] + 0.375 * path[k + 2] + 0.125 * path[k + 4];
    const y = 0.125 * path[k - 1] + 0.375 * path[k + 1] + 0.375 * path[k + 3] + 0.125 * path[k + 5];
    click(ed, x, y);
    expect(ed.ui.selection).toEqual({ items: [SPLINE], handles: [] });
    click(ed, 3, 1.1);
    expect(ed.ui.selection.items).toEqual([]);
  });

  it('a drag moves a point onto the grid, as one undo step', () => {
    const { ed } = makeEditor(sineExample());
    const before = pts(ed).slice();
    drag(ed, before[2], before[3], before[2] + 0.5, before[3] + 0.3);
    expect(pts(ed).slice(2, 4)).toEqual([1.2, 1]);
    expect(pts(ed).slice(4)).toEqual(before.slice(4));
    expect(ed.store.undoDepth).toBe(1);
    key(ed, 'z', { ctrlKey: true });
    expect(pts(ed)).toEqual(before);
    key(ed, 'z', { ctrlKey: true, shiftKey: true });
    expect(pts(ed).slice(2, 4)).toEqual([1.2, 1]);
  });

  it('recomputes from the drag start: a wandering drag back to the start changes nothing', () => {
    const { ed } = makeEditor(sineExample());
    const before = pts(ed).slice();
    const rnd = mulberry32(7);
    down(ed, before[6], before[7], { altKey: true });
    for (let i = 0; i < 200; i++)
      move(ed, before[6] + (rnd() - 0.5) * 3, before[7] + (rnd() - 0.5) * 2, { altKey: true });
    move(ed, before[6], before[7], { altKey: true });
    up(ed, before[6], before[7], { altKey: true });
    expect(pts(ed)).toEqual(before);
  });

  it('Alt bypasses snapping', () => {
    const { ed } = makeEditor(sineExample());
    const p = pts(ed).slice();
    drag(ed, p[2], p[3], p[2] + 0.5123, p[3], { altKey: true });
    expect(pts(ed)[2]).toBeCloseTo(p[2] + 0.5123, 2);
    expect(Math.abs(pts(ed)[2] / 0.2 - Math.round(pts(ed)[2] / 0.2))).toBeGreaterThan(0.01);
  });

  it('Escape during a drag restores the figure and leaves no undo step', () => {
    const { ed } = makeEditor(sineExample());
    const before = ed.figure;
    down(ed, pts(ed)[2], pts(ed)[3]);
    move(ed, 3, 0.5);
    move(ed, 3.5, 0.7);
    expect(ed.figure).not.toBe(before);
    key(ed, 'Escape');
    expect(ed.figure).toBe(before);
    up(ed, 3.5, 0.7);
    expect(ed.store.undoDepth).toBe(0);
    expect(ed.tool.state).toBe('idle');
  });

  it('a drag on a curve body moves the whole item, grabbed point on the grid', () => {
    const { ed } = makeEditor(sineExample());
    const arrow = ed.figure.items[0] as ArrowItem;
    drag(ed, 3, 0, 3.4, 0.4);
    const moved = ed.figure.items[0] as ArrowItem;
    expect(moved.points).toEqual([arrow.points[0] + 0.4, 0.4, arrow.points[2] + 0.4, 0.4]);
    expect(ed.store.undoDepth).toBe(1);
    key(ed, 'z', { metaKey: true });
    expect((ed.figure.items[0] as ArrowItem).points).toEqual(arrow.points);
  });

  it('shift-click adds points, dragging one moves all selected', () => {
    const { ed } = makeEditor(sineExample());
    const p = pts(ed).slice();
    click(ed, p[2], p[3]);
    click(ed, p[4], p[5], { shiftKey: true });
    expect(ed.ui.selection.handles.length).toBe(2);
    drag(ed, p[4], p[5], p[4], p[5] - 0.2, { altKey: true });
    expect(pts(ed)[3]).toBeCloseTo(p[3] - 0.2, 3);
    expect(pts(ed)[5]).toBeCloseTo(p[5] - 0.2, 3);
    // Shift-click again removes a point from the selection.
    click(ed, pts(ed)[2], pts(ed)[3], { shiftKey: true });
    expect(ed.ui.selection.handles).toEqual([{ item: SPLINE, h: 2 }]);
  });

  it('a marquee selects the points inside it', () => {
    const { ed } = makeEditor(sineExample());
    drag(ed, 1.2, 1.15, 3.1, 0.2);
    const hs = ed.ui.selection.handles
      .filter((h) => h.item === SPLINE)
      .map((h) => h.h)
      .sort();
    expect(hs).toEqual([2, 3, 4]);
    expect(ed.tool.overlay?.()).toBeNull();
  });

  it('a double-click on a curve inserts a point on it (nearest point), one undo step', () => {
    const { ed } = makeEditor(sineExample());
    const item = ed.figure.items[SPLINE] as SplineItem;
    const path = splinePath(item).data;
    const k = 2 + 6 * 2; // segment 2, t = 0.5
    const x = 0.125 * path[k - 2] + 0.375 * path[k] + 0.375 * path[k + 2] + 0.125 * path[k + 4];
    const y = 0.125 * path[k - 1] + 0.375 * path[k + 1] + 0.375 * path[k + 3] + 0.125 * path[k + 5];
    const depth = ed.store.undoDepth;
    dblclick(ed, x + 0.01, y + 0.01);
    const after = ed.figure.items[SPLINE] as SplineItem;
    expect(after.points.length).toBe(22);
    // The new point lies on the curve, near where the double-click was.
    expect(Math.hypot(after.points[6] - x, after.points[7] - y)).toBeLessThan(0.03);
    expect(ed.ui.selection.handles).toEqual([{ item: SPLINE, h: 3 }]);
    expect(ed.store.undoDepth).toBe(depth + 1);
    key(ed, 'z', { ctrlKey: true });
    expect((ed.figure.items[SPLINE] as SplineItem).points.length).toBe(20);
  });

  it('Delete removes selected points; Backspace removes a selected item', () => {
    const { ed } = makeEditor(sineExample());
    const p = pts(ed).slice();
    click(ed, p[2], p[3]);
    key(ed, 'Delete');
    expect(pts(ed).length).toBe(18);
    expect(pts(ed).slice(0, 4)).toEqual([p[0], p[1], p[4], p[5]]);
    click(ed, 3, 0); // the t axis
    expect(ed.ui.selection.items).toEqual([0]);
    key(ed, 'Backspace');
    expect(ed.figure.items.length).toBe(5);
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.items.length).toBe(6);
    key(ed, 'z', { ctrlKey: true });
    expect(pts(ed)).toEqual(p);
  });

  it('arrow keys nudge by a grid step, Shift by ten', () => {
    const { ed } = makeEditor(sineExample());
    const p = pts(ed).slice();
    click(ed, p[2], p[3]);
    key(ed, 'ArrowRight');
    expect(pts(ed)[2]).toBeCloseTo(p[2] + 0.2, 9);
    key(ed, 'ArrowUp', { shiftKey: true });
    expect(pts(ed)[3]).toBeCloseTo(p[3] + 2, 9);
    key(ed, 'z', { ctrlKey: true });
    key(ed, 'z', { ctrlKey: true });
    expect(pts(ed)).toEqual(p);
  });

  it('dragging the end point of a directed spline carries its guide', () => {
    const { ed } = makeEditor(sineExample());
    click(ed, 3, 1.1); // nothing
    ed.select({ items: [SPLINE], handles: [] });
    ed.dispatch('kind.directed');
    const item = ed.figure.items[SPLINE] as SplineItem;
    const g = item.guides!;
    drag(ed, item.points[0], item.points[1], item.points[0] + 0.2, item.points[1] + 0.2);
    const after = ed.figure.items[SPLINE] as SplineItem;
    expect(after.guides![0]).toBeCloseTo(g[0] + 0.2, 9);
    expect(after.guides![1]).toBeCloseTo(g[1] + 0.2, 9);
    expect(after.guides![2]).toBe(g[2]);
  });
});
