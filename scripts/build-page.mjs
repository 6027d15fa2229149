// Build the calculator page as it is served: dist/page/index.html, one file.
// web/index.html with its stylesheet (web/style.css) and its script
// (web/app.mjs and everything it imports, bundled and minified by esbuild)
// written into it. The facade's import of the single-file module
// (dist/rotcalc_wasm.mjs) is resolved to web/wasm.mjs, which wraps the
// streaming build (dist/web/rotcalc_wasm.mjs) and reads its .wasm from a
// data block the build writes before the script: <script type="text/plain"
// id="rotcalc-wasm">, the bytes gzip-compressed, as base64.
//
// Why one file: on a fresh visit every further request was a round trip the
// first result waited for, and each arrived to a main thread busy with the
// first layout. Medians of alternating fresh loads here (load average 5-7):
// the unbundled modules 360-490 ms to the first result, the same bundled into
// one script next to the .wasm 260-320 ms, this one file 130-155 ms (an
// empty page: 55-75 ms). The npm package does not change: it ships src/js/
// and dist/rotcalc_wasm.mjs as they are. Run by ./scripts/build, after the
// WASM build.
import { createHash } from 'node:crypto';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';
import http from 'node:http';
import { chromium } from 'playwright-core';
import * as esbuild from 'esbuild';

const root = fileURLToPath(new URL('..', import.meta.url));
const out = join(root, 'dist', 'page');
const STYLE_TAG = '<link rel="stylesheet" href="style.css">';
const SCRIPT_TAG = '<script type="module" src="app.mjs"></script>';

for (const f of ['dist/web/rotcalc_wasm.mjs', 'dist/web/rotcalc_wasm.wasm', 'dist/web-extras/rotcalc_wasm.mjs']) {
  try {
    readFileSync(join(root, f));
  } catch {
    console.error(`build-page: ${f} is missing: the WASM build (./scripts/build) makes it`);
    process.exit(1);
  }
}

// Each script bundled and minified by esbuild as a classic script (iife):
// the page's runs where the parser meets it (see below), the workers' as
// plain worker scripts. `redirects` are the facade's imports resolved to
// other files, [filter, path] pairs.
async function bundle(entry, redirects) {
  const result = await esbuild.build({
    absWorkingDir: root,
    entryPoints: [entry],
    bundle: true,
    write: false,
    format: 'iife',
    define: { 'import.meta.url': 'location.href' },
    platform: 'browser',
    target: 'es2022',
    minify: true,
    legalComments: 'none',
    plugins: [{
      name: 'rotcalc-core',
      setup(build) {
        for (const [filter, path] of redirects) build.onResolve({ filter }, () => ({ path }));
      },
    }],
    logLevel: 'warning',
  });
  return result.outputFiles[0].text;
}
const CORE = /\/dist\/rotcalc_wasm\.mjs$/; // the facade's import of its module

// The page: the facade's module is web/wasm.mjs (the streaming build, its
// bytes in the page), and its keyframes, Davenport angles and rotation groups
// (absent from the page's WASM build) web/no-keyframes.mjs and
// web/no-davenport-groups.mjs. Nothing else is redirected.
const pageScript = await bundle('web/app.mjs', [
  [CORE, join(root, 'web', 'wasm.mjs')],
  [/^\.\/keyframes\.mjs$/, join(root, 'web', 'no-keyframes.mjs')],
  [/^\.\/(davenport|groups)\.mjs$/, join(root, 'web', 'no-davenport-groups.mjs')],
]);
// The file converter's Web Worker (web/file/worker.mjs): a file of its own,
// dist/page/file-worker.js, loaded only when the page's "Convert a file" area
// is opened, so the page's first paint and size do not carry it. It runs the
// page's compiled WebAssembly.Module, handed over by message: its facade's
// import of dist/rotcalc_wasm.mjs resolves to web/file/worker-wasm.mjs.
const workerScript = await bundle('web/file/worker.mjs', [[CORE, join(root, 'web', 'file', 'worker-wasm.mjs')]]);
// Keyframes and Davenport angles, which the page's WASM leaves out, in a
// Web Worker of their own (web/extras/worker.mjs): the facade with every
// binding (dist/web-extras/rotcalc_wasm.mjs, built like the page's, in one
// file), dist/page/extras-worker.js, loaded when one of their areas is first
// opened.
const extrasScript = await bundle('web/extras/worker.mjs', [[CORE, join(root, 'dist', 'web-extras', 'rotcalc_wasm.mjs')]]);
const css = await esbuild.transform(readFileSync(join(root, 'web', 'style.css'), 'utf8'), { loader: 'css', minify: true });

const script = pageScript.trim();
const style = lookAlikeRules(css.code.trim());
const wasm = gzipSync(readFileSync(join(root, 'dist', 'web', 'rotcalc_wasm.wasm')), { level: 9 }).toString('base64');
// Inline, the text must not end its element early or open a comment state.
for (const [what, text, bad] of [['script', script, /<\/script|<!--|<script/i], ['style', style, /<\/style|<!--/i]]) {
  const m = text.match(bad);
  if (m) {
    console.error(`build-page: the ${what} contains "${m[0]}", which cannot be written inline`);
    process.exit(1);
  }
}

