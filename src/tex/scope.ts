/**
 * TeX's save stack for the meanings of control sequences and the values of registers
 * (The TeXbook, ch. 9). Meanings are keyed by the control sequence's token, values by a string: a local assignment records the old value in the current group, the end
 * of the group puts it back; a `\global` one is kept through every group end.
 */

interface Entry {
  value: unknown;
  global: boolean;
}

/** @internal */
export class Scope {
  private readonly table = new Map<string | number, Entry>();
  /** Per group level: the keys assigned in it, with the entries they had (undefined: none). */
  private readonly saves: Array<Map<string | number, Entry | undefined> | null> = [];

  get size(): number {
    return this.table.size;
  }

  get level(): number {
    return this.saves.length;
  }

  get(key: string | number): unknown {
    return this.table.get(key)?.value;
  }

  has(key: string | number): boolean {
    return this.table.has(key);
  }

  set(key: string | number, value: unknown, global = false): void {
    if (!global && this.saves.length > 0) {
      const top = this.saves.length - 1;
      const saved = (this.saves[top] ??= new Map());
      // the first local assignment in a group saves; later ones would save the group's own value
      if (!saved.has(key)) saved.set(key, this.table.get(key));
    }
    this.table.set(key, { value, global });
  }

  enter(): void {
    this.saves.push(null);
  }

  leave(): void {
    const saved = this.saves.pop();
    if (!saved) return;
    for (const [key, old] of saved) {
      // a value assigned \global stays; otherwise the group's end restores what was before
      if (this.table.get(key)?.global) continue;
      if (old === undefined) this.table.delete(key);
      else this.table.set(key, old);
    }
  }

  /** Leaves groups until `level` remain. */
  leaveTo(level: number): void {
    while (this.saves.length > level) this.leave();
  }
}
