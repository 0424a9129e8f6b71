/**
 * The page's dialogs, each loaded when first opened: a first paint needs none of them, so they
 * stay out of the first download (dialogs.ts, ask.ts and trust-dialog.ts are chunks of their own).
 */
import type { FoundRawCode, Origin, TrustChoice } from '../foreign.js';

/** The Import and help dialogs' module. */
export const dialogs = () => import('./dialogs.js');

/** The app's yes/no question (instead of the browser's `confirm()`). */
export const askLater = (title: string, message: string, yes: string): Promise<boolean> =>
  import('./ask.js').then((m) => m.askYesNo(title, message, yes));

/** The question before a figure from someone else that holds raw code is opened. */
export const askAboutRawCode = (found: FoundRawCode[], origin: Origin): Promise<TrustChoice> =>
  import('./trust-dialog.js').then((m) => m.askAboutRawCode(found, origin));
