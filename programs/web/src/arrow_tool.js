// Drawing arrows on the field (docs/editing.md, "Authoring by drawing"): a Shift-drag
// from a player, or any drag from a player while the Arrow tool is on (button or `a`).
// A preview arrow follows the pointer, snapping to the player under it, and says what
// it will add; the release adds that action to the selected transition through the
// engine (addAction), one undoable edit. The meaning of an arrow is authoring.js's.
import { s, h } from './dom.js';
import { participantsOf } from './commands.js';
import { samePlayer, roundTo } from './model.js';
import { ballOwner, arrowAction, arrowTransition, addArrow } from './authoring.js';
import { setSelection } from './store.js';

export function createArrowTool({ svg, toolbar, store, ctx, toField, unit, profile, previewing }) {
  let armed = false;
  let draw = null;
  const button = h('button', {
    class: 'small ghost arrow-tool', 'aria-pressed': 'false',
    title: 'Arrow tool (a): drag from a player to a player or a point to add a pass, a move or a shot to the selected transition. Shift-drag draws one without the tool.',
    onclick: () => setArmed(!armed),
  }, '↗ Arrow');
  const hint = h('span', { class: 'arrow-hint small', 'aria-live': 'polite' }, '');
  toolbar.insertBefore(hint, toolbar.children[1] || null);
  toolbar.insertBefore(button, hint);
  const layer = s('g', { class: 'layer-draft' });
  svg.append(layer);

  function setArmed(on) {
    armed = on;
    button.setAttribute('aria-pressed', String(on));
    svg.classList.toggle('arrow-mode', on);
  }

  const state = () => store.getState();
  const stepIndexOf = (st) => {
    const steps = st.model?.setplays?.[st.selection.setplay]?.steps || [];
    return Math.min(st.selection.step, steps.length - 1);
  };
  // The placed player drawn under a screen point (the ball or a region may lie on top).
  const playerAt = (x, y, except) => {
    for (const el of document.elementsFromPoint(x, y)) {
      const g = el.closest?.('[data-drag="participant"]');
      if (g && svg.contains(g) && !g.classList.contains('bench') && Number(g.dataset.index) !== except) return Number(g.dataset.index);
    }
    return null;
  };

  // What the arrow ending at the pointer means, and where it ends.
  function meaning(e) {
    const parts = participantsOf(state(), draw.stepIndex);
    const over = playerAt(e.clientX, e.clientY, draw.from.index);
    const target = over === null ? null : parts.find((p) => p.index === over && p.pos);
    const snap = e.altKey ? 0.1 : 0.5;
    const p = toField(e);
    const end = target ? target.pos : { x: roundTo(p.x, snap), y: roundTo(p.y, snap) };
    const far = Math.hypot(end.x - draw.from.pos.x, end.y - draw.from.pos.y) >= 1.5 * unit();
    const what = target || far
      ? arrowAction({ from: draw.from.player, toPlayer: target?.player || null, toPoint: target ? null : end, hasBall: draw.hasBall, profile: profile(), slack: 1.6 * unit() })
      : null;
    return { end, what };
  }

  function drawPreview({ end, what }) {
    const from = draw.from.pos;
    const style = what?.style || 'run';
    const d = Math.hypot(end.x - from.x, end.y - from.y) || 1;
    const start = { x: from.x + ((end.x - from.x) / d) * 1.3 * unit(), y: from.y + ((end.y - from.y) / d) * 1.3 * unit() };
    layer.replaceChildren(
      s('path', { d: `M ${start.x} ${start.y} L ${end.x} ${end.y}`, class: `arrow arrow-${style} arrow-draft${what ? '' : ' void'}`, 'marker-end': `url(#head-${style})`, 'vector-effect': 'non-scaling-stroke' }),
      what ? s('text', { x: end.x, y: end.y - 2.2 * unit(), 'font-size': 1.8 * unit(), 'text-anchor': 'middle', class: 'arrow-label', 'stroke-width': 0.3 * unit() }, what.label) : null);
    if (!svg.contains(layer)) svg.append(layer);
  }

  const stop = () => {
    draw = null;
    layer.replaceChildren();
  };

  // Capture phase: the field's own drag handler (a move of the player) never sees it.
  svg.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 || !(armed || e.shiftKey) || previewing()) return;
    const index = playerAt(e.clientX, e.clientY, null);
    if (index === null) return;
    const st = state();
    const stepIndex = stepIndexOf(st);
    const from = participantsOf(st, stepIndex).find((p) => p.index === index);
    if (!from?.pos) return;
    e.preventDefault();
    e.stopPropagation();
    const setplay = st.model.setplays[st.selection.setplay];
    draw = { pointerId: e.pointerId, stepIndex, from, hasBall: samePlayer(ballOwner(setplay, stepIndex), from.player) };
    store.dispatch({ effects: setSelection.of({ item: { type: 'participant', index, step: stepIndex } }) });
    try { svg.setPointerCapture(e.pointerId); } catch { /* a synthetic pointer */ }
    drawPreview(meaning(e));
  }, true);

  svg.addEventListener('pointermove', (e) => {
    if (!draw || e.pointerId !== draw.pointerId) return;
    const m = meaning(e);
    drawPreview(m);
    hint.textContent = m.what ? m.what.label : '';
  });

  svg.addEventListener('pointerup', (e) => {
    if (!draw || e.pointerId !== draw.pointerId) return;
    const { what } = meaning(e);
    const { stepIndex, from } = draw;
    stop();
    if (!what) { hint.textContent = ''; return; }
    const transition = arrowTransition(state(), stepIndex);
    if (transition === null) {
      hint.textContent = 'Select a transition in the step graph (or add one) for the arrow.';
      return;
    }
    hint.textContent = what.label;
    addArrow(ctx, { step: stepIndex, transition, player: from.player, action: what.action })
      .catch((err) => { hint.textContent = 'The arrow was refused: ' + (err?.message || err); });
  });
  svg.addEventListener('pointercancel', (e) => { if (draw && e.pointerId === draw.pointerId) stop(); });

  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && draw) { stop(); hint.textContent = ''; return; }
    const inText = e.target.closest?.('.cm-editor');
    const inForm = ['INPUT', 'SELECT', 'TEXTAREA'].includes(e.target.tagName);
    if (inText || inForm || e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === 'a' || e.key === 'A') setArmed(!armed);
  });

  return { setArmed, isArmed: () => armed };
}
