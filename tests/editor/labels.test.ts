// Labels in the editor: once the label engine has loaded (the page does it after its first
// paint), the canvas draws each label's layout, and the hit box and selection outline are the
// label's box placed as \LTX \RTX \CTX \TX and \rotateRTX place it.
import { afterEach, describe, expect, it, vi } from 'vitest';
import { labelQuad, insideQuad } from '../../src/editor/hit.js';
import { labelEngine, prepareLayouts } from '../../src/editor/label-engine.js';
import { loadLabels, type LabelEngine } from '../../src/editor/labels.js';
import { SLICE_MS } from '../../src/editor/yield-to-page.js';
import { REMEMBERED } from '../../src/figure/label-layout/layout.js';
import { canvasMetrics } from '../../src/editor/view/canvas-metrics.js';
import { paintLabel, paintLabelRun } from '../../src/editor/view/paint-labels.js';
import { builtinMetrics, layoutLabel } from '../../src/figure/label-layout/index.js';
import { parse } from '../../src/tex/index.js';
import type { Scene, SceneLabel } from '../../src/figure/scene.js';
import { click, makeEditor } from './helpers.js';

const CM = 72.27 / 2.54; // pt per cm
const engine = labelEngine(builtinMetrics, false);

function editorWith(labels: string) {
  const { figures } = parse(`\\PSunit=1cm \\PSpicture{6\\PSunit}{4\\PSunit}${labels}\\endPSpicture`);
  const { ed } = makeEditor(figures[0]);
  ed.setLabels(engine);
  const els = ed.scene.elements.filter((e): e is SceneLabel => e.type === 'label');
  return { ed, els };
}

/** A 2D context that records the transforms, texts (with their font) and rectangles it is given. */
function recordingContext() {
  const calls: { op: string; args: number[]; text?: string; font?: string }[] = [];
  let font = '';
  const ctx = {
    setTransform: (...a: number[]) => calls.push({ op: 'setTransform', args: a }),
    rotate: () => {},
    scale: () => {},
    save: () => {},
    restore: () => {},
    transform: () => {},
    measureText: () => ({ width: 0 }),
    fillText: (text: string, x: number, y: number) => calls.push({ op: 'fillText', args: [x, y], text, font }),
    fillRect: (...a: number[]) => calls.push({ op: 'fillRect', args: a }),
    clearRect: () => {},
    drawImage: (_img: unknown, x: number, y: number) => calls.push({ op: 'drawImage', args: [x, y] }),
    set font(f: string) {
      font = f;
    },
    get font() {
      return font;
    },
    fillStyle: '',
  } as unknown as CanvasRenderingContext2D;
  return { calls, ctx };
}

const xs = (q: [number, number][]) => q.map((p) => p[0]);
const ys = (q: [number, number][]) => q.map((p) => p[1]);

