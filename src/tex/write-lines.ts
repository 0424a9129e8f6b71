/** Line-broken output of number lists: TeX aborts on very long input lines. */
import { TextBuffer } from '../figure/text-buffer.js';

/** Room for a separator and two numbers as TextBuffer.num prints them on its fast path. */
const PAIR_ROOM = 2 + 2 * 48;

/**
 * Appends `prefix` + the numbers (in x y pairs) + `suffix` to `out` (as one entry that may hold
 * line breaks), breaking between pairs so that no line is longer than `wrap` characters (a
 * single pair longer than that still gets its own line). Continuation lines start with
 * `continuation` (two spaces). ASCII only.
 *
 * @internal
 */
export function pushList(
  out: string[],
  prefix: string,
  nums: ArrayLike<number>,
  suffix: string,
  precision: number,
  wrap: number,
  continuation = '  ',
): void {
  const b = new TextBuffer(precision);
  b.ascii(prefix);
  let lineStart = 0;
  const breakText = '\n' + continuation;
  for (let k = 0; k < nums.length; k += 2) {
    b.room(PAIR_ROOM);
    const mark = b.length;
    if (k > 0) b.char(32);
    b.num(nums[k]);
    if (k + 1 < nums.length) {
      b.char(32);
      b.num(nums[k + 1]);
    }
    const lastPair = k + 2 >= nums.length;
    if (k > 0 && b.length - lineStart + (lastPair ? suffix.length : 0) > wrap) {
      // the pair goes to a new line: its leading space becomes the break
      b.replaceAt(mark, breakText);
      lineStart = mark + 1;
    }
  }
  b.ascii(suffix);
  out.push(b.toString());
}
