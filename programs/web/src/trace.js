// The preview trace as the engine streams it (docs/preview.md, "The trace"), a real
// trial's too: a header, one frame per cycle, events, a summary. The buffer only grows;
// the player reads it by cycle. It reads the fields the engine writes, and no others.

const xyOf = (v) => (v && typeof v === 'object' && typeof v.x === 'number' ? { x: v.x, y: v.y } : null);

export class TraceBuffer {
  constructor() {
    this.lines = [];     // every line in arrival order, as received (for export)
    this.header = null;
    this.frames = [];
    this.events = [];
    this.summary = null;
    this.error = null;
  }

  add(kind, data) {
    this.lines.push(data);
    if (kind === 'header') this.header = data;
    else if (kind === 'frame') this.frames.push(data);
    else if (kind === 'event') this.events.push(data);
    else if (kind === 'summary') this.summary = data;
    else if (kind === 'error') this.error = data;
  }

  toJSONL() {
    return this.lines.map((l) => JSON.stringify(l)).join('\n') + (this.lines.length ? '\n' : '');
  }

  // Role names by our player number, from the header (or the summary when it came):
  // both write {role: number}.
  roleByNumber() {
    const map = new Map();
    const roles = this.header?.roles || this.summary?.roles;
    if (roles && typeof roles === 'object') for (const [role, number] of Object.entries(roles)) map.set(number, role);
    return map;
  }

  // The frame as the field draws it: players of both teams and the ball.
  frameView(index) {
    const f = this.frames[index];
    if (!f) return null;
    const roles = this.roleByNumber();
    const players = [];
    for (const p of f.players || []) {
      if (typeof p.x !== 'number') continue;
      const team = p.team === 'opp' ? 'opp' : 'our';
      players.push({ team, number: p.number, x: p.x, y: p.y, role: p.role || (team === 'our' ? roles.get(p.number) : undefined), lead: false, belief: p.belief || null });
    }
    // The frame's lead player: a number, 0 when there is none.
    if (f.lead) for (const p of players) if (p.team === 'our' && p.number === f.lead) p.lead = true;
    // A robot of ours whose belief (step, awaited step, lead) is not the lead player's:
    // it missed or has not yet heard a team message (docs/preview.md, "Team messages").
    const leader = players.find((p) => p.lead && p.belief);
    for (const p of players) p.astray = !!(leader && p.belief && p !== leader && beliefDiffers(p.belief, leader.belief));
    return { cycle: f.cycle ?? index, ball: xyOf(f.ball), players, step: f.step, raw: f };
  }

  cycleOf(index) {
    const f = this.frames[index];
    return f ? (f.cycle ?? index) : 0;
  }

  // Index of the first frame after `index` at or past the next event's cycle.
  nextEventIndex(index) {
    const cycle = this.cycleOf(index);
    const next = this.events.find((e) => (e.cycle ?? 0) > cycle);
    if (!next) return null;
    const i = this.frames.findIndex((f, k) => (f.cycle ?? k) >= next.cycle);
    return i >= 0 ? i : null;
  }

  eventsUpTo(index) {
    const cycle = this.cycleOf(index);
    return this.events.filter((e) => (e.cycle ?? 0) <= cycle);
  }

  // The step active at a frame: the frame says it, or the last step event before it.
  activeStep(index) {
    const f = this.frames[index];
    if (f && f.step !== undefined) return f.step;
    let step = null;
    for (const e of this.eventsUpTo(index)) if (eventName(e) === 'step_entered') step = e.step ?? step;
    return step;
  }

  lastFired(index) {
    const events = this.eventsUpTo(index);
    for (let i = events.length - 1; i >= 0; i--) if (eventName(events[i]) === 'transition_fired') return events[i];
    return null;
  }

  // Truth of each condition over time, by its path (docs/preview.md, "The trace"):
  // path -> one entry per frame, true, false, or undefined where the engine did not
  // evaluate it that cycle. Paths come in the setplay's order (abortCond, then each
  // step: its own condition, then its transitions, every node before its operands).
  // A trace without condition truth in its frames falls back to the fired transitions'
  // reports, each at its firing cycle.
  conditionSeries() {
    const series = new Map();
    const put = (name, index, value) => {
      if (!series.has(name)) series.set(name, []);
      series.get(name)[index] = !!value;
    };
    this.frames.forEach((f, i) => {
      const conds = f.conditions;
      if (conds && typeof conds === 'object') for (const [path, value] of Object.entries(conds)) put(path, i, value);
    });
    if (series.size) return new Map([...series].sort((a, b) => comparePaths(a[0], b[0])));
    for (const e of this.events) {
      if (eventName(e) !== 'transition_fired' || !e.condition) continue;
      const i = this.frameIndexAt(e.cycle ?? 0);
      const walk = (report, prefix) => {
        const name = prefix ? `${prefix} › ${report.cond}` : `step ${e.step}: ${report.cond}`;
        put(name, i, report.value);
        (report.operands || []).forEach((o) => walk(o, name));
      };
      walk(e.condition, '');
    }
    return series;
  }

  // The cycle the outcome was decided in: the abort, the finish transition, else the
  // last cycle (a timeout); null before the summary came.
  outcomeCycle() {
    if (!this.summary) return null;
    const decisive = this.events.find((e) => eventName(e) === 'abort' || (eventName(e) === 'transition_fired' && e.kind === 'finish'));
    if (decisive && this.summary.outcome !== 'error') return decisive.cycle ?? 0;
    return this.summary.cycles ?? this.cycleOf(this.frames.length - 1);
  }

