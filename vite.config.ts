/**
 * The editor's site: `npm start` serves public/index.html (which loads src/editor/main.ts) with
 * Vite's dev server; `npm run build:site` writes a static site with relative asset paths to
 * dist/site, which works from any static file server (or a subfolder of one).
 * scripts/build-editor-html.ts builds the same page with these settings into one file.
 */
import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('./public', import.meta.url));
const outDir = fileURLToPath(new URL('./dist/site', import.meta.url));
const projectRoot = fileURLToPath(new URL('.', import.meta.url));

export default defineConfig({
  root,
  base: './',
  // public/ is the page's root, not a folder of files to copy verbatim: assets are imported.
  publicDir: false,
  // index.html loads /src/editor/main.ts: that is the project's src/, outside the page root.
  resolve: { alias: [{ find: /^\/src\//, replacement: `${projectRoot}src/` }] },
  server: { fs: { allow: [projectRoot] }, host: 'localhost' },
  preview: { host: 'localhost' },
  build: {
    outDir,
    emptyOutDir: true,
    target: 'es2022',
    assetsInlineLimit: 0,
    // One chunk and no dynamic imports: the modulepreload polyfill would be dead weight.
    modulePreload: { polyfill: false },
    reportCompressedSize: true,
  },
});
