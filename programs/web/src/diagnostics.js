// The diagnostics list: every problem at once, with code, line and column. Choosing one
// highlights its text span, selects the step it is in and marks the item on the field.
import { h, frameScheduler } from './dom.js';
import { nodePathAtByte } from './model.js';
import { setSelection, setHighlight } from './store.js';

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

// What the export does with a target rule's finding (GET /api/profiles, `export`).
export const exportDoes = (rule) => rule.export || (rule.exportRewrites ? 'rewrites' : 'refuses');
const EXPORT_TAGS = {
  rewrites: { tag: 'rewritten', text: 'export rewrites' },
  refuses: { tag: 'refused', text: 'export refuses' },
  warns: { tag: 'warned', text: 'export warns' },
};

// The findings of the chosen target (its rules come from GET /api/profiles) apart from
// the rest: [diagnostic, index, rule] triples.
export function splitDiagnostics(state) {
  const rules = state.target && state.target !== 'none' ? state.profiles?.targets?.get(state.target)?.rules : null;
  const own = [];
  const target = [];
  state.diagnostics.forEach((d, i) => {
    const rule = rules?.get(d.code);
    if (rule) target.push([d, i, rule]); else own.push([d, i, null]);
  });
  const label = state.profiles?.targets?.get(state.target)?.description || state.target;
  return { own, target, rules, label };
}

export function createDiagnosticsPanel(container, store, { reveal }) {
  const summary = h('div', { class: 'diag-summary', 'aria-live': 'polite' });
  const list = h('ul', { class: 'diagnostics', role: 'list', 'aria-label': 'Diagnostics' });
  container.append(summary, list);

  function choose(d) {
    const st = store.getState();
    const { path, selection } = locateDiagnostic(st, d);
    store.dispatch({ effects: [setSelection.of(selection), setHighlight.of({ span: d.span, path, code: d.code })] });
    if (d.span) reveal(d.span);
  }

  const item = (d, i, rule) => h('li', {
    class: `diag ${d.severity}${rule ? ' target' : ''}`, tabindex: 0, role: 'button', dataset: { index: i, code: d.code },
    'aria-label': `${d.severity} ${d.code} at line ${d.line}, column ${d.column}: ${d.message}`,
    onclick: () => choose(d),
    onkeydown: (e) => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); choose(d); } },
  },
  h('span', { class: 'sev', 'aria-hidden': 'true' }, d.severity === 'error' ? '●' : '▲'),
  h('span', { class: 'code' }, d.code),
  h('span', { class: 'loc' }, `${d.line}:${d.column}`),
  h('span', { class: 'msg' }, d.message, d.hint ? h('span', { class: 'hint' }, ' — ' + d.hint) : null),
  rule ? h('span', { class: 'tag ' + EXPORT_TAGS[exportDoes(rule)].tag, title: rule.name },
    EXPORT_TAGS[exportDoes(rule)].text) : null);

  function render() {
    const st = store.getState();
    const { own, target, rules, label } = splitDiagnostics(st);
    // The headline counts every item listed, the target's too: "No problems" over a red
    // item of the target's would say the opposite of the list (issue 26, F13).
    const errors = st.diagnostics.filter((d) => d.severity === 'error').length;
    const warnings = st.diagnostics.length - errors;
    summary.className = 'diag-summary ' + (errors ? 'has-errors' : warnings ? 'has-warnings' : 'clean');
    const count = (what) => target.filter(([, , r]) => exportDoes(r) === what).length;
    const refused = count('refuses');
    const warned = count('warns');
    summary.textContent = st.parsePending ? 'Checking…'
      : (errors || warnings ? `${errors} error${errors === 1 ? '' : 's'}, ${warnings} warning${warnings === 1 ? '' : 's'}` : 'No problems')
        + (rules ? ` · ${label}: ${target.length ? `${refused} refused, ${target.length - refused - warned} rewritten by the export${warned ? `, ${warned} played otherwise by its agent` : ''}` : 'loads'}` : '');
    const children = own.map(([d, i]) => item(d, i, null));
    if (target.length) {
      children.push(h('li', { class: 'diag-group', role: 'presentation' }, `For ${label}`));
      children.push(...target.map(([d, i, r]) => item(d, i, r)));
    }
    list.replaceChildren(...children);
  }

  const scheduleRender = frameScheduler(render);
  store.subscribe((st, prev) => {
    if (st.diagnostics !== prev.diagnostics || st.parsePending !== prev.parsePending || st.target !== prev.target || st.profiles !== prev.profiles) scheduleRender();
  });
  render();
}
