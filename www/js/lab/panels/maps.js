// The two grid maps, each computed by a pool of map workers (map-pool.js) and drawn as one
// picture: the basin map panel (one controller and start heading over a grid round the
// reference, Compute / Cancel / Clear, a progress bar) and the "Show" panel's Zone 1/2/3
// overlay (posture tasks, recomputed when the limits, radius or goal change), with the
// panel's other switches (geometry overlay, path colour). A basin map is marked stale (and
// drawn faded) once the scenario it was computed for changes in anything but its starts,
// fresh again once the change is undone, and cleared when a preset is loaded. The keys'
// swatches take the palettes' colours.

import { BASIN_PALETTE, ZONE_PALETTE, hatchColor, swatch } from '../../colors.js';
import { isPosture } from '../edits.js';
import { MapRun } from '../map-pool.js';
import { GEOMETRY_PRESETS } from '../../scenario.js';

/** Half the side of both maps' grids (m), and the zone overlay's cells per side. */
const EXTENT = 2.4;
const ZONE_CELLS = 31;
/** Initial headings tried per cell of the zone overlay (as the summaries' zones). */
const ZONE_HEADINGS = 16;
/** Pixels per cell of the pictures (the zones' finer, for their hatching over a basin map). */
const BASIN_PX = 1;
const ZONE_PX = 12;

/** What a basin map depends on in a document: every block but the starts. */
function sceneKey(doc) {
  const rest = { ...doc };
  delete rest.starts;
  return JSON.stringify(rest);
}

/** Paints the swatches `[data-code]` under `el` with `palette`'s colours. */
function paintKey(el, palette) {
  for (const i of el.querySelectorAll('[data-code]')) i.style.setProperty('background', swatch(palette, Number(i.dataset.code)));
}

/** Starts a map of `doc` for field `field` of the store ('basinMap' or 'zoneMap'). */
function startMap(lab, field, job, key) {
  const grid = { x0: job.x0, y0: job.y0, step: job.step, nx: job.nx, ny: job.ny };
  const run = new MapRun({
    module: lab.module,
    workers: lab.mapWorkers,
    job,
    gated: lab.gated,
    onProgress: () => lab.store.update({ [field]: { key, grid, done: run.done, total: run.total, running: run.running, image: run.canvas, hatched: run.hatched } }),
    onError: (e) => {
      lab.fail(e);
      lab.store.update({ [field]: { key, grid, done: run.done, total: run.total, running: false, image: run.canvas, hatched: run.hatched } });
    },
  });
  lab.store.update({ [field]: { key, grid, done: 0, total: run.total, running: true, image: run.canvas, hatched: run.hatched } });
  return run;
}

export function mountBasin(lab) {
  const { root, store } = lab;
  const $ = (id) => root.querySelector(`[data-testid="${id}"]`);
  const controller = root.querySelector('[name="basin.controller"]');
  const heading = root.querySelector('[name="basin.heading"]');
  const cells = root.querySelector('[name="basin.cells"]');
  const progress = $('basin-progress'), compute = $('basin-run'), cancel = $('basin-cancel');
  const staleNote = $('basin-stale'), partialNote = $('basin-partial');
  paintKey($('basin-key'), BASIN_PALETTE);

  const stop = () => {
    lab.maps.basin?.cancel();
    const m = store.state.basinMap;
    if (m?.running) store.update({ basinMap: { ...m, running: false } });
  };
  compute.addEventListener('click', () => {
    const { results } = store.state;
    if (!results) return;
    if (heading.validity.badInput || heading.value.trim() === '') {
      lab.fail({ field: 'basin.heading', message: 'what is typed is not a number (0, 90 and -45 are): the map waits for one', kind: 'typing' });
      return;
    }
    stop();
    const n = Number(cells.value);
    const step = (2 * EXTENT) / (n - 1);
    const ref = results.plan.reference;
    const job = {
      scenario: results.doc, zones: false, controller: Number(controller.value || 0),
      x0: ref.x - EXTENT, y0: ref.y - EXTENT, step, nx: n, ny: n,
      value: (Number(heading.value) || 0) * (Math.PI / 180), palette: BASIN_PALETTE, cell: BASIN_PX,
    };
    lab.maps.basin = startMap(lab, 'basinMap', job, sceneKey(results.doc));
  });
  cancel.addEventListener('click', stop);
  $('basin-clear').addEventListener('click', () => {
    stop();
    store.update({ basinMap: null });
  });

  store.subscribe(['basinMap'], ({ basinMap: m }) => {
    staleNote.hidden = !m?.stale;
    // Stopped before its last row (Cancel): the picture is partial, and says so.
    partialNote.hidden = !(m && !m.running && !m.stale && m.done < m.total);
    progress.hidden = !m?.running;
    progress.value = m ? m.done / m.total : 0;
    cancel.disabled = !m?.running;
    compute.disabled = Boolean(m?.running);
  });
  // A new preset clears the map; another change to the scene marks it stale.
  store.subscribe(['preset'], ({ preset }) => {
    if (preset === 'custom' || !store.state.basinMap) return;
    stop();
    store.update({ basinMap: null });
  });
  // A value set back (undo, or typed again) makes the map the scene's again.
  store.subscribe(['results'], ({ results, basinMap: m }) => {
    if (!m || !results) return;
    const current = m.key === sceneKey(results.doc);
    if (!m.stale && !current) {
      if (m.running) lab.maps.basin?.cancel();
      store.update({ basinMap: { ...m, running: false, stale: true } });
    } else if (m.stale && current) {
      store.update({ basinMap: { ...m, stale: false } });
    }
  });
  // A posture task's runs plan intermediate goals (Kim–Minor's by default); the map's cells do
  // not (a basin map shows what the law itself does), which the panel says. (A run still on
  // its way is null.)
  const direct = $('basin-direct');
  const planning = ({ results }) => {
    const runs = results?.groups[Number(controller.value || 0)]?.runs ?? [];
    direct.hidden = !(results && isPosture(results.plan) && runs.some((r) => r?.summary.planned));
  };
  store.subscribe(['results'], planning);
  controller.addEventListener('change', () => planning(store.state));
  store.subscribe(['results'], ({ results }) => {
    const names = results?.groups.map((g) => g.name) ?? [];
    if (names.join('\n') === [...controller.options].map((o) => o.textContent).join('\n')) return;
    const keep = controller.value;
    controller.replaceChildren(...names.map((name, k) => Object.assign(document.createElement('option'), { value: String(k), textContent: name })));
    controller.value = keep !== '' && Number(keep) < names.length ? keep : '0';
  });
}

