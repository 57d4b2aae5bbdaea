// Helpers over the JSON form of the model (docs/json.md): paths, immutable updates,
// span mapping, node kinds, and the geometry the field view draws.
import { offsetMap, byteLength } from './utf8.js';

// ------------------------------------------------------------------ paths and updates
export function getAt(root, path) {
  let node = root;
  for (const key of path) {
    if (node == null) return undefined;
    node = node[key];
  }
  return node;
}

// Returns a copy of `root` with the value at `path` replaced; untouched branches are shared.
export function setAt(root, path, value) {
  if (path.length === 0) return value;
  const [key, ...rest] = path;
  const child = root == null ? undefined : root[key];
  const updated = setAt(child, rest, value);
  if (Array.isArray(root)) {
    const copy = root.slice();
    copy[key] = updated;
    return copy;
  }
  return { ...root, [key]: updated };
}

export function samePath(a, b) {
  if (!a || !b || a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

export function isPrefix(prefix, path) {
  if (!prefix || !path || prefix.length > path.length) return false;
  for (let i = 0; i < prefix.length; i++) if (prefix[i] !== path[i]) return false;
  return true;
}

// ------------------------------------------------------------------------ node kinds
// The KIND that POST /api/format takes for a node, told from the node's own fields.
export function kindOfNode(node) {
  if (!node || typeof node !== 'object' || Array.isArray(node)) return null;
  if (typeof node.cond === 'string') return 'condition';
  if (typeof node.action === 'string') return 'action';
  if (typeof node.region === 'string') return 'region';
  if (typeof node.point === 'string') return 'point';
  if (Array.isArray(node.steps)) return 'setplay';
  if (Array.isArray(node.participants)) return 'step';
  if (Array.isArray(node.directives) && typeof node.kind === 'string') return 'transition';
  if (Array.isArray(node.actions) && (node.kind === 'do' || node.kind === 'dont')) return 'directive';
  if (node.player && typeof node.player === 'object' && !('object' in node)) return 'participant';
  if (typeof node.role === 'string' || typeof node.team === 'string') return 'player';
  return null;
}

// --------------------------------------------------------------------- span mapping
// Converts text changes ({from, to, insert} in string indices of `oldText`) to byte edits.
export function byteEdits(oldText, changes) {
  const map = offsetMap(oldText);
  return changes.map((c) => ({
    from: map.toByte(c.from),
    to: map.toByte(c.to),
    length: byteLength(c.insert),
  }));
}

// Maps one byte position through sorted, non-overlapping byte edits. A node's begin
// (side -1) moves past text inserted right at it and sticks to the start of text that
// replaced it; a node's end (side 1) stays before text inserted right at it and moves to
// the end of text that replaced it.
export function mapBytePosition(pos, edits, side) {
  let delta = 0;
  for (const e of edits) {
    if (pos < e.from) break;
    if (e.from === e.to && pos === e.from) {
      if (side < 0) delta += e.length;
      break;
    }
    if (pos === e.from) break;
    if (pos >= e.to) { delta += e.length - (e.to - e.from); continue; }
    return side < 0 ? e.from + delta : e.from + delta + e.length;
  }
  return pos + delta;
}

// A span the editor cannot vouch for: [0, 0], the form's "never text" (an edit cut
// through it); the next parse gives it back.
export const UNKNOWN_SPAN = Object.freeze([0, 0]);

// True when a byte position lies strictly inside text an edit replaced: what stood there
// is gone, so no offset in the new text belongs to it.
function insideReplaced(pos, edits) {
  for (const e of edits) {
    if (pos <= e.from) return false;
    if (pos < e.to) return true;
  }
  return false;
}

// Deep copy of a model value with every `span` mapped through the edits. A span with an
// end inside replaced text becomes unknown (a node the edit rewrote or cut through).
export function mapSpans(value, edits) {
  if (edits.length === 0) return value;
  if (Array.isArray(value)) return value.map((v) => mapSpans(v, edits));
  if (value && typeof value === 'object') {
    const out = {};
    for (const key of Object.keys(value)) {
      const v = value[key];
      if (key === 'span' && Array.isArray(v) && v.length === 2) {
        if (v[0] === 0 && v[1] === 0) { out.span = v; continue; } // never text, or unknown
        if (insideReplaced(v[0], edits) || insideReplaced(v[1], edits)) { out.span = UNKNOWN_SPAN; continue; }
        const begin = mapBytePosition(v[0], edits, -1);
        const end = Math.max(begin, mapBytePosition(v[1], edits, 1));
        out.span = [begin, end];
      } else {
        out[key] = mapSpans(v, edits);
      }
    }
    return out;
  }
  return value;
}

// ------------------------------------------------------------------------ lookups
export function setplayAt(doc, index) {
  return doc && doc.setplays ? doc.setplays[index] : undefined;
}

export function stepIndexById(setplay, id) {
  if (!setplay) return -1;
  return setplay.steps.findIndex((s) => s.id === id);
}

export function roleNames(setplay) {
  if (!setplay) return [];
  return setplay.players.filter((p) => typeof p.role === 'string').map((p) => p.role);
}

export function playerLabel(player) {
  if (!player) return '?';
  if (typeof player.role === 'string') return player.role;
  return `${player.team === 'opp' ? 'opp' : 'our'} ${player.number === 0 ? 'all' : player.number}`;
}

export function samePlayer(a, b) {
  if (!a || !b) return false;
  if (typeof a.role === 'string' || typeof b.role === 'string') return a.role === b.role;
  return a.team === b.team && a.number === b.number;
}

// The innermost node (with a kind) whose span contains the byte offset, as a path.
export function nodePathAtByte(doc, byte) {
  let best = null;
  const visit = (value, path) => {
    if (Array.isArray(value)) { value.forEach((v, i) => visit(v, [...path, i])); return; }
    if (!value || typeof value !== 'object') return;
    if (Array.isArray(value.span) && kindOfNode(value)) {
      if (!(value.span[0] <= byte && byte <= value.span[1])) return;
      best = path;
    }
    for (const key of Object.keys(value)) if (key !== 'span') visit(value[key], [...path, key]);
  };
  visit(doc, []);
  return best;
}

// ------------------------------------------------------------------------ geometry
export function num(value) {
  return typeof value === 'number' ? value : null;
}

// Resolves a point to {x, y} in field metres, or null when it depends on a value the
// editor does not know (a parameter without a value).
export function pointXY(point, ctx, depth = 0) {
  if (!point || depth > 32) return null;
  switch (point.point) {
    case 'xy': {
      const x = num(point.x), y = num(point.y);
      return x === null || y === null ? null : { x, y };
    }
    case 'ball': return ctx.ball || null;
    case 'player': return ctx.positionOf ? ctx.positionOf(point.player, depth + 1) : null;
    case 'rel': {
      const o = pointXY(point.origin, ctx, depth + 1);
      const x = num(point.x), y = num(point.y);
      return o && x !== null && y !== null ? { x: o.x + x, y: o.y + y } : null;
    }
    case 'var': return point.value ? pointXY(point.value, ctx, depth + 1) : null;
    case 'arith': {
      const a = pointXY(point.lhs, ctx, depth + 1), b = pointXY(point.rhs, ctx, depth + 1);
      if (!a || !b) return null;
      switch (point.op) {
        case '+': return { x: a.x + b.x, y: a.y + b.y };
        case '-': return { x: a.x - b.x, y: a.y - b.y };
        case '*': return { x: a.x * b.x, y: a.y * b.y };
        case '/': return { x: b.x ? a.x / b.x : 0, y: b.y ? a.y / b.y : 0 };
        default: return null;
      }
    }
    default: return null;
  }
}

export function namedRegion(profile, name) {
  if (!profile) return null;
  const alias = (profile.aliases || []).find((a) => a.alias === name);
  const canonical = alias ? alias.canonical : name;
  return (profile.namedRegions || []).find((r) => r.name === canonical) || null;
}

// A drawable shape for a region: point | polygon | arc | unknown.
export function regionShape(region, ctx, depth = 0) {
  if (!region || depth > 32) return { shape: 'unknown' };
  switch (region.region) {
    case 'point': {
      const p = pointXY(region.point, ctx, depth + 1);
      return p ? { shape: 'point', x: p.x, y: p.y } : { shape: 'unknown' };
    }
    case 'named': {
      const geo = namedRegion(ctx.profile, region.name);
      if (!geo) return { shape: 'unknown', name: region.name };
      return { shape: 'polygon', points: geo.polygon.map(([x, y]) => ({ x, y })), name: region.name };
    }
    case 'var': return region.value ? regionShape(region.value, ctx, depth + 1) : { shape: 'unknown', name: region.name };
    case 'rec': {
      const [a, b] = (region.points || []).map((p) => pointXY(p, ctx, depth + 1));
      if (!a || !b) return { shape: 'unknown' };
      return { shape: 'polygon', rect: true, points: [
        { x: a.x, y: a.y }, { x: b.x, y: a.y }, { x: b.x, y: b.y }, { x: a.x, y: b.y }] };
    }
    case 'triang': {
      const pts = (region.points || []).map((p) => pointXY(p, ctx, depth + 1));
      if (pts.length !== 3 || pts.some((p) => !p)) return { shape: 'unknown' };
      return { shape: 'polygon', points: pts };
    }
    case 'arc': {
      const c = pointXY(region.center, ctx, depth + 1);
      const r0 = num(region.radiusSmall), r1 = num(region.radiusLarge);
      const a0 = num(region.angleBegin), span = num(region.angleSpan);
      if (!c || r0 === null || r1 === null || a0 === null || span === null) return { shape: 'unknown' };
      return { shape: 'arc', cx: c.x, cy: c.y, r0, r1, a0, span };
    }
    default: return { shape: 'unknown', name: region.name };
  }
}

export function shapeCenter(shape) {
  if (!shape) return null;
  if (shape.shape === 'point') return { x: shape.x, y: shape.y };
  if (shape.shape === 'polygon') {
    const n = shape.points.length;
    return { x: shape.points.reduce((s, p) => s + p.x, 0) / n, y: shape.points.reduce((s, p) => s + p.y, 0) / n };
  }
  if (shape.shape === 'arc') {
    const r = (shape.r0 + shape.r1) / 2, a = ((shape.a0 + shape.span / 2) * Math.PI) / 180;
    return { x: shape.cx + r * Math.cos(a), y: shape.cy + r * Math.sin(a) };
  }
  return null;
}

// Positions of the setplay's players in one step: a participant's `at`, or where the
// player stood in the nearest earlier step that placed it.
export function stepPositions(setplay, stepIndex, ctx) {
  const positions = new Map();
  if (!setplay) return positions;
  const order = [];
  for (let i = 0; i <= stepIndex && i < setplay.steps.length; i++) order.push(i);
  const keyOf = (p) => (typeof p.role === 'string' ? 'role:' + p.role : `${p.team}:${p.number}`);
  const local = { ...ctx, positionOf: (player) => positions.get(keyOf(player)) || null };
  for (const i of order) {
    for (const part of setplay.steps[i].participants) {
      if (!part.at) continue;
      const c = shapeCenter(regionShape(part.at, local));
      if (c) positions.set(keyOf(part.player), c);
    }
  }
  return positions;
}

export function positionKey(player) {
  return typeof player.role === 'string' ? 'role:' + player.role : `${player.team}:${player.number}`;
}

export function roundTo(value, step) {
  const r = Math.round(value / step) * step;
  return Number(r.toFixed(6)) + 0; // no -0, no binary tails
}
