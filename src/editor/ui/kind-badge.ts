/** The kind badge by a selected curve, as a button over the canvas (curve-badge.ts decides what it says and where). */
import type { Editor } from '../editor.js';
import { curveBadge } from '../curve-badge.js';
import { h } from './dom.js';

/** Pixels between the badge and the curve's box, and from the canvas edges. */
const GAP = 6;

export class KindBadge {
  readonly el: HTMLButtonElement;
  private text = '';
  private size = { w: 0, h: 0 };

  constructor(
    private ed: Editor,
    private stage: HTMLElement,
  ) {
    this.el = h('button', {
      type: 'button',
      class: 'kind-badge',
      hidden: true,
      onclick: () => {
        const b = curveBadge(ed);
        if (b) ed.dispatch(`kind.${b.next}`);
      },
      // a click keeps the keyboard on the figure (as the toolbar's buttons do)
      onpointerdown: (e: Event) => {
        if ((e as PointerEvent).pointerType === 'mouse') e.preventDefault();
      },
    });
    stage.append(this.el);
  }

  /** Show, word and place the badge for the selection now, or hide it. */
  sync(): void {
    const b = curveBadge(this.ed);
    const el = this.el;
    const w = this.stage.clientWidth,
      hgt = this.stage.clientHeight;
    // a curve wholly off the canvas has no badge on it
    if (!b || b.box.right < 0 || b.box.left > w || b.box.bottom < 0 || b.box.top > hgt) {
      if (!el.hidden) el.hidden = true;
      return;
    }
    if (b.text !== this.text || el.hidden) {
      this.text = b.text;
      el.textContent = b.text;
      el.setAttribute('aria-label', `${b.text} spline: switch to ${b.nextLabel}`);
      el.title = `${b.text} spline: click for ${b.nextLabel} (keys 1-4)`;
      el.hidden = false;
      this.size = { w: el.offsetWidth, h: el.offsetHeight };
    }
    // above the curve's box, at its left; kept inside the canvas when the box reaches its edges
    const x = Math.max(GAP, Math.min(b.box.left, w - this.size.w - GAP));
    const y = Math.max(GAP, b.box.top - this.size.h - GAP);
    el.style.transform = `translate(${Math.round(x)}px, ${Math.round(y)}px)`;
  }
}
