/**
 * The open document's panel: its pictures as a list (a thumbnail, the line, "edited"), a click
 * edits one in the editor, Save writes the document back with only the edited pictures
 * replaced. In Chromium the file is chosen with the File System Access API and Save writes
 * that same file; elsewhere (and from file://, where the API may be refused) the file comes
 * from a file input and Save downloads the document under its name. Loaded only when a
 * document is opened: a first paint does not need it. A document holding raw code asks first
 * (foreign.ts `admitDocument`), and its list says which pictures hold some.
 */
import type { Editor } from '../editor.js';
import type { Figure } from '../../figure/types.js';
import { Paper } from '../paper.js';
import { droppedNote, loadRawCode } from '../foreign.js';
import { admitDocument } from '../document-trust.js';
import type { Origin } from '../foreign.js';
import { askAboutRawCode } from './lazy-dialogs.js';
import { resolve } from '../../figure/resolve.js';
import { toSVG } from '../../export/svg.js';
import { h } from './dom.js';

/** The part of the File System Access API used here (not in TypeScript's DOM types yet). */
interface FileHandle {
  name: string;
  getFile(): Promise<File>;
  createWritable(): Promise<{ write(data: Uint8Array): Promise<void>; close(): Promise<void> }>;
}
type OpenPicker = (o: object) => Promise<FileHandle[]>;

const TEX_TYPES = [{ description: 'TeX document', accept: { 'text/x-tex': ['.tex', '.ltx', '.sty'] } }];

/** Ask the user a yes/no question before saving (the app's dialog, ui/ask.ts). */
export type Ask = (message: string, confirmLabel: string) => Promise<boolean>;

export class PaperPanel {
  readonly el: HTMLElement;
  private list = h('ol', { class: 'paper-list', 'aria-label': 'Pictures of the document' });
  /** The picture in the editor (-1: none yet). */
  private current = -1;
  /** The history depth when it came into the editor: an Undo below it leaves the picture. */
  private depth = 0;
  private thumbs: (() => void)[] = [];
  private unsubscribe: () => void;
  private saveButton: HTMLButtonElement;

  constructor(
    private ed: Editor,
    private paper: Paper,
    private handle: FileHandle | null,
    private ask: Ask,
    private onClose: () => void,
    /** Whether a figure holds raw code (the raw-code tables' `findRawCode`, loaded by then). */
    private holdsRawCode: (f: Figure) => boolean,
  ) {
    this.saveButton = h(
      'button',
      { type: 'button', class: 'btn primary', 'aria-label': 'Save document', onclick: () => void this.save() },
      handle ? 'Save' : 'Save (download)',
    );
    this.el = h(
      'section',
      { class: 'paper-panel', 'aria-label': 'Document' },
      h(
        'div',
        { class: 'paper-head' },
        h('h2', { class: 'paper-name', title: paper.name }, paper.name),
        this.saveButton,
        h(
          'button',
          { type: 'button', class: 'btn', 'aria-label': 'Close document', onclick: () => this.close() },
          'Close',
        ),
      ),
      this.list,
    );
    this.render();
    this.show(0);
    this.unsubscribe = ed.subscribe((d) => {
      // a drag's last change arrives as its commit (chrome only): look at both
      if (!(d.doc || d.chrome) || ed.store.inTransaction || this.current < 0) return;
      if (ed.store.undoDepth < this.depth)
        return ed.setMessage(`Undo went back past picture ${this.current + 1}: Redo returns to it`);
      this.paper.keep(this.current, ed.figure);
      this.refresh(this.current);
    });
  }

  /** Edit picture `k`: the editor's figure for the one left is kept first. */
  show(k: number): void {
    if (this.current >= 0 && this.ed.store.undoDepth >= this.depth) this.paper.keep(this.current, this.ed.figure);
    this.current = k;
    this.ed.replaceFigure(this.paper.figure(k));
    this.depth = this.ed.store.undoDepth;
    const p = this.paper.pictures[k];
    this.ed.setMessage(`Picture ${k + 1} of ${this.paper.pictures.length} (line ${p.line}) of ${this.paper.name}`);
    for (let i = 0; i < this.list.children.length; i++)
      this.list.children[i].querySelector('button')?.setAttribute('aria-current', String(i === k));
  }

