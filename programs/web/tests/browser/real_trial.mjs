// A real trial in the preview player (issue 24, docs/rcss.md): a failed trial of the
// Evaluate panel plays in the preview, then, one click on "rcssserver", the same trial
// in a real rcssserver against helios-base, its .rcg turned into frames; the switch goes
// back to the preview at the same cycle. Label rcss (make test-rcss): it needs the
// player of a build with librcsc beside `setplay`. Usage:
//   node programs/web/tests/browser/real_trial.mjs --setplay build-rcss/bin/setplay --web build-rcss/share/setplay/web
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, cpSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, startServer, testPaths } from './harness.mjs';

const { repo, ready } = testPaths(fileURLToPath(import.meta.url), { build: 'build-rcss' });

test('a real trial beside the preview of the same trial', { timeout: 240000 }, async () => {
  assert.equal(ready, null, ready);
  const library = mkdtempSync(join(tmpdir(), 'setplay-real-'));
  for (const name of readdirSync(join(repo, 'setplays'))) {
    if (/^thesis_corner\.(setplay|scenario\.json)$/.test(name)) cpSync(join(repo, 'setplays', name), join(library, name));
  }
  // The corner with its second lane defended (a calibration situation): the preview fails
  // it now and then, so the Evaluate panel has a failed trial to open.
  cpSync(join(repo, 'libs', 'eval', 'calibration', 'situations', 'thesis_corner.lane.scenario.json'), join(library, 'thesis_corner.lane.scenario.json'));
  const server = await startServer(library);
  const browser = await launchBrowser();
  const page = browser.context.pages()[0] || await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  const previews = [];
  page.on('request', (r) => { if (r.method() === 'POST' && new URL(r.url()).pathname === '/api/preview') previews.push(JSON.parse(r.postData())); });
  const player = () => page.evaluate(() => {
    const t = window.setplayEditor.player.trace;
    return t && { engine: t.header?.engine || 'preview', frames: t.frames.length, summary: t.summary, error: t.error,
      cycle: t.cycleOf(window.setplayEditor.store.getState().preview?.cursor ?? 0) };
  });
  try {
    await page.goto(server.url + '#file=thesis_corner');
    await page.waitForFunction(() => window.setplayEditor?.store.getState().model);
    const panel = page.locator('#evaluate');
    await page.locator('#evaluate-panel > summary').click();
    await panel.getByLabel('Evaluation scenario').selectOption('thesis_corner.lane');
    await panel.getByLabel('Trials per setplay').fill('100');
    await panel.getByLabel('Run the evaluation').click();
    await panel.locator('.eval-play').waitFor({ timeout: 30000 });
    const failure = panel.locator('.eval-causes .cause.failure').first();
    const trial = Number(await failure.getAttribute('data-trial'));
    await failure.click();
    await page.waitForFunction(() => window.setplayEditor.player.trace?.summary, null, { timeout: 30000 });
    const preview = await player();
    assert.equal(preview.engine, 'preview');

    const switcher = page.getByRole('group', { name: 'Which run of this trial' });
    assert.ok(await switcher.isVisible(), 'an eval trial offers its real run');
    const real = switcher.getByRole('button', { name: 'rcssserver' });
    assert.equal(await real.isDisabled(), false, await real.getAttribute('title'));
    await real.click();
    await page.waitForFunction(() => {
      const t = window.setplayEditor.player.trace;
      return t?.header?.engine === 'rcssserver' && (t.summary || t.error);
    }, null, { timeout: 120000 });
    const shown = await player();
    assert.equal(shown.error, null, JSON.stringify(shown.error));
    assert.ok(shown.frames > 10, `the real trial's frames: ${shown.frames}`);
    assert.match(shown.summary.reason, /^rcssserver: /);
    const request = previews.at(-1);
    assert.equal(request.engine, 'rcssserver');
    assert.equal(request.trial, trial);
    assert.equal(request.libraryScenario, 'thesis_corner.lane');
    assert.equal(await real.getAttribute('aria-pressed'), 'true');
    // The field draws the real game: its players where the .rcg has them.
    await page.waitForFunction(() => window.setplayEditor.store.getState().preview?.active);
    // What the field shows against the frame at the cursor. The field draws on the next
    // animation frame, so on a loaded machine the two agree a moment after the cursor moves.
    const drawnNow = () => page.evaluate(() => {
      const frame = window.setplayEditor.player.trace.frameView(window.setplayEditor.store.getState().preview.cursor);
      const at = (p) => `translate(${p.x} ${p.y})`;
      const shown = new Set([...document.querySelectorAll('svg.field.previewing g.player.frame')].map((g) => g.getAttribute('transform')));
      return { opponents: frame.players.filter((p) => p.team === 'opp').length, players: frame.players.length,
        drawn: frame.players.filter((p) => shown.has(at(p))).length };
    });
    let drawn = await drawnNow();
    for (let tries = 0; drawn.drawn !== drawn.players && tries < 50; ++tries) {
      await page.waitForTimeout(100);
      drawn = await drawnNow();
    }
    assert.ok(drawn.opponents >= 1, 'helios-base opponents are in the frames');
    assert.equal(drawn.drawn, drawn.players, 'every player of the real frame is drawn where the .rcg has it');

    // Back to the preview of the same trial, at the cycle shown.
    await page.locator('#preview input[type=range]').fill('5');
    const at = (await player()).cycle;
    await switcher.getByRole('button', { name: 'Preview' }).click();
    const back = await player();
    assert.equal(back.engine, 'preview');
    assert.equal(back.cycle, Math.min(at, preview.frames - 1), 'the same cycle in the other run');
    assert.equal(previews.filter((p) => p.engine === 'rcssserver').length, 1, 'switching back runs nothing again');
    // And to the real one again: kept, not run again.
    await real.click();
    assert.equal((await player()).engine, 'rcssserver');
    assert.equal(previews.filter((p) => p.engine === 'rcssserver').length, 1);
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
    await server.stop();
    rmSync(library, { recursive: true, force: true });
  }
});
