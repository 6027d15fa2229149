// The built page is prerendered (scripts/build-page.mjs): its first paint
// shows the default rotation before the script runs. What it shows must be
// exactly what the running page shows, what was typed before the script ran
// must be kept, and a link's own rotation must never be shown as the default.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, watch } from './browser.mjs';

let env;
before(async () => { env = await openBrowser(); });
after(async () => { await env.close(); });

/** The calculator's fields (what the first result fills), and the text of its panels. */
const snapshot = () => ({
  fields: [...document.querySelectorAll('.panel input, .panel select, #paste textarea, #frame-from, #frame-to')].map((f) =>
    `${f.closest('[id]')?.id} ${f.dataset.field ?? f.id ?? f.name} ${f.type === 'radio' || f.type === 'checkbox' ? f.checked : f.value}`),
  panels: [...document.querySelectorAll('.panel')].map((p) => `${p.id}${p.hidden ? ' hidden' : ''}: ${p.textContent.replace(/\s+/g, ' ').trim()}`),
  settings: [...document.querySelectorAll('header input, header select')].map((f) => `${f.id || f.name} ${f.type === 'radio' ? f.checked : f.value}`),
});

test('the prerendered page, read with JavaScript off, is what the running page shows', async () => {
  const off = await env.browser.newContext({ javaScriptEnabled: false, viewport: { width: 1366, height: 900 } });
  const on = await env.browser.newContext({ viewport: { width: 1366, height: 900 } });
  try {
    const still = await off.newPage();
    await still.goto(`${env.url}web/`);
    // The test's own script runs with JavaScript off; the page's never does.
    const prerendered = await still.evaluate(snapshot);
    const live = await on.newPage();
    const problems = [];
    watch(live, problems);
    await live.goto(`${env.url}web/`);
    await live.waitForSelector('body[data-ready="true"]');
    const shown = await live.evaluate(snapshot);
    assert.equal(await still.evaluate(() => document.body.dataset.ready), undefined, 'the page script did not run with JavaScript off');
    assert.deepEqual(prerendered.fields, shown.fields);
    assert.deepEqual(prerendered.panels, shown.panels);
    assert.deepEqual(prerendered.settings, shown.settings);
    // The default is ZYX (30, 20, 10)°, known by hand: w = cos15·cos10·cos5 + sin15·sin10·sin5.
    const d = Math.PI / 180;
    const w = Math.cos(15 * d) * Math.cos(10 * d) * Math.cos(5 * d) + Math.sin(15 * d) * Math.sin(10 * d) * Math.sin(5 * d);
    assert.ok(prerendered.fields.includes(`panel-quaternion q0 ${w.toPrecision(6)}`), prerendered.fields.join('\n'));
    assert.deepEqual(problems, []);
  } finally {
    await off.close();
    await on.close();
  }
});

test('a rotation typed before the script has started is kept and computed', async () => {
  const context = await env.browser.newContext();
  try {
    const page = await context.newPage();
    // Typed as soon as the document is parsed, before the first frame (the
    // script starts after it): yaw 90°, pitch 0, roll 0.
    await page.addInitScript(() => {
      document.addEventListener('DOMContentLoaded', () => {
        for (const [i, v] of ['90', '0', '0'].entries()) document.querySelector(`#panel-euler input[data-field="e${i}"]`).value = v;
      });
    });
    await page.goto(`${env.url}web/`);
    await page.waitForSelector('body[data-ready="true"]');
    const q = await page.$$eval('#panel-quaternion input[data-field]', (fs) => fs.map((f) => f.value));
    assert.deepEqual(q, ['0.707107', '0', '0', '0.707107']); // cos 45°, 0, 0, sin 45°
    const euler = await page.$$eval('#panel-euler input[data-field]', (fs) => fs.map((f) => f.value));
    assert.deepEqual(euler, ['90', '0', '0']);
  } finally {
    await context.close();
  }
});

test('a link shows its own rotation, and hides the prerendered default until then', async () => {
  const context = await env.browser.newContext();
  try {
    const page = await context.newPage();
    // What the first frame would show: recorded when the page's parser is done.
    await page.addInitScript(() => {
      document.addEventListener('DOMContentLoaded', () => {
        window.firstFrame = { hidden: getComputedStyle(document.querySelector('main')).visibility === 'hidden' };
      });
    });
    // A link to a quaternion of a half turn about z, in the page's own hash format.
    const live = await context.newPage();
    await live.goto(`${env.url}web/`);
    await live.waitForSelector('body[data-ready="true"]');
    await live.fill('#panel-quaternion input[data-field="q0"]', '0');
    await live.fill('#panel-quaternion input[data-field="q3"]', '1');
    await live.fill('#panel-quaternion input[data-field="q1"]', '0');
    await live.fill('#panel-quaternion input[data-field="q2"]', '0');
    await live.click('#copy-link').catch(() => {});
    await live.waitForFunction(() => location.hash.length > 1);
    const link = await live.evaluate(() => location.href);
    await page.goto(link);
    await page.waitForSelector('body[data-ready="true"]');
    assert.equal(await page.evaluate(() => window.firstFrame.hidden), true, 'the default was hidden before the link was read');
    assert.equal(await page.evaluate(() => getComputedStyle(document.querySelector('main')).visibility), 'visible');
    const euler = await page.$$eval('#panel-euler input[data-field]', (fs) => fs.map((f) => f.value));
    assert.deepEqual(euler, ['180', '0', '0']); // ZYX of a half turn about z: yaw 180°
  } finally {
    await context.close();
  }
});
