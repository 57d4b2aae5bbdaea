// The text pane: a CodeMirror 6 view of the store's own EditorState (store.js). Its
// transactions (typing, cursor moves) go to the store, and every store transaction comes
// back to it, so there is one text and nothing to keep in step by hand. The diagnostics'
// underlines are drawn from the store's diagnostics and highlight fields; an edit made
// elsewhere (a drag, undo, redo) is scrolled into sight and lit for a moment.
import { EditorState, EditorSelection, StateEffect, StateField, Prec, Compartment } from '@codemirror/state';
import {
  EditorView, keymap, lineNumbers, highlightActiveLine, highlightActiveLineGutter,
  drawSelection, Decoration,
} from '@codemirror/view';
import { defaultKeymap, indentWithTab } from '@codemirror/commands';
import { bracketMatching, indentOnInput } from '@codemirror/language';
import { searchKeymap, highlightSelectionMatches } from '@codemirror/search';
import { setplayLanguage, setplayHighlight } from './language.js';
import { offsetMap } from './utf8.js';
import { nodePathAtByte } from './model.js';
import { viewSlot, diagnosticsField, highlightField, editMeta, metaOf } from './store.js';
import { h } from './dom.js';

// Diagnostic underlines and the highlighted span, built from the store's fields when they
// change and mapped through text changes otherwise (a highlight goes with its text).
function buildMarks(state) {
  const text = state.doc.toString();
  const map = offsetMap(text);
  const len = text.length;
  const ranges = [];
  for (const d of state.field(diagnosticsField)) {
    if (!d.span) continue;
    let from = Math.min(len, map.toIndex(d.span[0])), to = Math.min(len, map.toIndex(d.span[1]));
    if (to <= from) { to = Math.min(len, from + 1); if (to <= from) { from = Math.max(0, from - 1); } }
    if (to > from) ranges.push(Decoration.mark({ class: d.severity === 'warning' ? 'cm-diag-warning' : 'cm-diag-error' }).range(from, to));
  }
  const highlight = state.field(highlightField);
  if (highlight && highlight.span) {
    const from = Math.min(len, map.toIndex(highlight.span[0])), to = Math.min(len, map.toIndex(highlight.span[1]));
    if (to > from) ranges.push(Decoration.mark({ class: 'cm-highlight-span' }).range(from, to));
  }
  return Decoration.set(ranges, true);
}
const marksField = StateField.define({
  create: buildMarks,
  update(marks, tr) {
    const diagnostics = tr.state.field(diagnosticsField) !== tr.startState.field(diagnosticsField);
    const highlight = tr.state.field(highlightField) !== tr.startState.field(highlightField);
    if (tr.docChanged && !diagnostics) {
      const mapped = marks.map(tr.changes);
      return highlight ? mapped.update({ filter: (_f, _t, deco) => deco.spec.class !== 'cm-highlight-span' }) : mapped;
    }
    return diagnostics || highlight ? buildMarks(tr.state) : marks;
  },
  provide: (f) => EditorView.decorations.from(f),
});

// The span a graphical edit (or undo) rewrote, lit for a moment so the eye finds it after
// a drag on the field; cleared by `setFlash`.
const setFlash = StateEffect.define();
const SHOWN = new Set(['edit', 'undo', 'redo']);
const shownEdit = (tr) => tr.docChanged && SHOWN.has(metaOf(tr).origin);
function changedRange(tr) {
  let from = Infinity, to = -Infinity;
  tr.changes.iterChangedRanges((_fa, _ta, fromB, toB) => { from = Math.min(from, fromB); to = Math.max(to, toB); });
  return { from, to };
}
const flashField = StateField.define({
  create: () => Decoration.none,
  update(marks, tr) {
    for (const e of tr.effects) if (e.is(setFlash)) return Decoration.none;
    if (!shownEdit(tr)) return marks.map(tr.changes);
    const { from, to } = changedRange(tr);
    return to > from ? Decoration.set([Decoration.mark({ class: 'cm-edit-flash' }).range(from, to)]) : Decoration.none;
  },
  provide: (f) => EditorView.decorations.from(f),
});
// The edit comes into sight with it: from the line's start to the change's end, both
// when they fit, else the change (CodeMirror keeps a range's head in view); Wrap stays as
// it is (issue 26, F11).
const scrollToEdit = EditorState.transactionExtender.of((tr) => {
  if (!shownEdit(tr)) return null;
  const { from, to } = changedRange(tr);
  const lineStart = tr.newDoc.lineAt(from).from;
  return { effects: EditorView.scrollIntoView(EditorSelection.range(lineStart, Math.max(to, from)), { y: 'nearest', yMargin: 40, xMargin: 24 }) };
});
const FLASH_MS = 1200;
const WRAP_KEY = 'setplay.textWrap';

