/** `readPictures` and `replacePictures`: a paper's pictures edited in place, every other byte kept. */
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { readPictures, replacePictures, parse, write } from '../../src/index.js';
import type { Figure, Item } from '../../src/figure/types.js';

const bytes = readFileSync(new URL('./fixtures/paper.tex', import.meta.url));
const paper = bytes.toString('latin1');

/** The figure with its first curve's second point moved. */
function moved(f: Figure): Figure {
  const items = f.items.map(
    (it, i) =>
      (i === 0 && 'points' in it ? { ...it, points: it.points.map((v, k) => (k === 2 ? v + 0.5 : v)) } : it) as Item,
  );
  return { ...f, items };
}

/** Where two texts first and last differ: [first, lastOldEnd, lastNewEnd]. */
function diffRange(a: string, b: string): [number, number, number] {
  let i = 0;
  while (i < a.length && i < b.length && a[i] === b[i]) i++;
  let ea = a.length,
    eb = b.length;
  while (ea > i && eb > i && a[ea - 1] === b[eb - 1]) {
    ea--;
    eb--;
  }
  return [i, ea, eb];
}

describe('readPictures', () => {
  it('finds the three pictures of a 200-line paper with their lines and spans', () => {
    expect(paper.split('\n').length).toBeGreaterThan(200);
    const ps = readPictures(paper);
    expect(ps.map((p) => p.line)).toEqual([
      paper.split('\n').findIndex((l) => l.includes('the first picture')) + 1,
      paper.split('\n').findIndex((l) => l.includes('\\PSpicture{5')) + 1,
      paper.split('\n').findIndex((l) => l.includes('\\begin{PSpicture}')) + 1,
    ]);
    expect(paper.slice(ps[1].start, ps[1].end)).toMatch(/^\\PSpicture\{5\\PSunit\}[^]*\\endPSpicture$/);
    expect(paper.slice(ps[2].start, ps[2].end)).toMatch(/^\\begin\{PSpicture\}[^]*\\end\{PSpicture\}$/);
    expect(ps.map((p) => p.closed)).toEqual([true, true, true]);
    // the third is drawn through the author's macro \myaxes, which the reader expands (its two
    // lines are items of the figure), and says so
    expect(ps[0].diagnostics).toEqual([]);
    expect(ps.map((p) => p.through)).toEqual([[], [], ['myaxes']]);
    expect(ps[2].figure.items.map((it) => it.type)).toEqual(['polyline', 'polyline', 'spline']);
    expect(ps[2].diagnostics.map((d) => d.message).join()).toMatch(/read through the document's macros.*\\myaxes/);
    expect(ps.map((p) => p.shared)).toEqual([false, false, false]);
  });

  it('spans a picture made by a macro from the macro use, and one ended by a macro to its use', () => {
    const doc = '\\def\\fig{\\PSpicture{2pt}{2pt}\\PSline{0 0 1 1}\\endPSpicture}\n' + 'a \\fig{} b\n';
    const [p] = readPictures(doc);
    expect(doc.slice(p.start, p.end)).toBe('\\fig');
    expect(p).toMatchObject({ line: 2, closed: true, through: ['fig'], shared: false });
    const ended = '\\def\\fin{\\endPSpicture}\\PSpicture{2pt}{2pt}\\PSline{0 0 1 1}\\fin   x';
    const [q] = readPictures(ended);
    expect(ended.slice(q.start, q.end)).toBe('\\PSpicture{2pt}{2pt}\\PSline{0 0 1 1}\\fin');
    expect(q.through).toEqual(['fin']);
  });

  it('a picture left open is found but marked open', () => {
    const ps = readPictures('x \\PSpicture{1pt}{1pt}\\PSline{0 0 1 1}');
    expect(ps).toHaveLength(1);
    expect(ps[0].closed).toBe(false);
    expect(() =>
      replacePictures('x \\PSpicture{1pt}{1pt}\\PSline{0 0 1 1}', [{ picture: 0, figure: ps[0].figure }]),
    ).toThrow(/never closed/);
  });
});

describe('replacePictures', () => {
  it('edits the second picture: the bytes differ only inside it, Latin-1 kept', () => {
    const ps = readPictures(paper);
    const r = replacePictures(paper, [{ picture: 1, figure: moved(ps[1].figure) }]);
    expect(r.changed).toEqual([1]);
    const [first, oldEnd] = diffRange(paper, r.text);
    expect(first).toBeGreaterThanOrEqual(ps[1].start);
    expect(oldEnd).toBeLessThanOrEqual(ps[1].end);
    // back to bytes: everything before and after the picture is the same bytes
    const out = Buffer.from(r.text, 'latin1');
    expect(out.subarray(0, ps[1].start).equals(bytes.subarray(0, ps[1].start))).toBe(true);
    const tail = bytes.length - ps[1].end;
    expect(out.subarray(out.length - tail).equals(bytes.subarray(bytes.length - tail))).toBe(true);
    // the new picture reads as the edited figure, the others as before
    const again = parse(r.text).figures;
    expect(write(again[1])).toBe(write(moved(ps[1].figure)));
    expect(write(again[0])).toBe(write(ps[0].figure));
  });

  it('is stable: a picture written once is replaced with its own group, not nested in another', () => {
    const ps = readPictures(paper);
    const once = replacePictures(paper, [{ picture: 1, figure: moved(ps[1].figure) }]).text;
    const ps1 = readPictures(once);
    expect(once.slice(ps1[1].start, ps1[1].end)).toMatch(/^\{\\PSunit=[^\n]*\n\\PSpicture[^]*\\endPSpicture\}$/);
    const twice = replacePictures(once, [{ picture: 1, figure: ps1[1].figure }]);
    expect(twice.changed).toEqual([]);
    expect(twice.text).toBe(once);
  });

  it('keeps CRLF line endings, inside the new picture too', () => {
    const crlf = paper.replace(/\n/g, '\r\n');
    const ps = readPictures(crlf);
    const r = replacePictures(crlf, [{ picture: 0, figure: moved(ps[0].figure) }]);
    expect(r.changed).toEqual([0]);
    expect(r.text).not.toMatch(/[^\r]\n/);
    const [first, oldEnd] = diffRange(crlf, r.text);
    expect(first).toBeGreaterThanOrEqual(ps[0].start);
    expect(oldEnd).toBeLessThanOrEqual(ps[0].end);
  });

  it('several edits at once, in any order; no edit gives the same text', () => {
    const ps = readPictures(paper);
    const r = replacePictures(paper, [
      { picture: 2, figure: moved(ps[2].figure) },
      { picture: 0, figure: moved(ps[0].figure) },
    ]);
    expect(r.changed).toEqual([0, 2]);
    const again = readPictures(r.text);
    expect(paper.slice(ps[1].start, ps[1].end)).toBe(r.text.slice(again[1].start, again[1].end));
    expect(replacePictures(paper, [])).toEqual({ text: paper, changed: [] });
  });

  it("rewrites a picture read through the author's macros expanded: their values, without them", () => {
    const ps = readPictures(paper);
    const r = replacePictures(paper, [{ picture: 2, figure: moved(ps[2].figure) }]);
    expect(r.changed).toEqual([2]);
    const [first, oldEnd, newEnd] = diffRange(paper, r.text);
    expect(first).toBeGreaterThanOrEqual(ps[2].start);
    expect(oldEnd).toBeLessThanOrEqual(ps[2].end);
    const again = readPictures(r.text)[2];
    const written = r.text.slice(again.start, again.end);
    expect(written).not.toMatch(/myaxes/);
    expect(written).toMatch(/\\PSline\{0 0 4.5 0\}\n\\PSline\{0 0 0 3\}/);
    expect(again.through).toEqual([]);
    expect(again.figure.items).toHaveLength(3);
    // the definition stays, as every byte outside the picture
    expect(r.text.slice(0, first)).toContain('\\def\\myaxes{');
    expect(newEnd - first).toBeGreaterThan(0);
    // a whole picture made by one macro use is replaced where it is used; the other use stays
    const doc = '\\def\\fig{\\PSpicture{2pt}{2pt}\\PSline{0 0 1 1}\\endPSpicture}\na \\fig{} b \\fig\n';
    const [p0] = readPictures(doc);
    const out = replacePictures(doc, [{ picture: 0, figure: moved(p0.figure) }]).text;
    expect(out.startsWith('\\def\\fig{\\PSpicture{2pt}{2pt}\\PSline{0 0 1 1}\\endPSpicture}\na {\\PSunit=')).toBe(true);
    expect(out.endsWith('\\endPSpicture}{} b \\fig\n')).toBe(true);
  });

  it('refuses a picture that shares its source with another (one macro use draws both)', () => {
    const doc = '\\def\\two{\\PSpicture{2pt}{2pt}\\endPSpicture\\PSpicture{3pt}{3pt}\\endPSpicture}\n\\two\n';
    const ps = readPictures(doc);
    expect(ps.map((p) => [p.shared, doc.slice(p.start, p.end)])).toEqual([
      [true, '\\two'],
      [true, '\\two'],
    ]);
    expect(() => replacePictures(doc, [{ picture: 1, figure: moved(ps[1].figure) }])).toThrow(
      /picture 1 \(line 2\) shares its source with another picture/,
    );
  });

  it('refuses edits of pictures the document does not have, and duplicates, with clear messages', () => {
    const f = readPictures(paper)[0].figure;
    expect(() => replacePictures(paper, [{ picture: 3, figure: f }])).toThrow(/no picture 3 \(the document has 3/);
    expect(() => replacePictures(paper, [{ picture: -1, figure: f }])).toThrow(RangeError);
    expect(() => replacePictures(paper, [{ picture: 0.5, figure: f }])).toThrow(RangeError);
    expect(() =>
      replacePictures(paper, [
        { picture: 0, figure: f },
        { picture: 0, figure: f },
      ]),
    ).toThrow(/edited twice/);
    expect(() =>
      replacePictures(paper, [{ picture: 0, figure: { ...f, width: { value: NaN, unit: 'pt' } } }]),
    ).toThrow();
    expect(() => readPictures(42 as unknown as string)).toThrow(TypeError);
  });
});
