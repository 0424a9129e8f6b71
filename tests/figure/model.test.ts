import { describe, expect, it } from 'vitest';
import { createFigure, defaultStyle, stylesEqual } from '../../src/figure/style.js';
import { assertFigure, validateFigure } from '../../src/figure/validate.js';
import { figureFromJSON, figureToJSON } from '../../src/figure/json.js';
import { cloneFigure, deepEqual, figuresEqual } from '../../src/figure/equal.js';
import type { Figure, Item } from '../../src/figure/types.js';
import { mulberry32, randomFigure } from '../tex/random-figure.js';
import { parse, write } from '../../src/tex/index.js';

function withItem(item: Partial<Item> & { type: Item['type'] }): Figure {
  const f = createFigure();
  f.items.push({ style: defaultStyle(), ...item } as Item);
  return f;
}

describe('defaults', () => {
  it('the style the manual sets at the start of a picture', () => {
    expect(defaultStyle()).toEqual({
      lineWidth: { value: 0.5, unit: 'pt' },
      dash: null,
      marks: 'none',
      markRadius: { value: 1, unit: 'pt' },
      arrowheadLength: null,
      fill: null,
      stroke: true,
      newpath: true,
      connect: false,
    });
    expect(defaultStyle()).not.toBe(defaultStyle());
    expect(stylesEqual(defaultStyle(), { ...defaultStyle(), fill: 0.5 })).toBe(false);
    expect(stylesEqual(defaultStyle(), defaultStyle())).toBe(true);
  });

  it('the reader and the writer start from it: a picture without state commands reads as it, and it writes none', () => {
    const { figures, diagnostics } = parse('\\PSpicture{2pt}{2pt}\\spline{0 0 1 1 2 0}\\endPSpicture');
    expect(diagnostics).toEqual([]);
    expect(figures[0].items[0].style).toEqual(defaultStyle());
    const tex = write(figures[0], { header: false });
    expect(tex).toBe('{\\PSunit=1bp\n\\PSpicture{2pt}{2pt}\n\\spline{0 0 1 1 2 0}\n\\endPSpicture}\n');
  });

  it('createFigure is valid, 1bp unit, with options', () => {
    expect(validateFigure(createFigure())).toEqual([]);
    expect(createFigure().unit).toEqual({ value: 1, unit: 'bp' });
    const f = createFigure({
      width: { value: 6, unit: 'PSunit' },
      unit: { value: 1, unit: 'truecm' },
      origin: [-1, -1],
    });
    expect(f).toMatchObject({
      version: 1,
      width: { value: 6, unit: 'PSunit' },
      unit: { value: 1, unit: 'truecm' },
      origin: [-1, -1],
      items: [],
    });
  });

  it('createFigure names its bad options: a number for a dimension is a TypeError, a zero unit a RangeError', () => {
    expect(() => createFigure({ width: 5 as never })).toThrow(
      new TypeError('createFigure: bad options: width: must be a dimension { value, unit }, got an object'),
    );
    expect(() => createFigure({ unit: { value: 0, unit: 'cm' } })).toThrow(RangeError);
    expect(() => createFigure({ origin: [NaN, 0] })).toThrow(
      /createFigure: bad options: origin\[0\]: must be a finite number, got NaN/,
    );
  });
});

