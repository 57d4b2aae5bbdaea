// Editing commands. Each takes a context {getState, dispatch, api} and describes its edit
// as a transaction; none touches the DOM, so all of them run under node --test.
// A graphical edit replaces only the text of the smallest node it changed, and the new
// text of that node comes from the C++ printer (POST /api/format).
import {
  getAt, setAt, kindOfNode, mapSpans, reprintedNode, hasKnownSpan, pointXY, regionShape, shapeCenter,
  stepPositions, positionKey, roundTo, samePlayer, samePath,
} from './model.js';
import { offsetMap, byteLength } from './utf8.js';
import { undoTransaction, redoTransaction } from './store.js';

// Only a span known to be exact may be spliced at (see UNKNOWN_SPAN in model.js).
const hasSpan = hasKnownSpan;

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

// The text before `index` on its line, if it is all blanks: the node's indentation.
function indentationAt(text, index) {
  const lineStart = text.lastIndexOf('\n', index - 1) + 1;
  const m = /^[ \t]*/.exec(text.slice(lineStart, index));
  return m ? m[0] : '';
}

// The printer indents nested lines from column 0; shift them to where the node sits.
export function reindent(fragment, text, index) {
  const lineStart = text.lastIndexOf('\n', index - 1) + 1;
  const lead = /^[ \t]*/.exec(text.slice(lineStart, index))[0];
  return lead ? fragment.replace(/\n/g, '\n' + lead) : fragment;
}

// The smallest node on the way from `path` to the root that exists in the text.
export function anchorFor(model, path, value) {
  const own = getAt(model, path);
  if (value !== undefined && kindOfNode(value) && hasSpan(own)) return path;
  for (let n = path.length - 1; n >= 0; n--) {
    const prefix = path.slice(0, n);
    const node = getAt(model, prefix);
    if (kindOfNode(node) && hasSpan(node)) return prefix;
  }
  return null;
}

function modelAfterEdit(state, edits, update) {
  return update(mapSpans(state.model, edits));
}

// Replaces the value at `path` (a node, a field or a list element; undefined removes it)
// by reprinting the smallest enclosing node whose span is exact. Returns the dispatched
// state, or null.
export async function commitEdit(ctx, path, value, { group, selection, origin = 'edit' } = {}) {
  // The model may change while the printer answers (another edit, a parse); if the node
  // to splice at is then another one, print again for it. Twice is already rare.
  for (let attempt = 0; attempt < 3; attempt++) {
    const before = ctx.getState();
    if (!before.model) return null;
    const anchor = anchorFor(before.model, path, value);
    if (!anchor) return null;
    const anchorNode = getAt(before.model, anchor);
    const newNode = updateIn(anchorNode, path.slice(anchor.length), value);
    const kind = kindOfNode(newNode);
    const fragment = await ctx.api.formatNode(newNode, kind);

    const state = ctx.getState();
    if (state.model !== before.model && !samePath(anchorFor(state.model, path, value), anchor)) continue;
    // The text may have moved while the printer answered: take the span from now.
    const current = getAt(state.model, anchor);
    if (!hasSpan(current) || kindOfNode(current) !== kind) continue;
    const map = offsetMap(state.text);
    const from = map.toIndex(current.span[0]);
    const to = map.toIndex(current.span[1]);
    const insert = reindent(fragment, state.text, from);
    if (state.text.slice(from, to) === insert) {
      if (selection) ctx.dispatch({ selection });
      return state;
    }
    const length = byteLength(insert);
    const edits = [{ from: current.span[0], to: current.span[1], length }];
    const span = [current.span[0], current.span[0] + length];
    const model = modelAfterEdit(state, edits, (m) => setAt(m, anchor, reprintedNode(newNode, span)));
    return ctx.dispatch({
      changes: [{ from, to, insert }], model, modelVersion: state.modelVersion,
      selection, annotations: { origin, group },
    });
  }
  return null;
}

// Deletes a list element's text (and the blanks before it), leaving everything else.
export function removeNode(ctx, path, { selection } = {}) {
  const state = ctx.getState();
  const node = getAt(state.model, path);
  // Inside a node printed since the last parse: reprint the nearest exact ancestor.
  if (node && !hasSpan(node)) return commitEdit(ctx, path, undefined, { selection });
  if (!hasSpan(node)) return null;
  const map = offsetMap(state.text);
  let from = map.toIndex(node.span[0]);
  const to = map.toIndex(node.span[1]);
  while (from > 0 && (state.text[from - 1] === ' ' || state.text[from - 1] === '\t')) from--;
  if (from > 0 && state.text[from - 1] === '\n') {
    // The element had its own line: drop the line break too.
    from--;
    if (from > 0 && state.text[from - 1] === '\r') from--;
  }
  const fromByte = map.toByte(from);
  const edits = [{ from: fromByte, to: node.span[1], length: 0 }];
  const model = modelAfterEdit(state, edits, (m) => updateIn(m, path, undefined));
  return ctx.dispatch({ changes: [{ from, to, insert: '' }], model, modelVersion: state.modelVersion, selection });
}

