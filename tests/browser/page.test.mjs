// The calculator page in headless Chromium: one browser, a few pages.
// Expectations are derived by hand (see the comments), never read back from
// the page's own output. Every page is watched for console errors, uncaught
// exceptions and dialogs; the last test asserts there were none.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import vm from 'node:vm';
import { gzipSync } from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { openBrowser, watch } from './browser.mjs';
import { parseRotationText } from '../../src/js/parse.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));
const SHOTS = join(root, 'build', 'screenshots');
const S = Math.SQRT1_2;
const PI = Math.PI;

let env;
let context;
let page; // the shared page most tests use
const problems = [];

before(async () => {
  env = await openBrowser();
  context = await env.browser.newContext({ viewport: { width: 1200, height: 900 }, permissions: ['clipboard-read', 'clipboard-write'] });
  page = await open();
});
after(async () => { await env?.close(); });

// These tests were written for radians and a fixed matrix tolerance of 1e-6,
// which a link can still choose; the page's own defaults (degrees, a matrix
// read as typed to its digits) are tested in keep-open.test.mjs.
const CLASSIC = '#units=rad&tol=1e-6';

/** A new page of the shared context, loaded and ready. */
async function open(hash = CLASSIC, ctx = context) {
  const p = watch(await ctx.newPage(), problems);
  await p.goto(`${env.url}web/${hash}`);
  await p.waitForSelector('body[data-ready="true"]');
  return p;
}

/** Reload the shared page from scratch (a fresh state; the hash is cleared). */
async function fresh(hash = CLASSIC) {
  await page.goto('about:blank');
  await page.goto(`${env.url}web/${hash}`);
  await page.waitForSelector('body[data-ready="true"]');
}

const inputs = (kind, p = page) => p.locator(`#panel-${kind} input[data-field]`);
async function type(kind, values, p = page) {
  const fields = inputs(kind, p);
  for (let i = 0; i < values.length; ++i) await fields.nth(i).fill(String(values[i]));
}
const read = (kind, p = page) => inputs(kind, p).evaluateAll((els) => els.map((e) => Number(e.value)));
const textOf = (selector, p = page) => p.locator(selector).innerText();

/** Six significant digits are shown: compare to a relative 5e-6. */
function close(actual, expected, rel = 5e-6, what = '') {
  assert.equal(actual.length, expected.length, what);
  actual.forEach((a, i) => assert.ok(Math.abs(a - expected[i]) <= rel * Math.max(1, Math.abs(expected[i])),
    `${what} ${JSON.stringify(actual)} vs ${JSON.stringify(expected)}`));
}
async function units(u, p = page) { await p.locator(`input[name="units"][value="${u}"]`).check(); }
const isSource = (kind, p = page) => p.locator(`#panel-${kind}`).evaluate((e) => e.classList.contains('source') && !e.querySelector('[data-badge]').hidden);

test('typing into each panel updates the others to hand-derived values', async () => {
  await fresh();
  // Quaternion [sqrt(1/2), 0, 0, sqrt(1/2)]: 90 degrees about z.
  await type('quaternion', [S, 0, 0, S]);
  close(await read('matrix'), [0, -1, 0, 1, 0, 0, 0, 0, 1], 5e-6, 'matrix');
  close(await read('angleAxis'), [PI / 2, 0, 0, 1], 5e-6, 'angle-axis');
  close(await read('rotationVector'), [0, 0, PI / 2], 5e-6, 'rotation vector');
  close(await read('euler'), [PI / 2, 0, 0], 5e-6, 'ZYX');
  assert.ok(await isSource('quaternion'));
  assert.ok(!(await isSource('matrix')));
  assert.match(await textOf('#panel-angleAxis [data-pairs]'), /Two pairs name this rotation/);
  assert.match(await textOf('#panel-quaternion [data-equiv]'), /−q = \[-0\.707107, 0, 0, -0\.707107\] are the same rotation/);

  // Matrix Rx(90 deg), typed row by row: q = [sqrt(1/2), sqrt(1/2), 0, 0]; ZYX = (0, 0, 90 deg).
  await type('matrix', [1, 0, 0, 0, 0, -1, 0, 1, 0]);
  close(await read('quaternion'), [S, S, 0, 0], 5e-6, 'q of Rx90');
  close(await read('euler'), [0, 0, PI / 2], 5e-6, 'ZYX of Rx90');
  assert.ok(await isSource('matrix'));
  assert.match(await textOf('#panel-matrix [data-diagnostics]'), /det R = 1, ‖RᵀR − I‖F = 0: a rotation/);

  // Angle-axis in degrees: 120 deg about (1, 1, 1) (not unit) cycles the axes x -> y -> z -> x:
  // q = [1/2, 1/2, 1/2, 1/2], R = [[0,0,1],[1,0,0],[0,1,0]], e = 120/sqrt(3) (1,1,1) deg, ZYX = (90, 0, 90).
  await units('deg');
  await type('angleAxis', [120, 1, 1, 1]);
  close(await read('quaternion'), [0.5, 0.5, 0.5, 0.5]);
  close(await read('matrix'), [0, 0, 1, 1, 0, 0, 0, 1, 0]);
  const e = 120 / Math.sqrt(3);
  close(await read('rotationVector'), [e, e, e]);
  close(await read('euler'), [90, 0, 90]);

  // Rotation vector (0, 0, 1.5) rad = 85.9437 deg: q = [cos 0.75, 0, 0, sin 0.75].
  await units('rad');
  await type('rotationVector', [0, 0, 1.5]);
  close(await read('quaternion'), [Math.cos(0.75), 0, 0, Math.sin(0.75)]);
  close(await read('angleAxis'), [1.5, 0, 0, 1]);

  // Extrinsic zyx (90, 0, 90) deg: R = Rx(90) Ry(0) Rz(90) = [[0,-1,0],[0,0,-1],[1,0,0]]:
  // trace 0 (120 deg), sin(theta) v = (1, -1, 1)/2, so q = [1/2, 1/2, -1/2, 1/2].
  await units('deg');
  await page.locator('#euler-seq').selectOption('zyx');
  await type('euler', [90, 0, 90]);
  close(await read('matrix'), [0, -1, 0, 0, 0, -1, 1, 0, 0]);
  close(await read('quaternion'), [0.5, 0.5, -0.5, 0.5]);
  assert.match(await textOf('#euler-words'), /^Extrinsic \(fixed axes\): α about z, then β about y, then γ about x, all fixed/);
  // The same numbers intrinsic ZYX: Rz(90) Ry(0) Rx(90) = [[0,0,1],[1,0,0],[0,1,0]].
  await page.locator('#euler-seq').selectOption('ZYX');
  await type('euler', [90, 0, 90]);
  close(await read('matrix'), [0, 0, 1, 1, 0, 0, 0, 1, 0]);
  assert.match(await textOf('#euler-words'), /^Intrinsic \(moving axes\)/);

  // The quaternion order switch: the same rotation as x, y, z, w, labels follow.
  await page.locator('input[name="order"][value="xyzw"]').check();
  close(await read('quaternion'), [0.5, 0.5, 0.5, 0.5]);
  await type('rotationVector', [0, 0, 90]);
  close(await read('quaternion'), [0, 0, S, S]);
  assert.deepEqual(await page.locator('#panel-quaternion [data-q-label]').allInnerTexts(), ['x', 'y', 'z', 'w']);
  await type('quaternion', [0, 0, 1, 0]); // xyzw: half turn about z
  close(await read('matrix'), [-1, 0, 0, 0, -1, 0, 0, 0, 1]);
  assert.match(await textOf('#panel-angleAxis [data-pairs]'), /A half turn .*two pairs, \[180°, \(0, 0, 1\)\] and \[180°, \(0, 0, -1\)\]/s);
  assert.match(await textOf('#panel-rotationVector [data-equiv]'), /e and −e = \(-0, -0, -180\)|e and −e = \(0, 0, -180\)/);
  await page.locator('input[name="order"][value="wxyz"]').check();
  close(await read('quaternion'), [0, 0, 0, 1]); // the typed x,y,z,w reordered, not renormalised

  // The identity: any axis.
  await type('rotationVector', [0, 0, 0]);
  assert.match(await textOf('#panel-angleAxis [data-pairs]'), /The identity: θ = 0, and any unit axis v names it/);

  // MRP and Gibbs panels: 90 deg about z gives
  // p = tan(22.5 deg) z and g = tan(45 deg) z.
  assert.equal(await page.locator('#panel-mrp').isHidden(), false, 'the MRP panel is shown');
  assert.equal(await page.locator('#panel-rodrigues').isHidden(), false, 'the Rodrigues panel is shown');
  await type('angleAxis', [90, 0, 0, 1]);
  close(await read('mrp'), [0, 0, Math.tan(PI / 8)]);
  close(await read('rodrigues'), [0, 0, 1]);
  await type('mrp', [0, 0, Math.tan(PI / 8)]);
  close(await read('quaternion'), [S, 0, 0, S]);
  await type('quaternion', [0, 1, 0, 0]);
  assert.match(await textOf('#panel-rodrigues [data-unavailable]'), /half turn/i);
});

