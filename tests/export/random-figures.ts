/** Seeded random Figures for the export tests: splines of every kind, lines, arcs, arrows, labels. */
import type { Figure, Item, Style } from '../../src/figure/types.js';
import { style } from './examples.js';

export function randomFigure(rnd: () => number): Figure {
  // Coordinates of a real picture (TeX and TikZ cannot go beyond about 16000pt), 0 to 5 decimals
  // or a full double.
  const coord = () => {
    const v = rnd() * 30 - 10;
    const d = Math.floor(rnd() * 7);
    return d === 6 ? v : Math.round(v * 10 ** d) / 10 ** d;
  };
  const pts = (n: number) => Array.from({ length: 2 * n }, coord);
  const items: Item[] = [];
  const count = 1 + Math.floor(rnd() * 6);
  const pick = <T>(a: readonly T[]) => a[Math.floor(rnd() * a.length)];
  for (let i = 0; i < count; i++) {
    const st: Style = style({
      lineWidth: { value: 0.1 + rnd() * 2, unit: pick(['pt', 'bp', 'mm'] as const) },
      dash: rnd() < 0.2 ? { value: 1 + rnd() * 3, unit: 'pt' } : null,
      marks: pick(['none', 'ps', 'tex'] as const),
      fill: rnd() < 0.2 ? Math.round(rnd() * 10) / 10 : null,
    });
    const origin: [number, number] | undefined = rnd() < 0.2 ? [coord(), coord()] : undefined;
    const kind = pick(['spline', 'spline', 'spline', 'polyline', 'arc', 'circle', 'arrow', 'label'] as const);
    let item: Item;
    if (kind === 'spline') {
      const k = pick(['natural', 'closed', 'directed', 'parabolic'] as const);
      item = {
        type: 'spline',
        kind: k,
        parameterization: pick(['uniform', 'chordal', 'centripetal'] as const),
        points: pts(3 + Math.floor(rnd() * 8)),
        style: st,
      };
      if (k === 'directed') item.guides = [coord(), coord(), coord(), coord()];
    } else if (kind === 'polyline')
      item = { type: 'polyline', closed: rnd() < 0.5, points: pts(2 + Math.floor(rnd() * 5)), style: st };
    else if (kind === 'arc')
      item = { type: 'arc', x: coord(), y: coord(), r: 0.1 + rnd() * 3, start: coord(), end: coord(), style: st };
    else if (kind === 'circle') item = { type: 'circle', x: coord(), y: coord(), r: 0.1 + rnd() * 3, style: st };
    else if (kind === 'arrow')
      item = { type: 'arrow', points: [0, 0, 1 + rnd() * 5, rnd() * 3] as [number, number, number, number], style: st };
    else {
      const align = pick(['left', 'right', 'center', 'zero', 'rotate'] as const);
      const text = pick(['$x$', 'a & b', '<tag>', '"q"']).replace('&', '\\&');
      const x = coord();
      const y = coord();
      const angle = rnd() * 90; // drawn for every label, so the seeds give the same figures as before
      item =
        align === 'rotate'
          ? { type: 'label', align, text, x, y, angle, style: st }
          : { type: 'label', align, text, x, y, style: st };
    }
    if (origin) item.origin = origin;
    items.push(item);
  }
  return {
    version: 1,
    width: { value: 10 + rnd() * 10, unit: 'PSunit' },
    height: { value: 5 + rnd() * 10, unit: 'PSunit' },
    unit: pick([
      { value: 1, unit: 'bp' },
      { value: 1, unit: 'cm' },
      { value: 5, unit: 'mm' },
    ] as const),
    origin: [coord(), coord()],
    items,
  };
}
