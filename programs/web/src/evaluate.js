// The Evaluate panel (docs/eval.md, "In the browser"): runs `setplay eval` on the current
// text on the server (POST /api/eval, then its event stream) with a live progress bar,
// and shows each setplay's success rate with its Wilson interval, the outcomes by cause
// as a bar chart, the step funnel and a heat map of where trials failed. Clicking a
// cause plays its first trial in the preview player (the preview route's `trial`).
import { h, s } from './dom.js';
import { isDirty } from './store.js';

// "ballLost (tackle) in step 0", as the CLI's table says it (eval::describe).
export function describeFailure(f) {
  let text = f.cause;
  if (f.detail && f.cause !== 'error') text += ` (${f.detail})`;
  if (f.step != null) text += ` in step ${f.step}`;
  else if (f.cause !== 'error') text += ' before step 0';
  if (f.cause === 'error') text += ': ' + f.detail;
  return text;
}

const pct = (x) => `${(100 * x).toFixed(1)} %`;

// The rate and its interval on a 0-100 % scale.
function intervalFigure(play) {
  const W = 240, H = 18;
  const [low, high] = play.interval95;
  return s('svg', { class: 'eval-interval', viewBox: `0 0 ${W} ${H}`, width: W, height: H, role: 'img',
    'aria-label': `success rate ${pct(play.successRate)}, 95 % interval ${pct(low)} to ${pct(high)}` },
  s('rect', { x: 0, y: 6, width: W, height: 6, class: 'track' }),
  s('rect', { x: 0, y: 6, width: W * play.successRate, height: 6, class: 'rate' }),
  s('line', { x1: W * low, x2: W * high, y1: 9, y2: 9, class: 'whisker' }),
  s('line', { x1: W * low, x2: W * low, y1: 3, y2: 15, class: 'whisker' }),
  s('line', { x1: W * high, x2: W * high, y1: 3, y2: 15, class: 'whisker' }));
}

// Outcomes by cause, one bar each: finished first, then the failures, most trials first.
function causeChart(play, onCause) {
  const rows = [{ label: 'finished', trials: play.finished, kind: 'finished' },
    ...[...play.failures].sort((a, b) => b.trials - a.trials).map((f) => ({ label: describeFailure(f), trials: f.trials, kind: 'failure', failure: f }))];
  const rowH = 20, labelW = 230, barW = 220, numW = 110;
  const W = labelW + barW + numW;
  const max = Math.max(1, ...rows.map((r) => r.trials));
  const svg = s('svg', { class: 'eval-causes', viewBox: `0 0 ${W} ${rows.length * rowH}`, width: W, height: rows.length * rowH,
    role: 'group', 'aria-label': 'Outcomes by cause' });
  rows.forEach((r, k) => {
    const y = k * rowH;
    const open = r.failure ? () => onCause(play, r.failure) : null;
    const g = s('g', {
      class: 'cause ' + r.kind, transform: `translate(0 ${y})`, dataset: { cause: r.label, ...(r.failure ? { trial: r.failure.exampleTrial } : {}) },
      ...(open ? { role: 'button', tabindex: 0, 'aria-label': `${r.label}: ${r.trials} trials; play trial ${r.failure.exampleTrial}`,
        onclick: open, onkeydown: (e) => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); open(); } } } : {}),
    },
    s('title', {}, r.failure ? `${r.label}: ${r.trials} trials. Click to play trial ${r.failure.exampleTrial} in the preview.` : `${r.label}: ${r.trials} trials`),
    s('rect', { x: 0, y: 0, width: W, height: rowH, class: 'hit' }),
    s('text', { x: labelW - 6, y: rowH / 2 + 4, 'text-anchor': 'end', class: 'label' }, r.label),
    s('rect', { x: labelW, y: 3, width: Math.max(1, (barW * r.trials) / max), height: rowH - 6, class: 'bar' }),
    s('text', { x: labelW + barW + 6, y: rowH / 2 + 4, class: 'num' }, `${r.trials}  ${pct(r.trials / Math.max(1, play.trials))}`));
    svg.append(g);
  });
  return svg;
}