test('Euler panel: axis letters in rotation order, gimbal lock family, the second solution', async () => {
  await fresh();
  await units('deg');
  await page.locator('#euler-seq').selectOption('xzx');
  assert.deepEqual(await page.locator('#panel-euler [data-axis-label]').allInnerTexts(), ['α · x (°)', 'β · z (°)', 'γ · x (°)']);
  await page.locator('#euler-seq').selectOption('ZYX');
  assert.deepEqual(await page.locator('#panel-euler [data-axis-label]').allInnerTexts(), ['yaw α · Z (°)', 'pitch β · Y (°)', 'roll γ · X (°)']);
  // Rz(a) Ry(90) Rx(c) = Rz(a - c) Ry(90): only a - c is fixed, here 90.
  await type('euler', [90, 90, 0]);
  close(await read('matrix'), [0, -1, 0, 0, 0, 1, -1, 0, 0]);
  const warning = await textOf('#panel-euler [data-warning]');
  assert.match(warning, /Gimbal lock: β is at 90°/);
  assert.match(warning, /Only their difference is fixed, α − γ = 90°/);
  // Not locked: no warning, and the second solution.
  await type('euler', [10, 20, 30]);
  assert.equal(await textOf('#panel-euler [data-warning]'), '');
  const alt = await textOf('#panel-euler [data-alt]');
  assert.notEqual(alt, '', 'the second solution is shown');
  // ZYX: (a, b, c) and (a + 180, 180 - b, c + 180), wrapped: (-170, 160, -150).
  const numbers = alt.match(/\(α, β, γ\) = \(([^)]*)\)/)[1].split(',').map(Number);
  close(numbers, [-170, 160, -150]);
});

test('precision: 6 significant digits by default, adjustable, full precision one click away', async () => {
  await fresh();
  await type('quaternion', [S, 0, 0, S]);
  assert.equal(await inputs('matrix').nth(1).inputValue(), '-1');
  assert.equal(await inputs('euler').nth(0).inputValue(), '1.5708');
  await page.locator('#digits').selectOption('3');
  assert.equal(await inputs('euler').nth(0).inputValue(), '1.57');
  await page.locator('#full-precision').click();
  assert.equal(await page.locator('#full-precision').getAttribute('aria-pressed'), 'true');
  assert.equal(Number(await inputs('euler').nth(0).inputValue()), PI / 2);
  assert.equal(Number(await inputs('angleAxis').nth(0).inputValue()), PI / 2);
  await page.locator('#full-precision').click();
  assert.equal(await inputs('euler').nth(0).inputValue(), '1.57');
  // Each output says how far the digits shown are from the input.
  assert.match(await textOf('#panel-matrix [data-check]'), /Round trip: rebuilt from the digits shown, .* rad from the input/);
  assert.equal(await textOf('#panel-quaternion [data-check]'), 'This is the input.');
});

