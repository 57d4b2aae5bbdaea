// One undo history over the setplay text and the preview scenario (issue 8): the ball,
// an opponent and a player dragged with real mouse events (a move every 16 ms), an
// opponent added, then Undo four times (buttons, Ctrl+Z on the field and in the text) and
// Redo four times (Ctrl+Shift+Z, Ctrl+Y, the button): after each, both texts are what
// they were at that point, byte for byte, and the field, the header and the preview's
// request follow. Then a new edit after an undo drops the redo branch, and an undo
// pressed right after two quick "+ Opponent" clicks removes the second.
// Usage: node programs/web/tests/browser/undo.mjs --setplay build/bin/setplay [--web build/share/setplay/web]
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, launchBrowser, centerOf, testPaths } from './harness.mjs';

const { webDir, repo, setplayBin, webRoot, ready } = testPaths(fileURLToPath(import.meta.url));
const fixture = readFileSync(join(webDir, 'tests', 'fixtures', 'drag_demo.setplay'), 'utf8');

test('undo and redo go through setplay and scenario edits in the order they were made', { timeout: 240000 }, async (t) => {
  assert.equal(ready, null, ready);  // a missing binary or bundle is a failed build
  const library = mkdtempSync(join(tmpdir(), 'setplay-undo-'));
  const file = join(library, 'drag_demo.setplay');
  writeFileSync(file, fixture);
  const server = await startServer(library);
  const browser = await launchBrowser();
  const page = browser.context.pages()[0] || await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('dialog', (d) => d.accept());
  const state = (fn, a) => page.evaluate(fn, a);
  const history = () => state(() => { const s = window.setplayEditor.store.getState(); return { done: s.undoDepth, undone: s.redoDepth }; });
  // Both documents as the store holds them, and what the field draws of the scenario.
  const snapshot = () => state(() => {
    const st = window.setplayEditor.store.getState();
    return { text: st.text, scenario: st.scenario.text };
  });
  const drawn = () => state(() => ({
    opponents: [...document.querySelectorAll('.field .player.opp.scenario')].map((g) => g.getAttribute('aria-label')),
    ball: document.querySelector('.field .ball')?.getAttribute('aria-label') || null,
    ballPlaced: !document.querySelector('.field .ball')?.classList.contains('default'),
    fileState: document.getElementById('file-state').textContent,
    undoDisabled: document.getElementById('btn-undo').disabled,
    redoDisabled: document.getElementById('btn-redo').disabled,
  }));
  // A position as the field's labels write it (dom.js fmt).
  const fmt = (n) => (Number.isInteger(n) ? String(n) : String(Math.round(n * 100) / 100));
  const labelOf = (p) => `${fmt(p.x)}, ${fmt(p.y)}`;
  // Settled: no edit waits for the engine, the model is the text's parse, and nothing
  // changes for a while (the last move of a drag may still be on its way at release).
  async function settle() {
    for (;;) {
      await page.waitForFunction(() => {
        const e = window.setplayEditor;
        const s = e?.store.getState();
        return s && s.model && s.modelVersion === s.version && !s.parsePending && !e.pendingEdits();
      }, null, { timeout: 20000 });
      const before = await snapshot();
      await page.waitForTimeout(150);
      const after = await snapshot();
      if (before.text === after.text && before.scenario === after.scenario && !(await state(() => window.setplayEditor.pendingEdits()))) return after;
    }
  }
  // A drag as a hand makes it: press, 20 moves one every 16 ms, release.
  async function drag(selector, by) {
    const from = await centerOf(page, selector);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    const start = Date.now();
    for (let i = 1; i <= 20; i++) {
      const due = start + i * 16;
      if (due > Date.now()) await page.waitForTimeout(due - Date.now());
      await page.mouse.move(from.x + (by[0] * i) / 20, from.y + (by[1] * i) / 20);
    }
    await page.mouse.up();
  }
  const scenarioOf = () => state(() => window.setplayEditor.store.getState().scenario);
  // The engine's own answer for a command on a scenario text (what the page must hold).
  const engine = async (scenario, command) => {
    const res = await fetch(server.origin + 'api/scenario/edit', { method: 'POST', headers: { ...server.auth, 'Content-Type': 'application/json' }, body: JSON.stringify({ scenario, command, profile: 'rcss2d' }) });
    assert.equal(res.status, 200);
    return res.json();
  };
  const fresh = async () => {
    await page.goto('about:blank');
    await page.goto(server.url + '#file=drag_demo');
    await settle();
    assert.deepEqual(await snapshot(), { text: fixture, scenario: null });
  };

  try {
    await t.test('ball, opponent, player, new opponent: undone four times in reverse, redone four times', async () => {
      await fresh();
      // An opponent to drag; its adding is the step before the four.
      await page.locator('button', { hasText: '+ Opponent' }).click();
      await page.locator('.field .player.opp.scenario').waitFor();
      const states = [await settle()];
      const firstView = await scenarioOf();
      assert.ok(states[0].scenario, 'the added opponent is in the scenario text');

      await drag('.field .ball circle', [-60, -50]);
      states.push(await settle());
      await drag('.field .player.opp.scenario circle.body', [-50, 60]);
      states.push(await settle());
      await drag('.field .player[data-role="taker"] circle.body', [-70, 45]);
      states.push(await settle());
      await page.locator('button', { hasText: '+ Opponent' }).click();
      await page.locator('.field .player.opp.scenario').nth(1).waitFor();
      states.push(await settle());
      const lastView = await scenarioOf();

      // Each edit changed the document it names and only that one.
      const changed = (a, b) => [a.text !== b.text, a.scenario !== b.scenario];
      assert.deepEqual(changed(states[0], states[1]), [false, true], 'the ball: the scenario only');
      assert.deepEqual(changed(states[1], states[2]), [false, true], 'the opponent: the scenario only');
      assert.deepEqual(changed(states[2], states[3]), [true, false], 'the player: the setplay only');
      assert.deepEqual(changed(states[3], states[4]), [false, true], 'the new opponent: the scenario only');
      assert.deepEqual(await history(), { done: 5, undone: 0 }, 'each drag is one undo step');
      assert.equal(JSON.parse(states[4].scenario).opponents.length, 2);

      // Undo by the button, Ctrl+Z on the field, the button, Ctrl+Z in the text pane.
      const undos = [
        () => page.locator('#btn-undo').click(),
        async () => { await page.locator('svg.field').focus(); await page.keyboard.press('Control+z'); },
        () => page.locator('#btn-undo').click(),
        async () => { await page.locator('.cm-content').click(); await page.keyboard.press('Control+z'); },
      ];
      for (let i = 0; i < 4; i++) {
        await undos[i]();
        const now = await settle();
        const expected = states[3 - i];
        assert.equal(now.text, expected.text, `undo ${i + 1}: the setplay text byte for byte`);
        assert.equal(now.scenario, expected.scenario, `undo ${i + 1}: the scenario text byte for byte`);
        assert.deepEqual(await history(), { done: 4 - i, undone: i + 1 });
        // The field draws the scenario the text holds (the engine's reading of it).
        const sc = await scenarioOf();
        const view = await drawn();
        assert.equal(view.opponents.length, JSON.parse(now.scenario).opponents.length, `undo ${i + 1}: the opponents drawn`);
        sc.opponents.forEach((o, k) => assert.equal(view.opponents[k], `opponent ${k + 1} at ${labelOf(o)} (scenario)`));
        if (sc.ball) assert.equal(view.ball, `ball at ${labelOf(sc.ball)} (scenario)`);
        assert.equal(view.ballPlaced, !!sc.ball, `undo ${i + 1}: the ball drawn placed or at its default place`);
        assert.equal(view.fileState, now.text === fixture ? 'saved' : 'modified', `undo ${i + 1}: the header`);
        // The text pane shows the undone setplay text.
        assert.equal(await state(() => window.setplayEditor.text.view.state.doc.toString()), now.text);
      }
      assert.equal(JSON.parse((await snapshot()).scenario).ball, undefined, 'the ball is not placed any more');
      assert.deepEqual(await scenarioOf(), firstView, 'the engine\'s reading of the first state');

      // The preview runs the undone scenario.
      const previewRequest = page.waitForRequest((r) => r.url().endsWith('/api/preview') && r.method() === 'POST');
      await page.locator('button', { hasText: 'Run preview' }).click();
      const body = JSON.parse((await previewRequest).postData());
      assert.equal(body.editorScenario, states[0].scenario, 'the preview gets the undone scenario text');
      await page.locator('.badge.outcome').waitFor({ timeout: 30000 });
      await page.locator('button', { hasText: 'Edit view' }).click();

      // Redo by Ctrl+Shift+Z, Ctrl+Y (on the field), then the button twice.
      const redos = [
        async () => { await page.locator('svg.field').focus(); await page.keyboard.press('Control+Shift+z'); },
        async () => { await page.locator('svg.field').focus(); await page.keyboard.press('Control+y'); },
        () => page.locator('#btn-redo').click(),
        () => page.locator('#btn-redo').click(),
      ];
      for (let i = 0; i < 4; i++) {
        await redos[i]();
        const now = await settle();
        assert.deepEqual(now, states[i + 1], `redo ${i + 1}: both texts byte for byte`);
      }
      assert.deepEqual(await scenarioOf(), lastView, 'the field holds the last scenario again');
      assert.ok((await drawn()).redoDisabled, 'nothing left to redo');

      // Saving after an undo writes the undone text: back to before the player's move.
      await page.locator('#btn-undo').click();
      await page.locator('#btn-undo').click();
      assert.deepEqual(await settle(), states[2]);
      await page.locator('#btn-redo').click();
      assert.deepEqual(await settle(), states[3]);
      await page.locator('#btn-save').click();
      await page.waitForFunction(() => document.getElementById('file-state').textContent === 'saved');
      assert.equal(readFileSync(file, 'utf8'), states[3].text, 'the disk has the text of that point');
      // Undo of the player's move after the save: the header says so, and saving writes it.
      await page.locator('#btn-undo').click();
      assert.deepEqual(await settle(), states[2]);
      assert.equal((await drawn()).fileState, 'modified');
      await page.keyboard.press('Control+s');
      await page.waitForFunction(() => document.getElementById('file-state').textContent === 'saved');
      assert.equal(readFileSync(file, 'utf8'), fixture, 'the undone text on disk');
      writeFileSync(file, fixture);
    });

    await t.test('a new edit after undoing a scenario edit drops the redo branch', async () => {
      await fresh();
      await page.locator('button', { hasText: '+ Opponent' }).click();
      await page.locator('.field .player.opp.scenario').waitFor();
      const added = await settle();
      await drag('.field .player.opp.scenario circle.body', [40, -40]);
      const moved = await settle();
      assert.notEqual(moved.scenario, added.scenario);
      await page.locator('#btn-undo').click();
      assert.deepEqual(await settle(), added, 'the opponent back where it was added');
      assert.deepEqual(await history(), { done: 1, undone: 1 });
      await drag('.field .ball circle', [50, 40]);
      const ball = await settle();
      assert.notEqual(ball.scenario, added.scenario);
      assert.deepEqual(await history(), { done: 2, undone: 0 }, 'the undone drag is gone');
      assert.ok((await drawn()).redoDisabled);
      await page.locator('svg.field').focus();
      await page.keyboard.press('Control+y');
      assert.deepEqual(await settle(), ball, 'redo changes nothing');
      // The opponent stayed where it was added: the new ball text is the engine's answer
      // for the added opponent's text.
      const sc = await scenarioOf();
      const expected = await engine(added.scenario, { type: 'moveBall', x: sc.ball.x, y: sc.ball.y });
      assert.equal(ball.scenario, expected.text, 'the ball moved on the undone text');
      await page.keyboard.press('Control+z');
      assert.deepEqual(await settle(), added);
      await page.keyboard.press('Control+z');
      assert.deepEqual(await settle(), { text: fixture, scenario: null });
      assert.equal((await drawn()).opponents.length, 0);
      assert.ok((await drawn()).undoDisabled);
    });

    await t.test('two quick + Opponent clicks add two; an undo right after removes the second', async () => {
      await fresh();
      const add = page.locator('button', { hasText: '+ Opponent' });
      await add.click();
      await add.click();
      await page.locator('#btn-undo').click();
      const after = await settle();
      const sc = await scenarioOf();
      assert.equal(sc.opponents.length, 1, 'one opponent left: ' + JSON.stringify(sc.opponents));
      const first = await engine(null, { type: 'addOpponent', x: sc.opponents[0].x, y: sc.opponents[0].y });
      assert.equal(after.scenario, first.text, 'the text after the first click, byte for byte');
      assert.deepEqual(await history(), { done: 1, undone: 1 });
      await page.locator('#btn-redo').click();
      await settle();
      assert.equal((await scenarioOf()).opponents.length, 2);
      // Delete on a selected opponent removes it, one undo step.
      await page.locator('.field .player.opp.scenario').nth(1).focus();
      const two = await settle();
      await page.keyboard.press('Delete');
      await page.waitForFunction(() => window.setplayEditor.store.getState().scenario.opponents.length === 1);
      assert.deepEqual(await settle(), after, 'removing the second gives the text of one, byte for byte');
      await page.locator('#btn-undo').click();
      assert.deepEqual(await settle(), two);
      // Reset scenario is one undo step too.
      await page.locator('button', { hasText: 'Reset scenario' }).click();
      assert.equal((await settle()).scenario, null);
      await page.locator('#btn-undo').click();
      assert.deepEqual(await settle(), two);
    });

    assert.deepEqual(errors, [], 'no uncaught page errors');
  } finally {
    await browser.close();
    await server.stop();
    rmSync(library, { recursive: true, force: true });
  }
});
