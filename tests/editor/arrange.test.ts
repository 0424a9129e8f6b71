/**
 * Arranging, headless: the stacking order (actions, keys, selection, undo, the TeX written in
 * the new order), align and distribute by drawn bounds, and the context menu's contents.
 */
import { describe, it, expect } from 'vitest';
import { makeEditor, key, click, at } from './helpers.js';
import { newFigure } from '../../src/editor/lib.js';
import { defaultStyle } from '../../src/figure/style.js';
import type { Figure, Item } from '../../src/figure/types.js';
import { alignItems, distributeItems, itemBounds, reorder } from '../../src/editor/arrange-ops.js';
import { resolve } from '../../src/figure/resolve.js';
import { contextMenuFor, currentMenu, runEntry } from '../../src/editor/context-menu.js';
import type { MenuEntry } from '../../src/editor/context-menu.js';

const style = () => defaultStyle();
const circle = (x: number, y: number, r: number): Item => ({ type: 'circle', x, y, r, style: style() });
const line = (...points: number[]): Item => ({ type: 'polyline', closed: false, points, style: style() });
const label = (x: number, y: number, text: string): Item => ({
  type: 'label',
  align: 'center',
  text,
  x,
  y,
  style: style(),
});

/** Four items: two circles, a polyline, a label (A, B, C, D in drawing order). */
function four(): Figure {
  return { ...newFigure(), items: [circle(2, 2, 1), circle(6, 3, 0.5), line(1, 5, 4, 5.5), label(8, 1, 'D')] };
}

/** The TeX's drawing commands in order (circle, line, label), to see the stacking order. */
const order = (tex: string) => [...tex.matchAll(/\\(PScircle|PSline|CTX)\{([^}]*)\}/g)].map((m) => `${m[1]} ${m[2]}`);

const names = (entries: readonly MenuEntry[]) => entries.map((e) => ('separator' in e ? '-' : e.name));