export function mountShow(lab) {
  const { root, store } = lab;
  const manifold = root.querySelector('[name="show.manifold"]');
  const zones = root.querySelector('[name="show.zones"]');
  const geometry = root.querySelector('[name="show.geometry"]');
  const colors = root.querySelector('[name="show.colors"]');
  const progress = root.querySelector('[data-testid="zone-progress"]');
  const zoneKey = root.querySelector('[data-testid="zone-key"]');
  paintKey(zoneKey, ZONE_PALETTE);
  // Over a basin map the zones are hatched (MapJob.hatched), and their key says so.
  for (const i of zoneKey.querySelectorAll('[data-code]')) i.style.setProperty('--hatch', hatchColor(ZONE_PALETTE, Number(i.dataset.code)));
  store.subscribe(['basinMap'], ({ basinMap }) => {
    if (zoneKey.classList.contains('hatched') !== Boolean(basinMap)) zoneKey.classList.toggle('hatched', Boolean(basinMap));
  });

  const set = (patch) => store.update({ show: { ...store.state.show, ...patch }, showChosen: true });
  manifold.addEventListener('change', () => set({ manifold: manifold.checked }));
  zones.addEventListener('change', () => set({ zones: zones.checked }));
  geometry.addEventListener('change', () => set({ geometry: geometry.checked }));
  colors.addEventListener('change', () => set({ colors: colors.value }));
  // A preset opens with its own choice of the geometry overlay (on for Fig. 5 and Fig. 6),
  // but in a small view without the Show panel (an embed of 360 x 240, say), where its labels
  // would cover the robots and no switch could take them away. The view's size is known
  // once the preset's runs are in (the element is laid out by then).
  const world = root.querySelector('[data-testid="world"]');
  const roomy = () => !lab.hidden('show') || (world.clientWidth >= 480 && world.clientHeight >= 300);
  let chosenFor = -1; // the edit whose preset chose
  store.subscribe(['preset', 'results'], ({ preset, show, results, edit, showGiven }) => {
    if (preset === 'custom' || chosenFor === edit || results?.edit !== edit) return;
    chosenFor = edit;
    if (showGiven === edit) return; // (a link's own choice: lab/moment.js)
    const on = GEOMETRY_PRESETS.includes(preset) && roomy();
    if (show.geometry !== on) store.update({ show: { ...show, geometry: on } });
  });

  store.subscribe(['show', 'results'], (state) => {
    manifold.checked = state.show.manifold;
    zones.checked = state.show.zones;
    geometry.checked = state.show.geometry;
    if (colors.value !== state.show.colors) colors.value = state.show.colors;
    const plan = state.results?.plan;
    // Zones are the paper's for posture regulation: off, and saying why, for a moving reference.
    const off = Boolean(plan) && !isPosture(plan);
    if (zones.disabled !== off) {
      zones.disabled = off;
      zones.closest('label').title = off ? 'Zones 1, 2, 3 are defined for posture regulation (a goal at rest); this task moves its reference' : '';
    }
    if (!state.show.zones || !plan || !isPosture(plan)) {
      lab.maps.zones?.cancel();
      if (state.zoneMap) store.update({ zoneMap: null });
      return;
    }
    const s = plan.settings, g = plan.reference;
    const key = [s['limits.v_max'], s['limits.kappa_max'], plan.radius, g.x, g.y, g.heading].join(' ');
    if (state.zoneMap?.key === key) return;
    lab.maps.zones?.cancel();
    const step = (2 * EXTENT) / (ZONE_CELLS - 1);
    const job = {
      scenario: state.results.doc, zones: true, controller: 0, x0: g.x - EXTENT, y0: g.y - EXTENT, step,
      nx: ZONE_CELLS, ny: ZONE_CELLS, value: ZONE_HEADINGS, palette: ZONE_PALETTE, cell: ZONE_PX,
    };
    lab.maps.zones = startMap(lab, 'zoneMap', job, key);
  });
  store.subscribe(['zoneMap'], ({ zoneMap: m }) => {
    progress.hidden = !m?.running;
    progress.value = m ? m.done / m.total : 0;
  });
}
