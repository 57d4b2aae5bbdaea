// The field's geometry as the server resolved it with core's resolve (docs/api.md, "The
// field's geometry"): where each participant of a step stands and the shape of each
// region a step writes, unknown where core cannot know. The browser draws it and
// resolves no point or region itself.
import { setAt } from './model.js';

// The geometry of the state's model; for a model the editor made itself (span-mapped
// while typing) the last reply's, until the next parse. The store keeps it with the model
// (setModel), so that undo, which brings an older model back, brings its geometry too.
export function geometryOf(state) {
  return state.geometry || null;
}

function stepGeometry(state, setplay, stepIndex) {
  return geometryOf(state)?.setplays?.[setplay]?.steps?.[stepIndex] || null;
}

// Where participant `index` of step `stepIndex` (of the selected setplay) stands, or null.
export function participantPlace(state, stepIndex, index) {
  return stepGeometry(state, state.selection.setplay, stepIndex)?.participants?.[index] || null;
}

const UNKNOWN = Object.freeze({ shape: 'unknown', center: null });

// The shape of the region node at `path` (['setplays', S, 'steps', I, ...]): point
// {x, y}, polygon {points}, arc {cx, cy, r0, r1, a0, span}, outside or unknown, with its
// `center` (where a player sent there is drawn; null if unknown) and, for rec, triang
// and arc, `corners`: the points it is written with, in order (the handles).
export function regionAt(state, path) {
  if (!Array.isArray(path) || path[0] !== 'setplays' || path[2] !== 'steps') return UNKNOWN;
  const step = stepGeometry(state, path[1], path[3]);
  return step?.regions?.[path.slice(4).join('/')] || UNKNOWN;
}

// The geometry after a predicted move (commands.js, predictMove): participant `index`
// of the step at its new literal point. What depends on it (a point relative to that
// player, its place carried into later steps) follows with the engine's next reply.
export function geometryAfterMove(state, stepIndex, index, x, y) {
  const geometry = geometryOf(state);
  const sp = state.selection.setplay;
  if (!geometry?.setplays?.[sp]?.steps?.[stepIndex]) return null;
  const at = { x, y };
  const step = geometry.setplays[sp].steps[stepIndex];
  const moved = setAt(geometry, ['setplays', sp, 'steps', stepIndex, 'participants', index], at);
  return setAt(moved, ['setplays', sp, 'steps', stepIndex, 'regions'],
    { ...step.regions, [`participants/${index}/at`]: { shape: 'point', x, y, center: at } });
}
