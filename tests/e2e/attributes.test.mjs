// What the element makes of its `controls` attribute (www/js/lab/attributes.js), in Node: an
// element is only asked for its attributes.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { controlsMessage, controlsOf, presetOf } from '../../www/js/lab/attributes.js';

const element = (attrs) => ({ getAttribute: (n) => attrs[n] ?? null, hasAttribute: (n) => n in attrs });

describe('the controls attribute', () => {
  it('names the panels shown; all is every panel', () => {
    assert.deepEqual([...controlsOf(element({ controls: 'transport summaries' }))], ['transport', 'summaries']);
    assert.equal(controlsOf(element({ controls: 'all' })).size, 10);
    assert.equal(controlsMessage(element({ controls: 'transport  plots' })), null);
  });

  it('without a word that names a panel, the default: every panel, or the play controls when embedded', () => {
    assert.equal(controlsOf(element({})).size, 10);
    assert.deepEqual([...controlsOf(element({ embed: '', controls: 'transprot' }))], ['transport']);
    assert.equal(controlsOf(element({ controls: '  ' })).size, 10);
  });

  it('a word that names no panel is reported with the panel it is likely a typo of', () => {
    const el = element({ controls: 'transprot sumaries plots banana' });
    assert.deepEqual([...controlsOf(el)], ['plots']);
    assert.equal(controlsMessage(el), '"transprot" (did you mean transport?), "sumaries" (did you mean summaries?), "banana" name no panel; the panels: transport, phase, explain, summaries, compare, parameters, basin, show, share, plots, or all');
    assert.match(controlsMessage(element({ controls: 'Plots' })), /^"Plots" \(did you mean plots\?\) names no panel/);
  });
});

describe('the preset attribute', () => {
  const names = ['fig5', 'fig6', 'path', 'waypoints', 'compare', 'zones'];
  it('names a preset without regard to case or surrounding space', () => {
    assert.deepEqual(presetOf(' Fig6 ', names), { name: 'fig6' });
    assert.deepEqual(presetOf('zones', names), { name: 'zones' });
  });
  it('a name that is none is said so, with the one it is likely a typo of', () => {
    assert.equal(presetOf('fgi6', names).message, 'No preset is named "fgi6" (did you mean fig6?): the presets are fig5, fig6, path, waypoints, compare, zones');
    assert.equal(presetOf('figure six', names).message, 'No preset is named "figure six": the presets are fig5, fig6, path, waypoints, compare, zones');
  });
});
