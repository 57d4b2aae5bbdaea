// The text pane: CodeMirror 6 over the store's text. Typing dispatches store
// transactions (origin "input"); text changes from elsewhere (graphical edits, undo,
// server, loads) are applied to the editor without echoing back. Undo is the store's.
import { EditorState, EditorSelection, StateEffect, StateField, Annotation, Prec, Compartment } from '@codemirror/state';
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
import { diffText } from './store.js';
import { h } from './dom.js';

const fromStore = Annotation.define();
const setMarks = StateEffect.define();

// Decorations replaced wholesale by `effect` and mapped through text changes otherwise.
function decorationField(effect) {
  return StateField.define({
    create: () => Decoration.none,
    update(marks, tr) {
      for (const e of tr.effects) if (e.is(effect)) return e.value;
      return marks.map(tr.changes);
    },
    provide: (f) => EditorView.decorations.from(f),
  });
}

// Diagnostic underlines and the highlighted span.
const marksField = decorationField(setMarks);

// The span the last graphical edit (or undo) rewrote, lit for a moment so the eye finds
// it after a drag on the field.
const setFlash = StateEffect.define();
const flashField = decorationField(setFlash);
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
    view.dispatch({ effects: wrapping.reconfigure(on ? EditorView.lineWrapping : []) });
  }
  const keys = Prec.highest(keymap.of([
    { key: 'Mod-z', run: () => { onUndo(); return true; }, preventDefault: true },
    { key: 'Mod-Shift-z', run: () => { onRedo(); return true; }, preventDefault: true },
    { key: 'Mod-y', run: () => { onRedo(); return true; }, preventDefault: true },
    { key: 'Mod-s', run: () => { onSave(); return true; }, preventDefault: true },
  ]));
  const listener = EditorView.updateListener.of((update) => {
    if (update.docChanged && !update.transactions.some((t) => t.annotation(fromStore))) {
      const changes = [];
      update.changes.iterChanges((fromA, toA, _fromB, _toB, inserted) => {
        changes.push({ from: fromA, to: toA, insert: inserted.toString() });
      });
      store.dispatch({ changes, annotations: { origin: 'input', group: 'typing', mergeWithin: 1000 } });
    }
    if (update.selectionSet && !update.transactions.some((t) => t.annotation(fromStore)) && onCursor) {
      const head = update.state.selection.main.head;
      const byte = offsetMap(update.state.doc.toString()).toByte(head);
      queueMicrotask(() => onCursor(byte));
    }
  });
  view = new EditorView({
    parent,
    state: EditorState.create({
      doc: store.getState().text,
      extensions: [
        keys, lineNumbers(), highlightActiveLineGutter(), highlightActiveLine(), drawSelection(),
        bracketMatching(), indentOnInput(), highlightSelectionMatches(),
        keymap.of([...searchKeymap, ...defaultKeymap, indentWithTab]),
        setplayLanguage, setplayHighlight, marksField, flashField, theme, listener,
        wrapping.of(wrap ? EditorView.lineWrapping : []),
        EditorView.contentAttributes.of({ 'aria-label': 'Setplay text', 'aria-multiline': 'true' }),
        EditorState.tabSize.of(2),
      ],
    }),
  });

  // Marks are rebuilt when diagnostics or the highlight change; text edits map them.
  let lastDiagnostics = null, lastHighlight = null;
  function syncMarks(state) {
    if (state.diagnostics === lastDiagnostics && state.highlight === lastHighlight) return;
    if (view.state.doc.length !== state.text.length) return; // not in step yet; the next call will be
    lastDiagnostics = state.diagnostics; lastHighlight = state.highlight;
    const map = offsetMap(state.text);
    const len = state.text.length;
    const ranges = [];
    for (const d of state.diagnostics) {
      if (!d.span) continue;
      let from = map.toIndex(d.span[0]), to = map.toIndex(d.span[1]);
      if (to <= from) { to = Math.min(len, from + 1); if (to <= from) { from = Math.max(0, from - 1); } }
      if (to > from) ranges.push(Decoration.mark({ class: d.severity === 'warning' ? 'cm-diag-warning' : 'cm-diag-error' }).range(from, to));
    }
    if (state.highlight && state.highlight.span) {
      const from = map.toIndex(state.highlight.span[0]), to = map.toIndex(state.highlight.span[1]);
      if (to > from) ranges.push(Decoration.mark({ class: 'cm-highlight-span' }).range(from, to));
    }
    ranges.sort((a, b) => a.from - b.from || a.to - b.to);
    view.dispatch({ effects: setMarks.of(Decoration.set(ranges, true)), annotations: fromStore.of(true) });
  }

  // Scrolls a graphical edit's text into sight and lights it briefly. `changes` are in
  // the editor's text before the edit (the store's form); the lit range is after it.
  let flashTimer = null;
  function showEdit(changes) {
    if (!changes.length) return;
    let shift = 0, from = Infinity, to = -Infinity;
    for (const c of changes) {
      from = Math.min(from, c.from + shift);
      to = Math.max(to, c.from + shift + c.insert.length);
      shift += c.insert.length - (c.to - c.from);
    }
    const length = view.state.doc.length;
    from = Math.min(from, length);
    to = Math.min(Math.max(to, from), length);
    const mark = to > from ? Decoration.set([Decoration.mark({ class: 'cm-edit-flash' }).range(from, to)]) : Decoration.none;
    // From the line's start to the change's end: both show when they fit, else the change
    // does (CodeMirror keeps a range's head in view), and Wrap stays as it is (issue 26, F11).
    const lineStart = view.state.doc.lineAt(from).from;
    view.dispatch({
      effects: [setFlash.of(mark), EditorView.scrollIntoView(EditorSelection.range(lineStart, to), { y: 'nearest', yMargin: 40, xMargin: 24 })],
      annotations: fromStore.of(true),
    });
    clearTimeout(flashTimer);
    flashTimer = setTimeout(() => {
      view.dispatch({ effects: setFlash.of(Decoration.none), annotations: fromStore.of(true) });
      // Scrolled sideways to show a change: once it has been seen, the lines' starts come
      // back, unless the user works in the text (then the cursor decides).
      if (!view.hasFocus && view.scrollDOM.scrollLeft > 0) view.scrollDOM.scrollLeft = 0;
    }, FLASH_MS);
  }
  const shownOrigins = new Set(['edit', 'undo', 'redo']);

  // A drag sends a change per pointer move; while the editor is not focused, the text
  // pane catches up once per frame instead (the store has the text at once).
  let behind = false;
  function catchUp() {
    if (!behind) return;
    behind = false;
    const current = view.state.doc.toString();
    const target = store.getState().text;
    if (current !== target) {
      const changes = diffText(current, target);
      view.dispatch({ changes, annotations: fromStore.of(true) });
      showEdit(changes);
    }
    syncMarks(store.getState());
  }

  store.subscribe((state, prev, tr) => {
    if (state.text !== prev.text && tr.annotations?.origin !== 'input' && tr.annotations?.group && !view.hasFocus) {
      if (!behind) { behind = true; requestAnimationFrame(catchUp); }
      return;
    }
    if (behind) catchUp();
    if (state.text !== prev.text && tr.annotations?.origin !== 'input') {
      const current = view.state.doc.toString();
      if (current !== state.text) {
        // The store's changes are in the previous text's indices, which is what the editor holds.
        const changes = current === prev.text && tr.changes ? tr.changes : [{ from: 0, to: current.length, insert: state.text }];
        view.dispatch({ changes, annotations: fromStore.of(true) });
        if (changes === tr.changes && shownOrigins.has(tr.annotations?.origin)) showEdit(changes);
      }
    }
    // The editor refuses a dispatch while its own update (our typing) is running.
    if (tr.annotations?.origin === 'input') queueMicrotask(() => syncMarks(store.getState()));
    else syncMarks(state);
  });
  syncMarks(store.getState());

  return {
    view,
    setWrap,
    focus: () => view.focus(),
    // Selects and scrolls to a byte span of the text.
    revealSpan(span) {
      const map = offsetMap(view.state.doc.toString());
      const from = map.toIndex(span[0]), to = map.toIndex(span[1]);
      view.dispatch({ selection: { anchor: from, head: to }, scrollIntoView: true, annotations: fromStore.of(true) });
    },
  };
}

export { nodePathAtByte };
