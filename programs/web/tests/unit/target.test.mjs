import test from 'node:test';
import assert from 'node:assert/strict';
import { createApi, ApiError, normalizeProfiles } from '../../src/api.js';
import { splitDiagnostics, exportDoes } from '../../src/diagnostics.js';
import { exportForLibrary } from '../../src/files.js';
import { createStore, initialState } from '../../src/store.js';

const profilesBody = {
  defaultProfile: 'rcss2d', profiles: [],
  targets: [{ name: 'fcportugal', description: 'the FC Portugal library', rules: [
    { code: 'W305', construct: 'H', exportRewrites: true, name: '; comment' },
    { code: 'W306', construct: 'J', exportRewrites: false, name: "role in step 0's condition" },
  ] }],
};

function fakeFetch(responses) {
  const calls = [];
  const fetch = async (url, init) => {
    calls.push({ url, ...init });
    const r = responses.shift();
    return { ok: r.status < 300, status: r.status, headers: { get: () => null }, text: async () => JSON.stringify(r.body) };
  };
  return { fetch, calls };
}

test('parse sends the target, and leaves it out for none', async () => {
  const { fetch, calls } = fakeFetch([{ status: 200, body: {} }, { status: 200, body: {} }]);
  const api = createApi({ fetch });
  await api.parse('(x)', 'msl', 'fcportugal');
  await api.parse('(x)', 'msl', 'none');
  assert.deepEqual(JSON.parse(calls[0].body), { text: '(x)', profile: 'msl', target: 'fcportugal' });
  assert.deepEqual(JSON.parse(calls[1].body), { text: '(x)', profile: 'msl' });
});

test('normalizeProfiles indexes each target rule by code', () => {
  const p = normalizeProfiles(profilesBody);
  assert.equal(p.targets.get('fcportugal').rules.get('W306').exportRewrites, false);
  assert.equal(normalizeProfiles(null).targets.size, 0);
});

test('splitDiagnostics puts the target findings apart, only while a target is chosen', () => {
  const diagnostics = [{ code: 'E201', severity: 'error' }, { code: 'W305', severity: 'error' }, { code: 'W306', severity: 'error' }];
  const state = initialState({ profiles: normalizeProfiles(profilesBody), diagnostics });
  const { own, target } = splitDiagnostics(state);
  assert.deepEqual(own.map(([d]) => d.code), ['E201']);
  assert.deepEqual(target.map(([d, , r]) => [d.code, r.exportRewrites]), [['W305', true], ['W306', false]]);
  const none = splitDiagnostics({ ...state, target: 'none' });
  assert.equal(none.own.length, 3);
  assert.equal(none.target.length, 0);
});

test('exportForLibrary downloads the exported text under the file name', async () => {
  const { fetch, calls } = fakeFetch([{ status: 200, body: { text: '(setplay :name a :id 0 )\n', diagnostics: [] } }]);
  const store = createStore(initialState({ text: '; c\n(setplay :name a)', file: { name: 'corner', etag: null, savedText: '', conflict: null, status: '' } }));
  const ctx = { getState: store.getState, dispatch: store.dispatch, api: createApi({ fetch }) };
  const downloads = [];
  const notes = [];
  await exportForLibrary(ctx, { download: (name, text) => downloads.push([name, text]), notify: (m) => notes.push(m) });
  assert.equal(calls[0].url, '/api/export');
  assert.equal(JSON.parse(calls[0].body).target, 'fcportugal');
  assert.deepEqual(downloads, [['corner.fcportugal.setplay', '(setplay :name a :id 0 )\n']]);
  assert.match(notes[0], /^Exported corner\.fcportugal\.setplay/);
});

test('a refused export downloads nothing, names the first reason and turns the target on', async () => {
  const refusal = { error: 'cannot be exported', diagnostics: [{ severity: 'error', line: 9, column: 28, message: "role `cornerP` in step 0's condition", code: 'W306' }] };
  const { fetch } = fakeFetch([{ status: 422, body: refusal }]);
  const store = createStore(initialState({ target: 'none' }));
  const ctx = { getState: store.getState, dispatch: store.dispatch, api: createApi({ fetch }) };
  const downloads = [];
  const notes = [];
  const result = await exportForLibrary(ctx, { download: (...a) => downloads.push(a), notify: (m, kind) => notes.push([m, kind]) });
  assert.equal(result, null);
  assert.equal(downloads.length, 0);
  assert.deepEqual(notes, [["Not exported: 9:28 role `cornerP` in step 0's condition", 'bad']]);
  assert.equal(store.getState().target, 'fcportugal');
});

test('an export that fails for another reason is an error for the caller', async () => {
  const { fetch } = fakeFetch([{ status: 500, body: { error: 'boom' } }]);
  const store = createStore(initialState());
  const ctx = { getState: store.getState, dispatch: store.dispatch, api: createApi({ fetch }) };
  await assert.rejects(exportForLibrary(ctx, { download: () => {}, notify: () => {} }), (e) => e instanceof ApiError && e.status === 500);
});

test('a rule the export keeps with a warning is counted apart from rewrites and refusals', () => {
  const body = { ...profilesBody, targets: [{ ...profilesBody.targets[0], rules: [
    ...profilesBody.targets[0].rules,
    { code: 'W309', construct: 'L', export: 'warns', exportRewrites: false, severity: 'warning', name: 'a second ball owner' },
  ] }] };
  const state = initialState({ profiles: normalizeProfiles(body), diagnostics: [{ code: 'W309', severity: 'warning' }, { code: 'W306', severity: 'error' }] });
  const { target } = splitDiagnostics(state);
  assert.deepEqual(target.map(([d, , r]) => [d.code, exportDoes(r)]), [['W309', 'warns'], ['W306', 'refuses']]);
});
