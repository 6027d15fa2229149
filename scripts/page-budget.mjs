// The calculator page's budgets, measured in headless Chromium on localhost:
//   size   everything the page downloads, gzip -9 each, summed (<= 100 KB)
//   first  navigation -> first computed result (the page's performance mark
//          'rotcalc:first-result'), median of --loads fresh-context loads (<= 150 ms)
//   paint  navigation -> first contentful paint, the same loads (<= 150 ms); a
//          paint before the first result is counted and fails the budget unless
//          the page was prerendered with the very numbers it then computes
//          (checked on every load: the fields as parsed, before the script ran,
//          against the fields once ready)
//   update one keystroke -> every panel updated (the input handler, then a
//          forced style and layout), median and 95th percentile (<= 5 ms)
// Prints numbers; exits 1 only with --check and a budget exceeded.
import http from 'node:http';
import { gzipSync } from 'node:zlib';
import os from 'node:os';
import { parseArgs } from 'node:util';
import { chromium } from 'playwright-core';
import { startServer } from './serve.mjs';
import { CHROMIUM_ARGS } from '../tests/browser/browser.mjs';

const BUDGET = { sizeKB: 100, firstMs: 150, paintMs: 150, updateMs: 5 };

const { values: opts } = parseArgs({
  options: {
    loads: { type: 'string', default: '10' },
    keystrokes: { type: 'string', default: '40' },
    json: { type: 'boolean', default: false },
    check: { type: 'boolean', default: false },
    'size-only': { type: 'boolean', default: false },
    help: { type: 'boolean', short: 'h', default: false },
  },
});
if (opts.help) {
  console.log(`usage: scripts/page-budget [--loads N] [--keystrokes N] [--size-only] [--json] [--check]
Measures the calculator page in headless Chromium (run ./scripts/build first):
  size    gzip -9 bytes of every response the page loads     budget ${BUDGET.sizeKB} KB
  first   navigation -> first computed result, median         budget ${BUDGET.firstMs} ms
  paint   navigation -> first contentful paint, median        budget ${BUDGET.paintMs} ms
          (and never before the first result: a paint without the numbers)
  update  one keystroke -> all panels updated, median and p95  budget ${BUDGET.updateMs} ms
--check exits 1 when a budget is exceeded.`);
  process.exit(0);
}

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const percentile = (xs, p) => [...xs].sort((a, b) => a - b)[Math.min(xs.length - 1, Math.floor(p * xs.length))];

