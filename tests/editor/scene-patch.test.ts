import { describe, it, expect } from 'vitest';
import { makeEditor, down, move, up, mulberry32 } from './helpers.js';
import { createFigure, defaultStyle } from '../../src/figure/index.js';
import { resolve } from '../../src/figure/resolve.js';
import type { Figure, Item, SplineItem } from '../../src/figure/types.js';
import type { SplineKind } from '../../src/spline/index.js';
import { ScenePatch } from '../../src/editor/scene-patch.js';
import { sineExample } from '../../src/editor/example.js';
import type { Editor } from '../../src/editor/editor.js';
import { itemOffset } from '../../src/editor/items.js';

const wave = (n: number, y0 = 0): number[] => {
  const p: number[] = [];
  for (let k = 0; k < n; k++)
    p.push(Number((0.5 + (k * 9) / (n - 1)).toFixed(4)), Number((y0 + 1 + Math.sin(k)).toFixed(4)));
  return p;
};

function figureOf(items: Item[]): Figure {
  const f = createFigure({
    width: { value: 10, unit: 'PSunit' },
    height: { value: 6, unit: 'PSunit' },
    unit: { value: 1, unit: 'truecm' },
  });
  return { ...f, items };
}

const spline = (kind: SplineKind, points: number[], extra: Partial<SplineItem> = {}): SplineItem => ({
  type: 'spline',
  kind,
  parameterization: 'uniform',
  points,
  style: defaultStyle(),
  ...extra,
});

/** Drags point `h` of item `item` around at random (no snapping); after every frame the editor's Scene must be resolve()'s. */
function dragAndCompare(ed: Editor, item: number, h: number, frames = 30): { kept: number; reused: number } {
  ed.set({ grid: { ...ed.ui.grid, snap: false } });
  const it = ed.figure.items[item] as SplineItem;
  const [ox, oy] = itemOffset(ed.figure, it);
  const x = it.points[2 * h] - ox,
    y = it.points[2 * h + 1] - oy;
  ed.select({ items: [item], handles: [{ item, h }] });
  const rnd = mulberry32(item * 31 + h);
  let kept = 0,
    reused = 0;
  const curve = (sc: typeof prev) =>
    sc.elements.find((e) => e.item === item && e.type === 'path' && e.role === 'curve') as
      { coords: Float64Array } | undefined;
  down(ed, x, y);
  let prev = ed.scene;
  for (let f = 0; f < frames; f++) {
    const before = ed.figure;
    move(ed, x + (rnd() - 0.5) * 2, y + (rnd() - 0.5) * 2);
    // The point moved (so the frame had something to re-solve).
    expect((ed.figure.items[item] as SplineItem).points[2 * h]).not.toBe(
      (before.items[item] as SplineItem).points[2 * h],
    );
    const s = ed.scene;
    expect(s).toEqual(resolve(ed.figure));
    // The other items' elements kept from the last frame (same objects): only the curve was re-solved.
    const others = s.elements.filter((e) => e.item !== item);
    if (others.length > 0 && others.every((e, k) => e === prev.elements.filter((p) => p.item !== item)[k])) kept++;
    // A patched frame writes the curve into the drag's buffer (the first frame prepares it).
    if (f > 0 && curve(s) && curve(s)!.coords === curve(prev)?.coords) reused++;
    prev = s;
  }
  up(ed, x, y);
  expect(ed.scene).toEqual(resolve(ed.figure));
  return { kept, reused };
}

