import test from 'node:test';
import assert from 'node:assert/strict';
import { diffText, normalizeChanges, createStore, initialState, isDirty, applyBytePatch, setModel, setSelection, setFile, forgetScenario, editScenario } from '../../src/store.js';

test('changes apply and undo gives the text back', () => {
  const cases = [
    ['hello world', [{ from: 0, to: 5, insert: 'bye' }], 'bye world'],
    ['hello world', [{ from: 5, to: 5, insert: ',' }, { from: 6, to: 11, insert: 'there' }], 'hello, there'],
    ['abc', [{ from: 0, to: 3, insert: '' }], ''],
    ['', [{ from: 0, to: 0, insert: 'new' }], 'new'],
  ];
  for (const [text, changes, after] of cases) {
    const store = createStore(initialState({ text }));
    assert.equal(store.dispatch({ changes }).text, after);
    assert.equal(store.dispatch({ undo: true }).text, text);
  }
});

test('overlapping changes are refused', () => {
  assert.throws(() => normalizeChanges([{ from: 0, to: 4, insert: '' }, { from: 2, to: 5, insert: '' }]));
});

test('diffText keeps the common prefix and suffix', () => {
  assert.deepEqual(diffText('(pt :x 40 :y 25)', '(pt :x 42 :y 25)'), [{ from: 8, to: 9, insert: '2' }]);
  assert.deepEqual(diffText('same', 'same'), []);
});

test('edits enter history; server echoes do not', () => {
  const store = createStore(initialState({ text: 'abc' }));
  store.dispatch({ changes: [{ from: 3, to: 3, insert: 'd' }] });
  store.dispatch({ effects: setModel.of({ model: { setplays: [] } }), annotations: { origin: 'server', addToHistory: false } });
  store.dispatch({ changes: [{ from: 0, to: 0, insert: '>' }], annotations: { origin: 'server', addToHistory: false } });
  assert.equal(store.getState().text, '>abcd');
  assert.equal(store.getState().undoDepth, 1);
});

test('transactions sharing a group are one undo step', () => {
  let t = 0;
  const store = createStore(initialState({ text: 'x=0' }), { now: () => t });
  for (let i = 1; i <= 5; i++) {
    const s = store.getState();
    store.dispatch({ changes: [{ from: 2, to: s.text.length, insert: String(i * 10) }], annotations: { group: 'drag-1' } });
    t += 16;
  }
  store.dispatch({ changes: [{ from: 0, to: 0, insert: '!' }], annotations: { group: 'drag-2' } });
  assert.equal(store.getState().undoDepth, 2);
  store.dispatch({ undo: true });
  assert.equal(store.getState().text, 'x=50');
  store.dispatch({ undo: true });
  assert.equal(store.getState().text, 'x=0');
  assert.equal(store.getState().undoDepth, 0);
  store.dispatch({ redo: true });
  assert.equal(store.getState().text, 'x=50');
  store.dispatch({ redo: true });
  assert.equal(store.getState().text, '!x=50');
});

test('typing merges only within its time window', () => {
  let t = 0;
  const store = createStore(initialState({ text: '' }), { now: () => t });
  const type = (ch) => {
    const n = store.getState().text.length;
    store.dispatch({ changes: [{ from: n, to: n, insert: ch }], annotations: { origin: 'input', group: 'typing', mergeWithin: 1000 } });
  };
  type('a'); t += 100; type('b'); t += 5000; type('c');
  assert.equal(store.getState().undoDepth, 2);
  store.dispatch({ undo: true });
  assert.equal(store.getState().text, 'ab');
});

test('a new edit clears redo; undo restores model and selection', () => {
  const model0 = { setplays: [], trailingComments: [] };
  const store = createStore(initialState({ text: 'a', model: model0 }));
  store.dispatch({ changes: [{ from: 1, to: 1, insert: 'b' }], effects: [setSelection.of({ step: 2 }), setModel.of({ model: { setplays: [1] } })] });
  store.dispatch({ undo: true });
  assert.equal(store.getState().model, model0);
  assert.equal(store.getState().selection.step, 0);
  store.dispatch({ changes: [{ from: 0, to: 0, insert: 'z' }] });
  assert.equal(store.getState().redoDepth, 0);
});

