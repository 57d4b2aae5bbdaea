// The field view: an SVG of the profile's pitch in its own metres. Convention (rcss):
// x grows towards the opponent goal (to the right), y grows downward on screen, so the
// SVG user space is the field's coordinate space with no flip. It draws the selected
// step's positions, the regions that step uses, arrows for the actions of the selected
// transition, and lets the user drag players, region handles and the scenario's ball.
import { s, h, fmt, frameScheduler } from './dom.js';
import {
  getAt, playerLabel, samePlayer, roundTo, samePath, isPrefix, kindOfNode,
} from './model.js';
import { regionAt } from './geometry.js';
import { drawPitch as drawPitchOf, fieldPoint, screenToField } from './pitch.js';
import {
  moveParticipant, showPredictedMove, confirmMove, moveRegionHandle, participantsOf, moveBall, addOpponent, moveOpponent,
  removeOpponent, resetScenario, reportEditError, trackEdit, nudgeParticipant,
} from './commands.js';
import { freeSpot, createPicker } from './placement.js';
import { createArrowTool } from './arrow_tool.js';
import { setSelection, setHighlight, setUi } from './store.js';

// Runs `fn` one call at a time; a call made while one runs replaces any call waiting.
// From the first call until the last one ends, the burst counts as an edit pending in
// `ctx` (commands.js, trackEdit), so that an undo waits for the drag's last move.
function coalesce(ctx, fn) {
  let running = false, pending = null, idle = null;
  const run = (args) => {
    if (running) { pending = args; return; }
    running = true;
    if (!idle) {
      let resolve;
      idle = new Promise((r) => { resolve = r; });
      idle.resolve = resolve;
      trackEdit(ctx, idle);
    }
    Promise.resolve().then(() => fn(args)).catch((e) => console.error(e)).finally(() => {
      running = false;
      if (pending) { const next = pending; pending = null; run(next); return; }
      const done = idle;
      idle = null;
      done.resolve();
    });
  };
  return run;
}

function arcPath(a) {
  const rad = (d) => (d * Math.PI) / 180;
  const p = (r, d) => `${a.cx + r * Math.cos(rad(d))} ${a.cy + r * Math.sin(rad(d))}`;
  const large = a.span > 180 ? 1 : 0;
  if (a.span >= 359.99) {
    return `M ${p(a.r1, 0)} A ${a.r1} ${a.r1} 0 1 1 ${p(a.r1, 180)} A ${a.r1} ${a.r1} 0 1 1 ${p(a.r1, 0)} Z`
      + (a.r0 > 0 ? ` M ${p(a.r0, 0)} A ${a.r0} ${a.r0} 0 1 0 ${p(a.r0, 180)} A ${a.r0} ${a.r0} 0 1 0 ${p(a.r0, 0)} Z` : '');
  }
  const a0 = a.a0, a1 = a.a0 + a.span;
  return `M ${p(a.r1, a0)} A ${a.r1} ${a.r1} 0 ${large} 1 ${p(a.r1, a1)} L ${p(a.r0, a1)}`
    + (a.r0 > 0 ? ` A ${a.r0} ${a.r0} 0 ${large} 0 ${p(a.r0, a0)}` : '') + ' Z';
}

// Every region node inside a value, with its path (named and drawn ones alike).
function regionsIn(value, path, out) {
  if (Array.isArray(value)) { value.forEach((v, i) => regionsIn(v, [...path, i], out)); return out; }
  if (!value || typeof value !== 'object') return out;
  if (typeof value.region === 'string') {
    if (value.region !== 'point') out.push({ path, node: value });
    return out;
  }
  for (const key of Object.keys(value)) if (key !== 'span') regionsIn(value[key], [...path, key], out);
  return out;
}

const ARROW_STYLE = { pass: 'arrow-pass', run: 'arrow-run', dribble: 'arrow-dribble', shoot: 'arrow-shoot' };

