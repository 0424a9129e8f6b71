/**
 * A whole TeX document open in the editor: its pictures (each with its line and its figure),
 * the ones edited so far, and the document written back with only those pictures replaced
 * (`replacePictures`), in the file's own encoding. Headless: the page's panel (ui/paper-panel.ts)
 * and the tests drive it alike.
 */
import type { Figure } from '../figure/types.js';
// from the modules, not tex/index.js: that is the page's lazy reader chunk, and a static import
// of it from this chunk makes the bundler split the first download's shared modules apart
import { decodeTex, encodeTex } from '../tex/encoding.js';
import type { Encoding } from '../tex/encoding.js';
import { readPictures, replacePictures } from '../tex/replace-pictures.js';
import type { DocumentPicture } from '../tex/replace-pictures.js';

/** The largest document opened (a paper is far smaller; a stranger's file may not be). */
export const MAX_PAPER_BYTES = 16 * 1024 * 1024;

/** An open document. */
export class Paper {
  private text: string;
  pictures: DocumentPicture[];
  /** The figure each picture had when opened or last saved (an edit is a different figure). */
  private saved: Figure[];
  private edits = new Map<number, Figure>();

  private constructor(
    readonly name: string,
    text: string,
    readonly encoding: Encoding,
  ) {
    this.text = text;
    this.pictures = readPictures(text);
    this.saved = this.pictures.map((p) => p.figure);
  }

  /** Opens a document's bytes; a string says why it cannot be (too large, no picture). */
  static open(name: string, bytes: Uint8Array): Paper | string {
    if (bytes.length > MAX_PAPER_BYTES)
      return `${name} is ${(bytes.length / 1048576).toFixed(1)} MB: documents up to ${MAX_PAPER_BYTES / 1048576} MB open`;
    const { text, encoding } = decodeTex(bytes);
    const p = new Paper(name, text, encoding);
    if (!p.pictures.length) return `${name} has no \\PSpicture`;
    return p;
  }

  /** The figure to edit for picture `k`: its edit so far, or the one read. */
  figure(k: number): Figure {
    return this.edits.get(k) ?? this.saved[k];
  }

  /** Note the editor's figure for picture `k` (an unchanged one is no edit). */
  keep(k: number, figure: Figure): void {
    if (figure === this.saved[k]) this.edits.delete(k);
    else this.edits.set(k, figure);
  }

  isEdited(k: number): boolean {
    return this.edits.has(k);
  }

  get editedCount(): number {
    return this.edits.size;
  }

  /**
   * What saving changes besides the drawing, one line per edited picture: one drawn through the
   * document's macros is written expanded (plain PSpicture TeX with their values, without them),
   * and what the reader ignored in a picture (an unknown command) is left out.
   */
  warnings(): string[] {
    const out: string[] = [];
    for (const k of [...this.edits.keys()].sort((a, b) => a - b)) {
      const p = this.pictures[k];
      const where = `Picture ${k + 1} (line ${p.line})`;
      if (p.through.length)
        out.push(`${where}: drawn through ${p.through.map((x) => '\\' + x).join(', ')}; saved expanded, without them`);
      else if (p.diagnostics.length) {
        const d = p.diagnostics[0];
        const more = p.diagnostics.length > 1 ? ` (and ${p.diagnostics.length - 1} more)` : '';
        out.push(`${where}: line ${d.line}: ${d.message}${more}`);
      }
    }
    return out;
  }

  /**
   * The document with the edited pictures replaced, as bytes in its encoding; afterwards the
   * saved document is the one open. A string says why it cannot be written.
   */
  save(): { bytes: Uint8Array; changed: number[] } | string {
    const edits = [...this.edits].map(([picture, figure]) => ({ picture, figure }));
    let r: { text: string; changed: number[] };
    try {
      r = replacePictures(this.text, edits);
    } catch (e) {
      return (e as Error).message;
    }
    let bytes: Uint8Array;
    try {
      bytes = encodeTex(r.text, this.encoding);
    } catch {
      return `${this.name} is Latin-1, and a label holds a character Latin-1 cannot: not saved`;
    }
    const kept = new Map(this.edits);
    this.text = r.text;
    this.pictures = readPictures(r.text);
    // the saved figures are the ones edited: the editor goes on editing them, unchanged
    this.saved = this.pictures.map((p, k) => kept.get(k) ?? this.saved[k] ?? p.figure);
    this.edits.clear();
    return { bytes, changed: r.changed };
  }

  /** The document's text now (as last saved). */
  get source(): string {
    return this.text;
  }
}