describe('validateFigure', () => {
  it('accepts hundreds of random figures', () => {
    for (let s = 1; s < 200; s++) expect(validateFigure(randomFigure(mulberry32(s)))).toEqual([]);
  });

  const bad: [string, unknown, string, RegExp][] = [
    ['not an object', 42, '', /must be an object/],
    ['a wrong version', { ...createFigure(), version: 2 }, 'version', /must be 1/],
    ['a unit in PSunit', { ...createFigure(), unit: { value: 1, unit: 'PSunit' } }, 'unit.unit', /physical unit/],
    ['a unit of zero', { ...createFigure(), unit: { value: 0, unit: 'cm' } }, 'unit.value', /must be positive/],
    ['a negative unit', { ...createFigure(), unit: { value: -1, unit: 'cm' } }, 'unit.value', /must be positive/],
    ['an unknown unit', { ...createFigure(), width: { value: 1, unit: 'em' } }, 'width.unit', /must be one of/],
    ['a huge width', { ...createFigure(), width: { value: 20000, unit: 'pt' } }, 'width', /too large for TeX/],
    ['a bad origin', { ...createFigure(), origin: [1] }, 'origin', /pair/],
    ['items not an array', { ...createFigure(), items: {} }, 'items', /array/],
    ['an unknown item type', withItem({ type: 'blob' as never }), 'items[0].type', /must be one of/],
    [
      'an odd point list',
      withItem({ type: 'polyline', closed: false, points: [0, 0, 1] }),
      'items[0].points',
      /even number/,
    ],
    [
      'a spline of 2 points',
      withItem({ type: 'spline', kind: 'natural', parameterization: 'uniform', points: [0, 0, 1, 1] }),
      'items[0].points',
      /at least 3 points/,
    ],
    [
      'a directed spline without guides',
      withItem({ type: 'spline', kind: 'directed', parameterization: 'uniform', points: [0, 0, 1, 1] }),
      'items[0].guides',
      /must be given/,
    ],
    [
      'a coordinate of 40000',
      withItem({ type: 'polyline', closed: false, points: [0, 0, 40000, 1] }),
      'items[0].points[2]',
      /2\^15 - 1/,
    ],
    ['a NaN', withItem({ type: 'circle', x: NaN, y: 0, r: 1 }), 'items[0].x', /finite/],
    ['a negative radius', withItem({ type: 'circle', x: 0, y: 0, r: -1 }), 'items[0].r', /negative/],
    [
      'an arrow of length zero',
      withItem({ type: 'arrow', points: [1, 1, 1, 1] }),
      'items[0].points',
      /different points/,
    ],
    [
      'unbalanced label braces',
      withItem({ type: 'label', align: 'zero', text: 'a}{', x: 0, y: 0 }),
      'items[0].text',
      /unbalanced/,
    ],
    [
      'a label ending in a backslash',
      withItem({ type: 'label', align: 'zero', text: 'a\\', x: 0, y: 0 }),
      'items[0].text',
      /unbalanced/,
    ],
    [
      'a label holding \\endPSpicture',
      withItem({ type: 'label', align: 'zero', text: 'a\\endPSpicture', x: 0, y: 0 }),
      'items[0].text',
      /unbalanced/,
    ],
    [
      'a label holding \\end{PSpicture}',
      withItem({ type: 'label', align: 'zero', text: 'a\\end {PSpicture}', x: 0, y: 0 }),
      'items[0].text',
      /unbalanced/,
    ],
    [
      'a label whose % comment runs to its end',
      withItem({ type: 'label', align: 'zero', text: '50% off', x: 0, y: 0 }),
      'items[0].text',
      /% comment that runs to its end.*\\%/,
    ],
    [
      '\\PS code whose % comment runs to its end',
      withItem({ type: 'ps', code: '0 0 moveto % go' }),
      'items[0].code',
      /% comment that runs to its end/,
    ],
    [
      'an angle on an unrotated label',
      withItem({ type: 'label', align: 'left', text: 'a', x: 0, y: 0, angle: 3 }),
      'items[0].angle',
      /only for align: rotate/,
    ],
    [
      'a fill out of range',
      withItem({ type: 'ps', code: '', style: { ...defaultStyle(), fill: 2 } }),
      'items[0].style.fill',
      /gray level/,
    ],
    [
      'a bad marks style',
      withItem({ type: 'ps', code: '', style: { ...defaultStyle(), marks: 'x' as never } }),
      'items[0].style.marks',
      /must be one of/,
    ],
    [
      'connect without \\longpath',
      withItem({ type: 'ps', code: '', style: { ...defaultStyle(), connect: true } }),
      'items[0].style.connect',
      /\\longpath/,
    ],
  ];
  it('accepts a % comment that a line break ends, and \\% (a percent sign)', () => {
    expect(validateFigure(withItem({ type: 'label', align: 'zero', text: '50\\% off % note\n', x: 0, y: 0 }))).toEqual(
      [],
    );
    expect(
      validateFigure(withItem({ type: 'ps', code: '0 0 moveto % go\n1 1 lineto', style: defaultStyle() })),
    ).toEqual([]);
  });

  for (const [name, value, path, message] of bad) {
    it(`reports ${name} at ${path || '(figure)'}`, () => {
      const problems = validateFigure(value);
      expect(problems.length).toBeGreaterThan(0);
      expect(
        problems.find((p) => p.path === path && message.test(p.message)),
        JSON.stringify(problems),
      ).toBeDefined();
    });
  }

  it('assertFigure throws TypeError for wrong types, RangeError for values out of range', () => {
    expect(() => assertFigure(createFigure())).not.toThrow();
    expect(() => assertFigure(null)).toThrow(TypeError);
    expect(() => assertFigure(withItem({ type: 'circle', x: '1' as never, y: 0, r: 1 }))).toThrow(TypeError);
    expect(() => assertFigure(withItem({ type: 'circle', x: NaN, y: 0, r: 1 }))).toThrow(RangeError);
    expect(() => assertFigure(withItem({ type: 'blob' as never }))).toThrow(RangeError);
    expect(() => assertFigure(withItem({ type: 'polyline', closed: false, points: [0, 0, 40000, 1] }))).toThrow(
      RangeError,
    );
    expect(() => assertFigure(withItem({ type: 'polyline', closed: false, points: [0, 0, 40000, 1] }))).toThrow(
      /items\[0\]\.points\[2\]/,
    );
  });
});

