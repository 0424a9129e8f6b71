/**
 * What a whole-figure replacement (New, Import, a shared link) changes outside the document,
 * kept by the figures on each side of it: Undo across the replacement brings back the view
 * before it (grid and camera), Redo the one after.
 */
import type { Figure } from '../figure/types.js';
import type { Camera } from './coords.js';
import type { UiState } from './state.js';

/** The view a figure was shown with. */
export interface ViewState {
  grid: UiState['grid'];
  camera: Camera;
}

/** The views each side of the replacements made, by the figure on the other side. */
export class ViewMemory {
  private views = new WeakMap<Figure, Map<Figure, ViewState>>();

  /** Remember that going from `from` to `to` shows `to` with `view`. */
  remember(from: Figure, to: Figure, view: ViewState): void {
    let m = this.views.get(from);
    if (!m) this.views.set(from, (m = new Map()));
    m.set(to, view);
  }

  /** The view `to` had when it was left for `from` (or reached from it), if one was remembered. */
  recall(from: Figure, to: Figure): ViewState | undefined {
    return this.views.get(from)?.get(to);
  }
}
