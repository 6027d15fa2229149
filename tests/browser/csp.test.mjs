// The page under its strict Content-Security-Policy, sent as a header by
// scripts/serve.mjs and carried as a <meta> by the page itself: it loads,
// computes, and the browser reports no violation (a securitypolicyviolation
// event, a console message about the policy) on load or in use.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, watch } from './browser.mjs';

test('the page runs under its Content-Security-Policy header with no violation', async () => {
  const env = await openBrowser();
  try {
    const page = await env.browser.newPage();
    const problems = [];
    watch(page, problems);
    // Recorded from the first script on, before the page's own.
    await page.addInitScript(() => {
      window.__cspViolations = [];
      document.addEventListener('securitypolicyviolation', (e) => {
        window.__cspViolations.push(`${e.violatedDirective} blocked ${e.blockedURI || 'inline'} (${e.sourceFile}:${e.lineNumber})`);
      });
    });
    const response = await page.goto(`${env.url}web/`);
    const headers = response.headers();
    const policy = headers['content-security-policy'];
    assert.ok(policy, 'a Content-Security-Policy header');
    assert.match(policy, /default-src 'none'/);
    assert.match(policy, /script-src 'sha256-[A-Za-z0-9+/]+=*' 'wasm-unsafe-eval'(;|$)/);
    assert.match(policy, /style-src 'sha256-[A-Za-z0-9+/]+=*'(;|$)/);
    assert.match(policy, /frame-ancestors 'none'/);
    assert.match(policy, /worker-src 'self'(;|$)/);
    assert.doesNotMatch(policy, /'unsafe-inline'|'unsafe-eval'|\*/); // 'wasm-unsafe-eval' allows WebAssembly only
    assert.equal(headers['x-content-type-options'], 'nosniff');
    assert.equal(headers['referrer-policy'], 'no-referrer');
    // The page carries the same policy itself, for hosts that send none.
    const meta = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
    assert.equal(`${meta}; frame-ancestors 'none'`, policy);

    await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
    // Use it: type a rotation and let every panel update.
    const field = page.locator('#panel-quaternion input[data-field="q0"]');
    await field.fill('0.5');
    await field.press('Tab');
    // The file converter: its worker (a file of its own, under worker-src 'self') converts a file.
    await page.locator('#file-card summary').click();
    await page.setInputFiles('#file-input', { name: 'q.csv', mimeType: 'text/csv', buffer: Buffer.from('qw,qx,qy,qz\n1,0,0,0\n') });
    await page.waitForSelector('#file-download:not([hidden])', { timeout: 20000 });
    assert.match(await page.textContent('#file-status'), /^Converted 1 row /);
    await page.waitForTimeout(300);
    const violations = await page.evaluate(() => window.__cspViolations);
    assert.deepEqual(violations, []);
    assert.deepEqual(problems.filter((p) => /Content Security Policy|Refused to/i.test(p)), []);
    assert.deepEqual(problems, []);
  } finally {
    await env.close();
  }
});

test('a policy that does not list the script stops it (the test sees violations)', async () => {
  const env = await openBrowser();
  try {
    const page = await env.browser.newPage();
    const violations = [];
    page.on('console', (m) => { if (/Content Security Policy/i.test(m.text())) violations.push(m.text()); });
    await page.route('**/web/', async (route) => {
      const response = await route.fetch();
      const body = (await response.text()).replace(/<meta http-equiv="Content-Security-Policy"[^>]*>/, '');
      await route.fulfill({ response, body, headers: { ...response.headers(), 'content-security-policy': "default-src 'none'; script-src 'self'" } });
    });
    await page.goto(`${env.url}web/`);
    await page.waitForTimeout(500);
    assert.ok(violations.length > 0, 'the browser reports the blocked inline script');
    assert.notEqual(await page.evaluate(() => document.body.dataset.ready), 'true');
  } finally {
    await env.close();
  }
});
