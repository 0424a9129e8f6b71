import { describe, expect, it } from 'vitest';
import { forEachSegment, labelFontSize, normalizeArc, sceneArc, Verb } from '../../src/figure/scene.js';
import type { SceneArc, ScenePath, SegmentSink } from '../../src/figure/scene.js';
import { resolve } from '../../src/figure/resolve.js';
import { createFigure, defaultStyle } from '../../src/figure/style.js';
import { toPostScript } from '../../src/export/postscript.js';
import { toSVG } from '../../src/export/svg.js';
import { toTikZ } from '../../src/export/tikz.js';

function path(verbs: number[], coords: number[]): ScenePath {
  return {
    type: 'path',
    verbs: Uint8Array.from(verbs),
    coords: Float64Array.from(coords),
    fill: null,
    stroke: { width: 1, dash: null, gray: 0 },
    item: 0,
    role: 'curve',
  };
}

/** A sink that writes down what it is given (an arc as a copy of its fields). */
function recorder(): SegmentSink & { calls: unknown[][] } {
  const calls: unknown[][] = [];
  return {
    calls,
    moveTo: (...a) => calls.push(['moveTo', ...a]),
    lineTo: (...a) => calls.push(['lineTo', ...a]),
    bezierCurveTo: (...a) => calls.push(['bezierCurveTo', ...a]),
    arc: (a: SceneArc) => calls.push(['arc', { ...a }]),
    closePath: () => calls.push(['closePath']),
  };
}

const arcOf = (a1: number, a2: number, clockwise = false) =>
  normalizeArc(sceneArc(), 1, 2, 3, a1, a2, clockwise, false);

describe('forEachSegment', () => {
  it('hands each verb to the sink with its coordinates, in order', () => {
    const r = recorder();
    forEachSegment(path([Verb.Move, Verb.Line, Verb.Curve, Verb.Close], [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]), r);
    expect(r.calls).toEqual([['moveTo', 0, 1], ['lineTo', 2, 3], ['bezierCurveTo', 4, 5, 6, 7, 8, 9], ['closePath']]);
  });

  it('gives a sink with bezierCurves each run of curves in one call, the same numbers', () => {
    const p = path(
      [Verb.Move, Verb.Curve, Verb.Curve, Verb.Line, Verb.Curve],
      [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25],
    );
    const runs: number[][] = [];
    const r = {
      ...recorder(),
      bezierCurves: (c: Float64Array, from: number, to: number) => runs.push([...c.slice(from, to)]),
    };
    forEachSegment(p, r);
    expect(runs).toEqual([
      [2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13],
      [16, 17, 18, 19, 20, 21],
    ]);
    expect(r.calls).toEqual([
      ['moveTo', 0, 1],
      ['lineTo', 14, 15],
    ]);
    const plain = recorder();
    forEachSegment(p, plain);
    expect(plain.calls.filter((c) => c[0] === 'bezierCurveTo')).toHaveLength(3);
  });

  it('says whether an arc has a current point before it: none at the start, one after a move, an arc or a close', () => {
    const r = recorder();
    forEachSegment(
      path(
        [Verb.Arc, Verb.ArcN, Verb.Close, Verb.Arc, Verb.Move, Verb.Arc],
        [0, 0, 1, 0, 90, 0, 0, 2, 90, 0, 0, 0, 3, 0, 45, 5, 5, 0, 0, 1, 0, 360],
      ),
      r,
    );
    const arcs = r.calls.filter((c) => c[0] === 'arc').map((c) => c[1] as SceneArc);
    expect(arcs.map((a) => a.connected)).toEqual([false, true, true, true]);
    expect(arcs.map((a) => [a.cx, a.cy, a.r, a.a1, a.a2, a.clockwise])).toEqual([
      [0, 0, 1, 0, 90, false],
      [0, 0, 2, 90, 0, true],
      [0, 0, 3, 0, 45, false],
      [0, 0, 1, 0, 360, false],
    ]);
  });

  it('normalises arcs as PostScript does: an end angle behind the start goes round by whole turns', () => {
    expect(arcOf(350, 10)).toMatchObject({ end: 370, sweep: 20 });
    expect(arcOf(10, 350, true)).toMatchObject({ end: -10, sweep: -20 });
    expect(arcOf(0, -720)).toMatchObject({ end: 0, sweep: 0 });
    expect(arcOf(30, 30, true)).toMatchObject({ end: 30, sweep: 0 });
    // what is drawn is at most one turn; the end angle stays PostScript's
    expect(arcOf(0, 720)).toMatchObject({ end: 720, sweep: 360 });
    expect(arcOf(0, -400, true)).toMatchObject({ end: -400, sweep: -360 });
    const a = arcOf(90, 180);
    expect(a.x0).toBeCloseTo(1, 12);
    expect(a.y0).toBeCloseTo(5, 12);
    expect(a.x1).toBeCloseTo(-2, 12);
    expect(a.y1).toBeCloseTo(2, 12);
  });

  it("resolve()'s path machine ends an arc where the walker says it ends (its current point)", () => {
    const f = createFigure({ width: { value: 10, unit: 'PSunit' }, height: { value: 10, unit: 'PSunit' } });
    f.items.push({ type: 'ps', code: 'newpath 0 0 2 30 -60 arc 1 0 rlineto stroke', style: defaultStyle() });
    const p = resolve(f).elements[0] as ScenePath;
    expect([...p.verbs]).toEqual([Verb.Arc, Verb.Line]);
    const end = arcOf(30, -60);
    expect(end.end).toBe(300);
    const [x, y] = p.coords.slice(5);
    expect(x).toBeCloseTo(2 * Math.cos((300 * Math.PI) / 180) + 1, 12);
    expect(y).toBeCloseTo(2 * Math.sin((300 * Math.PI) / 180), 12);
  });

  it('an unknown verb is a RangeError naming it, from every back end', () => {
    const scene = {
      box: { x: 0, y: 0, width: 1, height: 1 },
      unitBp: 1,
      warnings: [],
      elements: [path([Verb.Move, 9], [0, 0])],
    };
    for (const write of [toSVG, toPostScript, toTikZ])
      expect(() => write(scene)).toThrow(new RangeError('a ScenePath holds an unknown verb 9 (verbs[1])'));
  });
});

describe('labelFontSize', () => {
  it("is TeX's 10pt in picture units", () => {
    expect(labelFontSize({ unitBp: 1 })).toBeCloseTo(10 / 1.00375, 12); // 10pt = 9.9626bp
    expect(labelFontSize({ unitBp: 72 / 2.54 })).toBeCloseTo(0.35146, 5); // \PSunit=1cm
  });
});
