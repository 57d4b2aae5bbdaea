// Cold open of the editor (prints figures; not a test), run by `make bench`:
//   node tools/bench/web_open_bench.mjs [--setplay build/bin/setplay] [--web build/share/setplay/web] [--runs 5]
//                                 [--baseline OLD/bin/setplay]
// A fresh Chromium profile (empty cache) opens the page on loopback until the editor is
// ready with the first file parsed. Two servers in the same run: one with the bundler's
// compressed copies (app.js.br, .gz: what `setplay serve` ships), and one on a copy of the
// bundle without them (the plain files). With --baseline, a third row: an older `setplay` binary on
// the same bundle, in the same run. Target: <= 1 s; page weight <= 600 KB.
import { mkdtempSync, cpSync, rmSync, readdirSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, '..', '..');
const arg = (name, fallback) => { const i = process.argv.indexOf('--' + name); return i > 0 ? process.argv[i + 1] : fallback; };
process.env.SETPLAY_BIN = resolve(arg('setplay', join(repo, 'build', 'bin', 'setplay')));
const webDir = resolve(arg('web', join(repo, 'build', 'share', 'setplay', 'web')));
const runs = Number(arg('runs', 5));
if (!existsSync(process.env.SETPLAY_BIN) || !existsSync(join(webDir, 'app.js'))) {
  console.error('web_open_bench: needs build/bin/setplay and build/share/setplay/web (run make)');
  process.exit(1);
}
const { startServer, launchBrowser } = await import(join(repo, 'programs', 'web', 'tests', 'browser', 'harness.mjs'));

const library = mkdtempSync(join(tmpdir(), 'setplay-open-'));
for (const f of readdirSync(join(repo, 'setplays')).filter((n) => /\.(setplay|json)$/.test(n))) cpSync(join(repo, 'setplays', f), join(library, f));
const plainWeb = mkdtempSync(join(tmpdir(), 'setplay-web-plain-'));
for (const f of readdirSync(webDir)) if (!/\.(br|gz)$/.test(f)) cpSync(join(webDir, f), join(plainWeb, f));

// One cold open: ms until the editor has parsed its first file, and the bytes on the wire.
async function coldOpen(url) {
  const browser = await launchBrowser();
  try {
    const page = browser.context.pages()[0] || await browser.context.newPage();
    const t0 = Date.now();
    await page.goto(url);
    await page.waitForFunction(() => { const s = window.setplayEditor?.store.getState(); return document.body.classList.contains('ready') && s?.model && s.modelVersion === s.version; }, null, { timeout: 60000, polling: 10 });
    const ms = Date.now() - t0;
    const weight = await page.evaluate(() => {
      const entries = [performance.getEntriesByType('navigation')[0], ...performance.getEntriesByType('resource')]
        .filter((e) => e && !new URL(e.name).pathname.startsWith('/api/'));
      return { transferred: entries.reduce((a, e) => a + e.transferSize, 0), decoded: entries.reduce((a, e) => a + e.decodedBodySize, 0),
        appJs: performance.getEntriesByType('resource').find((e) => e.name.endsWith('/app.js'))?.duration ?? null };
    });
    return { ms, ...weight };
  } finally {
    await browser.close();
  }
}

const median = (values) => values.slice().sort((a, b) => a - b)[Math.floor(values.length / 2)];
try {
  const ours = process.env.SETPLAY_BIN;
  const rows = [['compressed once (the bundle copies)', webDir, ours], ['no compressed copies', plainWeb, ours]];
  if (arg('baseline')) rows.push([`baseline ${arg('baseline')}`, webDir, resolve(arg('baseline'))]);
  for (const [label, web, bin] of rows) {
    process.env.SETPLAY_WEB = web;
    process.env.SETPLAY_BIN = bin;
    const server = await startServer(library);
    try {
      const samples = [];
      for (let i = 0; i < runs; i++) samples.push(await coldOpen(server.url));
      const last = samples[samples.length - 1];
      console.log(`cold open, ${label}: median ${median(samples.map((s) => s.ms))} ms over ${runs} (target <= 1000 ms); ` +
        `app.js ${median(samples.map((s) => s.appJs)).toFixed(0)} ms; ` +
        `on the wire ${(last.transferred / 1024).toFixed(0)} KB, page weight ${(last.decoded / 1024).toFixed(0)} KB (target <= 600 KB)`);
    } finally {
      await server.stop();
    }
  }
} finally {
  rmSync(library, { recursive: true, force: true });
  rmSync(plainWeb, { recursive: true, force: true });
}
