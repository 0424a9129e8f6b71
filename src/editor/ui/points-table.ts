/**
 * The table of the selected curve's points, with editable numbers. Virtualised: only the rows
 * in view exist, so a 10,000-point spline costs the same as a 10-point one, and `refresh()`
 * (called every painted frame during a drag) touches a screenful of inputs at most.
 */
import type { Editor } from '../editor.js';
import { GUIDE0, GUIDE1, handleCount, handlePos, handlesOf, itemOffset } from '../items.js';
import { h } from './dom.js';
import { typedNumber } from './fields.js';
import { showNumber } from '../rounding.js';

const ROW = 28;
const VISIBLE = 9;

export class PointsTable {
  readonly el: HTMLElement;
  private body: HTMLElement;
  private spacer: HTMLElement;
  private rows = new Map<number, { tr: HTMLElement; x: HTMLInputElement; y: HTMLInputElement }>();
  private hs: number[] = [];

  constructor(
    private ed: Editor,
    private item: number,
  ) {
    this.spacer = h('div', { class: 'pt-spacer' });
    this.body = h('div', { class: 'pt-body', role: 'rowgroup' });
    const scroller = h('div', { class: 'pt-scroll', style: `max-height:${ROW * VISIBLE}px` }, this.spacer, this.body);
    scroller.addEventListener('scroll', () => this.render(scroller.scrollTop));
    this.el = h(
      'div',
      { class: 'points-table', role: 'table', 'aria-label': 'Points' },
      h(
        'div',
        { class: 'pt-head', role: 'row' },
        h('span', { role: 'columnheader' }, '#'),
        h('span', { role: 'columnheader' }, 'x'),
        h('span', { role: 'columnheader' }, 'y'),
      ),
      scroller,
    );
    this.scroller = scroller;
    this.render(0);
  }

  private scroller: HTMLElement;

  private label(hn: number): string {
    return hn === GUIDE0 ? 'a\u2080' : hn === GUIDE1 ? 'a\u2099\u208a\u2081' : String(hn + 1);
  }

  /** Build the rows in view (after a scroll, or when the number of points changed). */
  render(scrollTop = this.scroller.scrollTop): void {
    const it = this.ed.figure.items[this.item];
    if (!it) return;
    this.hs = handlesOf(it);
    this.spacer.style.height = `${this.hs.length * ROW}px`;
    const first = Math.max(0, Math.floor(scrollTop / ROW) - 2);
    const last = Math.min(this.hs.length, first + VISIBLE + 4);
    for (const [k, r] of this.rows)
      if (k < first || k >= last) {
        r.tr.remove();
        this.rows.delete(k);
      }
    for (let k = first; k < last; k++) {
      if (this.rows.has(k)) continue;
      const hn = this.hs[k];
      const x = h('input', { type: 'number', step: 'any', class: 'num', 'aria-label': `Point ${this.label(hn)} x` });
      const y = h('input', { type: 'number', step: 'any', class: 'num', 'aria-label': `Point ${this.label(hn)} y` });
      const set = () => {
        const hk = this.hs[k];
        // An emptied cell is no number; a refused value reverts.
        this.ed.dispatch('point.set', { item: this.item, h: hk, x: typedNumber(x.value), y: typedNumber(y.value) });
        this.refresh(true);
      };
      x.addEventListener('change', set);
      y.addEventListener('change', set);
      const tr = h(
        'div',
        { class: 'pt-row', role: 'row', style: `top:${k * ROW}px` },
        h(
          'button',
          {
            type: 'button',
            class: 'pt-index',
            title: 'Select this point',
            'aria-label': `Select point ${this.label(hn)}`,
            onclick: () => this.ed.select({ items: [this.item], handles: [{ item: this.item, h: this.hs[k] }] }),
          },
          this.label(hn),
        ),
        x,
        y,
      );
      this.body.append(tr);
      this.rows.set(k, { tr, x, y });
    }
    this.refresh();
  }

  /** Re-read the numbers in view (`force`: the focused cell too). */
  refresh(force = false): void {
    const ed = this.ed;
    const it = ed.figure.items[this.item];
    if (!it) return;
    if (handleCount(it) !== this.hs.length) {
      this.rows.forEach((r) => r.tr.remove());
      this.rows.clear();
      this.render();
      return;
    }
    const [ox, oy] = itemOffset(ed.figure, it);
    const sel = new Set(ed.ui.selection.handles.filter((s) => s.item === this.item).map((s) => s.h));
    const active = force ? null : document.activeElement;
    for (const [k, r] of this.rows) {
      const [x, y] = handlePos(it, this.hs[k]);
      const fx = showNumber(x - ox),
        fy = showNumber(y - oy);
      if (r.x !== active && r.x.value !== fx) r.x.value = fx;
      if (r.y !== active && r.y.value !== fy) r.y.value = fy;
      r.tr.classList.toggle('selected', sel.has(this.hs[k]));
    }
  }

  /** Scroll so a point's row is in view. */
  reveal(hn: number): void {
    const k = this.hs.indexOf(hn);
    if (k < 0) return;
    const top = k * ROW,
      view = this.scroller;
    if (top < view.scrollTop || top + ROW > view.scrollTop + view.clientHeight) view.scrollTop = top - ROW * 2;
  }
}
