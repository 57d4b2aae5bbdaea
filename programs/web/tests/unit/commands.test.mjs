import test from 'node:test';
import assert from 'node:assert/strict';
import { createStore, initialState, setSelection, setScenario } from '../../src/store.js';
import {
  commitEdit, moveParticipant, moveRegionHandle, removeNode, removeStep, addStep, renumberSteps, addTransition,
  participantMove, regionHandleCommand, patchToChange, runEdit, undo, redo, appendToList, modelAfterPatch,
  predictMove, showPredictedMove, confirmMove, addOpponent, moveBall, previewScenario, renameRole, mirrorSetplay,
  moveOpponent, removeOpponent, resetScenario,
} from '../../src/commands.js';
import { byteLength } from '../../src/utf8.js';
import { smallDocument, spanOf, fakeScenarioEngine } from './helpers.mjs';

// A stand-in for POST /api/edit: it records the commands and answers with the patch the
// test gives (UTF-8 byte offsets, as the engine does) and the test's model, marked.
function fakeEngine(answer, model) {
  const log = [];
  return {
    log,
    async edit(text, command, profile, target, reply) {
      log.push({ text, command, profile, target, reply });
      const patch = answer(text, command, log.length);
      if (!patch) return { changed: false, patch: { from: 0, to: 0, text: '' }, document: null, diagnostics: [] };
      if (reply === 'patch') return { changed: true, patch, node: { path: ['setplays', 0], value: { ...model.setplays[0], fromEngine: log.length } } };
      return { changed: true, patch, undo: null, document: { ...model, fromEngine: log.length }, diagnostics: [{ code: 'W1' }] };
    },
  };
}

// The patch that replaces `needle` (its first occurrence) by `replacement`.
const replacing = (needle, replacement) => (text) => {
  const [from, to] = spanOf(text, needle);
  return { from, to, text: replacement };
};

function setup(answer = () => null) {
  const { text, model } = smallDocument();
  const store = createStore(initialState({ text, model, modelVersion: 0 }));
  const api = fakeEngine(answer, model);
  return { text, model, store, api, ctx: { getState: store.getState, dispatch: store.dispatch, api } };
}

test('a patch in UTF-8 bytes lands on the right characters after non-ASCII text', () => {
  const text = 'é☺😀 (pt :x 1 :y 2) end';
  const [from, to] = spanOf(text, '(pt :x 1 :y 2)');
  assert.ok(from > text.indexOf('(pt'), 'bytes and indices differ here');
  const change = patchToChange(text, { from, to, text: '(pt :x 9 :y 9)' });
  assert.equal(text.slice(change.from, change.to), '(pt :x 1 :y 2)');
});

test('moving a participant sends the engine command and applies its patch, model and diagnostics', async () => {
  const { text, store, ctx, api } = setup((t, c) => (c.type === 'moveParticipant' ? replacing('(pt :x 1 :y 2)', '(pt :x 10.5 :y -3)')(t) : { from: 0, to: 0, text: ';' }));
  await moveParticipant(ctx, { step: 0, index: 0, x: 10.5, y: -3, group: 'drag' });
  assert.deepEqual(api.log[0].command, { type: 'moveParticipant', setplay: 0, step: 0, participant: 0, x: 10.5, y: -3 });
  assert.equal(api.log[0].text, text);
  const state = store.getState();
  assert.equal(state.text, text.replace('(pt :x 1 :y 2)', '(pt :x 10.5 :y -3)'));
  assert.ok(text.length > 0);
  assert.equal(api.log[0].reply, 'patch', 'a drag asks for the light answer');
  assert.equal(state.model.setplays[0].fromEngine, 1, 'the model holds the engine\'s node');
  assert.equal(state.modelVersion, state.version);
  // A form edit takes the full answer: the new model and diagnostics at once.
  await renumberSteps(ctx);
  assert.equal(api.log[1].reply, undefined);
  assert.equal(store.getState().model.fromEngine, 2);
  assert.deepEqual(store.getState().diagnostics, [{ code: 'W1' }]);
});

