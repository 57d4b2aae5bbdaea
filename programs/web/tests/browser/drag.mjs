// Every draggable thing on the field, dragged with real mouse events at the rates a user
// produces (a move every 16 ms and every 30 ms), three times each (issue 11: a bench
// player dragged at 16 ms lost its role). After each drag the text must parse to the
// expected node, only that node's text may differ, and one undo restores the text (the
// scenario's text, for the ball and an opponent).
// Usage: node programs/web/tests/browser/drag.mjs --setplay build/bin/setplay [--web build/share/setplay/web]
//          [--rates 16,30] [--repeats 3] [--only 'bench player']
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer, launchBrowser, testPaths, arg } from './harness.mjs';

const { webDir, ready } = testPaths(fileURLToPath(import.meta.url));
const RATES = (arg('rates', '16,30')).split(',').map(Number);
const REPEATS = Number(arg('repeats', '3'));
const ONLY = arg('only', ''); // run only the drags whose name contains this
const STEPS = 20;

const fixture = readFileSync(join(webDir, 'tests', 'fixtures', 'drag_demo.setplay'), 'utf8');

const STEP0 = ['setplays', 0, 'steps', 0];
const participant = (i) => [...STEP0, 'participants', i];
const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} is not within ${tol} of ${b}`);
const getAt = (root, path) => path.reduce((n, k) => (n == null ? n : n[k]), root);
const deg = (rad) => (rad * 180) / Math.PI;
const mod360 = (v) => ((v % 360) + 360) % 360;
// Angles compared on the circle (0 and 360 are the same).
const nearAngle = (a, b, tol, what) => assert.ok(Math.min(mod360(a - b), mod360(b - a)) <= tol, `${what}: ${a}° is not within ${tol}° of ${b}°`);

// Each drag: what to select first, what to grab, where to move (pixels), the node whose
// text may change (null: none, the scenario changes) and what that node must be after.
// `drop` is the pointer's last position in field metres, snapped as the field snaps (0.5 m).
const DRAGS = [
  {
    name: 'a bench player onto the field', grab: '.field .player[data-role="shooter"] circle.body', by: [140, -160],
    node: participant(1),
    check: (p, drop) => {
      assert.equal(p.player.role, 'shooter', 'the participant keeps its role');
      assert.equal(p.at.region, 'point');
      near(p.at.point.x, drop.x, 0.01, 'x'); near(p.at.point.y, drop.y, 0.01, 'y');
    },
  },
  {
    name: 'a placed participant', grab: '.field .player[data-role="taker"] circle.body', by: [-70, 45],
    node: [...participant(0), 'at', 'point'],
    check: (pt, drop) => { near(pt.x, drop.x, 0.01, 'x'); near(pt.y, drop.y, 0.01, 'y'); },
    model: (m) => assert.equal(getAt(m, participant(0)).player.role, 'taker'),
  },
  {
    name: 'a rec corner', select: '.field .player[data-role="runner"] circle.body', grab: '.field .handle[aria-label="rec point 2"]', by: [50, 35],
    node: [...participant(2), 'at'],
    check: (r, drop) => {
      assert.equal(r.region, 'rec');
      assert.deepEqual([r.points[0].x, r.points[0].y], [20, -24], 'the other corner stays');
      near(r.points[1].x, drop.x, 0.01, 'x'); near(r.points[1].y, drop.y, 0.01, 'y');
    },
  },
  {
    name: 'the arc centre', select: '.field .player[data-role="keeper"] circle.body', grab: '.field .handle[aria-label="arc centre"]', by: [-40, 30],
    node: [...participant(3), 'at'],
    check: (a, drop) => {
      near(a.center.x, drop.x, 0.01, 'x'); near(a.center.y, drop.y, 0.01, 'y');
      assert.deepEqual([a.radiusSmall, a.radiusLarge, a.angleBegin, a.angleSpan], [3, 10, 0, 90], 'only the centre moves');
    },
  },
  {
    name: 'the arc outer radius', select: '.field .player[data-role="keeper"] circle.body', grab: '.field .handle[aria-label="arc outer radius"]', by: [30, 25],
    node: [...participant(3), 'at'],
    check: (a, drop) => {
      near(a.radiusLarge, Math.hypot(drop.x + 30, drop.y), 0.06, 'outer radius');
      assert.deepEqual([a.center.x, a.center.y, a.radiusSmall, a.angleBegin, a.angleSpan], [-30, 0, 3, 0, 90]);
    },
  },
  {
    name: 'the arc inner radius', select: '.field .player[data-role="keeper"] circle.body', grab: '.field .handle[aria-label="arc inner radius"]', by: [12, 10],
    node: [...participant(3), 'at'],
    check: (a, drop) => {
      near(a.radiusSmall, Math.min(10, Math.hypot(drop.x + 30, drop.y)), 0.06, 'inner radius');
      assert.deepEqual([a.center.x, a.center.y, a.radiusLarge, a.angleBegin, a.angleSpan], [-30, 0, 10, 0, 90]);
    },
  },
  {
    name: 'the arc begin angle', select: '.field .player[data-role="keeper"] circle.body', grab: '.field .handle[aria-label="arc begin angle"]', by: [0, -45],
    node: [...participant(3), 'at'],
    check: (a, drop) => {
      const begin = deg(Math.atan2(drop.y, drop.x + 30));
      nearAngle(a.angleBegin, begin, 0.06, 'begin angle');
      nearAngle(a.angleBegin + a.angleSpan, 90, 0.11, 'the end angle stays');
    },
  },
  {
    name: 'the arc end angle', select: '.field .player[data-role="keeper"] circle.body', grab: '.field .handle[aria-label="arc end angle"]', by: [-40, 0],
    node: [...participant(3), 'at'],
    check: (a, drop) => {
      assert.equal(a.angleBegin, 0, 'the begin angle stays');
      nearAngle(a.angleSpan, deg(Math.atan2(drop.y, drop.x + 30)), 0.06, 'end angle');
    },
  },
  {
    name: 'a triangle vertex', select: '.field .player[data-role="winger"] circle.body', grab: '.field .handle[aria-label="triang point 3"]', by: [45, 30],
    node: [...participant(4), 'at'],
    check: (t, drop) => {
      assert.equal(t.region, 'triang');
      assert.deepEqual(t.points.slice(0, 2).map((p) => [p.x, p.y]), [[10, 14], [20, 14]], 'the other vertices stay');
      near(t.points[2].x, drop.x, 0.01, 'x'); near(t.points[2].y, drop.y, 0.01, 'y');
    },
  },
  {
    name: 'the scenario ball', grab: '.field .ball circle', by: [-60, -50], node: null,
    scenario: (sc, drop) => { near(sc.ball.x, drop.x, 0.01, 'ball x'); near(sc.ball.y, drop.y, 0.01, 'ball y'); },
  },
  {
    name: 'an opponent', grab: '.field .player.opp.scenario circle.body', by: [-50, 60], node: null,
    scenario: (sc, drop) => { near(sc.opponents[0].x, drop.x, 0.01, 'opponent x'); near(sc.opponents[0].y, drop.y, 0.01, 'opponent y'); },
  },
];

test('every draggable thing survives a drag at realistic event rates', { timeout: 600000 }, async (t) => {
  assert.equal(ready, null, ready);  // a missing binary or bundle is a failed build
  const library = mkdtempSync(join(tmpdir(), 'setplay-drag-'));
  writeFileSync(join(library, 'drag_demo.setplay'), fixture);
  const server = await startServer(library);
  const browser = await launchBrowser();
  const page = browser.context.pages()[0] || await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  const parse = async (text) => {
    const res = await fetch(server.origin + 'api/parse', { method: 'POST', headers: { ...server.auth, 'Content-Type': 'application/json' }, body: JSON.stringify({ text }) });
    assert.equal(res.status, 200);
    return res.json();
  };
  const state = (expr) => page.evaluate(expr);
  const textOf = () => state(() => window.setplayEditor.store.getState().text);
  // Settled: the model is parsed from the current text, and the text stays put for a while
  // (a coalesced move may still be on its way when the pointer is released).
  async function settle() {
    for (;;) {
      await page.waitForFunction(() => {
        const s = window.setplayEditor?.store.getState();
        return s && s.model && s.modelVersion === s.version && !s.parsePending;
      }, null, { timeout: 20000 });
      const v = await state(() => window.setplayEditor.store.getState().version);
      await page.waitForTimeout(150);
      if (v === await state(() => { const s = window.setplayEditor.store.getState(); return s.modelVersion === s.version ? s.version : -1; })) return;
    }
  }
  const toField = (p) => page.evaluate(({ x, y }) => {
    const svg = document.querySelector('svg.field');
    const q = new DOMPoint(x, y).matrixTransform(svg.getScreenCTM().inverse());
    const snap = (v) => Number((Math.round(v / 0.5) * 0.5).toFixed(6)) + 0;
    return { x: snap(q.x), y: snap(q.y) };
  }, p);
  const centreOf = async (selector) => {
    const el = page.locator(selector).first();
    await el.waitFor({ timeout: 5000 });
    const box = await el.boundingBox();
    return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  };
  // A drag as a hand makes it: press, then STEPS moves, one every `interval` ms.
  async function drag(from, by, interval) {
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

  // Every second run gets its parse answers late (a busy server, a big file): the bug
  // needed a move to arrive before the parse of the previous move's text, and a loaded
  // machine sometimes delivers moves slower than that. The fix must not care.
  let slowParse = false;
  await page.route('**/api/parse', async (route) => {
    if (slowParse) await new Promise((r) => setTimeout(r, 250));
    await route.continue();
  });
  // A failed run may leave its text behind: start the next one from the file on disk.
  page.on('dialog', (d) => d.accept());
  async function reset() {
    await page.goto(server.url + '&file=drag_demo');
    await settle();
    assert.equal(await textOf(), fixture);
  }

  try {
    await reset();
    const baseline = (await parse(fixture)).diagnostics.filter((d) => d.severity === 'error').map((d) => d.code);
    assert.deepEqual(baseline, [], 'the fixture has no errors');

    for (const spec of DRAGS.filter((d) => d.name.includes(ONLY))) {
      for (const interval of RATES) {
        await t.test(`${spec.name}, a move every ${interval} ms`, async () => {
          for (let rep = 0; rep < REPEATS; rep++) {
            slowParse = false;
            if (await textOf() !== fixture) await reset();
            if (spec.name === 'an opponent' && (await page.locator('.field .player.opp.scenario').count()) === 0) {
              await page.locator('button', { hasText: '+ Opponent' }).click();
            }
            // Start from a clean selection, then select what shows the handles.
            await page.locator('svg.field').focus();
            await page.keyboard.press('Escape');
            if (spec.select) {
              await page.locator(spec.select).first().click();
              await page.locator(spec.grab).first().waitFor({ timeout: 5000 });
            }
            await settle();
            slowParse = rep % 2 === 1;
            const before = await textOf();
            const beforeModel = await state(() => window.setplayEditor.store.getState().model);
            const undoDepth = await state(() => window.setplayEditor.store.getState().undoDepth);
            const scenarioBefore = await state(() => window.setplayEditor.store.getState().scenario.text);
            const end = await drag(await centreOf(spec.grab), spec.by, interval);
            const drop = await toField(end);
            await settle();
            const after = await textOf();
            const label = `${spec.name} at ${interval} ms, run ${rep + 1}${slowParse ? ' (slow parse)' : ''}`;

            if (!spec.node) {
              assert.equal(after, before, `${label}: the text is untouched`);
              // The scenario is the engine's text: its last answer may still be on the way.
              for (let wait = 0; ; wait += 50) {
                try { spec.scenario(await state(() => window.setplayEditor.store.getState().scenario), drop); break; } catch (e) {
                  if (wait > 10000) throw e;  // a loaded machine (CI beside builds) answers late
                  await page.waitForTimeout(50);
                }
              }
              assert.ok(await state(() => window.setplayEditor.store.getState().scenario.text), `${label}: the scenario is a text`);
              // The drag is one undo step, and undo gives the scenario text back byte for byte.
              await page.waitForFunction(() => !window.setplayEditor.pendingEdits());
              assert.equal(await state(() => window.setplayEditor.store.getState().undoDepth), undoDepth + 1, `${label}: one undo step`);
              await page.locator('#btn-undo').click();
              await page.waitForFunction((b) => window.setplayEditor.store.getState().scenario.text === b, scenarioBefore);
              continue;
            }
            // Only the node's text changed (the fixture is ASCII: bytes are characters).
            const [from, to] = getAt(beforeModel, spec.node).span;
            const suffix = before.length - to;
            assert.equal(after.slice(0, from), before.slice(0, from), `${label}: text before the node is unchanged`);
            assert.equal(after.slice(after.length - suffix), before.slice(to), `${label}: text after the node is unchanged`);
            const result = await parse(after);
            assert.deepEqual(result.diagnostics.filter((d) => d.severity === 'error').map((d) => `${d.code} ${d.message}`), [], `${label}: no errors`);
            const node = getAt(result.document, spec.node);
            assert.ok(node, `${label}: the node is still there`);
            assert.deepEqual(node.span, [from, after.length - suffix], `${label}: the node is exactly the changed text`);
            spec.check(node, drop);
            if (spec.model) spec.model(result.document);
            // The store's model is the parse of its text; the drag is one undo step.
            assert.deepEqual(await state(() => window.setplayEditor.store.getState().model), result.document, `${label}: the store holds the parsed model`);
            assert.equal(await state(() => window.setplayEditor.store.getState().undoDepth), undoDepth + 1, `${label}: one undo step`);
            await page.locator('#btn-undo').click();
            await page.waitForFunction((b) => window.setplayEditor.store.getState().text === b, before);
          }
        });
      }
    }
    assert.deepEqual(errors, [], 'no uncaught page errors');
  } finally {
    await browser.close();
    await server.stop();
    rmSync(library, { recursive: true, force: true });
  }
});
