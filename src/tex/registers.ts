/**
 * A document's registers: `\newdimen`, `\newcount`, `\newskip`, LaTeX's `\newlength`,
 * `\dimendef` and the like; assignments (`\figbredde=10cm`, `\dimen0=`, `\global`),
 * `\advance`, `\multiply`, `\divide`, `\setlength`, `\addtolength`; and the layout parameters
 * (`\hsize=15cm`), whose value then replaces the one assumed.
 */
import type { Dimen } from '../figure/types.js';
import type { Expander } from './expander.js';
import type { RegisterType } from './meanings.js';
import { EOF } from './input.js';
import type { Pos } from './reader-state.js';
import { keyword, spToPt } from './numbers.js';
import { isLayoutParameter, scanInt, type Internal } from './internals.js';
import { scanDimen, type ScannedDimen } from './quantities.js';
import { CAT_OTHER, END_OF_ARG, catOf, codeOf, isCs, charToken } from './tokens.js';
import { readArgument } from './unexpanded.js';

/** A register or parameter to assign: where its value is kept. */
export interface Target {
  type: RegisterType;
  /** The scope key of its value. */
  key: string;
  name: string;
}

const EQUALS = charToken(CAT_OTHER, 61);
const ALLOCATORS: Readonly<Record<string, RegisterType>> = {
  newdimen: 'dimen',
  newcount: 'count',
  newskip: 'skip',
  newlength: 'skip',
  dimendef: 'dimen',
  countdef: 'count',
  skipdef: 'skip',
};

/** The commands that allocate or name a register (`\newdimen`, `\countdef`, ...). */
export const ALLOCATOR_NAMES: readonly string[] = Object.keys(ALLOCATORS);

let serial = 0;

/** `\newdimen\x` (and the others); `\dimendef\x=5`. */
export function allocate(ex: Expander, kind: string, at: Pos): void {
  const type = ALLOCATORS[kind];
  let t = ex.input.next();
  if (kind === 'newlength' && !isCs(t) && t !== EOF && catOf(t) === 1) {
    ex.back(t);
    const g = readArgument(ex.input, null);
    t = g && g.to - g.from === 1 ? g.t[g.from] : -1;
  }
  if (!isCs(t)) {
    ex.report.error(`\\${kind}: expected the control sequence to allocate`, at);
    if (t !== -1) ex.back(t);
    return;
  }
  const name = ex.name(t);
  let key: string;
  if (kind.endsWith('def')) {
    equals(ex);
    key = `${type}${scanInt(ex, at)}`;
  } else key = `${type}@${name}#${++serial}`;
  // allocation is global in plain TeX and LaTeX
  ex.define(name, { kind: 'register', type, key, name }, true);
  if (!kind.endsWith('def')) ex.scope.setValue('reg:' + key, zero(type, name), true);
}

function zero(type: RegisterType, name: string): Internal {
  return type === 'count'
    ? { type: 'count', value: 0 }
    : { type: 'dimen', value: { value: 0, unit: 'pt' }, sp: 0, name };
}

/** The target named by the token `t` just read, or null: a register, `\dimen`n, a layout parameter. */
export function targetOf(ex: Expander, t: number, at: Pos): Target | null {
  if (!isCs(t)) return null;
  const m = ex.meaning(t);
  if (m) return m.kind === 'register' ? { type: m.type, key: 'reg:' + m.key, name: m.name } : null;
  const name = ex.name(t);
  if (name === 'dimen' || name === 'count' || name === 'skip') {
    const n = scanInt(ex, at);
    return { type: name, key: `reg:${name}${n}`, name: `${name}${n}` };
  }
  if (isLayoutParameter(name)) return { type: 'dimen', key: 'param:' + name, name };
  return null;
}

/** An optional `=` (after optional spaces), as TeX reads it in an assignment. */
function equals(ex: Expander): void {
  for (;;) {
    const t = ex.nextExpanded();
    if (t !== EOF && !isCs(t) && t !== END_OF_ARG && catOf(t) === 10) continue;
    if (t !== EQUALS) ex.back(t);
    return;
  }
}

/**
 * The value for `target`, read from the input. On a fault (an error in a picture, see
 * `Expander.fault`): null in a picture, where the register keeps its value; outside one, the
 * value is unknown, and says why where a picture reads it.
 */
function readValue(ex: Expander, target: Target, cmd: string, at: Pos): Internal | null {
  const faults = ex.faults;
  let v: Internal | null;
  if (target.type === 'count') v = { type: 'count', value: scanInt(ex, at) };
  else {
    const d = scanDimen(ex);
    if ('error' in d) {
      ex.fault(`\\${cmd}: ${d.error}`, d.at);
      v = null;
    } else {
      if (target.type === 'skip') skipGlue(ex);
      v = dimenValue(ex, d, target.name);
    }
  }
  if (ex.faults === faults) return v;
  return ex.inPicture ? null : unknown(ex, target.name, at);
}

/** A value the reader does not know, set at `at` from what `ex.lastFault` says. */
function unknown(ex: Expander, name: string, at: Pos): Internal {
  return {
    type: 'unknown',
    name,
    why: `it was set at ${ex.report.where(at)} from what the reader cannot evaluate (${ex.lastFault})`,
  };
}

