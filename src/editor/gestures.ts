/**
 * The view gestures that never reach a tool: panning (middle button, or any button while Space
 * is held) and two-finger pinch (zoom about the fingers' midpoint while following it).
 */
import { panBy, screenPoint, zoomAbout } from './coords.js';
import type { Camera, ScreenPoint } from './coords.js';
import type { PointerInput } from './tools/tool.js';

export class ViewGestures {
  private pan: { id: number; last: ScreenPoint } | null = null;
  private touches = new Map<number, ScreenPoint>();
  private pinch: { dist: number; mid: ScreenPoint } | null = null;

  constructor(
    private camera: () => Camera,
    private setCamera: (c: Camera) => void,
  ) {}

  /**
   * A press. Returns 'pinch' when it makes a second finger (the tool's work is then cancelled),
   * 'pan' when it starts a pan, or null when it is the tool's.
   */
  down(e: PointerInput, spaceDown: boolean): 'pinch' | 'pan' | null {
    const id = e.pointerId ?? 1;
    const screen = screenPoint(e.x, e.y);
    if (e.pointerType === 'touch') {
      this.touches.set(id, screen);
      if (this.touches.size === 2) {
        this.pinch = this.pinchState();
        return 'pinch';
      }
    }
    if (e.button === 1 || spaceDown) {
      this.pan = { id, last: screen };
      return 'pan';
    }
    return null;
  }

  /** A move; returns true when a gesture used it. */
  move(e: PointerInput): boolean {
    const id = e.pointerId ?? 1;
    const screen = screenPoint(e.x, e.y);
    if (this.touches.has(id)) this.touches.set(id, screen);
    if (this.pinch) {
      const now = this.pinchState();
      if (now) {
        let cam = panBy(this.camera(), now.mid.x - this.pinch.mid.x, now.mid.y - this.pinch.mid.y);
        cam = zoomAbout(cam, now.mid, now.dist / this.pinch.dist);
        this.pinch = now;
        this.setCamera(cam);
      }
      return true;
    }
    if (this.pan && this.pan.id === id) {
      this.setCamera(panBy(this.camera(), screen.x - this.pan.last.x, screen.y - this.pan.last.y));
      this.pan.last = screen;
      return true;
    }
    return false;
  }

  /** A release; returns true when a gesture used it. */
  up(e: PointerInput): boolean {
    const id = e.pointerId ?? 1;
    this.touches.delete(id);
    if (this.pinch) {
      if (this.touches.size < 2) this.pinch = null;
      return true;
    }
    if (this.pan && this.pan.id === id) {
      this.pan = null;
      return true;
    }
    return false;
  }

  private pinchState(): { dist: number; mid: ScreenPoint } | null {
    const [a, b] = [...this.touches.values()];
    if (!a || !b) return null;
    return { dist: Math.max(1, Math.hypot(a.x - b.x, a.y - b.y)), mid: screenPoint((a.x + b.x) / 2, (a.y + b.y) / 2) };
  }
}

/** Where a press goes: the tool, the context menu (a right button), a pinch that takes over, or nowhere. */
export type PressTarget = 'tool' | 'menu' | 'pinch' | null;

/**
 * Routes the pointers between the view's gestures and the tool: the gestures take what they
 * recognise, and one pointer at a time drives the tool (the first pressed, until released).
 */
export class PointerRouting {
  private gestures: ViewGestures;
  private toolPointer: number | null = null;

  constructor(
    camera: () => Camera,
    setCamera: (c: Camera) => void,
    private spaceDown: () => boolean,
  ) {
    this.gestures = new ViewGestures(camera, setCamera);
  }

  /** A press; for 'pinch' the tool's work in progress is to be cancelled. */
  down(e: PointerInput): PressTarget {
    const id = e.pointerId ?? 1;
    const g = this.gestures.down(e, this.spaceDown());
    if (g === 'pinch') this.toolPointer = null;
    if (g) return g === 'pinch' ? 'pinch' : null;
    if (this.toolPointer !== null && this.toolPointer !== id) return null;
    if (e.button === 2) return 'menu';
    this.toolPointer = id;
    return 'tool';
  }

  /** A move; true when it is the tool's. */
  move(e: PointerInput): boolean {
    if (this.gestures.move(e)) return false;
    return this.toolPointer === null || this.toolPointer === (e.pointerId ?? 1);
  }

  /** A release; true when it is the tool's (its pointer is then free). */
  up(e: PointerInput): boolean {
    if (this.gestures.up(e) || this.toolPointer !== (e.pointerId ?? 1)) return false;
    this.toolPointer = null;
    return true;
  }
}