test('text changes map model spans; setFile merges into the file', () => {
  const store = createStore(initialState({ text: 'ab(pt)', model: { x: { point: 'ball', span: [2, 6] } } }));
  const next = store.dispatch({ changes: [{ from: 0, to: 0, insert: 'é' }], effects: setFile.of({ name: 'f' }) });
  assert.deepEqual(next.model.x.span, [4, 8]);
  assert.equal(next.file.name, 'f');
  assert.equal(next.file.etag, null);
  assert.equal(isDirty(next), true);
});

// A scenario answer as the engine gives it: the bytes [from, to) of `text` (null: `base`)
// replaced by `insert`, with the inverse patch.
function scenarioAnswer(text, base, from, to, insert, view = {}) {
  const enc = (t) => new TextEncoder().encode(t);
  const dec = (b) => new TextDecoder().decode(b);
  const old = dec(enc(text ?? base).slice(from, to));
  return { base, patch: { from, to, text: insert }, undo: { from, to: from + enc(insert).length, text: old }, ball: null, opponents: [], ...view };
}

test('a scenario patch is in UTF-8 bytes', () => {
  // "é" is two bytes: the 1 is byte 17, character 16.
  assert.equal(applyBytePatch('{"n": "é", "x": 1}', { from: 17, to: 18, text: '25' }), '{"n": "é", "x": 25}');
  assert.throws(() => applyBytePatch('{}', { from: 1, to: 9, text: '' }), /beyond the end/);
});

test('one history over the setplay and the scenario, undone in the reverse order', () => {
  const base = '{"profile": "rcss2d"}';
  const store = createStore(initialState({ text: 'x=0' }));
  const snap = () => [store.getState().text, store.getState().scenario.text];
  const states = [snap()];
  store.dispatch({ changes: [{ from: 2, to: 3, insert: '1' }], annotations: { group: 'g' } });
  states.push(snap());
  // Same group, other document: a step of its own.
  store.dispatch({ effects: editScenario.of(scenarioAnswer(null, base, 20, 20, ', "ball": {"x": 1, "y": 2}', { ball: { x: 1, y: 2 } })), annotations: { group: 'g' } });
  states.push(snap());
  const x = store.getState().scenario.text.indexOf('1');
  store.dispatch({ effects: editScenario.of(scenarioAnswer(store.getState().scenario.text, base, x, x + 1, '7', { ball: { x: 7, y: 2 } })), annotations: { group: 'drag' } });
  store.dispatch({ effects: editScenario.of(scenarioAnswer(store.getState().scenario.text, base, x, x + 1, '8', { ball: { x: 8, y: 2 } })), annotations: { group: 'drag' } });
  states.push(snap());
  assert.equal(store.getState().scenario.text, '{"profile": "rcss2d", "ball": {"x": 8, "y": 2}}');
  store.dispatch({ changes: [{ from: 0, to: 0, insert: '!' }] });
  states.push(snap());
  assert.equal(store.getState().undoDepth, 4);
  // Each undo step changes the document it was made in, and only that one.
  const docs = [];
  for (let i = states.length - 2; i >= 0; i--) {
    const before = snap();
    store.dispatch({ undo: true });
    assert.deepEqual(snap(), states[i]);
    docs.unshift(before[0] !== states[i][0] ? 'setplay' : 'scenario');
    assert.equal(before[0] !== states[i][0] && before[1] !== states[i][1], false);
  }
  assert.deepEqual(docs, ['setplay', 'scenario', 'scenario', 'setplay']);
  assert.equal(store.getState().scenario.ball, null);
  assert.equal(store.getState().undoDepth, 0);
  for (let i = 1; i < states.length; i++) {
    store.dispatch({ redo: true });
    assert.deepEqual(snap(), states[i]);
  }
  assert.deepEqual(store.getState().scenario.ball, { x: 8, y: 2 }, 'the engine\'s reading comes back with the text');
});

test('a scenario edit clears redo, and undo restores the selection', () => {
  const store = createStore(initialState({ text: 'a' }));
  store.dispatch({ changes: [{ from: 1, to: 1, insert: 'b' }] });
  store.dispatch({ undo: true });
  store.dispatch({ effects: setSelection.of({ item: { type: 'ball' } }) });
  store.dispatch({ effects: editScenario.of(scenarioAnswer(null, '{}', 1, 1, '"ball": {"x": 1, "y": 1}', { ball: { x: 1, y: 1 } })) });
  assert.equal(store.getState().redoDepth, 0);
  store.dispatch({ effects: setSelection.of({ item: null, step: 3 }) });
  store.dispatch({ undo: true });
  assert.deepEqual(store.getState().selection.item, { type: 'ball' });
  assert.equal(store.getState().selection.step, 0);
  assert.equal(store.getState().text, 'a');
});

