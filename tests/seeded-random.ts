/**
 * The tests' one seeded PRNG (mulberry32): `mulberry32(seed)` returns a function giving floats
 * in [0, 1), the same sequence for the same seed on every machine, so that a failing random case
 * can be replayed from its seed. The helper files of each test folder re-export it.
 */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
