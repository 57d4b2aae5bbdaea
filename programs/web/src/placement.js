// Where things go on the field when the user did not say: a new player or opponent lands
// on a free spot, never on the kicker or the ball; and which of several overlapping
// things a click picks. Pure functions of field metres, tested without a DOM.

// The spot nearest `preferred` (on a 0.5 m grid, searched in rings) that keeps `gap`
// metres from every occupied point and stays inside the lines.
export function freeSpot(preferred, occupied, { gap, halfLength, halfWidth }) {
  const snap = (v) => Math.round(v * 2) / 2 + 0;
  const inside = (p) => Math.abs(p.x) <= halfLength - gap / 2 && Math.abs(p.y) <= halfWidth - gap / 2;
  const free = (p) => inside(p) && occupied.every((o) => Math.hypot(o.x - p.x, o.y - p.y) >= gap);
  const start = { x: snap(preferred.x), y: snap(preferred.y) };
  if (free(start)) return start;
  const stepOut = Math.max(0.5, gap / 2);
  const rings = Math.ceil(Math.hypot(halfLength, halfWidth) * 2 / stepOut);
  for (let ring = 1; ring <= rings; ring++) {
    const radius = ring * stepOut;
    const count = Math.max(8, Math.round((2 * Math.PI * radius) / stepOut));
    for (let k = 0; k < count; k++) {
      const angle = (2 * Math.PI * k) / count;
      const p = { x: snap(start.x + radius * Math.cos(angle)), y: snap(start.y + radius * Math.sin(angle)) };
      if (free(p)) return p;
    }
  }
  return start;  // a field full to the last spot: the user moves it
}

// What a click picks among the things under the pointer: handles first (small, and only
// shown for the selected region), then players of ours, opponents, the ball, regions.
export const PICK_ORDER = ['handle', 'participant', 'opponent', 'ball', 'region'];

export function pickOrder(candidates) {
  return candidates.slice().sort((a, b) => PICK_ORDER.indexOf(a.kind) - PICK_ORDER.indexOf(b.kind));
}

// A click at the same place as the last one, on the same things, picks the next of them.
export function createPicker({ radius = 4 } = {}) {
  let last = null;  // {x, y, keys, index}
  return (x, y, candidates) => {
    const ordered = pickOrder(candidates);
    if (!ordered.length) { last = null; return null; }
    const keys = ordered.map((c) => c.key).join('|');
    const again = last && last.keys === keys && Math.hypot(last.x - x, last.y - y) <= radius;
    const index = again ? (last.index + 1) % ordered.length : 0;
    last = { x, y, keys, index };
    return ordered[index];
  };
}