  // The ball's path from the first frame up to frame `index`, as runs of points (at most
  // `limit` points in all, evenly thinned, the last one always kept): a run ends where the
  // ball was put somewhere (a goal, a ball out), more than `jump` metres a cycle.
  ballTrail(index, limit = 400, jump = 5) {
    const last = Math.min(index, this.frames.length - 1);
    const every = Math.max(1, Math.ceil((last + 1) / limit));
    const runs = [];
    let run = [];
    let previous = null;
    const take = (i) => {
      const b = xyOf(this.frames[i].ball);
      if (!b) return;
      const cycles = previous ? Math.max(1, this.cycleOf(i) - this.cycleOf(previous.i)) : 1;
      if (previous && Math.hypot(b.x - previous.b.x, b.y - previous.b.y) > jump * cycles) {
        if (run.length > 1) runs.push(run);
        run = [];
      }
      run.push({ x: b.x, y: b.y });
      previous = { i, b };
    };
    for (let i = 0; i <= last; i += every) take(i);
    if (last >= 0 && last % every !== 0) take(last);
    if (run.length) runs.push(run);
    return runs;
  }

  frameIndexAt(cycle) {
    const i = this.frames.findIndex((f, k) => (f.cycle ?? k) >= cycle);
    return i < 0 ? Math.max(0, this.frames.length - 1) : i;
  }

  messages(index = Infinity) {
    const cycle = index === Infinity ? Infinity : this.cycleOf(index);
    const out = [];
    for (const e of this.events) {
      if ((e.cycle ?? 0) > cycle) continue;
      if (eventName(e) === 'message') out.push({ cycle: e.cycle, text: e.text, sender: e.sender });
    }
    if (!out.length && this.summary?.messages && index === Infinity) {
      for (const m of this.summary.messages) out.push({ cycle: null, text: m });
    }
    return out;
  }
}

// Runs of equal values: [{from, to, value}] over frame indices (to inclusive);
// undefined entries (not evaluated) end a run and start none.
export function truthBands(values) {
  const bands = [];
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    if (v === undefined) continue;
    const last = bands[bands.length - 1];
    if (last && last.value === v && last.to === i - 1) last.to = i;
    else bands.push({ from: i, to: i, value: v });
  }
  return bands;
}

// Condition paths in the setplay's order: abortCond first, then by step, the step's own
// condition before its transitions, a node before its operands, numbers as numbers.
export function comparePaths(a, b) {
  // abortCond -> [-1, ...]; stepN -> [N, -1, ...] (its own condition); stepN.tK -> [N, K, ...].
  const key = (p) => {
    const parts = p.split('.');
    const head = parts[0] === 'abortCond' ? [-1] : [Number(/^step(\d+)$/.exec(parts[0])?.[1] ?? 0)];
    if (parts[0] !== 'abortCond' && !/^t\d+$/.test(parts[1] || '')) head.push(-1);
    return head.concat(parts.slice(1).map((part) => Number(part.replace(/^t/, ''))));
  };
  const ka = key(a), kb = key(b);
  for (let i = 0; i < Math.max(ka.length, kb.length); i++) {
    if (ka[i] === undefined) return -1;
    if (kb[i] === undefined) return 1;
    if (ka[i] !== kb[i]) return ka[i] - kb[i];
  }
  return 0;
}

// The condition node a path names in a setplay of the model (GET/POST /api/parse's
// JSON): { node, depth } or null.
export function conditionAt(setplay, path) {
  if (!setplay) return null;
  const parts = path.split('.');
  let node = null;
  let rest;
  if (parts[0] === 'abortCond') { node = setplay.abortCond; rest = parts.slice(1); }
  else {
    const m = /^step(\d+)$/.exec(parts[0]);
    if (!m) return null;
    const step = (setplay.steps || []).find((s) => s.id === Number(m[1]));
    if (!step) return null;
    const t = /^t(\d+)$/.exec(parts[1] || '');
    if (t) { node = step.transitions?.[Number(t[1])]?.condition; rest = parts.slice(2); }
    else { node = step.condition; rest = parts.slice(1); }
  }
  for (const k of rest) node = node?.operands?.[Number(k)];
  return node ? { node, depth: rest.length } : null;
}

function beliefDiffers(a, b) {
  return (a.step ?? null) !== (b.step ?? null) || (a.awaited ?? null) !== (b.awaited ?? null) ||
    a.lead !== b.lead || a.phase !== b.phase;
}

// The event's name: one of GET /api/profiles' traceEvents (the engine's table).
export function eventName(e) {
  return e.event;
}

export function describeEvent(e) {
  switch (eventName(e)) {
    case 'step_entered': return `entered step ${e.step}`;
    case 'transition_fired': return `step ${e.step} → ${e.kind === 'nextStep' ? 'step ' + e.nextStep : e.kind}`;
    case 'message': return `<${e.text}>`;
    case 'goal': return `goal (${e.team})`;
    case 'ball_out': return `ball out → ${e.playMode}`;
    case 'abort': return `abort: ${e.reason || ''}`;
    case 'message_lost': return `<${e.text}> lost${e.player != null ? ' for ' + e.player : ''}`;
    case 'message_heard': return `${e.player} heard <${e.text}>${e.ignored ? ' (' + e.ignored + ')' : ''}`;
    case 'message_resent': return `<${e.text}> again`;
    case 'belief': return `${e.player} believes step ${e.belief?.step ?? '–'}${e.belief?.awaited != null ? ' → ' + e.belief.awaited : ''}`;
    default: return eventName(e) || 'event';
  }
}
