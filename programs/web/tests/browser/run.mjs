// Browser tests: `setplay serve` on a temporary copy of the fixtures, Debian's Chromium
// driven by playwright-core. Usage:
//   node programs/web/tests/browser/run.mjs --setplay build/bin/setplay [--web build/share/setplay/web] [--artifacts DIR]
// Screenshots of the main views go to the artifacts folder (default <repo>/build/test-artifacts).
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, cpSync, readFileSync, writeFileSync, mkdirSync, rmSync, existsSync, renameSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, launchBrowser, testPaths, arg } from './harness.mjs';

const { webDir, repo, ready } = testPaths(fileURLToPath(import.meta.url));
const artifacts = resolve(arg('artifacts', join(repo, 'build', 'test-artifacts')));
mkdirSync(artifacts, { recursive: true });

const fixture = readFileSync(join(webDir, 'tests', 'fixtures', 'thesis_corner.setplay'), 'utf8');
const regionsFixture = readFileSync(join(webDir, 'tests', 'fixtures', 'regions_demo.setplay'), 'utf8');

// Asserts that `after` equals `before` outside one replaced range starting at `from`.
function onlyOneSpanChanged(before, after, from, oldLength) {
  assert.equal(after.slice(0, from), before.slice(0, from), 'text before the node is unchanged');
  assert.equal(after.slice(after.length - (before.length - from - oldLength)), before.slice(from + oldLength), 'text after the node is unchanged');
}

// The n-th (0-based) occurrence of a needle.
function nth(text, needle, n) {
  let at = -1;
  for (let i = 0; i <= n; i++) { at = text.indexOf(needle, at + 1); if (at < 0) return -1; }
  return at;
}


