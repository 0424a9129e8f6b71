/**
 * The command line's contact with the operating system: reading the inputs, saying what an OS
 * error means in words (`cannot read x.tex: no such file or directory`), and standard output,
 * which must not silently swallow what the command writes.
 * @internal
 */
import { fstatSync, readFileSync, statSync } from 'node:fs';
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

/** Writes text to standard output (help, summaries: a reader may discard them). */
export const out = (s: string) => void process.stdout.write(s);

/**
 * Writes a command's product to standard output, refusing (exit status 2) when standard output
 * is closed: the product would be lost with a status saying it was written.
 */
export function outProduct(s: string | Uint8Array): void {
  if (stdoutClosed()) {
    err('pspictures: cannot write to standard output: it is closed (give -o FILE, or >/dev/null to discard)\n');
    throw new Exit(USAGE_ERROR);
  }
  process.stdout.write(s);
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
