/**
 * What keeps the user's work: the autosave, the local history, and the rules for a figure
 * opened from someone else's share link.
 *
 * A shared figure is only looked at until the user edits it: it is never autosaved, the user's
 * own figure (the one the autosave holds) stays one click away ("Back to my figure"), and a
 * reload, or the editor opened without the link, shows the user's figure. The first edit of the
 * shared figure makes it the user's: their previous figure goes into the local history first,
 * and only then is the edited one saved in its place. Any other replacement of the whole
 * figure (New, Import, an example, an entry of the history) keeps the previous one in the
 * history too. No DOM here (storage and timers are given), so the rules are tested headless.
 */
import type { Figure } from '../figure/types.js';
import type { Editor } from './editor.js';
import { deserialize, serialize, STORAGE_KEY } from './persist.js';
import type { Saved } from './persist.js';
import { LocalHistory } from './local-history.js';
import type { KeyValueStore } from './local-history.js';

/** Milliseconds after the last change before the autosave runs. */
export const AUTOSAVE_DELAY = 400;

/** Where a damaged autosave is moved, so the next save does not overwrite it. */
export const DAMAGED_KEY = `${STORAGE_KEY}.damaged`;

/** What the page gives the keeper: storage and timers (the window's, or fakes in tests). */
export interface KeeperDeps {
  storage: KeyValueStore;
  setTimer(fn: () => void, ms: number): number;
  clearTimer(id: number): void;
}

/**
 * The autosave at start-up: the saved figure and settings (with notes on settings that fell back
 * to their defaults), or null, and what was wrong with a save that could not be read (it is kept
 * under `DAMAGED_KEY`).
 */
export function readAutosave(storage: KeyValueStore): {
  saved: (Saved & { notes: string[] }) | null;
  problem: string | null;
} {
  let text: string | null;
  try {
    text = storage.getItem(STORAGE_KEY);
  } catch (e) {
    return { saved: null, problem: (e as Error).message };
  }
  if (text === null) return { saved: null, problem: null };
  try {
    return { saved: deserialize(text), problem: null };
  } catch (e) {
    try {
      storage.setItem(DAMAGED_KEY, text);
    } catch {
      // no room: the damaged save stays where it is until the next save replaces it
    }
    return { saved: null, problem: (e as Error).message };
  }
}

/** A shared figure opened, and the user's own figure from before it (null: they had none saved). */
interface SharedSession {
  shared: Figure;
  mine: Figure | null;
}

export class WorkKeeper {
  readonly history: LocalHistory;
  /** Called when a shared figure comes on show or leaves it (the page shows or hides its banner). */
  onChange: () => void = () => {};
  private session: SharedSession | null = null;
  private timer = 0;
  private replacingOwn = false;
  /** The figure at the last change seen. */
  private last: Figure;

  constructor(
    private ed: Editor,
    private deps: KeeperDeps,
  ) {
    this.history = new LocalHistory(deps.storage);
    this.last = ed.figure;
  }

  /** Whether a shared figure is on show, untouched (Undo and Redo may bring it back on show). */
  get showingShared(): boolean {
    return this.session !== null && this.ed.figure === this.session.shared;
  }

  /** Whether "Back to my figure" has a figure to go back to. */
  get canGoBack(): boolean {
    return this.showingShared && this.session!.mine !== null;
  }

  /** The editor host's `replacing`: the figure being replaced goes into the history. */
  replacing(previous: Figure): void {
    if (this.replacingOwn || previous === this.session?.shared) return;
    try {
      this.history.keep(previous);
    } catch (e) {
      this.ed.setMessage(
        `The previous figure could not be kept in the history (${(e as Error).message}); Undo still brings it back`,
      );
    }
  }

  /** Shows a shared figure (already checked and accepted by the user) without saving it. */
  openShared(figure: Figure): void {
    let mine: Figure | null;
    if (this.showingShared) mine = this.session!.mine;
    else {
      this.flush();
      mine = this.hasSave() ? this.ed.figure : null;
    }
    this.replaceOwn(figure);
    this.session = { shared: this.ed.figure, mine };
    this.onChange();
  }

  /** Back from the shared figure to the user's own (what the autosave holds); Undo shows the shared one again. */
  back(): void {
    if (!this.canGoBack) return;
    this.replaceOwn(this.session!.mine!);
    this.onChange();
  }

  /** Opens entry `i` of the history (the current figure goes into the history in its place). */
  openEntry(i: number): boolean {
    const entry = this.history.list()[i];
    if (!entry) return false;
    this.history.remove(i);
    this.ed.replaceFigure(entry.figure);
    return true;
  }

  /** To be called after every change of the document. */
  docChanged(): void {
    if (this.replacingOwn) return;
    const last = this.last;
    this.last = this.ed.figure;
    this.react(last);
  }

  private react(last: Figure): void {
    const s = this.session;
    if (s) {
      const f = this.ed.figure;
      if (f === s.shared) return this.onChange(); // looked at (again, after an Undo): not saved
      if (s.mine && last === s.mine)
        s.mine = f; // back on their own figure, the user edits it
      else if (f !== s.mine) {
        // the first edit makes the shared figure the user's: their own is kept first
        if (s.mine) {
          try {
            this.history.keep(s.mine);
          } catch (e) {
            this.ed.setMessage(
              `Your own figure could not be kept in the history (${(e as Error).message}), so the shared figure's edits are not saved; Download or share them`,
            );
            return;
          }
        }
        this.session = null;
      }
      this.onChange();
    }
    this.deps.clearTimer(this.timer);
    this.timer = this.deps.setTimer(() => this.save(), AUTOSAVE_DELAY);
  }

  /** Saves now if a save is due (the page calls it when it is hidden or closed). */
  flush(): void {
    if (!this.timer) return;
    this.deps.clearTimer(this.timer);
    this.save();
  }

  private save(): void {
    this.timer = 0;
    // a shared figure the user has not made theirs is never saved (nor an edit of it while
    // their own figure could not be kept)
    if (this.session && this.ed.figure !== this.session.mine) return;
    if (this.ed.store.inTransaction) {
      this.timer = this.deps.setTimer(() => this.save(), AUTOSAVE_DELAY);
      return;
    }
    const ui = this.ed.ui;
    try {
      this.deps.storage.setItem(
        STORAGE_KEY,
        serialize({
          figure: this.ed.figure,
          exportFormat: ui.exportFormat,
          precision: ui.precision,
          gridStep: ui.grid.step,
          snap: ui.grid.snap,
        }),
      );
    } catch (e) {
      this.ed.setMessage(`Autosave failed: ${(e as Error).message}`);
    }
  }

  private hasSave(): boolean {
    try {
      return this.deps.storage.getItem(STORAGE_KEY) !== null;
    } catch {
      return false;
    }
  }

  /** Replaces the figure as the keeper's own move: not kept in the history, not a change to react to. */
  private replaceOwn(f: Figure): void {
    this.replacingOwn = true;
    try {
      this.ed.replaceFigure(f);
    } finally {
      this.replacingOwn = false;
      this.last = this.ed.figure;
    }
  }
}
