import test from 'node:test';
import assert from 'node:assert/strict';
import {
  applyChanges, invertChanges, diffText, normalizeChanges, createStore, initialState,
  undoTransaction, redoTransaction, reduce, isDirty,
} from '../../src/store.js';

test('changes apply and invert', () => {
  const cases = [
    ['hello world', [{ from: 0, to: 5, insert: 'bye' }]],
    ['hello world', [{ from: 5, to: 5, insert: ',' }, { from: 6, to: 11, insert: 'there' }]],
    ['abc', [{ from: 0, to: 3, insert: '' }]],
    ['', [{ from: 0, to: 0, insert: 'new' }]],
  ];
  for (const [text, changes] of cases) {
    const after = applyChanges(text, changes);
    assert.equal(applyChanges(after, invertChanges(text, changes)), text);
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
  store.dispatch({ model: { setplays: [] }, annotations: { origin: 'server', addToHistory: false } });
  store.dispatch({ changes: [{ from: 0, to: 0, insert: '>' }], annotations: { origin: 'server', addToHistory: false } });
  assert.equal(store.getState().text, '>abcd');
  assert.equal(store.getState().history.done.length, 1);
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
  assert.equal(store.getState().history.done.length, 2);
  store.dispatch(undoTransaction(store.getState()));
  assert.equal(store.getState().text, 'x=50');
  store.dispatch(undoTransaction(store.getState()));
  assert.equal(store.getState().text, 'x=0');
  assert.equal(undoTransaction(store.getState()), null);
  store.dispatch(redoTransaction(store.getState()));
  assert.equal(store.getState().text, 'x=50');
  store.dispatch(redoTransaction(store.getState()));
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
  assert.equal(store.getState().history.done.length, 2);
  store.dispatch(undoTransaction(store.getState()));
  assert.equal(store.getState().text, 'ab');
});

test('a new edit clears redo; undo restores model and selection', () => {
  const model0 = { setplays: [], trailingComments: [] };
  const store = createStore(initialState({ text: 'a', model: model0 }));
  store.dispatch({ changes: [{ from: 1, to: 1, insert: 'b' }], selection: { step: 2 }, model: { setplays: [1] } });
  store.dispatch(undoTransaction(store.getState()));
  assert.equal(store.getState().model, model0);
  assert.equal(store.getState().selection.step, 0);
  store.dispatch({ changes: [{ from: 0, to: 0, insert: 'z' }] });
  assert.equal(redoTransaction(store.getState()), null);
});

test('text changes map model spans; set merges objects', () => {
  const state = initialState({ text: 'ab(pt)', model: { x: { point: 'ball', span: [2, 6] } } });
  const next = reduce(state, { changes: [{ from: 0, to: 0, insert: 'é' }], set: { file: { name: 'f' } } });
  assert.deepEqual(next.model.x.span, [4, 8]);
  assert.equal(next.file.name, 'f');
  assert.equal(next.file.etag, null);
  assert.equal(isDirty(next), true);
});
