/**
 * The clipboard that speaks TeX, headless: Copy and Cut write the selected items as PSpicture
 * TeX that pastes back to the same items and styles in any figure; Paste inserts a snippet's
 * items (one undo step, selected), asks insert or replace for a whole picture, opens a whole
 * document, and refuses bad TeX with its line, the figure unchanged.
 */
import { describe, it, expect, vi } from 'vitest';
import { makeEditor, key, mulberry32 } from './helpers.js';
import type { Editor } from '../../src/editor/editor.js';
import { pasteTeX } from '../../src/editor/paste.js';
import type { PasteAnswers, PictureChoice } from '../../src/editor/paste.js';
import { adoptItem, copiedTeX } from '../../src/editor/clipboard.js';
import { COPY_REFUSED } from '../../src/editor/actions/file.js';
import type { TrustChoice } from '../../src/editor/foreign.js';
import { write } from '../../src/tex/writer.js';
import { parseFigure } from '../../src/tex/index.js';
import { createFigure, defaultStyle } from '../../src/figure/style.js';
import { validateFigure } from '../../src/figure/validate.js';
import { FIGURE_LIMITS } from '../../src/figure/limits.js';
import type { Figure, Item } from '../../src/figure/types.js';
import { randomFigure } from '../tex/random-figure.js';

const CM = { value: 1, unit: 'truecm' } as const;

/** A figure of 10 x 6 units of `unit` holding `items`. */
function figure(items: Item[], unit: Figure['unit'] = CM, origin: [number, number] = [0, 0]): Figure {
  return {
    ...createFigure({ width: { value: 10, unit: 'PSunit' }, height: { value: 6, unit: 'PSunit' }, unit, origin }),
    items,
  };
}

const curve: Item = {
  type: 'spline',
  kind: 'natural',
  parameterization: 'uniform',
  points: [1, 1, 3, 4, 5, 2, 8, 3],
  style: defaultStyle(),
};
const dashedFilledCircle: Item = {
  type: 'circle',
  x: 2,
  y: 3,
  r: 1.5,
  style: { ...defaultStyle(), dash: { value: 2, unit: 'pt' }, fill: 0.8, lineWidth: { value: 1, unit: 'pt' } },
};

/** Answers that record what was asked, in order. */
function answers(
  opts: { trust?: TrustChoice; picture?: PictureChoice } = {},
): PasteAnswers & { asked: string[]; documents: string[] } {
  const asked: string[] = [];
  const documents: string[] = [];
  return {
    asked,
    documents,
    trust: (found) => {
      asked.push(`trust:${found.length}`);
      return Promise.resolve(opts.trust ?? 'anyway');
    },
    picture: (n) => {
      asked.push(`picture:${n}`);
      return Promise.resolve(opts.picture ?? 'insert');
    },
    document: (text) => void documents.push(text),
  };
}

/** The last text the editor put on the clipboard. */
const clip = (host: { copied: string[] }) => host.copied[host.copied.length - 1];

/** Presses a key with Ctrl and waits for what it does (Copy and Cut load their code on first use). */
async function ctrl(ed: Editor, k: string): Promise<boolean> {
  const before = ed.ui.message;
  const done = key(ed, k, { ctrlKey: true });
  if (done) await vi.waitFor(() => expect(ed.ui.message).not.toBe(before));
  return done;
}

/** Copy items `sel` of `ed` with Ctrl+C, as the keyboard does. */
async function copy(ed: Editor, sel: number[]): Promise<void> {
  ed.select({ items: sel, handles: [] });
  expect(await ctrl(ed, 'c')).toBe(true);
}

