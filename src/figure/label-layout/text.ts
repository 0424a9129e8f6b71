/**
 * Text mode: the horizontal lists of a label, as TeX builds them in restricted horizontal
 * mode. Font and size commands (local to groups), the text faces' ligatures and kerns,
 * interword glue with the space factor after a sentence, accents, glue and kerns, `\raise`,
 * `\llap`, phantoms, leaders, `\strut`, and math between `$`s; the boxes themselves (`\hbox
 * to`, `\vbox`, `\vtop`, rules, `\fbox`) are in text-boxes.ts.
 */
import { glue, hpack, kern, phantom, rule, shifted, type Node } from './boxes.js';
import { mathToBox } from './math-layout.js';
import type { FaceId } from './metrics.js';
import type { Setter, TextState } from './setter.js';
import { baselineSkip, emOf, interwordGlue, SIZE_COMMANDS } from './sizes.js';
import { LIGATURES, TEXT_ACCENTS, TEXT_SYMBOLS } from './symbols.js';
import { accent, box, boxArgument, FACES, framed, ruleSpec } from './text-boxes.js';
import { Tokens, tokensOf, type Token } from './tokens.js';

/** `\textbf{...}` and friends: the face of the argument. */
const TEXT_FACE_COMMANDS: Record<string, FaceId | 'em'> = {
  textrm: 'rm',
  textup: 'rm',
  textnormal: 'rm',
  textmd: 'rm',
  textsf: 'sf',
  textit: 'it',
  textsl: 'sl',
  textbf: 'bf',
  texttt: 'tt',
  textsc: 'sc',
  emph: 'em',
};

/** Macros of the logos, written in the label language itself (plain TeX's and LaTeX's definitions). */
const MACROS: Record<string, string> = {
  TeX: 'T\\kern-.1667em\\lower.5ex\\hbox{E}\\kern-.125em X',
  LaTeX:
    'L\\kern-.36em\\raise.21em\\hbox{\\scriptsize A}\\kern-.15em T\\kern-.1667em\\lower.5ex\\hbox{E}\\kern-.125em X',
  ldots: '.\\kern.1667em.\\kern.1667em.',
  dots: '.\\kern.1667em.\\kern.1667em.',
  textellipsis: '.\\kern.1667em.\\kern.1667em.',
};

/** Commands with nothing to set in a label. */
const IGNORED = new Set([
  'relax',
  'noindent',
  'indent',
  'ignorespaces',
  'par',
  'leavevmode',
  'unskip',
  'nobreak',
  'break',
  'allowbreak',
  'protect',
  'displaystyle',
  'textstyle',
  'scriptstyle',
  'scriptscriptstyle',
  'centering',
  'raggedright',
  'raggedleft',
  '\\',
  'newline',
  'linebreak',
  'nolinebreak',
  'penalty',
  'hfuzz',
]);

/** `st` with `face` switched on (`em`: italic, or roman inside italic). */
function withFace(st: TextState, face: FaceId | 'em'): TextState {
  return { ...st, face: face === 'em' ? (st.face === 'it' || st.face === 'sl' ? 'rm' : 'it') : face };
}

/** The horizontal list of `tokens` in state `st` (a copy: the caller's state is not changed). */
export function textList(s: Setter, tokens: Token[], st0: TextState): Node[] {
  const out: Node[] = [];
  textInto(s, tokens, st0, out);
  return out;
}

/**
 * The nodes of `tokens` added to `out`: a group of its own (its state is a copy of `st0`; the
 * nodes already in `out` are outside it, so no kern or space factor reaches across).
 */
