// The names the page gives compared controllers (www/js/lab/lessons.js), in Node: no browser.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { controllerName } from '../../www/js/lab/lessons.js';

describe('controller names', () => {
  it('a type reads as the law\'s name, a numbered one (core\'s second unlabelled controller of a type) with its number', () => {
    assert.equal(controllerName('kim_minor'), 'Kim & Minor 2008');
    assert.equal(controllerName('kim_minor 2'), 'Kim & Minor 2008 (2)');
    assert.equal(controllerName('aicardi 3'), 'Aicardi et al. 1995 (3)');
  });

  it('a label of the document\'s own is shown as it is', () => {
    for (const label of ['my law', 'kim_minor two', 'pid 2', 'a, "b"']) assert.equal(controllerName(label), label);
  });
});
