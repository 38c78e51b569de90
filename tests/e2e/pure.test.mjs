// Small pure functions of the page, in Node: a share link's text cut short told from a
// mistyped one (scenario.js), where a plot's limit line is named (plots-svg.js), ordinals (format.js).
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { PRESETS, cutShort } from '../../www/js/scenario.js';
import { limitNameDy } from '../../www/js/lab/plots-svg.js';
import { ordinal } from '../../www/js/lab/format.js';

describe('a scenario text cut short', () => {
  it('every beginning of every preset that does not parse is cut short', () => {
    for (const [name, doc] of Object.entries(PRESETS)) {
      const text = JSON.stringify(doc);
      for (let i = 1; i < text.length; i++) {
        const head = text.slice(0, i);
        let parses = true;
        try { JSON.parse(head); } catch { parses = false; }
        if (!parses) assert.ok(cutShort(head), `${name}, its first ${i} characters: …${head.slice(-16)}`);
      }
    }
  });

  it('a text mistyped, not cut short, is not', () => {
    for (const text of ['{not-json', '{"a":1}}', '{"a" 1}', '{"a":[1,2}', '{"a":tru e', '{"a":1,}', '{"a":flase', '']) {
      assert.equal(cutShort(text), false, text);
    }
  });
});

describe('a limit line\'s name', () => {
  // A plot box from 10 to 110 px (y down).
  it('stands above an upper limit and below a lower one', () => {
    assert.equal(limitNameDy(3, 60, 10, 110), -3);
    assert.equal(limitNameDy(-3, 60, 10, 110), 12);
  });
  it('keeps inside the box at its edges: above a lower limit at the bottom, below an upper one at the top', () => {
    assert.equal(limitNameDy(-3, 105, 10, 110), -3, 'it stood on the time axis\'s labels');
    assert.equal(limitNameDy(3, 15, 10, 110), 12);
  });
});

describe('ordinals', () => {
  it('say 2nd, not 2th: 1st 2nd 3rd 4th, 11th to 13th, 21st 22nd 23rd, 101st 111th 112th', () => {
    const said = [1, 2, 3, 4, 11, 12, 13, 21, 22, 23, 101, 111, 112].map(ordinal);
    assert.deepEqual(said, ['1st', '2nd', '3rd', '4th', '11th', '12th', '13th', '21st', '22nd', '23rd', '101st', '111th', '112th']);
  });
});
