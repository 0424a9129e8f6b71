/**
 * Snapping to other items, headless: a dragged point, a dragged item and a placed point land
 * exactly on another item's point, end or centre within a few pixels, before the grid; Alt and
 * the toggle turn it off; the marker says what was snapped to; one index per drag.
 */
import { describe, it, expect } from 'vitest';
import { makeEditor, key, click, down, move, up, drag } from './helpers.js';
import { newFigure } from '../../src/editor/lib.js';
import { defaultStyle } from '../../src/figure/style.js';
import type { Figure, Item } from '../../src/figure/types.js';
import { ObjectSnap, describeHandle, SNAP_PX } from '../../src/editor/snapping.js';

const style = () => defaultStyle();
const pts = (f: Figure, i: number) => (f.items[i] as { points: number[] }).points;

/** A polyline whose end is off the grid (3.137, 2.071), a circle, an arc and a label, and a spline to drag. */
function figure(): Figure {
  const items: Item[] = [
    { type: 'polyline', closed: false, points: [1, 1, 3.137, 2.071], style: style() },
    { type: 'circle', x: 7.0123, y: 4.0456, r: 0.5, style: style() },
    { type: 'arc', x: 2.5, y: 4.5, r: 0.5, start: 0, end: 90, style: style() },
    { type: 'label', align: 'center', text: 'x', x: 8.333, y: 1.111, style: style() },
    { type: 'spline', kind: 'natural', parameterization: 'uniform', points: [4, 1, 5, 2, 6, 1], style: style() },
  ];
  return { ...newFigure(), items };
}

/** A document distance of `px` screen pixels. */
const px = (ed: ReturnType<typeof makeEditor>['ed'], n: number) => n / ed.ui.camera.zoom;

describe('snapping to other items', () => {
  it('a dragged point lands exactly on another item\u2019s end within a few pixels, before the grid', () => {
    const { ed } = makeEditor(figure());
    const d = px(ed, 4);
    drag(ed, 6, 1, 3.137 + d, 2.071 - d);
    expect(pts(ed.figure, 4).slice(4)).toEqual([3.137, 2.071]);
    expect(ed.store.undoDepth).toBe(1);
    expect(ed.ui.snapTarget).toBeNull(); // the marker goes with the drag
    // farther than the snap radius: the grid
    key(ed, 'z', { ctrlKey: true });
    const far = px(ed, SNAP_PX * 3);
    drag(ed, 6, 1, 3.137 + far, 2.071);
    const [x, y] = pts(ed.figure, 4).slice(4);
    expect([x, y]).not.toEqual([3.137, 2.071]);
    const step = ed.ui.grid.step;
    expect(Math.abs(x / step - Math.round(x / step))).toBeLessThan(1e-9);
  });

  it('the marker shows what it snapped to while dragging: centres, arc ends, label points', () => {
    const { ed } = makeEditor(figure());
    const d = px(ed, 3);
    down(ed, 6, 1);
    move(ed, 6.5, 2);
    move(ed, 7.0123 + d, 4.0456);
    expect(ed.ui.snapTarget).toEqual({ x: 7.0123, y: 4.0456, what: 'centre of circle 2' });
    move(ed, 3, 4.5 + d);
    expect(ed.ui.snapTarget).toEqual({ x: 3, y: 4.5, what: 'start of arc 3' });
    move(ed, 8.333, 1.111 - d);
    expect(ed.ui.snapTarget?.what).toBe('reference point of label 4');
    move(ed, 9, 5.5);
    expect(ed.ui.snapTarget).toBeNull();
    up(ed, 9, 5.5);
  });

  it('with Alt held it does not snap (neither to items nor to the grid)', () => {
    const { ed } = makeEditor(figure());
    const d = px(ed, 4);
    drag(ed, 6, 1, 3.137 + d, 2.071, { altKey: true });
    const [x] = pts(ed.figure, 4).slice(4);
    expect(x).not.toBe(3.137);
    expect(x).toBeCloseTo(3.137 + d, 3);
    expect(ed.ui.snapTarget).toBeNull();
  });

  it('the toggle (Shift+S, in the View settings) turns it off; the grid still snaps', () => {
    const { ed } = makeEditor(figure());
    expect(ed.ui.grid.objects).toBe(true);
    expect(key(ed, 'S', { shiftKey: true })).toBe(true);
    expect(ed.ui.grid.objects).toBe(false);
    expect(ed.ui.message).toBe('Not snapping to other items');
    const d = px(ed, 4);
    drag(ed, 6, 1, 3.137 + d, 2.071);
    const [x, y] = pts(ed.figure, 4).slice(4);
    const step = ed.ui.grid.step;
    expect(Math.abs(x / step - Math.round(x / step))).toBeLessThan(1e-9);
    expect(Math.abs(y / step - Math.round(y / step))).toBeLessThan(1e-9);
    ed.dispatch('snapObjects');
    expect(ed.ui.grid.objects).toBe(true);
  });

  it('snaps with the grid off too, and not to the dragged item\u2019s own points', () => {
    const { ed } = makeEditor(figure());
    ed.dispatch('snap');
    expect(ed.ui.grid.snap).toBe(false);
    const d = px(ed, 3);
    // point 3 of the spline towards its own point 2 (5, 2): no snap there
    drag(ed, 6, 1, 5 + d, 2 + d);
    const [x] = pts(ed.figure, 4).slice(4);
    expect(x).toBeCloseTo(5 + d, 3);
    expect(x).not.toBe(5);
  });

  it('a dragged item moves so that its point nearest the pointer lands on another item\u2019s point', () => {
    const { ed } = makeEditor(figure());
    // pressed on the circle's top, its centre is its nearest handle: the centre comes to the polyline's end
    const d = px(ed, 3);
    drag(ed, 7.0123, 4.5456, 3.137 + d, 2.571 + d);
    expect(ed.ui.selection.items).toEqual([1]);
    expect(ed.figure.items[1]).toMatchObject({ x: 3.137, y: 2.071, r: 0.5 });
    expect(ed.store.undoDepth).toBe(1);
  });

  it('a new point placed by the spline tool snaps; the draft cursor shows it', () => {
    const { ed } = makeEditor(figure());
    key(ed, 's');
    const d = px(ed, 4);
    click(ed, 1.4, 5.4);
    move(ed, 7.0123 - d, 4.0456);
    expect(ed.ui.snapTarget?.what).toBe('centre of circle 2');
    click(ed, 7.0123 - d, 4.0456);
    click(ed, 3.137, 2.071 + d);
    key(ed, 'Enter');
    expect(pts(ed.figure, 5)).toEqual([1.4, 5.4, 7.0123, 4.0456, 3.137, 2.071]);
    // Alt places it off both
    key(ed, 's');
    click(ed, 1.5, 3.5, { altKey: true });
    click(ed, 7.0123 - d, 4.0456, { altKey: true });
    click(ed, 5, 5.5, { altKey: true });
    key(ed, 'Enter');
    expect(pts(ed.figure, 6)[2]).toBeCloseTo(7.0123 - d, 3);
  });

  it('the circle tool snaps its centre onto another item\u2019s point', () => {
    const { ed } = makeEditor(figure());
    key(ed, 'o');
    const d = px(ed, 3);
    drag(ed, 3.137 + d, 2.071 - d, 4, 3);
    expect(ed.figure.items[5]).toMatchObject({ type: 'circle', x: 3.137, y: 2.071 });
  });

  it('the pointer leaving the canvas clears the marker', () => {
    const { ed } = makeEditor(figure());
    key(ed, 'l');
    move(ed, 3.137, 2.071);
    expect(ed.ui.snapTarget).not.toBeNull();
    ed.pointerLeave();
    expect(ed.ui.snapTarget).toBeNull();
  });
});

