// The preview player: runs the engine on the current text (POST /api/preview, then the
// SSE stream of its trace), plays it back on the field at x0.25 to x4, scrubs, steps one
// cycle, jumps to the next event, shows step, lead player, fired transition, condition
// truth over time and team messages, and exports the trace as JSONL.
import { h } from './dom.js';
import { TraceBuffer, describeEvent, eventName, truthBands, conditionAt } from './trace.js';
import { previewScenario } from './commands.js';
import { conditionSummary } from './graph.js';
import { createLive } from './live.js';
import { setPreview } from './store.js';

const SPEEDS = [0.25, 0.5, 1, 2, 4];

// The preview request of the current state: the text, its setplay, and the scenario the
// preview menu chose (a library file) or the editor's ball and opponents. The Run preview
// button and the live preview (live.js) both send it.
export function previewRequest(st, libraryScenario = '') {
  const setplay = st.model?.setplays?.[st.selection.setplay];
  const request = { text: st.text, profile: st.profileName };
  if (setplay?.name) request.setplay = setplay.name;
  // A scenario file names its own field; a request profile would override it.
  if (libraryScenario) { request.libraryScenario = libraryScenario; delete request.profile; }
  else {
    const scenario = previewScenario(st);
    if (scenario) request.editorScenario = scenario;
  }
  return request;
}

