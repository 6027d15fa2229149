// The page's "Convert a file" area with real files on its file input (made
// here: CSV with a header and time stamps, .npy from a small writer, JSON),
// converted by the worker and downloaded; every row of the download checked
// against the single-value Rotation API. A 3 x 10^5-row file: the progress bar
// moves and the calculator answers a keystroke while the worker runs; cancel
// mid-way; a bad row far in, in both modes; a file large enough for two
// workers, with bad rows in each half; empty and binary files. The worker is
// not fetched until the area opens.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';
import { init } from 'rotcalc';
import { openBrowser, watch } from './browser.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));
const SHOTS = join(root, 'build', 'screenshots');
const { Rotation } = await init();

let env;
const problems = [];
before(async () => { env = await openBrowser(); });
after(async () => { await env?.close(); });

/** The page; workerPolicy: the policy the worker's script is served with instead of the server's (before it is first fetched). */
async function open({ hash = '#file=1', viewport = { width: 1366, height: 900 }, theme = 'light', workerPolicy = null } = {}) {
  const context = await env.browser.newContext({ viewport, colorScheme: theme, acceptDownloads: true });
  if (workerPolicy) {
    await context.route('**/file-worker.js', async (route) => {
      const response = await route.fetch();
      await route.fulfill({ response, headers: { ...response.headers(), 'content-security-policy': workerPolicy } });
    });
  }
  const page = watch(await context.newPage(), problems);
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await page.goto(`${env.url}web/${hash}`);
  await page.waitForSelector('body[data-ready="true"]');
  return { context, page, requests };
}

/** Put a file on the input (the conversion starts) and wait for the download link or the error. */
async function convert(page, name, buffer, mimeType = 'application/octet-stream') {
  await page.setInputFiles('#file-input', { name, mimeType, buffer });
  await page.waitForFunction(() => !document.querySelector('#file-download').hidden || document.querySelector('#file-error').textContent !== '', null, { timeout: 60000 });
}

/** Wait until count() is n (a worker's script is fetched a moment after the message that started it); then it must stay n. */
async function expectFetches(count, n) {
  for (let k = 0; k < 100 && count() < n; ++k) await new Promise((resolve) => setTimeout(resolve, 50));
  await new Promise((resolve) => setTimeout(resolve, 200));
  assert.equal(count(), n, `${count()} fetches of file-worker.js, ${n} expected`);
}

async function download(page) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#file-download')]);
  return { name: dl.suggestedFilename(), bytes: readFileSync(await dl.path()) };
}

function npy(values, shape) {
  let dict = `{'descr': '<f8', 'fortran_order': False, 'shape': (${shape.join(', ')}), }`;
  dict += ' '.repeat((64 - ((10 + dict.length + 1) % 64)) % 64) + '\n';
  const data = new Float64Array(values);
  return Buffer.concat([Buffer.from([0x93, 0x4e, 0x55, 0x4d, 0x50, 0x59, 1, 0, dict.length & 255, dict.length >> 8]), Buffer.from(dict, 'latin1'), Buffer.from(data.buffer)]);
}

function readNpy(bytes) {
  assert.equal(bytes.subarray(1, 6).toString('latin1'), 'NUMPY');
  const len = bytes.readUInt16LE(8);
  const header = bytes.subarray(10, 10 + len).toString('latin1');
  const shape = /'shape': \(([^)]*)\)/.exec(header)[1].split(',').map((s) => s.trim()).filter(Boolean).map(Number);
  const body = bytes.subarray(10 + len);
  return { shape, data: new Float64Array(body.buffer.slice(body.byteOffset, body.byteOffset + body.length)) };
}

/** Deterministic quaternions, varied in length and sign. */
function quats(n, seed = 1) {
  let s = seed;
  const next = () => ((s = (s * 48271) % 2147483647) / 2147483647) * 2 - 1;
  return Array.from({ length: n }, () => [next(), next(), next(), next()]);
}

