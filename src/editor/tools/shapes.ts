/**
 * Tools that make an item by pressing and dragging: circle (centre to rim), arrow (tail to tip),
 * arc (centre to start, then a click for the end angle). The item lives in the document from the
 * first drag, inside one store transaction: one undo step, rolled back by Escape.
 */
import type { ArcItem, Item } from '../../figure/types.js';
import { screenPoint } from '../coords.js';
import type { ScreenPoint } from '../coords.js';
import { placed } from '../rounding.js';
import { dragged } from './tool.js';
import type { Tool, ToolContext, ToolEvent } from './tool.js';

/** The circle, arc and arrow tools. */
export class DragShapeTool implements Tool {
  readonly cursor = 'crosshair';
  state: 'idle' | 'pointing' | 'dragging' | 'sweeping' = 'idle';
  private start: [number, number] = [0, 0];
  private startScreen: ScreenPoint = screenPoint(0, 0);
  private index = -1;

  readonly hint: string;

  constructor(readonly name: 'circle' | 'arrow' | 'arc') {
    this.hint =
      name === 'circle'
        ? 'Drag from the centre to the rim'
        : name === 'arrow'
          ? 'Drag from the tail to the tip'
          : 'Drag from the centre to where the arc starts, then click where it ends';
  }

  down(ed: ToolContext, e: ToolEvent): void {
    if (e.button && e.button !== 0) return;
    if (this.state === 'sweeping') {
      this.sweep(ed, e);
      ed.commit();
      ed.select({ items: [this.index], handles: [] });
      ed.setMessage('Arc drawn');
      this.state = 'idle';
      return;
    }
    this.start = ed.snapXY(e.doc.x, e.doc.y, e);
    this.startScreen = e.screen;
    this.state = 'pointing';
  }

  move(ed: ToolContext, e: ToolEvent): void {
    ed.hover(e);
    if (this.state === 'sweeping') {
      this.sweep(ed, e);
      return;
    }
    if (this.state === 'idle') return;
    if (this.state === 'pointing') {
      if (!dragged(this.startScreen, e.screen)) return;
      this.state = 'dragging';
      ed.mark();
      this.index = ed.figure.items.length;
    }
    const [x, y] = ed.snapXY(e.doc.x, e.doc.y, e);
    const [x0, y0] = this.start;
    const fig = ed.figure;
    const items = fig.items.slice(0, this.index);
    // Snapped back onto the start: no item yet (an arrow of one point has no direction).
    if (x === x0 && y === y0) {
      ed.setFigure({ ...fig, items });
      return;
    }
    const style = { ...ed.ui.style };
    const r = placed(Math.max(Math.hypot(x - x0, y - y0), 1e-4));
    let item: Item;
    if (this.name === 'circle') item = { type: 'circle', x: x0, y: y0, r, style };
    else if (this.name === 'arrow') item = { type: 'arrow', points: [x0, y0, x, y], style };
    else {
      const a = placed((Math.atan2(y - y0, x - x0) * 180) / Math.PI);
      item = { type: 'arc', x: x0, y: y0, r, start: a, end: a + 90, style };
    }
    items.push(item);
    ed.setFigure({ ...fig, items });
    ed.setMessage(this.name === 'arrow' ? 'Drag to the tip' : `Radius ${r}`);
  }

  up(ed: ToolContext, e: ToolEvent): void {
    if (this.state === 'dragging' && !ed.figure.items[this.index]) {
      ed.cancelTransaction();
      this.state = 'pointing';
    }
    if (this.state === 'pointing') {
      this.state = 'idle';
      ed.setMessage(
        this.name === 'circle'
          ? 'Drag from the centre to the rim'
          : this.name === 'arrow'
            ? 'Drag from the tail to the tip'
            : 'Drag from the centre to where the arc starts',
      );
      return;
    }
    if (this.state !== 'dragging') return;
    if (this.name === 'arc') {
      this.state = 'sweeping';
      this.sweep(ed, e);
      ed.setMessage('Move to the end of the arc and click (Escape cancels)');
      return;
    }
    ed.commit();
    ed.select({ items: [this.index], handles: [] });
    this.state = 'idle';
  }

