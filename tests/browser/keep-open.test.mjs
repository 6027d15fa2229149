// The page as a quick look-up tool with its own defaults (no link: degrees,
// a typed matrix read as typed to its digits). Everything goes through the UI
// (typing, pasting, clicking, the keyboard); every expected value is derived
// by hand in the comments (exact cardinal angles, half turns, the quaternion
// product of the Euler factors) or is SciPy's documented answer written in
// as data, never read back from the page's own output.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { openBrowser, watch } from './browser.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));
const SHOTS = join(root, 'build', 'screenshots');
const S = Math.SQRT1_2;
const RAD = Math.PI / 180;

let env;
let context;
let page;
const problems = [];

before(async () => {
  env = await openBrowser();
  context = await env.browser.newContext({ viewport: { width: 1366, height: 900 }, permissions: ['clipboard-read', 'clipboard-write'] });
  page = watch(await context.newPage(), problems);
});
after(async () => { await env?.close(); });

/** The page at its plain address (no hash: the defaults), from scratch. */
async function fresh(path = 'web/', p = page) {
  await p.goto('about:blank');
  await p.goto(`${env.url}${path}`);
  await p.waitForSelector('body[data-ready="true"]');
}

const inputs = (kind, p = page) => p.locator(`#panel-${kind} input[data-field]`);
/** Type into a panel's fields, one field after the other, as a user does. */
async function type(kind, values, p = page) {
  const fields = inputs(kind, p);
  for (let i = 0; i < values.length; ++i) await fields.nth(i).fill(String(values[i]));
}
/** The fields' text exactly as shown. */
const shown = (kind, p = page) => inputs(kind, p).evaluateAll((els) => els.map((e) => e.value));
const textOf = (selector, p = page) => p.locator(selector).innerText();
const visiblePanels = (p = page) => p.locator('.panel').evaluateAll((ps) => ps.filter((x) => !x.hidden).map((x) => x.dataset.kind));
async function units(u, p = page) { await p.locator(`input[name="units"][value="${u}"]`).check(); }

// ------------------------------------------------------------- by hand

/** Hamilton product of [w, x, y, z] quaternions. */
function qmul([a1, b1, c1, d1], [a2, b2, c2, d2]) {
  return [
    a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2,
    a1 * b2 + b1 * a2 + c1 * d2 - d1 * c2,
    a1 * c2 - b1 * d2 + c1 * a2 + d1 * b2,
    a1 * d2 + b1 * c2 - c1 * b2 + d1 * a2,
  ];
}
/** The quaternion of a turn by `deg` degrees about a coordinate axis (0 x, 1 y, 2 z). */
function axisQ(axis, deg) {
  const q = [Math.cos((deg * RAD) / 2), 0, 0, 0];
  q[1 + axis] = Math.sin((deg * RAD) / 2);
  return q;
}
/** Intrinsic ZYX (yaw a, pitch b, roll c): R = Rz(a) Ry(b) Rx(c), so q = qz(a) qy(b) qx(c). */
const zyxQ = (a, b, c) => qmul(qmul(axisQ(2, a), axisQ(1, b)), axisQ(0, c));

/**
 * The angle (rad) between the rotations of two quaternions (any length, any
 * sign): for unit p, q with q·p ≥ 0, |p − q| = 2 sin(θ/4) and |p + q| = 2 cos(θ/4)
 * (acos of the dot product would lose half the digits near 0).
 */
function qAngle(p, q) {
  const np = Math.hypot(...p);
  const sign = p.reduce((s, x, i) => s + x * q[i], 0) < 0 ? -1 : 1;
  const nq = sign * Math.hypot(...q);
  const minus = Math.hypot(...p.map((x, i) => x / np - q[i] / nq));
  const plus = Math.hypot(...p.map((x, i) => x / np + q[i] / nq));
  return 4 * Math.atan2(minus, plus);
}

/** Significant digits a typed decimal shows (0 for an integer, taken as exact). */
function digitsOf(text) {
  if (!/[.eE]/.test(text)) return 0;
  return text.replace(/^[+-]/, '').replace(/[eE].*$/, '').replace('.', '').replace(/^0+/, '').length;
}

/** A small deterministic generator (mulberry32): the same 30 rotations every run. */
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6D2B79F5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * The page's current rotation at full precision: the JSON copy-as-code
 * target ({"quaternion": [w, x, y, z]}), as a user would copy it.
 */
async function currentQuaternion(p = page) {
  const button = p.locator('#code-buttons button[data-format="json"]');
  if (await button.getAttribute('aria-pressed') !== 'true') await button.click();
  return JSON.parse(await p.locator('#code-text').inputValue()).quaternion;
}

/** Every bit of text on the page a user can see or copy: notes, tables, outputs, fields. */
const allText = (p = page, { code = true } = {}) => p.evaluate((withCode) => [document.body.innerText,
  ...[...document.querySelectorAll('input, textarea')].filter((e) => withCode || e.id !== 'code-text').map((e) => e.value)].join('\n'), code);
const ROUND_OFF = /\de-1[5-9]\b|\de-[2-9]\d\b/;
const SIGNED_ZERO = /(^|[^\w.])-0(?![.\d])/m;

// ------------------------------------------------------------------ tests

