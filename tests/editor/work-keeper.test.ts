import { describe, it, expect } from 'vitest';
import { Editor } from '../../src/editor/editor.js';
import { headlessHost } from '../../src/editor/host.js';
import { sineExample } from '../../src/editor/example.js';
import { AUTOSAVE_DELAY, DAMAGED_KEY, readAutosave, WorkKeeper } from '../../src/editor/work-keeper.js';
import { HISTORY_KEY, HISTORY_SIZE } from '../../src/editor/local-history.js';
import { serialize, STORAGE_KEY } from '../../src/editor/persist.js';
import { createFigure, defaultStyle } from '../../src/figure/index.js';
import type { Figure } from '../../src/figure/types.js';

/** Local storage as a Map, which can be made to refuse writes of one key (a full quota). */
class FakeStorage {
  data = new Map<string, string>();
  full: string | null = null;
  getItem(k: string): string | null {
    return this.data.get(k) ?? null;
  }
  setItem(k: string, v: string): void {
    if (this.full !== null && (k === this.full || this.full === '*'))
      throw new DOMException('the quota has been exceeded', 'QuotaExceededError');
    this.data.set(k, v);
  }
}

/** Timers run by hand: `tick(ms)` runs what is due. */
class FakeTimers {
  now = 0;
  private next = 1;
  private due = new Map<number, { at: number; fn: () => void }>();
  set = (fn: () => void, ms: number) => {
    const id = this.next++;
    this.due.set(id, { at: this.now + ms, fn });
    return id;
  };
  clear = (id: number) => void this.due.delete(id);
  tick(ms: number): void {
    this.now += ms;
    for (const [id, t] of [...this.due]) {
      if (t.at <= this.now) {
        this.due.delete(id);
        t.fn();
      }
    }
  }
}

function shared(): Figure {
  const f = createFigure({ width: { value: 4, unit: 'PSunit' }, height: { value: 3, unit: 'PSunit' } });
  f.items.push({ type: 'circle', x: 2, y: 1.5, r: 1, style: defaultStyle() });
  return f;
}

/** An editor as the page makes it: the host's `replacing` goes to the keeper, every change to docChanged. */
function setup(savedFigure: Figure | null = sineExample()) {
  const storage = new FakeStorage();
  if (savedFigure) storage.setItem(STORAGE_KEY, serialize({ figure: savedFigure }));
  const timers = new FakeTimers();
  const host = headlessHost();
  let keeper: WorkKeeper | null = null;
  host.replacing = (p) => keeper!.replacing(p);
  const ed = new Editor({ figure: savedFigure ?? sineExample(), host });
  keeper = new WorkKeeper(ed, { storage, setTimer: timers.set, clearTimer: timers.clear });
  ed.subscribe((d) => {
    if (d.doc) keeper!.docChanged();
  });
  const savedText = () => {
    const s = storage.getItem(STORAGE_KEY);
    return s && JSON.stringify(JSON.parse(s).figure);
  };
  const historyFigures = () =>
    (JSON.parse(storage.getItem(HISTORY_KEY) ?? '[]') as { figure: Figure }[]).map((e) => e.figure);
  return { storage, timers, ed, keeper, savedText, historyFigures };
}

const nudge = (ed: Editor) => {
  ed.select({ items: [0], handles: [] });
  ed.dispatch('nudge', { dx: 1, dy: 0 });
};

