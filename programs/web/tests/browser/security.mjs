// The page against another local origin and another local user (issue 23, items 3, 8, 9):
// it works under its Content-Security-Policy, a page of another loopback origin cannot
// frame it, the token in its address becomes an HttpOnly SameSite=Strict cookie and
// leaves the address, and a file too large to save says so when it is opened. Usage:
//   node programs/web/tests/browser/security.mjs --setplay build/bin/setplay [--web build/share/setplay/web]
import test from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { mkdtempSync, rmSync, cpSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, startServer, testPaths } from './harness.mjs';

const { repo, ready } = testPaths(fileURLToPath(import.meta.url));

function framingPage(target) {
  const server = createServer((req, res) => {
    res.writeHead(200, { 'Content-Type': 'text/html' });
    res.end(`<!doctype html><title>framer</title><iframe id="victim" src="${target}" width="1200" height="800"></iframe>`);
  });
  return new Promise((res) => server.listen(0, '127.0.0.1', () => res({
    url: `http://127.0.0.1:${server.address().port}/`, close: () => new Promise((r) => server.close(r)),
  })));
}

test('the page under its security headers', { skip: ready || false, timeout: 180000 }, async (t) => {
  const library = mkdtempSync(join(tmpdir(), 'setplay-security-'));
  cpSync(join(repo, 'setplays', 'thesis_corner.setplay'), join(library, 'thesis_corner.setplay'));
  // Larger than the 8 MiB a save may send: comment lines.
  writeFileSync(join(library, 'huge.setplay'), '; a comment line of the huge file\n'.repeat(260000));
  const server = await startServer(library);
  const browser = await launchBrowser();
  const page = browser.context.pages()[0] || await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (/Content Security Policy|Refused to/i.test(m.text())) errors.push(m.text()); });
  // Every CSP violation the page sees, from before its first script.
  await browser.context.addInitScript(() => {
    window.__violations = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__violations.push(`${e.violatedDirective}: ${e.blockedURI}`));
  });
  const waitModel = () => page.waitForFunction(() => {
    const s = window.setplayEditor?.store.getState();
    return s && s.model && s.modelVersion === s.version && !s.parsePending;
  }, null, { timeout: 20000 });
  const port = new URL(server.url).port;

  try {
    await t.test('the editor works under its Content-Security-Policy, which is strict for scripts', async () => {
      const response = await page.goto(server.url + '#file=thesis_corner');
      const policy = response.headers()['content-security-policy'];
      assert.match(policy, /script-src 'self';/);
      assert.match(policy, /frame-ancestors 'none'/);
      assert.doesNotMatch(policy, /unsafe-eval/);
      assert.equal(response.headers()['x-frame-options'], 'DENY');
      await waitModel();
      assert.equal(await page.locator('.graph .node').count(), 3);
      // A preview run: its event stream, the field's drawing and the player.
      await page.locator('#preview-play, [data-action="preview"], button:has-text("Preview")').first().click().catch(() => {});
      await page.waitForTimeout(1000);
      assert.deepEqual(await page.evaluate(() => window.__violations), []);
      assert.deepEqual(errors, []);
    });

    await t.test('the token in the address became an HttpOnly SameSite=Strict cookie and left the address', async () => {
      const cookies = await browser.context.cookies(server.origin);
      const cookie = cookies.find((c) => c.name === `setplay-token-${port}`);
      assert.ok(cookie, JSON.stringify(cookies));
      assert.equal(cookie.value, server.token);
      assert.equal(cookie.httpOnly, true);
      assert.equal(cookie.sameSite, 'Strict');
      assert.equal(await page.evaluate(() => document.cookie.includes('setplay-token')), false, 'scripts cannot read it');
      assert.doesNotMatch(page.url(), /token=/);
      assert.match(page.url(), /#file=thesis_corner$/);
      // A reload, without the token in the address: the cookie carries the page.
      await page.reload();
      await waitModel();
      // The API without the cookie or the token: 401, from Node as from another user.
      const res = await fetch(server.origin + 'api/library');
      assert.equal(res.status, 401);
      assert.match((await res.json()).error, /token/);
    });

    await t.test('a page of another loopback origin cannot frame the editor', async () => {
      const framer = await framingPage(server.url + '#file=thesis_corner');
      try {
        const blocked = [];
        page.on('console', (m) => { if (/frame-ancestors|X-Frame-Options/i.test(m.text())) blocked.push(m.text()); });
        await page.goto(framer.url);
        await page.waitForTimeout(1500);
        const frame = page.frames().find((f) => f !== page.mainFrame());
        assert.ok(frame, 'the iframe exists');
        // The frame holds Chromium's error page, not the editor.
        const editorInside = await frame.evaluate(() => !!document.querySelector('#btn-save')).catch(() => false);
        assert.equal(editorInside, false, `the editor loaded inside ${frame.url()}`);
        assert.ok(blocked.length > 0 || !frame.url().startsWith(server.origin), `frame url ${frame.url()}`);
      } finally {
        await framer.close();
      }
    });

    await t.test('a file too large to save says so when it is opened', async () => {
      await page.goto(server.url + '#file=huge');
      await page.locator('#save-refused').waitFor({ state: 'visible', timeout: 30000 });
      const said = await page.locator('#save-refused').textContent();
      assert.match(said, /huge cannot be saved from this editor/);
      assert.match(said, /8840000 bytes/);
      await page.goto(server.url + '#file=thesis_corner');
      await waitModel();
      assert.equal(await page.locator('#save-refused').isHidden(), true);
    });
  } finally {
    await browser.close();
    await server.stop();
    rmSync(library, { recursive: true, force: true });
  }
});