test('a drag\'s light answer puts the engine\'s node at its path and moves the other spans', () => {
  const { text, model } = smallDocument();
  const [from, to] = spanOf(text, '(pt :x 1 :y 2)');
  const patch = { from, to, text: '(pt :x 10.5 :y -3)' };
  const path = ['setplays', 0, 'steps', 0, 'participants', 0, 'at', 'point'];
  const value = { point: 'xy', x: 10.5, y: -3, span: [from, from + 18] };
  const m = modelAfterPatch(model, patch, { path, value });
  assert.deepEqual(m.setplays[0].steps[0].participants[0].at.point, value);
  assert.deepEqual(m.setplays[0].steps[1].span, model.setplays[0].steps[1].span.map((b) => b + 4), 'later spans move by the growth');
  assert.deepEqual(m.setplays[0].steps[0].span, [model.setplays[0].steps[0].span[0], model.setplays[0].steps[0].span[1] + 4]);
  assert.equal(modelAfterPatch(model, patch, null), null);
});

test('a whole drag is one undo step', async () => {
  // The engine's answer: s's point of step 0, whatever it is now, becomes (x, y).
  const { text, store, ctx } = setup((t, command) => {
    const m = /\(at s (\(pt :x -?\d+ :y -?\d+\))\)/.exec(t);
    const from = byteLength(t.slice(0, m.index + 6));
    return { from, to: from + byteLength(m[1]), text: `(pt :x ${command.x} :y ${command.y})` };
  });
  for (let i = 1; i <= 6; i++) await moveParticipant(ctx, { step: 0, index: 1, x: i, y: i, group: 'drag-7' });
  assert.match(store.getState().text, /\(at s \(pt :x 6 :y 6\)\)/);
  assert.equal(store.getState().undoDepth, 1);
  undo(ctx);
  assert.equal(store.getState().text, text);
  redo(ctx);
  assert.match(store.getState().text, /\(at s \(pt :x 6 :y 6\)\)/);
});

test('a participant placed relative to something moves by an offset', () => {
  const { text, model } = smallDocument();
  const m = structuredClone(model);
  m.setplays[0].steps[0].participants[1].at = { region: 'point', point: { point: 'rel', x: 1, y: 1, origin: { point: 'xy', x: 10, y: 10 } }, span: [0, 1] };
  // Where it stands comes from the server's geometry (core's resolve), not from here.
  const geometry = { setplays: [{ steps: [{ participants: [{ x: 1, y: 2 }, { x: 11, y: 11 }],
    regions: { 'participants/1/at': { shape: 'point', x: 11, y: 11, center: { x: 11, y: 11 } } } }, { participants: [], regions: {} }] }] };
  const state = initialState({ text, model: m, geometry });
  assert.deepEqual(participantMove(state, 0, 1, 15, 12), { type: 'translateParticipant', setplay: 0, step: 0, participant: 1, dx: 4, dy: 1 });
  assert.equal(participantMove(state, 0, 1, 15, 12).type, 'translateParticipant');
  assert.equal(participantMove(state, 1, 1, 2, 3).type, 'moveParticipant', 'a bench player is placed at a point');
  assert.equal(participantMove(state, 0, 9, 2, 3), null);
  assert.equal(participantMove(initialState({ text, model: m }), 0, 1, 15, 12), null, 'no geometry: the offset is unknown');
});

test('an answer for a text that changed meanwhile is not applied; the command goes again', async () => {
  const { store, ctx, api } = setup(replacing('(pt :x 1 :y 2)', '(pt :x 7 :y 7)'));
  const original = api.edit;
  let typed = false;
  api.edit = async (...args) => {
    const reply = await original(...args);
    if (!typed) { typed = true; store.dispatch({ changes: [{ from: 0, to: 0, insert: 'x' }], annotations: { origin: 'input' } }); }
    return reply;
  };
  await moveParticipant(ctx, { step: 0, index: 0, x: 7, y: 7 });
  assert.equal(api.log.length, 2);
  assert.ok(api.log[1].text.startsWith('x'), 'sent again for the text as it is now');
  assert.match(store.getState().text, /^x; commentaire/);
  assert.match(store.getState().text, /\(pt :x 7 :y 7\)/);
});