test('defaults: degrees, ZYX (30, 20, 10) shown in degrees, yaw/pitch/roll named', async () => {
  for (const path of ['web/', '']) {
    await fresh(path);
    assert.ok(await page.locator('input[name="units"][value="deg"]').isChecked(), `${path}: degrees`);
    assert.equal(await page.locator('#euler-seq').inputValue(), 'ZYX');
    assert.deepEqual(await shown('euler'), ['30', '20', '10'], path);
    assert.ok(await page.locator('#panel-euler').evaluate((e) => e.classList.contains('source')));
    assert.deepEqual(await page.locator('#panel-euler [data-axis-label]').allInnerTexts(), ['yaw α · Z (°)', 'pitch β · Y (°)', 'roll γ · X (°)']);
    assert.equal(await page.locator('#tolerance').inputValue(), 'typed');
    // q = qz(30°) qy(20°) qx(10°); six digits shown.
    const q = zyxQ(30, 20, 10);
    const fields = (await shown('quaternion')).map(Number);
    fields.forEach((x, i) => assert.ok(Math.abs(x - q[i]) <= 5e-7, `q ${fields} vs ${q}`));
  }
  // URDF's rpy, extrinsic xyz: roll about x first, yaw about z last.
  await page.locator('#euler-seq').selectOption('xyz');
  assert.deepEqual(await page.locator('#panel-euler [data-axis-label]').allInnerTexts(), ['roll α · x (°)', 'pitch β · y (°)', 'yaw γ · z (°)']);
  // The same rotation: extrinsic xyz (10, 20, 30) is intrinsic ZYX (30, 20, 10) reversed.
  assert.deepEqual((await shown('euler')).map(Number), [10, 20, 30]);
  // A sequence without names keeps the bare letters.
  await page.locator('#euler-seq').selectOption('ZXZ');
  assert.deepEqual(await page.locator('#panel-euler [data-axis-label]').allInnerTexts(), ['α · Z (°)', 'β · X (°)', 'γ · Z (°)']);
});

test('exact cardinal angles: quarter turns, half turns and full turns come out exact', async () => {
  await fresh();
  // Rz(90°): cos 90° = 0 and sin 90° = 1 exactly, q = [√½, 0, 0, √½].
  await type('euler', [90, 0, 0]);
  assert.deepEqual(await shown('matrix'), ['0', '-1', '0', '1', '0', '0', '0', '0', '1']);
  assert.deepEqual(await shown('quaternion'), ['0.707107', '0', '0', '0.707107']);
  assert.deepEqual(await shown('angleAxis'), ['90', '0', '0', '1']);
  assert.deepEqual(await shown('rotationVector'), ['0', '0', '90']);

  // 180° about (1, 1, 0): v = (1, 1, 0)/√2, q = [cos 90°, sin 90° v] = [0, √½, √½, 0];
  // R = 2 v vᵀ − I = [[0, 1, 0], [1, 0, 0], [0, 0, −1]]; ZYX: −sin β = r31 = 0, so β = 0,
  // α = atan2(r21, r11) = 90°, γ = atan2(r32, r33) = 180°.
  await type('angleAxis', [180, 1, 1, 0]);
  assert.deepEqual(await shown('quaternion'), ['0', '0.707107', '0.707107', '0']);
  assert.deepEqual(await shown('matrix'), ['0', '1', '0', '1', '0', '0', '0', '0', '-1']);
  const euler = await shown('euler');
  assert.deepEqual([euler[0], euler[1]], ['90', '0']);
  assert.ok(['180', '-180'].includes(euler[2]), euler[2]);
  // e = π v = 180°/√2 (1, 1, 0) = (127.279, 127.279, 0)°.
  assert.deepEqual(await shown('rotationVector'), ['127.279', '127.279', '0']);
  assert.match(await textOf('#panel-angleAxis [data-pairs]'),
    /A half turn \(θ = 180°\): two pairs, \[180°, \(0\.707107, 0\.707107, 0\)\] and \[180°, \(-0\.707107, -0\.707107, 0\)\]/);
  assert.match(await textOf('#panel-rotationVector [data-equiv]'), /^\|e\| = π: a half turn, so e and −e = \(-127\.279, -127\.279, 0\) name the same rotation/);
  if (await page.locator('#panel-rodrigues').isVisible()) {
    // g = v tan(θ/2) is infinite at θ = 180°: no Gibbs vector, and its fields are empty.
    assert.match(await textOf('#panel-rodrigues [data-unavailable]'), /half turn .*no Rodrigues \(Gibbs\) vector/);
    assert.deepEqual(await shown('rodrigues'), ['', '', '']);
    // p = v tan(θ/4) = v tan 45° = v.
    assert.deepEqual(await shown('mrp'), ['0.707107', '0.707107', '0']);
  }
  // The explain view takes the half-turn branch (no division by sin θ = 0).
  await page.locator('#explain summary').click();
  // <details> fires its toggle event in a task of its own: wait for the view it renders.
  await page.waitForFunction(() => document.querySelector('#explain-body').textContent.includes('Which branch applies'));
  let explain = await textOf('#explain-body');
  assert.match(explain, /Which branch applies: θ = π/);
  assert.match(explain, /trace R = -1,\s+cos θ = \(trace R − 1\) \/ 2 = -1/);
  assert.match(explain, /\|sin θ\| = 0/);
  // (R + I) / 2 = v vᵀ = [[½, ½, 0], [½, ½, 0], [0, 0, 0]].
  assert.deepEqual(await page.locator('#explain-body table[aria-label="(R + I) / 2"] td').allInnerTexts(), ['0.5', '0.5', '0', '0.5', '0.5', '0', '0', '0', '0']);

  // 360° about z: the identity, exactly.
  await type('angleAxis', [360, 0, 0, 1]);
  assert.deepEqual(await shown('quaternion'), ['1', '0', '0', '0']);
  assert.deepEqual(await shown('matrix'), ['1', '0', '0', '0', '1', '0', '0', '0', '1']);
  assert.deepEqual(await shown('rotationVector'), ['0', '0', '0']);
  assert.deepEqual(await shown('euler'), ['0', '0', '0']);
  assert.match(await textOf('#panel-angleAxis [data-pairs]'), /^The identity: θ = 0, and any unit axis v names it/);
  assert.equal(await textOf('#panel-rotationVector [data-equiv]'), 'e = 0: the identity.');
  assert.match(await textOf('#explain-body'), /Which branch applies: θ = 0.*The axis is undefined/s);
  // The same full turn as Euler angles: θ shows 0.
  await type('euler', [360, 0, 0]);
  assert.equal((await shown('angleAxis'))[0], '0');
  assert.match(await textOf('#panel-angleAxis [data-pairs]'), /^The identity/);
  // ZYX (90, 90, 0) = Rz(90°) Ry(90°) = [[0, -1, 0], [0, 0, 1], [-1, 0, 0]].
  await type('euler', [90, 90, 0]);
  assert.deepEqual(await shown('matrix'), ['0', '-1', '0', '0', '0', '1', '-1', '0', '0']);
  // 120° about (1, 1, 1): q = [½, ½, ½, ½], R cycles the axes.
  await type('angleAxis', [120, 1, 1, 1]);
  assert.deepEqual(await shown('quaternion'), ['0.5', '0.5', '0.5', '0.5']);
  assert.deepEqual(await shown('matrix'), ['0', '0', '1', '1', '0', '0', '0', '1', '0']);
  explain = await textOf('#explain-body');
  assert.match(explain, /Which branch applies: general/);

  // Radians: the double nearest π is a half turn too (w = cos(π/2) = 6e-17 is round-off).
  await units('rad');
  await type('angleAxis', ['3.141592653589793', 1, -1, 1]);
  const q = await shown('quaternion');
  assert.equal(q[0], '0');
  // v = (1, −1, 1)/√3 = ±0.57735 (…).
  assert.deepEqual(q.slice(1), ['0.57735', '-0.57735', '0.57735']);
  assert.match(await textOf('#panel-angleAxis [data-pairs]'),
    /A half turn \(θ = 180°\): two pairs, \[3\.14159 rad, \(0\.57735, -0\.57735, 0\.57735\)\] and \[3\.14159 rad, \(-0\.57735, 0\.57735, -0\.57735\)\]/);
  assert.match(await textOf('#panel-rotationVector [data-equiv]'), /^\|e\| = π: a half turn/);
  assert.match(await textOf('#explain-body'), /Which branch applies: θ = π/);
  if (await page.locator('#panel-rodrigues').isVisible()) {
    assert.match(await textOf('#panel-rodrigues [data-unavailable]'), /half turn/);
  }
  // R = 2 v vᵀ − I with v vᵀ = ⅓ [[1, −1, 1], [−1, 1, −1], [1, −1, 1]].
  const m = (await shown('matrix')).map(Number);
  [-1 / 3, -2 / 3, 2 / 3, -2 / 3, -1 / 3, -2 / 3, 2 / 3, -2 / 3, -1 / 3].forEach((x, i) => assert.ok(Math.abs(m[i] - x) < 5e-7, `${m}`));
});

