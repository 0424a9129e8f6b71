/**
 * The built-in example: the manual's sine curve. `\PSunit=1truecm`, a 7.2 x 2.4 picture with
 * `\llcoords{0 -1.2}`, the two axes as `\PSarrow`s, and after `\putPSmarks` the natural spline
 * through the 10 points (t, sin t), t = k 2pi/9, with `\TX` labels (see spec/NOTES.md).
 */
import type { Figure, Item, Style } from '../figure/types.js';
import { createFigure, defaultStyle } from '../figure/index.js';
import { roundTo } from './rounding.js';

/** The sine example as a Figure. */
export function sineExample(): Figure {
  const fig = createFigure({
    width: { value: 7.2, unit: 'PSunit' },
    height: { value: 2.4, unit: 'PSunit' },
    unit: { value: 1, unit: 'truecm' },
    origin: [0, -1.2],
  });
  const plain: Style = defaultStyle();
  const marked: Style = { ...defaultStyle(), marks: 'ps' };
  const points: number[] = [];
  for (let k = 0; k < 10; k++) {
    const t = (k * 2 * Math.PI) / 9;
    points.push(roundTo(t, 4), roundTo(Math.sin(t), 4));
  }
  const items: Item[] = [
    { type: 'arrow', points: [0, 0, 7, 0], style: plain },
    { type: 'arrow', points: [0, -1, 0, 1], style: plain },
    { type: 'spline', kind: 'natural', parameterization: 'uniform', points, style: marked },
    { type: 'label', align: 'zero', text: '$x$\\hss', x: 0, y: 1, style: marked },
    { type: 'label', align: 'zero', text: '$t$\\hss', x: 7, y: 0, style: marked },
    { type: 'label', align: 'zero', text: '$x=\\sin t$\\hss', x: 4, y: 0.5, style: marked },
  ];
  return { ...fig, items };
}
