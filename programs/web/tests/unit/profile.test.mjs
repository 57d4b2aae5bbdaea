import test from 'node:test';
import assert from 'node:assert/strict';
import { chooseProfile, openFile, setProfile } from '../../src/files.js';
import { createStore, initialState, setProfileName } from '../../src/store.js';

const known = new Map([['rcss2d', {}], ['msl', {}]]);

test('the scenario names the field first, then the user, then the coordinates', () => {
  const scenario = { profile: { name: 'msl', source: 'scenario' } };
  const inferred = { profile: { name: 'msl', source: 'coordinates' } };
  assert.deepEqual(chooseProfile(scenario, 'rcss2d', known), { name: 'msl', source: 'scenario' });
  assert.deepEqual(chooseProfile(inferred, 'rcss2d', known), { name: 'rcss2d', source: 'choice' });
  assert.deepEqual(chooseProfile(inferred, null, known), { name: 'msl', source: 'coordinates' });
  assert.deepEqual(chooseProfile(inferred, 'gone', known), { name: 'msl', source: 'coordinates' }, 'an unknown remembered name is ignored');
  assert.equal(chooseProfile(undefined, null, known), null);
});

test('opening a file applies its field; a choice is remembered for that file', async () => {
  const memory = new Map();
  const store = createStore(initialState({
    profiles: { profiles: known },
    library: { files: [{ name: 'mid', profile: { name: 'msl', source: 'coordinates' } }] },
  }));
  const ctx = {
    getState: store.getState, dispatch: store.dispatch,
    api: { readFile: async () => ({ text: '(setplay :name m)', etag: '"e"' }) },
    profileMemory: { get: (n) => memory.get(n) ?? null, set: (n, p) => memory.set(n, p) },
  };
  await openFile(ctx, 'mid');
  assert.equal(store.getState().profileName, 'msl');
  assert.equal(store.getState().profileSource, 'coordinates');
  setProfile(ctx, 'rcss2d');
  assert.equal(memory.get('mid'), 'rcss2d');
  store.dispatch({ effects: setProfileName.of('msl') });
  await openFile(ctx, 'mid');
  assert.equal(store.getState().profileName, 'rcss2d');
  assert.equal(store.getState().profileSource, 'choice');
});
