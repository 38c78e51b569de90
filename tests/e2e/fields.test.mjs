// Core's messages in the panel's words (www/js/lab/fields.js), in Node: a document path with
// a panel input is named as the panel names it, one without stays, and the law's symbols
// (core writes them in ASCII) are written in Greek, but never inside a path.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { inPanelWords } from '../../www/js/lab/fields.js';

globalThis.CSS ??= { escape: (s) => s };

/** A stand-in shadow root whose panel has an input for each of `labels` (name -> row text). */
function panel(labels) {
  return {
    querySelector(selector) {
      const name = /\[name="([^"]+)"\]/.exec(selector)?.[1];
      if (!(name in labels)) return null;
      return { name, closest: (s) => (s === 'label' ? { querySelector: () => ({ textContent: labels[name] }) } : null) };
    },
  };
}

describe('core\'s messages in the panel\'s words', () => {
  const root = panel({ 'limits.kappa_max': 'κmax [1/m]', 'limits.v_max': 'vmax [m/s]' });

  it('a path with a panel input is named as the panel names it; one without stays', () => {
    assert.equal(inPanelWords(root, 'turns at 97 % of limits.kappa_max', {}), 'turns at 97 % of κmax');
    assert.equal(inPanelWords(root, 'at task.path.points[2]', {}), 'at task.path.points[2]');
  });

  it('the law\'s symbols are written as the panel writes them: |kappa|, kappa_max, v_max, v_des, v_r, omega_r, kappa, omega', () => {
    assert.equal(inPanelWords(root, 'commands |kappa| far over the limit', {}), 'commands |κ| far over the limit');
    assert.equal(inPanelWords(root, 'more than ten times v_max kappa_max = 1.5 rad/s', {}), 'more than ten times vmax κmax = 1.5 rad/s');
    assert.equal(inPanelWords(root, 'kappa and omega', {}), 'κ and ω');
    assert.equal(inPanelWords(root, '5 m/s is more than v_max - v_des = 0.3 m/s (up to k1 + v_des); v_r, omega_r, kappa_des', {}),
      '5 m/s is more than vmax - vdes = 0.3 m/s (up to k1 + vdes); vr, ωr, κdes');
  });

  it('a symbol inside a path the panel has no input for is left as it is', () => {
    assert.equal(inPanelWords(panel({}), 'limits.v_max and controllers[1].kappa_max', {}), 'limits.v_max and controllers[1].kappa_max');
  });
});