test('diagnostics: det and orthogonality, reject with reason, nearest rotation, reflection, quaternion norm', async () => {
  await fresh();
  // diag(1, 1, 1.1): M^T M - I = diag(0, 0, 0.21), det 1.1.
  await type('matrix', [1, 0, 0, 0, 1, 0, 0, 0, 1.1]);
  assert.match(await textOf('#panel-matrix [data-error]'), /not a rotation matrix: \|\|R\^T R - I\|\|_F = 0\.21 exceeds the tolerance 0\.000001 \(det R = 1\.1\)/);
  assert.match(await textOf('#panel-matrix [data-diagnostics]'), /det R = 1\.1, ‖RᵀR − I‖F = 0\.21: not a rotation/);
  const before = await read('quaternion');
  await page.locator('#use-nearest').click();
  // The nearest rotation to diag(1, 1, 1.1) is I. Its singular values 1.1, 1, 1 give the largest
  // turn atan2(0.1, 2 sqrt(1.1)) = 2.7294 deg, where the facade reports it.
  close(await read('matrix'), [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  close(await read('quaternion'), [1, 0, 0, 0]);
  const note = await textOf('#panel-matrix [data-nearest]');
  assert.match(note, /Replaced the typed matrix M by the nearest rotation R/);
  assert.match(note, /it is 2\.73° from what was typed/);
  assert.notDeepEqual(before, [1, 0, 0, 0]);
  assert.equal(await textOf('#panel-matrix [data-error]'), '');
  assert.ok(await page.locator('#use-nearest').isHidden());

  // A reflection is explained and never accepted; no nearest-rotation offer.
  await type('matrix', [1, 0, 0, 0, 1, 0, 0, 0, -1]);
  assert.match(await textOf('#panel-matrix [data-error]'), /det R = -1 is not positive \(a reflection/);
  assert.match(await textOf('#panel-matrix [data-reflection]'), /reflection .* refused rather than “fixed”/);
  assert.ok(await page.locator('#use-nearest').isHidden());
  close(await read('quaternion'), [1, 0, 0, 0]); // the last valid rotation stays

  // The tolerance is a choice: 1.001 on the diagonal is accepted at 1e-2, with the numbers shown.
  await page.locator('#tolerance').selectOption('1e-2');
  await type('matrix', [1, 0, 0, 0, 1, 0, 0, 0, 1.001]);
  assert.equal(await textOf('#panel-matrix [data-error]'), '');
  assert.match(await textOf('#panel-matrix [data-diagnostics]'), /det R = 1\.001, ‖RᵀR − I‖F = 0\.002: read as typed to 4 digits \(accepted by the tolerance 1e-2\); the nearest rotation, used everywhere, is 0\.0005 rad away/);

  // The norm a typed quaternion had: |(0, 3, 0, 4)| = 5.
  await type('quaternion', [0, 3, 0, 4]);
  assert.match(await textOf('#panel-quaternion [data-norm]'), /\|q\| = 5 as typed, before normalisation/);
  close(await read('quaternion'), [0, 3, 0, 4]); // the source panel keeps what was typed
  // q / |q| = (0, 0.6, 0, 0.8): a half turn, R = 2 v v^T - I with v = (0.6, 0, 0.8).
  close(await read('matrix'), [-0.28, 0, 0.96, 0, -1, 0, 0.96, 0, 0.28]);
});

test('every error message appears next to its field and clears', async () => {
  await fresh();
  const cases = [
    ['quaternion', [1, 0, 0, 'abc'], /quaternion z is not a number: "abc"/, [1, 0, 0, 0]],
    ['quaternion', [1, 0, 0, ''], /quaternion z is empty/, [1, 0, 0, 0]],
    ['quaternion', [0, 0, 0, 0], /q has zero length/, [1, 0, 0, 0]],
    ['matrix', [1, 0, 0, 0, 1, 0, 0, 0, 'x'], /R row 3, column 3 is not a number: "x"/, [1, 0, 0, 0, 1, 0, 0, 0, 1]],
    ['matrix', [2, 0, 0, 0, 2, 0, 0, 0, 2], /exceeds the tolerance/, [1, 0, 0, 0, 1, 0, 0, 0, 1]],
    ['matrix', [1, 0, 0, 0, 1, 0, 0, 0, 0], /det R = 0 is not positive \(singular/, [1, 0, 0, 0, 1, 0, 0, 0, 1]],
    ['angleAxis', [1, 0, 0, 0], /axis has zero length/, [1, 0, 0, 1]],
    ['angleAxis', ['1..2', 0, 0, 1], /θ .* is not a number: "1\.\.2"/, [1, 0, 0, 1]],
    ['rotationVector', ['1.5e308', '1.5e308', '1.5e308'], /overflows/, [0, 0, 1]],
    ['rotationVector', ['0x10', 0, 0], /is not a number: "0x10"/, [0, 0, 1]],
    ['euler', ['NaN', 0, 0], /first angle α, about Z, radians is not a number: "NaN"/, [0, 0, 0]],
  ];
  for (const [kind, bad, message, good] of cases) {
    await type(kind, bad);
    assert.match(await textOf(`#panel-${kind} [data-error]`), message, `${kind} ${bad}`);
    await type(kind, good);
    assert.equal(await textOf(`#panel-${kind} [data-error]`), '', `${kind} clears`);
    assert.equal(await page.locator(`#panel-${kind} input[aria-invalid="true"]`).count(), 0);
  }
  // Paste box errors.
  for (const [text, message] of [['abc', /cannot read "abc"/], ['1 2', /found 2 numbers/], ['90° 1 rad 0', /mix degrees and radians/]]) {
    await page.locator('#paste-text').fill(text);
    assert.match(await textOf('#paste-error'), message);
  }
  await page.locator('#paste-text').fill('');
  assert.equal(await textOf('#paste-error'), '');
  // Operand and vector errors.
  const a = page.locator('#op-a [data-op-text]');
  await a.fill('1 2 zebra');
  assert.match(await textOf('#op-a [data-op-error]'), /cannot read "zebra"/);
  await a.fill('90°, 0, 0, 1');
  assert.equal(await textOf('#op-a [data-op-error]'), '');
  await page.locator('#op-v').fill('1 2');
  assert.match(await textOf('#op-v-error'), /the vector takes 3 numbers \(or 3 for each of several vectors\), got 2/);
  await page.locator('#op-v').fill('1 0 0');
  assert.equal(await textOf('#op-v-error'), '');
  assert.ok(await page.locator('#op-from').isEnabled(), 'from/to vectors are enabled');
  await page.locator('#op-from').fill('0 0 0');
  assert.match(await textOf('#op-two-error'), /zero/i);
  await page.locator('#op-from').fill('1 0 0');
  assert.equal(await textOf('#op-two-error'), '');
  // A link part that cannot be read is reported, then gone on a clean link.
  await fresh('#units=furlongs');
  assert.match(await textOf('#link-problems'), /"units" = "furlongs" is not one of rad, deg/);
  await fresh('#units=deg');
  assert.equal(await textOf('#link-problems'), '');
});

test('the paste box reads every format and asks when the count is ambiguous', async () => {
  await fresh();
  const rz90 = [S, 0, 0, S];
  const formats = [
    ['plain, newlines', '0 -1 0\n1 0 0\n0 0 1', 'matrix', rz90],
    ['plain, semicolons', '0, -1, 0; 1, 0, 0; 0, 0, 1', 'matrix', rz90],
    ['bracketed', '[[0, -1, 0], [1, 0, 0], [0, 0, 1]]', 'matrix', rz90],
    ['NumPy', 'array([[ 6.123234e-17, -1.000000e+00,  0.000000e+00],\n       [ 1.000000e+00,  6.123234e-17,  0.000000e+00],\n       [ 0.000000e+00,  0.000000e+00,  1.000000e+00]])', 'matrix', rz90],
    ['MATLAB', '[0 -1 0; 1 0 0; 0 0 1]', 'matrix', rz90],
    ['JSON', '{"quaternion": [0.7071067811865476, 0, 0, 0.7071067811865476]}', 'quaternion', rz90],
    ['ROS', 'orientation:\n  x: 0.0\n  y: 0.0\n  z: 0.7071068\n  w: 0.7071068', 'quaternion', rz90],
    ['ROS Pose', 'pose:\n  position: {x: 1.0, y: 2.0, z: 3.0}\n  orientation: {x: 0.0, y: 0.0, z: 0.7071068, w: 0.7071068}', 'quaternion', rz90],
    ['degrees', '90°, 0, 0, 1', 'angleAxis', rz90],
  ];
  for (const [name, text, kind, q] of formats) {
    await page.locator('#paste-text').fill(text);
    assert.equal(await textOf('#paste-error'), '', name);
    assert.match(await textOf('#paste-read'), /^Read \d+ numbers/, name);
    close(await read('quaternion'), q, 5e-6, name);
    assert.ok(await isSource(kind), `${name}: ${kind} is the source`);
  }
  assert.match(await textOf('#paste-read'), /as: angle-axis, in degrees. Converted to radians/);
  // Four plain numbers: which order? The page asks; x, y, z, w makes [0, 0, 0, 1] the identity.
  await page.locator('#paste-text').fill('0 0 0 1');
  assert.match(await textOf('#paste-read'), /Read 4 numbers .*Which is it\?/);
  const choices = page.locator('#paste-choices button');
  assert.deepEqual(await choices.allInnerTexts(), ['quaternion [w, x, y, z]', 'quaternion [x, y, z, w]', 'angle-axis [θ, vx, vy, vz]']);
  await choices.nth(1).click();
  close(await read('quaternion'), [1, 0, 0, 0]);
  await page.locator('#paste-text').fill('0 0 0 1');
  await page.locator('#paste-choices button').nth(0).click();
  close(await read('matrix'), [-1, 0, 0, 0, -1, 0, 0, 0, 1]); // w, x, y, z: half turn about z
  // Three numbers in degrees: rotation vector or Euler angles (in the page's sequence).
  await page.locator('#paste-text').fill('[0, 0, 90] deg');
  const three = await page.locator('#paste-choices button').allInnerTexts();
  assert.deepEqual(three, ['rotation vector θ·v', 'Euler angles (ZYX, intrinsic)']);
  await page.locator('#paste-choices button').nth(1).click();
  // ZYX (0, 0, 90 deg) = Rx(90).
  close(await read('quaternion'), [S, S, 0, 0]);
  assert.ok(await isSource('euler'));
  // A pasted non-rotation goes through the same diagnostics as a typed one.
  await page.locator('#paste-text').fill('[1 0 0; 0 1 0; 0 0 -1]');
  assert.match(await textOf('#paste-error'), /rotation matrix: .*a reflection/);
  assert.ok(await page.locator('#panel-matrix [data-reflection]').isVisible());
});

test('copy as code: every target, checked by its own syntax where a checker is at hand', async () => {
  await fresh();
  await units('deg');
  await type('angleAxis', [123.4, 1, -2, 3]);
  const options = await page.locator('#code-buttons button').evaluateAll((bs) => bs.map((b) => b.dataset.format));
  assert.deepEqual(options, ['scipy', 'numpy', 'eigen', 'three', 'glmatrix', 'matlab', 'ros', 'tf2cpp', 'tf2py', 'urdf', 'json']);
  const code = {};
  // URDF needs the rpy the page does not pass yet (r.toEuler('xyz').angles);
  // its numbers are checked in tests/node/code.test.mjs.
  for (const id of options.filter((o) => o !== 'urdf')) {
    // One click copies: the clipboard gets exactly the snippet shown.
    await page.locator(`#code-buttons button[data-format="${id}"]`).click();
    await page.waitForFunction(() => /^Copied as /.test(document.querySelector('#copy-status').textContent));
    code[id] = await page.locator('#code-text').inputValue();
    assert.equal(await page.evaluate(() => navigator.clipboard.readText()), code[id], id);
    await page.evaluate(() => { document.querySelector('#copy-status').textContent = ''; });
  }
  // JSON parses, and is rotcalc's own format: w, x, y, z at full precision.
  const json = JSON.parse(code.json);
  assert.equal(json.quaternion.length, 4);
  // The quaternion of 123.4 deg about (1, -2, 3)/sqrt(14), by hand.
  const h = (123.4 * PI) / 360;
  const v = [1, -2, 3].map((c) => c / Math.sqrt(14));
  const expected = [Math.cos(h), ...v.map((c) => Math.sin(h) * c)];
  json.quaternion.forEach((c, i) => assert.ok(Math.abs(c - expected[i]) < 1e-15, `json ${c} vs ${expected[i]}`));
  // SciPy: valid Python, x, y, z, w (no scalar_first), the numbers at full precision.
  execFileSync('python3', ['-c', 'import ast, sys; ast.parse(sys.stdin.read())'], { input: code.scipy });
  assert.match(code.scipy, /Rotation\.from_quat\(\[[^\]]+\]\)$/m);
  assert.ok(code.scipy.includes(String(json.quaternion[0])));
  // three.js and gl-matrix: valid JavaScript, x, y, z, w.
  for (const id of ['three', 'glmatrix']) new vm.Script(code[id]);
  assert.ok(code.three.includes(`new THREE.Quaternion(${json.quaternion.slice(1).join(', ')}, ${json.quaternion[0]})`));
  assert.ok(code.glmatrix.includes(`quat.fromValues(${json.quaternion.slice(1).join(', ')}, ${json.quaternion[0]})`));
  // Eigen: compiles against Eigen's headers, w first in the constructor.
  const dir = join(tmpdir(), `rotcalc-eigen-${process.pid}`);
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, 'snippet.cpp'), `#include <Eigen/Geometry>\nint main() {\n${code.eigen}\nreturn R(0, 0) > 2;\n}\n`);
  execFileSync('g++', ['-std=c++17', '-fsyntax-only', '-I/usr/include/eigen3', join(dir, 'snippet.cpp')]);
  assert.match(code.eigen, /constructor takes w first/);
  // MATLAB and ROS read back through the shared parser to the same rotation.
  const matlabR = parseRotationText(code.matlab.split('\n').find((l) => l.startsWith('R = ')));
  assert.equal(matlabR.kind, 'matrix');
  const ros = parseRotationText(code.ros);
  assert.equal(ros.kind, 'quaternion');
  ros.values.forEach((c, i) => assert.ok(Math.abs(c - expected[i]) < 1e-15));
  assert.match(code.matlab, /q = quaternion\(/);
  assert.equal(await page.locator('#code-buttons button[aria-pressed="true"]').getAttribute('data-format'), 'json');
});

test('the permalink holds the whole state and round-trips', async () => {
  await fresh();
  await units('deg');
  await page.locator('input[name="order"][value="xyzw"]').check();
  await page.locator('#digits').selectOption('4');
  await page.locator('#theme').selectOption('dark');
  await page.locator('#tolerance').selectOption('1e-3');
  await page.locator('#euler-seq').selectOption('xzx');
  await type('euler', [10, 20, 30]);
  await page.locator('#explain summary').click();
  await page.locator('#op-a [data-op-kind]').selectOption('rotationVector');
  await page.locator('#op-a [data-op-text]').fill('0 45 0');
  await page.locator('#op-v').fill('0, 2, 0');
  await page.locator('#view').focus();
  await page.keyboard.press('ArrowLeft');
  await page.locator('#copy-link').click();
  const href = await page.evaluate(() => location.href);
  assert.match(href, /#src=euler&in=10%2C20%2C30&units=deg&order=xyzw&digits=4&seq=xzx&theme=dark&tol=1e-3&view=main&explain=1/);
  const snapshot = (p) => p.evaluate(() => ({
    fields: [...document.querySelectorAll('input[data-field], [data-op-text], #op-v, #op-from, #op-to, #op-t')].map((i) => i.value),
    selects: [...document.querySelectorAll('select')].map((s) => s.value),
    radios: [...document.querySelectorAll('header input[type="radio"]:checked')].map((r) => r.value),
    theme: document.documentElement.dataset.theme,
    explain: document.querySelector('#explain').open,
    source: document.querySelector('.panel.source').dataset.kind,
  }));
  const original = await snapshot(page);
  // The arrow key turned the camera from its default (30, 20) by 5 degrees of yaw.
  assert.match(href, /&cam=35%2C20$/);
  const copy = await open(new URL(href).hash);
  const reproduced = await snapshot(copy);
  assert.deepEqual(reproduced, original);
  // The copy's own state, written out again, is the link: the camera too came
  // from the link, not the default. And the 3D view itself turned: one more
  // arrow step there gives 40, not the default's 35.
  await copy.locator('#copy-link').click();
  assert.equal(await copy.evaluate(() => location.hash), new URL(href).hash);
  await copy.locator('#view').focus();
  await copy.keyboard.press('ArrowLeft');
  await copy.locator('#copy-link').click();
  assert.match(await copy.evaluate(() => location.hash), /&cam=40%2C20$/);
  assert.equal(original.source, 'euler');
  assert.deepEqual(original.radios, ['deg', 'xyzw']);
  await copy.close();
  // Going back to the plain page address gives the defaults again: ZYX (30, 20, 10) deg, in radians.
  await fresh();
  assert.deepEqual((await snapshot(page)).radios, ['rad', 'wxyz']);
  close(await read('euler'), [30, 20, 10].map((d) => (d * PI) / 180));
  // A link with settings only, opened on a live page: the same rotation in the new conventions.
  await page.evaluate(() => { location.hash = 'units=deg'; });
  await page.waitForFunction(() => document.querySelector('input[name="units"][value="deg"]').checked);
  close(await read('euler'), [30, 20, 10]);
});

test('a hostile link injects nothing and the page keeps working', async () => {
  const hostile = [
    '#<img src=x onerror="window.__pwned=1">',
    '#<script>window.__pwned=1</script>',
    '#src=quaternion&in=<img src=x onerror=window.__pwned=1>',
    '#a=<img src=x onerror=window.__pwned=1>&ak=auto&b=<svg onload=window.__pwned=1>',
    '#seq=ZYX"><img src=x onerror=window.__pwned=1>',
    '#theme=dark;background:url(javascript:window.__pwned=1)',
    '#units=deg&units=<iframe src=javascript:window.__pwned=1>',
    '#__proto__=1&constructor=x&toString=y&hasOwnProperty=z',
    '#src=__proto__&in=1,0,0,0',
    '#javascript:window.__pwned=1',
    '#%E0%A4%A&%zz=%00',
    `#a=${'x'.repeat(500)}`,
    `#${'&'.repeat(5000)}`,
    '#src=matrix&in=1,0,0,0,1,0,0,0,-1',
  ];
  const p = watch(await context.newPage(), problems);
  for (const [i, hash] of hostile.entries()) {
    if (i < 4) {
      // A fresh load with the link ...
      await p.goto('about:blank');
      await p.goto(`${env.url}web/${hash}`);
      await p.waitForSelector('body[data-ready="true"]');
    } else {
      // ... or the hash changed under a live page: the same checks (faster).
      await p.evaluate((h) => { location.hash = h; }, hash);
      await p.waitForFunction((h) => location.hash === new URL(`http://x/${h}`).hash, hash);
      await p.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0))));
    }
    const result = await p.evaluate(() => ({
      pwned: window.__pwned,
      injected: document.querySelectorAll('img, svg, iframe, object, embed').length,
      scripts: [...document.querySelectorAll('script')].map((e) => `${e.type} ${e.getAttribute('src') ?? ''}`.trim()),
      proto: ({}).polluted,
    }));
    // The page's one script: inline and classic (the parser runs it before the footer), no type, no src.
    assert.deepEqual(result, { pwned: undefined, injected: 0, scripts: [''], proto: undefined }, hash);
    // Still a working calculator.
    await type('quaternion', [S, 0, 0, S], p);
    close(await read('matrix', p), [0, -1, 0, 1, 0, 0, 0, 0, 1], 5e-6, hash);
  }
  // What could not be read is listed as text, never as markup.
  await p.goto('about:blank');
  await p.goto(`${env.url}web/#<img src=x onerror="window.__pwned=1">`);
  await p.waitForSelector('body[data-ready="true"]');
  assert.match(await textOf('#link-problems', p), /unknown part "<img src" in the link/);
  await p.goto('about:blank');
  await p.goto(`${env.url}web/#src=matrix&in=1,0,0,0,1,0,0,0,-1`);
  await p.waitForSelector('body[data-ready="true"]');
  assert.match(await textOf('#link-problems', p), /the rotation was not used: .*a reflection/);
  // A hash changed on a live page goes through the same checks.
  await p.evaluate(() => { location.hash = '<img src=x onerror="window.__pwned=1">&units=<b>deg</b>'; });
  await p.waitForFunction(() => document.querySelector('#link-problems').textContent.includes('<b>deg</b>'));
  assert.deepEqual(await p.evaluate(() => [window.__pwned, document.querySelectorAll('img, b').length]), [undefined, 0]);
  await p.close();
});

