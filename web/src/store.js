// The document store: the single source of truth of the editor. State is immutable;
// it changes only through dispatch(transaction). It holds two documents: the setplay
// text and the preview scenario's JSON text. A transaction may change the setplay text
// (changes are invertible), apply one engine patch to the scenario text (the engine's
// answer carries its inverse), replace the model, and set other fields. Both documents
// share one undo history, so undo takes edits back in the order they were made, whichever
// document each touched. Annotations decide how a transaction enters it:
// `addToHistory: false` (server echoes, loads) stays out, and transactions of one
// document that share a `group` (one drag, one burst of typing) are one undo step.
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

export function applyChanges(text, changes) {
  let out = '';
  let pos = 0;
  for (const c of changes) {
    if (c.to > text.length) throw new Error('change beyond the end of the text');
    out += text.slice(pos, c.from) + c.insert;
    pos = c.to;
  }
  return out + text.slice(pos);
}

// The changes that turn the new text back into `text`, in the new text's indices.
export function invertChanges(text, changes) {
  const inverse = [];
  let delta = 0;
  for (const c of changes) {
    const from = c.from + delta;
    inverse.push({ from, to: from + c.insert.length, insert: text.slice(c.from, c.to) });
    delta += c.insert.length - (c.to - c.from);
  }
  return inverse;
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

// ----------------------------------------------------------------- scenario changes
// The scenario text changes only by the engine's patches (POST /api/scenario/edit): a
// patch {from, to, text} replaces UTF-8 bytes [from, to) of the text. No JavaScript
// writes scenario text; undo applies the engine's inverse patch.
export function applyBytePatch(text, patch) {
  const map = offsetMap(text);
  if (!(patch.from >= 0 && patch.to >= patch.from && patch.to <= map.totalBytes)) throw new Error('scenario patch beyond the end of the text');
  return text.slice(0, map.toIndex(patch.from)) + patch.text + text.slice(map.toIndex(patch.to));
}

// One scenario step of the history, from an engine answer ({base, patch, undo}) or a
// reset (the scenario forgotten). The engine edits a missing scenario (null) as `base`,
// the text that only names the field; undoing that edit gives null again.
function scenarioStep(text, edit) {
  if (edit.reset) return { reset: true, before: text };
  const step = { patch: edit.patch, undo: edit.undo };
  if (text == null) step.base = edit.base;
  return step;
}

function applyScenarioStep(text, step) {
  if (step.reset) return null;
  const from = text ?? step.base;
  if (from == null) throw new Error('a scenario patch without a text to apply it to');
  return applyBytePatch(from, step.patch);
}

function revertScenarioStep(text, step) {
  if (step.reset) return step.before;
  const before = applyBytePatch(text, step.undo);
  return 'base' in step ? null : before;
}

// What the field draws of a scenario: the engine's reading of its text, kept with the
// history so that undo and redo need no round trip (the text itself comes from the patches).
const scenarioView = (scenario) => ({ ball: scenario.ball, opponents: scenario.opponents });

// --------------------------------------------------------------------------- state
export function initialState(overrides = {}) {
  return {
    text: '',
    version: 0,            // increases with every text change
    model: null,           // the parsed document (docs/json.md) or null
    modelVersion: -1,      // the text version the model was parsed from
    diagnostics: [],
    parsePending: false,
    profiles: null,        // GET /api/profiles, normalised
    profileName: 'rcss2d',
    profileSource: 'default',  // why that field: scenario | choice | coordinates | default
    target: 'fcportugal',  // what the diagnostics also check for: a program that loads the file
    selection: { setplay: 0, step: 0, transition: null, item: null },
    highlight: null,       // {span, path} a diagnostic or hover points at
    file: { name: null, etag: null, savedText: '', conflict: null, status: '' },
    library: { files: [] },
    scenario: { text: null, ball: null, opponents: [] },  // the preview scenario's JSON text, and what it places
    // The formation editor's view of an open strategy file (formation.js): the ball it shows
    // targets for, the formation, how many robots, and the server's last answer.
    formationView: { ball: { x: 0, y: 0 }, formation: null, robots: null, selected: 0, view: null, error: null, forText: null, forBall: null },
    ui: { showRegions: false, help: false, message: null, live: true },
    live: null,            // the live preview's last answer (live.js): {result, version, error, ms}
    history: { done: [], undone: [] },
    ...overrides,
  };
}

const HISTORY_LIMIT = 500;

function pushHistory(history, entry, tr, now) {
  const done = history.done;
  const last = done[done.length - 1];
  const group = tr.annotations.group;
  const within = tr.annotations.mergeWithin;
  if (last && group && last.group === group && last.doc === entry.doc && (within == null || now - last.time <= within)) {
    const merged = {
      ...last,
      steps: [...last.steps, ...entry.steps],
      time: now,
    };
    return { done: [...done.slice(0, -1), merged], undone: [] };
  }
  const next = [...done, entry];
  if (next.length > HISTORY_LIMIT) next.shift();
  return { done: next, undone: [] };
}

// The pure reducer. `now` is injectable so grouping by time is testable.
export function reduce(state, tr, now = Date.now()) {
  const annotations = { origin: 'edit', ...(tr.annotations || {}) };
  let next = { ...state };
  if (tr.changes && tr.changes.length) {
    const changes = normalizeChanges(tr.changes);
    const text = applyChanges(state.text, changes);
    const inverse = invertChanges(state.text, changes);
    next.text = text;
    next.version = state.version + 1;
    next.highlight = null; // a highlighted span belongs to the text it was made for
    if (!('model' in tr)) {
      next.model = state.model ? mapSpans(state.model, byteEdits(state.text, changes)) : null;
    }
    if (annotations.addToHistory !== false) {
      const entry = {
        doc: 'setplay',
        steps: [{ changes, inverse }],
        modelBefore: state.model,
        selectionBefore: state.selection,
        group: annotations.group || null,
        time: now,
      };
      next.history = pushHistory(state.history, entry, { annotations }, now);
    }
  }
  // An engine answer for the scenario: {base, patch, undo, ball, opponents} (ball and
  // opponents as the engine decoded the new text), or {reset: true}.
  if (tr.scenarioEdit) {
    const step = scenarioStep(state.scenario.text, tr.scenarioEdit);
    const text = applyScenarioStep(state.scenario.text, step);
    next.scenario = text == null ? { text: null, ball: null, opponents: [] }
      : { text, ball: tr.scenarioEdit.ball ?? null, opponents: tr.scenarioEdit.opponents || [] };
    if (annotations.addToHistory !== false) {
      const entry = {
        doc: 'scenario',
        steps: [step],
        scenarioBefore: scenarioView(state.scenario),
        selectionBefore: state.selection,
        group: annotations.group || null,
        time: now,
      };
      next.history = pushHistory(next.history, entry, { annotations }, now);
    }
  }
  // The whole scenario as it is (a load, undo, redo): no history of its own.
  if (tr.scenario) next.scenario = tr.scenario;
  if ('model' in tr) {
    next.model = tr.model;
    next.modelVersion = 'modelVersion' in tr ? tr.modelVersion : next.version;
  }
  if ('diagnostics' in tr) next.diagnostics = tr.diagnostics;
  if ('history' in tr) next.history = tr.history;
  if (tr.selection) next.selection = { ...state.selection, ...tr.selection };
  if (tr.set) {
    for (const [key, value] of Object.entries(tr.set)) {
      const old = state[key];
      next[key] = old && typeof old === 'object' && !Array.isArray(old) && value && typeof value === 'object' && !Array.isArray(value)
        ? { ...old, ...value } : value;
    }
  }
  return next;
}

// ------------------------------------------------------------------------ undo, redo
function replaySteps(text, steps, inverse) {
  let out = text;
  if (inverse) {
    for (let i = steps.length - 1; i >= 0; i--) out = applyChanges(out, steps[i].inverse);
  } else {
    for (const step of steps) out = applyChanges(out, step.changes);
  }
  return out;
}

function replayScenario(text, steps, inverse) {
  let out = text;
  if (inverse) {
    for (let i = steps.length - 1; i >= 0; i--) out = revertScenarioStep(out, steps[i]);
  } else {
    for (const step of steps) out = applyScenarioStep(out, step);
  }
  return out;
}

// The undo of the last history entry, whichever document it changed, as a transaction
// (null when there is nothing to undo). It stays out of the history itself.
export function undoTransaction(state) {
  const { done, undone } = state.history;
  if (!done.length) return null;
  const entry = done[done.length - 1];
  const annotations = { origin: 'undo', addToHistory: false };
  if (entry.doc === 'scenario') {
    const text = replayScenario(state.scenario.text, entry.steps, true);
    const redoEntry = { ...entry, scenarioAfter: scenarioView(state.scenario), selectionAfter: state.selection };
    return {
      scenario: text == null ? { text: null, ball: null, opponents: [] } : { text, ...entry.scenarioBefore },
      selection: entry.selectionBefore,
      history: { done: done.slice(0, -1), undone: [...undone, redoEntry] },
      annotations,
    };
  }
  const target = replaySteps(state.text, entry.steps, true);
  const redoEntry = { ...entry, modelAfter: state.model, selectionAfter: state.selection };
  return {
    changes: diffText(state.text, target),
    model: entry.modelBefore,
    modelVersion: entry.modelBefore ? state.version + 1 : -1,
    selection: entry.selectionBefore,
    history: { done: done.slice(0, -1), undone: [...undone, redoEntry] },
    annotations,
  };
}

export function redoTransaction(state) {
  const { done, undone } = state.history;
  if (!undone.length) return null;
  const entry = undone[undone.length - 1];
  if (entry.doc === 'scenario') {
    const text = replayScenario(state.scenario.text, entry.steps, false);
    return {
      scenario: text == null ? { text: null, ball: null, opponents: [] } : { text, ...entry.scenarioAfter },
      selection: entry.selectionAfter || state.selection,
      history: { done: [...done, { ...entry, scenarioBefore: scenarioView(state.scenario) }], undone: undone.slice(0, -1) },
      annotations: { origin: 'redo', addToHistory: false },
    };
  }
  const target = replaySteps(state.text, entry.steps, false);
  return {
    changes: diffText(state.text, target),
    model: entry.modelAfter || null,
    modelVersion: entry.modelAfter ? state.version + 1 : -1,
    selection: entry.selectionAfter || state.selection,
    history: { done: [...done, { ...entry, modelBefore: state.model }], undone: undone.slice(0, -1) },
    annotations: { origin: 'redo', addToHistory: false },
  };
}

// ---------------------------------------------------------------------------- store
export function createStore(state = initialState(), { now = () => Date.now() } = {}) {
  let current = state;
  const listeners = new Set();
  return {
    getState: () => current,
    dispatch(tr) {
      if (!tr) return current;
      const prev = current;
      current = reduce(prev, tr, now());
      for (const fn of listeners) fn(current, prev, tr);
      return current;
    },
    subscribe(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
  };
}

export function isDirty(state) {
  return state.file.name != null && state.text !== state.file.savedText;
}
