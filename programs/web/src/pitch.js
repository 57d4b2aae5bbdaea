// The pitch of a field profile, drawn alike for the setplay field and the formation
// editor: surround, stripes, lines, centre circle and spot, boxes and goals, from the
// profile table the server exports (GET /api/profiles).
import { s } from './dom.js';

// Draws into `g` and sets the svg's viewBox; `bench` adds that many units of room below
// the field. Returns the unit (1/105 of the length) that marks and labels scale with.
export function drawPitch(svg, g, profile, { bench = 0 } = {}) {
  const L = profile.length, W = profile.width;
  const unit = L / 105;
  const m = 6 * unit;
  const below = bench * unit;
  svg.setAttribute('viewBox', `${-L / 2 - m} ${-W / 2 - m} ${L + 2 * m} ${W + 2 * m + below}`);
  g.replaceChildren(s('rect', { x: -L / 2 - m, y: -W / 2 - m, width: L + 2 * m, height: W + 2 * m + below, class: 'surround' }));
  const stripes = 12;
  for (let i = 0; i < stripes; i++) {
    g.append(s('rect', { x: -L / 2 + (i * L) / stripes, y: -W / 2, width: L / stripes, height: W, class: i % 2 ? 'grass-a' : 'grass-b' }));
  }
  const line = { class: 'line', 'vector-effect': 'non-scaling-stroke' };
  g.append(s('rect', { x: -L / 2, y: -W / 2, width: L, height: W, ...line }));
  g.append(s('line', { x1: 0, y1: -W / 2, x2: 0, y2: W / 2, ...line }));
  g.append(s('circle', { cx: 0, cy: 0, r: profile.centerCircleRadius, ...line }));
  g.append(s('circle', { cx: 0, cy: 0, r: 0.35 * unit, class: 'spot' }));
  for (const side of [-1, 1]) {
    const gx = side * L / 2;
    const box = (len, wid) => s('rect', { x: side < 0 ? gx : gx - len, y: -wid / 2, width: len, height: wid, ...line });
    g.append(box(profile.penaltyAreaLength, profile.penaltyAreaWidth));
    g.append(box(profile.goalAreaLength, profile.goalAreaWidth));
    const depth = 2.2 * unit;
    g.append(s('rect', { x: side < 0 ? gx - depth : gx, y: -profile.goalWidth / 2, width: depth, height: profile.goalWidth, class: 'goal', 'vector-effect': 'non-scaling-stroke' }));
  }
  return unit;
}

// A pointer event's place in field metres (the svg's user space).
export function fieldPoint(svg, evt) {
  const m = svg.getScreenCTM();
  if (!m) return { x: 0, y: 0 };
  return screenToField(m.inverse(), evt);
}

// The same with the inverse screen transform already known (a drag reads it once).
export function screenToField(inverse, evt) {
  const p = new DOMPoint(evt.clientX, evt.clientY).matrixTransform(inverse);
  return { x: p.x, y: p.y };
}
