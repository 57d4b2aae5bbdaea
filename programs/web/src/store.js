// The document store: one CodeMirror EditorState (@codemirror/state) holds everything
// the page knows. The setplay text is its document; every other part (the model and its
// geometry, the diagnostics, the selection, the scenario, the file, the live preview, the
// UI...) is a StateField, changed only by the named StateEffects below. The text pane is
// an EditorView of this same state (textpane.js), so there is no second copy to keep in
// step. Undo is CodeMirror's history(): text changes invert themselves, and
// `invertedEffects` gives back the model, the selection and the engine's scenario as they
// were. Annotations decide how a transaction enters the history: `addToHistory: false`
// (server echoes, loads) stays out, and transactions of one document that share a
// `group` (one drag, one burst of typing) are one undo step.
import { EditorState, StateField, StateEffect, Annotation, Transaction, Compartment, ChangeSet } from '@codemirror/state';
import { history, undo as undoCommand, redo as redoCommand, undoDepth, redoDepth, invertedEffects } from '@codemirror/commands';
import { byteEdits, mapSpans } from './model.js';
import { offsetMap } from './utf8.js';

// ---------------------------------------------------------------------- text changes
// A change is {from, to, insert} in string indices of the text before the transaction.
export function normalizeChanges(changes) {
  const sorted = changes.slice().sort((a, b) => a.from - b.from || a.to - b.to);
  for (let i = 0; i < sorted.length; i++) {
    const c = sorted[i];
    if (!(c.from >= 0 && c.to >= c.from) || typeof c.insert !== 'string') throw new Error('bad change');
    if (i > 0 && c.from < sorted[i - 1].to) throw new Error('overlapping changes');
  }
  return sorted;
}

// One change covering the difference between two texts (common prefix and suffix kept).
export function diffText(a, b) {
  if (a === b) return [];
  let start = 0;
  const min = Math.min(a.length, b.length);
  while (start < min && a.charCodeAt(start) === b.charCodeAt(start)) start++;
  let endA = a.length, endB = b.length;
  while (endA > start && endB > start && a.charCodeAt(endA - 1) === b.charCodeAt(endB - 1)) { endA--; endB--; }
  return [{ from: start, to: endA, insert: b.slice(start, endB) }];
}

// A transaction's text changes as {from, to, insert} in the indices of the text before it.
export function changesOf(tr) {
  const out = [];
  tr.changes.iterChanges((fromA, toA, _fromB, _toB, inserted) => out.push({ from: fromA, to: toA, insert: inserted.toString() }));
  return out;
}

// ----------------------------------------------------------------- scenario changes
// The scenario text changes only by the engine's patches (POST /api/scenario/edit): a
// patch {from, to, text} replaces UTF-8 bytes [from, to) of the text. No JavaScript
// writes scenario text; undo gives back the text the engine wrote before.
export function applyBytePatch(text, patch) {
  const map = offsetMap(text);
  if (!(patch.from >= 0 && patch.to >= patch.from && patch.to <= map.totalBytes)) throw new Error('scenario patch beyond the end of the text');
  return text.slice(0, map.toIndex(patch.from)) + patch.text + text.slice(map.toIndex(patch.to));
}

const noScenario = () => ({ text: null, ball: null, opponents: [] });

// ------------------------------------------------------------------------ effects
// How a transaction came about: {origin, group, mergeWithin, parsed, predicted}. Origin
// is edit (a graphical edit), input (typing), server, load, format, reload, strategy,
// undo or redo; `parsed`: the model set with the text is that text's parse.
export const editMeta = Annotation.define();

// The model (docs/json.md) with, optionally, its version and geometry. Without
// `modelVersion` a model is the new text's (null: none).
export const setModel = StateEffect.define();
// The field's geometry as the server resolved it (geometry.js), for the current model.
export const setGeometry = StateEffect.define();
// The engine's answer to a scenario command: {base, patch, undo, ball, opponents}.
export const editScenario = StateEffect.define();
// The scenario forgotten (the engine's default scenario again), as an edit.
export const forgetScenario = StateEffect.define();
// The whole scenario {text, ball, opponents}: a load, undo, redo.
export const setScenario = StateEffect.define();
// Part of the selection {setplay, step, transition, item}.
export const setSelection = StateEffect.define();