test('clean zeros: no round-off and no -0 anywhere on the page; Full shows the stored doubles', async () => {
  await fresh();
  await page.locator('#explain summary').click();
  await page.waitForFunction(() => document.querySelector('#explain-body').textContent.includes('Which branch applies')); // its toggle event comes in a task of its own
  await page.locator('#op-v').fill('1, 2, 3');
  const cases = [
    ['euler', [90, 0, 0]], ['euler', [90, 90, 0]], ['euler', [-90, 45, 180]], ['euler', [0, -90, 0]],
    ['angleAxis', [180, 1, 1, 0]], ['angleAxis', [360, 0, 0, 1]], ['angleAxis', [90, 0, 1, 0]], ['angleAxis', [45, 0, 0, 1]],
    ['rotationVector', [0, 180, 0]], ['rotationVector', [0, 0, -90]], ['quaternion', [0, 0, 0, 1]], ['quaternion', [S, -S, 0, 0]],
    ['matrix', [0, 0, 1, 0, -1, 0, 1, 0, 0]],
  ];
  const check = async (label, options) => {
    const all = await allText(page, options);
    assert.doesNotMatch(all, ROUND_OFF, `${label}: ${all.match(ROUND_OFF)?.[0]}`);
    const zero = all.match(SIGNED_ZERO);
    assert.equal(zero, null, `${label}: "-0" shown: …${zero ? all.slice(Math.max(0, zero.index - 40), zero.index + 40) : ''}…`);
  };
  for (const [kind, values] of cases) {
    await type(kind, values);
    assert.equal(await textOf(`#panel-${kind} [data-error]`), '', `${kind} ${values}`);
    await check(`${kind} ${values} (degrees)`);
  }
  // The operations use the calculator's rotation as A.
  await page.locator('#op-a [data-op-use]').click();
  await check('operations with A = the calculator');
  await units('rad');
  for (const [kind, values] of [['angleAxis', ['3.141592653589793', 1, -1, 1]], ['euler', ['1.5707963267948966', 0, 0]], ['rotationVector', [0, 0, '3.141592653589793']]]) {
    await type(kind, values);
    // Copy as code is at full precision, the stored doubles (w = 6.1e-17 of a
    // typed π): everything else shows the round-off as 0.
    await check(`${kind} ${values} (radians)`, { code: false });
  }
  // ZYX (π/2, 0, 0) typed in radians: cos(π/2 as a double) = 6.1e-17, so the
  // stored matrix holds round-off; six digits show 0, Full shows what is stored.
  await type('euler', ['1.5707963267948966', 0, 0]);
  assert.deepEqual(await shown('matrix'), ['0', '-1', '0', '1', '0', '0', '0', '0', '1']);
  await page.locator('#full-precision').click();
  assert.equal(await page.locator('#full-precision').getAttribute('aria-pressed'), 'true');
  const full = await shown('matrix');
  assert.ok(full.some((t) => /e-1[6-7]$/.test(t)), `Full shows the round-off of cos(π/2): ${full}`);
  full.forEach((t, i) => assert.ok(Math.abs(Number(t) - [0, -1, 0, 1, 0, 0, 0, 0, 1][i]) < 1e-15, t));
  // Full: each field is the shortest text of a double, so √½ shows all of its 16 digits.
  const q = await shown('quaternion');
  assert.ok(q[0].startsWith('0.707106781186547') && q[3].startsWith('0.707106781186547'), `${q}`);
  assert.doesNotMatch(await allText(), SIGNED_ZERO);
  await page.locator('#full-precision').click();
  assert.deepEqual(await shown('matrix'), ['0', '-1', '0', '1', '0', '0', '0', '0', '1']);
});

