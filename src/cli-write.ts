/**
 * Writing the command's output files all or none. Each file is written to a temporary file in
 * its target's folder and renamed over the target, so a reader never sees half a file and a
 * failure leaves the old file whole. With several files, every temporary file is written
 * first; an existing target is kept by a hard link until every rename has succeeded, so a
 * rename failing half way puts back each file already replaced and removes each new one.
 * A target that is a symbolic link is written through: the file it points to is replaced and
 * the link stays, as editors do. A device or FIFO (`-o /dev/null`, `/dev/stdout` into a pipe)
 * cannot be replaced: it is written in place, after the files. A file's content may be a
 * writer's streamed output: it goes into the temporary file chunk by chunk as it is made, so no
 * file's whole text is ever held in memory, and a failure part way still changes nothing.
 * @internal
 */
import {
  closeSync,
  copyFileSync,
  fchmodSync,
  fchownSync,
  fsyncSync,
  linkSync,
  lstatSync,
  mkdirSync,
  openSync,
  readlinkSync,
  renameSync,
  rmdirSync,
  statSync,
  unlinkSync,
} from 'node:fs';
import type { Stats } from 'node:fs';
import { randomBytes } from 'node:crypto';
import { basename, dirname, join, resolve } from 'node:path';
import { ContentError, writeContent, type Content } from './cli-io.js';

/** One file to write. */
export interface OutputFile {
  path: string;
  /**
   * Text is written as UTF-8; bytes (TeX in the encoding its input was read in) as they are; a
   * function's chunks as it makes them.
   */
  content: Content;
}

/**
 * A write that failed: which file, and the OS error (nothing was changed). A ContentError of a
 * file's content is thrown as it is instead.
 */
export class WriteError extends Error {
  constructor(
    readonly path: string,
    override readonly cause: unknown,
  ) {
    super(`cannot write ${path}`);
  }
}

/**
 * The file a write to `path` replaces: `path` itself, or for a symbolic link (or a chain of
 * them, dangling or not) the file it finally points to.
 */
export function writeTarget(path: string): string {
  let target = resolve(path);
  for (let hops = 0; hops < 40; hops++) {
    let link: string;
    try {
      if (!lstatSync(target).isSymbolicLink()) return target;
      link = readlinkSync(target);
    } catch {
      return target; // missing: the write creates it (or says why it cannot)
    }
    target = resolve(dirname(target), link);
  }
  return target; // a loop: opening it reports ELOOP
}

/**
 * A name beside `target` that no other file has: `.name.<random>.<what>`, the name cut short
 * so that a target near the 255-byte limit of a file name still has one.
 */
const sibling = (target: string, what: string) =>
  join(dirname(target), `.${basename(target).slice(0, 100)}.${randomBytes(6).toString('hex')}.${what}`);

function removeQuietly(path: string): void {
  try {
    unlinkSync(path);
  } catch {
    // already gone; nothing of the user's is lost by leaving a stray temporary name
  }
}

/**
 * Writes `text` to a new temporary file beside `target`, with the target's mode and, where the
 * user may give it (root), its owner, so the replaced file keeps both.
 */
function writeTemporary(target: string, content: Content): string {
  const tmp = sibling(target, 'tmp');
  let old: Stats | undefined;
  try {
    old = statSync(target);
  } catch {
    old = undefined;
  }
  const fd = openSync(tmp, 'wx', 0o666);
  try {
    if (old) {
      fchmodSync(fd, old.mode & 0o7777);
      try {
        if (old.uid !== process.getuid?.() || old.gid !== process.getgid?.()) fchownSync(fd, old.uid, old.gid);
      } catch {
        // only root may give a file away: it is then the writer's, as a new file is
      }
    }
    writeContent(fd, content);
    fsyncSync(fd);
    closeSync(fd);
  } catch (e) {
    try {
      closeSync(fd);
    } catch {
      // already closed: the close itself failed
    }
    removeQuietly(tmp);
    throw e;
  }
  return tmp;
}

/** Keeps an existing target under a second name (a hard link, or a copy where links fail). */
function keepOld(target: string): string | null {
  try {
    if (!lstatSync(target).isFile()) return null;
  } catch {
    return null; // no old file to keep
  }
  const old = sibling(target, 'old');
  try {
    linkSync(target, old);
  } catch {
    copyFileSync(target, old);
  }
  return old;
}

/** Whether `path` names a device, FIFO or socket (following links): written in place, not replaced. */
function isSpecial(path: string): boolean {
  try {
    const st = statSync(path);
    return !st.isFile() && !st.isDirectory();
  } catch {
    return false;
  }
}

/**
 * Writes every file or none: on failure, every target is as it was (old files whole, no new
 * file) and a `WriteError` names the file that failed. Devices and FIFOs are written last, in
 * place (what went into one cannot be taken back).
 */
export function writeAllOrNone(files: readonly OutputFile[]): void {
  replaceAll(files.filter((f) => !isSpecial(f.path)));
  for (const f of files.filter((f) => isSpecial(f.path))) {
    try {
      const fd = openSync(f.path, 'w');
      try {
        writeContent(fd, f.content);
      } finally {
        closeSync(fd);
      }
    } catch (e) {
      throw e instanceof ContentError ? e : new WriteError(f.path, e);
    }
  }
}

/** Replaces the regular files (or creates them) all or none, through temporary files. */
function replaceAll(files: readonly OutputFile[]): void {
  const targets = files.map((f) => writeTarget(f.path));
  const temps: string[] = [];
  const olds: (string | null)[] = [];
  let renamed = 0;
  let at = 0;
  try {
    for (; at < files.length; at++) temps.push(writeTemporary(targets[at], files[at].content));
    for (at = 0; at < files.length; at++) olds.push(keepOld(targets[at]));
    for (at = 0; at < files.length; at++, renamed++) renameSync(temps[at], targets[at]);
  } catch (e) {
    for (let j = 0; j < renamed; j++) {
      try {
        if (olds[j]) renameSync(olds[j]!, targets[j]);
        else unlinkSync(targets[j]);
      } catch {
        // the folder changed under us: the kept old file stays beside the target
      }
    }
    for (const t of temps.slice(renamed)) removeQuietly(t);
    for (const o of olds.slice(renamed)) if (o) removeQuietly(o);
    throw e instanceof ContentError ? e : new WriteError(files[Math.min(at, files.length - 1)].path, e);
  }
  for (const o of olds) if (o) removeQuietly(o);
}

/**
 * Creates the folder `dir` (and missing parents) and returns a function that removes what it
 * created, for a write that then fails.
 */
export function makeFolder(dir: string): () => void {
  const first = mkdirSync(dir, { recursive: true });
  return () => {
    if (first === undefined) return;
    for (let d = resolve(dir); d.length >= first.length; d = dirname(d)) {
      try {
        rmdirSync(d);
      } catch {
        return; // not empty: something else is in it
      }
    }
  };
}
