// Colours: one per robot, the |kappa|/kappa_max ramp for paths, the compared controllers'
// line styles, and the palettes of the map pictures (RGBA bytes, painted in wasm) with
// their keys' swatches.

// No robot is red: red marks a path over the curvature limit (OVER_LIMIT).
export const ROBOT_COLORS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#17becf', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22', '#393b79'];

export const robotColor = (i) => ROBOT_COLORS[i % ROBOT_COLORS.length];

// A perceptual ramp (viridis stops) for 0 <= u <= 1; a segment over the limit is drawn red.
const STOPS = [
  [68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37],
];

/** Colour of a path segment over the curvature limit. */
export const OVER_LIMIT = '#e8112d';
/** The selected run's path is drawn over a band of this highlighter yellow (the view and its key). */
export const SELECTED_BAND = 'rgba(255, 196, 0, 0.38)';

/** CSS colour of the ramp at u in [0, 1]. */
export function rampColor(u) {
  const x = Math.min(1, Math.max(0, u)) * (STOPS.length - 1);
  const i = Math.min(STOPS.length - 2, Math.floor(x));
  const f = x - i;
  const c = STOPS[i].map((a, k) => Math.round(a + f * (STOPS[i + 1][k] - a)));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

/** The manifold circles I and II (the geometry overlay, the phase portrait and the key). */
export const CIRCLE_COLORS = { I: '#6b5bd2', II: '#c2419a' };

/** Line styles of the controllers in compare mode (Kim–Minor keeps the |kappa| colouring). */
export const CONTROLLER_STYLES = {
  kim_minor: { color: '#3b3b98', dash: [] },
  aicardi: { color: '#d95f02', dash: [9, 4] },
  astolfi: { color: '#7570b3', dash: [3, 3] },
  park_kuipers: { color: '#1b9e77', dash: [12, 3, 3, 3] },
  kanayama: { color: '#e7298a', dash: [2, 5] },
};

/**
 * Map palettes for MapJob (web/src/jobs.rs): per code 0..3, the RGBA bytes of a filled
 * cell and of a hatched cell's lines (zones drawn over a basin map are hatched: 1 clear,
 * 2 one way, 3 both ways, so that their blues do not blend with the basin's colours).
 * The two never share a hue: zones are blues (light to dark as a start gets harder: 1, 2,
 * 3), basin outcomes are green, orange and grey (Okabe–Ito colours, readable with
 * colour-blindness). The keys' swatches are painted from these same bytes (`swatch`).
 */
const rgba = (r, g, b, a) => [r, g, b, Math.round(a * 255)];
export const ZONE_RGB = [[86, 180, 233], [0, 114, 178], [35, 45, 105]];
export const BASIN_RGB = [[0, 158, 115], [230, 159, 0], [120, 120, 130]];
export const ZONE_PALETTE = new Uint8Array([
  0, 0, 0, 0, 0, 0, 0, 0,
  ...rgba(...ZONE_RGB[0], 0.16), ...rgba(...ZONE_RGB[0], 0.9),
  ...rgba(...ZONE_RGB[1], 0.32), ...rgba(...ZONE_RGB[1], 0.85),
  ...rgba(...ZONE_RGB[2], 0.4), ...rgba(...ZONE_RGB[2], 0.85),
]);
export const BASIN_PALETTE = new Uint8Array([
  0, 0, 0, 0, 0, 0, 0, 0,
  ...rgba(...BASIN_RGB[0], 0.3), ...rgba(...BASIN_RGB[0], 0.3),
  ...rgba(...BASIN_RGB[1], 0.38), ...rgba(...BASIN_RGB[1], 0.38),
  ...rgba(...BASIN_RGB[2], 0.32), ...rgba(...BASIN_RGB[2], 0.32),
]);

/** CSS colour of a key swatch for map code `code` (1..3) of `palette` (ZONE_PALETTE,
 *  BASIN_PALETTE): the cell's colour, more opaque than on the map so that it reads small. */
export function swatch(palette, code) {
  const [r, g, b, a] = palette.subarray(8 * code, 8 * code + 4);
  return `rgba(${r}, ${g}, ${b}, ${Math.min(1, Math.max(0.55, (2 * a) / 255)).toFixed(2)})`;
}

/** CSS colour of the hatching of map code `code` (1..3) of `palette`, as MapJob.hatched
 *  paints it (the palette's second colour of the code). */
export function hatchColor(palette, code) {
  const [r, g, b, a] = palette.subarray(8 * code + 4, 8 * code + 8);
  return `rgba(${r}, ${g}, ${b}, ${(a / 255).toFixed(2)})`;
}
