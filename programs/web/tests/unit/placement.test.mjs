import test from 'node:test';
import assert from 'node:assert/strict';
import { freeSpot, createPicker, pickOrder } from '../../src/placement.js';

const rcss = { gap: 6.4, halfLength: 52.5, halfWidth: 34 };

test('a free preferred spot is taken as it is, on the 0.5 m grid', () => {
  assert.deepEqual(freeSpot({ x: 0.2, y: -0.3 }, [], rcss), { x: 0, y: -0.5 });
});

test('a new player does not land on the kicker or the ball', () => {
  const kicker = { x: 0, y: 0 }, ball = { x: 1, y: 0 };
  const spot = freeSpot({ x: 0, y: 0 }, [kicker, ball], rcss);
  for (const o of [kicker, ball]) assert.ok(Math.hypot(spot.x - o.x, spot.y - o.y) >= rcss.gap, JSON.stringify(spot));
  assert.ok(Math.hypot(spot.x, spot.y) <= 2 * rcss.gap, 'and lands near where it was wanted');
});

test('the spot stays inside the lines, also in a crowded corner', () => {
  const crowd = [];
  for (let x = 40; x <= 52; x += 3) for (let y = 22; y <= 34; y += 3) crowd.push({ x, y });
  const spot = freeSpot({ x: 52.5, y: 34 }, crowd, rcss);
  assert.ok(Math.abs(spot.x) <= 52.5 - 3.2 && Math.abs(spot.y) <= 34 - 3.2, JSON.stringify(spot));
  for (const o of crowd) assert.ok(Math.hypot(spot.x - o.x, spot.y - o.y) >= rcss.gap);
});

test('players are picked before the ball, handles before players, regions last', () => {
  const order = pickOrder([{ kind: 'region', key: 'r' }, { kind: 'ball', key: 'b' }, { kind: 'participant', key: 'p' }, { kind: 'handle', key: 'h' }]);
  assert.deepEqual(order.map((c) => c.kind), ['handle', 'participant', 'ball', 'region']);
});

test('a repeated click on overlapping things cycles through them', () => {
  const pick = createPicker();
  const under = [{ kind: 'ball', key: 'ball' }, { kind: 'participant', key: 'p0' }, { kind: 'participant', key: 'p1' }];
  assert.equal(pick(10, 10, under).key, 'p0');
  assert.equal(pick(11, 10, under).key, 'p1');
  assert.equal(pick(10, 11, under).key, 'ball');
  assert.equal(pick(10, 10, under).key, 'p0', 'and round again');
  assert.equal(pick(80, 80, under).key, 'p0', 'a click elsewhere starts with the first');
  assert.equal(pick(80, 80, [{ kind: 'ball', key: 'ball' }]).key, 'ball', 'other things under the pointer start anew');
});
