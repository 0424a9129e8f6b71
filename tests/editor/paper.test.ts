/** The open document (src/editor/paper.ts): pictures, edits, what saving loses, the bytes written. */
import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { Paper, MAX_PAPER_BYTES } from '../../src/editor/paper.js';
import type { Figure, LabelItem } from '../../src/figure/types.js';
import { defaultStyle } from '../../src/figure/style.js';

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
