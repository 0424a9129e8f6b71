/**
 * Share links in the page: the link button puts the figure's link in the address bar and on the
 * clipboard; a link opened (at start-up, or pasted into the address bar of a tab that shows the
 * editor, where only the `#` changes) is read with progress and a Cancel button, checked for raw
 * code, and shown as a shared figure (see work-keeper.ts) with "Back to my figure". While it is
 * read, and if it cannot be opened, the figure on show stays as it is.
 */
import type { Figure } from '../../figure/types.js';
import { figuresEqual } from '../../figure/equal.js';
import type { Editor } from '../editor.js';
import type { WorkKeeper } from '../work-keeper.js';
import { decodeShare, encodeShare } from '../persist.js';
import { admit, droppedNote } from '../foreign.js';
import { askAboutRawCode } from './lazy-dialogs.js';
import type { Banner } from './banner.js';
import { formatBytes } from '../../figure/limits.js';

const SHARE_HASH = /^#?[zj]=/;

export class SharedLinks {
  /** The figure the link in the address bar stands for; once the figure differs, the link goes. */
  private hashFigure: Figure | null = null;
  /** The reading in progress, to cancel. */
  private reading: AbortController | null = null;

  constructor(
    private ed: Editor,
    private keeper: WorkKeeper,
    private banner: Banner,
  ) {
    keeper.onChange = () => this.sync();
    addEventListener('hashchange', () => void this.open(location.hash));
  }

  /** The figure's share link into the address bar and onto the clipboard. */
  async share(): Promise<void> {
    const hash = await encodeShare((this.hashFigure = this.ed.figure));
    history.replaceState(null, '', `${location.pathname}${location.search}${hash}`);
    try {
      await navigator.clipboard.writeText(location.href);
      this.ed.setMessage('Share link copied (and in the address bar)');
    } catch {
      this.ed.setMessage('Share link in the address bar');
    }
  }

  /** Opens the share link of `hash`; an empty hash while a shared figure is on show goes back to the user's. */
  async open(hash: string): Promise<void> {
    if (!SHARE_HASH.test(hash)) {
      if (!hash && this.keeper.showingShared) this.keeper.back();
      return;
    }
    this.reading?.abort();
    const reading = new AbortController();
    this.reading = reading;
    const cancel = () => reading.abort(new DOMException('cancelled', 'AbortError'));
    let shown = false; // the banner shows progress once the reading takes a while
    try {
      const figure = await decodeShare(hash, {
        signal: reading.signal,
        onProgress: (f, read) => {
          const text = `Opening the shared figure\u2026 ${formatBytes(read)} read`;
          if (shown) this.banner.progress(f, text);
          else this.banner.show(text, [{ label: 'Cancel', run: cancel }], f);
          shown = true;
        },
      });
      if (!figure || this.reading !== reading) return;
      this.reading = null;
      this.banner.hide();
      if (figuresEqual(figure, this.ed.figure)) {
        // the user's own link (Share, then a reload): nothing to open
        this.hashFigure = this.ed.figure;
        return;
      }
      const ok = await admit(figure, (found) => askAboutRawCode(found, 'link'));
      if (!ok) {
        this.ed.setMessage('The shared figure was not opened; your figure is as it was');
        return;
      }
      this.keeper.openShared(ok.figure);
      this.hashFigure = this.ed.figure;
      this.ed.setMessage(`Opened the shared figure${droppedNote(ok.dropped)}`);
    } catch (e) {
      if (this.reading !== reading && this.reading !== null) return; // a newer link took over
      const cancelled = e instanceof DOMException && e.name === 'AbortError';
      this.ed.setMessage(
        cancelled
          ? 'Opening the shared figure was cancelled; your figure is as it was'
          : `The shared figure could not be opened: ${(e as Error).message}. Your figure is as it was.`,
      );
    } finally {
      if (this.reading === reading) this.reading = null;
      this.sync();
    }
  }

  /** After each change of the document: a link that no longer stands for the figure leaves the address bar. */
  docChanged(): void {
    if (this.hashFigure && this.hashFigure !== this.ed.figure) {
      this.hashFigure = null;
      if (SHARE_HASH.test(location.hash)) history.replaceState(null, '', location.pathname + location.search);
    }
  }

  /** The banner: progress while a link is read, else "a shared figure" with Back while one is on show. */
  private sync(): void {
    if (this.reading) return;
    if (!this.keeper.showingShared) return this.banner.hide();
    const back = this.keeper.canGoBack;
    this.banner.show(
      back
        ? 'A shared figure. Your own figure is kept; this one is saved only once you edit it.'
        : 'A shared figure: it is saved once you edit it.',
      back ? [{ label: 'Back to my figure', primary: true, run: () => this.keeper.back() }] : [],
    );
  }
}