// What came of the set piece (docs/eval.md): one result per trial, beside "correct".
const RESULTS = [['goal', 'goal'], ['shotOnTarget', 'shot on target'], ['kept', 'kept'], ['lost', 'lost']];
const SHOT_ENDS = ['goal', 'saved', 'blocked', 'wide', 'out', 'short', 'recovered'];

function resultChart(play, keptSeconds) {
  const rows = RESULTS.map(([key, label]) => ({ key, label: key === 'kept' ? `kept ${keptSeconds} s` : label, trials: play.result?.[key] ?? 0 }));
  const rowH = 20, labelW = 230, barW = 220, numW = 110;
  const W = labelW + barW + numW;
  const svg = s('svg', { class: 'eval-causes eval-result', viewBox: `0 0 ${W} ${rows.length * rowH}`, width: W, height: rows.length * rowH,
    role: 'group', 'aria-label': 'Result of the set piece' });
  rows.forEach((r, k) => {
    svg.append(s('g', { class: 'cause ' + r.key, transform: `translate(0 ${k * rowH})`, dataset: { result: r.key } },
      s('title', {}, `${r.label}: ${r.trials} trials`),
      s('text', { x: labelW - 6, y: rowH / 2 + 4, 'text-anchor': 'end', class: 'label' }, r.label),
      s('rect', { x: labelW, y: 3, width: Math.max(1, (barW * r.trials) / Math.max(1, play.trials)), height: rowH - 6, class: 'bar' }),
      s('text', { x: labelW + barW + 6, y: rowH / 2 + 4, class: 'num' }, `${r.trials}  ${pct(r.trials / Math.max(1, play.trials))}`)));
  });
  return svg;
}

function shotsLine(play) {
  const ends = SHOT_ENDS.map((end) => [end, play.shots?.[end] ?? 0]);
  const total = ends.reduce((sum, [, n]) => sum + n, 0);
  const detail = ends.filter(([, n]) => n > 0).map(([end, n]) => `${end} ${n}`).join(', ');
  return h('div', { class: 'muted eval-shots', 'aria-label': 'our shots' },
    `our shots: ${total} · ${play.shotsOnTarget ?? 0} on target · ${play.saves ?? 0} saves${detail ? ' (' + detail + ')' : ''}`);
}

// How many trials entered each step and took each of its transitions.
function funnel(play) {
  const list = h('ol', { class: 'eval-funnel', 'aria-label': 'Step funnel' });
  const bar = (n) => h('span', { class: 'fbar', style: `width:${(100 * n) / Math.max(1, play.trials)}%` });
  for (const r of play.funnel.reached) {
    const taken = play.funnel.transitions.filter((t) => t.step === r.step);
    list.append(h('li', { class: 'fstep', dataset: { step: r.step } },
      h('div', { class: 'frow' }, h('span', { class: 'fname' }, `step ${r.step}`), h('span', { class: 'ftrack' }, bar(r.trials)), h('span', { class: 'fnum mono' }, String(r.trials))),
      taken.map((t) => h('div', { class: 'frow ftrans ' + t.kind },
        h('span', { class: 'fname' }, t.kind === 'nextStep' ? `→ nextStep ${t.next}` : `→ ${t.kind}`),
        h('span', { class: 'ftrack' }, bar(t.trials)), h('span', { class: 'fnum mono' }, String(t.trials))))));
  }
  return list;
}