test('a refused edit leaves the text alone and reports the engine\'s message', async () => {
  const { text, store, ctx, api } = setup();
  api.edit = async () => { throw Object.assign(new Error('step 9 does not exist'), { status: 422 }); };
  await assert.rejects(removeStep(ctx, 1), /step 9 does not exist/);
  assert.equal(store.getState().text, text);
});

test('a form edit sends the smallest enclosing node in structured form', async () => {
  const { model, ctx, api } = setup();
  await commitEdit(ctx, ['setplays', 0, 'steps', 1, 'waitTime'], 5);
  const { command } = api.log[0];
  assert.equal(command.type, 'replaceNode');
  assert.equal(command.kind, 'step');
  assert.equal(command.at, model.setplays[0].steps[1].span[0]);
  assert.equal(command.node.waitTime, 5);
  assert.deepEqual(command.node.participants, model.setplays[0].steps[1].participants);

  await commitEdit(ctx, ['setplays', 0, 'steps', 0, 'participants', 0, 'at', 'point'], { point: 'xy', x: 4, y: 4 });
  assert.equal(api.log[1].command.kind, 'point', 'a node value replaces that node');

  await removeNode(ctx, ['setplays', 0, 'steps', 0, 'participants', 1]);
  assert.equal(api.log[2].command.kind, 'step');
  assert.equal(api.log[2].command.node.participants.length, 1);

  await appendToList(ctx, ['setplays', 0, 'players'], { role: 'q' });
  assert.equal(api.log[3].command.kind, 'setplay');
  assert.deepEqual(api.log[3].command.node.players.at(-1), { role: 'q' });
});

test('step commands name the step by its index and copy the selected one', async () => {
  const { ctx, api, store } = setup();
  store.dispatch({ effects: setSelection.of({ step: 1 }) });
  await addStep(ctx);
  await removeStep(ctx, 0);
  await renumberSteps(ctx);
  await addTransition(ctx, 0, 'nextStep');
  await addTransition(ctx, 1, 'finish');
  assert.deepEqual(api.log.map((e) => e.command), [
    { type: 'addStep', setplay: 0, copyFrom: 1 },
    { type: 'removeStep', setplay: 0, step: 0 },
    { type: 'renumberSteps', setplay: 0 },
    { type: 'addTransition', setplay: 0, step: 0, to: 'nextStep', nextStep: 1 },
    { type: 'addTransition', setplay: 0, step: 1, to: 'finish' },
  ]);
});

test('region handles become the engine\'s handle names', async () => {
  const { text, model } = smallDocument();
  const m = structuredClone(model);
  const path = ['setplays', 0, 'steps', 0, 'participants', 0, 'at'];
  const state = initialState({ text, model: m });
  const at = m.setplays[0].steps[0].participants[0].at.span[0];
  assert.deepEqual(regionHandleCommand(state, path, 'p1', 6, 7), { type: 'moveRegionHandle', setplay: 0, region: at, x: 6, y: 7, handle: 'point', index: 1 });
  assert.equal(regionHandleCommand(state, path, 'r0', 0, 8).handle, 'radiusSmall');
  assert.equal(regionHandleCommand(state, path, 'a1', 0, 8).handle, 'angleEnd');
  assert.equal(regionHandleCommand(state, path, 'nonsense', 0, 8), null);
  const { ctx, api } = setup();
  await moveRegionHandle(ctx, { path, handle: 'body', x: 1, y: -1 });
  assert.equal(api.log[0].command.handle, 'body');
});

