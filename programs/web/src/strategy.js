// The formation editor's commands (docs/formations.md). Like commands.js they touch no
// DOM: every edit of a strategy file is a command to POST /api/strategy/edit, whose text
// patch (written in C++, only the changed values) enters the store as one change, so
// saving, conflicts and undo are those of any library file. The targets drawn for a ball
// position come from POST /api/strategy/targets (libs/team/), never from JavaScript.
import { patchToChange, enqueue } from './commands.js';
import { isStrategyName } from './api.js';
import { setFormationView } from './store.js';

export { isStrategyName };

export const isStrategyOpen = (state) => isStrategyName(state.file?.name);

// Edits go one at a time, each on the text the previous one left (the store's strategy
// queue); a move still waiting for its turn is replaced by a newer move of the same
// handle, so a drag sends only its latest position (the mouse moves every 16 ms; the
// server answers in about 1 ms).
function sameHandle(a, b) {
  return a.type === b.type && a.formation === b.formation && a.positioning === b.positioning &&
    JSON.stringify(a.corner) === JSON.stringify(b.corner) && a.type !== 'movePriority';
}

export function runStrategyEdit(ctx, command, { group } = {}) {
  return enqueue(ctx, 'strategy', { command, group }, (a, b) => sameHandle(a.command, b.command),
    (request) => applyStrategyEdit(ctx, request.command, request.group));
}

async function applyStrategyEdit(ctx, command, group) {
  for (let attempt = 0; attempt < 3; attempt++) {
    const before = ctx.getState();
    if (!isStrategyOpen(before)) return null;
    const reply = await ctx.api.editStrategy(before.text, command);
    const state = ctx.getState();
    if (state.version !== before.version) continue;  // typed meanwhile: again on the new text
    if (!reply.changed) return state;
    return ctx.dispatch({ changes: [patchToChange(state.text, reply.patch)], annotations: { origin: 'strategy', group } });
  }
  return null;
}

export const setHome = (ctx, formation, positioning, x, y, opts) =>
  runStrategyEdit(ctx, { type: 'setHome', formation, positioning, x, y }, opts);
export const setAttraction = (ctx, formation, positioning, x, y, opts) =>
  runStrategyEdit(ctx, { type: 'setAttraction', formation, positioning, x, y }, opts);
// `corner`: [xBound, yBound], each 'min' or 'max'.
export const setRegionCorner = (ctx, formation, positioning, corner, x, y, opts) =>
  runStrategyEdit(ctx, { type: 'setRegionCorner', formation, positioning, corner, x, y }, opts);
export const movePriority = (ctx, formation, from, to) =>
  runStrategyEdit(ctx, { type: 'movePriority', formation, from, to });

// The value a dragged handle sends for the pointer at `pt` (field metres): to the
// profile's formation grid (GET /api/profiles `formationGrid`, team's
// formation_grid: `metres` for a home, a corner or the ball, `attraction` for an
// attraction), then within what the file accepts: the field for a home or the ball,
// [0, 1] for an attraction, a region's min at most its max. The grid comes first, so that
// a bound off the grid (a corner at 3.25) is reached rather than passed: the rule of
// team::snap_to_grid, which the terminal uses. `handle`: {kind, corner}, kind
// 'ball', 'home', 'attraction' or 'corner' (corner: [xBound, yBound]).
const clamp = (v, lo, hi) => Math.min(hi, Math.max(lo, v));
// Written with at most two decimals (0.30000000000000004 would reach the file); +0: no -0.
const snap = (v, step) => Number((Math.round(v / step) * step).toFixed(2)) + 0;

export function handleValue(handle, pt, positioning, profile) {
  const grid = profile.formationGrid;
  if (!grid) throw new Error(`profile ${profile.name} has no formationGrid (GET /api/profiles)`);
  const step = grid.metres;
  const L = profile.length, W = profile.width;
  const p = positioning;
  if (handle.kind === 'ball' || handle.kind === 'home') {
    return [clamp(snap(pt.x, step), -L / 2, L / 2), clamp(snap(pt.y, step), -W / 2, W / 2)];
  }
  if (handle.kind === 'attraction') {
    return [clamp(snap((pt.x - p.home[0]) / (L / 2), grid.attraction), 0, 1),
      clamp(snap((pt.y - p.home[1]) / (W / 2), grid.attraction), 0, 1)];
  }
  const [bx, by] = handle.corner;
  const x = clamp(snap(pt.x, step), bx === 'min' ? -L / 2 : p.region.min[0], bx === 'min' ? p.region.max[0] : L / 2);
  const y = clamp(snap(pt.y, step), by === 'min' ? -W / 2 : p.region.min[1], by === 'min' ? p.region.max[1] : W / 2);
  return [x, y];
}

// The robots the coach assigns in the view: the first `count` of one robot per
// positioning, each standing at its positioning's home (uniform numbers from 2).
export function robotsAtHomes(view, count) {
  if (!view) return undefined;
  const all = view.positionings.map((p, i) => ({ number: i + 2, x: p.home[0], y: p.home[1] }));
  return count == null || count >= all.length ? undefined : all.slice(0, Math.max(0, count));
}

// Asks for the targets of the current text and ball; answers that arrive after a newer
// request are dropped. Returns the reply, or null when it was superseded.
export function createTargetsFetcher(ctx) {
  let latest = 0;
  return async function fetchTargets() {
    const id = ++latest;
    const st = ctx.getState();
    const fv = st.formationView;
    try {
      const reply = await ctx.api.strategyTargets(st.text, [fv.ball.x, fv.ball.y], {
        formation: fv.formation || undefined, robots: robotsAtHomes(fv.view, fv.robots),
      });
      if (id !== latest) return null;
      ctx.dispatch({ effects: setFormationView.of({ view: reply, formation: reply.formation, error: null, forText: st.text, forBall: fv.ball }) });
      return reply;
    } catch (e) {
      if (id !== latest) return null;
      ctx.dispatch({ effects: setFormationView.of({ error: e.body?.path ? `${e.message}` : e.message, forText: st.text }) });
      return null;
    }
  };
}