// The ball where trials failed, in square cells of `cellOfLength` of the field length.
function heatMap(play, profile) {
  const L = profile?.length || 105, W = profile?.width || 68;
  const cell = L * (play.failureCells?.cellOfLength || 1 / 21);
  const cells = play.failureCells?.cells || [];
  const max = Math.max(1, ...cells.map((c) => c[2]));
  const m = 2;
  const line = { class: 'line', 'vector-effect': 'non-scaling-stroke' };
  const svg = s('svg', { class: 'eval-heat', viewBox: `${-L / 2 - m} ${-W / 2 - m} ${L + 2 * m} ${W + 2 * m}`, role: 'img',
    'aria-label': `Where ${cells.reduce((n, c) => n + c[2], 0)} failed trials lost the play` },
  s('rect', { x: -L / 2, y: -W / 2, width: L, height: W, class: 'grass' }),
  s('rect', { x: -L / 2, y: -W / 2, width: L, height: W, ...line }),
  s('line', { x1: 0, y1: -W / 2, x2: 0, y2: W / 2, ...line }),
  profile ? s('circle', { cx: 0, cy: 0, r: profile.centerCircleRadius, ...line }) : null,
  profile ? [-1, 1].map((side) => s('rect', { x: side < 0 ? -L / 2 : L / 2 - profile.penaltyAreaLength, y: -profile.penaltyAreaWidth / 2,
    width: profile.penaltyAreaLength, height: profile.penaltyAreaWidth, ...line })) : null);
  for (const [col, row, n] of cells) {
    svg.append(s('rect', { x: -L / 2 + col * cell, y: -W / 2 + row * cell, width: cell, height: cell, class: 'heat',
      'fill-opacity': (0.25 + 0.75 * (n / max)).toFixed(3), dataset: { trials: n } },
    s('title', {}, `${n} failed trial${n === 1 ? '' : 's'} here`)));
  }
  return svg;
}

// The `setplay eval` command that repeats a run, as it can be pasted in the library
// folder: the file, the scenario the server used (its label, as the result names it), the
// trials and a seed when one was given. A text not saved under a name goes through stdin.
export function cliTwin({ fileName, scenario, trials, seed }) {
  const quote = (w) => (/^[\w.@%+=:,/-]+$/.test(w) ? w : `'${w.replaceAll("'", "'\\''")}'`);
  const words = ['setplay', 'eval', fileName ? quote(fileName) : '-'];
  if (scenario && scenario.endsWith('.scenario.json')) words.push('--scenario', quote(scenario));
  words.push('--trials', String(trials));
  if (seed !== null && seed !== undefined) words.push('--seed', String(seed));
  return words.join(' ') + (fileName ? '' : ' < TEXT');
}

