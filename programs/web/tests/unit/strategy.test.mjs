// The formation editor's commands against a fake server: the server's patch enters the
// store as one change, a drag's moves are one undo step, a move waiting for its turn is
// replaced by the newer one, a strategy file's copy keeps its kind, and the values a
// dragged handle sends.
import test from 'node:test';
import assert from 'node:assert/strict';
import { createStore, initialState } from '../../src/store.js';
import { setHome, movePriority, isStrategyOpen, robotsAtHomes, handleValue } from '../../src/strategy.js';
import { copyName } from '../../src/files.js';

const text = '{"home": [1.0, 0.0]}';

function fakeContext() {
  const store = createStore(initialState({ text, file: { name: 'c.strategy', etag: '"e"', savedText: text, conflict: null, status: '' } }));
  const sent = [];
  const api = {
    async editStrategy(current, command) {
      sent.push(command);
      await new Promise((r) => setTimeout(r, 5));
      // A patch of the two numbers, as the server writes it (byte offsets; ASCII here).
      const from = current.indexOf('[') + 1, to = current.indexOf(']');
      return { changed: true, patch: { from, to, text: `${command.x}, ${command.y}` } };
    },
  };
  return { store, sent, ctx: { getState: store.getState, dispatch: store.dispatch, api } };
}

test('a strategy file is recognised by its library name', () => {
  assert.equal(isStrategyOpen({ file: { name: 'cambada.strategy' } }), true);
  assert.equal(isStrategyOpen({ file: { name: 'corner' } }), false);
});

test("a drag's moves are one undo step, and a waiting move is replaced by the newest", async () => {
  const { store, sent, ctx } = fakeContext();
  const group = 'drag-1';
  const moves = [setHome(ctx, 'f', 0, 1.5, 0, { group }), setHome(ctx, 'f', 0, 2, 0, { group }), setHome(ctx, 'f', 0, 2.5, 1, { group })];
  await Promise.all(moves);
  assert.deepEqual(sent.map((c) => c.x), [2.5], 'moves that waited for their turn never went out');
  assert.equal(store.getState().text, '{"home": [2.5, 1]}');
  assert.equal(store.getState().undoDepth, 1);
  store.dispatch({ undo: true });
  assert.equal(store.getState().text, text);
});

test('a priority move is its own command, never merged', async () => {
  const { sent, ctx } = fakeContext();
  ctx.api.editStrategy = async (current, command) => { sent.push(command); return { changed: false }; };
  await Promise.all([movePriority(ctx, 'f', 0, 1), movePriority(ctx, 'f', 1, 0)]);
  assert.equal(sent.length, 2);
});

test('robots at the homes: all (the server default) or the first few', () => {
  const view = { positionings: [{ home: [1, 0] }, { home: [-6, 0] }, { home: [3, 1] }] };
  assert.equal(robotsAtHomes(view, null), undefined);
  assert.deepEqual(robotsAtHomes(view, 2), [{ number: 2, x: 1, y: 0 }, { number: 3, x: -6, y: 0 }]);
});

test("a conflict's copy of a strategy file keeps its kind", () => {
  assert.equal(copyName('cambada.strategy', [{ name: 'cambada.strategy' }]), 'cambada_mine.strategy');
  assert.equal(copyName('corner', [{ name: 'corner_mine' }]), 'corner_mine2');
});

test('a dragged handle sends a value on the grid that the file accepts', () => {
  // The profiles as GET /api/profiles exports them (server_tests checks the export against
  // team::formation_grid, and team_tests its snap_to_grid on these values).
  const msl = { name: 'msl', length: 18, width: 12, formationGrid: { metres: 0.1, attraction: 0.05 } };
  const rcss = { name: 'rcss2d', length: 105, width: 68, formationGrid: { metres: 0.5, attraction: 0.05 } };
  // The defender of cambada_2008, its region's max off the 0.1 grid (a hand-written 3.25).
  const p = { home: [-6, 0], region: { min: [-8, -3], max: [-1, 3.25] }, attraction: [0.3, 0.4] };
  assert.deepEqual(handleValue({ kind: 'home' }, { x: -4.04, y: 1.96 }, p, msl), [-4, 2]);
  assert.deepEqual(handleValue({ kind: 'home' }, { x: 30.3, y: -0.26 }, p, rcss), [30.5, -0.5]);
  assert.deepEqual(handleValue({ kind: 'ball' }, { x: 12, y: -7 }, p, msl), [9, -6], 'the ball stays on the field');
  // home + attraction * (L/2, W/2) is where the handle stands: (-6 + 0.5 * 9, 0 + 0.25 * 6).
  assert.deepEqual(handleValue({ kind: 'attraction' }, { x: -1.5, y: 1.5 }, p, msl), [0.5, 0.25]);
  assert.deepEqual(handleValue({ kind: 'attraction' }, { x: -20, y: 40 }, p, msl), [0, 1], 'within [0, 1]');
  assert.deepEqual(handleValue({ kind: 'corner', corner: ['max', 'max'] }, { x: 0.52, y: 4.01 }, p, msl), [0.5, 4]);
  // The min corner dragged past the max stops at it, even off the grid: 3.3 would exceed it.
  const [x, y] = handleValue({ kind: 'corner', corner: ['min', 'min'] }, { x: 5, y: 3.27 }, p, msl);
  assert.deepEqual([x, y], [-1, 3.25]);
  assert.deepEqual(handleValue({ kind: 'corner', corner: ['max', 'min'] }, { x: -9, y: 5 }, p, msl), [-8, 3.25]);
  // Two decimals at most, and no -0 in the file.
  const [hx, hy] = handleValue({ kind: 'home' }, { x: 0.30000000000000004, y: -0.01 }, p, msl);
  assert.equal(String(hx), '0.3');
  assert.ok(Object.is(hy, 0), `${hy} is not 0`);
});

test("the grid is the profile's exported one, not a constant of the browser", () => {
  const p = { home: [0, 0], region: { min: [-4, -4], max: [4, 4] }, attraction: [0.5, 0.5] };
  const coarse = { name: 'x', length: 40, width: 20, formationGrid: { metres: 0.25, attraction: 0.2 } };
  assert.deepEqual(handleValue({ kind: 'home' }, { x: 1.13, y: -2.6 }, p, coarse), [1.25, -2.5]);
  assert.deepEqual(handleValue({ kind: 'ball' }, { x: 0.12, y: 0.13 }, p, coarse), [0, 0.25]);
  // (0.45 * 20, 0.29 * 10) from the home: 0.45 and 0.29, to the 0.2 grid.
  assert.deepEqual(handleValue({ kind: 'attraction' }, { x: 9, y: 2.9 }, p, coarse), [0.4, 0.2]);
  assert.throws(() => handleValue({ kind: 'home' }, { x: 0, y: 0 }, p, { name: 'old', length: 18, width: 12 }), /formationGrid/);
});
