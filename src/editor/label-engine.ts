/**
 * The part of the label machinery the page fetches after its first paint: the label layout
 * with its metrics table, the canvas metrics, the web font's metrics table, and the web font
 * (KaTeX's Computer Modern faces, SIL Open Font License, from the katex package; Vite copies
 * the files beside the page).
 */
import { labelAlign } from '../figure/label-layout/geometry.js';
import { cachedLayout, REMEMBERED } from '../figure/label-layout/layout.js';
import { builtinMetrics, type LabelMetrics } from '../figure/label-layout/metrics.js';
import type { Scene } from '../figure/scene.js';
import type { LabelEngine } from './label-types.js';
import { SLICE_MS, yieldToPage } from './yield-to-page.js';
import { canvasMetrics, type TextMeasurer } from './view/canvas-metrics.js';
import { WEB_FACES } from './view/label-faces.js';
import { webFontMetrics } from './view/web-metrics.js';
import { paintRun } from './view/label-layers.js';
import { paintLayout } from './view/paint-layout.js';
import mainRegular from 'katex/dist/fonts/KaTeX_Main-Regular.woff2?url';
import mainItalic from 'katex/dist/fonts/KaTeX_Main-Italic.woff2?url';
import mainBold from 'katex/dist/fonts/KaTeX_Main-Bold.woff2?url';
import mathItalic from 'katex/dist/fonts/KaTeX_Math-Italic.woff2?url';
import typewriter from 'katex/dist/fonts/KaTeX_Typewriter-Regular.woff2?url';
import size1 from 'katex/dist/fonts/KaTeX_Size1-Regular.woff2?url';
import ams from 'katex/dist/fonts/KaTeX_AMS-Regular.woff2?url';
import caligraphic from 'katex/dist/fonts/KaTeX_Caligraphic-Regular.woff2?url';
import sansSerif from 'katex/dist/fonts/KaTeX_SansSerif-Regular.woff2?url';

export { builtinMetrics };
export { canvasMetrics, webFontMetrics };

/**
 * The metrics of the faces the canvas draws with, once `loaded` faces of the web font loaded:
 * from the web font's table when all of them did, else measured with `measurer` (a face that
 * failed falls to the system stack, which only the canvas can measure).
 */
export function pageMetrics(measurer: TextMeasurer, loaded: number): LabelMetrics {
  return loaded === WEB_FACES.length ? webFontMetrics(measurer) : canvasMetrics(measurer);
}

const URLS: Record<string, string> = {
  'Main-Regular': mainRegular,
  'Main-Italic': mainItalic,
  'Main-Bold': mainBold,
  'Math-Italic': mathItalic,
  'Typewriter-Regular': typewriter,
  'Size1-Regular': size1,
  'AMS-Regular': ams,
  'Caligraphic-Regular': caligraphic,
  'SansSerif-Regular': sansSerif,
};

/** The labels laid out with `metrics` (cached per metrics, text and box) and painted from their layout. */
export function labelEngine(metrics: LabelMetrics, measured: boolean): LabelEngine {
  const layout = (l: Parameters<LabelEngine['layout']>[0]) => cachedLayout(l.tex, labelAlign(l) === 'zero', metrics);
  const engine: LabelEngine = {
    layout,
    measured,
    paint: (ctx, scene, el, px) => paintLayout(ctx, scene, el, layout(el), px),
    paintRun: (ctx, scene, els, start, view) => paintRun(engine, ctx, scene, els, start, view),
  };
  return engine;
}

/**
 * Lays out the labels of the figure's Scene (`scene()`, read again between slices) with
 * `engine` in slices of a few milliseconds, yielding to the page between them, so that the
 * frame that installs the engine paints from its cache instead of laying out a figure's
 * hundreds of labels in one long task (cold code, in a page that has just loaded). When the
 * figure changes meanwhile (a share link or autosave that arrives while the label layout loads),
 * the new Scene's labels are laid out from its first (those laid out already are remembered). At
 * most the labels the cache keeps for sure; stops between two slices once `stop()` says so.
 * Resolves true when every label of the Scene at the end was laid out.
 */
export async function prepareLayouts(engine: LabelEngine, scene: () => Scene, stop: () => boolean): Promise<boolean> {
  let s = scene(),
    i = 0,
    done = 0,
    since = performance.now();
  for (;;) {
    // a slice: the Scene's next labels, until SLICE_MS have passed
    const els = s.elements;
    while (i < els.length && done < REMEMBERED && performance.now() - since < SLICE_MS) {
      const el = els[i++];
      if (el.type !== 'label') continue;
      engine.layout(el);
      done++;
    }
    if ((i >= els.length || done >= REMEMBERED) && scene() === s) return !stop();
    await yieldToPage();
    since = performance.now();
    if (stop()) return false;
    if (scene() !== s) {
      s = scene();
      i = 0;
      done = 0;
    }
  }
}

/**
 * Adds the web font's faces to `fonts` and waits until each has loaded or failed; returns how
 * many loaded. A face that fails (offline, or a page whose policy allows no font) is left out,
 * and the canvas falls back to the system stack after it. In the single-file editor the files
 * are data: URLs inside the page.
 */
export async function loadWebFonts(fonts: FontFaceSet): Promise<number> {
  const faces = WEB_FACES.map((f) => {
    const face = new FontFace(f.family, `url(${JSON.stringify(URLS[f.file])}) format("woff2")`, {
      style: f.style,
      weight: f.weight,
    });
    fonts.add(face);
    return face.load();
  });
  const results = await Promise.allSettled(faces);
  return results.filter((r) => r.status === 'fulfilled').length;
}
