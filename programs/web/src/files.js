// File commands: open, new, duplicate, save, delete, and what to do when a file changed
// on disk (a 409 on save, or a library event). Nothing the user typed is ever dropped
// silently: a conflict keeps both versions until the user chooses.
import {
  diffText, setModel, setDiagnostics, setSelection, setScenario, setFile, setHighlight, setLibrary, setTarget, chooseField,
} from './store.js';
import { ApiError, isStrategyName } from './api.js';
import { pendingSettled } from './commands.js';

// `keepHistory`: the same text under another name (a copy) carries on the same edits,
// the scenario's too.
function loadText(ctx, name, text, etag, { isNew = false, saveRefused = null, keepHistory = false } = {}) {
  const st = ctx.getState();
  ctx.dispatch({
    changes: diffText(st.text, text),
    effects: [
      setModel.of({ model: null, modelVersion: -1 }), setDiagnostics.of([]),
      setSelection.of({ setplay: 0, step: 0, transition: null, item: null }),
      ...(keepHistory ? [] : [setScenario.of({ text: null, ball: null, opponents: [] })]),
      setFile.of({ name, etag, savedText: isNew ? '' : text, conflict: null, status: isNew ? 'new' : 'opened', isNew, saveRefused }),
      setHighlight.of(null),
    ],
    resetHistory: !keepHistory,
    annotations: { origin: 'load', addToHistory: false },
  });
}

// A new file: in the page only, unsaved, until saveFile() creates it in the library.
export function startNewFile(ctx, name, text) {
  loadText(ctx, name, text, null, { isNew: true });
  // The template's coordinates are the default field's (issue 26: the reason was stale).
  const fallback = ctx.getState().profiles?.defaultProfile;
  ctx.dispatch({ effects: chooseField(fallback, 'default') });
}

// The field a file is drawn on (docs/profiles.md): the scenario beside it names one;
// failing that, the user's earlier choice for that file; failing that, the one its
// coordinates fit (the listing's `profile`, computed by core).
export function chooseProfile(entry, remembered, known) {
  const ok = (name) => name && (!known || known.has(name));
  // A strategy file names its own field: no choice overrides it.
  if (entry?.profile?.source === 'strategy' && ok(entry.profile.name)) return { name: entry.profile.name, source: 'strategy' };
  if (entry?.profile?.source === 'scenario' && ok(entry.profile.name)) return { name: entry.profile.name, source: 'scenario' };
  if (ok(remembered)) return { name: remembered, source: 'choice' };
  if (ok(entry?.profile?.name)) return { name: entry.profile.name, source: 'coordinates' };
  return null;
}

// `read` is the file's {text, etag} when already fetched (the first open, in parallel).
export async function openFile(ctx, name, read = null) {
  const { text, etag, saveRefused = null } = read || await ctx.api.readFile(name);
  loadText(ctx, name, text, etag, { saveRefused });
  const st = ctx.getState();
  const entry = st.library.files.find((f) => f.name === name);
  const profile = chooseProfile(entry, ctx.profileMemory?.get(name), st.profiles?.profiles);
  // Without a reason of its own the file keeps the field shown, and says so: the last
  // file's reason would be stale (issue 26).
  ctx.dispatch({ effects: profile ? chooseField(profile.name, profile.source) : chooseField(null, 'default') });
  return ctx.getState();
}

// The user picked a field for the open file: remembered for that file.
export function setProfile(ctx, name) {
  const st = ctx.getState();
  if (st.file.name) ctx.profileMemory?.set(st.file.name, name);
  ctx.dispatch({ effects: chooseField(name, 'choice') });
}

