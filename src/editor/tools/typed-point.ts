/**
 * A point typed from the keyboard while drawing: the keys of two numbers (`2 3`, `-1.5, 0.25`)
 * are collected, and Enter takes them. The tools use it so that a keyboard alone places points.
 */
import type { KeyInput } from './tool.js';

/** The characters a typed point is made of. */
const POINT_CHAR = /^[0-9.,\- ]$/;

/** The longest entry kept (two numbers of TeX's range with a few decimals fit easily). */
const MAX_LENGTH = 40;

/** The keys of a typed point, and what the entry shows in the status line. */
export class TypedPoint {
  text = '';

  /** Whether an entry is under way. */
  get active(): boolean {
    return this.text.length > 0;
  }

  /** Feed a key; returns whether it belongs to the entry (the tool then swallows it). */
  key(k: KeyInput): boolean {
    if (k.ctrlKey || k.metaKey || k.altKey) return false;
    if (k.key === 'Backspace' && this.active) {
      this.text = this.text.slice(0, -1);
      return true;
    }
    // a space alone does not start an entry: it pans
    if (!POINT_CHAR.test(k.key) || (!this.active && k.key === ' ')) return false;
    if (this.text.length < MAX_LENGTH) this.text += k.key;
    return true;
  }

  /** The two numbers typed, or a reason they are not a point; the entry is cleared either way. */
  take(): [number, number] | string {
    const t = this.text.trim();
    this.text = '';
    const parts = t.split(/[\s,]+/).filter(Boolean);
    if (parts.length !== 2) return `Type two numbers, x and y (got "${t}")`;
    const v = parts.map(Number);
    if (!v.every(Number.isFinite)) return `Not a point: "${t}"`;
    return [v[0], v[1]];
  }

  clear(): void {
    this.text = '';
  }

  /** The status line while typing. */
  prompt(): string {
    return `Point: ${this.text}_ (x y, then Enter; Escape cancels)`;
  }
}
