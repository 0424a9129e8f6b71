/**
 * The browser page: builds the chrome around the headless editor, connects the canvases,
 * keyboard, clipboard, file drops, autosave and share links. `window.pspictures` exposes the
 * editor and view to the end-to-end tests and the benchmark.
 */
import { Editor } from './editor.js';
import { sineExample } from './example.js';
import type { EditorHost } from './host.js';
import { readAutosave, WorkKeeper } from './work-keeper.js';
import { importForeign, isDocument, loadRawCode } from './foreign.js';
import type { Origin } from './foreign.js';
import { FIGURE_LIMITS, formatBytes } from '../figure/limits.js';
import { CanvasView } from './view/canvas-view.js';
import { Toolbar } from './ui/toolbar.js';
import type { Inspector } from './ui/inspector.js';
import { ExportPanel } from './ui/export-panel.js';
import { loadBackends, loadReader } from './io.js';
import type { ImportResult } from './io.js';
import { loadLabels } from './labels.js';
import { loadArrange } from './arrange.js';
import { StatusLine } from './ui/status.js';
import type { ImportDialog } from './ui/dialogs.js';
import { askAboutRawCode, askLater, dialogs } from './ui/lazy-dialogs.js';
import { Banner } from './ui/banner.js';
import { SharedLinks } from './ui/shared-links.js';
import { examplesMenu } from './ui/examples.js';
import { sheetHandle } from './ui/sheet.js';
import { h, typingInto } from './ui/dom.js';
import styUrl from '../../public/pspictures.sty?url';

declare global {
  interface Window {
    pspictures?: {
      editor: Editor;
      view: CanvasView;
      exportPanel: ExportPanel;
      syncChrome: () => void;
      keeper: WorkKeeper;
      links: SharedLinks;
    };
  }
}

/** The figure to start with: the autosave's, or the example (saying why when a save could not be read). */
function restore(): {
  figure: ReturnType<typeof sineExample>;
  saved: ReturnType<typeof readAutosave>['saved'];
  note: string;
} {
  const { saved, problem } = readAutosave(localStorage);
  if (saved) {
    const notes = saved.notes.length ? ` (${saved.notes.join('; ')})` : '';
    return { figure: saved.figure, saved, note: `Restored your last figure${notes}` };
  }
  if (problem)
    return {
      figure: sineExample(),
      saved: null,
      note: `Could not restore the saved figure (${problem}); it is kept aside, and the example is shown`,
    };
  return {
    figure: sineExample(),
    saved: null,
    note: 'The manual\u2019s sine curve: drag a point, or press ? for the shortcuts',
  };
}

// The page's clipboard (copy with SVG, the paste's questions) comes in a chunk of its own.
const clipboardPage = () => import('./ui/clipboard-page.js');

/** The question before saving a document that loses macros (the app's own dialog). */
const ask = (message: string, yes: string) => askLater('Save the document?', message, yes);