const theme = EditorView.theme({
  '&': { height: '100%', fontSize: '13px', backgroundColor: 'var(--panel)', color: 'var(--text)' },
  '.cm-scroller': { fontFamily: 'var(--mono)', lineHeight: '1.55' },
  '.cm-content': { caretColor: 'var(--accent)' },
  '.cm-gutters': { backgroundColor: 'var(--panel)', color: 'var(--muted)', border: 'none' },
  '.cm-activeLine': { backgroundColor: 'rgba(120,160,255,0.06)' },
  '.cm-activeLineGutter': { backgroundColor: 'rgba(120,160,255,0.08)' },
  '&.cm-focused .cm-selectionBackground, .cm-selectionBackground, ::selection': { backgroundColor: 'rgba(79,163,255,0.28) !important' },
  '.cm-cursor': { borderLeftColor: 'var(--accent)' },
  '.cm-diag-error': { textDecoration: 'underline wavy #ff6b6b', textUnderlineOffset: '3px' },
  '.cm-diag-warning': { textDecoration: 'underline wavy #f5c542', textUnderlineOffset: '3px' },
  '.cm-highlight-span': { backgroundColor: 'rgba(245,197,66,0.22)', borderRadius: '2px' },
  '.cm-matchingBracket': { backgroundColor: 'rgba(79,163,255,0.25)', outline: 'none' },
  '.cm-edit-flash': { backgroundColor: 'rgba(91,201,138,0.30)', borderRadius: '2px', transition: 'background-color .4s' },
}, { dark: true });

export function createTextPane(parent, store, { onUndo, onRedo, onSave, onCursor }) {
  let view = null;
  const wrapping = new Compartment();
  let wrap = false;
  try { wrap = localStorage.getItem(WRAP_KEY) === '1'; } catch { /* no storage */ }
  const wrapButton = h('button', {
    class: 'small ghost', 'aria-pressed': String(wrap), title: 'Soft-wrap long lines',
    onclick: () => setWrap(!wrap),
  }, 'Wrap');
  parent.append(h('div', { class: 'panel-toolbar text-toolbar' }, wrapButton));
  function setWrap(on) {
    wrap = on;
    wrapButton.setAttribute('aria-pressed', String(on));
    try { localStorage.setItem(WRAP_KEY, on ? '1' : '0'); } catch { /* no storage */ }
    store.dispatch({ effects: wrapping.reconfigure(on ? EditorView.lineWrapping : []), annotations: { origin: 'view', addToHistory: false } });
  }
  const keys = Prec.highest(keymap.of([
    { key: 'Mod-z', run: () => { onUndo(); return true; }, preventDefault: true },
    { key: 'Mod-Shift-z', run: () => { onRedo(); return true; }, preventDefault: true },
    { key: 'Mod-y', run: () => { onRedo(); return true; }, preventDefault: true },
    { key: 'Mod-s', run: () => { onSave(); return true; }, preventDefault: true },
  ]));
  // The user moved the cursor (not an edit, an undo or a reveal from elsewhere).
  const listener = EditorView.updateListener.of((update) => {
    if (!onCursor || !update.selectionSet) return;
    if (update.transactions.some((t) => t.annotation(editMeta) || t.isUserEvent('undo') || t.isUserEvent('redo'))) return;
    const head = update.state.selection.main.head;
    const byte = offsetMap(update.state.doc.toString()).toByte(head);
    queueMicrotask(() => onCursor(byte));
  });
  store.dispatch({
    effects: viewSlot.reconfigure([
      keys, lineNumbers(), highlightActiveLineGutter(), highlightActiveLine(), drawSelection(),
      bracketMatching(), indentOnInput(), highlightSelectionMatches(),
      keymap.of([...searchKeymap, ...defaultKeymap, indentWithTab]),
      setplayLanguage, setplayHighlight, marksField, flashField, scrollToEdit, theme, listener,
      wrapping.of(wrap ? EditorView.lineWrapping : []),
      EditorView.contentAttributes.of({ 'aria-label': 'Setplay text', 'aria-multiline': 'true' }),
      EditorState.tabSize.of(2),
    ]),
    annotations: { origin: 'view', addToHistory: false },
  });
  view = new EditorView({ parent, state: store.editorState, dispatchTransactions: (trs) => store.applyTransactions(trs) });
  store.attachView(view);

  // The flash goes after a while; a change scrolled into sight sideways lets the lines'
  // starts come back once seen, unless the user works in the text (then the cursor decides).
  let flashTimer = null;
  store.subscribe((_st, _prev, info) => {
    if (!info?.transaction || !shownEdit(info.transaction)) return;
    clearTimeout(flashTimer);
    flashTimer = setTimeout(() => {
      store.dispatch({ effects: setFlash.of(null), annotations: { origin: 'view', addToHistory: false } });
      if (!view.hasFocus && view.scrollDOM.scrollLeft > 0) view.scrollDOM.scrollLeft = 0;
    }, FLASH_MS);
  });

  return {
    view,
    setWrap,
    focus: () => view.focus(),
    // Selects and scrolls to a byte span of the text.
    revealSpan(span) {
      const map = offsetMap(store.getState().text);
      const from = map.toIndex(span[0]), to = map.toIndex(span[1]);
      store.dispatch({ textSelection: { anchor: from, head: to }, scrollIntoView: true, annotations: { origin: 'reveal', addToHistory: false } });
    },
  };
}

export { nodePathAtByte };