// No skips of our own making: a missing binary or bundle is a failed build, so it fails.
test('the editor in a browser', { timeout: 240000 }, async (t) => {
  assert.equal(ready, null, ready);
  const library = mkdtempSync(join(tmpdir(), 'setplay-library-'));
  const file = join(library, 'thesis_corner.setplay');
  writeFileSync(file, fixture);
  writeFileSync(join(library, 'regions_demo.setplay'), regionsFixture);
  // The corner with a role in step 0's condition: it crashes the FC Portugal agent.
  const step0Role = fixture.replace(':condition (playm ck_our)', ':condition (bowner :players (list cornerP))');
  assert.notEqual(step0Role, fixture);
  writeFileSync(join(library, 'step0_role.setplay'), step0Role);
  // A library file with preview scenarios beside it, when the library has one.
  const cambada = join(repo, 'setplays', 'cambada_corner_kick');
  for (const f of ['.setplay', '.scenario.json']) cpSync(cambada + f, join(library, 'cambada_corner_kick' + f));
  // A Middle-Size play with no scenario beside it: only its coordinates tell the field.
  cpSync(join(repo, 'setplays', 'cambada_kick_off.setplay'), join(library, 'mid_size_kick_off.setplay'));
  const server = await startServer(library);
  const browser = await launchBrowser();
  const page = browser.context.pages()[0] || await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  const textOf = () => page.evaluate(() => window.setplayEditor.store.getState().text);
  const waitModel = () => page.waitForFunction(() => {
    const s = window.setplayEditor?.store.getState();
    return s && s.model && s.modelVersion === s.version && !s.parsePending;
  }, null, { timeout: 20000 });
  // The problems panel redraws on the next animation frame after the model arrives: wait
  // for it to show none, and say what it shows if it never does.
  const noErrorsShown = async (selector, what) => {
    try {
      await page.waitForFunction((sel) => document.querySelectorAll(sel).length === 0, selector, { timeout: 5000 });
    } catch {
      assert.fail(`${what}: ${await page.locator(selector).allTextContents()}`);
    }
  };
  const shot = (name) => page.screenshot({ path: join(artifacts, name + '.png') });

  try {
    await t.test('opens the thesis corner with its steps and players', async () => {
      await page.goto(server.url + '&file=thesis_corner');
      await waitModel();
      assert.equal(await textOf(), fixture);
      assert.equal(await page.locator('#file-name').textContent(), 'thesis_corner.setplay');
      assert.equal(await page.locator('.graph .node').count(), 3);
      assert.equal(await page.locator('.field .player').count(), 3);
      await page.waitForTimeout(300);
      await shot('01-main');
    });

    let dragged = '';
    await t.test('dragging the receiver in step 1 changes only its coordinates', async () => {
      await page.locator('.graph .node[data-step="1"]').click();
      await page.waitForFunction(() => window.setplayEditor.store.getState().selection.step === 1);
      const receiver = page.locator('.field .player[data-role="receiver"]');
      const box = await receiver.boundingBox();
      const from = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
      const to = { x: from.x - 60, y: from.y + 45 };
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      for (let i = 1; i <= 8; i++) await page.mouse.move(from.x + ((to.x - from.x) * i) / 8, from.y + ((to.y - from.y) * i) / 8);
      await page.mouse.up();
      // Where the pointer ended, in field metres, snapped as the field snaps (0.5 m).
      const expected = await page.evaluate(({ x, y }) => {
        const svg = document.querySelector('svg.field');
        const p = new DOMPoint(x, y).matrixTransform(svg.getScreenCTM().inverse());
        const snap = (v) => Number((Math.round(v / 0.5) * 0.5).toFixed(6)) + 0;
        return { x: snap(p.x), y: snap(p.y) };
      }, to);
      const newPoint = `(pt :x ${expected.x} :y ${expected.y})`;
      await page.waitForFunction((np) => window.setplayEditor.store.getState().text.includes(np), newPoint, { timeout: 20000 });
      await waitModel();
      const at = nth(fixture, '(at receiver (pt :x 40 :y 25))', 1) + '(at receiver '.length;
      const want = fixture.slice(0, at) + newPoint + fixture.slice(at + '(pt :x 40 :y 25)'.length);
      dragged = await textOf();
      assert.equal(dragged, want);
      // The text pane shows the same text (it catches up once per frame during a drag).
      await page.waitForFunction(() => window.setplayEditor.text.view.state.doc.toString() === window.setplayEditor.store.getState().text);
      assert.equal(await page.evaluate(() => window.setplayEditor.store.getState().undoDepth), 1, 'the drag is one undo step');
      await shot('02-drag');
    });

    await t.test('undo and redo the drag', async () => {
      await page.locator('body').click({ position: { x: 5, y: 890 } });
      await page.keyboard.press('Control+z');
      await page.waitForFunction((f) => window.setplayEditor.store.getState().text === f, fixture);
      await page.keyboard.press('Control+Shift+z');
      await page.waitForFunction((d) => window.setplayEditor.store.getState().text === d, dragged);
      await page.locator('#btn-undo').click();
      await page.waitForFunction((f) => window.setplayEditor.store.getState().text === f, fixture);
      await waitModel();
    });

    await t.test('arrow keys nudge the focused player', async () => {
      await page.locator('.graph .node[data-step="0"]').click();
      await page.locator('.field .player[data-role="shooter"]').focus();
      await page.keyboard.press('ArrowRight');
      await page.waitForFunction(() => window.setplayEditor.store.getState().text.includes('(at shooter (pt :x 36.5 :y 2))'));
      await page.locator('#btn-undo').click();
      await page.waitForFunction((f) => window.setplayEditor.store.getState().text === f, fixture);
      await waitModel();
    });

    await t.test('a graphical edit scrolls its text into sight and lights it', async () => {
      // Scroll the text to its top, then move a player whose text is near the bottom.
      await page.evaluate(() => { window.setplayEditor.text.view.scrollDOM.scrollTop = 0; });
      await page.locator('.graph .node[data-step="2"]').click();
      await page.locator('.field .player[data-role="shooter"]').focus();
      await page.keyboard.press('ArrowUp');
      // Read the lit span in the same frame it is found: it fades after a second.
      const seen = await page.waitForFunction(() => {
        const el = document.querySelector('#text .cm-edit-flash');
        if (!el) return null;
        const box = el.getBoundingClientRect(), pane = window.setplayEditor.text.view.scrollDOM.getBoundingClientRect();
        return { text: el.textContent, inSight: box.top >= pane.top && box.bottom <= pane.bottom };
      }, null, { timeout: 5000, polling: 'raf' });
      const { text: lit, inSight } = await seen.jsonValue();
      assert.match(lit, /\d/, 'the lit text is the new coordinates');
      assert.ok(inSight, 'the changed span is inside the visible text');
      await page.waitForFunction(() => !document.querySelector('#text .cm-edit-flash'), null, { timeout: 5000 });
      await page.locator('#btn-undo').click();
      await page.waitForFunction((f) => window.setplayEditor.store.getState().text === f, fixture);
      await waitModel();
      // Long lines soft-wrap on demand, and the choice is kept.
      const wrap = page.locator('#text .text-toolbar button', { hasText: 'Wrap' });
      await wrap.click();
      assert.equal(await wrap.getAttribute('aria-pressed'), 'true');
      assert.equal(await page.locator('#text .cm-content.cm-lineWrapping').count(), 1);
      await wrap.click();
      assert.equal(await page.locator('#text .cm-content.cm-lineWrapping').count(), 0);
    });

    await t.test('typing in the text moves the player on the field', async () => {
      await page.locator('.graph .node[data-step="0"]').click();
      const at = fixture.indexOf('(at shooter (pt :x 36') + '(at shooter (pt :x '.length;
      await page.evaluate((i) => {
        const { view } = window.setplayEditor.text;
        view.focus();
        view.dispatch({ selection: { anchor: i, head: i + 2 } });
      }, at);
      await page.keyboard.type('20');
      await waitModel();
      const transform = await page.locator('.field .player[data-role="shooter"]').getAttribute('transform');
      assert.match(transform, /^translate\(20 2\)$/);
    });

    await t.test('an undeclared role shows a diagnostic with its line', async () => {
      const needle = ':leadPlayer cornerP';
      const at = (await textOf()).indexOf(needle) + ':leadPlayer '.length;
      await page.evaluate((i) => {
        const { view } = window.setplayEditor.text;
        view.focus();
        view.dispatch({ selection: { anchor: i, head: i + 'cornerP'.length } });
      }, at);
      await page.keyboard.type('ghost');
      await waitModel();
      const text = await textOf();
      const line = text.slice(0, text.indexOf(':leadPlayer ghost')).split('\n').length;
      const item = page.locator('.diagnostics .diag', { hasText: 'ghost' }).first();
      await item.waitFor({ timeout: 10000 });
      assert.match(await item.locator('.loc').textContent(), new RegExp(`^${line}:`));
      await item.click();
      await page.waitForTimeout(200);
      await shot('03-diagnostic');
      // Undo the typing ("20" and "ghost" are one or two undo steps, by their timing).
      for (let i = 0; i < 3 && (await textOf()) !== fixture; i++) await page.locator('#btn-undo').click();
      assert.equal(await textOf(), fixture);
      await waitModel();
      await noErrorsShown('.diagnostics .diag.error:not(.target)', 'undone: no error left');
    });

    await t.test('the preview streams frames and shows the outcome', async () => {
      await page.locator('button', { hasText: 'Run preview' }).click();
      await page.waitForFunction(() => Number(document.querySelector('.frames-count')?.textContent || 0) > 0, null, { timeout: 20000 });
      await page.locator('.badge.outcome').waitFor({ timeout: 30000 });
      const outcome = await page.locator('.badge.outcome').getAttribute('data-outcome');
      assert.ok(['finished', 'aborted', 'timeout'].includes(outcome), outcome);
      await page.waitForTimeout(600);
      await shot('04-preview');
      // Pause, rewind by the timeline, jump to the next event, step one cycle.
      // Pause if it still plays: since the outcome shows from its cycle on, the playback may
      // reach its end between a look at the button and a click on it.
      await page.locator('.player-controls button[aria-label="Pause"]').click({ timeout: 1000 }).catch(() => {});
      await page.locator('.player-controls input[type=range]').fill('0');
      const cycleAt = async () => Number((await page.locator('.cycle').textContent()).match(/cycle (\d+)/)[1]);
      assert.equal(await cycleAt(), 0);
      await page.locator('button', { hasText: 'Next event' }).click();
      const atEvent = await cycleAt();
      assert.ok(atEvent > 0, 'the next event is later than cycle 0');
      await page.locator('button', { hasText: '+1 cycle' }).click();
      assert.equal(await cycleAt(), atEvent + 1);
      await page.locator('select[aria-label="Playback speed"]').selectOption('4');
      const download = page.waitForEvent('download');
      await page.locator('button', { hasText: 'Export JSONL' }).click();
      const file = await (await download).path();
      const lines = readFileSync(file, 'utf8').trim().split('\n').map((l) => JSON.parse(l));
      assert.equal(lines[0].type, 'header');
      assert.equal(lines[lines.length - 1].type, 'summary');
      assert.ok(lines.filter((l) => l.type === 'frame').length > 0);
      await page.locator('button', { hasText: 'Edit view' }).click();
    });

    await t.test('an opponent in the scenario runs in the preview', async () => {
      await page.locator('button', { hasText: '+ Opponent' }).click();
      await page.locator('.field .player.opp.scenario').waitFor();
      await page.locator('button', { hasText: 'Run preview' }).click();
      await page.locator('.badge.outcome').waitFor({ timeout: 30000 });
      assert.notEqual(await page.locator('.badge.outcome').getAttribute('data-outcome'), 'error');
      assert.ok(await page.locator('.field .player.opp.frame').count() >= 1, 'the opponent is drawn in the frames');
      await page.locator('button', { hasText: 'Edit view' }).click();
      await page.locator('button', { hasText: 'Reset scenario' }).click();
    });

    await t.test('save writes the file on disk', async () => {
      await page.locator('.graph .node[data-step="2"]').click();
      await page.locator('.field .player[data-role="shooter"]').focus();
      await page.keyboard.press('ArrowUp');
      await page.waitForFunction(() => { const s = window.setplayEditor.store.getState(); return s.text !== s.file.savedText; });
      await page.keyboard.press('Control+s');
      await page.waitForFunction(() => document.querySelector('#file-state').textContent === 'saved', null, { timeout: 20000 });
      const onDisk = readFileSync(file, 'utf8');
      assert.equal(onDisk, await textOf());
      assert.notEqual(onDisk, fixture);
    });

    await t.test('a stale save is reported as a conflict and loses nothing', async () => {
      // An unsaved change in the page, and a change on disk behind its back.
      await page.locator('.field .player[data-role="shooter"]').focus();
      await page.keyboard.press('ArrowUp');
      await page.waitForFunction(() => { const s = window.setplayEditor.store.getState(); return s.text !== s.file.savedText; });
      const mine = await textOf();
      const theirs = fixture.replace('simpleCorner', 'otherCorner');
      writeFileSync(file, theirs);
      await page.locator('#btn-save').click();
      await page.locator('#conflict').waitFor({ state: 'visible', timeout: 10000 });
      assert.equal(readFileSync(file, 'utf8'), theirs, 'the disk version is untouched');
      assert.equal(await textOf(), mine, 'my text is kept');
      await shot('05-conflict');
      await page.locator('#conflict button', { hasText: 'Overwrite' }).click();
      await page.waitForFunction(() => document.querySelector('#file-state').textContent === 'saved', null, { timeout: 20000 });
      assert.equal(readFileSync(file, 'utf8'), mine);
    });

    await t.test('an unmodified open file reloads when it changes on disk', async () => {
      const changed = fixture.replace(':waitTime 15', ':waitTime 16');
      writeFileSync(file, changed);
      await page.waitForFunction((c) => window.setplayEditor.store.getState().text === c, changed, { timeout: 5000 });
      await waitModel();
      await page.waitForFunction(() => document.querySelectorAll('.field .player').length === 3 && document.querySelector('.inspector .card'), null, { timeout: 5000 });
    });

    // Issue 8, part 3: another program (the terminal editor) saves the way the server's
    // store does, a temporary file renamed over the old one; a clean page shows it, its
    // text, field and step list, within a second.
    await t.test('a clean page follows a file saved atomically by another program within 1 s', async () => {
      await page.locator('.graph .node[data-step="0"]').click();
      for (const [round, x] of [[1, 44], [2, 45.5]]) {
        const current = readFileSync(file, 'utf8');
        const moved = current.replace(/\(at cornerP \(pt :x [-0-9.]+ :y 34\)\)/, `(at cornerP (pt :x ${x} :y 34))`);
        assert.notEqual(moved, current, `round ${round}: the fixture has the point to move`);
        const temp = join(library, `.thesis_corner.setplay.tmp-${round}`);
        writeFileSync(temp, moved);
        const start = Date.now();
        renameSync(temp, file);
        await page.waitForFunction((c) => window.setplayEditor.store.getState().text === c, moved, { timeout: 1000 });
        await page.waitForFunction((c) => document.querySelector('#text .cm-content').innerText.includes(c), `(pt :x ${x} :y 34)`, { timeout: 1000 });
        const elapsed = Date.now() - start;
        assert.ok(elapsed <= 1000, `round ${round}: shown after ${elapsed} ms`);
        await waitModel();
        const drawn = await page.evaluate(() => window.setplayEditor.store.getState().model.setplays[0].steps[0].participants[0].at.point.x);
        assert.equal(drawn, x);
        assert.equal(await page.evaluate(() => window.setplayEditor.store.getState().undoDepth), 0, 'a reload is no edit to undo');
      }
    });

    await t.test('the help overlay lists the shortcuts', async () => {
      await page.locator('body').click({ position: { x: 5, y: 890 } });
      await page.keyboard.press('?');
      await page.locator('.help-dialog').waitFor({ state: 'visible' });
      assert.ok(await page.locator('.help-dialog kbd', { hasText: 'Ctrl+Z' }).count() >= 1);
      await shot('06-help');
      await page.keyboard.press('Escape');
    });

    await t.test('dragging a rectangle corner rewrites only that region', async () => {
      await page.locator('.files button.file[data-name="regions_demo"]').click();
      await page.waitForFunction((f) => window.setplayEditor.store.getState().text === f, regionsFixture);
      await waitModel();
      await page.locator('.graph .node[data-step="0"]').click();
      await page.locator('.field .region').first().waitFor();
      assert.ok(await page.locator('.field .region').count() >= 2, 'the rec and the arc are drawn');
      // Select the runner: a participant standing in a region shows the region's handles.
      await page.locator('.field .player[data-role="runner"]').click();
      const handle = page.locator('.field .handle[aria-label="rec point 2"]');
      await handle.waitFor();
      const box = await handle.boundingBox();
      const from = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      for (let i = 1; i <= 5; i++) await page.mouse.move(from.x + i * 8, from.y + i * 6);
      await page.mouse.up();
      await page.waitForFunction((f) => window.setplayEditor.store.getState().text !== f, regionsFixture);
      await waitModel();
      const after = await textOf();
      const rec = '(rec :points (list (pt :x 20 :y -10) (pt :x 30 :y 0) ))';
      onlyOneSpanChanged(regionsFixture, after, regionsFixture.indexOf(rec), rec.length);
      assert.match(after, /\(rec :points \(list \(pt :x 20 :y -10\) \(pt :x 3\d(\.\d+)? :y \d+(\.\d+)?\)/);
      await page.keyboard.press('r');
      await page.waitForTimeout(200);
      await shot('07-regions');
      await page.keyboard.press('r');
    });

    await t.test('an inspector edit rewrites only its step', async () => {
      const before = await textOf();
      const wait = page.locator('.inspector input[aria-label="waitTime"]');
      await wait.fill('12');
      await wait.press('Enter');
      await page.waitForFunction(() => window.setplayEditor.store.getState().text.includes(':waitTime 12'));
      await waitModel();
      const after = await textOf();
      const start = before.indexOf('(step :id 0');
      const end = before.indexOf('    (step :id 1');
      assert.equal(after.slice(0, start), before.slice(0, start));
      assert.equal(after.slice(after.indexOf('    (step :id 1')), before.slice(end));
      await page.locator('#btn-undo').click();
      await page.waitForFunction((b) => window.setplayEditor.store.getState().text === b, before);
    });

    await t.test('the msl profile redraws the field', async () => {
      await page.locator('#profile').selectOption('msl');
      await page.waitForFunction(() => document.querySelector('.convention').textContent.startsWith('msl'));
      await shot('08-msl');
      await page.locator('#profile').selectOption('rcss2d');
    });

    await t.test('library: new, duplicate and delete', async () => {
      // The name comes from an in-page dialog, checked as it is typed.
      const answer = async (name) => {
        const dialog = page.locator('dialog.name-dialog');
        await dialog.waitFor();
        await dialog.locator('input').fill('thesis_corner');
        assert.match(await dialog.locator('.dialog-problem').textContent(), /already exists/);
        assert.ok(await dialog.locator('button[type=submit]').isDisabled());
        await dialog.locator('input').fill(name);
        await dialog.locator('button[type=submit]').click();
        await dialog.waitFor({ state: 'detached' });
      };
      const acceptConfirm = (d) => d.accept();  // "Discard the unsaved changes of …?"
      page.on('dialog', acceptConfirm);
      await page.locator('button', { hasText: '+ New' }).click();
      await answer('fresh_play');
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.name === 'fresh_play');
      await waitModel();
      assert.ok(!existsSync(join(library, 'fresh_play.setplay')), 'nothing is written before Save');
      await noErrorsShown('.diagnostics .diag.error', 'a new setplay is valid');
      await page.keyboard.press('Control+s');
      await page.waitForFunction(() => document.querySelector('#file-state').textContent === 'saved', null, { timeout: 10000 });
      assert.equal(readFileSync(join(library, 'fresh_play.setplay'), 'utf8'), await textOf());
      await page.locator('button', { hasText: 'Duplicate' }).click();
      await answer('fresh_copy');
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.name === 'fresh_copy');
      assert.equal(readFileSync(join(library, 'fresh_copy.setplay'), 'utf8'), readFileSync(join(library, 'fresh_play.setplay'), 'utf8'));
      await page.locator('.files li', { hasText: 'fresh_copy' }).locator('button[aria-label="Delete fresh_copy"]').click();
      // Asked in the page, not with the browser's confirm().
      await page.locator('dialog.confirm-dialog', { hasText: 'cannot be undone' }).locator('button[type=submit]').click();
      await page.waitForFunction(() => !window.setplayEditor.store.getState().library.files.some((f) => f.name === 'fresh_copy'));
      assert.ok(!existsSync(join(library, 'fresh_copy.setplay')));
      page.off('dialog', acceptConfirm);
    });

    await t.test('the FC Portugal library: findings, library badges and the export', async () => {
      await page.locator('.files button.file[data-name="thesis_corner"]').click();
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.name === 'thesis_corner');
      await waitModel();
      // The fixture's comments are the target's only finding, which the export rewrites.
      await page.locator('.diagnostics .diag-group', { hasText: 'FC Portugal' }).waitFor({ timeout: 10000 });
      const comment = page.locator('.diagnostics .diag.target[data-code="W305"]');
      assert.equal(await comment.count(), 1);
      assert.equal(await comment.locator('.tag').textContent(), 'export rewrites');
      assert.match(await page.locator('.diag-summary').textContent(), /FC Portugal library[^:]*: 0 refused, 1 rewritten by the export/);
      assert.equal(await page.locator('.files button.file[data-name="thesis_corner"] .badge').getAttribute('data-exports'), 'true');
      assert.equal(await page.locator('.files button.file[data-name="step0_role"] .badge').getAttribute('data-exports'), 'false');
      const download = page.waitForEvent('download');
      await page.locator('#btn-export').click();
      const saved = await download;
      assert.equal(saved.suggestedFilename(), 'thesis_corner.fcportugal.setplay');
      const exported = readFileSync(await saved.path(), 'utf8');
      assert.ok(!exported.includes(';'), 'no comments');
      assert.match(exported, /^\(setplay :name simpleCorner :id 0 :invertible false /);
      await shot('10-target-findings');

      // A play the library cannot run: the export refuses and says where and why.
      await page.locator('.files button.file[data-name="step0_role"]').click();
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.name === 'step0_role');
      await waitModel();
      const refusal = page.locator('.diagnostics .diag.target[data-code="W306"]');
      await refusal.waitFor({ timeout: 10000 });
      assert.equal(await refusal.locator('.tag').textContent(), 'export refuses');
      await page.locator('#btn-export').click();
      await page.waitForFunction(() => document.querySelector('#toast').textContent.startsWith('Not exported'));
      assert.match(await page.locator('#toast').textContent(), /^Not exported: \d+:\d+ role `cornerP` in step 0's condition/);

      // Checking for this editor only hides the target's findings.
      await page.locator('#target').selectOption('none');
      await waitModel();
      await page.waitForFunction(() => !document.querySelector('.diagnostics .diag-group'));
      assert.equal(await page.locator('.diagnostics .diag.target').count(), 0);
      await page.locator('#target').selectOption('fcportugal');
      await waitModel();
    });

    await t.test('the pitch comes from the play: scenario, then the user, then the coordinates', async () => {
      const fieldOf = async () => [await page.locator('#profile').inputValue(), await page.locator('#profile-source').textContent()];
      const open = async (name) => {
        await page.locator(`.files button.file[data-name="${name}"]`).click();
        await page.waitForFunction((n) => window.setplayEditor.store.getState().file.name === n, name);
        await waitModel();
      };
      await open('mid_size_kick_off');
      assert.deepEqual(await fieldOf(), ['msl', 'from the coordinates']);
      await page.waitForFunction(() => document.querySelector('.convention').textContent.startsWith('msl'));
      // On the 18 x 12 m pitch the robots stand apart; on the 2D pitch they would clump.
      const spread = async () => {
        // The players' bodies: a name may stand beside its player when others crowd it.
        const xs = await page.locator('.field .player circle.body').evaluateAll((els) => els.map((e) => e.getBoundingClientRect().x));
        return Math.max(...xs) - Math.min(...xs);
      };
      const onMsl = await spread();
      await page.locator('#profile').selectOption('rcss2d');
      assert.deepEqual(await fieldOf(), ['rcss2d', 'your choice']);
      await page.waitForFunction(() => document.querySelector('.convention').textContent.startsWith('rcss2d'));
      const on2d = await spread();
      assert.ok(onMsl > 3 * on2d, `players spread out on msl (${onMsl} px) and clump on rcss2d (${on2d} px)`);
      await open('thesis_corner');
      await open('mid_size_kick_off');
      assert.deepEqual(await fieldOf(), ['rcss2d', 'your choice'], 'the choice is remembered for that file');
      await open('cambada_corner_kick');
      assert.deepEqual(await fieldOf(), ['msl', 'from the scenario']);
      await open('thesis_corner');
    });

    await t.test('a library scenario runs in the preview', async () => {
      await page.locator('.files button.file[data-name="cambada_corner_kick"]').click();
      // Opened (the model of the file before would pass waitModel at once).
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.name === 'cambada_corner_kick');
      await waitModel();
      const select = page.locator('select[aria-label="Preview scenario"]');
      assert.ok(await select.isVisible(), 'the library lists the file\'s scenario, so the menu shows it');
      await select.selectOption('cambada_corner_kick');
      await page.locator('button', { hasText: 'Run preview' }).click();
      await page.locator('.badge.outcome').waitFor({ timeout: 30000 });
      assert.notEqual(await page.locator('.badge.outcome').getAttribute('data-outcome'), 'error');
      await page.waitForTimeout(800);
      await shot('09-library-scenario');
    });

    assert.deepEqual(errors, [], 'no uncaught page errors');
  } finally {
    await browser.close();
    await server.stop();
    rmSync(library, { recursive: true, force: true });
  }
});
