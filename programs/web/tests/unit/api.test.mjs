import test from 'node:test';
import assert from 'node:assert/strict';
import { createApi, ApiError, normalizeProfiles } from '../../src/api.js';

function fakeFetch(responses) {
  const calls = [];
  const fetch = async (url, init) => {
    calls.push({ url, ...init });
    const r = responses.shift();
    return {
      ok: r.status >= 200 && r.status < 300,
      status: r.status,
      headers: { get: (h) => (r.headers || {})[h.toLowerCase()] ?? null },
      text: async () => (typeof r.body === 'string' ? r.body : JSON.stringify(r.body ?? '')),
    };
  };
  return { fetch, calls };
}

test('parse posts the text and returns the body', async () => {
  const { fetch, calls } = fakeFetch([{ status: 200, body: { document: { setplays: [] }, diagnostics: [] } }]);
  const api = createApi({ fetch });
  const result = await api.parse('(setplay)', 'msl');
  assert.deepEqual(result.document, { setplays: [] });
  assert.equal(calls[0].url, '/api/parse');
  assert.equal(calls[0].method, 'POST');
  assert.deepEqual(JSON.parse(calls[0].body), { text: '(setplay)', profile: 'msl' });
});

test('formatNode sends node and kind, returns the fragment', async () => {
  const { fetch, calls } = fakeFetch([{ status: 200, body: { text: '(pt :x 1 :y 2)' } }]);
  const api = createApi({ fetch });
  assert.equal(await api.formatNode({ point: 'xy', x: 1, y: 2 }, 'point'), '(pt :x 1 :y 2)');
  assert.deepEqual(JSON.parse(calls[0].body), { node: { point: 'xy', x: 1, y: 2 }, kind: 'point' });
});

test('a stale save is an ApiError 409 carrying the current etag', async () => {
  const { fetch, calls } = fakeFetch([{ status: 409, body: { error: 'library file changed since it was read', etag: '"h-2"' } }]);
  const api = createApi({ fetch });
  await assert.rejects(api.saveFile('corner', 'text', '"h-1"'), (e) => e instanceof ApiError && e.status === 409 && e.body.etag === '"h-2"');
  assert.equal(calls[0].url, '/api/library/corner');
  assert.equal(calls[0].method, 'PUT');
  assert.equal(calls[0].headers['If-Match'], '"h-1"');
});

test('readFile returns text and etag; names lose their suffix and are encoded', async () => {
  const { fetch, calls } = fakeFetch([{ status: 200, body: '(setplay)', headers: { etag: '"h-9"' } }]);
  const api = createApi({ fetch });
  assert.deepEqual(await api.readFile('my corner.setplay'), { text: '(setplay)', etag: '"h-9"', saveRefused: null });
  assert.equal(calls[0].url, '/api/library/my%20corner');
});

test('readFile passes on the server saying the file is too large to save', async () => {
  const said = 'the file has 9000000 bytes, more than the 8388608 a save may send: it can be read here but not saved';
  const { fetch } = fakeFetch([{ status: 200, body: '; big', headers: { etag: '"h-1"', 'x-save-refused': said } }]);
  assert.equal((await createApi({ fetch }).readFile('big')).saveRefused, said);
});

test('errors without JSON bodies still become ApiErrors', async () => {
  const { fetch } = fakeFetch([{ status: 500, body: 'boom' }]);
  await assert.rejects(createApi({ fetch }).profiles(), (e) => e.status === 500 && e.message === 'boom');
});

test('delete sends If-Match only when given; preview start', async () => {
  const { fetch, calls } = fakeFetch([{ status: 200, body: { deleted: true } }, { status: 200, body: { id: 'p1', events: '/api/preview/p1/events' } }]);
  const api = createApi({ fetch });
  await api.deleteFile('a');
  assert.equal(calls[0].headers['If-Match'], undefined);
  const p = await api.startPreview({ text: 't' });
  assert.equal(p.events, '/api/preview/p1/events');
});

test('normalizeProfiles indexes profiles by name', () => {
  const p = normalizeProfiles({ defaultProfile: 'rcss2d', profiles: [{ name: 'rcss2d', length: 105 }], playModes: ['play_on'] });
  assert.equal(p.profiles.get('rcss2d').length, 105);
  assert.deepEqual(p.playModes, ['play_on']);
  assert.deepEqual(normalizeProfiles(null).actions, []);
  assert.deepEqual(normalizeProfiles(null).semantics, []);
  const rows = [{ name: 'thesis', description: 'd' }, { name: 'fcportugal', description: 'e' }];
  assert.deepEqual(normalizeProfiles({ semantics: rows }).semantics, rows);
});
