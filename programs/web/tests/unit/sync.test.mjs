import test from 'node:test';
import assert from 'node:assert/strict';
import { createStore, initialState } from '../../src/store.js';
import { startParseSync } from '../../src/sync.js';

function deferredApi() {
  const calls = [];
  return {
    calls,
    parse(text) {
      return new Promise((resolve) => calls.push({ text, resolve }));
    },
  };
}

test('a parse answer for an old text is dropped; server echoes stay out of history', async () => {
  const store = createStore(initialState({ text: 'a' }));
  const api = deferredApi();
  const sync = startParseSync(store, api, { inputDelay: 1, editDelay: 1 });
  store.dispatch({ changes: [{ from: 1, to: 1, insert: 'b' }], annotations: { origin: 'input', group: 'typing' } });
  await new Promise((r) => setTimeout(r, 10));
  assert.equal(api.calls.length, 1);
  store.dispatch({ changes: [{ from: 2, to: 2, insert: 'c' }], annotations: { origin: 'input', group: 'typing' } });
  api.calls[0].resolve({ document: { setplays: ['old'] }, diagnostics: [] });
  await new Promise((r) => setTimeout(r, 10));
  assert.equal(store.getState().model, null, 'stale answer ignored');
  assert.equal(api.calls.length, 2);
  assert.equal(api.calls[1].text, 'abc');
  api.calls[1].resolve({ document: { setplays: ['new'] }, diagnostics: [{ code: 'E1' }] });
  await new Promise((r) => setTimeout(r, 10));
  const st = store.getState();
  assert.deepEqual(st.model, { setplays: ['new'] });
  assert.equal(st.modelVersion, st.version);
  assert.equal(st.diagnostics[0].code, 'E1');
  assert.equal(st.parsePending, false);
  assert.equal(st.undoDepth, 1);
  sync.stop();
});

test('flush parses now and resolves when the model matches the text', async () => {
  const store = createStore(initialState({ text: 'x' }));
  const api = { parse: async (text) => ({ document: { text }, diagnostics: [] }) };
  const sync = startParseSync(store, api, { inputDelay: 10000 });
  store.dispatch({ changes: [{ from: 0, to: 1, insert: 'y' }], annotations: { origin: 'input' } });
  await sync.flush();
  assert.deepEqual(store.getState().model, { text: 'y' });
  sync.stop();
});