// Inserts a new list element after an existing sibling, on its own line.
export async function insertAfter(ctx, siblingPath, node, { selection } = {}) {
  const kind = kindOfNode(node);
  const fragment = await ctx.api.formatNode(node, kind);
  const state = ctx.getState();
  const sibling = getAt(state.model, siblingPath);
  if (!hasSpan(sibling)) return null;
  const map = offsetMap(state.text);
  const at = map.toIndex(sibling.span[1]);
  const siblingStart = map.toIndex(sibling.span[0]);
  const lead = indentationAt(state.text, siblingStart);
  const insert = '\n' + lead + (lead ? fragment.replace(/\n/g, '\n' + lead) : fragment);
  const length = byteLength(insert);
  const edits = [{ from: sibling.span[1], to: sibling.span[1], length }];
  const index = siblingPath[siblingPath.length - 1] + 1;
  const listPath = siblingPath.slice(0, -1);
  const span = [sibling.span[1] + 1 + byteLength(lead), sibling.span[1] + length];
  const model = modelAfterEdit(state, edits, (m) => {
    const list = getAt(m, listPath).slice();
    list.splice(index, 0, reprintedNode(node, span));
    return setAt(m, listPath, list);
  });
  return ctx.dispatch({ changes: [{ from: at, to: at, insert }], model, modelVersion: state.modelVersion, selection });
}

// Adds an element to a list: after its last element if there is one, else by reprinting.
export async function appendToList(ctx, listPath, node, opts = {}) {
  const list = getAt(ctx.getState().model, listPath) || [];
  if (list.length && hasSpan(list[list.length - 1])) {
    return insertAfter(ctx, [...listPath, list.length - 1], node, opts);
  }
  return commitEdit(ctx, listPath, [...list, node], opts);
}

// ----------------------------------------------------------------- positions on the field
const xyPoint = (x, y) => ({ point: 'xy', x, y });
const pointRegion = (x, y) => ({ region: 'point', point: xyPoint(x, y) });

export function positionContext(state, stepIndex) {
  const setplay = state.model?.setplays?.[state.selection.setplay];
  const profile = state.profiles?.profiles.get(state.profileName) || null;
  const ctx = { profile, ball: state.scenario.ball };
  const positions = stepPositions(setplay, stepIndex, ctx);
  return { ...ctx, positionOf: (p) => positions.get(positionKey(p)) || null, positions };
}

function translatePoint(point, dx, dy) {
  if (!point) return point;
  if (point.point === 'xy' && typeof point.x === 'number' && typeof point.y === 'number') {
    return { ...point, x: roundTo(point.x + dx, 0.01), y: roundTo(point.y + dy, 0.01) };
  }
  if (point.point === 'rel' && typeof point.x === 'number' && typeof point.y === 'number') {
    return { ...point, x: roundTo(point.x + dx, 0.01), y: roundTo(point.y + dy, 0.01) };
  }
  return null;
}

// Moves a region by (dx, dy), keeping its kind; null when it cannot be moved (named,
// parameter, or built from points the editor cannot shift).
export function translateRegion(region, dx, dy) {
  switch (region?.region) {
    case 'point': {
      const p = translatePoint(region.point, dx, dy);
      return p ? { ...region, point: p } : null;
    }
    case 'rec':
    case 'triang': {
      const points = region.points.map((p) => translatePoint(p, dx, dy));
      return points.every(Boolean) ? { ...region, points } : null;
    }
    case 'arc': {
      const center = translatePoint(region.center, dx, dy);
      return center ? { ...region, center } : null;
    }
    default: return null;
  }
}

// Sets a participant's position in a step to (x, y). For a point given relative to
// something (ptRel), the offset changes and the reference stays.
export function participantMove(state, stepIndex, participantIndex, x, y) {
  const sp = state.selection.setplay;
  const path = ['setplays', sp, 'steps', stepIndex, 'participants', participantIndex];
  const participant = getAt(state.model, path);
  if (!participant) return null;
  const at = participant.at;
  if (!at) return { path: [...path, 'at'], value: pointRegion(x, y) };
  const ctx = positionContext(state, stepIndex);
  if (at.region === 'point' && at.point?.point === 'xy') {
    return { path: [...path, 'at', 'point'], value: xyPoint(x, y) };
  }
  const center = shapeCenter(regionShape(at, ctx));
  if (!center) return null;
  const moved = translateRegion(at, x - center.x, y - center.y);
  if (moved && at.region === 'point') return { path: [...path, 'at', 'point'], value: moved.point };
  return moved ? { path: [...path, 'at'], value: moved } : null;
}