/** A dimension as a register keeps it: a `\PSunit` multiple becomes its value now, as in TeX. */
export function dimenValue(ex: Expander, d: ScannedDimen, name: string): Internal {
  let value: Dimen = d.dimen;
  if (value.unit === 'PSunit') {
    const u = ex.psDimen('PSunit') ?? { value: 1, unit: 'bp' };
    value = { value: value.value * u.value, unit: u.unit };
  }
  return { type: 'dimen', value, sp: d.sp, name };
}

/** The `plus` and `minus` parts of glue, read and dropped (a picture uses the natural size). */
function skipGlue(ex: Expander): void {
  for (const kw of ['plus', 'minus']) {
    if (!keyword(ex, kw)) continue;
    const d = scanDimen(ex);
    if ('error' in d) {
      // fil, fill, filll: infinite stretch
      if (keyword(ex, 'fil')) while (keyword(ex, 'l'));
    }
  }
}

/** `<target><optional =><value>`, the target's token just read. */
export function assign(ex: Expander, target: Target, global: boolean, at: Pos): void {
  equals(ex);
  const v = readValue(ex, target, `${target.name}=`, at);
  if (v) ex.scope.setValue(target.key, v, global);
}

/** `\advance`, `\multiply`, `\divide` `<target> [by] <value>`. */
export function arithmetic(ex: Expander, op: string, global: boolean, at: Pos): void {
  const t = ex.nextExpanded();
  const target = targetOf(ex, t, ex.pos());
  if (!target) {
    ex.fault(`\\${op}: expected a register${isCs(t) ? `, got \\${ex.name(t)}` : ''}`, at);
    ex.back(t);
    return;
  }
  keyword(ex, 'by');
  const old = (ex.scope.value(target.key) as Internal | undefined) ?? zero(target.type, target.name);
  let next: Internal | null;
  if (op === 'advance') {
    const v = readValue(ex, target, op, at);
    if (!v) return;
    next =
      old.type === 'unknown' || v.type === 'unknown'
        ? old.type === 'unknown'
          ? old
          : v
        : old.type === 'count' && v.type === 'count'
          ? { type: 'count', value: old.value + v.value }
          : withSp((old.type === 'dimen' ? old.sp : 0) + (v.type === 'dimen' ? v.sp : 0), target.name);
  } else {
    const faults = ex.faults;
    const k = scanInt(ex, at);
    if (ex.faults !== faults) next = ex.inPicture ? null : unknown(ex, target.name, at);
    else if (op === 'divide' && k === 0) {
      ex.report.error(`\\divide: division of \\${target.name} by 0`, at);
      return;
    } else {
      const f = (x: number) => (op === 'multiply' ? x * k : Math.trunc(x / k));
      next =
        old.type === 'unknown'
          ? old
          : old.type === 'count'
            ? { type: 'count', value: f(old.value) }
            : withSp(f(old.sp), target.name);
    }
    if (!next) return;
  }
  ex.scope.setValue(target.key, next, global);
}

function withSp(sp: number, name: string): Internal {
  return { type: 'dimen', value: { value: spToPt(sp), unit: 'pt' }, sp, name };
}

/** LaTeX's `\setlength{\x}{value}` and `\addtolength{\x}{value}`. */
export function setLength(ex: Expander, cmd: string, at: Pos): void {
  const inp = ex.input;
  const g = readArgument(ex.input, null);
  const t = g && g.to - g.from === 1 ? g.t[g.from] : -1;
  const target = t >= 0 ? targetOf(ex, t, at) : null;
  const value = readArgument(ex.input, null);
  if (!target || !value) {
    ex.report.error(`\\${cmd}: expected {\\length}{value}`, at);
    return;
  }
  inp.pushEnd(value.end, inp.origin);
  inp.push(value.t, value.at, inp.origin, value.from, value.to);
  const d = scanDimen(ex);
  if ('error' in d) {
    ex.fault(`\\${cmd}: ${d.error}`, d.at);
    dropToEnd(ex);
    if (!ex.inPicture) ex.scope.setValue(target.key, unknown(ex, target.name, at), false);
    return;
  }
  skipGlue(ex);
  dropToEnd(ex);
  let v = dimenValue(ex, d, target.name);
  if (cmd === 'addtolength') {
    const old = ex.scope.value(target.key) as Internal | undefined;
    if (old?.type === 'unknown') v = old;
    else v = withSp((old?.type === 'dimen' ? old.sp : 0) + (v.type === 'dimen' ? v.sp : 0), target.name);
  }
  ex.scope.setValue(target.key, v, false);
}

/** Reads up to the `END_OF_ARG` of an argument pushed as input; true if nothing but spaces was there. */
export function dropToEnd(ex: Expander): boolean {
  let clean = true;
  for (;;) {
    const t = ex.input.next();
    if (t === END_OF_ARG || t === EOF) return clean;
    if (isCs(t) || catOf(t) !== 10 || codeOf(t) !== 32) clean = false;
  }
}
