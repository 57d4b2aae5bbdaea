import test from 'node:test';
import assert from 'node:assert/strict';
import { defaultCondition, conditionArguments, defaultAction } from '../../src/inspector.js';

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
  conditionExtension: { summary: '[:players L] [:region R] [:type T]', arguments: [
    arg('players', 'players', 'players', 'players', false), arg('region', 'region', 'region', 'region', false),
    arg('type', 'type', 'type', 'word', false)] },
};

test('a new condition fills the required arguments of its row', () => {
  assert.deepEqual(defaultCondition('ppos', vocab, ['kicker']),
    { cond: 'ppos', players: [{ role: 'kicker' }], region: { region: 'named', name: 'field' } });
  assert.deepEqual(defaultCondition('playm', vocab, []), { cond: 'playm', playMode: 'play_on' });
  assert.deepEqual(defaultCondition('canPassPl', vocab, ['kicker', 'receiver']),
    { cond: 'canPassPl', players: [{ role: 'kicker' }], to: [{ role: 'receiver' }] });
});

test('and/or get two operands, not one, a comparison its three fields', () => {
  assert.equal(defaultCondition('and', vocab, []).operands.length, 2);
  assert.deepEqual(defaultCondition('not', vocab, []).operands, [{ cond: 'true' }]);
  assert.deepEqual(defaultCondition('compare', vocab, []), { cond: 'compare', subject: 'time', op: '>', value: 0 });
});

test('an unknown head takes the extension row, which requires nothing', () => {
  assert.equal(conditionArguments('teamCond', vocab), vocab.conditionExtension.arguments);
  assert.deepEqual(defaultCondition('teamCond', vocab, ['kicker']), { cond: 'teamCond' });
  assert.deepEqual(conditionArguments('teamCond', { ...vocab, conditionExtension: null }), []);
});

// Action rows as GET /api/profiles sends them (core's ActionShape table).
const actionArg = (name, keyword, json, value, required, either = false) => ({ name, keyword, json, value, required, either });
const actions = {
  bto: { name: 'bto', arguments: [actionArg('region', 'region', 'region', 'region', true, true),
    actionArg('players', 'players', 'players', 'players', true, true), actionArg('type', 'type', 'type', 'word', false)] },
  attentionTo: { name: 'attentionTo', arguments: [actionArg('objects', 'object', 'objects', 'objects', true, true),
    actionArg('region', 'region', 'region', 'region', true, true)] },
  pos: { name: 'pos', arguments: [actionArg('region', 'region', 'region', 'region', true)] },
  htype: { name: 'htype', arguments: [actionArg('value', '', 'value', 'number', true)] },
  seq: { name: 'seq', arguments: [actionArg('actions', '', 'actions', 'actions', true)] },
  hold: { name: 'hold', arguments: [] },
};

test('a new action fills its required arguments, one of a one-of group', () => {
  assert.deepEqual(defaultAction(actions.bto, ['receiver']), { action: 'bto', players: [{ role: 'receiver' }] });
  assert.deepEqual(defaultAction(actions.attentionTo, []), { action: 'attentionTo', objects: [{ object: 'ball' }] });
  assert.deepEqual(defaultAction(actions.pos, []), { action: 'pos', region: { region: 'point', point: { point: 'xy', x: 0, y: 0 } } });
  assert.deepEqual(defaultAction(actions.htype, []), { action: 'htype', value: 0 });
  assert.deepEqual(defaultAction(actions.seq, []), { action: 'seq', actions: [{ action: 'hold' }] });
  assert.deepEqual(defaultAction(actions.hold, []), { action: 'hold' });
});