test('an edit that changes nothing dispatches no text change', async () => {
  const { text, store, ctx } = setup(() => null);
  const before = store.getState().version;
  await runEdit(ctx, { type: 'renumberSteps', setplay: 0 }, { selection: { step: 1 } });
  assert.equal(store.getState().text, text);
  assert.equal(store.getState().version, before);
  assert.equal(store.getState().selection.step, 1);
});

test('the ball and opponents are engine commands on the scenario text', async () => {
  const { store, ctx } = setup();
  const engine = fakeScenarioEngine();
  ctx.api.editScenario = engine.editScenario;
  const { log } = engine;
  assert.equal(previewScenario(store.getState()), null, 'no scenario until the user sets one: the engine\'s default');
  await addOpponent(ctx, 20, 1);
  assert.deepEqual(log[0], { scenario: null, command: { type: 'addOpponent', x: 20, y: 1 }, profile: 'rcss2d' });
  assert.equal(store.getState().scenario.ball, null, 'the text places no ball: drawn at the default place');
  assert.equal(store.getState().scenario.opponents[0].behaviour, 'mark_nearest', 'what is drawn is the engine\'s reading');
  const afterAdd = store.getState().scenario.text;
  await moveBall(ctx, 9.04, 9);
  assert.deepEqual(log[1].command, { type: 'moveBall', x: 9, y: 9 });
  assert.equal(log[1].scenario, afterAdd, 'sent for the text the last answer gave');
  assert.deepEqual(store.getState().scenario.ball, { x: 9, y: 9 });
  assert.deepEqual(JSON.parse(previewScenario(store.getState())), { profile: 'rcss2d', opponents: [{ number: 1, x: 20, y: 1 }], ball: { x: 9, y: 9 } });
});

