// Shared by the browser tests and tools/bench/web_bench.mjs: start `setplay serve` on an
// ephemeral loopback port, and launch Debian's Chromium through playwright-core.
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join, dirname, resolve } from 'node:path';
import { chromium } from 'playwright-core';

export const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

// A free loopback port, so that a server can be stopped and started again on it.
export const freePort = () => new Promise((res, rej) => {
  const probe = createServer();
  probe.once('error', rej);
  probe.listen(0, '127.0.0.1', () => { const { port } = probe.address(); probe.close(() => res(port)); });
});

export async function startServer(library, extra = [], { port = 0 } = {}) {
  const child = spawn(process.env.SETPLAY_BIN, ['serve', '--port', String(port), '--library', library, '--web', process.env.SETPLAY_WEB, ...extra], { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (d) => { stderr += d; });
  const url = await new Promise((resolveUrl, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error('server did not start: ' + stderr)), 15000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = /Setplay editor: (http:\/\/127\.0\.0\.1:\d+\/\?token=[0-9a-f]+)\n/.exec(out);
      if (m) { clearTimeout(timer); resolveUrl(m[1]); }
    });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`server exited with ${code}: ${stderr}`)); });
  });
  // url: the page's address as printed, with ?token=T (the page swaps it for its cookie);
  // origin: "http://127.0.0.1:PORT/" for requests from Node, which send `auth` headers.
  const parsed = new URL(url);
  const token = parsed.searchParams.get('token');
  return { url, origin: parsed.origin + '/', token, auth: { Authorization: `Bearer ${token}` }, child, stop: () => new Promise((r) => { if (child.exitCode !== null) return r(); child.once('exit', r); child.kill('SIGTERM'); }) };
}

export async function launchBrowser() {
  const profile = mkdtempSync(join(tmpdir(), 'setplay-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium', headless: true, args: CHROMIUM_ARGS, viewport: { width: 1440, height: 900 }, acceptDownloads: true,
  });
  return { context, close: async () => { await context.close(); rmSync(profile, { recursive: true, force: true }); } };
}


// The centre of what `selector` draws on `page`, once it is drawn (the field and the graph
// redraw after each change).
export async function centerOf(page, selector) {
  for (let i = 0; i < 50; i++) {
    const b = await page.locator(selector).first().boundingBox().catch(() => null);
    if (b) return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
    await page.waitForTimeout(100);
  }
  throw new Error(`${selector} is not drawn`);
}

// A browser test's paths: the repository, programs/web/, the program and the bundle (from
// --setplay and --web, else the build tree), set for startServer; `ready` is why the test
// cannot run (null when it can).
// A command-line option of the test: --NAME VALUE, else `fallback`.
export const arg = (name, fallback) => { const i = process.argv.indexOf('--' + name); return i > 0 ? process.argv[i + 1] : fallback; };

// The paths every browser test starts from: the repository, the setplay binary (--setplay)
// and the web bundle (--web) of the build folder `build` (build-rcss for the real trials),
// put where startServer finds them, and `ready`: null, or why the test cannot run (a missing
// binary or bundle is a failed build, never a skip).
export function testPaths(testFile, { build = 'build' } = {}) {
  const webDir = resolve(dirname(testFile), '..', '..');
  const repo = resolve(webDir, '..', '..');
  const setplayBin = resolve(arg('setplay', join(repo, build, 'bin', 'setplay')));
  const webRoot = resolve(arg('web', join(repo, build, 'share', 'setplay', 'web')));
  process.env.SETPLAY_BIN = setplayBin;
  process.env.SETPLAY_WEB = webRoot;
  const ready = !existsSync(setplayBin) ? `no setplay binary at ${setplayBin}` : !existsSync(join(webRoot, 'app.js')) ? `no bundle in ${webRoot} (run node programs/web/build.mjs)` : null;
  return { webDir, repo, setplayBin, webRoot, ready };
}

// Resolves once the page's model is the parse of its current text.
export const waitModel = (page, timeout = 20000) => page.waitForFunction(() => {
  const s = window.setplayEditor?.store.getState();
  return s && s.model && s.modelVersion === s.version && !s.parsePending;
}, null, { timeout });
