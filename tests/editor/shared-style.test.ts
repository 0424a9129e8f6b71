/**
 * The reader gives the items drawn in one state one frozen style object (src/tex/item-style.ts).
 * These tests hold the figure model to its rule that a style is replaced, never mutated: the
 * reader's styles are shared and frozen, and every editor path that changes a style or an item
 * of a parsed figure leaves the other items' (shared) style as it was.
 */
import { describe, expect, it } from 'vitest';
import { makeEditor, drag, key } from './helpers.js';
import { parseFigure } from '../../src/tex/index.js';
import { defaultStyle } from '../../src/figure/style.js';
import { figureFromJSON, figureToJSON } from '../../src/figure/json.js';
import { cloneFigure } from '../../src/figure/equal.js';
import type { Style } from '../../src/figure/types.js';

const SOURCE = String.raw`\PSpicture{6\PSunit}{4\PSunit}
\PSline{0 0 1 1}\spline{0 0 1 2 3 1 4 3}\PSarrow{0 0 2 0}\CTX{$x$}{1 1}
\setPSlinewidth{2pt}\PScircle{3 3 1}\PSmark{1 1 2 2}
\endPSpicture`;

/** A deep snapshot of a style, to compare after the edits. */
const snapshot = (s: Style): Style => JSON.parse(JSON.stringify(s)) as Style;

describe('shared styles of a parsed figure', () => {
  it('items read in one state share one frozen style, as the state was; a change makes a new one', () => {
    const f = parseFigure(SOURCE);
    const [line, curve, arrow, label, circle, marks] = f.items;
    expect(curve.style).toBe(line.style);
    expect(arrow.style).toBe(line.style);
    expect(label.style).toBe(line.style);
    expect(line.style).toEqual(defaultStyle());
    expect(circle.style).not.toBe(line.style);
    expect(circle.style.lineWidth).toEqual({ value: 2, unit: 'pt' });
    expect(marks.style).toBe(circle.style);
    for (const s of [line.style, circle.style]) {
      expect(Object.isFrozen(s)).toBe(true);
      expect(Object.isFrozen(s.lineWidth)).toBe(true);
      expect(Object.isFrozen(s.markRadius)).toBe(true);
    }
    // a mutation is a TypeError (modules are strict), not a silent change of six items
    expect(() => {
      (line.style as { marks: string }).marks = 'ps';
    }).toThrow(TypeError);
    expect(() => {
      (line.style.lineWidth as { value: number }).value = 3;
    }).toThrow(TypeError);
    expect(line.style).toEqual(defaultStyle());
  });

  it('a group that restores the state gives an equal style, and the reader never lends its own dimensions', () => {
    const f = parseFigure(String.raw`\PSpicture{6\PSunit}{4\PSunit}\PSmarkradius=3pt
{\putPSmarks\PSline{0 0 1 1}}\PSline{0 0 2 2}\PSline{0 0 3 3}\endPSpicture`);
    const [a, b, c] = f.items;
    expect(a.style.marks).toBe('ps');
    expect(b.style.marks).toBe('none');
    expect(c.style).toBe(b.style);
    expect(b.style.markRadius).toEqual({ value: 3, unit: 'pt' });
    expect(Object.isFrozen(b.style.markRadius)).toBe(true);
  });

  it('a style applied to one item of a parsed figure leaves the items sharing its old style unchanged', () => {
    const { ed } = makeEditor(parseFigure(SOURCE));
    const shared = ed.figure.items[0].style;
    const before = snapshot(shared);
    ed.select({ items: [1], handles: [] });
    ed.dispatch('style', { lineWidth: { value: 3, unit: 'pt' }, dash: { value: 2, unit: 'pt' }, marks: 'ps' });
    expect(ed.figure.items[1].style).toMatchObject({ lineWidth: { value: 3, unit: 'pt' }, marks: 'ps' });
    expect(ed.figure.items[0].style).toBe(shared);
    expect(ed.figure.items[2].style).toBe(shared);
    expect(snapshot(shared)).toEqual(before);
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure.items[1].style).toEqual(before);
    expect(ed.exportText('tex')).not.toMatch(/setdash/);
  });

  it('the editor changes items of a parsed figure (select all, nudge, duplicate, kinds, points, drag) without mutating a style', () => {
    const { ed } = makeEditor(parseFigure(SOURCE));
    const styles = [...new Set(ed.figure.items.map((i) => i.style))];
    const before = styles.map(snapshot);
    key(ed, 'a', { ctrlKey: true });
    ed.dispatch('nudge', { dx: 1, dy: 0 });
    ed.dispatch('duplicate');
    ed.select({ items: [1], handles: [] });
    for (const kind of ['closed', 'directed', 'natural'] as const) ed.dispatch(`kind.${kind}`);
    ed.dispatch('parameterization', 'chordal');
    ed.dispatch('point.set', { item: 1, h: 0, x: 0.5, y: 0.5 });
    ed.dispatch('item.set', { item: 3, patch: { text: '$y$' } });
    ed.select({ items: [], handles: [] });
    drag(ed, 2, 1, 2.5, 1.5);
    ed.dispatch('style', { fill: 0.5 });
    expect(ed.ui.message).not.toMatch(/Not applied/);
    expect(styles.map(snapshot)).toEqual(before);
    expect(styles.every((s) => Object.isFrozen(s))).toBe(true);
  });

  it('clone and JSON give each item a style of its own, equal to the shared one', () => {
    const f = parseFigure(SOURCE);
    for (const g of [cloneFigure(f), figureFromJSON(figureToJSON(f))]) {
      expect(g.items[1].style).toEqual(f.items[0].style);
      expect(g.items[1].style).not.toBe(f.items[0].style);
      g.items[1].style.lineWidth = { value: 9, unit: 'pt' };
      expect(f.items[0].style.lineWidth).toEqual({ value: 0.5, unit: 'pt' });
    }
  });
});