test('operations: compose with the order written out, inverse, apply, angle, interpolate, two vectors', async () => {
  await fresh();
  await units('deg');
  // A = 90 deg about z, B = 90 deg about x (the default operands).
  assert.equal(await page.locator('#op-a [data-op-text]').inputValue(), '90°, 0, 0, 1');
  const quaternionOf = async (id) => (await textOf(id)).match(/q = \[([^\]]*)\]/)[1].split(',').map(Number);
  // (sqrt(1/2), 0, 0, sqrt(1/2)) (sqrt(1/2), sqrt(1/2), 0, 0) = (1/2, 1/2, 1/2, 1/2) by the Hamilton product.
  close(await quaternionOf('#op-ab'), [0.5, 0.5, 0.5, 0.5]);
  close(await quaternionOf('#op-ba'), [0.5, 0.5, -0.5, 0.5]);
  assert.match(await textOf('#ops'), /Compose: A·B, apply B, then A/);
  close(await quaternionOf('#op-inv'), [S, 0, 0, -S]);
  assert.equal(await textOf('#op-angle'), '120°');
  // A rotates x to y; read passively, x in A's frame is -y.
  assert.match(await textOf('#op-apply'), /^A v = \(\S+, 1, 0\);\s+passive reading, v in A's frame: Aᵀ v = \(\S+, -1, 0\)$/);
  // Several vectors at once: A takes x to y and y to -x.
  await page.locator('#op-v').fill('1 0 0; 0 1 0');
  assert.match(await textOf('#op-apply'), /^A v for each: \(\S+, 1, 0\), \(-1, \S+, 0\)$/);
  await page.locator('#op-v').fill('1, 0, 0');
  // Any representation: A as a matrix, B as Euler angles in the page's sequence.
  await page.locator('#op-a [data-op-kind]').selectOption('matrix');
  await page.locator('#op-a [data-op-text]').fill('[[0, -1, 0], [1, 0, 0], [0, 0, 1]]');
  await page.locator('#op-b [data-op-kind]').selectOption('euler');
  await page.locator('#op-b [data-op-text]').fill('0 0 90'); // ZYX (0, 0, 90) = Rx(90)
  close(await quaternionOf('#op-ab'), [0.5, 0.5, 0.5, 0.5]);
  // "detect" with four plain numbers asks.
  await page.locator('#op-b [data-op-kind]').selectOption('auto');
  await page.locator('#op-b [data-op-text]').fill('0 0 0 1');
  assert.match(await textOf('#op-b [data-op-error]'), /4 numbers could be .*choose under “Given as”/);
  await page.locator('#op-b [data-op-text]').fill('orientation: {x: 0.7071068, y: 0, z: 0, w: 0.7071068}');
  assert.equal(await textOf('#op-b [data-op-error]'), '');
  // Load a result into the calculator.
  await page.locator('#ops [data-load="ab"]').click();
  close(await read('quaternion'), [0.5, 0.5, 0.5, 0.5]);
  assert.ok(await isSource('quaternion'));
  // "Use the calculator's rotation" copies it exactly.
  await page.locator('#op-a [data-op-use]').click();
  assert.equal(await page.locator('#op-a [data-op-kind]').inputValue(), 'quaternion');
  assert.match(await textOf('#op-a [data-op-read]'), /quaternion \[w, x, y, z\]/);

  assert.ok(await page.locator('#op-t').isEnabled(), 'slerp is enabled');
  // Slerp from 90 deg about z to 90 deg about x: cos(Omega) = 1/2, so the midpoint is
  // (qA + qB)/sqrt(3) = (sqrt(2/3), sqrt(1/6), 0, sqrt(1/6)), at 60 deg from both.
  await page.locator('#op-a [data-op-kind]').selectOption('angleAxis');
  await page.locator('#op-a [data-op-text]').fill('90°, 0, 0, 1');
  await page.locator('#op-b [data-op-text]').fill('90°, 1, 0, 0');
  await page.locator('#op-t').fill('0.5');
  close(await quaternionOf('#op-slerp'), [Math.sqrt(2 / 3), Math.sqrt(1 / 6), 0, Math.sqrt(1 / 6)]);
  await page.locator('#op-t').fill('0');
  close(await quaternionOf('#op-slerp'), [S, 0, 0, S]);
  await page.locator('#op-show').check();
  assert.match(await textOf('#view-desc'), /Interpolated frame/);
  await page.locator('#op-show').uncheck();
  assert.ok(await page.locator('#op-from').isEnabled(), 'from/to vectors are enabled');
  // x to y: 90 deg about z.
  await page.locator('#op-from').fill('1 0 0');
  await page.locator('#op-to').fill('0 2 0');
  close(await quaternionOf('#op-two'), [S, 0, 0, S]);
  // Anti-parallel: a half turn (w = 0) about an axis perpendicular to x.
  await page.locator('#op-to').fill('-1 0 0');
  const half = await quaternionOf('#op-two');
  assert.ok(Math.abs(half[0]) < 1e-6 && Math.abs(half[1]) < 1e-6, JSON.stringify(half));
});

