import type { Figure } from '../figure/types.js';
import type { ScreenPoint } from './coords.js';
import type { Menu } from './context-menu.js';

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
  copyText(text: string): void;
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
  /** Open the context menu at a point of the canvas (ui/context-menu.ts draws it). */
  openMenu?(menu: Menu, at: ScreenPoint): void;
}

/** A host for tests: answers `confirm` with `answer` (a resolved promise) and records every call. */
export function headlessHost(answer = true): EditorHost & {
  calls: string[];
  copied: string[];
  downloads: { filename: string; text: string; mime: string }[];
  menus: { menu: Menu; at: ScreenPoint }[];
} {
  const calls: string[] = [];
  const copied: string[] = [];
  const downloads: { filename: string; text: string; mime: string }[] = [];
  const menus: { menu: Menu; at: ScreenPoint }[] = [];
  return {
    calls,
    copied,
    downloads,
    menus,
    openMenu: (menu, at) => {
      calls.push(`menu:${menu.title}`);
      menus.push({ menu, at });
    },
    confirm: (m) => {
      calls.push(`confirm:${m}`);
      return Promise.resolve(answer);
    },
    copyText: (t) => {
      calls.push('copy');
      copied.push(t);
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
