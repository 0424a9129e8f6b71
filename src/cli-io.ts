/**
 * The command line's contact with the operating system: reading the inputs, saying what an OS
 * error means in words (`cannot read x.tex: no such file or directory`), and standard output,
 * which must not silently swallow what the command writes.
 * @internal
 */
import { fstatSync, readFileSync, statSync, writeSync } from 'node:fs';
import type { Diagnostic } from './tex/index.js';

/** Thrown to end the command with an exit status (the message has been printed). */
export class Exit extends Error {
  constructor(readonly status: number) {
    super(`exit ${status}`);
  }
}

/** Exit statuses: the input holds errors; bad usage or a file that cannot be read or written. */
export const INPUT_ERROR = 1;
export const USAGE_ERROR = 2;

export const err = (s: string) => void process.stderr.write(s);

// The words of strerror(3) for the errors a user meets with files; others fall back to Node's text.
const OS_ERRORS: Record<string, string> = {
  ENOENT: 'no such file or directory',
  EACCES: 'permission denied',
  EPERM: 'operation not permitted',
  EISDIR: 'is a directory',
  ENOTDIR: 'not a directory',
  ENOSPC: 'no space left on device',
  EDQUOT: 'disk quota exceeded',
  EROFS: 'read-only file system',
  ELOOP: 'too many levels of symbolic links',
  ENAMETOOLONG: 'file name too long',
  EMFILE: 'too many open files',
  EBUSY: 'device or resource busy',
  EIO: 'input/output error',
  EBADF: 'bad file descriptor',
  EFBIG: 'file too large',
};

/**
 * An error from `fs` in words: `no such file or directory` for ENOENT, and for a code not in
 * the table the text of Node's message (`EXDEV: cross-device link not permitted, rename ...`
 * gives `cross-device link not permitted`).
 */
export function describeOSError(e: unknown): string {
  const { code, message } = e as NodeJS.ErrnoException;
  if (code && OS_ERRORS[code]) return OS_ERRORS[code];
  const m = /^[A-Z0-9]+: ([^,]+)/.exec(String(message));
  return m ? m[1] : String(message ?? e);
}

/** The name an input is shown by in messages (`<stdin>` for `-`). */
export const inputName = (file: string) => (file === '-' ? '<stdin>' : file);

/**
 * Reads an input file (`-`: standard input) as bytes, or ends the command saying why it cannot.
 * Its encoding is the TeX reader's to find (or `--encoding`'s to say).
 */
export function readInput(file: string): { name: string; bytes: Uint8Array } {
  try {
    return { name: inputName(file), bytes: readFileSync(file === '-' ? 0 : file) };
  } catch (e) {
    err(`pspictures: cannot read ${inputName(file)}: ${describeOSError(e)}\n`);
    throw new Exit(USAGE_ERROR);
  }
}

/** Prints diagnostics as `FILE:LINE:COL: message` (warnings `... warning: message`); returns the errors. */
export function printDiagnostics(name: string, diagnostics: readonly Diagnostic[]): number {
  let errors = 0;
  for (const d of diagnostics) {
    if (d.severity === 'error') errors++;
    err(`${name}:${d.line}:${d.column}: ${d.severity === 'error' ? '' : 'warning: '}${d.message}\n`);
  }
  return errors;
}

/**
 * Whether standard output was closed when the command started (`pspictures ... >&-`). Node
 * then opens /dev/null read-write in its place, so every write would succeed into nothing; a
 * shell's `>/dev/null` opens it write-only. Linux shows the open mode in /proc; elsewhere this
 * cannot be told and is false. A parent that hands over /dev/null opened read-write (Python's
 * `subprocess.DEVNULL`, Node's `stdio: 'ignore'`) looks the same.
 */
export function stdoutClosed(): boolean {
  try {
    const fd = fstatSync(1);
    const devnull = statSync('/dev/null');
    if (!fd.isCharacterDevice() || fd.rdev !== devnull.rdev) return false;
    const flags = /^flags:\s*(\d+)/m.exec(readFileSync('/proc/self/fdinfo/1', 'utf8'));
    return flags !== null && (parseInt(flags[1], 8) & 3) === 2; // O_ACCMODE == O_RDWR
  } catch {
    return false;
  }
}

