import test from 'node:test';
import assert from 'node:assert/strict';
import { TraceBuffer, describeEvent } from '../../src/trace.js';

function sample() {
  const t = new TraceBuffer();
  t.add('header', { type: 'header', roles: { cornerP: 10, receiver: 7 } });
  for (let c = 0; c < 5; c++) {
    t.add('frame', { type: 'frame', cycle: c, ball: { x: c, y: 0 }, players: [{ team: 'our', number: 10, x: 52, y: 34 }, { team: 'opp', number: 1, pos: [50, 0] }], conditions: { 'canPassPl cornerP receiver': c >= 2 } });
  }
  t.add('event', { type: 'event', cycle: 2, event: 'step_entered', step: 1, lead: 7 });
  t.add('event', { type: 'event', cycle: 2, event: 'transition_fired', step: 0, kind: 'nextStep', nextStep: 1, condition: { cond: 'and', value: true, operands: [{ cond: 'bowner', value: true }] } });
  t.add('event', { type: 'event', cycle: 3, event: 'message', text: '0 1', sender: 10 });
  t.add('summary', { type: 'summary', outcome: 'finished', messages: ['S0 10 7', '0 1'] });
  return t;
}

test('frames read both position shapes and name our roles', () => {
  const f = sample().frameView(1);
  assert.deepEqual(f.ball, { x: 1, y: 0 });
  assert.deepEqual(f.players.map((p) => [p.team, p.role ?? null, p.x, p.y]), [['our', 'cornerP', 52, 34], ['opp', null, 50, 0]]);
});

test('events: next event, active step, messages', () => {
  const t = sample();
  assert.equal(t.nextEventIndex(0), 2);
  assert.equal(t.nextEventIndex(2), 3);
  assert.equal(t.nextEventIndex(4), null);
  assert.equal(t.activeStep(1), null);
  assert.equal(t.activeStep(3), 1);
  assert.deepEqual(t.messages(4).map((m) => m.text), ['0 1']);
  assert.equal(describeEvent(t.lastFired(4)), 'step 0 → step 1');
  assert.equal(t.lastFired(1), null);
});

test('condition truth over time and JSONL export', () => {
  const t = sample();
  assert.deepEqual(t.conditionSeries().get('canPassPl cornerP receiver'), [false, false, true, true, true]);
  const lines = t.toJSONL().trim().split('\n');
  assert.equal(lines.length, 10);
  assert.equal(JSON.parse(lines[9]).outcome, 'finished');
  assert.deepEqual(t.conditionSeries().get('step 0: and › bowner'), [, , true]);
});

test('a robot whose belief is not the lead player\'s is astray', () => {
  const t = new TraceBuffer();
  t.add('header', { type: 'header', roles: { cornerP: 10, receiver: 7, shooter: 11 } });
  const belief = (step, awaited, lead) => ({ step, awaited, lead, role: '', phase: 'running' });
  t.add('frame', { type: 'frame', cycle: 0, step: 1, lead: 7, players: [
    { team: 'our', number: 10, x: 0, y: 0, belief: belief(1, null, 7) },
    { team: 'our', number: 7, x: 1, y: 0, belief: belief(1, null, 7) },
    { team: 'our', number: 11, x: 2, y: 0, belief: belief(0, 1, 10) },
    { team: 'opp', number: 1, x: 3, y: 0 }] });
  t.add('frame', { type: 'frame', cycle: 1, step: 1, lead: 7, players: [{ team: 'our', number: 7, x: 1, y: 0 }] });
  const f = t.frameView(0);
  assert.deepEqual(f.players.map((p) => [p.number, p.astray]), [[10, false], [7, false], [11, true], [1, false]]);
  assert.deepEqual(t.frameView(1).players.map((p) => p.astray), [false]);
});
