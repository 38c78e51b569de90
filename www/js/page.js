// The lab page (index.html): one <pathmanifold-lab> with every panel, whose scenario the
// page's URL carries (docs/scenario.md, *The page*):
//   - `#scenario=` + encodeURIComponent(JSON) opens that scenario (a bad link shows a message
//     and Fig. 5, and stays in the address bar until the next edit);
//   - `&t=`, `&robot=`, `&group=`, `&view=`, `&show=`, `&colors=` after it open the link at a
//     moment (lab/moment.js);
//   - the hash follows the scenario after every edit, and the moment shown (the element's
//     `moment` event), as the share box's link does (history.replaceState, no new entry);
//   - `?embed=1` shows only the canvas and the play controls, for iframes; `&caption=` a
//     line of text under them; `&preset=fig6` opens that preset where the hash has no
//     scenario (the element's `preset` attribute: a name that is no preset is said);
//     `&autoplay=1` plays once the runs are in;
//   - <body data-ready="true"> once the first runs are drawn.

import './lab-element.js';
import { scenarioText, toHash } from './scenario.js';
import { momentText } from './lab/moment.js';

/** At most one hash rewrite per this many ms while edits stream in (a drag: each rewrite of
 *  a long link costs the main thread about 5 ms). */
const HASH_EVERY_MS = 250;

const lab = document.querySelector('pathmanifold-lab');
const query = new URLSearchParams(location.search);
if (query.get('caption')) lab.setAttribute('caption', query.get('caption'));
if (query.get('preset') && scenarioText(location.hash) === null) lab.setAttribute('preset', query.get('preset'));
if (query.get('autoplay') === '1') lab.setAttribute('autoplay', '');
if (query.get('embed') === '1') {
  document.body.classList.add('embed');
  lab.setAttribute('embed', '');
  lab.removeAttribute('controls');
}

let written = location.hash;
// A link just opened (on load, or typed into the address bar of the open page), until its
// first answer: if that is an error, the link stays in the address bar until the next edit.
let opening = false;

let last = 0, timer = 0, keepBadLink = false;
// The hash's two parts: the scenario's (from the last `run`) and the moment's (`moment`).
let scenarioHash = '', momentPart = '';
/** Writes the address's hash, at most every HASH_EVERY_MS, never in the answer's own task:
 *  writing the address (a long URL) takes milliseconds the answer's frame is waiting for. */
const writeSoon = () => {
  if (!scenarioHash || keepBadLink) return;
  const write = () => {
    // A link the user went to since the last write, its hashchange still to come, is theirs:
    // not written over (the hashchange opens it).
    if (location.hash !== written) return;
    last = performance.now();
    const hash = scenarioHash + momentPart;
    if (hash !== location.hash) history.replaceState(null, '', location.pathname + location.search + hash);
    written = location.hash;
  };
  clearTimeout(timer);
  timer = setTimeout(write, Math.max(0, HASH_EVERY_MS - (performance.now() - last)));
};
const open = () => {
  const text = scenarioText(location.hash);
  if (text === null) return;
  opening = true;
  const moment = momentText(location.hash);
  // The link's own moment stays in the address until the element says what it shows.
  momentPart = Object.entries(moment).map(([k, v]) => `&${k}=${encodeURIComponent(v)}`).join('');
  lab.load(text, { label: 'share link', origin: true, refuse: true, moment });
};
open();

lab.addEventListener('error', () => {
  if (opening) keepBadLink = true;
  opening = false;
});
lab.addEventListener('run', (ev) => {
  opening = false;
  // A link that could not be opened stays in the address bar until the first edit.
  if (keepBadLink) {
    keepBadLink = false;
    scenarioHash = ''; // (nor does the fallback's moment replace it)
    return;
  }
  scenarioHash = toHash(ev.detail.scenario);
  writeSoon();
});
lab.addEventListener('moment', (ev) => {
  momentPart = ev.detail.params;
  writeSoon();
});
lab.addEventListener('ready', () => { document.body.dataset.ready = 'true'; });
window.addEventListener('hashchange', () => {
  if (location.hash !== written) {
    // The link the user went to replaces any rewrite still waiting for the last edit.
    clearTimeout(timer);
    written = location.hash;
    open();
  }
});
