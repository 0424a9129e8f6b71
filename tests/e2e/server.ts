/** A static file server for the built site (dist/site), on a free port: what any static host does. */
import { createServer } from 'node:http';
import type { Server } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.sty': 'text/plain; charset=utf-8',
  '.tex': 'text/plain; charset=utf-8',
  '.json': 'application/json',
  '.png': 'image/png',
};

/**
 * `isolate` sends the cross-origin isolation headers (COOP and COEP): the page is then
 * `crossOriginIsolated`, and Chromium's `performance.now()` resolves 5 us instead of 100 us,
 * which the benchmark needs to time sub-millisecond frames. The tests serve without them, as an
 * ordinary static host does.
 */
export async function serveStatic(
  root: string,
  opts: { isolate?: boolean } = {},
): Promise<{ url: string; close: () => Promise<void>; server: Server }> {
  const isolation = opts.isolate
    ? { 'cross-origin-opener-policy': 'same-origin', 'cross-origin-embedder-policy': 'require-corp' }
    : {};
  const server = createServer(async (req, res) => {
    try {
      const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
      let file = normalize(join(root, path));
      if (!file.startsWith(normalize(root))) {
        res.writeHead(403).end();
        return;
      }
      if ((await stat(file).catch(() => null))?.isDirectory()) file = join(file, 'index.html');
      const body = await readFile(file);
      res
        .writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', ...isolation })
        .end(body);
    } catch {
      res.writeHead(404).end('not found');
    }
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const addr = server.address();
  const port = typeof addr === 'object' && addr ? addr.port : 0;
  return { url: `http://127.0.0.1:${port}/`, server, close: () => new Promise((r) => server.close(() => r())) };
}
