import { describe, it, expect } from 'vitest';
import { checkCoordinates, spline, splineDataLength } from '../../src/spline/index.js';
import type { Parameterization, PointList, SplineKind, XYPoint } from '../../src/spline/index.js';
import { mulberry32, randomPoints } from './helpers.js';

const KINDS: SplineKind[] = ['natural', 'closed', 'directed', 'parabolic'];
const PARAMS: Parameterization[] = ['uniform', 'chordal', 'centripetal'];
const ALL = KINDS.flatMap((kind) => PARAMS.map((parameterization) => ({ kind, parameterization })));

const toPairs = (flat: number[]): [number, number][] =>
  Array.from({ length: flat.length / 2 }, (_, i) => [flat[2 * i], flat[2 * i + 1]]);
const toObjects = (flat: number[]): XYPoint[] => toPairs(flat).map(([x, y]) => ({ x, y }));

describe('spline() point forms: flat numbers, [x, y] pairs, {x, y} objects', () => {
  it('pairs and objects give exactly the data of the flat list, for every kind and parameterization', () => {
    const rand = mulberry32(81);
    for (const o of ALL) {
      const flat = randomPoints(rand, 4 + Math.floor(rand() * 12), 10);
      const want = Array.from(spline(flat, o).data);
      expect(Array.from(spline(toPairs(flat), o).data)).toEqual(want);
      expect(Array.from(spline(toObjects(flat), o).data)).toEqual(want);
      expect(Array.from(spline(toPairs(flat).map((p) => Float64Array.from(p)) as never, o).data)).toEqual(want);
    }
  });
  it('types: readonly tuples, readonly objects and typed arrays are accepted as they are', () => {
    const pairs = [
      [0, 1],
      [3, 2],
      [4, 5],
    ] as const;
    const objects: readonly XYPoint[] = [
      { x: 0, y: 1 },
      { x: 3, y: 2 },
      { x: 4, y: 5 },
    ];
    const flat = new Float32Array([0, 1, 3, 2, 4, 5]);
    expect(spline(pairs).data).toEqual(spline(objects).data);
    expect(spline(flat).data).toEqual(spline(pairs).data);
    expect(checkCoordinates(objects, 'natural')).toEqual(new Float64Array([0, 1, 3, 2, 4, 5]));
    // A list whose form is only known at run time takes the fourth signature.
    const either: PointList = Math.random() < 2 ? pairs : [0, 1, 3, 2, 4, 5];
    expect(spline(either).data).toEqual(spline(flat).data);
  });
  it('too few points are counted in the form given: pairs and objects are points, not numbers', () => {
    expect(() => spline([[0, 1]])).toThrow(/points: a natural spline needs at least 2 points, got 1/);
    expect(() => spline([{ x: 0, y: 1 }])).toThrow(/points: a natural spline needs at least 2 points, got 1/);
    expect(() =>
      spline(
        [
          [0, 0],
          [1, 1],
          [2, 2],
        ],
        { kind: 'directed' },
      ),
    ).toThrow(/at least 4 points .*got 3/);
    expect(() => spline([0, 1, 2])).toThrow(/even number of coordinates/);
  });
  it('an element of another form than the first is a TypeError saying which form the list has', () => {
    expect(() => spline([[0, 0], 1, 2] as never)).toThrow(
      /points\[1\] must be an \[x, y\] pair like points\[0\], got 1/,
    );
    expect(() => spline([{ x: 0, y: 0 }, [1, 1]] as never)).toThrow(
      /points\[1\] must be an \{x, y\} point like points\[0\], got an array/,
    );
    expect(() => spline([0, 0, [1, 1], 3] as never)).toThrow(
      /coords\[2\] must be a number \(coords\[0\] is a number\), got an array/,
    );
    expect(() => spline(['a', 'b'] as never)).toThrow(
      /coords\[0\] must be a number, an \[x, y\] pair or an \{x, y\} point, got "a"/,
    );
    expect(() => spline([null, 1] as never)).toThrow(TypeError);
  });
  it('a bad pair or point is named to its coordinate', () => {
    expect(() =>
      spline([
        [0, 0],
        [1, 2, 3],
      ] as never),
    ).toThrow(/points\[1\] must be an \[x, y\] pair, got 3 numbers/);
    expect(() =>
      spline([
        [0, NaN],
        [1, 1],
      ]),
    ).toThrow(/points\[0\]\[1\] must be finite, got NaN/);
    expect(() =>
      spline([
        [0, 0],
        ['1', 1],
      ] as never),
    ).toThrow(/points\[1\]\[0\] must be a number, got "1"/);
    expect(() =>
      spline([
        [0, 0],
        [2e150, 1],
      ]),
    ).toThrow(/points\[1\]\[0\] must be at most 1e\+150/);
    expect(() => spline([{ x: 0 }, { x: 1, y: 1 }] as never)).toThrow(/points\[0\]\.y must be a number, got undefined/);
    expect(() =>
      spline([
        { x: 0, y: 0 },
        { x: Infinity, y: 1 },
      ]),
    ).toThrow(/points\[1\]\.x must be finite/);
    expect(() => spline([{ x: 0, y: 0 }, null] as never)).toThrow(/points\[1\] must be an \{x, y\} point/);
  });
});