const isPlain = (v) => v && typeof v === 'object' && !Array.isArray(v);

// A part of the state set by its own effect; `merge`: an object value is merged into
// the old one; `clearOnEdit`: a text change resets it (a highlight belongs to its text).
function definePart(initial, { merge = false, clearOnEdit = false } = {}) {
  const effect = StateEffect.define();
  const field = StateField.define({
    create: () => initial,
    update(value, tr) {
      let next = clearOnEdit && tr.docChanged ? null : value;
      for (const e of tr.effects) {
        if (e.is(effect)) next = merge && isPlain(next) && isPlain(e.value) ? { ...next, ...e.value } : e.value;
      }
      return next;
    },
  });
  return { effect, field, initial };
}

// Every part but the text, the model and the scenario, with its initial value.
const parts = {
  diagnostics: definePart([]),
  parsePending: definePart(false),
  profiles: definePart(null),            // GET /api/profiles, normalised
  profileName: definePart('rcss2d'),
  profileSource: definePart('default'),  // why that field: scenario | choice | coordinates | strategy | default
  target: definePart('fcportugal'),      // what the diagnostics also check for: a program that loads the file
  highlight: definePart(null, { clearOnEdit: true }),  // {span, path} a diagnostic or hover points at
  file: definePart({ name: null, etag: null, savedText: '', conflict: null, status: '' }, { merge: true }),
  library: definePart({ files: [] }, { merge: true }),
  // The formation editor's view of an open strategy file (formation.js): the ball it shows
  // targets for, the formation, how many robots, and the server's last answer.
  formationView: definePart({ ball: { x: 0, y: 0 }, formation: null, robots: null, selected: 0, view: null, error: null, forText: null, forBall: null }, { merge: true }),
  ui: definePart({ showRegions: false, help: false, message: null, live: true }, { merge: true }),
  live: definePart(null),                // the live preview's last answer (live.js): {result, version, error, ms}
  preview: definePart(null, { merge: true }),  // the preview player's frame (preview.js): {active, cursor, frames, ...}
  // The queues that put edits in order (commands.js, strategy.js): {scenario, strategy, history}.
  queues: definePart({ scenario: null, strategy: null, history: null }, { merge: true }),
};

export const setDiagnostics = parts.diagnostics.effect;
export const setParsePending = parts.parsePending.effect;
export const setProfiles = parts.profiles.effect;
export const setProfileName = parts.profileName.effect;
export const setProfileSource = parts.profileSource.effect;
export const setTarget = parts.target.effect;
export const setHighlight = parts.highlight.effect;
export const setFile = parts.file.effect;
export const setLibrary = parts.library.effect;
export const setFormationView = parts.formationView.effect;
export const setUi = parts.ui.effect;
export const setLiveResult = parts.live.effect;
export const setPreview = parts.preview.effect;
export const setQueue = parts.queues.effect;
export const diagnosticsField = parts.diagnostics.field;
export const highlightField = parts.highlight.field;

// The field chosen and why: both effects at once.
export const chooseField = (profileName, profileSource) =>
  [...(profileName != null ? [setProfileName.of(profileName)] : []), setProfileSource.of(profileSource)];

// ------------------------------------------------------------------------ fields
// The model, the text version it was parsed from, and its geometry. `version` increases
// with every text change; a text change without a new model moves the model's spans.
const modelField = StateField.define({
  create: () => ({ version: 0, model: null, modelVersion: -1, geometry: null }),
  update(v, tr) {
    const version = tr.docChanged ? v.version + 1 : v.version;
    let set = null, geometry;
    for (const e of tr.effects) {
      if (e.is(setModel)) { set = e.value; if ('geometry' in e.value) geometry = e.value.geometry; }
      if (e.is(setGeometry)) geometry = e.value;
    }
    let next = v;
    if (set) {
      next = { version, model: set.model ?? null, modelVersion: set.modelVersion ?? (set.model ? version : -1), geometry: v.geometry };
    } else if (tr.docChanged) {
      next = { ...v, version, model: v.model ? mapSpans(v.model, byteEdits(tr.startState.doc.toString(), changesOf(tr))) : null };
    }
    if (geometry !== undefined && geometry !== next.geometry) next = { ...next, geometry };
    return next;
  },
});

