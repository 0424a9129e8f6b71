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
