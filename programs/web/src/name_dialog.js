// An in-page dialog that asks for a library file name (not the browser's prompt()): the
// name is checked as it is typed, against the rule and the names already taken.
import { h } from './dom.js';

export const FILE_NAME = /^[A-Za-z0-9_-]{1,100}$/;

// Why `name` cannot be used, or '' when it can.
export function nameProblem(name, taken) {
  if (!name) return 'Type a name.';
  if (!FILE_NAME.test(name)) return 'Letters, digits, _ and - only (up to 100).';
  if (taken.has(name)) return `${name}.setplay already exists.`;
  return '';
}

// Resolves with the chosen name, or null when cancelled.
export function askName(host, { title, suggestion = '', confirmLabel = 'Create', taken = new Set() }) {
  return new Promise((resolve) => {
    const input = h('input', { type: 'text', value: suggestion, 'aria-label': 'File name', autocomplete: 'off', spellcheck: 'false' });
    const problem = h('div', { class: 'dialog-problem small', 'aria-live': 'polite' });
    const ok = h('button', { type: 'submit', class: 'primary', value: 'ok' }, confirmLabel);
    const cancel = h('button', { type: 'button', value: 'cancel' }, 'Cancel');
    const dialog = h('dialog', { class: 'name-dialog', 'aria-label': title },
      h('form', { method: 'dialog' },
        h('h3', {}, title),
        h('label', { class: 'name-row' }, input, h('span', { class: 'muted' }, '.setplay')),
        problem,
        h('div', { class: 'dialog-buttons' }, cancel, ok)));
    const check = () => {
      const why = nameProblem(input.value.trim().replace(/\.setplay$/, ''), taken);
      problem.textContent = why;
      ok.disabled = !!why;
      input.classList.toggle('bad', !!why && input.value !== '');
    };
    let answer = null;
    input.addEventListener('input', check);
    dialog.addEventListener('submit', (e) => {
      const name = input.value.trim().replace(/\.setplay$/, '');
      if (nameProblem(name, taken)) { e.preventDefault(); return; }
      answer = name;
    });
    cancel.addEventListener('click', () => dialog.close());
    dialog.addEventListener('close', () => { dialog.remove(); resolve(answer); });
    host.append(dialog);
    check();
    dialog.showModal();
    input.select();
  });
}

// An in-page yes/no question (not the browser's confirm()): resolves true when confirmed.
export function askConfirm(host, { title, message, confirmLabel = 'OK', danger = false }) {
  return new Promise((resolve) => {
    const ok = h('button', { type: 'submit', class: danger ? 'danger' : 'primary', value: 'ok' }, confirmLabel);
    const cancel = h('button', { type: 'button', value: 'cancel' }, 'Cancel');
    const dialog = h('dialog', { class: 'name-dialog confirm-dialog', 'aria-label': title },
      h('form', { method: 'dialog' }, h('h3', {}, title), h('p', {}, message), h('div', { class: 'dialog-buttons' }, cancel, ok)));
    let answer = false;
    dialog.addEventListener('submit', () => { answer = true; });
    cancel.addEventListener('click', () => dialog.close());
    dialog.addEventListener('close', () => { dialog.remove(); resolve(answer); });
    host.append(dialog);
    dialog.showModal();
    cancel.focus();  // the safe answer is the default
  });
}
