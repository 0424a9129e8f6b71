/**
 * The small local history: the last few figures the editor replaced (by New, Import, an example,
 * a shared figure the user went on to edit, or an older figure opened from here), kept in local
 * storage next to the autosave, so a figure replaced by mistake is still there after a reload.
 */
import type { Figure } from '../figure/types.js';
import { figureToJSON } from '../figure/json.js';
import { deserialize } from './persist.js';

/** The local storage key of the history. */
export const HISTORY_KEY = 'pspictures.editor.history.v1';

/** How many figures the history keeps (the oldest goes first; fewer when storage is full). */
export const HISTORY_SIZE = 8;

/** One figure of the history, and when it was kept (ms since 1970). */
export interface HistoryEntry {
  savedAt: number;
  figure: Figure;
}

/** The part of the Storage interface the history uses (local storage, or a Map in tests). */
export interface KeyValueStore {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

/**
 * The history in a store: `list()` reads it (newest first, skipping entries that do not read
 * back), `keep(figure)` adds one, `remove(i)` drops one.
 */
export class LocalHistory {
  constructor(
    private store: KeyValueStore,
    private now: () => number = Date.now,
  ) {}

  /** The entries, newest first; an entry that is damaged or past the limits is left out. */
  list(): HistoryEntry[] {
    let raw: unknown;
    try {
      raw = JSON.parse(this.store.getItem(HISTORY_KEY) ?? '[]');
    } catch {
      return [];
    }
    if (!Array.isArray(raw)) return [];
    const out: HistoryEntry[] = [];
    for (const e of raw.slice(0, HISTORY_SIZE)) {
      try {
        const savedAt = (e as { savedAt?: unknown }).savedAt;
        // an entry reads as a save does: the same checks of the figure
        const { figure } = deserialize(JSON.stringify({ figure: (e as { figure?: unknown }).figure }));
        out.push({ savedAt: typeof savedAt === 'number' && Number.isFinite(savedAt) ? savedAt : 0, figure });
      } catch {
        // skipped: a damaged entry is not worth losing the others for
      }
    }
    return out;
  }

  /**
   * Keeps a figure as the newest entry (unless it is the newest already, or empty). When storage
   * is full the oldest entries give way; throws only if even the figure alone does not fit.
   */
  keep(figure: Figure): void {
    if (figure.items.length === 0) return;
    const text = figureToJSON(figure);
    const entries = this.list();
    if (entries[0] && figureToJSON(entries[0].figure) === text) return;
    entries.unshift({ savedAt: this.now(), figure });
    this.write(entries.slice(0, HISTORY_SIZE));
  }

  /** Drops entry `i` (it was opened: it is the current figure now). */
  remove(i: number): void {
    const entries = this.list();
    if (i < 0 || i >= entries.length) return;
    entries.splice(i, 1);
    this.write(entries);
  }

  private write(entries: HistoryEntry[]): void {
    for (let n = entries.length; n >= 1; n--) {
      try {
        this.store.setItem(HISTORY_KEY, JSON.stringify(entries.slice(0, n)));
        return;
      } catch (e) {
        if (n === 1) throw e;
      }
    }
    this.store.setItem(HISTORY_KEY, '[]');
  }
}

/** A line about a figure for the history's list: `2 splines, 1 label; 7.2 × 2.4 \PSunit`. */
export function describeFigure(f: Figure): string {
  const counts = new Map<string, number>();
  for (const it of f.items) counts.set(it.type, (counts.get(it.type) ?? 0) + 1);
  const NAMES: Record<string, [string, string]> = {
    spline: ['spline', 'splines'],
    polyline: ['line', 'lines'],
    circle: ['circle', 'circles'],
    arc: ['arc', 'arcs'],
    arrow: ['arrow', 'arrows'],
    label: ['label', 'labels'],
    marks: ['mark set', 'mark sets'],
    ps: ['\\PS code', '\\PS codes'],
    longpath: ['long path', 'long paths'],
  };
  const parts = [...counts].map(([t, n]) => `${n} ${NAMES[t]?.[n === 1 ? 0 : 1] ?? t}`);
  const size = `${f.width.value} \u00d7 ${f.height.value} ${f.width.unit === 'PSunit' ? '\\PSunit' : f.width.unit}`;
  return `${parts.join(', ') || 'empty'}; ${size}`;
}
