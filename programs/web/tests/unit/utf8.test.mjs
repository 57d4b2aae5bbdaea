import test from 'node:test';
import assert from 'node:assert/strict';
import { byteLength, OffsetMap, spanToRange } from '../../src/utf8.js';

test('byte length counts UTF-8 bytes', () => {
  const cases = [['', 0], ['abc', 3], ['é', 2], ['☺', 3], ['😀', 4], ['aé☺😀', 10]];
  for (const [text, bytes] of cases) assert.equal(byteLength(text), bytes, text);
});

test('offsets convert both ways around multi-byte characters', () => {
  const text = 'aé☺😀b';
  const map = new OffsetMap(text);
  // index: a=0 é=1 ☺=2 😀=3,4 b=5 ; bytes: a=0 é=1 ☺=3 😀=6 b=10 end=11
  const table = [[0, 0], [1, 1], [2, 3], [3, 6], [5, 10], [6, 11]];
  for (const [index, byte] of table) {
    assert.equal(map.toByte(index), byte, `toByte(${index})`);
    assert.equal(map.toIndex(byte), index, `toIndex(${byte})`);
  }
  // A byte inside a character maps to the character's start.
  assert.equal(map.toIndex(2), 1);
  assert.equal(map.toIndex(8), 3);
});

test('ASCII text maps one to one and clamps', () => {
  const map = new OffsetMap('hello');
  assert.equal(map.toIndex(3), 3);
  assert.equal(map.toByte(99), 5);
  assert.equal(map.toIndex(-1), 0);
});

test('spanToRange gives the string range of a byte span', () => {
  const text = '; é\n(pt :x 1)';
  const r = spanToRange(text, [5, 14]);
  assert.equal(text.slice(r.from, r.to), '(pt :x 1)');
});