  private render(): void {
    this.thumbs = [];
    this.list.replaceChildren(
      ...this.paper.pictures.map((p, k) => {
        const img = h('img', { class: 'paper-thumb', alt: '' });
        const badge = h('span', { class: 'badge' }, 'edited');
        const noteText = p.through.length
          ? 'drawn through your macros'
          : p.diagnostics.length
            ? 'read without some commands'
            : null;
        const note = noteText ? h('span', { class: 'paper-note' }, noteText) : null;
        const raw = h('span', { class: 'paper-note raw-note' }, 'holds raw code');
        let drawn: unknown = null;
        this.thumbs.push(() => {
          badge.hidden = !this.paper.isEdited(k);
          if (drawn === this.paper.figure(k)) return;
          drawn = this.paper.figure(k);
          raw.hidden = !this.holdsRawCode(this.paper.figure(k));
          img.src = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(toSVG(resolve(this.paper.figure(k))))}`;
        });
        this.thumbs[k]();
        return h(
          'li',
          {},
          h(
            'button',
            {
              type: 'button',
              class: 'paper-item',
              'aria-label': `Picture ${k + 1}, line ${p.line}`,
              'aria-current': String(k === this.current),
              onclick: () => this.show(k),
            },
            img,
            h('span', { class: 'paper-line' }, `${k + 1} \u00b7 line ${p.line}`),
            badge,
            note,
            raw,
          ),
        );
      }),
    );
  }

  private refresh(k: number): void {
    this.thumbs[k]?.();
  }

  /** Writes the document: to its file through the handle, else as a download. */
  async save(): Promise<void> {
    const ed = this.ed;
    if (ed.store.undoDepth >= this.depth) this.paper.keep(this.current, ed.figure);
    if (!this.paper.editedCount) return ed.setMessage(`${this.paper.name}: no picture edited, nothing to save`);
    const lost = this.paper.warnings();
    if (
      lost.length &&
      !(await this.ask(
        `Saving writes these pictures as plain PSpicture TeX: one drawn through your own macros is written expanded, with their values and without them, and commands the editor does not read are left out:\n\n${lost.join('\n')}`,
        'Save anyway',
      ))
    )
      return ed.setMessage('Not saved');
    const r = this.paper.save();
    if (typeof r === 'string') return ed.setMessage(r);
    const what = r.changed.length ? `picture ${r.changed.map((k) => k + 1).join(', ')}` : 'no picture changed';
    if (this.handle) {
      try {
        const w = await this.handle.createWritable();
        await w.write(r.bytes);
        await w.close();
        ed.setMessage(`Saved ${this.paper.name} (${what})`);
      } catch (e) {
        // the page may not write there: the document is not lost, it downloads instead
        download(this.paper.name, r.bytes);
        ed.setMessage(`Could not write ${this.paper.name} (${(e as Error).message}); downloaded it instead`);
      }
    } else {
      download(this.paper.name, r.bytes);
      ed.setMessage(`Downloaded ${this.paper.name} (${what}): this browser cannot write the file itself`);
    }
    for (let k = 0; k < this.thumbs.length; k++) this.refresh(k);
  }

  close(): void {
    this.unsubscribe();
    this.el.remove();
    this.onClose();
  }
}

function download(name: string, bytes: Uint8Array): void {
  const url = URL.createObjectURL(new Blob([bytes as BlobPart], { type: 'text/x-tex' }));
  const a = h('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** A file chosen by the user: through the File System Access API when the browser has it. */
async function chooseFile(): Promise<{ file: File; handle: FileHandle | null } | null> {
  const picker = (window as unknown as { showOpenFilePicker?: OpenPicker }).showOpenFilePicker;
  if (picker) {
    try {
      const [handle] = await picker({ types: TEX_TYPES, multiple: false });
      return { file: await handle.getFile(), handle };
    } catch (e) {
      if ((e as Error).name === 'AbortError') return null;
      // refused (a file:// page, a policy): the file input below still works
    }
  }
  return new Promise((done) => {
    const input = h('input', {
      type: 'file',
      accept: '.tex,.ltx,text/x-tex',
      hidden: true,
      'aria-label': 'Document file',
    });
    input.addEventListener('change', () => {
      const file = input.files?.[0];
      input.remove();
      done(file ? { file, handle: null } : null);
    });
    input.addEventListener('cancel', () => {
      input.remove();
      done(null);
    });
    document.body.append(input);
    input.click();
  });
}

let open: PaperPanel | null = null;

/**
 * Opens a document's bytes (from `origin`) into a panel placed first in `side`, once the user
 * has answered about its raw code if it holds any; says why when it cannot, and leaves the
 * editor's figure untouched then.
 */
export async function openPaperBytes(
  ed: Editor,
  side: HTMLElement,
  ask: Ask,
  origin: Origin,
  name: string,
  bytes: Uint8Array,
  handle: FileHandle | null = null,
): Promise<boolean> {
  const paper = Paper.open(name, bytes);
  if (typeof paper === 'string') {
    ed.setMessage(paper);
    return false;
  }
  const { findRawCode } = await loadRawCode();
  const figures = paper.pictures.map((_, k) => paper.figure(k));
  const admitted = await admitDocument(figures, (found) => askAboutRawCode(found, origin));
  if (!admitted) {
    ed.setMessage(`${name} not opened: the figure is as it was`);
    return false;
  }
  admitted.figures.forEach((f, k) => paper.keep(k, f));
  open?.close();
  const panel = new PaperPanel(
    ed,
    paper,
    handle,
    ask,
    () => {
      if (open === panel) open = null;
    },
    (f) => findRawCode(f).length > 0,
  );
  open = panel;
  side.prepend(panel.el);
  if (admitted.dropped) ed.setMessage(`${ed.ui.message}${droppedNote(admitted.dropped)}`);
  return true;
}

/** Open a document chosen by the user. */
export async function openPaper(ed: Editor, side: HTMLElement, ask: Ask): Promise<void> {
  const chosen = await chooseFile();
  if (!chosen) return;
  const bytes = new Uint8Array(await chosen.file.arrayBuffer());
  await openPaperBytes(ed, side, ask, 'open', chosen.file.name, bytes, chosen.handle);
}