describe('stacking order', () => {
  it('reorder keeps the relative order of several items and moves the selection with them', () => {
    const f = four();
    const sel = { items: [0, 2], handles: [{ item: 2, h: 1 }] };
    const fwd = reorder(f, sel, 'forward');
    expect(fwd.figure.items).toEqual([f.items[1], f.items[0], f.items[3], f.items[2]]);
    expect(fwd.selection).toEqual({ items: [1, 3], handles: [{ item: 3, h: 1 }] });
    const front = reorder(f, sel, 'front');
    expect(front.figure.items).toEqual([f.items[1], f.items[3], f.items[0], f.items[2]]);
    expect(front.selection.items).toEqual([2, 3]);
    const back = reorder(f, { items: [1, 3], handles: [] }, 'back');
    expect(back.figure.items).toEqual([f.items[1], f.items[3], f.items[0], f.items[2]]);
    const bwd = reorder(f, { items: [1, 3], handles: [] }, 'backward');
    expect(bwd.figure.items).toEqual([f.items[1], f.items[0], f.items[3], f.items[2]]);
    // nothing to move: the same figure
    expect(reorder(f, { items: [3], handles: [] }, 'forward').figure).toBe(f);
    expect(reorder(f, { items: [0, 1], handles: [] }, 'back').figure).toBe(f);
    expect(reorder(f, { items: [], handles: [] }, 'front').figure).toBe(f);
  });

  it('Ctrl+] and Ctrl+[ move the selection one place, with Shift to the front or back; the TeX follows; one undo step each', () => {
    const { ed } = makeEditor(four());
    const tex0 = order(ed.exportText('tex'));
    expect(tex0).toEqual(['PScircle 2 2 1', 'PScircle 6 3 0.5', 'PSline 1 5 4 5.5', 'CTX D']);
    ed.select({ items: [0, 1], handles: [] });
    expect(key(ed, ']', { ctrlKey: true })).toBe(true);
    expect(order(ed.exportText('tex'))).toEqual(['PSline 1 5 4 5.5', 'PScircle 2 2 1', 'PScircle 6 3 0.5', 'CTX D']);
    expect(ed.ui.selection.items).toEqual([1, 2]);
    expect(ed.ui.message).toMatch(/Bring forward: 2 items/);
    // Shift+] arrives as '}' on a US keyboard, with the code of ]
    key(ed, '}', { ctrlKey: true, shiftKey: true });
    expect(ed.figure.items.map((i) => i.type)).toEqual(['polyline', 'label', 'circle', 'circle']);
    expect(ed.ui.selection.items).toEqual([2, 3]);
    expect(ed.store.undoDepth).toBe(2);
    key(ed, 'z', { ctrlKey: true });
    expect(order(ed.exportText('tex'))[0]).toBe('PSline 1 5 4 5.5');
    key(ed, 'z', { ctrlKey: true });
    expect(order(ed.exportText('tex'))).toEqual(tex0);
    // back: Ctrl+Shift+[ (as '{'), and Ctrl+[ by its code on another layout
    ed.select({ items: [3], handles: [] });
    ed.keyDown({ key: '{', code: 'BracketLeft', ctrlKey: true, shiftKey: true });
    expect(ed.figure.items[0].type).toBe('label');
    expect(ed.ui.selection.items).toEqual([0]);
    ed.select({ items: [1], handles: [] });
    ed.keyDown({ key: 'ü', code: 'BracketLeft', ctrlKey: true });
    expect(ed.figure.items.map((i) => i.type)).toEqual(['circle', 'label', 'circle', 'polyline']);
  });

  it('a move that would do nothing is not enabled, and its key makes no undo step', () => {
    const { ed } = makeEditor(four());
    ed.select({ items: [3], handles: [] });
    expect(ed.action('order.front')!.enabled!(ed)).toBe(false);
    expect(ed.action('order.back')!.enabled!(ed)).toBe(true);
    key(ed, ']', { ctrlKey: true });
    expect(ed.store.undoDepth).toBe(0);
    ed.select({ items: [], handles: [] });
    expect(ed.action('order.back')!.enabled!(ed)).toBe(false);
  });

  it('the points of a curve stay selected when it moves', () => {
    const { ed } = makeEditor(four());
    ed.select({ items: [2], handles: [{ item: 2, h: 0 }] });
    ed.dispatch('order.back');
    expect(ed.ui.selection).toEqual({ items: [0], handles: [{ item: 0, h: 0 }] });
    expect(ed.figure.items[0].type).toBe('polyline');
  });
});