describe('JSON', () => {
  it('round trips random figures', () => {
    for (let s = 1; s < 100; s++) {
      const f = randomFigure(mulberry32(s));
      expect(figureFromJSON(figureToJSON(f))).toEqual(f);
      expect(figureFromJSON(JSON.parse(figureToJSON(f, 2)))).toEqual(f);
    }
  });

  it('gives clear errors for bad JSON, a missing or future version, invalid content', () => {
    expect(() => figureFromJSON('{')).toThrow(SyntaxError);
    expect(() => figureFromJSON('[]')).toThrow(TypeError);
    expect(() => figureFromJSON('{"items": []}')).toThrow(/missing or bad "version"/);
    expect(() => figureFromJSON(JSON.stringify({ ...createFigure(), version: 7 }))).toThrow(
      /version 7, newer than this pspictures reads \(1\)/,
    );
    expect(() => figureFromJSON(JSON.stringify({ ...createFigure(), items: 3 }))).toThrow(/items/);
    expect(() => figureToJSON({} as Figure)).toThrow(TypeError);
  });
});

describe('clone and equality', () => {
  it('clones deeply and compares as data', () => {
    const f = randomFigure(mulberry32(9));
    const g = cloneFigure(f);
    expect(figuresEqual(f, g)).toBe(true);
    expect(g).not.toBe(f);
    if (g.items.length) {
      g.items[0].style.lineWidth = { value: 9, unit: 'pt' };
      expect(figuresEqual(f, g)).toBe(false);
    }
    expect(deepEqual({ a: 1, b: undefined }, { a: 1 })).toBe(true);
    expect(deepEqual([1, 2], [1, 2, 3])).toBe(false);
    expect(deepEqual({ a: [1, { b: 2 }] }, { a: [1, { b: 3 }] })).toBe(false);
    expect(deepEqual(0, -0)).toBe(true);
    expect(deepEqual([1], { 0: 1 })).toBe(false);
  });
});