/**
 * Enter a whole panel at once (as a paste into its fields would) and report
 * what the page then shows: the edited panel's error and marks, the matrix
 * diagnostics, the current rotation at full precision (the JSON snippet) and
 * every panel's fields as displayed.
 */
const enter = (kind, values, p = page) => p.evaluate(([k, vs]) => {
  const panel = document.querySelector(`#panel-${k}`);
  const fields = [...panel.querySelectorAll('input[data-field]')];
  if (vs) {
    fields.forEach((f, i) => { f.value = vs[i]; });
    fields.at(-1).dispatchEvent(new Event('input', { bubbles: true }));
  }
  const shownOf = (name) => [...document.querySelectorAll(`#panel-${name} input[data-field]`)].map((f) => f.value);
  return {
    error: panel.querySelector('[data-error]').textContent,
    source: panel.classList.contains('source'),
    stale: document.querySelectorAll('.panel.stale').length + (document.querySelector('#stale-note').hidden ? 0 : 1),
    diagnostics: document.querySelector('#panel-matrix [data-diagnostics]').textContent,
    quaternion: JSON.parse(document.querySelector('#code-text').value).quaternion,
    printed: Object.fromEntries(['matrix', 'quaternion', 'angleAxis', 'rotationVector', 'euler'].map((n) => [n, shownOf(n)])),
  };
}, [kind, values && values.map(String)]);

test('the page accepts its own output: every panel and every copy-as-code target, 3 to 17 digits', async () => {
  await fresh();
  await page.locator('#code-buttons button[data-format="json"]').click(); // #code-text: the rotation at full precision
  const next = random(20261217);
  const rotations = Array.from({ length: 30 }, () => [
    Math.round((next() * 360 - 180) * 100) / 100, Math.round((next() * 170 - 85) * 100) / 100, Math.round((next() * 360 - 180) * 100) / 100]);
  const accepted = (state, what) => {
    assert.equal(state.error, '', what);
    assert.ok(state.source, `${what}: the source`);
    assert.equal(state.stale, 0, `${what}: nothing stale`);
  };
  const within = (state, expected, limit, what) => {
    const angle = qAngle(state.quaternion, expected);
    assert.ok(angle <= limit, `${what}: ${angle} rad from the original, beyond ${limit}`);
  };
  let readAsTyped = 0;
  for (const digits of [3, 4, 6, 8, 12, 17]) {
    await page.locator('#digits').selectOption(String(digits));
    const u = 10 ** (1 - digits); // a unit in the last digit shown, relative
    for (const [a, b, c] of rotations) {
      const what = `ZYX (${a}, ${b}, ${c})°, ${digits} digits`;
      const original = zyxQ(a, b, c);
      const typed = await enter('euler', [a, b, c]);
      accepted(typed, what);
      within(typed, original, 1e-14, `${what}: as typed`);
      const { printed } = typed;

      // The matrix as displayed, pasted as 9 numbers (3 lines): each entry is
      // off by at most u/2, so ‖E‖F ≤ 1.5 u, and so is the turn to the nearest rotation.
      const m = printed.matrix;
      await page.locator('#paste-text').fill(`${m.slice(0, 3).join(' ')}\n${m.slice(3, 6).join(' ')}\n${m.slice(6).join(' ')}`);
      assert.equal(await textOf('#paste-error'), '', `${what}: paste ${m}`);
      const pasted = await enter('matrix', null);
      accepted(pasted, `${what}: paste ${m}`);
      const k = Math.max(...m.map(digitsOf));
      if (digits <= 12) {
        assert.match(pasted.diagnostics, new RegExp(`: read as typed to ${k} digits; the nearest rotation, used everywhere, is \\S+° away\\.$`), what);
        readAsTyped += 1;
      } else {
        assert.match(pasted.diagnostics, new RegExp(`: (a rotation|read as typed to ${k} digits; the nearest rotation, used everywhere, is \\S+° away)\\.$`), what);
      }
      within(pasted, original, 2 * u + 1e-13, `${what}: the pasted matrix`);
      printed.euler = pasted.printed.euler;

      // Each printed panel entered back into itself. Bounds, from the
      // rounding of each field by at most u/2 of its value:
      // quaternion |Δq| ≤ u → 2u; angle-axis θ ≤ 180° (π u/2) and the axis
      // (√3 u) → 4u; rotation vector |Δe| ≤ √3 · π u/2 → 5u; Euler 3 · π u/2 → 5u.
      for (const [kind, bound] of [['quaternion', 2.5], ['angleAxis', 4], ['rotationVector', 5], ['euler', 5]]) {
        const back = await enter(kind, printed[kind]);
        accepted(back, `${what}: ${kind} ${printed[kind]}`);
        within(back, original, bound * u + 1e-13, `${what}: ${kind} typed back`);
      }
    }
  }
  assert.equal(readAsTyped, 5 * rotations.length);
  // One of them typed key by key, as a user would: the 6-digit quaternion.
  await page.locator('#digits').selectOption('6');
  const [a, b, c] = rotations[0];
  const { printed } = await enter('euler', [a, b, c]);
  await type('quaternion', printed.quaternion);
  accepted(await enter('quaternion', null), 'typed key by key');
  within(await enter('quaternion', null), zyxQ(a, b, c), 2.5e-5, 'typed key by key');

  // Every copy-as-code target pasted back (full precision): the same rotation.
  const targets = await page.locator('#code-buttons button').evaluateAll((bs) => bs.map((x) => x.dataset.format));
  assert.ok(targets.length >= 11, `${targets}`);
  for (const [a, b, c] of rotations.slice(0, 5)) {
    const original = zyxQ(a, b, c);
    for (const target of targets) {
      const what = `ZYX (${a}, ${b}, ${c})° as ${target}`;
      await enter('euler', [a, b, c]);
      await page.locator(`#code-buttons button[data-format="${target}"]`).click();
      const code = await page.locator('#code-text').inputValue();
      await page.locator('#paste-text').fill(code);
      assert.equal(await textOf('#paste-error'), '', `${what}:\n${code}`);
      assert.equal(await page.locator('#paste-choices button').count(), 0, `${what}: the snippet says what it holds`);
      assert.match(await textOf('#paste-read'), /^Read \d+ numbers/, what);
      await page.locator('#code-buttons button[data-format="json"]').click();
      within(await enter('euler', null), original, 1e-13, what);
    }
  }
});