function textInto(s: Setter, tokens: Token[], st0: TextState, out: Node[]): void {
  const start = out.length;
  const st = { ...st0 };
  const ts = new Tokens(tokens);
  let sf = 1000; // TeX's space factor of the last character
  while (!ts.done) {
    const t = ts.next()!;
    switch (t.k) {
      case 'space':
      case 'active': {
        out.push(interwordGlue(st.face, st.size, t.k === 'active' ? 1000 : sf));
        break;
      }
      case 'begin':
        textInto(s, ts.group(), st, out);
        break;
      case 'end':
        break;
      case 'math': {
        let display = false;
        if (ts.peek()?.k === 'math') {
          ts.next();
          display = true;
        }
        const body: Token[] = [];
        while (!ts.done && ts.peek()!.k !== 'math') body.push(ts.next()!);
        if (ts.done) s.warn('a $ is missing at the end: math mode closed there');
        ts.next();
        if (display) ts.next();
        out.push(mathToBox(s, body, st, display));
        sf = 1000;
        break;
      }
      case 'sup':
      case 'sub':
        s.warn(`${t.k === 'sup' ? '^' : '_'} outside math: write $x^2$ (set as text)`);
        break;
      case 'tab':
        s.warn('& outside a table: ignored');
        break;
      case 'char':
        sf = textChar(s, t.c, ts, st, out, start);
        break;
      case 'cs':
        if (textCommand(s, t.name, ts, st, out, start)) sf = 1000;
        break;
    }
  }
}

/** The ligatures by their first character. */
const LIGATURES_BY_FIRST = new Map<string, (readonly [string, string])[]>();
for (const l of LIGATURES) {
  const list = LIGATURES_BY_FIRST.get(l[0][0]);
  if (list) list.push(l);
  else LIGATURES_BY_FIRST.set(l[0][0], [l]);
}

/** Whether `ch` is a capital A-Z (after which a period does not end a sentence). */
function isCapital(ch: string): boolean {
  const c = ch.charCodeAt(0);
  return ch.length === 1 && c >= 65 && c <= 90;
}

/** One text character (with the ligatures that start with it); returns the new space factor. `out[start]` on is its group's list. */
function textChar(s: Setter, c: string, ts: Tokens, st: TextState, out: Node[], start: number): number {
  let ch = c;
  const ligatures = st.face !== 'tt' ? LIGATURES_BY_FIRST.get(c) : undefined;
  if (ligatures) {
    for (let j = 0; j < ligatures.length; j++) {
      const seq = ligatures[j][0];
      let ok = true;
      for (let k = 1; k < seq.length; k++) {
        const u = ts.list[ts.i + k - 1];
        if (!(u?.k === 'char' && u.c === seq[k])) ok = false;
      }
      if (ok) {
        ch = ligatures[j][1];
        ts.i += seq.length - 1;
        break;
      }
    }
  }
  // TeX's kern between two characters of one font (AV, To, 1.)
  const prev = out.length > start ? out[out.length - 1] : undefined;
  if (prev?.t === 'char' && prev.face === st.face && prev.size === st.size && !prev.unknown) {
    const k = s.metrics.kern?.(st.face, prev.ch, ch) ?? 0;
    if (k !== 0) out.push(kern(k * st.size));
  }
  out.push(s.char(st.face, ch, st.size));
  if (ch === '.' || ch === '?' || ch === '!') {
    return prev?.t === 'char' && isCapital(prev.ch) ? 1000 : 3000;
  }
  if (ch === ',') return 1250;
  if (ch === ';') return 1500;
  if (ch === ':') return 2000;
  return isCapital(ch) ? 999 : 1000;
}

