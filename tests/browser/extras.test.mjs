// The page's keyframes and Davenport areas (web/extras/), computed in their
// own worker by the facade with every binding. Expected values by hand.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, watch } from './browser.mjs';

let env;
const problems = [];
before(async () => { env = await openBrowser(); });
after(async () => { await env.close(); });

async function open(id) {
  const context = await env.browser.newContext({ viewport: { width: 1366, height: 900 } });
  const page = watch(await context.newPage(), problems);
  const requests = [];
  page.on('request', (r) => requests.push(new URL(r.url()).pathname));
  await page.goto(`${env.url}web/`);
  await page.waitForSelector('body[data-ready="true"]');
  const before = [...requests];
  await page.click(`#${id} > summary`);
  return { context, page, before, requests };
}

const text = (page, sel) => page.$eval(sel, (e) => e.textContent);
const quaternionFields = (page) => page.$$eval('#panel-quaternion input[data-field]', (fs) => fs.map((f) => f.value));

async function keyframes(page, lines) {
  await page.fill('#kf-text', lines);
}

async function at(page, t) {
  const shown = `At t = ${t}:`;
  await page.$eval('#kf-t', (s, v) => { s.value = String(v); s.dispatchEvent(new Event('input', { bubbles: true })); }, t);
  await page.waitForFunction((s) => document.querySelector('#kf-at').textContent.startsWith(s), shown, { timeout: 10000 });
  return text(page, '#kf-at');
}

test('keyframes: the worker loads only when the area opens; Slerp halfway to a quarter turn is an eighth turn', async () => {
  const { context, page, before, requests } = await open('keyframes-card');
  try {
    assert.ok(!before.some((p) => p.endsWith('extras-worker.js')), `not loaded with the page: ${before.join(', ')}`);
    await keyframes(page, '0: 0°, 0, 0, 1\n2: 90°, 0, 0, 1');
    // Halfway (t = 1 of 0..2) from the identity to 90° about z: 45° about z,
    // q = [cos 22.5°, 0, 0, sin 22.5°].
    const shown = await at(page, 1);
    assert.ok(requests.some((p) => p.endsWith('extras-worker.js')));
    assert.match(shown, /q = \[0\.92388, 0, 0, 0\.382683\]/);
    assert.match(shown, /θ = 45° about \(0, 0, 1\)/);
    assert.equal(await text(page, '#kf-rate'), '', 'Slerp reports no rate');
    // Through two keyframes the spline is the same rotation, at the constant
    // rate 90° per 2 units of time about z.
    await page.check('input[name="kf-method"][value="spline"]');
    await page.waitForFunction(() => document.querySelector('#kf-rate').textContent !== '');
    assert.match(await text(page, '#kf-at'), /q = \[0\.92388, 0, 0, 0\.382683\]/);
    assert.equal(await text(page, '#kf-rate'), 'angular rate, in the body frame: (0, 0, 45)° per unit of time');
    await page.click('#kf-load');
    assert.deepEqual(await quaternionFields(page), ['0.92388', '0', '0', '0.382683']);
  } finally {
    await context.close();
  }
});

test('keyframes: three of them; the calculator\'s rotation added as the next one', async () => {
  const { context, page } = await open('keyframes-card');
  try {
    // 0°, 90°, 270° about z at t = 0, 1, 3: at t = 2, Slerp is halfway from
    // 90° to 270°, the short way (the quaternions differ by 180° about z,
    // which Slerp takes as it is): 180° about z, q = [0, 0, 0, 1].
    await keyframes(page, '0: 0°, 0, 0, 1\n1: 90°, 0, 0, 1\n3: 270°, 0, 0, 1');
    assert.match(await at(page, 2), /q = \[0, 0, 0, 1\]/);
    // The default rotation is ZYX (30, 20, 10)°; w = cos15 cos10 cos5 + sin15 sin10 sin5.
    await page.click('#kf-add');
    const last = (await page.inputValue('#kf-text')).split('\n').at(-1);
    const d = Math.PI / 180;
    const w = Math.cos(15 * d) * Math.cos(10 * d) * Math.cos(5 * d) + Math.sin(15 * d) * Math.sin(10 * d) * Math.sin(5 * d);
    assert.ok(last.startsWith('4: w: 0.9515'), last);
    assert.ok(Math.abs(Number(/w: ([^,]+)/.exec(last)[1]) - w) < 1e-15, last);
    assert.equal(await page.getAttribute('#kf-t', 'max'), '4');
  } finally {
    await context.close();
  }
});

test('keyframes: bad input is named, and the area keeps working after it', async () => {
  const { context, page } = await open('keyframes-card');
  try {
    // Each error differs from the one before it: wait for the new one.
    const error = async (lines) => {
      const before = await text(page, '#kf-error');
      await keyframes(page, lines);
      await page.waitForFunction((b) => !['', b].includes(document.querySelector('#kf-error').textContent), before);
      return text(page, '#kf-error');
    };
    assert.equal(await error('0: 0°, 0, 0, 1'), 'at least two keyframes are needed, got 1');
    assert.equal(await error('x: 0°, 0, 0, 1\n1: 90°, 0, 0, 1'), 'line 1: the time must be a number, got "x"');
    assert.equal(await error('0 0°, 0, 0, 1\n1: 90°, 0, 0, 1'), 'line 1: a keyframe is "time: rotation", got "0 0°, 0, 0, 1"');
    assert.match(await error('0: 0°, 0, 0, 1\n0: 90°, 0, 0, 1'), /^The keyframes could not be interpolated: .*times.*increasing/);
    assert.match(await error('0: 0°, 0, 0, 1\n1: 1, 2'), /^line 2: /);
    await keyframes(page, '0: 0°, 0, 0, 1\n2: 90°, 0, 0, 1');
    assert.match(await at(page, 1), /q = \[0\.92388, 0, 0, 0\.382683\]/);
    assert.equal(await text(page, '#kf-error'), '');
  } finally {
    await context.close();
  }
});

