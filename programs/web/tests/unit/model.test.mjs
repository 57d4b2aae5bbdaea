import test from 'node:test';
import assert from 'node:assert/strict';
import {
  mapBytePosition, mapSpans, kindOfNode, nodePathAtByte, getAt, setAt,
} from '../../src/model.js';
import { smallDocument } from './helpers.mjs';

test('positions map through edits by side', () => {
  const edits = [{ from: 10, to: 14, length: 2 }, { from: 20, to: 20, length: 3 }];
  const cases = [
    [5, -1, 5], [10, -1, 10], [12, -1, 10], [12, 1, 12], [14, 1, 12], [15, -1, 13],
    [20, -1, 21], [20, 1, 18], [25, 1, 26],
  ];
  for (const [pos, side, expected] of cases) assert.equal(mapBytePosition(pos, edits, side), expected, `${pos}/${side}`);
});

test('mapSpans leaves never-text spans alone', () => {
  const out = mapSpans({ a: { span: [0, 0] }, b: [{ span: [5, 9] }] }, [{ from: 0, to: 1, length: 3 }]);
  assert.deepEqual(out.a.span, [0, 0]);
  assert.deepEqual(out.b[0].span, [7, 11]);
});

test('kinds come from the node fields', () => {
  const cases = [
    [{ cond: 'true' }, 'condition'], [{ action: 'hold' }, 'action'], [{ region: 'named', name: 'field' }, 'region'],
    [{ point: 'ball' }, 'point'], [{ steps: [], players: [] }, 'setplay'], [{ id: 0, participants: [] }, 'step'],
    [{ kind: 'finish', directives: [] }, 'transition'], [{ kind: 'do', players: [], actions: [] }, 'directive'],
    [{ player: { role: 'r' } }, 'participant'], [{ role: 'r' }, 'player'], [{ team: 'opp', number: 3 }, 'player'],
    [{ object: 'ball' }, null], [null, null],
  ];
  for (const [node, kind] of cases) assert.equal(kindOfNode(node), kind, JSON.stringify(node));
});

test('nodePathAtByte finds the innermost node', () => {
  const { text, model } = smallDocument();
  const at = Buffer.byteLength(text.slice(0, text.indexOf(':x 3'))) + 1;
  assert.deepEqual(nodePathAtByte(model, at), ['setplays', 0, 'steps', 0, 'participants', 1, 'at', 'point']);
});

test('setAt shares untouched branches', () => {
  const root = { a: { b: 1 }, c: [1, 2] };
  const out = setAt(root, ['c', 1], 5);
  assert.equal(out.a, root.a);
  assert.deepEqual(getAt(out, ['c']), [1, 5]);
  assert.deepEqual(root.c, [1, 2]);
});

test('mapSpans: a span cut by replaced text becomes unknown, its ancestors map exactly', () => {
  const model = { span: [0, 30], a: { span: [5, 10], b: { span: [6, 8] } }, c: { span: [8, 20] }, d: { span: [22, 25] } };
  const out = mapSpans(model, [{ from: 5, to: 10, length: 3 }]);
  assert.deepEqual(out.span, [0, 28]);
  assert.deepEqual(out.a.span, [5, 8], 'the replaced node covers its new text');
  assert.deepEqual(out.a.b.span, [0, 0], 'a node inside the replaced text is unknown');
  assert.deepEqual(out.c.span, [0, 0], 'a node cut through is unknown');
  assert.deepEqual(out.d.span, [20, 23]);
});
