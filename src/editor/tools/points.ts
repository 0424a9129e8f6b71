/**
 * The curve tools (spline, polyline, polygon): idle -> drawing -> idle. Each click adds a point
 * to a draft shown on the overlay, the pointer being the tentative next point; Enter, a
 * double-click or a click on the last point ends the curve (one undo step); Escape drops it.
 * A first click on the end point of a curve of the tool's type extends that curve; typing
 * `x y` and Enter places a point from the keyboard.
 */
import type { Item, SplineItem } from '../../figure/types.js';
import { itemOffset } from '../items.js';
import { tangentGuides } from '../ops.js';
import { tidy } from '../rounding.js';
import type { ToolName } from '../state.js';
import { EMPTY_SELECTION } from '../state.js';
import type { KeyInput, Tool, ToolContext, ToolEvent, ToolOverlay } from './tool.js';
import { TypedPoint } from './typed-point.js';

type CurveTool = Extract<ToolName, 'spline' | 'polyline' | 'polygon'>;

const MIN: Record<CurveTool, number> = { spline: 3, polyline: 2, polygon: 3 };

/** How near (screen pixels) a first click must be to a curve's end point to extend it. */
const END_HIT_PX = 6;

function matches(tool: CurveTool, item: Item | undefined): boolean {
  if (!item) return false;
  if (tool === 'spline') return item.type === 'spline';
  return item.type === 'polyline' && item.closed === (tool === 'polygon');
}

/** The spline, polyline and polygon tools (one class, three instances). */
export class PointsTool implements Tool {
  readonly cursor = 'crosshair';
  readonly hint =
    'Click to place points (or type x y, Enter; points snap to other items\u2019, Alt: no snapping); Enter or a double-click ends; click the end point of a curve to extend it; Escape cancels';
  state: 'idle' | 'drawing' = 'idle';
  private points: number[] = [];
  private target = -1;
  private cursorAt: [number, number] | null = null;
  /** Whether the draft is drawn closed (a polygon, a closed spline). */
  private closedDraft = false;
  private typed = new TypedPoint();

  constructor(readonly name: CurveTool) {}

  get typing(): boolean {
    return this.typed.active;
  }

  /** The curve of this tool's type whose end point is under the pointer, or -1. */
  private endUnder(ed: ToolContext, e: ToolEvent): number {
    const items = ed.figure.items;
    for (let i = items.length - 1; i >= 0; i--) {
      const it = items[i];
      if (!matches(this.name, it) || !('points' in it) || it.points.length < 2) continue;
      const [ox, oy] = itemOffset(ed.figure, it);
      const p = it.points;
      const s = ed.docToScreen(p[p.length - 2] + ox, p[p.length - 1] + oy);
      if (Math.hypot(s.x - e.screen.x, s.y - e.screen.y) <= END_HIT_PX) return i;
    }
    return -1;
  }

  /** Start a draft: empty, or the points of the curve `target` extends. */
  private start(ed: ToolContext, target: number): void {
    this.state = 'drawing';
    this.points = [];
    this.target = target;
    const old = ed.figure.items[target];
    this.closedDraft =
      this.name === 'polygon' ||
      (this.name === 'spline' && (old && old.type === 'spline' ? old.kind === 'closed' : ed.ui.kind === 'closed'));
    if (old && 'points' in old) {
      const [ox, oy] = itemOffset(ed.figure, old);
      for (let k = 0; k < old.points.length; k += 2) this.points.push(old.points[k] - ox, old.points[k + 1] - oy);
    }
  }

  /** Add a point to the draft (starting one if idle). */
  private add(ed: ToolContext, x: number, y: number): void {
    if (this.state === 'idle') this.start(ed, -1);
    this.points.push(x, y);
    this.cursorAt = null;
    const n = this.points.length / 2;
    ed.setMessage(`${n} point${n === 1 ? '' : 's'}: click to add, Enter or double-click to end, Escape to cancel`);
    ed.overlayChanged();
  }

  down(ed: ToolContext, e: ToolEvent): void {
    if (e.button && e.button !== 0) return;
    this.typed.clear();
    const [x, y] = ed.snapXY(e.doc.x, e.doc.y, e);
    if (this.state === 'idle') {
      const end = this.endUnder(ed, e);
      if (end >= 0) {
        // extending is explicit: a first click on a curve's end point continues that curve
        this.start(ed, end);
        ed.select({ items: [end], handles: [] });
        ed.setMessage(`Extending the ${this.name} from its end: click to add points, Enter ends`);
        ed.overlayChanged();
        return;
      }
    } else if (this.points.length >= 2) {
      // A click on the last point ends the curve: on it on the screen, or snapped onto it (a
      // double-click's second press off the grid lands on the point its first press made).
      const lx = this.points[this.points.length - 2],
        ly = this.points[this.points.length - 1];
      const last = ed.docToScreen(lx, ly);
      if (Math.hypot(last.x - e.screen.x, last.y - e.screen.y) <= 4 || (x === lx && y === ly)) {
        this.finish(ed);
        return;
      }
    }
    this.add(ed, x, y);
  }

