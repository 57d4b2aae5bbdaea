import test from 'node:test';
import assert from 'node:assert/strict';
import { createStore, initialState, setScenario, setProfiles, setLibrary, chooseField } from '../../src/store.js';
import { ApiError } from '../../src/api.js';
import { openFile, saveFile, resolveConflict, onLibraryEvent, fileFromLocation, startNewFile } from '../../src/files.js';

function fakeLibrary(files) {
  const disk = new Map(Object.entries(files).map(([n, t]) => [n, { text: t, etag: `"e-${t.length}-${n}"` }]));
  const tag = (n, t) => `"e-${t.length}-${n}-${Math.random().toString(36).slice(2, 6)}"`;
  return {
    disk,
    async readFile(name) { const f = disk.get(name); if (!f) throw new ApiError(404, {}); return { ...f }; },
    async saveFile(name, text, etag) {
      const f = disk.get(name);
      if (!f) throw new ApiError(404, {});
      if (etag !== '*' && etag !== f.etag) throw new ApiError(409, { error: 'changed', etag: f.etag });
      const next = { text, etag: tag(name, text) };
      disk.set(name, next);
      return { name, etag: next.etag };
    },
    async createFile(name, text) { const e = tag(name, text); disk.set(name, { text, etag: e }); return { name, etag: e }; },
    async listLibrary() { return [...disk.keys()].map((name) => ({ name })); },
    async parse() { return { document: null, diagnostics: [] }; },
    // A stand-in printer: the canonical form is the trimmed text and one newline; a text
    // with "(" unclosed does not parse.
    async formatText(text) {
      if ((text.match(/\(/g) || []).length !== (text.match(/\)/g) || []).length) throw new ApiError(422, { error: 'does not parse' });
      return text.trim() + '\n';
    },
    writeBehind(name, text) { disk.set(name, { text, etag: tag(name, text) }); return disk.get(name).etag; },
  };
}

function setup() {
  const api = fakeLibrary({ corner: 'one' });
  const store = createStore(initialState());
  return { api, store, ctx: { getState: store.getState, dispatch: store.dispatch, api } };
}

const edit = (store, text) => store.dispatch({ changes: [{ from: 0, to: store.getState().text.length, insert: text }] });

test('open loads text and etag and clears history', async () => {
  const { store, ctx } = setup();
  edit(store, 'scratch');
  await openFile(ctx, 'corner');
  const st = store.getState();
  assert.equal(st.text, 'one');
  assert.equal(st.file.savedText, 'one');
  assert.equal(st.undoDepth, 0);
});

test('a stale save becomes a conflict and keeps both versions', async () => {
  const { api, store, ctx } = setup();
  await openFile(ctx, 'corner');
  edit(store, 'mine');
  api.writeBehind('corner', 'theirs');
  assert.equal(await saveFile(ctx), null);
  assert.equal(store.getState().file.conflict.reason, 'save');
  assert.equal(api.disk.get('corner').text, 'theirs');
  assert.equal(store.getState().text, 'mine');
  await resolveConflict(ctx, 'overwrite');
  assert.equal(api.disk.get('corner').text, 'mine');
  assert.equal(store.getState().file.conflict, null);
  assert.equal(store.getState().file.savedText, 'mine');
});

test('a conflict holds the disk version; taking it keeps mine one undo away', async () => {
  const { api, store, ctx } = setup();
  await openFile(ctx, 'corner');
  edit(store, 'mine');
  api.writeBehind('corner', 'theirs');
  await saveFile(ctx);
  assert.equal(store.getState().file.conflict.disk.text, 'theirs', 'the disk version, for the diff');
  await resolveConflict(ctx, 'disk');
  let st = store.getState();
  assert.equal(st.text, 'theirs');
  assert.equal(st.file.conflict, null);
  assert.equal(st.file.savedText, 'theirs');
  assert.equal(st.file.etag, api.disk.get('corner').etag, 'the next save is not a conflict');
  store.dispatch({ undo: true });
  st = store.getState();
  assert.equal(st.text, 'mine', 'undo brings my version back');
  await saveFile(ctx);
  assert.equal(api.disk.get('corner').text, 'mine');
});

test('save mine as a copy: a new file with my text, the disk version untouched', async () => {
  const { api, store, ctx } = setup();
  await openFile(ctx, 'corner');
  api.disk.set('corner_mine', { text: 'an older copy', etag: '"x"' });
  edit(store, 'mine');
  const scenario = { text: '{"profile": "rcss2d", "ball": {"x": 1, "y": 2}}', ball: { x: 1, y: 2 }, opponents: [] };
  store.dispatch({ effects: setScenario.of(scenario) });
  api.writeBehind('corner', 'theirs');
  await saveFile(ctx);
  await resolveConflict(ctx, 'copy');
  const st = store.getState();
  assert.equal(st.file.name, 'corner_mine2', 'a name no file has');
  assert.equal(api.disk.get('corner_mine2').text, 'mine');
  assert.equal(api.disk.get('corner').text, 'theirs');
  assert.equal(api.disk.get('corner_mine').text, 'an older copy');
  assert.equal(st.file.conflict, null);
  assert.equal(st.undoDepth, 1, 'the edits stay undoable in the copy');
  assert.deepEqual(st.scenario, scenario, 'with the scenario they were made with');
});