describe('labels in the editor', () => {
  it('the hit box is the layout box, placed by \\RTX \\LTX \\CTX', () => {
    const { ed, els } = editorWith('\\RTX{\\bf Fig. 1: the sine}{1 2}\\LTX{$x^2$}{5 1}\\CTX{$\\frac12$}{3 3}');
    const w = layoutLabel('\\bf Fig. 1: the sine').width / CM;
    const q = labelQuad(ed.scene, els[0], ed.labelEm, ed.labels);
    expect(Math.min(...xs(q))).toBeCloseTo(1, 5);
    expect(Math.max(...xs(q))).toBeCloseTo(1 + w, 5);
    // centred vertically on the point: height and depth split about it
    const f = layoutLabel('\\bf Fig. 1: the sine');
    expect(Math.max(...ys(q)) - 2).toBeCloseTo((f.height + f.depth) / 2 / CM, 5);
    // \LTX ends at its point, \CTX is centred on it
    expect(Math.max(...xs(labelQuad(ed.scene, els[1], ed.labelEm, ed.labels)))).toBeCloseTo(5, 5);
    const c = xs(labelQuad(ed.scene, els[2], ed.labelEm, ed.labels));
    expect((Math.min(...c) + Math.max(...c)) / 2).toBeCloseTo(3, 5);
    // a click on the end of the long label hits it; just past its box, nothing
    expect(ed.hitItem(ed.docToScreen(1 + w - 0.05, 2))).toBe(0);
    expect(ed.hitItem(ed.docToScreen(1 + w + 0.4, 2))).toBe(-1);
    click(ed, 1 + w - 0.05, 2);
    expect(ed.ui.selection.items).toEqual([0]);
  });

  it('a turned label (\\rotateRTX) is hit along its turned box; a \\TX box by what it draws', () => {
    const { ed, els } = editorWith('\\rotateRTX{90}{a long word}{2 3}\\TX{\\hss left of it}{5 1}');
    const w = layoutLabel('a long word').width / CM;
    // 90 degrees clockwise: the text runs down from its point
    expect(ed.hitItem(ed.docToScreen(2.05, 3 - w + 0.1))).toBe(0);
    expect(ed.hitItem(ed.docToScreen(2 + w - 0.1, 3.05))).toBe(-1);
    // \TX: a box of width zero; its text ends at the point
    const q = labelQuad(ed.scene, els[1], ed.labelEm, ed.labels);
    expect(Math.max(...xs(q))).toBeCloseTo(5, 4);
    expect(Math.min(...xs(q))).toBeCloseTo(5 - layoutLabel('left of it').width / CM, 4);
    expect(ed.hitItem(ed.docToScreen(4.5, 1))).toBe(1);
    expect(insideQuad(q, 5.3, 1, 0.01)).toBe(false);
  });

  it('before the engine has loaded, a rough box of the plain text', () => {
    const { ed, els } = editorWith('\\RTX{$x$}{1 1}');
    ed.setLabels(null);
    const q = labelQuad(ed.scene, els[0], ed.labelEm, null);
    expect(Math.min(...xs(q))).toBe(1);
    expect(ed.hitItem(ed.docToScreen(1.05, 1))).toBe(0);
  });

  it('the canvas draws the layout: each glyph at its place in device pixels, rules as rectangles', () => {
    const { ed, els } = editorWith('\\RTX{$\\frac{a}{b}$}{1 1}');
    const { calls, ctx } = recordingContext();
    const cam = ed.ui.camera;
    paintLabel(ctx, ed.scene, els[0], cam, 2, ed.labelEm, ed.labels);
    const layout = layoutLabel('$\\frac{a}{b}$');
    const texts = calls.filter((c) => c.op === 'fillText');
    // KaTeX_Math draws the math italic a and b at the plain letters' code points
    expect(texts.map((t) => t.text)).toEqual(['a', 'b']);
    expect(texts[0].font).toMatch(/^italic normal normal [\d.]+px KaTeX_Math, /);
    const s = (cam.zoom * 2) / CM; // device pixels per pt (PSunit 1cm)
    const dy = -(layout.height - layout.depth) / 2;
    expect(texts[0].args[0]).toBeCloseTo(layout.glyphs[0].x * s, 4);
    expect(texts[0].args[1]).toBeCloseTo(-(layout.glyphs[0].y + dy) * s, 4);
    const rects = calls.filter((c) => c.op === 'fillRect');
    expect(rects).toHaveLength(1);
    expect(rects[0].args[2]).toBeCloseTo(layout.rules[0].width * s, 4);
    // the transform puts the label's point at the origin, in device pixels
    const t = calls[0].args;
    const p = ed.docToScreen(1, 1);
    expect([t[4], t[5]]).toEqual([p.x * 2, p.y * 2]);
  });

  it('a view that shows part of the figure paints only the labels it shows (and one whose box reaches in)', () => {
    const far = Array.from({ length: 9 }, (_, i) => `\\RTX{$x_${i}$ far}{${40 + i} 30}`).join('');
    // \LTX sets its box to the left of its point: the point is right of the view, the text in it
    const { ed, els } = editorWith(`\\RTX{$a$ near}{1 1}${far}\\LTX{a label long enough to reach in}{12 3}`);
    const { calls, ctx } = recordingContext();
    // each painted label's point, x in units (paintLabel sets the transform once a label)
    const painted = () => calls.filter((c) => c.op === 'setTransform').map((c) => c.args[4]);
    const paintAt = (x: number, top: number) => {
      calls.length = 0;
      // 100 CSS px a unit: the 1000 x 700 view shows x from `x` to x + 10, y from top - 7 to top
      paintLabelRun(
        ctx,
        ed.scene,
        els,
        0,
        { cam: { x, y: top, zoom: 100 }, w: 1000, h: 700, dpr: 1, em: ed.labelEm },
        ed.labels,
      );
      return painted().map((e) => Math.round(e / 100 + x));
    };
    expect(paintAt(0, 7)).toEqual([1, 12]);
    expect(paintAt(39, 33)).toEqual([40, 41, 42, 43, 44, 45, 46, 47, 48]);
    // nothing in view: nothing painted; before the layout has loaded every label is its plain text
    expect(paintAt(100, 100)).toEqual([]);
    calls.length = 0;
    paintLabelRun(
      ctx,
      ed.scene,
      els,
      0,
      { cam: { x: 100, y: 100, zoom: 100 }, w: 1000, h: 700, dpr: 1, em: ed.labelEm },
      null,
    );
    expect(painted()).toHaveLength(11);
  });

  it('a run of labels is painted once into a layer and copied, shifted while the view pans by whole pixels; by fractions, directly', () => {
    const row = Array.from(
      { length: 12 },
      (_, i) => `\\RTX{$y_${i}$}{${1 + (i % 4) * 2} ${1 + Math.floor(i / 4)}}`,
    ).join('');
    const { ed, els } = editorWith(row);
    const screen = recordingContext(),
      layer = recordingContext();
    const made: [number, number][] = [];
    vi.stubGlobal(
      'OffscreenCanvas',
      class {
        constructor(
          public width: number,
          public height: number,
        ) {
          made.push([width, height]);
        }
        getContext = () => layer.ctx;
      },
    );
    try {
      const frame = (cam: { x: number; y: number; zoom: number }) => {
        screen.calls.length = 0;
        layer.calls.length = 0;
        paintLabelRun(screen.ctx, ed.scene, els, 0, { cam, w: 1000, h: 700, dpr: 1, em: ed.labelEm }, ed.labels);
        const texts = (c: typeof screen.calls) => c.filter((k) => k.op === 'fillText').length;
        return {
          direct: texts(screen.calls),
          layer: texts(layer.calls),
          copies: screen.calls.filter((k) => k.op === 'drawImage').map((k) => k.args),
        };
      };
      const cam = { x: 0, y: 7, zoom: 100 };
      const glyphs = els.reduce((n, el) => n + ed.labels!.layout(el).glyphs.length, 0);
      // first seen: painted directly; seen again: into a layer with a margin of 175 px (a quarter of 700)
      expect(frame(cam)).toEqual({ direct: glyphs, layer: 0, copies: [] });
      expect(frame(cam)).toEqual({ direct: 0, layer: glyphs, copies: [[-175, -175]] });
      expect(made).toEqual([[1350, 1050]]);
      // a pan by 10 px right and 4 px down: the same layer, shifted; nothing painted again
      expect(frame({ ...cam, x: cam.x + 0.1, y: cam.y + 0.04 })).toEqual({
        direct: 0,
        layer: 0,
        copies: [[-185, -171]],
      });
      // by a fraction of a pixel: painted directly (a copy would blur); past the margin: the
      // layer painted again at that camera
      expect(frame({ ...cam, x: cam.x + 0.105 })).toEqual({ direct: glyphs, layer: 0, copies: [] });
      expect(frame({ ...cam, x: cam.x + 0.105 }).layer).toBe(glyphs);
      expect(frame({ ...cam, x: cam.x + 2.105 }).layer).toBe(glyphs);
      expect(frame({ ...cam, x: cam.x + 2.115 })).toEqual({ direct: 0, layer: 0, copies: [[-176, -175]] });
      // a zoom: painted directly
      expect(frame({ ...cam, zoom: 110 }).direct).toBe(glyphs);
    } finally {
      vi.unstubAllGlobals();
    }
  });

  it('metrics measured from the canvas, the table where it cannot measure', () => {
    const measured = canvasMetrics({
      font: '',
      measureText: (t: string) => ({
        width: t === 'x' ? 57 : 0,
        actualBoundingBoxLeft: -2,
        actualBoundingBoxRight: 55,
        actualBoundingBoxAscent: 43,
        actualBoundingBoxDescent: 1,
      }),
    });
    // the math italic x is measured as KaTeX_Math's x, at 100px
    expect(measured.glyph('math', '𝑥')).toEqual({
      width: 0.57,
      left: 0.02,
      bottom: -0.01,
      right: 0.55,
      top: 0.43,
      italic: builtinMetrics.glyph('math', '𝑥')!.italic,
    });
    // a width of 0 (nothing measured): the table's glyph; a character the table lacks: none
    expect(measured.glyph('rm', 'a')).toEqual(builtinMetrics.glyph('rm', 'a'));
    expect(measured.glyph('rm', '\u4e00')).toBeNull();
    // the radical keeps TeX's place (hanging below the baseline)
    expect(measured.glyph('math', '√')).toEqual(builtinMetrics.glyph('math', '√'));
  });
});

