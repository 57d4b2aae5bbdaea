// Web benchmark (prints figures; not a test). Needs a built `setplay` and its web bundle:
//   node tools/bench/web_bench.mjs [--setplay build/bin/setplay] [--web build/share/setplay/web] [--drag-only]
// Measures, all against loopback:
//  1. drag-to-text latency in Chromium on a 20-step setplay (pointermove -> new text in
//     the store), target <= 16 ms: a placed player and a player dragged from the bench,
//     with synthetic pointer events (one per frame), and a placed player with real mouse
//     events from Playwright, one every 16 ms (a move superseded by a later one before
//     its text was written counts as skipped);
//  2. POST /api/parse latency with 50 concurrent clients (p50, p99), target p99 <= 5 ms;
//  3. preview stream delivery to 20 concurrent clients, frames/s each, target >= 30;
//  4. total page weight before compression, target <= 600 KB;
//  5. the live preview (issue 26): drag-to-text with it on and off, edit -> overlay drawn
//     (p50, p99; target 100 ms), and the cold open.
import { mkdtempSync, writeFileSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, '..', '..');
const arg = (name, fallback) => { const i = process.argv.indexOf('--' + name); return i > 0 ? process.argv[i + 1] : fallback; };
process.env.SETPLAY_BIN = resolve(arg('setplay', join(repo, 'build', 'bin', 'setplay')));
process.env.SETPLAY_WEB = resolve(arg('web', join(repo, 'build', 'share', 'setplay', 'web')));
if (!existsSync(process.env.SETPLAY_BIN) || !existsSync(join(process.env.SETPLAY_WEB, 'app.js'))) {
  console.error('web_bench: needs build/bin/setplay and build/share/setplay/web (run make)');
  process.exit(1);
}
const { startServer, launchBrowser } = await import(join(repo, 'programs', 'web', 'tests', 'browser', 'harness.mjs'));

