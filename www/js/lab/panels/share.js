// Share and export: the share link of the last good scenario (the full lab's URL with
// `#scenario=`, and the moment shown: lab/moment.js), the world view as a figure (SVG, or PNG at a chosen scale, with its key:
// lab/exports.js), and the runs as the CLI writes them (CSV or JSON, computed in the
// simulation worker, byte for byte the CLI's output; one larger than LARGE_EXPORT is offered
// with its size, Save it or Discard, instead of saved at once).

import { toHash } from '../../scenario.js';
import { download, exportStem, pngBlob, saveExport, svgText } from '../exports.js';

/** The full lab, which every share link opens. */
const LAB_URL = new URL('../../../index.html', import.meta.url);

/** The share link of `scenario`: on the lab page itself, that page's own address. */
export function shareLink(scenario) {
  const here = new URL(location.href);
  const base = here.pathname === LAB_URL.pathname || `${here.pathname}index.html` === LAB_URL.pathname
    ? `${here.origin}${here.pathname}${here.search}` : LAB_URL.href;
  return base + toHash(scenario);
}

/** The full lab (never its embed view) opened on `scenario`. */
export function labLink(scenario) {
  const here = new URL(location.href);
  const onLab = here.pathname === LAB_URL.pathname || `${here.pathname}index.html` === LAB_URL.pathname;
  return (onLab ? `${here.origin}${here.pathname}` : LAB_URL.href) + toHash(scenario);
}

/** Exports up to this size (bytes) are saved at once; a larger one is offered with its size first. */
export const LARGE_EXPORT = 50e6;

const megabytes = (bytes) => `${bytes >= 1e9 ? (bytes / 1e9).toFixed(2) : Math.round(bytes / 1e6)} ${bytes >= 1e9 ? 'GB' : 'MB'}`;

export function mountShare(lab) {
  const { root, store } = lab;
  const $ = (id) => root.querySelector(`[data-testid="${id}"]`);
  const input = $('share-link');

  // The button says when the link is on the clipboard (for two seconds); where the browser
  // does not allow it, the selected link is there to copy by hand.
  const copy = $('share');
  let copied = 0;
  copy.addEventListener('click', async () => {
    input.select();
    try {
      await navigator.clipboard.writeText(input.value);
      copy.textContent = 'Copied ✓';
      clearTimeout(copied);
      copied = setTimeout(() => { copy.textContent = 'Copy link'; }, 2000);
    } catch { /* the selection is the fallback */ }
  });
  const stem = () => exportStem(store.state);
  const figureExport = (make, ext) => () => saveExport(lab, ext, make, 'figure');
  $('export-png').addEventListener('click', figureExport(() => pngBlob(lab, Number($('png-scale').value)), '.png'));
  $('export-svg').addEventListener('click', figureExport(async () => new Blob([await svgText(lab)], { type: 'image/svg+xml' }), '.svg'));
  // An export larger than LARGE_EXPORT is offered, with its size, instead of saved at once.
  const offer = $('export-offer');
  let offered = null; // { name, blob }
  const withdraw = () => { offered = null; offer.hidden = true; };
  $('export-save').addEventListener('click', () => { if (offered) download(offered.name, offered.blob); withdraw(); });
  $('export-discard').addEventListener('click', withdraw);
  const exporting = (format, ext, type) => async () => {
    const doc = store.state.results?.doc;
    if (!doc) return;
    const name = `${stem()}-runs${ext}`;
    withdraw();
    try {
      const blob = new Blob([await lab.sim.export(format, doc)], { type });
      if (blob.size <= LARGE_EXPORT) return download(name, blob);
      offered = { name, blob };
      const runs = doc.starts.length * (doc.controllers?.length ?? 1);
      offer.firstElementChild.textContent = `${name} is ${megabytes(blob.size)} (${runs} run${runs === 1 ? '' : 's'}; fewer robots, a shorter duration or a larger dt make it smaller).`;
      offer.hidden = false;
    } catch (e) {
      lab.fail({ field: e.field ?? '', message: e.message, kind: e.kind ?? 'internal' });
    }
  };
  $('export-csv').addEventListener('click', exporting('csv', '.csv', 'text/csv'));
  $('export-json').addEventListener('click', exporting('json', '.json', 'application/json'));

  // The link shows the last good scenario and the moment shown (lab/moment.js: the time when
  // paused, the selected run, a zoomed or panned view); data-pending marks it while the newest
  // edit's answer is still to come (tests wait for the link of the scene as it is). The
  // scenario's part is written once per scenario, not at every frame of a playback.
  let written = { doc: null, link: '' };
  store.subscribe(['edit', 'results', 'error', 'shownMoment'], (state) => {
    const doc = state.results?.doc;
    if (doc) {
      if (written.doc !== doc) written = { doc, link: shareLink(doc) };
      const link = written.link + state.shownMoment;
      if (input.value !== link) input.value = link;
    }
    const settled = (state.results?.edit === state.edit && state.results.complete) || state.error?.edit === state.edit;
    if (settled) delete input.dataset.pending; else input.dataset.pending = 'true';
  }, { paced: true });
}
