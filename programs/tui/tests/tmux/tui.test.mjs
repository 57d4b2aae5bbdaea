// `setplay tui` end to end in a real terminal, through the tmux harness of session.mjs.
// SETPLAY_BIN and SETPLAY_SOURCE_DIR come from ctest.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { cellOf, cleanUp, mouse, scratchFolder, start } from './session.mjs';

const BIN = process.env.SETPLAY_BIN;
const SOURCE = process.env.SETPLAY_SOURCE_DIR;
const corner = fs.readFileSync(path.join(SOURCE, 'setplays/thesis_corner.setplay'), 'utf8');
const scenario = fs.readFileSync(path.join(SOURCE, 'setplays/thesis_corner.scenario.json'), 'utf8');
after(cleanUp);

const library = () => scratchFolder('setplay-tui-test-', { 'corner.setplay': corner, 'corner.scenario.json': scenario });

function changedLines(before, after) {
  const a = before.split('\n'), b = after.split('\n');
  assert.equal(a.length, b.length, 'the number of lines changed');
  return a.map((line, i) => [line, b[i]]).filter(([x, y]) => x !== y);
}

test('panes are drawn, a player moved with the keys is saved as that one coordinate', async () => {
  const dir = library();
  const file = path.join(dir, 'corner.setplay');
  const tui = start([file]);
  const screen = await tui.waitFor('Diagnostics (0)');
  for (const pane of ['Field - step 0', 'Steps', 'Inspector', 'Text', 'CP', 'Re', 'Sh', '⡇']) assert.ok(screen.includes(pane), pane);
  assert.match(screen, /field rcss2d \(scenario\)/);
  tui.keys('Tab', 'Right');
  await tui.waitFor('receiver to (40.5, 25)');
  tui.keys('S-Up');
  await tui.waitFor('receiver to (40.5, 20)');
  assert.equal(fs.readFileSync(file, 'utf8'), corner, 'nothing written before the save');
  tui.keys('s');
  await tui.waitFor('saved ');
  const changes = changedLines(corner, fs.readFileSync(file, 'utf8'));
  assert.equal(changes.length, 1);
  assert.equal(changes[0][1], changes[0][0].replace('(at receiver (pt :x 40 :y 25))', '(at receiver (pt :x 40.5 :y 20))'));
  tui.keys('q');
  await new Promise((resolve) => setTimeout(resolve, 300));
  assert.ok(tui.dead(), 'a clean buffer quits at once');
});

// Issue 26: Right on (-6.8, 1.39) gave (-6.5, 1.5) here and (-6.3, 1.4) in the browser;
// and the live preview's outcome and estimate follow each edit on the status line.
test('an arrow key moves by the engine\'s step along one axis, and the live preview follows', async () => {
  const dir = scratchFolder('setplay-tui-test-', {
    'corner.setplay': corner.replace('(at receiver (pt :x 40 :y 25))', '(at receiver (pt :x -6.8 :y 1.39))'),
    'corner.scenario.json': scenario,
  });
  const tui = start([path.join(dir, 'corner.setplay')], { cols: 160 });
  await tui.waitFor('Diagnostics (1)');  // W257: a pass that long
  tui.keys('Tab', 'Right');
  await tui.waitFor('receiver to (-6.3, 1.39)');
  await tui.waitFor(/live: \w+ at \d+ · \d+ % \(\d+-\d+ %, \d+ trials\)/);
  tui.keys('s');
  await tui.waitFor('saved ');
  assert.ok(fs.readFileSync(path.join(dir, 'corner.setplay'), 'utf8').includes('(at receiver (pt :x -6.3 :y 1.39))'));
  tui.keys('v');
  await tui.waitFor('live preview off');
  tui.stop();
});

