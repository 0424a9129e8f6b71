/**
 * The internal quantities a document reads (The TeXbook, ch. 24, "internal quantities"): its
 * registers, `\\count`/`\\dimen`/`\\skip` n, the package's `\\PSunit`, `\\PSlinewidth` and
 * `\\PSmarkradius`, and the layout parameters a document reads without setting them
 * (`\\hsize`, `\\textwidth`, ...), with the value assumed; TeX's `<number>`, which may be one
 * of them; and `\\the`.
 */
import type { Dimen } from '../figure/types.js';
import { dimenToSp } from '../figure/dimen.js';
import type { Expander } from './expander.js';
import type { Pos } from './reader-state.js';
import { integerConstant, negativeSigns, signs, spToPt } from './numbers.js';
import { isCs } from './tokens.js';

/** An internal quantity: the value of a register or parameter. */
export type Internal =
  | { type: 'count'; value: number }
  | { type: 'dimen'; value: Dimen; sp: number; name: string }
  /** A register set, outside a picture, from something the reader could not evaluate. */
  | { type: 'unknown'; name: string; why: string };

/** What to say when a picture needs the value of a register the reader does not know. */
export function unknownValue(iv: Internal & { type: 'unknown' }): string {
  return `\\${iv.name} holds a value the reader does not know: ${iv.why}`;
}

/** Values of the layout parameters a document reads without setting them: plain TeX's, LaTeX's article. */
const ASSUMED: Readonly<Record<string, { plain: Dimen; latex: Dimen }>> = {
  hsize: { plain: { value: 6.5, unit: 'in' }, latex: { value: 345, unit: 'pt' } },
  vsize: { plain: { value: 8.9, unit: 'in' }, latex: { value: 550, unit: 'pt' } },
  textwidth: { plain: { value: 6.5, unit: 'in' }, latex: { value: 345, unit: 'pt' } },
  textheight: { plain: { value: 8.9, unit: 'in' }, latex: { value: 550, unit: 'pt' } },
  linewidth: { plain: { value: 6.5, unit: 'in' }, latex: { value: 345, unit: 'pt' } },
  columnwidth: { plain: { value: 6.5, unit: 'in' }, latex: { value: 345, unit: 'pt' } },
};

/** The layout parameters above. */
export const LAYOUT_PARAMETERS: readonly string[] = Object.keys(ASSUMED);

/** Whether `name` is one of the layout parameters above. */
export function isLayoutParameter(name: string): boolean {
  return Object.prototype.hasOwnProperty.call(ASSUMED, name);
}

/**
 * The value of the internal quantity `t` (a control sequence), or null if it is none: the
 * document's registers, `\count`/`\dimen`/`\skip` n, `\PSunit` and the other package
 * registers, the layout parameters (assumed values, said once each).
 */
export function internal(ex: Expander, t: number, at: Pos): Internal | null {
  if (!isCs(t)) return null;
  const m = ex.meaning(t);
  const name = ex.name(t);
  if (m) {
    if (m.kind !== 'register') return null;
    ex.noteThrough(m.name);
    return registerValue(ex, m.type, m.key, m.name);
  }
  switch (name) {
    case 'count':
    case 'dimen':
    case 'skip': {
      const n = scanInt(ex, at);
      ex.noteThrough(`${name}${n}`);
      return registerValue(ex, name, `${name}${n}`, `${name}${n}`);
    }
  }
  const ps = ex.psDimen(name);
  if (ps) return { type: 'dimen', value: ps, sp: toSp(ps, ex), name };
  if (isLayoutParameter(name)) {
    ex.noteThrough(name);
    const set = ex.scope.value('param:' + name) as Internal | undefined;
    if (set) return set;
    const d = ex.latex ? ASSUMED[name].latex : ASSUMED[name].plain;
    if (!ex.assumed.has(name)) {
      ex.assumed.add(name);
      ex.report.warn(
        `\\${name} is read as ${d.value}${d.unit}, ${ex.latex ? "LaTeX's article class" : "plain TeX's"} value: the document does not set it here, and its real value depends on the layout`,
        at,
      );
    }
    return { type: 'dimen', value: d, sp: dimenToSp(d), name };
  }
  return null;
}

function registerValue(ex: Expander, type: string, key: string, name: string): Internal {
  const v = ex.scope.value('reg:' + key) as Internal | undefined;
  if (v) return v;
  return type === 'count'
    ? { type: 'count', value: 0 }
    : { type: 'dimen', value: { value: 0, unit: 'pt' }, sp: 0, name };
}

/** The last dimension `toSp` converted, and its value: the state's `\PSunit` is read again and again. */
let lastDimen: Dimen | null = null;

let lastSp = 0;

function toSp(d: Dimen, ex: Expander): number {
  if (d === lastDimen) return lastSp;
  let sp: number;
  try {
    sp = dimenToSp(d, ex.psDimen('PSunit') ?? undefined);
  } catch {
    sp = 0;
  }
  // the state's dimensions are replaced, never changed, so the same object has the same value
  if (d.unit !== 'PSunit') {
    lastDimen = d;
    lastSp = sp;
  }
  return sp;
}

/** TeX's `<number>`: an integer, 0 with an error when there is none. */
export function scanInt(ex: Expander, at: Pos): number {
  const t = signs(ex);
  const negative = negativeSigns;
  const pos = ex.pos();
  let v: number | null = null;
  const iv = isCs(t) ? internal(ex, t, pos) : null;
  if (iv?.type === 'unknown') {
    ex.fault(unknownValue(iv), at);
    return 0;
  }
  if (iv) v = iv.type === 'count' ? iv.value : iv.sp;
  else if (!isCs(t)) v = integerConstant(ex, t);
  if (v === null) {
    ex.back(t);
    ex.fault(isCs(t) ? `expected a number, got \\${ex.name(t)}` : 'expected a number', at);
    return 0;
  }
  return negative ? -v : v;
}

/** The text `\the` makes of the quantity after it (a count's digits, a dimension in pt). */
export function theText(ex: Expander, at: Pos): string {
  const t = ex.input.next();
  const iv = internal(ex, t, ex.pos());
  if (!iv || iv.type === 'unknown') {
    // as TeX: the token is used up, and the value is 0
    ex.fault(
      iv
        ? `\\the: ${unknownValue(iv)}`
        : `\\the: expected a register or a dimension parameter${isCs(t) ? `, got \\${ex.name(t)}` : ''}`,
      at,
    );
    return '0';
  }
  if (iv.type === 'count') return String(iv.value);
  return `${formatPt(spToPt(iv.sp))}pt`;
}

/** A value in pt as TeX prints it: at least one decimal (`3.0`, `28.45274`). */
function formatPt(v: number): string {
  const s = String(v);
  return s.includes('.') ? s : s + '.0';
}
