// Wires the editor: one store, the API client, the parse sync, and the views. Views
// render from the store and send commands; they never call each other.
import { h, downloadText } from './dom.js';
import * as effects from './store.js';
import { createStore, initialState, isDirty, setSelection, setUi, setTarget, setProfiles, setProfileName, chooseField } from './store.js';
import { createApi, normalizeProfiles } from './api.js';
import { startParseSync } from './sync.js';
import { undo, redo, selectStep, hasPendingEdits } from './commands.js';
import { nodePathAtByte } from './model.js';
import { createFieldView } from './field.js';
import { createStepGraph } from './graph.js';
import { createInspector } from './inspector.js';
import { createTextPane } from './textpane.js';
import { createDiagnosticsPanel } from './diagnostics.js';
import { createLibraryPanel } from './library.js';
import { createConflictBanner } from './conflict.js';
import { createPreviewPlayer } from './preview.js';
import { createEvaluatePanel } from './evaluate.js';
import { createFormationEditor } from './formation.js';
import { isStrategyName } from './api.js';
import { bindingOf } from './keymap.js';
import { refreshLibrary, openFile, onLibraryEvent, exportForLibrary, setProfile, fileFromLocation } from './files.js';
import { createHelp } from './help.js';
import { downloadSetplayText, copySetplayText, downloadFigureSvg, downloadFigurePng } from './downloads.js';

const $ = (id) => document.getElementById(id);

const PROFILE_SOURCE = { scenario: 'from the scenario', choice: 'your choice', coordinates: 'from the coordinates', strategy: 'the strategy file\'s', default: 'the default' };

// The user's field choice per file, kept in the browser (a choice, not part of the file).
function profileMemory() {
  const key = (name) => 'setplay.profile.' + name;
  return {
    get: (name) => { try { return localStorage.getItem(key(name)); } catch { return null; } },
    set: (name, profile) => { try { localStorage.setItem(key(name), profile); } catch { /* private mode */ } },
  };
}

// Shows `banner` while the server cannot be reached and pings it every `every` ms until
// it answers. Requests that fail meanwhile fail visibly (their callers say so); the
// text in the page is kept.
function watchServer(api, banner, { onBack, every = 2000 }) {
  let timer = null;
  let down = false;
  const show = () => {
    banner.replaceChildren(h('strong', {}, 'Server unreachable. '),
      `The editor's server at ${location.host} does not answer; retrying every ${every / 1000} s. Your text stays in this page; save once it is back.`);
    banner.hidden = false;
  };
  const retry = async () => {
    timer = null;
    if (!(await api.ping()) && down && !timer) timer = setTimeout(retry, every);
  };
  api.onReachability((reachable) => {
    if (!reachable && !down) {
      down = true;
      document.body.classList.add('server-down');
      show();
      if (!timer) timer = setTimeout(retry, every);
    } else if (reachable && down) {
      down = false;
      document.body.classList.remove('server-down');
      banner.hidden = true;
      clearTimeout(timer);
      timer = null;
      onBack();
    }
  });
}

// The controls that work on a setplay's text only (disabled while a strategy file is open).
const SETPLAY_ONLY = ['btn-export', 'btn-download-svg', 'btn-download-png', 'target'];