test('the explain view walks the chapter with the current numbers', async () => {
  await fresh();
  await page.locator('#explain summary').click();
  await page.waitForFunction(() => document.querySelector('#explain-body').textContent.includes('Which branch applies')); // its toggle event comes in a task of its own
  await type('quaternion', [S, 0, 0, S]); // 90 deg about z: trace 1, cos 0, R - R^T = [[0,-2,0],[2,0,0],[0,0,0]]
  const body = () => textOf('#explain-body');
  let t = await body();
  const [, trace, cos] = t.match(/trace R = (\S+),\s+cos θ = \(trace R − 1\) \/ 2 = (\S+)/);
  close([Number(trace), Number(cos)], [1, 0], 1e-15); // cos(90 deg) is 2.2e-16 in doubles
  assert.match(t, /sin θ · v = .* = \(0, 0, 1\),\s+\|sin θ\| = 1/);
  assert.match(t, /Which branch applies: general/);
  assert.match(t, /θ = atan2\(\|sin θ · v\|, cos θ\) = 1\.5708 rad/);
  const antisymmetric = await page.locator('#explain-body table[aria-label="R minus R transposed"] td').allInnerTexts();
  close(antisymmetric.map(Number), [0, -2, 0, 2, 0, 0, 0, 0, 0]);
  const parallel = await page.locator('#explain-body table[aria-label="v parallel"] td').allInnerTexts();
  close(parallel.map(Number), [0, 0, 0, 0, 0, 0, 0, 0, 1]);
  const exponential = await page.locator('#explain-body table[aria-label="matrix exponential"] td').allInnerTexts();
  close(exponential.map(Number), [0, -1, 0, 1, 0, 0, 0, 0, 1]);
  // A half turn: the axis from the symmetric part, up to its sign.
  await type('quaternion', [0, 1, 0, 0]);
  t = await body();
  assert.match(t, /Which branch applies: θ = π/);
  assert.match(t, /v vᵀ fixes v only up to its sign/);
  const symmetric = await page.locator('#explain-body table[aria-label="(R + I) / 2"] td').allInnerTexts();
  close(symmetric.map(Number), [1, 0, 0, 0, 0, 0, 0, 0, 0]);
  // The identity: the axis is undefined.
  await type('quaternion', [1, 0, 0, 0]);
  assert.match(await body(), /Which branch applies: θ = 0.*The axis is undefined/s);
});