export function createEvaluatePanel(container, store, api, { openTrial, notify = () => {} } = {}) {
  let source = null;
  let current = null;  // { id }
  let runId = 0;
  const cores = Math.max(1, Math.min(8, globalThis.navigator?.hardwareConcurrency || 2));

  const scenarioSelect = h('select', { 'aria-label': 'Evaluation scenario', title: 'The scenario the trials vary (its variations, docs/eval.md)' });
  const trialsInput = h('input', { type: 'number', min: 1, max: 100000, step: 100, value: 1000, class: 'trials', 'aria-label': 'Trials per setplay' });
  // Empty: the scenario's own seed. Trial i draws from seed + i, as `setplay eval --seed`.
  const seedInput = h('input', { type: 'number', min: 0, step: 1, placeholder: 'scenario\'s', class: 'seed', 'aria-label': 'Base seed',
    title: 'The base seed: trial i draws its variations from seed + i (empty: the scenario\'s seed)' });
  const jobsSelect = h('select', { 'aria-label': 'Threads', title: 'Threads on the server (the result does not depend on it)' },
    Array.from({ length: cores }, (_, k) => h('option', { value: k + 1, selected: k + 1 === Math.min(2, cores) }, `${k + 1} thread${k ? 's' : ''}`)));
  const runButton = h('button', { class: 'primary', 'aria-label': 'Run the evaluation', onclick: () => run() }, '▶ Evaluate');
  const cancelButton = h('button', { 'aria-label': 'Cancel the evaluation', disabled: true, onclick: () => cancel() }, 'Cancel');
  const bar = h('progress', { class: 'eval-progress', max: 1, value: 0, 'aria-label': 'Evaluation progress' });
  const progressText = h('span', { class: 'eval-progress-text mono muted', 'aria-live': 'polite' }, '');
  const results = h('div', { class: 'eval-results' }, h('span', { class: 'muted' }, 'Evaluate runs the setplay many times with the scenario\'s variations and shows how often it works and why it fails.'));
  container.append(
    h('div', { class: 'panel-toolbar eval-controls' }, scenarioSelect, h('label', { class: 'muted small' }, 'trials ', trialsInput),
      h('label', { class: 'muted small' }, 'seed ', seedInput), jobsSelect, runButton, cancelButton),
    h('div', { class: 'eval-progress-row' }, bar, progressText),
    results);

  function renderScenarios(st) {
    const entry = st.library.files.find((f) => f.name === st.file.name);
    const names = entry?.scenarios || [];
    const keep = names.includes(scenarioSelect.value) ? scenarioSelect.value : names.includes(st.file.name) ? st.file.name : names[0] || '';
    scenarioSelect.replaceChildren(h('option', { value: '' }, 'default scenario (no variations)'),
      ...names.map((n) => h('option', { value: n, selected: n === keep }, n + '.scenario.json')));
    scenarioSelect.value = keep;
  }
  renderScenarios(store.getState());
  store.subscribe((st, prev) => { if (st.library !== prev.library || st.file.name !== prev.file.name) renderScenarios(st); });
  // Another file: its results are not this one's.
  store.subscribe((st, prev) => {
    if (st.file.name === prev.file.name) return;
    if (current) cancel();
    results.replaceChildren();
    bar.value = 0;
    progressText.textContent = '';
  });

  function setRunning(running) {
    runButton.disabled = running;
    cancelButton.disabled = !running;
    container.classList.toggle('running', running);
  }

  function stopStream() {
    if (source) { source.close(); source = null; }
  }

  async function run() {
    const st = store.getState();
    stopStream();
    const id = ++runId;
    const trials = Math.round(Number(trialsInput.value));
    const request = { text: st.text, trials, jobs: Number(jobsSelect.value) };
    const seed = baseSeed();
    if (seed === undefined) {
      results.replaceChildren(h('span', { class: 'bad-text' }, 'The seed must be a whole number from 0 (or empty for the scenario\'s).'));
      return;
    }
    if (seed !== null) request.seed = seed;
    if (st.file.name) request.name = st.file.name + '.setplay';
    if (scenarioSelect.value) request.libraryScenario = scenarioSelect.value;
    else request.profile = st.profileName;
    const scenario = scenarioSelect.value;
    setRunning(true);
    bar.removeAttribute('value');  // indeterminate until the first progress
    progressText.textContent = 'starting…';
    let started;
    try {
      started = await api.startEval(request);
    } catch (e) {
      if (id !== runId) return;
      setRunning(false);
      bar.value = 0;
      progressText.textContent = '';
      results.replaceChildren(h('span', { class: 'bad-text' }, 'Evaluation failed: ' + e.message));
      return;
    }
    if (id !== runId) return;
    current = { id: started.id };
    source = api.evalEvents(started.events);
    const on = (kind, fn) => source.addEventListener(kind, (ev) => {
      if (id !== runId) return;
      let data = null;
      try { data = ev.data ? JSON.parse(ev.data) : null; } catch { return; }
      fn(data);
    });
    on('queued', (d) => { progressText.textContent = `waiting: ${d.position} evaluation${d.position === 1 ? '' : 's'} before this one`; });
    on('progress', (d) => {
      bar.max = Math.max(1, d.total);
      bar.value = d.done;
      const left = d.secondsLeft != null && d.done < d.total ? ` · ${Math.ceil(d.secondsLeft)} s left` : '';
      progressText.textContent = `${d.done} / ${d.total} trials · ${Math.round(d.trialsPerSecond)} trials/s${left}`;
    });
    // The twin runs the file on disk: a name only when it has one, a note when the page's
    // text is not what is saved.
    const twin = { file: st.file.name && !st.file.isNew ? st.file.name + '.setplay' : null, unsaved: isDirty(st) || !!st.file.isNew };
    on('result', (d) => { finish(); showResult(d, scenario, seed, twin); });
    on('cancelled', (d) => { finish(); progressText.textContent = `cancelled after ${d.done} of ${d.total} trials`; });
    on('error', (d) => {
      if (!d) { if (source?.readyState === 2) { finish(); progressText.textContent = 'the evaluation stream closed'; } return; }
      finish();
      results.replaceChildren(h('span', { class: 'bad-text' }, 'Evaluation failed: ' + d.error));
    });
  }

  // The seed field's number; null when empty, undefined when it is no whole number >= 0.
  function baseSeed() {
    const text = seedInput.value.trim();
    if (text === '') return null;
    const n = Number(text);
    return Number.isSafeInteger(n) && n >= 0 ? n : undefined;
  }

  function finish() {
    stopStream();
    current = null;
    setRunning(false);
  }

  async function cancel() {
    const was = current;
    runId++;
    finish();
    if (!was) return;
    try {
      const answer = await api.cancelEval(was.id);
      progressText.textContent = answer.state === 'cancelled' ? `cancelled after ${bar.value || 0} trials` : progressText.textContent;
    } catch (e) {
      notify('Cancel: ' + e.message, 'bad');
    }
  }

  function showResult(result, scenario, seed, twin = { file: null, unsaved: true }) {
    const st = store.getState();
    const twinFile = twin.file;
    const twinNote = twin.file && twin.unsaved ? ', once the text is saved' : '';
    const plays = result.plays.map((play) => {
      const profile = st.profiles?.profiles.get(play.field);
      const [low, high] = play.interval95;
      const cycles = play.cyclesToFinish.mean != null ? ` · ${play.cyclesToFinish.mean.toFixed(1)}/${play.cyclesToFinish.p90} cycles mean/p90` : '';
      return h('section', { class: 'eval-play', dataset: { setplay: play.setplay } },
        h('div', { class: 'eval-head' },
          h('b', {}, play.setplay), ' ',
          h('span', { class: 'eval-rate', 'aria-label': 'success rate' }, pct(play.successRate)), ' correct',
          h('span', { class: 'muted' }, ` (95 % interval ${pct(low)} – ${pct(high)}) · ${play.finished} of ${play.trials} finished · ${play.withGoal} with a goal${cycles}`)),
        intervalFigure(play),
        h('div', { class: 'sub' }, 'Result of the set piece', h('span', { class: 'muted' }, ' — what came of it, correct or not')),
        resultChart(play, result.possessionSeconds ?? 5),
        shotsLine(play),
        h('div', { class: 'eval-grid' },
          h('div', {}, h('div', { class: 'sub' }, 'Outcome by cause', play.failures.length ? h('span', { class: 'muted' }, ' — click a cause to watch a trial') : null),
            causeChart(play, (p, f) => openCause(p, f, scenario)),
            h('div', { class: 'sub' }, 'Step funnel'), funnel(play)),
          h('div', {}, h('div', { class: 'sub' }, 'Where trials failed'), heatMap(play, profile))));
    });
    results.replaceChildren(...plays, h('div', { class: 'muted small eval-seed' }, `scenario ${result.plays[0]?.scenario ?? ''}, seed ${result.plays[0]?.seed ?? ''}: trial i draws from seed + i; the CLI twin (in the library folder${twinNote}) is `,
      h('code', { class: 'cli-twin' }, cliTwin({ fileName: twinFile, scenario: result.plays[0]?.scenario, trials: result.trials, seed }))));
  }

  function openCause(play, failure, scenario) {
    const trial = { trial: failure.exampleTrial, seed: play.seed, setplay: play.setplay };
    if (scenario) trial.libraryScenario = scenario;
    progressText.textContent = `playing trial ${failure.exampleTrial}: ${describeFailure(failure)}`;
    openTrial?.(trial);
  }

  return { run, cancel, get running() { return !!current; } };
}