describe('the label engines installed after the first paint', () => {
  /** A Scene of labels only. */
  const sceneOf = (texts: string[]): Scene => ({
    box: { x: 0, y: 0, width: 10, height: 10 },
    unitBp: 28.35,
    warnings: [],
    elements: texts.map((tex, i) => ({
      type: 'label',
      x: i,
      y: 0,
      tex,
      text: tex,
      anchor: 'start',
      baseline: 'middle',
      rotate: 0,
      item: i,
      align: 'right',
    })),
  });
  const texts = (s: Scene) => s.elements.map((e) => (e as SceneLabel).tex);
  const busy = (ms: number) => {
    const t = performance.now();
    while (performance.now() - t < ms);
  };
  const measurer = {
    font: '',
    measureText: () => ({
      width: 50,
      actualBoundingBoxLeft: 0,
      actualBoundingBoxRight: 50,
      actualBoundingBoxAscent: 70,
      actualBoundingBoxDescent: 0,
    }),
  };
  /** `engine`, recording what it lays out, taking `ms` a label. */
  const recording = (ms: number) => {
    const laidOut: string[] = [];
    const e: LabelEngine = {
      ...engine,
      layout: (l) => {
        busy(ms);
        laidOut.push(l.tex);
        return engine.layout(l);
      },
    };
    return { e, laidOut };
  };
  afterEach(() => {
    vi.unstubAllGlobals();
  });

  it('a figure\u2019s labels are laid out in slices, the page running between them, before the engine is installed', async () => {
    const scene = sceneOf(Array.from({ length: 40 }, (_, i) => `$x_{${i}}$ slice`));
    const { e, laidOut } = recording(2);
    // the page's turns: a timer chain that runs whenever the preparation yields, noting how
    // many labels were laid out by then
    const turns: number[] = [];
    let running = true;
    const tick = () => {
      turns.push(laidOut.length);
      if (running) setTimeout(tick, 0);
    };
    setTimeout(tick, 0);
    expect(
      await prepareLayouts(
        e,
        () => scene,
        () => false,
      ),
    ).toBe(true);
    running = false;
    expect(laidOut).toEqual(texts(scene));
    // 80 ms of work: the page had turns between, and no slice ran past SLICE_MS and one label
    expect(turns.length).toBeGreaterThanOrEqual(4);
    const perSlice = turns.map((n, k) => n - (turns[k - 1] ?? 0));
    expect(Math.max(...perSlice)).toBeLessThanOrEqual(Math.floor(SLICE_MS / 2) + 1);
    // what was prepared is what a paint gets: the same layout objects
    for (const l of scene.elements as SceneLabel[]) expect(engine.layout(l)).toBe(engine.layout(l));
  });

  it('a figure that arrives during the preparation has its labels laid out before the engine is installed', async () => {
    const first = sceneOf(Array.from({ length: 40 }, (_, i) => `first ${i}`));
    const shared = sceneOf(['$y_1$ shared', 'two shared', '$\\frac a b$ shared']);
    let now = first;
    setTimeout(() => (now = shared), 15);
    const { e, laidOut } = recording(1);
    expect(
      await prepareLayouts(
        e,
        () => now,
        () => false,
      ),
    ).toBe(true);
    // some of the first figure, then every label of the one that replaced it
    expect(laidOut.slice(-3)).toEqual(texts(shared));
    expect(laidOut.length).toBeLessThan(43);
  });

  it('the preparation stops between slices when asked, and lays out no more than the cache keeps', async () => {
    const scene = sceneOf(Array.from({ length: 200 }, (_, i) => `stop ${i}`));
    const { e, laidOut } = recording(1);
    let stop = false;
    setTimeout(() => (stop = true), 30);
    expect(
      await prepareLayouts(
        e,
        () => scene,
        () => stop,
      ),
    ).toBe(false);
    expect(laidOut.length).toBeGreaterThan(0);
    expect(laidOut.length).toBeLessThan(200);
    const many = sceneOf(Array.from({ length: REMEMBERED + 50 }, (_, i) => `many ${i}`));
    let n = 0;
    const quick: LabelEngine = { ...engine, layout: (l) => (n++, engine.layout({ ...l, tex: 'many' })) };
    expect(
      await prepareLayouts(
        quick,
        () => many,
        () => false,
      ),
    ).toBe(true);
    expect(n).toBe(REMEMBERED);
  });

  /** A FontFace whose load waits for `gate`. */
  function stubFonts(gate: Promise<void>) {
    vi.stubGlobal(
      'FontFace',
      class {
        load = () => gate.then(() => this);
      },
    );
    return { add: () => undefined } as unknown as FontFaceSet;
  }

  it('the built-in table\u2019s engine shows the labels while the web font loads, then the measured one', async () => {
    let open!: () => void;
    const fonts = stubFonts(new Promise<void>((r) => (open = r)));
    const used: boolean[] = [];
    const scene = sceneOf(['$a+b$', 'table first']);
    const done = loadLabels(
      (e) => used.push(e.measured),
      measurer,
      fonts,
      () => scene,
    );
    await vi.waitFor(() => expect(used).toEqual([false]));
    open();
    await done;
    expect(used).toEqual([false, true]);
  });

  it('when the web font settles while the table\u2019s layouts are prepared, only the measured engine is installed', async () => {
    const fonts = stubFonts(Promise.resolve());
    const used: boolean[] = [];
    // enough labels that the table's preparation takes more than one slice
    const scene = sceneOf(Array.from({ length: 3000 }, (_, i) => `$\\frac{${i}}{2}+\\sqrt{y_${i}}$ settle`));
    await loadLabels(
      (e) => used.push(e.measured),
      measurer,
      fonts,
      () => scene,
    );
    expect(used).toEqual([true]);
  });
});
