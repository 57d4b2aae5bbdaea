// The browser editor's keys, one table (issue 26): main.js binds the rows with an
// `action` from it, the `?` sheet lists every row, and tests/unit/keymap.test.mjs checks
// programs/web/README.md's table row for row and the keys shared with the terminal editor
// (programs/tui/src/keys.cpp). Rows without `action` are keys a pane handles itself (the field,
// the step graph, CodeMirror): listed, not bound here.
// `bind`: what keyOf(event) gives for the keys, e.g. 'Ctrl+z', 'Ctrl+Shift+z', '['.
export const KEYS = [
  { label: '?', what: 'show or hide the shortcut help', bind: ['?'], action: 'help' },
  { label: 'Ctrl+Z', what: 'undo (text, graphical and scenario edits alike)', bind: ['Ctrl+z'], action: 'undo', anywhere: true },
  { label: 'Ctrl+Shift+Z, Ctrl+Y', what: 'redo', bind: ['Ctrl+Shift+z', 'Ctrl+y'], action: 'redo', anywhere: true },
  { label: 'Ctrl+S', what: 'save to the library', bind: ['Ctrl+s'], action: 'save', anywhere: true, inText: true },
  { label: '[ and ]', what: 'previous / next step', bind: ['[', ']'], action: ['previousStep', 'nextStep'] },
  { label: 'f, g, t, d (or j)', what: 'focus the field, the step graph, the text, the problems', bind: ['f', 'g', 't', 'd', 'j'],
    action: ['focusField', 'focusGraph', 'focusText', 'focusProblems'] },
  { label: 'i', what: 'focus the inspector', bind: ['i'], action: 'focusInspector' },
  { label: 'Tab', what: 'move between players, regions and controls' },
  { label: 'arrow keys', what: 'nudge the selected player, region or ball by 0.5 m (Shift 5 m, Alt 0.1 m)' },
  { label: 'drag', what: 'move a player, a region or a region handle (snaps to 0.5 m; Alt 0.1 m)' },
  { label: 'a, or Shift+drag from a player', what: 'the Arrow tool: draw a pass, run or shot into the selected transition' },
  { label: 'drag from step to step (graph)', what: 'add a nextStep transition' },
  { label: 'Enter on a step', what: 'select it; Delete removes it; arrow keys move between steps' },
  { label: 'Delete on a scenario opponent', what: 'remove it from the scenario' },
  { label: 'r', what: 'show or hide the named regions', bind: ['r', 'R'], action: 'regions' },
  { label: 'v', what: 'live preview on or off', bind: ['v', 'V'], action: 'live' },
  { label: 'p', what: 'run the preview', bind: ['p', 'P'], action: 'preview' },
  { label: 'Space', what: 'play / pause the preview', bind: [' '], action: 'playPause' },
  { label: '.', what: 'preview: one cycle forward', bind: ['.'], action: 'stepCycle' },
  { label: 'n', what: 'preview: next event', bind: ['n', 'N'], action: 'nextEvent' },
  { label: 'Esc', what: 'close the help, leave the preview view, clear the field selection', bind: ['Escape'], action: 'escape' },
  { label: 'Ctrl+F (in the text)', what: 'search and replace' },
];

// The actions both editors have, and the key each one has in both (the terminal's table,
// programs/tui/src/keys.cpp, names the same actions; keymap.test.mjs compares them).
export const SHARED = {
  help: '?', undo: 'Ctrl+z', redo: 'Ctrl+y', save: 'Ctrl+s', previousStep: '[', nextStep: ']',
  focusField: 'f', focusInspector: 'i', focusProblems: 'j', focusText: 't',
  preview: 'p', playPause: ' ', stepCycle: '.', live: 'v',
};

// An event's key as the table writes it: modifiers first, then the key (a letter in
// lower case when Ctrl is held; Shift is then written out).
export function keyOf(e) {
  const mod = e.ctrlKey || e.metaKey;
  if (!mod) return e.key;
  return 'Ctrl+' + (e.shiftKey ? 'Shift+' : '') + e.key.toLowerCase();
}

// key → { action, row } for the rows main.js binds.
export const BINDINGS = new Map(KEYS.flatMap((row) => (row.bind || []).map((key, i) => {
  const action = Array.isArray(row.action) ? row.action[Math.min(i, row.action.length - 1)] : row.action;
  return [key, { action, row }];
})));

// The binding of an event, or null.
export const bindingOf = (e) => BINDINGS.get(keyOf(e)) || null;
