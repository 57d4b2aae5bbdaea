// The Evaluate panel (issue 9): run an evaluation with a live progress bar, cancel one,
// see the success rate, the outcome chart, the funnel and the heat map, and click a
// failure cause to watch that trial in the preview player. Real mouse clicks. Usage:
//   node programs/web/tests/browser/eval.mjs --setplay build/bin/setplay [--web build/share/setplay/web]
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, mkdirSync, rmSync, cpSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, startServer, testPaths, arg } from './harness.mjs';

const { repo, ready } = testPaths(fileURLToPath(import.meta.url));
const artifacts = resolve(arg('artifacts', tmpdir()));

test('the Evaluate panel', { timeout: 240000 }, async (t) => {
  assert.equal(ready, null, ready);  // a missing binary or bundle is a failed build
  const library = mkdtempSync(join(tmpdir(), 'setplay-eval-'));
  for (const name of readdirSync(join(repo, 'setplays'))) {
    if (/^(thesis_corner|fivedpo_free_kick)\.(setplay|scenario\.json|blocked\.scenario\.json)$/.test(name)) cpSync(join(repo, 'setplays', name), join(library, name));
  }
  // The free kick against a crowded box (a calibration situation): it fails now and then.
  cpSync(join(repo, 'libs', 'eval', 'calibration', 'situations', 'thesis_corner.lane.scenario.json'), join(library, 'thesis_corner.lane.scenario.json'));
  mkdirSync(artifacts, { recursive: true });
  const server = await startServer(library);
  const browser = await launchBrowser();
  const page = browser.context.pages()[0] || await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  const previews = [];
  page.on('request', (r) => { if (r.method() === 'POST' && new URL(r.url()).pathname === '/api/preview') previews.push(JSON.parse(r.postData())); });
  const evals = [];
  page.on('request', (r) => { if (r.method() === 'POST' && new URL(r.url()).pathname === '/api/eval') evals.push(JSON.parse(r.postData())); });
  const waitModel = () => page.waitForFunction(() => {
    const s = window.setplayEditor?.store.getState();
    return s && s.model && s.modelVersion === s.version && !s.parsePending;
  }, null, { timeout: 20000 });
  const panel = page.locator('#evaluate');
  // Every progress text the panel shows, in order.
  const progressSeen = () => page.evaluate(() => window.__progress || []);

  try {
    await page.goto(server.url + '#file=thesis_corner');
    await waitModel();
    await page.locator('#evaluate-panel > summary').click();
    await page.evaluate(() => {
      window.__progress = [];
      new MutationObserver(() => window.__progress.push(document.querySelector('.eval-progress-text').textContent))
        .observe(document.querySelector('.eval-progress-text'), { childList: true, characterData: true, subtree: true });
    });
    assert.equal(await panel.getByLabel('Evaluation scenario').inputValue(), 'thesis_corner', 'the sibling scenario is chosen');

    await t.test('a long run shows its progress live and can be cancelled', async () => {
      await panel.getByLabel('Trials per setplay').fill('100000');
      await panel.getByLabel('Run the evaluation').click();
      await page.waitForFunction(() => {
        const bar = document.querySelector('.eval-progress');
        return bar.hasAttribute('value') && bar.value > 0 && bar.value < bar.max;
      }, null, { timeout: 30000 });
      assert.match(await panel.locator('.eval-progress-text').textContent(), /^\d+ \/ 100000 trials · \d+ trials\/s/);
      assert.equal(await panel.getByLabel('Run the evaluation').isDisabled(), true);
      await panel.getByLabel('Cancel the evaluation').click();
      await page.waitForFunction(() => /cancelled after/.test(document.querySelector('.eval-progress-text').textContent), null, { timeout: 10000 });
      assert.equal(await panel.locator('.eval-play').count(), 0, 'no result from a cancelled run');
      assert.equal(await panel.getByLabel('Run the evaluation').isDisabled(), false);
    });

    await t.test('300 trials of the thesis corner: rate, interval, chart, funnel', async () => {
      await page.evaluate(() => { window.__progress = []; });
      await panel.getByLabel('Trials per setplay').fill('300');
      await panel.getByLabel('Run the evaluation').click();
      await panel.locator('.eval-play').waitFor({ timeout: 30000 });
      assert.ok((await progressSeen()).some((p) => /^300 \/ 300 trials/.test(p)), 'the progress reached 300 / 300: ' + (await progressSeen()).join(' | '));
      const bar = await page.evaluate(() => { const b = document.querySelector('.eval-progress'); return [b.value, b.max]; });
      assert.deepEqual(bar, [300, 300]);
      const head = await panel.locator('.eval-head').textContent();
      assert.match(head, /simpleCorner \d+\.\d % correct \(95 % interval \d+\.\d % – \d+\.\d %\) · \d+ of 300 finished/);
      // Beside "correct", what came of the set piece: one result per trial, and the shots.
      const results = await panel.locator('.eval-result .cause').evaluateAll((gs) =>
        gs.map((g) => [g.dataset.result, Number(g.querySelector('.num').textContent.trim().split(/\s+/)[0])]));
      assert.deepEqual(results.map(([key]) => key), ['goal', 'shotOnTarget', 'kept', 'lost']);
      assert.equal(results.reduce((sum, [, n]) => sum + n, 0), 300, 'one result per trial: ' + JSON.stringify(results));
      const goals = Number(head.match(/· (\d+) with a goal/)[1]);
      assert.equal(results[0][1], goals, 'the result goal is the trials with a goal');
      assert.ok(goals > 0, 'the thesis corner scores');
      assert.match(await panel.locator('.eval-result text.label').nth(2).textContent(), /^kept 5 s$/);
      assert.match(await panel.locator('.eval-shots').textContent(), new RegExp(`^our shots: \\d+ · \\d+ on target · \\d+ saves \\(goal ${goals}`));
      assert.equal(await panel.locator('.eval-interval').count(), 1);
      const bars = await panel.locator('.eval-causes .cause').count();
      assert.ok(bars >= 1);
      assert.equal(await panel.locator('.eval-causes .cause.finished').getAttribute('data-cause'), 'finished');
      const steps = await panel.locator('.eval-funnel .fstep').count();
      assert.equal(steps, 3, 'the corner has three steps, each reached by some trials');
      const reached0 = await panel.locator('.eval-funnel .fstep[data-step="0"] .fnum').first().textContent();
      assert.equal(reached0, '300');
      assert.equal(await panel.locator('.eval-heat').count(), 1);
      await page.screenshot({ path: join(artifacts, "eval-panel.png") });
    });

    await t.test('the seed field is the base seed: the same seed gives the same result', async () => {
      // The result of one run, as the panel shows it: every figure and bar.
      const runWith = async (seed) => {
        await panel.getByLabel('Base seed').fill(seed);
        evals.length = 0;
        await page.evaluate(() => document.querySelector('.eval-results').replaceChildren());
        await panel.getByLabel('Run the evaluation').click();
        await panel.locator('.eval-play').waitFor({ timeout: 30000 });
        assert.equal(evals.length, 1);
        return { request: evals[0], shown: await panel.locator('.eval-results').textContent() };
      };
      await panel.getByLabel('Trials per setplay').fill('200');
      const first = await runWith('41');
      assert.equal(first.request.seed, 41, 'the request carries the seed');
      // The twin runs as printed, in the library folder (issue 26, F14): the file and the scenario.
      assert.match(first.shown, /seed 41: trial i draws from seed \+ i; the CLI twin \(in the library folder\) is setplay eval thesis_corner\.setplay --scenario thesis_corner\.scenario\.json --trials 200 --seed 41/);
      const again = await runWith('41');
      assert.equal(again.shown, first.shown, 'the same seed gives the same result');
      const other = await runWith('977');
      assert.equal(other.request.seed, 977);
      assert.match(other.shown, /seed 977:/);
      const own = await runWith('');
      assert.equal('seed' in own.request, false, 'an empty field sends no seed');
      assert.match(own.shown, /seed 1: trial i draws/, "the scenario's own seed (thesis_corner.scenario.json: 1)");
      // Trial i of base B is trial 0 of base B + i (docs/eval.md): the shown failures of
      // seed 41 are those the server gives for that seed, not the scenario's.
      const direct = await page.evaluate(async (request) => {
        const res = await fetch('/api/eval', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(request) });
        const { id } = await res.json();
        for (;;) {
          const state = await (await fetch('/api/eval/' + id)).json();
          if (state.state === 'done') return state.result.plays[0];
          if (state.state !== 'queued' && state.state !== 'running') return state;
          await new Promise((r) => setTimeout(r, 100));
        }
      }, { ...first.request });
      assert.equal(direct.seed, 41);
      assert.match(first.shown, new RegExp(`${direct.finished} of 200 finished`));
    });

    await t.test('a failure cause of the corner opens that trial in the preview', async () => {
      // The corner with its second lane defended (a calibration situation) fails now and then.
      await page.locator('.files button.file[data-name="thesis_corner"]').click();
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.name === 'thesis_corner');
      await waitModel();
      await panel.getByLabel('Evaluation scenario').selectOption('thesis_corner.lane');
      await panel.getByLabel('Trials per setplay').fill('300');
      await panel.getByLabel('Run the evaluation').click();
      // The panel still shows the open corner's result (no failures) until this run's comes.
      const failures = panel.locator('.eval-causes .cause.failure');
      await failures.first().waitFor({ timeout: 30000 });
      assert.equal(evals.at(-1).libraryScenario, 'thesis_corner.lane');
      assert.match(await panel.locator('.eval-head').textContent(), /of 300 finished/);
      const heat = await panel.locator('.eval-heat rect.heat').count();
      assert.ok(heat >= 1, 'failed trials are placed on the field');
      const first = failures.first();
      const trial = Number(await first.getAttribute('data-trial'));
      const cause = await first.getAttribute('data-cause');
      previews.length = 0;
      await first.click();
      await page.waitForFunction(() => window.setplayEditor.player.trace?.summary, null, { timeout: 30000 });
      assert.equal(previews.length, 1);
      assert.equal(previews[0].trial, trial);
      assert.equal(previews[0].libraryScenario, 'thesis_corner.lane');
      assert.equal(previews[0].setplay, 'simpleCorner');
      const outcome = await page.locator('#preview .badge.outcome').getAttribute('data-outcome');
      assert.notEqual(outcome, 'finished', `trial ${trial} is a failure (${cause}), and the preview shows it so`);
      if (/^ballLost/.test(cause)) {
        const lost = await page.evaluate(() => window.setplayEditor.player.trace.events.some((e) => e.event === 'ball_lost'));
        assert.ok(lost, 'the trial loses the ball in the preview too');
      }
      assert.match(await panel.locator('.eval-progress-text').textContent(), new RegExp(`playing trial ${trial}`));
    });
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
    await server.stop();
    rmSync(library, { recursive: true, force: true });
  }
});
