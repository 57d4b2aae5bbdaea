// `setplay tui` on a strategy file, end to end in real tmux: opened from library mode, the
// ball moved with the keys moves the targets, the selected home moved and saved as that
// one number, a home dragged with the mouse saved as that one number and undone in one
// step, and a change on disk not overwritten by a save.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { cellOf, cleanUp, mouse, scratchFolder, start } from './session.mjs';

const BIN = process.env.SETPLAY_BIN;
const SOURCE = process.env.SETPLAY_SOURCE_DIR;
const strategy = fs.readFileSync(path.join(SOURCE, 'setplays/cambada_2008.strategy.json'), 'utf8');
const corner = fs.readFileSync(path.join(SOURCE, 'setplays/thesis_corner.setplay'), 'utf8');
after(cleanUp);

const library = () => scratchFolder('setplay-formation-tui-', { 'cambada.strategy.json': strategy, 'corner.setplay': corner });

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

test('a home dragged with the mouse is saved as that one number, and undone in one step', async () => {
  const dir = library();
  const file = path.join(dir, 'cambada.strategy.json');
  const tui = start([file]);
  await tui.waitFor('formation cambada_2008');
  // The defender's initials on the field (the left 80 columns; the priority list names it too).
  const at = cellOf(await tui.settled(), 'De', 80);
  tui.bytes(mouse(0, at.x, at.y));
  tui.bytes(mouse(32, at.x + 5, at.y + 2));
  tui.bytes(mouse(32, at.x + 10, at.y + 3));
  tui.bytes(mouse(3, at.x + 12, at.y + 4));
  const screen = await tui.waitFor(/defender home dragged to \(-?[\d.]+, -?[\d.]+\)/, 10000);
  const [, x, y] = screen.match(/defender home dragged to \((-?[\d.]+), (-?[\d.]+)\)/);
  assert.ok(Number(x) > -6 && Number(y) > 0, `dragged right and down: (${x}, ${y})`);
  // The home's target follows it (the ball is on the centre spot: the target is the home).
  assert.ok(screen.includes(`home (${x}, ${y}) -> (${x}, ${y})`), screen);
  tui.keys('s');
  await tui.waitFor('saved ');
  // Byte for byte the file as it was, but for the numbers of that home.
  const saved = fs.readFileSync(file, 'utf8');
  const home = '"home": [-6.0,  0.0]';
  const head = strategy.indexOf(home) + '"home": ['.length;
  const tail = strategy.length - (strategy.indexOf(home) + home.length - 1);
  assert.equal(saved.slice(0, head), strategy.slice(0, head));
  assert.equal(saved.slice(saved.length - tail), strategy.slice(strategy.length - tail));
  assert.match(saved.slice(head, saved.length - tail), /^-?[\d.]+, +-?[\d.]+$/);
  assert.notEqual(saved, strategy);
  tui.keys('u');
  await tui.waitFor('undone');
  tui.keys('s');
  await tui.waitFor('saved ');
  assert.equal(fs.readFileSync(file, 'utf8'), strategy, 'one undo takes the whole drag back');
  tui.keys('q');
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