const server = await startServer({ port: 0 });
const url = `http://127.0.0.1:${server.address().port}/web/`;
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
const report = {};
try {
  // Size: every response of one load, as a gzip -9 server would send it.
  {
    const context = await browser.newContext();
    const page = await context.newPage();
    const bodies = [];
    page.on('response', (r) => bodies.push(r.body().then((b) => ({ url: r.url(), raw: b.length, gzip: gzipSync(b, { level: 9 }).length }), () => null)));
    await page.goto(url);
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForLoadState('networkidle');
    const files = (await Promise.all(bodies)).filter(Boolean);
    const external = files.filter((f) => !f.url.startsWith(`http://127.0.0.1:${server.address().port}/`));
    report.size = {
      files: files.map((f) => ({ path: new URL(f.url).pathname, raw: f.raw, gzip: f.gzip })),
      totalRaw: files.reduce((s, f) => s + f.raw, 0),
      totalGzip: files.reduce((s, f) => s + f.gzip, 0),
      external: external.map((f) => f.url),
    };
    await context.close();
  }

  if (!opts['size-only']) {
    // First result: fresh context each time (nothing cached), after one warm-up load.
    const loads = Number(opts.loads);
    const first = [];
    const module = [];
    const paint = [];
    let paintBeforeNumbers = 0;
    for (let i = 0; i <= loads; ++i) {
      const context = await browser.newContext();
      const page = await context.newPage();
      // The numbers the parsed page holds before its script has run (a
      // prerendered page paints them first; an empty one holds none).
      await page.addInitScript(() => {
        document.addEventListener('DOMContentLoaded', () => {
          // (as look-alikes of the fields, their values as text: web/controls.mjs)
          window.rotcalcAtParse = [...document.querySelectorAll('.panel :is(input, rc-input)[data-field]')].map((f) => f.value ?? f.textContent);
        });
      });
      await page.goto(url);
      await page.waitForSelector('body[data-ready="true"]');
      const m = await page.evaluate(async () => ({
        prerenderedShown: window.rotcalcAtParse.length > 0 && window.rotcalcAtParse.every((v) => v !== '') &&
          window.rotcalcAtParse.join() === [...document.querySelectorAll('.panel input[data-field]')].map((f) => f.value).join(),
        first: performance.getEntriesByName('rotcalc:first-result')[0].startTime,
        module: performance.getEntriesByName('rotcalc:module-ready')[0].startTime,
        // For the reader: when the browser first painted text (reported once presented).
        paint: await new Promise((resolve) => {
          new PerformanceObserver((list, observer) => {
            const e = list.getEntriesByName('first-contentful-paint')[0];
            if (e) { observer.disconnect(); resolve(e.startTime); }
          }).observe({ type: 'paint', buffered: true });
          setTimeout(() => resolve(NaN), 2000);
        }),
      }));
      if (i > 0) {
        first.push(m.first);
        module.push(m.module);
        if (Number.isFinite(m.paint)) paint.push(m.paint);
        // Before its first result, a frame shows numbers only if the page
        // was prerendered with exactly the numbers it then computes.
        if (m.paint < m.first && !m.prerenderedShown) ++paintBeforeNumbers;
      }
      await context.close();
    }
    // The same loads of an empty page with one inline module script: what this
    // machine, at this moment, needs before any page code can run at all.
    const blank = http.createServer((req, res) => {
      res.writeHead(200, { 'content-type': 'text/html; charset=utf-8', 'cache-control': 'no-cache' });
      res.end('<!doctype html><title>blank</title><script type="module">performance.mark("ran")</script>');
    });
    await new Promise((r) => blank.listen(0, '127.0.0.1', r));
    const baseline = [];
    for (let i = 0; i <= loads; ++i) {
      const context = await browser.newContext();
      const page = await context.newPage();
      await page.goto(`http://127.0.0.1:${blank.address().port}/`);
      await page.waitForFunction(() => performance.getEntriesByName('ran').length > 0);
      if (i > 0) baseline.push(await page.evaluate(() => performance.getEntriesByName('ran')[0].startTime));
      await context.close();
    }
    blank.close();
    report.first = {
      loads, medianMs: median(first), minMs: Math.min(...first), maxMs: Math.max(...first),
      moduleReadyMedianMs: median(module), blankPageMedianMs: median(baseline),
      firstContentfulPaintMedianMs: paint.length ? median(paint) : null,
      firstContentfulPaintMinMs: paint.length ? Math.min(...paint) : null,
      firstContentfulPaintMaxMs: paint.length ? Math.max(...paint) : null,
      paintsReported: paint.length, paintBeforeNumbers,
    };

    // Update: one keystroke in each panel, timed inside the page.
    const context = await browser.newContext();
    const page = await context.newPage();
    await page.goto(url);
    await page.waitForSelector('body[data-ready="true"]');
    const measure = (explainOpen) => page.evaluate(async ({ n, explainOpen }) => {
      document.querySelector('#explain').open = explainOpen;
      await new Promise((r) => setTimeout(r, 50));
      // Values typed per panel: each keystroke alternates two valid entries.
      const plan = {
        quaternion: ['0.9', '0.91'], matrix: ['1', '1'], angleAxis: ['0.5', '0.51'],
        rotationVector: ['0.2', '0.21'], euler: ['0.3', '0.31'],
      };
      const handler = [];
      const withLayout = [];
      for (const [kind, [a, b]] of Object.entries(plan)) {
        const input = document.querySelector(`#panel-${kind} input[data-field]`);
        for (let i = 0; i < n; ++i) {
          input.value = i % 2 ? a : b;
          const t0 = performance.now();
          input.dispatchEvent(new Event('input', { bubbles: true }));
          const t1 = performance.now();
          document.body.getBoundingClientRect(); // force style and layout of everything updated
          void document.body.offsetHeight;
          const t2 = performance.now();
          handler.push(t1 - t0);
          withLayout.push(t2 - t0);
          await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
        }
      }
      return { handler, withLayout };
    }, { n: Number(opts.keystrokes), explainOpen });
    const closed = await measure(false);
    const open = await measure(true);
    // The 3D view redraws on the next animation frame: its cost, separately.
    // (View3D writes the time of its last drawing into data-draw-ms.)
    const drawMs = await page.evaluate(async () => {
      const canvas = document.querySelector('#view');
      const times = [];
      const input = document.querySelector('#panel-euler input[data-field]');
      for (let i = 0; i < 20; ++i) {
        input.value = String(0.3 + i / 100);
        input.dispatchEvent(new Event('input', { bubbles: true }));
        await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
        times.push(Number(canvas.dataset.drawMs));
      }
      return times.filter(Number.isFinite);
    });
    report.update = {
      keystrokes: closed.handler.length,
      handlerMedianMs: median(closed.handler), handlerP95Ms: percentile(closed.handler, 0.95),
      withLayoutMedianMs: median(closed.withLayout), withLayoutP95Ms: percentile(closed.withLayout, 0.95),
      explainOpenWithLayoutMedianMs: median(open.withLayout), explainOpenWithLayoutP95Ms: percentile(open.withLayout, 0.95),
      view3dDrawMedianMs: drawMs.length ? median(drawMs) : null,
    };
    await context.close();
  }
} finally {
  await browser.close();
  server.close();
}

