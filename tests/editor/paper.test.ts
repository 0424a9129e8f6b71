/** The open document (src/editor/paper.ts): pictures, edits, what saving loses, the bytes written. */
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { Paper, MAX_PAPER_BYTES } from '../../src/editor/paper.js';
import type { Figure, LabelItem } from '../../src/figure/types.js';
import { defaultStyle } from '../../src/figure/style.js';
import { admitDocument } from '../../src/editor/document-trust.js';
import type { FoundRawCode, TrustChoice } from '../../src/editor/foreign.js';

const bytes = new Uint8Array(readFileSync(new URL('../tex/fixtures/paper.tex', import.meta.url)));
const open = () => {
  const p = Paper.open('paper.tex', bytes);
  if (typeof p === 'string') throw new Error(p);
  return p;
};
const withLabel = (f: Figure, text: string): Figure => ({
  ...f,
  items: [...f.items, { type: 'label', text, x: 1, y: 1, align: 'center', style: defaultStyle() } as LabelItem],
});

describe('Paper', () => {
  it('opens a Latin-1 paper: three pictures, nothing edited, saving needs no write', () => {
    const p = open();
    expect(p.encoding).toBe('latin1');
    expect(p.pictures).toHaveLength(3);
    expect(p.editedCount).toBe(0);
    p.keep(0, p.figure(0));
    expect(p.isEdited(0)).toBe(false);
    expect(p.save()).toEqual({ bytes, changed: [] });
  });

  it('saves an edit of picture 2 and only that; after saving the edit is the saved state', () => {
    const p = open();
    const f = withLabel(p.figure(1), '$x$');
    p.keep(1, f);
    expect(p.isEdited(1)).toBe(true);
    expect(p.warnings()).toEqual([]);
    const r = p.save();
    if (typeof r === 'string') throw new Error(r);
    expect(r.changed).toEqual([1]);
    const start = p.pictures[1].start;
    expect(r.bytes.subarray(0, start)).toEqual(bytes.subarray(0, start));
    expect(p.editedCount).toBe(0);
    p.keep(1, f); // the editor still holds the same figure: no new edit
    expect(p.isEdited(1)).toBe(false);
  });

  it('says that saving writes the macro picture expanded', () => {
    const p = open();
    p.keep(2, withLabel(p.figure(2), 'a'));
    expect(p.warnings()).toEqual([
      `Picture 3 (line ${p.pictures[2].line}): drawn through \\myaxes; saved expanded, without them`,
    ]);
    const r = p.save();
    if (typeof r === 'string') throw new Error(r);
    const text = new TextDecoder('latin1').decode(r.bytes);
    expect(text.slice(p.pictures[2].start, p.pictures[2].end)).toMatch(/^\{\\PSunit=[^]*\\PSline\{0 0 4 0\}[^]*\}$/);
  });

  it('refuses what it cannot do, with a message: no picture, too large, a character Latin-1 lacks', () => {
    expect(Paper.open('a.tex', new TextEncoder().encode('\\documentclass{article}\nno pictures\n'))).toMatch(
      /a\.tex has no \\PSpicture/,
    );
    expect(Paper.open('big.tex', new Uint8Array(MAX_PAPER_BYTES + 1))).toMatch(/big\.tex is 16\.0 MB/);
    const p = open();
    p.keep(0, withLabel(p.figure(0), '\u2192'));
    expect(p.save()).toMatch(/Latin-1.*not saved/);
    expect(p.isEdited(0)).toBe(true); // the edit is kept
  });

  it('keeps a UTF-8 document UTF-8, its byte-order mark too', () => {
    const text = '\ufeff\\documentclass{article}\n% caf\u00e9\n\\PSpicture{4pt}{3pt}\\PSline{0 0 1 1}\\endPSpicture\n';
    const p = Paper.open('u.tex', new TextEncoder().encode(text));
    if (typeof p === 'string') throw new Error(p);
    expect(p.encoding).toBe('utf8');
    p.keep(0, withLabel(p.figure(0), '\u2192'));
    const r = p.save();
    if (typeof r === 'string') throw new Error(r);
    const out = new TextDecoder('utf-8', { ignoreBOM: true }).decode(r.bytes);
    expect(out.startsWith('\ufeff\\documentclass{article}\n% caf\u00e9\n{\\PSunit=1bp\n')).toBe(true);
    expect(out).toContain('\u2192');
  });
});

describe('a document holding raw code (admitDocument)', () => {
  const DOC = String.raw`\documentclass{article}
\usepackage{pspictures}
\begin{document}
{\PSunit=1cm\PSpicture{3\PSunit}{2\PSunit}\PScircle{1 1 0.5}\endPSpicture}
{\PSunit=1cm\PSpicture{3\PSunit}{2\PSunit}\PSline{0 0 2 1}\PS{(/tmp/x) (w) file}\endPSpicture}
{\PSunit=1cm\PSpicture{3\PSunit}{2\PSunit}\CTX{\input{secret}}{1 1}\PScircle{2 1 0.5}\endPSpicture}
\end{document}
`;
  const paper = () => {
    const p = Paper.open('doc.tex', new TextEncoder().encode(DOC));
    if (typeof p === 'string') throw new Error(p);
    return p;
  };
  const figures = () => {
    const p = paper();
    return p.pictures.map((_, k) => p.figure(k));
  };
  const asking = (choice: TrustChoice) => {
    const asked: FoundRawCode[][] = [];
    return { asked, ask: (found: FoundRawCode[]) => (asked.push(found), Promise.resolve(choice)) };
  };

  it('asks once about every picture, each finding naming its picture', async () => {
    const { asked, ask } = asking('anyway');
    const figs = figures();
    const r = await admitDocument(figs, ask);
    expect(asked).toHaveLength(1);
    expect(asked[0].map((f) => [f.picture, f.type, f.item])).toEqual([
      [1, 'ps', 1],
      [2, 'label', 0],
    ]);
    expect(asked[0][0].found).toContain('file');
    expect(r).toEqual({ figures: figs, dropped: 0 });
  });

  it('"without": those items left out of their pictures, the others the same figures', async () => {
    const figs = figures();
    const r = await admitDocument(figs, asking('without').ask);
    expect(r!.dropped).toBe(2);
    expect(r!.figures[0]).toBe(figs[0]);
    expect(r!.figures[1].items.map((i) => i.type)).toEqual(['polyline']);
    expect(r!.figures[2].items.map((i) => i.type)).toEqual(['circle']);
  });

  it('a cancel opens nothing; a document without raw code is not asked about', async () => {
    expect(await admitDocument(figures(), asking('cancel').ask)).toBeNull();
    const { asked, ask } = asking('cancel');
    const p = open();
    const figs = p.pictures.map((_, k) => p.figure(k));
    expect(await admitDocument(figs, ask)).toEqual({ figures: figs, dropped: 0 });
    expect(asked).toEqual([]);
  });
});
