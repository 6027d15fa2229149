// The page's file converter, measured in headless Chromium on localhost:
//   time    10^6 quaternion rows (CSV, a header and a time stamp column)
//           -> matrices CSV: from putting the file on the input to the
//           download link (target <= 3 s), and the worker's own time. The
//           link is watched in every frame (waitForFunction polling 'raf'):
//           Playwright's waitForSelector looks again only every 500 ms
//           after its first second, which added up to half a second to the
//           figure. The page's own time, from the input's change event to
//           the link shown (a MutationObserver), is printed beside it
//   memory  the peak resident memory of the renderer process that runs the
//           page and its worker, sampled every 20 ms from /proc, minus its
//           size before the conversion (target <= 200 MB for the worker);
//           the browser process's growth is printed too: it holds the
//           result's Blob (176 MB of text), which is not the worker's memory
//   cpu     the CPU seconds the renderer processes used meanwhile (from
//           /proc): on a shared machine the time above includes waiting
//           for a core, this does not
// Prints numbers (and the machine's load); never fails on them.
//   node scripts/file-budget.mjs [--rows N] [--runs N] [--digits full|3..17]
import { mkdirSync, readFileSync, readdirSync, writeFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import os from 'node:os';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { chromium } from 'playwright-core';
import { startServer } from './serve.mjs';
import { CHROMIUM_ARGS } from '../tests/browser/browser.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const { values: opts } = parseArgs({ options: { rows: { type: 'string', default: '1000000' }, runs: { type: 'string', default: '3' }, digits: { type: 'string', default: 'full' }, help: { type: 'boolean', short: 'h' } } });
if (opts.help) {
  console.log('usage: node scripts/file-budget.mjs [--rows N] [--runs N] [--digits full|3..17]   (after ./scripts/build)');
  process.exit(0);
}
const rows = Number(opts.rows);
const runs = Number(opts.runs);

// The file: deterministic quaternions of varied length, at full precision.
const dir = join(root, 'build', 'tmp');
mkdirSync(dir, { recursive: true });
const path = join(dir, `file-budget-${rows}.csv`);
if (!existsSync(path)) {
  let s = 1;
  const next = () => ((s = (s * 48271) % 2147483647) / 2147483647) * 2 - 1;
  const parts = ['t,qw,qx,qy,qz\n'];
  let chunk = '';
  for (let i = 0; i < rows; ++i) {
    chunk += `${(i / 100).toFixed(2)},${next()},${next()},${next()},${next()}\n`;
    if (chunk.length > 1 << 20) { parts.push(chunk); chunk = ''; }
  }
  parts.push(chunk);
  writeFileSync(path, parts.join(''));
}
const fileMB = readFileSync(path).length / 1e6;

const TICKS = 100; // clock ticks per second in /proc/<pid>/stat (USER_HZ)
/** CPU seconds (user + system) a process has used, or 0 when it is gone. */
function cpuSeconds(pid) {
  try {
    const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
    const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
    return (Number(f[11]) + Number(f[12])) / TICKS;
  } catch {
    return 0;
  }
}

/** Descendant processes of pid: { pid, type, rssKB }. */
function tree(pid) {
  const all = [];
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const stat = readFileSync(`/proc/${d}/stat`, 'utf8');
      const ppid = Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]);
      const cmd = readFileSync(`/proc/${d}/cmdline`, 'utf8');
      const rss = Number(/VmRSS:\s+(\d+)/.exec(readFileSync(`/proc/${d}/status`, 'utf8'))?.[1] ?? 0);
      all.push({ pid: Number(d), ppid, type: /--type=(\w+)/.exec(cmd)?.[1] ?? 'browser', rssKB: rss });
    } catch { /* gone */ }
  }
  const out = [];
  const seen = new Set([pid]);
  let grew = true;
  while (grew) {
    grew = false;
    for (const p of all) if (!seen.has(p.pid) && seen.has(p.ppid)) { seen.add(p.pid); out.push(p); grew = true; }
  }
  const self = all.find((p) => p.pid === pid);
  return self ? [self, ...out] : out;
}

