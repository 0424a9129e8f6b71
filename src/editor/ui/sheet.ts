/**
 * The side panel as a bottom sheet at phone width (the CSS decides the width; on a wide screen
 * the handle is hidden and the panel is always open). Closed, the sheet keeps the export
 * panel's buttons (Copy, Download) in view; its handle opens it to the inspector and the
 * export text, and closes it again.
 */
import { h } from './dom.js';

/** Makes `side` a sheet with a handle at its top; returns the handle. */
export function sheetHandle(side: HTMLElement): HTMLButtonElement {
  side.id ||= 'side-panel';
  const handle = h(
    'button',
    {
      type: 'button',
      class: 'sheet-handle',
      'aria-controls': side.id,
      'aria-expanded': 'false',
      'aria-label': 'Inspector and export text',
      onclick: () => {
        const open = !side.classList.contains('sheet-open');
        side.classList.toggle('sheet-open', open);
        handle.setAttribute('aria-expanded', String(open));
      },
    },
    h('span', { class: 'sheet-grip', 'aria-hidden': 'true' }),
    h('span', { class: 'sheet-title', 'aria-hidden': 'true' }, 'Inspector \u00b7 Export'),
  );
  side.prepend(handle);
  return handle;
}