test('keyboard only: Tab reaches every control, arrows orbit the 3D view', async () => {
  await fresh();
  await page.locator('#explain').evaluate((d) => { d.open = true; });
  await page.locator('#frame-axes').evaluate((d) => { d.open = true; });
  await page.locator('#file-card').evaluate((d) => { d.open = true; }); // the Convert a file controls too
  for (const id of ['#keyframes-card', '#davenport-card']) await page.locator(id).evaluate((d) => { d.open = true; }); // and the keyframes' and Davenport's
  await page.waitForFunction(() => document.querySelector('#file-digits').options.length > 1);
  await page.locator('#paste-text').fill('0 0 0 1'); // so the choice buttons exist too
  await page.locator('body').click({ position: { x: 1, y: 1 } });
  const controls = await page.evaluate(() => {
    const all = [...document.querySelectorAll('a[href], input, select, textarea, button, summary, [tabindex="0"]')]
      .filter((e) => !e.disabled && e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden');
    all.forEach((e, i) => { e.dataset.kb = String(i); });
    return all.map((e) => ({ kb: e.dataset.kb, radio: e.type === 'radio' ? e.name : null, toolbar: e.closest('[role="toolbar"]')?.id ?? null, name: e.id || e.dataset.field || e.textContent.trim().slice(0, 30) || e.tagName }));
  });
  const reached = new Set();
  await page.evaluate(() => { document.activeElement?.blur(); window.scrollTo(0, 0); });
  for (let i = 0; i < controls.length + 10; ++i) {
    await page.keyboard.press('Tab');
    const kb = await page.evaluate(() => document.activeElement?.dataset.kb ?? null);
    if (kb !== null) reached.add(kb);
  }
  // A radio group and a toolbar are one tab stop each (arrows move within); every other control is its own.
  const sameStop = (c, o) => (c.radio && o.radio === c.radio) || (c.toolbar && o.toolbar === c.toolbar);
  const missing = controls.filter((c) => !reached.has(c.kb) && !controls.some((o) => sameStop(c, o) && reached.has(o.kb)));
  assert.deepEqual(missing.map((c) => c.name), []);
  assert.ok(controls.length > 40, `${controls.length} controls`);
  // Arrows in a radio group switch it; arrows on the focused view orbit it.
  await page.locator('input[name="units"][value="rad"]').focus();
  await page.keyboard.press('ArrowRight');
  assert.ok(await page.locator('input[name="units"][value="deg"]').isChecked());
  await page.locator('#view').focus();
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowLeft');
  await page.locator('#copy-link').focus();
  await page.keyboard.press('Enter');
  assert.match(await page.evaluate(() => location.hash), /cam=35%2C25/);
  // Dragging orbits too: 40 px left and 20 px down turn the camera by (-20, +10) degrees.
  await page.locator('#view').scrollIntoViewIfNeeded();
  const box = await page.locator('#view').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2 + 20, { steps: 4 });
  await page.mouse.up();
  await page.locator('#copy-link').click();
  assert.match(await page.evaluate(() => location.hash), /cam=15%2C35/);
  // The explain view opens and closes from the keyboard.
  await page.locator('#explain summary').focus();
  await page.keyboard.press('Enter');
  assert.equal(await page.locator('#explain').evaluate((d) => d.open), false);
  // Every field has an accessible name.
  const unnamed = await page.evaluate(() => [...document.querySelectorAll('input, select, textarea, button, canvas')]
    .filter((e) => !(e.labels?.length || e.getAttribute('aria-label') || e.getAttribute('aria-labelledby') || e.textContent.trim()))
    .map((e) => e.outerHTML.slice(0, 80)));
  assert.deepEqual(unnamed, []);
});

