/**
 * The context menu on the page (a chunk loaded on the first right-click or Shift+F10): the
 * app's own `role=menu` at the pointer or by the selection, its entries from context-menu.ts.
 * The arrow keys, Home and End move between entries, Enter or Space runs one, Escape closes the
 * menu and gives the keys back to the canvas; a click elsewhere, Tab or leaving the window
 * closes it too.
 */
import type { Editor } from '../editor.js';
import type { ScreenPoint } from '../coords.js';
import { contextMenuFor, runEntry } from '../context-menu.js';
import { h } from './dom.js';

let closeOpen: (() => void) | null = null;

/** Open the menu for a right-click at `at` on the canvas, or (null) from the keys. */
export function openContextMenu(ed: Editor, canvas: HTMLElement, at: ScreenPoint | null): void {
  closeOpen?.();
  const { menu, at: where } = contextMenuFor(ed, at);
  if (!menu.entries.length) return ed.setMessage('Nothing to do here');
  const items: HTMLElement[] = [];
  const el = h('div', { class: 'context-menu', role: 'menu', 'aria-label': `${menu.title} actions` });
  for (const e of menu.entries) {
    if ('separator' in e) {
      el.append(h('div', { role: 'separator', class: 'cm-sep' }));
      continue;
    }
    const role =
      e.checked === undefined ? 'menuitem' : e.name.startsWith('kind.') ? 'menuitemradio' : 'menuitemcheckbox';
    const item = h(
      'div',
      {
        role,
        tabindex: -1,
        class: 'cm-item',
        'data-action': e.name,
        'aria-checked': e.checked === undefined ? null : String(e.checked),
      },
      h('span', { class: 'cm-label' }, e.label),
      e.keys ? h('kbd', { class: 'cm-keys' }, e.keys) : null,
    );
    if (e.keys) item.setAttribute('aria-keyshortcuts', e.keys.replace(/Ctrl/g, 'Control'));
    item.addEventListener('click', () => run(e.name));
    item.addEventListener('pointermove', () => item.focus({ preventScroll: true }));
    items.push(item);
    el.append(item);
  }

  const focusAt = (k: number) => items[(k + items.length) % items.length].focus({ preventScroll: true });
  const current = () => items.indexOf(document.activeElement as HTMLElement);
  const close = (refocus: boolean) => {
    if (closeOpen !== closer) return;
    closeOpen = null;
    el.remove();
    removeEventListener('pointerdown', outside, true);
    removeEventListener('blur', blur);
    removeEventListener('resize', blur);
    if (refocus) canvas.focus({ preventScroll: true });
  };
  const closer = () => close(false);
  const run = (name: string) => {
    close(true);
    if (!runEntry(ed, name)) ed.setMessage('That cannot be done now');
  };
  const outside = (e: Event) => {
    if (!el.contains(e.target as Node)) close(false);
  };
  const blur = () => close(false);

  el.addEventListener('keydown', (e) => {
    // the menu's keys are its own: none reaches the page's shortcuts
    e.stopPropagation();
    const k = current();
    if (e.key === 'ArrowDown') focusAt(k + 1);
    else if (e.key === 'ArrowUp') focusAt(k < 0 ? -1 : k - 1);
    else if (e.key === 'Home') focusAt(0);
    else if (e.key === 'End') focusAt(-1);
    else if (e.key === 'Enter' || e.key === ' ') {
      if (k >= 0) run(items[k].dataset.action!);
    } else if (e.key === 'Escape') close(true);
    else if (e.key === 'Tab') close(true);
    else return;
    e.preventDefault();
  });
  el.addEventListener('contextmenu', (e) => e.preventDefault());

  document.body.append(el);
  // at the point, kept inside the window (it opens up or left where it would overflow)
  const r = canvas.getBoundingClientRect();
  const w = el.offsetWidth,
    hgt = el.offsetHeight;
  let x = r.left + where.x,
    y = r.top + where.y;
  if (x + w > innerWidth - 4) x = Math.max(4, x - w);
  if (y + hgt > innerHeight - 4) y = Math.max(4, innerHeight - 4 - hgt);
  el.style.left = `${x}px`;
  el.style.top = `${y}px`;
  closeOpen = closer;
  addEventListener('pointerdown', outside, true);
  addEventListener('blur', blur);
  addEventListener('resize', blur);
  focusAt(0);
}
