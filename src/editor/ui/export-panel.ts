/**
 * The export panel: format tabs, the live text (recomputed off the per-frame path: after the
 * edits pause, in idle time), Copy, Download, the precision, and the macro package to download
 * next to the TeX tab.
 */
import type { Editor } from '../editor.js';
import { FORMATS } from '../../export/formats.js';
import { EXPORT_TABS } from '../state.js';
import { MAX_PANEL_PRECISION } from '../settings.js';
import type { ExportFormat } from '../state.js';
import { h } from './dom.js';
import { typedNumber } from './fields.js';
import { BackendLoading } from '../io.js';
import { formatBytes } from '../../figure/limits.js';

/** Milliseconds the edits must pause before the export text is recomputed. */
export const EXPORT_DELAY = 120;

/** The most of the export text the panel shows (laying out a megabyte takes seconds). */
export const PREVIEW_CHARS = 128 * 1024;

export class ExportPanel {
  readonly el: HTMLElement;
  readonly text: HTMLTextAreaElement;
  private tabs = new Map<ExportFormat, HTMLButtonElement>();
  private timer = 0;
  private shownFor: unknown = null;
  private info: HTMLElement;
  private precision: HTMLInputElement;
  private texNote: HTMLElement;
  /** How many times the text was recomputed (the benchmark checks it stays off the frame path). */
  updates = 0;

  constructor(
    private ed: Editor,
    styUrl: string,
  ) {
    const tablist = h('div', { class: 'tabs', role: 'tablist', 'aria-label': 'Formats' });
    for (const f of EXPORT_TABS) {
      const tab = h(
        'button',
        {
          type: 'button',
          role: 'tab',
          id: `tab-${f}`,
          'aria-controls': 'export-text',
          class: 'tab',
          onclick: () => ed.dispatch('format', f),
        },
        FORMATS[f].label,
      );
      tab.addEventListener('keydown', (e) => {
        const i = EXPORT_TABS.indexOf(ed.ui.exportFormat);
        const d = e.key === 'ArrowRight' ? 1 : e.key === 'ArrowLeft' ? -1 : 0;
        if (!d) return;
        e.preventDefault();
        const next = EXPORT_TABS[(i + d + EXPORT_TABS.length) % EXPORT_TABS.length];
        ed.dispatch('format', next);
        this.tabs.get(next)?.focus();
      });
      this.tabs.set(f, tab);
      tablist.append(tab);
    }
    this.text = h('textarea', {
      id: 'export-text',
      class: 'export-text',
      readOnly: true,
      spellcheck: false,
      'aria-label': 'Export',
      role: 'textbox',
      wrap: 'off',
    });
    this.text.setAttribute('aria-readonly', 'true');
    this.precision = h('input', {
      type: 'number',
      min: 0,
      max: MAX_PANEL_PRECISION,
      step: 1,
      class: 'num small',
      id: 'precision',
    });
    this.precision.value = String(ed.ui.precision);
    this.precision.addEventListener('change', () => {
      ed.dispatch('precision', typedNumber(this.precision.value));
      this.precision.value = String(ed.ui.precision); // a refused value (12, 2.5, empty) reverts
    });
    this.info = h('span', { class: 'export-info' });
    const sty = h(
      'a',
      {
        href: styUrl,
        download: 'pspictures.sty',
        class: 'sty-link',
        title: 'The TeX macro package the PSpicture TeX needs',
      },
      'pspictures.sty',
    );
    this.texNote = h(
      'p',
      { class: 'tex-note', title: 'pdfLaTeX, LuaLaTeX, XeLaTeX, or LaTeX then dvips or dvipdfmx' },
      'Needs ',
      sty,
      ' \u00b7 any TeX engine',
    );
    this.el = h(
      'section',
      { class: 'export', 'aria-label': 'Output' },
      h('div', { class: 'export-head' }, tablist, this.texNote),
      h('div', { class: 'tab-panel', role: 'tabpanel', 'aria-labelledby': 'tab-tex' }, this.text),
      h(
        'div',
        { class: 'export-actions' },
        h('button', { type: 'button', class: 'btn primary', onclick: () => ed.dispatch('copy') }, 'Copy'),
        h('button', { type: 'button', class: 'btn', onclick: () => ed.dispatch('download') }, 'Download'),
        h('span', { class: 'tb-spacer' }),
        h('label', { for: 'precision', class: 'prec-label' }, 'Digits'),
        this.precision,
      ),
      this.info,
    );
    this.syncTabs();
    this.recompute();
  }

