// Output that can never destroy work (issue 10): files are written all or none through a
// temporary file and a rename, a symbolic link is written through, standard output that is
// closed or failing is an error, and --scale/--margin outside their range are usage errors.
// Each case uses the attack input: a write made to fail half way, and the old files checked.
import { describe, it, expect, beforeAll } from 'vitest';
import {
  chmodSync,
  chownSync,
  existsSync,
  lstatSync,
  mkdirSync,
  mkdtempSync,
  readFileSync,
  readdirSync,
  readlinkSync,
  statSync,
  symlinkSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { parse } from '../../src/tex/index.js';
import { exportFigure } from '../../src/export/index.js';
import { IS_ROOT, compileCli, runCli, runCliUnprivileged, runShell } from './helpers.js';

const ONE = String.raw`\PSpicture{4\PSunit}{3\PSunit}\spline{0 0 1 2 3 1}\endPSpicture`;
const TWO = String.raw`\PSpicture{4\PSunit}{3\PSunit}\PSline{0 0 1 1}\endPSpicture
\PSpicture{4\PSunit}{3\PSunit}\PScircle{2 1.5 1}\endPSpicture`;

let cli = '';
let work = '';
let n = 0;
/** A new empty folder open to every user, with one.tex and two.tex in it. */
function folder(): string {
  const dir = join(work, `case-${++n}`);
  mkdirSync(dir);
  chmodSync(dir, 0o777);
  writeFileSync(join(dir, 'one.tex'), ONE);
  writeFileSync(join(dir, 'two.tex'), TWO);
  return dir;
}
const svg = (tex: string, k = 0) => exportFigure(parse(tex).figures[k], 'svg');
const read = (dir: string, f: string) => readFileSync(join(dir, f), 'utf8');

beforeAll(() => {
  cli = compileCli();
  work = mkdtempSync(join(tmpdir(), 'pspictures-write-'));
  chmodSync(work, 0o777);
}, 120_000);

describe('all or none', () => {
  it('a rename failing half way (the second target is a directory) puts the first old file back', () => {
    const dir = folder();
    writeFileSync(join(dir, 'pics-1.svg'), 'old picture 1\n');
    mkdirSync(join(dir, 'pics-2.svg'));
    const r = runCli(cli, dir, ['convert', 'two.tex', '-o', 'pics.svg']);
    expect(r.status).toBe(2);
    expect(r.stderr).toBe('pspictures: cannot write pics-2.svg: is a directory\n');
    expect(read(dir, 'pics-1.svg')).toBe('old picture 1\n');
    expect(readdirSync(dir).sort()).toEqual(['one.tex', 'pics-1.svg', 'pics-2.svg', 'two.tex']);
  });

  it('a new file written before the failure is removed again', () => {
    const dir = folder();
    mkdirSync(join(dir, 'pics-2.svg'));
    const r = runCli(cli, dir, ['convert', 'two.tex', '-o', 'pics.svg']);
    expect(r.status).toBe(2);
    expect(readdirSync(dir).sort()).toEqual(['one.tex', 'pics-2.svg', 'two.tex']);
  });

  it('several inputs into a folder: a failure at the last leaves every old file whole and no new one', () => {
    const dir = folder();
    mkdirSync(join(dir, 'out'));
    writeFileSync(join(dir, 'out/one.svg'), 'old one\n');
    mkdirSync(join(dir, 'out/two-2.svg'));
    const r = runCli(cli, dir, ['convert', 'one.tex', 'two.tex', '-t', 'svg', '-o', 'out/']);
    expect(r.status).toBe(2);
    expect(r.stderr).toBe('pspictures: cannot write out/two-2.svg: is a directory\n');
    expect(readdirSync(join(dir, 'out')).sort()).toEqual(['one.svg', 'two-2.svg']);
    expect(read(dir, 'out/one.svg')).toBe('old one\n');
  });

  it('a folder created for the output is removed again when a write fails', () => {
    const dir = folder();
    // a 255-byte input name (the longest a folder takes) gives a 256-byte .tikz name
    const long = 'p'.repeat(251);
    writeFileSync(join(dir, `${long}.tex`), ONE);
    const r = runCli(cli, dir, ['convert', 'one.tex', `${long}.tex`, '-t', 'tikz', '-o', 'made/sub/']);
    expect(r.status).toBe(2);
    expect(r.stderr).toBe(`pspictures: cannot write made/sub/${long}.tikz: file name too long\n`);
    expect(existsSync(join(dir, 'made'))).toBe(false);
    const denied = folder();
    mkdirSync(join(denied, 'ro'));
    chmodSync(join(denied, 'ro'), 0o555);
    const f = runCliUnprivileged(cli, denied, ['convert', 'one.tex', 'two.tex', '-t', 'svg', '-o', 'ro/made/']);
    expect(f.status).toBe(2);
    expect(f.stderr).toBe('pspictures: cannot write ro/made/: permission denied\n');
    expect(readdirSync(join(denied, 'ro'))).toEqual([]);
  });

  it('a long output name still gets its temporary file', () => {
    const dir = folder();
    const name = `${'q'.repeat(250)}.svg`;
    const r = runCli(cli, dir, ['convert', 'one.tex', '-o', name]);
    expect(r.status, r.stderr).toBe(0);
    expect(read(dir, name)).toBe(svg(ONE));
  });

  it('a read-only folder: permission denied, the old file whole, no temporary file left', () => {
    const dir = folder();
    mkdirSync(join(dir, 'ro'));
    writeFileSync(join(dir, 'ro/out.svg'), 'old\n');
    chmodSync(join(dir, 'ro/out.svg'), 0o666);
    chmodSync(join(dir, 'ro'), 0o555);
    const r = runCliUnprivileged(cli, dir, ['convert', 'one.tex', '-o', 'ro/out.svg']);
    expect(r.status).toBe(2);
    expect(r.stderr).toBe('pspictures: cannot write ro/out.svg: permission denied\n');
    expect(read(dir, 'ro/out.svg')).toBe('old\n');
    expect(readdirSync(join(dir, 'ro'))).toEqual(['out.svg']);
  });

  it('a successful write replaces the file whole, keeps its mode, and leaves nothing beside it', () => {
    const dir = folder();
    writeFileSync(join(dir, 'out.svg'), 'x'.repeat(100_000));
    chmodSync(join(dir, 'out.svg'), 0o640);
    const r = runCli(cli, dir, ['convert', 'one.tex', '-o', 'out.svg']);
    expect(r.status, r.stderr).toBe(0);
    expect(read(dir, 'out.svg')).toBe(svg(ONE));
    expect(statSync(join(dir, 'out.svg')).mode & 0o777).toBe(0o640);
    expect(readdirSync(dir).sort()).toEqual(['one.tex', 'out.svg', 'two.tex']);
  });

  it.skipIf(!IS_ROOT)("root replacing another user's file keeps its owner", () => {
    const dir = folder();
    writeFileSync(join(dir, 'theirs.svg'), 'old\n');
    chownSync(join(dir, 'theirs.svg'), 65534, 65534);
    expect(runCli(cli, dir, ['convert', 'one.tex', '-o', 'theirs.svg']).status).toBe(0);
    const st = statSync(join(dir, 'theirs.svg'));
    expect([st.uid, st.gid]).toEqual([65534, 65534]);
    expect(read(dir, 'theirs.svg')).toBe(svg(ONE));
  });
});

describe('-o through a symbolic link', () => {
  it("writes the link's target; the link stays a link", () => {
    const dir = folder();
    mkdirSync(join(dir, 'real'));
    writeFileSync(join(dir, 'real/pic.svg'), 'old\n');
    symlinkSync('real/pic.svg', join(dir, 'link.svg'));
    const r = runCli(cli, dir, ['convert', 'one.tex', '-o', 'link.svg']);
    expect(r.status, r.stderr).toBe(0);
    expect(lstatSync(join(dir, 'link.svg')).isSymbolicLink()).toBe(true);
    expect(readlinkSync(join(dir, 'link.svg'))).toBe('real/pic.svg');
    expect(read(dir, 'real/pic.svg')).toBe(svg(ONE));
    expect(readdirSync(join(dir, 'real'))).toEqual(['pic.svg']);
  });

  it('a dangling link creates its target; --help says links are written through', () => {
    const dir = folder();
    symlinkSync('made.svg', join(dir, 'dangling.svg'));
    expect(runCli(cli, dir, ['convert', 'one.tex', '-o', 'dangling.svg']).status).toBe(0);
    expect(read(dir, 'made.svg')).toBe(svg(ONE));
    expect(lstatSync(join(dir, 'dangling.svg')).isSymbolicLink()).toBe(true);
    expect(runCli(cli, dir, ['convert', '--help']).stdout).toMatch(
      /A symbolic link is\s+written through: the file it points to is replaced, and the link stays/,
    );
  });

  it('a link to an input counts as the input', () => {
    const dir = folder();
    symlinkSync('one.tex', join(dir, 'alias.tex'));
    const r = runCli(cli, dir, ['convert', 'one.tex', '-t', 'tex', '-o', 'alias.tex']);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/alias\.tex would replace the input one\.tex/);
    expect(read(dir, 'one.tex')).toBe(ONE);
  });
});

