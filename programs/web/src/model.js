// Helpers over the JSON form of the model (docs/json.md): paths, immutable updates,
// span mapping, node kinds.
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

// ------------------------------------------------------------------------ numbers
// Points and regions are resolved by core on the server (geometry.js), never here.
export function roundTo(value, step) {
  const r = Math.round(value / step) * step;
  return Number(r.toFixed(6)) + 0; // no -0, no binary tails
}
