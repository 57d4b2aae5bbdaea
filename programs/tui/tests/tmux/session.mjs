// The tmux harness of the terminal editor's end-to-end tests: `setplay tui` in a detached
// session on a private socket, keys and mouse bytes in with send-keys, the screen back
// with capture-pane. SETPLAY_BIN comes from ctest. Not a test file itself.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const BIN = process.env.SETPLAY_BIN;
const sockets = [];
const folders = [];
let counter = 0;

// The screen cell of a text on the screen (0-based), for mouse events; `columns` limits
// the search to each line's first columns (one pane of several).
export function cellOf(screen, text, columns = Infinity) {
  const lines = screen.split('\n');
  for (let y = 0; y < lines.length; ++y) {
    const x = [...lines[y]].slice(0, columns).join('').indexOf(text);
    if (x >= 0) return { x: [...lines[y].slice(0, x)].length, y };
  }
  assert.fail(`${text} not on the screen:\n${screen}`);
}

// An X10 mouse report (what ncurses reads after enabling the mouse): button 0 pressed,
// 32 a motion with it held, 3 the release.
export const mouse = (button, x, y) => [0x1b, 0x5b, 0x4d, 32 + button, 32 + x + 1, 32 + y + 1];

// Kills every tmux server started and removes every scratch folder (call it in `after`).
export function cleanUp() {
  for (const socket of sockets.splice(0)) {
    try { execFileSync('tmux', ['-L', socket, 'kill-server'], { stdio: 'ignore' }); } catch { /* already gone */ }
  }
  for (const folder of folders.splice(0)) fs.rmSync(folder, { recursive: true, force: true });
}

// A fresh folder holding `files` ({name: text}), removed by cleanUp.
export function scratchFolder(prefix, files) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), prefix));
  folders.push(dir);
  for (const [name, text] of Object.entries(files)) fs.writeFileSync(path.join(dir, name), text);
  return dir;
}

// Starts `setplay tui ARGS` in a fresh tmux server; returns its handle.
export function start(args, { cols = 120, rows = 40, env = {} } = {}) {
  const socket = `setplay-tui-${process.pid}-${++counter}`;
  sockets.push(socket);
  const environment = { LC_ALL: 'C.UTF-8', ...env };
  const envArgs = Object.entries(environment).map(([k, v]) => `${k}=${v}`);
  execFileSync('tmux', ['-L', socket, '-f', '/dev/null', 'new-session', '-d', '-s', 't', '-x', String(cols), '-y', String(rows),
    'env', '-u', 'NO_COLOR', ...envArgs, BIN, 'tui', ...args]);
  execFileSync('tmux', ['-L', socket, 'set-option', '-t', 't', 'remain-on-exit', 'on']);
  const session = {
    socket,
    capture: () => execFileSync('tmux', ['-L', socket, 'capture-pane', '-p', '-t', 't'], { encoding: 'utf8' }),
    keys: (...keys) => execFileSync('tmux', ['-L', socket, 'send-keys', '-t', 't', ...keys]),
    type: (text) => execFileSync('tmux', ['-L', socket, 'send-keys', '-t', 't', '-l', text]),
    bytes: (bytes) => execFileSync('tmux', ['-L', socket, 'send-keys', '-t', 't', '-H', ...bytes.map((b) => b.toString(16))]),
    dead: () => execFileSync('tmux', ['-L', socket, 'display-message', '-p', '-t', 't', '#{pane_dead}'], { encoding: 'utf8' }).trim() === '1',
    async waitFor(pattern, timeout = 5000) {
      const end = Date.now() + timeout;
      let screen = '';
      while (Date.now() < end) {
        screen = session.capture();
        if (typeof pattern === 'string' ? screen.includes(pattern) : pattern.test(screen)) return screen;
        await new Promise((resolve) => setTimeout(resolve, 50));
      }
      assert.fail(`timed out waiting for ${pattern}; the screen:\n${screen}`);
    },
    // The screen once it stops changing (two captures 100 ms apart alike) and the pane
    // reports mouse buttons: what a user sees before reaching for the mouse. On a loaded
    // machine the first capture can hold a screen still being drawn.
    async settled(timeout = 5000) {
      const end = Date.now() + timeout;
      let before = session.capture();
      while (Date.now() < end) {
        await new Promise((resolve) => setTimeout(resolve, 100));
        const now = session.capture();
        if (now === before && session.modes().split(' ')[2] === '1') return now;
        before = now;
      }
      assert.fail(`the screen did not settle:\n${before}`);
    },
    // The terminal state tmux tracks for the pane: alternate screen, cursor, mouse reporting.
    modes: () => execFileSync('tmux', ['-L', socket, 'display-message', '-p', '-t', 't',
      '#{alternate_on} #{cursor_flag} #{mouse_button_flag} #{mouse_standard_flag}'], { encoding: 'utf8' }).trim(),
    pid: () => Number(execFileSync('tmux', ['-L', socket, 'display-message', '-p', '-t', 't', '#{pane_pid}'], { encoding: 'utf8' })),
    stop: () => execFileSync('tmux', ['-L', socket, 'kill-server']),
  };
  return session;
}