const noSelection = () => ({ setplay: 0, step: 0, transition: null, item: null });
const selectionField = StateField.define({
  create: noSelection,
  update(v, tr) {
    for (const e of tr.effects) if (e.is(setSelection)) v = { ...v, ...e.value };
    return v;
  },
});

const scenarioField = StateField.define({
  create: noScenario,
  update(v, tr) {
    for (const e of tr.effects) {
      if (e.is(editScenario)) {
        const from = v.text ?? e.value.base;
        if (from == null) throw new Error('a scenario patch without a text to apply it to');
        v = { text: applyBytePatch(from, e.value.patch), ball: e.value.ball ?? null, opponents: e.value.opponents || [] };
      } else if (e.is(forgetScenario)) {
        v = noScenario();
      } else if (e.is(setScenario)) {
        v = e.value;
      }
    }
    return v;
  },
});

// The edits on their way to the engine (promises; commands.js trackEdit): undo, redo and
// save wait for them.
export const addPending = StateEffect.define();
export const settlePending = StateEffect.define();
const pendingField = StateField.define({
  create: () => [],
  update(v, tr) {
    for (const e of tr.effects) {
      if (e.is(addPending)) v = [...v, e.value];
      else if (e.is(settlePending)) v = v.filter((p) => p !== e.value);
    }
    return v;
  },
});

const fromHistory = (tr) => tr.isUserEvent('undo') || tr.isUserEvent('redo');

// What a transaction is: its annotation, or, for one the text pane made, typing.
export function metaOf(tr) {
  const meta = tr.annotation(editMeta);
  if (meta) return meta;
  if (tr.isUserEvent('undo')) return { origin: 'undo' };
  if (tr.isUserEvent('redo')) return { origin: 'redo' };
  if (tr.docChanged) return { origin: 'input', group: 'typing', mergeWithin: 1000 };
  return { origin: 'edit' };
}

const changesScenario = (tr) => tr.effects.some((e) => e.is(editScenario) || e.is(forgetScenario) || (e.is(setScenario) && fromHistory(tr)));

// The last undo step: which document it changed, its group and when, so that the next
// transaction of the same group joins it. Undo and redo end it.
const clearTail = StateEffect.define();
const tailField = StateField.define({
  create: () => null,
  update(v, tr) {
    if (fromHistory(tr) || tr.effects.some((e) => e.is(clearTail))) return null;
    if (tr.annotation(Transaction.addToHistory) === false) return v;
    const scenario = changesScenario(tr);
    // A cursor move of the user ends the step (CodeMirror's history notes it there).
    if (!tr.docChanged && !scenario) return tr.selection ? null : v;
    return { doc: tr.docChanged ? 'setplay' : 'scenario', group: metaOf(tr).group || null, time: tr.annotation(Transaction.time) };
  },
});

// Whether a text change joins the last undo step: the same group (within `mergeWithin`),
// and an event CodeMirror's history joins (typing or deleting, or no user event).
function joinsLastStep(tr) {
  if (!tr.docChanged) return false;
  const meta = metaOf(tr);
  const tail = tr.startState.field(tailField, false);
  const userEvent = tr.annotation(Transaction.userEvent);
  return !!(meta.group && tail && tail.doc === 'setplay' && tail.group === meta.group
    && (!userEvent || /^(input\.type|delete)($|\.)/.test(userEvent))
    && (meta.mergeWithin == null || tr.annotation(Transaction.time) - tail.time <= meta.mergeWithin));
}

// What an undo step gives back besides the text: the selection, the model with its
// geometry, and the scenario as the engine wrote it. An undo's own inverse is its redo.
// A change that joins the step carries none: the step's first gives back the state from
// before the step (a drag's step keeps one model, not one per move).
const inverse = invertedEffects.of((tr) => {
  const scenario = changesScenario(tr);
  if (!tr.docChanged && !scenario) return [];
  if (!scenario && joinsLastStep(tr)) return [];
  const start = tr.startState;
  const out = [setSelection.of(start.field(selectionField))];
  if (tr.docChanged) {
    const m = start.field(modelField);
    out.push(setModel.of({ model: m.model, geometry: m.geometry }));
  }
  if (scenario) out.push(setScenario.of(start.field(scenarioField)));
  return out;
});

