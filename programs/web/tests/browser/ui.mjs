// Browser tests of issue 11's page-level fixes: smaller windows, the step graph, conflicts
// that keep both versions, downloads and links, and a server that goes away. Usage:
//   node programs/web/tests/browser/ui.mjs --setplay build/bin/setplay [--web build/share/setplay/web]
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync, rmSync, cpSync } from 'node:fs';
import { spawnSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { randomBytes } from 'node:crypto';
import { launchBrowser, centerOf, freePort, startServer, testPaths } from './harness.mjs';

const { webDir, repo, setplayBin, webRoot, ready } = testPaths(fileURLToPath(import.meta.url));
const fixture = readFileSync(join(webDir, 'tests', 'fixtures', 'thesis_corner.setplay'), 'utf8');
// One token for every start, so that the page's cookie stays good when the server comes back.
const token = randomBytes(24).toString('hex');
const serve = (library, port) => startServer(library, ['--token', token], { port });

// Boxes of the visible elements matching `selector`, in CSS pixels.
const boxesOf = (page, selector) => page.evaluate((sel) => [...document.querySelectorAll(sel)]
  .filter((e) => e.getClientRects().length && getComputedStyle(e).visibility !== 'hidden')
  .map((e) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height, name: e.id || e.className?.baseVal || e.className }; }), selector);
const overlap = (a, b) => a.x < b.x + b.w - 0.5 && b.x < a.x + a.w - 0.5 && a.y < b.y + b.h - 0.5 && b.y < a.y + a.h - 0.5;