test('the worker is fetched only when the area opens; the link opens it', async () => {
  const { context, page, requests } = await open({ hash: '' });
  assert.equal(await page.locator('#file-card').evaluate((d) => d.open), false);
  await page.waitForTimeout(300);
  assert.deepEqual(requests.filter((u) => /file-worker/.test(u)), []);
  await page.locator('#file-card summary').click();
  await expectFetches(() => requests.filter((u) => /file-worker\.js$/.test(u)).length, 2); // the worker, and the second it starts ahead for large files
  await page.waitForFunction(() => /(^#|&)file=1(&|$)/.test(location.hash));
  await context.close();
});

test('CSV with a header and time stamps: the download checked row by row; screenshots', async () => {
  const { context, page } = await open();
  const q = quats(25);
  const text = `# a comment line\ntime,px,py,pz,qx,qy,qz,qw\n${q.map((v, i) => `${(i / 10).toFixed(1)},1,2,3,${v[1]},${v[2]},${v[3]},${v[0]}`).join('\n')}\n`;
  for (const kind of ['quat', 'euler']) await page.locator(`input[name="file-out-kind"][value="${kind}"]`).check();
  await page.locator('#file-out-deg').check();
  await convert(page, 'trajectory.csv', Buffer.from(text), 'text/csv');
  assert.equal(await page.textContent('#file-error'), '');
  assert.match(await page.textContent('#file-status'), /^Converted 25 rows \(CSV; quaternion \[w, x, y, z\] from columns qw, qx, qy, qz\)\.$/);
  const { name, bytes } = await download(page);
  assert.equal(name, 'trajectory-converted.csv');
  const lines = bytes.toString('utf8').trim().split('\n');
  assert.equal(lines[0], 'time,px,py,pz,qw,qx,qy,qz,r00,r01,r02,r10,r11,r12,r20,r21,r22,ZYX_1,ZYX_2,ZYX_3');
  assert.equal(lines.length, 26);
  lines.slice(1).forEach((line, i) => {
    const cells = line.split(',');
    assert.deepEqual(cells.slice(0, 4), [(i / 10).toFixed(1), '1', '2', '3']);
    const r = Rotation.fromQuaternion(q[i]);
    assert.deepEqual(cells.slice(4).map(Number), [...r.toQuaternion(), ...r.toMatrix().flat(), ...r.toEuler('ZYX', { degrees: true }).angles], `row ${i + 1}`);
  });
  // The preview: the first rows before and after.
  assert.equal(await page.locator('#file-before tbody tr').count(), 5);
  assert.equal(await page.locator('#file-after thead th').count(), 20);
  assert.equal(await page.locator('#file-after tbody tr').first().locator('td').first().textContent(), '0.0');
  mkdirSync(SHOTS, { recursive: true });
  await page.locator('#file-card').screenshot({ path: join(SHOTS, 'file-desktop.png') });
  await page.setViewportSize({ width: 390, height: 844 });
  await page.locator('#file-card').screenshot({ path: join(SHOTS, 'file-phone.png') });
  assert.ok(await page.evaluate(() => document.documentElement.scrollWidth <= 390), 'never wider than the phone');
  await context.close();
});

test('.npy in (float64, shape (N, 4)), .npy out: read back row by row', async () => {
  const { context, page } = await open();
  const q = quats(40, 7);
  await page.selectOption('#file-format', 'npy');
  await page.locator('input[name="file-out-kind"][value="rotvec"]').check();
  await convert(page, 'poses.npy', npy(q.flat(), [40, 4]));
  assert.equal(await page.textContent('#file-error'), '');
  const { name, bytes } = await download(page);
  assert.equal(name, 'poses-converted.npy');
  const { shape, data } = readNpy(bytes);
  assert.deepEqual(shape, [40, 12]);
  q.forEach((v, i) => {
    const r = Rotation.fromQuaternion(v);
    assert.deepEqual(Array.from(data.subarray(12 * i, 12 * i + 12)), [...r.toMatrix().flat(), ...r.toRotationVector()], `row ${i}`);
  });
  await context.close();
});

test('JSON objects in and out, with a coordinate-convention change and 6 digits', async () => {
  const { context, page } = await open();
  const q = quats(12, 3);
  const objects = q.map((v, i) => ({ t: i, q: v, tag: `n${i}` }));
  await page.selectOption('#file-format', 'json');
  await page.locator('input[name="file-out-kind"][value="matrix"]').uncheck();
  await page.locator('input[name="file-out-kind"][value="quat"]').check();
  await page.selectOption('#file-digits', '6');
  await page.selectOption('#file-frame-from', 'ros');
  await page.selectOption('#file-frame-to', 'ned');
  await convert(page, 'export.json', Buffer.from(JSON.stringify(objects)), 'application/json');
  assert.equal(await page.textContent('#file-error'), '');
  const got = JSON.parse((await download(page)).bytes.toString('utf8'));
  got.forEach((o, i) => {
    const expected = Rotation.fromQuaternion(q[i]).changeBasis('ros', 'ned').toQuaternion().map((x) => Number(x.toPrecision(6)));
    assert.deepEqual(o, { t: i, quaternion: expected.map((x) => (Object.is(x, -0) ? 0 : x)), tag: `n${i}` });
  });
  await context.close();
});

test('3 x 10^5 rows (two workers, each a half): the progress bar moves and a keystroke in a panel is answered while the worker runs; cancel mid-way', async () => {
  const { context, page } = await open();
  const n = 300000; // 27 MB: long enough to type into a panel meanwhile, and split in two halves
  const qs = quats(n, 11);
  const text = `t,qw,qx,qy,qz\n${qs.map((v, i) => `${i},${v.join(',')}`).join('\n')}\n`;
  for (const kind of ['quat', 'rotvec', 'euler']) await page.locator(`input[name="file-out-kind"][value="${kind}"]`).check();
  await page.evaluate(() => {
    window.__progress = [];
    window.__timer = setInterval(() => window.__progress.push(document.querySelector('#file-progress').value), 15);
  });
  await page.setInputFiles('#file-input', { name: 'big.csv', mimeType: 'text/csv', buffer: Buffer.from(text) });
  await page.waitForFunction(() => document.querySelector('#file-rate').textContent !== '', null, { timeout: 60000 });
  // The calculator, while the worker converts: a quarter turn about z typed into the quaternion panel.
  const q = (k) => page.locator(`#panel-quaternion input[data-field="q${k}"]`);
  await q(0).fill('0.7071068');
  await q(1).fill('0');
  await q(2).fill('0');
  await q(3).fill('0.707106');
  const t0 = Date.now();
  await q(3).press('8'); // the keystroke that makes it a quarter turn about z
  await page.waitForFunction(() => document.querySelector('#panel-matrix input[data-field="m01"]').value === '-1');
  const answered = Date.now() - t0;
  assert.equal(await page.locator('#file-cancel').isVisible(), true, 'the worker was still running when the panels answered');
  assert.ok(answered < 2000, `answered in ${answered} ms`);
  await page.waitForSelector('#file-download:not([hidden])', { timeout: 120000 });
  const values = await page.evaluate(() => { clearInterval(window.__timer); return window.__progress; });
  const between = [...new Set(values.filter((v) => v > 0 && v < 1))];
  assert.ok(between.length >= 2, `the bar showed ${between.length} values between 0 and 1`);
  assert.match(await page.textContent('#file-status'), /^Converted 300,000 rows/);
  assert.match(await page.textContent('#file-rate'), /^300,000 rows in \d+\.\d\d s, [\d,]+ rows\/s$/);
  const lines = (await download(page)).bytes.toString('utf8').trim().split('\n');
  assert.equal(lines.length, n + 1);
  for (const i of [0, 8191, 8192, 54321, n / 2 - 1, n / 2, n / 2 + 1, 234567, n - 1]) {
    const cells = lines[i + 1].split(',').map(Number);
    const r = Rotation.fromQuaternion(qs[i]);
    assert.deepEqual(cells, [i, ...r.toQuaternion(), ...r.toMatrix().flat(), ...r.toRotationVector(), ...r.toEuler('ZYX').angles], `row ${i}`);
  }

  // Cancel mid-way: nothing to download, the count so far said; the next file converts.
  await page.setInputFiles('#file-input', { name: 'big2.csv', mimeType: 'text/csv', buffer: Buffer.from(text) });
  await page.waitForFunction(() => /rows/.test(document.querySelector('#file-rate').textContent), null, { timeout: 60000 });
  await page.click('#file-cancel');
  const status = await page.textContent('#file-status');
  const m = /^Cancelled after ([\d,]+) rows; nothing was written\.$/.exec(status);
  assert.ok(m, status);
  assert.ok(Number(m[1].replace(/,/g, '')) < n);
  assert.equal(await page.locator('#file-download').isHidden(), true);
  assert.equal(await page.locator('#file-cancel').isHidden(), true);
  await page.waitForTimeout(300);
  assert.match(await page.textContent('#file-status'), /^Cancelled/, 'no late message from the stopped worker');
  await convert(page, 'small.csv', Buffer.from('qw,qx,qy,qz\n1,0,0,0\n'), 'text/csv');
  assert.match(await page.textContent('#file-status'), /^Converted 1 row /);
  await context.close();
});

test('a bad row at line 50 000: stop names it; skip bad rows lists it and converts the rest', async () => {
  const { context, page } = await open();
  const n = 60000;
  const rows = Array.from({ length: n }, (_, i) => `${i},1,${i % 3},0,0`);
  rows[50000 - 2] = '49998,0,0,0,0'; // line 50 000 (the header is line 1)
  const text = `t,qw,qx,qy,qz\n${rows.join('\n')}\n`;
  await convert(page, 'log.csv', Buffer.from(text), 'text/csv');
  assert.equal(await page.textContent('#file-error'), 'log.csv: line 50000: q has zero length and names no rotation: [0, 0, 0, 0]: "49998,0,0,0,0"');
  assert.equal(await page.locator('#file-download').isHidden(), true);

  await page.locator('#file-skip').check();
  await page.click('#file-convert');
  await page.waitForSelector('#file-download:not([hidden])', { timeout: 60000 });
  assert.match(await page.textContent('#file-status'), /^Converted 59,999 rows \(.*\)\. 1 bad row was skipped\.$/);
  assert.deepEqual(await page.locator('#file-bad li').allTextContents(), ['line 50000 skipped: q has zero length and names no rotation: [0, 0, 0, 0]: 49998,0,0,0,0']);
  const lines = (await download(page)).bytes.toString('utf8').trim().split('\n');
  assert.equal(lines.length, n); // the header and n - 1 rows
  assert.equal(lines[49999].split(',')[0], '49999', 'the row after the bad one follows the one before it');
  assert.doesNotMatch(lines.join('\n'), /NaN/);
  await context.close();
});

test('a file of 10 MB, converted in two halves at once: bad rows in each half keep their line numbers, and the rows their order', async () => {
  const { context, page, requests } = await open();
  const n = 120000;
  const qs = quats(n, 5);
  const rows = qs.map((v, i) => `${i},${v.join(',')}`);
  const lineOf = (k) => k + 2; // the header is line 1
  rows[30000] = '30000,0,0,0,0'; // line 30 002, in the first half
  const textBoth = `t,qw,qx,qy,qz\n${rows.join('\n')}\n`;
  rows[30000] = `30000,${qs[30000].join(',')}`;
  rows[100000] = '100000,1,zero,0,0'; // line 100 002, in the second half
  const textSecond = `t,qw,qx,qy,qz\n${rows.join('\n')}\n`;
  rows[30000] = '30000,0,0,0,0';
  const textBothAgain = `t,qw,qx,qy,qz\n${rows.join('\n')}\n`;
  assert.ok(textBoth.length > 9e6 && textBoth.length < 11e6, 'above the two-worker size');

  // The second worker is started ahead, with the first: two fetches of the script before any file.
  const fetches = () => requests.filter((u) => /file-worker\.js$/.test(u)).length;
  await expectFetches(fetches, 2);
  // Stop at the first bad row: the second half's, numbered as a line of the whole file.
  await convert(page, 'second.csv', Buffer.from(textSecond), 'text/csv');
  assert.equal(await page.textContent('#file-error'), `second.csv: line ${lineOf(100000)}: column "qx" is not a finite number: "zero": "100000,1,zero,0,0"`);
  await expectFetches(fetches, 3); // the second half had that worker, and a new one waits for the next file
  // With a bad row in each half, the first half's is the first.
  await convert(page, 'both.csv', Buffer.from(textBoth), 'text/csv');
  assert.equal(await page.textContent('#file-error'), `both.csv: line ${lineOf(30000)}: q has zero length and names no rotation: [0, 0, 0, 0]: "30000,0,0,0,0"`);

  await page.locator('#file-skip').check();
  await convert(page, 'both2.csv', Buffer.from(textBothAgain), 'text/csv');
  assert.match(await page.textContent('#file-status'), /^Converted 119,998 rows \(.*\)\. 2 bad rows were skipped\.$/);
  assert.deepEqual(await page.locator('#file-bad li').allTextContents(), [
    `line ${lineOf(30000)} skipped: q has zero length and names no rotation: [0, 0, 0, 0]: 30000,0,0,0,0`,
    `line ${lineOf(100000)} skipped: column "qx" is not a finite number: "zero": 100000,1,zero,0,0`,
  ]);
  const lines = (await download(page)).bytes.toString('utf8').trim().split('\n');
  assert.equal(lines.length, n - 1); // the header and n - 2 rows
  const times = lines.slice(1).map((l) => Number(l.split(',')[0]));
  assert.deepEqual(times.filter((t, k) => t !== k + (k >= 30000) + (k >= 99999)), [], 'every row once, in order');
  for (const k of [0, 29999, 30001, 59999, 60000, 60001, 99999, 100001, n - 1]) {
    const line = lines.find((l) => l.startsWith(`${k},`)).split(',').map(Number);
    assert.deepEqual(line, [k, ...Rotation.fromQuaternion(qs[k]).toMatrix().flat()], `row ${k}`);
  }
  await context.close();
});

test('where the worker\'s policy forbids a second worker, the first converts both halves: the same rows, the same line numbers', async () => {
  // The worker's response with a policy that has no worker-src (as a host might send it).
  const { context, page, requests } = await open({ workerPolicy: "default-src 'none'; script-src 'wasm-unsafe-eval'" });
  const n = 120000;
  const qs = quats(n, 6);
  const rows = qs.map((v, i) => `${i},${v.join(',')}`);
  rows[100000] = '100000,1,zero,0,0'; // line 100 002, in the second half
  const text = `t,qw,qx,qy,qz\n${rows.join('\n')}\n`;
  await page.locator('#file-skip').check();
  await convert(page, 'one.csv', Buffer.from(text), 'text/csv');
  assert.equal(await page.textContent('#file-error'), '');
  assert.deepEqual(await page.locator('#file-bad li').allTextContents(), ['line 100002 skipped: column "qx" is not a finite number: "zero": 100000,1,zero,0,0']);
  const lines = (await download(page)).bytes.toString('utf8').trim().split('\n');
  assert.equal(lines.length, n);
  for (const k of [0, 59999, 60000, 99999, 100001, n - 1]) {
    const line = lines.find((l) => l.startsWith(`${k},`)).split(',').map(Number);
    assert.deepEqual(line, [k, ...Rotation.fromQuaternion(qs[k]).toMatrix().flat()], `row ${k}`);
  }
  assert.equal(requests.filter((u) => /file-worker\.js$/.test(u)).length, 1, 'no second worker was fetched');
  await context.close();
});

test('a file dropped on the drop zone is converted', async () => {
  const { context, page } = await open();
  await page.evaluate(() => {
    const data = new DataTransfer();
    data.items.add(new File(['roll,pitch,yaw\n0,0,90\n'], 'angles.csv', { type: 'text/csv' }));
    const zone = document.querySelector('#file-drop');
    zone.dispatchEvent(new DragEvent('dragover', { dataTransfer: data, bubbles: true, cancelable: true }));
    zone.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  });
  await page.waitForSelector('#file-download:not([hidden])');
  assert.equal(await page.textContent('#file-name'), 'angles.csv: 22 bytes.');
  assert.match(await page.textContent('#file-status'), /^Converted 1 row \(CSV; Euler ZYX, radians from columns yaw, pitch, roll\)\.$/);
  const lines = (await download(page)).bytes.toString('utf8').trim().split('\n');
  // Yaw 90 rad about z (in radians, as the names say nothing of degrees).
  assert.deepEqual(lines[1].split(',').map(Number), Rotation.fromEuler('ZYX', [90, 0, 0]).toMatrix().flat());
  await context.close();
});

test('an empty file and a binary file get clear messages', async () => {
  const { context, page } = await open();
  await convert(page, 'empty.csv', Buffer.alloc(0), 'text/csv');
  assert.equal(await page.textContent('#file-error'), 'empty.csv: the file is empty (0 bytes): nothing to convert');
  await convert(page, 'photo.png', Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 0x49, 0x48, 0x44, 0x52, ...Array(600).fill(7)]), 'image/png');
  assert.equal(await page.textContent('#file-error'), 'photo.png: this is a binary file (byte 0x1a at offset 6), not text (CSV, TSV, whitespace), NumPy .npy or JSON');
  assert.deepEqual(problems, []);
  await context.close();
});

