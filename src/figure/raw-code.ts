/**
 * Raw code from someone else. A `\PS{...}` item is PostScript copied into the picture's
 * `\special`, and a label is TeX set in the document: from a share link or another person's file
 * they can hold PostScript that writes or deletes files (`file`, `deletefile`; Ghostscript's
 * `-dSAFER` still lets a job write under /tmp) or TeX that reads files (`\input /etc/hostname`
 * typesets the file), writes them, runs programs (`\write18`) or never ends (`\def\a{\a}\a`).
 * This finds such items, so the editor can say so before opening them and `pspictures check`
 * can warn; nothing is removed unless the user asks.
 */
import type { Figure, Item } from './types.js';

/**
 * The PostScript the picture's own drawing uses: path construction, painting and the graphics
 * state, with numbers and `[ ]` arrays (for `setdash`). Anything else in `\PS` code is reported.
 */
export const SAFE_POSTSCRIPT: ReadonlySet<string> = new Set([
  'newpath',
  'moveto',
  'rmoveto',
  'lineto',
  'rlineto',
  'curveto',
  'rcurveto',
  'closepath',
  'arc',
  'arcn',
  'stroke',
  'fill',
  'eofill',
  'setgray',
  'setlinewidth',
  'setdash',
  'gsave',
  'grestore',
  'translate',
  'scale',
  'rotate',
]);

/**
 * TeX commands a label should not need, each with why it is reported: they read or write files
 * or run programs, inject raw code the driver runs, define or build commands (with which any of
 * the others can be spelt without being seen: `\csname in\string put\endcsname`), change how TeX
 * reads characters, or loop and install code that runs again later.
 */
export const UNSAFE_TEX: Readonly<Record<string, string>> = Object.freeze({
  ...tag('reads or writes files, or runs programs', [
    'input',
    'include',
    'includeonly',
    'InputIfFileExists',
    'IfFileExists',
    'openin',
    'read',
    'readline',
    'closein',
    'openout',
    'write',
    'immediate',
    'closeout',
    'newread',
    'newwrite',
    'endinput',
    'scantokens',
    'scantextokens',
    'usepackage',
    'RequirePackage',
    'documentclass',
    'LoadClass',
    'includegraphics',
    'verbatiminput',
    'lstinputlisting',
    'ShellEscape',
    'pdffiledump',
    'pdfmdfivesum',
    'filedump',
    'mdfivesum',
    '@input',
    '@@input',
    '@iinput',
  ]),
  ...tag('puts raw code into the output or runs a script', [
    'special',
    'pdfliteral',
    'pdfobj',
    'pdfximage',
    'pdfannot',
    'pdfspecial',
    'literalspecial',
    'directlua',
    'latelua',
    'luaexec',
    'luadirect',
    'luacode',
    'primitive',
    'pdfprimitive',
  ]),
  ...tag('defines or builds commands', [
    'def',
    'edef',
    'gdef',
    'xdef',
    'let',
    'futurelet',
    'csname',
    'global',
    'outer',
    'chardef',
    'mathchardef',
    'countdef',
    'dimendef',
    'skipdef',
    'muskipdef',
    'toksdef',
    'newcommand',
    'renewcommand',
    'providecommand',
    'DeclareRobustCommand',
    'NewDocumentCommand',
    'RenewDocumentCommand',
    'ProvideDocumentCommand',
    'DeclareDocumentCommand',
    'newenvironment',
    'renewenvironment',
    'ExplSyntaxOn',
  ]),
  ...tag('changes how TeX reads characters', [
    'catcode',
    'lccode',
    'uccode',
    'endlinechar',
    'newlinechar',
    'escapechar',
  ]),
  ...tag('loops or installs code that runs again later', [
    'loop',
    'repeat',
    'everypar',
    'everymath',
    'everydisplay',
    'everyhbox',
    'everyvbox',
    'everycr',
    'everyjob',
    'everyeof',
    'output',
    'afterassignment',
    'AtBeginDocument',
    'AtEndDocument',
    '@whilenum',
    '@whiledim',
    '@whilesw',
    '@for',
    '@tfor',
    'whiledo',
    'foreach',
    'multido',
    'pgfmathloop',
  ]),
});

/** LaTeX environments that write files or run code: `\begin{filecontents}`, `\begin{luacode}`. */
const UNSAFE_ENVIRONMENTS = new Set([
  'filecontents',
  'filecontents*',
  'luacode',
  'luacode*',
  'verbatimwrite',
  'VerbatimOut',
  'writefile',
]);

function tag(why: string, names: string[]): Record<string, string> {
  return Object.fromEntries(names.map((n) => [n, why]));
}

/** One item holding raw code outside what is reported as safe, and what it holds. */
export interface RawCode {
  /** The index of the item. */
  item: number;
  type: 'ps' | 'label';
  /** What was found, each once, in order: `file`, `a string`, `\input`, `\begin{filecontents}`. */
  found: string[];
}

/**
 * The items of a figure holding raw code outside the safe subsets: `\PS` code with PostScript
 * beyond `SAFE_POSTSCRIPT` (other operators, strings, procedures, names, dictionaries), and
 * labels with TeX commands of `UNSAFE_TEX` (also when spelt with `^^` escapes).
 *
 * @example findRawCode(figure)  // [{ item: 3, type: 'ps', found: ['a string', 'file'] }]
 */
export function findRawCode(figure: Figure): RawCode[] {
  const out: RawCode[] = [];
  figure.items.forEach((it, item) => {
    const found = itemRawCode(it);
    if (found.length) out.push({ item, type: it.type === 'ps' ? 'ps' : 'label', found });
  });
  return out;
}

