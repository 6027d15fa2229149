// Accessibility of the calculator page: axe-core finds no violation (both
// sizes, both themes, with the explanation open and an error showing), every
// button has its own name, the messages are announced once typing settles,
// the rows of buttons are one tab stop each, the interpolation slider is in
// the 3D view's card, and nothing above the fold moves once it is painted.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { openBrowser, watch } from './browser.mjs';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const SIZES = { desktop: { width: 1366, height: 900 }, phone: { width: 390, height: 844 } };

let env;
const problems = [];
before(async () => { env = await openBrowser(); });
after(async () => { await env?.close(); });

async function open(viewport, { theme = 'light', hash = '' } = {}) {
  const context = await env.browser.newContext({ viewport, colorScheme: theme });
  const page = watch(await context.newPage(), problems);
  await page.goto(`${env.url}web/${hash}`);
  await page.waitForSelector('body[data-ready="true"]');
  return { context, page };
}

/** axe's violations, as "rule: target" lines (empty when there is none). */
async function violations(page) {
  if (!(await page.evaluate(() => typeof window.axe === 'object'))) await page.evaluate(AXE); // evaluated by the test harness: the page's own CSP refuses inline script, as it should
  return page.evaluate(async () => {
    const r = await window.axe.run(document, { resultTypes: ['violations'] });
    return r.violations.flatMap((v) => v.nodes.map((n) => `${v.id}: ${n.target.join(' ')}`));
  });
}

for (const [size, viewport] of Object.entries(SIZES)) {
  for (const theme of ['light', 'dark']) {
    test(`axe: no violation at ${size} ${viewport.width}x${viewport.height}, ${theme} theme, as loaded, explained and with an error`, async () => {
      const { context, page } = await open(viewport, { theme, hash: `#theme=${theme}` });
      assert.deepEqual(await violations(page), [], 'as loaded');
      await page.locator('#explain summary').click();
      assert.equal(await page.locator('#explain').evaluate((d) => d.open), true);
      assert.deepEqual(await violations(page), [], 'explanation open');
      // A change of convention: the 3D view's insets and their sentence, the code's note, Explain's step 7.
      await page.locator('#frame-to').selectOption('unity');
      await page.locator('#explain-body h3', { hasText: 'From ros to unity' }).waitFor();
      assert.notEqual(await page.locator('#view-conventions').innerText(), '');
      assert.deepEqual(await violations(page), [], 'a change of convention chosen');
      // An invalid value: the field's error, the other panels marked "last valid".
      await page.locator('#panel-euler input[data-field]').first().fill('1.2.3');
      await page.locator('#op-a [data-op-text]').fill('not a rotation');
      await page.locator('#paste-text').fill('0 0 0 1'); // four numbers: the choice buttons
      assert.notEqual(await page.locator('#panel-euler [data-error]').innerText(), '');
      assert.ok(await page.locator('#paste-choices button').count() > 1);
      await page.waitForTimeout(600); // the announcements too
      assert.deepEqual(await violations(page), [], 'errors showing');
      await context.close();
    });
  }
}

for (const [size, viewport] of Object.entries(SIZES)) {
  for (const theme of ['light', 'dark']) {
    test(`axe: no violation in the Convert a file area at ${size}, ${theme} theme: opened, converted with a preview and skipped rows, and with an error`, async () => {
      const { context, page } = await open(viewport, { theme, hash: `#theme=${theme}&file=1` });
      await page.waitForFunction(() => document.querySelector('#file-digits').options.length > 1); // the area set up
      assert.deepEqual(await violations(page), [], 'opened');
      await page.locator('#file-skip').check();
      await page.setInputFiles('#file-input', { name: 'log.csv', mimeType: 'text/csv', buffer: Buffer.from('t,qw,qx,qy,qz\n0,1,0,0,0\n1,0,0,0,0\n2,0,1,0,0\n') });
      await page.waitForSelector('#file-download:not([hidden])');
      assert.equal(await page.locator('#file-bad li').count(), 1);
      assert.deepEqual(await violations(page), [], 'converted');
      await page.locator('#file-skip').uncheck();
      await page.click('#file-convert');
      await page.waitForFunction(() => document.querySelector('#file-error').textContent !== '');
      await page.waitForTimeout(600); // the announcements too
      assert.deepEqual(await violations(page), [], 'an error showing');
      await context.close();
    });
  }
}

for (const theme of ['light', 'dark']) {
  test(`axe: no violation in the Keyframes and Davenport areas, ${theme} theme: opened, computed, and with errors`, async () => {
    const { context, page } = await open(SIZES.phone, { theme, hash: `#theme=${theme}` });
    await page.locator('#keyframes-card > summary').click();
    await page.locator('#davenport-card > summary').click();
    await page.waitForFunction(() => document.querySelector('#kf-at').textContent !== '' && document.querySelector('#dv-angles').textContent !== '');
    assert.deepEqual(await violations(page), [], 'opened');
    await page.locator('#kf-text').fill('0: 0°, 0, 0, 1');
    await page.locator('#dv-a2').fill('0, 0, 1');
    await page.waitForFunction(() => document.querySelector('#kf-error').textContent !== '' && document.querySelector('#dv-error').textContent !== '');
    await page.waitForTimeout(600); // the announcements too
    assert.deepEqual(await violations(page), [], 'errors showing');
    await context.close();
  });
}