describe('the snap index', () => {
  it('is built once per drag, not per move', () => {
    const snap = new ObjectSnap();
    const f = figure();
    const none = new Set<number>();
    for (let k = 0; k < 50; k++) snap.find(f, none, 3 + k * 0.001, 2, 0.1, true);
    expect(snap.builds).toBe(1);
    // a changed figure during the drag does not rebuild it (the moving items are left out anyway)
    snap.find({ ...f }, none, 3, 2, 0.1, true);
    expect(snap.builds).toBe(1);
    snap.reset();
    snap.find(f, none, 3, 2, 0.1, false);
    snap.find(f, none, 3, 2, 0.1, false);
    expect(snap.builds).toBe(2);
    // outside a drag: a new figure, other items left out or another radius rebuild it
    snap.find({ ...f }, none, 3, 2, 0.1, false);
    snap.find(f, new Set([0]), 3, 2, 0.1, false);
    snap.find(f, new Set([0]), 3, 2, 0.2, false);
    expect(snap.builds).toBe(5);
  });

  it('finds the nearest point across cell borders, as a scan of every point would', () => {
    const items: Item[] = [];
    let seed = 7;
    const rnd = () => Math.round(((seed = (seed * 16807) % 2147483647) / 2147483647) * 1e5) / 1e4;
    for (let k = 0; k < 200; k++) items.push({ type: 'marks', mark: 'ps', points: [rnd(), rnd()], style: style() });
    const f: Figure = { ...newFigure(), items };
    const snap = new ObjectSnap();
    const r = 0.3;
    for (let q = 0; q < 500; q++) {
      const x = rnd(),
        y = rnd();
      let best: [number, number] | null = null,
        bd = r * r;
      for (const it of items) {
        const [px, py] = (it as { points: number[] }).points;
        const d = (px - x) ** 2 + (py - y) ** 2;
        if (d <= bd) {
          bd = d;
          best = [px, py];
        }
      }
      const t = snap.find(f, new Set(), x, y, r, false);
      expect(t ? [t.x, t.y] : null).toEqual(best);
    }
    expect(snap.builds).toBe(1);
  });

  it('names what a point is', () => {
    const f = figure();
    expect(describeHandle(f.items[0], 0, 0)).toBe('start of polyline 1');
    expect(describeHandle(f.items[0], 0, 1)).toBe('end of polyline 1');
    expect(describeHandle(f.items[4], 4, 1)).toBe('point 2 of spline 5');
    expect(describeHandle({ ...f.items[0], closed: true } as Item, 0, 0)).toBe('point 1 of polygon 1');
    expect(describeHandle(f.items[2], 2, 2)).toBe('end of arc 3');
    expect(describeHandle(f.items[1], 1, 1)).toBe('rim point of circle 2');
  });
});
