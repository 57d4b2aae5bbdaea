// Editing commands. Each takes a context {getState, dispatch, api} and asks core's edit
// engine (POST /api/edit, docs/api.md) for its edit; none touches the DOM, so all of them
// run under node --test. The engine answers with a text patch written by the C++ printer
// (only the nodes that change; every other byte stays) and the new text's model and
// diagnostics, so no JavaScript here produces setplay text or model.
import {
  getAt, setAt, kindOfNode, mapSpans, roundTo, samePlayer,
} from './model.js';
import { geometryAfterMove, participantPlace, regionAt } from './geometry.js';
import { offsetMap, byteLength } from './utf8.js';
import {
  diffText, applyBytePatch, setModel, setDiagnostics, setSelection, setUi, editScenario, forgetScenario,
  addPending, settlePending, setQueue,
} from './store.js';

// Sets (or, with undefined, removes) a value inside a plain JSON tree, immutably.
export function updateIn(root, path, value) {
  if (path.length === 0) return value;
  const [key, ...rest] = path;
  if (rest.length === 0 && value === undefined) {
    if (Array.isArray(root)) return root.filter((_, i) => i !== key);
    const { [key]: _removed, ...others } = root;
    return others;
  }
  return setAt(root, [key], updateIn(root[key], rest, value));
}

// The engine's patch ({from, to, text} in UTF-8 bytes of `text`) as a store change.
export function patchToChange(text, patch) {
  const map = offsetMap(text);
  return { from: map.toIndex(patch.from), to: map.toIndex(patch.to), insert: patch.text };
}

// The model after a `reply: "patch"` answer: the engine's node (the new text's parse of
// the smallest node holding the patch) put at its path, every other span moved past the
// patch. Null when the answer names no node (then a full reply is needed).
export function modelAfterPatch(model, patch, node) {
  if (!model || !node || !Array.isArray(node.path)) return null;
  const moved = mapSpans(model, [{ from: patch.from, to: patch.to, length: byteLength(patch.text) }]);
  return setAt(moved, node.path, node.value);
}

// Sends one command for the current text and applies the answer. If the text changed
// while the engine answered (typing, another edit), the command is sent again for the
// text as it is now (`command` may be a function of the state). `light`: the answer
// carries only the changed node (a drag's many moves); the diagnostics then come from
// the parse the text change schedules. Returns the dispatched state, or null.
export function runEdit(ctx, command, options = {}) {
  return trackEdit(ctx, sendEdit(ctx, command, options));
}

async function sendEdit(ctx, command, { group, selection, origin = 'edit', light = false } = {}) {
  for (let attempt = 0; attempt < 3; attempt++) {
    // Indices and offsets are read from the model: it must be the current text's.
    if (ctx.getState().modelVersion !== ctx.getState().version && ctx.flushParse) {
      await Promise.race([ctx.flushParse(), new Promise((resolve) => setTimeout(resolve, 1000))]);
    }
    const before = ctx.getState();
    const cmd = typeof command === 'function' ? command(before) : command;
    if (!cmd) return null;
    const reply = await ctx.api.edit(before.text, cmd, before.profileName, before.target, light ? 'patch' : undefined,
      before.scenario?.ball);
    const state = ctx.getState();
    if (state.version !== before.version) continue;
    if (!reply.changed) {
      if (selection) ctx.dispatch({ effects: setSelection.of(selection) });
      return state;
    }
    const changes = [patchToChange(state.text, reply.patch)];
    if (light) {
      const model = modelAfterPatch(state.model, reply.patch, reply.node);
      if (!model) { light = false; attempt--; continue; }
      return ctx.dispatch({ changes, effects: withSelection([setModel.of({ model, geometry: reply.geometry || undefined })], selection), annotations: { origin, group } });
    }
    return ctx.dispatch({
      changes,
      effects: withSelection([
        setModel.of({ model: reply.document, geometry: reply.geometry || undefined }),
        setDiagnostics.of(reply.diagnostics || []),
      ], selection),
      // `parsed`: the model above is this text's parse; no need to ask /api/parse again.
      annotations: { origin, group, parsed: true },
    });
  }
  return null;
}

const withSelection = (effects, selection) => (selection ? [...effects, setSelection.of(selection)] : effects);

