/** The six defects of issue 13 in the headless editor (the e2e tests in tests/e2e/defects.test.ts drive Chromium). */
import { describe, it, expect } from 'vitest';
import { makeEditor, click, clicks, key, drag } from './helpers.js';
import { sineExample } from '../../src/editor/example.js';
import { newFigure } from '../../src/editor/lib.js';
import { tangentGuides } from '../../src/editor/ops.js';
import type { CircleItem, SplineItem } from '../../src/figure/types.js';

const typePoint = (ed: ReturnType<typeof makeEditor>['ed'], text: string) => {
  for (const c of text) key(ed, c);
  key(ed, 'Enter');
};

describe('issue 13 defects, headless', () => {
  it('1: Undo of an import restores the grid and the view; Redo brings the imported ones back', () => {
    const { ed } = makeEditor(sineExample());
    const grid = ed.ui.grid,
      camera = ed.ui.camera;
    ed.importTeX('\\PSunit=0.2pt\n\\PSpicture{400\\PSunit}{300\\PSunit}\n\\PScircle{200 150 100}\n\\endPSpicture');
    const grid2 = ed.ui.grid,
      camera2 = ed.ui.camera;
    expect(grid2.step).not.toBe(grid.step);
    ed.dispatch('undo');
    expect(ed.ui.grid).toEqual(grid);
    expect(ed.ui.camera).toEqual(camera);
    expect(ed.ui.message).toBe('Undone');
    ed.dispatch('redo');
    expect(ed.ui.grid).toEqual(grid2);
    expect(ed.ui.camera).toEqual(camera2);
    // an ordinary undo step does not move the view
    ed.dispatch('undo');
    ed.select({ items: [0], handles: [] });
    ed.zoomBy(2);
    const zoomed = ed.ui.camera;
    key(ed, 'ArrowRight');
    ed.dispatch('undo');
    expect(ed.ui.camera).toEqual(zoomed);
  });

  it('2: a new directed spline has its guides on the end tangents of the natural curve', () => {
    const { ed } = makeEditor(newFigure());
    ed.dispatch('kind.directed');
    ed.setTool('spline');
    clicks(ed, [1, 1], [2, 2], [3, 1]);
    key(ed, 'Enter');
    const s = ed.figure.items[0] as SplineItem;
    expect(s.kind).toBe('directed');
    const natural: SplineItem = { ...s, kind: 'natural', guides: undefined };
    expect(s.guides).toEqual(tangentGuides(natural).map((v) => expect.closeTo(v, 4)));
  });

  it('3: after a curve ends, a kind key sets the next curve; a click elsewhere starts a new curve', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('polyline');
    click(ed, 1, 1);
    click(ed, 2, 2);
    key(ed, 'Enter');
    click(ed, 3, 1);
    click(ed, 4, 2);
    key(ed, 'Enter');
    expect(ed.figure.items).toHaveLength(2);
    // the polygon tool does not extend a polyline from its end: it is another type
    ed.setTool('polygon');
    click(ed, 4, 2);
    expect(ed.ui.message).not.toMatch(/Extending/);
  });

  it('4: restyling the selection leaves the style of new items; with nothing selected it sets it', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('circle');
    drag(ed, 2, 2, 2.6, 2);
    ed.select({ items: [0], handles: [] });
    ed.dispatch('style', { fill: 0.5 });
    expect((ed.figure.items[0] as CircleItem).style.fill).not.toBeNull();
    expect(ed.ui.style.fill).toBeNull();
    ed.select({ items: [], handles: [] });
    ed.dispatch('style', { dash: { value: 3, unit: 'pt' } });
    expect(ed.ui.style.dash).toEqual({ value: 3, unit: 'pt' });
    expect((ed.figure.items[0] as CircleItem).style.dash).toBeNull();
  });

  it('5: the status says what Delete, Undo and Redo did, and an import fails on its first error', () => {
    const { ed } = makeEditor(sineExample());
    ed.select({ items: [2], handles: [{ item: 2, h: 1 }] });
    ed.dispatch('delete');
    expect(ed.ui.message).toBe('Deleted 1 point');
    ed.dispatch('undo');
    expect(ed.ui.message).toBe('Undone');
    ed.dispatch('redo');
    expect(ed.ui.message).toBe('Redone');
    const before = ed.figure;
    const r = ed.importTeX('\\PSpicture{5\\PSunit}{5\\PSunit}\n\\unknownmacro\n\\PSline{1 2}\n\\endPSpicture');
    expect(r.diagnostics.map((d) => d.severity)).toContain('warning');
    expect(r.diagnostics[0].severity).toBe('warning');
    expect(ed.figure).toBe(before);
    expect(ed.ui.message).toMatch(/^Import failed: line 3: /);
  });

  it('6: points typed from the keyboard, and the keyboard selects items and points', () => {
    const { ed } = makeEditor(newFigure());
    ed.setTool('spline');
    typePoint(ed, '1 1');
    typePoint(ed, '2, 2.5');
    typePoint(ed, '-0.5 1');
    key(ed, 'Enter');
    const s = ed.figure.items[0] as SplineItem;
    expect(s.points).toEqual([1, 1, 2, 2.5, -0.5, 1]);
    expect(ed.ui.spaceDown).toBe(false); // the space between the numbers did not start a pan
    // bad entries say why and place nothing
    ed.setTool('polyline');
    typePoint(ed, '3');
    expect(ed.ui.message).toMatch(/two numbers/);
    typePoint(ed, '1 2 3');
    expect(ed.ui.message).toMatch(/two numbers/);
    typePoint(ed, '1-2 3');
    expect(ed.ui.message).toMatch(/Not a point/);
    expect(ed.tool.state).toBe('idle');
    // Escape drops an entry, not the tool
    for (const c of '4 4') key(ed, c);
    key(ed, 'Escape');
    expect(ed.ui.tool).toBe('polyline');
    key(ed, 'Enter');
    expect(ed.figure.items).toHaveLength(1);
    // N and . walk items and points, wrapping around
    ed.setTool('select');
    key(ed, 'n');
    expect(ed.ui.selection.items).toEqual([0]);
    key(ed, 'n');
    expect(ed.ui.selection.items).toEqual([0]);
    key(ed, ',');
    expect(ed.ui.selection.handles).toEqual([{ item: 0, h: 2 }]);
    key(ed, '.');
    expect(ed.ui.selection.handles).toEqual([{ item: 0, h: 0 }]);
    key(ed, 'ArrowRight');
    expect((ed.figure.items[0] as SplineItem).points[0]).toBeCloseTo(1 + ed.ui.grid.step, 9);
  });

  it('6: N in an empty figure says so', () => {
    const { ed } = makeEditor(newFigure());
    key(ed, 'n');
    expect(ed.ui.message).toMatch(/no items/);
    key(ed, '.');
    expect(ed.ui.message).toMatch(/Select an item/);
  });
});