export async function moveParticipant(ctx, { step, index, x, y, group }) {
  const edit = participantMove(ctx.getState(), step, index, x, y);
  if (!edit) return null;
  return commitEdit(ctx, edit.path, edit.value, { group });
}

// Drags one handle of a region: rec corners p0 p1, triangle vertices p0 p1 p2, arc
// centre, inner and outer radius (r0, r1), begin and end angle (a0, a1), or the body.
export function regionHandleEdit(region, handle, x, y, ctx) {
  const r = (v) => roundTo(v, 0.1);
  switch (region.region) {
    case 'rec':
    case 'triang': {
      const i = Number(handle.slice(1));
      if (!(i >= 0 && i < region.points.length)) return null;
      const p = region.points[i];
      if (p.point === 'xy') return { ...region, points: region.points.map((q, k) => (k === i ? xyPoint(r(x), r(y)) : q)) };
      const now = pointXY(p, ctx);
      const moved = now && translatePoint(p, x - now.x, y - now.y);
      return moved ? { ...region, points: region.points.map((q, k) => (k === i ? moved : q)) } : null;
    }
    case 'arc': {
      const c = pointXY(region.center, ctx);
      if (!c) return null;
      const dist = Math.hypot(x - c.x, y - c.y);
      const angle = (Math.atan2(y - c.y, x - c.x) * 180) / Math.PI;
      if (handle === 'center') {
        const moved = translatePoint(region.center, x - c.x, y - c.y);
        return moved ? { ...region, center: moved } : null;
      }
      if (handle === 'r0') return { ...region, radiusSmall: r(Math.min(dist, region.radiusLarge)) };
      if (handle === 'r1') return { ...region, radiusLarge: r(Math.max(dist, region.radiusSmall)) };
      if (handle === 'a0') {
        const end = region.angleBegin + region.angleSpan;
        const begin = r(angle);
        return { ...region, angleBegin: begin, angleSpan: r((((end - begin) % 360) + 360) % 360) };
      }
      if (handle === 'a1') return { ...region, angleSpan: r((((angle - region.angleBegin) % 360) + 360) % 360) };
      return null;
    }
    default: return null;
  }
}

// ------------------------------------------------------------------------ steps
const stepsPath = (state) => ['setplays', state.selection.setplay, 'steps'];

export function newStepFrom(previous, id) {
  const participants = (previous?.participants || []).map((p) => ({ player: p.player, ...(p.at ? { at: p.at } : {}) }));
  const step = { id, waitTime: 0, abortTime: 0, participants, transitions: [], comments: [] };
  if (previous?.leadPlayer) step.leadPlayer = previous.leadPlayer;
  return step;
}

export async function addStep(ctx) {
  const state = ctx.getState();
  const path = stepsPath(state);
  const steps = getAt(state.model, path);
  if (!steps) return null;
  const id = steps.reduce((m, s) => Math.max(m, s.id), -1) + 1;
  const from = steps[state.selection.step] || steps[steps.length - 1];
  return appendToList(ctx, path, newStepFrom(from, id), { selection: { step: steps.length, transition: null, item: null } });
}

export function removeStep(ctx, index) {
  const state = ctx.getState();
  const steps = getAt(state.model, stepsPath(state));
  if (!steps || !steps[index]) return null;
  const step = Math.max(0, Math.min(index, steps.length - 2));
  return removeNode(ctx, [...stepsPath(state), index], { selection: { step, transition: null, item: null } });
}

// Gives the steps ids 0, 1, 2 ... in file order and follows every nextStep.
export async function renumberSteps(ctx) {
  const state = ctx.getState();
  const path = stepsPath(state);
  const steps = getAt(state.model, path);
  if (!steps) return null;
  const newId = new Map(steps.map((s, i) => [s.id, i]));
  const renumbered = steps.map((s, i) => ({
    ...s,
    id: i,
    transitions: s.transitions.map((t) => (t.kind === 'nextStep' && newId.has(t.nextStep) ? { ...t, nextStep: newId.get(t.nextStep) } : t)),
  }));
  const changed = renumbered.map((s, i) => s.id !== steps[i].id || s.transitions.some((t, k) => t !== steps[i].transitions[k]));
  const targets = renumbered.map((s, i) => (changed[i] ? i : -1)).filter((i) => i >= 0);
  if (!targets.length) return state;
  const fragments = await Promise.all(targets.map((i) => ctx.api.formatNode(renumbered[i], 'step')));
  const now = ctx.getState();
  const map = offsetMap(now.text);
  const currentSteps = getAt(now.model, path);
  const changes = [];
  const edits = [];
  targets.forEach((i, k) => {
    const span = currentSteps[i].span;
    const from = map.toIndex(span[0]);
    const insert = reindent(fragments[k], now.text, from);
    changes.push({ from, to: map.toIndex(span[1]), insert });
    edits.push({ from: span[0], to: span[1], length: byteLength(insert) });
  });
  // The model takes the new ids at once; each reprinted step's inner spans are unknown.
  let model = mapSpans(now.model, edits);
  targets.forEach((i, k) => {
    const begin = getAt(model, [...path, i]).span[0];
    model = setAt(model, [...path, i], reprintedNode(renumbered[i], [begin, begin + edits[k].length]));
  });
  return ctx.dispatch({ changes, model, modelVersion: now.modelVersion });
}