// Reports a refused edit on the status line instead of throwing into an event handler.
export function reportEditError(ctx, error) {
  ctx.dispatch({ effects: setUi.of({ message: 'Edit failed: ' + (error?.message || error) }) });
  return null;
}

// The smallest node on the way from `path` to the root (a setplay or below); the model
// always comes from the parser, so every span in it is exact.
export function anchorFor(model, path, value) {
  const own = getAt(model, path);
  if (value !== undefined && kindOfNode(value) && kindOfNode(own) && path.length >= 2) return path;
  for (let n = path.length - 1; n >= 2; n--) {
    const prefix = path.slice(0, n);
    if (kindOfNode(getAt(model, prefix))) return prefix;
  }
  return null;
}

// Replaces the value at `path` (a node, a field or a list element; undefined removes it)
// in structured form: the engine writes only what differs (replaceNode).
export function commitEdit(ctx, path, value, { group, selection, origin = 'edit' } = {}) {
  return runEdit(ctx, (state) => {
    if (!state.model) return null;
    const anchor = anchorFor(state.model, path, value);
    if (!anchor) return null;
    const node = getAt(state.model, anchor);
    return {
      type: 'replaceNode', setplay: anchor[1], kind: kindOfNode(node), at: node.span[0],
      node: updateIn(node, path.slice(anchor.length), value),
    };
  }, { group, selection, origin });
}

// A new action or condition of the kind `name` where the user picked one: core makes it,
// its required arguments filled in (newNode, docs/editing.md "New nodes"). The node at
// `path` becomes it, or with `append` (a directive's path) it ends the directive's actions.
export function newNode(ctx, path, kind, name, { append = false, selection } = {}) {
  return runEdit(ctx, (state) => {
    const node = state.model && getAt(state.model, path);
    if (!node?.span) return null;
    return { type: 'newNode', setplay: path[1], kind, at: node.span[0], name, ...(append ? { append } : {}) };
  }, { selection });
}

// Removes a list element (its text and the blanks before it).
export function removeNode(ctx, path, { selection } = {}) {
  return commitEdit(ctx, path, undefined, { selection });
}

// Adds an element at the end of a list (the engine places it after its last sibling).
export function appendToList(ctx, listPath, node, opts = {}) {
  const list = getAt(ctx.getState().model, listPath) || [];
  return commitEdit(ctx, listPath, [...list, node], opts);
}

// ----------------------------------------------------------------- positions on the field
const xyPoint = (x, y) => ({ point: 'xy', x, y });
const pointRegion = (x, y) => ({ region: 'point', point: xyPoint(x, y) });

// Whether a participant's place is made of literal points only: then the engine moves it
// to a point; otherwise (ptRel, a player's point) it shifts it by an offset.
function literalPlace(at) {
  const xy = (p) => p?.point === 'xy' && typeof p.x === 'number' && typeof p.y === 'number';
  switch (at?.region) {
    case undefined: return true;
    case 'point': return xy(at.point);
    case 'rec': case 'triang': return at.points.every(xy);
    case 'arc': return xy(at.center);
    default: return false;
  }
}

// The engine command that puts a participant of a step at (x, y), or null.
export function participantMove(state, stepIndex, participantIndex, x, y) {
  const sp = state.selection.setplay;
  const participant = getAt(state.model, ['setplays', sp, 'steps', stepIndex, 'participants', participantIndex]);
  if (!participant) return null;
  const where = { setplay: sp, step: stepIndex, participant: participantIndex };
  if (literalPlace(participant.at)) return { type: 'moveParticipant', ...where, x, y };
  const center = regionAt(state, ['setplays', sp, 'steps', stepIndex, 'participants', participantIndex, 'at']).center;
  if (!center) return null;
  return { type: 'translateParticipant', ...where, dx: roundTo(x - center.x, 0.01), dy: roundTo(y - center.y, 0.01) };
}

export function moveParticipant(ctx, { step, index, x, y, group }) {
  return runEdit(ctx, (state) => participantMove(state, step, index, x, y), { group, light: true });
}

