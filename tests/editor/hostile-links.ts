/**
 * Share links as an attacker makes them, built in Node with zlib (the same deflate-raw the
 * editor's DecompressionStream reads): a figure of n points that repeats every 1,500 points (so
 * 10^6 points fit in a link of about 92 KB and 10^7 in about 888 KB), and a "zip bomb" whose
 * 272 KB inflate to 200 MiB.
 */
import { constants, deflateRawSync } from 'node:zlib';
import { defaultStyle } from '../../src/figure/style.js';

/** The hash of a share link holding `json` (deflated, base64url), as the editor writes one. */
export function linkOf(json: string | Buffer, runs = false): string {
  // runs: zlib's run-length strategy, as fast on 200 MiB of one byte and as small
  const options = runs ? { level: 9, strategy: constants.Z_RLE } : { level: 9 };
  return `#z=${deflateRawSync(json, options).toString('base64url')}`;
}

const STYLE = JSON.stringify(defaultStyle());

/** The JSON of a valid figure holding one polyline of `n` points, 10 x 6 units of 1 cm. */
export function pointsJson(n: number): Buffer {
  const period = 1500;
  const one: string[] = [];
  for (let k = 0; k < period; k++) one.push(`${((k * 7919) % 1000) / 100},${((k * 104729) % 600) / 100}`);
  const block = Buffer.from(one.join(',') + ',');
  const head = Buffer.from(
    '{"version":1,"width":{"value":10,"unit":"PSunit"},"height":{"value":6,"unit":"PSunit"},' +
      '"unit":{"value":1,"unit":"truecm"},"origin":[0,0],"items":[{"type":"polyline","closed":false,"points":[',
  );
  const parts: Buffer[] = [head];
  for (let i = 0; i + period <= n; i += period) parts.push(block);
  const rest = n % period;
  if (rest) parts.push(Buffer.from(one.slice(0, rest).join(',') + ','));
  parts.push(Buffer.from(`0,0],"style":${STYLE}}]}`)); // the last point closes the list
  return Buffer.concat(parts);
}

/** A share link of a figure of `n` (+1) points. */
export function pointsLink(n: number): string {
  return linkOf(pointsJson(n - 1));
}

/** A link whose 272 KB inflate to 200 MiB: a label's text of spaces, never ending. */
export function bombLink(mib = 200): string {
  const head = Buffer.from('{"version":1,"items":[{"type":"label","align":"center","x":0,"y":0,"text":"');
  return linkOf(Buffer.concat([head, Buffer.alloc(mib * 1024 * 1024, 32)]), true);
}

/** `text` with one to three random edits (a character replaced, removed or inserted from `alphabet`). */
export function mutateText(text: string, rnd: () => number, alphabet: string): string {
  let t = text;
  for (let m = 1 + Math.floor(rnd() * 3); m > 0; m--) {
    const at = Math.floor(rnd() * t.length);
    const op = rnd();
    const ch = alphabet[Math.floor(rnd() * alphabet.length)];
    t =
      op < 0.4
        ? t.slice(0, at) + ch + t.slice(at + 1)
        : op < 0.7
          ? t.slice(0, at) + t.slice(at + 1)
          : t.slice(0, at) + ch + t.slice(at);
  }
  return t;
}