test('a mouse drag moves a player, and it is one undo step', async () => {
  const dir = library();
  const file = path.join(dir, 'corner.setplay');
  const tui = start([file]);
  await tui.waitFor('Diagnostics (0)');
  const at = cellOf(await tui.settled(), 'Re');
  tui.bytes(mouse(0, at.x, at.y));
  tui.bytes(mouse(32, at.x - 10, at.y - 5));
  tui.bytes(mouse(3, at.x - 20, at.y - 10));
  await tui.waitFor(/receiver dragged to \(-?\d+(\.5)?, -?\d+(\.5)?\)/, 10000);
  const moved = tui.capture();
  assert.ok(!moved.includes('(at receiver (pt :x 40 :y 25))'));
  tui.keys('s');
  await tui.waitFor('saved ');
  const changes = changedLines(corner, fs.readFileSync(file, 'utf8'));
  assert.equal(changes.length, 1);
  assert.match(changes[0][1], /\(at receiver \(pt :x [-\d.]+ :y [-\d.]+\)\)/);
  tui.keys('u');
  await tui.waitFor('undone');
  tui.keys('s');
  await tui.waitFor('saved ');
  assert.equal(fs.readFileSync(file, 'utf8'), corner);
  tui.stop();
});

// The library's corner open, its receiver moved right by one key (the buffer modified).
async function openWithTheReceiverMoved() {
  const dir = library();
  const file = path.join(dir, 'corner.setplay');
  const tui = start([file]);
  await tui.waitFor('Diagnostics (0)');
  tui.keys('Tab', 'Right');
  await tui.waitFor('receiver to (40.5, 25)');
  return { dir, file, tui };
}