test('angle-axis rows in degrees, chosen as the input kind, convert to quaternions; the status names the kind in words', async () => {
  const { context, page } = await open();
  try {
    await page.waitForFunction(() => document.querySelector('#file-digits').options.length > 1);
    await page.selectOption('#file-kind', 'angleAxis');
    await page.check('#file-in-deg');
    for (const box of await page.$$('input[name="file-out-kind"]')) await box.setChecked((await box.getAttribute('value')) === 'quat');
    await page.selectOption('#file-digits', '6');
    // 90 degrees about z (any axis length), 180 about x, 0 about y.
    await convert(page, 'aa.csv', Buffer.from('90,0,0,2\n180,1,0,0\n0,0,1,0\n'), 'text/csv');
    assert.equal(await page.textContent('#file-error'), '');
    assert.match(await page.textContent('#file-status'), /^Converted 3 rows \(CSV; angle-axis, degrees from columns 1, 2, 3, 4\)\./);
    const { bytes } = await download(page);
    assert.deepEqual(bytes.toString('utf8').trim().split('\n'), ['0.707107,0,0,0.707107', '0,1,0,0', '1,0,0,0']);
  } finally {
    await context.close();
  }
});

test('the area\'s options are in the link: a copied link reopens the area with them, and a file converts with them', async () => {
  const first = await open();
  const p = first.page;
  await p.selectOption('#file-kind', 'euler');
  await p.fill('#file-columns', '2-4');
  await p.selectOption('#file-in-seq', 'zxz');
  await p.locator('#file-in-deg').check();
  await p.locator('input[name="file-out-kind"][value="matrix"]').uncheck();
  for (const kind of ['quat', 'rotvec']) await p.locator(`input[name="file-out-kind"][value="${kind}"]`).check();
  await p.selectOption('#file-out-order', 'xyzw');
  await p.locator('#file-out-deg').check();
  await p.selectOption('#file-format', 'json');
  await p.selectOption('#file-digits', '6');
  await p.selectOption('#file-frame-from', 'ros');
  await p.selectOption('#file-frame-to', 'ned');
  await p.locator('#file-skip').check();
  await p.click('#copy-link'); // writes the link now (the columns' text is committed as the focus leaves it)
  const link = await p.evaluate(() => location.href);
  const hash = new URLSearchParams(new URL(link).hash.slice(1));
  assert.deepEqual(['file', 'fk', 'fc', 'fis', 'fid', 'fo', 'foo', 'fod', 'fof', 'fd', 'fcf', 'fct', 'fsk'].map((k) => hash.get(k)),
    ['1', 'euler', '2-4', 'zxz', '1', 'quat,rotvec', 'xyzw', '1', 'json', '6', 'ros', 'ned', '1']);
  await first.context.close();

  // The link in a new browser context: the area open, each option as it was.
  const { context, page } = await open({ hash: new URL(link).hash });
  assert.equal(await page.locator('#file-card').evaluate((d) => d.open), true);
  const values = await page.evaluate(() => ['kind', 'columns', 'in-order', 'in-seq', 'out-order', 'out-seq', 'format', 'digits', 'frame-from', 'frame-to']
    .map((id) => document.querySelector(`#file-${id}`).value));
  assert.deepEqual(values, ['euler', '2-4', 'wxyz', 'zxz', 'xyzw', 'ZYX', 'json', '6', 'ros', 'ned']);
  const checks = await page.evaluate(() => ['#file-in-deg', '#file-out-deg', '#file-skip', ...['quat', 'matrix', 'rotvec', 'euler'].map((k) => `input[name="file-out-kind"][value="${k}"]`)]
    .map((s) => document.querySelector(s).checked));
  assert.deepEqual(checks, [true, true, true, true, false, true, false]);
  assert.deepEqual(await page.locator('#link-problems li').allTextContents(), []);
  // Converted with those options: zxz angles in degrees from columns 2-4, to an x, y, z, w
  // quaternion and a rotation vector in degrees, in NED from the ROS convention, 6 digits, JSON.
  const angles = [[90, 0, 0], [10, 20, 30], [-45, 60, 15]];
  const text = `t,a,b,c\n${angles.map((a, i) => `${i},${a.join(',')}`).join('\n')}\n`;
  await convert(page, 'angles.csv', Buffer.from(text), 'text/csv');
  assert.equal(await page.textContent('#file-error'), '');
  const got = JSON.parse((await download(page)).bytes.toString('utf8'));
  const six = (v) => v.map((x) => Number(x.toPrecision(6))).map((x) => (Object.is(x, -0) ? 0 : x));
  assert.deepEqual(got, angles.map((a, i) => {
    const r = Rotation.fromEuler('zxz', a, { degrees: true }).changeBasis('ros', 'ned');
    return { t: i, xyzw: six(r.toQuaternion({ scalarFirst: false })), rotation_vector: six(r.toRotationVector({ degrees: true })) };
  }));

  // A link opened on the page (a new hash): its options replace these.
  await page.evaluate(() => { location.hash = '#file=1&fof=npy&fo=matrix&fk=quaternion&fsk=0&fcf='; });
  await page.waitForFunction(() => document.querySelector('#file-format').value === 'npy');
  assert.deepEqual(await page.evaluate(() => [document.querySelector('#file-kind').value, document.querySelector('#file-skip').checked,
    document.querySelector('#file-frame-from').value, [...document.querySelectorAll('input[name="file-out-kind"]:checked')].map((x) => x.value)]),
  ['quaternion', false, '', ['matrix']]);
  await context.close();
});

