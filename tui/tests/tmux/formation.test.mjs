// `setplay tui` on a strategy file, end to end in real tmux: opened from library mode, the
// ball moved with the keys moves the targets, the selected home moved and saved as that
// one number, and a change on disk not overwritten by a save.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const BIN = process.env.SETPLAY_BIN;
const SOURCE = process.env.SETPLAY_SOURCE_DIR;
const strategy = fs.readFileSync(path.join(SOURCE, 'setplays/cambada_2008.strategy.json'), 'utf8');
const corner = fs.readFileSync(path.join(SOURCE, 'setplays/thesis_corner.setplay'), 'utf8');
const sockets = [];
const folders = [];

after(() => {
  for (const socket of sockets) {
    try { execFileSync('tmux', ['-L', socket, 'kill-server'], { stdio: 'ignore' }); } catch { /* already gone */ }
  }
  for (const folder of folders) fs.rmSync(folder, { recursive: true, force: true });
});

function start(args, { cols = 120, rows = 40 } = {}) {
  const socket = `setplay-formation-${process.pid}-${sockets.length + 1}`;
  sockets.push(socket);
  execFileSync('tmux', ['-L', socket, '-f', '/dev/null', 'new-session', '-d', '-s', 't', '-x', String(cols), '-y', String(rows),
    'env', '-u', 'NO_COLOR', 'LC_ALL=C.UTF-8', BIN, 'tui', ...args]);
  execFileSync('tmux', ['-L', socket, 'set-option', '-t', 't', 'remain-on-exit', 'on']);
  const session = {
    capture: () => execFileSync('tmux', ['-L', socket, 'capture-pane', '-p', '-t', 't'], { encoding: 'utf8' }),
    keys: (...keys) => execFileSync('tmux', ['-L', socket, 'send-keys', '-t', 't', ...keys]),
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
  };
  return session;
}

function library() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'setplay-formation-tui-'));
  folders.push(dir);
  fs.writeFileSync(path.join(dir, 'cambada.strategy.json'), strategy);
  fs.writeFileSync(path.join(dir, 'corner.setplay'), corner);
  return dir;
}

test('a strategy file from library mode: the ball moves the targets, a home moved is saved as that number', async () => {
  const dir = library();
  const file = path.join(dir, 'cambada.strategy.json');
  const tui = start([dir]);
  await tui.waitFor('cambada.strategy.json');
  tui.keys('Enter');  // the first by name
  let screen = await tui.waitFor('formation cambada_2008');
  // With the ball on the centre spot every target is its home: the initials cover the crosses.
  for (const part of ['Priority', '1 striker (St)', 'home (1, 0) -> (1, 0)', 'field msl', 'De']) assert.ok(screen.includes(part), part);
  // The ball 2 m towards the opponent goal and 1 m down: the striker's target follows by 0.6.
  tui.keys('b', 'S-Right', 'S-Right', 'S-Down');
  screen = await tui.waitFor('ball at (2, 1)');
  assert.ok(screen.includes('home (1, 0) -> (2.2, 0.6)'), screen);
  assert.ok(screen.includes('Formation - ball (2, 1)'), screen);
  assert.ok(screen.includes('✕'), 'the targets off their homes show as crosses');
  assert.equal(fs.readFileSync(file, 'utf8'), strategy, 'the ball is not in the file');
  // The defender's home 0.3 m to the right, then saved: only that number changes.
  tui.keys('b', 'Tab', 'Right', 'Right', 'Right');
  await tui.waitFor('defender home to (-5.7, 0)');
  tui.keys('s');
  await tui.waitFor('saved ');
  assert.equal(fs.readFileSync(file, 'utf8'), strategy.replace('"home": [-6.0,  0.0]', '"home": [-5.7,  0.0]'));
  tui.keys('q');
  await new Promise((resolve) => setTimeout(resolve, 300));
  assert.ok(tui.dead(), 'a clean buffer quits at once');
});

test('a strategy file changed on disk is never overwritten by a save', async () => {
  const dir = library();
  const file = path.join(dir, 'cambada.strategy.json');
  const tui = start([file]);
  await tui.waitFor('formation cambada_2008');
  tui.keys('Tab', '+');
  await tui.waitFor('defender to priority 1');
  const theirs = strategy.replace('"coachPeriod": 1.0', '"coachPeriod": 2.0');
  fs.writeFileSync(file, theirs);
  await tui.waitFor('[changed on disk]', 3000);
  tui.keys('s');
  await tui.waitFor('changed on disk since it was read');
  assert.equal(fs.readFileSync(file, 'utf8'), theirs, 'not overwritten');
  tui.keys('w');
  await tui.waitFor('saved ');
  const mine = fs.readFileSync(file, 'utf8');
  assert.ok(mine.includes('"priority": ["defender", "striker"'), mine);
  tui.keys('q');
});

test('a strategy file that does not decode is refused at its field', () => {
  const dir = library();
  const bad = path.join(dir, 'bad.strategy.json');
  fs.writeFileSync(bad, strategy.replace('"attraction": [0.6, 0.6]', '"attraction": [1.6, 0.6]'));
  let failure = null;
  try { execFileSync(BIN, ['tui', bad], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] }); } catch (e) { failure = e; }
  assert.ok(failure, 'refused');
  assert.equal(failure.status, 1);
  assert.match(failure.stderr, /bad\.strategy\.json: \/formations\/cambada_2008\/positionings\/0\/attraction\/0/);
});
