// The diagnostics list: every problem at once, with code, line and column. Choosing one
// highlights its text span, selects the step it is in and marks the item on the field.
import { h, frameScheduler } from './dom.js';
import { nodePathAtByte } from './model.js';

export function locateDiagnostic(state, diagnostic) {
  const path = diagnostic.span && state.model ? nodePathAtByte(state.model, diagnostic.span[0]) : null;
  const selection = {};
  if (path && path[0] === 'setplays') {
    selection.setplay = path[1];
    if (path[2] === 'steps' && typeof path[3] === 'number') {
      selection.step = path[3];
      selection.transition = path[4] === 'transitions' ? path[5] : null;
      selection.item = path[4] === 'participants' ? { type: 'participant', index: path[5], step: path[3] } : null;
    }
  }
  return { path, selection };
}

export function createDiagnosticsPanel(container, store, { reveal }) {
  const summary = h('div', { class: 'diag-summary', 'aria-live': 'polite' });
  const list = h('ul', { class: 'diagnostics', role: 'list', 'aria-label': 'Diagnostics' });
  container.append(summary, list);

  function choose(d) {
    const st = store.getState();
    const { path, selection } = locateDiagnostic(st, d);
    store.dispatch({ selection, set: { highlight: { span: d.span, path, code: d.code } } });
    if (d.span) reveal(d.span);
  }

  function render() {
    const st = store.getState();
    const errors = st.diagnostics.filter((d) => d.severity === 'error').length;
    const warnings = st.diagnostics.length - errors;
    summary.className = 'diag-summary ' + (errors ? 'has-errors' : warnings ? 'has-warnings' : 'clean');
    summary.textContent = st.parsePending ? 'Checking…'
      : errors || warnings ? `${errors} error${errors === 1 ? '' : 's'}, ${warnings} warning${warnings === 1 ? '' : 's'}` : 'No problems';
    list.replaceChildren(...st.diagnostics.map((d, i) => h('li', {
      class: `diag ${d.severity}`, tabindex: 0, role: 'button', dataset: { index: i, code: d.code },
      'aria-label': `${d.severity} ${d.code} at line ${d.line}, column ${d.column}: ${d.message}`,
      onclick: () => choose(d),
      onkeydown: (e) => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); choose(d); } },
    },
    h('span', { class: 'sev', 'aria-hidden': 'true' }, d.severity === 'error' ? '●' : '▲'),
    h('span', { class: 'code' }, d.code),
    h('span', { class: 'loc' }, `${d.line}:${d.column}`),
    h('span', { class: 'msg' }, d.message, d.hint ? h('span', { class: 'hint' }, ' — ' + d.hint) : null))));
  }

  const scheduleRender = frameScheduler(render);
  store.subscribe((st, prev) => {
    if (st.diagnostics !== prev.diagnostics || st.parsePending !== prev.parsePending) scheduleRender();
  });
  render();
}