  move(ed: ToolContext, e: ToolEvent): void {
    ed.hover(e);
    // snapped before the first click too, so the marker shows where the point would go
    const at = ed.snapXY(e.doc.x, e.doc.y, e);
    if (this.state !== 'drawing') return;
    this.cursorAt = at;
    ed.overlayChanged();
  }

  up(): void {}

  doubleClick(ed: ToolContext): void {
    if (this.state === 'drawing') this.finish(ed);
  }

  key(ed: ToolContext, k: KeyInput): boolean {
    if (this.typed.key(k)) {
      ed.setMessage(this.typed.active ? this.typed.prompt() : '');
      return true;
    }
    if (this.typed.active && k.key === 'Escape') {
      this.typed.clear();
      ed.setMessage('Typed point cancelled');
      return true;
    }
    if (this.typed.active && k.key === 'Enter') {
      const p = this.typed.take();
      if (typeof p === 'string') ed.setMessage(p);
      else this.add(ed, tidy(p[0]), tidy(p[1]));
      return true;
    }
    if (this.state === 'drawing' && k.key === 'Enter') {
      this.finish(ed);
      return true;
    }
    if (this.state === 'drawing' && k.key === 'Backspace' && this.points.length > 2) {
      this.points.length -= 2;
      ed.overlayChanged();
      return true;
    }
    // Undo while drawing takes back the last click (the first one: the whole draft).
    if (this.state === 'drawing' && (k.ctrlKey || k.metaKey) && !k.shiftKey && k.key.toLowerCase() === 'z') {
      if (this.points.length > 2) {
        this.points.length -= 2;
        ed.overlayChanged();
      } else this.cancel(ed);
      return true;
    }
    return false;
  }

  cancel(ed: ToolContext): boolean {
    if (this.state === 'idle') return false;
    this.reset(ed);
    ed.setMessage('Curve cancelled');
    return true;
  }

  exit(ed: ToolContext): void {
    if (this.state === 'drawing') this.finish(ed);
  }

  overlay(): ToolOverlay | null {
    if (this.state !== 'drawing') return null;
    const type = this.name === 'spline' ? 'spline' : 'polyline';
    return { draft: { type, points: this.points, closed: this.closedDraft, cursor: this.cursorAt } };
  }

  /** End the curve: create it, or replace the extended one, as one undo step. */
  finish(ed: ToolContext): void {
    const pts = this.points;
    const n = pts.length / 2;
    const min = MIN[this.name];
    if (n < min) {
      this.reset(ed);
      ed.setMessage(`A ${this.name} needs at least ${min} points`);
      return;
    }
    const fig = ed.figure;
    const old = fig.items[this.target];
    if (this.target >= 0 && old && matches(this.name, old) && 'points' in old) {
      const [ox, oy] = itemOffset(fig, old);
      const points = pts.map((v, k) => v + (k % 2 === 0 ? ox : oy));
      const items = fig.items.slice();
      const next = { ...old, points } as Item;
      // A directed spline's end guide goes along with its end, as when the end is dragged.
      if (next.type === 'spline' && next.guides) {
        const g = next.guides,
          p = old.points,
          m = points.length,
          l = p.length;
        next.guides = [g[0], g[1], tidy(g[2] + points[m - 2] - p[l - 2]), tidy(g[3] + points[m - 1] - p[l - 1])];
      }
      items[this.target] = next;
      ed.setFigure({ ...fig, items });
    } else {
      const style = { ...ed.ui.style };
      const item: Item =
        this.name === 'spline'
          ? newSpline(ed, pts.slice())
          : { type: 'polyline', closed: this.name === 'polygon', points: pts.slice(), style };
      ed.setFigure({ ...fig, items: [...fig.items, item] });
    }
    // the tool is ready for a new curve: a kind button now sets the next one's kind
    ed.select(EMPTY_SELECTION);
    ed.setMessage(`${this.name[0].toUpperCase()}${this.name.slice(1)} of ${n} points`);
    this.reset(ed);
  }

  private reset(ed: ToolContext): void {
    this.state = 'idle';
    this.typed.clear();
    this.points = [];
    this.cursorAt = null;
    this.target = -1;
    ed.overlayChanged();
  }
}

/**
 * A new spline of the kind new splines get; a directed one starts with its guides on the end
 * tangents of the natural spline through its points, as when a natural spline is switched.
 */
function newSpline(ed: ToolContext, points: number[]): SplineItem {
  const { kind, parameterization, style } = ed.ui;
  if (kind !== 'directed') return { type: 'spline', kind, parameterization, points, style: { ...style } };
  const natural: SplineItem = { type: 'spline', kind: 'natural', parameterization, points, style: { ...style } };
  return { ...natural, kind: 'directed', guides: tangentGuides(natural).map(tidy) as SplineItem['guides'] };
}
