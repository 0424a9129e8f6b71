/**
 * The curve tools (spline, polyline, polygon): idle -> drawing -> idle. Each click adds a point
 * to a draft shown on the overlay, the pointer being the tentative next point; Enter, a
 * double-click or a click on the last point ends the curve (one undo step); Escape drops it.
 * Entered with a curve of the same type selected, the first click extends that curve from its end.
 */
import type { Item } from '../../figure/types.js';
import { itemOffset } from '../items.js';
import { tidy } from '../rounding.js';
import type { ToolName } from '../state.js';
import type { KeyInput, Tool, ToolContext, ToolEvent, ToolOverlay } from './tool.js';

type CurveTool = Extract<ToolName, 'spline' | 'polyline' | 'polygon'>;

const MIN: Record<CurveTool, number> = { spline: 3, polyline: 2, polygon: 3 };

function matches(tool: CurveTool, item: Item | undefined): boolean {
  if (!item) return false;
  if (tool === 'spline') return item.type === 'spline';
  return item.type === 'polyline' && item.closed === (tool === 'polygon');
}

/** The spline, polyline and polygon tools (one class, three instances). */
export class PointsTool implements Tool {
  readonly cursor = 'crosshair';
  readonly hint = 'Click to place points; Enter or a double-click ends; Escape cancels';
  state: 'idle' | 'drawing' = 'idle';
  private points: number[] = [];
  private target = -1;
  private cursorAt: [number, number] | null = null;
  /** Whether the draft is drawn closed (a polygon, a closed spline). */
  private closedDraft = false;

  constructor(readonly name: CurveTool) {}

  enter(ed: ToolContext): void {
    const sel = ed.ui.selection;
    const i = sel.items.length === 1 ? sel.items[0] : -1;
    this.target = matches(this.name, ed.figure.items[i]) ? i : -1;
    if (this.target >= 0) ed.setMessage(`Click to extend the ${this.name} from its end`);
  }

  down(ed: ToolContext, e: ToolEvent): void {
    if (e.button && e.button !== 0) return;
    const [x, y] = ed.snapXY(e.doc.x, e.doc.y, e);
    if (this.state === 'idle') {
      this.state = 'drawing';
      this.points = [];
      const old = ed.figure.items[this.target];
      this.closedDraft =
        this.name === 'polygon' ||
        (this.name === 'spline' && (old && old.type === 'spline' ? old.kind === 'closed' : ed.ui.kind === 'closed'));
      const item = ed.figure.items[this.target];
      if (this.target >= 0 && item && 'points' in item) {
        const [ox, oy] = itemOffset(ed.figure, item);
        for (let k = 0; k < item.points.length; k += 2) this.points.push(item.points[k] - ox, item.points[k + 1] - oy);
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
    this.points.push(x, y);
    this.cursorAt = null;
    const n = this.points.length / 2;
    ed.setMessage(`${n} point${n === 1 ? '' : 's'}: click to add, Enter or double-click to end, Escape to cancel`);
    ed.overlayChanged();
  }

  move(ed: ToolContext, e: ToolEvent): void {
    ed.hover(e);
    if (this.state !== 'drawing') return;
    this.cursorAt = ed.snapXY(e.doc.x, e.doc.y, e);
    ed.overlayChanged();
  }

  up(): void {}

  doubleClick(ed: ToolContext): void {
    if (this.state === 'drawing') this.finish(ed);
  }

  key(ed: ToolContext, k: KeyInput): boolean {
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
      ed.select({ items: [this.target], handles: [] });
    } else {
      const style = { ...ed.ui.style };
      const item: Item =
        this.name === 'spline'
          ? {
              type: 'spline',
              kind: ed.ui.kind === 'directed' ? 'natural' : ed.ui.kind,
              parameterization: ed.ui.parameterization,
              points: pts.slice(),
              style,
            }
          : { type: 'polyline', closed: this.name === 'polygon', points: pts.slice(), style };
      ed.setFigure({ ...fig, items: [...fig.items, item] });
      ed.select({ items: [fig.items.length], handles: [] });
    }
    ed.setMessage(`${this.name[0].toUpperCase()}${this.name.slice(1)} of ${n} points`);
    this.reset(ed);
  }

  private reset(ed: ToolContext): void {
    this.state = 'idle';
    this.points = [];
    this.cursorAt = null;
    this.target = -1;
    ed.overlayChanged();
  }
}
