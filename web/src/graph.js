// The step graph: steps as nodes, transitions as arrows (nextStep to its step, finish and
// abort to end markers). Select a step to show its positions; select a transition to
// edit it. Buttons add, remove and renumber steps and add alternative transitions.
import { h, s, frameScheduler } from './dom.js';
import { playerLabel } from './model.js';
import { addStep, removeStep, renumberSteps, addTransition, selectStep } from './commands.js';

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

export function createStepGraph(container, store, ctx) {
  const toolbar = h('div', { class: 'panel-toolbar' },
    h('button', { class: 'small', title: 'Add a step after the last one', onclick: () => addStep(ctx) }, '+ Step'),
    h('button', { class: 'small', title: 'Add an alternative transition to the selected step', onclick: () => addTransition(ctx, store.getState().selection.step, 'nextStep') }, '+ Next'),
    h('button', { class: 'small', title: 'Add a finish transition', onclick: () => addTransition(ctx, store.getState().selection.step, 'finish') }, '+ Finish'),
    h('button', { class: 'small', title: 'Add an abort transition', onclick: () => addTransition(ctx, store.getState().selection.step, 'abort') }, '+ Abort'),
    h('button', { class: 'small', title: 'Renumber steps 0, 1, 2 … in file order', onclick: () => renumberSteps(ctx) }, 'Renumber'),
    h('button', { class: 'small danger', title: 'Remove the selected step', 'aria-label': 'Remove the selected step', onclick: () => removeStep(ctx, store.getState().selection.step) }, '− Step'));
  const svg = s('svg', { class: 'graph', role: 'tree', 'aria-label': 'Step graph' });
  const list = h('div', { class: 'graph-wrap' }, svg);
  container.append(toolbar, list);

  function render() {
    const st = store.getState();
    const setplay = st.model?.setplays?.[st.selection.setplay];
    svg.replaceChildren();
    if (!setplay) return;
    const steps = setplay.steps;
    const { pos, rows } = layoutSteps(steps);
    const maxCols = Math.max(1, ...[...pos.values()].map((p) => p.cols));
    const W = Math.max(250, 175 * maxCols), nodeW = 160, nodeH = 40, rowH = 78, top = 14;
    const xOf = (p) => (W / (p.cols + 1)) * (p.col + 1);
    const yOf = (p) => top + p.row * rowH;
    const height = top + rows * rowH + 30;
    svg.setAttribute('viewBox', `0 0 ${W} ${height}`);
    svg.setAttribute('height', String(Math.round(height * Math.min(1, 250 / W))));
    svg.append(s('defs', {}, s('marker', { id: 'g-head', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 6, markerHeight: 6, orient: 'auto' },
      s('path', { d: 'M0 0 L10 5 L0 10 z', class: 'g-head' }))));
    const edges = s('g', {});
    const nodes = s('g', {});
    svg.append(edges, nodes);
    steps.forEach((step, i) => {
      const p = pos.get(i);
      const x = xOf(p), y = yOf(p);
      step.transitions.forEach((t, k) => {
        const selected = i === st.selection.step && k === st.selection.transition;
        const onclick = (e) => { e.stopPropagation(); store.dispatch({ selection: { step: i, transition: k, item: null } }); };
        const label = t.kind === 'nextStep' ? `→ ${t.nextStep}` : t.kind;
        const cls = `edge ${t.kind} ${selected ? 'selected' : ''}`;
        const spread = (k - (step.transitions.length - 1) / 2) * 22;
        const targetIndex = t.kind === 'nextStep' ? steps.findIndex((x2) => x2.id === t.nextStep) : -1;
        let d, endX, endY;
        if (targetIndex >= 0) {
          const q = pos.get(targetIndex);
          endX = xOf(q); endY = yOf(q);
          if (targetIndex === i) {
            d = `M ${x + nodeW / 2} ${y + 10} C ${x + nodeW / 2 + 30} ${y} ${x + nodeW / 2 + 30} ${y + nodeH} ${x + nodeW / 2} ${y + nodeH - 10}`;
          } else if (endY > y) {
            d = `M ${x + spread} ${y + nodeH} C ${x + spread} ${y + nodeH + 20} ${endX} ${endY - 20} ${endX} ${endY - 2}`;
          } else {
            const side = x + nodeW / 2;
            d = `M ${side} ${y + nodeH / 2} C ${side + 40} ${y} ${side + 40} ${endY + nodeH} ${endX + nodeW / 2} ${endY + nodeH / 2}`;
          }
        } else {
          endX = x + spread * 2.2; endY = y + nodeH + 26;
          d = `M ${x + spread} ${y + nodeH} L ${endX} ${endY - 8}`;
          const cls2 = `terminal ${t.kind === 'nextStep' ? 'dangling' : t.kind}`;
          edges.append(s('g', { class: cls2 + (selected ? ' selected' : ''), onclick },
            s('rect', { x: endX - 24, y: endY - 8, width: 48, height: 16, rx: 8 }),
            s('text', { x: endX, y: endY + 4, 'text-anchor': 'middle' }, t.kind === 'nextStep' ? `? ${t.nextStep}` : t.kind)));
        }
        edges.append(s('path', { d, class: cls, 'marker-end': 'url(#g-head)', onclick }, s('title', {}, `${label}${t.condition ? ' when ' + t.condition.cond : ''} (click to edit)`)));
        edges.append(s('path', { d, class: 'edge-hit', onclick }));
      });
      const selected = i === st.selection.step;
      const invalid = st.diagnostics.some((d) => d.severity === 'error' && d.span && step.span && d.span[0] >= step.span[0] && d.span[1] <= step.span[1]);
      const g = s('g', {
        class: `node ${selected ? 'selected' : ''} ${invalid ? 'invalid' : ''}`, tabindex: 0, role: 'treeitem',
        'aria-selected': String(selected), 'aria-label': `Step ${step.id}, lead ${playerLabel(step.leadPlayer)}, ${step.transitions.length} transitions`,
        onclick: () => selectStep(ctx, i),
        onkeydown: (e) => {
          if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); selectStep(ctx, i); }
          if (e.key === 'Delete') { e.preventDefault(); removeStep(ctx, i); }
          const move = { ArrowDown: 1, ArrowRight: 1, ArrowUp: -1, ArrowLeft: -1 }[e.key];
          if (move) {
            e.preventDefault();
            const next = Math.max(0, Math.min(steps.length - 1, i + move));
            svg.querySelector(`[data-step="${next}"]`)?.focus();
            selectStep(ctx, next);
          }
        },
        dataset: { step: i },
      },
      s('rect', { x: x - nodeW / 2, y, width: nodeW, height: nodeH, rx: 8 }),
      s('text', { x: x - nodeW / 2 + 10, y: y + 17, class: 'node-title' }, `Step ${step.id}`),
      s('text', { x: x - nodeW / 2 + 10, y: y + 32, class: 'node-sub' }, `lead ${playerLabel(step.leadPlayer)} · wait ${step.waitTime} · abort ${step.abortTime}`));
      nodes.append(g);
    });
  }

  const scheduleRender = frameScheduler(() => {
    const active = document.activeElement;
      const focused = active && svg.contains(active) ? active.dataset.step : null;
      render();
    if (focused != null) svg.querySelector(`[data-step="${focused}"]`)?.focus({ preventScroll: true });
  });
  store.subscribe((st, prev) => {
    if (st.model !== prev.model || st.selection !== prev.selection || st.diagnostics !== prev.diagnostics) scheduleRender();
  });
  render();
  return { render };
}
