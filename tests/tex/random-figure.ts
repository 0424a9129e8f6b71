/** Seeded random figures for the TeX round-trip tests (numbers exact at the writer's precision). */
import { defaultStyle } from '../../src/figure/style.js';
import type { Dimen, Figure, Item, Style } from '../../src/figure/types.js';

export { mulberry32 } from '../seeded-random.js';

const LABELS = [
  '$x$\\hss',
  '\\hss \\sl Square\\hss',
  '$\\alpha_1$',
  'a {b} c',
  ' $t$\\hss',
  '$x^2+y^2=1$',
  '\\$5 and 10\\%',
];
const PS_CODE = [
  'fill',
  'newpath 0 1 moveto 2 3 4 5 6 7 curveto stroke',
  'gsave 0.8 setgray fill grestore',
  '0 2 moveto',
  'newpath 3.0 2.0 moveto\n3.47609 2.988 3.16669 4.95839 4.0 5.0 curveto\nclosepath eofill',
];
const UNITS: Dimen[] = [
  { value: 1, unit: 'bp' },
  { value: 1, unit: 'truecm' },
  { value: 5, unit: 'mm' },
  { value: 0.5, unit: 'pt' },
  { value: 2, unit: 'dd' },
];
const WIDTHS: Dimen[] = [
  { value: 0.5, unit: 'pt' },
  { value: 1, unit: 'pt' },
  { value: 2, unit: 'mm' },
  { value: 0.1, unit: 'PSunit' },
  { value: 0.4, unit: 'bp' },
  { value: 0.05, unit: 'truein' },
];
const DASHES: (Dimen | null)[] = [
  null,
  null,
  { value: 3, unit: 'pt' },
  { value: 0.5, unit: 'mm' },
  { value: 0.25, unit: 'PSunit' },
];
const RADII: Dimen[] = [
  { value: 1, unit: 'pt' },
  { value: 1.5, unit: 'pt' },
  { value: 0.2, unit: 'mm' },
];
const HEADS: (Dimen | null)[] = [null, null, { value: 3, unit: 'pt' }, { value: 0.25, unit: 'cm' }];
const FILLS: (number | null)[] = [null, null, 0, 0.8, 0.5, 1];

/** A random figure whose numbers have at most `decimals` decimals. */
export function randomFigure(rand: () => number, decimals = 3, maxItems = 12): Figure {
  const pick = <T>(a: readonly T[]): T => a[Math.floor(rand() * a.length)];
  const int = (lo: number, hi: number) => lo + Math.floor(rand() * (hi - lo + 1));
  const scale = 10 ** int(0, decimals);
  const num = (range = 100) => {
    const v = Math.round((rand() * 2 - 1) * range * scale) / scale;
    return v === 0 ? 0 : v;
  };
  const coords = (points: number) => Array.from({ length: 2 * points }, () => num());
  const figure: Figure = {
    version: 1,
    width: rand() < 0.7 ? { value: int(1, 200) / 2, unit: 'PSunit' } : { value: int(10, 400), unit: 'pt' },
    height: rand() < 0.7 ? { value: int(1, 200) / 2, unit: 'PSunit' } : { value: int(10, 400), unit: 'pt' },
    unit: pick(UNITS),
    origin: rand() < 0.5 ? [0, 0] : [num(10), num(10)],
    items: [],
  };
  let style: Style = defaultStyle();
  let connectable = false;
  const count = int(0, maxItems);
  for (let k = 0; k < count; k++) {
    style = { ...style };
    if (rand() < 0.3) style.lineWidth = pick(WIDTHS);
    if (rand() < 0.2) style.dash = pick(DASHES);
    if (rand() < 0.3) style.marks = pick(['none', 'ps', 'tex'] as const);
    if (rand() < 0.15) style.markRadius = pick(RADII);
    if (rand() < 0.15) style.arrowheadLength = pick(HEADS);
    if (rand() < 0.2) {
      style.fill = pick(FILLS);
      style.stroke = rand() < 0.6;
    }
    if (rand() < 0.15) style.newpath = rand() < 0.6;
    style.connect = connectable && rand() < 0.7;
    const type = pick([
      'spline',
      'spline',
      'polyline',
      'circle',
      'arc',
      'arrow',
      'label',
      'marks',
      'ps',
      'longpath',
    ] as const);
    let item: Item;
    const s = style;
    switch (type) {
      case 'spline': {
        const kind = pick(['natural', 'closed', 'directed', 'parabolic'] as const);
        const parameterization = rand() < 0.6 ? 'uniform' : pick(['chordal', 'centripetal'] as const);
        const n = rand() < 0.08 ? int(49, 70) : int(kind === 'directed' ? 2 : 3, 8);
        item = { type, kind, parameterization, points: coords(n), style: s };
        if (kind === 'directed' || rand() < 0.15) item.guides = [num(), num(), num(), num()];
        break;
      }
      case 'polyline':
        item = { type, closed: rand() < 0.5, points: coords(int(2, 9)), style: s };
        break;
      case 'circle':
        item = { type, x: num(), y: num(), r: Math.abs(num(50)), style: s };
        break;
      case 'arc':
        item = { type, x: num(), y: num(), r: Math.abs(num(50)), start: num(360), end: num(360), style: s };
        break;
      case 'arrow': {
        const p = coords(2);
        if (p[0] === p[2] && p[1] === p[3]) p[2] += 1;
        item = { type, points: [p[0], p[1], p[2], p[3]], style: s };
        break;
      }
      case 'label': {
        const align = pick(['left', 'right', 'center', 'zero', 'rotate'] as const);
        item = { type, align, text: pick(LABELS), x: num(), y: num(), style: s };
        if (align === 'rotate') item.angle = num(180);
        break;
      }
      case 'marks':
        item = { type, mark: pick(['ps', 'tex'] as const), points: coords(int(1, 5)), style: s };
        break;
      case 'ps':
        item = { type, code: pick(PS_CODE), style: s };
        break;
      default:
        item = { type: 'longpath', x: num(), y: num(), style: s };
    }
    if (rand() < 0.2) {
      const o: [number, number] = [num(10), num(10)];
      if (o[0] !== figure.origin[0] || o[1] !== figure.origin[1]) item.origin = o;
    }
    figure.items.push(item);
    connectable = type === 'longpath' || (connectable && style.connect);
  }
  return figure;
}