test('every button has its own accessible name', async () => {
  const { context, page } = await open(SIZES.desktop);
  await page.locator('#paste-text').fill('0 0 0 1');
  await page.evaluate(AXE); // evaluated by the test harness: the page's own CSP refuses inline script, as it should
  const names = await page.evaluate(() => {
    window.axe.setup(document);
    // A hidden button (e.g. "Use nearest rotation" until a matrix needs it) has no
    // computed name while hidden: the name it will have, from its label or text.
    const text = (b) => (b.checkVisibility() // (the inside of a closed <details> has boxes but is not rendered)
      ? window.axe.commons.text.accessibleTextVirtual(window.axe.utils.getNodeFromTree(b))
      : b.getAttribute('aria-label') ?? b.textContent);
    const all = [...document.querySelectorAll('button, [role="button"]')].map((b) => text(b).replace(/\s+/g, ' ').trim());
    window.axe.teardown();
    return all;
  });
  assert.ok(names.length > 20, `${names.length} buttons`);
  assert.deepEqual(names.filter((n) => n === ''), [], 'a button without a name');
  const seen = new Map();
  for (const n of names) seen.set(n, (seen.get(n) ?? 0) + 1);
  assert.deepEqual([...seen].filter(([, k]) => k > 1).map(([n]) => n), [], 'names used twice');
  // The ones that were alike: each says what it loads or where it puts the rotation.
  for (const n of ['Load A·B into the calculator', 'Load B·A into the calculator', 'Load A⁻¹ into the calculator',
    "Use the calculator's rotation as A", "Use the calculator's rotation as B"]) assert.ok(seen.has(n), n);
  await context.close();
});

/** Count, in the page, the changes of every live region's text from now on. */
const LIVE = '[aria-live]:not([aria-live="off"]), [role="status"], [role="alert"], [role="log"], output:not([aria-live="off"])';
async function countLiveChanges(page) {
  await page.evaluate((selector) => {
    window.liveChanges = new Map();
    const observer = new MutationObserver((records) => {
      for (const r of records) {
        const region = (r.target.nodeType === 1 ? r.target : r.target.parentElement).closest(selector);
        if (region) window.liveChanges.set(region, (window.liveChanges.get(region) ?? 0) + 1);
      }
    });
    observer.observe(document.body, { subtree: true, childList: true, characterData: true });
    window.liveObserver = observer;
  }, LIVE);
}
const liveChanges = (page) => page.evaluate(() => {
  window.liveObserver.takeRecords();
  return [...window.liveChanges].map(([e, n]) => ({ id: e.id || e.className, n, text: e.textContent }));
});

test('live regions announce once after typing settles, not per keystroke', async () => {
  const { context, page } = await open(SIZES.desktop);
  await page.waitForTimeout(300); // the announcement of "Ready"
  await countLiveChanges(page);
  const field = page.locator('#panel-quaternion input[data-field]').first();
  await field.click();
  await field.press('Control+a');
  // Eight keystrokes, 40 ms apart: the field goes through invalid texts ("0.", "0.x") and valid ones.
  await page.keyboard.type('0.x5-0.9', { delay: 40 });
  assert.deepEqual(await liveChanges(page), [], 'nothing announced while typing');
  await page.waitForTimeout(800);
  const after = await liveChanges(page);
  assert.ok(after.length >= 1, 'the error is announced once typing settles');
  for (const r of after) assert.equal(r.n, 1, `${r.id} changed ${r.n} times`);
  assert.match(after.map((r) => r.text).join(' '), /number|valid/i);
  // A click is announced right away (no typing to wait for).
  await countLiveChanges(page);
  await page.locator('#copy-link').click();
  await page.waitForTimeout(300);
  const copied = await liveChanges(page);
  assert.equal(copied.length, 1);
  assert.match(copied[0].text, /copied|copying/i);
  await context.close();
});

