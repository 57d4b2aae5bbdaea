// The help overlay (`?`): every keyboard shortcut, the same list as web/README.md.
import { h } from './dom.js';

export const SHORTCUTS = [
  ['?', 'Show or hide this help'],
  ['Ctrl+Z', 'Undo (text, graphical and scenario edits alike)'],
  ['Ctrl+Shift+Z, Ctrl+Y', 'Redo'],
  ['Ctrl+S', 'Save to the library'],
  ['[ and ]', 'Previous / next step'],
  ['f, g, t, d', 'Focus the field, the step graph, the text, the diagnostics'],
  ['Tab', 'Move between players, regions and controls'],
  ['Arrow keys', 'Nudge the selected player, region or ball by 0.5 m (Shift: 5 m, Alt: 0.1 m)'],
  ['Drag', 'Move a player, a region or a region handle (snaps to 0.5 m; Alt: 0.1 m)'],
  ['a, or Shift+drag from a player', 'Arrow tool: draw a pass, run or shot into the selected transition'],
  ['Drag from step to step', 'In the step graph: add a nextStep transition'],
  ['Enter on a step', 'Select the step; Delete removes it; arrow keys move between steps'],
  ['Delete on a scenario opponent', 'Remove it from the scenario'],
  ['r', 'Show or hide the named regions'],
  ['p', 'Run the preview'],
  ['Space', 'Play / pause the preview'],
  ['.', 'Preview: one cycle forward'],
  ['n', 'Preview: jump to the next event'],
  ['Esc', 'Close this help, leave the preview view, or clear the field selection'],
  ['Ctrl+F (in the text)', 'Search and replace'],
];

export function createHelp(container, store) {
  const close = h('button', { class: 'icon', 'aria-label': 'Close help', onclick: () => toggle(false) }, '×');
  const dialog = h('div', { class: 'help-dialog', role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'help-title' },
    h('div', { class: 'help-head' }, h('h2', { id: 'help-title' }, 'Keyboard shortcuts'), close),
    h('table', {}, h('tbody', {}, SHORTCUTS.map(([k, v]) => h('tr', {}, h('td', {}, h('kbd', {}, k)), h('td', {}, v))))),
    h('p', { class: 'muted' }, 'Field convention (rcss): x grows towards the opponent goal (right), y grows downward on the screen; metres. '
      + 'Times are in simulation cycles. A graphical edit rewrites only the text of the node it changed; the rest of the file, its layout and its comments stay as they are.'));
  container.append(dialog);
  container.addEventListener('click', (e) => { if (e.target === container) toggle(false); });
  function toggle(force) {
    const show = force ?? !store.getState().ui.help;
    store.dispatch({ set: { ui: { help: show } } });
    container.hidden = !show;
    if (show) close.focus();
  }
  container.hidden = true;
  return { toggle };
}
