/**
 * What sits on the canvas: the zoom control in its bottom corner (−, the per cent, which resets
 * to 100%, +, fit) and the kind badge by a selected curve (curve-badge.ts decides what it says
 * and where). Both follow every change of the view (wheel, pinch, keys, drags) in the frame the
 * canvas repaints.
 */
import type { Editor } from '../editor.js';
import type { PlainActionName } from '../actions/action.js';
import { curveBadge } from '../curve-badge.js';
import { formatPercent, zoomPercent } from '../zoom-level.js';
import { h, icon } from './dom.js';
import { ICONS } from './icons.js';

/** Pixels between the badge and the curve's box, and from the canvas edges. */
const GAP = 6;

export class CanvasChrome {
  readonly zoom: HTMLElement;
  readonly badge: HTMLButtonElement;
  private percent: HTMLButtonElement;
  private raf = 0;
  private badgeText = '';
  private badgeSize = { w: 0, h: 0 };

  constructor(
    private ed: Editor,
    private stage: HTMLElement,
  ) {
    const btn = (action: PlainActionName, content: Node | string, name?: string) => {
      const a = ed.action(action)!;
      return h(
        'button',
        {
          type: 'button',
          class: 'zc-btn',
          title: a.keys ? `${a.label} (${a.keys})` : a.label,
          'aria-label': name ?? a.label,
          onclick: () => ed.dispatch(action),
          // a click keeps the keyboard on the figure (as the toolbar's buttons do)
          onpointerdown: (e: Event) => {
            if ((e as PointerEvent).pointerType === 'mouse') e.preventDefault();
          },
        },
        content,
      );
    };
    this.percent = btn('zoomActual', '100%');
    this.percent.classList.add('zc-percent');
    this.zoom = h(
      'div',
      { class: 'zoom-control', role: 'group', 'aria-label': 'Zoom' },
      btn('zoomOut', '\u2212'),
      this.percent,
      btn('zoomIn', '+'),
      btn('zoomFit', icon(ICONS.fit), 'Fit the figure'),
    );
    this.badge = h('button', {
      type: 'button',
      class: 'kind-badge',
      hidden: true,
      onclick: () => {
        const b = curveBadge(ed);
        if (b) ed.dispatch(`kind.${b.next}`);
      },
      onpointerdown: (e: Event) => {
        if ((e as PointerEvent).pointerType === 'mouse') e.preventDefault();
      },
    });
    stage.append(this.zoom, this.badge);
    ed.subscribe((d) => {
      if ((d.chrome || d.overlay) && !this.raf) this.raf = requestAnimationFrame(() => this.sync());
    });
    this.sync();
  }

  /** Show the zoom and place the badge, now. */
  sync(): void {
    this.raf = 0;
    const ed = this.ed;
    const text = formatPercent(zoomPercent(ed.ui.camera.zoom, ed.scene));
    if (this.percent.textContent !== text) {
      this.percent.textContent = text;
      this.percent.setAttribute('aria-label', `Zoom ${text}: actual size (100%)`);
    }
    const b = curveBadge(ed);
    const w = this.stage.clientWidth,
      hgt = this.stage.clientHeight;
    // a curve wholly off the canvas has no badge on it
    if (!b || b.box.right < 0 || b.box.left > w || b.box.bottom < 0 || b.box.top > hgt) {
      if (!this.badge.hidden) this.badge.hidden = true;
      return;
    }
    if (b.text !== this.badgeText || this.badge.hidden) {
      this.badgeText = b.text;
      this.badge.textContent = b.text;
      this.badge.setAttribute('aria-label', `${b.text} spline: switch to ${b.nextLabel}`);
      this.badge.title = `${b.text} spline: click for ${b.nextLabel} (keys 1-4)`;
      this.badge.hidden = false;
      this.badgeSize = { w: this.badge.offsetWidth, h: this.badge.offsetHeight };
    }
    // above the curve's box, at its left; kept inside the canvas when the box reaches its edges
    const { w: bw, h: bh } = this.badgeSize;
    const x = Math.max(GAP, Math.min(b.box.left, w - bw - GAP));
    const y = Math.max(GAP, b.box.top - bh - GAP);
    this.badge.style.transform = `translate(${Math.round(x)}px, ${Math.round(y)}px)`;
  }
}