test('a file changed on disk is never overwritten silently', async () => {
  const { dir, file, tui } = await openWithTheReceiverMoved();
  const theirs = corner.replace(':waitTime 15', ':waitTime 16');
  fs.writeFileSync(file, theirs);
  await tui.waitFor('changed on disk');
  tui.keys('s');
  const screen = await tui.waitFor('The file changed on disk since it was read');
  // Lines 5 and 6 of the library's corner (its comment is a :comment field, not `;` lines).
  assert.match(screen, /- +5 +\(step :id 0 :waitTime 16/);
  assert.match(screen, /\+ +5 +\(step :id 0 :waitTime 15/);
  assert.match(screen, /- +6 .*\(at receiver \(pt :x 40 :y 25\)\)/);
  assert.match(screen, /\+ +6 .*\(at receiver \(pt :x 40\.5 :y 25\)\)/);
  assert.equal(fs.readFileSync(file, 'utf8'), theirs);
  tui.keys('c');
  await tui.waitFor('saved a copy as');
  assert.equal(fs.readFileSync(file, 'utf8'), theirs);
  assert.ok(fs.readFileSync(path.join(dir, 'corner-copy.setplay'), 'utf8').includes('(at receiver (pt :x 40.5 :y 25))'));
  tui.keys('s');
  await tui.waitFor('The file changed on disk');
  tui.keys('o');
  await tui.waitFor('saved ');
  assert.ok(fs.readFileSync(file, 'utf8').includes('(at receiver (pt :x 40.5 :y 25))'));
  tui.stop();
});

test('a file deleted on disk is written again only when the user says so', async () => {
  const { file, tui } = await openWithTheReceiverMoved();
  fs.unlinkSync(file);
  await tui.waitFor('is gone from disk; s asks before writing it again');
  tui.keys('s');
  await tui.waitFor('was deleted on disk: y write it again');
  assert.equal(fs.existsSync(file), false, 's alone must not write it');
  tui.keys('n');
  await tui.waitFor('stays deleted');
  assert.equal(fs.existsSync(file), false);
  tui.keys('s');
  await tui.waitFor('was deleted on disk: y write it again');
  tui.keys('y');
  await tui.waitFor('saved ');
  assert.ok(fs.readFileSync(file, 'utf8').includes('(at receiver (pt :x 40.5 :y 25))'));
  tui.stop();
});

test('the preview plays at x1 to the outcome', async () => {
  const dir = library();
  const tui = start([path.join(dir, 'corner.setplay')]);
  await tui.waitFor('Diagnostics (0)');
  tui.keys('p');
  await tui.waitFor('preview with corner.scenario.json');
  const screen = await tui.waitFor('outcome: finished', 15000);
  assert.match(screen, /preview cycle 45\/45/);
  assert.match(screen, /message <-1 1> from 11/);
  assert.match(screen, /shot by 11/);
  tui.keys('Home');
  await tui.waitFor('preview cycle 0/45');
  tui.keys('.');
  await tui.waitFor('preview cycle 1/45');
  tui.keys('Escape');
  await tui.waitFor('preview closed');
  tui.stop();
});

test('$EDITOR round trip: the text comes back, re-read and checked', async () => {
  const dir = library();
  const file = path.join(dir, 'corner.setplay');
  const script = path.join(dir, 'editor.sh');
  fs.writeFileSync(script, '#!/bin/sh\nsed -i "s/:waitTime 15/:waitTime 17/" "$1"\n');
  fs.chmodSync(script, 0o755);
  const tui = start([file], { env: { EDITOR: script, VISUAL: '' } });
  await tui.waitFor('Diagnostics (0)');
  tui.keys('e');
  const screen = await tui.waitFor('$EDITOR: text taken back, 0 error(s)');
  assert.match(screen, /waitTime\s+17/);
  assert.match(screen, /\[modified\]/);
  assert.equal(fs.readFileSync(file, 'utf8'), corner, 'nothing saved');
  tui.keys('q');
  await tui.waitFor('unsaved changes: y discard');
  tui.keys('y');
  await new Promise((resolve) => setTimeout(resolve, 300));
  assert.ok(tui.dead());
  assert.equal(fs.readFileSync(file, 'utf8'), corner);
});

test('80x24: every pane and the status line fit', async () => {
  const dir = library();
  const tui = start([path.join(dir, 'corner.setplay')], { cols: 80, rows: 24 });
  const screen = await tui.waitFor('Diagnostics (0)');
  const lines = screen.split('\n');
  assert.match(lines[1], /Field - step 0.*Steps/);
  assert.match(lines[23], /Tab player/);
  assert.ok(screen.includes('CP') && screen.includes('Inspector'));
  tui.stop();
});

test('ASCII fallback: --ascii and a non-UTF-8 locale draw ASCII only', async () => {
  const dir = library();
  for (const [args, env] of [[['--ascii'], {}], [[], { LC_ALL: 'C' }]]) {
    const tui = start([...args, path.join(dir, 'corner.setplay')], { env });
    const screen = await tui.waitFor('Diagnostics (0)');
    assert.ok(/^[\x00-\x7f]*$/.test(screen), screen);
    assert.match(screen, /\+ Field - step 0 -+/);
    tui.stop();
  }
});

test('bad input gets a clear message and nothing is written', () => {
  const dir = library();
  const blob = path.join(dir, 'blob.setplay');
  fs.writeFileSync(blob, Buffer.from([0x7f, 0x45, 0x4c, 0x46, 0, 0, 1]));
  const empty = fs.mkdtempSync(path.join(dir, 'empty-'));
  for (const [target, message] of [[blob, 'binary file (NUL byte at offset 4); not opened'],
    [empty, 'holds no .setplay files'], [path.join(dir, 'missing.setplay'), 'cannot open']]) {
    let failure;
    try {
      execFileSync(BIN, ['tui', target], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
    } catch (error) { failure = error; }
    assert.ok(failure, target);
    assert.equal(failure.status, 1);
    assert.ok(failure.stderr.includes(message), failure.stderr);
  }
});

test('a file with errors opens with its diagnostics and the field of what could be read', async () => {
  const dir = library();
  const file = path.join(dir, 'corner.setplay');
  fs.writeFileSync(file, corner.replace('(at shooter (pt :x 36 :y 2))', '(at shooter (pt :x 36 :y))'));
  const tui = start([file]);
  const screen = await tui.waitFor(/Diagnostics \([1-9]/);
  assert.match(screen, /error\(s\): showing what could be read/);
  assert.ok(screen.includes('Field'));
  tui.keys('g', 'Enter');
  await tui.waitFor(/at \d+:\d+: /);
  tui.stop();
});

test('the terminal is restored after quitting and after a fatal signal', async () => {
  const dir = library();
  for (const way of ['q', 'SIGTERM', 'SIGHUP']) {
    const tui = start([path.join(dir, 'corner.setplay')]);
    const output = path.join(dir, `output-${way}.bin`);
    execFileSync('tmux', ['-L', tui.socket, 'pipe-pane', '-t', 't', '-o', `cat > ${output}`]);
    await tui.waitFor('Diagnostics (0)');
    assert.equal(tui.modes(), '1 0 1 0', 'alternate screen, no cursor, button-event mouse reports');
    tui.keys('Tab', 'Right');  // something to draw after the pipe started
    await tui.waitFor('receiver to');
    if (way === 'q') tui.keys('q', 'y');
    else process.kill(tui.pid(), way);
    const end = Date.now() + 3000;
    while (!tui.dead() && Date.now() < end) await new Promise((resolve) => setTimeout(resolve, 50));
    assert.ok(tui.dead(), way);
    const settled = Date.now() + 1000;
    while (tui.modes().slice(0, 1) !== '0' && Date.now() < settled) await new Promise((resolve) => setTimeout(resolve, 50));
    // (A dead pane's cursor flag is tmux's own, so the cursor is checked in the bytes.)
    const [alternate, , buttons, standard] = tui.modes().split(' ');
    assert.deepEqual([alternate, buttons, standard], ['0', '0', '0'], `${way}: normal screen, mouse reports off`);
    tui.stop();
    const bytes = fs.readFileSync(output, 'latin1');
    assert.ok(bytes.lastIndexOf('\x1b[?25h') > bytes.lastIndexOf('\x1b[?25l'), `${way}: the cursor is shown again`);
    assert.ok(bytes.lastIndexOf('\x1b[?1049l') >= 0, `${way}: the alternate screen is left`);
  }
});

test('too small a terminal says so', async () => {
  const dir = library();
  const tui = start([path.join(dir, 'corner.setplay')], { cols: 50, rows: 15 });
  await tui.waitFor('terminal too small: 50x15');
  execFileSync('tmux', ['-L', tui.socket, 'resize-window', '-t', 't', '-x', '100', '-y', '30']);
  await tui.waitFor('Diagnostics (0)');
  tui.stop();
});

test('library mode: a browser save through the HTTP API shows in a clean tui within 1 s', async () => {
  const dir = library();
  const server = spawn(BIN, ['serve', '--port', '0', '--library', dir], { stdio: ['ignore', 'pipe', 'inherit'] });
  try {
    const { base: address, auth } = await new Promise((resolve, reject) => {
      let out = '';
      server.stdout.on('data', (chunk) => {
        out += chunk;
        // The address carries the server's token: the API needs it (docs/api.md).
        const found = /(http:\/\/[\d.]+:\d+\/)\?token=([0-9a-f]+)\n/.exec(out);
        if (found) resolve({ base: found[1], auth: { Authorization: `Bearer ${found[2]}` } });
      });
      server.on('exit', () => reject(new Error('serve exited: ' + out)));
    });
    const tui = start([dir]);
    await tui.waitFor('corner.setplay');
    tui.keys('Enter');
    await tui.waitFor('Diagnostics (0)');
    const current = await fetch(`${address}api/library/corner`, { headers: auth });
    const etag = current.headers.get('etag');
    const saved = Date.now();
    const response = await fetch(`${address}api/library/corner`, {
      method: 'PUT',
      headers: { ...auth, 'Content-Type': 'application/json', 'If-Match': etag },
      body: JSON.stringify({ text: corner.replace(':waitTime 15', ':waitTime 19') }),
    });
    assert.equal(response.status, 200, await response.text());
    await tui.waitFor(/waitTime\s+19/, 1000);
    assert.ok(Date.now() - saved <= 1000);
    // The status line of the same frame: a capture can fall while that frame is drawn
    // (under ASan on a loaded machine it did), so it is waited for too.
    const screen = await tui.waitFor(/reloaded: .* changed on disk/, 2000);
    assert.match(screen, /waitTime\s+19/);
    assert.doesNotMatch(screen, /\[modified\]/);
    tui.stop();
  } finally {
    server.kill('SIGTERM');
  }
});

// The corner, then a second, invertible setplay whose last step has id 7 (as in tui_tests).
function twoSetplays() {
  const second = corner.slice(corner.indexOf('(setplay '))
    .replace('simpleCorner :id 0 :invertible false', 'mirrorCorner :id 1 :invertible true')
    .replaceAll('(step :id 2 ', '(step :id 7 ')
    .replaceAll('(nextStep :id 2 ', '(nextStep :id 7 ');
  return `${corner}\n${second}`;
}

test('a file of several setplays: the chooser shows which one, and } { S change it', async () => {
  const dir = library();
  const file = path.join(dir, 'two.setplay');
  fs.writeFileSync(file, twoSetplays());
  const tui = start([file]);
  // Both the title and the status line: on a loaded machine a capture can fall between them.
  let screen = await tui.waitFor(/setplay simpleCorner \(1 of 2\)[^]*\n\{ \} setplay 1\/2 /);
  assert.match(screen.split('\n').at(-2), /^\{ \} setplay 1\/2 /, 'the status line names it');
  tui.keys('}');
  screen = await tui.waitFor(/setplay mirrorCorner \(2 of 2\)[^]*\n\{ \} setplay 2\/2 /);
  assert.ok(screen.includes('7: finish if'), screen);
  assert.match(screen.split('\n').at(-2), /^\{ \} setplay 2\/2 /);
  tui.keys('S');
  await tui.waitFor('setplay (number or name; 1:simpleCorner 2:mirrorCorner)');
  tui.type('1');
  tui.keys('Enter');
  screen = await tui.waitFor('setplay simpleCorner (1 of 2)');
  assert.ok(screen.includes('2: finish if'), screen);
  tui.stop();
});

test('renumber and mirror keys: through the engine, mirror refused without :invertible', async () => {
  const dir = library();
  const file = path.join(dir, 'two.setplay');
  const original = twoSetplays();
  fs.writeFileSync(file, original);
  const tui = start([file]);
  await tui.waitFor('setplay simpleCorner (1 of 2)');
  tui.keys('M');
  await tui.waitFor('mirror: setplay simpleCorner is not :invertible');
  assert.doesNotMatch(tui.capture(), /\[modified\]/);
  tui.keys('}', 'N');
  let screen = await tui.waitFor('steps renumbered');
  assert.ok(screen.includes('2: finish if'), screen);
  tui.keys('M');
  screen = await tui.waitFor('mirrored mirrorCorner');
  assert.match(screen, /cornerP\s+\(pt :x 52 :y -34\)/);
  tui.keys('s');
  await tui.waitFor('saved ');
  const saved = fs.readFileSync(file, 'utf8');
  const second = original.indexOf('(setplay :name mirrorCorner');
  assert.equal(saved.slice(0, second), original.slice(0, second), 'the first setplay is untouched');
  assert.ok(!saved.includes('(step :id 7'));
  assert.ok(saved.slice(second).includes('(at cornerP (pt :x 52 :y -34))'));
  assert.ok(!saved.slice(second).includes(':y 34)'));
  tui.stop();
});

test('directives of a transition are added, edited and removed in the inspector', async () => {
  const dir = library();
  const file = path.join(dir, 'corner.setplay');
  const tui = start([file]);
  await tui.waitFor('Diagnostics (0)');
  tui.keys('i');
  for (let i = 0; i < 10; ++i) tui.keys('Down');
  await tui.waitFor('Enter edit directive');
  tui.keys('Enter');
  await tui.waitFor('directive 2 of the transition: (do :players (list receiver) :actions (list (intercept)))');
  for (let i = 0; i < 13; ++i) tui.keys('BSpace');
  tui.type('(receiveBall)))');
  tui.keys('Enter');
  await tui.waitFor('directive 2 set');
  tui.keys('Up', 'Up', 'A');
  await tui.waitFor('add directive, e.g.');
  tui.type('(do :players (list shooter) :actions (list (pos :region (pt :x 40 :y 5))))');
  tui.keys('Enter');
  await tui.waitFor('directive added');
  await tui.waitFor(/dir 3 +\(do :players \(list shooter\)/);
  tui.keys('Up', 'Up', 'X');
  await tui.waitFor('directive 1 removed');
  tui.keys('s');
  await tui.waitFor('saved ');
  const saved = fs.readFileSync(file, 'utf8');
  assert.ok(!saved.includes('(bto :players (list receiver))'));
  assert.ok(saved.includes('(do :players (list receiver) :actions (list (receiveBall)))'));
  assert.ok(saved.includes('(do :players (list shooter) :actions (list (pos :region (pt :x 40 :y 5))))'));
  // Only step 0's transition changed: the rest of the file is as it was.
  const start0 = corner.indexOf('(nextStep :id 1'), end0 = corner.indexOf('(step :id 1');
  assert.equal(saved.slice(0, start0), corner.slice(0, start0));
  assert.equal(saved.slice(saved.indexOf('(step :id 1')), corner.slice(end0));
  tui.stop();
});
