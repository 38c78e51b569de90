//! Map jobs for the page's map workers: a scenario parsed and compiled once per worker,
//! then asked for rows (`new MapJob(...)`, then `rows(j)` as often as the page asks), each
//! answered as a picture: the codes of its cells painted into an `ImageData` in wasm, which
//! the page puts into one canvas and draws as a single image scaled over the grid.
//!
//! A basin map answers row `j` itself. The zone overlay answers rows `j` and `ny - 1 - j`
//! at once, so that core's zone map measures a cell and its mirror image about the goal's
//! axis once (`j` below `ceil(ny / 2)`). The page spreads the jobs over
//! `navigator.hardwareConcurrency` workers.

use crate::convert::{argument, compiled_scene, error};
use js_sys::Uint8ClampedArray;
use pathmanifold::analysis::{sweep, zone_grid, Cell, Resolution, ZoneCheck};
use pathmanifold::glam::DVec2;
use pathmanifold::{Budget, Error, Grid, Pose, Scene, Task};
use wasm_bindgen::prelude::*;
use web_sys::ImageData;

/// Most cells along a side.
const MAX_SIDE: u32 = 1024;

/// What a job maps.
enum Map {
    /// The basin map of one controller's scene, every start at `heading` (rad).
    Basin { scene: Scene, heading: f64 },
    /// The zones of a posture scene's goal, `check.headings` headings per cell.
    Zones { scene: Scene, goal: Pose, check: ZoneCheck },
}

/// A map being computed over an `nx` x `ny` grid from `(x0, y0)` spaced `step` (m), and
/// how its pictures are painted.
#[wasm_bindgen]
pub struct MapJob {
    map: Map,
    min: DVec2,
    step: f64,
    nx: usize,
    ny: u32,
    palette: Vec<u8>,
    cell: usize,
    /// The codes of the last rows computed, row by row from the bottom.
    codes: Vec<u8>,
    /// Which rows of the grid those are: `j` and its twin (the same when there is one row).
    rows: (u32, u32),
}