describe('standard output closed or failing', () => {
  it('closed (>&-): convert says so, exit 2, not 0 with nothing written', () => {
    const dir = folder();
    const r = runShell(cli, dir, 'eval "$CLI" convert one.tex -t svg >&-');
    expect(r.status).toBe(2);
    expect(r.stderr).toBe(
      'pspictures: cannot write to standard output: it is closed (give -o FILE, or >/dev/null to discard)\n',
    );
    // check's product is its status: with its summary discarded it still tells
    expect(runShell(cli, dir, 'eval "$CLI" check one.tex >&-').status).toBe(0);
    expect(runShell(cli, dir, 'eval "$CLI" check one.tex two.tex nope.tex >&-').status).toBe(2);
  });

  it('failing (/dev/full): an error naming it, exit 2; /dev/null is fine', () => {
    const dir = folder();
    const full = runShell(cli, dir, 'eval "$CLI" convert one.tex -t svg >/dev/full');
    expect(full.status).toBe(2);
    expect(full.stderr).toBe('pspictures: cannot write to standard output: no space left on device\n');
    const nul = runShell(cli, dir, 'eval "$CLI" convert one.tex -t svg >/dev/null');
    expect(nul.status).toBe(0);
    expect(nul.stderr).toBe('');
  });
});

describe('--scale and --margin outside a sane range', () => {
  it('are usage errors naming the range; nothing is written', () => {
    const dir = folder();
    const cases: [string, string, string][] = [
      ['scale', '1e300', 'above 0 and at most 1000'],
      ['scale', '-2', 'above 0 and at most 1000'],
      ['scale', 'NaN', 'above 0 and at most 1000'],
      ['scale', 'Infinity', 'above 0 and at most 1000'],
      ['scale', '0x10', 'above 0 and at most 1000'],
      ['scale', '1000.5', 'above 0 and at most 1000'],
      ['margin', '1e300', 'from 0 to 1000'],
      ['margin', '-0.5', 'from 0 to 1000'],
      ['margin', 'NaN', 'from 0 to 1000'],
      ['margin', '', 'from 0 to 1000'],
    ];
    for (const [option, value, range] of cases) {
      const r = runCli(cli, dir, ['convert', 'one.tex', '-o', 'x.svg', `--${option}`, value]);
      expect(r.status, `${option} ${value}`).toBe(2);
      expect(r.stderr).toContain(`pspictures: --${option} needs a number ${range}, got "${value}"`);
    }
    expect(existsSync(join(dir, 'x.svg'))).toBe(false);
  });

  it('the ends of the range and exponent notation are accepted', () => {
    const dir = folder();
    const figure = parse(ONE).figures[0];
    for (const [scale, margin] of [
      ['1000', '0'],
      ['1e-3', '1000'],
      ['2.5', '.5'],
    ]) {
      const r = runCli(cli, dir, ['convert', 'one.tex', '-t', 'svg', '--scale', scale, '--margin', margin]);
      expect(r.status, `${scale} ${margin}: ${r.stderr}`).toBe(0);
      expect(r.stdout).toBe(exportFigure(figure, 'svg', { scale: Number(scale), margin: Number(margin) }));
    }
  });
});

describe('-o naming a device', () => {
  it('/dev/null is written in place, never replaced by a file; /dev/full fails with its reason', () => {
    const dir = folder();
    const r = runCli(cli, dir, ['convert', 'one.tex', '-t', 'svg', '-o', '/dev/null']);
    expect(r.status, r.stderr).toBe(0);
    expect(statSync('/dev/null').isCharacterDevice()).toBe(true);
    const full = runCli(cli, dir, ['convert', 'one.tex', '-t', 'svg', '-o', '/dev/full']);
    expect(full.status).toBe(2);
    expect(full.stderr).toBe('pspictures: cannot write /dev/full: no space left on device\n');
    expect(statSync('/dev/full').isCharacterDevice()).toBe(true);
  });

  it('/dev/stdout into a pipe gets the picture', () => {
    const dir = folder();
    const r = runShell(cli, dir, 'eval "$CLI" convert one.tex -t svg -o /dev/stdout | cat');
    expect(r.status, r.stderr).toBe(0);
    expect(r.stdout).toBe(svg(ONE));
  });
});
