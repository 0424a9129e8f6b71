/**
 * Recent figures: the local history as a list, newest first, each with what it holds, when it
 * was kept, a small preview and an Open button. Opening one keeps the current figure in the
 * history in its place (and Undo brings the current one back too).
 */
import type { Figure } from '../../figure/types.js';
import { resolve } from '../../figure/resolve.js';
import { figureSize } from '../../figure/limits.js';
import { toSVG } from '../../export/svg.js';
import type { Editor } from '../editor.js';
import type { WorkKeeper } from '../work-keeper.js';
import { describeFigure } from '../local-history.js';
import { dialog } from './dialogs.js';
import { h } from './dom.js';

/** Figures of more points than this get no preview (drawing one would hold up the list). */
const PREVIEW_POINTS = 20_000;

/** When an entry was kept, as the list says it: `just now`, `5 minutes ago`, or the date. */
export function keptWhen(savedAt: number, now = Date.now()): string {
  const s = Math.round((now - savedAt) / 1000);
  if (!savedAt || s < 0) return 'at an unknown time';
  if (s < 60) return 'just now';
  if (s < 3600) return `${Math.round(s / 60)} minute${Math.round(s / 60) === 1 ? '' : 's'} ago`;
  if (s < 86400) return `${Math.round(s / 3600)} hour${Math.round(s / 3600) === 1 ? '' : 's'} ago`;
  return new Date(savedAt).toLocaleString();
}

/** A preview of a figure as an image (its SVG, as the export draws it), or null for a large one. */
function preview(f: Figure): HTMLElement | null {
  if (figureSize(f).points > PREVIEW_POINTS) return null;
  try {
    const svg = toSVG(resolve(f), { precision: 2, margin: 0.05 });
    return h('img', { class: 'history-preview', alt: '', src: `data:image/svg+xml,${encodeURIComponent(svg)}` });
  } catch {
    return null;
  }
}

/** The Recent figures dialog (built anew each time it opens, from the history as it is then). */
export function openHistoryDialog(ed: Editor, keeper: WorkKeeper): void {
  const entries = keeper.history.list();
  const list = h('ol', { class: 'history-list', 'aria-label': 'Recent figures' });
  const d = dialog(
    'Recent figures',
    h(
      'p',
      { class: 'hint' },
      'The figures the editor replaced (by New, Import, an example, or a shared figure you edited), kept in this browser. Opening one keeps the current figure here in its place.',
    ),
    list,
  );
  d.classList.add('history-dialog');
  if (!entries.length) list.append(h('li', { class: 'history-empty' }, 'No figures kept yet.'));
  entries.forEach((e, i) => {
    list.append(
      h(
        'li',
        { class: 'history-entry' },
        preview(e.figure),
        h(
          'div',
          { class: 'history-text' },
          h('span', { class: 'history-what' }, describeFigure(e.figure)),
          h('span', { class: 'history-when' }, `kept ${keptWhen(e.savedAt)}`),
        ),
        h(
          'button',
          {
            type: 'button',
            class: 'btn',
            'aria-label': `Open ${describeFigure(e.figure)}, kept ${keptWhen(e.savedAt)}`,
            onclick: () => {
              d.close();
              if (keeper.openEntry(i)) ed.setMessage('Opened a figure from the history (the one before is kept there)');
            },
          },
          'Open',
        ),
      ),
    );
  });
  d.addEventListener('close', () => d.remove());
  d.showModal();
}
