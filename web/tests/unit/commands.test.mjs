import test from 'node:test';
import assert from 'node:assert/strict';
import { createStore, initialState } from '../../src/store.js';
import {
  commitEdit, moveParticipant, removeNode, removeStep, addStep, renumberSteps, addTransition,
  participantMove, regionHandleEdit, translateRegion, undo, redo, reindent, buildScenario,
} from '../../src/commands.js';
import { getAt } from '../../src/model.js';
import { spanToRange } from '../../src/utf8.js';
import { smallDocument, fakeApi } from './helpers.mjs';

function setup() {
  const { text, model } = smallDocument();
  const store = createStore(initialState({ text, model, modelVersion: 0 }));
  const api = fakeApi();
  return { text, store, api, ctx: { getState: store.getState, dispatch: store.dispatch, api } };
}

// The text outside the replaced range must stay byte-identical.
function onlyRangeDiffers(before, after, from, to, insert) {
  assert.equal(after, before.slice(0, from) + insert + before.slice(to));
}

test('moving a participant replaces only its point, after non-ASCII text', async () => {
  const { text, store, ctx, api } = setup();
  await moveParticipant(ctx, { step: 0, index: 0, x: 10.5, y: -3, group: 'drag' });
  const from = text.indexOf('(pt :x 1 :y 2)');
  onlyRangeDiffers(text, store.getState().text, from, from + '(pt :x 1 :y 2)'.length, '(pt :x 10.5 :y -3)');
  assert.equal(api.log[0].kind, 'point');
  // The span of the moved node now covers its new text, and later spans moved on.
  const state = store.getState();
  const node = getAt(state.model, ['setplays', 0, 'steps', 0, 'participants', 0, 'at', 'point']);
  const r = spanToRange(state.text, node.span);
  assert.equal(state.text.slice(r.from, r.to), '(pt :x 10.5 :y -3)');
  const later = getAt(state.model, ['setplays', 0, 'steps', 1, 'participants', 0, 'at']);
  const r2 = spanToRange(state.text, later.span);
  assert.equal(state.text.slice(r2.from, r2.to), '(pt :x 5 :y 6)');
});

test('a whole drag is one undo step', async () => {
  const { text, store, ctx } = setup();
  for (let i = 1; i <= 6; i++) await moveParticipant(ctx, { step: 0, index: 1, x: i, y: i, group: 'drag-7' });
  assert.match(store.getState().text, /\(pt :x 6 :y 6\)/);
  assert.equal(store.getState().history.done.length, 1);
  undo(ctx);
  assert.equal(store.getState().text, text);
  redo(ctx);
  assert.match(store.getState().text, /\(at s \(pt :x 6 :y 6\)\)/);
});

test('placing a participant without a position reprints the participant', async () => {
  const { text, store, ctx, api } = setup();
  await moveParticipant(ctx, { step: 1, index: 1, x: 0, y: 0 });
  assert.equal(api.log[0].kind, 'participant');
  const at = text.indexOf(' s) :leadPlayer') + 1;
  onlyRangeDiffers(text, store.getState().text, at, at + 1, '(at s (pt :x 0 :y 0))');
});

test('editing a field reprints the smallest enclosing node', async () => {
  const { text, store, ctx, api } = setup();
  await commitEdit(ctx, ['setplays', 0, 'steps', 0, 'transitions', 0, 'condition'], { cond: 'true' });
  assert.equal(api.log[0].kind, 'transition');
  const from = text.indexOf('(nextStep :id 1)');
  onlyRangeDiffers(text, store.getState().text, from, from + 16, '(nextStep :id 1 :condition (true))');
});

test('removing a step deletes its lines and nothing else', () => {
  const { text, store, ctx } = setup();
  removeStep(ctx, 1);
  const state = store.getState();
  const start = text.indexOf('\n    (step :id 1');
  const end = text.indexOf(':leadPlayer s)') + ':leadPlayer s)'.length;
  onlyRangeDiffers(text, state.text, start, end, '');
  assert.equal(state.model.setplays[0].steps.length, 1);
  assert.equal(state.selection.step, 0);
});

