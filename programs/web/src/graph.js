// The step graph: steps as nodes, transitions as arrows (nextStep to its step, finish and
// abort to end markers). Select a step to show its positions; select a transition to
// edit it. Buttons add, remove and renumber steps and add alternative transitions.
import { h, s, frameScheduler } from './dom.js';
import { playerLabel } from './model.js';
import { spanToRange } from './utf8.js';
import { addStep, removeStep, renumberSteps, addTransition, selectStep, reportEditError } from './commands.js';
import { connectSteps, retargetTransition } from './authoring.js';
import { setSelection } from './store.js';

// Layers by breadth-first distance from the first step; unreachable steps go last.
export function layoutSteps(steps) {
  const depth = new Map();
  if (steps.length) {
    depth.set(steps[0].id, 0);
    const queue = [steps[0]];
    while (queue.length) {
      const step = queue.shift();
      for (const t of step.transitions) {
        if (t.kind !== 'nextStep' || depth.has(t.nextStep)) continue;
        const next = steps.find((x) => x.id === t.nextStep);
        if (!next) continue;
        depth.set(next.id, depth.get(step.id) + 1);
        queue.push(next);
      }
    }
  }
  let maxDepth = Math.max(0, ...depth.values());
  const rows = [];
  steps.forEach((step, index) => {
    let d = depth.get(step.id);
    if (d === undefined) { d = ++maxDepth; depth.set(step.id, d); }
    (rows[d] ||= []).push(index);
  });
  const pos = new Map();
  rows.forEach((row, d) => row.forEach((index, k) => pos.set(index, { row: d, col: k, cols: row.length })));
  return { pos, rows: rows.length };
}

// A syntax error (E1xx) in the text: the model is what the parser recovered, often far
// less than the file has, so the graph keeps the last good one, dimmed.
export function hasSyntaxErrors(diagnostics) {
  return (diagnostics || []).some((d) => d.severity === 'error' && /^E1/.test(d.code || ''));
}

// A transition's condition as its own text, in one line, at most `max` characters.
export function conditionSummary(text, condition, max = 18) {
  if (!condition) return 'always';
  const [from, to] = condition.span || [];
  let summary = typeof from === 'number' && to > from ? sliceSpan(text, condition.span) : condition.cond || '';
  summary = summary.replace(/\s+/g, ' ').replace(/^\((.*)\)$/, '$1').replace(/:(players|player|from|to|region) /g, '');
  if (summary.length <= max) return summary;
  // Too long for a pill: the heads of and/or/not's operands, then each word shortened
  // alike, so that the pill shows the whole condition's shape, not its first token.
  const full = conditionShape(condition, true), heads = conditionShape(condition, false);
  for (const candidate of [full, squeeze(full, max, 5), heads, squeeze(heads, max, 3)]) {
    if (candidate && candidate.length <= max) return candidate;
  }
  return summary.slice(0, max - 1) + '…';
}

// `bowner ∧ canShoot`, `¬ bpos`: the condition's heads and connectives, with the players
// each names when `players`.
function conditionShape(c, players) {
  if (!c) return '';
  if (c.cond === 'not') return '¬ ' + conditionShape(c.operands?.[0], players);
  if (c.cond === 'and' || c.cond === 'or') return (c.operands || []).map((o) => conditionShape(o, players)).join(c.cond === 'and' ? ' ∧ ' : ' ∨ ');
  if (c.cond === 'compare') return `${c.subject} ${c.op} ${c.value}`;
  if (c.cond === 'playm') return players ? `playm ${c.playMode}` : 'playm';
  const who = players ? [...(c.players || []), ...(c.to || [])].map((p) => p.role || (p.number != null ? '#' + p.number : '')).filter(Boolean) : [];
  return [c.cond, ...who].join(' ');
}

// Every word cut to the same length (at least `least` letters) until the line fits; ''
// when it does not.
function squeeze(line, max, least) {
  const words = line.split(' ');
  for (let keep = 9; keep >= least; keep--) {
    const cut = words.map((w) => (w.length > keep ? w.slice(0, keep - 1) + '…' : w)).join(' ');
    if (cut.length <= max) return cut;
  }
  return '';
}