test('no network once loaded, 360 px wide, light and dark screenshots', async () => {
  mkdirSync(SHOTS, { recursive: true });
  const requests = [];
  const sizes = [];
  for (const [name, options] of [
    ['light', { viewport: { width: 1200, height: 900 }, colorScheme: 'light' }],
    ['dark', { viewport: { width: 1200, height: 900 }, colorScheme: 'dark' }],
    ['light-360', { viewport: { width: 360, height: 780 }, colorScheme: 'light' }],
    ['dark-360', { viewport: { width: 360, height: 780 }, colorScheme: 'dark' }],
  ]) {
    const ctx = await env.browser.newContext(options);
    const p = watch(await ctx.newPage(), problems);
    p.on('request', (r) => requests.push(r.url()));
    if (name === 'light') p.on('response', (r) => sizes.push(r.body().then((body) => gzipSync(body, { level: 9 }).length, () => 0)));
    await p.goto(`${env.url}web/`);
    await p.waitForSelector('body[data-ready="true"]');
    await ctx.setOffline(true);
    // Works offline: edit, explain, operate.
    await type('angleAxis', [2, 0, 0, 1], p);
    close(await read('rotationVector', p), [0, 0, 2], 5e-6, name);
    await p.locator('#explain summary').click();
    await p.locator('#op-v').fill('0 1 0');
    const width = await p.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(width <= options.viewport.width, `${name}: the page is ${width} px wide`);
    await p.waitForTimeout(100); // the 3D view draws on the next frame
    await p.screenshot({ path: join(SHOTS, `${name}.png`), fullPage: true });
    await ctx.close();
  }
  const outside = requests.filter((u) => !u.startsWith(env.url) && !u.startsWith('data:'));
  assert.deepEqual(outside, []);
  // The page as built (dist/page/index.html) is one file: style, script and WASM inside.
  assert.deepEqual(requests.filter((u) => !u.startsWith('data:')), Array(4).fill(`${env.url}web/`));
  // The size budget (deterministic, so a test; scripts/page-budget prints the breakdown).
  const total = (await Promise.all(sizes)).reduce((a, b) => a + b, 0);
  assert.ok(total <= 100 * 1024, `the page downloads ${total} bytes gzip, over the 100 KB budget`);
  // The themes really differ: the switch overrides the system.
  const colours = await page.evaluate(async () => {
    const bg = () => getComputedStyle(document.body).backgroundColor;
    const select = document.querySelector('#theme');
    const out = [];
    for (const v of ['light', 'dark']) {
      select.value = v;
      select.dispatchEvent(new Event('change'));
      out.push(bg());
    }
    select.value = 'auto';
    select.dispatchEvent(new Event('change'));
    return out;
  });
  assert.notEqual(colours[0], colours[1]);
});