test('a file deleted on disk is a conflict of its own kind', async () => {
  const { api, store, ctx } = setup();
  await openFile(ctx, 'corner');
  edit(store, 'mine');
  api.disk.delete('corner');
  assert.equal(await onLibraryEvent(ctx, 'deleted', { name: 'corner' }), 'deleted');
  assert.equal(store.getState().file.conflict.reason, 'deleted');
  assert.equal(store.getState().file.name, 'corner');
});

test('library events: reload when clean, conflict when modified, ignore own saves', async () => {
  const { api, store, ctx } = setup();
  await openFile(ctx, 'corner');
  const own = store.getState().file.etag;
  assert.equal(await onLibraryEvent(ctx, 'changed', { name: 'corner', etag: own }), 'own');
  assert.equal(await onLibraryEvent(ctx, 'changed', { name: 'other', etag: 'x' }), 'ignored');
  const e1 = api.writeBehind('corner', 'disk v2');
  assert.equal(await onLibraryEvent(ctx, 'changed', { name: 'corner', etag: e1 }), 'reloaded');
  assert.equal(store.getState().text, 'disk v2');
  edit(store, 'my edit');
  const e2 = api.writeBehind('corner', 'disk v3');
  assert.equal(await onLibraryEvent(ctx, 'changed', { name: 'corner', etag: e2 }), 'conflict');
  assert.equal(store.getState().text, 'my edit');
  assert.equal(await onLibraryEvent(ctx, 'deleted', { name: 'corner' }), 'deleted');
});

test('saving a file deleted on disk creates it again', async () => {
  const { api, store, ctx } = setup();
  await openFile(ctx, 'corner');
  edit(store, 'kept');
  api.disk.delete('corner');
  await saveFile(ctx);
  assert.equal(api.disk.get('corner').text, 'kept');
});

test('a file read in canonical form is saved in canonical form; a hand-laid one is not touched', async () => {
  const { api, store, ctx } = setup();
  api.disk.set('made', { text: 'canon\n', etag: '"m"' });
  await openFile(ctx, 'made');
  edit(store, '  mine  ');
  await saveFile(ctx);
  assert.equal(api.disk.get('made').text, 'mine\n');
  assert.equal(store.getState().text, 'mine\n');
  store.dispatch({ undo: true });
  assert.equal(store.getState().text, '  mine  ', 'the formatting is one undo step');

  await openFile(ctx, 'corner');  // "one": not canonical (no newline)
  edit(store, '  by hand  ');
  await saveFile(ctx);
  assert.equal(api.disk.get('corner').text, '  by hand  ');

  api.disk.set('made', { text: 'canon\n', etag: '"m2"' });
  await openFile(ctx, 'made');
  edit(store, 'broken (');
  await saveFile(ctx);
  assert.equal(api.disk.get('made').text, 'broken (', 'a text that does not parse is saved as it is');
});

// Issue 26: `#file=NAME.setplay` titled the page NAME.setplay.setplay.
test('a link naming the file with its extension opens the file by its name', () => {
  assert.equal(fileFromLocation({ hash: '#file=thesis_corner.setplay', search: '' }), 'thesis_corner');
  assert.equal(fileFromLocation({ hash: '#file=thesis_corner', search: '' }), 'thesis_corner');
  assert.equal(fileFromLocation({ hash: '', search: '?file=cambada.strategy.json' }), 'cambada.strategy');
  assert.equal(fileFromLocation({ hash: '', search: '' }), null);
});

// Issue 26: the field's reason stayed the last file's after + New and on strategy files.
test('each file says why it has its field: a strategy its own, a new file the default', async () => {
  const { store, ctx } = setup();
  const profiles = new Map([['rcss2d', {}], ['msl', {}]]);
  store.dispatch({ effects: [setProfiles.of({ profiles, defaultProfile: 'rcss2d' }), ...chooseField('msl', 'scenario'),
    setLibrary.of({ files: [{ name: 'corner' }, { name: 'team.strategy', profile: { name: 'msl', source: 'strategy' } }] })] });
  await openFile(ctx, 'corner');
  assert.equal(store.getState().profileSource, 'default', 'no reason of its own: not the last file\'s');
  ctx.api.disk.set('team.strategy', { text: '{}', etag: '"s"' });
  await openFile(ctx, 'team.strategy');
  assert.deepEqual([store.getState().profileName, store.getState().profileSource], ['msl', 'strategy']);
  startNewFile(ctx, 'fresh', '(setplay)');
  assert.deepEqual([store.getState().profileName, store.getState().profileSource], ['rcss2d', 'default']);
});
