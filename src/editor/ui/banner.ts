/**
 * The notice across the top of the canvas: a line of text, an optional progress bar and a few
 * buttons. It says that a shared figure is being opened (with progress and Cancel) and that a
 * shared figure is on show (with "Back to my figure").
 */
import { h } from './dom.js';

/** A button of the banner. */
export interface BannerAction {
  label: string;
  run: () => void;
  primary?: boolean;
}

export class Banner {
  readonly el: HTMLElement;
  private text = h('span', { class: 'banner-text' });
  private bar = h('progress', { class: 'banner-progress', max: 1, 'aria-label': 'Progress' });
  private actions = h('span', { class: 'banner-actions' });

  constructor() {
    this.el = h(
      'div',
      { class: 'banner', role: 'status', 'aria-live': 'polite', hidden: true },
      this.text,
      this.bar,
      this.actions,
    );
  }

  /** Shows `text` with buttons; `progress` 0 to 1 shows the bar (null: none; NaN: busy, no fraction). */
  show(text: string, actions: BannerAction[] = [], progress: number | null = null): void {
    this.text.textContent = text;
    this.bar.hidden = progress === null;
    if (progress !== null) {
      if (Number.isNaN(progress)) this.bar.removeAttribute('value');
      else this.bar.value = progress;
    }
    this.actions.replaceChildren(
      ...actions.map((a) =>
        h('button', { type: 'button', class: `btn${a.primary ? ' primary' : ''}`, onclick: () => a.run() }, a.label),
      ),
    );
    this.el.hidden = false;
  }

  /** Updates the bar (NaN: busy, no fraction) and, if given, the text; the buttons stay. */
  progress(fraction: number, text?: string): void {
    this.bar.hidden = false;
    if (Number.isNaN(fraction)) this.bar.removeAttribute('value');
    else this.bar.value = fraction;
    if (text !== undefined) this.text.textContent = text;
  }

  hide(): void {
    this.el.hidden = true;
    this.actions.replaceChildren();
  }

  get shown(): boolean {
    return !this.el.hidden;
  }
}