const quantile = (sorted, q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
const summary = (values) => {
  const s = values.slice().sort((a, b) => a - b);
  return { n: s.length, p50: quantile(s, 0.5), p99: quantile(s, 0.99), max: s[s.length - 1], mean: s.reduce((a, b) => a + b, 0) / s.length };
};
const ms = (v) => v.toFixed(2) + ' ms';

// A 20-step setplay: a chain of passes between four roles, each step with positions,
// and a fifth role (sub) that every step lists without a position (on the bench).
function twentySteps() {
  const roles = ['taker', 'wing', 'pivot', 'striker'];
  let out = '; benchmark setplay: 20 steps\n(setplay :name bench20 :id 9 :invertible false\n  :players (list '
    + [...roles, 'sub'].map((r) => `(playerRole :roleName ${r})`).join(' ') + ')\n  :steps (seq\n';
  for (let i = 0; i < 20; i++) {
    const from = roles[i % 4], to = roles[(i + 1) % 4];
    const parts = roles.map((r, k) => `(at ${r} (pt :x ${10 + k * 8 + (i % 5)} :y ${-20 + k * 12 + (i % 3)}))`).concat('sub').join('\n                          ');
    const next = i < 19 ? `(nextStep :id ${i + 1}\n          :condition (canPassPl :from ${from} :to ${to})\n          :directives (list (do :players ${from} :actions (bto :players ${to}))))`
      : `(finish :condition (canShoot :players ${from})\n          :directives (list (do :players ${from} :actions (shoot))))`;
    out += `    (step :id ${i} :waitTime 5 :abortTime 60\n      :participants (list ${parts})\n      :leadPlayer ${from}\n      :transitions (list\n        ${next}))\n`;
  }
  return out + '))\n';
}

const library = mkdtempSync(join(tmpdir(), 'setplay-bench-'));
const text = twentySteps();
writeFileSync(join(library, 'bench20.setplay'), text);
// Its own scenario: the live estimate draws these variations for the field's scenario.
writeFileSync(join(library, 'bench20.scenario.json'), JSON.stringify({ profile: 'rcss2d',
  variations: { kickNoise: { kickDirectionDeg: 4, kickSpeedFraction: 0.05 }, ourJitter: 0.5 } }));
const server = await startServer(library);
const base = server.origin.replace(/\/$/, '');
const results = {};

try {
  // ---------------------------------------------------------------- 4. page weight
  // ---------------------------------------------------------------- 1. drag latency
  const browser = await launchBrowser();
  try {
    const page = browser.context.pages()[0] || await browser.context.newPage();
    const weights = { static: 0, api: 0, files: [] };
    page.on('response', async (res) => {
      try {
        const body = await res.body();
        const url = new URL(res.url());
        if (url.pathname.startsWith('/api/')) weights.api += body.length;
        else { weights.static += body.length; weights.files.push([url.pathname, body.length]); }
      } catch { /* streams */ }
    });
    await page.goto(server.url + '&file=bench20');
    await page.waitForFunction(() => { const s = window.setplayEditor?.store.getState(); return s?.model && s.modelVersion === s.version; }, null, { timeout: 20000 });
    // Cold open: navigation start -> the model of the text in the page (a fresh profile).
    results.coldOpen = await page.evaluate(() => performance.now());
    await page.waitForTimeout(500);
    // Snapshot before the drag, which sends its own API requests.
    results.pageWeight = { static: weights.static, api: weights.api, files: weights.files.slice() };

    const settled = () => page.waitForFunction(() => { const s = window.setplayEditor.store.getState(); return s.model && s.modelVersion === s.version && !s.parsePending; }, null, { timeout: 20000 });
    const undoAll = async () => {
      await page.evaluate(async () => {
        const { store } = window.setplayEditor;
        while (store.getState().undoDepth) { document.getElementById('btn-undo').click(); await new Promise((r) => setTimeout(r, 0)); }
      });
      await settled();
    };
    // Synthetic pointer events, one per frame; latency = pointermove -> text in the store.
    const syntheticDrag = (role) => page.evaluate(async (role) => {
      const { store } = window.setplayEditor;
      store.dispatch({ effects: window.setplayEditor.effects.setSelection.of({ step: 10, transition: null, item: null }) });
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const svg = document.querySelector('svg.field');
      const target = svg.querySelector(`.player[data-role="${role}"]`);
      const m = svg.getScreenCTM();
      const toScreen = (x, y) => new DOMPoint(x, y).matrixTransform(m);
      const box = target.getBoundingClientRect();
      const start = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
      const opts = (p) => ({ bubbles: true, pointerId: 1, clientX: p.x, clientY: p.y, isPrimary: true, button: 0, buttons: 1 });
      target.dispatchEvent(new PointerEvent('pointerdown', opts(start)));
      const out = [];
      for (let i = 1; i <= 200; i++) {
        const field = { x: -20 + (i % 40), y: -10 + ((i * 7) % 20) };
        const p = toScreen(field.x, field.y);
        const before = store.getState().text;
        const t0 = performance.now();
        const changed = new Promise((resolve) => {
          const un = store.subscribe((s) => { if (s.text !== before) { un(); resolve(performance.now()); } });
          setTimeout(() => { un(); resolve(null); }, 1000);
        });
        svg.dispatchEvent(new PointerEvent('pointermove', opts(p)));
        const t1 = await changed;
        if (t1 !== null) out.push(t1 - t0);
        // Let the browser paint between moves, as a real drag does.
        await new Promise((r) => requestAnimationFrame(r));
      }
      svg.dispatchEvent(new PointerEvent('pointerup', opts(start)));
      return out;
    }, role);
    // With the live preview on (the default) and off, in the same run.
    results.drag = summary(await syntheticDrag('pivot'));
    await undoAll();
    await page.evaluate(() => window.setplayEditor.player.setLive(false));
    results.dragLiveOff = summary(await syntheticDrag('pivot'));
    await undoAll();
    await page.evaluate(() => window.setplayEditor.player.setLive(true));
    // Edit -> overlay: an arrow key on a player, then the live answer for that text drawn.
    results.overlay = summary(await page.evaluate(async () => {
      const { store } = window.setplayEditor;
      store.dispatch({ effects: window.setplayEditor.effects.setSelection.of({ step: 10, transition: null, item: null }) });
      await new Promise((r) => setTimeout(r, 300));
      const out = [];
      for (let i = 0; i < 60; i++) {
        const el = document.querySelector('svg.field .player[data-role="pivot"]');
        el.focus();
        const before = store.getState().version;
        // From the text's change (the edit engine's answer in the store) to the live
        // answer for that text drawn on the next frame.
        let t0 = null;
        const t1 = new Promise((resolve) => {
          const check = (s) => s.version > before && s.live?.result && s.live.version === s.version;
          const done = () => requestAnimationFrame(() => resolve(performance.now()));
          const un = store.subscribe((s) => {
            if (t0 === null && s.version > before) t0 = performance.now();
            if (check(s)) { un(); done(); }
          });
          setTimeout(() => { un(); resolve(null); }, 3000);
        });
        el.dispatchEvent(new KeyboardEvent('keydown', { key: i % 2 ? 'ArrowLeft' : 'ArrowRight', bubbles: true }));
        const at = await t1;
        if (at !== null && t0 !== null) out.push(at - t0);
        await new Promise((r) => setTimeout(r, 150));
      }
      return out;
    }));
    results.overlayServer = await page.evaluate(() => window.setplayEditor.store.getState().live?.result?.ms);
    await undoAll();
    results.dragBench = summary(await syntheticDrag('sub'));
    results.dragBenchText = await page.evaluate(() => window.setplayEditor.store.getState().text);
    await undoAll();

    // Real mouse events, one every 16 ms, through points with .5 coordinates (the file has
    // none, so a point's text tells which move it came from).
    const path = await page.evaluate(async () => {
      const { store } = window.setplayEditor;
      store.dispatch({ effects: window.setplayEditor.effects.setSelection.of({ step: 10, transition: null, item: null }) });
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const svg = document.querySelector('svg.field');
      const m = svg.getScreenCTM();
      const box = svg.querySelector('.player[data-role="pivot"] circle.body').getBoundingClientRect();
      const field = Array.from({ length: 200 }, (_, i) => ({ x: -20.5 + (i % 40), y: -9.5 + ((i * 7) % 19) }));
      window.__moves = [];
      window.__texts = [];
      // Chromium may merge moves within a frame, so each event records its own point.
      const snap = (v) => Number((Math.round(v / 0.5) * 0.5).toFixed(6)) + 0;
      svg.addEventListener('pointermove', (e) => {
        if (!e.buttons) return;
        const q = new DOMPoint(e.clientX, e.clientY).matrixTransform(svg.getScreenCTM().inverse());
        window.__moves.push([e.timeStamp, `(pt :x ${snap(q.x)} :y ${snap(q.y)})`]);
      }, { capture: true });
      store.subscribe((s, prev) => { if (s.text !== prev.text) window.__texts.push([performance.now(), s.text]); });
      return { start: { x: box.x + box.width / 2, y: box.y + box.height / 2 }, field,
        screen: field.map((p) => { const q = new DOMPoint(p.x, p.y).matrixTransform(m); return { x: q.x, y: q.y }; }) };
    });
    await page.mouse.move(path.start.x, path.start.y);
    await page.mouse.down();
    const t0 = Date.now();
    for (let i = 0; i < path.screen.length; i++) {
      const due = t0 + (i + 1) * 16;
      if (due > Date.now()) await page.waitForTimeout(due - Date.now());
      await page.mouse.move(path.screen[i].x, path.screen[i].y);
    }
    await page.mouse.up();
    await page.waitForTimeout(300);
    const mouse = await page.evaluate(() => {
      const out = [];
      let skipped = 0;
      window.__moves.forEach(([t, needle]) => {
        const hit = window.__texts.find(([tt, text]) => tt >= t && text.includes(needle));
        if (hit) out.push(hit[0] - t); else skipped++;
      });
      return { latencies: out, skipped, moves: window.__moves.length };
    });
    results.dragMouse = { ...summary(mouse.latencies), skipped: mouse.skipped, moves: mouse.moves };
    await undoAll();
  } finally {
    await browser.close();
  }

  if (process.argv.includes('--drag-only')) throw Object.assign(new Error('drag only'), { dragOnly: true });
  // --------------------------------------------------------- 2. parse at 50 clients
  const body = JSON.stringify({ text });
  for (let i = 0; i < 20; i++) await fetch(base + '/api/parse', { method: 'POST', headers: { ...server.auth, 'Content-Type': 'application/json' }, body }).then((r) => r.arrayBuffer());
  const single = [];
  for (let i = 0; i < 200; i++) {
    const t0 = performance.now();
    await fetch(base + '/api/parse', { method: 'POST', headers: { ...server.auth, 'Content-Type': 'application/json' }, body }).then((r) => r.arrayBuffer());
    single.push(performance.now() - t0);
  }
  results.parseSingle = summary(single);
  const clients = 50, perClient = 40, parseTimes = [];
  const started = performance.now();
  await Promise.all(Array.from({ length: clients }, async () => {
    for (let i = 0; i < perClient; i++) {
      const t0 = performance.now();
      const r = await fetch(base + '/api/parse', { method: 'POST', body, headers: { ...server.auth, 'Content-Type': 'application/json' } });
      await r.arrayBuffer();
      if (!r.ok) throw new Error('parse failed ' + r.status);
      parseTimes.push(performance.now() - t0);
    }
  }));
  results.parse = { ...summary(parseTimes), seconds: (performance.now() - started) / 1000, bytes: body.length };

  // ------------------------------------------------ 3. preview stream to 20 clients
  async function streamFrames(rate) {
    const r = await fetch(base + '/api/preview', { method: 'POST', headers: { ...server.auth, 'Content-Type': 'application/json' }, body: JSON.stringify({ text }) });
    if (!r.ok) throw new Error('preview failed ' + r.status + ' ' + (await r.text()));
    const { events } = await r.json();
    const t0 = performance.now();
    const res = await fetch(base + events + `?rate=${rate}`, { headers: server.auth, signal: AbortSignal.timeout(120000) });
    const reader = res.body.getReader();
    const decoder = new TextDecoder();
    let buffer = '', frames = 0, first = null, last = null, done = false;
    while (!done) {
      const { value, done: end } = await reader.read();
      if (end) break;
      buffer += decoder.decode(value, { stream: true });
      let i;
      while ((i = buffer.indexOf('\n\n')) >= 0) {
        const block = buffer.slice(0, i);
        buffer = buffer.slice(i + 2);
        if (/^event: frame$/m.test(block)) { frames++; const now = performance.now(); first ??= now; last = now; }
        if (/^event: (summary|error)$/m.test(block)) done = true;
      }
    }
    reader.cancel().catch(() => {});
    const span = (last - first) / 1000;
    return { frames, fps: span > 0 ? (frames - 1) / span : 0, seconds: (performance.now() - t0) / 1000 };
  }
  for (const rate of [0, 30]) {
    const runs = await Promise.all(Array.from({ length: 20 }, () => streamFrames(rate)));
    const fps = runs.map((r) => r.fps).sort((a, b) => a - b);
    results['preview_rate_' + rate] = { clients: 20, framesEach: runs[0].frames, minFps: fps[0], medianFps: fps[10], maxFps: fps[19] };
  }
} catch (e) {
  if (!e.dragOnly) throw e;
} finally {
  await server.stop();
  rmSync(library, { recursive: true, force: true });
}

const pw = results.pageWeight;
console.log('web_bench (loopback, 2-core machine)');
console.log(`drag-to-text latency, 20-step setplay, live preview on: p50 ${ms(results.drag.p50)}  p99 ${ms(results.drag.p99)}  mean ${ms(results.drag.mean)}  (n=${results.drag.n}; target <= 16 ms)`);
console.log(`  live preview off: p50 ${ms(results.dragLiveOff.p50)}  p99 ${ms(results.dragLiveOff.p99)}  mean ${ms(results.dragLiveOff.mean)}  (n=${results.dragLiveOff.n})`);
console.log(`edit (text changed) -> live overlay drawn (arrow key, 20-step play): p50 ${ms(results.overlay.p50)}  p99 ${ms(results.overlay.p99)}  max ${ms(results.overlay.max)}  (n=${results.overlay.n}; target <= 100 ms; server: preview ${results.overlayServer?.preview} ms, with the estimate ${results.overlayServer?.total} ms)`);
console.log(`cold open (navigation -> model in the page): ${ms(results.coldOpen)}`);
console.log(`  from the bench (synthetic): p50 ${ms(results.dragBench.p50)}  p99 ${ms(results.dragBench.p99)}  mean ${ms(results.dragBench.mean)}  (n=${results.dragBench.n}; participant kept: ${/\(at sub \(pt /.test(results.dragBenchText) ? 'yes' : 'NO'})`);
console.log(`  mouse events every 16 ms: p50 ${ms(results.dragMouse.p50)}  p99 ${ms(results.dragMouse.p99)}  mean ${ms(results.dragMouse.mean)}  (n=${results.dragMouse.n} of ${results.dragMouse.moves} pointermove events, ${results.dragMouse.skipped} superseded)`);
if (process.argv.includes('--drag-only')) process.exit(0);
console.log(`POST /api/parse, 50 concurrent clients x 40 (${results.parse.bytes} B body): p50 ${ms(results.parse.p50)}  p99 ${ms(results.parse.p99)}  max ${ms(results.parse.max)}  (${(results.parse.n / results.parse.seconds).toFixed(0)} req/s; target p99 <= 5 ms)`);
console.log(`POST /api/parse, 1 client x 200: p50 ${ms(results.parseSingle.p50)}  p99 ${ms(results.parseSingle.p99)}`);
for (const rate of [0, 30]) {
  const p = results['preview_rate_' + rate];
  console.log(`preview stream, 20 clients, rate=${rate}: ${p.framesEach} frames each, min ${p.minFps.toFixed(1)} / median ${p.medianFps.toFixed(1)} / max ${p.maxFps.toFixed(1)} frames/s (target >= 30)`);
}
console.log(`page weight before compression: ${(pw.static / 1024).toFixed(1)} KB static (${pw.files.map(([f, n]) => `${f} ${(n / 1024).toFixed(1)} KB`).join(', ')}) + ${(pw.api / 1024).toFixed(1)} KB API at load = ${((pw.static + pw.api) / 1024).toFixed(1)} KB (target <= 600 KB)`);
