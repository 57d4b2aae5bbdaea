// The live preview (issue 26): with Live on (the default), every edit (a drag frame, a
// typed change, an undo, a scenario edit, another field) asks POST /api/live for what it
// does to the play: the outcome, the paths of the ball and our players (a light overlay
// on the field) and a quick estimate of the success rate over the scenario's variations.
// Each request carries this page's session: the server stops the older run of a session
// when a newer one arrives, and the page drops an answer that is not for the state it
// shows now. The request is the preview's (preview.js, previewRequest): one place for
// whatever a preview request must carry.
import { h } from './dom.js';
import { isStrategyName } from './api.js';
import { setUi, setLiveResult } from './store.js';

// The estimate's time budget on the server, ms. Edits in quick succession (a drag's
// frames, key repeat) get a short one, so that each answer lands before the next frame,
// and a full run follows once the edits pause: the badge, the paths and an estimate follow
// within a frame or two, the full estimate within ~100 ms of the last change.
export const LIVE_BUDGET_MS = 30;
export const LIVE_QUICK_BUDGET_MS = 4;
const QUICK_WITHIN_MS = 60;   // an edit this soon after the last one is "in quick succession"
const SETTLE_MS = 45;         // then the full run, this long after the last edit

// "62 % (48–74 %, 120 trials)" for an estimate, '' without one.
export function estimateText(estimate) {
  if (!estimate || !estimate.trials) return '';
  const pct = (v) => `${Math.round(v * 100)} %`;
  const [low, high] = estimate.interval95;
  const of = estimate.varied ? `${estimate.trials} trials` : `${estimate.trials} runs, no variations`;
  return `${pct(estimate.rate)} (${Math.round(low * 100)}–${pct(high)}, ${of})`;
}

// Whether the change from `prev` to `st` can change the play's run.
export const changesThePlay = (st, prev) => st.version !== prev.version || st.scenario !== prev.scenario
  || st.profileName !== prev.profileName || st.selection.setplay !== prev.selection.setplay;

export function createLive(container, store, api, { previewRequest }) {
  const session = (globalThis.crypto?.randomUUID?.() || `${Date.now()}-${Math.random()}`).slice(0, 64);
  const toggle = h('input', { type: 'checkbox', checked: true, 'aria-label': 'Live preview', title: 'Live preview: every edit re-runs the preview (v)' });
  const badge = h('span', { class: 'live-badge muted', 'aria-live': 'polite', dataset: { outcome: '' } }, '');
  const estimate = h('span', { class: 'live-estimate mono small' }, '');
  container.append(h('label', { class: 'live-toggle small' }, toggle, ' Live'), badge, estimate);
  toggle.onchange = () => setLive(toggle.checked);

  let controller = null;
  let sent = 0;
  let lastEdit = -Infinity;
  let settle = null;

  function setLive(on) {
    store.dispatch({ effects: setUi.of({ live: on }) });
    if (!on) { sent++; controller?.abort(); clearTimeout(settle); store.dispatch({ effects: setLiveResult.of(null) }); }
    else run();
  }

  // An edit: a quick run when edits come in quick succession, else the full one; sent
  // after the edit's own dispatch is done (a drag's text comes first).
  function edited() {
    setTimeout(editedNow, 0);
  }
  function editedNow() {
    const now = performance.now();
    const quick = now - lastEdit < QUICK_WITHIN_MS;
    lastEdit = now;
    clearTimeout(settle);
    if (quick) settle = setTimeout(() => run(LIVE_BUDGET_MS), SETTLE_MS);
    run(quick ? LIVE_QUICK_BUDGET_MS : LIVE_BUDGET_MS);
  }

  async function run(budgetMs = LIVE_BUDGET_MS) {
    const st = store.getState();
    if (st.ui.live === false || !st.text || isStrategyName(st.file.name)) return;
    const request = previewRequest(st);
    if (!request) return;
    controller?.abort();
    const mine = new AbortController();
    controller = mine;
    const id = ++sent;
    const began = performance.now();
    const version = st.version, scenario = st.scenario;
    // Pending is the badge's own look, not the store's: a drag's frames would each
    // dispatch twice otherwise.
    badge.classList.add('pending');
    let result;
    try {
      result = await api.live({ ...request, session, budgetMs }, mine.signal);
    } catch (e) {
      if (id !== sent) return;  // a newer run took over (aborted here, or superseded there)
      if (e.status === 409 && e.body?.superseded) return;
      if (e.name === 'AbortError') return;
      badge.classList.remove('pending');
      store.dispatch({ effects: setLiveResult.of({ error: e.message, result: null, version }) });
      return;
    }
    if (id !== sent) return;
    badge.classList.remove('pending');
    const now = store.getState();
    // An answer for a text or scenario that is no longer shown would draw the wrong paths.
    if (now.version !== version || now.scenario !== scenario) return;
    store.dispatch({ effects: setLiveResult.of({ error: null, result, version, ms: performance.now() - began }) });
  }

  function render(st) {
    toggle.checked = st.ui.live !== false;
    const live = st.live;
    const result = live?.result;
    badge.dataset.outcome = result?.outcome || '';
    const pending = badge.classList.contains('pending');
    badge.className = `live-badge ${result ? 'outcome-' + result.outcome : 'muted'}${pending ? ' pending' : ''}`;
    badge.textContent = st.ui.live === false ? 'off' : live?.error ? 'live: ' + live.error : result ? `${result.outcome} at cycle ${result.cycles}` : '…';
    estimate.textContent = st.ui.live === false ? '' : estimateText(result?.estimate);
  }

  store.subscribe((st, prev) => {
    if (st.live !== prev.live || st.ui !== prev.ui) render(st);
    if (st.ui.live !== false && changesThePlay(st, prev)) edited();
    // The vocabulary arrives after the first text: the first run waits for it.
    else if (st.ui.live !== false && st.profiles !== prev.profiles && !st.live) run();
  });
  render(store.getState());
  return { setLive, run, session };
}
