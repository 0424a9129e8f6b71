/**
 * Interpreting `\PS{...}` path code: the manual's "dirty trick" (`newpath ... curveto gsave 0.8
 * setgray fill grestore`) and its `\def\stroke{\PS{gsave 1 setgray fill grestore}}` run on the
 * resolver's path machine, so they become painted ScenePaths every back end can draw.
 * Code with any other operator is not run at all (it becomes raw PostScript).
 * @internal
 */
import { PostScriptError } from './resolve-machine.js';
import type { PathMachine } from './resolve-machine.js';

/** The operators understood, with their operand counts (setdash takes an array and a number). */
const OPERATORS: Readonly<Record<string, number>> = {
  newpath: 0,
  moveto: 2,
  lineto: 2,
  rmoveto: 2,
  rlineto: 2,
  curveto: 6,
  rcurveto: 6,
  closepath: 0,
  stroke: 0,
  fill: 0,
  eofill: 0,
  setgray: 1,
  setlinewidth: 1,
  gsave: 0,
  grestore: 0,
  arc: 5,
  arcn: 5,
  setdash: 2,
};

type Token = number | string | number[];

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/**
 * Splits PostScript code into numbers, operator names and `[ ... ]` number arrays.
 * Returns null (with the reason) when the code holds anything the machine does not know:
 * strings, procedures, names, other operators.
 */
export function tokenizePostScript(code: string): { tokens: Token[] } | { unknown: string } {
  const tokens: Token[] = [];
  let array: number[] | null = null;
  // Delimiters are tokens of their own; `%` starts a comment up to the end of the line.
  const re = /%[^\n\r]*|[[\]{}()<>/]|[^\s[\]{}()<>/%]+/g;
  for (const m of code.matchAll(re)) {
    const t = m[0];
    if (t[0] === '%') continue;
    if (t === '[') {
      if (array) return { unknown: 'nested arrays' };
      array = [];
    } else if (t === ']') {
      if (!array) return { unknown: 'an unmatched ]' };
      tokens.push(array);
      array = null;
    } else if (NUMBER.test(t)) {
      const v = Number(t);
      // PostScript stops at such a number (limitcheck); a double would be Infinity
      if (!Number.isFinite(v)) return { unknown: `the number ${t}, beyond the range of a real` };
      (array ?? tokens).push(v);
    } else if (array) {
      return { unknown: `"${t}" in an array` };
    } else if (Object.prototype.hasOwnProperty.call(OPERATORS, t)) {
      tokens.push(t);
    } else {
      return { unknown: `"${t}"` };
    }
  }
  if (array) return { unknown: 'an unclosed [' };
  return { tokens };
}

/**
 * Runs tokens on the machine, coordinates translated by (dx, dy) (the item's `\llcoords`).
 * @throws PostScriptError when the code cannot run (operand missing or of the wrong type,
 *   no current point); the machine may then be half-way through.
 */
export function runPostScript(machine: PathMachine, tokens: Token[], dx: number, dy: number): void {
  const stack: (number | number[])[] = [];
  const nums = (op: string, n: number): number[] => {
    if (stack.length < n) throw new PostScriptError(`${op} needs ${n} operands (stackunderflow)`);
    const args = stack.splice(stack.length - n, n);
    for (const a of args)
      if (typeof a !== 'number') throw new PostScriptError(`${op}: an operand is an array (typecheck)`);
    return args as number[];
  };
  for (const t of tokens) {
    if (typeof t !== 'string') {
      stack.push(t);
      continue;
    }
    switch (t) {
      case 'newpath':
        machine.newpath();
        break;
      case 'moveto': {
        const [x, y] = nums(t, 2);
        machine.moveto(x + dx, y + dy);
        break;
      }
      case 'lineto': {
        const [x, y] = nums(t, 2);
        machine.lineto(x + dx, y + dy);
        break;
      }
      case 'rmoveto':
      case 'rlineto': {
        const [x, y] = nums(t, 2);
        if (!machine.hasCurrentPoint) throw new PostScriptError(`${t} without a current point (nocurrentpoint)`);
        const [cx, cy] = machine.currentPoint;
        if (t === 'rmoveto') machine.moveto(cx + x, cy + y);
        else machine.lineto(cx + x, cy + y);
        break;
      }
      case 'curveto': {
        const [a, b, c, d, e, f] = nums(t, 6);
        machine.curveto(a + dx, b + dy, c + dx, d + dy, e + dx, f + dy);
        break;
      }
      case 'rcurveto': {
        const [a, b, c, d, e, f] = nums(t, 6);
        if (!machine.hasCurrentPoint) throw new PostScriptError('rcurveto without a current point (nocurrentpoint)');
        const [cx, cy] = machine.currentPoint;
        machine.curveto(cx + a, cy + b, cx + c, cy + d, cx + e, cy + f);
        break;
      }
      case 'closepath':
        machine.closepath();
        break;
      case 'stroke':
        machine.stroke();
        break;
      case 'fill':
        machine.fill('nonzero');
        break;
      case 'eofill':
        machine.fill('evenodd');
        break;
      case 'setgray':
        machine.setGray(nums(t, 1)[0]);
        break;
      case 'setlinewidth':
        machine.setLineWidth(nums(t, 1)[0]);
        break;
      case 'gsave':
        machine.gsave();
        break;
      case 'grestore':
        machine.grestore();
        break;
      case 'arc':
      case 'arcn': {
        const [x, y, r, a1, a2] = nums(t, 5);
        machine.arc(x + dx, y + dy, r, a1, a2, t === 'arcn');
        break;
      }
      case 'setdash': {
        if (stack.length < 2) throw new PostScriptError('setdash needs an array and an offset (stackunderflow)');
        const offset = stack.pop();
        const pattern = stack.pop();
        if (!Array.isArray(pattern) || typeof offset !== 'number')
          throw new PostScriptError('setdash needs an array and an offset (typecheck)');
        machine.setDash(pattern, offset);
        break;
      }
    }
  }
  if (stack.length > 0) throw new PostScriptError(`${stack.length} operand(s) left on the stack`);
}
