// Authoring speed (issue 11, item 6): a two-step pass-then-shoot built from the New
// dialog with arrows drawn on the field and steps connected in the step graph, counted
// user action by user action (the target is at most 12; it took 34 before), then
// previewed to `finished`. Real mouse events, a move every 16 ms.
// Usage: node programs/web/tests/browser/authoring.mjs --setplay build/bin/setplay [--web build/share/setplay/web]
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, launchBrowser, centerOf, testPaths } from './harness.mjs';

const { webDir, repo, setplayBin, webRoot, ready } = testPaths(fileURLToPath(import.meta.url));
const fixture = readFileSync(join(webDir, 'tests', 'fixtures', 'thesis_corner.setplay'), 'utf8');

const MAX_ACTIONS = 12;

test('a pass-then-shoot in at most 12 actions, by drawing', { timeout: 180000 }, async (t) => {
  assert.equal(ready, null, ready);  // a missing binary or bundle is a failed build
  const library = mkdtempSync(join(tmpdir(), 'setplay-authoring-'));
  writeFileSync(join(library, 'thesis_corner.setplay'), fixture);
  const server = await startServer(library);
  const browser = await launchBrowser();
  const page = browser.context.pages()[0] || await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  const state = (fn, arg) => page.evaluate(fn, arg);
  const model = () => state(() => window.setplayEditor.store.getState().model);
  const textOf = () => state(() => window.setplayEditor.store.getState().text);
  const undoDepth = () => state(() => window.setplayEditor.store.getState().undoDepth);
  const waitModel = () => page.waitForFunction(() => {
    const s = window.setplayEditor?.store.getState();
    return s && s.model && s.modelVersion === s.version && !s.parsePending;
  }, null, { timeout: 20000 });
  const center = (selector) => centerOf(page, selector);
  // A field point (metres) on the screen.
  const onScreen = (p) => state((q) => {
    const m = document.querySelector('svg.field').getScreenCTM();
    const s = new DOMPoint(q.x, q.y).matrixTransform(m);
    return { x: s.x, y: s.y };
  }, p);
  // A mouse drag as a hand makes it: press, a move every 16 ms, release. `during` runs
  // before the release, with the pointer at the end.
  const drag = async (from, to, { moves = 14, during } = {}) => {
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let i = 1; i <= moves; i++) {
      await page.mouse.move(from.x + ((to.x - from.x) * i) / moves, from.y + ((to.y - from.y) * i) / moves);
      await page.waitForTimeout(16);
    }
    if (during) await during();
    await page.mouse.up();
  };
  const actions = [];
  const act = async (what, fn) => { actions.push(what); await fn(); };

  try {
    await page.goto(server.url + '#file=thesis_corner');
    await waitModel();

    await t.test('built from the New dialog with arrows and a graph drag, then previewed', async () => {
      await act('click + New', () => page.locator('button', { hasText: '+ New' }).click());
      await act('type the name', () => page.locator('dialog.name-dialog input').fill('pass_shoot'));
      await act('click Create', () => page.locator('dialog.name-dialog button[type=submit]').click());
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.name === 'pass_shoot', null, { timeout: 10000 });
      await waitModel();

      // Step 1 follows the template's pass: the receiver leads it, once it has the ball.
      await act('click + Step', () => page.locator('#graph button', { hasText: '+ Step' }).click());
      await page.waitForFunction(() => window.setplayEditor.store.getState().model?.setplays[0].steps.length === 2);
      await waitModel();
      let m = await model();
      const [step0, step1] = m.setplays[0].steps;
      assert.equal(step1.leadPlayer.role, 'receiver', 'the lead of a new step is the ball owner');
      assert.equal(step1.condition.cond, 'bowner');
      assert.deepEqual(step1.participants.map((p) => [p.player.role, p.at.point.x, p.at.point.y]),
        step0.participants.map((p) => [p.player.role, p.at.point.x, p.at.point.y]), 'the positions of step 0');
      assert.equal(await state(() => window.setplayEditor.store.getState().selection.step), 1);

      await act('click + Finish', () => page.locator('#graph button', { hasText: '+ Finish' }).click());
      await page.waitForFunction(() => window.setplayEditor.store.getState().model?.setplays[0].steps[1].transitions.length === 1);
      await waitModel();
      await act('click the Arrow tool', () => page.locator('.field-toolbar button.arrow-tool').click());
      assert.equal(await page.locator('.field-toolbar button.arrow-tool').getAttribute('aria-pressed'), 'true');

      // The receiver's arrow into the opponent goal: a shot, in step 1's finish.
      const profile = await state(() => { const st = window.setplayEditor.store.getState(); return st.profiles.profiles.get(st.profileName); });
      let depth = await undoDepth();
      const goal = await onScreen({ x: profile.length / 2 + 0.5, y: 0 });
      const receiverAt = await center('.field .player[data-role="receiver"] circle.body');
      await act('draw receiver → goal', () => drag(receiverAt, goal, {
        during: async () => {
          assert.equal(await page.locator('.field .arrow-draft.arrow-shoot').count(), 1, 'the arrow is drawn while dragging');
          assert.match(await page.locator('.field .arrow-label').textContent(), /receiver shoots/);
        },
      }));
      await page.waitForFunction(() => /\(shoot\)/.test(window.setplayEditor.store.getState().text), null, { timeout: 10000 });
      await waitModel();
      assert.equal(await undoDepth(), depth + 1, 'one undoable edit');
      assert.equal(await page.locator('.field .arrow-draft').count(), 0, 'the preview arrow is gone');

      // Step 0's finish (the template's pass) dragged onto step 1: a nextStep to it.
      depth = await undoDepth();
      const pill = await center('.graph .pill[data-step="0"][data-transition="0"] rect');
      const to = await center('.graph .node[data-step="1"] rect');
      await act('drag step 0\'s finish onto step 1 in the graph', () => drag(pill, to, {
        during: async () => {
          assert.equal(await page.locator('.graph .connect-draft').count(), 1, 'a connecting arrow follows the pointer');
          assert.equal(await page.locator('.graph .node.drop-target').getAttribute('data-step'), '1');
        },
      }));
      await page.waitForFunction(() => window.setplayEditor.store.getState().model?.setplays[0].steps[0].transitions[0].kind === 'nextStep', null, { timeout: 10000 });
      await waitModel();
      assert.equal(await undoDepth(), depth + 1, 'one undoable edit');
      m = await model();
      const first = m.setplays[0].steps[0].transitions;
      assert.equal(first.length, 1);
      assert.deepEqual([first[0].kind, first[0].nextStep, first[0].directives[0].actions[0].action, first[0].directives[0].actions[0].players[0].role],
        ['nextStep', 1, 'bto', 'receiver'], 'the pass now leads to step 1');
      const shot = m.setplays[0].steps[1].transitions[0];
      assert.deepEqual([shot.kind, shot.directives[0].players[0].role, shot.directives[0].actions[0].action], ['finish', 'receiver', 'shoot']);
      const problems = await state(() => window.setplayEditor.store.getState().diagnostics.filter((d) => d.severity === 'error'));
      assert.deepEqual(problems, [], 'no errors in the built play');

      await act('click Run preview', () => page.locator('button', { hasText: 'Run preview' }).click());
      await page.locator('.badge.outcome').waitFor({ timeout: 60000 });
      assert.equal(await page.locator('.badge.outcome').getAttribute('data-outcome'), 'finished', await textOf());

      console.log(`# pass-then-shoot in ${actions.length} actions: ${actions.join(', ')}`);
      assert.ok(actions.length <= MAX_ACTIONS, `${actions.length} actions: ${actions.join(', ')}`);
      assert.equal(actions.length, 9);
    });

    await t.test('a step dragged onto a step, a pass and a run drawn with Shift, undo, a drag into the void', async () => {
      await page.locator('button', { hasText: 'Edit view' }).click();
      // The Arrow tool off again: a plain drag moves a player, a Shift-drag draws.
      await page.locator('.field-toolbar button.arrow-tool').click();
      assert.equal(await page.locator('.field-toolbar button.arrow-tool').getAttribute('aria-pressed'), 'false');
      await page.locator('.graph .node[data-step="1"]').click();
      await page.locator('#graph button', { hasText: '+ Step' }).click();
      await page.waitForFunction(() => window.setplayEditor.store.getState().model?.setplays[0].steps.length === 3);
      await waitModel();
      let m = await model();
      assert.equal(m.setplays[0].steps[2].leadPlayer.role, 'receiver', 'no pass in step 1: its lead');
      assert.equal(m.setplays[0].steps[2].condition, undefined);
      // Step 1 → step 2: a nextStep after step 1's finish, selected.
      await drag(await center('.graph .node[data-step="1"] rect'), await center('.graph .node[data-step="2"] rect'));
      await page.waitForFunction(() => window.setplayEditor.store.getState().model?.setplays[0].steps[1].transitions.length === 2, null, { timeout: 10000 });
      await waitModel();
      m = await model();
      assert.deepEqual([m.setplays[0].steps[1].transitions[1].kind, m.setplays[0].steps[1].transitions[1].nextStep], ['nextStep', 2]);
      assert.deepEqual(await state(() => { const s = window.setplayEditor.store.getState().selection; return [s.step, s.transition]; }), [1, 1]);
      // The receiver (it has the ball in step 1) passes back to the kicker.
      const kicker = await center('.field .player[data-role="kicker"] circle.body');
      const receiver = await center('.field .player[data-role="receiver"] circle.body');
      await page.keyboard.down('Shift');
      await drag(receiver, kicker, { during: async () => assert.match(await page.locator('.field .arrow-label').textContent(), /receiver passes to kicker/) });
      await page.keyboard.up('Shift');
      await page.waitForFunction(() => window.setplayEditor.store.getState().model?.setplays[0].steps[1].transitions[1].directives.length === 1, null, { timeout: 10000 });
      await waitModel();
      m = await model();
      const back = m.setplays[0].steps[1].transitions[1].directives[0];
      assert.deepEqual([back.kind, back.players[0].role, back.actions[0].action, back.actions[0].players[0].role], ['do', 'receiver', 'bto', 'kicker']);
      // The kicker (no ball) runs to a point: a move, and the kicker itself stays put.
      const before = await textOf();
      const spot = await onScreen({ x: 20, y: -10 });
      await page.keyboard.down('Shift');
      await drag(kicker, spot, { during: async () => assert.match(await page.locator('.field .arrow-label').textContent(), /kicker moves to \(20, -10\)/) });
      await page.keyboard.up('Shift');
      await page.waitForFunction((t0) => window.setplayEditor.store.getState().text !== t0, before, { timeout: 10000 });
      await waitModel();
      m = await model();
      const run = m.setplays[0].steps[1].transitions[1].directives.find((d) => d.players[0].role === 'kicker');
      assert.deepEqual([run.actions[0].action, run.actions[0].region.point.x, run.actions[0].region.point.y], ['pos', 20, -10]);
      assert.deepEqual(m.setplays[0].steps[1].participants.find((p) => p.player.role === 'kicker').at.point.x, 0, 'the kicker did not move');
      await page.locator('#btn-undo').click();
      await page.waitForFunction((t0) => window.setplayEditor.store.getState().text === t0, before, { timeout: 10000 });
      // A drag from a step that ends on no step, and a plain click: nothing changes.
      await waitModel();
      const from = await center('.graph .node[data-step="2"] rect');
      await drag(from, { x: from.x + 30, y: from.y + 45 });
      await page.locator('.graph .node[data-step="0"]').click();
      await page.waitForTimeout(300);
      assert.equal(await textOf(), before);
      assert.equal(await state(() => window.setplayEditor.store.getState().selection.step), 0, 'a click still selects');
      // A step without transitions: the arrow says where it would go and adds nothing.
      await page.locator('.graph .node[data-step="2"]').click();
      await page.waitForTimeout(200);
      await page.keyboard.down('Shift');
      await drag(await center('.field .player[data-role="receiver"] circle.body'), await center('.field .player[data-role="kicker"] circle.body'));
      await page.keyboard.up('Shift');
      await page.waitForTimeout(300);
      assert.match(await page.locator('.field-toolbar .arrow-hint').textContent(), /Select a transition/);
      assert.equal(await textOf(), before);
    });

    await t.test('every action and condition kind of the inspector menus makes a node core fills in', async () => {
      // The menu's new nodes come from core's rows (GET /api/profiles): each one is sent
      // to the server's edit engine, which decodes it as strictly as a file.
      await page.locator('.graph .pill[data-step="0"][data-transition="0"]').click();
      const menu = page.locator('.inspector select[aria-label="action"]').first();
      await menu.waitFor({ timeout: 5000 });
      await waitModel();
      const before = await textOf();
      const depth = await undoDepth();
      const names = await menu.locator('option').evaluateAll((options) => options.map((o) => o.value));
      const profile = await state(() => window.setplayEditor.store.getState().profiles.actions.map((a) => a.name));
      assert.deepEqual(names, profile, 'the menu lists core\'s actions');
      let edits = 0;
      for (const name of names) {
        const current = await page.locator('.inspector select[aria-label="action"]').first().inputValue();
        if (current === name) continue;
        const text = await textOf();
        await page.locator('.inspector select[aria-label="action"]').first().selectOption(name);
        await page.waitForFunction((t0) => window.setplayEditor.store.getState().text !== t0, text, { timeout: 10000 });
        await waitModel();
        edits++;
        const message = await state(() => window.setplayEditor.store.getState().ui.message);
        assert.ok(!/failed/i.test(message || ''), `${name}: ${message}`);
        const m = await model();
        assert.equal(m.setplays[0].steps[0].transitions[0].directives[0].actions[0].action, name);
      }
      // "+ action": a new action ends the directive, made by core too.
      let text = await textOf();
      await page.locator('.inspector select[aria-label="add action"]').first().selectOption('hold');
      await page.waitForFunction((t0) => window.setplayEditor.store.getState().text !== t0, text, { timeout: 10000 });
      await waitModel();
      edits++;
      let m = await model();
      assert.deepEqual(m.setplays[0].steps[0].transitions[0].directives[0].actions.map((a) => a.action), [names[names.length - 1], 'hold']);
      // The step's condition menu (the first the inspector shows): every kind, each a node
      // the engine made.
      const conditionMenu = () => page.locator('.inspector select[aria-label="condition"]').first();
      const conditionNames = await state(() => window.setplayEditor.store.getState().profiles.conditions.map((c) => c.name));
      for (const name of conditionNames) {
        if ((await conditionMenu().inputValue()) === name) continue;
        text = await textOf();
        await conditionMenu().selectOption(name);
        await page.waitForFunction((t0) => window.setplayEditor.store.getState().text !== t0, text, { timeout: 10000 })
          .catch(async (e) => assert.fail(`${name}: ${await state(() => window.setplayEditor.store.getState().ui.message)} (${e.message})`));
        await waitModel();
        edits++;
        m = await model();
        assert.equal(m.setplays[0].steps[0].condition.cond, name);
      }
      assert.equal(await undoDepth(), depth + edits, 'one undoable edit each');
      for (let i = 0; i < edits; i++) await page.locator('#btn-undo').click();
      await page.waitForFunction((t0) => window.setplayEditor.store.getState().text === t0, before, { timeout: 10000 });
    });

    assert.deepEqual(errors, [], 'no page errors');
  } finally {
    await browser.close();
    await server.stop();
    rmSync(library, { recursive: true, force: true });
  }
});
