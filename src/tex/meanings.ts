/**
 * What the document's control sequences mean to the expander (a macro, a register, one of the
 * reader's commands under another name, a character), a macro's parts, and the interfaces the
 * expander's parts meet at: where diagnostics go, the conditionals open.
 */
import type { Pos } from './reader-state.js';
import type { TokenList } from './tokens.js';

/** What a control sequence means, when the document gave it a meaning. */
export type Meaning =
  | { kind: 'macro'; macro: Macro }
  | { kind: 'register'; type: RegisterType; key: string; name: string }
  /** One of our commands under another name (`\let\myline=\PSline`). */
  | { kind: 'command'; t: number }
  /** A character (`\let\bgroup={`). */
  | { kind: 'char'; t: number };

export type RegisterType = 'dimen' | 'count' | 'skip';

/** A macro of the document: its parameter text and body, `#n` as `PARAM_BASE + n`. */
export interface Macro {
  name: string;
  params: number;
  /** The parameter text: delimiters and `#n` markers. */
  pattern: number[];
  body: number[];
  bodyAt: number[];
  /** LaTeX's default for an optional first argument (`\newcommand\x[2][default]{...}`). */
  optional: TokenList | null;
  /** Whether its arguments may hold `\par` (`\long\def`, `\newcommand` without `*`). */
  long: boolean;
  /** Set when its expansion ran out of budget: later uses expand to nothing. */
  runaway?: boolean;
  /** One of plain TeX's and LaTeX's own (`\\space`), not the document's. */
  builtin?: boolean;
  defAt: number;
  bodyStart: number;
  bodyEnd: number;
}

/** A conditional whose text is being read: its true branch, its `\else` branch, or a case of `\ifcase`. */
export interface OpenConditional {
  kind: 'then' | 'else' | 'case';
  name: string;
  at: Pos;
}

/** Where diagnostics go. */
export interface Report {
  error(message: string, at: Pos): void;
  warn(message: string, at: Pos): void;
  /** Where `at` is, for a message: `line 3`. */
  where(at: Pos): string;
}
