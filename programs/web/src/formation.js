// The formation editor (docs/formations.md, CAMBADA's Fig. 3): the field with every
// positioning's home, region and attraction handle, the ball, and each positioning's
// target for that ball; the priority order beside it. Drags send commands (strategy.js);
// what is drawn comes from the server's answer (POST /api/strategy/targets), so this
// module is view code only: it neither writes the file's JSON nor computes a target.
import { s, h, fmt, frameScheduler } from './dom.js';
import { drawPitch as drawPitchOf, fieldPoint } from './pitch.js';
import {
  isStrategyOpen, setHome, setAttraction, setRegionCorner, movePriority, createTargetsFetcher, handleValue,
} from './strategy.js';
import { setFormationView } from './store.js';

const CORNERS = [['min', 'min'], ['max', 'min'], ['max', 'max'], ['min', 'max']];

// Runs `fn` with the latest arguments, one call at a time.
function coalesce(fn) {
  let running = false, pending = null;
  const run = (...args) => {
    if (running) { pending = args; return; }
    running = true;
    Promise.resolve().then(() => fn(...args)).catch((e) => console.error(e)).finally(() => {
      running = false;
      if (pending) { const next = pending; pending = null; run(...next); }
    });
  };
  return run;
}

export function createFormationEditor(container, store, ctx, { notify = () => {} } = {}) {
  const formationSelect = h('select', { 'aria-label': 'Formation', onchange: (e) => setView({ formation: e.target.value }) });
  const robotsInput = h('input', {
    type: 'number', min: 0, max: 10, step: 1, class: 'robots', 'aria-label': 'Robots on the field',
    title: 'How many field robots the coach assigns (fewer than positionings: the lowest priorities stay empty)',
    onchange: (e) => setView({ robots: e.target.value === '' ? null : Number(e.target.value) }),
  });
  const ballLabel = h('span', { class: 'coords', 'aria-live': 'off' }, '');
  const status = h('div', { class: 'formation-status muted small', role: 'status' }, '');
  const svg = s('svg', { class: 'formation-field', role: 'application', tabindex: 0, 'aria-label': 'Formation: drag homes, region corners, attraction handles and the ball' });
  const layers = {};
  for (const name of ['pitch', 'regions', 'links', 'targets', 'homes', 'handles', 'ball']) layers[name] = s('g', { class: 'layer-' + name });
  svg.append(...Object.values(layers));
  const priorityList = h('ol', { class: 'priority-list', 'aria-label': 'Priority, most important first' });
  container.append(
    h('div', { class: 'field-toolbar' },
      h('label', { class: 'small' }, 'Formation ', formationSelect),
      h('label', { class: 'small' }, 'Robots ', robotsInput),
      h('span', { class: 'muted small' }, 'Drag the ball to see every target move; drag a home, a region corner or the ◆ attraction handle.'),
      ballLabel),
    h('div', { class: 'formation-body' }, svg,
      h('div', { class: 'priority-panel' }, h('h3', {}, 'Priority'), priorityList)),
    status);

  const state = () => store.getState();
  const setView = (fields) => store.dispatch({ effects: setFormationView.of(fields) });
  const fetchTargets = coalesce(createTargetsFetcher(ctx));
  let drag = null;
  let dragCounter = 0;
  let pitchFor = null;
  let unit = 1;

  const profileOf = (st) => st.profiles?.profiles.get(st.formationView.view?.profile) || st.profiles?.profiles.get(st.profileName) || null;

  const toField = (evt) => fieldPoint(svg, evt);

  function drawPitch(profile) {
    unit = drawPitchOf(svg, layers.pitch, profile);
    pitchFor = profile.name;
  }

  // Where each thing is drawn: the server's answer, with the handle being dragged at the
  // pointer until the answer for its new value arrives.
  function positioningsDrawn(view) {
    const list = view.positionings.map((p) => ({ home: [...p.home], min: [...p.region.min], max: [...p.region.max], attraction: [...p.attraction] }));
    if (drag?.shown && list[drag.positioning]) {
      const p = list[drag.positioning];
      const [x, y] = drag.shown;
      if (drag.kind === 'home') p.home = [x, y];
      if (drag.kind === 'attraction') p.attraction = [x, y];
      if (drag.kind === 'corner') { p[drag.corner[0]][0] = x; p[drag.corner[1]][1] = y; }
    }
    return list;
  }

  // The attraction handle stands where the target would go (unclipped) with the ball at
  // the corner (+L/2, +W/2): home + attraction * (L/2, W/2).
  const attractionHandle = (p, L, W) => [p.home[0] + p.attraction[0] * L / 2, p.home[1] + p.attraction[1] * W / 2];

  function render() {
    const st = state();
    if (!isStrategyOpen(st)) return;
    const fv = st.formationView;
    const view = fv.view;
    status.textContent = fv.error ? 'Cannot draw the formation: ' + fv.error : view ? `${view.formation}: ${view.positionings.length} positionings` : 'Reading the formation…';
    status.classList.toggle('bad', !!fv.error);
    const profile = profileOf(st);
    if (!profile || !view) return;
    if (pitchFor !== profile.name) drawPitch(profile);
    const L = profile.length, W = profile.width;
    formationSelect.replaceChildren(...view.formations.map((n) => h('option', { value: n, selected: n === view.formation }, n)));
    if (document.activeElement !== robotsInput) robotsInput.value = fv.robots ?? view.positionings.length;
    robotsInput.max = String(view.positionings.length);
    const list = positioningsDrawn(view);
    const covered = new Map(view.robots.filter((r) => r.positioning >= 0).map((r) => [r.positioning, r]));
    for (const g of ['regions', 'links', 'targets', 'homes', 'handles', 'ball']) layers[g].replaceChildren();
    list.forEach((p, i) => {
      const name = view.positionings[i].name;
      const sel = i === fv.selected;
      const data = { positioning: String(i), name };
      layers.regions.append(s('rect', {
        x: p.min[0], y: p.min[1], width: Math.max(0, p.max[0] - p.min[0]), height: Math.max(0, p.max[1] - p.min[1]),
        class: 'positioning-region' + (sel ? ' selected' : ''), 'vector-effect': 'non-scaling-stroke', dataset: data,
      }));
      const t = view.targets[i];
      layers.links.append(s('line', { x1: p.home[0], y1: p.home[1], x2: t.x, y2: t.y, class: 'target-link', 'vector-effect': 'non-scaling-stroke' }));
      const r = 0.45 * unit * 105 / 40;
      layers.targets.append(s('g', { class: 'target' + (covered.has(i) ? ' covered' : ' uncovered'), dataset: { ...data, x: String(t.x), y: String(t.y) } },
        s('title', {}, `${name}: target (${fmt(t.x)}, ${fmt(t.y)})${covered.has(i) ? ', robot ' + covered.get(i).number : ', no robot'}`),
        s('line', { x1: t.x - r, y1: t.y - r, x2: t.x + r, y2: t.y + r, 'vector-effect': 'non-scaling-stroke' }),
        s('line', { x1: t.x - r, y1: t.y + r, x2: t.x + r, y2: t.y - r, 'vector-effect': 'non-scaling-stroke' })));
      layers.homes.append(s('g', { class: 'home' + (sel ? ' selected' : ''), dataset: { ...data, drag: 'home' } },
        s('title', {}, `${name}: home (${fmt(p.home[0])}, ${fmt(p.home[1])})`),
        s('circle', { cx: p.home[0], cy: p.home[1], r: 0.5 * unit * 105 / 40, class: 'body', tabindex: 0, role: 'button', 'aria-label': `home of ${name}` }),
        s('text', { x: p.home[0], y: p.home[1] - 0.8 * unit * 105 / 40, 'font-size': 0.6 * unit * 105 / 40, 'text-anchor': 'middle' }, name)));
      if (!sel) return;
      CORNERS.forEach((corner) => {
        layers.handles.append(s('circle', {
          cx: p[corner[0]][0], cy: p[corner[1]][1], r: 0.3 * unit * 105 / 40, class: 'handle corner', role: 'button',
          'aria-label': `region corner ${corner.join(' ')} of ${name}`, dataset: { ...data, drag: 'corner', corner: corner.join(',') },
        }));
      });
      const [ax, ay] = attractionHandle(p, L, W);
      const d = 0.35 * unit * 105 / 40;
      layers.handles.append(s('line', { x1: p.home[0], y1: p.home[1], x2: ax, y2: ay, class: 'attraction-line', 'vector-effect': 'non-scaling-stroke' }),
        s('polygon', {
          points: `${ax},${ay - d} ${ax + d},${ay} ${ax},${ay + d} ${ax - d},${ay}`, class: 'handle attraction', role: 'button',
          'aria-label': `attraction of ${name}: ${fmt(p.attraction[0])}, ${fmt(p.attraction[1])}`, dataset: { ...data, drag: 'attraction' },
        }));
    });
    const ball = drag?.kind === 'ball' && drag.shown ? { x: drag.shown[0], y: drag.shown[1] } : fv.ball;
    layers.ball.append(s('circle', { cx: ball.x, cy: ball.y, r: 0.35 * unit * 105 / 40, class: 'ball', role: 'button', tabindex: 0, 'aria-label': 'ball', dataset: { drag: 'ball' } }));
    ballLabel.textContent = `ball (${fmt(fv.ball.x)}, ${fmt(fv.ball.y)})`;

    priorityList.replaceChildren(...view.priority.map((name, k) => {
      const index = view.positionings.findIndex((p) => p.name === name);
      const robot = covered.get(index);
      return h('li', { class: (index === fv.selected ? 'selected ' : '') + (robot ? 'covered' : 'uncovered'), dataset: { name } },
        h('button', { class: 'ghost small name', onclick: () => setView({ selected: index }) }, name),
        h('span', { class: 'muted small' }, robot ? `robot ${robot.number}` : 'no robot'),
        h('button', { class: 'icon up', 'aria-label': `raise ${name}`, disabled: k === 0, onclick: () => reorder(k, k - 1) }, '▲'),
        h('button', { class: 'icon down', 'aria-label': `lower ${name}`, disabled: k === view.priority.length - 1, onclick: () => reorder(k, k + 1) }, '▼'));
    }));
  }

  function reorder(from, to) {
    const view = state().formationView.view;
    movePriority(ctx, view.formation, from, to).catch((e) => notify('Edit failed: ' + e.message, 'bad'));
  }

  // A drag sends the new value of what it holds (strategy.js: on the grid, and a value
  // the file accepts).
  function valueAt(pt) {
    const st = state();
    return handleValue(drag, pt, st.formationView.view.positionings[drag.positioning], profileOf(st));
  }

  function send(value) {
    const st = state();
    const formation = st.formationView.view.formation;
    const opts = { group: drag.group };
    const failed = (e) => { setView({ error: null }); notify('Edit failed: ' + e.message, 'bad'); };
    if (drag.kind === 'ball') { setView({ ball: { x: value[0], y: value[1] } }); return; }
    if (drag.kind === 'home') setHome(ctx, formation, drag.positioning, value[0], value[1], opts).catch(failed);
    if (drag.kind === 'attraction') setAttraction(ctx, formation, drag.positioning, value[0], value[1], opts).catch(failed);
    if (drag.kind === 'corner') setRegionCorner(ctx, formation, drag.positioning, drag.corner, value[0], value[1], opts).catch(failed);
  }

  svg.addEventListener('pointerdown', (e) => {
    const target = e.target.closest('[data-drag]');
    if (!target || !state().formationView.view) return;
    e.preventDefault();
    const kind = target.dataset.drag;
    const positioning = Number(target.dataset.positioning ?? target.closest('[data-positioning]')?.dataset.positioning ?? -1);
    drag = { kind, positioning, corner: target.dataset.corner?.split(','), group: 'formation-drag-' + (++dragCounter), shown: null, moved: false };
    if (kind !== 'ball' && positioning !== state().formationView.selected) setView({ selected: positioning });
    svg.setPointerCapture(e.pointerId);
  });
  svg.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const value = valueAt(toField(e));
    drag.moved = true;
    drag.shown = value;
    send(value);
    scheduleRender();
  });
  const end = () => {
    if (!drag) return;
    drag = null;
    scheduleRender();
  };
  svg.addEventListener('pointerup', end);
  svg.addEventListener('pointercancel', end);

  const scheduleRender = frameScheduler(render);
  store.subscribe((st, prev) => {
    const open = isStrategyOpen(st);
    document.body.classList.toggle('strategy-open', open);
    if (!open) return;
    const fv = st.formationView, pv = prev.formationView;
    const opened = !isStrategyOpen(prev) || st.file.name !== prev.file.name;
    if (opened) { pitchFor = null; store.dispatch({ effects: setFormationView.of({ view: null, error: null, selected: 0, formation: null, robots: null }) }); return; }
    if (st.text !== fv.forText || fv.ball !== pv.ball || fv.formation !== pv.formation || fv.robots !== pv.robots) {
      if (st.text !== fv.forText || fv.ball !== fv.forBall || fv.robots !== pv.robots || (fv.formation !== pv.formation && fv.formation !== fv.view?.formation)) fetchTargets();
    }
    if (fv !== pv || st.profiles !== prev.profiles) scheduleRender();
  });
  return { render, fetchTargets };
}