const HISTORY_LIMIT = 500;
const historyExtension = history({
  minDepth: HISTORY_LIMIT,
  newGroupDelay: Number.MAX_SAFE_INTEGER,  // grouping is by `group` (joinToEvent), not by time alone
  joinToEvent: joinsLastStep,
});
const historySlot = new Compartment();
// The text pane's extensions (textpane.js), added when it is made.
export const viewSlot = new Compartment();

// --------------------------------------------------------------------------- state
// The state as plain values (what getState() returns), with `overrides`: the start of a
// store, or a state for the pure functions that read one.
export function initialState(overrides = {}) {
  const base = { text: '', version: 0, model: null, modelVersion: -1, geometry: null, selection: noSelection(), scenario: noScenario(), pending: [] };
  for (const [key, part] of Object.entries(parts)) base[key] = part.initial;
  return { ...base, undoDepth: 0, redoDepth: 0, ...overrides };
}

function createEditorState(init) {
  return EditorState.create({
    doc: init.text,
    extensions: [
      modelField.init(() => ({ version: init.version, model: init.model, modelVersion: init.modelVersion, geometry: init.geometry ?? null })),
      selectionField.init(() => init.selection),
      scenarioField.init(() => init.scenario),
      pendingField.init(() => init.pending || []),
      ...Object.entries(parts).map(([key, part]) => part.field.init(() => init[key])),
      tailField, inverse, historySlot.of(historyExtension), viewSlot.of([]),
    ],
  });
}

// The plain view of an EditorState; unchanged parts keep their identity, so that views
// tell what changed by comparing with the previous one.
function snapshotOf(state, prev) {
  const m = state.field(modelField);
  const st = {
    text: prev && prev.editorState.doc === state.doc ? prev.text : state.doc.toString(),
    version: m.version, model: m.model, modelVersion: m.modelVersion, geometry: m.geometry,
    selection: state.field(selectionField), scenario: state.field(scenarioField), pending: state.field(pendingField),
    undoDepth: undoDepth(state), redoDepth: redoDepth(state),
  };
  for (const [key, part] of Object.entries(parts)) st[key] = state.field(part.field);
  Object.defineProperty(st, 'editorState', { value: state });
  return st;
}

