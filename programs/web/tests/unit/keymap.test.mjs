// One key table (src/keymap.js): programs/web/README.md's table row for row, the bindings, and the
// actions shared with the terminal editor, whose table is programs/tui/src/keys.cpp (issue 26).
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { KEYS, SHARED, BINDINGS, bindingOf, keyOf } from '../../src/keymap.js';

const repo = join(dirname(fileURLToPath(import.meta.url)), '..', '..', '..', '..');

test('programs/web/README.md lists the key table, row for row', () => {
  const readme = readFileSync(join(repo, 'programs', 'web', 'README.md'), 'utf8');
  const section = readme.slice(readme.indexOf('## Keyboard shortcuts'));
  const rows = section.split('\n').filter((l) => l.startsWith('| ') && !l.startsWith('| keys |'))
    .map((l) => l.split(' | ').map((c) => c.replace(/^\| |\|$/g, '').replaceAll('`', '').trim()));
  assert.deepEqual(rows, KEYS.map((r) => [r.label, r.what]));
});

test('an event finds its binding, modifiers included', () => {
  assert.equal(keyOf({ key: 'Z', ctrlKey: true, shiftKey: true }), 'Ctrl+Shift+z');
  assert.equal(bindingOf({ key: 'z', ctrlKey: true }).action, 'undo');
  assert.equal(bindingOf({ key: 'Z', ctrlKey: true, shiftKey: true }).action, 'redo');
  assert.equal(bindingOf({ key: ']' }).action, 'nextStep');
  assert.equal(bindingOf({ key: 'j' }).action, 'focusProblems');
  assert.equal(bindingOf({ key: 'x' }), null);
  // No key is bound twice.
  const all = KEYS.flatMap((r) => r.bind || []);
  assert.equal(new Set(all).size, all.length);
});

// The terminal's rows: {MODE, action, {KEYS}, "name", ...} in programs/tui/src/keys.cpp.
function terminalKeys() {
  const source = readFileSync(join(repo, 'programs', 'tui', 'src', 'keys.cpp'), 'utf8');
  const keys = new Map();
  for (const m of source.matchAll(/\{[PV], \w+, \{([^}]*)\}, "(\w+)"/g)) {
    const list = [...m[1].matchAll(/U'(.)'|ctrl\('(.)'\)/g)].map((k) => (k[2] ? 'Ctrl+' + k[2] : k[1]));
    assert.equal(list.length, m[1].split(/, (?=U|ctrl)/).length, `every key of ${m[2]} reads as U'x' or ctrl('x')`);
    keys.set(m[2], list);
  }
  return keys;
}

test('where both editors have an action, they share its key', () => {
  const terminal = terminalKeys();
  assert.ok(terminal.size > 20, 'the terminal\'s table was read');
  for (const [action, key] of Object.entries(SHARED)) {
    assert.equal(BINDINGS.get(key)?.action, action, `the browser binds ${JSON.stringify(key)} to ${action}`);
    assert.ok(terminal.get(action)?.includes(key), `the terminal binds ${JSON.stringify(key)} to ${action}: ${terminal.get(action)}`);
  }
  // And an action of both not listed as shared would be a difference nobody checks.
  const browserActions = new Set([...BINDINGS.values()].map((b) => b.action));
  for (const name of terminal.keys()) {
    if (browserActions.has(name)) assert.ok(name in SHARED, `${name} is in both editors: list it in SHARED`);
  }
});