test('no stale state: while an input is invalid every other panel says it shows the last valid rotation', async () => {
  await fresh();
  const panelsShown = await visiblePanels();
  assert.ok(panelsShown.length >= 5, `${panelsShown}`);
  const marks = () => page.evaluate(() => [...document.querySelectorAll('.panel')].filter((p) => !p.hidden).map((p) => {
    const badge = p.querySelector('[data-stale]');
    return { kind: p.dataset.kind, stale: p.classList.contains('stale'), badge: badge && badge.checkVisibility() ? badge.textContent : null };
  }));
  // Each bad input differs from the good one in its last field only, so the
  // last valid rotation is the good one.
  const cases = [
    ['quaternion', [S, 0, 0, 'abc'], [S, 0, 0, S]],
    ['quaternion', [0, 0, 0, 0], [0, 0, 0, 1]],
    ['euler', [10, 20, 'abc'], [10, 20, 30]],
    ['matrix', [1, 0, 0, 0, 1, 0, 0, 0, -1], [1, 0, 0, 0, 1, 0, 0, 0, 1]], // a reflection
    ['matrix', [1, 0, 0, 0, 1, 0, 0, 0, 1.1], [1, 0, 0, 0, 1, 0, 0, 0, 1]], // not orthogonal beyond its digits
    ['angleAxis', [90, 0, 0, 0], [90, 0, 0, 1]], // no axis
    ['rotationVector', [0, 0, '1e400'], [0, 0, 90]],
  ];
  for (const [kind, bad, good] of cases) {
    await type(kind, good);
    const before = await currentQuaternion();
    await type(kind, bad);
    assert.notEqual(await textOf(`#panel-${kind} [data-error]`), '', `${kind} ${bad}: an error`);
    for (const m of await marks()) {
      if (m.kind === kind) assert.deepEqual(m, { kind, stale: false, badge: null }, `${kind} ${bad}: the edited panel`);
      else assert.deepEqual(m, { kind: m.kind, stale: true, badge: 'last valid' }, `${kind} ${bad}: ${m.kind}`);
    }
    assert.ok(await page.locator('#stale-note').isVisible(), `${kind} ${bad}: the note`);
    assert.match(await textOf('#stale-note'), /last valid/);
    // The others still hold the last valid rotation, and say so.
    assert.deepEqual(await currentQuaternion(), before);
    await type(kind, good);
    assert.equal(await textOf(`#panel-${kind} [data-error]`), '', `${kind} ${good}: fixed`);
    for (const m of await marks()) assert.deepEqual(m, { kind: m.kind, stale: false, badge: null }, `${kind} ${good}: cleared ${m.kind}`);
    assert.ok(await page.locator('#stale-note').isHidden());
  }
  // A bad paste marks nothing stale it did not touch, and the fix clears it.
  await page.locator('#paste-text').fill('0 0 0 0 0 0 0 0 0');
  assert.notEqual(await textOf('#paste-error'), '');
  assert.ok(await page.locator('#stale-note').isVisible());
  await page.locator('#paste-text').fill('[[0, -1, 0], [1, 0, 0], [0, 0, 1]]');
  assert.equal(await textOf('#paste-error'), '');
  assert.ok(await page.locator('#stale-note').isHidden());
  assert.equal(await page.locator('.panel.stale').count(), 0);
});

test('gimbal lock: the member with γ = 0 leads, as SciPy reports it, the exact member beside', async () => {
  await fresh();
  // Rz(a) Ry(90°) Rx(c) = Rz(a − c) Ry(90°), since Ry(90°) takes x to −z.
  // a = 50°, c = 20°: Rz(30°) Ry(90°) = [[0, −½, √3/2], [0, √3/2, ½], [−1, 0, 0]];
  // q = qz(30°) qy(90°) = [cos 15° √½, −sin 15° √½, cos 15° √½, sin 15° √½].
  // SciPy: Rotation.from_matrix(R).as_euler('ZYX', degrees=True) warns
  // "Gimbal lock detected. Setting third angle to zero" and gives [30, 90, 0].
  const c15 = Math.cos(15 * RAD) * S;
  const s15 = Math.sin(15 * RAD) * S;
  const r3 = Math.sqrt(3) / 2;
  const locked = async (values, middle, fixed, value) => {
    assert.deepEqual(await shown('euler'), [value, middle, '0'].map(String));
    const warning = await textOf('#panel-euler [data-warning]');
    assert.match(warning, new RegExp(`^Gimbal lock: β is at ${middle}°`));
    assert.match(warning, new RegExp(`Only their ${fixed} is fixed, α ${fixed === 'difference' ? '−' : '\\+'} γ = ${value}°`));
    assert.match(warning, /Shown: the member with γ = 0, as SciPy and most tools report it/);
    // The exact member: any (α, β, γ) with the same difference (sum).
    const exact = warning.match(/; \(([^)]*)\)° is the member that reproduces the rotation to the last digit/)[1].split(', ').map(Number);
    assert.equal(exact[1], middle);
    const combined = fixed === 'difference' ? exact[0] - exact[2] : exact[0] + exact[2];
    assert.ok(Math.abs(((combined - value + 540) % 360) - 180) < 1e-3, `${values}: ${exact}`);
    assert.match(await textOf('#panel-euler [data-alt]'), /one-parameter family/);
  };
  await type('quaternion', [c15, -s15, c15, s15]);
  await locked('q', 90, 'difference', 30);
  await type('matrix', [0, -0.5, r3, 0, r3, 0.5, -1, 0, 0]);
  assert.equal(await textOf('#panel-matrix [data-error]'), '');
  await locked('R', 90, 'difference', 30);
  // Typed as ZYX (50, 90, 20): the fields keep what was typed; the warning gives the family.
  await type('euler', [50, 90, 20]);
  assert.deepEqual(await shown('euler'), ['50', '90', '20']);
  assert.match(await textOf('#panel-euler [data-warning]'), /α − γ = 30°/);
  // Rz(a) Ry(−90°) Rx(c) = Rz(a + c) Ry(−90°) (Ry(−90°) takes x to z): a = 40°, c = 25°
  // gives Rz(65°) Ry(−90°), q = [cos 32.5° √½, sin 32.5° √½, −cos 32.5° √½, sin 32.5° √½].
  const c = Math.cos(32.5 * RAD) * S;
  const s = Math.sin(32.5 * RAD) * S;
  await type('quaternion', [c, s, -c, s]);
  await locked('q', -90, 'sum', 65);
  await type('euler', [40, -90, 25]);
  assert.match(await textOf('#panel-euler [data-warning]'), /α \+ γ = 65°/);
});

