import { describe, it, expect } from 'vitest';
import { makeEditor, click, drag, down, move, key } from '../helpers.js';
import type { ArcItem, CircleItem, LabelItem, MarksItem } from '../../../src/figure/types.js';
import { newFigure } from '../../../src/editor/lib.js';
import { validateFigure } from '../../../src/figure/validate.js';

describe('shape tools', () => {
  it('circle: drag from the centre to the rim', () => {
    const { ed } = makeEditor(newFigure());
    key(ed, 'o');
    drag(ed, 3, 3, 5, 3);
    expect(ed.figure.items[0]).toMatchObject({ type: 'circle', x: 3, y: 3, r: 2 });
    expect(ed.store.undoDepth).toBe(1);
    expect(ed.ui.selection.items).toEqual([0]);
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.items.length).toBe(0);
  });

  it('a circle drag cancelled with Escape leaves nothing', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('circle');
    down(ed, 3, 3);
    move(ed, 4, 4);
    expect(ed.figure.items.length).toBe(1);
    key(ed, 'Escape');
    expect(ed.figure.items.length).toBe(0);
    expect(ed.store.undoDepth).toBe(0);
  });

  it('a drag that snaps back onto its start makes no arrow, circle or arc (an arrow with one point broke export)', () => {
    const { ed } = makeEditor(newFigure());
    expect(ed.ui.grid.step).toBe(0.2);
    for (const t of ['r', 'o', 'a']) {
      key(ed, t);
      drag(ed, 2, 2, 2.07, 2.02); // past the drag threshold, snapped back to (2, 2)
      if (t === 'a') click(ed, 3, 3);
      expect(ed.figure.items, t).toEqual([]);
      expect(ed.store.undoDepth).toBe(0);
      expect(ed.ui.message).toMatch(/Drag/);
    }
    expect(() => ed.exportText('tex')).not.toThrow();
    key(ed, 'r');
    drag(ed, 2, 2, 2.15, 2); // snapped one step on: an arrow
    expect(ed.figure.items[0]).toMatchObject({ type: 'arrow', points: [2, 2, 2.2, 2] });
  });

  it('a click without a drag makes no circle and gives a hint', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('circle');
    click(ed, 3, 3);
    expect(ed.figure.items.length).toBe(0);
    expect(ed.ui.message).toMatch(/Drag/);
  });

  it("an arrow's tip dragged or nudged onto its tail stays an arrow (two equal points broke export)", () => {
    const { ed } = makeEditor(newFigure());
    key(ed, 'r');
    drag(ed, 1, 1, 2, 1);
    key(ed, 'v');
    drag(ed, 2, 1, 1, 1); // the tip onto the tail
    expect(validateFigure(ed.figure)).toEqual([]);
    expect(ed.figure.items[0]).toMatchObject({ type: 'arrow', points: [1, 1, 2, 1] });
    ed.select({ items: [0], handles: [{ item: 0, h: 1 }] });
    for (let i = 0; i < 5; i++) key(ed, 'ArrowLeft');
    expect(validateFigure(ed.figure)).toEqual([]);
    expect((ed.figure.items[0] as { points: number[] }).points[2]).toBe(1.2); // stops a step before the tail
  });

  it('arc: drag to the start, then click at the end angle, one undo step', () => {
    const { ed } = makeEditor(newFigure());
    key(ed, 'a');
    drag(ed, 5, 3, 7, 3); // radius 2, start angle 0
    expect(ed.tool.state).toBe('sweeping');
    move(ed, 5, 5);
    click(ed, 5, 5); // 90 degrees
    const a = ed.figure.items[0] as ArcItem;
    expect(a).toMatchObject({ type: 'arc', x: 5, y: 3, r: 2, start: 0, end: 90 });
    expect(ed.store.undoDepth).toBe(1);
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.items.length).toBe(0);
  });

  it('arrow: drag from the tail to the tip', () => {
    const { ed } = makeEditor(newFigure());
    key(ed, 'r');
    drag(ed, 1, 1, 4, 2);
    expect(ed.figure.items[0]).toMatchObject({ type: 'arrow', points: [1, 1, 4, 2] });
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.items.length).toBe(0);
  });

  it('label: a click places a label and asks the page to edit its text', () => {
    const { ed, host } = makeEditor(newFigure());
    key(ed, 't');
    click(ed, 2, 2);
    const l = ed.figure.items[0] as LabelItem;
    expect(l).toMatchObject({ type: 'label', x: 2, y: 2, text: '$x$' });
    expect(host.calls).toContain('editLabel:0');
    ed.dispatch('item.set', { item: 0, patch: { text: '$\\alpha$' } });
    expect((ed.figure.items[0] as LabelItem).text).toBe('$\\alpha$');
    key(ed, 'z', { ctrlKey: true });
    expect((ed.figure.items[0] as LabelItem).text).toBe('$x$');
  });

  it('label: a refused text (an open % comment) is not what the next label starts with', () => {
    const { ed } = makeEditor(newFigure());
    key(ed, 't');
    click(ed, 2, 2);
    ed.dispatch('item.set', { item: 0, patch: { text: '50% off' } });
    expect(ed.ui.message).toMatch(/^Not applied: /);
    expect((ed.figure.items[0] as LabelItem).text).toBe('$x$');
    click(ed, 4, 4);
    expect((ed.figure.items[1] as LabelItem).text).toBe('$x$');
    ed.dispatch('item.set', { item: 1, patch: { text: '50\\% off' } });
    click(ed, 6, 6);
    expect((ed.figure.items[2] as LabelItem).text).toBe('50\\% off');
  });

  it('marks: clicks in a row make one \\PSmark list; Enter starts a new one', () => {
    const { ed } = makeEditor(newFigure());
    key(ed, 'm');
    click(ed, 1, 1);
    click(ed, 2, 1);
    expect((ed.figure.items[0] as MarksItem).points).toEqual([1, 1, 2, 1]);
    key(ed, 'Enter');
    click(ed, 3, 3);
    expect(ed.figure.items.length).toBe(2);
    key(ed, 'z', { ctrlKey: true });
    key(ed, 'z', { ctrlKey: true });
    expect((ed.figure.items[0] as MarksItem).points).toEqual([1, 1]);
    // Escape ends the list too, in the marks tool; the Undo button while adding undoes a click
    click(ed, 4, 4);
    key(ed, 'Escape');
    expect(ed.ui.tool).toBe('marks');
    click(ed, 5, 5);
    click(ed, 6, 5);
    ed.dispatch('undo');
    expect(ed.figure.items.map((i) => (i as MarksItem).points)).toEqual([
      [1, 1],
      [4, 4],
      [5, 5],
    ]);
  });

  it('whole items move with the select tool: a circle by its rim', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('circle');
    drag(ed, 3, 3, 4, 3);
    ed.setTool('select');
    ed.select({ items: [], handles: [] });
    // Grab the circle's body at its top (not a handle) and move it.
    drag(ed, 3, 4, 5, 5);
    expect(ed.figure.items[0]).toMatchObject({ x: 5, y: 4, r: 1 } as Partial<CircleItem>);
  });
});
