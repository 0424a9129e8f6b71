import type { Figure } from '../figure/types.js';
import type { ScreenPoint } from './coords.js';

/**
 * What the editor asks of the page it runs in: dialogs, the clipboard, downloads. The browser
 * page implements it with the DOM; tests use `headlessHost()`, which records the calls.
 */
export interface EditorHost {
  /**
   * Ask a yes/no question in the app's dialog (ui/ask.ts): New asks before discarding the
   * figure. Resolves true for `yes`.
   */
  confirm(message: string, yes: string): Promise<boolean>;
  /**
   * Put text on the clipboard; with `svg`, the same as SVG too where the clipboard takes it
   * (Chromium's async clipboard), else the text alone, silently. Resolves once the clipboard
   * holds it: true, or false when the browser refused every way of writing it.
   */
  copyText(text: string, svg?: string | null): Promise<boolean>;
  /** Paste from the clipboard as Ctrl+V does (the page reads it; see paste.ts). */
  paste?(): void;
  download(filename: string, text: string, mime: string): void;
  /** Open the import dialog. */
  openImport(): void;
  /** Open a whole TeX document to edit its pictures in place (ui/paper-panel.ts). */
  openDocument(): void;
  /** Put the share link in the address bar and on the clipboard. */
  share(): void;
  showHelp(): void;
  /** Focus the text of label item `item` for editing. */
  editLabel(item: number): void;
  /** Open the list of recent figures (the local history). */
  openHistory(): void;
  /** The whole figure is about to be replaced (New, Import, an example): the page keeps `previous`. */
  replacing?(previous: Figure): void;
  /**
   * The context menu: at a point of the canvas that was right-clicked, or (null) from the keys
   * (context-menu.ts says what it holds and what a right-click selects; ui/context-menu.ts draws it).
   */
  contextMenu?(at: ScreenPoint | null): void;
}

/**
 * A host for tests: answers `confirm` with `answer` (a resolved promise) and records every call;
 * its clipboard takes every copy until `refuseCopy` is set (a browser without the permission).
 */
export function headlessHost(answer = true): EditorHost & {
  refuseCopy: boolean;
  calls: string[];
  copied: string[];
  copiedSvg: (string | null)[];
  downloads: { filename: string; text: string; mime: string }[];
  menus: (ScreenPoint | null)[];
} {
  const calls: string[] = [];
  const copied: string[] = [];
  const copiedSvg: (string | null)[] = [];
  const downloads: { filename: string; text: string; mime: string }[] = [];
  const menus: (ScreenPoint | null)[] = [];
  return {
    refuseCopy: false,
    calls,
    copied,
    copiedSvg,
    downloads,
    menus,
    contextMenu: (at) => {
      calls.push('contextMenu');
      menus.push(at);
    },
    confirm: (m) => {
      calls.push(`confirm:${m}`);
      return Promise.resolve(answer);
    },
    copyText(t, svg) {
      calls.push('copy');
      if (this.refuseCopy) return Promise.resolve(false);
      copied.push(t);
      copiedSvg.push(svg ?? null);
      return Promise.resolve(true);
    },
    paste: () => {
      calls.push('paste');
    },
    download: (filename, text, mime) => {
      calls.push(`download:${filename}`);
      downloads.push({ filename, text, mime });
    },
    openImport: () => {
      calls.push('import');
    },
    openDocument: () => {
      calls.push('openDocument');
    },
    share: () => {
      calls.push('share');
    },
    showHelp: () => {
      calls.push('help');
    },
    editLabel: (i) => {
      calls.push(`editLabel:${i}`);
    },
    openHistory: () => {
      calls.push('history');
    },
  };
}