// ---------------------------------------------------------------------------- store
// dispatch(spec): {changes, effects, annotations: {origin, group, mergeWithin, parsed,
// predicted, addToHistory}, resetHistory, textSelection, scrollIntoView}, or {undo: true}
// or {redo: true}; it returns the new state (getState()). Subscribers get (state,
// previous, {annotations, changes, transaction}).
export function createStore(init = initialState(), { now = null } = {}) {
  let current = createEditorState(init);
  let snapshot = snapshotOf(current, null);
  let view = null;
  const listeners = new Set();

  const KEYS = new Set(['changes', 'effects', 'annotations', 'resetHistory', 'textSelection', 'scrollIntoView']);
  function specOf(spec) {
    const a = spec.annotations || {};
    const meta = { origin: 'edit', ...a };
    delete meta.addToHistory;
    for (const key of Object.keys(spec)) if (!KEYS.has(key)) throw new Error(`not a transaction of the store: ${key}`);
    const effects = spec.effects ? [].concat(spec.effects) : [];
    let addToHistory = a.addToHistory !== false;
    // A scenario edit that goes on with the last undo step's group joins it: it stays out
    // of the history, whose step gives back the scenario from before the group.
    if (addToHistory && meta.group && effects.some((e) => e.is(editScenario) || e.is(forgetScenario))) {
      const tail = current.field(tailField);
      const time = now ? now() : Date.now();
      if (tail && tail.doc === 'scenario' && tail.group === meta.group && (meta.mergeWithin == null || time - tail.time <= meta.mergeWithin)) addToHistory = false;
    }
    const annotations = [editMeta.of(meta)];
    if (!addToHistory) annotations.push(Transaction.addToHistory.of(false));
    if (now) annotations.push(Transaction.time.of(now()));
    const out = { effects, annotations };
    if (spec.changes && spec.changes.length) out.changes = normalizeChanges(spec.changes);
    // The text pane's cursor and whether to scroll to it.
    if (spec.textSelection) out.selection = spec.textSelection;
    if (spec.scrollIntoView) out.scrollIntoView = true;
    return out;
  }

  // The text pane's view gets every transaction, in order. While it does not have the
  // focus it gets them at the end of the task that made them (a drag dispatches several
  // per pointer move: the views, the bench and the text all follow the state first, and
  // the view's DOM changes once, before the frame is laid out); with the focus, at once.
  let behind = [];
  let queued = false;
  function flushView() {
    if (!behind.length) return;
    const trs = behind;
    behind = [];
    view.update(trs);
  }
  function toView(trs, now = false) {
    if (!view) return;
    if (now || view.hasFocus) { flushView(); view.update(trs); return; }
    behind.push(...trs);
    if (!queued) { queued = true; queueMicrotask(() => { queued = false; flushView(); }); }
  }

  // Applies transactions made from the current state in order, then tells the views.
  function apply(trs, info, fromView = false) {
    const prev = snapshot;
    for (const tr of trs) current = tr.state;
    snapshot = snapshotOf(current, prev);
    toView(trs, fromView);
    for (const fn of listeners) fn(snapshot, prev, info);
    return snapshot;
  }

  // A transaction the view made from a state it showed before catching up (its own
  // background work, or an input before the frame came): its changes and cursor, moved
  // past what it had not seen yet, or nothing when it had neither.
  function rebase(trs) {
    const unseen = behind.reduce((acc, tr) => acc.compose(tr.changes), ChangeSet.empty(trs[0].startState.doc.length));
    flushView();
    const last = trs[trs.length - 1];
    const docChanged = trs.some((tr) => tr.docChanged);
    if (!docChanged && !last.selection) return null;
    const changes = trs.slice(1).reduce((acc, tr) => acc.compose(tr.changes), trs[0].changes);
    const userEvent = last.annotation(Transaction.userEvent);
    return current.update({
      changes: docChanged ? changes.map(unseen) : undefined,
      selection: last.selection ? last.selection.map(unseen.mapDesc(changes, true)) : undefined,
      scrollIntoView: last.scrollIntoView,
      ...(userEvent ? { userEvent } : {}),
    });
  }

  const infoOf = (tr) => ({
    transaction: tr,
    annotations: { ...metaOf(tr), addToHistory: tr.annotation(Transaction.addToHistory) !== false },
    get changes() { return changesOf(tr); },
  });

  function dispatch(spec) {
    if (!spec) return snapshot;
    if (spec.undo || spec.redo) {
      let tr = null;
      (spec.undo ? undoCommand : redoCommand)({ state: current, dispatch: (t) => { tr = t; } });
      return tr ? apply([tr], infoOf(tr)) : snapshot;
    }
    const tr = current.update(specOf(spec));
    if (!spec.resetHistory) return apply([tr], infoOf(tr));
    // A new history: CodeMirror's starts empty when it is configured anew.
    const cleared = tr.state.update({ effects: [historySlot.reconfigure([]), clearTail.of(null)], annotations: Transaction.addToHistory.of(false) });
    const fresh = cleared.state.update({ effects: historySlot.reconfigure(historyExtension), annotations: Transaction.addToHistory.of(false) });
    return apply([tr, cleared, fresh], infoOf(tr));
  }

  return {
    getState: () => snapshot,
    dispatch,
    // The EditorState itself (the text pane's view is made over it).
    get editorState() { return current; },
    // The text pane: its transactions (typing, cursor moves) come here, and every
    // transaction goes to it, so the view always shows this state.
    attachView(v) {
      view = v;
      // Before the view handles an input, it catches up with the state.
      for (const type of ['mousedown', 'pointerdown', 'touchstart', 'keydown', 'focusin', 'beforeinput', 'compositionstart', 'paste', 'drop']) {
        v.dom.addEventListener(type, flushView, true);
      }
    },
    applyTransactions(trs) {
      if (trs[0].startState !== current) {
        const tr = rebase(trs);
        return tr ? apply([tr], infoOf(tr), true) : snapshot;
      }
      flushView();
      // The view made them from what it shows: it follows at once (its input handling
      // goes on from there).
      return apply(trs, infoOf(trs[trs.length - 1]), true);
    },
    // Brings the view up to date now (tests, measuring).
    syncView: () => { if (view) flushView(); },
    subscribe(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
  };
}

export function isDirty(state) {
  return state.file.name != null && state.text !== state.file.savedText;
}
