/**
 * The app's own question dialog, instead of the browser's `confirm()`: a title, what is at
 * stake, and a row of choices; resolves with the choice (Escape, the close button or a click
 * outside give `cancel`). A plain `<dialog>` with buttons, so it works inlined from a single
 * file too. Every question the editor asks goes through it (New, an example, saving a document
 * that loses macros, a pasted picture: insert or replace).
 */
import { dialog } from './dialogs.js';
import { h } from './dom.js';

/** One button of the question. */
export interface Choice<T> {
  value: T;
  label: string;
  /** The default (focused, styled as the main action); the first choice when none is. */
  primary?: boolean;
}

/** What to ask. */
export interface Question<T> {
  title: string;
  /** A paragraph of text, or elements (a list of what is lost). */
  body: string | HTMLElement[];
  choices: readonly Choice<T>[];
  /** What closing the dialog without a choice means. */
  cancel: T;
}

/** Asks and resolves with the answer; the dialog is removed afterwards. */
export function ask<T>(q: Question<T>): Promise<T> {
  return new Promise((resolve) => {
    let answer = q.cancel;
    const primary = q.choices.find((c) => c.primary) ?? q.choices[0];
    const buttons = q.choices.map((c) =>
      h(
        'button',
        {
          type: 'button',
          class: c === primary ? 'btn primary' : 'btn',
          onclick: () => {
            answer = c.value;
            d.close();
          },
        },
        c.label,
      ),
    );
    const body = typeof q.body === 'string' ? [h('p', { class: 'hint ask-text' }, q.body)] : q.body;
    const d = dialog(q.title, ...body, h('div', { class: 'dialog-row' }, ...buttons));
    d.classList.add('ask-dialog');
    d.setAttribute('role', 'alertdialog');
    d.addEventListener('close', () => {
      d.remove();
      resolve(answer);
    });
    d.showModal();
    buttons[q.choices.indexOf(primary)]?.focus();
  });
}

/** A yes/no question: resolves true for `yes`. */
export function askYesNo(title: string, body: string, yes: string, no = 'Cancel'): Promise<boolean> {
  return ask({
    title,
    body,
    choices: [
      { value: true, label: yes, primary: true },
      { value: false, label: no },
    ],
    cancel: false,
  });
}
