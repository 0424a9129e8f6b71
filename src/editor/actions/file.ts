/** The actions on whole figures and files: new, examples, import, share, copy, download, export settings. */
import { FORMATS } from '../../export/formats.js';
import { BackendLoading } from '../io.js';
import { newFigure } from '../lib.js';
import { sineExample } from '../example.js';
import { checkSetting } from '../settings.js';
import { mod } from './action.js';
import type { ActionContext, AnyAction } from './action.js';

/** What the status line says when the browser would not let the page write the clipboard. */
export const COPY_REFUSED =
  'The browser did not let the page write the clipboard: select the text in the export panel and copy it from there';

/** The export text, or null (said in the status line) while its back end is still loading. */
export function exportOrSay(ed: ActionContext): string | null {
  try {
    return ed.exportText();
  } catch (e) {
    if (!(e instanceof BackendLoading)) throw e;
    ed.setMessage('The exporter is still loading; try again in a moment');
    return null;
  }
}

/** Whether to go on: yes at once for an empty figure, else the user's answer. */
function askFirst(ed: ActionContext, question: string, yes: string): Promise<boolean> {
  return ed.figure.items.length ? ed.host.confirm(question, yes) : Promise.resolve(true);
}

/** The file actions, and the shortcut list. */
export const FILE_ACTIONS: readonly AnyAction[] = [
  {
    name: 'new',
    label: 'New',
    group: 'File',
    perform: (ed) =>
      void askFirst(ed, 'Discard the current figure and start a new one? (Undo brings it back.)', 'Discard').then(
        (ok) => {
          if (!ok) return;
          ed.replaceFigure(newFigure());
          ed.setMessage('New figure');
        },
      ),
  },
  {
    name: 'example',
    label: 'Open an example',
    group: 'File',
    perform: (ed, { name, tex }) =>
      void askFirst(ed, 'Replace the current figure with the example? (Undo brings it back.)', 'Replace').then((ok) => {
        if (!ok) return;
        if (tex === null) {
          ed.replaceFigure(sineExample());
          ed.setMessage(`Example: ${name}`);
        } else if (ed.importTeX(tex).figure) ed.setMessage(`Example: ${name}`);
      }),
  },
  {
    name: 'import',
    label: 'Import',
    keys: 'Ctrl+O',
    group: 'File',
    perform: (ed) => ed.host.openImport(),
    keyTest: (k) => mod(k) && !k.shiftKey && k.key.toLowerCase() === 'o',
  },
  {
    name: 'openDocument',
    label: 'Open a document',
    keys: 'Ctrl+Shift+O',
    group: 'File',
    perform: (ed) => ed.host.openDocument(),
    keyTest: (k) => mod(k) && !!k.shiftKey && k.key.toLowerCase() === 'o',
  },
  { name: 'share', label: 'Share link', group: 'File', perform: (ed) => ed.host.share() },
  { name: 'history', label: 'Recent figures', group: 'File', perform: (ed) => ed.host.openHistory() },
  {
    name: 'copy',
    label: 'Copy',
    keys: 'Ctrl+Shift+C',
    group: 'File',
    perform: (ed) => {
      const text = exportOrSay(ed);
      if (text !== null)
        void ed.host.copyText(text).then((ok) => ed.setMessage(ok ? 'Copied to the clipboard' : COPY_REFUSED));
    },
    keyTest: (k) => mod(k) && !!k.shiftKey && k.key.toLowerCase() === 'c',
  },
  {
    name: 'download',
    label: 'Download',
    keys: 'Ctrl+S',
    group: 'File',
    perform: (ed) => {
      const f = FORMATS[ed.ui.exportFormat];
      const text = exportOrSay(ed);
      if (text !== null) ed.host.download(`figure${f.extension}`, text, f.mime);
    },
    keyTest: (k) => mod(k) && k.key.toLowerCase() === 's',
  },
  {
    name: 'format',
    label: 'Export format',
    group: 'File',
    perform: (ed, f) => {
      const exportFormat = checkSetting('exportFormat', f);
      if (exportFormat !== null) ed.set({ exportFormat });
    },
  },
  {
    name: 'precision',
    label: 'Precision',
    group: 'File',
    perform: (ed, n) => {
      const precision = checkSetting('precision', n);
      if (precision !== null) ed.set({ precision });
    },
  },
  {
    name: 'help',
    label: 'Keyboard shortcuts',
    keys: '?',
    group: 'View',
    perform: (ed) => ed.host.showHelp(),
    keyTest: (k) => k.key === '?',
  },
];
