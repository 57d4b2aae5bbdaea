// The inspector: forms for the selected setplay, step, transition, directive, action,
// condition and region. Choices come from GET /api/profiles (play modes, actions and
// their shapes, conditions, pass types, parameter types, named regions). Every change is
// one commitEdit of the smallest node, so the printer writes its text.
import { h, replaceChildrenKeepingFocus, fmt, idleScheduler } from './dom.js';
import { getAt, playerLabel, roleNames } from './model.js';
import { regionAt } from './geometry.js';
import { commitEdit, newNode, removeNode, appendToList, renameRole, mirrorSetplay, reportEditError } from './commands.js';
import { setSelection, setUi } from './store.js';

const xy = (x, y) => ({ point: 'xy', x, y });

export function defaultRegion(kind, near = { x: 0, y: 0 }) {
  const r = (v) => Math.round(v * 2) / 2;
  const c = { x: r(near.x), y: r(near.y) };
  switch (kind) {
    case 'point': return { region: 'point', point: xy(c.x, c.y) };
    case 'named': return { region: 'named', name: 'field' };
    case 'rec': return { region: 'rec', points: [xy(c.x - 5, c.y - 5), xy(c.x + 5, c.y + 5)] };
    case 'triang': return { region: 'triang', points: [xy(c.x, c.y - 5), xy(c.x + 5, c.y + 5), xy(c.x - 5, c.y + 5)] };
    case 'arc': return { region: 'arc', center: xy(c.x, c.y), radiusSmall: 0, radiusLarge: 5, angleBegin: 0, angleSpan: 360 };
    default: return null;
  }
}

// The arguments of a condition kind, from core's table (GET /api/profiles `conditions`;
// an unknown head takes the extension row's arguments).
export function conditionArguments(name, vocab) {
  const shape = vocab.conditions.find((c) => c.name === name);
  return shape ? shape.arguments || [] : vocab.conditionExtension?.arguments || [];
}

