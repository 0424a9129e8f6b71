import { describe, expect, it } from 'vitest';
import { parse, write } from '../../src/tex/index.js';
import { mulberry32 } from './random-figure.js';

/** Random decimal texts as people and writers type them, each at most 32767 in size. */
function decimals(seed: number, count: number): string[] {
  const rand = mulberry32(seed);
  const out: string[] = [];
  for (let k = 0; k < count; k++) {
    const int = rand() < 0.2 ? '' : String(Math.floor(rand() * 32767));
    const fracLen = Math.floor(rand() * 18);
    let frac = '';
    for (let d = 0; d < fracLen; d++) frac += Math.floor(rand() * 10);
    const sign = rand() < 0.4 ? '-' : rand() < 0.1 ? '+' : '';
    const t = `${sign}${int || (frac ? '' : '0')}${frac || rand() < 0.1 ? '.' : ''}${frac}`;
    out.push(t);
  }
  return out;
}

describe('numbers in point lists', () => {
  it('read exactly as Number() reads their text, in lists and in precomputed-spline comments', () => {
    const texts = decimals(3, 4000);
    const r = parse(`\\PSpicture{1pt}{1pt}\\PSline{${texts.join('\n')}}\\endPSpicture`);
    expect(r.diagnostics).toEqual([]);
    const item = r.figures[0].items[0];
    const want = texts.map((t) => (Number(t) === 0 ? 0 : Number(t)));
    expect(item.type === 'polyline' && item.points).toEqual(want);
    const block =
      `\\PSpicture{1pt}{1pt}\n%pspictures-spline kind=natural parameterization=chordal\n` +
      `%pspictures-points ${texts.join(' ')}\n%pspictures-end\n\\endPSpicture`;
    const b = parse(block);
    expect(b.diagnostics).toEqual([]);
    const spline = b.figures[0].items[0];
    expect(spline.type === 'spline' && spline.points).toEqual(want);
  });

  it('never as -0, and the writer never writes exponents', () => {
    const r = parse('\\PSpicture{1pt}{1pt}\\PSline{-0 -0.0 1 1}\\endPSpicture');
    const item = r.figures[0].items[0];
    expect(item.type === 'polyline' && item.points.map((x) => Object.is(x, -0))).toEqual([false, false, false, false]);
    const tex = write({ ...r.figures[0], items: [{ ...item, points: [1e-9, -1e-9, 12345.678901234, 1] } as never] });
    expect(tex).toContain('\\PSline{0 0 12345.6789 1}');
  });
});

describe('point lists as the figure keeps them', () => {
  it('long and short lists, from the characters and through a macro, each its own array with its own numbers', () => {
    const list = (n: number, k: number) => Array.from({ length: n }, (_, i) => i * k - n);
    const long1 = list(3000, 1);
    const long2 = list(2400, 3);
    const macro = list(1200, 5);
    const source = String.raw`\def\p{${macro.join(' ')}}\PSpicture{1pt}{1pt}
\PSline{${long1.join(' ')}}\PSmark{1 2}\PSline{${long2.join(' ')}}\expandafter\PSline\expandafter{\p}\PSmark{3 4}\PSline{0 0 1,5 1}
\endPSpicture`;
    const r = parse(source);
    expect(r.diagnostics.filter((d) => d.severity === 'error')).toEqual([]);
    const lists = r.figures[0].items.map((i) => (i.type === 'polyline' || i.type === 'marks' ? i.points : null));
    expect(lists).toEqual([long1, [1, 2], long2, macro, [3, 4], [0, 0, 1.5, 1]]);
    // the scratch the reader collects numbers in is never a list of the figure twice
    expect(new Set(lists).size).toBe(lists.length);
    lists[0]![0] = 7;
    expect(lists.slice(1).some((l) => l![0] === 7)).toBe(false);
  });
});