describe('Copy', () => {
  it('Ctrl+C copies a curve as the TeX the writer gives it, which pastes back to the same curve in another figure', async () => {
    const a = makeEditor(figure([dashedFilledCircle, curve]));
    await copy(a.ed, [1]);
    const text = clip(a.host);
    // the writer's own line for the curve, and nothing of the circle
    const line = write(figure([curve]))
      .split('\n')
      .find((l) => l.startsWith('\\spline'))!;
    expect(text).toContain(line);
    expect(text).not.toContain('PScircle');
    expect(a.ed.ui.message).toMatch(/Copied 1 item as PSpicture TeX/);
    const b = makeEditor(figure([]));
    expect(await pasteTeX(b.ed, text, answers())).toBe('inserted');
    expect(b.ed.figure.items).toEqual([curve]);
    expect(b.ed.exportText('tex')).toContain(line);
  });

  it('a styled item is copied with the state commands it needs, in a group, and pastes with the same style', async () => {
    const a = makeEditor(figure([curve, dashedFilledCircle]));
    await copy(a.ed, [1]);
    const text = clip(a.host);
    expect(text).toMatch(/^% pspictures: copied from a picture with \\PSunit=1truecm\n\{\\setPSlinewidth\{1pt\}/);
    // the group sets the dash and width back (PostScript state that a } does not undo)
    expect(text.trimEnd().endsWith('\\PScircle{2 3 1.5}\n\\setPSlinewidth{0.5pt}\n\\nodashes}')).toBe(true);
    // items after the group, in TeX, are back in the picture's initial state
    const read = parseFigure(`\\PSpicture{10bp}{10bp}${text}\\PSline{0 0 1 1}\\endPSpicture`);
    expect(read.items[0].style).toEqual(dashedFilledCircle.style);
    expect(read.items[1].style).toEqual(defaultStyle());
    const b = makeEditor(figure([curve]));
    await pasteTeX(b.ed, text, answers());
    expect(b.ed.figure.items[1]).toEqual(dashedFilledCircle);
  });

  it('an item with default style is written bare, as a user would type it', () => {
    const text = copiedTeX(figure([curve]), [0], 5);
    expect(text.split('\n')[1]).toBe('\\spline{1 1 3 4 5 2 8 3}');
  });

  it('a selected point copies its whole item; the SVG of the selection goes along', async () => {
    const { ed, host } = makeEditor(figure([curve, dashedFilledCircle]));
    ed.select({ items: [], handles: [{ item: 1, h: 0 }] });
    await ctrl(ed, 'c');
    expect(clip(host)).toContain('\\PScircle{2 3 1.5}');
    const svg = host.copiedSvg[host.copiedSvg.length - 1]!;
    expect(svg).toMatch(/^<\?xml|^<svg/);
    // the circle alone (filled light gray), not the spline
    expect(svg.match(/<path /g)).toHaveLength(1);
    expect(svg).toContain('fill="#cccccc"');
  });

  it('with nothing selected, Ctrl+C copies the export text (as the panel\u2019s Copy) and says so', async () => {
    const { ed, host } = makeEditor(figure([curve]));
    ed.select({ items: [], handles: [] });
    await ctrl(ed, 'c');
    expect(clip(host)).toBe(ed.exportText());
    expect(clip(host)).toContain('\\PSpicture');
    expect(ed.ui.message).toBe('Nothing selected: copied the whole figure as PSpicture TeX');
  });

  it('a curve joined to a \\longpath that is not copied starts its own path, and the copy is valid', async () => {
    const lp: Item = { type: 'longpath', x: 0, y: 0, style: defaultStyle() };
    const joined: Item = { ...curve, style: { ...defaultStyle(), connect: true } };
    const text = copiedTeX(figure([lp, joined]), [1], 5);
    const b = makeEditor(figure([]));
    await pasteTeX(b.ed, text, answers());
    expect(b.ed.figure.items).toEqual([curve]);
    // both together keep the join
    const both = makeEditor(figure([]));
    await pasteTeX(both.ed, copiedTeX(figure([lp, joined]), [0, 1], 5), answers());
    expect(both.ed.figure.items).toEqual([lp, joined]);
  });

  it('any selection of a random figure pastes back to the same items (200 seeded figures)', async () => {
    const rand = mulberry32(13);
    for (let n = 0; n < 200; n++) {
      const f = randomFigure(rand);
      const sel = f.items.map((_, i) => i);
      const b = makeEditor({ ...f, items: [] });
      const out = await pasteTeX(b.ed, copiedTeX(f, sel, 5), answers());
      if (!f.items.length) {
        expect(out).toBe('nothing');
        continue;
      }
      expect(out).toBe('inserted');
      expect(b.ed.figure.items).toEqual(f.items.map((it) => adoptItem(it, f, f.origin)));
      expect(validateFigure(b.ed.figure)).toEqual([]);
    }
  });

  it('a random part of a random figure pastes back to its items, a join to an item left behind undone (200 figures)', async () => {
    const rand = mulberry32(31);
    for (let n = 0; n < 200; n++) {
      const f = randomFigure(rand);
      const sel = f.items.map((_, i) => i).filter(() => rand() < 0.5);
      if (!sel.length) continue;
      // a curve still joins when the item before it is copied too and is itself a \longpath or joined
      const want: Item[] = [];
      for (const i of sel) {
        const it = f.items[i];
        const prev = want[want.length - 1];
        const joined = sel.includes(i - 1) && (prev.type === 'longpath' || prev.style.connect);
        want.push(it.style.connect && !joined ? { ...it, style: { ...it.style, connect: false } } : it);
      }
      const b = makeEditor({ ...f, items: [] });
      expect(await pasteTeX(b.ed, copiedTeX(f, sel, 5), answers())).toBe('inserted');
      expect(b.ed.figure.items).toEqual(want.map((it) => adoptItem(it, f, f.origin)));
      expect(validateFigure(b.ed.figure)).toEqual([]);
    }
  });
});

describe('Cut', () => {
  it('Ctrl+X copies the items and removes them, one undo step puts them back', async () => {
    const { ed, host } = makeEditor(figure([curve, dashedFilledCircle]));
    ed.select({ items: [0], handles: [] });
    expect(await ctrl(ed, 'x')).toBe(true);
    expect(ed.figure.items).toEqual([dashedFilledCircle]);
    expect(ed.ui.message).toMatch(/^Cut 1 item/);
    expect(clip(host)).toContain('\\spline{');
    ed.dispatch('undo');
    expect(ed.figure.items).toEqual([curve, dashedFilledCircle]);
    ed.dispatch('redo');
    await pasteTeX(ed, clip(host), answers());
    expect(ed.figure.items).toEqual([dashedFilledCircle, curve]);
  });

  it('with nothing selected Ctrl+X does nothing (the key is left to the page)', () => {
    const { ed, host } = makeEditor(figure([curve]));
    expect(key(ed, 'x', { ctrlKey: true })).toBe(false);
    expect(ed.figure.items).toEqual([curve]);
    expect(host.copied).toEqual([]);
  });

  it('a clipboard that refuses: Copy says so (not "Copied"), Cut keeps the items', async () => {
    const { ed, host } = makeEditor(figure([curve, dashedFilledCircle]));
    host.refuseCopy = true;
    ed.select({ items: [0], handles: [] });
    expect(await ctrl(ed, 'c')).toBe(true);
    expect(ed.ui.message).toBe(COPY_REFUSED);
    expect(await ctrl(ed, 'x')).toBe(true);
    expect(ed.ui.message).toBe(`Nothing was cut. ${COPY_REFUSED}`);
    expect(ed.figure.items).toEqual([curve, dashedFilledCircle]);
    expect(ed.store.canUndo).toBe(false);
    // the export panel's Copy too
    ed.dispatch('copy');
    await vi.waitFor(() => expect(ed.ui.message).toBe(COPY_REFUSED));
  });

  it('an edit while the clipboard is written: Cut copies but removes nothing from the edited figure', async () => {
    const { ed, host } = makeEditor(figure([curve, dashedFilledCircle]));
    let release!: (ok: boolean) => void;
    host.copyText = () => new Promise<boolean>((r) => (release = r));
    ed.select({ items: [1], handles: [] });
    expect(key(ed, 'x', { ctrlKey: true })).toBe(true);
    await vi.waitFor(() => expect(release).toBeTypeOf('function'));
    ed.setFigure({ ...ed.figure, items: [curve] }); // the user deleted the circle meanwhile
    const edited = ed.figure;
    release(true);
    await vi.waitFor(() => expect(ed.ui.message).toBe('Copied, not cut: the figure changed while it was copied'));
    expect(ed.figure).toBe(edited);
  });
});

describe('Paste a snippet', () => {
  it('\\PScircle{1 1 0.5}: one circle more, selected; Undo removes it', async () => {
    const { ed } = makeEditor(figure([curve]));
    const before = ed.figure;
    expect(await pasteTeX(ed, '\\PScircle{1 1 0.5}', answers())).toBe('inserted');
    expect(ed.figure.items).toHaveLength(2);
    expect(ed.figure.items[1]).toEqual({ type: 'circle', x: 1, y: 1, r: 0.5, style: defaultStyle() });
    expect(ed.ui.selection).toEqual({ items: [1], handles: [] });
    expect(ed.ui.message).toBe('Pasted 1 item');
    ed.dispatch('undo');
    expect(ed.figure).toBe(before);
  });

  it('a \\spline line and state commands: the items with that state', async () => {
    const { ed } = makeEditor(figure([]));
    await pasteTeX(ed, '\\setdash{3pt}\n\\spline{0 0 1 2 3 1}\n\\PSline{0 0 4 4}', answers());
    expect(ed.figure.items.map((i) => i.type)).toEqual(['spline', 'polyline']);
    expect(ed.figure.items.every((i) => i.style.dash?.value === 3)).toBe(true);
    expect(ed.ui.message).toBe('Pasted 2 items');
  });

  it('the same items pasted twice: the second copy beside the first (twice the grid step), a third beyond', async () => {
    const { ed } = makeEditor(figure([]));
    const s = ed.ui.grid.step;
    await pasteTeX(ed, '\\PScircle{1 1 0.5}', answers());
    await pasteTeX(ed, '\\PScircle{1 1 0.5}', answers());
    await pasteTeX(ed, '\\PScircle{1 1 0.5}', answers());
    const xy = ed.figure.items.map((i) => (i.type === 'circle' ? [i.x, i.y] : []));
    const want = [0, 1, 2].map((k) => [1 + 2 * k * s, 1 - 2 * k * s]);
    xy.forEach((p, k) => {
      expect(p[0]).toBeCloseTo(want[k][0], 10);
      expect(p[1]).toBeCloseTo(want[k][1], 10);
    });
    expect(ed.ui.message).toMatch(/beside the items they copy/);
  });

  it('copy then paste into the same figure: the copy lands beside the original', async () => {
    const { ed, host } = makeEditor(figure([curve]));
    await copy(ed, [0]);
    await pasteTeX(ed, clip(host), answers());
    const p = (ed.figure.items[1] as { points: number[] }).points;
    expect(p[0]).toBeCloseTo(1 + 2 * ed.ui.grid.step, 10);
  });

  it('keeps coordinates in picture units across a different \\PSunit, and says so', async () => {
    const a = makeEditor(figure([curve], CM));
    await copy(a.ed, [0]);
    const b = makeEditor(figure([], { value: 1, unit: 'bp' }));
    await pasteTeX(b.ed, clip(a.host), answers());
    expect((b.ed.figure.items[0] as { points: number[] }).points).toEqual(curve.points);
    expect(b.ed.ui.message).toBe(
      'Pasted 1 item; coordinates kept in picture units (copied with \\PSunit=1truecm, this picture has 1bp)',
    );
  });

  it('keeps coordinates across a different \\llcoords origin, and moves an item\u2019s own \\llcoords into the figure\u2019s', async () => {
    const own: Item = { ...curve, origin: [-2, -1] }; // in figure coordinates: points - (-2 - 0, -1 - 0)
    const a = makeEditor(figure([curve, own], CM, [0, 0]));
    await copy(a.ed, [0, 1]);
    const b = makeEditor(figure([], CM, [-5, -3]));
    await pasteTeX(b.ed, clip(a.host), answers());
    expect(b.ed.figure.items[0]).toEqual(curve);
    expect(b.ed.figure.items[1]).toEqual({ ...curve, points: curve.points.map((v, i) => v + (i % 2 ? 1 : 2)) });
  });

  it('during a draft, the paste ends the draft and selects the pasted items with the select tool', async () => {
    const { ed } = makeEditor(figure([]));
    ed.setTool('spline');
    await pasteTeX(ed, '\\PScircle{1 1 0.5}', answers());
    expect(ed.ui.tool).toBe('select');
    expect(ed.ui.selection.items).toEqual([0]);
  });
});

describe('Paste a whole picture or a document', () => {
  const picture = '{\\PSunit=1bp\\PSpicture{20bp}{20bp}\\PScircle{5 5 2}\\PSline{0 0 3 3}\\endPSpicture}';

  it('Insert into this figure: its items added (coordinates kept), the figure\u2019s unit and size unchanged', async () => {
    const { ed } = makeEditor(figure([curve]));
    const a = answers({ picture: 'insert' });
    expect(await pasteTeX(ed, picture, a)).toBe('inserted');
    expect(a.asked).toEqual(['picture:2']);
    expect(ed.figure.items.map((i) => i.type)).toEqual(['spline', 'circle', 'polyline']);
    expect(ed.figure.unit).toEqual(CM);
    expect(ed.ui.selection.items).toEqual([1, 2]);
    ed.dispatch('undo');
    expect(ed.figure.items).toEqual([curve]);
  });

  it('Replace the figure: the picture replaces it, Undo brings it back', async () => {
    const { ed } = makeEditor(figure([curve]));
    const before = ed.figure;
    expect(await pasteTeX(ed, picture, answers({ picture: 'replace' }))).toBe('replaced');
    expect(ed.figure.unit).toEqual({ value: 1, unit: 'bp' });
    expect(ed.figure.items).toHaveLength(2);
    expect(ed.ui.message).toMatch(/replaces the figure; Undo brings it back/);
    ed.dispatch('undo');
    expect(ed.figure).toBe(before);
  });

  it('Cancel: the figure as it was, no undo step', async () => {
    const { ed } = makeEditor(figure([curve]));
    const before = ed.figure;
    expect(await pasteTeX(ed, picture, answers({ picture: 'cancel' }))).toBe('cancelled');
    expect(ed.figure).toBe(before);
    expect(ed.store.canUndo).toBe(false);
    expect(ed.ui.message).toBe('Paste cancelled; the figure is as it was');
  });

  it('a whole document opens in the Document panel, the figure untouched', async () => {
    const { ed } = makeEditor(figure([curve]));
    const doc = `\\documentclass{article}\\begin{document}\n${picture}\n\\end{document}\n`;
    const a = answers();
    expect(await pasteTeX(ed, doc, a)).toBe('document');
    expect(a.documents).toEqual([doc]);
    expect(a.asked).toEqual([]);
    expect(ed.figure.items).toEqual([curve]);
  });

  it('several pictures (no document around them) open in the Document panel too, not only the first', async () => {
    const { ed } = makeEditor(figure([curve]));
    const two = `${picture}\n\n${picture.replace('PSpicture{', 'PSpicture{2')}`;
    const a = answers();
    expect(await pasteTeX(ed, two, a)).toBe('document');
    expect(a.documents).toEqual([two]);
    expect(ed.figure.items).toEqual([curve]);
  });
});

describe('Paste: bad input and raw code', () => {
  /** Pastes and checks that nothing changed: same figure, no undo step. */
  async function refused(text: string, a = answers()): Promise<string> {
    const { ed } = makeEditor(figure([curve]));
    const before = ed.figure;
    const out = await pasteTeX(ed, text, a);
    expect(out === 'failed' || out === 'nothing' || out === 'cancelled').toBe(true);
    expect(ed.figure).toBe(before);
    expect(ed.store.canUndo).toBe(false);
    return ed.ui.message;
  }

  it('an error is said with its line, the figure unchanged', async () => {
    expect(await refused('\\PScircle{1 1 0.5}\n\\PSline{0 0 1 1}\n\\PScircle{1 1 0.5')).toMatch(
      /^Paste failed: line 3: \\PScircle: missing \} at the end of the point list/,
    );
    expect(await refused('\\spline{0 0 1 x 2 2}')).toMatch(/^Paste failed: line 1: /);
    // an argument left open is said at its snippet's last line, not at a blank line after it
    expect(await refused('\\PScircle{1 1 0.5}\n\\PSline{0 0 1 1\n\n')).toMatch(/^Paste failed: line 2: /);
  });

  it('an unbalanced } is said as such, not as a missing \\endPSpicture', async () => {
    expect(await refused('\\PScircle{1 1 0.5}}\n\\PSline{0 0 1 1}')).toBe(
      'Paste failed: line 1: unbalanced }: no { to close',
    );
  });

  it('a picture with an error is said with its line and listed for the Import dialog', async () => {
    const failed: number[] = [];
    const a = {
      ...answers(),
      failed: (_t: string, r: { diagnostics: { line: number }[] }) => void failed.push(r.diagnostics[0].line),
    };
    expect(await refused('\\PSpicture{10bp}{10bp}\n\\PScircle{1 1\n\\endPSpicture', a)).toMatch(
      /^Paste failed: line \d+:/,
    );
    expect(failed).toHaveLength(1);
  });

  it('text with no picture commands, and an empty clipboard: nothing pasted, said so', async () => {
    expect(await refused('hello world')).toMatch(
      /^Nothing to paste: no PSpicture items in the text; line 1: text "hello world"/,
    );
    expect(await refused('  \n')).toBe('Nothing to paste: the clipboard holds no text');
  });

  it('text over the size bound is refused before it is read', async () => {
    const big = '\\PScircle{1 1 0.5}\n'.repeat(Math.ceil(FIGURE_LIMITS.sourceChars / 19) + 1);
    expect(await refused(big)).toMatch(/^Paste failed: the text is .*, more than the 32 MiB the editor reads/);
  });

  it('a paste that would pass the item limit is refused, the figure unchanged', async () => {
    const many = figure(
      Array.from({ length: FIGURE_LIMITS.items - 1 }, (_, i) => ({ ...curve, points: [i, 0, i, 1] })),
    );
    const { ed } = makeEditor(many);
    expect(await pasteTeX(ed, '\\PScircle{1 1 0.5}\\PScircle{2 2 0.5}', answers())).toBe('failed');
    expect(ed.figure).toBe(many);
    expect(ed.ui.message).toMatch(/^Paste failed: the figure has 10,001 items; the editor opens at most 10,000$/);
  });

  it('raw code: the question comes first, naming the items; Cancel leaves the figure', async () => {
    const a = answers({ trust: 'cancel' });
    expect(await refused('\\PScircle{1 1 0.5}\n\\PS{(/tmp/x) (w) file}', a)).toBe(
      'Paste cancelled; the figure is as it was',
    );
    expect(a.asked).toEqual(['trust:1']);
  });

  it('raw code in a whole picture is asked about before insert or replace; "without" drops those items', async () => {
    const { ed } = makeEditor(figure([]));
    const a = answers({ trust: 'without', picture: 'insert' });
    const tex = '\\PSpicture{10bp}{10bp}\\PScircle{1 1 0.5}\\LTX{\\input /etc/hostname}{1 1}\\endPSpicture';
    expect(await pasteTeX(ed, tex, a)).toBe('inserted');
    expect(a.asked).toEqual(['trust:1', 'picture:1']);
    expect(ed.figure.items.map((i) => i.type)).toEqual(['circle']);
    expect(ed.ui.message).toBe('Pasted 1 item, without the item of raw code');
  });

  it('"Open anyway" keeps the raw code item', async () => {
    const { ed } = makeEditor(figure([]));
    await pasteTeX(ed, '\\PS{0 0 moveto (x) show}', answers({ trust: 'anyway' }));
    expect(ed.figure.items).toEqual([{ type: 'ps', code: '0 0 moveto (x) show', style: defaultStyle() }]);
  });
});

describe('the clipboard actions', () => {
  it('are listed with their shortcuts for ?', () => {
    const { ed } = makeEditor();
    const keys = Object.fromEntries(ed.actions.map((a) => [a.name, a.keys]));
    expect(keys).toMatchObject({ copySelection: 'Ctrl+C', cut: 'Ctrl+X', paste: 'Ctrl+V', duplicate: 'Ctrl+D' });
  });

  it('Paste from a menu asks the page to read the clipboard; Ctrl+V is left to the page\u2019s paste event', () => {
    const { ed, host } = makeEditor();
    ed.dispatch('paste');
    expect(host.calls).toContain('paste');
    expect(key(ed, 'v', { ctrlKey: true })).toBe(false);
  });
});
