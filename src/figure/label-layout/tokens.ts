/**
 * The label language read as TeX reads it: control words and symbols, characters with their
 * category (letters, braces, math shift, ^ _ ~ #), spaces collapsed and comments dropped; and
 * dimensions and glue read from the tokens (`4pt`, `-.5em`, `1cm plus 1fil minus 2pt`).
 */

export type Token =
  | { k: 'cs'; name: string }
  | { k: 'char'; c: string; cat: 'letter' | 'other' }
  | { k: 'space' }
  | { k: 'begin' }
  | { k: 'end' }
  | { k: 'math' }
  | { k: 'sup' }
  | { k: 'sub' }
  | { k: 'active' }
  | { k: 'tab' };

/** A letter of a control word (TeX's category 11, with @ as in a package). */
function isLetter(c: number): boolean {
  return (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === 64;
}

/** White space: space, tab, line feed, carriage return, form feed. */
function isSpace(c: number): boolean {
  return c === 32 || (c >= 9 && c <= 13);
}

/** Tokens of a label's TeX. */
export function tokenize(s: string): Token[] {
  const out: Token[] = [];
  let i = 0;
  const n = s.length;
  while (i < n) {
    const c = s[i];
    if (c === '\\') {
      let j = i + 1;
      while (j < n && isLetter(s.charCodeAt(j))) j++;
      if (j === i + 1) {
        // a control symbol; `\` at the very end stands for itself
        const sym = j < n ? String.fromCodePoint(s.codePointAt(j)!) : '\\';
        out.push({ k: 'cs', name: sym });
        i = j + sym.length;
        if (sym === ' ') while (i < n && isSpace(s.charCodeAt(i)) && s[i] !== '\n') i++;
      } else {
        out.push({ k: 'cs', name: s.slice(i + 1, j) });
        i = j;
        while (i < n && (s[i] === ' ' || s[i] === '\t' || s[i] === '\n' || s[i] === '\r')) i++;
      }
      continue;
    }
    if (c === '%') {
      while (i < n && s[i] !== '\n') i++;
      i++;
      while (i < n && (s[i] === ' ' || s[i] === '\t')) i++;
      continue;
    }
    if (isSpace(s.charCodeAt(i))) {
      while (i < n && isSpace(s.charCodeAt(i))) i++;
      if (out.length === 0 || out[out.length - 1].k !== 'space') out.push({ k: 'space' });
      continue;
    }
    const ch = String.fromCodePoint(s.codePointAt(i)!);
    i += ch.length;
    if (c === '{') out.push({ k: 'begin' });
    else if (c === '}') out.push({ k: 'end' });
    else if (c === '$') out.push({ k: 'math' });
    else if (c === '^') out.push({ k: 'sup' });
    else if (c === '_') out.push({ k: 'sub' });
    else if (c === '~') out.push({ k: 'active' });
    else if (c === '&') out.push({ k: 'tab' });
    else out.push({ k: 'char', c: ch, cat: isLetter(c.charCodeAt(0)) && c !== '@' ? 'letter' : 'other' });
  }
  return out;
}

const constant = new Map<string, Token[]>();

/** The tokens of a fixed text (a macro's body, an operator's name), tokenized once; never to be changed. */
export function tokensOf(s: string): Token[] {
  let t = constant.get(s);
  if (!t) constant.set(s, (t = tokenize(s)));
  return t;
}

/** A cursor over tokens, with TeX's ways of reading arguments, numbers and dimensions. */
export class Tokens {
  i = 0;
  constructor(readonly list: Token[]) {}

  get done(): boolean {
    return this.i >= this.list.length;
  }
  peek(): Token | undefined {
    return this.list[this.i];
  }
  next(): Token | undefined {
    return this.list[this.i++];
  }
  skipSpaces(): void {
    while (this.list[this.i]?.k === 'space') this.i++;
  }

  /** An undelimited argument: a braced group's tokens (braces removed) or one token. */
  arg(): Token[] {
    this.skipSpaces();
    const t = this.next();
    if (!t) return [];
    if (t.k !== 'begin') return [t];
    return this.group();
  }

  /** The tokens up to the `}` matching an already read `{` (which is consumed). */
  group(): Token[] {
    const start = this.i;
    let depth = 1;
    while (this.i < this.list.length) {
      const t = this.list[this.i++];
      if (t.k === 'begin') depth++;
      else if (t.k === 'end' && --depth === 0) return this.list.slice(start, this.i - 1);
    }
    return this.list.slice(start);
  }

  /** An optional `[...]` argument (LaTeX's), or null. */
  optional(): Token[] | null {
    const t = this.list[this.i];
    if (!(t?.k === 'char' && t.c === '[')) return null;
    const start = ++this.i;
    let depth = 0;
    while (this.i < this.list.length) {
      const u = this.list[this.i++];
      if (u.k === 'begin') depth++;
      else if (u.k === 'end') depth--;
      else if (depth === 0 && u.k === 'char' && u.c === ']') return this.list.slice(start, this.i - 1);
    }
    return this.list.slice(start);
  }

  /** A keyword such as `to` or `plus` (letters, case-insensitive), consumed when present. */
  keyword(word: string): boolean {
    const save = this.i;
    this.skipSpaces();
    for (const ch of word) {
      const t = this.list[this.i];
      if (!(t?.k === 'char' && t.c.toLowerCase() === ch)) {
        this.i = save;
        return false;
      }
      this.i++;
    }
    return true;
  }

  /** A signed decimal number, or null (position unchanged). */
  number(): number | null {
    const save = this.i;
    let sign = 1;
    for (;;) {
      this.skipSpaces();
      const t = this.list[this.i];
      if (t?.k === 'char' && (t.c === '-' || t.c === '+')) {
        if (t.c === '-') sign = -sign;
        this.i++;
      } else break;
    }
    let digits = '';
    for (;;) {
      const t = this.list[this.i];
      if (t?.k === 'char' && /[0-9.,]/.test(t.c)) {
        digits += t.c === ',' ? '.' : t.c;
        this.i++;
      } else break;
    }
    if (digits === '' || digits === '.') {
      // a sign alone before a unit means 1 (`-\fil` is not used in labels; `-em` is not TeX)
      this.i = save;
      return null;
    }
    return sign * Number(digits);
  }
}
