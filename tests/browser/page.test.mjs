// The calculator in headless Chromium: type into a panel, read the others.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, newPage } from './browser.mjs';

let env;
before(async () => { env = await openBrowser(); });
after(async () => { await env?.close(); });

const S = Math.SQRT1_2;

async function typeInto(page, panel, values) {
  const inputs = page.locator(`#${panel} input[data-field]`);
  for (let i = 0; i < values.length; ++i) await inputs.nth(i).fill(String(values[i]));
}
async function read(page, panel) {
  return page.locator(`#${panel} input[data-field]`).evaluateAll((els) => els.map((e) => Number(e.value)));
}
function close(actual, expected, tol = 5e-6) { // the page shows 6 significant digits
  assert.equal(actual.length, expected.length);
  actual.forEach((a, i) => assert.ok(Math.abs(a - expected[i]) <= tol, `${JSON.stringify(actual)} vs ${JSON.stringify(expected)}`));
}

test('typing a quaternion updates the matrix and the Euler angles', async () => {
  const { page, problems } = await newPage(env.browser, env.url);
  await typeInto(page, 'panel-quaternion', [S, 0, 0, S]); // 90 deg about z
  close(await read(page, 'panel-matrix'), [0, -1, 0, 1, 0, 0, 0, 0, 1]);
  close(await read(page, 'panel-euler'), [Math.PI / 2, 0, 0]); // ZYX: yaw 90 deg
  close(await read(page, 'panel-angle-axis'), [Math.PI / 2, 0, 0, 1]);
  close(await read(page, 'panel-rotation-vector'), [0, 0, Math.PI / 2]);
  assert.match(await page.locator('#panel-angle-axis [data-pairs]').innerText(), /Two pairs/);
  assert.ok(await page.locator('#panel-quaternion').evaluate((e) => e.classList.contains('source')));
  // Degrees switch converts every angle shown.
  await page.locator('input[name="units"][value="deg"]').check();
  close(await read(page, 'panel-euler'), [90, 0, 0]);
  assert.deepEqual(problems, []);
  await page.close();
});

test('an invalid field shows its error and leaves the other panels on the last valid rotation', async () => {
  const { page, problems } = await newPage(env.browser, env.url);
  await typeInto(page, 'panel-quaternion', [0, 0, 0, 1]); // half turn about z
  await page.locator('#panel-quaternion input').nth(3).fill('0');
  assert.match(await page.locator('#panel-quaternion [data-error]').innerText(), /zero length/);
  close(await read(page, 'panel-matrix'), [-1, 0, 0, 0, -1, 0, 0, 0, 1]);
  await page.locator('#panel-quaternion input').nth(0).fill('abc');
  assert.match(await page.locator('#panel-quaternion [data-error]').innerText(), /not a number: "abc"/);
  await page.locator('#panel-quaternion input').nth(0).fill('1');
  assert.equal(await page.locator('#panel-quaternion [data-error]').innerText(), '');
  close(await read(page, 'panel-matrix'), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  // A reflection is refused with the reason.
  await typeInto(page, 'panel-matrix', [1, 0, 0, 0, 1, 0, 0, 0, -1]);
  assert.match(await page.locator('#panel-matrix [data-error]').innerText(), /det R = -1 is not positive \(a reflection/);
  assert.deepEqual(problems, []);
  await page.close();
});

test('the identity shows "any axis"; Euler sequence picker says intrinsic or extrinsic', async () => {
  const { page, problems } = await newPage(env.browser, env.url);
  await typeInto(page, 'panel-rotation-vector', [0, 0, 0]);
  assert.match(await page.locator('#panel-angle-axis [data-pairs]').innerText(), /any unit axis/);
  await page.locator('#euler-seq').selectOption('xyz');
  assert.match(await page.locator('#euler-words').innerText(), /Extrinsic \(fixed axes\)/);
  await page.locator('#euler-seq').selectOption('ZXZ');
  assert.match(await page.locator('#euler-words').innerText(), /Intrinsic \(moving axes\)/);
  await typeInto(page, 'panel-euler', [0.3, 0, 0.2]);
  assert.match(await page.locator('#panel-euler [data-warning]').innerText(), /Gimbal lock/);
  close(await read(page, 'panel-angle-axis'), [0.5, 0, 0, 1]);
  assert.deepEqual(problems, []);
  await page.close();
});
