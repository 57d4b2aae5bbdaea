// Keeps the model and diagnostics in step with the text: every text change that did not
// come from the server schedules POST /api/parse (debounced while typing); an answer is
// applied only if the text has not changed since, and never enters the undo history.
// The reply's geometry (core's resolution of the points and regions the field draws)
// comes with the model; a new scenario ball asks for it again.
import { setModel, setDiagnostics, setParsePending } from './store.js';
import { isStrategyName } from './api.js';

export function startParseSync(store, api, { inputDelay = 150, editDelay = 40, onError } = {}) {
  let timer = null;
  let inFlight = null;
  let waiters = [];
  let failed = false;  // the last parse did not get an answer: resend() asks again

  async function run() {
    timer = null;
    const state = store.getState();
    const version = state.version;
    const text = state.text;
    const ball = state.scenario?.ball;
    failed = false;
    const request = api.parse(text, state.profileName, state.target, ball ? { x: ball.x, y: ball.y } : undefined).then(
      (result) => {
        if (store.getState().version !== version) return;
        store.dispatch({
          effects: [
            setModel.of({ model: result.document, modelVersion: version, geometry: result.geometry || undefined }),
            setDiagnostics.of(result.diagnostics || []),
            setParsePending.of(false),
          ],
          annotations: { origin: 'server', addToHistory: false },
        });
      },
      (error) => { failed = true; if (onError) onError(error); },
    );
    inFlight = request;
    await request;
    if (inFlight === request) inFlight = null;
    if (!timer && store.getState().version === version) {
      const done = waiters;
      waiters = [];
      done.forEach((fn) => fn());
    }
  }

  function schedule(delay) {
    if (timer) clearTimeout(timer);
    timer = setTimeout(run, delay);
    if (!store.getState().parsePending) store.dispatch({ effects: setParsePending.of(true), annotations: { addToHistory: false } });
  }

  const unsubscribe = store.subscribe((state, prev, tr) => {
    // A strategy file is JSON (docs/formations.md), not a setplay: nothing to parse.
    if (isStrategyName(state.file?.name)) return;
    const ball = state.scenario?.ball, before = prev.scenario?.ball;
    const ballMoved = ball !== before && (!ball || !before || ball.x !== before.x || ball.y !== before.y);
    if (ballMoved && state.version === prev.version) { schedule(editDelay); return; }
    // A load that drops the model but keeps the text (a copy of the open file saved under
    // a new name) parses it again: no text change would (issue 26, F1).
    if (state.version === prev.version) {
      if (state.modelVersion !== state.version && prev.modelVersion === prev.version) schedule(editDelay);
      return;
    }
    const origin = tr.annotations?.origin;
    // An edit whose answer carried this text's model needs no parse.
    if (origin === 'server' || tr.annotations?.parsed) return;
    schedule(origin === 'input' ? inputDelay : editDelay);
  });

  return {
    // Parses now, and resolves when the model matches the current text.
    flush() {
      const state = store.getState();
      if ((state.modelVersion === state.version || isStrategyName(state.file?.name)) && !timer) return Promise.resolve();
      return new Promise((resolve) => {
        waiters.push(resolve);
        if (timer) { clearTimeout(timer); timer = null; }
        run();
      });
    },
    // Parses again although the text did not change (another profile or target validates differently).
    refresh() { if (!isStrategyName(store.getState().file?.name)) schedule(0); },
    // The server is back: the parse that found it gone is sent again (issue 26, F2).
    resend() { if (failed && !isStrategyName(store.getState().file?.name)) schedule(0); },
    stop() { unsubscribe(); if (timer) clearTimeout(timer); },
  };
}
