// The Evaluate panel names causes as the CLI's table does (eval::describe, docs/eval.md).
import test from 'node:test';
import assert from 'node:assert/strict';
import { describeFailure, cliTwin } from '../../src/evaluate.js';

test('causes read as in setplay eval\'s table', () => {
  assert.equal(describeFailure({ cause: 'ballLost', step: 0, detail: 'tackle' }), 'ballLost (tackle) in step 0');
  assert.equal(describeFailure({ cause: 'abortTime', step: 1, detail: '' }), 'abortTime in step 1');
  assert.equal(describeFailure({ cause: 'timeout', step: null, detail: '' }), 'timeout before step 0');
  assert.equal(describeFailure({ cause: 'error', step: null, detail: 'no player for role x' }), 'error: no player for role x');
});

// Issue 26 F14: the twin printed `setplay eval --trials 300`, with no file and no scenario.
test('the CLI twin names the file, the scenario the run used, the trials and the seed', () => {
  assert.equal(cliTwin({ fileName: 'thesis_corner.setplay', scenario: 'thesis_corner.scenario.json', trials: 300, seed: null }),
    'setplay eval thesis_corner.setplay --scenario thesis_corner.scenario.json --trials 300');
  assert.equal(cliTwin({ fileName: 'a b.setplay', scenario: 'default', trials: 20, seed: 7 }), "setplay eval 'a b.setplay' --trials 20 --seed 7");
  assert.equal(cliTwin({ fileName: null, scenario: 'request', trials: 5, seed: 0 }), 'setplay eval - --trials 5 --seed 0 < TEXT');
});
