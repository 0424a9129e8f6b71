/** Deep copy and deep equality of plain figure data. */
import type { Figure, Item } from './types.js';

/**
 * A deep copy of plain data (objects, arrays, numbers, strings, booleans, null).
 * Properties whose value is `undefined` are left out, as JSON would.
 */
export function deepClone<T>(x: T): T {
  if (Array.isArray(x)) return x.map(deepClone) as T;
  if (typeof x === 'object' && x !== null) {
    const out: Record<string, unknown> = {};
    for (const k of Object.keys(x)) {
      const v = (x as Record<string, unknown>)[k];
      if (v === undefined) continue;
      // an own "__proto__" (JSON.parse makes one) is copied as data, never set as the prototype
      if (k === '__proto__')
        Object.defineProperty(out, k, { value: deepClone(v), enumerable: true, writable: true, configurable: true });
      else out[k] = deepClone(v);
    }
    return out as T;
  }
  return x;
}

/** A deep copy of a figure. */
export function cloneFigure(f: Figure): Figure {
  return deepClone(f);
}

/** A deep copy of an item. */
export function cloneItem<T extends Item>(item: T): T {
  return deepClone(item);
}

/**
 * Deep equality of plain data; a property set to `undefined` equals a missing one,
 * numbers compare with `Object.is` except that 0 equals -0.
 */
export function deepEqual(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (typeof a === 'number' && typeof b === 'number') return Number.isNaN(a) && Number.isNaN(b);
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  if (Array.isArray(a)) {
    const bb = b as unknown[];
    if (a.length !== bb.length) return false;
    for (let i = 0; i < a.length; i++) if (!deepEqual(a[i], bb[i])) return false;
    return true;
  }
  const ao = a as Record<string, unknown>;
  const bo = b as Record<string, unknown>;
  const ka = Object.keys(ao).filter((k) => ao[k] !== undefined);
  const kb = Object.keys(bo).filter((k) => bo[k] !== undefined);
  if (ka.length !== kb.length) return false;
  for (const k of ka) if (!deepEqual(ao[k], bo[k])) return false;
  return true;
}

/** Whether two figures are equal as data. */
export function figuresEqual(a: Figure, b: Figure): boolean {
  return deepEqual(a, b);
}