// An arrow key on a participant: the edit engine's nudge (the terminal editor's too), one
// step along one axis, the other coordinate's text untouched. Each key counts: a nudge
// sent for an older text is sent again for the current one (runEdit).
export function nudgeParticipant(ctx, { step, index, direction, size, group }) {
  return runEdit(ctx, (state) => ({ type: 'nudgeParticipant', setplay: state.selection.setplay, step, participant: index, direction, size }),
    { group, light: true });
}

// ------------------------------------------------------------- a drag shown at once
// A drag must show in the text within a frame, faster than a round trip to the engine.
// For a participant at a literal point, the engine's patch is known in advance: the
// point's own span becomes `(pt :x X :y Y)`. The page writes that prediction at once and
// sends the command for the text before it; the engine's answer confirms it or, if its
// text differs, replaces it (same undo group, so a drag stays one undo step).

// The shortest decimal that reads back as `v`, as core's printer writes coordinates
// (print_number: fixed notation, no exponent, -0 as 0); null when JavaScript would use
// an exponent (then there is no prediction and the engine's answer is awaited).
function coordinateText(v) {
  if (!Number.isFinite(v)) return null;
  if (v === 0) return '0';
  const s = String(v);
  return /^-?\d+(\.\d+)?$/.test(s) ? s : null;
}

// The predicted transaction of moving participant `index` of step `stepIndex` to (x, y),
// or null when the engine's patch cannot be known in advance (no position yet, a region,
// a point given by a parameter, a model older than the text).
export function predictMove(state, stepIndex, index, x, y) {
  if (!state.model || state.modelVersion !== state.version) return null;
  const sp = state.selection.setplay;
  const path = ['setplays', sp, 'steps', stepIndex, 'participants', index, 'at', 'point'];
  const point = getAt(state.model, path);
  const region = getAt(state.model, path.slice(0, -1));
  if (region?.region !== 'point' || point?.point !== 'xy' || typeof point.x !== 'number' || typeof point.y !== 'number') return null;
  if (!Array.isArray(point.span) || point.span[1] <= point.span[0]) return null;
  const tx = coordinateText(x), ty = coordinateText(y);
  if (tx === null || ty === null) return null;
  if (point.x === x && point.y === y) return null;  // the engine changes nothing either
  const insert = `(pt :x ${tx} :y ${ty})`;
  const map = offsetMap(state.text);
  const from = map.toIndex(point.span[0]), to = map.toIndex(point.span[1]);
  if (!state.text.slice(from, to).startsWith('(pt')) return null;
  const length = byteLength(insert);
  const moved = mapSpans(state.model, [{ from: point.span[0], to: point.span[1], length }]);
  const model = setAt(moved, path, { point: 'xy', x, y, span: [point.span[0], point.span[0] + length] });
  return { changes: [{ from, to, insert }], model, text: state.text.slice(0, from) + insert + state.text.slice(to) };
}

// Shows the predicted move now; the returned record goes to confirmMove. Null when
// there is no prediction (send the command with moveParticipant as before).
export function showPredictedMove(ctx, { step, index, x, y, group }) {
  const before = ctx.getState();
  const prediction = predictMove(before, step, index, x, y);
  if (!prediction) return null;
  const command = participantMove(before, step, index, x, y);
  if (!command) return null;
  const geometry = geometryAfterMove(before, step, index, x, y) || undefined;
  const after = ctx.dispatch({ changes: prediction.changes, effects: setModel.of({ model: prediction.model, geometry }), annotations: { origin: 'edit', group, predicted: true } });
  return { base: before.text, baseModel: before.model, text: prediction.text, version: after.version, command, group };
}

// Sends a shown prediction's command for the text it was made from, and reconciles:
// the engine's text wins where it differs. If the text changed since (a later move of
// the same drag, typing), the answer is stale and dropped; the later move reconciles.
export async function confirmMove(ctx, record) {
  if (ctx.getState().version !== record.version) return null;
  const reply = await ctx.api.edit(record.base, record.command, ctx.getState().profileName, ctx.getState().target, 'patch',
    ctx.getState().scenario?.ball);
  const state = ctx.getState();
  if (state.version !== record.version) return null;
  const patch = reply.changed ? reply.patch : { from: 0, to: 0, text: '' };
  const change = patchToChange(record.base, patch);
  const engineText = record.base.slice(0, change.from) + change.insert + record.base.slice(change.to);
  if (engineText === state.text) return state;  // the prediction was the engine's text
  const model = reply.changed ? modelAfterPatch(record.baseModel, reply.patch, reply.node) : record.baseModel;
  const changes = diffText(state.text, engineText);
  if (model) return ctx.dispatch({ changes, effects: setModel.of({ model, geometry: reply.geometry || undefined }), annotations: { origin: 'edit', group: record.group } });
  return ctx.dispatch({ changes, annotations: { origin: 'edit', group: record.group } });
}