test('one glance: the input and the main outputs, with numbers, on the first screen', async () => {
  for (const [width, height, required, anyOf] of [
    [1366, 900, ['euler', 'quaternion', 'matrix', 'angleAxis'], []],
    [390, 844, ['euler'], ['quaternion', 'matrix', 'angleAxis', 'rotationVector']],
  ]) {
    const ctx = await env.browser.newContext({ viewport: { width, height } });
    const p = watch(await ctx.newPage(), problems);
    await fresh('web/', p);
    await p.evaluate(() => window.scrollTo(0, 0));
    const onFirstScreen = (kind) => inputs(kind, p).evaluateAll((els, h) => els.every((e) => {
      const box = e.getBoundingClientRect();
      return box.width > 0 && box.top >= 0 && box.bottom <= h && /\d/.test(e.value);
    }), height);
    for (const kind of required) assert.ok(await onFirstScreen(kind), `${width}×${height}: ${kind} on the first screen, with numbers`);
    if (anyOf.length) {
      const seen = [];
      for (const kind of anyOf) if (await onFirstScreen(kind)) seen.push(kind);
      assert.ok(seen.length >= 1, `${width}×${height}: no output panel on the first screen`);
    }
    // Every number fits its field, at 6 digits: the longest texts are a
    // negative small quaternion part ("-0.0444485", 10 characters) and a
    // negative angle with 3 decimals ("-123.456").
    const clipped = () => p.evaluate(() => [...document.querySelectorAll('.panel:not([hidden]) input[data-field]')]
      .filter((e) => e.scrollWidth > e.clientWidth).map((e) => `${e.dataset.field} = ${e.value}`));
    assert.deepEqual(await clipped(), [], `${width}×${height}: the default`);
    await type('euler', ['-123.456', '-12.345', '-167.891'], p);
    assert.deepEqual(await clipped(), [], `${width}×${height}: ZYX (-123.456, -12.345, -167.891)°`);
    await type('quaternion', ['-0.0444485', '-0.0985389', '-0.0381346', '-0.994'], p);
    assert.deepEqual(await clipped(), [], `${width}×${height}: a quaternion typed to 6 digits`);
    await ctx.close();
  }
});

test('screenshots at 1366×900 and 390×844, light and dark; never wider than the screen', async () => {
  mkdirSync(SHOTS, { recursive: true });
  for (const [width, height] of [[1366, 900], [390, 844]]) {
    for (const scheme of ['light', 'dark']) {
      const ctx = await env.browser.newContext({ viewport: { width, height }, colorScheme: scheme });
      const p = watch(await ctx.newPage(), problems);
      await fresh('web/', p);
      const scrollWidth = await p.evaluate(() => document.documentElement.scrollWidth);
      assert.ok(scrollWidth <= width, `${width}×${height} ${scheme}: the page is ${scrollWidth} px wide`);
      assert.equal(await p.evaluate(() => matchMedia('(prefers-color-scheme: dark)').matches), scheme === 'dark');
      await p.waitForTimeout(100); // the 3D view draws on the next frame
      await p.screenshot({ path: join(SHOTS, `keep-open-${width}-${scheme}.png`) });
      // A half turn typed, with the stale marks of a bad field after it.
      await type('angleAxis', [180, 1, 1, 0], p);
      await inputs('quaternion', p).nth(0).fill('abc');
      assert.ok(await p.locator('#stale-note').isVisible());
      assert.ok(await p.evaluate(() => document.documentElement.scrollWidth) <= width);
      await p.screenshot({ path: join(SHOTS, `keep-open-${width}-${scheme}-stale.png`) });
      await ctx.close();
    }
  }
});

