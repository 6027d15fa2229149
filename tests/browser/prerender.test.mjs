// The built page is prerendered (scripts/build-page.mjs): its first paint
// shows the default rotation before the script runs. What it shows must be
// exactly what the running page shows, its look-alike fields must become the
// controls they stand for, and a link's own rotation must never be shown as
// the default.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, watch } from './browser.mjs';

let env;
before(async () => { env = await openBrowser(); });
after(async () => { await env.close(); });

/**
 * The calculator's fields (what the first result fills), and the text of its
 * panels. Before the script starts, text fields and lists are look-alikes
 * (web/controls.mjs): <rc-input> holds its value as text, <rc-select> its
 * options with the chosen one marked data-g-selected.
 */
const snapshot = () => {
  const valueOf = (f) => {
    if (f.localName === 'rc-input') return f.textContent;
    if (f.localName === 'rc-select') {
      const o = f.querySelector('rc-option[data-g-selected]') ?? f.querySelector('rc-option');
      return o.getAttribute('data-g-value') ?? o.textContent;
    }
    return f.type === 'radio' || f.type === 'checkbox' ? f.checked : f.value;
  };
  const CONTROLS = ':is(input, select, rc-input, rc-select)';
  return {
    fields: [...document.querySelectorAll(`.panel ${CONTROLS}, #paste textarea, :is(#frame-from, #frame-to)`)].map((f) =>
      `${f.closest('[id]')?.id} ${f.dataset.field ?? f.id ?? f.name} ${valueOf(f)}`),
    panels: [...document.querySelectorAll('.panel')].map((p) => {
      const text = p.cloneNode(true);
      for (const g of text.querySelectorAll('rc-input')) g.remove(); // a field's value is not its text
      return `${p.id}${p.hidden ? ' hidden' : ''}: ${text.textContent.replace(/\s+/g, ' ').trim()}`;
    }),
    settings: [...document.querySelectorAll(`header ${CONTROLS}`)].map((f) => `${f.id || f.name || f.getAttribute('data-g-name')} ${valueOf(f)}`),
  };
};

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

test('the first frame holds look-alikes of the fields; once started, each is its control again, and works', async () => {
  const off = await env.browser.newContext({ javaScriptEnabled: false });
  const on = await env.browser.newContext();
  try {
    const still = await off.newPage();
    await still.goto(`${env.url}web/`);
    // Each field and list by its tag and attributes (as the control has them).
    const signature = (f, tag) => `${tag} ${[...f.attributes].map((a) => [a.name.replace(/^data-g-/, ''), a.value])
      .filter(([name]) => name !== 'value' && name !== 'selected').map(([n, v]) => `${n}=${v}`).sort().join(' ')}`;
    const parsed = await still.evaluate((sig) => {
      const signature = eval(sig); // the test's own helper, in the page: its script is off
      return {
        // (the operations' own fields stay controls: see scripts/build-page.mjs)
        controls: document.querySelectorAll(':is(header, main) :is(input:not([type]), select):not(#ops *)').length,
        // In closed areas no control of any kind; in the header, only the
        // settings' switches.
        closed: document.querySelectorAll('details:not([open]) :is(input, select, textarea)').length,
        header: [...document.querySelectorAll('header :is(input, select, textarea)')].map((f) => f.name || f.id),
        ghosts: [...document.querySelectorAll('rc-input, rc-select, rc-textarea')].map((g) => signature(g, g.localName.slice(3))),
      };
    }, signature.toString());
    assert.equal(parsed.controls, 0, 'no text field or list is a form control before the script starts');
    assert.equal(parsed.closed, 0, 'no form control in a closed area before the script starts');
    assert.deepEqual(parsed.header, ['units', 'units', 'order', 'order']);
    for (const id of ['kf-text', 'kf-t', 'file-input', 'file-skip', 'dv-order']) {
      assert.ok(parsed.ghosts.some((g) => g.includes(` id=${id} `) || g.endsWith(` id=${id}`)), `#${id} is a look-alike`);
    }
    assert.ok(parsed.ghosts.filter((g) => g.startsWith('input')).length >= 30, parsed.ghosts.join('\n'));
    assert.ok(parsed.ghosts.filter((g) => g.startsWith('select')).length >= 10, parsed.ghosts.join('\n'));
    const page = await on.newPage();
    await page.goto(`${env.url}web/`);
    await page.waitForSelector('body[data-ready="true"]');
    const ready = await page.evaluate((sig) => {
      const signature = eval(sig);
      return {
        ghosts: document.querySelectorAll('rc-input, rc-select, rc-option, rc-textarea').length,
        controls: [...document.querySelectorAll('input, select, textarea')].map((f) => signature(f, f.localName)),
      };
    }, signature.toString());
    assert.equal(ready.ghosts, 0);
    // (the operations may add attributes of their own once they start)
    const words = (sig) => sig.split(' ');
    for (const g of parsed.ghosts) {
      assert.ok(ready.controls.some((c) => words(g).every((w) => words(c).includes(w))), `${g}: a control again, with its attributes`);
    }
    // The fields answer: yaw 90°, pitch 0, roll 0 is cos 45°, 0, 0, sin 45°.
    for (const [i, v] of ['90', '0', '0'].entries()) await page.fill(`#panel-euler input[data-field="e${i}"]`, v);
    await page.waitForFunction(() => document.querySelector('#panel-quaternion input[data-field="q3"]').value === '0.707107');
    const q = await page.$$eval('#panel-quaternion input[data-field]', (fs) => fs.map((f) => f.value));
    assert.deepEqual(q, ['0.707107', '0', '0', '0.707107']);
    assert.equal(await page.$eval('#euler-seq', (s) => s.localName), 'select');
  } finally {
    await off.close();
    await on.close();
  }
});

test('text pasted before the script has started is read once it starts', async () => {
  const context = await env.browser.newContext();
  try {
    const page = await context.newPage();
    // Pasted as soon as the document is parsed, before the first frame (the
    // script starts after it): 90 degrees about z.
    await page.addInitScript(() => {
      document.addEventListener('DOMContentLoaded', () => { document.querySelector('#paste-text').value = '90°, 0, 0, 1'; });
    });
    await page.goto(`${env.url}web/`);
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForFunction(() => document.querySelector('#panel-quaternion input[data-field="q3"]').value === '0.707107');
    const q = await page.$$eval('#panel-quaternion input[data-field]', (fs) => fs.map((f) => f.value));
    assert.deepEqual(q, ['0.707107', '0', '0', '0.707107']); // cos 45°, 0, 0, sin 45°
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
