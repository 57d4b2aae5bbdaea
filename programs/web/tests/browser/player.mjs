// Browser tests of the preview player (issue 11 item 9, "Why it failed", and issue 10's
// out-of-step ring): condition truth as bands under the scrubber, the outcome shown from
// the cycle it was decided in, the ball's trail, and a robot out of step with the lead
// ringed in the other colour. The timeline is scrubbed with real mouse events, a move
// every 16 ms. Usage:
//   node programs/web/tests/browser/player.mjs --setplay build/bin/setplay [--web build/share/setplay/web]
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync, existsSync, rmSync, cpSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, launchBrowser, testPaths } from './harness.mjs';

const { webDir, repo, setplayBin, webRoot, ready } = testPaths(fileURLToPath(import.meta.url));

test('the preview player explains a run', { timeout: 240000 }, async (t) => {
  assert.equal(ready, null, ready);  // a missing binary or bundle is a failed build
  const library = mkdtempSync(join(tmpdir(), 'setplay-player-'));
  const setplays = join(repo, 'setplays');
  for (const f of ['thesis_corner.setplay', 'thesis_corner.scenario.json', 'thesis_corner.blocked.scenario.json'])
    cpSync(join(setplays, f), join(library, f));
  // The open corner on a team channel heard 3 cycles late: the others learn of each
  // transition after the lead has acted on it.
  const delayed = JSON.parse(readFileSync(join(setplays, 'thesis_corner.scenario.json'), 'utf8'));
  delayed.comms = { loss: 0, delayCycles: 3, perCycle: 0 };
  writeFileSync(join(library, 'thesis_corner.delayed.scenario.json'), JSON.stringify(delayed, null, 2));
  // The blocked corner with its blocker standing still (the preview's `static`): the
  // referee keeps it 9.15 m off, on the lane. (helios-base's, the library's, walks off it.)
  const stood = JSON.parse(readFileSync(join(setplays, 'thesis_corner.blocked.scenario.json'), 'utf8'));
  for (const o of stood.opponents) o.behaviour = 'static';
  writeFileSync(join(library, 'thesis_corner.stood.scenario.json'), JSON.stringify(stood, null, 2));

  const server = await startServer(library);
  const browser = await launchBrowser();
  const page = browser.context.pages()[0] || await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  const cycleShown = async () => Number((await page.locator('.player-controls .cycle').textContent()).match(/cycle (\d+)/)[1]);
  const timeline = page.locator('.player-controls input[type=range]');

  // Runs the preview from one of the file's library scenarios, waits for the whole trace
  // and pauses the playback at once.
  async function runScenario(name) {
    await page.locator('select[aria-label="Preview scenario"]').selectOption(name);
    await page.locator('button', { hasText: 'Run preview' }).click();
    await page.waitForFunction(() => window.setplayEditor.player.trace?.summary, null, { timeout: 30000 });
    // Paused at once (it may already have played to its end: then there is no Pause).
    await page.locator('.player-controls button[aria-label="Pause"]').click({ timeout: 1000 }).catch(() => {});
    return page.evaluate(() => {
      const trace = window.setplayEditor.player.trace;
      return { frames: trace.frames.length, outcome: trace.summary.outcome, decided: trace.outcomeCycle() };
    });
  }

  // Drags the timeline's thumb to frame `index` as a hand does, a move every 16 ms, then
  // settles on the frame with the arrow keys (the thumb lands within a frame or two).
  async function scrubTo(index, frames) {
    const box = await timeline.boundingBox();
    const thumb = 8;  // half of Chromium's thumb: the track starts and ends that far in
    const xOf = (i) => box.x + thumb + ((box.width - 2 * thumb) * i) / Math.max(1, frames - 1);
    const y = box.y + box.height / 2;
    const from = xOf(Number(await timeline.inputValue()));
    const to = xOf(index);
    await page.mouse.move(from, y);
    await page.mouse.down();
    const steps = 20;
    const start = Date.now();
    for (let i = 1; i <= steps; i++) {
      const due = start + i * 16;
      if (due > Date.now()) await page.waitForTimeout(due - Date.now());
      await page.mouse.move(from + ((to - from) * i) / steps, y);
    }
    await page.mouse.up();
    for (let guard = 0; guard < 20; guard++) {
      const at = Number(await timeline.inputValue());
      if (at === index) break;
      await page.keyboard.press(at < index ? 'ArrowRight' : 'ArrowLeft');
    }
    assert.equal(Number(await timeline.inputValue()), index, 'the timeline is at the frame');
    // The field and the status redraw on the next animation frame.
    await page.waitForFunction((i) => window.setplayEditor.store.getState().preview?.cursor === i, index);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  }

  try {
    await page.goto(server.url + '#file=thesis_corner');
    await page.waitForFunction(() => {
      const s = window.setplayEditor?.store.getState();
      return s && s.model && s.modelVersion === s.version && !s.parsePending;
    }, null, { timeout: 20000 });

    await t.test('the blocked corner: which condition never became true, and the outcome at its cycle', async () => {
      const run = await runScenario('thesis_corner.stood');
      assert.equal(run.outcome, 'aborted');
      assert.ok(run.decided > 20, `decided at cycle ${run.decided}`);
      // Rows of bands, one per condition the lead evaluated, labelled with its text.
      const rows = await page.locator('.cond-row[data-path]').evaluateAll((els) => els.map((e) => ({
        path: e.dataset.path, never: e.dataset.never === 'true', label: e.querySelector('.name').textContent,
        yes: e.querySelectorAll('.band.yes').length, no: e.querySelectorAll('.band.no').length,
      })));
      const pass = rows.find((r) => r.path === 'step0.t0');
      assert.ok(pass, 'step 0\'s transition has a row: ' + JSON.stringify(rows));
      assert.ok(pass.never && pass.yes === 0 && pass.no >= 1, 'its condition was never true: ' + JSON.stringify(pass));
      assert.match(pass.label, /canPassPl/);
      assert.match(pass.label, /0→1/);
      const entry = rows.find((r) => r.path === 'step0');
      assert.ok(entry && !entry.never && entry.yes >= 1, 'step 0 was entered: ' + JSON.stringify(entry));
      assert.ok(await page.locator('.cond-row.never-true').count() >= 1);
      assert.match(await page.locator('.cond-never').textContent(), /never true: 0→1: canPassPl/);
      // The bands span the frames the lead evaluated them in: from step 0's waitTime on.
      const band = await page.locator('.cond-row[data-path="step0.t0"] .band.no').first().boundingBox();
      const track = await page.locator('.cond-row[data-path="step0.t0"] .track').boundingBox();
      assert.ok(band.x > track.x + 0.1 * track.width, 'the band starts after the waitTime');
      assert.ok(band.width > 0.5 * track.width, 'and covers most of the run');
      // The events track: a tick per event of the team's story; the robots' own hearing,
      // beliefs and re-sends (GET /api/profiles' traceEvents, detail) are left out.
      const story = await page.evaluate(async () => {
        const vocabulary = await (await fetch('/api/profiles')).json();
        const detail = new Set(vocabulary.traceEvents.filter((t) => t.detail).map((t) => t.name));
        const events = window.setplayEditor.player.trace.events;
        return { detail: events.filter((e) => detail.has(e.event)).length,
                 story: events.filter((e) => e.event !== 'message' && !detail.has(e.event)).length,
                 names: [...detail] };
      });
      assert.deepEqual(story.names.sort(), ['belief', 'message_heard', 'message_resent']);
      assert.ok(story.detail > 0, 'the blocked corner\'s robots hear messages');
      assert.equal(await page.locator('.cond-row.events .tick').count(), story.story);

      // Before the abort the outcome is not shown; from its cycle on it is.
      await scrubTo(Math.floor(run.frames / 2), run.frames);
      assert.ok(await cycleShown() < run.decided);
      assert.equal(await page.locator('.badge.outcome').count(), 0, 'no outcome before it happens');
      await scrubTo(run.frames - 1, run.frames);
      assert.ok(await cycleShown() >= run.decided);
      await page.locator('.badge.outcome').waitFor({ timeout: 5000 });
      assert.equal(await page.locator('.badge.outcome').getAttribute('data-outcome'), 'aborted');
      assert.equal(Number(await page.locator('.badge.outcome').getAttribute('data-cycle')), run.decided);
      await page.locator('button', { hasText: 'Edit view' }).click();
    });

    await t.test('the ball leaves a trail on the field', async () => {
      const run = await runScenario('thesis_corner');
      assert.equal(run.outcome, 'finished');
      const trail = () => page.evaluate(() => {
        const runs = [...document.querySelectorAll('.field polyline.ball-trail')].map((line) => [...line.points].map((p) => ({ x: p.x, y: p.y })));
        let length = 0, count = 0, longest = 0;
        for (const points of runs) {
          count += points.length;
          for (let i = 1; i < points.length; i++) {
            const d = Math.hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
            length += d;
            longest = Math.max(longest, d);
          }
        }
        const last = runs.length ? runs[runs.length - 1].at(-1) : null;
        return { runs: runs.length, count, length, longest, last };
      });
      // The cycles of the passes and the shot: the ball is rolling just after each.
      const kicks = await page.evaluate(() => window.setplayEditor.player.trace.events
        .filter((e) => e.event === 'pass' || e.event === 'shot').map((e) => window.setplayEditor.player.trace.frameIndexAt(e.cycle)));
      assert.ok(kicks.length >= 3, 'two passes and a shot: ' + kicks);
      await scrubTo(kicks[0] + 2, run.frames);
      const early = await trail();
      await scrubTo(kicks[2] + 2, run.frames);
      const late = await trail();
      assert.ok(early.runs >= 1 && late.runs >= 1, 'a trail is drawn: ' + JSON.stringify({ early, late }));
      assert.ok(late.count > early.count && late.length > early.length + 5, `the trail grows: ${JSON.stringify({ early, late })}`);
      const ball = await page.evaluate(() => window.setplayEditor.player.trace.frameView(window.setplayEditor.store.getState().preview.cursor).ball);
      assert.ok(Math.hypot(late.last.x - ball.x, late.last.y - ball.y) < 0.01, 'the trail ends at the ball');
      // After the goal the ball is on the centre spot: no line from the goal to it.
      await scrubTo(run.frames - 1, run.frames);
      const end = await trail();
      assert.ok(end.runs >= 1 && end.longest < 5, 'the trail breaks where the ball was placed: ' + JSON.stringify(end));
      await page.locator('button', { hasText: 'Edit view' }).click();
    });

    await t.test('a robot out of step with the lead is ringed in the other colour', async () => {
      const run = await runScenario('thesis_corner.delayed');
      assert.notEqual(run.outcome, 'error');
      // A frame in which a robot's belief is not the lead's (the delay makes some).
      const astray = await page.evaluate(() => {
        const trace = window.setplayEditor.player.trace;
        const out = [];
        for (let i = 0; i < trace.frames.length; i++) if (trace.frameView(i).players.some((p) => p.astray)) out.push(i);
        return out;
      });
      assert.ok(astray.length > 0, 'the delayed channel leaves a robot out of step');
      const index = astray[Math.floor(astray.length / 2)];
      await scrubTo(index, run.frames);
      const rings = await page.evaluate(() => {
        const stroke = (sel) => { const el = document.querySelector(sel); return el ? getComputedStyle(el).stroke : null; };
        return { astray: stroke('.field .player.frame.astray .astray-ring'), lead: stroke('.field .player.frame.lead .lead-ring'),
          dashed: document.querySelector('.field .player.frame.astray .astray-ring') ? getComputedStyle(document.querySelector('.field .player.frame.astray .astray-ring')).strokeDasharray : null };
      });
      assert.ok(rings.astray, 'the out-of-step robot has its ring');
      assert.ok(rings.lead, 'the lead has its ring');
      assert.notEqual(rings.astray, rings.lead, 'in another colour than the lead\'s');
      assert.ok(rings.dashed && rings.dashed !== 'none', 'dashed');
      const listed = await page.locator('.preview-status .astray-players').textContent();
      assert.match(listed, /step/);
      // A frame where all agree shows no ring.
      const agreed = await page.evaluate(() => {
        const trace = window.setplayEditor.player.trace;
        for (let i = 0; i < trace.frames.length; i++) {
          const players = trace.frameView(i).players;
          if (players.some((p) => p.belief) && !players.some((p) => p.astray)) return i;
        }
        return null;
      });
      assert.notEqual(agreed, null);
      await scrubTo(agreed, run.frames);
      assert.equal(await page.locator('.field .astray-ring').count(), 0);
    });

    await t.test('the semantics selector runs the preview as the FC Portugal agent would', async () => {
      const select = page.locator('select[aria-label="Preview semantics"]');
      // The server's table, the default first.
      assert.deepEqual(await select.locator('option').allTextContents(), ['thesis', 'fcportugal']);
      assert.equal(await select.inputValue(), 'thesis');
      let run = await runScenario('thesis_corner');
      assert.equal(await page.evaluate(() => window.setplayEditor.player.trace.header.semantics), 'thesis');
      assert.equal(run.outcome, 'finished');
      await page.locator('button', { hasText: 'Edit view' }).click();
      await select.selectOption('fcportugal');
      run = await runScenario('thesis_corner');
      assert.equal(await page.evaluate(() => window.setplayEditor.player.trace.header.semantics), 'fcportugal');
      assert.notEqual(run.outcome, 'error');
      await page.locator('button', { hasText: 'Edit view' }).click();
      await select.selectOption('thesis');
    });

    assert.deepEqual(errors, [], 'no uncaught page errors');
  } finally {
    await browser.close();
    await server.stop();
    rmSync(library, { recursive: true, force: true });
  }
});