export function createPreviewPlayer(container, store, api, { onProfile } = {}) {
  let trace = null;
  let source = null;
  let playing = false;
  let speed = 1;
  let cursor = 0;      // frame index, fractional while playing
  let lastTick = 0;
  let runId = 0;
  // The setplay and text the running trace was made from: they label its conditions.
  let ran = { setplay: null, text: '' };

  const runButton = h('button', { class: 'primary', 'aria-label': 'Run the preview', title: 'Run the engine on the current text (P)', onclick: () => run() }, '▶ Run preview');
  const playButton = h('button', { 'aria-label': 'Play', title: 'Play / pause (Space)', disabled: true, onclick: () => togglePlay() }, '▶');
  const stepButton = h('button', { 'aria-label': 'Step one cycle', title: 'One cycle forward (.)', disabled: true, onclick: () => { playing = false; seek(Math.floor(cursor) + 1); } }, '+1 cycle');
  const eventButton = h('button', { 'aria-label': 'Jump to the next event', title: 'Next event (N)', disabled: true, onclick: () => nextEvent() }, 'Next event');
  const speedSelect = h('select', { 'aria-label': 'Playback speed', onchange: (e) => { speed = Number(e.target.value); } },
    SPEEDS.map((v) => h('option', { value: v, selected: v === 1 }, `×${v}`)));
  // Which scenario the engine starts from: the editor's (ball and opponents placed on the
  // field, or the engine's default) or one of the library's scenario files for this file.
  const scenarioSelect = h('select', { 'aria-label': 'Preview scenario', title: 'Scenario the preview starts from' });
  // How the robots judge the world (the server's table, GET /api/profiles): the thesis'
  // reading, or the FC Portugal agent's (docs/preview.md, "Two semantics").
  const semanticsSelect = h('select', { 'aria-label': 'Preview semantics', title: 'How the robots judge the world' });
  fillSemantics();
  const timeline = h('input', { type: 'range', min: 0, max: 0, value: 0, step: 1, disabled: true, 'aria-label': 'Timeline (cycle)', oninput: (e) => { playing = false; seek(Number(e.target.value)); } });
  const cycleLabel = h('span', { class: 'cycle mono' }, '—');
  const exportButton = h('button', { class: 'ghost', disabled: true, title: 'Download the trace as JSON lines', onclick: () => exportTrace() }, 'Export JSONL');
  const closeButton = h('button', { class: 'ghost', disabled: true, title: 'Back to the step positions (Esc)', onclick: () => close() }, 'Edit view');
  // An evaluation's trial plays in the preview and, where the server can, in a real
  // rcssserver (docs/rcss.md): the switch shows one or the other at the same cycle.
  // trialRuns: {trial, preview, rcssserver} (TraceBuffers, null until run), shown.
  let trialRuns = null;
  const engineButtons = {
    preview: h('button', { class: 'ghost', dataset: { engine: 'preview' }, title: 'This trial in the preview engine', onclick: () => showEngine('preview') }, 'Preview'),
    rcssserver: h('button', { class: 'ghost', dataset: { engine: 'rcssserver' }, onclick: () => showEngine('rcssserver') }, 'rcssserver'),  // title: renderEngineSwitch
  };
  const engineSwitch = h('span', { class: 'engine-switch', role: 'group', 'aria-label': 'Which run of this trial', hidden: true },
    engineButtons.preview, engineButtons.rcssserver);
  const status = h('div', { class: 'preview-status', 'aria-live': 'polite' }, h('span', { class: 'muted' }, 'Run the preview to watch the setplay execute.'));
  const strip = h('div', { class: 'cond-rows', role: 'img', 'aria-label': 'Condition truth over time' });
  const log = h('ol', { class: 'messages', 'aria-label': 'Team messages' });
  // The menu's choice; while an evaluation's trial plays, the menu names the trial.
  const TRIAL = '\u0000trial';
  const scenarioChoice = () => (scenarioSelect.value === TRIAL ? '' : scenarioSelect.value);
  const liveRow = h('div', { class: 'live-row' });
  // The live estimate varies the field's scenario as the file's own scenario file would.
  // Both the preview and the live run judge the world under the chosen semantics.
  const withSemantics = (request) => {
    fillSemantics();
    if (semanticsSelect.value) request.semantics = semanticsSelect.value;
    return request;
  };
  const liveRequest = (st) => {
    const request = withSemantics(previewRequest(st, scenarioChoice()));
    const own = st.library.files.find((f) => f.name === st.file.name)?.scenarios || [];
    if (!request.libraryScenario && own.includes(st.file.name)) request.variationsFrom = st.file.name;
    return request;
  };
  const live = createLive(liveRow, store, api, { previewRequest: liveRequest });
  scenarioSelect.addEventListener('change', () => {
    if (scenarioSelect.value === TRIAL) return;
    dropTrialOption();
    trialRuns = null;
    renderEngineSwitch();
    live.run();
  });
  semanticsSelect.addEventListener('change', () => live.run());
  const dropTrialOption = () => { for (const o of [...scenarioSelect.options]) if (o.value === TRIAL) o.remove(); };
  container.append(
    h('div', { class: 'player-controls' }, runButton, scenarioSelect, semanticsSelect, engineSwitch, playButton, stepButton, eventButton, speedSelect, timeline, cycleLabel, exportButton, closeButton),
    liveRow,
    status,
    h('div', { class: 'player-detail' }, h('div', { class: 'strip-wrap' }, strip), h('div', { class: 'log-wrap' }, h('div', { class: 'sub' }, 'Team messages'), log)),
  );

  function fillSemantics() {
    const rows = store.getState().profiles?.semantics || [];
    if (semanticsSelect.options.length === rows.length && rows.length) return;
    const chosen = semanticsSelect.value;
    semanticsSelect.replaceChildren(...rows.map((row, i) =>
      h('option', { value: row.name, title: row.description, selected: chosen ? row.name === chosen : i === 0 }, row.name)));
    semanticsSelect.hidden = rows.length < 2;
  }

  function publish(extra = {}) {
    store.dispatch({ effects: setPreview.of({ active: !!trace && trace.frames.length > 0, cursor: Math.floor(cursor), frames: trace ? trace.frames.length : 0, ...extra }) });
  }

  // `trial` (from the Evaluate panel): {trial, seed, setplay, libraryScenario?}, one
  // trial of an evaluation with its scenario's variations (docs/api.md).
  // `engine` (with a trial only): 'rcssserver' runs it for real.
  async function run(trial = null, engine = 'preview') {
    const st = store.getState();
    close(false);
    const id = ++runId;
    trace = new TraceBuffer();
    cursor = 0;
    if (!trial) trialRuns = null;
    else if (!trialRuns || trialRuns.trial !== trial) trialRuns = { trial, preview: null, rcssserver: null };
    if (trialRuns) { trialRuns[engine] = trace; trialRuns.shown = engine; }
    renderEngineSwitch();
    status.replaceChildren(h('span', { class: 'muted' }, engine === 'rcssserver'
      ? `Running trial ${trial.trial} in rcssserver against helios-base (a few seconds)…` : 'Starting the engine…'));
    const setplay = st.model?.setplays?.[st.selection.setplay];
    ran = { setplay, text: st.text };
    const request = withSemantics(previewRequest(st, scenarioChoice()));
    dropTrialOption();
    if (trial) {
      // The menu says what plays: this trial, not the field's scenario.
      scenarioSelect.append(h('option', { value: TRIAL }, `eval trial ${trial.trial} (${trial.libraryScenario || 'default scenario'})`));
      scenarioSelect.value = TRIAL;
      scenarioSelect.hidden = false;
      delete request.scenario;
      if (trial.libraryScenario) delete request.profile;
      Object.assign(request, trial);
      if (engine === 'rcssserver') { request.engine = engine; delete request.semantics; }
    }
    let started;
    try {
      started = await api.startPreview(request);
    } catch (e) {
      if ((request.scenario || request.editorScenario) && e.status === 400) {
        delete request.scenario;
        delete request.editorScenario;
        try { started = await api.startPreview(request); } catch (e2) { return fail(e2); }
      } else return fail(e);
    }
    if (id !== runId) return;
    source = api.previewEvents(started.events, 0);
    const onLine = (kind) => (ev) => {
      if (id !== runId) return;
      let data;
      try { data = JSON.parse(ev.data); } catch { return; }
      trace.add(kind, data);
      // A run on another field (a scenario file for msl, say) shows on that field.
      if (kind === 'header' && data.profile && data.profile !== store.getState().profileName && onProfile) onProfile(data.profile);
      if (kind === 'summary' || kind === 'error') {
        source.close();
        source = null;
      }
      if (kind === 'frame' && trace.frames.length === 1) { playing = true; lastTick = performance.now(); requestAnimationFrame(tick); }
      scheduleRender();
    };
    for (const kind of ['header', 'frame', 'event', 'summary']) source.addEventListener(kind, onLine(kind));
    source.addEventListener('error', (ev) => {
      if (ev.data) { onLine('error')(ev); return; }
      if (source && source.readyState === 2) { fail(new Error('the preview stream closed')); }
    });
    publish({ running: true });
  }

  // The other run of the same trial, at the cycle shown now; run when it has not been.
  function showEngine(engine) {
    if (!trialRuns || trialRuns.shown === engine) return;
    const kept = trialRuns[engine];
    if (!kept || (kept.error && !kept.frames.length)) { run(trialRuns.trial, engine); return; }
    const cycle = trace && trace.frames.length ? trace.cycleOf(Math.floor(cursor)) : 0;
    close(false);
    trace = kept;
    trialRuns.shown = engine;
    cursor = trace.frames.length ? trace.frameIndexAt(cycle) : 0;
    renderEngineSwitch();
    publish();
    renderControls();
    renderDetail();
  }

  function renderEngineSwitch() {
    const real = (store.getState().profiles?.engines || []).find((e) => e.name === 'rcssserver');
    engineSwitch.hidden = !trialRuns;
    engineButtons.rcssserver.disabled = !real?.available;
    engineButtons.rcssserver.title = real?.available ? 'This trial in a real rcssserver against helios-base (a few seconds to run)'
      : `No real trials on this server: ${real?.why || 'it did not say why'}`;
    for (const [name, button] of Object.entries(engineButtons)) {
      button.setAttribute('aria-pressed', String(trialRuns?.shown === name));
      button.classList.toggle('on', trialRuns?.shown === name);
    }
  }

  function fail(e) {
    status.replaceChildren(h('span', { class: 'bad-text' }, 'Preview failed: ' + (e.message || e)));
    if (e.body?.diagnostics?.length) status.append(h('span', { class: 'muted' }, ` (${e.body.diagnostics.length} diagnostics: fix the text first)`));
  }

  function close(republish = true) {
    runId++;
    if (source) { source.close(); source = null; }
    playing = false;
    if (republish) { trace = trace || null; store.dispatch({ effects: setPreview.of({ active: false }) }); renderControls(); }
  }

  function togglePlay() {
    if (!trace || !trace.frames.length) return;
    if (!store.getState().preview?.active) publish();
    playing = !playing;
    if (playing) {
      if (cursor >= trace.frames.length - 1) cursor = 0;
      lastTick = performance.now();
      requestAnimationFrame(tick);
    }
    renderControls();
  }

  function seek(index) {
    if (!trace || !trace.frames.length) return;
    cursor = Math.max(0, Math.min(trace.frames.length - 1, index));
    publish();
    renderControls();
  }

  function nextEvent() {
    if (!trace) return;
    const i = trace.nextEventIndex(Math.floor(cursor));
    if (i != null) { playing = false; seek(i); }
  }

  function tick(now) {
    if (!playing || !trace) return;
    const profile = store.getState().profiles?.profiles.get(store.getState().profileName);
    const cycleSeconds = trace.header?.cycleSeconds || profile?.cycleSeconds || 0.1;
    cursor += ((now - lastTick) / 1000 / cycleSeconds) * speed;
    lastTick = now;
    const last = trace.frames.length - 1;
    if (cursor >= last) {
      cursor = last;
      if (trace.summary || trace.error) playing = false;
    }
    publish();
    renderControls();
    if (playing) requestAnimationFrame(tick);
  }

  function exportTrace() {
    if (!trace) return;
    const blob = new Blob([trace.toJSONL()], { type: 'application/x-ndjson' });
    const a = h('a', { href: URL.createObjectURL(blob), download: `${store.getState().file.name || 'setplay'}-trace.jsonl` });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }

  let renderQueued = false;
  function scheduleRender() {
    if (renderQueued) return;
    renderQueued = true;
    requestAnimationFrame(() => { renderQueued = false; publish(); renderControls(); renderDetail(); });
  }

  function renderControls() {
    fillSemantics();
    const has = !!trace && trace.frames.length > 0;
    playButton.disabled = stepButton.disabled = eventButton.disabled = timeline.disabled = !has;
    exportButton.disabled = !trace || !trace.lines.length;
    closeButton.disabled = !store.getState().preview?.active;
    playButton.textContent = playing ? '❚❚' : '▶';
    playButton.setAttribute('aria-label', playing ? 'Pause' : 'Play');
    if (has) {
      timeline.max = String(trace.frames.length - 1);
      timeline.value = String(Math.floor(cursor));
      cycleLabel.textContent = `cycle ${trace.cycleOf(Math.floor(cursor))} / ${trace.cycleOf(trace.frames.length - 1)}`;
    }
    renderStatus();
  }

  function renderStatus() {
    if (!trace) return;
    const i = Math.floor(cursor);
    const parts = [];
    if (trace.error) parts.push(h('span', { class: 'badge bad' }, 'error'), ' ', trace.error.error || '');
    const step = trace.activeStep(i);
    const frame = trace.frameView(i);
    const lead = frame?.players.find((p) => p.lead);
    const fired = trace.lastFired(i);
    parts.push(h('span', { class: 'kv' }, 'frames ', h('b', { class: 'frames-count' }, String(trace.frames.length))));
    if (step != null) parts.push(h('span', { class: 'kv' }, 'step ', h('b', {}, String(step))));
    if (lead) parts.push(h('span', { class: 'kv' }, 'lead ', h('b', {}, lead.role || String(lead.number))));
    const astray = frame ? frame.players.filter((p) => p.astray) : [];
    if (astray.length) {
      parts.push(h('span', { class: 'kv astray' }, 'out of step ',
        h('b', { class: 'astray-players' }, astray.map((p) => `${p.role || p.number} (step ${p.belief?.step ?? '–'})`).join(', '))));
    }
    if (fired) {
      parts.push(h('span', { class: 'kv' }, 'fired ', h('b', { class: 'fired' }, describeEvent(fired))));
      if (fired.condition) parts.push(reportView(fired.condition));
    }
    // The outcome shows from the cycle it was decided in (the abort, the finish), not before.
    const decided = trace.outcomeCycle();
    if (trace.summary && (trace.error || !trace.frames.length || trace.cycleOf(i) >= decided)) {
      const outcome = trace.summary.outcome;
      parts.push(h('span', { class: `badge outcome ${outcome}`, dataset: { outcome, cycle: decided } }, outcome),
        h('span', { class: 'muted' }, ` ${trace.summary.reason || ''} · cycle ${decided} of ${trace.summary.cycles ?? ''}`));
    } else if (!trace.error) parts.push(h('span', { class: 'muted' }, trace.summary ? 'playing…' : 'running…'));
    status.replaceChildren(...parts);
    log.replaceChildren(...trace.messages(trace.summary ? Infinity : i).map((m) => h('li', {}, m.cycle != null ? h('span', { class: 'mono muted' }, `${m.cycle} `) : null, h('span', { class: 'mono' }, `<${m.text}>`))));
    markStrip();
  }

  // A fired transition's condition tree with the value of every node.
  function reportView(report) {
    const node = (r) => h('span', { class: 'report ' + (r.value ? 'yes' : 'no'), title: r.value ? 'true when it fired' : 'false when it fired' },
      (r.value ? '✓ ' : '✗ ') + r.cond, r.operands?.length ? h('span', { class: 'muted' }, ' (', r.operands.map((o, k) => [k ? ', ' : '', node(o)]), ')') : null);
    return h('span', { class: 'kv' }, 'condition ', node(report));
  }

  // The condition rows: one per condition node the lead player's executor evaluated
  // (frames' `conditions`), as bands of true (green) and false (red) over the frames it
  // was evaluated in, labelled with the condition's own text; a row whose condition was
  // never true says so. Above them the event ticks; on all of them the playback position.
  function renderDetail() {
    if (!trace) return;
    const slot = 100 / Math.max(1, trace.frames.length);
    const at = (i) => `${slot * (i + 0.5)}%`;
    const detail = new Set((store.getState().profiles?.traceEvents || []).filter((t) => t.detail).map((t) => t.name));
    const ticks = trace.events.filter((e) => eventName(e) !== 'message' && !detail.has(eventName(e))).map((e) =>
      h('span', { class: 'tick', style: `left:${at(trace.frameIndexAt(e.cycle ?? 0))}`, title: `${e.cycle}: ${describeEvent(e)}` }));
    const rows = [h('div', { class: 'cond-row events' }, h('span', { class: 'name' }, 'events'), h('div', { class: 'track' }, ticks, h('span', { class: 'now' })))];
    const never = [];
    for (const [path, values] of trace.conditionSeries()) {
      const { label, title, depth } = conditionLabel(path);
      const bands = truthBands(values);
      const neverTrue = bands.length > 0 && !bands.some((b) => b.value);
      if (neverTrue && depth === 0) never.push(label);
      const marks = bands.map((b) => h('span', {
        class: 'band ' + (b.value ? 'yes' : 'no'), style: `left:${slot * b.from}%;width:${slot * (b.to - b.from + 1)}%`,
        title: `${label}: ${b.value} in cycles ${trace.cycleOf(b.from)}-${trace.cycleOf(b.to)}`,
      }));
      rows.push(h('div', { class: 'cond-row' + (neverTrue ? ' never-true' : ''), dataset: { path, never: String(neverTrue) } },
        h('span', { class: 'name', title: title + (neverTrue ? ' (never true)' : ''), style: `padding-left:${depth * 10}px` }, label),
        h('div', { class: 'track' }, marks, h('span', { class: 'now' }))));
    }
    // Once the run is over: the conditions that never held, the likely reason it failed.
    if (trace.summary && never.length) rows.unshift(h('div', { class: 'cond-never bad-text' }, 'never true: ', never.join(' · ')));
    strip.replaceChildren(...rows);
    markStrip();
  }

  // A condition path's label: the condition's text from the previewed setplay, after
  // what it decides (abortCond, entering a step, a transition); the path if it is unknown.
  function conditionLabel(path) {
    const found = conditionAt(ran.setplay, path);
    if (!found) return { label: path, title: path, depth: 0 };
    let text = conditionSummary(ran.text, found.node, 200).replace(/\(list ([^()]*)\)/g, '$1');
    if (text.length > 40) text = text.slice(0, 39) + '…';
    if (found.depth > 0) return { label: text, title: `${path}: ${text}`, depth: found.depth };
    const parts = path.split('.');
    let what = 'abortCond';
    if (parts[0] !== 'abortCond') {
      const step = parts[0].slice(4);
      const t = /^t(\d+)$/.exec(parts[1] || '');
      const transition = t && ran.setplay.steps.find((s) => String(s.id) === step)?.transitions?.[Number(t[1])];
      what = !t ? `enter ${step}` : `${step}→${transition?.kind === 'nextStep' ? transition.nextStep : transition?.kind || '?'}`;
    }
    return { label: `${what}: ${text}`, title: `${path}: ${text}`, depth: 0 };
  }

  function markStrip() {
    if (!trace) return;
    const slot = 100 / Math.max(1, trace.frames.length);
    for (const el of strip.querySelectorAll('.now')) el.style.left = `${slot * (Math.floor(cursor) + 0.5)}%`;
  }

  function renderScenarios(st) {
    const entry = st.library.files.find((f) => f.name === st.file.name);
    const names = entry?.scenarios || [];
    const keep = scenarioSelect.value;
    const trialOption = [...scenarioSelect.options].find((o) => o.value === TRIAL);
    scenarioSelect.replaceChildren(h('option', { value: '' }, 'field scenario'),
      ...names.map((n) => h('option', { value: n, selected: n === keep }, n)), ...(trialOption ? [trialOption] : []));
    if (trialOption && keep === TRIAL) scenarioSelect.value = TRIAL;
    scenarioSelect.hidden = names.length === 0 && !trialOption;
  }
  renderScenarios(store.getState());
  store.subscribe((st, prev) => { if (st.library !== prev.library || st.file.name !== prev.file.name) renderScenarios(st); });

  // Another file: its trace is not this one's.
  store.subscribe((st, prev) => {
    if (st.file.name === prev.file.name) return;
    close(false);
    trace = null;
    trialRuns = null;
    renderEngineSwitch();
    cursor = 0;
    store.dispatch({ effects: setPreview.of({ active: false, frames: 0 }) });
    strip.replaceChildren();
    log.replaceChildren();
    status.replaceChildren(h('span', { class: 'muted' }, 'Run the preview to watch the setplay execute.'));
    cycleLabel.textContent = '—';
    timeline.value = '0';
    renderControls();
  });

  return {
    run, togglePlay, close, nextEvent, setLive: live.setLive, live, showEngine,
    step: () => seek(Math.floor(cursor) + 1),
    getFrame: (st) => {
      if (!st.preview?.active || !trace) return null;
      const index = Math.min(st.preview.cursor, trace.frames.length - 1);
      const frame = trace.frameView(index);
      if (frame) frame.trail = trace.ballTrail(index);
      return frame;
    },
    get trace() { return trace; },
  };
}
