// Authoring by drawing (docs/editing.md, "Authoring by drawing"): what an arrow drawn on
// the field means, and the engine commands for arrows and for steps connected in the
// step graph. The rules are pure functions of the model and the profile, so that they
// run under node --test; the DOM side is arrow_tool.js and graph.js.
import { samePlayer, playerLabel, roundTo } from './model.js';
import { runEdit, addTransition } from './commands.js';

// The first player a `do` directive of the step passes to (`bto :players`, also inside a
// seq), in file order; transitions leading to step `toId` only, when given.
function passReceiver(step, toId) {
  const inAction = (a) => (a.action === 'bto' && a.players?.length ? a.players[0] : (a.actions || []).map(inAction).find(Boolean) || null);
  for (const t of step.transitions || []) {
    if (toId !== undefined && !(t.kind === 'nextStep' && t.nextStep === toId)) continue;
    for (const d of t.directives || []) {
      if (d.kind !== 'do') continue;
      const found = d.actions.map(inAction).find(Boolean);
      if (found) return found;
    }
  }
  return null;
}

// Who has the ball in a step, as the editor assumes it: the step's lead player (the
// engine makes the ball owner the lead when none is named), else the receiver of a pass
// in a transition that leads to the step. Null when neither says.
export function ballOwner(setplay, stepIndex) {
  const step = setplay?.steps?.[stepIndex];
  if (!step) return null;
  if (step.leadPlayer) return step.leadPlayer;
  for (const other of setplay.steps) {
    if (other === step) continue;
    const receiver = passReceiver(other, step.id);
    if (receiver) return receiver;
  }
  return null;
}

// Whether a field point lies on the opponent goal (x grows towards it): the goal mouth
// drawn behind the line, and `slack` metres around it.
export function onOpponentGoal(point, profile, slack) {
  if (!profile || !point) return false;
  return point.x >= profile.length / 2 - slack && Math.abs(point.y) <= profile.goalWidth / 2 + slack;
}

const pointRegion = (x, y) => ({ region: 'point', point: { point: 'xy', x: roundTo(x, 0.1), y: roundTo(y, 0.1) } });

// The action an arrow from `from` means: to another player, a pass to that player (bto);
// to a point, a pass to the point when `from` has the ball and a move there (pos) when
// it has not; ending on the opponent goal, a shot when `from` has the ball. `style` is
// the field's arrow style (pass, run, shoot); null when the arrow means nothing.
export function arrowAction({ from, toPlayer = null, toPoint = null, hasBall = false, profile = null, slack = 1.6 }) {
  if (!from) return null;
  if (toPlayer) {
    if (samePlayer(from, toPlayer)) return null;
    return { action: { action: 'bto', players: [toPlayer] }, style: 'pass', label: `${playerLabel(from)} passes to ${playerLabel(toPlayer)}` };
  }
  if (!toPoint) return null;
  if (hasBall && onOpponentGoal(toPoint, profile, slack)) {
    return { action: { action: 'shoot' }, style: 'shoot', label: `${playerLabel(from)} shoots` };
  }
  const region = pointRegion(toPoint.x, toPoint.y);
  const where = `(${region.point.x}, ${region.point.y})`;
  if (hasBall) return { action: { action: 'bto', region }, style: 'pass', label: `${playerLabel(from)} passes to ${where}` };
  return { action: { action: 'pos', region }, style: 'run', label: `${playerLabel(from)} moves to ${where}` };
}

// The transition of the step an arrow goes into: the selected one, else the step's only
// transition. Null when the step has none or several and none is selected.
export function arrowTransition(state, stepIndex) {
  const step = state.model?.setplays?.[state.selection.setplay]?.steps?.[stepIndex];
  if (!step) return null;
  const selected = state.selection.transition;
  if (selected != null && step.transitions[selected]) return selected;
  return step.transitions.length === 1 ? 0 : null;
}

// One engine command (addAction): the action joins the player's directive in the
// transition, or starts one. The transition stays selected, so the field shows the arrow.
export function addArrow(ctx, { step, transition, player, action }) {
  const setplay = ctx.getState().selection.setplay;
  return runEdit(ctx, { type: 'addAction', setplay, step, transition, player, action },
    { selection: { step, transition, item: null } });
}

// A transition's pill dragged onto step `to`: the transition becomes a nextStep to it,
// its condition and directives kept (a finish that now goes on to the next step).
export function retargetTransition(ctx, step, transition, to) {
  const st = ctx.getState();
  const steps = st.model?.setplays?.[st.selection.setplay]?.steps;
  if (!steps?.[step]?.transitions?.[transition] || !steps[to]) return null;
  return runEdit(ctx, { type: 'setTransitionTarget', setplay: st.selection.setplay, step, transition, to: 'nextStep', nextStep: steps[to].id },
    { selection: { step, transition, item: null } });
}

// A drag from step `from` to step `to` in the step graph: a nextStep transition to it.
export function connectSteps(ctx, from, to) {
  const st = ctx.getState();
  const steps = st.model?.setplays?.[st.selection.setplay]?.steps;
  if (!steps?.[from] || !steps[to] || from === to) return null;
  return addTransition(ctx, from, 'nextStep', steps[to].id);
}