test('an answer whose patch does not give its text is refused, not half applied', async () => {
  const { store, ctx } = setup();
  const engine = fakeScenarioEngine();
  ctx.api.editScenario = async (...args) => ({ ...(await engine.editScenario(...args)), text: '{}' });
  await assert.rejects(addOpponent(ctx, 1, 2), /does not give the engine's text/);
  assert.equal(store.getState().scenario.text, null);
  assert.equal(store.getState().undoDepth, 0);
});

// Undo of scenario edits: the engine's inverse patches, in one history with the text's.
test('undo takes back setplay and scenario edits in the reverse order they were made, and redo makes them again', async () => {
  const { text, store, ctx, api } = setup(movingEngine());
  Object.assign(api, fakeScenarioEngine());
  const snap = () => ({ text: store.getState().text, scenario: store.getState().scenario.text });
  const states = [snap()];
  for (let i = 1; i <= 4; i++) await moveBall(ctx, i, -i, { group: 'drag-ball' });  // one drag
  states.push(snap());
  await moveParticipant(ctx, { step: 0, index: 1, x: 7, y: 7, group: 'drag-player' });
  states.push(snap());
  await addOpponent(ctx, 30, 5);
  states.push(snap());
  for (let i = 1; i <= 3; i++) await moveOpponent(ctx, 0, 30 - i, 5 + i, { group: 'drag-opp' });
  states.push(snap());
  assert.equal(store.getState().undoDepth, 4, 'a drag is one step, whichever document it moves');
  assert.deepEqual(states[0], { text, scenario: null });
  for (let i = states.length - 2; i >= 0; i--) {
    await undo(ctx);
    assert.deepEqual(snap(), states[i], `undo ${states.length - 1 - i}: both texts as they were, byte for byte`);
  }
  assert.deepEqual(store.getState().scenario, { text: null, ball: null, opponents: [] }, 'the field is the default scenario again');
  for (let i = 1; i < states.length; i++) {
    await redo(ctx);
    assert.deepEqual(snap(), states[i], `redo ${i}`);
  }
  assert.deepEqual(store.getState().scenario.opponents.map((o) => [o.x, o.y]), [[27, 8]], 'the view follows the text');
  assert.deepEqual(store.getState().scenario.ball, { x: 4, y: -4 });
});

test('two quick clicks on + Opponent add two, and an undo pressed before the answers removes the second', async () => {
  const { store, ctx, api } = setup();
  let open;
  const gate = new Promise((r) => { open = r; });
  Object.assign(api, fakeScenarioEngine({ gate: () => gate }));
  const first = addOpponent(ctx, 10, 0);
  const second = addOpponent(ctx, 20, 0);
  const undone = undo(ctx);
  assert.ok(undone instanceof Promise, 'the undo waits for the edits made before it');
  open();
  await Promise.all([first, second, undone]);
  assert.deepEqual(store.getState().scenario.opponents.map((o) => o.x), [10]);
  assert.equal(api.log.length, 2, 'the second went for the text the first left');
  assert.equal(api.log[1].scenario, JSON.stringify({ profile: 'rcss2d', opponents: [{ number: 1, x: 10, y: 0 }] }, null, 2) + '\n');
  assert.equal(store.getState().scenario.text, api.log[1].scenario, 'the text after the first add, byte for byte');
  await undo(ctx);
  assert.equal(store.getState().scenario.text, null);
  await redo(ctx);
  await redo(ctx);
  assert.deepEqual(store.getState().scenario.opponents.map((o) => o.x), [10, 20]);
});

test('a drag of the ball sends only its latest waiting move and is one undo step', async () => {
  const { store, ctx, api } = setup();
  let open;
  let gate = new Promise((r) => { open = r; });
  Object.assign(api, fakeScenarioEngine({ gate: () => gate }));
  const moves = [moveBall(ctx, 1, 0, { group: 'drag-9' })];
  await new Promise((r) => setTimeout(r, 0));  // the first move is with the engine
  for (let i = 2; i <= 5; i++) moves.push(moveBall(ctx, i, 0, { group: 'drag-9' }));
  open();
  gate = null;
  await Promise.all(moves);
  assert.deepEqual(api.log.map((l) => l.command.x), [1, 5], 'the first move, then the latest');
  assert.deepEqual(store.getState().scenario.ball, { x: 5, y: 0 });
  assert.equal(store.getState().undoDepth, 1);
  await undo(ctx);
  assert.equal(store.getState().scenario.text, null);
  assert.equal(store.getState().scenario.ball, null);
});

test('the edits on their way and their queue are in the store, each store its own', async () => {
  const { store, ctx, api } = setup();
  const other = setup();
  let open;
  const gate = new Promise((r) => { open = r; });
  Object.assign(api, fakeScenarioEngine({ gate: () => gate }));
  const first = moveBall(ctx, 1, 0, { group: 'drag-1' });
  await new Promise((r) => setTimeout(r, 0));
  const second = moveBall(ctx, 2, 0, { group: 'drag-1' });
  assert.equal(store.getState().pending.length, 2, 'both moves are on their way');
  assert.deepEqual(store.getState().queues.scenario.entries.map((e) => e.request.command.x), [2], 'the second waits its turn');
  assert.equal(other.store.getState().pending.length, 0, 'another store knows nothing of them');
  assert.equal(other.store.getState().queues.scenario, null);
  open();
  await Promise.all([first, second]);
  assert.equal(store.getState().pending.length, 0);
  assert.deepEqual(store.getState().queues.scenario.entries, []);
});

test('a scenario edit after an undo drops the redo branch', async () => {
  const { store, ctx, api } = setup(movingEngine());
  Object.assign(api, fakeScenarioEngine());
  await moveParticipant(ctx, { step: 0, index: 0, x: 2, y: 2, group: 'drag-1' });
  await addOpponent(ctx, 10, 0);
  const afterAdd = store.getState().scenario.text;
  await moveOpponent(ctx, 0, 12, 3, { group: 'drag-2' });
  await undo(ctx);
  assert.equal(store.getState().scenario.text, afterAdd);
  assert.equal(store.getState().redoDepth, 1);
  await moveBall(ctx, -5, 5, { group: 'drag-3' });
  assert.equal(store.getState().redoDepth, 0, 'nothing to redo');
  const before = store.getState().scenario.text;
  await redo(ctx);
  assert.equal(store.getState().scenario.text, before, 'redo does nothing');
  assert.deepEqual(store.getState().scenario.opponents.map((o) => [o.x, o.y]), [[10, 0]], 'the undone move stays undone');
  await undo(ctx);
  assert.equal(store.getState().scenario.text, afterAdd);
  await undo(ctx);
  await undo(ctx);
  assert.equal(store.getState().scenario.text, null);
  assert.equal(store.getState().text, smallDocument().text);
});

test('an answer that comes after another file was opened is dropped', async () => {
  const { store, ctx, api } = setup();
  let open;
  const gate = new Promise((r) => { open = r; });
  Object.assign(api, fakeScenarioEngine({ gate: () => gate }));
  const adding = addOpponent(ctx, 10, 0);
  await new Promise((r) => setTimeout(r, 0));
  // What files.js does on open: a new scenario (none) and a new history.
  store.dispatch({ effects: setScenario.of({ text: null, ball: null, opponents: [] }), resetHistory: true, annotations: { addToHistory: false } });
  open();
  assert.equal(await adding, null);
  assert.equal(store.getState().scenario.text, null);
  assert.equal(store.getState().undoDepth, 0);
});

test('reset scenario is one undo step; undo brings the text back as it was', async () => {
  const { store, ctx, api } = setup();
  Object.assign(api, fakeScenarioEngine());
  await addOpponent(ctx, 10, 0);
  await moveBall(ctx, 3, 4);
  const before = store.getState().scenario;
  await resetScenario(ctx);
  assert.deepEqual(store.getState().scenario, { text: null, ball: null, opponents: [] });
  await undo(ctx);
  assert.deepEqual(store.getState().scenario, before);
  await redo(ctx);
  assert.equal(store.getState().scenario.text, null);
  await undo(ctx);
  await removeOpponent(ctx, 0);
  assert.deepEqual(store.getState().scenario.opponents, []);
  await undo(ctx);
  assert.deepEqual(store.getState().scenario, before, 'the removed opponent is back, with its number');
});

test('byteLength agrees with the spans of the helpers', () => {
  assert.equal(byteLength('é'), 2);
});

// The engine for a drag: s's or r's point of step 0, whatever it is now, becomes
// (x, y) printed with `print` (the real engine's spelling by default).
const movingEngine = (print = (v) => String(v)) => (t, command) => {
  const role = command.participant === 0 ? 'r' : 's';
  const m = new RegExp(`\\(at ${role} (\\(pt :x [-\\d.]+ :y [-\\d.]+\\))\\)`).exec(t);
  const from = byteLength(t.slice(0, m.index + 6));
  return { from, to: from + byteLength(m[1]), text: `(pt :x ${print(command.x)} :y ${print(command.y)})` };
};

test('a predicted move is the engine\'s patch: the point\'s span, its model and every later span', () => {
  const { text, model } = smallDocument();
  const state = initialState({ text, model, modelVersion: 0 });
  const p = predictMove(state, 0, 1, 10.5, -0);
  assert.equal(p.text, text.replace('(pt :x 3 :y -4)', '(pt :x 10.5 :y 0)'), '-0 is written 0, as the printer does');
  const [from] = spanOf(text, '(pt :x 3 :y -4)');
  assert.deepEqual(p.model.setplays[0].steps[0].participants[1].at.point, { point: 'xy', x: 10.5, y: -0, span: [from, from + 17] });
  assert.deepEqual(p.model.setplays[0].steps[1].span, model.setplays[0].steps[1].span.map((b) => b + 2));
  assert.equal(predictMove(state, 1, 1, 2, 3), null, 'a bench player has no known span: the engine answers');
  assert.equal(predictMove(state, 0, 1, 3, -4), null, 'no move, no prediction');
  assert.equal(predictMove(state, 0, 1, 1e-7, 2), null, 'a number JavaScript writes with an exponent');
  assert.equal(predictMove({ ...state, version: 1 }, 0, 1, 2, 3), null, 'a model older than the text');
});

test('a predicted drag shows before the engine answers, and the engine confirms it', async () => {
  const { text, store, ctx, api } = setup(movingEngine());
  let release;
  const gate = new Promise((r) => { release = r; });
  const original = api.edit;
  api.edit = async (...args) => { await gate; return original(...args); };
  const shown = showPredictedMove(ctx, { step: 0, index: 1, x: 7.5, y: 2, group: 'drag-1' });
  assert.match(store.getState().text, /\(at s \(pt :x 7\.5 :y 2\)\)/, 'the text changed before any answer');
  const predicted = store.getState().text;
  const done = confirmMove(ctx, shown);
  release();
  await done;
  assert.equal(api.log[0].text, text, 'the command goes for the text before the prediction');
  assert.equal(api.log[0].reply, 'patch');
  assert.equal(store.getState().text, predicted, 'the engine agreed: nothing more');
  assert.equal(store.getState().undoDepth, 1);
});

test('when the engine writes other text than predicted, its text wins and the drag is one undo step', async () => {
  const { text, store, ctx } = setup(movingEngine((v) => v.toFixed(1)));
  for (let i = 1; i <= 3; i++) {
    const shown = showPredictedMove(ctx, { step: 0, index: 1, x: i, y: -i, group: 'drag-2' });
    assert.ok(shown);
    await confirmMove(ctx, shown);
  }
  assert.match(store.getState().text, /\(at s \(pt :x 3\.0 :y -3\.0\)\)/, 'the engine\'s spelling, not the prediction\'s');
  assert.equal(store.getState().model.setplays[0].fromEngine, 3, 'the model of the engine\'s answer');
  assert.equal(store.getState().undoDepth, 1);
  undo(ctx);
  assert.equal(store.getState().text, text);
});

test('an answer to a superseded prediction is dropped; the latest move reconciles', async () => {
  const { store, ctx, api } = setup(movingEngine());
  const first = showPredictedMove(ctx, { step: 0, index: 0, x: 4, y: 4, group: 'drag-3' });
  const pending = confirmMove(ctx, first);
  const second = showPredictedMove(ctx, { step: 0, index: 0, x: 5, y: 5, group: 'drag-3' });
  assert.equal(await pending, null, 'stale');
  await confirmMove(ctx, second);
  assert.match(store.getState().text, /\(at r \(pt :x 5 :y 5\)\)/);
  assert.equal(api.log.length, 2);
  // Typing after the last move: the answer is stale and the typed text stays.
  const third = showPredictedMove(ctx, { step: 0, index: 0, x: 6, y: 6, group: 'drag-3' });
  const late = confirmMove(ctx, third);
  store.dispatch({ changes: [{ from: 0, to: 0, insert: 'x' }], annotations: { origin: 'input' } });
  assert.equal(await late, null);
  assert.match(store.getState().text, /^x; commentaire/);
  assert.match(store.getState().text, /\(at r \(pt :x 6 :y 6\)\)/);
});

test('rename and mirror are the engine\'s commands for the selected setplay', async () => {
  const { ctx, api } = setup(() => ({ from: 0, to: 0, text: ';' }));
  await renameRole(ctx, 'r', 'runner');
  assert.deepEqual(api.log[0].command, { type: 'renameRole', setplay: 0, from: 'r', to: 'runner' });
  assert.equal(renameRole(ctx, 'r', 'r'), null, 'the same name is no edit');
  await mirrorSetplay(ctx);
  assert.deepEqual(api.log[1].command, { type: 'mirror', setplay: 0 });
});
