/**
 * The dialogs: keyboard shortcuts (`?`), and Import (paste TeX or choose a .tex file; errors
 * listed with their line numbers; the figure is replaced only by a successful import).
 */
import type { Editor } from '../editor.js';
import { loadReader, type Diagnostic, type ImportResult } from '../io.js';
import { h } from './dom.js';

/** A dialog with a title and a close button, added to the page (shown by the caller; ask.ts builds questions on it). */
export function dialog(title: string, ...body: HTMLElement[]): HTMLDialogElement {
  const d = h(
    'dialog',
    { class: 'dialog', 'aria-label': title },
    h(
      'form',
      { method: 'dialog', class: 'dialog-head' },
      h('h2', {}, title),
      h('button', { class: 'close', 'aria-label': 'Close', value: 'close' }, '\u00d7'),
    ),
    ...body,
  );
  d.addEventListener('click', (e) => {
    if (e.target === d) d.close();
  });
  document.body.append(d);
  return d;
}

/** A shortcut as keys: 'Ctrl+Shift+Z' is three, '+' and 'Ctrl+-' keep their sign. */
const kbds = (keys: string) => keys.split(/\+(?=.)/).map((k) => h('kbd', {}, k));

/** The shortcut list, built from the actions' keys. */
export function helpDialog(ed: Editor): HTMLDialogElement {
  const groups = new Map<string, HTMLElement>();
  for (const a of ed.actions) {
    if (!a.keys) continue;
    let g = groups.get(a.group);
    if (!g) groups.set(a.group, (g = h('dl', { class: 'keys' })));
    const dt = h('dt', {}, ...kbds(a.keys));
    for (const alt of a.altKeys ?? []) dt.append(' or ', ...kbds(alt));
    g.append(dt, h('dd', {}, a.label));
  }
  const more = h(
    'dl',
    { class: 'keys' },
    h('dt', {}, h('kbd', {}, 'Space'), ' + drag'),
    h('dd', {}, 'Pan (or the middle button)'),
    h('dt', {}, 'Wheel'),
    h('dd', {}, 'Zoom (pinch on touch screens)'),
    h('dt', {}, h('kbd', {}, 'Shift'), ' + click'),
    h('dd', {}, 'Add to the selection'),
    h('dt', {}, h('kbd', {}, 'Alt'), ' + drag'),
    h('dd', {}, 'Move without snapping'),
    h('dt', {}, 'Double-click'),
    h('dd', {}, 'Insert a point on a curve; end a curve being drawn'),
    h('dt', {}, h('kbd', {}, 'Enter')),
    h('dd', {}, 'End the curve being drawn'),
    h('dt', {}, h('kbd', {}, 'Escape')),
    h('dd', {}, 'Cancel a drag or a curve being drawn'),
  );
  const cols = h(
    'div',
    { class: 'key-cols' },
    ...[...groups].map(([name, dl]) => h('section', {}, h('h3', {}, name), dl)),
    h('section', {}, h('h3', {}, 'Pointer'), more),
  );
  return dialog('Keyboard shortcuts', cols);
}

/** The Import dialog. */
export class ImportDialog {
  readonly el: HTMLDialogElement;
  private source: HTMLTextAreaElement;
  private list: HTMLElement;
  private picture: HTMLSelectElement;

  /** `importer` does the import (the page's checks size and raw code first); default: the editor's own. */
  constructor(
    private ed: Editor,
    private importer: (source: string, picture: number) => ImportResult | Promise<ImportResult> = (t, p) =>
      ed.importTeX(t, p),
  ) {
    this.source = h('textarea', {
      class: 'import-source',
      rows: 12,
      spellcheck: false,
      'aria-label': 'TeX source',
      placeholder: '\\PSunit=1truecm\n\\PSpicture{6\\PSunit}{2\\PSunit}\n  \\spline{0 0 1 1 2 0 3 1}\n\\endPSpicture',
    });
    const file = h('input', { type: 'file', accept: '.tex,.ltx,.txt,text/x-tex,text/plain', 'aria-label': 'TeX file' });
    file.addEventListener('change', async () => {
      const f = file.files?.[0];
      if (f) {
        this.source.value = await f.text();
        this.preview();
      }
    });
    this.source.addEventListener('input', () => this.preview());
    this.list = h('ul', { class: 'diagnostics', 'aria-live': 'polite' });
    this.picture = h('select', { 'aria-label': 'Picture', class: 'picture-pick', hidden: true });
    this.el = dialog(
      'Import PSpicture TeX',
      h(
        'p',
        { class: 'hint' },
        'Paste TeX holding a \\PSpicture, choose a .tex file, or drop one anywhere on the page. The current figure is replaced (Undo brings it back).',
      ),
      this.source,
      h(
        'div',
        { class: 'dialog-row' },
        file,
        this.picture,
        h('span', { class: 'tb-spacer' }),
        h('button', { type: 'button', class: 'btn primary', onclick: () => void this.run() }, 'Import picture'),
      ),
      this.list,
    );
  }

  /** Open (with a dropped or pasted text, its diagnostics and picture count, the dialog shows them). */
  open(text?: string, diagnostics?: Diagnostic[], count = 0): void {
    if (text !== undefined) {
      this.source.value = text;
      this.preview();
    }
    if (diagnostics) this.show(diagnostics);
    if (count > 1) this.offer(count, 0);
    if (!this.el.open) this.el.showModal();
    this.source.focus();
  }

  /** The text changed: its diagnostics and picture choice are stale. */
  private preview(): void {
    this.list.replaceChildren();
    this.picture.hidden = true;
  }

  /** Several pictures: offer the others (the dialog stays open to import one). */
  private offer(count: number, pick: number): void {
    if (this.picture.hidden) {
      this.picture.replaceChildren(
        ...Array.from({ length: count }, (_, i) => h('option', { value: i }, `Picture ${i + 1} of ${count}`)),
      );
      this.picture.hidden = false;
    }
    this.picture.value = String(pick);
    this.list.append(h('li', {}, `Picture ${pick + 1} of ${count} imported; choose another to import it instead.`));
  }

  private show(diags: Diagnostic[]): void {
    this.list.replaceChildren(
      ...diags.map((d) =>
        h(
          'li',
          { class: d.severity },
          h(
            'button',
            { type: 'button', class: 'diag-link', onclick: () => this.goto(d) },
            `Line ${d.line}:${d.column}`,
          ),
          ` ${d.severity}: ${d.message}`,
        ),
      ),
    );
  }

  private goto(d: Diagnostic): void {
    const s = this.source;
    s.focus();
    s.setSelectionRange(d.offset, Math.min(s.value.length, d.offset + 1));
  }

  private async run(): Promise<void> {
    await loadReader();
    const pick = this.picture.hidden ? 0 : Number(this.picture.value);
    const r = await this.importer(this.source.value, pick);
    if ((r as { cancelled?: boolean }).cancelled) return;
    if (r.figure) {
      const warnings = r.diagnostics.filter((d) => d.severity === 'warning');
      this.show(warnings);
      if (r.count > 1) this.offer(r.count, pick);
      else if (!warnings.length) this.el.close();
    } else this.show(r.diagnostics);
  }
}
