// The formation editor (issue 14): a strategy file opened from the library panel, a home,
// two region corners and an attraction handle dragged with real mouse events (a move
// every 16 ms), each changing only its numbers in the file and undone byte for byte; the
// ball dragged with the targets following (checked against the server's libs/team/ targets),
// the priority reordered, undo, save, and a change on disk never overwritten silently.
// Usage: node programs/web/tests/browser/formation.mjs --setplay build/bin/setplay [--web build/share/setplay/web]
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, launchBrowser, centerOf, testPaths, arg } from './harness.mjs';

const { repo, ready } = testPaths(fileURLToPath(import.meta.url));
const artifacts = resolve(arg('artifacts', join(repo, 'build', 'test-artifacts')));

const strategy = readFileSync(join(repo, 'setplays', 'cambada_2008.strategy.json'), 'utf8');
const corner = readFileSync(join(repo, 'setplays', 'thesis_corner.setplay'), 'utf8');
const STEPS = 20;
const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} is not within ${tol} of ${b}`);

test('the formation editor edits a strategy file through the server', { timeout: 240000 }, async (t) => {
  assert.equal(ready, null, ready);  // a missing binary or bundle is a failed build
  const library = mkdtempSync(join(tmpdir(), 'setplay-formation-'));
  const file = join(library, 'cambada.strategy.json');
  writeFileSync(file, strategy);
  writeFileSync(join(library, 'corner.setplay'), corner);
  const server = await startServer(library);
  const browser = await launchBrowser();
  const page = browser.context.pages()[0] || await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('dialog', (d) => d.accept());
  const api = async (path, body) => {
    const res = await fetch(server.origin + path.replace(/^\//, ''), { method: 'POST', headers: { ...server.auth, 'Content-Type': 'application/json' }, body: JSON.stringify(body) });
    return { status: res.status, body: await res.json() };
  };
  const state = (fn, arg2) => page.evaluate(fn, arg2);
  const textOf = () => state(() => window.setplayEditor.store.getState().text);
  // Settled: the drawn view is the server's answer for the current text and ball, and
  // the text stays put for a while (a move may still be on its way at the release).
  async function settle() {
    for (;;) {
      await page.waitForFunction(() => {
        const s = window.setplayEditor?.store.getState();
        const fv = s?.formationView;
        return fv && fv.view && fv.forText === s.text && fv.forBall === fv.ball;
      }, null, { timeout: 20000 });
      const v = await state(() => window.setplayEditor.store.getState().version);
      await page.waitForTimeout(200);
      const again = await state(() => { const s = window.setplayEditor.store.getState(); return s.formationView.forText === s.text ? s.version : -1; });
      if (v === again) return;
    }
  }
  // A drag as a hand makes it: press, then STEPS moves, one every 16 ms.
  async function drag(from, by, interval = 16) {
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    const start = Date.now();
    let to = from;
    for (let i = 1; i <= STEPS; i++) {
      to = { x: from.x + (by[0] * i) / STEPS, y: from.y + (by[1] * i) / STEPS };
      const due = start + i * interval;
      if (due > Date.now()) await page.waitForTimeout(due - Date.now());
      await page.mouse.move(to.x, to.y);
    }
    await page.mouse.up();
    return to;
  }
  // A pixel's place in field metres, snapped to `step` (0: as it is).
  const toField = (p, step) => page.evaluate(({ x, y, step: s }) => {
    const svg = document.querySelector('svg.formation-field');
    const q = new DOMPoint(x, y).matrixTransform(svg.getScreenCTM().inverse());
    const snap = (v) => (s ? Number((Math.round(v / s) * s).toFixed(6)) + 0 : v);
    return { x: snap(q.x), y: snap(q.y) };
  }, { ...p, step });
  const decoded = async (text) => {
    const r = await api('/api/strategy/targets', { text, ball: [0, 0] });
    assert.equal(r.status, 200, JSON.stringify(r.body));
    return r.body;
  };

  try {
    await page.goto(server.url);
    await page.waitForFunction(() => document.body.classList.contains('ready') && window.setplayEditor.store.getState().file.name === 'corner', null, { timeout: 20000 });
    await page.locator('#library button.file[data-name="cambada.strategy"]').click();
    await page.waitForFunction(() => window.setplayEditor.store.getState().file.name === 'cambada.strategy', null, { timeout: 20000 });
    await settle();
    assert.equal(await textOf(), strategy);
    assert.ok(await page.locator('.formation-panel').isVisible(), 'the formation editor shows');
    assert.ok(!(await page.locator('#field').isVisible()), 'the setplay field does not');
    assert.equal(await page.locator('.formation-field .home').count(), 5);
    const original = await decoded(strategy);

    // One drag of a handle: the text after it is the old text with only the numbers of
    // the array `needle` (its only occurrence) rewritten, byte for byte elsewhere; the
    // decoded values are `expect(drop)` (the pointer's last place in field metres); the
    // drag is one undo step, and undo gives the file back byte for byte.
    async function dragChangesOnly({ grab, by, needle, value, expect, positioning, others }) {
      const before = await textOf();
      assert.equal(before, strategy, 'each drag starts from the file as read');
      const open = needle.indexOf('[');
      const at = before.indexOf(needle);
      assert.ok(at >= 0 && before.indexOf(needle, at + 1) < 0, `${needle} is once in the file`);
      const undoDepth = await state(() => window.setplayEditor.store.getState().undoDepth);
      const end = await drag(await centerOf(page, grab), by);
      const drop = await toField(end, 0);
      await settle();
      const after = await textOf();
      assert.notEqual(after, before, 'the drag changed the file');
      const head = at + open + 1, tail = before.length - (at + needle.length - 1);
      assert.equal(after.slice(0, head), before.slice(0, head), 'the text before the numbers');
      assert.equal(after.slice(after.length - tail), before.slice(before.length - tail), 'the text after the numbers');
      assert.match(after.slice(head, after.length - tail), /^-?\d+(\.\d+)?, +-?\d+(\.\d+)?$/, 'two numbers in their place');
      const view = await decoded(after);
      const got = value(view.positionings[positioning]);
      const want = expect(drop);
      near(got[0], want[0], 0.051, `${needle} x`);
      near(got[1], want[1], 0.051, `${needle} y`);
      for (let i = 0; i < original.positionings.length; i++) {
        if (i !== positioning) assert.deepEqual(view.positionings[i], original.positionings[i], `positioning ${i} is untouched`);
      }
      for (const key of others) assert.deepEqual(view.positionings[positioning][key], original.positionings[positioning][key], `${key} is untouched`);
      assert.deepEqual(view.priority, original.priority, 'the priority is untouched');
      assert.equal(await state(() => window.setplayEditor.store.getState().undoDepth), undoDepth + 1, 'one drag, one undo step');
      await page.locator('#btn-undo').click();
      await settle();
      assert.equal(await textOf(), strategy, 'undo gives the file back byte for byte');
    }
    const profile = await state(() => window.setplayEditor.store.getState().profiles.profiles.get('msl'));
    const L = profile.length, W = profile.width;
    // The grid the drags must land on: the server's export (team's formation_grid,
    // which the terminal snaps with; server_tests checks the export against it).
    const exported = (await (await fetch(server.origin + 'api/profiles', { headers: server.auth })).json()).profiles.find((p) => p.name === 'msl');
    const grid = exported.formationGrid;
    assert.deepEqual(grid, { metres: 0.1, attraction: 0.05 }, 'the msl grid (docs/formations.md)');
    const snapTo = (v, step) => Math.round(v / step) * step;
    const clamp = (v, lo, hi) => Math.min(hi, Math.max(lo, v));
    const defender = original.positionings[1];
    const selectDefender = async () => {
      await page.locator('.priority-list li[data-name="defender"] button.name').click();
      await page.locator('.formation-field .handle.attraction[data-positioning="1"]').waitFor({ timeout: 5000 });
    };

    await t.test('a dragged home changes only that value in the file', () => dragChangesOnly({
      grab: '.formation-field .home[data-positioning="1"] circle', by: [70, 40], needle: '"home": [-6.0,  0.0]',
      positioning: 1, value: (p) => p.home, expect: (d) => [snapTo(d.x, grid.metres), snapTo(d.y, grid.metres)], others: ['region', 'attraction'],
    }));

    await t.test('a dragged region corner changes only that corner in the file', async () => {
      await selectDefender();
      // The corner at max x, max y: both numbers are the region's max (-1.0, 3.0).
      await dragChangesOnly({
        grab: '.formation-field .handle.corner[data-positioning="1"][data-corner="max,max"]', by: [45, 30], needle: '"max": [-1.0, 3.0]',
        positioning: 1, value: (p) => p.region.max, expect: (d) => [snapTo(d.x, grid.metres), snapTo(d.y, grid.metres)], others: ['home', 'attraction'],
      });
      // The other corner of that bound pair moves the min: x of min, y of min.
      await selectDefender();
      await dragChangesOnly({
        grab: '.formation-field .handle.corner[data-positioning="1"][data-corner="min,min"]', by: [30, 25], needle: '"min": [-8.0, -3.0]',
        positioning: 1, value: (p) => p.region.min, expect: (d) => [snapTo(d.x, grid.metres), snapTo(d.y, grid.metres)], others: ['home', 'attraction'],
      });
    });

    await t.test('a dragged attraction handle changes only the attraction in the file', async () => {
      await selectDefender();
      // The handle stands at home + attraction * (L/2, W/2); the pointer's place gives the
      // attraction back, to the attraction's grid and within [0, 1].
      const attraction = (d) => [
        clamp(snapTo((d.x - defender.home[0]) / (L / 2), grid.attraction), 0, 1),
        clamp(snapTo((d.y - defender.home[1]) / (W / 2), grid.attraction), 0, 1),
      ];
      await dragChangesOnly({
        grab: '.formation-field .handle.attraction[data-positioning="1"]', by: [60, 35], needle: '"attraction": [0.3, 0.4]',
        positioning: 1, value: (p) => p.attraction, expect: attraction, others: ['home', 'region'],
      });
    });

    await t.test('moving the ball moves every target, as the server computes them', async () => {
      const before = await state(() => window.setplayEditor.store.getState().formationView.view.targets);
      const end = await drag(await centerOf(page, '.formation-field .ball'), [150, -60]);
      const drop = await toField(end, grid.metres);
      await settle();
      const fv = await state(() => window.setplayEditor.store.getState().formationView);
      near(fv.ball.x, drop.x, 0.051, 'ball x');
      near(fv.ball.y, drop.y, 0.051, 'ball y');
      assert.notDeepEqual(fv.view.targets, before, 'the targets moved');
      assert.equal(await textOf(), strategy, 'the ball is not in the file');
      const server_ = await api('/api/strategy/targets', { text: strategy, ball: [fv.ball.x, fv.ball.y] });
      assert.deepEqual(fv.view.targets, server_.body.targets, 'the targets are the server\'s');
      // What is drawn is those targets.
      for (let i = 0; i < server_.body.targets.length; i++) {
        const g = page.locator(`.formation-field .target[data-positioning="${i}"]`);
        near(Number(await g.getAttribute('data-x')), server_.body.targets[i].x, 1e-9, `drawn target ${i} x`);
        near(Number(await g.getAttribute('data-y')), server_.body.targets[i].y, 1e-9, `drawn target ${i} y`);
      }
      const moved = server_.body.targets.filter((p, i) => p.x !== before[i].x || p.y !== before[i].y).length;
      assert.ok(moved >= 4, `most targets follow the ball (${moved} of 5 moved)`);
    });

    await t.test('priorities reorder, one undo step each', async () => {
      await page.locator('.priority-list button[aria-label="lower striker"]').click();
      await settle();
      let view = await decoded(await textOf());
      assert.deepEqual(view.priority.slice(0, 2), [original.priority[1], 'striker']);
      assert.deepEqual(view.positionings, original.positionings, 'only the order changed');
      const list = await page.locator('.priority-list li').evaluateAll((lis) => lis.map((li) => li.dataset.name));
      assert.deepEqual(list, view.priority, 'the panel shows the new order');
      await page.locator('#btn-undo').click();
      await settle();
      view = await decoded(await textOf());
      assert.deepEqual(view.priority, original.priority);
      await page.locator('#btn-redo').click();
      await settle();
    });

    await t.test('save writes the file; a change on disk is never overwritten silently', async () => {
      await page.locator('#btn-save').click();
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.status === 'saved', null, { timeout: 10000 });
      assert.equal(readFileSync(file, 'utf8'), await textOf(), 'saved as edited');
      // An unsaved drag, then someone else writes the file.
      await drag(await centerOf(page, '.formation-field .home[data-positioning="2"] circle'), [-40, 20]);
      await settle();
      const mine = await textOf();
      const theirs = strategy.replace('"timing": {"coachPeriod": 1.0', '"timing": {"coachPeriod": 2.0');
      assert.notEqual(theirs, strategy);
      writeFileSync(file, theirs);
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.conflict, null, { timeout: 10000 });
      assert.equal(await textOf(), mine, 'my text stays in the page');
      await page.locator('#btn-save').click();
      await page.waitForTimeout(500);
      assert.equal(readFileSync(file, 'utf8'), theirs, 'Save did not overwrite the disk');
      await page.locator('#conflict button', { hasText: 'Keep mine (overwrite)' }).click();
      await page.waitForFunction(() => !window.setplayEditor.store.getState().file.conflict, null, { timeout: 10000 });
      assert.equal(readFileSync(file, 'utf8'), mine, 'overwritten only when chosen');
    });

    assert.deepEqual(errors, [], 'no page errors');
  } catch (e) {
    await page.screenshot({ path: join(artifacts, 'formation-failure.png') }).catch(() => {});
    throw e;
  } finally {
    await browser.close();
    await server.stop();
    rmSync(library, { recursive: true, force: true });
  }
});
