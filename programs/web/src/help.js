// The help overlay (`?`): every key of keymap.js's table, the one programs/web/README.md lists.
import { h } from './dom.js';
import { KEYS } from './keymap.js';
import { setUi } from './store.js';

const sentence = (what) => what[0].toUpperCase() + what.slice(1);

export function createHelp(container, store) {
  const close = h('button', { class: 'icon', 'aria-label': 'Close help', onclick: () => toggle(false) }, '×');
  const dialog = h('div', { class: 'help-dialog', role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'help-title' },
    h('div', { class: 'help-head' }, h('h2', { id: 'help-title' }, 'Keyboard shortcuts'), close),
    h('table', {}, h('tbody', {}, KEYS.map((row) => h('tr', {}, h('td', {}, h('kbd', {}, row.label)), h('td', {}, sentence(row.what)))))),
    h('p', { class: 'muted' }, 'Field convention (rcss): x grows towards the opponent goal (right), y grows downward on the screen; metres. '
      + 'Times are in simulation cycles. A graphical edit rewrites only the text of the node it changed; the rest of the file, its layout and its comments stay as they are.'));
  container.append(dialog);
  container.addEventListener('click', (e) => { if (e.target === container) toggle(false); });
  function toggle(force) {
    const show = force ?? !store.getState().ui.help;
    store.dispatch({ effects: setUi.of({ help: show }) });
    container.hidden = !show;
    if (show) close.focus();
  }
  container.hidden = true;
  return { toggle };
}