// A region handle of the field (rec corners p0 p1, triangle vertices p0 p1 p2, arc
// centre, inner and outer radius r0 r1, begin and end angle a0 a1, or the body) as the
// engine's moveRegionHandle for the region at `path`; for the body (x, y) is (dx, dy).
const HANDLES = { center: 'center', r0: 'radiusSmall', r1: 'radiusLarge', a0: 'angleBegin', a1: 'angleEnd', body: 'body' };
export function regionHandleCommand(state, path, handle, x, y) {
  const region = getAt(state.model, path);
  if (!region?.span) return null;
  const command = { type: 'moveRegionHandle', setplay: path[1], region: region.span[0], x, y };
  if (/^p\d$/.test(handle)) return { ...command, handle: 'point', index: Number(handle.slice(1)) };
  return HANDLES[handle] ? { ...command, handle: HANDLES[handle] } : null;
}

export function moveRegionHandle(ctx, { path, handle, x, y, group }) {
  return runEdit(ctx, (state) => regionHandleCommand(state, path, handle, x, y), { group, light: true });
}

// ------------------------------------------------------------------------ steps
const setplayIndex = (state) => state.selection.setplay;
const stepsOf = (state) => getAt(state.model, ['setplays', setplayIndex(state), 'steps']);

// A step after the others, a copy of the selected step's positions and lead player.
export function addStep(ctx) {
  const steps = stepsOf(ctx.getState());
  if (!steps) return null;
  const from = Math.min(ctx.getState().selection.step, steps.length - 1);
  return runEdit(ctx, { type: 'addStep', setplay: setplayIndex(ctx.getState()), copyFrom: from },
    { selection: { step: steps.length, transition: null, item: null } });
}

// Removes a step and the nextSteps that led to it.
export function removeStep(ctx, index) {
  const steps = stepsOf(ctx.getState());
  if (!steps || !steps[index]) return null;
  const step = Math.max(0, Math.min(index, steps.length - 2));
  return runEdit(ctx, { type: 'removeStep', setplay: setplayIndex(ctx.getState()), step: index },
    { selection: { step, transition: null, item: null } });
}

// Gives the steps ids 0, 1, 2 ... in file order and follows every nextStep.
export function renumberSteps(ctx) {
  if (!stepsOf(ctx.getState())) return null;
  return runEdit(ctx, { type: 'renumberSteps', setplay: setplayIndex(ctx.getState()) });
}

// Renames a role everywhere the setplay refers to it, and nowhere else (the engine).
export function renameRole(ctx, from, to) {
  if (!stepsOf(ctx.getState()) || !from || !to || from === to) return null;
  return runEdit(ctx, { type: 'renameRole', setplay: setplayIndex(ctx.getState()), from, to });
}

// Mirrors an invertible setplay left <-> right (docs/language.md, "Mirroring").
export function mirrorSetplay(ctx) {
  if (!stepsOf(ctx.getState())) return null;
  return runEdit(ctx, { type: 'mirror', setplay: setplayIndex(ctx.getState()) });
}

export function addTransition(ctx, stepIndex, kind = 'nextStep', nextStep) {
  const state = ctx.getState();
  const steps = stepsOf(state);
  const step = steps?.[stepIndex];
  if (!step) return null;
  const command = { type: 'addTransition', setplay: setplayIndex(state), step: stepIndex, to: kind };
  if (kind === 'nextStep') {
    const later = steps.find((s) => s.id > step.id);
    command.nextStep = nextStep ?? (later ? later.id : step.id);
  }
  return runEdit(ctx, command, { selection: { step: stepIndex, transition: step.transitions.length, item: null } });
}