/** One command in text mode; returns whether it set something (resets the space factor). `out[start]` on is its group's list. */
function textCommand(s: Setter, name: string, ts: Tokens, st: TextState, out: Node[], start: number): boolean {
  if (name in FACES) {
    st.face = FACES[name];
    return false;
  }
  if (name === 'em') {
    Object.assign(st, withFace(st, 'em'));
    return false;
  }
  if (name in SIZE_COMMANDS) {
    st.size = SIZE_COMMANDS[name][0];
    return false;
  }
  if (name in TEXT_FACE_COMMANDS) {
    textInto(s, ts.arg(), withFace(st, TEXT_FACE_COMMANDS[name]), out);
    return true;
  }
  if (name in MACROS) {
    textInto(s, tokensOf(MACROS[name]), st, out);
    return true;
  }
  if (name in TEXT_SYMBOLS) {
    const ch = TEXT_SYMBOLS[name];
    out.push(s.char(ch === '{' || ch === '}' ? 'math' : st.face, ch, st.size));
    return true;
  }
  if (name in TEXT_ACCENTS) {
    accent(s, TEXT_ACCENTS[name], ts, st, out);
    return true;
  }
  if (IGNORED.has(name)) {
    if (name === 'penalty') ts.number();
    return false;
  }
  switch (name) {
    case 'hbox':
    case 'mbox':
    case 'vbox':
    case 'vtop':
    case 'text':
      out.push(box(s, name === 'text' ? 'mbox' : name, ts, st));
      return true;
    case 'raise':
    case 'lower': {
      const d = s.dimen(ts, st, `\\${name}`);
      const b = boxArgument(s, ts, st);
      if (!b) s.warn(`\\${name} needs a box (\\hbox{...})`);
      else out.push(shifted(b, name === 'raise' ? -d : d));
      return true;
    }
    case 'llap':
    case 'rlap': {
      const b = hpack(textList(s, ts.arg(), st));
      out.push(name === 'llap' ? kern(-b.width) : kern(0), b, name === 'rlap' ? kern(-b.width) : kern(0));
      return true;
    }
    case 'phantom':
    case 'hphantom':
    case 'vphantom':
    case 'smash': {
      const b = hpack(textList(s, ts.arg(), st));
      out.push(phantom(b, name));
      return true;
    }
    case 'strut':
      out.push(rule(0, 0.7 * baselineSkip(st.size), 0.3 * baselineSkip(st.size)));
      return true;
    case 'hskip':
      out.push(s.glue(ts, st, '\\hskip'));
      return true;
    case 'kern':
      out.push(kern(s.dimen(ts, st, '\\kern')));
      return true;
    case 'hfil':
      out.push(glue(0, 1, 1));
      return true;
    case 'hfill':
      out.push(glue(0, 1, 2));
      return true;
    case 'hss':
      out.push(glue(0, 1, 1, 1, 1));
      return true;
    case 'hfilneg':
      out.push(glue(0, -1, 1));
      return true;
    case 'quad':
      out.push(glue(emOf(st.face, st.size)));
      return true;
    case 'qquad':
      out.push(glue(2 * emOf(st.face, st.size)));
      return true;
    case 'enspace':
    case 'enskip':
      out.push(kern(emOf(st.face, st.size) / 2));
      return true;
    case 'thinspace':
    case ',':
      out.push(kern(emOf(st.face, st.size) / 6));
      return true;
    case 'negthinspace':
    case '!':
      out.push(kern(-emOf(st.face, st.size) / 6));
      return true;
    case ':':
    case '>':
      out.push(kern((4 * emOf(st.face, st.size)) / 18));
      return true;
    case ';':
      out.push(kern((5 * emOf(st.face, st.size)) / 18));
      return true;
    case ' ': {
      out.push(interwordGlue(st.face, st.size));
      return true;
    }
    case '/': {
      const last = out.length > start ? out[out.length - 1] : undefined;
      if (last?.t === 'char') out.push(kern(last.italic));
      return true;
    }
    case '-':
      return false; // a discretionary hyphen: nothing in a box that is never broken
    case 'hrulefill': {
      const g = glue(0, 1, 2);
      g.leader = { height: 0.4, depth: 0 };
      out.push(g);
      return true;
    }
    case 'dotfill':
      out.push(glue(0, 1, 2));
      return true;
    case 'vrule':
    case 'hrule':
      out.push(ruleSpec(s, ts, st, name === 'vrule' ? [0.4, 0, 0] : [0, 0.4, 0]));
      return true;
    case 'rule': {
      const raise = ts.optional();
      const w = s.dimen(new Tokens(ts.arg()), st, '\\rule');
      const h = s.dimen(new Tokens(ts.arg()), st, '\\rule');
      const r = raise ? s.dimen(new Tokens(raise), st, '\\rule') : 0;
      out.push(rule(w, h + r, -r));
      return true;
    }
    case 'null':
      out.push(hpack([]));
      return true;
    case 'ensuremath':
      out.push(mathToBox(s, ts.arg(), st, false));
      return true;
    case 'fbox': {
      const b = hpack(textList(s, ts.arg(), st));
      out.push(framed(b, 3));
      return true;
    }
  }
  out.push(...s.unknown(name, st.size));
  return true;
}
