import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { makeEditor } from './helpers.js';
import { sineExample } from '../../src/editor/example.js';
import type { SplineItem } from '../../src/figure/types.js';

const example = (name: string) => readFileSync(new URL(`../../public/examples/${name}`, import.meta.url), 'utf8');

describe('import', () => {
  it("imports the manual's first example: two closed splines, each with its own \\llcoords", () => {
    const { ed } = makeEditor(sineExample());
    const r = ed.importTeX(example('circles.tex'));
    expect(r.figure).not.toBeNull();
    const splines = ed.figure.items.filter((i): i is SplineItem => i.type === 'spline');
    expect(splines.map((s) => s.kind)).toEqual(['closed', 'closed']);
    expect(splines[1].points.length).toBe(12);
    expect(ed.ui.selection.items).toEqual([]);
    // One undo step brings the previous figure back.
    ed.dispatch('undo');
    expect(ed.figure.items.length).toBe(6);
  });

  it('items under another \\llcoords are edited where they are drawn', () => {
    const { ed } = makeEditor();
    ed.importTeX(example('circles.tex'));
    const k = ed.figure.items.map((i) => i.type).lastIndexOf('spline');
    const path = ed.scene.elements.find((e) => e.type === 'path' && e.item === k && e.role === 'curve');
    if (!path || path.type !== 'path') throw new Error('no curve');
    const [x, y] = [path.coords[0], path.coords[1]]; // where a_1 is drawn
    const s = ed.docToScreen(x, y);
    expect(ed.hitHandle(s)).toEqual({ item: k, h: 0 });
    ed.pointerDown({ x: s.x, y: s.y, button: 0 });
    const t = ed.docToScreen(x + 0.4, y + 0.2);
    ed.pointerMove({ x: t.x, y: t.y, button: 0 });
    ed.pointerUp({ x: t.x, y: t.y, button: 0 });
    const moved = ed.scene.elements.find((e) => e.type === 'path' && e.item === k && e.role === 'curve');
    if (!moved || moved.type !== 'path') throw new Error('no curve');
    expect(moved.coords[0]).toBeCloseTo(x + 0.4, 9);
    expect(moved.coords[1]).toBeCloseTo(y + 0.2, 9);
  });

  it('every bundled example imports without errors and draws something', () => {
    for (const name of ['sine.tex', 'circles.tex', 'cosine-directed.tex', 'square.tex', 'dirty-trick.tex']) {
      const { ed } = makeEditor();
      const r = ed.importTeX(example(name));
      expect(
        r.diagnostics.filter((d) => d.severity === 'error'),
        name,
      ).toEqual([]);
      expect(ed.scene.elements.length, name).toBeGreaterThan(0);
    }
  });

  it('the sine example file and the built-in example are the same figure', () => {
    const { ed } = makeEditor();
    ed.importTeX(example('sine.tex'));
    const a = ed.figure.items.find((i) => i.type === 'spline') as SplineItem;
    const b = sineExample().items[2] as SplineItem;
    expect(a.points).toEqual(b.points);
  });

  it('bad TeX: diagnostics with line numbers, and the figure untouched', () => {
    const { ed } = makeEditor(sineExample());
    const before = ed.figure;
    const r = ed.importTeX('\\PSunit=1truecm\n\\PSpicture{6\\PSunit}{2\\PSunit}\n\\spline{1 2 3}\n\\endPSpicture\n');
    expect(r.figure).toBeNull();
    expect(r.diagnostics.some((d) => d.severity === 'error' && d.line === 3)).toBe(true);
    expect(ed.figure).toBe(before);
    expect(ed.store.undoDepth).toBe(0);
    expect(ed.ui.message).toMatch(/line 3/);
  });

  it('a source without a picture is an error too', () => {
    const { ed } = makeEditor(sineExample());
    const r = ed.importTeX('Hello, world.');
    expect(r.figure).toBeNull();
    expect(r.diagnostics.at(-1)!.message).toMatch(/PSpicture/);
    expect(ed.figure.items.length).toBe(6);
  });

  it('with several pictures the one asked for is imported', () => {
    const { ed } = makeEditor();
    const two = example('square.tex') + '\n' + example('circles.tex');
    const r = ed.importTeX(two, 1);
    expect(r.count).toBe(2);
    expect(ed.figure.items.filter((i) => i.type === 'spline').length).toBe(2);
  });

  it('export then import gives back the same points', () => {
    const { ed } = makeEditor(sineExample());
    const tex = ed.exportText('tex', 6);
    const other = makeEditor().ed;
    other.importTeX(tex);
    const a = other.figure.items.find((i) => i.type === 'spline') as SplineItem;
    expect(a.points).toEqual((sineExample().items[2] as SplineItem).points);
  });
});
