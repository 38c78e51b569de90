// How the panels write numbers (www/js/lab/format.js), in Node: fixed decimals, an exponent
// for readouts that would be rows of digits, no "-0.00", a turn on the spot named.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { LARGE, ON_THE_SPOT, SIGNIFICANT, fixed, kappaReadout, kappaText, shown } from '../../www/js/lab/format.js';

describe('readouts', () => {
  it('fixed decimals below LARGE', () => {
    assert.equal(fixed(1.53219, 2), '1.53');
    assert.equal(fixed(-2, 3), '-2.000');
    assert.equal(fixed(LARGE * 0.999, 1), '99900');
  });
  it(`at most SIGNIFICANT (${SIGNIFICANT}) digits: a large peak is not a row of decimals`, () => {
    assert.equal(fixed(10710.826, 3), '10711', 'beside 1.18e+5, found by a review');
    assert.equal(fixed(1234.5678, 3), '1234.6');
    assert.equal(fixed(123.4567, 3), '123.46');
    assert.equal(fixed(12.34567, 3), '12.346');
    assert.equal(fixed(-5290.79, 3), '-5290.8');
    assert.equal(fixed(0.000123, 3), '0.000');
    assert.equal(fixed(9999.96, 3), '10000', 'counted after rounding');
    assert.equal(fixed(99999.6, 3), '1.00e+5', 'rounding up to LARGE takes the exponent');
    assert.equal(fixed(999.9996, 3), '1000.0');
  });
  it('an exponent from LARGE on: z1 = -1414213560.37 m is read as -1.41e+9', () => {
    assert.equal(fixed(-1414213560.37, 2), '-1.41e+9');
    assert.equal(fixed(LARGE, 3), '1.00e+5');
    assert.equal(Number(fixed(-1414213560.37, 2)), -1.41e9, 'still a number to a parser');
  });
  it('a value that rounds to zero is never negative zero', () => {
    assert.equal(fixed(-0.0004, 3), '0.000');
    assert.equal(fixed(-0, 2), '0.00');
  });
  it('a value that is not finite is a dash', () => {
    assert.equal(fixed(NaN), '–');
    assert.equal(fixed(Infinity), '–');
    assert.equal(fixed(null), '0.000', 'null is Number(null) = 0: callers show their own blank');
  });
  it('shown text has a typographic minus sign, in the mantissa only', () => {
    assert.equal(shown(-2.5, 1), '−2.5');
    assert.equal(shown(-1.4e9, 1), '−1.40e+9');
    assert.equal(shown(3.2e-2, 2), '0.03');
  });
  it('a curvature from ON_THE_SPOT on is a turn on the spot', () => {
    assert.equal(kappaText(1e9), '∞ (turns on the spot)');
    assert.equal(kappaText(ON_THE_SPOT * 0.99, 1), '9.90e+5', 'just below it, a number (with an exponent)');
    assert.equal(kappaText(3.18234), '3.182');
    assert.equal(kappaReadout(3.18234), '3.182 1/m', 'a number has its unit');
    assert.equal(kappaReadout(1e9), '∞ (turns on the spot)', 'a turn on the spot has none');
  });
});