export async function addTransition(ctx, stepIndex, kind = 'nextStep', nextStep) {
  const state = ctx.getState();
  const steps = getAt(state.model, stepsPath(state));
  const step = steps?.[stepIndex];
  if (!step) return null;
  const transition = { kind, condition: { cond: 'true' }, directives: [], comments: [] };
  if (kind === 'nextStep') {
    const later = steps.find((s) => s.id > step.id);
    transition.nextStep = nextStep ?? (later ? later.id : step.id);
  }
  return appendToList(ctx, [...stepsPath(state), stepIndex, 'transitions'], transition, {
    selection: { step: stepIndex, transition: step.transitions.length, item: null },
  });
}

export function removeTransition(ctx, stepIndex, index) {
  const state = ctx.getState();
  return removeNode(ctx, [...stepsPath(state), stepIndex, 'transitions', index], { selection: { transition: null } });
}

// --------------------------------------------------------------------- history, misc
export function undo(ctx) {
  return ctx.dispatch(undoTransaction(ctx.getState()));
}

export function redo(ctx) {
  return ctx.dispatch(redoTransaction(ctx.getState()));
}

export function selectStep(ctx, step) {
  return ctx.dispatch({ selection: { step, transition: null, item: null } });
}

// The engine's scenario (docs/preview.md) for the editor's ball and opponents: our
// players at their step-0 positions, as the engine's default scenario places them.
export function buildScenario(state) {
  const { ball, opponents = [] } = state.scenario;
  if (!ball && !opponents.length) return null;
  const ours = participantsOf(state, 0).filter((p) => p.pos);
  const lead = ours.find((p) => p.isLead) || ours[0];
  const scenario = {
    profile: state.profileName,
    ball: ball || (lead ? { x: lead.pos.x, y: lead.pos.y } : { x: 0, y: 0 }),
    ourPlayers: ours.map((p, i) => ({ number: i + 2, x: p.pos.x, y: p.pos.y })),
    opponents: opponents.map((o, i) => ({ number: i + 1, x: o.x, y: o.y, behaviour: o.behaviour || 'mark_nearest' })),
  };
  const step0 = state.model?.setplays?.[state.selection.setplay]?.steps?.[0];
  const findMode = (c) => (!c ? null : c.cond === 'playm' ? c.playMode : (c.operands || []).map(findMode).find(Boolean) || null);
  const mode = findMode(step0?.condition);
  if (mode) scenario.playMode = mode;
  return scenario;
}

export function addOpponent(ctx, x = 30, y = 0) {
  const opponents = [...(ctx.getState().scenario.opponents || []), { x, y }];
  return ctx.dispatch({ set: { scenario: { opponents } } });
}

export function moveOpponent(ctx, index, x, y) {
  const opponents = (ctx.getState().scenario.opponents || []).map((o, i) => (i === index ? { ...o, x: roundTo(x, 0.1), y: roundTo(y, 0.1) } : o));
  return ctx.dispatch({ set: { scenario: { opponents } } });
}

export function moveBall(ctx, x, y) {
  return ctx.dispatch({ set: { scenario: { ball: { x: roundTo(x, 0.1), y: roundTo(y, 0.1) } } } });
}

// Where a participant of a step is drawn and whether it may be dragged.
export function participantsOf(state, stepIndex) {
  const setplay = state.model?.setplays?.[state.selection.setplay];
  const step = setplay?.steps?.[stepIndex];
  if (!step) return [];
  const ctx = positionContext(state, stepIndex);
  return step.participants.map((p, index) => {
    const shape = p.at ? regionShape(p.at, ctx) : null;
    const pos = ctx.positions.get(positionKey(p.player)) || null;
    const isLead = step.leadPlayer ? samePlayer(step.leadPlayer, p.player) : false;
    return { index, player: p.player, at: p.at, shape, pos, isLead, placed: !!p.at };
  });
}