// Spans count UTF-8 bytes; the text is a JS string.
function sliceSpan(text, span) {
  const { from, to } = spanToRange(text, span);
  return text.slice(from, to);
}

// Geometry of the graph (SVG units). Every transition owns a port below its step: a pill
// with its label (a terminal for finish and abort), so pills never overlap each other or
// the next row, and arrows run from the pill to the step they lead to.
const NODE_W = 176, NODE_H = 40, PILL_W = 96, PILL_H = 16, PILL_GAP = 14, ROW_H = 108, TOP = 14;

export function graphGeometry(steps) {
  const { pos, rows } = layoutSteps(steps);
  const ports = Math.max(1, ...steps.map((st) => st.transitions.length));
  const colW = Math.max(180, ports * (PILL_W + 6) + 16);
  const maxCols = Math.max(1, ...[...pos.values()].map((p) => p.cols));
  const W = colW * maxCols;
  const place = (i) => {
    const p = pos.get(i);
    return { x: (W / (p.cols + 1)) * (p.col + 1), y: TOP + p.row * ROW_H };
  };
  const pill = (i, k) => {
    const { x, y } = place(i);
    const n = steps[i].transitions.length;
    return { x: x + (k - (n - 1) / 2) * (PILL_W + 6), y: y + NODE_H + PILL_GAP };
  };
  return { W, height: TOP + rows * ROW_H + 10, place, pill };
}

// A drag from one step to another adds a nextStep transition to it (connectSteps); a
// drag from a transition's pill onto a step makes that transition a nextStep to it
// (retargetTransition). Past a few pixels a dashed arrow follows the pointer and the
// step under it is marked; a release elsewhere changes nothing. A press without a drag
// stays a click (selects).
function installConnectDrag(svg, ctx) {
  const line = s('path', { class: 'connect-draft', 'marker-end': 'url(#g-head)' });
  let drag = null;
  const toSvg = (e) => {
    const m = svg.getScreenCTM();
    return m ? new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse()) : { x: 0, y: 0 };
  };
  const nodeAt = (e) => {
    for (const el of document.elementsFromPoint(e.clientX, e.clientY)) {
      const g = el.closest?.('.node[data-step]');
      if (g && svg.contains(g)) return g;
    }
    return null;
  };
  const mark = (node) => {
    for (const el of svg.querySelectorAll('.node.drop-target')) if (el !== node) el.classList.remove('drop-target');
    node?.classList.add('drop-target');
  };
  const end = () => {
    drag = null;
    line.remove();
    mark(null);
    svg.classList.remove('connecting');
  };
  svg.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 || svg.classList.contains('stale')) return;
    const node = e.target.closest?.('.node[data-step], .pill[data-transition]');
    if (!node) return;
    const transition = node.dataset.transition === undefined ? null : Number(node.dataset.transition);
    drag = { from: Number(node.dataset.step), transition, pointerId: e.pointerId, x: e.clientX, y: e.clientY, active: false, box: node.querySelector('rect').getBBox() };
  });
  svg.addEventListener('pointermove', (e) => {
    if (!drag || e.pointerId !== drag.pointerId) return;
    if (!drag.active) {
      if (Math.hypot(e.clientX - drag.x, e.clientY - drag.y) < 6) return;
      drag.active = true;
      svg.classList.add('connecting');
      try { svg.setPointerCapture(e.pointerId); } catch { /* a synthetic pointer */ }
    }
    const p = toSvg(e), b = drag.box;
    line.setAttribute('d', `M ${b.x + b.width / 2} ${b.y + b.height} L ${p.x} ${p.y}`);
    if (!svg.contains(line)) svg.append(line);
    const over = nodeAt(e);
    mark(over && (drag.transition !== null || Number(over.dataset.step) !== drag.from) ? over : null);
  });
  svg.addEventListener('pointerup', (e) => {
    if (!drag || e.pointerId !== drag.pointerId) return;
    const { from, transition, active } = drag;
    const over = active ? nodeAt(e) : null;
    end();
    if (!over) return;
    const to = Number(over.dataset.step);
    const done = transition !== null ? retargetTransition(ctx, from, transition, to) : connectSteps(ctx, from, to);
    done?.catch((err) => reportEditError(ctx, err));
  });
  svg.addEventListener('pointercancel', end);
}