let html = readFileSync(join(root, 'web', 'index.html'), 'utf8');
for (const tag of [STYLE_TAG, SCRIPT_TAG]) {
  if (html.split(tag).length !== 2) {
    console.error(`build-page: web/index.html must contain ${tag} exactly once`);
    process.exit(1);
  }
}
// A function as replacement: the text is taken as it is ($ has no meaning).
html = html.replace(STYLE_TAG, () => `<style>${style}</style>`).replace(SCRIPT_TAG, () =>
  `<script type="text/plain" id="rotcalc-wasm">${wasm}</script>`);
// The script as a classic one, right before the footer: the parser runs it
// (with the microtasks it queues, the facade's start and the first result)
// before it reads the footer, and the page's <link rel="expect"
// href="#page-footer" blocking="render"> holds rendering until the footer is
// read. So no frame can show the page without its numbers. (A module script
// runs only after parsing, in a task of its own, and a frame can come first.)
const FOOTER = '<footer id="page-footer">';
if (html.split(FOOTER).length !== 2) {
  console.error(`build-page: web/index.html must contain ${FOOTER} exactly once`);
  process.exit(1);
}
html = html.replace(FOOTER, () => `<script>${script}</script>\n${FOOTER}`);

// A strict Content-Security-Policy that the page carries itself: nothing
// runs or styles but the one inline script and style, named by their
// SHA-256 (the text between the tags, as the browser hashes it); the WASM
// compiles under 'wasm-unsafe-eval' (no 'unsafe-eval': no eval, no new
// Function); the only image is the empty data: icon; no connections, frames,
// forms or base URL. The text/plain block holding the WASM is data, never
// run, so it needs no hash. scripts/serve.mjs sends the same policy as a
// header, with frame-ancestors (which a <meta> cannot set).
const sha256 = (text) => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;
const csp = [
  "default-src 'none'",
  `script-src ${sha256(script)} 'wasm-unsafe-eval'`,
  `style-src ${sha256(style)}`,
  // The workers, files next to the page (dist/page/file-worker.js, extras-worker.js).
  "worker-src 'self'",
  'img-src data:',
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');
const CHARSET = /<meta charset="utf-8">/i;
if (!CHARSET.test(html)) {
  console.error('build-page: web/index.html must start its head with <meta charset="utf-8"> (the policy goes after it)');
  process.exit(1);
}
html = html.replace(CHARSET, (m) => `${m}\n<meta http-equiv="Content-Security-Policy" content="${csp}">`);

html = await prerender(html);
// The markup's comments are for the reader of web/index.html, not the visitor
// (about 1 KB of the page's gzip). Neither the script nor the style holds
// "<!--" (checked above), and the WASM block is base64.
html = html.replace(/<!--[\s\S]*?-->\n?/g, '');
mkdirSync(out, { recursive: true });
writeFileSync(join(out, 'index.html'), html);
writeFileSync(join(out, 'file-worker.js'), workerScript);
writeFileSync(join(out, 'extras-worker.js'), extrasScript);
const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
console.log(`build-page: dist/page/index.html (${kb(Buffer.byteLength(html))}, ${kb(gzipSync(html, { level: 9 }).length)} gzip; ` +
  `script ${kb(Buffer.byteLength(script))}, wasm ${kb(wasm.length)} as base64 of gzip, style ${kb(Buffer.byteLength(style))}); ` +
  `dist/page/file-worker.js (${kb(Buffer.byteLength(workerScript))}, ${kb(gzipSync(workerScript, { level: 9 }).length)} gzip, loaded when the file area opens); ` +
  `dist/page/extras-worker.js (${kb(Buffer.byteLength(extrasScript))}, ${kb(gzipSync(extrasScript, { level: 9 }).length)} gzip, loaded when the keyframes or Davenport area opens)`);

// The prerendered page's text fields and lists are look-alike elements until
// its script starts (web/controls.mjs): every selector that names input or
// select gets a twin naming rc-input or rc-select, so that they are laid out
// as the controls will be. Selectors on other input types (radio, range...)
// get twins that match nothing.
function lookAlikeRules(style) {
  const NAMES = /(^|[\s>+~(])(input|select)(?![\w-])/;
  const twin = (s) => s.replace(new RegExp(NAMES.source, 'g'), '$1rc-$2');
  // A list is a grid of its options (one cell, the widest), sized to them
  // as a list is: its display block or inline-block is grid or inline-grid,
  // and width auto is fit-content.
  const asList = (body) => body.replace(/display:(inline-)?block/g, 'display:$1grid').replace(/width:auto/g, 'width:fit-content');
  return style.replace(/([^{}@;]+)\{([^{}]*)\}/g, (rule, selectors, body) => {
    const twins = selectors.split(',').filter((s) => NAMES.test(s)).map(twin);
    if (!twins.length) return rule;
    const lists = twins.filter((s) => s.includes('rc-select'));
    if (asList(body) === body || !lists.length) return `${selectors},${twins.join(',')}{${body}}`;
    const fields = twins.filter((s) => !s.includes('rc-select'));
    return `${[selectors, ...fields].join(',')}{${body}}${lists.join(',')}{${asList(body)}}`;
  });
}

// Prerendering: the page is run once here, in headless Chromium, and what its
// script shows at its first result (the header and <main>, with every field's
// value written as its default) replaces the empty markup. A first visit then
// paints the default rotation's numbers before the script has run: measured
// here (load average 8-9, medians of fresh loads), the script and its DOM
// work on the first frame's path cost more than the rest of the page. The
// script starts after that frame, rebuilds what it built and shows the same
// numbers (tests/browser/prerender.test.mjs compares them with JavaScript off
// and on). Nothing is inlined that the policy would refuse: no script, no
// style attribute.
async function prerender(page) {
  const server = http.createServer((req, res) => {
    res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' });
    res.end(page);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  let browser;
  try {
    browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--headless', '--no-sandbox', '--disable-gpu'] });
  } catch (e) {
    console.error(`build-page: prerendering needs Chromium at /usr/bin/chromium (./scripts/setup installs it): ${e.message}`);
    process.exit(1);
  }
  try {
    const tab = await browser.newPage({ viewport: { width: 1366, height: 900 } });
    const errors = [];
    tab.on('pageerror', (e) => errors.push(e.message));
    await tab.addInitScript(() => {
      const mark = performance.mark.bind(performance);
      performance.mark = (name, ...rest) => {
        if (name === 'rotcalc:first-result') {
          for (const f of document.querySelectorAll('input')) {
            if (f.type === 'radio' || f.type === 'checkbox') f.toggleAttribute('checked', f.checked);
            else f.setAttribute('value', f.value);
          }
          for (const o of document.querySelectorAll('option')) o.toggleAttribute('selected', o.selected);
          for (const t of document.querySelectorAll('textarea')) t.textContent = t.value;
          // Text fields and lists as look-alikes (web/controls.mjs puts the
          // controls back): the attributes kept, renamed where a control's
          // own attribute would mean something else on another element.
          const ghost = (f) => {
            const g = document.createElement(`rc-${f.localName}`);
            for (const { name, value } of f.attributes) {
              g.setAttribute(name === 'id' || name === 'class' || name.startsWith('data-') ? name : `data-g-${name}`, value);
            }
            if (f.localName === 'input') g.textContent = f.type === 'radio' || f.type === 'checkbox' ? '' : f.value;
            else if (f.localName === 'option' || f.localName === 'textarea') g.textContent = f.textContent;
            else g.append(...[...f.children].map(ghost)); // a list's options and groups
            return g;
          };
          // (not in the operations, whose fields take widths no look-alike
          // could: a field's own width in a label sized to its content)
          for (const f of document.querySelectorAll(':is(header, main) :is(input:not([type]), select):not(#ops *)')) {
            f.replaceWith(ghost(f));
          }
          // Every control in a closed area, of any kind: its look-alike is
          // never drawn before the script starts (a content-visibility card
          // may be, on a tall screen), and the browser's form scan at the end
          // of parsing skips it (measured with the cards' controls too: first
          // paint 12-28 ms sooner, medians of 40 fresh loads).
          for (const f of document.querySelectorAll(':is(header, main) details:not([open]) :is(input, select, textarea)')) {
            f.replaceWith(ghost(f));
          }
          window.rotcalcPrerendered = { header: document.querySelector('header').outerHTML, main: document.querySelector('main').outerHTML };
        }
        return mark(name, ...rest);
      };
    });
    await tab.goto(`http://127.0.0.1:${server.address().port}/`);
    await tab.waitForFunction(() => window.rotcalcPrerendered, null, { timeout: 20000 });
    const parts = await tab.evaluate(() => window.rotcalcPrerendered);
    if (errors.length) throw new Error(errors.join('; '));
    for (const [name, markup] of Object.entries(parts)) {
      const bad = markup.match(/ style="|<script|<style/i);
      if (bad) throw new Error(`the prerendered <${name}> contains "${bad[0]}", which the policy refuses`);
      const open = page.indexOf(`<${name}>`);
      const close = page.indexOf(`</${name}>`);
      if (open < 0 || close < open || page.indexOf(`<${name}>`, open + 1) >= 0) throw new Error(`web/index.html must contain one <${name}>`);
      page = page.slice(0, open) + markup + page.slice(close + name.length + 3);
    }
    if (!page.includes('<html lang="en">')) throw new Error('web/index.html must open with <html lang="en">');
    return page.replace('<html lang="en">', '<html lang="en" data-prerendered="">');
  } catch (e) {
    console.error(`build-page: prerendering failed: ${e.message}`);
    process.exit(1);
  } finally {
    await browser.close();
    server.close();
  }
}
