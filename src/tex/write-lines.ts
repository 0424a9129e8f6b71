/** Line-broken output of number lists: TeX aborts on very long input lines. */
import { formatNumber } from '../figure/number.js';

/**
 * Appends `prefix` + the numbers (in x y pairs) + `suffix` to `out`, breaking between pairs
 * so that no line is longer than `wrap` characters (a single pair longer than that still gets
 * its own line). Continuation lines start with `continuation` (two spaces).
 *
 * @internal
 */
export function pushList(
  out: string[], prefix: string, nums: ArrayLike<number>, suffix: string, precision: number, wrap: number,
  continuation = '  ',
): void {
  // the numbers of the line being filled, joined once: few intermediate strings
  const words: string[] = [];
  let length = prefix.length - 1;
  let first = prefix;
  const last = nums.length - 2;
  for (let k = 0; k < nums.length; k += 2) {
    const a = formatNumber(nums[k], precision);
    const b = k + 1 < nums.length ? formatNumber(nums[k + 1], precision) : null;
    const len = a.length + (b === null ? 0 : b.length + 1);
    if (words.length > 0 && length + 1 + len + (k >= last ? suffix.length : 0) > wrap) {
      out.push(first + words.join(' '));
      words.length = 0;
      first = continuation;
      length = continuation.length - 1;
    }
    words.push(a);
    if (b !== null) words.push(b);
    length += 1 + len;
  }
  out.push(first + words.join(' ') + suffix);
}