/**
 * What an output holds: text (written as UTF-8), bytes as they are, or a function that writes
 * it chunk by chunk into the sink it is given (a writer's streamed output, `output: sink`).
 */
export type Content = string | Uint8Array | ((sink: (chunk: Uint8Array) => void) => void);

/**
 * Thrown by a Content function that cannot make its text for a reason of its own (not the
 * file system's): the write stops, what was begun is removed, and the message is printed as it is.
 */
export class ContentError extends Error {}

/** Waits `ms` milliseconds without returning to the event loop. */
const sleep = (ms: number) => Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, ms);

/**
 * Writes all of `bytes` to `fd`, however few bytes each write takes, telling `wrote` each
 * write's count. A descriptor that would block (standard output into a pipe, which Node makes
 * non-blocking, and a slow reader) is waited for: a short sleep, doubled while it stays full,
 * up to 16 ms.
 */
export function writeAll(fd: number, bytes: Uint8Array, wrote?: (n: number) => void): void {
  let wait = 0.05;
  for (let at = 0; at < bytes.length;) {
    try {
      const n = writeSync(fd, bytes, at);
      at += n;
      wrote?.(n);
      wait = 0.05;
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code !== 'EAGAIN') throw e;
      sleep(wait);
      wait = Math.min(16, 2 * wait);
    }
  }
}

/**
 * Writes `content` to `fd`: text and bytes at once, a function's chunks as it hands them over
 * (one buffer reused, nothing held). `wrote` learns each write's count, for a message after a
 * failure part way.
 */
export function writeContent(fd: number, content: Content, wrote?: (n: number) => void): void {
  const write = (chunk: Uint8Array) => writeAll(fd, chunk, wrote);
  if (typeof content === 'function') content(write);
  else write(typeof content === 'string' ? Buffer.from(content, 'utf8') : content);
}

/** Writes text to standard output (help, summaries: a reader may discard them). */
export const out = (s: string) => void process.stdout.write(s);

/**
 * Writes a command's product to standard output, refusing (exit status 2) when standard output
 * is closed: the product would be lost with a status saying it was written. A streamed product
 * goes out chunk by chunk as it is made, so a write that fails part way (a full disk) leaves
 * what went out: the message says how much, and the status is 2 (1 for a ContentError). A
 * reader that stops early (EPIPE) ends it quietly, as `watchStdout` does.
 */
export function outProduct(content: Content): void {
  if (stdoutClosed()) {
    err('pspictures: cannot write to standard output: it is closed (give -o FILE, or >/dev/null to discard)\n');
    throw new Exit(USAGE_ERROR);
  }
  let written = 0;
  try {
    writeContent(1, content, (n) => (written += n));
  } catch (e) {
    if ((e as NodeJS.ErrnoException).code === 'EPIPE') return;
    const part = written > 0 ? ` (the first ${written} bytes were written)` : '';
    if (e instanceof ContentError) {
      err(`${e.message}${part}\n`);
      throw new Exit(INPUT_ERROR);
    }
    if (!(e as NodeJS.ErrnoException).code) throw e;
    err(`pspictures: cannot write to standard output: ${describeOSError(e)}${part}\n`);
    throw new Exit(USAGE_ERROR);
  }
}

/**
 * Standard output that fails later (a full disk, a broken device) ends the command with status
 * 2 and says why. A reader that stops early (`pspictures convert ... | head`) closes the pipe:
 * that ends quietly with the command's own status, as other command-line tools do.
 */
export function watchStdout(): void {
  process.stdout.on('error', (e: NodeJS.ErrnoException) => {
    if (e.code === 'EPIPE') process.exit(typeof process.exitCode === 'number' ? process.exitCode : 0);
    err(`pspictures: cannot write to standard output: ${describeOSError(e)}\n`);
    process.exit(USAGE_ERROR);
  });
}
