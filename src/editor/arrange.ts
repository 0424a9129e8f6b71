/**
 * Arranging: its two chunks, loaded after the page's first paint
 * (as the back ends are) so the first download stays small: arrange-ops.ts (the stacking order,
 * align and distribute by drawn bounds) and snapping.ts (the index of other items' points a
 * drag snaps to). Until they are there, the commands say so and a drag snaps to the grid only.
 */
import type * as ArrangeOps from './arrange-ops.js';
import type * as Snapping from './snapping.js';

/** A module fetched once, on demand; `get` starts the fetch and answers null until it is there. */
class Lazy<M> {
  private mod: M | null = null;
  private loading: Promise<void> | null = null;
  constructor(private readonly fetch: () => Promise<M>) {}

  load(): Promise<void> {
    this.loading ??= this.fetch().then(
      (m) => {
        this.mod = m;
      },
      (e: unknown) => {
        this.loading = null; // a failed fetch (offline) may be tried again
        throw e;
      },
    );
    return this.loading;
  }

  get(): M | null {
    if (!this.mod) this.load().catch(() => {});
    return this.mod;
  }
}

/** The stacking order, align and distribute. */
export const arrangeOps = new Lazy<typeof ArrangeOps>(() => import('./arrange-ops.js'));
/** Snapping to other items. */
export const snapping = new Lazy<typeof Snapping>(() => import('./snapping.js'));

/** Loads both chunks (the page after its first paint; the tests before they start). */
export function loadArrange(): Promise<void> {
  return Promise.all([arrangeOps.load(), snapping.load()]).then(() => {});
}
