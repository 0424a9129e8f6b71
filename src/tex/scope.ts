/**
 * TeX's save stack for the meanings of control sequences and the values of registers
 * (The TeXbook, ch. 9). Meanings are kept by the control sequence's index (an array: looking
 * one up is the reader's most frequent step), values by a string key. A local assignment
 * records the old entry in the current group, the end of the group puts it back; a `\global`
 * one is kept through every group end.
 */

interface Entry {
  value: unknown;
  global: boolean;
}

/** @internal */
export class Scope {
  private readonly meanings: Array<Entry | undefined> = [];
  private readonly values = new Map<string, Entry>();
  /**
   * Per group level: the entries assigned in it (a number is an index into `meanings`, a
   * string a key into `values`) with what they had; null while nothing is.
   */
  private readonly saves: Array<Map<number | string, Entry | undefined> | null> = [];

  get level(): number {
    return this.saves.length;
  }

  /** The meaning of the control sequence of index `id`. */
  meaning(id: number): unknown {
    return this.meanings[id]?.value;
  }

  hasMeaning(id: number): boolean {
    return this.meanings[id] !== undefined;
  }

  setMeaning(id: number, value: unknown, global = false): void {
    while (this.meanings.length <= id) this.meanings.push(undefined);
    this.save(id, this.meanings[id], global);
    this.meanings[id] = { value, global };
  }

  /** The value kept under `key` (a register, a parameter). */
  value(key: string): unknown {
    return this.values.get(key)?.value;
  }

  setValue(key: string, value: unknown, global = false): void {
    this.save(key, this.values.get(key), global);
    this.values.set(key, { value, global });
  }

  private save(key: number | string, old: Entry | undefined, global: boolean): void {
    if (global || this.saves.length === 0) return;
    const top = this.saves.length - 1;
    const saved = (this.saves[top] ??= new Map());
    // the first local assignment in a group saves; later ones would save the group's own value
    if (!saved.has(key)) saved.set(key, old);
  }

  enter(): void {
    this.saves.push(null);
  }

  leave(): void {
    const saved = this.saves.pop();
    if (!saved) return;
    for (const [key, old] of saved) {
      // a value assigned \global stays; otherwise the group's end restores what was before
      if (typeof key === 'number') {
        if (!this.meanings[key]?.global) this.meanings[key] = old;
      } else if (!this.values.get(key)?.global) {
        if (old === undefined) this.values.delete(key);
        else this.values.set(key, old);
      }
    }
  }

  /** Leaves groups until `level` remain. */
  leaveTo(level: number): void {
    while (this.saves.length > level) this.leave();
  }
}