test('rows of buttons are one tab stop: arrow keys, Home and End move within', async () => {
  const { context, page } = await open(SIZES.desktop);
  for (const [group, setup] of [['#code-buttons', null], ['#paste-choices', '0 0 0 1']]) {
    if (setup) await page.locator('#paste-text').fill(setup);
    const buttons = page.locator(`${group} button`);
    const n = await buttons.count();
    assert.ok(n >= 2, `${group}: ${n} buttons`);
    assert.equal(await page.locator(`${group} [role="toolbar"], ${group}[role="toolbar"]`).count(), 1);
    // Exactly one of them is in the tab order.
    const stops = await buttons.evaluateAll((bs) => bs.filter((b) => b.tabIndex === 0).length);
    assert.equal(stops, 1, group);
    // Tab from the control before the row lands on that one, the next Tab leaves the row.
    const first = buttons.nth(0);
    const index = () => page.evaluate((g) => [...document.querySelectorAll(`${g} button`)].indexOf(document.activeElement), group);
    await first.focus();
    assert.equal(await index(), 0);
    await page.keyboard.press('ArrowRight');
    assert.equal(await index(), 1);
    await page.keyboard.press('End');
    assert.equal(await index(), n - 1);
    await page.keyboard.press('ArrowRight'); // wraps
    assert.equal(await index(), 0);
    await page.keyboard.press('ArrowLeft'); // wraps back
    assert.equal(await index(), n - 1);
    await page.keyboard.press('Home');
    assert.equal(await index(), 0);
    await page.keyboard.press('ArrowRight');
    // The one last focused is the row's tab stop: Shift+Tab out and Tab back in returns to it.
    await page.keyboard.press('Tab');
    assert.equal(await index(), -1, 'Tab leaves the row');
    await page.keyboard.press('Shift+Tab');
    assert.equal(await index(), 1, 'Shift+Tab comes back to the last focused button');
    assert.equal(await buttons.evaluateAll((bs) => bs.filter((b) => b.tabIndex === 0).length), 1);
  }
  await context.close();
});

test('the interpolation slider, its t and the "show" box sit in the 3D view card', async () => {
  const { context, page } = await open(SIZES.desktop);
  for (const id of ['op-t', 'op-t-value', 'op-show']) {
    assert.equal(await page.locator(`#view-card #${id}`).count(), 1, id);
  }
  // Right below the view: within one screen of it.
  const view = await page.locator('#view').boundingBox();
  const slider = await page.locator('#op-t').boundingBox();
  assert.ok(slider.y > view.y + view.height && slider.y - (view.y + view.height) < 200, `${slider.y} vs ${view.y + view.height}`);
  await context.close();
});

test('nothing above the fold moves, and the page keeps its height, from the first frame to ready', async () => {
  for (const [size, viewport] of Object.entries(SIZES)) {
    const context = await env.browser.newContext({ viewport });
    // The layout of the first frame: taken in the animation frame callback
    // asked for at the page's first result, which runs just before that frame
    // is laid out and painted (and the numbers are in by then).
    await context.addInitScript(() => {
      const snap = () => ({
        height: document.documentElement.scrollHeight,
        // Before the script starts, the prerendered fields are look-alikes
        // holding their values as text (web/controls.mjs).
        quaternion: [...document.querySelectorAll('#panel-quaternion :is(input, rc-input)[data-field]')].map((i) => i.value ?? i.textContent),
        boxes: [...document.querySelectorAll('#panels > *, header, #paste')].map((e) => {
          const r = e.getBoundingClientRect();
          return { id: e.id || e.tagName, top: r.top, left: r.left, width: r.width, height: r.height };
        }),
      });
      const mark = performance.mark.bind(performance);
      performance.mark = (name, ...rest) => {
        const entry = mark(name, ...rest);
        if (name === 'rotcalc:first-result') requestAnimationFrame(() => { window.firstLayout = snap(); });
        return entry;
      };
      // The prerendered page's first frame comes before its script has run:
      // taken in the animation frame asked for when parsing is done.
      document.addEventListener('DOMContentLoaded', () => requestAnimationFrame(() => { window.parsedLayout = snap(); }));
      window.snapLayout = snap;
    });
    const page = watch(await context.newPage(), problems);
    await page.goto(`${env.url}web/`);
    await page.waitForSelector('body[data-ready="true"]');
    const first = await page.evaluate(() => window.firstLayout);
    assert.equal(first.quaternion.length, 4);
    assert.ok(first.quaternion.every((t) => Number.isFinite(Number(t)) && t !== ''), `first frame's quaternion ${first.quaternion}`);
    const ready = await page.evaluate(() => window.snapLayout());
    const settled = await page.evaluate(async () => {
      await document.fonts.ready;
      await new Promise((r) => { setTimeout(r, 400); });
      return window.snapLayout();
    });
    assert.ok(first, 'the first result was marked');
    const round = (s) => s.boxes.map((b) => `${b.id} ${Math.round(b.top)} ${Math.round(b.left)} ${Math.round(b.width)}x${Math.round(b.height)}`);
    const parsed = await page.evaluate(() => window.parsedLayout);
    assert.deepEqual(parsed.quaternion, first.quaternion, `${size}: the first frame shows the numbers of the first result`);
    assert.deepEqual(round(parsed), round(first), `${size}: above the fold, first frame vs first result`);
    assert.deepEqual(round(ready), round(first), `${size}: above the fold, ready vs first result`);
    assert.deepEqual(round(settled), round(first), `${size}: above the fold, settled vs first result`);
    // Everything in the viewport at first is among the boxes compared.
    assert.ok(first.boxes.some((b) => b.top + b.height >= viewport.height || b.id === 'panel-rotationVector'));
    // The height the first frame gives the page (below the fold, the cards
    // take the heights they are measured to have) is the height it keeps.
    assert.ok(Math.abs(settled.height - parsed.height) <= 2, `${size}: page height ${parsed.height} -> ${settled.height}`);
    await context.close();
  }
});

test('no console errors, exceptions or dialogs on any page above', () => {
  assert.deepEqual(problems, []);
});