describe('align and distribute', () => {
  const edges = (f: Figure, items: number[]) => itemBounds(resolve(f), items).map((b) => b!);

  it('aligns left, right, centres, top, bottom and middle by the drawn bounds', () => {
    const f = four();
    const sel = { items: [0, 1, 2], handles: [] };
    const before = edges(f, [0, 1, 2]);
    const x0 = Math.min(...before.map((b) => b.x0)),
      x1 = Math.max(...before.map((b) => b.x1)),
      y0 = Math.min(...before.map((b) => b.y0)),
      y1 = Math.max(...before.map((b) => b.y1));
    const check = (edge: Parameters<typeof alignItems>[3], pick: (b: (typeof before)[0]) => number, want: number) => {
      const r = alignItems(f, resolve(f), sel, edge);
      if ('problem' in r) throw new Error(r.problem);
      for (const b of edges(r.figure, [0, 1, 2])) expect(pick(b)).toBeCloseTo(want, 9);
      // the label was not selected: it stays
      expect(r.figure.items[3]).toBe(f.items[3]);
      return r;
    };
    const left = check('left', (b) => b.x0, x0);
    // circle A and the line start at x = 1 already: only circle B moves, by its centre
    expect(left.figure.items[0]).toBe(f.items[0]);
    expect(left.figure.items[2]).toBe(f.items[2]);
    expect(left.moved).toBe(1);
    expect(left.figure.items[1]).toMatchObject({ x: 1.5, y: 3, r: 0.5 });
    check('right', (b) => b.x1, x1);
    check('center', (b) => (b.x0 + b.x1) / 2, (x0 + x1) / 2);
    check('bottom', (b) => b.y0, y0);
    check('top', (b) => b.y1, y1);
    check('middle', (b) => (b.y0 + b.y1) / 2, (y0 + y1) / 2);
  });

  it('distributes with equal gaps between the boxes; the outermost stay', () => {
    const f: Figure = {
      ...newFigure(),
      items: [circle(1, 1, 0.5), circle(2.2, 3, 1), circle(9, 1, 0.25), line(4, 0, 4.5, 1)],
    };
    const r = distributeItems(f, resolve(f), { items: [0, 1, 2, 3], handles: [] }, 'horizontal');
    if ('problem' in r) throw new Error(r.problem);
    const b = edges(r.figure, [0, 1, 3, 2]); // left to right
    const gaps = [b[1].x0 - b[0].x1, b[2].x0 - b[1].x1, b[3].x0 - b[2].x1];
    expect(gaps[0]).toBeGreaterThan(0);
    for (const g of gaps) expect(g).toBeCloseTo(gaps[0], 9);
    expect(r.figure.items[0]).toBe(f.items[0]);
    expect(r.figure.items[2]).toBe(f.items[2]);
    // vertically: y only
    const v = distributeItems(f, resolve(f), { items: [0, 1, 3], handles: [] }, 'vertical');
    if ('problem' in v) throw new Error(v.problem);
    const vb = edges(v.figure, [0, 3, 1]).sort((a, c) => a.y0 - c.y0);
    expect(vb[1].y0 - vb[0].y1).toBeCloseTo(vb[2].y0 - vb[1].y1, 9);
    expect((v.figure.items[3] as { points: number[] }).points.filter((_, k) => k % 2 === 0)).toEqual([4, 4.5]);
  });

  it('as actions: one undo step; too few items or raw PostScript say why and change nothing', () => {
    const f = four();
    f.items.push({ type: 'ps', code: '0 0 moveto', style: style() });
    const { ed } = makeEditor(f);
    ed.select({ items: [0, 1], handles: [] });
    expect(key(ed, 'a', { altKey: true })).toBe(true);
    expect(ed.ui.message).toBe('Align left edges: moved 1 item');
    expect(ed.store.undoDepth).toBe(1);
    key(ed, 'z', { ctrlKey: true });
    expect(ed.figure).toEqual(f);
    // distribute needs three
    expect(ed.action('distribute.horizontal')!.enabled!(ed)).toBe(false);
    ed.select({ items: [0, 4], handles: [] });
    ed.dispatch('align.top');
    expect(ed.ui.message).toMatch(/Align top edges: select 2 or more items \(raw PostScript has no bounds/);
    expect(ed.store.undoDepth).toBe(0);
    // aligned already: no step
    ed.select({ items: [0, 1], handles: [] });
    ed.dispatch('align.left');
    ed.dispatch('align.left');
    expect(ed.ui.message).toMatch(/already so/);
    expect(ed.store.undoDepth).toBe(1);
    // Alt+Shift+H by its code (a Mac's Alt changes the character)
    ed.select({ items: [0, 1, 2], handles: [] });
    ed.keyDown({ key: 'Ó', code: 'KeyH', altKey: true, shiftKey: true });
    expect(ed.ui.message).toMatch(/^Distribute horizontally/);
  });
});

describe('context menu', () => {
  it('right-click on an item selects it and lists the selection\u2019s actions; on nothing, the figure\u2019s', () => {
    const { ed, host } = makeEditor(four());
    const p = at(ed, 6.5, 3); // on circle B's rim
    ed.pointerDown({ ...p, button: 2, pointerId: 1 });
    // the editor hands the right-clicked point to the page, which opens the menu for it
    expect(host.menus.at(-1)).toEqual(p);
    const m = contextMenuFor(ed, host.menus.at(-1)!);
    expect(ed.ui.selection.items).toEqual([1]);
    expect(m.menu.title).toBe('Selection');
    expect(m.at).toEqual(p);
    const n = names(m.menu.entries);
    expect(n).toContain('duplicate');
    expect(n).toContain('delete');
    expect(n).toContain('order.front');
    // one item: nothing to align; no spline: no kinds
    expect(n.some((x) => x.startsWith('align.') || x.startsWith('kind.'))).toBe(false);
    expect(n[0]).not.toBe('-');
    expect(n.at(-1)).not.toBe('-');
    expect(n.join(' ')).not.toMatch(/- -/);
    // on nothing: the selection goes and the figure's menu opens
    ed.pointerDown({ ...at(ed, 9.5, 5.5), button: 2, pointerId: 1 });
    const fm = contextMenuFor(ed, host.menus.at(-1)!);
    expect(ed.ui.selection.items).toEqual([]);
    expect(fm.menu.title).toBe('Figure');
    expect(names(fm.menu.entries)).toContain('selectAll');
    expect(ed.store.undoDepth).toBe(0);
  });

  it('right-click on a selected item keeps the selection: align and distribute are offered, and run from the menu', () => {
    const { ed, host } = makeEditor(four());
    click(ed, 3, 2); // circle A's rim
    click(ed, 6.5, 3, { shiftKey: true });
    click(ed, 1, 5, { shiftKey: true });
    expect(ed.ui.selection.items).toEqual([0, 1, 2]);
    ed.pointerDown({ ...at(ed, 6.5, 3), button: 2, pointerId: 1 });
    const n = names(contextMenuFor(ed, host.menus.at(-1)!).menu.entries);
    expect(ed.ui.selection.items).toEqual([0, 1, 2]);
    expect(n).toEqual(expect.arrayContaining(['align.left', 'align.bottom', 'distribute.horizontal']));
    expect(runEntry(ed, 'align.left')).toBe(true);
    expect(ed.ui.message).toMatch(/^Align left edges/);
    expect(runEntry(ed, 'no.such')).toBe(false);
  });

  it('the kinds are listed for a selected spline, checked as it is; Shift+F10 and the ContextMenu key open it by the selection', () => {
    const f = four();
    f.items.push({
      type: 'spline',
      kind: 'closed',
      parameterization: 'uniform',
      points: [1, 1, 2, 2, 3, 1],
      style: style(),
    });
    const { ed, host } = makeEditor(f);
    ed.select({ items: [4], handles: [] });
    expect(key(ed, 'F10', { shiftKey: true })).toBe(true);
    expect(host.menus.at(-1)).toBeNull();
    const m = contextMenuFor(ed, null);
    const kinds = m.menu.entries.filter((e) => !('separator' in e) && e.name.startsWith('kind.'));
    expect(kinds.map((e) => !('separator' in e) && [e.name, e.checked])).toEqual([
      ['kind.natural', false],
      ['kind.closed', true],
      ['kind.directed', false],
      ['kind.parabolic', false],
    ]);
    // by the selection: inside the spline's box on screen
    const lo = at(ed, 1, 2.2),
      hi = at(ed, 3, 0.8);
    expect(m.at.x).toBeGreaterThan(lo.x);
    expect(m.at.x).toBeLessThan(hi.x);
    expect(m.at.y).toBeGreaterThan(lo.y);
    expect(m.at.y).toBeLessThan(hi.y);
    ed.select({ items: [], handles: [] });
    expect(key(ed, 'ContextMenu')).toBe(true);
    expect(host.menus.length).toBe(2);
    expect(contextMenuFor(ed, null).menu.title).toBe('Figure');
    expect(contextMenuFor(ed, null).at).toEqual({ x: 500, y: 350 });
    expect(currentMenu(ed).entries.length).toBeGreaterThan(0);
  });
});