export function createStepGraph(container, store, ctx, { getPreviewFrame = () => null } = {}) {
  const toolbar = h('div', { class: 'panel-toolbar' },
    h('button', { class: 'small', title: 'Add a step after the last one', onclick: () => addStep(ctx) }, '+ Step'),
    h('button', { class: 'small', title: 'Add an alternative transition to the selected step', onclick: () => addTransition(ctx, store.getState().selection.step, 'nextStep') }, '+ Next'),
    h('button', { class: 'small', title: 'Add a finish transition', onclick: () => addTransition(ctx, store.getState().selection.step, 'finish') }, '+ Finish'),
    h('button', { class: 'small', title: 'Add an abort transition', onclick: () => addTransition(ctx, store.getState().selection.step, 'abort') }, '+ Abort'),
    h('button', { class: 'small', title: 'Renumber steps 0, 1, 2 … in file order', onclick: () => renumberSteps(ctx) }, 'Renumber'),
    h('button', { class: 'small danger', title: 'Remove the selected step', 'aria-label': 'Remove the selected step', onclick: () => removeStep(ctx, store.getState().selection.step) }, '− Step'));
  const svg = s('svg', { class: 'graph', role: 'tree', 'aria-label': 'Step graph' });
  const note = h('div', { class: 'graph-note small', hidden: true }, 'The text has a syntax error: this is the last graph that parsed.');
  const list = h('div', { class: 'graph-wrap' }, svg);
  container.append(toolbar, note, list);
  installConnectDrag(svg, ctx);
  let lastGood = null;  // {setplay, text}: what the graph shows while the text does not parse

  function render() {
    const st = store.getState();
    const broken = hasSyntaxErrors(st.diagnostics);
    const current = st.model?.setplays?.[st.selection.setplay];
    if (current && !broken) lastGood = { setplay: current, text: st.text };
    const shown = broken && lastGood ? lastGood : current ? { setplay: current, text: st.text } : null;
    note.hidden = !(broken && lastGood);
    svg.classList.toggle('stale', !!(broken && lastGood));
    svg.replaceChildren();
    if (!shown) return;
    const { setplay, text } = shown;
    const steps = setplay.steps;
    const frame = getPreviewFrame(st);
    const activeStep = frame && frame.step != null ? frame.step : null;
    const { W, height, place, pill } = graphGeometry(steps);
    svg.setAttribute('viewBox', `0 0 ${W} ${height}`);
    svg.setAttribute('height', String(Math.round(height * Math.min(1, 250 / W))));
    svg.append(s('defs', {}, s('marker', { id: 'g-head', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 6, markerHeight: 6, orient: 'auto' },
      s('path', { d: 'M0 0 L10 5 L0 10 z', class: 'g-head' }))));
    const edges = s('g', {});
    const pills = s('g', {});
    const nodes = s('g', {});
    svg.append(edges, nodes, pills);
    steps.forEach((step, i) => {
      const { x, y } = place(i);
      step.transitions.forEach((t, k) => {
        const selected = i === st.selection.step && k === st.selection.transition;
        const onclick = (e) => { e.stopPropagation(); store.dispatch({ effects: setSelection.of({ step: i, transition: k, item: null }) }); };
        const targetIndex = t.kind === 'nextStep' ? steps.findIndex((x2) => x2.id === t.nextStep) : -1;
        const terminal = targetIndex < 0;
        const summary = conditionSummary(text, t.condition);
        const label = terminal ? (t.kind === 'nextStep' ? `? ${t.nextStep}` : t.kind) + ' · ' + summary : summary;
        const cls = `edge ${t.kind} ${selected ? 'selected' : ''}`;
        const p = pill(i, k);
        const stem = `M ${x + (p.x - x) * 0.3} ${y + NODE_H} L ${p.x} ${p.y - 1}`;
        let d = null;
        if (!terminal) {
          const q = place(targetIndex);
          const startY = p.y + PILL_H;
          if (q.y > y) {
            d = `M ${p.x} ${startY} C ${p.x} ${startY + 24} ${q.x} ${q.y - 24} ${q.x} ${q.y - 2}`;
          } else {
            // Back to this row or an earlier one: round the right side of the target.
            const side = Math.max(p.x + PILL_W / 2, q.x + NODE_W / 2) + 18;
            d = `M ${p.x + PILL_W / 2} ${p.y + PILL_H / 2} C ${side} ${p.y + PILL_H / 2} ${side} ${q.y + NODE_H / 2} ${q.x + NODE_W / 2 + 2} ${q.y + NODE_H / 2}`;
          }
        }
        const title = s('title', {}, `${t.kind === 'nextStep' ? '→ step ' + t.nextStep : t.kind}${t.condition ? ' when ' + conditionSummary(text, t.condition, 200) : ''} (click to edit)`);
        edges.append(s('path', { d: stem, class: cls + (terminal ? '' : ' stem') }));
        if (d) {
          edges.append(s('path', { d, class: cls, 'marker-end': 'url(#g-head)', onclick }, title.cloneNode(true)));
          edges.append(s('path', { d, class: 'edge-hit', onclick }));
        }
        pills.append(s('g', { class: `pill ${terminal ? 'terminal ' + (t.kind === 'nextStep' ? 'dangling' : t.kind) : 'label ' + t.kind}${selected ? ' selected' : ''}`, onclick, dataset: { step: i, transition: k } },
          title,
          s('rect', { x: p.x - PILL_W / 2, y: p.y, width: PILL_W, height: PILL_H, rx: 8 }),
          s('text', { x: p.x, y: p.y + 11.5, 'text-anchor': 'middle' }, label.length > 18 ? label.slice(0, 17) + '…' : label)));
      });
      const selected = i === st.selection.step;
      const active = activeStep !== null && step.id === activeStep;
      const invalid = !broken && st.diagnostics.some((d) => d.severity === 'error' && d.span && step.span && d.span[0] >= step.span[0] && d.span[1] <= step.span[1]);
      const g = s('g', {
        class: `node ${selected ? 'selected' : ''} ${invalid ? 'invalid' : ''} ${active ? 'active' : ''}`, tabindex: 0, role: 'treeitem',
        'aria-selected': String(selected), 'aria-label': `Step ${step.id}, lead ${playerLabel(step.leadPlayer)}, ${step.transitions.length} transitions${active ? ', running in the preview' : ''}`,
        onclick: () => selectStep(ctx, i),
        onkeydown: (e) => {
          if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); selectStep(ctx, i); }
          if (e.key === 'Delete') { e.preventDefault(); removeStep(ctx, i); }
          const move = { ArrowDown: 1, ArrowRight: 1, ArrowUp: -1, ArrowLeft: -1 }[e.key];
          if (move) {
            e.preventDefault();
            const next = Math.max(0, Math.min(steps.length - 1, i + move));
            svg.querySelector(`.node[data-step="${next}"]`)?.focus();
            selectStep(ctx, next);
          }
        },
        dataset: { step: i },
      },
      s('rect', { x: x - NODE_W / 2, y, width: NODE_W, height: NODE_H, rx: 8 }),
      s('text', { x: x - NODE_W / 2 + 10, y: y + 17, class: 'node-title' }, `Step ${step.id}`),
      s('text', { x: x - NODE_W / 2 + 10, y: y + 32, class: 'node-sub' }, `lead ${playerLabel(step.leadPlayer)} · wait ${step.waitTime} · abort ${step.abortTime}`));
      nodes.append(g);
    });
  }

  const scheduleRender = frameScheduler(() => {
    const active = document.activeElement;
    const focused = active && svg.contains(active) ? active.dataset.step : null;
    render();
    if (focused != null) svg.querySelector(`.node[data-step="${focused}"]`)?.focus({ preventScroll: true });
  });
  store.subscribe((st, prev) => {
    if (st.model !== prev.model || st.selection !== prev.selection || st.diagnostics !== prev.diagnostics || st.preview !== prev.preview) scheduleRender();
  });
  render();
  return { render };
}