async function main() {
  // The token `setplay serve` printed in the address came back as an HttpOnly cookie with
  // this page: it leaves the address (history, bookmarks, a shared link) at once.
  if (new URLSearchParams(location.search).has('token')) {
    const query = new URLSearchParams(location.search);
    query.delete('token');
    const rest = query.toString();
    history.replaceState(null, '', location.pathname + (rest ? '?' + rest : '') + location.hash);
  }
  const api = createApi();
  const store = createStore(initialState());
  const sync = startParseSync(store, api, { onError: (e) => notify('Parse failed: ' + e.message, 'bad') });
  const ctx = { getState: store.getState, dispatch: store.dispatch, api, flushParse: () => sync.flush(), profileMemory: profileMemory() };
  // For tests and the benchmark: `effects`, the store's effects (store.js); `pendingEdits()`:
  // an edit is still waiting for the engine.
  window.setplayEditor = { store, ctx, api, sync, effects, pendingEdits: () => hasPendingEdits(ctx) };

  let toastTimer = null;
  function notify(message, kind = 'ok') {
    const el = $('toast');
    el.textContent = message;
    el.className = 'toast show ' + kind;
    clearTimeout(toastTimer);
    toastTimer = setTimeout(() => { el.className = 'toast'; }, 3500);
  }

  const player = createPreviewPlayer($('preview'), store, api, {
    onProfile: (name) => {
      if (!store.getState().profiles?.profiles.has(name)) return;
      store.dispatch({ effects: chooseField(name, 'scenario') });
    },
  });
  createFieldView($('field'), store, ctx, { getPreviewFrame: player.getFrame });
  createStepGraph($('graph'), store, ctx, { getPreviewFrame: player.getFrame });
  createInspector($('inspector'), store, ctx);
  const help = createHelp($('help'), store);
  createConflictBanner($('conflict'), store, ctx, { notify });
  const library = createLibraryPanel($('library'), store, ctx, {
    notify,
    // A new file's text is core's template (POST /api/template), written by the printer.
    newSetplayText: (name) => api.template(name),
  });
  const text = createTextPane($('text'), store, {
    onUndo: () => undo(ctx),
    onRedo: () => redo(ctx),
    onSave: () => library.save(),
    // Moving the cursor in the text selects the step it is in.
    onCursor: (byte) => {
      const st = store.getState();
      const path = st.model ? nodePathAtByte(st.model, byte) : null;
      if (path && path[2] === 'steps' && typeof path[3] === 'number' && (path[3] !== st.selection.step || path[1] !== st.selection.setplay)) {
        store.dispatch({ effects: setSelection.of({ setplay: path[1], step: path[3], transition: path[4] === 'transitions' ? path[5] : null, item: null }) });
      }
    },
  });
  Object.assign(window.setplayEditor, { text, player });
  // Clicking a cause plays its first trial in the preview player, above the panel.
  const evaluate = createEvaluatePanel($('evaluate'), store, api, {
    notify,
    openTrial: (trial) => { player.run(trial); $('preview').scrollIntoView({ block: 'nearest' }); },
  });
  window.setplayEditor.evaluate = evaluate;
  createDiagnosticsPanel($('diagnostics'), store, { reveal: (span) => text.revealSpan(span) });
  // A strategy file opens in the formation editor instead of the setplay views.
  window.setplayEditor.formation = createFormationEditor($('formation'), store, ctx, { notify });

  // Header: file name, state, and the main actions.
  const fileLabel = $('file-name');
  const stateLabel = $('file-state');
  store.subscribe((st, prev) => {
    if (st.file === prev.file && st.text === prev.text && st.undoDepth === prev.undoDepth && st.redoDepth === prev.redoDepth) return;
    fileLabel.textContent = !st.file.name ? 'no file' : isStrategyName(st.file.name) ? st.file.name + '.json' : st.file.name + '.setplay';
    stateLabel.textContent = st.file.conflict ? 'conflict' : isDirty(st) ? 'modified' : st.file.name ? 'saved' : '';
    stateLabel.className = 'file-state ' + (st.file.conflict ? 'bad' : isDirty(st) ? 'dirty' : 'clean');
    // Opened, but larger than a save may send: said at once, not at the first save.
    $('save-refused').hidden = !st.file.saveRefused;
    $('save-refused').textContent = st.file.saveRefused ? `${st.file.name} cannot be saved from this editor: ${st.file.saveRefused}.` : '';
    $('btn-undo').disabled = !st.undoDepth;
    $('btn-redo').disabled = !st.redoDepth;
    document.title = (isDirty(st) ? '● ' : '') + (st.file.name || 'Setplay editor') + ' — Setplay editor';
    // A strategy file is JSON: what reads a setplay does not apply to it (issue 26, F7).
    const strategy = isStrategyName(st.file.name);
    for (const id of SETPLAY_ONLY) {
      $(id).disabled = strategy;
      $(id).title = strategy ? 'Not for a strategy file' : $(id).dataset.title || $(id).title;
    }
    $('btn-download-text').textContent = strategy ? 'Strategy file (.strategy.json)' : 'Setplay text (.setplay)';
  });
  for (const id of SETPLAY_ONLY) $(id).dataset.title = $(id).title;
  $('btn-undo').onclick = () => undo(ctx);
  $('btn-redo').onclick = () => redo(ctx);
  $('btn-save').onclick = () => library.save();
  $('btn-help').onclick = () => help.toggle();
  $('profile').onchange = (e) => setProfile(ctx, e.target.value);
  store.subscribe((st, prev) => {
    if (st.profileName === prev.profileName && st.profileSource === prev.profileSource) return;
    $('profile').value = st.profileName;
    $('profile-source').textContent = PROFILE_SOURCE[st.profileSource] || '';
    if (st.profileName !== prev.profileName) sync.refresh();
  });
  $('target').onchange = (e) => store.dispatch({ effects: setTarget.of(e.target.value) });
  $('btn-export').onclick = () => exportForLibrary(ctx, { download: downloadText, notify }).catch((e) => notify('Export: ' + e.message, 'bad'));
  store.subscribe((st, prev) => { if (st.target !== prev.target) { $('target').value = st.target; sync.refresh(); } });
  const menuAction = (fn, done) => async () => {
    $('download-menu').open = false;
    try { notify(done(await fn())); } catch (e) { notify(e.message, 'bad'); }
  };
  $('btn-download-text').onclick = menuAction(() => downloadSetplayText(store.getState()), (name) => `Downloaded ${name}`);
  $('btn-copy-text').onclick = menuAction(() => copySetplayText(store.getState()), () => 'The text is on the clipboard');
  $('btn-download-svg').onclick = menuAction(() => downloadFigureSvg(ctx), (name) => `Downloaded ${name}`);
  $('btn-download-png').onclick = menuAction(() => downloadFigurePng(ctx), (name) => `Downloaded ${name}`);

  // Narrow windows show one pane at a time (style.css); the tabs choose which.
  const showPane = (pane) => {
    document.body.dataset.pane = pane;
    for (const b of $('pane-tabs').querySelectorAll('button')) b.setAttribute('aria-pressed', String(b.dataset.pane === pane));
  };
  for (const b of $('pane-tabs').querySelectorAll('button')) b.onclick = () => showPane(b.dataset.pane);
  showPane('center');

  // Global shortcuts, from keymap.js's table (the text pane handles its own Ctrl+Z/S
  // while it has focus).
  const actions = {
    help: () => help.toggle(),
    undo: () => undo(ctx),
    redo: () => redo(ctx),
    save: () => library.save(),
    previousStep: (st) => { if (st.selection.step > 0) selectStep(ctx, st.selection.step - 1); },
    nextStep: (st) => { if (st.selection.step < (st.model?.setplays?.[st.selection.setplay]?.steps || []).length - 1) selectStep(ctx, st.selection.step + 1); },
    focusField: () => $('field').querySelector('svg.field')?.focus(),
    focusGraph: () => $('graph').querySelector('.node')?.focus(),
    focusText: () => text.focus(),
    focusProblems: () => $('diagnostics').querySelector('.diag')?.focus(),
    focusInspector: () => $('inspector').querySelector('input, select, textarea, button')?.focus(),
    regions: (st) => store.dispatch({ effects: setUi.of({ showRegions: !st.ui.showRegions }) }),
    live: () => player.setLive(!store.getState().ui.live),
    preview: () => player.run(),
    playPause: () => player.togglePlay(),
    stepCycle: () => player.step(),
    nextEvent: () => player.nextEvent(),
    escape: (st) => { if (st.ui.help) help.toggle(false); else if (st.preview?.active) player.close(); },
  };
  // The preview and the steps are a setplay's: not for a strategy file.
  const SETPLAY_ACTIONS = new Set(['previousStep', 'nextStep', 'preview', 'playPause', 'stepCycle', 'nextEvent', 'live']);
  document.addEventListener('keydown', (e) => {
    const binding = bindingOf(e);
    if (!binding) return;
    const inText = e.target.closest?.('.cm-editor');
    const inForm = ['INPUT', 'SELECT', 'TEXTAREA'].includes(e.target.tagName);
    const { action, row } = binding;
    if (inText && !row.inText) return;
    if (inForm && !row.inText) return;
    if (!row.anywhere && (e.altKey || (inForm || inText))) return;
    const st = store.getState();
    if (isStrategyName(st.file.name) && SETPLAY_ACTIONS.has(action)) return;
    // Space plays only where it does not press a button or type.
    if (action === 'playPause' && !(e.target === document.body || e.target.closest('#preview'))) return;
    if (row.anywhere || action === 'help' || action === 'focusText' || action === 'playPause') e.preventDefault();
    actions[action](st);
  });
  window.addEventListener('beforeunload', (e) => { if (isDirty(store.getState())) { e.preventDefault(); e.returnValue = ''; } });

  // The server's state: a banner while it cannot be reached, and a retry every 2 s.
  watchServer(api, $('server-status'), { onBack: () => { notify('The server is back'); sync.resend(); refreshLibrary(ctx).catch(() => {}); } });

  // The vocabulary, the library listing and the file the link names, all at once; the
  // field and the forms are built from the vocabulary, so it is applied first.
  const wanted = fileFromLocation(location);
  const [vocabulary, listing, wantedRead] = await Promise.allSettled([
    api.profiles(), api.listLibrary(), wanted ? api.readFile(wanted) : Promise.resolve(null)]);
  if (vocabulary.status === 'fulfilled') {
    const profiles = normalizeProfiles(vocabulary.value);
    store.dispatch({ effects: [setProfiles.of(profiles), setProfileName.of(profiles.defaultProfile)] });
    $('profile').replaceChildren(...[...profiles.profiles.keys()].map((n) => h('option', { value: n, selected: n === profiles.defaultProfile }, n)));
  } else {
    notify('Cannot reach the server: ' + vocabulary.reason.message, 'bad');
  }

  // Library: list, follow changes on disk, open the file named in the URL or the first.
  try {
    if (listing.status === 'rejected') throw listing.reason;
    const files = await refreshLibrary(ctx, listing.value);
    if (wanted && wantedRead.status === 'fulfilled') await openFile(ctx, wanted, wantedRead.value);
    else {
      if (wanted) notify(`Cannot open ${wanted}: ${wantedRead.reason.message}`, 'bad');
      // The first setplay; a library of strategy files alone opens its first one.
      const first = files.find((f) => f.kind !== 'strategy') || files[0];
      if (first) await openFile(ctx, first.name);
    }
  } catch (e) {
    notify('Library: ' + e.message, 'bad');
  }
  // The address names the open file (`#file=NAME`): a reload or a shared link opens it.
  const nameInAddress = (st) => {
    const hash = st.file.name ? '#file=' + encodeURIComponent(st.file.name) : '';
    if (location.hash !== hash || location.search) history.replaceState(null, '', location.pathname + hash);
  };
  store.subscribe((st, prev) => { if (st.file.name !== prev.file.name) nameInAddress(st); });
  nameInAddress(store.getState());
  window.addEventListener('hashchange', () => {
    const name = fileFromLocation(location);
    const st = store.getState();
    if (!name || name === st.file.name) return;
    if (isDirty(st) && !confirm('Discard the unsaved changes of ' + st.file.name + '?')) {
      nameInAddress(st);
      return;
    }
    openFile(ctx, name).catch((e) => notify(`Cannot open ${name}: ${e.message}`, 'bad'));
  });
  const events = api.libraryEvents();
  for (const kind of ['created', 'changed', 'deleted']) {
    events.addEventListener(kind, (ev) => {
      let data = null;
      try { data = JSON.parse(ev.data); } catch { return; }
      onLibraryEvent(ctx, kind, data).then((what) => {
        if (what === 'reloaded') notify(`${data.name} changed on disk and was reloaded`);
        if (what === 'conflict') notify(`${data.name} changed on disk — see the banner`, 'bad');
      }).catch((e) => notify(e.message, 'bad'));
    });
  }
  events.addEventListener('open', () => refreshLibrary(ctx).catch(() => {}));
  // The stream reconnects by itself; a failure may mean the server is gone: ask.
  events.addEventListener('error', () => { api.ping(); });
  document.body.classList.add('ready');
}

main();
