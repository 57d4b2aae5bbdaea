// The Evaluate panel names causes as the CLI's table does (eval::describe, docs/eval.md).
import test from 'node:test';
import assert from 'node:assert/strict';
import { describeFailure } from '../../src/evaluate.js';

test('causes read as in setplay eval\'s table', () => {
  assert.equal(describeFailure({ cause: 'ballLost', step: 0, detail: 'tackle' }), 'ballLost (tackle) in step 0');
  assert.equal(describeFailure({ cause: 'abortTime', step: 1, detail: '' }), 'abortTime in step 1');
  assert.equal(describeFailure({ cause: 'timeout', step: null, detail: '' }), 'timeout before step 0');
  assert.equal(describeFailure({ cause: 'error', step: null, detail: 'no player for role x' }), 'error: no player for role x');
});