export function removeTransition(ctx, stepIndex, index) {
  const state = ctx.getState();
  return runEdit(ctx, { type: 'removeTransition', setplay: setplayIndex(state), step: stepIndex, transition: index },
    { selection: { transition: null } });
}

// --------------------------------------------------------------------- history, misc
// Bookkeeping transactions: in the state, out of the history.
const quiet = { origin: 'queue', addToHistory: false };

// Edits still waiting for the engine (the store's `pending`). Undo and redo wait for
// them, so that undo takes back the last edit the user made, not the last one the engine
// answered (two quick clicks on "+ Opponent" and Undo: the second opponent goes).
// Marks `promise` (an edit on its way) as pending until it settles; returns it.
export function trackEdit(ctx, promise) {
  ctx.dispatch({ effects: addPending.of(promise), annotations: quiet });
  const settled = () => ctx.dispatch({ effects: settlePending.of(promise), annotations: quiet });
  promise.then(settled, settled);
  return promise;
}

export function hasPendingEdits(ctx) {
  return ctx.getState().pending.length > 0;
}

// Waits until no edit is pending: an edit that settles may start the next (a drag's
// latest move waits for the answer to the one before), so look again, a few rounds at most.
// Undo, redo and save wait for it.
export async function pendingSettled(ctx) {
  for (let round = 0; round < 8 && hasPendingEdits(ctx); round++) {
    await Promise.allSettled(ctx.getState().pending);
    await new Promise((resolve) => setTimeout(resolve, 0));
  }
}

// A queue of the store (`queues`): edits that go one at a time, each on the state the
// one before left. {tail: the last one's promise, entries: those not started yet, next: id}.
const queueOf = (ctx, name) => ctx.getState().queues[name] || { tail: Promise.resolve(), entries: [], next: 0, busy: 0 };
const setQueueOf = (ctx, name, queue) => ctx.dispatch({ effects: setQueue.of({ [name]: queue }), annotations: quiet });

// Runs `run(request)` after the queue's edits; a request `same` as the last one still
// waiting replaces it, so that a drag sends only its latest position.
export function enqueue(ctx, name, request, same, run) {
  const queue = queueOf(ctx, name);
  const last = queue.entries[queue.entries.length - 1];
  if (last && last.open && same(last.request, request)) {
    setQueueOf(ctx, name, { ...queue, entries: [...queue.entries.slice(0, -1), { ...last, request }] });
    return last.promise;
  }
  const id = queue.next;
  const promise = queue.tail.then(() => {
    const now = queueOf(ctx, name);
    const entry = now.entries.find((e) => e.id === id);
    setQueueOf(ctx, name, { ...now, entries: now.entries.filter((e) => e.id !== id) });
    return run(entry ? entry.request : request);
  });
  setQueueOf(ctx, name, { ...queue, tail: promise.catch(() => {}), entries: [...queue.entries, { id, request, open: true, promise }], next: id + 1 });
  return promise;
}

// Runs `run()` after the queue's edits; no later request joins one queued before it.
function enqueueBarrier(ctx, name, run) {
  const queue = queueOf(ctx, name);
  const promise = queue.tail.then(run);
  setQueueOf(ctx, name, { ...queue, tail: promise.catch(() => {}), entries: queue.entries.map((e) => ({ ...e, open: false })) });
  return promise;
}

// Undo and redo go in the order pressed. With nothing pending (the usual case) they are
// dispatched at once and return the new state; otherwise they return a promise of it.
function historyStep(ctx, spec) {
  const apply = () => {
    try {
      return ctx.dispatch(spec);
    } catch (error) {
      return reportEditError(ctx, error);
    }
  };
  const queue = queueOf(ctx, 'history');
  if (!queue.busy && !hasPendingEdits(ctx)) return apply();
  const result = queue.tail.then(() => pendingSettled(ctx)).then(apply)
    .finally(() => { const now = queueOf(ctx, 'history'); setQueueOf(ctx, 'history', { ...now, busy: now.busy - 1 }); });
  setQueueOf(ctx, 'history', { ...queue, busy: queue.busy + 1, tail: result.catch(() => {}) });
  return result;
}

export function undo(ctx) {
  return historyStep(ctx, { undo: true });
}

export function redo(ctx) {
  return historyStep(ctx, { redo: true });
}