describe('spline(coords, { out }): writing into the caller buffer', () => {
  it('writes the same numbers as a fresh result; data is out itself, or a view of its start when longer', () => {
    const rand = mulberry32(83);
    for (const o of ALL) {
      const flat = randomPoints(rand, 4 + Math.floor(rand() * 30), 10);
      const want = spline(flat, o).data;
      const exact = new Float64Array(want.length).fill(NaN);
      const a = spline(flat, { ...o, out: exact });
      expect(a.data).toBe(exact);
      expect(a.closed).toBe(o.kind === 'closed');
      expect(Array.from(a.data)).toEqual(Array.from(want));
      const longer = new Float64Array(want.length + 9).fill(NaN);
      const b = spline(new Float64Array(flat), { ...o, out: longer });
      expect(b.data.buffer).toBe(longer.buffer);
      expect(b.data.byteOffset).toBe(0);
      expect(b.data.length).toBe(want.length);
      expect(Array.from(b.data)).toEqual(Array.from(want));
      expect(Number.isNaN(longer[want.length])).toBe(true); // nothing written past the path
    }
  });
  it('the same buffer serves call after call (pairs too), as a drag re-solves', () => {
    const out = new Float64Array(splineDataLength('closed', 50));
    const rand = mulberry32(89);
    for (let c = 0; c < 20; c++) {
      const flat = randomPoints(rand, 3 + Math.floor(rand() * 47), 5);
      const { data } = spline(toPairs(flat), { kind: 'closed', parameterization: 'centripetal', out });
      expect(data.buffer).toBe(out.buffer);
      expect(Array.from(data)).toEqual(
        Array.from(spline(flat, { kind: 'closed', parameterization: 'centripetal' }).data),
      );
    }
  });
  it('a buffer too short is a RangeError naming the size needed, and nothing is written into it', () => {
    const out = new Float64Array(20).fill(7);
    expect(() => spline([0, 1, 3, 2, 4, 5, 8, 2, 10, 0], { out })).toThrow(
      /options\.out must hold at least 26 numbers \(splineDataLength\('natural', 5\)\), got 20/,
    );
    expect(() => spline([0, 0, 1, 1, 2, 0, 3, 3], { kind: 'closed', out })).toThrow(/at least 26 numbers/);
    expect(Array.from(out).every((v) => v === 7)).toBe(true);
  });
  it('an out that is not a Float64Array is a TypeError; one overlapping coords a RangeError; nothing is lost', () => {
    expect(() => spline([0, 0, 1, 1], { out: [0, 0, 0, 0, 0, 0, 0, 0] as never })).toThrow(
      /options\.out must be a Float64Array, got an array/,
    );
    expect(() => spline([0, 0, 1, 1], { out: new Float32Array(8) as never })).toThrow(TypeError);
    const memory = new Float64Array(64);
    memory.set([0, 0, 1, 1, 2, 0]);
    const coords = memory.subarray(0, 6);
    expect(() => spline(coords, { out: memory })).toThrow(/options\.out must not overlap coords/);
    expect(() => spline(coords, { out: memory.subarray(4) })).toThrow(/must not overlap/);
    expect(Array.from(coords)).toEqual([0, 0, 1, 1, 2, 0]);
    // Views of one buffer that do not overlap are fine.
    const { data } = spline(coords, { out: memory.subarray(6) });
    expect(Array.from(data)).toEqual(Array.from(spline([0, 0, 1, 1, 2, 0]).data));
  });
});

describe('the reused copy of a point list that is not a Float64Array', () => {
  it('gives every call its own result, whatever came before: other sizes, forms and errors', () => {
    const rand = mulberry32(91);
    const lists = [3, 40, 7, 20000, 5, 70000, 2].map((n) => randomPoints(rand, n, 10));
    const want = lists.map((l) => spline(new Float64Array(l), { parameterization: 'chordal' }).data);
    const got = lists.map((l, i) => {
      if (i % 2) expect(() => spline([...l.slice(0, 4), NaN, 0])).toThrow(/coords\[4\] must be finite/);
      return spline(i % 3 ? l : toPairs(l), { parameterization: 'chordal' }).data;
    });
    got.forEach((data, i) => expect(Array.from(data)).toEqual(Array.from(want[i])));
  });
  it('is not taken by a call made from inside another (a getter of the list calling spline())', () => {
    const inner = [0, 0, 5, 5, 9, 1];
    let innerData: Float64Array | undefined;
    const outer = {
      length: 8,
      0: 1,
      1: 2,
      2: 3,
      3: 0,
      4: 4,
      5: 4,
      6: 6,
      get 7() {
        innerData = spline(inner).data; // runs after the outer list's first seven numbers are copied
        return 1;
      },
    } as ArrayLike<number>;
    const data = spline(outer).data;
    expect(Array.from(data)).toEqual(Array.from(spline(new Float64Array([1, 2, 3, 0, 4, 4, 6, 1])).data));
    expect(Array.from(innerData!)).toEqual(Array.from(spline(new Float64Array(inner)).data));
  });
});
