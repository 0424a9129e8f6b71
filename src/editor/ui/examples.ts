/**
 * The examples menu: the built-in sine curve and the manual's other figures as TeX, loaded
 * through the importer (so they are exactly what a user could paste). The TeX files are assets
 * of the site, fetched when chosen (not carried in the bundle).
 */
import type { Editor } from '../editor.js';
import { loadReader } from '../io.js';
import { h } from './dom.js';
import circles from '../../../public/examples/circles.tex?url';
import cosine from '../../../public/examples/cosine-directed.tex?url';
import square from '../../../public/examples/square.tex?url';
import trick from '../../../public/examples/dirty-trick.tex?url';

const EXAMPLES: [string, string | null][] = [
  ['Sine curve (natural spline)', null],
  ['Closed splines on circles', circles],
  ['Cosine, natural and directed', cosine],
  ['Square with a label', square],
  ['The dirty trick (shaded region)', trick],
];

/** The Examples select of the toolbar. */
export function examplesMenu(ed: Editor): HTMLElement {
  const sel = h(
    'select',
    { class: 'examples', 'aria-label': 'Examples', title: 'Open an example' },
    h('option', { value: '' }, 'Examples\u2026'),
    ...EXAMPLES.map(([name], i) => h('option', { value: i }, name)),
  );
  sel.addEventListener('change', async () => {
    const ex = EXAMPLES[Number(sel.value)];
    sel.value = '';
    if (!ex) return;
    let tex: string | null = null;
    try {
      if (ex[1]) {
        const r = await fetch(ex[1]);
        if (!r.ok) throw new Error(`HTTP ${r.status}`);
        tex = await r.text();
        await loadReader();
      }
    } catch (e) {
      ed.setMessage(`Could not load the example (${(e as Error).message})`);
      return;
    }
    ed.dispatch('example', { name: ex[0], tex });
  });
  return sel;
}
