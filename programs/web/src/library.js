// The library panel: the files of the server's library, with open, new, duplicate,
// save and delete (the conflict banner is conflict.js).
import { h, frameScheduler } from './dom.js';
import { isDirty } from './store.js';
import { openFile, saveFile, createFile, deleteFile, startNewFile } from './files.js';
import { askName, askConfirm } from './name_dialog.js';

// `base`, or base2, base3 … when a file has that name.
function freeName(base, taken) {
  if (!taken.has(base)) return base;
  for (let n = 2; ; n++) if (!taken.has(base + n)) return base + n;
}

// Whether the file as saved exports for the FC Portugal library (the listing says).
function exportBadge(file) {
  if (file.kind === 'strategy') {
    return h('span', { class: 'badge strategy' + (file.error ? ' no-export' : ''), title: file.error ? 'Does not decode: ' + file.error : 'A strategy file: formations for ' + (file.profile?.name || '?') }, file.error ? 'formation ✗' : 'formation');
  }
  const ok = file.exports?.fcportugal;
  if (ok === undefined) return null;
  return h('span', {
    class: 'badge ' + (ok ? 'exports' : 'no-export'), dataset: { exports: String(ok) },
    // A file the server could not check within its memory bound says so (docs/api.md).
    title: file.error ? 'Not checked: ' + file.error
      : ok ? 'Exports for the FC Portugal library' : 'Does not export for the FC Portugal library: open it to see why',
  }, ok ? 'FCP ✓' : 'FCP ✗');
}

export function createLibraryPanel(container, store, ctx, { newSetplayText, notify }) {
  const list = h('ul', { class: 'files', role: 'listbox', 'aria-label': 'Library files' });
  const guard = (fn) => async (...args) => {
    try { await fn(...args); } catch (e) { notify('Error: ' + e.message, 'bad'); }
  };
  const taken = () => new Set(store.getState().library.files.map((f) => f.name));
  const confirmDiscard = () => !isDirty(store.getState()) || confirm('Discard the unsaved changes of ' + store.getState().file.name + '?');

  const actions = {
    open: guard(async (name) => { if (confirmDiscard()) { await openFile(ctx, name); notify(`Opened ${name}`); } }),
    // A new file lives in the page until it is saved: nothing is written before Save.
    create: guard(async () => {
      if (!confirmDiscard()) return;
      const name = await askName(document.body, { title: 'New setplay', suggestion: freeName('new_setplay', taken()), taken: taken() });
      if (!name) return;
      startNewFile(ctx, name, await newSetplayText(name));
      notify(`New ${name}: Save writes it to the library`);
    }),
    duplicate: guard(async () => {
      const st = store.getState();
      const name = await askName(document.body, { title: 'Save a copy as', confirmLabel: 'Save the copy', suggestion: freeName((st.file.name || 'setplay') + '_copy', taken()), taken: taken() });
      if (!name) return;
      await createFile(ctx, name, st.text);
      notify(`Duplicated as ${name}`);
    }),
    save: guard(async () => {
      const r = await saveFile(ctx);
      if (r) notify(`Saved ${store.getState().file.name}`);
    }),
    remove: guard(async (name) => {
      const sure = await askConfirm(document.body, { title: `Delete ${name}?`, message: `${name} is removed from the library. This cannot be undone.`, confirmLabel: 'Delete', danger: true });
      if (!sure) return;
      await deleteFile(ctx, name);
      notify(`Deleted ${name}`);
    }),
  };

  container.append(
    h('div', { class: 'panel-toolbar' },
      h('button', { class: 'small', onclick: actions.create, title: 'New setplay file' }, '+ New'),
      h('button', { class: 'small', onclick: actions.duplicate, title: 'Save a copy under a new name' }, 'Duplicate')),
    list);

  function render() {
    const st = store.getState();
    const unsaved = st.file.isNew ? [h('li', { class: 'open', role: 'option', 'aria-selected': 'true' },
      h('span', { class: 'file new-file', title: 'Not in the library until you save it' }, h('span', { class: 'file-name' }, st.file.name), h('span', { class: 'badge' }, 'new, unsaved')))] : [];
    list.replaceChildren(...unsaved, ...st.library.files.map((f) => {
      const open = f.name === st.file.name;
      return h('li', { class: open ? 'open' : '', role: 'option', 'aria-selected': String(open) },
        h('button', { class: 'file', onclick: () => actions.open(f.name), title: `Open ${f.name} (${f.size} bytes)`, dataset: { name: f.name } },
          h('span', { class: 'file-name' }, f.name), open && isDirty(st) ? h('span', { class: 'dot', title: 'unsaved changes' }, '●') : null,
          exportBadge(f)),
        h('button', { class: 'icon', title: `Delete ${f.name}`, 'aria-label': `Delete ${f.name}`, onclick: () => actions.remove(f.name) }, '×'));
    }));
  }

  const scheduleRender = frameScheduler(render);
  store.subscribe((st, prev) => {
    if (st.library !== prev.library || st.file !== prev.file || isDirty(st) !== isDirty(prev)) scheduleRender();
  });
  render();
  return actions;
}