function start(): void {
  const { figure, saved, note } = restore();
  let importDialog: ImportDialog | null = null;
  let help: HTMLDialogElement | null = null;
  const importer = () => dialogs().then((m) => (importDialog ??= new m.ImportDialog(editor, importFrom('import'))));
  // Read by the host's callbacks, which exist before they do (they need the editor).
  /* eslint-disable prefer-const */
  let inspector: Inspector | null = null;
  let keeper: WorkKeeper;
  let links: SharedLinks;
  /* eslint-enable prefer-const */
  // TeX from someone else (pasted, dropped, in the Import dialog) is checked for size and raw code first
  const importFrom = (origin: Origin) => (text: string, picture: number) =>
    importForeign(editor, text, picture, (found) => askAboutRawCode(found, origin));
  const host: EditorHost = {
    confirm: (m, yes) => askLater('Are you sure?', m, yes),
    copyText: (t, svg) =>
      clipboardPage().then(
        (m) => m.copyToClipboard(t, svg),
        () => false,
      ),
    paste: () => void clipboardPage().then((m) => m.pasteFromClipboard(pastePage)),
    download: (name, text, mime) => {
      const url = URL.createObjectURL(new Blob([text], { type: mime }));
      const a = h('a', { href: url, download: name });
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 1000);
    },
    openImport: () => void importer().then((d) => d.open()),
    openDocument: () => void import('./ui/paper-panel.js').then((m) => m.openPaper(editor, side, ask)),
    share: () => void links.share(),
    // the Recent dialog draws its previews with the SVG back end: its own chunk, loaded on opening
    openHistory: () => {
      import('./ui/history-dialog.js').then(
        (m) => m.openHistoryDialog(editor, keeper),
        (e: unknown) => editor.setMessage(`The Recent dialog could not be loaded: ${(e as Error).message}`),
      );
    },
    replacing: (previous) => keeper.replacing(previous),
    // the context menu is a chunk of its own, loaded on the first right-click or Shift+F10
    contextMenu: (at) => void import('./ui/context-menu.js').then((m) => m.openContextMenu(editor, canvas, at)),
    showHelp: () => void dialogs().then((m) => (help ??= m.helpDialog(editor)).showModal()),
    // After the press that placed the label: the browser focuses the canvas on mousedown.
    editLabel: () => {
      setTimeout(() => inspector?.focusLabel(), 0);
      editor.setMessage('Type the label\u2019s TeX, then Enter');
    },
  };

  const editor = new Editor({ figure, host, viewport: { width: 0, height: 0 } });
  if (saved) {
    // each setting as the UI would take it (persist.ts checked them; a bad one is absent)
    editor.set({
      exportFormat: saved.exportFormat ?? 'tex',
      precision: saved.precision ?? 5,
      grid: { ...editor.ui.grid, step: saved.gridStep ?? editor.ui.grid.step, snap: saved.snap ?? true },
    });
  }
  editor.setMessage(note);
  keeper = new WorkKeeper(editor, {
    storage: localStorage,
    setTimer: (fn, ms) => window.setTimeout(fn, ms),
    clearTimer: (id) => clearTimeout(id),
  });

  const toolbar = new Toolbar(editor, { examples: examplesMenu(editor) });
  const exportPanel = new ExportPanel(editor, styUrl);
  const status = new StatusLine(editor);
  const surface = h('div', { class: 'surface' });
  const banner = new Banner();
  const stage = h('main', { class: 'stage' }, surface, banner.el);
  links = new SharedLinks(editor, keeper, banner);
  // The Properties panel (its fields, the points table, the arrange section) is a chunk of its
  // own that follows the first paint; this empty panel holds its place until it comes.
  const inspectorSlot = h('section', { class: 'inspector', 'aria-label': 'Properties' });
  const side = h('aside', { class: 'side' }, inspectorSlot, exportPanel.el);
  sheetHandle(side);
  const app = document.getElementById('app')!;
  app.replaceChildren(toolbar.el, h('div', { class: 'body' }, stage, side), status.el);

  const view = new CanvasView(surface, editor);
  const canvas = view.overlayCanvas;
  canvas.tabIndex = 0;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', 'Figure');
  canvas.setAttribute('aria-roledescription', 'drawing surface');

  // Chrome updates are batched into one animation frame too.
  let chromeRaf = 0;
  let lastFormat = editor.ui.exportFormat,
    lastPrecision = editor.ui.precision;
  const syncChrome = () => {
    chromeRaf = 0;
    toolbar.sync();
    inspector?.update();
    status.update();
    exportPanel.syncTabs();
    if (editor.ui.exportFormat !== lastFormat || editor.ui.precision !== lastPrecision) {
      lastFormat = editor.ui.exportFormat;
      lastPrecision = editor.ui.precision;
      exportPanel.recompute();
    }
  };
  editor.subscribe((d) => {
    if (d.chrome && !chromeRaf) chromeRaf = requestAnimationFrame(syncChrome);
    if (d.doc) {
      links.docChanged();
      exportPanel.schedule();
      keeper.docChanged();
    }
  });
  addEventListener('pagehide', () => keeper.flush());

  addEventListener('keydown', (e) => {
    if (typingInto(e.target)) {
      const el = e.target as HTMLElement;
      if (e.key === 'Escape') el.blur();
      // Enter in a one-line field of the panel (a label's TeX, a number) takes the value and
      // gives the keys back to the figure, so the next shortcut is not typed into the field.
      else if (e.key === 'Enter' && el.tagName === 'INPUT' && !el.closest('dialog')) {
        el.blur();
        (el.ariaInvalid === 'true' ? el : canvas).focus({ preventScroll: true });
      }
      return;
    }
    if ((e.target as HTMLElement).closest?.('dialog')) return;
    // Ctrl+C over text selected in the page copies that text, as a page does
    if (e.key === 'c' && (e.ctrlKey || e.metaKey) && getSelection()?.toString()) return;
    // Space presses a button or checkbox reached from the keyboard; it pans only otherwise
    // (over the figure, or with a button focused by a mouse click).
    if (e.key === ' ' && e.target !== canvas && (e.target as HTMLElement).matches?.(':focus-visible')) return;
    if (
      editor.keyDown({
        key: e.key,
        code: e.code,
        shiftKey: e.shiftKey,
        altKey: e.altKey,
        ctrlKey: e.ctrlKey,
        metaKey: e.metaKey,
        repeat: e.repeat,
      })
    ) {
      e.preventDefault();
    }
  });
  addEventListener('keyup', (e) => editor.keyUp({ key: e.key, code: e.code }));
  addEventListener('blur', () => editor.keyUp({ key: ' ', code: 'Space' }));

  // A dropped or pasted text: its picture is imported; with errors or several pictures the
  // Import dialog shows them (and the picker).
  const importText = async (text: string, origin: Origin) => {
    await loadReader();
    const r = await importFrom(origin)(text, 0);
    if (r.cancelled) return;
    if (!r.figure || r.count > 1) void importer().then((d) => d.open(text, r.diagnostics, r.count));
  };

  // Drop a .tex file anywhere on the page.
  addEventListener('dragover', (e) => {
    e.preventDefault();
    document.body.classList.add('dropping');
  });
  addEventListener('dragleave', (e) => {
    if (!e.relatedTarget) document.body.classList.remove('dropping');
  });
  addEventListener('drop', async (e) => {
    e.preventDefault();
    document.body.classList.remove('dropping');
    const file = e.dataTransfer?.files?.[0];
    if (file && file.size > FIGURE_LIMITS.sourceChars) {
      editor.setMessage(
        `Import failed: the file is ${formatBytes(file.size)}, more than the ${formatBytes(FIGURE_LIMITS.sourceChars)} the editor reads`,
      );
      return;
    }
    const text = file ? await file.text() : e.dataTransfer?.getData('text/plain');
    if (!text) return;
    // a whole document (a file, or dropped text) opens with its pictures listed, to be edited in place
    if (isDocument(text)) {
      const bytes = file ? new Uint8Array(await file.arrayBuffer()) : new TextEncoder().encode(text);
      const name = file?.name ?? 'dropped document.tex';
      return void import('./ui/paper-panel.js').then((m) => m.openPaperBytes(editor, side, ask, 'drop', name, bytes));
    }
    await importText(text, 'drop');
  });

  // Pasted TeX (paste.ts): items are inserted, a picture asks insert or replace, a document
  // opens in the Document panel (ui/clipboard-page.ts, a chunk of its own).
  const pastePage = {
    editor,
    side,
    askSave: ask,
    showProblems: (tex: string, r: ImportResult) => void importer().then((d) => d.open(tex, r.diagnostics, r.count)),
  };
  // Paste into the export panel, or anywhere outside a text field and the dialogs.
  addEventListener('paste', (e) => {
    if (e.target !== exportPanel.text && (typingInto(e.target) || (e.target as HTMLElement).closest?.('dialog')))
      return;
    e.preventDefault();
    const text = e.clipboardData?.getData('text/plain') ?? '';
    void clipboardPage().then((m) => m.pasteText(pastePage, text));
  });

  // The empty state, on the canvas itself.
  const empty = h(
    'div',
    { class: 'canvas-empty', 'aria-hidden': 'true' },
    h('p', { class: 'ce-title' }, 'An empty picture'),
    h(
      'p',
      {},
      'Press ',
      h('kbd', {}, 'S'),
      ' and click to place the points of a spline, ',
      h('kbd', {}, 'Enter'),
      ' to end it.',
    ),
    h('p', {}, 'Or paste or drop PSpicture TeX here, or open one of the examples.'),
  );
  stage.append(empty);
  const syncEmpty = () => {
    empty.hidden = editor.figure.items.length > 0 || editor.ui.tool !== 'select';
  };
  editor.subscribe((d) => {
    if (d.doc || d.chrome) syncEmpty();
  });
  syncEmpty();

  // A share link is opened as a shared figure: looked at, not saved until it is edited, the
  // user's own figure one click away (work-keeper.ts).
  if (location.hash) void links.open(location.hash);

  window.pspictures = { editor, view, exportPanel, syncChrome, keeper, links };
  view.frame();
  syncChrome();
  // ready (for people and the tests) once the Properties panel and the raw-code tables are there
  Promise.all([import('./ui/inspector.js'), loadRawCode()])
    .then(
      ([m]) => {
        inspector = new m.Inspector(editor);
        inspectorSlot.replaceWith(inspector.el);
      },
      (e: unknown) => editor.setMessage(`The Properties panel could not be loaded: ${(e as Error).message}`),
    )
    .finally(() => {
      document.documentElement.dataset.ready = 'true';
    });
  // the SVG, PostScript, EPS and TikZ exporters, the label layout and the web font come after
  // the first paint (chunks and files of their own)
  setTimeout(() => {
    loadBackends().catch(() => {
      /* said when a tab needs them */
    });
    loadReader().catch(() => {
      /* said by an import that needs it */
    });
    loadArrange().catch(() => {
      /* said by a command that needs it; a drag snaps to the grid only */
    });
    // the zoom control and the kind badge on the canvas
    import('./ui/canvas-chrome.js').then(
      (m) => new m.CanvasChrome(editor, stage),
      (e: unknown) => editor.setMessage(`The zoom control could not be loaded: ${(e as Error).message}`),
    );
    const measurer = document.createElement('canvas').getContext('2d');
    if (measurer)
      loadLabels(
        (labels) => {
          editor.setLabels(labels);
          document.documentElement.dataset.labels = labels.measured ? 'measured' : 'table';
        },
        measurer,
        document.fonts ?? null,
        () => editor.scene,
      ).catch((e: unknown) => editor.setMessage(`The label layout could not be loaded: ${(e as Error).message}`));
  }, 0);
}

start();
