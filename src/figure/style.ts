/**
 * Defaults of the drawing state and a fresh Figure, as the manual sets them.
 */
import { FIGURE_VERSION } from './types.js';
import { assertFigure } from './validate.js';
import { dimenEqual } from './dimen.js';
import type { Dimen, Figure, Style } from './types.js';

/**
 * The state at the start of a picture: `\PSlinewidth=0.5pt`, `\PSmarkradius=2\PSlinewidth`
 * (= 1pt), no dashes, no marks, the default arrowhead (10 times the line width), and the
 * default `\newpath` / `\stroke` (a new path, stroked, not filled, not connected).
 *
 * @example defaultStyle().lineWidth  // { value: 0.5, unit: 'pt' }
 */
export function defaultStyle(): Style {
  return {
    lineWidth: { value: 0.5, unit: 'pt' },
    dash: null,
    marks: 'none',
    markRadius: { value: 1, unit: 'pt' },
    arrowheadLength: null,
    fill: null,
    stroke: true,
    newpath: true,
    connect: false,
  };
}

/** Options of `createFigure`; every field has the manual's default. */
export interface CreateFigureOptions {
  /** Default `{ value: 100, unit: 'PSunit' }`. */
  width?: Dimen;
  /** Default `{ value: 100, unit: 'PSunit' }`. */
  height?: Dimen;
  /** `\PSunit`, default `1bp`. */
  unit?: Dimen;
  /** `\llcoords`, default `[0, 0]`. */
  origin?: [number, number];
}

/**
 * A new, empty Figure (no items).
 *
 * @example createFigure({ width: { value: 6, unit: 'PSunit' }, unit: { value: 1, unit: 'truecm' } })
 */
export function createFigure(options: CreateFigureOptions = {}): Figure {
  const {
    width = { value: 100, unit: 'PSunit' },
    height = { value: 100, unit: 'PSunit' },
    unit = { value: 1, unit: 'bp' },
    origin = [0, 0],
  } = options;
  const figure: Figure = {
    version: FIGURE_VERSION,
    width: { ...width },
    height: { ...height },
    unit: { ...unit },
    origin: [origin[0], origin[1]],
    items: [],
  };
  try {
    assertFigure(figure);
  } catch (e) {
    // the same TypeError or RangeError, naming the options: `width: 5` is not `{ value: 5, unit: 'cm' }`
    (e as Error).message = (e as Error).message.replace(
      'assertFigure: not a valid Figure: ',
      'createFigure: bad options: ',
    );
    throw e;
  }
  return figure;
}

/** Whether two styles are equal field by field (dimensions compared by value and unit). */
export function stylesEqual(a: Style, b: Style): boolean {
  return (
    dimenEqual(a.lineWidth, b.lineWidth) &&
    dimenEqual(a.dash, b.dash) &&
    a.marks === b.marks &&
    dimenEqual(a.markRadius, b.markRadius) &&
    dimenEqual(a.arrowheadLength, b.arrowheadLength) &&
    a.fill === b.fill &&
    a.stroke === b.stroke &&
    a.newpath === b.newpath &&
    a.connect === b.connect
  );
}
