/** The status line: the pointer's coordinates, the message, the zoom and the history depth. */
import type { Editor } from '../editor.js';
import { readout } from '../rounding.js';
import { h } from './dom.js';

export class StatusLine {
  readonly el: HTMLElement;
  private coords = h('span', { class: 'st-coords' });
  private message = h('span', { class: 'st-message', role: 'status', 'aria-live': 'polite' });
  private zoom = h('span', { class: 'st-zoom' });

  constructor(private ed: Editor) {
    this.el = h('footer', { class: 'status' }, this.coords, this.message, h('span', { class: 'tb-spacer' }), this.zoom);
    this.update();
  }

  update(): void {
    const ui = this.ed.ui;
    const p = ui.pointer;
    const c = p ? `x ${readout(p.x)}  y ${readout(p.y)}` : '';
    if (this.coords.textContent !== c) this.coords.textContent = c;
    if (this.message.textContent !== ui.message) this.message.textContent = ui.message;
    // Zoom relative to actual size: 1bp shown as 96/72 CSS pixels.
    const z = `${Math.round((ui.camera.zoom / ((this.ed.scene.unitBp * 96) / 72)) * 100)}%`;
    if (this.zoom.textContent !== z) this.zoom.textContent = z;
  }
}
