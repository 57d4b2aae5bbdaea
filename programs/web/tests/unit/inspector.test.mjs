import test from 'node:test';
import assert from 'node:assert/strict';
import { conditionArguments } from '../../src/inspector.js';

// Rows in the shape GET /api/profiles sends (core's ConditionShape table).
const arg = (name, keyword, json, value, required) => ({ name, keyword, json, value, required });
const vocab = {
  playModes: ['bko', 'play_on'],
  compareSubjects: ['time', 'our_goals'],
  compareOps: ['<', '>'],
  conditions: [
    { name: 'ppos', summary: ':players L [:min N] [:max N] :region R', arguments: [
      arg('players', 'players', 'players', 'players', true), arg('min', 'min', 'min', 'count', false),
      arg('max', 'max', 'max', 'count', false), arg('region', 'region', 'region', 'region', true)] },
    { name: 'playm', summary: 'PLAY_MODE', arguments: [arg('playMode', '', 'playMode', 'playMode', true)] },
    { name: 'canPassPl', summary: ':from L :to L', arguments: [
      arg('from', 'from', 'players', 'players', true), arg('toPlayers', 'to', 'to', 'players', true)] },
    { name: 'and', summary: 'C C ...', arguments: [arg('operands', '', 'operands', 'conditions', false)] },
    { name: 'not', summary: 'C', arguments: [arg('operand', '', 'operands', 'condition', true)] },
    { name: 'compare', summary: 'SUBJECT OP N', arguments: [arg('comparison', '', 'subject', 'comparison', true)] },
  ],
  conditionExtension: { summary: '[:players L | :region R] [:type T]', arguments: [
    arg('players', 'players', 'players', 'players', false), arg('region', 'region', 'region', 'region', false),
    arg('type', 'type', 'type', 'word', false)] },
};

// A new node's arguments are core's choice (newNode, libs/core/tests/new_node_test.cpp);
// the forms read the rows to know what to show.
test('a condition form reads its row; an unknown head the extension row', () => {
  assert.equal(conditionArguments('ppos', vocab), vocab.conditions[0].arguments);
  assert.equal(conditionArguments('teamCond', vocab), vocab.conditionExtension.arguments);
  assert.deepEqual(conditionArguments('teamCond', { ...vocab, conditionExtension: null }), []);
});
