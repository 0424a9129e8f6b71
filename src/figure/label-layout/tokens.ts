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

// The tokens without a payload, and those of the ASCII characters, are made once and shared:
// tokens are never changed after tokenizing.
const SPACE: Token = { k: 'space' };
const STRUCTURAL: Record<string, Token> = {
  '{': { k: 'begin' },
  '}': { k: 'end' },
  $: { k: 'math' },
  '^': { k: 'sup' },
  _: { k: 'sub' },
  '~': { k: 'active' },
  '&': { k: 'tab' },
};
const ASCII: Token[] = [];
for (let c = 0; c < 128; c++) {
  const ch = String.fromCharCode(c);
  ASCII.push(STRUCTURAL[ch] ?? { k: 'char', c: ch, cat: isLetter(c) && c !== 64 ? 'letter' : 'other' });
}

/** Tokens of a label's TeX. */
export function tokenize(s: string): Token[] {
  const out: Token[] = [];
  let i = 0;
  const n = s.length;
  while (i < n) {
    const code = s.charCodeAt(i);
    if (code === 92) {
      // a backslash
      let j = i + 1;
      while (j < n && isLetter(s.charCodeAt(j))) j++;
      if (j === i + 1) {
        // a control symbol; `\` at the very end stands for itself
        const sym = j < n ? String.fromCodePoint(s.codePointAt(j)!) : '\\';
        out.push({ k: 'cs', name: sym });
        i = j + sym.length;
        if (sym === ' ') while (i < n && isSpace(s.charCodeAt(i)) && s.charCodeAt(i) !== 10) i++;
      } else {
        out.push({ k: 'cs', name: s.slice(i + 1, j) });
        i = j;
        for (let d = s.charCodeAt(i); d === 32 || d === 9 || d === 10 || d === 13; d = s.charCodeAt(i)) i++;
      }
      continue;
    }
    if (code === 37) {
      // % to the end of the line, and the next line's leading spaces
      while (i < n && s.charCodeAt(i) !== 10) i++;
      i++;
      for (let d = s.charCodeAt(i); d === 32 || d === 9; d = s.charCodeAt(i)) i++;
      continue;
    }
    if (isSpace(code)) {
      while (i < n && isSpace(s.charCodeAt(i))) i++;
      if (out.length === 0 || out[out.length - 1].k !== 'space') out.push(SPACE);
      continue;
    }
    if (code < 128) {
      out.push(ASCII[code]);
      i++;
      continue;
    }
    const ch = String.fromCodePoint(s.codePointAt(i)!);
    i += ch.length;
    out.push({ k: 'char', c: ch, cat: 'other' });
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
    for (let k = 0; k < word.length; k++) {
      const t = this.list[this.i];
      if (!(t?.k === 'char' && t.c.toLowerCase() === word[k])) {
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
      const d = t?.k === 'char' && t.c.length === 1 ? t.c.charCodeAt(0) : 0;
      if ((d >= 48 && d <= 57) || d === 46 || d === 44) {
        digits += d === 44 ? '.' : (t as { c: string }).c;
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
