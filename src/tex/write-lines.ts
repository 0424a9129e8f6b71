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
  let line = prefix;
  let empty = true;
  for (let k = 0; k < nums.length; k += 2) {
    const tok = k + 1 < nums.length
      ? formatNumber(nums[k], precision) + ' ' + formatNumber(nums[k + 1], precision)
      : formatNumber(nums[k], precision);
    const last = k + 2 >= nums.length;
    const need = line.length + (empty ? 0 : 1) + tok.length + (last ? suffix.length : 0);
    if (!empty && need > wrap) {
      out.push(line);
      line = continuation + tok;
    } else {
      line += (empty ? '' : ' ') + tok;
    }
    empty = false;
  }
  out.push(line + suffix);
}
