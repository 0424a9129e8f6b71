/**
 * The Scene of the editor's figure: resolved once per figure. During a drag, a figure that
 * differs from the last only in one spline's points is patched instead: only that curve is
 * re-solved (scene-patch.ts), the rest of the Scene is kept.
 */
import type { Figure } from '../figure/types.js';
import type { Scene } from '../figure/scene.js';
import { resolve } from '../figure/resolve.js';
import { changedItem, ScenePatch } from './scene-patch.js';

export class SceneCache {
  private figure: Figure | null = null;
  private scene: Scene | null = null;
  /** The patch of the drag in progress, and the item that could not be patched (-1: none). */
  private patch: ScenePatch | null = null;
  private unpatchable = -1;

  /** The Scene of `f`; `dragging` (inside a drag's transaction): patched from the last if it can be. */
  sceneOf(f: Figure, dragging: boolean): Scene {
    if (this.figure !== f || !this.scene) {
      this.scene = (dragging ? this.patchScene(f) : null) ?? resolve(f);
      this.figure = f;
    }
    return this.scene;
  }

  /** A drag's transaction starts or ends: a patch belongs to one drag. */
  endDrag(): void {
    this.patch = null;
    this.unpatchable = -1;
  }

  private patchScene(f: Figure): Scene | null {
    const s = this.patch?.apply(f);
    if (s) return s;
    this.patch = null;
    const from = this.figure,
      scene = this.scene;
    if (!from || !scene) return null;
    const i = changedItem(from, f);
    if (i < 0 || i === this.unpatchable) return null;
    this.patch = ScenePatch.prepare(from, scene, i);
    if (!this.patch) {
      this.unpatchable = i;
      return null;
    }
    return this.patch.apply(f);
  }
}
