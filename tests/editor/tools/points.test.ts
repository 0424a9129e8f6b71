import { describe, it, expect } from 'vitest';
import { makeEditor, click, clicks, dblclick, move, key } from '../helpers.js';
import { sineExample } from '../../../src/editor/example.js';
import type { PolylineItem, SplineItem } from '../../../src/figure/types.js';
import { newFigure } from '../../../src/editor/lib.js';
import { defaultStyle } from '../../../src/figure/style.js';
import { validateFigure } from '../../../src/figure/validate.js';

describe('spline tool', () => {
  it('draws a spline click by click; Enter ends it as one undo step', () => {
    const { ed } = makeEditor(newFigure());
    key(ed, 's');
    expect(ed.ui.tool).toBe('spline');
    click(ed, 1, 1);
    click(ed, 2, 3);
    move(ed, 3, 2);
    expect(ed.tool.overlay?.()?.draft?.cursor).toEqual([3, 2]);
    click(ed, 3, 2);
    click(ed, 4, 4);
    expect(ed.figure.items.length).toBe(0); // nothing in the document until it ends
    key(ed, 'Enter');
    const s = ed.figure.items[0] as SplineItem;
    expect(s.type).toBe('spline');
    expect(s.kind).toBe('natural');
    expect(s.points).toEqual([1, 1, 2, 3, 3, 2, 4, 4]);
    // the tool is ready for the next curve: nothing selected, a kind key sets the next kind
    expect(ed.ui.selection.items).toEqual([]);
    expect(ed.store.undoDepth).toBe(1);
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.items.length).toBe(0);
    key(ed, 'y', { ctrlKey: true });
    expect(ed.figure.items.length).toBe(1);
  });

  it('a double-click ends the curve without a doubled point', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('spline');
    click(ed, 1, 1);
    click(ed, 2, 2);
    dblclick(ed, 3, 1);
    expect((ed.figure.items[0] as SplineItem).points).toEqual([1, 1, 2, 2, 3, 1]);
    expect(ed.tool.state).toBe('idle');
  });

  it('a double-click off the grid ends the curve without a doubled point (the snapped point is the last one)', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('polyline');
    click(ed, 1, 1);
    // 0.07 off the 0.2 grid: the snapped point lies more than 4 px from the pointer
    expect(ed.ui.grid.step).toBe(0.2);
    dblclick(ed, 3.07, 0.93);
    expect((ed.figure.items[0] as PolylineItem).points).toEqual([1, 1, 3, 1]);
    ed.setTool('spline');
    click(ed, 1, 3);
    click(ed, 2, 4);
    dblclick(ed, 3.07, 3.07);
    expect((ed.figure.items[1] as SplineItem).points).toEqual([1, 3, 2, 4, 3, 3]);
  });

  it('Ctrl+Z while drawing takes back the last click, not the curve drawn before', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('spline');
    clicks(ed, [1, 1], [2, 2], [3, 1]);
    key(ed, 'Enter');
    clicks(ed, [1, 4], [2, 5], [3, 4]);
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.items.length).toBe(1);
    expect(ed.tool.overlay?.()?.draft?.points).toEqual([1, 4, 2, 5]);
    key(ed, 'z', { ctrlKey: true });
    key(ed, 'z', { ctrlKey: true }); // the last point: the draft is dropped
    expect(ed.tool.state).toBe('idle');
    expect(ed.figure.items.length).toBe(1);
    click(ed, 1, 4);
    ed.dispatch('undo'); // the Undo button drops the draft too, and only the draft
    expect(ed.tool.state).toBe('idle');
    expect(ed.figure.items.length).toBe(1);
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.items.length).toBe(0);
  });

  it('Escape cancels the curve being drawn', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('spline');
    click(ed, 1, 1);
    click(ed, 2, 2);
    key(ed, 'Escape');
    expect(ed.tool.state).toBe('idle');
    key(ed, 'Enter');
    expect(ed.figure.items.length).toBe(0);
    expect(ed.store.undoDepth).toBe(0);
  });

  it('too few points make no curve and say why', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('spline');
    click(ed, 1, 1);
    click(ed, 2, 2);
    key(ed, 'Enter');
    expect(ed.figure.items.length).toBe(0);
    expect(ed.ui.message).toMatch(/at least 3/);
  });

  it('extends a spline from its end point: the first click on it continues the curve', () => {
    const { ed } = makeEditor(sineExample());
    ed.setTool('spline');
    const p = (ed.figure.items[2] as SplineItem).points;
    click(ed, p[p.length - 2], p[p.length - 1]);
    expect(ed.ui.message).toMatch(/Extending the spline/);
    click(ed, 6.8, 0.6);
    key(ed, 'Enter');
    const s = ed.figure.items[2] as SplineItem;
    expect(s.points.length).toBe(22);
    expect(s.points.slice(-2)).toEqual([6.8, 0.6]);
    expect(ed.figure.items.length).toBe(6);
    key(ed, 'z', { ctrlKey: true });
    expect((ed.figure.items[2] as SplineItem).points.length).toBe(20);
  });

  it('extending a directed spline carries its end guide to the new end (the end tangent keeps its direction)', () => {
    const { ed } = makeEditor(newFigure());
    ed.setFigure({
      ...ed.figure,
      items: [
        {
          type: 'spline',
          kind: 'directed',
          parameterization: 'uniform',
          points: [1, 1, 3, 4, 5, 2],
          guides: [0, 0, 6, 3],
          style: defaultStyle(),
        },
      ],
    });
    ed.setTool('spline');
    click(ed, 5, 2);
    click(ed, 7, 3);
    key(ed, 'Enter');
    const s = ed.figure.items[0] as SplineItem;
    expect(s.points).toEqual([1, 1, 3, 4, 5, 2, 7, 3]);
    expect(s.guides).toEqual([0, 0, 8, 4]); // a_{n+1} - a_n as before: (1, 1)
  });

  it('Undo drops selected points that no longer exist (a nudge then wrote NaN into the figure)', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('spline');
    clicks(ed, [1, 1], [3, 4], [5, 2]);
    key(ed, 'Enter');
    click(ed, 5, 2); // extend it by a point, and select that point
    click(ed, 7, 3);
    key(ed, 'Enter');
    ed.select({ items: [0], handles: [{ item: 0, h: 3 }] });
    key(ed, 'z', { ctrlKey: true });
    expect(ed.ui.selection.handles).toEqual([]);
    expect(ed.ui.selection.items).toEqual([0]);
    key(ed, 'ArrowRight');
    expect(validateFigure(ed.figure)).toEqual([]);
    // a guide of a spline no longer directed
    key(ed, '3');
    ed.select({ items: [0], handles: [{ item: 0, h: -1 }] });
    key(ed, 'z', { ctrlKey: true });
    expect(ed.ui.selection.handles).toEqual([]);
    key(ed, 'ArrowRight');
    expect(validateFigure(ed.figure)).toEqual([]);
  });

  it('new splines take the chosen kind', () => {
    const { ed } = makeEditor(newFigure());
    key(ed, '2'); // Closed, with nothing selected: the kind of new splines
    ed.setTool('spline');
    clicks(ed, [1, 1], [3, 1], [2, 3]);
    key(ed, 'Enter');
    expect((ed.figure.items[0] as SplineItem).kind).toBe('closed');
  });

  it('switching tools ends the curve being drawn', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('spline');
    clicks(ed, [1, 1], [3, 1], [2, 3]);
    key(ed, 'v');
    expect(ed.figure.items.length).toBe(1);
  });
});

