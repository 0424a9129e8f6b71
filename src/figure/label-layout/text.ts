/**
 * Text mode: the horizontal lists of a label, as TeX builds them in restricted horizontal
 * mode. Font and size commands (local to groups), the text faces' ligatures and interword
 * glue with the space factor after a sentence, accents, glue and kerns, boxes (`\hbox to`,
 * `\vbox`, `\vtop`, `\raise`, `\llap`), rules and leaders, `\strut`, and math between `$`s.
 */
import { hpack, kern, phantom, rule, shifted, stackLines, vpack, glue, type BoxNode, type Node } from './boxes.js';
import { mathToBox } from './math-layout.js';
import type { FaceId } from './metrics.js';
import type { Setter, TextState } from './setter.js';
import { baselineSkip, emOf, exEm, SIZE_COMMANDS, spaceOf } from './sizes.js';
import { LIGATURES, TEXT_ACCENTS, TEXT_SYMBOLS } from './symbols.js';
import { Tokens, tokensOf, type Token } from './tokens.js';

/** Font switches: the face each selects (`\em` toggles between italic and roman). */
const FACES: Record<string, FaceId> = {
  rm: 'rm',
  it: 'it',
  bf: 'bf',
  sl: 'sl',
  tt: 'tt',
  sc: 'sc',
  sf: 'sf',
  normalfont: 'rm',
  rmfamily: 'rm',
  upshape: 'rm',
  mdseries: 'rm',
  itshape: 'it',
  slshape: 'sl',
  bfseries: 'bf',
  ttfamily: 'tt',
  scshape: 'sc',
  sffamily: 'sf',
};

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
        const sp = spaceOf(st.face, st.size);
        const f = t.k === 'active' ? 1000 : sf;
        out.push(glue(sp.space + (f >= 2000 ? sp.extra : 0), (sp.stretch * f) / 1000, 0, (sp.shrink * 1000) / f, 0));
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
    for (const [seq, lig] of ligatures) {
      let ok = true;
      for (let k = 1; k < seq.length; k++) {
        const u = ts.list[ts.i + k - 1];
        if (!(u?.k === 'char' && u.c === seq[k])) ok = false;
      }
      if (ok) {
        ch = lig;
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

/** A box argument: `\hbox{..}`, `\hbox to 1cm{..}`, `\vbox{..}`, `\vtop{..}`; null if none follows. */
export function boxArgument(s: Setter, ts: Tokens, st: TextState): BoxNode | null {
  ts.skipSpaces();
  const t = ts.peek();
  if (t?.k !== 'cs' || !['hbox', 'vbox', 'vtop', 'mbox'].includes(t.name)) return null;
  ts.next();
  return box(s, t.name, ts, st);
}

/** The box of `\hbox`, `\mbox`, `\vbox` or `\vtop`, whose name is read. */
function box(s: Setter, name: string, ts: Tokens, st: TextState): BoxNode {
  let to: number | undefined;
  if (name !== 'mbox' && ts.keyword('to')) to = s.dimen(ts, st, `\\${name} to`);
  else if (name !== 'mbox' && ts.keyword('spread')) s.dimen(ts, st, `\\${name} spread`);
  ts.skipSpaces();
  if (ts.peek()?.k !== 'begin') {
    s.warn(`\\${name} needs a {...} argument`);
    return hpack([]);
  }
  ts.next();
  const body = ts.group();
  if (name === 'hbox' || name === 'mbox') return hpack(textList(s, body, st), to);
  return verticalBox(s, body, st, name === 'vtop');
}

/**
 * `\vbox{...}` and `\vtop{...}`: boxes and rules stacked with TeX's interline glue; text
 * between them (a paragraph in TeX, as wide as the page) is set as lines of their natural
 * width, broken at `\\` and `\par`.
 */
function verticalBox(s: Setter, body: Token[], st0: TextState, top: boolean): BoxNode {
  const st = { ...st0 };
  const lines: BoxNode[] = [];
  let line: Token[] = [];
  const flush = () => {
    if (line.some((t) => t.k !== 'space')) lines.push(hpack(textList(s, line, st)));
    line = [];
  };
  const ts = new Tokens(body);
  while (!ts.done) {
    const t = ts.peek()!;
    if (t.k === 'cs' && ['hbox', 'vbox', 'vtop', 'mbox'].includes(t.name) && line.every((u) => u.k === 'space')) {
      line = [];
      lines.push(boxArgument(s, ts, st)!);
    } else if (t.k === 'cs' && (t.name === '\\' || t.name === 'par' || t.name === 'cr')) {
      ts.next();
      flush();
    } else if (t.k === 'cs' && (t.name in SIZE_COMMANDS || t.name in FACES) && line.every((u) => u.k === 'space')) {
      ts.next();
      if (t.name in FACES) st.face = FACES[t.name];
      else st.size = SIZE_COMMANDS[t.name][0];
    } else line.push(ts.next()!);
  }
  flush();
  if (lines.length === 0) return vpack([], top);
  return stackLines(lines, baselineSkip(st.size), 1, top);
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
      const sp = spaceOf(st.face, st.size);
      out.push(glue(sp.space, sp.stretch, 0, sp.shrink, 0));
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

/** `\vrule`/`\hrule` with their `height`, `depth`, `width` keywords; defaults [width, height, depth]. */
function ruleSpec(s: Setter, ts: Tokens, st: TextState, dflt: [number, number, number]): Node {
  let [w, h, d] = dflt;
  for (;;) {
    if (ts.keyword('width')) w = s.dimen(ts, st, 'rule width');
    else if (ts.keyword('height')) h = s.dimen(ts, st, 'rule height');
    else if (ts.keyword('depth')) d = s.dimen(ts, st, 'rule depth');
    else break;
  }
  return rule(w, h, d);
}

/** `\fbox`: the box in a 0.4pt frame with `sep` pt between. */
function framed(b: BoxNode, sep: number): BoxNode {
  const r = 0.4;
  const inner = hpack([kern(sep), b, kern(sep)]);
  const stack = vpack([rule(inner.width, r, 0), kern(sep), inner, kern(sep), rule(inner.width, r, 0)]);
  const lift = inner.depth + sep + r;
  return hpack([
    rule(r, stack.height - lift, lift),
    shifted(stack, lift - stack.depth),
    rule(r, stack.height - lift, lift),
  ]);
}

/** A text accent on the next letter: the composed character when the face has it, else the mark above. */
function accent(s: Setter, mark: string, ts: Tokens, st: TextState, out: Node[]): void {
  const arg = ts.arg();
  const first = arg[0];
  let base =
    first?.k === 'char' ? first.c : first?.k === 'cs' && (first.name === 'i' || first.name === 'j') ? first.name : '';
  if (base === 'i' && first?.k === 'cs') base = 'i';
  const composed = (base + mark).normalize('NFC');
  if (base && composed.length === 1 && s.metrics.glyph(st.face, composed)) out.push(s.char(st.face, composed, st.size));
  else {
    const b = hpack(textList(s, arg, st));
    const spacing: Record<string, string> = {
      '\u0301': '´',
      '\u0300': '`',
      '\u0302': 'ˆ',
      '\u0308': '¨',
      '\u0303': '˜',
      '\u0304': '¯',
      '\u0307': '˙',
      '\u030c': 'ˇ',
      '\u0306': '˘',
      '\u030b': '˝',
      '\u030a': '˚',
      '\u0327': '¸',
    };
    const a = s.char('math', spacing[mark] ?? '´', st.size);
    const { ex } = exEm(st.face, st.size);
    const lift = Math.max(0, b.height - ex);
    const acc = hpack([kern((b.width - a.width) / 2), a]);
    out.push(b, kern(-b.width), shifted(hpack([acc]), -lift), kern(b.width - acc.width));
  }
  if (arg.length > 1) out.push(...textList(s, arg.slice(1), st));
}