test('the page code has no way to turn text into markup or code', async () => {
  // Static guarantee behind the hostile-link test: no innerHTML and friends anywhere in web/.
  const { readdirSync, readFileSync } = await import('node:fs');
  const web = join(root, 'web');
  for (const file of readdirSync(web).filter((f) => /\.(mjs|js|html)$/.test(f))) {
    const source = readFileSync(join(web, file), 'utf8');
    for (const sink of ['innerHTML', 'outerHTML', 'insertAdjacentHTML', 'document.write', 'eval(', 'new Function', 'setAttribute(\'on', 'javascript:']) {
      assert.ok(!source.includes(sink), `${file} uses ${sink}`);
    }
  }
});

test('a core that cannot start is said on the page, not left loading', async () => {
  // As in a browser without WebAssembly SIMD: the compiler rejects the module.
  const ctx = await env.browser.newContext();
  const p = await ctx.newPage(); // not watched: the failure is the point
  await p.addInitScript(() => {
    WebAssembly.Module = function Module() { throw new WebAssembly.CompileError('SIMD unsupported (test)'); };
  });
  // From a link too: the link's rotation is hidden until computed, the message is not.
  for (const link of ['#q=0,0,0,1', '']) { // the link first: a fragment alone would not load the page again
    await p.goto(`${env.url}web/${link}`);
    await p.waitForFunction(() => /could not start/.test(document.querySelector('#status')?.textContent ?? ''), null, { timeout: 10000 });
    assert.match(await p.locator('#status').innerText(), /The calculator could not start: .*SIMD unsupported \(test\)/, link);
    assert.ok(await p.locator('#status').isVisible(), `the message is visible (${link || 'no link'})`);
  }
  await ctx.close();
});

test('the whole run had no console error, uncaught exception or dialog', () => {
  assert.deepEqual(problems, []);
});