  cancel(ed: ToolContext): boolean {
    if (this.state === 'idle') return false;
    if (this.state !== 'pointing') ed.cancelTransaction();
    this.state = 'idle';
    return true;
  }

  exit(ed: ToolContext): void {
    if (this.state === 'sweeping') {
      ed.commit();
      this.state = 'idle';
    } else this.cancel(ed);
  }

  /** Set the arc's end angle from the pointer (counter-clockwise from its start). */
  private sweep(ed: ToolContext, e: ToolEvent): void {
    const item = ed.figure.items[this.index] as ArcItem | undefined;
    if (!item || item.type !== 'arc') return;
    const [x, y] = ed.snapXY(e.doc.x, e.doc.y, e);
    let end = placed((Math.atan2(y - item.y, x - item.x) * 180) / Math.PI);
    while (end <= item.start) end += 360;
    while (end - item.start > 360) end -= 360;
    const items = ed.figure.items.slice();
    items[this.index] = { ...item, end };
    ed.setFigure({ ...ed.figure, items });
  }
}

/** The label tool: a click places a label and opens its text for editing. */
export class LabelTool implements Tool {
  readonly name = 'label' as const;
  readonly cursor = 'text';
  readonly hint = 'Click where the label goes, then type its TeX';
  readonly state = 'idle' as const;

  down(ed: ToolContext, e: ToolEvent): void {
    if (e.button && e.button !== 0) return;
    const [x, y] = ed.snapXY(e.doc.x, e.doc.y, e);
    const fig = ed.figure;
    ed.setFigure({
      ...fig,
      items: [
        ...fig.items,
        { type: 'label', align: 'center', text: ed.lastLabelText, x, y, style: { ...ed.ui.style } },
      ],
    });
    ed.select({ items: [fig.items.length], handles: [] });
    ed.host.editLabel(fig.items.length);
  }
  move(ed: ToolContext, e: ToolEvent): void {
    ed.hover(e);
  }
  up(): void {}
  cancel(): boolean {
    return false;
  }
}

/** The marks tool: each click sets a mark; marks set in a row form one `\PSmark` list. */
export class MarksTool implements Tool {
  readonly name = 'marks' as const;
  readonly cursor = 'crosshair';
  readonly hint = 'Click to set marks (\\PSmark); Enter starts a new list';
  state: 'idle' | 'adding' = 'idle';
  private index = -1;

  down(ed: ToolContext, e: ToolEvent): void {
    if (e.button && e.button !== 0) return;
    const [x, y] = ed.snapXY(e.doc.x, e.doc.y, e);
    const fig = ed.figure;
    const cur = fig.items[this.index];
    if (this.state === 'adding' && cur && cur.type === 'marks') {
      const items = fig.items.slice();
      items[this.index] = { ...cur, points: [...cur.points, x, y] };
      ed.setFigure({ ...fig, items });
    } else {
      this.index = fig.items.length;
      const mark = ed.ui.style.marks === 'tex' ? 'tex' : 'ps';
      ed.setFigure({
        ...fig,
        items: [...fig.items, { type: 'marks', mark, points: [x, y], style: { ...ed.ui.style } }],
      });
      this.state = 'adding';
    }
    ed.select({ items: [this.index], handles: [] });
    ed.setMessage('Click to add marks; Enter or Escape ends the list');
  }
  move(ed: ToolContext, e: ToolEvent): void {
    ed.hover(e);
  }
  up(): void {}
  key(_ed: ToolContext, k: { key: string }): boolean {
    if (k.key === 'Enter' && this.state === 'adding') {
      this.state = 'idle';
      return true;
    }
    return false;
  }
  cancel(): boolean {
    const was = this.state === 'adding';
    this.state = 'idle';
    return was;
  }
  exit(): void {
    this.state = 'idle';
  }
}