test('Davenport angles: the coordinate axes give the Euler angles; tilted axes; orthogonality and gimbal lock', async () => {
  const { context, page } = await open('davenport-card');
  try {
    const angles = async (expected) => {
      await page.waitForFunction((e) => document.querySelector('#dv-angles').textContent.startsWith(e), expected, { timeout: 10000 });
      return text(page, '#dv-angles');
    };
    // The default rotation is intrinsic ZYX (30, 20, 10)°: about z, y, x intrinsic it is (30, 20, 10)°,
    // and the same rotation is extrinsic xyz (10, 20, 30)°.
    assert.equal(await angles('(30, 20, 10)°'), '(30, 20, 10)°');
    await page.fill('#dv-a1', '1, 0, 0');
    await page.fill('#dv-a3', '0, 0, 1');
    await page.selectOption('#dv-order', 'extrinsic');
    assert.equal(await angles('(10, 20, 30)°'), '(10, 20, 30)°');
    // 90° about the first of three tilted axes, (1, 1, 0) (normalised), (0, 0, 1), (1, -1, 0):
    // q = [cos 45°, sin 45° (1, 1, 0)/√2] = [0.707107, 0.5, 0.5, 0].
    await page.fill('#dv-a1', '1, 1, 0');
    await page.fill('#dv-a2', '0, 0, 1');
    await page.fill('#dv-a3', '1, -1, 0');
    await page.fill('#dv-in', '90, 0, 0');
    await page.click('#dv-load');
    await page.waitForFunction(() => document.querySelector('#panel-quaternion input[data-field="q2"]').value === '0.5');
    assert.deepEqual(await quaternionFields(page), ['0.707107', '0.5', '0.5', '0']);
    assert.equal(await angles('(90, 0, 0)°'), '(90, 0, 0)°');
    // Axes that are not orthogonal: named, with their cosine.
    await page.fill('#dv-a2', '1, 0, 0');
    await page.waitForFunction(() => document.querySelector('#dv-error').textContent !== '');
    assert.match(await text(page, '#dv-error'), /consecutive axes must be orthogonal/);
    assert.equal(await text(page, '#dv-angles'), '');
    // z, y, z with β = 0: the first and third turns share an axis.
    await page.fill('#dv-a1', '0, 0, 1');
    await page.fill('#dv-a2', '0, 1, 0');
    await page.fill('#dv-a3', '0, 0, 1');
    await page.fill('#dv-in', '30, 0, 0');
    await page.click('#dv-load');
    assert.match(await angles('(30, 0, 0)°'), /gimbal lock/);
    assert.equal(await text(page, '#dv-error'), '');
    // Units typed win over the page's switch: 90 degrees written as pi/2 rad.
    await page.fill('#dv-in', 'pi/2 rad, 0, 0');
    await page.click('#dv-load');
    await page.waitForFunction(() => document.querySelector('#panel-quaternion input[data-field="q3"]').value === '0.707107');
    assert.deepEqual(await quaternionFields(page), ['0.707107', '0', '0', '0.707107']);
  } finally {
    await context.close();
  }
});

test('a link reopens both areas with their keyframes, method, time, axes and order', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1366, height: 900 } });
  try {
    const page = watch(await context.newPage(), problems);
    await page.goto(`${env.url}web/`);
    await page.waitForSelector('body[data-ready="true"]');
    await page.click('#keyframes-card > summary');
    await keyframes(page, '0: 0°, 0, 0, 1\n2: 90°, 0, 0, 1');
    await page.check('input[name="kf-method"][value="spline"]');
    await at(page, 1);
    await page.click('#davenport-card > summary');
    await page.fill('#dv-a1', '1, 0, 0');
    await page.fill('#dv-a3', '0, 0, 1');
    await page.selectOption('#dv-order', 'extrinsic');
    await page.waitForFunction(() => /kft=1&/.test(location.hash) && /dvo=extrinsic/.test(location.hash));
    const link = await page.evaluate(() => location.href);
    const again = watch(await context.newPage(), problems);
    await again.goto(link);
    await again.waitForSelector('body[data-ready="true"]');
    assert.equal(await again.$eval('#keyframes-card', (d) => d.open), true);
    assert.equal(await again.$eval('input[name="kf-method"][value="spline"]', (r) => r.checked), true);
    await again.waitForFunction(() => document.querySelector('#kf-at').textContent.startsWith('At t = 1:'));
    assert.match(await text(again, '#kf-at'), /q = \[0\.92388, 0, 0, 0\.382683\]/);
    // The default rotation, intrinsic ZYX (30, 20, 10)°, is extrinsic xyz (10, 20, 30)°.
    await again.waitForFunction(() => document.querySelector('#dv-angles').textContent !== '');
    assert.equal(await text(again, '#dv-angles'), '(10, 20, 30)°');
  } finally {
    await context.close();
  }
});

test('no console errors, exceptions or policy violations in the areas above', () => {
  assert.deepEqual(problems, []);
});
