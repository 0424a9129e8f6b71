/**
 * The small PostScript path machine that `resolve()` runs over a whole picture, the way the
 * package ships one `\special` per picture: one current path, one graphics state with a
 * gsave/grestore stack, and painting operators that turn the current path into ScenePaths.
 * @internal
 */
import { normalizeArc, sceneArc, Verb } from './scene.js';
import type { ScenePath, SceneStroke } from './scene.js';

/** The graphics state the machine tracks: what `gsave` saves and `grestore` brings back. */
interface GState {
  lineWidth: number;
  dash: number[] | null;
  dashOffset: number;
  gray: number;
  verbs: number[];
  coords: number[];
  /** The current point, or NaN when there is none (after `newpath`). */
  cx: number;
  cy: number;
  /** The start of the current subpath (where `closepath` returns). */
  sx: number;
  sy: number;
}

/** Thrown for PostScript that cannot run (no current point, stack underflow...). @internal */
export class PostScriptError extends Error {}

function copy(g: GState): GState {
  return { ...g, dash: g.dash && g.dash.slice(), verbs: g.verbs.slice(), coords: g.coords.slice() };
}

/** @internal */
export class PathMachine {
  private g: GState = {
    lineWidth: 1,
    dash: null,
    dashOffset: 0,
    gray: 0,
    verbs: [],
    coords: [],
    cx: NaN,
    cy: NaN,
    sx: NaN,
    sy: NaN,
  };
  private stack: GState[] = [];
  /** The painted paths not yet taken by `drain()`, in painting order. */
  private out: ScenePath[] = [];
  /** The Figure item now running (stamped on what it paints). */
  item = 0;

  /** Takes the paths painted since the last call. */
  drain(): ScenePath[] {
    const out = this.out;
    this.out = [];
    return out;
  }

  get gray(): number {
    return this.g.gray;
  }
  get hasCurrentPoint(): boolean {
    return this.g.cx === this.g.cx;
  }
  get currentPoint(): [number, number] {
    return [this.g.cx, this.g.cy];
  }

  setLineWidth(w: number): void {
    this.g.lineWidth = Math.abs(w);
  }
  setGray(g: number): void {
    this.g.gray = Math.min(1, Math.max(0, g));
  }
  setDash(pattern: number[], offset: number): void {
    this.g.dash = pattern.length === 0 ? null : pattern.slice();
    this.g.dashOffset = offset;
  }

  newpath(): void {
    const g = this.g;
    g.verbs = [];
    g.coords = [];
    g.cx = g.cy = g.sx = g.sy = NaN;
  }

  moveto(x: number, y: number): void {
    const g = this.g;
    // A moveto right after a moveto replaces it, as in PostScript.
    if (g.verbs.length > 0 && g.verbs[g.verbs.length - 1] === Verb.Move) {
      g.coords[g.coords.length - 2] = x;
      g.coords[g.coords.length - 1] = y;
    } else {
      g.verbs.push(Verb.Move);
      g.coords.push(x, y);
    }
    g.cx = g.sx = x;
    g.cy = g.sy = y;
  }

  lineto(x: number, y: number): void {
    this.need('lineto');
    this.g.verbs.push(Verb.Line);
    this.g.coords.push(x, y);
    this.g.cx = x;
    this.g.cy = y;
  }

  curveto(x1: number, y1: number, x2: number, y2: number, x: number, y: number): void {
    this.need('curveto');
    this.g.verbs.push(Verb.Curve);
    this.g.coords.push(x1, y1, x2, y2, x, y);
    this.g.cx = x;
    this.g.cy = y;
  }

  closepath(): void {
    const g = this.g;
    if (!this.hasCurrentPoint) return; // closepath without a current point does nothing
    if (g.verbs[g.verbs.length - 1] !== Verb.Close) g.verbs.push(Verb.Close);
    g.cx = g.sx;
    g.cy = g.sy;
  }

  /** PostScript `arc` (counter-clockwise) or `arcn` (clockwise), angles in degrees. */
  arc(x: number, y: number, r: number, a1: number, a2: number, clockwise = false): void {
    const g = this.g;
    const a = normalizeArc(this.arcScratch, x, y, r, a1, a2, clockwise, this.hasCurrentPoint);
    if (!a.connected) {
      g.sx = a.x0;
      g.sy = a.y0;
    }
    g.verbs.push(clockwise ? Verb.ArcN : Verb.Arc);
    g.coords.push(x, y, r, a1, a2);
    g.cx = a.x1;
    g.cy = a.y1;
  }
  private arcScratch = sceneArc();

  gsave(): void {
    this.stack.push(copy(this.g));
  }

  /** Everything the machine holds, to come back to with `restore` when code fails half-way. */
  snapshot(): { g: GState; stack: GState[]; out: number } {
    return { g: copy(this.g), stack: this.stack.map(copy), out: this.out.length };
  }

  restore(s: { g: GState; stack: GState[]; out: number }): void {
    this.g = s.g;
    this.stack = s.stack;
    this.out.length = s.out;
  }

  grestore(): void {
    const saved = this.stack.pop();
    if (saved) this.g = saved; // grestore with nothing saved does nothing, as in PostScript
  }

  /** `stroke`: paints the current path with the line width, dash and gray, then clears it. */
  stroke(role: ScenePath['role'] = 'curve'): void {
    const g = this.g;
    if (g.verbs.length > 0) {
      const stroke: SceneStroke = { width: g.lineWidth, dash: g.dash && g.dash.slice(), gray: g.gray };
      if (g.dash && g.dashOffset !== 0) stroke.dashOffset = g.dashOffset;
      this.paint(null, stroke, role);
    }
    this.newpath();
  }

  /** `fill` / `eofill`: fills the current path with the gray, then clears it. */
  fill(rule: 'nonzero' | 'evenodd' = 'nonzero', role: ScenePath['role'] = 'curve'): void {
    if (this.g.verbs.length > 0) this.paint({ gray: this.g.gray, rule }, null, role);
    this.newpath();
  }

  private paint(fill: ScenePath['fill'], stroke: ScenePath['stroke'], role: ScenePath['role']): void {
    const g = this.g;
    this.out.push({
      type: 'path',
      verbs: Uint8Array.from(g.verbs),
      coords: Float64Array.from(g.coords),
      fill,
      stroke,
      item: this.item,
      role,
    });
  }

  private need(op: string): void {
    if (!this.hasCurrentPoint) throw new PostScriptError(`${op} without a current point (nocurrentpoint)`);
  }
}
