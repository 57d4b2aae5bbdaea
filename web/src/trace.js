// The preview trace as the engine streams it (docs/preview.md): a header, one frame
// per cycle, events, a summary. The buffer only grows; the player reads it by cycle.
// Frame readers accept the shapes {x, y} and [x, y] for positions.

const xyOf = (v) => (Array.isArray(v) ? { x: v[0], y: v[1] } : v && typeof v === 'object' ? { x: v.x, y: v.y } : null);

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

  // Role names by our player number, from the header (or the summary when it came).
  roleByNumber() {
    const map = new Map();
    const roles = this.header?.roles || this.summary?.roles;
    if (Array.isArray(roles)) {
      for (const r of roles) {
        if (Array.isArray(r)) map.set(r[1], r[0]);
        else if (r && typeof r === 'object') map.set(r.number ?? r.player, r.role ?? r.name);
      }
    } else if (roles && typeof roles === 'object') {
      for (const [role, number] of Object.entries(roles)) map.set(number, role);
    }
    return map;
  }

  // The frame as the field draws it: players of both teams and the ball.
  frameView(index) {
    const f = this.frames[index];
    if (!f) return null;
    const roles = this.roleByNumber();
    const players = [];
    const push = (p, team) => {
      const pos = xyOf(p.pos || p.position || p);
      if (!pos || typeof pos.x !== 'number') return;
      const number = p.number ?? p.unum;
      players.push({ team, number, x: pos.x, y: pos.y, role: p.role || (team === 'our' ? roles.get(number) : undefined), lead: !!p.lead, belief: p.belief || null });
    };
    if (Array.isArray(f.players)) for (const p of f.players) push(p, p.team === 'opp' || p.side === 'opp' ? 'opp' : 'our');
    for (const p of f.our || f.ours || []) push(p, 'our');
    for (const p of f.opp || f.opponents || f.theirs || []) push(p, 'opp');
    const lead = f.lead ?? f.leadPlayer;
    if (lead != null) for (const p of players) if (p.team === 'our' && (p.number === lead || p.role === lead)) p.lead = true;
    // A robot of ours whose belief (step, awaited step, lead) is not the lead player's:
    // it missed or has not yet heard a team message (docs/preview.md, "Team messages").
    const leader = players.find((p) => p.lead && p.belief);
    for (const p of players) p.astray = !!(leader && p.belief && p !== leader && beliefDiffers(p.belief, leader.belief));
    return { cycle: f.cycle ?? index, ball: xyOf(f.ball?.pos || f.ball), players, step: f.step, raw: f };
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

  // Truth of each condition over time: frames may carry `conditions`; every fired
  // transition carries the report of its condition tree (name, value, operands).
  conditionSeries() {
    const series = new Map();
    const put = (name, index, value) => {
      if (!series.has(name)) series.set(name, []);
      series.get(name)[index] = !!value;
    };
    this.frames.forEach((f, i) => {
      const conds = f.conditions || f.conds;
      if (!conds) return;
      const entries = Array.isArray(conds) ? conds.map((c) => [c.name ?? c.cond, c.value]) : Object.entries(conds);
      for (const [name, value] of entries) put(name, i, value);
    });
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

  frameIndexAt(cycle) {
    const i = this.frames.findIndex((f, k) => (f.cycle ?? k) >= cycle);
    return i < 0 ? Math.max(0, this.frames.length - 1) : i;
  }

  messages(index = Infinity) {
    const cycle = index === Infinity ? Infinity : this.cycleOf(index);
    const out = [];
    for (const e of this.events) {
      if ((e.cycle ?? 0) > cycle) continue;
      if (eventName(e) === 'message') out.push({ cycle: e.cycle, text: e.text ?? e.message, sender: e.sender });
    }
    if (!out.length && this.summary?.messages && index === Infinity) {
      for (const m of this.summary.messages) out.push({ cycle: null, text: m });
    }
    return out;
  }
}

function beliefDiffers(a, b) {
  return (a.step ?? null) !== (b.step ?? null) || (a.awaited ?? null) !== (b.awaited ?? null) ||
    a.lead !== b.lead || a.phase !== b.phase;
}

export function eventName(e) {
  return e.event ?? e.what ?? e.kind;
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
