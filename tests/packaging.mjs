// Shared set-up for the package tests (tests/node/package.test.mjs and
// tests/browser/package.test.mjs): the npm tarball as users get it,
// installed offline into an empty temporary project, and a static server
// for such a project's folder.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import http from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = fileURLToPath(new URL('..', import.meta.url));

/**
 * The packed tarball: the one ./scripts/pack made for this test run
 * (ROTCALC_TARBALL, set by ./scripts/test), else a fresh `npm pack` into dir.
 * @returns {{ tarball: string, files: string[], size: number, unpackedSize: number }}
 */
export function packedTarball(dir) {
  const given = process.env.ROTCALC_TARBALL;
  if (given && existsSync(`${given}.json`)) {
    return { tarball: resolve(root, given), ...JSON.parse(readFileSync(`${given}.json`, 'utf8')) };
  }
  const out = execFileSync('npm', ['pack', '--json', '--pack-destination', dir], { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  const [info] = JSON.parse(out);
  return { tarball: join(dir, info.filename), files: info.files.map((f) => f.path), size: info.size, unpackedSize: info.unpackedSize };
}

/**
 * An empty project in a temporary folder with the tarball installed offline
 * (no registry, no Emscripten). remove() deletes the folder.
 */
export function installedProject(prefix) {
  const dir = mkdtempSync(join(tmpdir(), `rotcalc-${prefix}-`));
  const pack = packedTarball(dir);
  const app = join(dir, 'app');
  mkdirSync(app);
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'app', version: '1.0.0', private: true }));
  execFileSync('npm', ['install', '--offline', '--no-audit', '--no-fund', '--loglevel=error', pack.tarball], { cwd: app, stdio: ['ignore', 'pipe', 'pipe'] });
  return { ...pack, dir, app, remove: () => rmSync(dir, { recursive: true, force: true }) };
}

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm',
};

/** Serve a folder on 127.0.0.1 (a free port); resolves to { url, close() }. */
export async function serveFolder(folder) {
  const base = resolve(folder) + sep;
  const server = http.createServer((req, res) => {
    const file = normalize(join(base, decodeURIComponent(new URL(req.url, 'http://x').pathname)));
    if (!file.startsWith(base) || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end('not found\n');
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
    res.end(readFileSync(file));
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  return {
    url: `http://127.0.0.1:${server.address().port}/`,
    close: () => new Promise((r) => server.close(r)),
  };
}
