// The conflict banner: the open file changed (or went) on disk while the page has other
// text. It shows both versions side by side and offers the three ways out; nothing is
// dropped until the user picks one (files.js resolveConflict).
import { diffLines } from 'diff';
import { h, frameScheduler } from './dom.js';
import { resolveConflict } from './files.js';

// Rows of a side-by-side view: [{mine, disk, kind}] with kind same | changed | mine | disk.
// Runs of unchanged lines longer than 2 × `context` keep `context` lines at each end.
export function sideBySide(mine, disk, context = 2) {
  const rows = [];
  const split = (value) => value.replace(/\n$/, '').split('\n');
  const parts = diffLines(disk, mine);
  for (let i = 0; i < parts.length; i++) {
    const part = parts[i];
    const lines = split(part.value);
    if (!part.added && !part.removed) {
      const keep = lines.length > 2 * context + 1
        ? [...lines.slice(0, i === 0 ? 0 : context), null, ...lines.slice(i === parts.length - 1 ? lines.length : lines.length - context)]
        : lines;
      for (const line of keep) rows.push(line === null ? { kind: 'gap' } : { mine: line, disk: line, kind: 'same' });
      continue;
    }
    // A removal (disk only) followed by an addition (mine only) is one changed block.
    const next = parts[i + 1];
    if (part.removed && next?.added) {
      const theirs = lines, ours = split(next.value);
      for (let k = 0; k < Math.max(theirs.length, ours.length); k++) {
        rows.push({ disk: theirs[k], mine: ours[k], kind: 'changed' });
      }
      i++;
      continue;
    }
    for (const line of lines) rows.push(part.added ? { mine: line, kind: 'mine' } : { disk: line, kind: 'disk' });
  }
  return rows;
}

function diffTable(mine, disk) {
  const cell = (text, side, kind) => h('td', { class: `diff-${side} diff-${kind}` }, text ?? '');
  return h('table', { class: 'conflict-diff', 'aria-label': 'My version and the disk version, side by side' },
    h('thead', {}, h('tr', {}, h('th', {}, 'Mine (this page)'), h('th', {}, 'On disk'))),
    h('tbody', {}, sideBySide(mine, disk).map((row) => (row.kind === 'gap'
      ? h('tr', { class: 'diff-gap' }, h('td', { colspan: 2 }, '⋯'))
      : h('tr', { class: 'diff-row-' + row.kind }, cell(row.mine, 'mine', row.kind), cell(row.disk, 'disk', row.kind))))));
}

export function createConflictBanner(banner, store, ctx, { notify }) {
  let showDiff = true;
  const guard = (fn) => async () => {
    try { await fn(); } catch (e) { notify('Error: ' + e.message, 'bad'); }
  };
  const choices = {
    overwrite: guard(async () => { if (await resolveConflict(ctx, 'overwrite')) notify('Saved mine over the disk version'); }),
    disk: guard(async () => { await resolveConflict(ctx, 'disk'); notify('Took the disk version (undo brings yours back)'); }),
    copy: guard(async () => { const r = await resolveConflict(ctx, 'copy'); notify(`Saved mine as ${r.name || 'a copy'}`); }),
  };

  function render() {
    const st = store.getState();
    const c = st.file.conflict;
    banner.hidden = !c;
    if (!c) { banner.replaceChildren(); return; }
    const name = st.file.name;
    const deleted = c.reason === 'deleted' || c.disk?.deleted;
    const why = deleted ? `${name}.setplay was deleted on disk. Your text is still here.`
      : c.reason === 'save' ? `${name}.setplay changed on disk since you opened it, so it was not saved.`
        : `${name}.setplay changed on disk while you have unsaved changes.`;
    const buttons = deleted
      ? [h('button', { class: 'small primary', onclick: choices.overwrite, title: 'Write my text to the file again' }, 'Save mine (create it again)'),
        h('button', { class: 'small', onclick: choices.copy, title: 'Save my text under a new name' }, 'Save mine as a copy')]
      : [h('button', { class: 'small danger', onclick: choices.overwrite, title: 'Write my text over the file on disk' }, 'Keep mine (overwrite)'),
        h('button', { class: 'small', onclick: choices.disk, title: 'Load the file from disk; undo brings my text back' }, "Take the disk's"),
        h('button', { class: 'small', onclick: choices.copy, title: 'Save my text under a new name and leave the disk version as it is' }, 'Save mine as a copy'),
        c.disk ? h('button', { class: 'small ghost', onclick: () => { showDiff = !showDiff; render(); }, 'aria-expanded': String(showDiff) }, showDiff ? 'Hide differences' : 'Show differences') : null].filter(Boolean);
    // Not replaceChildren(…, null): the DOM would write "null" into the banner.
    banner.replaceChildren(...[
      h('div', { class: 'conflict-head' }, h('span', { class: 'conflict-text' }, '⚠ ', why, ' Nothing is lost until you choose.'), ...buttons),
      !deleted && c.disk && showDiff ? diffTable(st.text, c.disk.text) : null,
      !deleted && !c.disk ? h('div', { class: 'muted small' }, 'Reading the disk version…') : null].filter(Boolean));
  }

  const schedule = frameScheduler(render);
  store.subscribe((st, prev) => {
    if (st.file.conflict !== prev.file.conflict || (st.file.conflict && st.text !== prev.text)) schedule();
  });
  render();
}
