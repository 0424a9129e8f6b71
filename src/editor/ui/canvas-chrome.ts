/**
 * What sits on the canvas: the zoom control in its bottom corner (−, the per cent, which resets
 * to 100%, +, fit) and the kind badge by a selected curve (ui/kind-badge.ts). Both follow every
 * change of the view (wheel, pinch, keys, drags) in the frame the canvas repaints. A chunk of
 * its own, loaded right after the first paint (which does not need it).
 */
import type { Editor } from '../editor.js';
import type { PlainActionName } from '../actions/action.js';
import { formatPercent, zoomPercent } from '../zoom-level.js';
import { KindBadge } from './kind-badge.js';
import { h, icon } from './dom.js';
import { ICONS } from './icons.js';

export class CanvasChrome {
  readonly zoom: HTMLElement;
  private percent: HTMLButtonElement;
  private raf = 0;
  private badge: KindBadge;

  constructor(
    private ed: Editor,
    stage: HTMLElement,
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
    stage.append(this.zoom);
    this.badge = new KindBadge(ed, stage);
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
    this.badge.sync();
  }
}