  /** The document or the format changed: recompute when the edits pause. */
  schedule(): void {
    clearTimeout(this.timer);
    this.timer = window.setTimeout(() => {
      // A text that takes long to write (thousands of points) waits for the drag to end, so a
      // pause in the drag never stalls the pointer.
      if (this.ed.store.inTransaction && this.lastCostMs > 8) {
        this.schedule();
        return;
      }
      const ric = (window as { requestIdleCallback?: (f: () => void, o?: object) => number }).requestIdleCallback;
      if (ric) ric(() => this.recompute(), { timeout: 300 });
      else this.recompute();
    }, EXPORT_DELAY);
  }

  /** How long the last recomputation took, in milliseconds. */
  lastCostMs = 0;

  /** Recompute now (also used before Copy and Download, which read the editor directly). */
  recompute(): void {
    const ed = this.ed;
    const key = `${ed.ui.exportFormat}:${ed.ui.precision}`;
    if (this.shownFor === ed.figure && this.text.dataset.key === key) return;
    let text: string;
    const t0 = performance.now();
    try {
      text = ed.exportText();
      this.info.textContent = ed.scene.warnings.length
        ? `${ed.scene.warnings.length} warning(s): ${ed.scene.warnings[0].message}`
        : '';
    } catch (e) {
      text = '';
      if (e instanceof BackendLoading) {
        // shown again (not cached as current) once the back end is there
        this.info.textContent = 'Loading the exporter\u2026';
        e.done.then(
          () => {
            this.shownFor = null;
            this.recompute();
          },
          () => {
            this.info.textContent = 'Cannot export: the exporter could not be loaded (offline?); try again';
          },
        );
        this.text.value = '';
        return;
      }
      this.info.textContent = `Cannot export: ${(e as Error).message}`;
    }
    this.updates++;
    this.lastCostMs = performance.now() - t0;
    this.shownFor = ed.figure;
    this.text.dataset.key = key;
    // A text area lays out all its text: a long export (a figure of many points) is shown in
    // part, and Copy and Download, which take the text from the editor, give all of it.
    const shown = text.length > PREVIEW_CHARS ? text.slice(0, text.lastIndexOf('\n', PREVIEW_CHARS) + 1) : text;
    if (shown.length < text.length)
      this.info.textContent = `Showing the first ${formatBytes(shown.length)} of ${formatBytes(text.length)}: Copy and Download give all of it. ${this.info.textContent}`;
    if (this.text.value !== shown) this.text.value = shown;
  }

  /** Whether the text shown is the current figure's (tests wait for this). */
  isCurrent(): boolean {
    return (
      this.shownFor === this.ed.figure && this.text.dataset.key === `${this.ed.ui.exportFormat}:${this.ed.ui.precision}`
    );
  }

  syncTabs(): void {
    for (const [id, tab] of this.tabs) {
      const on = id === this.ed.ui.exportFormat;
      tab.setAttribute('aria-selected', String(on));
      tab.tabIndex = on ? 0 : -1;
    }
    this.texNote.hidden = this.ed.ui.exportFormat !== 'tex';
    this.el.querySelector('.tab-panel')?.setAttribute('aria-labelledby', `tab-${this.ed.ui.exportFormat}`);
    if (document.activeElement !== this.precision) this.precision.value = String(this.ed.ui.precision);
  }
}