const ok = {
  size: report.size.totalGzip <= BUDGET.sizeKB * 1024,
  first: !report.first || report.first.medianMs <= BUDGET.firstMs,
  paint: !report.first || (report.first.firstContentfulPaintMedianMs !== null && report.first.firstContentfulPaintMedianMs <= BUDGET.paintMs &&
    report.first.paintBeforeNumbers === 0 && report.first.paintsReported === report.first.loads),
  update: !report.update || report.update.withLayoutMedianMs <= BUDGET.updateMs,
};
if (opts.json) {
  console.log(JSON.stringify({ ...report, budget: BUDGET, ok }, null, 2));
} else {
  const kb = (b) => `${(b / 1024).toFixed(1)} KB`;
  console.log('page-budget: the calculator page in headless Chromium on localhost');
  for (const f of report.size.files) console.log(`  ${f.path.padEnd(28)} ${String(f.raw).padStart(7)} B  gzip ${String(f.gzip).padStart(6)} B`);
  console.log(`size:   ${kb(report.size.totalGzip)} gzip in total (${kb(report.size.totalRaw)} raw, ${report.size.files.length} files, ${report.size.external.length} outside localhost)   budget ${BUDGET.sizeKB} KB: ${ok.size ? 'ok' : 'OVER'}`);
  if (report.first) {
    const f = report.first;
    console.log(`first:  median ${f.medianMs.toFixed(1)} ms navigation -> first result over ${f.loads} loads (min ${f.minMs.toFixed(1)}, max ${f.maxMs.toFixed(1)}; module ready at ${f.moduleReadyMedianMs.toFixed(1)} ms)   budget ${BUDGET.firstMs} ms: ${ok.first ? 'ok' : 'OVER'}`);
    const fcp = f.firstContentfulPaintMedianMs === null ? 'not reported'
      : `median ${f.firstContentfulPaintMedianMs.toFixed(1)} ms (min ${f.firstContentfulPaintMinMs.toFixed(1)}, max ${f.firstContentfulPaintMaxMs.toFixed(1)}; ` +
        `${f.paintsReported} of ${f.loads} loads reported, ${f.paintBeforeNumbers} painted before the numbers)`;
    console.log(`paint:  first contentful paint ${fcp}   budget ${BUDGET.paintMs} ms with the numbers: ${ok.paint ? 'ok' : 'OVER'}`);
    console.log(`        for scale: an empty page with one inline module script takes ${f.blankPageMedianMs.toFixed(1)} ms here (median); load average ${os.loadavg().map((x) => x.toFixed(2)).join(' ')}`);
  }
  if (report.update) {
    const u = report.update;
    console.log(`update: median ${u.withLayoutMedianMs.toFixed(2)} ms per keystroke incl. layout (p95 ${u.withLayoutP95Ms.toFixed(2)}; handler alone ${u.handlerMedianMs.toFixed(2)}, p95 ${u.handlerP95Ms.toFixed(2)}; ` +
      `explain view open ${u.explainOpenWithLayoutMedianMs.toFixed(2)}, p95 ${u.explainOpenWithLayoutP95Ms.toFixed(2)}) over ${u.keystrokes} keystrokes   budget ${BUDGET.updateMs} ms: ${ok.update ? 'ok' : 'OVER'}`);
    if (u.view3dDrawMedianMs !== null) console.log(`        the 3D view redraws on the next frame: ${u.view3dDrawMedianMs.toFixed(2)} ms per drawing (median)`);
  }
}
if (opts.check && !(ok.size && ok.first && ok.paint && ok.update)) process.exit(1);
