import test from 'node:test';
import assert from 'node:assert/strict';
import { createStore, initialState, setScenario } from '../../src/store.js';
import { geometryOf, participantPlace, regionAt, geometryAfterMove } from '../../src/geometry.js';
import { showPredictedMove, participantsOf, runEdit, undo } from '../../src/commands.js';
import { startParseSync } from '../../src/sync.js';
import { smallDocument } from './helpers.mjs';

// The geometry POST /api/parse answers for helpers.mjs's small document (docs/api.md).
function geometryOfSmallDocument(shift = 0) {
  const at = (x, y) => ({ shape: 'point', x, y, center: { x, y } });
  return { setplays: [{ steps: [
    { participants: [{ x: 1 + shift, y: 2 }, { x: 3, y: -4 }], regions: { 'participants/0/at': at(1 + shift, 2), 'participants/1/at': at(3, -4) } },
    { participants: [{ x: 5, y: 6 }, { x: 3, y: -4 }], regions: { 'participants/0/at': at(5, 6) } },
  ] }] };
}

test('the field reads places and shapes from the geometry, by step and JSON path', () => {
  const { text, model } = smallDocument();
  const state = initialState({ text, model, geometry: geometryOfSmallDocument() });
  assert.deepEqual(participantPlace(state, 1, 1), { x: 3, y: -4 }, 'carried over from step 0');
  assert.deepEqual(regionAt(state, ['setplays', 0, 'steps', 0, 'participants', 1, 'at']).center, { x: 3, y: -4 });
  assert.equal(regionAt(state, ['setplays', 0, 'steps', 1, 'participants', 1, 'at']).shape, 'unknown');
  assert.equal(regionAt(state, ['setplays', 0]).shape, 'unknown');
  assert.equal(participantPlace(initialState(smallDocument()), 0, 0), null, 'no geometry yet: unknown, not guessed');
  const parts = participantsOf(state, 0);
  assert.deepEqual(parts.map((p) => p.pos), [{ x: 1, y: 2 }, { x: 3, y: -4 }]);
});

test('a model brought back by undo finds its own geometry again', async () => {
  const { text, model } = smallDocument();
  const store = createStore(initialState({ text, model, modelVersion: 0, geometry: geometryOfSmallDocument() }));
  const moved = { ...model, moved: true };
  const api = {
    async edit() {
      return { changed: true, patch: { from: 0, to: 0, text: ' ' }, document: moved, diagnostics: [], geometry: geometryOfSmallDocument(10) };
    },
  };
  const ctx = { getState: store.getState, dispatch: store.dispatch, api };
  await runEdit(ctx, { type: 'anything' });
  assert.deepEqual(participantPlace(store.getState(), 0, 0), { x: 11, y: 2 });
  undo(ctx);
  assert.equal(store.getState().model, model);
  assert.deepEqual(participantPlace(store.getState(), 0, 0), { x: 1, y: 2 });
  assert.equal(geometryOf(store.getState()).setplays[0].steps[0].participants[0].x, 1);
});

test('a predicted move moves the participant and its place at once, nothing else', () => {
  const { text, model } = smallDocument();
  const store = createStore(initialState({ text, model, modelVersion: 0, geometry: geometryOfSmallDocument() }));
  const ctx = { getState: store.getState, dispatch: store.dispatch, api: {} };
  const before = geometryOf(store.getState());
  assert.ok(showPredictedMove(ctx, { step: 0, index: 1, x: 7.5, y: 1, group: 'drag' }));
  const st = store.getState();
  assert.deepEqual(participantPlace(st, 0, 1), { x: 7.5, y: 1 });
  assert.deepEqual(regionAt(st, ['setplays', 0, 'steps', 0, 'participants', 1, 'at']), { shape: 'point', x: 7.5, y: 1, center: { x: 7.5, y: 1 } });
  assert.deepEqual(participantPlace(st, 0, 0), { x: 1, y: 2 });
  assert.deepEqual(before.setplays[0].steps[0].participants[1], { x: 3, y: -4 }, 'the old geometry is not changed in place');
  assert.equal(geometryAfterMove(initialState(smallDocument()), 0, 1, 1, 1), null);
});

test('the parse sends the scenario ball and keeps the geometry; a moved ball parses again', async () => {
  const calls = [];
  const api = { parse: async (text, profile, target, ball) => { calls.push(ball); return { document: { text }, diagnostics: [], geometry: { setplays: [], ball } }; } };
  const store = createStore(initialState({ text: 'x' }));
  const sync = startParseSync(store, api, { inputDelay: 1, editDelay: 1 });
  store.dispatch({ changes: [{ from: 0, to: 1, insert: 'y' }], annotations: { origin: 'input' } });
  await sync.flush();
  assert.equal(calls.at(-1), undefined);
  store.dispatch({ effects: setScenario.of({ ...store.getState().scenario, ball: { x: 4, y: 5 } }) });
  await new Promise((r) => setTimeout(r, 20));
  assert.deepEqual(calls.at(-1), { x: 4, y: 5 });
  assert.deepEqual(geometryOf(store.getState()).ball, { x: 4, y: 5 });
  const n = calls.length;
  store.dispatch({ effects: setScenario.of({ ...store.getState().scenario, ball: { x: 4, y: 5 } }) });  // the same place again
  await new Promise((r) => setTimeout(r, 20));
  assert.equal(calls.length, n);
  sync.stop();
});
