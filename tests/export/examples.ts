/**
 * The manual's examples (and a few more idioms) as Figures, built directly, for the export
 * tests and the golden files. Readings of the garbled passages follow spec/NOTES.md.
 */
import { defaultStyle } from '../../src/figure/style.js';
import type { Dimen, Figure, Item, Style } from '../../src/figure/types.js';

export function style(over: Partial<Style> = {}): Style {
  return { ...defaultStyle(), ...over };
}

const u = (value: number): Dimen => ({ value, unit: 'PSunit' });

function figure(width: number, height: number, unit: Dimen, origin: [number, number], items: Item[]): Figure {
  return { version: 1, width: u(width), height: u(height), unit, origin, items };
}

const cm: Dimen = { value: 1, unit: 'truecm' };
const sine = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9].flatMap((k) => {
  const t = (k * 2 * Math.PI) / 9;
  return [Number(t.toFixed(4)), Number(Math.sin(t).toFixed(4))];
});
const cosine = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9].flatMap((k) => {
  const t = (k * 2 * Math.PI) / 9;
  return [Number(t.toFixed(4)), Number(Math.cos(t).toFixed(4))];
});

/** The examples by name. */
export const EXAMPLES: Record<string, Figure> = {
  // "A closed spline through 4 points on a circle, and through 6 points"
  closedSplines: figure(
    6,
    2,
    cm,
    [-1, -1],
    [
      {
        type: 'spline',
        kind: 'closed',
        parameterization: 'uniform',
        points: [1, 0, 0, 1, -1, 0, 0, -1],
        style: style({ marks: 'ps' }),
      },
      {
        type: 'spline',
        kind: 'closed',
        parameterization: 'uniform',
        origin: [-4, -1],
        points: [1, 0, 0.5, 0.866, -0.5, 0.866, -1, 0, -0.5, -0.866, 0.5, -0.866],
        style: style({ marks: 'tex' }),
      },
    ],
  ),
  // "The sine function from 0 to 2 pi, drawn as a natural spline through 10 points"
  sine: figure(
    7.2,
    2.4,
    cm,
    [0, -1.2],
    [
      { type: 'arrow', points: [0, 0, 7, 0], style: style() },
      { type: 'arrow', points: [0, -1, 0, 1], style: style() },
      { type: 'spline', kind: 'natural', parameterization: 'uniform', points: sine, style: style({ marks: 'ps' }) },
      { type: 'label', align: 'zero', text: '$x$\\hss', x: 0, y: 1, style: style({ marks: 'ps' }) },
      { type: 'label', align: 'zero', text: '$t$\\hss', x: 7, y: 0, style: style({ marks: 'ps' }) },
      { type: 'label', align: 'zero', text: '$x=\\sin t$\\hss', x: 3.5, y: 0.9, style: style({ marks: 'ps' }) },
    ],
  ),
  // the cosine, natural (poor at the ends) and directed (horizontal tangents via guides)
  cosine: figure(
    7.2,
    2.4,
    cm,
    [0, -1.2],
    [
      { type: 'spline', kind: 'natural', parameterization: 'uniform', points: cosine, style: style({ marks: 'ps' }) },
      {
        type: 'spline',
        kind: 'directed',
        parameterization: 'uniform',
        points: cosine.slice(0, 8).concat(cosine.slice(-2)),
        guides: [-1, 1, 7.2832, 1],
        style: style({ dash: { value: 2, unit: 'pt' } }),
      },
    ],
  ),
  // "The square above was produced by the following code"
  square: figure(
    4.5,
    4,
    { value: 5, unit: 'mm' },
    [0, 0],
    [
      {
        type: 'polyline',
        closed: true,
        points: [0, 0, 4, 0, 4.5, 4, 0.5, 4],
        style: style({ lineWidth: { value: 2, unit: 'mm' } }),
      },
      {
        type: 'label',
        align: 'zero',
        text: '\\hss \\sl Square\\hss',
        x: 2.25,
        y: 2,
        style: style({ lineWidth: { value: 2, unit: 'mm' } }),
      },
    ],
  ),
  // "A dirty trick": the shaded region pasted as \PS code before the two splines
  dirtyTrick: figure(
    10,
    5,
    { value: 0.5, unit: 'cm' },
    [0, 0],
    [
      {
        type: 'ps',
        style: style(),
        code: 'newpath 3.0 2.0 moveto\n3.47609 2.988 3.16669 4.95839 4.0 5.0 curveto\n4.83331 5.04161 6.80963 3.15477 8.0 2.0 curveto\n6.71089 1.79994 4.48886 1.8 3.0 2.0 curveto\ngsave 0.8 setgray fill grestore',
      },
      {
        type: 'spline',
        kind: 'natural',
        parameterization: 'uniform',
        points: [0, 1, 3, 2, 4, 5, 8, 2, 10, 0],
        style: style(),
      },
      {
        type: 'spline',
        kind: 'natural',
        parameterization: 'uniform',
        points: [10, 3, 8, 2, 3, 2, 0, 3],
        style: style(),
      },
    ],
  ),
  // \def\stroke{\PS{gsave 1 setgray fill grestore}} \PScircle{0 0 1}\PScline{0 0 1 0 1 2 0 2}\normalpaths
  whiteCover: figure(
    3,
    3,
    cm,
    [-1.5, -1],
    [
      {
        type: 'polyline',
        closed: false,
        points: [-1.5, -1, 1.5, 2],
        style: style({ lineWidth: { value: 3, unit: 'pt' } }),
      },
      { type: 'circle', x: 0, y: 0, r: 1, style: style({ fill: 1, stroke: false }) },
      { type: 'polyline', closed: true, points: [0, 0, 1, 0, 1, 2, 0, 2], style: style({ fill: 1, stroke: false }) },
      { type: 'circle', x: 0, y: 0, r: 0.5, style: style({ fill: 0.8, stroke: true }) },
    ],
  ),
  // \PSunit=8pt: \PSline{1 0 0 1 0 0 1 1} draws a bow tie; \PSarc{-60 60}{0 0 1}; \PSarc{0 360}
  lines: figure(
    4,
    2,
    { value: 8, unit: 'pt' },
    [0, -1],
    [
      { type: 'polyline', closed: false, points: [1, 0, 0, 1, 0, 0, 1, 1], style: style({ marks: 'tex' }) },
      { type: 'arc', x: 2, y: 0, r: 1, start: -60, end: 60, style: style() },
      { type: 'arc', x: 3, y: 0, r: 0.5, start: 0, end: 360, style: style({ lineWidth: { value: 1, unit: 'pt' } }) },
      { type: 'marks', mark: 'ps', points: [2, 0, 3, 0], style: style() },
      { type: 'marks', mark: 'tex', points: [3.5, 0.5], style: style() },
    ],
  ),
  // labels of every kind, an arrow with its own head length, and a dashed circle
  labels: figure(
    6,
    4,
    { value: 1, unit: 'cm' },
    [0, 0],
    [
      { type: 'label', align: 'left', text: 'left \\& <b>', x: 2, y: 3, style: style() },
      { type: 'label', align: 'right', text: '$\\alpha^2$', x: 2, y: 2, style: style() },
      { type: 'label', align: 'center', text: '\\it centre "q"', x: 3, y: 1, style: style() },
      { type: 'label', align: 'rotate', text: 'turned', x: 4, y: 3, angle: 30, style: style() },
      { type: 'arrow', points: [0.5, 0.5, 5, 3.5], style: style({ arrowheadLength: { value: 8, unit: 'pt' } }) },
      { type: 'circle', x: 5, y: 1, r: 0.6, style: style({ dash: { value: 3, unit: 'pt' } }) },
    ],
  ),
  // \subpaths ... \longpath{0 0} ... one path filled with eofill, then stroked
  subpaths: figure(
    4,
    3,
    { value: 1, unit: 'cm' },
    [0, 0],
    [
      { type: 'longpath', x: 0.5, y: 0.5, style: style({ newpath: true, stroke: false, connect: false }) },
      {
        type: 'polyline',
        closed: false,
        points: [1, 0.5, 3.5, 0.5],
        style: style({ newpath: false, stroke: false, connect: true }),
      },
      {
        type: 'spline',
        kind: 'natural',
        parameterization: 'uniform',
        points: [3.5, 1, 2, 2.5, 0.5, 1],
        style: style({ newpath: false, stroke: false, connect: true }),
      },
      {
        type: 'polyline',
        closed: true,
        points: [1.5, 1, 2.5, 1, 2, 1.8],
        style: style({ newpath: false, stroke: false, connect: false }),
      },
      {
        type: 'ps',
        code: 'gsave 0.5 setgray eofill grestore 2 setlinewidth [0.1 0.05] 0 setdash stroke',
        style: style(),
      },
      { type: 'ps', code: '0.2 0.2 moveto (hello) show', style: style() },
    ],
  ),
};
