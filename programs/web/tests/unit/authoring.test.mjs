import test from 'node:test';
import assert from 'node:assert/strict';
import { createStore, initialState, setSelection, setModel } from '../../src/store.js';
import { ballOwner, onOpponentGoal, arrowAction, arrowTransition, addArrow, connectSteps, retargetTransition } from '../../src/authoring.js';
import { smallDocument } from './helpers.mjs';

const profile = { name: 'rcss2d', length: 105, width: 68, goalWidth: 14.02 };
const r = { role: 'r' }, s = { role: 's' };

// A stand-in for POST /api/edit that records the commands and changes nothing.
function setup(selection = {}) {
  const { text, model } = smallDocument();
  const store = createStore(initialState({ text, model, modelVersion: 0 }));
  store.dispatch({ effects: setSelection.of(selection) });
  const log = [];
  const api = { async edit(t, command) { log.push(command); return { changed: false, patch: { from: 0, to: 0, text: '' } }; } };
  return { store, log, model, ctx: { getState: store.getState, dispatch: store.dispatch, api } };
}

test('the ball owner is the lead player, else the receiver of the pass that leads to the step', () => {
  const { model } = smallDocument();
  const setplay = model.setplays[0];
  assert.equal(ballOwner(setplay, 0).role, 'r');
  assert.equal(ballOwner(setplay, 1).role, 's');
  const noLead = structuredClone(setplay);
  delete noLead.steps[1].leadPlayer;
  assert.equal(ballOwner(noLead, 1), null, 'no lead and no pass: nobody');
  noLead.steps[0].transitions[0].directives = [{ kind: 'do', players: [r], actions: [{ action: 'seq', actions: [{ action: 'hold' }, { action: 'bto', players: [s] }] }] }];
  assert.equal(ballOwner(noLead, 1).role, 's', 'the pass inside a seq of the transition to step 1');
  noLead.steps[0].transitions[0].directives[0].kind = 'dont';
  assert.equal(ballOwner(noLead, 1), null, 'a forbidden pass gives no one the ball');
  assert.equal(ballOwner(setplay, 7), null);
});

test('an arrow to a player is a pass; to a point a pass or a move; to the goal a shot', () => {
  assert.deepEqual(arrowAction({ from: r, toPlayer: s, profile }).action, { action: 'bto', players: [s] });
  assert.equal(arrowAction({ from: r, toPlayer: { role: 'r' }, profile }), null, 'not to oneself');
  const pass = arrowAction({ from: r, toPoint: { x: 10.04, y: -3 }, hasBall: true, profile });
  assert.deepEqual(pass.action, { action: 'bto', region: { region: 'point', point: { point: 'xy', x: 10, y: -3 } } });
  assert.equal(pass.style, 'pass');
  const move = arrowAction({ from: s, toPoint: { x: 20, y: 5 }, hasBall: false, profile });
  assert.deepEqual(move.action, { action: 'pos', region: { region: 'point', point: { point: 'xy', x: 20, y: 5 } } });
  assert.equal(move.style, 'run');
  assert.match(move.label, /s moves to \(20, 5\)/);
  const shot = arrowAction({ from: r, toPoint: { x: 53, y: 2 }, hasBall: true, profile });
  assert.deepEqual(shot.action, { action: 'shoot' });
  assert.equal(shot.style, 'shoot');
  assert.equal(arrowAction({ from: s, toPoint: { x: 53, y: 2 }, hasBall: false, profile }).action.action, 'pos', 'without the ball a run, even to the goal');
  assert.equal(arrowAction({ from: r, toPoint: { x: 53, y: 20 }, hasBall: true, profile }).action.action, 'bto', 'beside the goal: a pass');
});

test('the opponent goal is the mouth behind the line, with some slack', () => {
  assert.ok(onOpponentGoal({ x: 52.5, y: 7 }, profile, 0));
  assert.ok(!onOpponentGoal({ x: 52.5, y: 7.2 }, profile, 0));
  assert.ok(onOpponentGoal({ x: 51, y: -8 }, profile, 1.6));
  assert.ok(!onOpponentGoal({ x: -52.5, y: 0 }, profile, 1.6), 'not our own goal');
  assert.ok(!onOpponentGoal({ x: 52.5, y: 0 }, null, 1.6));
});

test('an arrow goes into the selected transition, or the step\'s only one', () => {
  assert.equal(arrowTransition(setup().store.getState(), 0), 0, 'the only transition');
  assert.equal(arrowTransition(setup().store.getState(), 1), null, 'a step without transitions');
  const { store } = setup({ step: 0, transition: 0 });
  assert.equal(arrowTransition(store.getState(), 0), 0);
  const two = setup();
  const model = structuredClone(two.model);
  model.setplays[0].steps[0].transitions.push({ kind: 'finish', directives: [] });
  two.store.dispatch({ effects: setModel.of({ model }) });
  assert.equal(arrowTransition(two.store.getState(), 0), null, 'two and none selected');
  two.store.dispatch({ effects: setSelection.of({ transition: 1 }) });
  assert.equal(arrowTransition(two.store.getState(), 0), 1);
});

test('an arrow is one addAction command; a graph drag one addTransition or setTransitionTarget', async () => {
  const { ctx, log } = setup();
  await addArrow(ctx, { step: 0, transition: 0, player: r, action: { action: 'bto', players: [s] } });
  assert.deepEqual(log.at(-1), { type: 'addAction', setplay: 0, step: 0, transition: 0, player: r, action: { action: 'bto', players: [s] } });
  assert.deepEqual(ctx.getState().selection, { setplay: 0, step: 0, transition: 0, item: null });
  await connectSteps(ctx, 1, 0);
  assert.deepEqual(log.at(-1), { type: 'addTransition', setplay: 0, step: 1, to: 'nextStep', nextStep: 0 });
  assert.equal(connectSteps(ctx, 1, 1), null, 'not to itself');
  assert.equal(connectSteps(ctx, 1, 5), null);
  await retargetTransition(ctx, 0, 0, 0);
  assert.deepEqual(log.at(-1), { type: 'setTransitionTarget', setplay: 0, step: 0, transition: 0, to: 'nextStep', nextStep: 0 });
  assert.equal(retargetTransition(ctx, 1, 0, 0), null, 'step 1 has no transition');
  assert.equal(log.length, 3);
});