test('adding a step inserts it after the last one with the same indentation', async () => {
  const { store, ctx } = setup();
  await addStep(ctx);
  const state = store.getState();
  assert.match(state.text, /:leadPlayer s\)\n    \(step :id 2 :waitTime 0 :abortTime 0\n      :participants/);
  assert.equal(state.model.setplays[0].steps.length, 3);
  assert.equal(state.selection.step, 2);
});

test('renumbering follows transitions', async () => {
  const { store, ctx } = setup();
  await commitEdit(ctx, ['setplays', 0, 'steps', 1, 'id'], 5);
  await commitEdit(ctx, ['setplays', 0, 'steps', 0, 'transitions', 0, 'nextStep'], 5);
  assert.match(store.getState().text, /\(step :id 5/);
  await renumberSteps(ctx);
  const text = store.getState().text;
  assert.match(text, /\(step :id 1 /);
  assert.match(text, /\(nextStep :id 1\)/);
  assert.doesNotMatch(text, /:id 5/);
});

test('adding a transition appends to the list', async () => {
  const { text, store, ctx } = setup();
  await addTransition(ctx, 0, 'finish');
  const at = text.indexOf('(nextStep :id 1)') + 16;
  assert.equal(store.getState().text, text.slice(0, at) + '\n      (finish :condition (true))' + text.slice(at));
});

test('removeNode on a list element', () => {
  const { text, store, ctx } = setup();
  removeNode(ctx, ['setplays', 0, 'steps', 0, 'participants', 1]);
  assert.equal(store.getState().text, text.replace(' (at s (pt :x 3 :y -4))', ''));
});

test('participantMove keeps relative points relative', () => {
  const { text, model } = smallDocument();
  const m = structuredClone(model);
  m.setplays[0].steps[0].participants[0].at = { region: 'point', point: { point: 'rel', x: 1, y: 1, origin: { point: 'ball' } } };
  const state = initialState({ text, model: m, scenario: { ball: { x: 10, y: 10 } } });
  const edit = participantMove(state, 0, 0, 15, 12);
  assert.deepEqual(edit.value, { point: 'rel', x: 5, y: 2, origin: { point: 'ball' } });
});

test('region handles', () => {
  const xy = (x, y) => ({ point: 'xy', x, y });
  const rec = { region: 'rec', points: [xy(0, 0), xy(4, 4)] };
  assert.deepEqual(regionHandleEdit(rec, 'p1', 6.04, 7, {}).points[1], xy(6, 7));
  const arc = { region: 'arc', center: xy(0, 0), radiusSmall: 1, radiusLarge: 5, angleBegin: 0, angleSpan: 90 };
  assert.equal(regionHandleEdit(arc, 'r1', 0, 8, {}).radiusLarge, 8);
  assert.equal(regionHandleEdit(arc, 'r0', 0, 8, {}).radiusSmall, 5);
  assert.equal(regionHandleEdit(arc, 'a1', 0, -3, {}).angleSpan, 270);
  const a0 = regionHandleEdit(arc, 'a0', -3, 0, {});
  assert.deepEqual([a0.angleBegin, a0.angleSpan], [180, 270]);
  assert.equal(translateRegion({ region: 'named', name: 'field' }, 1, 1), null);
  assert.deepEqual(translateRegion({ region: 'triang', points: [xy(0, 0), xy(1, 0), xy(0, 1)] }, 1, 2).points[2], xy(1, 3));
});

test('reindent shifts nested lines to the node column', () => {
  assert.equal(reindent('(a\n  b)', 'x\n    (old)', 6), '(a\n      b)');
  assert.equal(reindent('(a\n  b)', 'x (old)', 2), '(a\n  b)');
});

test('the preview scenario places our players at step 0 and keeps the play mode', () => {
  const { text, model } = smallDocument();
  const m = structuredClone(model);
  m.setplays[0].steps[0].condition = { cond: 'and', operands: [{ cond: 'playm', playMode: 'ck_our' }] };
  assert.equal(buildScenario(initialState({ text, model: m })), null, 'no scenario until the user sets one');
  const state = initialState({ text, model: m, scenario: { ball: { x: 9, y: 9 }, opponents: [{ x: 20, y: 1 }] } });
  assert.deepEqual(buildScenario(state), {
    profile: 'rcss2d', ball: { x: 9, y: 9 }, playMode: 'ck_our',
    ourPlayers: [{ number: 2, x: 1, y: 2 }, { number: 3, x: 3, y: -4 }],
    opponents: [{ number: 1, x: 20, y: 1, behaviour: 'mark_nearest' }],
  });
});

// Issue 11: the second move of a bench -> field drag spliced the point's text over the
// whole participant, because the just-printed participant's children had its span.
test('a drag from the bench keeps the participant through every move', async () => {
  const { text, store, ctx } = setup();
  const at = text.indexOf(' s) :leadPlayer') + 1;
  for (let i = 1; i <= 4; i++) await moveParticipant(ctx, { step: 1, index: 1, x: i, y: -i, group: 'drag-b' });
  const after = store.getState().text;
  onlyRangeDiffers(text, after, at, at + 1, '(at s (pt :x 4 :y -4))');
  assert.equal(store.getState().history.done.length, 1);
});

test('spans inside a reprinted node are unknown until the next parse', async () => {
  const { store, ctx } = setup();
  await moveParticipant(ctx, { step: 1, index: 1, x: 1, y: 2 });
  const part = getAt(store.getState().model, ['setplays', 0, 'steps', 1, 'participants', 1]);
  const r = spanToRange(store.getState().text, part.span);
  assert.equal(store.getState().text.slice(r.from, r.to), '(at s (pt :x 1 :y 2))');
  assert.deepEqual(part.player.span, [0, 0]);
  assert.deepEqual(part.at.span, [0, 0]);
  assert.deepEqual(part.at.point.span, [0, 0]);
});

test('a move right after adding a step edits only the new step', async () => {
  const { text, store, ctx } = setup();
  await addStep(ctx);
  const added = store.getState().text;
  await moveParticipant(ctx, { step: 2, index: 0, x: 7, y: 8 });
  const after = store.getState().text;
  const start = added.indexOf('(step :id 2');
  assert.equal(after.slice(0, start), added.slice(0, start));
  assert.ok(after.endsWith(added.slice(added.lastIndexOf(')))'))));
  assert.match(after.slice(start), /^\(step :id 2 [^]*:participants \(list \(at r \(pt :x 7 :y 8\)\) \(at s \(pt :x 3 :y -4\)\)\)/);
  assert.ok(after.startsWith(text.slice(0, text.indexOf(':leadPlayer s)'))));
});

test('a move right after renumbering edits only its step', async () => {
  const { store, ctx } = setup();
  await commitEdit(ctx, ['setplays', 0, 'steps', 1, 'id'], 5);
  await commitEdit(ctx, ['setplays', 0, 'steps', 0, 'transitions', 0, 'nextStep'], 5);
  await renumberSteps(ctx);
  const renumbered = store.getState();
  assert.equal(renumbered.model.setplays[0].steps[1].id, 1, 'the model carries the new ids');
  await moveParticipant(ctx, { step: 1, index: 0, x: 9, y: 9 });
  const after = store.getState().text;
  assert.equal(after, renumbered.text.replace('(at r (pt :x 5 :y 6))', '(at r (pt :x 9 :y 9))'));
});

test('removing a node inside a just-printed one reprints the printed node', async () => {
  const { text, store, ctx } = setup();
  await commitEdit(ctx, ['setplays', 0, 'steps', 0, 'transitions', 0, 'condition'], { cond: 'true' });
  await removeNode(ctx, ['setplays', 0, 'steps', 0, 'transitions', 0, 'condition']);
  assert.equal(store.getState().text, text);
});