export function createInspector(container, store, ctx) {
  let setplayOpen = false;
  const root = h('div', { class: 'inspector', role: 'form', 'aria-label': 'Inspector' });
  container.append(root);
  const failed = (e) => store.dispatch({ effects: setUi.of({ message: 'Edit failed: ' + e.message }) });
  const commit = (path, value) => commitEdit(ctx, path, value).catch(failed);
  // A node of another kind, or a new action: core fills in its arguments.
  const fresh = (path, kind, name, opts) => newNode(ctx, path, kind, name, opts).catch(failed);
  const keyOf = (path, extra = '') => JSON.stringify(path) + extra;

  function vocab(st) {
    return st.profiles || { playModes: [], actions: [], conditions: [], compareSubjects: [], compareOps: [], passTypes: [], paramTypes: [], profiles: new Map() };
  }

  const field = (label, control) => h('label', { class: 'field-row' }, h('span', { class: 'label' }, label), control);

  function numberInput(path, value, { integer = false, min } = {}) {
    const isParam = value && typeof value === 'object' && 'param' in value;
    const input = h('input', {
      type: isParam ? 'text' : 'number', value: isParam ? value.param : value ?? '', step: integer ? 1 : 'any', min,
      dataset: { key: keyOf(path) }, 'aria-label': path[path.length - 1],
      onchange: (e) => {
        const raw = e.target.value.trim();
        if (raw === '') return;
        const n = Number(raw);
        if (Number.isFinite(n) && (!integer || (Number.isInteger(n) && n >= 0))) commit(path, n);
        else if (/^[A-Za-z_][A-Za-z0-9_-]*$/.test(raw) && !integer) commit(path, { param: raw });
        else e.target.classList.add('bad');
      },
    });
    return input;
  }

  function select(path, options, value, onchange, label) {
    return h('select', { dataset: { key: keyOf(path) }, 'aria-label': label || String(path[path.length - 1]), onchange: (e) => onchange(e.target.value) },
      options.map((o) => {
        const [v, text] = Array.isArray(o) ? o : [o, o];
        return h('option', { value: v, selected: v === value }, text);
      }));
  }

  function playersPicker(path, players, roles, label) {
    const chosen = new Set((players || []).map(playerLabel));
    const box = h('div', { class: 'chips', role: 'group', 'aria-label': label });
    for (const role of roles) {
      box.append(h('label', { class: 'chip' + (chosen.has(role) ? ' on' : '') },
        h('input', { type: 'checkbox', checked: chosen.has(role), dataset: { key: keyOf(path, role) },
          onchange: (e) => {
            const others = (players || []).filter((p) => playerLabel(p) !== role);
            const next = e.target.checked ? [...(players || []), { role }] : others;
            if (next.length) commit(path, next);
          } }), role));
    }
    for (const p of players || []) if (typeof p.role !== 'string') box.append(h('span', { class: 'chip on' }, playerLabel(p)));
    return field(label, box);
  }

  function regionEditor(path, region, st, label = 'Region') {
    const vocabulary = vocab(st);
    const profile = vocabulary.profiles.get(st.profileName);
    const center = regionAt(st, path).center || { x: 0, y: 0 };
    const kinds = ['point', 'named', 'rec', 'triang', 'arc'];
    const rows = [field(label, select([...path, '#kind'], kinds.includes(region.region) ? kinds : [region.region, ...kinds], region.region,
      (kind) => commit(path, defaultRegion(kind, center)), 'region kind'))];
    const pointRow = (ppath, p, name) => {
      if (p?.point !== 'xy') return h('div', { class: 'note' }, `${name}: ${p?.point || '?'} point (edit in the text)`);
      return h('div', { class: 'xy' }, h('span', { class: 'label' }, name), 'x', numberInput([...ppath, 'x'], p.x), 'y', numberInput([...ppath, 'y'], p.y));
    };
    switch (region.region) {
      case 'point': rows.push(pointRow([...path, 'point'], region.point, 'point')); break;
      case 'named': rows.push(field('Name', select([...path, 'name'], (profile?.namedRegions || []).map((r) => r.name).concat(
        (profile?.namedRegions || []).some((r) => r.name === region.name) ? [] : [region.name]), region.name, (v) => commit([...path, 'name'], v), 'named region'))); break;
      case 'rec': case 'triang': region.points.forEach((p, i) => rows.push(pointRow([...path, 'points', i], p, `corner ${i + 1}`))); break;
      case 'arc':
        rows.push(pointRow([...path, 'center'], region.center, 'centre'));
        rows.push(field('Radius inner', numberInput([...path, 'radiusSmall'], region.radiusSmall)));
        rows.push(field('Radius outer', numberInput([...path, 'radiusLarge'], region.radiusLarge)));
        rows.push(field('Angle begin °', numberInput([...path, 'angleBegin'], region.angleBegin)));
        rows.push(field('Angle span °', numberInput([...path, 'angleSpan'], region.angleSpan)));
        break;
      default: rows.push(h('div', { class: 'note' }, `${region.region} region: edit in the text`));
    }
    return h('div', { class: 'region-editor' }, rows);
  }

  // One control per argument of the kind's row in core's table, in the table's order.
  function conditionEditor(path, cond, st, roles, depth = 0) {
    const vocabulary = vocab(st);
    const names = vocabulary.conditions.map((c) => c.name);
    const known = names.includes(cond.cond);
    const row = h('div', { class: 'cond', style: `--depth:${depth}` });
    const summary = vocabulary.conditions.find((c) => c.name === cond.cond)?.summary;
    row.append(h('div', { class: 'cond-head' },
      select([...path, '#cond'], known ? names : [cond.cond, ...names], cond.cond, (name) => fresh(path, 'condition', name), 'condition'),
      summary ? h('span', { class: 'muted small' }, summary) : null,
      depth > 0 ? h('button', { class: 'icon', title: 'Remove this condition', 'aria-label': 'Remove condition', onclick: () => removeNode(ctx, path) }, '×') : null));
    const label = (arg) => (arg.keyword ? arg.keyword[0].toUpperCase() + arg.keyword.slice(1) : arg.name);
    const args = conditionArguments(cond.cond, vocabulary);
    const counts = args.filter((a) => a.value === 'count');
    for (const arg of args) {
      const at = [...path, arg.json];
      switch (arg.value) {
        case 'players': if (cond[arg.json]) row.append(playersPicker(at, cond[arg.json], roles, label(arg))); break;
        case 'region': if (cond[arg.json]) row.append(regionEditor(at, cond[arg.json], st, label(arg))); break;
        case 'count':
          if (arg === counts[0]) row.append(h('div', { class: 'xy' }, counts.flatMap((c) => [c.keyword, numberInput([...path, c.json], cond[c.json], { integer: true })])));
          break;
        case 'playMode': row.append(field('Play mode', select(at, vocabulary.playModes, cond[arg.json], (v) => commit(at, v)))); break;
        case 'comparison':
          row.append(h('div', { class: 'xy' },
            select([...path, 'subject'], vocabulary.compareSubjects, cond.subject, (v) => commit([...path, 'subject'], v)),
            select([...path, 'op'], vocabulary.compareOps, cond.op, (v) => commit([...path, 'op'], v)),
            numberInput([...path, 'value'], cond.value)));
          break;
        case 'conditions': case 'condition':
          (cond[arg.json] || []).forEach((o, i) => row.append(conditionEditor([...at, i], o, st, roles, depth + 1)));
          if (arg.value === 'conditions') {
            row.append(h('button', { class: 'small ghost', onclick: () => appendToList(ctx, at, { cond: 'true' }) }, '+ operand'));
          }
          break;
        default: break;  // a type word: edit in the text
      }
    }
    return row;
  }

  function optionalCondition(path, cond, st, roles, label) {
    if (cond) {
      return h('fieldset', {}, h('legend', {}, label,
        h('button', { class: 'icon', title: 'Remove the condition', 'aria-label': `Remove ${label}`, onclick: () => commit(path, undefined) }, '×')),
      conditionEditor(path, cond, st, roles));
    }
    return h('div', { class: 'field-row' }, h('span', { class: 'label' }, label),
      h('button', { class: 'small ghost', dataset: { key: keyOf(path, '+') }, onclick: () => commit(path, { cond: 'true' }) }, '+ condition'));
  }

  function actionEditor(path, action, st, roles) {
    const vocabulary = vocab(st);
    const shapes = vocabulary.actions;
    const shape = shapes.find((a) => a.name === action.action);
    const box = h('div', { class: 'action' });
    box.append(h('div', { class: 'cond-head' },
      select([...path, '#action'], shape ? shapes.map((a) => a.name) : [action.action, ...shapes.map((a) => a.name)], action.action,
        (name) => fresh(path, 'action', name), 'action'),
      shape?.withBall ? h('span', { class: 'badge' }, 'with ball') : null,
      h('button', { class: 'icon', title: 'Remove this action', 'aria-label': 'Remove action', onclick: () => removeNode(ctx, path) }, '×')));
    const either = (shape?.arguments || []).filter((a) => a.either);
    if (either.some((a) => a.name === 'region') && either.some((a) => a.name === 'players')) {
      box.append(field('Target', select([...path, '#target'], [['players', 'players'], ['region', 'region']], action.region ? 'region' : 'players', (v) => {
        const { players: _p, region: _r, ...rest } = action;
        commit(path, v === 'region' ? { ...rest, region: defaultRegion('point') } : { ...rest, players: roles[0] ? [{ role: roles[0] }] : [] });
      })));
    }
    if (action.players) box.append(playersPicker([...path, 'players'], action.players, roles, 'Players'));
    if (action.region) box.append(regionEditor([...path, 'region'], action.region, st));
    if (shape?.takesType) {
      box.append(field('Type', select([...path, 'type'], ['', ...vocabulary.passTypes], action.type || '', (v) => commit([...path, 'type'], v || undefined))));
    }
    const numberArgument = (shape?.arguments || []).find((a) => a.json === 'value');
    if ('value' in action) box.append(field(numberArgument?.keyword || 'Value', numberInput([...path, 'value'], action.value)));
    if (action.objects) box.append(h('div', { class: 'note' }, 'Objects: ' + action.objects.map((o) => o.object === 'player' ? playerLabel(o.player) : o.object).join(', ')));
    if (action.actions) action.actions.forEach((a, i) => box.append(actionEditor([...path, 'actions', i], a, st, roles)));
    return box;
  }

  function directiveEditor(path, dir, st, roles) {
    const vocabulary = vocab(st);
    return h('fieldset', { class: 'directive' },
      h('legend', {}, select([...path, 'kind'], [['do', 'do'], ['dont', "don't"]], dir.kind, (v) => commit([...path, 'kind'], v), 'directive kind'),
        ' directive',
        h('button', { class: 'icon', title: 'Remove this directive', 'aria-label': 'Remove directive', onclick: () => removeNode(ctx, path) }, '×')),
      playersPicker([...path, 'players'], dir.players, roles, 'Who'),
      dir.actions.map((a, i) => actionEditor([...path, 'actions', i], a, st, roles)),
      vocabulary.actions.length ? h('div', { class: 'add-row' }, select([...path, '#add'], [['', '+ action…'], ...vocabulary.actions.map((a) => [a.name, a.name])], '',
        (name) => name && fresh(path, 'action', name, { append: true }), 'add action')) : null);
  }

  function transitionEditor(path, t, steps, st, roles) {
    return h('section', { class: 'card' },
      h('h3', {}, `Transition ${path[path.length - 1] + 1}`,
        h('button', { class: 'icon', title: 'Remove this transition', 'aria-label': 'Remove transition', onclick: () => removeNode(ctx, path, { selection: { transition: null } }) }, '×')),
      field('Kind', select([...path, 'kind'], ['nextStep', 'finish', 'abort'], t.kind, (kind) => {
        const { nextStep: _n, ...rest } = t;
        commit(path, kind === 'nextStep' ? { ...rest, kind, nextStep: steps[0]?.id ?? 0 } : { ...rest, kind });
      })),
      t.kind === 'nextStep' ? field('Next step', select([...path, 'nextStep'], steps.map((s) => [String(s.id), `Step ${s.id}`]).concat(
        steps.some((s) => s.id === t.nextStep) ? [] : [[String(t.nextStep), `Step ${t.nextStep} (missing)`]]), String(t.nextStep),
      (v) => commit([...path, 'nextStep'], Number(v)))) : null,
      optionalCondition([...path, 'condition'], t.condition, st, roles, 'Condition'),
      (t.directives || []).map((d, i) => directiveEditor([...path, 'directives', i], d, st, roles)),
      h('button', { class: 'small ghost', onclick: () => appendToList(ctx, [...path, 'directives'], { kind: 'do', players: roles[0] ? [{ role: roles[0] }] : [], actions: [{ action: 'hold' }] }) }, '+ directive'));
  }

  function stepEditor(path, step, setplay, st, roles) {
    const present = new Set(step.participants.map((p) => playerLabel(p.player)));
    const missing = roles.filter((r) => !present.has(r));
    return h('section', { class: 'card' },
      h('h3', {}, `Step ${step.id}`),
      h('div', { class: 'grid3' },
        field('Id', numberInput([...path, 'id'], step.id, { integer: true, min: 0 })),
        field('Wait', numberInput([...path, 'waitTime'], step.waitTime, { integer: true, min: 0 })),
        field('Abort', numberInput([...path, 'abortTime'], step.abortTime, { integer: true, min: 0 }))),
      h('div', { class: 'muted small' }, 'Times in cycles; abort 0 = no timeout.'),
      field('Lead player', select([...path, 'leadPlayer'], ['', ...roles].map((r) => [r, r || '(none)']), step.leadPlayer ? playerLabel(step.leadPlayer) : '',
        (v) => commit([...path, 'leadPlayer'], v ? { role: v } : undefined))),
      h('div', { class: 'sub' }, 'Participants'),
      h('ul', { class: 'participants' }, step.participants.map((p, i) => {
        const c = p.at ? regionAt(st, [...path, 'participants', i, 'at']).center : null;
        const where = !p.at ? 'no position' : c ? `${p.at.region === 'point' ? '' : p.at.region + ' '}${fmt(c.x)}, ${fmt(c.y)}` : p.at.region;
        const selected = st.selection.item?.type === 'participant' && st.selection.item.index === i;
        return h('li', { class: selected ? 'selected' : '' },
          h('button', { class: 'link', onclick: () => store.dispatch({ effects: setSelection.of({ item: { type: 'participant', index: i, step: path[3] } }) }) }, playerLabel(p.player)),
          h('span', { class: 'muted' }, where),
          h('button', { class: 'icon', title: 'Remove from this step', 'aria-label': `Remove ${playerLabel(p.player)} from this step`, onclick: () => removeNode(ctx, [...path, 'participants', i]) }, '×'));
      })),
      missing.length ? h('div', { class: 'add-row' }, select([...path, '#addp'], [['', '+ participant…'], ...missing.map((r) => [r, r])], '',
        (r) => r && appendToList(ctx, [...path, 'participants'], { player: { role: r } }), 'add participant')) : null,
      selectedParticipantEditor(path, step, st),
      optionalCondition([...path, 'condition'], step.condition, st, roles, 'Step condition'));
  }

  function selectedParticipantEditor(path, step, st) {
    const item = st.selection.item;
    if (item?.type !== 'participant') return null;
    const p = step.participants[item.index];
    if (!p) return null;
    const ppath = [...path, 'participants', item.index, 'at'];
    return h('fieldset', {}, h('legend', {}, `${playerLabel(p.player)} position`),
      p.at ? regionEditor(ppath, p.at, st, 'At') : h('button', { class: 'small ghost', onclick: () => commit(ppath, defaultRegion('point')) }, 'Place on the field'));
  }

  // Renames a role in every reference of the setplay (the engine's renameRole).
  function renameRoleForm(setplay) {
    const roles = roleNames(setplay);
    if (!roles.length) return null;
    return h('form', { class: 'add-row', onsubmit: (e) => {
      e.preventDefault();
      const from = e.target.elements.from.value;
      const to = e.target.elements.to.value.trim();
      if (/^[A-Za-z][A-Za-z0-9_-]*$/.test(to)) renameRole(ctx, from, to)?.catch((err) => reportEditError(ctx, err));
    } }, h('select', { name: 'from', 'aria-label': 'Role to rename' }, roles.map((r) => h('option', { value: r }, r))),
    h('input', { name: 'to', placeholder: 'new name', 'aria-label': 'New name of the role', dataset: { key: 'renamerole' } }),
    h('button', { class: 'small', type: 'submit' }, 'Rename'));
  }

  function setplayEditor(path, setplay, st) {
    const vocabulary = vocab(st);
    return h('details', { class: 'card', open: setplayOpen, ontoggle: (e) => { setplayOpen = e.target.open; } },
      h('summary', {}, h('strong', {}, `Setplay ${setplay.name}`), h('span', { class: 'muted' }, ` · ${setplay.players.length} roles · ${setplay.steps.length} steps`)),
      h('div', { class: 'grid2' },
        field('Name', h('input', { value: setplay.name, dataset: { key: keyOf([...path, 'name']) }, onchange: (e) => /^[A-Za-z0-9_-]+$/.test(e.target.value) && commit([...path, 'name'], e.target.value) })),
        field('Id', numberInput([...path, 'id'], setplay.id, { integer: true }))),
      h('label', { class: 'toggle' }, h('input', { type: 'checkbox', checked: !!setplay.invertible, dataset: { key: keyOf([...path, 'invertible']) }, onchange: (e) => commit([...path, 'invertible'], e.target.checked) }), ' invertible (may be mirrored)'),
      h('div', { class: 'sub' }, 'Roles'),
      h('div', { class: 'chips' }, setplay.players.map((p, i) => h('span', { class: 'chip on' }, playerLabel(p),
        h('button', { class: 'icon', 'aria-label': `Remove role ${playerLabel(p)}`, onclick: () => removeNode(ctx, [...path, 'players', i]) }, '×')))),
      h('form', { class: 'add-row', onsubmit: (e) => {
        e.preventDefault();
        const name = e.target.elements.role.value.trim();
        if (/^[A-Za-z][A-Za-z0-9_-]*$/.test(name)) appendToList(ctx, [...path, 'players'], { role: name });
      } }, h('input', { name: 'role', placeholder: 'new role name', 'aria-label': 'New role name', dataset: { key: 'newrole' } }), h('button', { class: 'small', type: 'submit' }, 'Add role')),
      renameRoleForm(setplay),
      h('button', { class: 'small', disabled: !setplay.invertible, 'aria-label': 'Mirror the setplay left and right',
        title: setplay.invertible ? 'Mirror left <-> right: y negated, left and right regions swapped' : 'Only an invertible setplay may be mirrored',
        onclick: () => mirrorSetplay(ctx)?.catch((e) => reportEditError(ctx, e)) }, 'Mirror ↔'),
      h('div', { class: 'sub' }, 'Parameters'),
      h('ul', { class: 'participants' }, setplay.parameters.map((p, i) => h('li', {}, h('span', {}, p.name), h('span', { class: 'muted' }, p.type),
        h('button', { class: 'icon', 'aria-label': `Remove parameter ${p.name}`, onclick: () => commit([...path, 'parameters', i], undefined) }, '×')))),
      h('form', { class: 'add-row', onsubmit: (e) => {
        e.preventDefault();
        const name = e.target.elements.pname.value.trim();
        const type = e.target.elements.ptype.value;
        if (/^[A-Za-z][A-Za-z0-9_-]*$/.test(name)) commit([...path, 'parameters'], [...setplay.parameters, { name, type }]);
      } }, h('input', { name: 'pname', placeholder: 'parameter', 'aria-label': 'New parameter name' }),
      h('select', { name: 'ptype', 'aria-label': 'Parameter type' }, vocabulary.paramTypes.map((t) => h('option', { value: t }, t))),
      h('button', { class: 'small', type: 'submit' }, 'Add')),
      optionalCondition([...path, 'abortCond'], setplay.abortCond, st, roleNames(setplay), 'Abort condition'));
  }

  function render() {
    const st = store.getState();
    const sp = st.selection.setplay;
    const setplay = st.model?.setplays?.[sp];
    if (!setplay) {
      replaceChildrenKeepingFocus(root, [h('p', { class: 'muted' }, st.model ? 'No setplay in this file.' : 'Open a setplay from the library.')]);
      return;
    }
    const roles = roleNames(setplay);
    const stepIndex = Math.min(st.selection.step, setplay.steps.length - 1);
    const step = setplay.steps[stepIndex];
    const base = ['setplays', sp];
    const parts = [setplayEditor(base, setplay, st)];
    if (step) {
      const spath = [...base, 'steps', stepIndex];
      parts.push(stepEditor(spath, step, setplay, st, roles));
      const t = st.selection.transition != null ? step.transitions[st.selection.transition] : null;
      if (t) parts.push(transitionEditor([...spath, 'transitions', st.selection.transition], t, setplay.steps, st, roles));
      else if (step.transitions.length) {
        parts.push(h('section', { class: 'card' }, h('h3', {}, 'Transitions'),
          step.transitions.map((tr, k) => h('button', { class: 'link block', onclick: () => store.dispatch({ effects: setSelection.of({ transition: k }) }) },
            tr.kind === 'nextStep' ? `→ step ${tr.nextStep}` : tr.kind, tr.condition ? h('span', { class: 'muted' }, ` when ${tr.condition.cond}`) : null))));
      }
    }
    if (st.selection.item?.type === 'region') {
      const region = getAt(st.model, st.selection.item.path);
      if (region) parts.push(h('section', { class: 'card' }, h('h3', {}, 'Selected region'), regionEditor(st.selection.item.path, region, st)));
    }
    replaceChildrenKeepingFocus(root, parts);
  }

  const scheduleRender = idleScheduler(render);
  store.subscribe((st, prev) => {
    if (st.model !== prev.model || st.selection !== prev.selection || st.profiles !== prev.profiles) scheduleRender();
  });
  render();
  return { render };
}
