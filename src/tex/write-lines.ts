/** Line-broken output of number lists: TeX aborts on very long input lines. */
import { ByteOut } from './byte-out.js';

/**
 * Appends `prefix` + the numbers (in x y pairs) + `suffix` to `out` (as one entry that may hold
 * line breaks), breaking between pairs so that no line is longer than `wrap` characters (a
 * single pair longer than that still gets its own line). Continuation lines start with
 * `continuation` (two spaces). ASCII only.
 *
 * @internal
 */
export function pushList(
  out: string[], prefix: string, nums: ArrayLike<number>, suffix: string, precision: number, wrap: number,
  continuation = '  ',
): void {
  const b = new ByteOut(precision);
  b.ascii(prefix);
  let lineStart = 0;
  const breakText = '\n' + continuation;
  for (let k = 0; k < nums.length; k += 2) {
    const mark = b.len;
    if (k > 0) b.char(32);
    b.num(nums[k]);
    if (k + 1 < nums.length) {
      b.char(32);
      b.num(nums[k + 1]);
    }
    const lastPair = k + 2 >= nums.length;
    if (k > 0 && b.len - lineStart + (lastPair ? suffix.length : 0) > wrap) {
      // the pair goes to a new line: its leading space becomes the break
      b.replaceAt(mark, breakText);
      lineStart = mark + 1;
    }
  }
  b.ascii(suffix);
  out.push(b.toString());
}