export function selectStep(ctx, step) {
  return ctx.dispatch({ effects: setSelection.of({ step, transition: null, item: null }) });
}

// The editor's preview scenario is a JSON text (docs/preview.md) changed only by the
// engine's scenario commands (POST /api/scenario/edit); the ball and opponents drawn on
// the field are read from the engine's answer. The text holds what the user set (the
// ball, opponents); the preview takes the rest from the setplay (the engine's default
// scenario: our players at step 0, the play mode step 0 asks for). Each answer's patch
// and inverse go into the store's one history, with the setplay's edits.
//
// Scenario edits go one at a time, each on the text the previous one left, so that two
// quick clicks on "+ Opponent" add two. A move still waiting for its turn is replaced by
// a newer move of the same thing in the same group: a drag sends only its latest position.
function sameMove(a, b) {
  if (a.group !== b.group || a.command.type !== b.command.type) return false;
  return a.command.type === 'moveBall' || (a.command.type === 'moveOpponent' && a.command.index === b.command.index);
}

export function runScenarioEdit(ctx, command, { group } = {}) {
  return trackEdit(ctx, enqueue(ctx, 'scenario', { command, group }, sameMove, (request) => applyScenarioEdit(ctx, request)));
}

async function applyScenarioEdit(ctx, { command, group }) {
  const before = ctx.getState();
  const reply = await ctx.api.editScenario(before.scenario.text ?? null, command, before.profileName);
  if (ctx.getState().scenario !== before.scenario) return null;  // undone, reset or another file opened meanwhile
  if (!reply.changed) return ctx.getState();
  // The store applies the patch; it must give the engine's text, or undo would not restore it.
  if (applyBytePatch(before.scenario.text ?? reply.base, reply.patch) !== reply.text) {
    throw new Error('the scenario patch does not give the engine\'s text');
  }
  const own = JSON.parse(reply.text);
  return ctx.dispatch({
    effects: editScenario.of({
      base: reply.base, patch: reply.patch,
      ball: own.ball !== undefined ? reply.scenario.ball : null,
      opponents: reply.scenario.opponents,
    }),
    annotations: { origin: 'edit', group },
  });
}

// The editor's scenario text for POST /api/preview (`editorScenario`: its ball and
// opponents on the engine's default scenario), or null (the default scenario alone).
export function previewScenario(state) {
  return state.scenario.text || null;
}

export function addOpponent(ctx, x = 30, y = 0) {
  return runScenarioEdit(ctx, { type: 'addOpponent', x, y });
}

export function removeOpponent(ctx, index) {
  return runScenarioEdit(ctx, { type: 'removeOpponent', index });
}

export function moveOpponent(ctx, index, x, y, { group } = {}) {
  return runScenarioEdit(ctx, { type: 'moveOpponent', index, x: roundTo(x, 0.1), y: roundTo(y, 0.1) }, { group });
}

export function moveBall(ctx, x, y, { group } = {}) {
  return runScenarioEdit(ctx, { type: 'moveBall', x: roundTo(x, 0.1), y: roundTo(y, 0.1) }, { group });
}

// Forgets the scenario's ball and opponents (the engine's default scenario again); one
// undo step, which brings the text back as it was. It waits for the edits before it.
export function resetScenario(ctx) {
  return trackEdit(ctx, enqueueBarrier(ctx, 'scenario', () => {
    if (ctx.getState().scenario.text == null) return ctx.getState();
    return ctx.dispatch({ effects: forgetScenario.of(null), annotations: { origin: 'edit' } });
  }));
}

// Where a participant of a step is drawn (the server's geometry) and whether it may be dragged.
export function participantsOf(state, stepIndex) {
  const setplay = state.model?.setplays?.[state.selection.setplay];
  const step = setplay?.steps?.[stepIndex];
  if (!step) return [];
  return step.participants.map((p, index) => {
    const path = ['setplays', state.selection.setplay, 'steps', stepIndex, 'participants', index, 'at'];
    const shape = p.at ? regionAt(state, path) : null;
    const pos = participantPlace(state, stepIndex, index);
    const isLead = step.leadPlayer ? samePlayer(step.leadPlayer, p.player) : false;
    return { index, player: p.player, at: p.at, shape, pos, isLead, placed: !!p.at };
  });
}
