/**
 * A whole document from someone else (opened, pasted or dropped) holding raw code: one question
 * for all its pictures before the Document panel opens (foreign.ts asks the same of one figure).
 * Only the Document panel's chunk imports it.
 */
import type { Figure } from '../figure/types.js';
import { loadRawCode } from './foreign.js';
import type { AskTrust } from './foreign.js';

/**
 * The pictures of a document to open, after the user has been asked once about the raw code of
 * all of them (each finding names its picture): the same figures for `anyway` or when there is
 * none, each picture that held some without those items for `without`, null for a cancel.
 */
export async function admitDocument(
  figures: readonly Figure[],
  ask: AskTrust,
): Promise<{ figures: readonly Figure[]; dropped: number } | null> {
  const { findRawCode, withoutRawCode } = await loadRawCode();
  const found = figures.flatMap((f, picture) => findRawCode(f).map((r) => ({ ...r, picture })));
  if (!found.length) return { figures, dropped: 0 };
  const choice = await ask(found);
  if (choice === 'cancel') return null;
  if (choice === 'anyway') return { figures, dropped: 0 };
  return { figures: figures.map(withoutRawCode), dropped: found.length };
}
