/** Helpers for driving the headless editor with synthetic pointer events in document coordinates. */
import { Editor } from '../../src/editor/editor.js';
import { headlessHost } from '../../src/editor/host.js';
import type { Figure } from '../../src/figure/types.js';
import type { PointerInput } from '../../src/editor/tools/tool.js';
import { loadBackends } from '../../src/editor/io.js';
import { loadArrange } from '../../src/editor/arrange.js';

// The page fetches the PostScript, EPS and TikZ exporters after its first paint; the headless
// editor of the tests has them from the start (tests/editor/io.test.ts covers the wait).
await loadBackends();
// and the arranging chunks (the stacking order, align, distribute, snapping to items)
await loadArrange();

export type TestHost = ReturnType<typeof headlessHost>;

export function makeEditor(figure?: Figure, answer = true): { ed: Editor; host: TestHost } {
  const host = headlessHost(answer);
  const ed = new Editor({ figure, host, viewport: { width: 1000, height: 700 } });
  return { ed, host };
}

type Mods = Partial<
  Pick<PointerInput, 'shiftKey' | 'altKey' | 'ctrlKey' | 'metaKey' | 'button' | 'pointerType' | 'pointerId'>
>;

/** Screen position of a document point. */
export function at(ed: Editor, x: number, y: number): { x: number; y: number } {
  const s = ed.docToScreen(x, y);
  return { x: s.x, y: s.y };
}

export function down(ed: Editor, x: number, y: number, m: Mods = {}): void {
  ed.pointerDown({ ...at(ed, x, y), button: 0, pointerId: 1, pointerType: 'mouse', ...m });
}
export function move(ed: Editor, x: number, y: number, m: Mods = {}): void {
  ed.pointerMove({ ...at(ed, x, y), button: 0, pointerId: 1, pointerType: 'mouse', ...m });
}
export function up(ed: Editor, x: number, y: number, m: Mods = {}): void {
  ed.pointerUp({ ...at(ed, x, y), button: 0, pointerId: 1, pointerType: 'mouse', ...m });
}

/** A click at a document point. */
export function click(ed: Editor, x: number, y: number, m: Mods = {}): void {
  down(ed, x, y, m);
  up(ed, x, y, m);
}

/** A double-click, as browsers deliver it: two clicks, then dblclick. */
export function dblclick(ed: Editor, x: number, y: number, m: Mods = {}): void {
  click(ed, x, y, m);
  click(ed, x, y, m);
  ed.doubleClick({ ...at(ed, x, y), button: 0, ...m });
}

/** Clicks at each of the document points `pts` in turn (the current tool places them). */
export function clicks(ed: Editor, ...pts: [number, number][]): void {
  for (const [x, y] of pts) click(ed, x, y);
}

/** A drag in `steps` moves from one document point to another. */
export function drag(ed: Editor, x0: number, y0: number, x1: number, y1: number, m: Mods = {}, steps = 5): void {
  down(ed, x0, y0, m);
  for (let i = 1; i <= steps; i++) move(ed, x0 + ((x1 - x0) * i) / steps, y0 + ((y1 - y0) * i) / steps, m);
  up(ed, x1, y1, m);
}

export function key(
  ed: Editor,
  k: string,
  m: { shiftKey?: boolean; ctrlKey?: boolean; metaKey?: boolean; altKey?: boolean } = {},
): boolean {
  return ed.keyDown({ key: k, ...m });
}

export { mulberry32 } from '../seeded-random.js';