/** What one item holds outside the safe subsets (empty for a safe item, and for every other type). */
export function itemRawCode(item: Item): string[] {
  if (item.type === 'ps') return unsafePostScript(item.code);
  if (item.type === 'label') return unsafeTeX(item.text);
  return [];
}

/** The figure without the items `findRawCode` reports (to open someone's figure without them). */
export function withoutRawCode(figure: Figure): Figure {
  const drop = new Set(findRawCode(figure).map((r) => r.item));
  return drop.size ? { ...figure, items: figure.items.filter((_, i) => !drop.has(i)) } : figure;
}

/**
 * A sentence on one finding: `item 4 (\PS code) uses file, deletefile and a string`.
 * Long lists are cut after `max` entries.
 */
export function describeRawCode(r: RawCode, max = 6): string {
  const list = r.found.length > max ? [...r.found.slice(0, max), `${r.found.length - max} more`] : r.found;
  const words = list.length > 1 ? `${list.slice(0, -1).join(', ')} and ${list[list.length - 1]}` : list[0];
  return `item ${r.item + 1} (${r.type === 'ps' ? '\\PS code' : 'label'}) uses ${words}`;
}

const PS_DELIMITED = /[\s()<>[\]{}/%]/;

/** What PostScript code holds beyond numbers, `[ ]` arrays and `SAFE_POSTSCRIPT`. */
function unsafePostScript(code: string): string[] {
  const found = new Set<string>();
  const n = code.length;
  let i = 0;
  while (i < n) {
    const c = code[i];
    if (/\s|\0/.test(c) || c === '[' || c === ']') i++;
    else if (c === '%') {
      // a comment runs to the end of the line (LF, CR or form feed)
      while (i < n && !/[\n\r\f]/.test(code[i])) i++;
    } else if (c === '(') {
      found.add('a string');
      i = skipString(code, i);
    } else if (c === '<' && code[i + 1] === '<') {
      found.add('a dictionary');
      i += 2;
    } else if (c === '>' && code[i + 1] === '>') i += 2;
    else if (c === '<') {
      found.add(code[i + 1] === '~' ? 'a string' : 'a hex string');
      const e = code.indexOf('>', i);
      i = e < 0 ? n : e + 1;
    } else if (c === '{' || c === '}') {
      found.add('a procedure');
      i++;
    } else {
      let j = i + 1;
      if (c === '/') while (code[j] === '/') j++;
      while (j < n && !PS_DELIMITED.test(code[j])) j++;
      const t = code.slice(i, j);
      if (c === '/') found.add(`a name ${t.length > 30 ? t.slice(0, 30) + '...' : t}`);
      else if (!isPostScriptNumber(t) && !SAFE_POSTSCRIPT.has(t)) found.add(t.length > 30 ? t.slice(0, 30) + '...' : t);
      i = Math.max(j, i + 1);
    }
  }
  return [...found];
}

/** The index after a PostScript string `( ... )` starting at `i` (nested parentheses, escapes). */
function skipString(s: string, i: number): number {
  let depth = 0;
  for (; i < s.length; i++) {
    const c = s[i];
    if (c === '\\') i++;
    else if (c === '(') depth++;
    else if (c === ')' && --depth === 0) return i + 1;
  }
  return s.length;
}

/** Integers, reals and radix numbers (`16#ff`) as PostScript reads them. */
function isPostScriptNumber(t: string): boolean {
  return /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t) || /^\d{1,2}#[0-9A-Za-z]+$/.test(t);
}

/**
 * TeX's `^^` notation undone, as TeX reads its input: `^^5c` is a backslash, `^^I` a tab (the
 * character 64 away), repeated since the character made may start another `^^` (TeX looks again).
 */
export function undoCaretNotation(s: string): string {
  for (let k = 0; k < 8 && s.includes('^^'); k++) {
    const next = s.replace(
      /\^\^([0-9a-f]{2})|\^\^([\0-\x7f])/g,
      (_, hex: string | undefined, ch: string | undefined) =>
        hex !== undefined
          ? String.fromCharCode(parseInt(hex, 16))
          : String.fromCharCode((ch!.charCodeAt(0) + 64) % 128),
    );
    if (next === s) break;
    s = next;
  }
  return s;
}

/**
 * The commands and environments of `UNSAFE_TEX` and `UNSAFE_ENVIRONMENTS` a label's TeX uses,
 * read as TeX tokenizes: a control word is a backslash and letters (`\\input` is the control
 * symbol `\\` and the word "input"), and a `%` comment runs to the end of the line.
 */
function unsafeTeX(text: string): string[] {
  const found = new Set<string>();
  const s = undoCaretNotation(text);
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    if (c === 37 /* % */) {
      while (i < s.length && s[i] !== '\n' && s[i] !== '\r') i++;
      continue;
    }
    if (c !== 92 /* \ */) continue;
    let j = i + 1;
    while (j < s.length && /[A-Za-z@]/.test(s[j])) j++;
    if (j === i + 1) {
      i++; // a control symbol: \\, \%, \{ ...
      continue;
    }
    const name = s.slice(i + 1, j);
    if (Object.prototype.hasOwnProperty.call(UNSAFE_TEX, name)) found.add(`\\${name}`);
    if (name === 'begin') {
      const env = /^\s*\{([^{}]*)\}/.exec(s.slice(j, j + 40));
      if (env && UNSAFE_ENVIRONMENTS.has(env[1].trim())) found.add(`\\begin{${env[1].trim()}}`);
    }
    i = j - 1;
  }
  return [...found];
}