test('coordinate conventions: ROS (ENU world, FLU body) to NED and OpenCV, derived by hand', async () => {
  await fresh();
  // ROS's world is x east, y north, z up; NED's x north, y east, z down; the bodies FLU and FRD.
  // The identity in ROS faces east; in NED that is yaw +90° about down: q = (cos 45°, 0, 0, sin 45°).
  assert.equal(await page.locator('#frame-to').inputValue(), 'ros', 'no change chosen until one is');
  await page.locator('#frame-to').selectOption('ned');
  await type('euler', [0, 0, 0]);
  assert.equal(await textOf('#frame-result'), 'In ned: q = [0.707107, 0, 0, 0.707107] (w, x, y, z)');
  assert.equal(await textOf('#frame-formula'), 'R′ = P R Qᵀ, P = [0 1 0; 1 0 0; 0 0 -1], Q = [1 0 0; 0 -1 0; 0 0 -1]');
  // Yaw +90° in ROS faces north, which is NED's yaw 0: the identity, exactly.
  await type('euler', [90, 0, 0]);
  assert.equal(await textOf('#frame-result'), 'In ned: q = [1, 0, 0, 0] (w, x, y, z)');
  // OpenCV's camera (x right, y down, z forward) for world and body alike: a conjugation, and
  // +90° about up (ROS z) is +90° about up = -y there: q = (cos 45°, 0, -sin 45°, 0).
  await page.locator('#frame-to').selectOption('opencv');
  assert.equal(await textOf('#frame-formula'), 'R′ = P R Pᵀ, P = [0 -1 0; 0 0 -1; 1 0 0]');
  assert.equal(await textOf('#frame-result'), 'In opencv: q = [0.707107, 0, -0.707107, 0] (w, x, y, z)');
  await page.locator('#frame-load').click();
  assert.deepEqual(await shown('quaternion'), ['0.707107', '0', '-0.707107', '0']);
  // The link keeps both conventions.
  await page.waitForFunction(() => location.hash.includes('ft=opencv'));
  assert.match(await page.evaluate(() => location.hash), /ff=ros&ft=opencv/);
  // Unity is left-handed: world and body flip together, det P = -1.
  await page.locator('#frame-to').selectOption('unity');
  assert.match(await textOf('#frame-words'), /det P = -1 \(the handedness changes/);
  assert.match(await textOf('#frame-result'), /^In unity: q = \[/);
});

/** What the 3D view drew in its corner insets (its data-insets), after the next frame. */
async function insets(expected) {
  await page.waitForFunction((names) => JSON.stringify(JSON.parse(document.querySelector('#view').dataset.insets ?? '[]').map((i) => i.name)) === names,
    JSON.stringify(expected));
  return JSON.parse(await page.locator('#view').getAttribute('data-insets'));
}

/** Each inset axis as "letter: physical direction -> screen direction (x right, y up)", rounded off 1e-12. */
const drawn = (inset) => inset.axes.map((a) => `${a.letter}: ${a.direction.map((v) => v + 0).join(' ')} -> ${a.screen.map((v) => Math.round(v * 1e12) / 1e12 + 0).join(' ')}`);

test('a chosen change of convention in the 3D view, the copied code and Explain, derived by hand', async () => {
  await fresh();
  // No change chosen: no insets, and the code is the plain snippet.
  assert.deepEqual(await insets([]), []);
  await page.locator('#code-buttons button[data-format="scipy"]').click();
  assert.doesNotMatch(await page.locator('#code-text').inputValue(), /P = |R' = P R Q/);
  // The camera through its keys: Home is yaw 30°, pitch 20°; → turns yaw by −5°, ↓ pitch by −5°.
  // At yaw 0, pitch 0 the view is Rx(−90°): x right, z up on screen, y straight into it.
  await page.locator('#view').focus();
  await page.keyboard.press('Home');
  for (let k = 0; k < 6; ++k) await page.keyboard.press('ArrowRight');
  for (let k = 0; k < 4; ++k) await page.keyboard.press('ArrowDown');
  await page.locator('#frame-to').selectOption('ned');
  let [from, to] = await insets(['ros', 'ned']);
  // ros: x forward, y left, z up. ned's body: x forward, y right, z down, in the same physical triad.
  assert.deepEqual([from.role, from.caption, to.role, to.caption], ['from', 'FLU, right-handed', 'to', 'FRD, right-handed']);
  assert.deepEqual(drawn(from), ['x: 1 0 0 -> 1 0', 'y: 0 1 0 -> 0 0', 'z: 0 0 1 -> 0 1']);
  assert.deepEqual(drawn(to), ['x: 1 0 0 -> 1 0', 'y: 0 -1 0 -> 0 0', 'z: 0 0 -1 -> 0 -1']);
  // Yaw +90° (← six times by 15° with Shift): Rz(−90°) then Rx(−90°) takes (x, y, z) to (y, z, x) on screen:
  // left points right, forward straight out of the screen.
  for (let k = 0; k < 6; ++k) await page.keyboard.press('Shift+ArrowLeft');
  await page.waitForFunction(() => /"screen":\[1,/.test(document.querySelector('#view').dataset.insets));
  [from, to] = await insets(['ros', 'ned']);
  assert.deepEqual(drawn(from), ['x: 1 0 0 -> 0 0', 'y: 0 1 0 -> 1 0', 'z: 0 0 1 -> 0 1']);
  assert.deepEqual(drawn(to), ['x: 1 0 0 -> 0 0', 'y: 0 -1 0 -> -1 0', 'z: 0 0 -1 -> 0 -1']);
  assert.match(await textOf('#view-conventions'),
    /^Corner insets: from ros \(x forward, y left, z up; right-handed\) and to ned \(body x forward, y right, z down; world x north, y east, z down; right-handed\)/);
  // The insets are really painted: each corner holds pixels of the x, y and z colours.
  const painted = await page.locator('#view').evaluate((canvas) => {
    const ratio = canvas.width / canvas.clientWidth;
    const g = canvas.getContext('2d');
    const style = getComputedStyle(canvas);
    // The three colours as pixels (one read of a scratch canvas), then one read of the view.
    const scratch = document.createElement('canvas').getContext('2d');
    ['--view-x', '--view-y', '--view-z'].forEach((name, i) => { scratch.fillStyle = style.getPropertyValue(name).trim(); scratch.fillRect(i, 0, 1, 1); });
    const swatch = scratch.getImageData(0, 0, 3, 1).data;
    const colours = [0, 1, 2].map((i) => [swatch[4 * i], swatch[4 * i + 1], swatch[4 * i + 2]]);
    const side = Math.round(96 * ratio);
    const { data } = g.getImageData(0, 0, canvas.width, side);
    return [0, canvas.width - side].map((left) => colours.map((c) => {
      let n = 0;
      for (let row = 0; row < side; ++row) {
        for (let col = left; col < left + side; ++col) {
          const k = 4 * (row * canvas.width + col);
          if (Math.abs(data[k] - c[0]) + Math.abs(data[k + 1] - c[1]) + Math.abs(data[k + 2] - c[2]) < 30) ++n;
        }
      }
      return n;
    }));
  });
  for (const counts of painted) assert.ok(counts.every((n) => n > 20), `pixels of x, y, z in each corner: ${JSON.stringify(painted)}`);

  // The copied code writes P and Q and applies R' = P R Q^T (P: world (e, n, u) -> (n, e, -u), Q: body (f, l, u) -> (f, -l, -u)).
  await type('euler', [0, 0, 0]);
  await page.locator('#code-buttons button[data-format="scipy"]').click();
  const code = await page.locator('#code-text').inputValue();
  assert.equal(await page.evaluate(() => navigator.clipboard.readText()), code);
  assert.match(code, /^r = Rotation\.from_quat\(\[0, 0, 0, 1\]\) {2}# in ros$/m);
  assert.match(code, /ros -> ned: R' = P R Q\^T/);
  assert.match(code, /^P = np\.array\(\[\[0, 1, 0\], \[1, 0, 0\], \[0, 0, -1\]\]\)$/m);
  assert.match(code, /^Q = np\.array\(\[\[1, 0, 0\], \[0, -1, 0\], \[0, 0, -1\]\]\)$/m);
  assert.match(code, /^r = Rotation\.from_matrix\(P @ r\.as_matrix\(\) @ Q\.T\) {2}# in ned$/m);
  assert.match(await textOf('#code-change'), /converts ros to ned, R′ = P R Qᵀ/);
  await page.locator('#code-buttons button[data-format="eigen"]').click();
  assert.match(await page.locator('#code-text').inputValue(), /^P << 0, 1, 0, 1, 0, 0, 0, 0, -1;$/m);

  // Explain: step 7 with P, Q and R' = P R Q^T of the identity: ros's rest faces east, ned's yaw +90°.
  await page.locator('#explain summary').click();
  const step = page.locator('#explain-body li', { hasText: '7. From ros to ned' });
  await step.waitFor();
  const cells = (label) => step.locator(`table[aria-label="${label}"] td`).allInnerTexts();
  assert.deepEqual(await cells('P, the world\'s change of coordinates'), ['0', '1', '0', '1', '0', '0', '0', '0', '-1']);
  assert.deepEqual(await cells('Q, the body\'s change of coordinates'), ['1', '0', '0', '0', '-1', '0', '0', '0', '-1']);
  assert.deepEqual(await cells('R prime'), ['0', '-1', '0', '1', '0', '0', '0', '0', '1']);
  let words = await step.innerText();
  assert.match(words, /R′ = P R Qᵀ/);
  assert.match(words, /P ≠ Q: world and body change differently \(with P = Q it would be a conjugation/);
  assert.match(words, /q = \[1, 0, 0, 0\] becomes q′ = \[0\.707107, 0, 0, 0\.707107\]/);
  assert.match(words, /u′ = det\(P\) P u/);
  assert.match(words, /opposite handedness \(det P ≠ det Q\) have no proper answer/);

  // Unity (left-handed, x right, y up, z forward, world and body alike): a conjugation with det P = -1.
  await page.locator('#frame-to').selectOption('unity');
  [from, to] = await insets(['ros', 'unity']);
  assert.equal(to.caption, 'RUF, left-handed');
  assert.deepEqual(drawn(to).map((t) => t.split(' ->')[0]), ['x: 0 -1 0', 'y: 0 0 1', 'z: 1 0 0']);
  const unity = page.locator('#explain-body li', { hasText: '7. From ros to unity' });
  await unity.waitFor();
  words = await unity.innerText();
  assert.match(words, /P = Q: a conjugation, R′ = P R Pᵀ/);
  assert.match(words, /det P = det Q = −1: the handedness changes/);
  // (f, l, u) -> (-l, u, f): P's rows.
  assert.deepEqual(await unity.locator('table[aria-label="P, the world\'s change of coordinates"] td').allInnerTexts(), ['0', '-1', '0', '0', '0', '1', '1', '0', '0']);
  assert.match(await page.locator('#code-text').inputValue(), /Here P = Q: a conjugation/);

  // Back to no change: no insets, no step 7, the plain snippet.
  await page.locator('#frame-to').selectOption('ros');
  assert.deepEqual(await insets([]), []);
  assert.equal(await page.locator('#explain-body li', { hasText: '7. From' }).count(), 0);
  assert.doesNotMatch(await page.locator('#code-text').inputValue(), /P << |R' = P R Q/);
  assert.equal(await textOf('#view-conventions'), '');
});

test('screenshots of the conventions\' insets at 1366×900 and 390×844, light and dark', async () => {
  mkdirSync(SHOTS, { recursive: true });
  for (const [width, height] of [[1366, 900], [390, 844]]) {
    for (const scheme of ['light', 'dark']) {
      const ctx = await env.browser.newContext({ viewport: { width, height }, colorScheme: scheme });
      const p = watch(await ctx.newPage(), problems);
      await p.goto(`${env.url}web/#ff=unity&ft=ned`);
      await p.waitForSelector('body[data-ready="true"]');
      await p.waitForFunction(() => (document.querySelector('#view').dataset.insets ?? '').includes('ned'));
      assert.ok(await p.evaluate(() => document.documentElement.scrollWidth) <= width);
      await p.locator('#view-card').screenshot({ path: join(SHOTS, `conventions-${width}-${scheme}.png`) });
      await ctx.close();
    }
  }
});

test('the whole run had no console error, uncaught exception or dialog', () => {
  assert.deepEqual(problems, []);
});