export function createFieldView(container, store, ctx, { getPreviewFrame } = {}) {
  const coords = h('span', { class: 'coords', 'aria-live': 'off' }, '');
  const regionsToggle = h('input', { type: 'checkbox', id: 'toggle-regions', onchange: (e) => store.dispatch({ effects: setUi.of({ showRegions: e.target.checked }) }) });
  const caption = h('span', { class: 'muted convention' }, '');
  const toolbar = h('div', { class: 'field-toolbar' },
    h('label', { class: 'toggle' }, regionsToggle, ' Named regions'), caption,
    h('button', { class: 'small ghost', title: 'Add an opponent to the preview scenario (drag it into place)', onclick: () => {
      const st = state();
      const spot = freeSpotOnField(st, { x: 0.3 * (profileOf(st)?.length || 105), y: 0 });
      addOpponent(ctx, spot.x, spot.y).catch((e) => reportEditError(ctx, e));
    } }, '+ Opponent'),
    h('button', { class: 'small ghost', title: 'Forget the scenario ball and opponents (undo brings them back)', onclick: () => {
      resetScenario(ctx).catch((e) => reportEditError(ctx, e));
    } }, 'Reset scenario'),
    coords);
  const svg = s('svg', { class: 'field', role: 'application', tabindex: 0, 'aria-label': 'Field: drag players, regions and the ball; arrow keys nudge the selection' });
  const defs = s('defs', {},
    ...Object.entries({ pass: '#7cc4ff', run: '#e6edf3', dribble: '#f0b76a', shoot: '#ff7b72' }).map(([k, color]) =>
      s('marker', { id: 'head-' + k, viewBox: '0 0 10 10', refX: 8, refY: 5, markerWidth: 5, markerHeight: 5, orient: 'auto-start-reverse' },
        s('path', { d: 'M 0 0 L 10 5 L 0 10 z', fill: color }))));
  const layers = {};
  for (const name of ['pitch', 'named', 'live', 'regions', 'arrows', 'players', 'scenario', 'ball', 'handles']) layers[name] = s('g', { class: 'layer-' + name });
  svg.append(defs, ...Object.values(layers));
  container.append(toolbar, svg);

  let profileDrawn = null;
  let drag = null;
  let dragCounter = 0;
  let unit = 1;

  const state = () => store.getState();
  const profileOf = (st) => st.profiles?.profiles.get(st.profileName) || null;

  // Where the ball is drawn: the scenario's, or (until the user places it) where the
  // engine's default scenario puts it, at the lead player of the first step, drawn a
  // little towards the centre so that it does not cover that player.
  function ballPosition(st) {
    if (st.scenario.ball) return { at: st.scenario.ball, placed: true };
    const lead = participantsOf(st, 0).find((p) => p.isLead && p.pos)?.pos;
    if (!lead) return null;
    const d = Math.hypot(lead.x, lead.y);
    // On the centre spot itself (a kick-off), towards our own goal.
    const [ux, uy] = d > 1e-6 ? [lead.x / d, lead.y / d] : [1, 0];
    return { at: { x: lead.x - ux * 2.6 * unit, y: lead.y - uy * 2.6 * unit }, placed: false };
  }

  // A spot for something new near `preferred`, off the step's players, the ball and the
  // opponents: two player diameters from each.
  function freeSpotOnField(st, preferred) {
    const profile = profileOf(st);
    const L = profile?.length || 105, W = profile?.width || 68;
    const occupied = participantsOf(st, st.selection.step).filter((p) => p.pos).map((p) => p.pos);
    const ball = ballPosition(st);
    if (ball) occupied.push(ball.at);
    occupied.push(...(st.scenario.opponents || []));
    return freeSpot(preferred, occupied, { gap: 4 * 1.6 * unit, halfLength: L / 2, halfWidth: W / 2 });
  }

  // During a drag the field's screen transform is read once, and again only after a
  // scroll (the text pane brings an edit into sight, which may scroll the page) or a
  // resize, so that no pointer move waits for the page's layout.
  const toField = (evt) => {
    if (!drag) return fieldPoint(svg, evt);
    if (!drag.screen) drag.screen = svg.getScreenCTM()?.inverse() || null;
    return drag.screen ? screenToField(drag.screen, evt) : { x: 0, y: 0 };
  };
  const moved = () => { if (drag) drag.screen = null; };
  window.addEventListener('scroll', moved, true);
  window.addEventListener('resize', moved);
  if (typeof ResizeObserver === 'function') new ResizeObserver(moved).observe(svg);

  function drawPitch(profile) {
    const L = profile.length, W = profile.width;
    unit = drawPitchOf(svg, layers.pitch, profile, { bench: 4 });
    const g = layers.pitch;
    g.append(s('text', { x: -L / 2 + unit, y: W / 2 + 3.5 * unit, class: 'pitch-label', 'font-size': 2.2 * unit }, 'our goal ←'));
    g.append(s('text', { x: L / 2 - unit, y: W / 2 + 3.5 * unit, class: 'pitch-label', 'text-anchor': 'end', 'font-size': 2.2 * unit }, '→ opponent goal (+x)'));
    caption.textContent = `${profile.name}: ${profile.length}×${profile.width} m · x → opponent goal, y ↓ on screen`;
  }

  function drawNamed(st, profile) {
    layers.named.replaceChildren();
    if (!st.ui.showRegions) return;
    for (const r of profile.namedRegions || []) {
      if (r.outside) continue;
      const pts = r.polygon.map(([x, y]) => `${x},${y}`).join(' ');
      const c = r.polygon.reduce((a, [x, y]) => ({ x: a.x + x / r.polygon.length, y: a.y + y / r.polygon.length }), { x: 0, y: 0 });
      layers.named.append(s('g', { class: 'named-region' },
        s('title', {}, r.name),
        s('polygon', { points: pts, 'vector-effect': 'non-scaling-stroke' }),
        s('text', { x: c.x, y: c.y, 'font-size': 1.25 * unit, 'text-anchor': 'middle' }, r.name)));
    }
  }

  function diagnosticInside(st, span) {
    if (!span) return null;
    return st.diagnostics.find((d) => d.span && d.severity === 'error' && d.span[0] >= span[0] && d.span[1] <= span[1] && !(span[0] === 0 && span[1] === 0)) || null;
  }

  function shapeElement(shape, attrs) {
    if (shape.shape === 'polygon') return s('polygon', { points: shape.points.map((p) => `${p.x},${p.y}`).join(' '), ...attrs });
    if (shape.shape === 'arc') return s('path', { d: arcPath(shape), ...attrs });
    return null;
  }

  function handle(x, y, name, path, label) {
    return s('circle', {
      cx: x, cy: y, r: 0.9 * unit, class: 'handle', tabindex: 0, role: 'button', 'aria-label': label,
      dataset: { drag: 'handle', handle: name, path: JSON.stringify(path) },
    });
  }

  function drawRegions(st, setplay, step, stepIndex) {
    layers.regions.replaceChildren();
    layers.handles.replaceChildren();
    if (!step) return;
    const base = ['setplays', st.selection.setplay, 'steps', stepIndex];
    const found = regionsIn(step, base, []);
    // A selected participant standing in a region shows that region's handles.
    const item = st.selection.item;
    const selected = item?.type === 'region' ? item.path
      : item?.type === 'participant' ? [...base, 'participants', item.index, 'at'] : null;
    const transitionPath = st.selection.transition != null ? [...base, 'transitions', st.selection.transition] : null;
    for (const { path, node } of found) {
      const inTransition = isPrefix([...base, 'transitions'], path);
      if (inTransition && transitionPath && !isPrefix(transitionPath, path)) continue;
      const shape = regionAt(st, path);
      const isSel = samePath(path, selected);
      const invalid = diagnosticInside(st, node.span);
      const cls = `region ${node.region === 'named' ? 'region-named' : ''} ${isSel ? 'selected' : ''} ${invalid ? 'invalid' : ''} ${samePath(st.highlight?.path, path) ? 'highlight' : ''}`;
      const el = shapeElement(shape, { class: cls, 'vector-effect': 'non-scaling-stroke', tabindex: 0, role: 'button',
        'aria-label': `region ${node.region}${node.name ? ' ' + node.name : ''}`,
        dataset: { drag: 'region', path: JSON.stringify(path) } });
      if (!el) continue;
      layers.regions.append(s('g', {}, s('title', {}, invalid ? invalid.message : `${node.region} region${node.name ? ' ' + node.name : ''}`), el));
      if (isSel) {
        if (node.region === 'rec' || node.region === 'triang') {
          node.points.forEach((p, i) => {
            const xy = shape.corners?.[i] || null;
            if (xy) layers.handles.append(handle(xy.x, xy.y, 'p' + i, path, `${node.region} point ${i + 1}`));
          });
        } else if (node.region === 'arc' && shape.shape === 'arc') {
          const rad = (d) => (d * Math.PI) / 180;
          const at = (r, d) => [shape.cx + r * Math.cos(rad(d)), shape.cy + r * Math.sin(rad(d))];
          const mid = shape.a0 + shape.span / 2;
          layers.handles.append(handle(shape.cx, shape.cy, 'center', path, 'arc centre'));
          layers.handles.append(handle(...at(shape.r1, mid), 'r1', path, 'arc outer radius'));
          if (shape.r0 > 0) layers.handles.append(handle(...at(shape.r0, mid), 'r0', path, 'arc inner radius'));
          layers.handles.append(handle(...at(shape.r1 + 2 * unit, shape.a0), 'a0', path, 'arc begin angle'));
          layers.handles.append(handle(...at(shape.r1 + 2 * unit, shape.a0 + shape.span), 'a1', path, 'arc end angle'));
        }
      }
    }
  }

  function arrowsFor(st, setplay, step, stepIndex, positions) {
    layers.arrows.replaceChildren();
    if (!step) return;
    const transitionIndices = st.selection.transition != null
      ? [st.selection.transition].filter((i) => step.transitions[i]) : step.transitions.map((_, i) => i);
    const base = ['setplays', st.selection.setplay, 'steps', stepIndex, 'transitions'];
    const posOf = (p) => {
      const found = positions.find((q) => samePlayer(q.player, p));
      return found ? found.pos : null;
    };
    const L = profileOf(st)?.length || 105;
    const arrow = (from, to, type, label) => {
      if (!from || !to) return;
      const d = Math.hypot(to.x - from.x, to.y - from.y);
      if (d < 0.5) return;
      const shrink = Math.min(1.6 * unit, d / 3);
      const ex = to.x - ((to.x - from.x) / d) * shrink, ey = to.y - ((to.y - from.y) / d) * shrink;
      const sx = from.x + ((to.x - from.x) / d) * 1.3 * unit, sy = from.y + ((to.y - from.y) / d) * 1.3 * unit;
      let dpath = `M ${sx} ${sy} L ${ex} ${ey}`;
      if (type === 'dribble') {
        const n = Math.max(2, Math.round(d / (3 * unit)));
        const nx = -(ey - sy) / d, ny = (ex - sx) / d;
        dpath = `M ${sx} ${sy}`;
        for (let i = 1; i <= n; i++) {
          const t = i / n, w = (i % 2 ? 1 : -1) * 0.8 * unit;
          const mx = sx + (ex - sx) * (t - 0.5 / n) + nx * w, my = sy + (ey - sy) * (t - 0.5 / n) + ny * w;
          dpath += ` Q ${mx} ${my} ${sx + (ex - sx) * t} ${sy + (ey - sy) * t}`;
        }
      }
      layers.arrows.append(s('path', { d: dpath, class: 'arrow ' + ARROW_STYLE[type], 'marker-end': `url(#head-${type})`, 'vector-effect': 'non-scaling-stroke' },
        s('title', {}, label)));
    };
    // Drawn as core's arrow table says (GET /api/profiles, actions[].arrow), as the
    // playbook figures and the terminal draw them: a run or a dribble moves the player.
    const arrows = new Map((st.profiles?.actions || []).map((a) => [a.name, a.arrow]));
    const STYLE_TYPE = { pass: 'pass', run: 'run', dribble: 'dribble', shot: 'shoot' };
    const VERB = { pass: 'passes', run: 'runs', dribble: 'dribbles', shot: 'shoots' };
    for (const ti of transitionIndices) {
      const directives = step.transitions[ti].directives || [];
      // Where the transition's pass sends the ball: intercept and receiveBall run there.
      let ballTarget = null;
      const findBall = (action, path) => {
        if (ballTarget) return;
        if (['bto', 'clear', 'dribble'].includes(action.action)) {
          ballTarget = action.players?.length ? posOf(action.players[0]) : action.region ? regionAt(st, [...path, 'region']).center : null;
        }
        (action.actions || []).forEach((inner, k) => findBall(inner, [...path, 'actions', k]));
      };
      directives.forEach((dir, di) => { if (dir.kind === 'do') dir.actions.forEach((a, ai) => findBall(a, [...base, ti, 'directives', di, 'actions', ai])); });
      const ball = ballTarget || ballPosition(st)?.at || null;
      directives.forEach((dir, di) => {
        if (dir.kind !== 'do') return;
        for (const actor of dir.players) {
          let from = posOf(actor);
          const who = playerLabel(actor);
          const visit = (action, path) => {
            (action.actions || []).forEach((inner, k) => visit(inner, [...path, 'actions', k]));
            const drawn = arrows.get(action.action);
            if (!drawn || drawn.style === 'none') return;
            const targets = drawn.to === 'goal' ? [{ x: L / 2, y: 0 }]
              : drawn.to === 'ball' ? [ball]
              : drawn.to === 'target' ? [...(action.players || []).map(posOf), action.region ? regionAt(st, [...path, 'region']).center : null]
              : [];
            for (const to of targets.filter(Boolean)) {
              arrow(from, to, STYLE_TYPE[drawn.style], `${who} ${VERB[drawn.style]}`);
              if (drawn.style === 'run' || drawn.style === 'dribble') from = to;
            }
          };
          dir.actions.forEach((action, ai) => visit(action, [...base, ti, 'directives', di, 'actions', ai]));
        }
      });
    }
  }

  function actionTags(step, st) {
    const tags = new Map();
    if (!step) return tags;
    const transitions = st.selection.transition != null ? [step.transitions[st.selection.transition]].filter(Boolean) : step.transitions;
    for (const t of transitions) for (const d of t.directives || []) for (const p of d.players) {
      const key = playerLabel(p);
      const names = d.actions.map((a) => (d.kind === 'dont' ? 'not ' : '') + a.action);
      tags.set(key, [...(tags.get(key) || []), ...names]);
    }
    return tags;
  }

  // Players are rebuilt only when something other than their positions changed; during
  // a drag the same elements just move (less DOM churn, less layout work per frame).
  let playersSignature = '';
  function drawPlayers(st, setplay, step, stepIndex) {
    const parts = participantsOf(st, stepIndex);
    const profile = profileOf(st);
    const L = profile?.length || 105, W = profile?.width || 68;
    let bench = 0;
    const tags = actionTags(step, st);
    const selected = st.selection.item?.type === 'participant' ? st.selection.item.index : null;
    // A diagnostic on a player reference (a lead player, a pass target) marks that player.
    const hlNode = st.highlight?.path ? getAt(st.model, st.highlight.path) : null;
    const hlLabel = kindOfNode(hlNode) === 'player' ? playerLabel(hlNode) : null;
    const items = parts.map((p) => {
      let pos = p.pos;
      const onBench = !pos;
      if (onBench) pos = { x: -L / 2 + 4 * unit + bench++ * 7 * unit, y: W / 2 + 4.2 * unit };
      const path = ['setplays', st.selection.setplay, 'steps', stepIndex, 'participants', p.index];
      const invalid = diagnosticInside(st, getAt(st.model, path)?.span);
      const label = playerLabel(p.player);
      const highlighted = (st.highlight?.path && isPrefix(path, st.highlight.path)) || (hlLabel !== null && hlLabel === label);
      const cls = `player ${p.player.team === 'opp' ? 'opp' : 'our'} ${p.isLead ? 'lead' : ''} ${selected === p.index ? 'selected' : ''} ${invalid ? 'invalid' : ''} ${onBench ? 'bench' : ''} ${highlighted ? 'highlight' : ''}`;
      const where = onBench ? 'not placed (drag onto the field)' : `at ${fmt(pos.x)}, ${fmt(pos.y)}`;
      return {
        p, pos, label, cls, invalid, tagText: tags.has(label) ? tags.get(label).join(' · ') : '',
        aria: `${label}${p.isLead ? ' (lead player)' : ''} ${where}`,
        title: invalid ? `${label}: ${invalid.message}` : `${label} ${where}${p.isLead ? ' · lead player' : ''}`,
      };
    });
    const signature = unit + '#' + items.map((i) => [i.p.index, i.cls, i.label, i.tagText, i.invalid ? i.invalid.message : ''].join('~')).join('|');
    const r = 1.6 * unit;
    const places = labelPlaces(items, r, 2.1 * unit);
    const placeLabel = (text, at) => { text.setAttribute('x', at.x); text.setAttribute('y', at.y); text.setAttribute('text-anchor', at.anchor); };
    if (signature === playersSignature && layers.players.children.length === items.length) {
      items.forEach((i, k) => {
        const g = layers.players.children[k];
        g.setAttribute('transform', `translate(${i.pos.x} ${i.pos.y})`);
        g.setAttribute('aria-label', i.aria);
        g.firstChild.textContent = i.title;
        const name = g.querySelector('text.name');
        if (name) placeLabel(name, places[k]);
      });
      return parts;
    }
    playersSignature = signature;
    layers.players.replaceChildren();
    for (const [k, i] of items.entries()) {
      const g = s('g', {
        class: i.cls, transform: `translate(${i.pos.x} ${i.pos.y})`, tabindex: 0, role: 'button',
        'aria-label': i.aria, dataset: { drag: 'participant', index: i.p.index, role: i.label },
      },
      s('title', {}, i.title),
      i.p.isLead ? s('circle', { r: r * 1.45, class: 'lead-ring', 'vector-effect': 'non-scaling-stroke' }) : null,
      s('circle', { r, class: 'body', 'vector-effect': 'non-scaling-stroke' }),
      s('text', { x: places[k].x, y: places[k].y, 'font-size': 2.1 * unit, 'text-anchor': places[k].anchor, class: 'name', 'stroke-width': 0.3 * unit }, i.label),
      i.tagText ? s('text', { y: -r * 1.65, 'font-size': 1.6 * unit, 'text-anchor': 'middle', class: 'tag', 'stroke-width': 0.25 * unit }, i.tagText) : null);
      layers.players.append(g);
    }
    return parts;
  }

  // Where each player's name goes, relative to the player: below it unless that box
  // overlaps a name already placed or another player, then right, left, above (issue 26:
  // labels of players close together overlapped). Boxes are estimated from the font size.
  function labelPlaces(items, r, size) {
    const placed = [];
    const bodies = items.map((i) => ({ x0: i.pos.x - r, x1: i.pos.x + r, y0: i.pos.y - r, y1: i.pos.y + r }));
    const hits = (a, b) => a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
    return items.map((i, k) => {
      const w = 0.6 * size * i.label.length, hgt = size;
      const options = [
        { x: 0, y: r * 2.3, anchor: 'middle', box: [-w / 2, w / 2, r * 2.3 - hgt * 0.8, r * 2.3 + hgt * 0.2] },
        { x: r * 1.25, y: size * 0.35, anchor: 'start', box: [r * 1.25, r * 1.25 + w, -hgt * 0.45, hgt * 0.55] },
        { x: -r * 1.25, y: size * 0.35, anchor: 'end', box: [-r * 1.25 - w, -r * 1.25, -hgt * 0.45, hgt * 0.55] },
        { x: 0, y: -r * 1.4 - (i.tagText ? size : 0), anchor: 'middle', box: [-w / 2, w / 2, -r * 1.4 - hgt * 0.8 - (i.tagText ? size : 0), -r * 1.4 - (i.tagText ? size : 0) + hgt * 0.2] },
      ].map((o) => ({ ...o, abs: { x0: i.pos.x + o.box[0], x1: i.pos.x + o.box[1], y0: i.pos.y + o.box[2], y1: i.pos.y + o.box[3] } }));
      const free = options.find((o) => !placed.some((p) => hits(p, o.abs)) && !bodies.some((b, j) => j !== k && hits(b, o.abs))) || options[0];
      placed.push(free.abs);
      return free;
    });
  }

  function drawBall(st) {
    layers.ball.replaceChildren();
    const ball = ballPosition(st);
    if (!ball) return;
    const { at: b, placed } = ball;
    layers.ball.append(s('g', { class: 'ball' + (placed ? '' : ' default'), transform: `translate(${b.x} ${b.y})`, tabindex: 0, role: 'button',
      'aria-label': `ball at ${fmt(b.x)}, ${fmt(b.y)} (scenario)`, dataset: { drag: 'ball' } },
    s('title', {}, placed ? 'Scenario ball: where the preview starts it' : 'Ball at the lead player (the default); drag it to set the scenario'),
    s('circle', { r: 0.9 * unit, 'vector-effect': 'non-scaling-stroke' })));
  }

  function drawOpponents(st) {
    layers.scenario.replaceChildren();
    const r = 1.6 * unit;
    (st.scenario.opponents || []).forEach((o, i) => {
      layers.scenario.append(s('g', { class: 'player opp scenario', transform: `translate(${o.x} ${o.y})`, tabindex: 0, role: 'button',
        'aria-label': `opponent ${i + 1} at ${fmt(o.x)}, ${fmt(o.y)} (scenario)`, dataset: { drag: 'opponent', index: i } },
      s('title', {}, `Scenario opponent ${i + 1} (marks the nearest player in the preview)`),
      s('circle', { r, class: 'body', 'vector-effect': 'non-scaling-stroke' }),
      s('text', { y: r * 2.3, 'font-size': 2 * unit, 'text-anchor': 'middle', class: 'name', 'stroke-width': 0.3 * unit }, `opp ${i + 1}`)));
    });
  }

  function drawFrame(st, frame) {
    playersSignature = '';
    layers.players.replaceChildren();
    layers.scenario.replaceChildren();
    layers.arrows.replaceChildren();
    layers.regions.replaceChildren();
    layers.handles.replaceChildren();
    layers.ball.replaceChildren();
    const r = 1.6 * unit;
    for (const p of frame.players) {
      layers.players.append(s('g', { class: `player ${p.team === 'opp' ? 'opp' : 'our'} ${p.lead ? 'lead' : ''} ${p.astray ? 'astray' : ''} frame`, transform: `translate(${p.x} ${p.y})` },
        p.lead ? s('circle', { r: r * 1.45, class: 'lead-ring', 'vector-effect': 'non-scaling-stroke' }) : null,
        p.astray ? s('circle', { r: r * 1.45, class: 'astray-ring', 'vector-effect': 'non-scaling-stroke' },
          s('title', {}, `believes step ${p.belief?.step ?? '–'}, lead ${p.belief?.lead ?? '–'}`)) : null,
        s('circle', { r, class: 'body', 'vector-effect': 'non-scaling-stroke' }),
        s('text', { y: r * 2.3, 'font-size': 2 * unit, 'text-anchor': 'middle', class: 'name', 'stroke-width': 0.3 * unit }, p.role || String(p.number ?? ''))));
    }
    drawBallTrail(frame.trail);
    if (frame.ball) {
      layers.ball.append(s('g', { class: 'ball frame', transform: `translate(${frame.ball.x} ${frame.ball.y})` },
        s('circle', { r: 0.9 * unit, 'vector-effect': 'non-scaling-stroke' })));
    }
  }

  // The ball's path in a preview, from the first frame to the one shown (under the ball):
  // one line per run of the ball, broken where it was put on a spot (a goal, a ball out).
  function drawBallTrail(runs) {
    for (const run of runs || []) {
      if (run.length < 2) continue;
      layers.ball.append(s('polyline', { class: 'ball-trail', points: run.map((p) => `${p.x},${p.y}`).join(' '),
        'vector-effect': 'non-scaling-stroke' }));
    }
  }

  // The live preview's run (live.js): the ball's and our players' paths, light, under
  // everything that can be dragged; hidden while the preview player shows a frame.
  let liveDrawn = null;
  function drawLive(st) {
    const result = st.ui.live === false || (getPreviewFrame && getPreviewFrame(st)) ? null : st.live?.result;
    if (result === liveDrawn) return;
    liveDrawn = result;
    // The polylines are kept and their points replaced: a drag's answers come every frame.
    const paths = !result ? [] : [...result.players.map((p) => [p.points, 'live-path player-path']), [result.ball, 'live-path ball-path']]
      .filter(([points]) => points.length >= 2);
    while (layers.live.children.length > paths.length) layers.live.lastChild.remove();
    paths.forEach(([points, cls], k) => {
      let el = layers.live.children[k];
      if (!el) { el = s('polyline', { 'vector-effect': 'non-scaling-stroke' }); layers.live.append(el); }
      el.setAttribute('class', cls);
      el.setAttribute('points', points.map(([x, y]) => `${x},${y}`).join(' '));
    });
    layers.live.dataset.outcome = result?.outcome || '';
  }
  const scheduleLive = frameScheduler(() => drawLive(state()));

  const focusKey = (el) => [el.dataset.drag, el.dataset.index, el.dataset.path, el.dataset.handle].join('|');

  function render() {
    const active = document.activeElement;
    const key = active && active !== svg && svg.contains(active) && active.dataset?.drag ? focusKey(active) : null;
    renderLayers();
    if (key) {
      const again = [...svg.querySelectorAll('[data-drag]')].find((el) => focusKey(el) === key);
      if (again && again !== document.activeElement) again.focus({ preventScroll: true });
    }
  }

  function renderLayers() {
    const st = state();
    const profile = profileOf(st);
    if (!profile) return;
    if (profileDrawn !== profile) { drawPitch(profile); profileDrawn = profile; drawNamed(st, profile); }
    regionsToggle.checked = !!st.ui.showRegions;
    const frame = getPreviewFrame ? getPreviewFrame(st) : null;
    drawLive(st);
    if (frame) { drawFrame(st, frame); svg.classList.add('previewing'); return; }
    svg.classList.remove('previewing');
    const setplay = st.model?.setplays?.[st.selection.setplay];
    const stepIndex = setplay ? Math.min(st.selection.step, setplay.steps.length - 1) : 0;
    const step = setplay?.steps?.[stepIndex];
    drawRegions(st, setplay, step, stepIndex);
    const parts = drawPlayers(st, setplay, step, stepIndex);
    arrowsFor(st, setplay, step, stepIndex, parts);
    drawOpponents(st);
    drawBall(st);
  }

  let lastShowRegions = null;
  const scheduleRender = frameScheduler(render);
  store.subscribe((st, prev) => {
    if ((st.ui.showRegions !== lastShowRegions || st.profileName !== prev.profileName) && profileOf(st)) { lastShowRegions = st.ui.showRegions; drawNamed(st, profileOf(st)); }
    if (st.model !== prev.model || st.selection !== prev.selection || st.diagnostics !== prev.diagnostics || st.profiles !== prev.profiles
      || st.profileName !== prev.profileName || st.scenario !== prev.scenario || st.highlight !== prev.highlight || st.preview !== prev.preview || st.ui !== prev.ui) scheduleRender();
    else if (st.live !== prev.live) scheduleLive();
  });

  // ------------------------------------------------------------------ interaction
  const snap = (v, e) => roundTo(v, e.altKey ? 0.1 : 0.5);
  // A drag edits from a model parsed from the current text (typing may be unparsed yet),
  // so its first edit waits for the parse started at pointerdown, at most a second.
  const parsed = () => Promise.race([ctx.flushParse?.(), new Promise((r) => setTimeout(r, 1000))]);
  const runMove = coalesce(ctx, async (args) => {
    await args.ready;
    return args.shown ? confirmMove(ctx, args.shown) : moveParticipant(ctx, args);
  });
  // The ball and opponents are the scenario text's, changed by the engine one command
  // at a time (the scenario queue of commands.js keeps only a drag's latest waiting
  // move); a drag's moves share its group, one undo step. A refused move (off the
  // pitch) is reported, not thrown.
  const runScenarioMove = ({ kind, index, x, y, group }) =>
    (kind === 'ball' ? moveBall(ctx, x, y, { group }) : moveOpponent(ctx, index, x, y, { group })).catch((e) => reportEditError(ctx, e));
  // A drag's move: shown in the text at once when the engine's patch is predictable
  // (commands.js, showPredictedMove), confirmed by the engine in the background.
  const dragMove = (args) => {
    const st = state();
    const shown = st.modelVersion === st.version ? showPredictedMove(ctx, args) : null;
    runMove({ ...args, shown });
  };
  const runRegion = coalesce(ctx, async ({ path, handle, x, y, group, dx, dy, ready }) => {
    await ready;
    if (handle === 'body') await moveRegionHandle(ctx, { path, handle, x: dx, y: dy, group });
    else await moveRegionHandle(ctx, { path, handle, x, y, group });
  });

  // Everything draggable under the pointer, for the picker (placement.js): players before
  // the ball, and a repeated click at one place cycles through what overlaps there.
  const pick = createPicker();
  const draggablesAt = (e) => {
    const seen = new Set();
    const under = typeof document.elementsFromPoint === 'function' ? document.elementsFromPoint(e.clientX, e.clientY) : [e.target];
    if (!under.includes(e.target)) under.unshift(e.target);  // a synthetic event on an element
    const out = [];
    for (const el of under) {
      const d = el.closest?.('[data-drag]');
      if (!d || seen.has(d) || !svg.contains(d)) continue;
      seen.add(d);
      out.push({ kind: d.dataset.drag, key: d.dataset.drag + ':' + (d.dataset.index ?? '') + ':' + (d.dataset.path ?? '') + ':' + (d.dataset.handle ?? ''), el: d });
    }
    return out;
  };

  svg.addEventListener('pointerdown', (e) => {
    const st = state();
    if (getPreviewFrame?.(st)) return;
    const target = pick(e.clientX, e.clientY, draggablesAt(e))?.el;
    if (!target) return;
    e.preventDefault();
    svg.focus({ preventScroll: true });
    const kind = target.dataset.drag;
    const p = toField(e);
    const stepIndex = st.selection.step;
    drag = { kind, group: `drag-${++dragCounter}`, last: p, moved: false, pointerId: e.pointerId, screen: null };
    if (kind === 'participant' || kind === 'region' || kind === 'handle') drag.ready = parsed();
    if (kind === 'participant') {
      drag.index = Number(target.dataset.index);
      store.dispatch({ effects: [setSelection.of({ item: { type: 'participant', index: drag.index, step: stepIndex } }), setHighlight.of(null)] });
    } else if (kind === 'region' || kind === 'handle') {
      drag.path = JSON.parse(target.dataset.path);
      drag.handle = kind === 'handle' ? target.dataset.handle : 'body';
      if (kind === 'region') store.dispatch({ effects: setSelection.of({ item: { type: 'region', path: drag.path } }) });
    } else if (kind === 'ball') {
      store.dispatch({ effects: setSelection.of({ item: { type: 'ball' } }) });
    } else if (kind === 'opponent') {
      drag.index = Number(target.dataset.index);
      store.dispatch({ effects: setSelection.of({ item: { type: 'opponent', index: drag.index } }) });
    }
    try { svg.setPointerCapture(e.pointerId); } catch { /* synthetic pointer (benchmark) */ }
  });

  // Chromium hands pointermove to the page once a frame, up to 16 ms after the mouse
  // moved; pointerrawupdate comes as soon as it moves. A drag follows the raw events where
  // the browser sends them and pointermove otherwise (synthetic events, other browsers).
  const dragTo = (e) => {
    drag.moved = true;
    const p = toField(e);
    const x = snap(p.x, e), y = snap(p.y, e);
    if (drag.kind === 'participant') dragMove({ step: state().selection.step, index: drag.index, x, y, group: drag.group, ready: drag.ready });
    else if (drag.kind === 'ball' || drag.kind === 'opponent') runScenarioMove({ kind: drag.kind, index: drag.index, x, y, group: drag.group });
    else if (drag.handle === 'body') {
      const dx = snap(p.x - drag.last.x, e), dy = snap(p.y - drag.last.y, e);
      if (dx || dy) {
        drag.last = { x: drag.last.x + dx, y: drag.last.y + dy };
        runRegion({ path: drag.path, handle: 'body', dx, dy, group: drag.group, ready: drag.ready });
      }
    } else runRegion({ path: drag.path, handle: drag.handle, x, y, group: drag.group, ready: drag.ready });
  };
  svg.addEventListener('pointerrawupdate', (e) => {
    if (!drag || e.pointerId !== drag.pointerId) return;
    drag.raw = true;
    dragTo(e);
  });
  svg.addEventListener('pointermove', (e) => {
    const p = toField(e);
    coords.textContent = `x ${fmt(roundTo(p.x, 0.1))}  y ${fmt(roundTo(p.y, 0.1))}`;
    if (!drag || e.pointerId !== drag.pointerId || drag.raw) return;
    dragTo(e);
  });

  const endDrag = (e) => {
    if (!drag || e.pointerId !== drag.pointerId) return;
    drag = null;
    ctx.flushParse?.();
  };
  svg.addEventListener('pointerup', endDrag);
  svg.addEventListener('pointercancel', endDrag);
  svg.addEventListener('pointerleave', () => { coords.textContent = ''; });

  svg.addEventListener('focusin', (e) => {
    const target = e.target.closest?.('[data-drag]');
    if (!target || drag) return;
    const st = state();
    if (target.dataset.drag === 'participant') {
      const index = Number(target.dataset.index);
      if (st.selection.item?.type !== 'participant' || st.selection.item.index !== index) {
        store.dispatch({ effects: setSelection.of({ item: { type: 'participant', index, step: st.selection.step } }) });
      }
    } else if (target.dataset.drag === 'region') {
      const path = JSON.parse(target.dataset.path);
      if (!samePath(st.selection.item?.path, path)) store.dispatch({ effects: setSelection.of({ item: { type: 'region', path } }) });
    } else if (target.dataset.drag === 'ball') store.dispatch({ effects: setSelection.of({ item: { type: 'ball' } }) });
    else if (target.dataset.drag === 'opponent') {
      const index = Number(target.dataset.index);
      if (st.selection.item?.type !== 'opponent' || st.selection.item.index !== index) store.dispatch({ effects: setSelection.of({ item: { type: 'opponent', index } }) });
    }
  });

  let nudgeCounter = 0;
  const NUDGE_DIRECTIONS = { ArrowLeft: 'left', ArrowRight: 'right', ArrowUp: 'up', ArrowDown: 'down' };
  let nudges = Promise.resolve();
  svg.addEventListener('keydown', (e) => {
    const deltas = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
    if (e.key === 'Escape') { store.dispatch({ effects: setSelection.of({ item: null }) }); return; }
    const st = state();
    const item = st.selection.item;
    // Delete takes a selected opponent out of the scenario (one undo step).
    if ((e.key === 'Delete' || e.key === 'Backspace') && item?.type === 'opponent' && st.scenario.opponents[item.index]) {
      e.preventDefault();
      store.dispatch({ effects: setSelection.of({ item: null }) });
      removeOpponent(ctx, item.index).catch((error) => reportEditError(ctx, error));
      return;
    }
    if (!deltas[e.key]) return;
    if (!item) return;
    e.preventDefault();
    // The edit engine's nudge sizes (GET /api/profiles): players move by its command,
    // the rest by the same metres.
    const size = e.shiftKey ? 'coarse' : e.altKey ? 'fine' : 'normal';
    const step = st.profiles?.nudge?.[size] ?? 0;
    const [dx, dy] = deltas[e.key].map((v) => v * step);
    const group = `nudge-${Math.floor(Date.now() / 800)}-${nudgeCounter}`;
    if (item.type === 'participant') {
      const part = participantsOf(st, st.selection.step).find((p) => p.index === item.index);
      if (!part) return;
      // A player still on the bench enters at the free spot nearest the centre spot.
      if (!part.pos) {
        const spot = freeSpotOnField(st, { x: 0, y: 0 });
        runMove({ step: st.selection.step, index: item.index, x: spot.x, y: spot.y, group });
        return;
      }
      // One after another: each press moves once, from where the last one left it.
      const args = { step: st.selection.step, index: item.index, direction: NUDGE_DIRECTIONS[e.key], size, group };
      // The whole queue counts as pending (a save waits for the presses before it).
      nudges = trackEdit(ctx, nudges.then(() => nudgeParticipant(ctx, args)).catch((error) => reportEditError(ctx, error)));
    } else if (item.type === 'region') {
      runRegion({ path: item.path, handle: 'body', dx, dy, group });
    } else if (item.type === 'opponent') {
      const o = st.scenario.opponents[item.index];
      if (o) runScenarioMove({ kind: 'opponent', index: item.index, x: o.x + dx, y: o.y + dy, group });
    } else if (item.type === 'ball' && st.scenario.ball) {
      runScenarioMove({ kind: 'ball', x: st.scenario.ball.x + dx, y: st.scenario.ball.y + dy, group });
    }
    // Refocus the moved element after the re-render.
    requestAnimationFrame(() => {
      const sel = item.type === 'participant' ? `[data-drag="participant"][data-index="${item.index}"]` : item.type === 'ball' ? '[data-drag="ball"]' : null;
      const el = sel && svg.querySelector(sel);
      if (el && document.activeElement !== el) el.focus({ preventScroll: true });
    });
  });

  // Arrows drawn from a player add passes, moves and shots (arrow_tool.js).
  const arrowTool = createArrowTool({ svg, toolbar, store, ctx, toField, unit: () => unit,
    profile: () => profileOf(state()), previewing: () => !!getPreviewFrame?.(state()) });

  render();
  return { render, svg, arrowTool };
}
