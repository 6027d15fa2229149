// A small static server for the calculator: `/` redirects to /web/, and
// /web/ is the page as built (dist/page/, see scripts/build-page.mjs: one
// HTML file with its style, script and WASM inside, and its two workers,
// file-worker.js and extras-worker.js). Nothing else is served.
// Used by ./scripts/serve, the browser tests and scripts/page-budget.
import http from 'node:http';
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';

const root = fileURLToPath(new URL('..', import.meta.url));
const page = join(root, 'dist', 'page') + sep;
const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.json': 'application/json',
  '.png': 'image/png',
};

const SECURITY_HEADERS = { 'x-content-type-options': 'nosniff', 'referrer-policy': 'no-referrer' };

/**
 * The page's own Content-Security-Policy (the <meta> scripts/build-page.mjs
 * writes, with the hashes of its inline script and style), sent as a header
 * too, plus frame-ancestors 'none', which only a header can set.
 */
export function pagePolicy(html) {
  const m = /<meta http-equiv="Content-Security-Policy" content="([^"]*)">/.exec(html.toString('utf8'));
  return `${m ? m[1] : "default-src 'none'"}; frame-ancestors 'none'`;
}

/**
 * The page's workers (dist/page/file-worker.js, extras-worker.js) run under
 * their own policy, the one their response carries: nothing to fetch,
 * connect or import; WebAssembly allowed (the file converter instantiates
 * the page's compiled module, the extras the package's own); a second
 * worker of the same file (a large file is converted in two halves).
 */
export const WORKER_POLICY = "default-src 'none'; script-src 'wasm-unsafe-eval'; worker-src 'self'";

export function startServer({ port = 8000, host = '127.0.0.1' } = {}) {
  const server = http.createServer(async (req, res) => {
    try {
      let path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
      if (path === '/' || path === '/index.html' || path === '/web') {
        res.writeHead(302, { location: '/web/' });
        res.end();
        return;
      }
      if (path.endsWith('/')) path += 'index.html';
      if (!path.startsWith('/web/')) throw Object.assign(new Error('not served'), { code: 'ENOENT' });
      const file = normalize(join(page, path.slice('/web/'.length)));
      if (!file.startsWith(page)) throw Object.assign(new Error('not served'), { code: 'ENOENT' });
      const body = await readFile(file);
      res.writeHead(200, {
        'content-type': TYPES[extname(file)] ?? 'application/octet-stream',
        'cache-control': 'no-cache',
        ...SECURITY_HEADERS,
        ...(extname(file) === '.html' ? { 'content-security-policy': pagePolicy(body) } : {}),
        ...(extname(file) === '.js' ? { 'content-security-policy': WORKER_POLICY } : {}),
      });
      res.end(body);
    } catch (e) {
      res.writeHead(e.code === 'ENOENT' || e.code === 'EISDIR' ? 404 : 500, { 'content-type': 'text/plain', ...SECURITY_HEADERS });
      res.end(e.code === 'ENOENT' || e.code === 'EISDIR' ? 'not found\n' : 'server error\n');
    }
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => resolve(server));
  });
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const { values } = parseArgs({ options: { port: { type: 'string', default: '8000' }, host: { type: 'string', default: '127.0.0.1' } } });
  const port = Number(values.port);
  if (!Number.isInteger(port) || port < 0 || port > 65535) {
    console.error(`serve: --port must be an integer 0-65535, got ${values.port}`);
    process.exit(2);
  }
  if (!existsSync(join(page, 'index.html'))) {
    console.error('serve: dist/page/index.html is missing: run ./scripts/build first (./scripts/serve does)');
    process.exit(1);
  }
  const server = await startServer({ port, host: values.host });
  console.log(`rotcalc calculator: http://localhost:${server.address().port}/  (Ctrl-C to stop)`);
}