const server = await startServer({ port: 0 });
// A switch Chromium ignores, to find this browser's processes among others'.
const tag = `--rotcalc-file-budget=${process.pid}`;
const client = await chromium.launch({ executablePath: '/usr/bin/chromium', args: [...CHROMIUM_ARGS, tag] });
const browserPidText = readdirSync('/proc').filter((d) => /^\d+$/.test(d)).find((d) => {
  try {
    const cmd = readFileSync(`/proc/${d}/cmdline`, 'utf8');
    return cmd.includes(tag) && !cmd.includes('--type=');
  } catch {
    return false;
  }
});
if (!browserPidText) throw new Error('file-budget: the browser process was not found in /proc');
const browserPid = Number(browserPidText);
const mb = (kb) => kb / 1024;
const results = [];
for (let run = 0; run < runs; ++run) {
  const context = await client.newContext({ acceptDownloads: true });
  const page = await context.newPage();
  await page.goto(`http://127.0.0.1:${server.address().port}/web/#file=1`);
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForTimeout(500); // the worker loaded and idle
  const renderers = () => tree(browserPid).filter((p) => p.type === 'renderer');
  const browserRss = () => tree(browserPid).find((p) => p.pid === browserPid)?.rssKB ?? 0;
  const before = Math.max(...renderers().map((p) => p.rssKB));
  const browserBefore = browserRss();
  let peak = before;
  let browserPeak = browserBefore;
  const timeline = [];
  const timer = setInterval(() => {
    const now = Math.max(...renderers().map((p) => p.rssKB));
    peak = Math.max(peak, now);
    timeline.push(now);
    browserPeak = Math.max(browserPeak, browserRss());
  }, 20);
  if (opts.digits !== 'full') await page.selectOption('#file-digits', opts.digits);
  const cpuBefore = new Map(renderers().map((p) => [p.pid, cpuSeconds(p.pid)]));
  await page.evaluate(() => {
    const link = document.querySelector('#file-download');
    document.querySelector('#file-input').addEventListener('change', () => { window.budgetChange = performance.now(); }, { capture: true, once: true });
    new MutationObserver((_, observer) => {
      if (!link.hidden) { window.budgetShown = performance.now(); observer.disconnect(); }
    }).observe(link, { attributes: true });
  });
  const t0 = performance.now();
  await page.setInputFiles('#file-input', path);
  await page.waitForFunction(() => !document.querySelector('#file-download').hidden || document.querySelector('#file-error').textContent !== '', null, { timeout: 600000, polling: 'raf' });
  const wall = performance.now() - t0;
  const inPage = await page.evaluate(() => window.budgetShown - window.budgetChange);
  const cpu = renderers().reduce((sum, p) => sum + cpuSeconds(p.pid) - (cpuBefore.get(p.pid) ?? 0), 0);
  clearInterval(timer);
  await page.waitForTimeout(2000);
  const after = Math.max(...renderers().map((p) => p.rssKB));
  if (process.env.TIMELINE) console.log(timeline.filter((_, i) => i % Math.ceil(timeline.length / 12) === 0).map((k) => Math.round(k / 1024)).join(' '), 'after', Math.round(after / 1024));
  const error = await page.textContent('#file-error');
  if (error) throw new Error(error);
  const rate = await page.textContent('#file-rate');
  const worker = Number(/in (\d+\.\d+) s/.exec(rate)[1]);
  results.push({ wall, inPage, worker, cpu, peakMB: mb(peak), beforeMB: mb(before), browserGrowthMB: mb(browserPeak - browserBefore), status: await page.textContent('#file-status') });
  await context.close();
}
await client.close();
server.close();

const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
console.log(`file: ${rows.toLocaleString('en')} quaternion rows, ${fileMB.toFixed(1)} MB of CSV -> matrices CSV at ${opts.digits === 'full' ? 'full digits' : `${opts.digits} digits`}, ${runs} runs; load average ${os.loadavg().map((x) => x.toFixed(2)).join(', ')} on ${os.cpus().length} cores`);
for (const r of results) {
  console.log(`  file on the input -> download link ${(r.wall / 1000).toFixed(2)} s (in the page, change event -> link ${(r.inPage / 1000).toFixed(2)} s; worker ${r.worker.toFixed(2)} s; renderer CPU ${r.cpu.toFixed(2)} s); renderer RSS ${r.beforeMB.toFixed(0)} MB before, peak ${r.peakMB.toFixed(0)} MB (+${(r.peakMB - r.beforeMB).toFixed(0)} MB); browser process +${r.browserGrowthMB.toFixed(0)} MB`);
}
console.log(`time, median: ${(median(results.map((r) => r.wall)) / 1000).toFixed(2)} s (target <= 3 s; in the page ${(median(results.map((r) => r.inPage)) / 1000).toFixed(2)} s, worker ${median(results.map((r) => r.worker)).toFixed(2)} s); renderer CPU time, median: ${median(results.map((r) => r.cpu)).toFixed(2)} s (the page and its workers together; the time above also counts waiting for a core)`);
console.log(`renderer growth (page + worker), median: ${median(results.map((r) => r.peakMB - r.beforeMB)).toFixed(0)} MB; peak renderer RSS ${median(results.map((r) => r.peakMB)).toFixed(0)} MB (target: worker <= 200 MB)`);
console.log(results[0].status);