#[wasm_bindgen]
impl MapJob {
    /// The basin map of controller `controller` of `scenario` (index into `controllers`, 0
    /// for a single `controller`), every start at heading `value` (rad); or, with `zones`,
    /// the zones of its posture goal, trying `value` (1 to 64) initial headings per cell
    /// (the summaries use 16). The scenario's `starts` are not used. Each cell is painted
    /// `cell_px` x `cell_px` pixels in `palette`: eight bytes per code, the RGBA of a filled
    /// cell (`rows`) and of a hatched one's lines (`hatched`); code 0 and codes beyond the
    /// palette are transparent.
    #[wasm_bindgen(constructor)]
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
        zones: bool,
        controller: u32,
        x0: f64,
        y0: f64,
        step: f64,
        nx: u32,
        ny: u32,
        value: f64,
        palette: Vec<u8>,
        cell_px: u32,
    ) -> Result<MapJob, JsValue> {
        let side = 1..=MAX_SIDE;
        let grid_ok = x0.is_finite() && y0.is_finite() && step.is_finite() && step > 0.0;
        let px_ok = (1..=16).contains(&cell_px) && nx * cell_px <= 4096;
        if !(grid_ok && px_ok && side.contains(&nx) && side.contains(&ny) && value.is_finite()) {
            return Err(argument("MapJob", "needs a finite grid, step > 0, 1 to 1024 cells a side, 1 to 16 px a cell"));
        }
        let mut c = compiled_scene(&doc)?;
        let count = c.scenes.len();
        if controller as usize >= count {
            let message = format!("no controller {controller}: the scenario has {count}");
            return Err(error(&Error::new("controllers", message)));
        }
        let (_, scene) = c.scenes.swap_remove(controller as usize);
        let map = if zones {
            let Task::Posture { goal } = *scene.task() else {
                return Err(error(&Error::new("task.type", "zones are defined for posture regulation")));
            };
            if !(1.0..=64.0).contains(&value) {
                return Err(argument("headings", "must be 1 to 64"));
            }
            Map::Zones { scene, goal, check: ZoneCheck { headings: value as usize, ..ZoneCheck::default() } }
        } else {
            Map::Basin { scene, heading: value }
        };
        let (nx, cell) = (nx as usize, cell_px as usize);
        Ok(MapJob { map, min: DVec2::new(x0, y0), step, nx, ny, palette, cell, codes: Vec::new(), rows: (0, 0) })
    }

    /// A basin map's row `j` (at `y0 + j step`), painted by code: 0 the reference point,
    /// 1 converged within the limits, 2 converged over a limit, 3 not converged. A zone
    /// map's rows `j` and `ny - 1 - j` (one row when they are the same), by zone 1, 2 or
    /// 3 (0 at the goal). The picture is `nx * cell_px` wide, `cell_px` high per row, row
    /// `j` at the bottom (world y grows upwards; the twin row, when there is one, on top).
    pub fn rows(&mut self, j: u32) -> Result<ImageData, JsValue> {
        let twin = self.ny.saturating_sub(1 + j).max(j);
        let grid = Grid {
            min: self.min + DVec2::new(0.0, f64::from(j) * self.step),
            step: DVec2::new(self.step, f64::from(twin - j) * self.step),
            nx: self.nx,
            ny: 1,
        };
        let codes: Vec<u8> = match &self.map {
            Map::Basin { scene, heading } => sweep(scene, &grid, &[*heading], Resolution::Verdicts, &Budget::default())
                .map_err(|e| error(&e))?
                .iter()
                .map(|c| Cell::code(c.as_ref()))
                .collect(),
            Map::Zones { scene, goal, check } => {
                let grid = Grid { ny: if twin == j { 1 } else { 2 }, ..grid };
                zone_grid(scene.limits(), scene.radius(), goal, &grid, check, &Budget::default())
                    .map_err(|e| error(&e))?
                    .iter()
                    .map(|z| z.map_or(0, |z| z as u8))
                    .collect()
            }
        };
        self.codes = codes;
        self.rows = (j, twin);
        self.picture(false)
    }

    /// The rows of the last `rows` call again, hatched instead of filled, for a map drawn over
    /// another one (the zones over a basin map), whose colours a second tint would blend into
    /// new ones: code 1 clear, code 2 hatched one way (╱), code 3 both ways (╳), in the
    /// palette's second colour of the code. The hatching runs on across cells and rows.
    pub fn hatched(&self) -> Result<ImageData, JsValue> {
        self.picture(true)
    }
}

/// The hatching's period (pixels of the picture).
const HATCH_PX: usize = 6;

impl MapJob {
    /// The last rows' codes painted as RGBA pixels, filled or `hatched`.
    fn picture(&self, hatched: bool) -> Result<ImageData, JsValue> {
        let codes = &self.codes;
        let (c, w) = (self.cell, self.nx * self.cell);
        let rows = codes.len() / self.nx;
        let mut px = vec![0u8; w * rows * c * 4];
        for (y, line) in px.chunks_exact_mut(w * 4).enumerate() {
            let row = rows - 1 - y / c;
            // The pixel row in the whole map's picture (from its top), where the hatching is laid out.
            let grid_row = if row == 0 { self.rows.0 } else { self.rows.1 };
            let top = self.ny.saturating_sub(1 + grid_row) as usize * c + y % c;
            for (x, p) in line.chunks_exact_mut(4).enumerate() {
                let code = codes[row * self.nx + x / c];
                if hatched {
                    let rising = (x + top) % HATCH_PX == 0;
                    let falling = x % HATCH_PX == top % HATCH_PX;
                    if !(code == 2 && rising || code == 3 && (rising || falling)) {
                        continue;
                    }
                }
                let at = usize::from(code) * 8 + if hatched { 4 } else { 0 };
                if at >= 8 {
                    if let Some(rgba) = self.palette.get(at..at + 4) {
                        p.copy_from_slice(rgba);
                    }
                }
            }
        }
        // A copy the picture owns (a view of wasm memory would not outlive `px`, nor be transferable).
        let data = Uint8ClampedArray::from(px.as_slice());
        ImageData::new_with_js_u8_clamped_array_and_sh(&data, w as u32, (rows * c) as u32)
    }
}
