// The package in a browser, as users get it: the `npm pack` tarball
// installed offline into an empty project, then (1) an app bundled by
// esbuild that imports 'rotcalc', and (2) a plain <script type="module">
// page importing the installed file by relative URL, both in headless
// Chromium. The WASM is embedded in the module, so neither needs a .wasm
// file to be found or served.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS } from './browser.mjs';
import { installedProject, root, serveFolder } from '../packaging.mjs';

const esbuild = createRequire(join(root, 'package.json'))('esbuild');

let project;
let server;
let browser;
before(async () => {
  project = installedProject('browser');
  server = await serveFolder(project.app);
  browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
});
after(async () => {
  await browser?.close();
  await server?.close();
  project?.remove();
});

// The page converts 90 degrees about z and publishes the result on <body>.
const APP = `
  const { Rotation } = await init();
  const r = Rotation.fromAngleAxis(90, [0, 0, 1], { degrees: true });
  document.body.dataset.result = JSON.stringify({ q: r.toQuaternion(), euler: r.toEuler('ZYX', { degrees: true }).angles });
`;

async function resultOf(path) {
  const page = await browser.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`exception: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
  const requests = [];
  page.on('request', (r) => requests.push(new URL(r.url()).pathname));
  await page.goto(new URL(path, server.url).href);
  await page.waitForFunction(() => document.body.dataset.result || null, null, { timeout: 20000 })
    .catch(() => assert.fail(`no result on the page; ${problems.join('; ')}`));
  const result = JSON.parse(await page.evaluate(() => document.body.dataset.result));
  await page.close();
  assert.deepEqual(problems, []);
  return { result, requests };
}

function checkNinetyAboutZ({ q, euler }) {
  const S = Math.SQRT1_2;
  [S, 0, 0, S].forEach((x, i) => assert.ok(Math.abs(q[i] - x) < 1e-15, JSON.stringify(q)));
  [90, 0, 0].forEach((x, i) => assert.ok(Math.abs(euler[i] - x) < 1e-12, JSON.stringify(euler)));
}

test('an app bundled by esbuild imports rotcalc, finds its WASM and converts a rotation', async () => {
  const dir = join(project.app, 'bundled');
  mkdirSync(dir);
  writeFileSync(join(dir, 'main.js'), `import { init } from 'rotcalc';\n${APP}`);
  writeFileSync(join(dir, 'index.html'), '<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><title>bundled</title><script type="module" src="app.js"></script>');
  const build = await esbuild.build({
    absWorkingDir: project.app, entryPoints: ['bundled/main.js'], outfile: 'bundled/app.js',
    bundle: true, format: 'esm', platform: 'browser', target: 'es2022', minify: true, logLevel: 'silent',
  });
  assert.deepEqual([build.errors, build.warnings], [[], []]);
  const { result, requests } = await resultOf('bundled/index.html');
  checkNinetyAboutZ(result);
  // Everything came from the one bundle: nothing else was fetched.
  assert.deepEqual(requests, ['/bundled/index.html', '/bundled/app.js']);
});

test('a plain <script type="module"> page imports the installed package file by relative URL', async () => {
  writeFileSync(join(project.app, 'plain.html'), `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><title>plain</title>
    <script type="module">
      import { init } from './node_modules/rotcalc/src/js/index.mjs';
      ${APP}
    </script>`);
  const { result } = await resultOf('plain.html');
  checkNinetyAboutZ(result);
});