describe('polyline and polygon tools', () => {
  it('polyline: open \\PSline', () => {
    const { ed } = makeEditor(newFigure());
    key(ed, 'l');
    click(ed, 1, 1);
    click(ed, 2, 1);
    key(ed, 'Enter');
    const p = ed.figure.items[0] as PolylineItem;
    expect(p).toMatchObject({ type: 'polyline', closed: false, points: [1, 1, 2, 1] });
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.items.length).toBe(0);
  });

  it('polygon: closed \\PScline, Backspace drops the last point while drawing', () => {
    const { ed } = makeEditor(newFigure());
    key(ed, 'p');
    clicks(ed, [1, 1], [4, 1], [9, 9], [4, 4]);
    key(ed, 'Backspace');
    key(ed, 'Enter');
    expect(ed.figure.items[0]).toMatchObject({ type: 'polyline', closed: true, points: [1, 1, 4, 1, 9, 9] });
  });

  it('double-click on a polyline inserts a point on its segment', () => {
    const { ed } = makeEditor(newFigure());
    key(ed, 'l');
    click(ed, 1, 1);
    click(ed, 5, 1);
    key(ed, 'Enter');
    key(ed, 'v');
    dblclick(ed, 3, 1.01);
    expect((ed.figure.items[0] as PolylineItem).points).toEqual([1, 1, 3, 1, 5, 1]);
  });
});