describe('WorkKeeper: the autosave, the history and shared figures', () => {
  it('saves the figure and the settings when the edits pause, not before', () => {
    const { ed, timers, savedText } = setup(null);
    expect(savedText()).toBeNull();
    nudge(ed);
    timers.tick(AUTOSAVE_DELAY - 1);
    expect(savedText()).toBeNull();
    timers.tick(1);
    expect(savedText()).toBe(JSON.stringify(ed.figure));
  });

  it('a shared figure is looked at, never saved; its own figure stays one click away; Undo shows it again', () => {
    const { ed, keeper, timers, savedText, historyFigures } = setup();
    const mine = ed.figure;
    const before = savedText();
    keeper.openShared(shared());
    expect(keeper.showingShared).toBe(true);
    expect(keeper.canGoBack).toBe(true);
    expect(ed.figure.items[0].type).toBe('circle');
    timers.tick(10 * AUTOSAVE_DELAY);
    keeper.flush();
    expect(savedText()).toBe(before);
    expect(historyFigures()).toEqual([]); // nothing of the user's is replaced: nothing to keep
    keeper.back();
    expect(ed.figure).toBe(mine);
    expect(keeper.showingShared).toBe(false);
    ed.dispatch('undo'); // the shared figure again, still only looked at
    expect(keeper.showingShared).toBe(true);
    timers.tick(10 * AUTOSAVE_DELAY);
    expect(savedText()).toBe(before);
  });

  it("the first edit of the shared figure keeps the user's in the history, then saves the edit", () => {
    const { ed, keeper, timers, savedText, historyFigures } = setup();
    const mine = JSON.stringify(ed.figure);
    keeper.openShared(shared());
    nudge(ed);
    expect(keeper.showingShared).toBe(false);
    expect(historyFigures().map((f) => JSON.stringify(f))).toEqual([mine]);
    timers.tick(AUTOSAVE_DELAY);
    expect(savedText()).toBe(JSON.stringify(ed.figure));
    expect(ed.figure.items[0]).toMatchObject({ type: 'circle', x: ed.ui.grid.step + 2 });
  });

  it('when the history cannot take the user\u2019s figure, the edit of the shared one is not saved over it', () => {
    const { ed, keeper, timers, storage, savedText } = setup();
    const before = savedText();
    keeper.openShared(shared());
    storage.full = HISTORY_KEY;
    nudge(ed);
    timers.tick(10 * AUTOSAVE_DELAY);
    keeper.flush();
    expect(savedText()).toBe(before);
    expect(ed.ui.message).toMatch(/^Your own figure could not be kept in the history \(the quota has been exceeded\)/);
    storage.full = null;
    nudge(ed); // room again: kept, then saved
    timers.tick(AUTOSAVE_DELAY);
    expect(savedText()).toBe(JSON.stringify(ed.figure));
  });

  it('a second link while the first is on show keeps the way back to the user\u2019s figure', () => {
    const { ed, keeper } = setup();
    const mine = ed.figure;
    keeper.openShared(shared());
    const other = shared();
    other.items[0] = { ...other.items[0], r: 0.5 } as never;
    keeper.openShared(other);
    expect(keeper.canGoBack).toBe(true);
    keeper.back();
    expect(ed.figure).toBe(mine);
  });

  it('with no figure of their own saved, a shared figure has nothing to go back to and is saved once edited', () => {
    const { ed, keeper, timers, savedText, historyFigures } = setup(null);
    keeper.openShared(shared());
    expect(keeper.showingShared).toBe(true);
    expect(keeper.canGoBack).toBe(false);
    nudge(ed);
    timers.tick(AUTOSAVE_DELAY);
    expect(savedText()).toBe(JSON.stringify(ed.figure));
    expect(historyFigures()).toEqual([]);
  });

  it('back on their own figure, the user edits it: saved as theirs, and Undo to the shared one saves nothing', () => {
    const { ed, keeper, timers, savedText } = setup();
    keeper.openShared(shared());
    keeper.back();
    nudge(ed);
    timers.tick(AUTOSAVE_DELAY);
    const edited = JSON.stringify(ed.figure);
    expect(savedText()).toBe(edited);
    ed.dispatch('undo');
    ed.dispatch('undo');
    expect(keeper.showingShared).toBe(true);
    timers.tick(10 * AUTOSAVE_DELAY);
    expect(savedText()).toBe(edited);
  });

  it('New, Import and the history keep the replaced figure; opening an entry keeps the current one', async () => {
    const { ed, keeper, historyFigures } = setup();
    const first = JSON.stringify(ed.figure);
    ed.dispatch('new');
    await Promise.resolve(); // New asks first (the host's answer is a promise)
    expect(historyFigures().map((f) => JSON.stringify(f))).toEqual([first]);
    ed.importTeX('\\PSpicture{4cm}{2cm}\\PScircle{1 1 1}\\endPSpicture');
    expect(historyFigures()).toHaveLength(1); // the empty New figure is not worth keeping
    const circle = JSON.stringify(ed.figure);
    expect(keeper.openEntry(0)).toBe(true);
    expect(JSON.stringify(ed.figure)).toBe(first);
    expect(historyFigures().map((f) => JSON.stringify(f))).toEqual([circle]);
    expect(keeper.openEntry(5)).toBe(false);
  });

  it('the history keeps the last 8, the newest first, and gives way to the autosave when storage is full', () => {
    const { ed, keeper, storage, historyFigures } = setup();
    for (let k = 0; k < HISTORY_SIZE + 3; k++) {
      const f = shared();
      f.items[0] = { ...f.items[0], r: 0.1 * (k + 1) } as never;
      keeper.replacing(f);
    }
    const rs = historyFigures().map((f) => (f.items[0] as { r: number }).r);
    expect(rs).toHaveLength(HISTORY_SIZE);
    expect(rs[0]).toBeCloseTo(1.1);
    // a full storage: the oldest entries go until the new one fits
    const data = storage.data;
    const size = () => data.get(HISTORY_KEY)!.length;
    const limit = size() - 100;
    const setItem = storage.setItem.bind(storage);
    storage.setItem = (k, v) => {
      if (k === HISTORY_KEY && v.length > limit) throw new DOMException('full', 'QuotaExceededError');
      setItem(k, v);
    };
    keeper.replacing(ed.figure);
    expect(historyFigures().length).toBeLessThan(HISTORY_SIZE);
    expect(JSON.stringify(historyFigures()[0])).toBe(JSON.stringify(ed.figure));
  });

  it('a damaged autosave is put aside (not overwritten by the next save) and said', () => {
    const storage = new FakeStorage();
    storage.setItem(STORAGE_KEY, '{"figure": {"version": 1, "items": "nope"}}');
    const r = readAutosave(storage);
    expect(r.saved).toBeNull();
    expect(r.problem).toMatch(/items: must be an array/);
    expect(storage.getItem(DAMAGED_KEY)).toBe('{"figure": {"version": 1, "items": "nope"}}');
    expect(readAutosave(new FakeStorage())).toEqual({ saved: null, problem: null });
  });
});
