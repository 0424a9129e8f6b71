/**
 * The toolbar across the top: tools, the spline kind toggles, undo and redo, view toggles and
 * the file commands. Every button dispatches an action; `sync()` reflects checked and enabled.
 */
import type { Editor } from '../editor.js';
import type { PlainActionName } from '../actions/action.js';
import { TOOL_NAMES } from '../state.js';
import { h, icon } from './dom.js';
import { ICONS } from './icons.js';

interface Bound {
  el: HTMLButtonElement;
  action: PlainActionName;
  toggle: boolean;
}

export class Toolbar {
  readonly el: HTMLElement;
  private bound: Bound[] = [];

  constructor(
    private ed: Editor,
    extra: { examples: HTMLElement },
  ) {
    const btn = (
      action: PlainActionName,
      opts: { iconName?: string; text?: string; toggle?: boolean; cls?: string; name?: string } = {},
    ) => {
      const a = ed.action(action)!;
      const tip = a.keys ? `${a.label} (${a.keys})` : a.label;
      const el = h(
        'button',
        {
          type: 'button',
          class: `tb ${opts.cls ?? ''}`,
          title: tip,
          'aria-label': opts.name ?? a.label,
          onclick: () => {
            ed.dispatch(action);
          },
          // Keep the keyboard focus on the canvas: Space (pan) and Enter must not re-press the button.
          onpointerdown: (e: Event) => {
            if ((e as PointerEvent).pointerType === 'mouse') e.preventDefault();
          },
        },
        opts.iconName ? icon(ICONS[opts.iconName]) : null,
        opts.text ? h('span', { class: 'tb-text' }, opts.text) : null,
      );
      if (opts.toggle) el.setAttribute('aria-pressed', 'false');
      this.bound.push({ el, action, toggle: !!opts.toggle });
      return el;
    };
    const group = (label: string, ...els: HTMLElement[]) =>
      h('div', { class: 'tb-group', role: 'group', 'aria-label': label }, ...els);

    this.el = h(
      'header',
      { class: 'toolbar', role: 'toolbar', 'aria-label': 'Tools' },
      h(
        'div',
        { class: 'brand' },
        h('span', { class: 'brand-mark' }, 'ps'),
        h('span', { class: 'brand-name' }, 'pspictures'),
      ),
      group('Tools', ...TOOL_NAMES.map((t) => btn(`tool.${t}`, { iconName: t, toggle: true, cls: 'tool' }))),
      group(
        'Spline kind',
        ...(['natural', 'closed', 'directed', 'parabolic'] as const).map((k) =>
          btn(`kind.${k}`, { text: k[0].toUpperCase() + k.slice(1), toggle: true, cls: 'kind' }),
        ),
      ),
      group('History', btn('undo', { iconName: 'undo' }), btn('redo', { iconName: 'redo' })),
      group(
        'View',
        btn('zoomFit', { iconName: 'fit' }),
        btn('grid', { iconName: 'grid', toggle: true }),
        btn('snap', { iconName: 'snap', toggle: true }),
        btn('snapObjects', { iconName: 'snapObjects', toggle: true, name: 'Snap to other items' }),
        btn('controlPolygon', { iconName: 'control', toggle: true }),
        btn('comb', { iconName: 'comb', toggle: true }),
      ),
      h('div', { class: 'tb-spacer' }),
      group(
        'File',
        btn('new', { text: 'New', cls: 'text' }),
        btn('import', { text: 'Import', cls: 'text' }),
        btn('openDocument', { text: 'Document', cls: 'text', name: 'Open a document' }),
        btn('history', { text: 'Recent', cls: 'text' }),
        extra.examples,
        btn('share', { iconName: 'share' }),
        btn('help', { iconName: 'help' }),
      ),
    );
    this.sync();
  }

  /** Reflect the actions' checked and enabled states. */
  sync(): void {
    for (const b of this.bound) {
      const a = this.ed.action(b.action)!;
      if (b.toggle) {
        const on = String(!!a.checked?.(this.ed));
        if (b.el.getAttribute('aria-pressed') !== on) b.el.setAttribute('aria-pressed', on);
      }
      const enabled = a.enabled?.(this.ed) ?? true;
      if (b.el.disabled === enabled) b.el.disabled = !enabled;
    }
  }
}