test('the editor page: windows, graph, conflicts, downloads, server state', { timeout: 240000 }, async (t) => {
  assert.equal(ready, null, ready);  // a missing binary or bundle is a failed build
  const library = mkdtempSync(join(tmpdir(), 'setplay-ui-'));
  const file = join(library, 'thesis_corner.setplay');
  writeFileSync(file, fixture);
  cpSync(join(webDir, 'tests', 'fixtures', 'regions_demo.setplay'), join(library, 'regions_demo.setplay'));
  const port = await freePort();
  let server = await serve(library, port);
  const url = `http://127.0.0.1:${port}/?token=${token}`;
  const browser = await launchBrowser();
  await browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(url).origin });
  const page = browser.context.pages()[0] || await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  const state = (fn) => page.evaluate(fn);
  const textOf = () => state(() => window.setplayEditor.store.getState().text);
  const waitModel = () => page.waitForFunction(() => {
    const s = window.setplayEditor?.store.getState();
    return s && s.model && s.modelVersion === s.version && !s.parsePending;
  }, null, { timeout: 20000 });
  const openedFile = () => state(() => window.setplayEditor.store.getState().file.name);

  try {
    await t.test('the bundle comes compressed, and a link names the open file', async () => {
      const encodings = {};
      page.on('response', (r) => { const p = new URL(r.url()).pathname; if (p === '/app.js') encodings[p] = r.headers()['content-encoding']; });
      await page.goto(url + '#file=thesis_corner');
      await waitModel();
      assert.ok(['br', 'gzip'].includes(encodings['/app.js']), 'app.js is one of the bundler\'s copies: ' + encodings['/app.js']);
      assert.equal(await openedFile(), 'thesis_corner');
      // Opening another file writes its name into the address; a reload opens it again.
      await page.locator('.files button.file[data-name="regions_demo"]').click();
      await page.waitForFunction(() => location.hash === '#file=regions_demo');
      await page.reload();
      await waitModel();
      assert.equal(await openedFile(), 'regions_demo');
      // A shared link to a file: the hash alone, as a new page load sees it.
      await page.goto('about:blank');
      await page.goto(url + '#file=thesis_corner');
      await waitModel();
      assert.equal(await openedFile(), 'thesis_corner');
    });

    await t.test('usable at 1024x700 and at 800 px wide', async () => {
      for (const viewport of [{ width: 1024, height: 700 }, { width: 800, height: 600 }]) {
        await page.setViewportSize(viewport);
        await page.waitForTimeout(200);
        const scroll = await state(() => ({ w: document.documentElement.scrollWidth, h: document.documentElement.scrollHeight }));
        assert.ok(scroll.w <= viewport.width, `no horizontal overflow at ${viewport.width}: ${scroll.w}`);
        const panes = viewport.width < 900 ? ['center', 'left', 'right'] : [null];
        for (const pane of panes) {
          if (pane) await page.locator(`#pane-tabs button[data-pane="${pane}"]`).click();
          const panels = await boxesOf(page, '.layout > * > .panel');
          assert.ok(panels.length >= (pane ? 1 : 6), `panels shown at ${viewport.width} (${pane}): ${panels.length}`);
          for (const p of panels) {
            assert.ok(p.x >= 0 && p.x + p.w <= viewport.width + 0.5, `${p.name} inside the width at ${viewport.width}: ${JSON.stringify(p)}`);
            assert.ok(p.w >= 150, `${p.name} is not squeezed at ${viewport.width}: ${p.w}`);
          }
          for (let i = 0; i < panels.length; i++) for (let k = i + 1; k < panels.length; k++) {
            assert.ok(!overlap(panels[i], panels[k]), `${panels[i].name} and ${panels[k].name} overlap at ${viewport.width}`);
          }
          // What a panel draws stays inside it (the field is not cut by the panel below).
          const inside = await page.evaluate(() => [...document.querySelectorAll('.panel')].filter((p) => p.getClientRects().length)
            .flatMap((p) => { const r = p.getBoundingClientRect(); return [...p.querySelectorAll(':scope > svg, :scope > div > svg.field, .preview-status')]
              .map((c) => c.getBoundingClientRect()).filter((c) => c.height > 0 && (c.bottom > r.bottom + 1 || c.right > r.right + 1)).map(() => p.id || p.className); }));
          assert.deepEqual(inside, [], `content spills out of panels at ${viewport.width}`);
          const buttons = await boxesOf(page, '.topbar button, .topbar select, .topbar summary');
          for (const b of buttons) assert.ok(b.x >= 0 && b.x + b.w <= viewport.width + 0.5 && b.y >= 0, `top bar control on screen at ${viewport.width}: ${JSON.stringify(b)}`);
          await page.screenshot({ path: join(tmpdir(), `setplay-ui-${viewport.width}-${pane || 'all'}.png`) });
        }
        if (viewport.width < 900) {
          await page.locator('#pane-tabs button[data-pane="right"]').click();
          assert.ok(await page.locator('#text .cm-editor').isVisible(), 'the text pane shows on its tab');
          await page.locator('#pane-tabs button[data-pane="center"]').click();
          assert.ok(await page.locator('#field svg.field').isVisible(), 'the field shows on its tab');
        }
      }
      await page.setViewportSize({ width: 1440, height: 900 });
    });

    await t.test('the step graph labels its edges, keeps pills apart, follows the preview and keeps the last good graph', async () => {
      await waitModel();
      const labels = await page.locator('.graph .pill text').allTextContents();
      assert.ok(labels.some((l) => /canPassPl|bowner|canShoot|playm/.test(l)), 'condition summaries on the edges: ' + labels.join(' | '));
      const pills = await boxesOf(page, '.graph .pill rect');
      const nodes = await boxesOf(page, '.graph .node rect');
      assert.ok(pills.length >= 3);
      for (let i = 0; i < pills.length; i++) {
        for (let k = i + 1; k < pills.length; k++) assert.ok(!overlap(pills[i], pills[k]), 'two pills overlap');
        for (const n of nodes) assert.ok(!overlap(pills[i], n), 'a pill overlaps a step');
      }
      // During a preview, the step the frame is in is marked.
      await page.locator('button', { hasText: 'Run preview' }).click();
      await page.locator('.badge.outcome').waitFor({ timeout: 30000 });
      // Pause if it still plays: since the outcome shows from its cycle on, the playback may
      // reach its end between a look at the button and a click on it.
      await page.locator('.player-controls button[aria-label="Pause"]').click({ timeout: 1000 }).catch(() => {});
      const stepOfFrame = () => state(() => { const st = window.setplayEditor.store.getState(); return window.setplayEditor.player.getFrame(st)?.step ?? null; });
      const last = await state(() => window.setplayEditor.store.getState().preview.frames - 1);
      for (const at of [1, Math.floor(last / 2), last]) {
        await page.locator('.player-controls input[type=range]').fill(String(at));
        await page.waitForTimeout(120);
        const step = await stepOfFrame();
        if (step == null) continue;
        const active = await page.locator('.graph .node.active').evaluateAll((els) => els.map((e) => e.getAttribute('aria-label')));
        assert.equal(active.length, 1, `one active step at frame ${at}`);
        assert.match(active[0], new RegExp(`^Step ${step},`));
      }
      await page.locator('button', { hasText: 'Edit view' }).click();
      // A syntax error: the graph keeps its steps, dimmed.
      const count = await page.locator('.graph .node').count();
      await page.evaluate(() => { const { store } = window.setplayEditor; const t = store.getState().text; store.dispatch({ changes: [{ from: t.indexOf(':steps'), to: t.indexOf(':steps'), insert: ')) (' }], annotations: { origin: 'input' } }); });
      await page.waitForFunction(() => document.querySelector('svg.graph')?.classList.contains('stale'), null, { timeout: 10000 });
      assert.equal(await page.locator('.graph .node').count(), count, 'the last good graph stays');
      assert.ok(await page.locator('.graph-note').isVisible());
      await page.locator('#btn-undo').click();
      await page.waitForFunction(() => !document.querySelector('svg.graph')?.classList.contains('stale'), null, { timeout: 10000 });
      assert.equal(await textOf(), fixture);
    });

    await t.test('downloads: the text, the clipboard, the figure as SVG and PNG', async () => {
      await waitModel();
      const take = async (button) => {
        await page.locator('#download-menu summary').click();
        const download = page.waitForEvent('download');
        await page.locator(button).click();
        const d = await download;
        return { name: d.suggestedFilename(), bytes: readFileSync(await d.path()) };
      };
      const text = await take('#btn-download-text');
      assert.equal(text.name, 'thesis_corner.setplay');
      assert.equal(text.bytes.toString('utf8'), fixture);
      const svg = await take('#btn-download-svg');
      assert.equal(svg.name, 'thesis_corner.svg');
      assert.match(svg.bytes.toString('utf8'), /<svg[\s\S]*<\/svg>\s*$/);
      const png = await take('#btn-download-png');
      assert.equal(png.name, 'thesis_corner.png');
      assert.deepEqual([...png.bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'a PNG');
      assert.ok(png.bytes.length > 5000, 'a picture, not an empty canvas: ' + png.bytes.length);
      await page.locator('#download-menu summary').click();
      await page.locator('#btn-copy-text').click();
      await page.waitForFunction(() => /clipboard/.test(document.getElementById('toast').textContent));
      assert.equal(await page.evaluate(() => navigator.clipboard.readText()), fixture);
    });

    await t.test('a conflict shows both versions and offers three ways out', async () => {
      await waitModel();
      const edit = (from, to) => page.evaluate(([a, b]) => { const { store } = window.setplayEditor; const t = store.getState().text; const i = t.indexOf(a); store.dispatch({ changes: [{ from: i, to: i + a.length, insert: b }] }); }, [from, to]);
      await edit(':waitTime 15', ':waitTime 25');
      const mine = await textOf();
      const theirs = fixture.replace('simpleCorner', 'diskCorner');
      writeFileSync(file, theirs);
      await page.locator('#conflict .conflict-diff').waitFor({ timeout: 10000 });
      const diff = await page.locator('#conflict .conflict-diff').textContent();
      assert.match(diff, /waitTime 25/, 'my side');
      assert.match(diff, /diskCorner/, 'the disk side');
      // Take the disk's: the text is the disk's, and undo brings mine back.
      await page.locator('#conflict button', { hasText: "Take the disk's" }).click();
      await page.waitForFunction((t) => window.setplayEditor.store.getState().text === t, theirs);
      assert.ok(await page.locator('#conflict').isHidden());
      await page.locator('#btn-undo').click();
      await page.waitForFunction((t) => window.setplayEditor.store.getState().text === t, mine);
      // Save: a conflict again? No: the disk version was taken, so mine is saved over it.
      await page.keyboard.press('Control+s');
      await page.waitForFunction(() => document.querySelector('#file-state').textContent === 'saved', null, { timeout: 10000 });
      assert.equal(readFileSync(file, 'utf8'), mine);
      // Save mine as a copy: a new file with my text; the disk version stays.
      await edit(':waitTime 25', ':waitTime 35');
      const mine2 = await textOf();
      writeFileSync(file, theirs);
      await page.locator('#conflict button', { hasText: 'Save mine as a copy' }).waitFor({ timeout: 10000 });
      await page.locator('#conflict button', { hasText: 'Save mine as a copy' }).click();
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.name === 'thesis_corner_mine', null, { timeout: 10000 });
      assert.equal(readFileSync(join(library, 'thesis_corner_mine.setplay'), 'utf8'), mine2);
      assert.equal(readFileSync(file, 'utf8'), theirs);
      await page.waitForFunction(() => location.hash === '#file=thesis_corner_mine');
      // Deleted on disk: said so, with the file's name.
      await edit(':waitTime 35', ':waitTime 45');
      rmSync(join(library, 'thesis_corner_mine.setplay'));
      await page.locator('#conflict', { hasText: 'deleted on disk' }).waitFor({ timeout: 10000 });
      const banner = await page.locator('#conflict').textContent();
      assert.match(banner, /thesis_corner_mine\.setplay was deleted on disk/);
      assert.doesNotMatch(banner, /null|undefined/);
      await page.locator('#conflict button', { hasText: 'create it again' }).click();
      await page.waitForFunction(() => document.querySelector('#file-state').textContent === 'saved', null, { timeout: 10000 });
      assert.equal(readFileSync(join(library, 'thesis_corner_mine.setplay'), 'utf8'), await textOf());
    });

    await t.test('placing and picking: free spots, players before the ball, repeated clicks cycle', async () => {
      // A kick-off: the kicker on the centre spot, the ball beside it, a second role on the bench.
      writeFileSync(join(library, 'kickoff_bench.setplay'), `(setplay :name kickoffBench :id 3 :invertible false
  :players (list (playerRole :roleName kicker) (playerRole :roleName mate))
  :steps (seq
    (step :id 0 :waitTime 5 :abortTime 60
      :participants (list (at kicker (pt :x 0 :y 0)) mate)
      :condition (playm ko_our) :leadPlayer kicker
      :transitions (list (finish :condition (bowner :players mate)
        :directives (list (do :players kicker :actions (bto :players mate))))))))
`);
      await page.goto('about:blank');
      await page.goto(url + '#file=kickoff_bench');
      await waitModel();
      const spotOf = (role) => page.evaluate((r) => {
        const st = window.setplayEditor.store.getState();
        const part = st.model.setplays[0].steps[0].participants.find((p) => p.player.role === r);
        return part.at ? part.at.point || part.at : null;
      }, role);
      // The bench player enters by an arrow key: not on the kicker, not on the ball.
      await page.locator('.field .player[data-role="mate"]').focus();
      await page.keyboard.press('ArrowRight');
      await page.waitForFunction(() => /at mate \(pt/.test(window.setplayEditor.store.getState().text), null, { timeout: 10000 });
      await waitModel();
      const mate = await spotOf('mate');
      // Two player diameters of this field (an MSL pitch here: the coordinates fit it).
      const gap = await state(() => { const st = window.setplayEditor.store.getState(); return 4 * 1.6 * st.profiles.profiles.get(st.profileName).length / 105; });
      assert.ok(Math.hypot(mate.x, mate.y) >= gap - 1e-9, `the new player keeps ${gap} m off the kicker: ` + JSON.stringify(mate));
      // Two opponents: each on a spot of its own.
      // Two quick clicks: both count (scenario edits go one after the other).
      await page.locator('button', { hasText: '+ Opponent' }).click();
      await page.locator('button', { hasText: '+ Opponent' }).click();
      await page.waitForFunction(() => window.setplayEditor.store.getState().scenario.opponents.length >= 2, null, { timeout: 10000 });
      const opponents = await state(() => window.setplayEditor.store.getState().scenario.opponents);
      assert.equal(opponents.length, 2);
      assert.ok(Math.hypot(opponents[0].x - opponents[1].x, opponents[0].y - opponents[1].y) >= gap - 1e-9, JSON.stringify(opponents));
      // The ball dragged onto the kicker: a click there picks the kicker, the next the ball.
      // The field redraws after each change: wait until the element is there and drawn.
      const center = (sel) => centerOf(page, sel);
      await waitModel();
      const ball = await center('.field .ball');
      const kicker = await center('.field .player[data-role="kicker"] circle.body');
      await page.mouse.move(ball.x, ball.y);
      await page.mouse.down();
      for (let i = 1; i <= 10; i++) { await page.mouse.move(ball.x + (kicker.x - ball.x) * i / 10, ball.y + (kicker.y - ball.y) * i / 10); await page.waitForTimeout(16); }
      await page.mouse.up();
      const placedBall = await state(() => window.setplayEditor.store.getState().scenario.ball);
      assert.ok(placedBall && Math.hypot(placedBall.x, placedBall.y) < 1, 'the ball is on the kicker: ' + JSON.stringify(placedBall));
      const picked = () => state(() => window.setplayEditor.store.getState().selection.item);
      await page.mouse.move(kicker.x + 8, kicker.y + 8);
      await page.mouse.click(kicker.x, kicker.y);
      assert.equal((await picked()).type, 'participant', 'a player before the ball');
      await page.mouse.click(kicker.x, kicker.y);
      assert.equal((await picked()).type, 'ball', 'the second click, the ball under it');
      await page.mouse.click(kicker.x, kicker.y);
      assert.equal((await picked()).type, 'participant', 'and round again');
      assert.equal(await state(() => window.setplayEditor.store.getState().scenario.ball.x), placedBall.x, 'clicks move nothing');
      await page.goto('about:blank');
      await page.goto(url + '#file=thesis_corner');
      await waitModel();
    });

    // Each of the following starts from a fresh page, whatever the one before left.
    const freshPage = async () => {
      await page.goto('about:blank');
      await page.goto(url + '#file=thesis_corner');
      await waitModel();
    };

    await t.test('a file built in the editor passes setplay fmt --check', async () => {
      await freshPage();
      await page.locator('button', { hasText: '+ New' }).click();
      await page.locator('dialog.name-dialog input').fill('built_here');
      await page.locator('dialog.name-dialog button[type=submit]').click();
      await page.waitForFunction(() => window.setplayEditor.store.getState().file.name === 'built_here', null, { timeout: 10000 });
      await waitModel();
      await page.locator('#graph button', { hasText: '+ Step' }).click();
      await waitModel();
      await page.locator('#graph button', { hasText: '+ Finish' }).click();
      await waitModel();
      await page.locator('.field .player').first().focus();
      for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+ArrowRight');
      await waitModel();
      await page.keyboard.press('Control+s');
      await page.waitForFunction(() => document.querySelector('#file-state').textContent === 'saved', null, { timeout: 10000 });
      const saved = join(library, 'built_here.setplay');
      const check = spawnSync(setplayBin, ['fmt', '--check', saved], { encoding: 'utf8' });
      assert.equal(check.status, 0, 'fmt --check: ' + check.stdout + check.stderr + '\n' + readFileSync(saved, 'utf8'));
      assert.equal(readFileSync(saved, 'utf8'), await textOf());
      // A file laid out by hand keeps its layout: only the edit changes.
      await page.goto('about:blank');
      await page.goto(url + '#file=regions_demo');
      await waitModel();
      const before = await textOf();
      await page.locator('.field .player').first().focus();
      await page.keyboard.press('ArrowUp');
      await page.waitForFunction((t) => window.setplayEditor.store.getState().text !== t, before);
      await waitModel();
      const edited = await textOf();
      await page.keyboard.press('Control+s');
      await page.waitForFunction(() => document.querySelector('#file-state').textContent === 'saved', null, { timeout: 10000 });
      assert.equal(readFileSync(join(library, 'regions_demo.setplay'), 'utf8'), edited);
      await page.goto('about:blank');
      await page.goto(url + '#file=thesis_corner');
      await waitModel();
    });

    await t.test('with the server down the page says so, keeps the text, and recovers', async () => {
      await freshPage();
      await server.stop();
      const before = await textOf();
      await page.locator('.graph .node[data-step="1"]').click();
      await page.locator('.field .player[data-role="receiver"]').focus();
      await page.keyboard.press('ArrowUp');
      await page.locator('#server-status').waitFor({ state: 'visible', timeout: 10000 });
      assert.match(await page.locator('#server-status').textContent(), /Server unreachable/);
      assert.equal(await textOf(), before, 'nothing was half-applied');
      server = await serve(library, port);
      await page.locator('#server-status').waitFor({ state: 'hidden', timeout: 10000 });
      await page.keyboard.press('ArrowUp');
      await page.waitForFunction((t) => window.setplayEditor.store.getState().text !== t, before, { timeout: 10000 });
    });

    assert.deepEqual(errors, [], 'no page errors');
  } finally {
    await browser.close();
    await server.stop();
    rmSync(library, { recursive: true, force: true });
  }
});
