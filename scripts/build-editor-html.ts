// Builds the editor as one HTML file that works opened straight from disk (file://), where a
// browser fetches no module script, chunk or asset: Vite builds the site with the exporters'
// chunk inlined into the one script and every asset (the examples' TeX, pspictures.sty, the
// labels' web font) as a data: URL, and this script puts the script and the style sheet into the page, allowed by
// their hashes in a Content-Security-Policy (no 'unsafe-inline' or 'unsafe-eval' for scripts).
//   npx tsx scripts/build-editor-html.ts [OUT]     (OUT defaults to dist/pspictures-editor.html)
import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const ROOT = resolve(import.meta.dirname, '..');

const sha256 = (text: string) => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;

/**
 * The policy of the single file: nothing from anywhere but what it holds. Style attributes
 * (the points table positions its rows by them) stay allowed; style elements need the hash
 * where a browser knows style-src-elem. Fonts come from data: URLs only (the labels' web font).
 */
export function singleFilePolicy(script: string, style: string): string {
  return [
    "default-src 'none'",
    `script-src ${sha256(script)}`,
    "style-src 'unsafe-inline'",
    `style-src-elem ${sha256(style)}`,
    'img-src data: blob:',
    'font-src data:',
    'connect-src data:',
    "object-src 'none'",
    "base-uri 'none'",
    "form-action 'none'",
  ].join('; ');
}

/** Text that would end the element it is inlined into, or start a nested script. */
function checkInlinable(text: string, element: 'script' | 'style'): void {
  const bad = element === 'script' ? /<\/?script/i : /<\/style/i;
  const m = bad.exec(text);
  if (m) throw new Error(`the ${element} holds "${m[0]}" at ${m.index}: it cannot be inlined into <${element}>`);
}

/** Builds the single file into `out` and returns its size in bytes. */
export async function buildEditorHtml(out: string): Promise<number> {
  const dir = mkdtempSync(join(tmpdir(), 'pspictures-single-'));
  try {
    await build({
      configFile: join(ROOT, 'vite.config.ts'),
      logLevel: 'warn',
      build: {
        outDir: dir,
        emptyOutDir: true,
        assetsInlineLimit: () => true,
        cssCodeSplit: false,
        reportCompressedSize: false,
        rolldownOptions: { output: { codeSplitting: false } },
      },
    });
    let html = readFileSync(join(dir, 'index.html'), 'utf8');
    const scripts = [...html.matchAll(/<script type="module" crossorigin src="\.\/([^"]+)"><\/script>\n?/g)];
    const styles = [...html.matchAll(/<link rel="stylesheet" crossorigin href="\.\/([^"]+)">\n?/g)];
    if (scripts.length !== 1 || styles.length !== 1 || /<link rel="modulepreload"/.test(html))
      throw new Error(`expected one script and one style sheet in the built page:\n${html}`);
    const script = readFileSync(join(dir, scripts[0][1]), 'utf8');
    const style = readFileSync(join(dir, styles[0][1]), 'utf8');
    checkInlinable(script, 'script');
    checkInlinable(style, 'style');
    const policy = singleFilePolicy(script, style);
    // functions as replacements: a $ in the code must stay a $
    // the site's own policy (script-src 'self') gives way to the one for the inlined code
    html = html
      .replace(/\s*<meta\s+http-equiv="Content-Security-Policy"[^>]*>/i, '')
      .replace(scripts[0][0], () => '')
      .replace(styles[0][0], () => `<style>${style}</style>\n`)
      .replace(
        '<meta charset="utf-8" />',
        (m) => `${m}\n    <meta http-equiv="Content-Security-Policy" content="${policy}" />`,
      )
      .replace('</body>', () => `<script type="module">${script}</script>\n  </body>`);
    writeFileSync(out, html);
    return Buffer.byteLength(html);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const out = resolve(ROOT, process.argv[2] ?? 'dist/pspictures-editor.html');
  const size = await buildEditorHtml(out);
  console.log(`${out}: ${(size / 1024).toFixed(1)} KB`);
}
