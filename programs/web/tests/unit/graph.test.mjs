// Issue 26: a step-graph pill cut a condition at its first token.
import test from 'node:test';
import assert from 'node:assert/strict';
import { conditionSummary } from '../../src/graph.js';

test('a pill too short for a condition shows every operand and player, shortened alike', () => {
  const and = '(and (bowner :players receiver) (canShoot :players receiver))';
  const both = conditionSummary(and, { cond: 'and', span: [0, and.length], operands: [{ cond: 'bowner', players: [{ role: 'receiver' }] }, { cond: 'canShoot', players: [{ role: 'receiver' }] }] });
  assert.match(both, /^bowner ∧ can/);
  assert.ok(both.length <= 18, both);
  const pass = '(canPassPl :from cornerP :to receiver)';
  const cut = conditionSummary(pass, { cond: 'canPassPl', span: [0, pass.length], players: [{ role: 'cornerP' }], to: [{ role: 'receiver' }] });
  assert.equal(cut.split(' ').length, 3, cut);
  assert.equal(conditionSummary('(playm ck_our)', { cond: 'playm', span: [0, 14], playMode: 'ck_our' }), 'playm ck_our');
});