// The file a link names: `#file=NAME` (what the editor writes), or `?file=NAME`.
// A link may name the file as it is on disk (`NAME.setplay`, `NAME.strategy.json`): the
// page's name has no extension, or the title would read NAME.setplay.setplay.
export function fileFromLocation(location) {
  const hash = new URLSearchParams(String(location.hash || '').replace(/^#/, '')).get('file');
  const name = hash || new URLSearchParams(location.search || '').get('file') || null;
  return name && name.replace(/\.setplay$/, '').replace(/\.strategy\.json$/, '.strategy');
}

export async function refreshLibrary(ctx, listed = null) {
  const files = listed || await ctx.api.listLibrary();
  ctx.dispatch({ effects: setLibrary.of({ files }) });
  return files;
}

// The canonical form of `text` when it parses, else null (docs/api.md, POST /api/format).
async function canonical(ctx, text) {
  try {
    return await ctx.api.formatText(text);
  } catch (e) {
    if (e instanceof ApiError && e.status === 422) return null;
    throw e;
  }
}

// A file that was in the printer's canonical form when it was read (every file the editor
// creates is) is saved in that form, so that it always passes `setplay fmt --check`; the
// change is one undo step. A file laid out by hand keeps its layout.
async function keepCanonical(ctx) {
  const st = ctx.getState();
  if (isStrategyName(st.file.name)) return st.text;  // JSON: kept as laid out, edits patch it
  const wasCanonical = st.file.isNew || (await canonical(ctx, st.file.savedText)) === st.file.savedText;
  if (!wasCanonical) return st.text;
  const formatted = await canonical(ctx, st.text);
  const now = ctx.getState();
  if (formatted === null || formatted === now.text || now.text !== st.text) return now.text;
  ctx.dispatch({ changes: diffText(now.text, formatted), annotations: { origin: 'format' } });
  return formatted;
}

// Saves with If-Match. A 409 becomes a conflict the user resolves; nothing is lost.
export async function saveFile(ctx, { overwrite = false } = {}) {
  if (!ctx.getState().file.name) return null;
  // What the user did before pressing save is in the file: edits on their way land first.
  await pendingSettled(ctx);
  const text = await keepCanonical(ctx);
  const st = ctx.getState();
  if (st.file.isNew) {
    // POST refuses a name that exists meanwhile (409): nothing is overwritten.
    const result = await ctx.api.createFile(st.file.name, text);
    ctx.dispatch({ effects: setFile.of({ name: result.name || st.file.name, etag: result.etag, savedText: text, conflict: null, status: 'saved', isNew: false }) });
    await refreshLibrary(ctx);
    return result;
  }
  const etag = overwrite ? (st.file.conflict?.etag || '*') : st.file.etag;
  try {
    const result = await ctx.api.saveFile(st.file.name, text, etag);
    ctx.dispatch({ effects: setFile.of({ etag: result.etag, savedText: text, conflict: null, status: 'saved' }) });
    return result;
  } catch (e) {
    if (e instanceof ApiError && e.status === 409) {
      ctx.dispatch({ effects: setFile.of({ conflict: { reason: 'save', etag: e.body.etag || null, disk: null }, status: 'conflict' }) });
      await loadDiskVersion(ctx);
      return null;
    }
    if (e instanceof ApiError && e.status === 404) {
      // Deleted on disk meanwhile: create it again from what the user has.
      const result = await ctx.api.createFile(st.file.name, text);
      ctx.dispatch({ effects: setFile.of({ etag: result.etag, savedText: text, conflict: null, status: 'saved' }) });
      return result;
    }
    throw e;
  }
}

// The disk's version of the open file, for the conflict view: {text, etag}, or
// {deleted: true}. Kept in the conflict until the user chooses.
export async function loadDiskVersion(ctx) {
  const name = ctx.getState().file.name;
  let disk;
  try {
    disk = await ctx.api.readFile(name);
  } catch (e) {
    if (!(e instanceof ApiError) || e.status !== 404) throw e;
    disk = { deleted: true };
  }
  const st = ctx.getState();
  if (st.file.name !== name || !st.file.conflict) return null;
  const conflict = { ...st.file.conflict, disk, etag: disk.etag || st.file.conflict.etag };
  if (disk.deleted) conflict.reason = 'deleted';
  ctx.dispatch({ effects: setFile.of({ conflict }) });
  return disk;
}

// A name for a copy that no library file has: NAME_mine, NAME_mine2, …
export function copyName(name, files) {
  const taken = new Set(files.map((f) => f.name));
  // A strategy file's name keeps its kind: NAME_mine.strategy.
  const suffix = isStrategyName(name) ? '.strategy' : '';
  const base = suffix ? name.slice(0, -suffix.length) : name;
  for (let n = 1; ; n++) {
    const candidate = `${base}_mine${n === 1 ? '' : n}`.slice(-100) + suffix;
    if (!taken.has(candidate)) return candidate;
  }
}

// Conflict choices (docs/api.md has the save rules):
//  overwrite: write my text over the disk's version;
//  disk:      take the disk's version; my text stays one undo away;
//  copy:      save my text as a new file and open it; the disk's version stays as it is.
export async function resolveConflict(ctx, choice) {
  const st = ctx.getState();
  const conflict = st.file.conflict;
  if (choice === 'overwrite') return saveFile(ctx, { overwrite: true });
  if (choice === 'disk') {
    const disk = conflict?.disk && !conflict.disk.deleted ? conflict.disk : await ctx.api.readFile(st.file.name);
    ctx.dispatch({
      changes: diffText(st.text, disk.text),
      effects: setFile.of({ etag: disk.etag, savedText: disk.text, conflict: null, status: 'reloaded' }),
      annotations: { origin: 'reload' },  // in the history: undo brings my text back
    });
    return ctx.getState();
  }
  if (choice === 'copy') {
    const name = copyName(st.file.name, await ctx.api.listLibrary());
    return createFile(ctx, name, st.text, { keepHistory: true });
  }
  return ctx.getState();
}

export async function createFile(ctx, name, text, { keepHistory = false } = {}) {
  const result = await ctx.api.createFile(name, text);
  await refreshLibrary(ctx);
  loadText(ctx, result.name || name, text, result.etag, { keepHistory });
  return result;
}

export async function deleteFile(ctx, name) {
  const st = ctx.getState();
  const etag = st.file.name === name ? st.file.etag : undefined;
  await ctx.api.deleteFile(name, etag);
  if (st.file.name === name) {
    ctx.dispatch({ effects: setFile.of({ name: null, etag: null, savedText: '', conflict: null, status: 'deleted' }) });
  }
  return refreshLibrary(ctx);
}

// A library event from GET /api/library/events. An open file that changed on disk
// reloads when the user has no unsaved change, and raises a conflict when they do.
export async function onLibraryEvent(ctx, kind, data) {
  const st = ctx.getState();
  if (kind === 'created' || kind === 'deleted' || kind === 'changed') refreshLibrary(ctx).catch(() => {});
  if (!st.file.name || data?.name !== st.file.name) return 'ignored';
  if (kind === 'changed' || kind === 'created') {
    if (data.etag && data.etag === st.file.etag) return 'own';
    if (st.text === st.file.savedText) {
      await openFile(ctx, st.file.name);
      ctx.dispatch({ effects: setFile.of({ status: 'reloaded' }) });
      return 'reloaded';
    }
    ctx.dispatch({ effects: setFile.of({ conflict: { reason: 'disk', etag: data.etag || null, disk: null }, status: 'conflict' }) });
    await loadDiskVersion(ctx);
    return 'conflict';
  }
  if (kind === 'deleted') {
    ctx.dispatch({ effects: setFile.of({ status: 'deleted on disk', conflict: { reason: 'deleted', etag: null, disk: { deleted: true } } }) });
    return 'deleted';
  }
  return 'ignored';
}

// The text the FC Portugal library loads, handed to `download`. A refusal is not an
// error of the editor: its reasons are the target's findings in the diagnostics list.
export async function exportForLibrary(ctx, { download, notify }) {
  const st = ctx.getState();
  try {
    const result = await ctx.api.exportText(st.text, { target: 'fcportugal', profile: st.profileName });
    const name = `${st.file.name || 'setplay'}.fcportugal.setplay`;
    download(name, result.text);
    const rewrites = (result.diagnostics || []).length;
    notify(`Exported ${name}` + (rewrites ? ` (${rewrites} rewrite${rewrites === 1 ? '' : 's'}: ${result.diagnostics[0].message})` : ''));
    return result;
  } catch (e) {
    if (!(e instanceof ApiError) || e.status !== 422) throw e;
    if (st.target !== 'fcportugal') ctx.dispatch({ effects: setTarget.of('fcportugal') });
    const first = e.body?.diagnostics?.find((d) => d.severity === 'error');
    notify('Not exported: ' + (first ? `${first.line}:${first.column} ${first.message}` : e.message), 'bad');
    return null;
  }
}
