import test from 'node:test';
import assert from 'node:assert/strict';
import { TraceBuffer, describeEvent, truthBands, comparePaths, conditionAt } from '../../src/trace.js';

function sample() {
  const t = new TraceBuffer();
  t.add('header', { type: 'header', roles: { cornerP: 10, receiver: 7 } });
  for (let c = 0; c < 5; c++) {
    t.add('frame', { type: 'frame', cycle: c, ball: { x: c, y: 0 }, players: [{ team: 'our', number: 10, x: 52, y: 34 }, { team: 'opp', number: 1, x: 50, y: 0 }], conditions: c >= 1 ? { 'step0.t0': c >= 2, 'step0.t0.1': c === 4, abortCond: false } : { step0: true } });
  }
  t.add('event', { type: 'event', cycle: 2, event: 'step_entered', step: 1, lead: 7 });
  t.add('event', { type: 'event', cycle: 2, event: 'transition_fired', step: 0, kind: 'nextStep', nextStep: 1, condition: { cond: 'and', value: true, operands: [{ cond: 'bowner', value: true }] } });
  t.add('event', { type: 'event', cycle: 3, event: 'message', text: '0 1', sender: 10 });
  t.add('summary', { type: 'summary', outcome: 'finished', messages: ['S0 10 7', '0 1'] });
  return t;
}

test('frames read the players and the ball as the engine writes them, and name our roles', () => {
  const f = sample().frameView(1);
  assert.deepEqual(f.ball, { x: 1, y: 0 });
  assert.deepEqual(f.players.map((p) => [p.team, p.role ?? null, p.x, p.y]), [['our', 'cornerP', 52, 34], ['opp', null, 50, 0]]);
});

test('a frame\'s lead is a player number, 0 for none', () => {
  const t = new TraceBuffer();
  t.add('frame', { type: 'frame', cycle: 0, lead: 7, players: [{ team: 'our', number: 7, x: 0, y: 0 }, { team: 'opp', number: 7, x: 1, y: 0 }] });
  t.add('frame', { type: 'frame', cycle: 1, lead: 0, players: [{ team: 'our', number: 7, x: 0, y: 0 }] });
  assert.deepEqual(t.frameView(0).players.map((p) => p.lead), [true, false]);
  assert.deepEqual(t.frameView(1).players.map((p) => p.lead), [false]);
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
  const series = t.conditionSeries();
  assert.deepEqual([...series.keys()], ['abortCond', 'step0', 'step0.t0', 'step0.t0.1']);
  assert.deepEqual(series.get('step0.t0'), [, false, true, true, true]);
  assert.deepEqual(series.get('step0'), [true]);
  assert.deepEqual(truthBands(series.get('step0.t0')), [{ from: 1, to: 1, value: false }, { from: 2, to: 4, value: true }]);
  assert.deepEqual(truthBands(series.get('step0.t0.1')), [{ from: 1, to: 3, value: false }, { from: 4, to: 4, value: true }]);
  const lines = t.toJSONL().trim().split('\n');
  assert.equal(lines.length, 10);
  assert.equal(JSON.parse(lines[9]).outcome, 'finished');
  // An older trace, without truth in its frames: the fired transitions' reports.
  const old = new TraceBuffer();
  for (let c = 0; c < 3; c++) old.add('frame', { type: 'frame', cycle: c, ball: { x: 0, y: 0 }, players: [] });
  old.add('event', { type: 'event', cycle: 2, event: 'transition_fired', step: 0, kind: 'nextStep', nextStep: 1, condition: { cond: 'and', value: true, operands: [{ cond: 'bowner', value: true }] } });
  assert.deepEqual(old.conditionSeries().get('step 0: and › bowner'), [, , true]);
});

test('bands split where a condition was not evaluated', () => {
  assert.deepEqual(truthBands([true, true, , true, false]), [{ from: 0, to: 1, value: true }, { from: 3, to: 3, value: true }, { from: 4, to: 4, value: false }]);
  assert.deepEqual(truthBands([]), []);
});

test('condition paths sort in the setplay\'s order and name model nodes', () => {
  const paths = ['step1.t0', 'step10', 'step1.1', 'step0.t10', 'step0.t2', 'step1', 'abortCond', 'step1.0', 'step0'];
  assert.deepEqual(paths.sort(comparePaths), ['abortCond', 'step0', 'step0.t2', 'step0.t10', 'step1', 'step1.0', 'step1.1', 'step1.t0', 'step10']);
  const bowner = { cond: 'bowner' }, playm = { cond: 'playm' };
  const setplay = { abortCond: { cond: 'not', operands: [playm] }, steps: [{ id: 0, transitions: [{ kind: 'finish', condition: { cond: 'and', operands: [bowner, playm] } }] }, { id: 3, condition: bowner }] };
  assert.equal(conditionAt(setplay, 'step0.t0.1').node, playm);
  assert.equal(conditionAt(setplay, 'step0.t0.1').depth, 1);
  assert.equal(conditionAt(setplay, 'step3').node, bowner);
  assert.equal(conditionAt(setplay, 'abortCond.0').node, playm);
  assert.equal(conditionAt(setplay, 'step1'), null);
  assert.equal(conditionAt(setplay, 'step0.t1'), null);
});

test('the outcome is decided at the abort or the finish, the ball trail grows', () => {
  const t = sample();
  assert.equal(t.outcomeCycle(), 4, 'no finish transition: the last cycle');
  t.summary.cycles = 4;
  t.events.push({ type: 'event', cycle: 3, event: 'transition_fired', step: 1, kind: 'finish' });
  assert.equal(t.outcomeCycle(), 3);
  const a = new TraceBuffer();
  a.add('event', { type: 'event', cycle: 7, event: 'abort', reason: 'x' });
  assert.equal(a.outcomeCycle(), null, 'no summary yet');
  a.add('summary', { type: 'summary', outcome: 'aborted', cycles: 7 });
  assert.equal(a.outcomeCycle(), 7);
  assert.deepEqual(t.ballTrail(2), [[{ x: 0, y: 0 }, { x: 1, y: 0 }, { x: 2, y: 0 }]]);
  assert.deepEqual(t.ballTrail(4, 2), [[{ x: 0, y: 0 }, { x: 3, y: 0 }, { x: 4, y: 0 }]]);
  // A goal puts the ball on the centre spot: the trail breaks there.
  t.add('frame', { type: 'frame', cycle: 5, ball: { x: 52, y: 0 }, players: [] });
  t.add('frame', { type: 'frame', cycle: 6, ball: { x: 0, y: 0 }, players: [] });
  t.add('frame', { type: 'frame', cycle: 7, ball: { x: 0.5, y: 0 }, players: [] });
  assert.deepEqual(t.ballTrail(7).map((run) => run.length), [5, 2]);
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
