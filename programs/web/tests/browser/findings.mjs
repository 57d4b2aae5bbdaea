// What a new user tripped on in the browser (issue 26, part 4), each as it was seen:
// arrow keys, a copy saved after a conflict, the server coming back, a strategy file open,
// the Problems headline, the Evaluate panel's CLI twin and a link naming NAME.setplay.
// Usage: node programs/web/tests/browser/findings.mjs --setplay build/bin/setplay [--web build/share/setplay/web]
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync, existsSync, rmSync, cpSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { randomBytes } from 'node:crypto';
import { launchBrowser, freePort, startServer, testPaths, waitModel as modelOf } from './harness.mjs';

const { webDir, repo, ready } = testPaths(fileURLToPath(import.meta.url));
// One token for every start, so that the page's cookie stays good when the server comes back.
const token = ['--token', randomBytes(24).toString('hex')];
const fixture = readFileSync(join(webDir, 'tests', 'fixtures', 'thesis_corner.setplay'), 'utf8');

test('the new user\'s findings', { skip: ready || false, timeout: 240000 }, async (t) => {
  const library = mkdtempSync(join(tmpdir(), 'setplay-findings-'));
  const file = join(library, 'thesis_corner.setplay');
  writeFileSync(file, fixture);
  cpSync(join(repo, 'setplays', 'thesis_corner.scenario.json'), join(library, 'thesis_corner.scenario.json'));
  cpSync(join(repo, 'setplays', 'rcss2d_442.strategy.json'), join(library, 'rcss2d_442.strategy.json'));
  // The user's player at (-6.8, 1.39): Right gave (-6.3, 1.4) here and (-6.5, 1.5) in the terminal.
  // Two players a metre apart: their names overlapped.
  writeFileSync(join(library, 'crowded.setplay'), fixture.replace('(at receiver (pt :x 40 :y 25))', '(at receiver (pt :x 37 :y 2.5))'));
  writeFileSync(join(library, 'odd_spot.setplay'), fixture.replace('(at shooter (pt :x 36 :y 2))', '(at shooter (pt :x -6.8 :y 1.39))'));
  const port = await freePort();
  let server = await startServer(library, token, { port });
  const url = server.url;
  const browser = await launchBrowser();
  const page = browser.context.pages()[0] || await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  const textOf = () => page.evaluate(() => window.setplayEditor.store.getState().text);
  const waitModel = () => modelOf(page);
  const open = async (hash) => {
    await page.goto('about:blank');
    await page.goto(url + hash);
    await waitModel();
  };

  try {
    await t.test('F4: an arrow key moves by the engine\'s step and leaves the other coordinate as written', async () => {
      await open('#file=odd_spot');
      await page.locator('.graph .node[data-step="0"]').click();
      await page.locator('.field .player[data-role="shooter"]').focus();
      await page.keyboard.press('ArrowRight');
      await page.waitForFunction(() => window.setplayEditor.store.getState().text.includes('(at shooter (pt :x -6.3 :y 1.39))'), null, { timeout: 10000 });
      // Key repeat at 16 ms: every press counts, each one step, y still as written.
      for (let i = 0; i < 4; i++) { await page.keyboard.press('ArrowRight'); await page.waitForTimeout(16); }
      await page.waitForFunction(() => window.setplayEditor.store.getState().text.includes('(at shooter (pt :x -4.3 :y 1.39))'), null, { timeout: 10000 });
      await page.keyboard.press('Alt+ArrowDown');
      await page.waitForFunction(() => window.setplayEditor.store.getState().text.includes('(at shooter (pt :x -4.3 :y 1.49))'), null, { timeout: 10000 });
    });

    await t.test('F11 and F12: a change near a long line\'s end is shown, then the lines\' starts come back; Wrap stays off', async () => {
      await page.setViewportSize({ width: 1024, height: 700 });
      await open('#file=thesis_corner');
      const wrapBefore = await page.locator('#text .text-toolbar button').getAttribute('aria-pressed');
      assert.equal(wrapBefore, 'false');
      await page.evaluate(() => { window.setplayEditor.text.view.scrollDOM.scrollLeft = 0; });
      await page.locator('.graph .node[data-step="0"]').click();
      await page.locator('.field .player[data-role="shooter"]').focus();
      await page.keyboard.press('ArrowRight');
      // While it is lit, the changed text comes into sight (CodeMirror scrolls in its next measure).
      const seen = await page.waitForFunction(() => {
        const el = document.querySelector('#text .cm-edit-flash');
        if (!el) return null;
        const box = el.getBoundingClientRect(), pane = window.setplayEditor.text.view.scrollDOM.getBoundingClientRect();
        const inSight = box.left >= pane.left - 1 && box.right <= pane.right + 1;
        return inSight ? { scrolled: window.setplayEditor.text.view.scrollDOM.scrollLeft } : null;
      }, null, { timeout: 1000, polling: 'raf' });
      const { scrolled } = await seen.jsonValue();
      assert.ok(scrolled > 0, 'the change lies past the pane\'s width here (else this tests nothing)');
      await page.waitForFunction(() => !document.querySelector('#text .cm-edit-flash'), null, { timeout: 5000 });
      await page.waitForFunction(() => window.setplayEditor.text.view.scrollDOM.scrollLeft === 0, null, { timeout: 2000 });
      assert.equal(await page.locator('#text .text-toolbar button').getAttribute('aria-pressed'), wrapBefore);
      // F12: the library's rows fit the pane: delete buttons inside, badges whole on one line.
      const rows = await page.evaluate(() => {
        const pane = document.querySelector('#library').getBoundingClientRect();
        return [...document.querySelectorAll('#library .files li')].map((li) => {
          const del = li.querySelector('button.icon')?.getBoundingClientRect();
          const badges = [...li.querySelectorAll('.badge')].map((b) => ({ text: b.textContent, h: b.getBoundingClientRect().height, clipped: b.scrollWidth > b.clientWidth + 1,
            right: b.getBoundingClientRect().right, inside: li.querySelector('button.file')?.getBoundingClientRect().right }));
          return { name: li.textContent, del: del && { left: del.left, right: del.right }, pane: { left: pane.left, right: pane.right }, badges };
        });
      });
      assert.ok(rows.length >= 3);
      for (const r of rows) {
        if (r.del) assert.ok(r.del.right <= r.pane.right + 0.5 && r.del.left >= r.pane.left, `delete of ${r.name} inside the pane: ${JSON.stringify(r)}`);
        for (const b of r.badges) {
          assert.ok(b.h < 22, `badge ${b.text} on one line: ${b.h}px`);
          assert.ok(!b.clipped && b.right <= b.inside + 0.5, `badge ${b.text} whole: ${JSON.stringify(b)}`);
        }
      }
      await page.setViewportSize({ width: 1440, height: 900 });
    });

    await t.test('F13: the Problems headline counts the target\'s red items', async () => {
      await open('#file=thesis_corner');
      const red = await page.locator('#diagnostics .diag.error[data-code="W305"]').count();
      assert.ok(red > 0, 'the fixture\'s ; comments are W305 for the FC Portugal library');
      const headline = await page.locator('#diagnostics .diag-summary').textContent();
      assert.doesNotMatch(headline, /No problems/, headline);
      assert.match(headline, new RegExp(`^${red} errors?`), headline);
    });

    await t.test('F1: after Save mine as a copy, the views and Problems show the copy', async () => {
      await open('#file=thesis_corner');
      const before = await textOf();
      const mine = before.replace(':waitTime 15', ':waitTime 35');
      assert.notEqual(mine, before);
      await page.evaluate((m) => {
        const { store } = window.setplayEditor;
        const st = store.getState();
        const from = st.text.indexOf(':waitTime 15');
        store.dispatch({ changes: [{ from, to: from + ':waitTime 15'.length, insert: ':waitTime 35' }], annotations: { origin: 'input' } });
      }, mine);
      await waitModel();
      writeFileSync(file, fixture.replace(':waitTime 15', ':waitTime 30'));
      await page.locator('#conflict button', { hasText: 'Save mine as a copy' }).waitFor({ timeout: 10000 });
      await page.locator('#conflict button', { hasText: 'Save mine as a copy' }).click();
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.name === 'thesis_corner_mine', null, { timeout: 10000 });
      await waitModel();
      assert.ok(await page.locator('.graph .node').count() >= 3, 'the step graph shows the copy\'s steps');
      assert.ok(await page.locator('.field .player').count() >= 3, 'the field shows its players');
      assert.ok(await page.locator('#diagnostics .diag[data-code="W305"]').count() > 0, 'Problems lists the copy\'s W305');
      writeFileSync(file, fixture);
    });

    await t.test('F2: when the server comes back, the check that failed is sent again', async () => {
      await open('#file=thesis_corner');
      await server.stop();
      let down = true;
      try {
        // Typing while the server is gone: the parse fails, Problems waits.
        await page.evaluate(() => {
          const { store } = window.setplayEditor;
          const from = store.getState().text.indexOf(':waitTime 15');
          store.dispatch({ changes: [{ from, to: from + ':waitTime 15'.length, insert: ':waitTime 16' }], annotations: { origin: 'input' } });
        });
        await page.locator('#server-status').waitFor({ state: 'visible', timeout: 10000 });
        assert.equal(await page.locator('#diagnostics .diag-summary').textContent(), 'Checking…');
        server = await startServer(library, token, { port });
        down = false;
      } finally {
        if (down) server = await startServer(library, token, { port });
      }
      await page.locator('#server-status').waitFor({ state: 'hidden', timeout: 10000 });
      // No edit since: the page asks again by itself.
      await waitModel();
      assert.notEqual(await page.locator('#diagnostics .diag-summary').textContent(), 'Checking…');
    });

    await t.test('F7: with a strategy file open the setplay-only controls are off, and the download is the file itself', async () => {
      await page.goto('about:blank');
      await page.goto(url + '#file=rcss2d_442.strategy');
      await page.waitForFunction(() => document.body.classList.contains('strategy-open'), null, { timeout: 10000 });
      for (const id of ['btn-export', 'btn-download-svg', 'btn-download-png', 'target']) {
        assert.ok(await page.locator('#' + id).isDisabled(), `#${id} is disabled for a strategy file`);
      }
      await page.locator('#download-menu summary').click();
      const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#btn-download-text').click()]);
      assert.equal(download.suggestedFilename(), 'rcss2d_442.strategy.json');
      assert.equal(readFileSync(await download.path(), 'utf8'), readFileSync(join(library, 'rcss2d_442.strategy.json'), 'utf8'));
      // Back on a setplay, they are on again.
      await open('#file=thesis_corner');
      assert.ok(!(await page.locator('#btn-export').isDisabled()));
    });

    await t.test('a link naming NAME.setplay opens NAME, titled once', async () => {
      await open('#file=thesis_corner.setplay');
      assert.equal(await page.evaluate(() => window.setplayEditor.store.getState().file.name), 'thesis_corner');
      assert.doesNotMatch(await page.title(), /\.setplay/);
      assert.equal(await page.locator('#file-name').textContent(), 'thesis_corner.setplay');
    });

    await t.test('F14: the CLI twin can be run as printed', async () => {
      await open('#file=thesis_corner');
      await page.locator('#evaluate-panel summary').click();
      await page.locator('#evaluate input.trials').fill('20');
      await page.locator('#evaluate button[aria-label="Run the evaluation"]').click();
      const twin = await page.locator('#evaluate code.cli-twin').textContent({ timeout: 30000 });
      assert.equal(twin, 'setplay eval thesis_corner.setplay --scenario thesis_corner.scenario.json --trials 20');
    });

    await t.test('players close together have names that do not overlap', async () => {
      await open('#file=crowded');
      await page.locator('.graph .node[data-step="0"]').click();
      await page.waitForTimeout(100);
      const boxes = await page.evaluate(() => [...document.querySelectorAll('svg.field .player text.name')].map((t) => {
        const b = t.getBoundingClientRect();
        return { name: t.textContent, x0: b.left, x1: b.right, y0: b.top, y1: b.bottom };
      }));
      assert.ok(boxes.length >= 3);
      for (let i = 0; i < boxes.length; i++) for (let k = i + 1; k < boxes.length; k++) {
        const a = boxes[i], b = boxes[k];
        const overlap = a.x0 < b.x1 - 0.5 && b.x0 < a.x1 - 0.5 && a.y0 < b.y1 - 0.5 && b.y0 < a.y1 - 0.5;
        assert.ok(!overlap, `${a.name} and ${b.name} overlap: ${JSON.stringify([a, b])}`);
      }
    });

    await t.test('Delete asks in the page, not with the browser\'s confirm()', async () => {
      await open('#file=crowded');
      let native = 0;
      const count = (d) => { native++; d.dismiss(); };
      page.on('dialog', count);
      await page.locator('.files button[aria-label="Delete odd_spot"]').click();
      const dialog = page.locator('dialog.confirm-dialog');
      await dialog.waitFor();
      await dialog.locator('button', { hasText: 'Cancel' }).click();
      await dialog.waitFor({ state: 'detached' });
      assert.ok(existsSync(join(library, 'odd_spot.setplay')), 'Cancel keeps the file');
      page.off('dialog', count);
      assert.equal(native, 0);
    });

    assert.deepEqual(errors, [], 'no page errors');
  } finally {
    await browser.close();
    await server.stop();
    rmSync(library, { recursive: true, force: true });
  }
});