test('JSON and .npy output of a 10 MB file, in two halves at once: the same bytes as one worker gives, every row in order', async () => {
  const n = 120000;
  const qs = quats(n, 7);
  const text = `t,qw,qx,qy,qz\n${qs.map((v, i) => `${i},${v.join(',')}`).join('\n')}\n`;
  assert.ok(text.length > 9e6, 'above the two-worker size');
  // The first half all bad rows (zero quaternions): JSON's array then opens with the second half's first row.
  // (Each zero as long as the number it replaces: the file stays as large.)
  const halfBad = `t,qw,qx,qy,qz\n${qs.map((v, i) => `${i},${(i < n / 2 ? v.map((x) => '0'.repeat(String(x).length)) : v).join(',')}`).join('\n')}\n`;
  assert.equal(halfBad.length, text.length);
  const outputs = {};
  for (const workers of [2, 1]) {
    // One worker: its policy has no worker-src, so it does both halves.
    const { context, page, requests } = await open({ workerPolicy: workers === 1 ? "default-src 'none'; script-src 'wasm-unsafe-eval'" : null });
    await page.locator('#file-skip').check();
    for (const format of ['json', 'npy']) {
      await page.selectOption('#file-format', format);
      await convert(page, `big.csv`, Buffer.from(text), 'text/csv');
      assert.equal(await page.textContent('#file-error'), '');
      outputs[`${format}${workers}`] = (await download(page)).bytes;
    }
    await page.selectOption('#file-format', 'json');
    await convert(page, 'halfbad.csv', Buffer.from(halfBad), 'text/csv');
    assert.match(await page.textContent('#file-status'), /^Converted 60,000 rows \(.*\)\. 60,000 bad rows were skipped \(the first 100 are listed\)\.$/);
    outputs[`halfbad${workers}`] = (await download(page)).bytes;
    // Each of the three files had its second half in the waiting second worker, and a new one replaced it.
    await expectFetches(() => requests.filter((u) => /file-worker\.js$/.test(u)).length, workers === 2 ? 2 + 3 : 1);
    await context.close();
  }
  for (const key of ['json', 'npy', 'halfbad']) assert.ok(outputs[`${key}2`].equals(outputs[`${key}1`]), `${key}: two workers, one worker: the same bytes`);
  const json = JSON.parse(outputs.json2.toString('utf8'));
  assert.equal(json.length, n);
  const { shape, data } = readNpy(outputs.npy2);
  assert.deepEqual(shape, [n, 10]);
  for (const k of [0, 1, 59999, 60000, 60001, n - 1]) {
    const m = Rotation.fromQuaternion(qs[k]).toMatrix();
    assert.deepEqual(json[k], { t: k, matrix: m }, `JSON row ${k}`);
    assert.deepEqual(Array.from(data.subarray(10 * k, 10 * k + 10)), [k, ...m.flat()], `.npy row ${k}`);
  }
  const halfbad = JSON.parse(outputs.halfbad2.toString('utf8'));
  assert.equal(halfbad.length, n / 2);
  assert.deepEqual(halfbad[0], { t: n / 2, matrix: Rotation.fromQuaternion(qs[n / 2]).toMatrix() });
  assert.equal(halfbad.at(-1).t, n - 1);
});