test('a reset scenario comes back by undo', () => {
  const text = '{"profile": "msl", "opponents": [{"number": 1, "x": 2, "y": 3}]}';
  const opponents = [{ number: 1, x: 2, y: 3, behaviour: 'static' }];
  const store = createStore(initialState({ scenario: { text, ball: null, opponents } }));
  store.dispatch({ effects: forgetScenario.of(null) });
  assert.deepEqual(store.getState().scenario, { text: null, ball: null, opponents: [] });
  store.dispatch({ undo: true });
  assert.deepEqual(store.getState().scenario, { text, ball: null, opponents });
  store.dispatch({ effects: forgetScenario.of(null), annotations: { addToHistory: false } });
  assert.equal(store.getState().undoDepth, 0, 'out of the history when asked');
});

test('undo brings a model back with its geometry', () => {
  const m1 = { setplays: [], n: 1 }, m2 = { setplays: [], n: 2 };
  const g1 = { setplays: [{ steps: [] }] }, g2 = { setplays: [] };
  const store = createStore(initialState({ text: 'a' }));
  store.dispatch({ effects: setModel.of({ model: m1, geometry: g1 }), annotations: { origin: 'server', addToHistory: false } });
  store.dispatch({ changes: [{ from: 1, to: 1, insert: 'b' }], effects: setModel.of({ model: m2, geometry: g2 }) });
  assert.equal(store.getState().geometry, g2);
  store.dispatch({ undo: true });
  assert.equal(store.getState().model, m1);
  assert.equal(store.getState().geometry, g1);
  store.dispatch({ redo: true });
  assert.equal(store.getState().model, m2);
  assert.equal(store.getState().geometry, g2);
});

test('a load starts a new history and keeps the text it loads', () => {
  const store = createStore(initialState({ text: 'a' }));
  store.dispatch({ changes: [{ from: 1, to: 1, insert: 'b' }] });
  store.dispatch({ changes: [{ from: 0, to: 2, insert: 'new file' }], resetHistory: true, annotations: { origin: 'load', addToHistory: false } });
  assert.equal(store.getState().undoDepth, 0);
  assert.equal(store.dispatch({ undo: true }).text, 'new file');
  store.dispatch({ changes: [{ from: 0, to: 0, insert: '!' }] });
  assert.equal(store.dispatch({ undo: true }).text, 'new file', 'the history goes on after the load');
});

test('a transaction a view of the state makes (typing) is the store\'s, and typing joins one undo step', () => {
  const store = createStore(initialState({ text: '' }));
  const seen = [];
  store.subscribe((_st, _prev, info) => seen.push(info.annotations.origin));
  for (const ch of 'ab') {
    const state = store.editorState;
    store.applyTransactions([state.update({ changes: { from: state.doc.length, insert: ch }, userEvent: 'input.type' })]);
  }
  assert.equal(store.getState().text, 'ab');
  assert.equal(store.getState().version, 2);
  assert.deepEqual(seen, ['input', 'input']);
  assert.equal(store.getState().undoDepth, 1);
  assert.throws(() => store.dispatch({ set: { ui: { help: true } } }), /not a transaction of the store: set/);
});

test('a drag of many moves is one step that gives back the model and selection from before it, and redo the last', () => {
  const before = { setplays: [], n: 0 };
  const store = createStore(initialState({ text: 'x=0', model: before, modelVersion: 0 }));
  const models = [];
  for (let i = 1; i <= 5; i++) {
    const model = { setplays: [], n: i };
    models.push(model);
    store.dispatch({ changes: [{ from: 2, to: store.getState().text.length, insert: String(i) }], effects: [setModel.of({ model }), setSelection.of({ step: i })], annotations: { group: 'drag-1' } });
  }
  assert.equal(store.getState().undoDepth, 1);
  store.dispatch({ undo: true });
  assert.deepEqual([store.getState().text, store.getState().model, store.getState().selection.step], ['x=0', before, 0]);
  store.dispatch({ redo: true });
  assert.deepEqual([store.getState().text, store.getState().model, store.getState().selection.step], ['x=5', models[4], 5]);
});