describe('scene patch: a drag re-solves only the dragged curve', () => {
  for (const kind of ['natural', 'closed', 'parabolic', 'directed'] as const) {
    for (const parameterization of ['uniform', 'chordal', 'centripetal'] as const) {
      it(`${kind} ${parameterization}: every frame's Scene is resolve()'s, and the other items are kept`, () => {
        const items: Item[] = [
          { type: 'arrow', points: [0, 0, 9, 0], style: defaultStyle() },
          spline(kind, wave(12), { parameterization, guides: kind === 'directed' ? [0, 0, 10, 3] : undefined }),
          { type: 'circle', x: 5, y: 3, r: 1, style: defaultStyle() },
          { type: 'label', align: 'zero', text: '$x$', x: 1, y: 5, style: defaultStyle() },
        ];
        const { ed } = makeEditor(figureOf(items));
        expect(dragAndCompare(ed, 1, 5)).toEqual({ kept: 30, reused: 29 });
        expect(dragAndCompare(ed, 1, 0)).toEqual({ kept: 30, reused: 29 });
      });
    }
  }

  it('a filled spline, a dashed one, and an item with its own origin', () => {
    const items: Item[] = [
      spline('closed', wave(8), { style: { ...defaultStyle(), fill: 0.7 } }),
      spline('natural', wave(9, 2), { style: { ...defaultStyle(), dash: { value: 0.1, unit: 'PSunit' } } }),
      spline('natural', wave(7, 1), { origin: [1, -2] }),
    ];
    const { ed } = makeEditor(figureOf(items));
    for (const i of [0, 1, 2]) expect(dragAndCompare(ed, i, 3)).toEqual({ kept: 30, reused: 29 });
  });

  it("marked splines: PS and TeX marks, a directed one's guides marked too; only the moved points' marks are made anew", () => {
    // The sine example: a marked natural spline between arrows and labels.
    const a = makeEditor(sineExample()).ed;
    expect(dragAndCompare(a, 2, 4)).toEqual({ kept: 30, reused: 29 });
    const items: Item[] = [
      spline('natural', wave(9), { style: { ...defaultStyle(), marks: 'tex' } }),
      spline('directed', wave(7, 2), { guides: [0, 0, 10, 5], style: { ...defaultStyle(), marks: 'ps' } }),
      spline('closed', wave(6, 1), { style: { ...defaultStyle(), marks: 'ps', fill: 0.5 } }),
    ];
    const { ed } = makeEditor(figureOf(items));
    for (const i of [0, 1, 2]) expect(dragAndCompare(ed, i, 0)).toEqual({ kept: 30, reused: 29 });
    // The marks of the points that did not move are the very elements the drag started from.
    const start = ed.scene;
    ed.select({ items: [0], handles: [{ item: 0, h: 3 }] });
    const p = (ed.figure.items[0] as SplineItem).points;
    down(ed, p[6], p[7]);
    move(ed, p[6] + 0.5, p[7] + 0.5);
    move(ed, p[6] + 0.7, p[7] + 0.3);
    const marks = (sc: typeof start) =>
      sc.elements.filter((e) => e.item === 0 && e.type === 'path' && e.role === 'texmark');
    const now = marks(ed.scene),
      was = marks(start);
    expect(now.map((e, k) => e === was[k])).toEqual(now.map((_, k) => k !== 3));
    up(ed, p[6] + 0.7, p[7] + 0.3);
  });

  it('falls back to resolving the whole figure where a patch would not be exact: \\PS code, a connected path', () => {
    const b = makeEditor(
      figureOf([spline('natural', wave(6)), { type: 'ps', code: '1 setlinewidth', style: defaultStyle() } as Item]),
    ).ed;
    expect(dragAndCompare(b, 0, 2)).toEqual({ kept: 0, reused: 0 });
    const c = makeEditor(
      figureOf([
        spline('natural', wave(6), { style: { ...defaultStyle(), stroke: false } }),
        spline('natural', wave(6, 2), { style: { ...defaultStyle(), newpath: false, connect: true } }),
        { type: 'circle', x: 5, y: 3, r: 1, style: defaultStyle() },
      ]),
    ).ed;
    expect(dragAndCompare(c, 0, 2)).toEqual({ kept: 0, reused: 0 });
    expect(dragAndCompare(c, 1, 2)).toEqual({ kept: 0, reused: 0 });
  });

  it("prepare() refuses a Scene that is not the figure's, and apply() a figure where more than the points changed", () => {
    const fig = figureOf([spline('natural', wave(6)), spline('natural', wave(6, 2))]);
    const scene = resolve(fig);
    expect(ScenePatch.prepare(fig, scene, 0)).not.toBeNull();
    const other = resolve(figureOf([spline('natural', wave(6, 1)), spline('natural', wave(6, 2))]));
    expect(ScenePatch.prepare(fig, other, 0)).toBeNull();
    const p = ScenePatch.prepare(fig, scene, 0)!;
    const moved = (items: Item[]) => ({ ...fig, items });
    const s0 = fig.items[0] as SplineItem;
    expect(p.apply(moved([{ ...s0, kind: 'closed' }, fig.items[1]]))).toBeNull();
    expect(p.apply(moved([{ ...s0, points: s0.points.slice(2) }, fig.items[1]]))).toBeNull();
    expect(p.apply(moved([{ ...s0, points: [NaN, ...s0.points.slice(1)] }, fig.items[1]]))).toBeNull();
    expect(p.apply(moved([s0, { ...fig.items[1] }]))).toBeNull();
    const ok = moved([{ ...s0, points: [3, 3, ...s0.points.slice(2)] }, fig.items[1]]);
    expect(p.apply(ok)).toEqual(resolve(ok));
  });

  it('a long random drag of a 2,000-point spline stays exact', () => {
    const { ed } = makeEditor(figureOf([spline('natural', wave(2000))]));
    expect(dragAndCompare(ed, 0, 1000, 20)).toEqual({ kept: 0, reused: 19 }); // nothing else in the figure to keep
    expect(ed.store.undoDepth).toBe(1);
  });
});
