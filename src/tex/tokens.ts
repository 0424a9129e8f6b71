/**
 * TeX tokens as numbers (The TeXbook, ch. 7-8): a character token is its category code times
 * 2^21 plus its UTF-16 code unit; a control sequence is `CS_BASE` plus the index of its name in
 * the reader's `Names`; parameter references in macro bodies (`#1`..`#9`) and the end of an
 * argument read as input have codes of their own. Numbers keep the token lists of an expansion
 * flat arrays, with no object per token.
 */

export const CAT_BEGIN = 1;
export const CAT_END = 2;
export const CAT_MATH = 3;
export const CAT_ALIGN = 4;
export const CAT_PARAM = 6;
export const CAT_SUPER = 7;
export const CAT_SUB = 8;
export const CAT_SPACE = 10;
export const CAT_LETTER = 11;
export const CAT_OTHER = 12;
export const CAT_ACTIVE = 13;

const CAT_SHIFT = 2 ** 21;
export const CS_BASE = 16 * CAT_SHIFT;
/** `#n` in a macro's parameter text or body. */
export const PARAM_BASE = 17 * CAT_SHIFT;
/** The end of a token list pushed as input for reading an argument (never in a list otherwise). */
export const END_OF_ARG = 18 * CAT_SHIFT;

/** The character token of category `cat` and code unit `code`. */
export function charToken(cat: number, code: number): number {
  return cat * CAT_SHIFT + code;
}
/** The category of a character token (of EOF, -1: -1). */
export function catOf(t: number): number {
  return t >> 21;
}
export function codeOf(t: number): number {
  return t & (CAT_SHIFT - 1);
}
export function isCs(t: number): boolean {
  return t >= CS_BASE && t < PARAM_BASE;
}
/** Whether `t` is a character token of category `cat` (EOF and control sequences are none). */
export function isCat(t: number, cat: number): boolean {
  return t >= 0 && t < CS_BASE && t >> 21 === cat;
}
/** Whether `t` is the character `code` of category 12 (other), as `-`, `=` or a digit. */
export function isOther(t: number, code: number): boolean {
  return t === CAT_OTHER * CAT_SHIFT + code;
}
/** A space token (category 10; the lexer makes every space the character 32). */
export function isSpaceToken(t: number): boolean {
  return t >= 0 && t < CS_BASE && t >> 21 === CAT_SPACE;
}

export const SPACE = charToken(CAT_SPACE, 32);
export const LBRACE_TOKEN = charToken(CAT_BEGIN, 123);
export const RBRACE_TOKEN = charToken(CAT_END, 125);

/**
 * The category codes of a document under plain TeX and LaTeX (`@` a letter after
 * `\makeatletter`). 14 (comment), 5 (end of line), 9 (ignored) and 15 (invalid) are handled by
 * the lexer and never appear in tokens.
 */
export function catcode(c: number, atLetter: boolean): number {
  if ((c >= 97 && c <= 122) || (c >= 65 && c <= 90)) return CAT_LETTER;
  switch (c) {
    case 123:
      return CAT_BEGIN;
    case 125:
      return CAT_END;
    case 36:
      return CAT_MATH;
    case 38:
      return CAT_ALIGN;
    case 35:
      return CAT_PARAM;
    case 94:
      return CAT_SUPER;
    case 95:
      return CAT_SUB;
    case 32:
    case 9:
      return CAT_SPACE;
    case 126:
      return CAT_ACTIVE;
    case 64:
      return atLetter ? CAT_LETTER : CAT_OTHER;
  }
  return CAT_OTHER;
}

/**
 * Control sequence names by index: a token holds the index, an open-addressing hash table of
 * the names' characters finds it, so a name read from the source is found without making a
 * string of it (one is made only when the name is new).
 */
export class Names {
  private readonly list: string[] = [];
  /** Slot -> index + 1 (0: empty); its size is a power of two, at most half full. */
  private slots = new Int32Array(256);

  /** The token of `name`. */
  token(name: string): number {
    return this.tokenOf(name, 0, name.length);
  }

  /** The token of the name `src.slice(from, to)`; a one-character name may be given as its `code`. */
  tokenOf(src: string, from: number, to: number, code = -1): number {
    const single = code >= 0;
    let h = 0;
    if (single) h = Math.imul(h ^ code, 0x01000193);
    else for (let k = from; k < to; k++) h = Math.imul(h ^ src.charCodeAt(k), 0x01000193);
    const slots = this.slots;
    const mask = slots.length - 1;
    for (let q = h & mask; ; q = (q + 1) & mask) {
      const id = slots[q] - 1;
      if (id < 0) break;
      const name = this.list[id];
      if (single ? name.length === 1 && name.charCodeAt(0) === code : sameChars(name, src, from, to)) {
        return CS_BASE + id;
      }
    }
    const name = single ? String.fromCharCode(code) : src.slice(from, to);
    const id = this.list.length;
    this.list.push(name);
    if (2 * this.list.length > slots.length) this.rehash();
    else this.place(h, id);
    return CS_BASE + id;
  }

  name(t: number): string {
    return this.list[t - CS_BASE];
  }

  private place(h: number, id: number): void {
    const slots = this.slots;
    const mask = slots.length - 1;
    let q = h & mask;
    while (slots[q] !== 0) q = (q + 1) & mask;
    slots[q] = id + 1;
  }

  private rehash(): void {
    this.slots = new Int32Array(this.slots.length * 2);
    for (let id = 0; id < this.list.length; id++) {
      const name = this.list[id];
      let h = 0;
      for (let k = 0; k < name.length; k++) h = Math.imul(h ^ name.charCodeAt(k), 0x01000193);
      this.place(h, id);
    }
  }
}

function sameChars(name: string, src: string, from: number, to: number): boolean {
  if (name.length !== to - from) return false;
  for (let k = 0; k < name.length; k++) if (name.charCodeAt(k) !== src.charCodeAt(from + k)) return false;
  return true;
}

/** A token list with the source offset of each token. */
export interface TokenList {
  t: number[];
  at: number[];
}

export function emptyList(): TokenList {
  return { t: [], at: [] };
}

/**
 * The TeX text of a token list, as TeX would show it: a control word is followed by a space
 * when a letter comes next (so `\alpha x` stays `\alpha x`), `#n` is written back as `#n`.
 */
export function showTokens(list: readonly number[], names: Names, from = 0, to = list.length): string {
  let out = '';
  for (let k = from; k < to; k++) {
    const t = list[k];
    if (isCs(t)) {
      const name = names.name(t);
      out += '\\' + name;
      const next = k + 1 < to ? list[k + 1] : -1;
      if (isWordName(name) && next >= 0 && !isCs(next) && catOf(next) === CAT_LETTER) out += ' ';
    } else if (t >= PARAM_BASE && t < END_OF_ARG) out += '#' + (t - PARAM_BASE);
    else if (t !== END_OF_ARG) out += String.fromCharCode(codeOf(t));
  }
  return out;
}

function isWordName(name: string): boolean {
  if (name.length === 0) return false;
  const c = name.charCodeAt(0);
  return (c >= 97 && c <= 122) || (c >= 65 && c <= 90) || c === 64;
}
