//! A page's runs on the main thread, for animation and drawing: one `Playback` per lab
//! element. The simulation worker computes the runs; the element hands each one here
//! (`setTrack`, a copy of its sample buffer) and asks for what its view needs at the
//! display time `t`: every robot's pose and the selected run's state
//! ([`pathmanifold::Samples::at`]), the manifold circles at its reference, the bounds to
//! fit, and every path as SVG path data for `Path2D`, split by style (curvature bin, past
//! or future of `t`, controller). No loop over robots' samples is left to JavaScript.

use js_sys::Float64Array;
use pathmanifold::glam::DVec2;
use pathmanifold::{Command, Limits, Monitor, PathManifold, Pose, Sample, Samples, SERIES};
use wasm_bindgen::prelude::*;

/// Most sample points in the path data over all paths; beyond it every path is thinned
/// evenly (docs/scenario.md, the page's caps).
const MAX_DRAWN_POINTS: usize = 200_000;
/// Curvature bins of |kappa| / kappa_max over [0, 1] (the palette has one colour more
/// per bin edge, and one for over the limit).
const BINS: f64 = 24.0;
/// The bin of a segment over the limit.
const OVER: u8 = 99;
/// Path data units per metre: coordinates are written as integers of 0.1 mm.
const UNITS: f64 = 1e4;

/// Every how many samples are read where `points` would be read in all, for at most
/// `MAX_DRAWN_POINTS` of them (1 below it).
fn stride_for(points: usize) -> usize {
    points.div_ceil(MAX_DRAWN_POINTS).max(1)
}

macro_rules! define_sample_values {
    ($($name:ident: $unit:literal, $meaning:literal;)*) => {
        /// A sample's values in series order.
        fn sample_values(s: &Sample) -> Vec<f64> {
            vec![$(s.$name,)*]
        }
    };
}
pathmanifold::with_series!(define_sample_values);

/// One run as drawn: its samples (series back to back, as the binding hands them over),
/// each segment's curvature bin and its intermediate goals.
struct Track {
    flat: Vec<f64>,
    bins: Vec<u8>,
    vias: Vec<f64>,
}

impl Track {
    /// Samples per series.
    fn len(&self) -> usize {
        self.flat.len() / SERIES.len()
    }

    fn column(&self, name: &str) -> &[f64] {
        let n = self.len();
        let i = SERIES.iter().position(|s| s.name == name).unwrap_or(0);
        self.flat.get(i * n..(i + 1) * n).unwrap_or(&[])
    }

    fn at(&self, t: f64) -> Option<Sample> {
        Samples::at_flat(&self.flat, t)
    }
}

/// The runs of a lab element, by controller (group) and start.
#[wasm_bindgen]
pub struct Playback {
    groups: Vec<Vec<Option<Track>>>,
    limits: Limits,
    radius: f64,
    reference_path: Vec<f64>,
}

impl Default for Playback {
    fn default() -> Self {
        Playback { groups: Vec::new(), limits: Limits::PAPER, radius: 1.0, reference_path: Vec::new() }
    }
}

#[wasm_bindgen]
impl Playback {
    /// A playback holding no runs.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Playback {
        Playback::default()
    }

    /// Sets the scenario's shape (`groups` controllers, `count` starts), limits, manifold
    /// radius (m) and reference path (`[x0, y0, x1, y1, ...]`, m; empty for posture
    /// regulation). `full` drops every run held (a scene changed); otherwise the runs of
    /// the starts that remain are kept.
    #[allow(clippy::too_many_arguments)]
    pub fn configure(
        &mut self,
        groups: u32,
        count: u32,
        v_max: f64,
        kappa_max: f64,
        radius: f64,
        full: bool,
        reference_path: Vec<f64>,
    ) {
        let limits = Limits { v_max, kappa_max };
        if full || limits != self.limits || self.groups.len() != groups as usize {
            self.groups.clear();
        }
        self.limits = limits;
        self.radius = radius;
        self.reference_path = reference_path;
        self.groups.resize_with(groups as usize, Vec::new);
        for g in &mut self.groups {
            g.resize_with(count as usize, || None);
        }
    }

    /// Holds the run of start `index` with controller `group`: `samples` is any view of
    /// its sample buffer (the binding's `Run.samples`, series back to back; an empty array
    /// drops the run), `vias` its intermediate goals `[x, y, heading, ...]`.
    #[wasm_bindgen(js_name = setTrack)]
    pub fn set_track(&mut self, group: u32, index: u32, samples: &Float64Array, vias: Vec<f64>) {
        let track = (samples.length() > 0).then(|| self.track_of(samples, vias));
        if let Some(slot) = self.groups.get_mut(group as usize).and_then(|g| g.get_mut(index as usize)) {
            *slot = track;
        }
    }

    /// Every robot's `[x, y, heading]` at time `t` (s), controller by controller and start
    /// by start; `NaN` where a run is missing.
    pub fn poses(&self, t: f64) -> Vec<f64> {
        let mut out = Vec::new();
        for track in self.groups.iter().flatten() {
            match track.as_ref().and_then(|tr| tr.at(t)) {
                Some(s) => out.extend([s.x, s.y, s.heading]),
                None => out.extend([f64::NAN; 3]),
            }
        }
        out
    }

    /// The state of start `index` with controller `group` at time `t` (s): the value of
    /// every series in `seriesInfo()` order (`t, x, y, heading, e, theta, ...`), then the
    /// manifold circles at its reference, `radius, I.x, I.y, II.x, II.y` (m), then the
    /// circle of that family through the robot, `radius, x, y` (m; `NaN` on the reference's
    /// heading line, see `PathManifold::circle_through`). Empty when there is no such run.
    pub fn sample(&self, group: u32, index: u32, t: f64) -> Vec<f64> {
        let Some(s) = self.track(group, index).and_then(|tr| tr.at(t)) else { return Vec::new() };
        let mut out = sample_values(&s);
        out.push(self.radius);
        let reference = Pose::new(s.ref_x, s.ref_y, s.ref_heading);
        for (_, centre) in PathManifold::new(self.radius).circles(&reference) {
            out.extend([centre.x, centre.y]);
        }
        match PathManifold::circle_through(&reference, DVec2::new(s.x, s.y)) {
            Some((centre, radius)) => out.extend([radius, centre.x, centre.y]),
            None => out.extend([f64::NAN; 3]),
        }
        out
    }

    /// Every distinct intermediate goal of the runs held, `[x, y, heading, ...]`.
    pub fn marks(&self) -> Vec<f64> {
        let mut out: Vec<f64> = Vec::new();
        for v in self.tracks().flat_map(|tr| tr.vias.chunks_exact(3)) {
            let near = |w: &[f64]| (DVec2::new(w[0], w[1]) - DVec2::new(v[0], v[1])).length() < 1e-3;
            if !out.chunks_exact(3).any(near) {
                out.extend_from_slice(v);
            }
        }
        out
    }

    /// `[duration, min_x, min_y, max_x, max_y]`: the longest run's last recorded time (s)
    /// and the box (m) of every path, the reference path and every intermediate goal (which
    /// a run that ends early need not reach); infinite when empty.
    pub fn extent(&self) -> Vec<f64> {
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        let mut duration = 0.0_f64;
        let points = self.tracks().flat_map(|tr| tr.column("x").iter().zip(tr.column("y")));
        let reference = self.reference_path.chunks_exact(2).map(|p| (&p[0], &p[1]));
        let vias = self.tracks().flat_map(|tr| tr.vias.chunks_exact(3)).map(|v| (&v[0], &v[1]));
        for (&x, &y) in points.chain(reference).chain(vias) {
            lo = lo.min(DVec2::new(x, y));
            hi = hi.max(DVec2::new(x, y));
        }
        for tr in self.tracks() {
            duration = duration.max(tr.column("t").last().copied().unwrap_or(0.0));
        }
        vec![duration, lo.x, lo.y, hi.x, hi.y]
    }

    /// The whole path of run `index` of controller `group`, for the view to mark the
    /// selected run under the others: one SVG path (`M x y x y ...`, in the units
    /// [`Playback::paths`] writes), thinned by `tolerance` and to at most `MAX_DRAWN_POINTS`
    /// samples as it thins them (the path's ends always kept); empty when that run is not held
    /// or has fewer than two samples.
    pub fn path(&self, group: u32, index: u32, tolerance: f64) -> Vec<u8> {
        let mut out = Vec::new();
        let Some(tr) = self.track(group, index) else { return out };
        let (x, y) = (tr.column("x"), tr.column("y"));
        let n = x.len().min(y.len());
        if n < 2 {
            return out;
        }
        let near = if tolerance.is_finite() && tolerance > 0.0 { tolerance * tolerance } else { 0.0 };
        // At most MAX_DRAWN_POINTS samples read, as `paths` reads them (a run may hold millions).
        let stride = stride_for(n);
        point(&mut out, b'M', x[0], y[0]);
        let mut last = (x[0], y[0]);
        for k in (stride..n - 1).step_by(stride).chain(core::iter::once(n - 1)) {
            let (dx, dy) = (x[k] - last.0, y[k] - last.1);
            if k + 1 == n || dx * dx + dy * dy >= near {
                point(&mut out, b' ', x[k], y[k]);
                last = (x[k], y[k]);
            }
        }
        out
    }

    /// The run whose path passes nearest the world point `(x, y)` (m), if within `within`
    /// m: `[group, index]` (its controller and start), else empty (for a click in the view,
    /// which selects that robot; in compare mode every law's paths are drawn, and any may
    /// be clicked). Each path is measured segment by segment over the samples `paths` draws
    /// (every n-th, as it thins them over all runs); a run of one sample by that point.
    pub fn nearest(&self, x: f64, y: f64, within: f64) -> Vec<u32> {
        let total: usize = self.tracks().map(Track::len).sum();
        let stride = stride_for(total);
        let p = DVec2::new(x, y);
        let mut best = (if within.is_finite() && within > 0.0 { within } else { 0.0 }, Vec::new());
        for (g, runs) in self.groups.iter().enumerate() {
            for (i, tr) in runs.iter().enumerate() {
                let Some(tr) = tr else { continue };
                let (xs, ys) = (tr.column("x"), tr.column("y"));
                let n = xs.len().min(ys.len());
                if n == 0 {
                    continue;
                }
                let mut a = DVec2::new(xs[0], ys[0]);
                let mut d = (a - p).length();
                for k in (stride..n).step_by(stride).chain((n > 1).then_some(n - 1)) {
                    let b = DVec2::new(xs[k], ys[k]);
                    let ab = b - a;
                    // (Not f64::clamp, whose check's message would bring core's float formatting
                    // into the package; the bounds are constants.)
                    #[allow(clippy::manual_clamp)]
                    let along = if ab.length_squared() > 0.0 {
                        ((p - a).dot(ab) / ab.length_squared()).max(0.0).min(1.0)
                    } else {
                        0.0
                    };
                    d = d.min((a + ab * along - p).length());
                    a = b;
                }
                if d < best.0 {
                    best = (d, vec![g as u32, i as u32]);
                }
            }
        }
        best.1
    }

    /// Every path as SVG path data (ASCII bytes, for a `TextDecoder`) in units of 0.1 mm
    /// (world axes, y up), one line per
    /// stretch of one style: `key path-data`. The key is `group * 256 + bin * 2 + future`:
    /// `bin` is round(24 |kappa| / kappa_max), 99 where core's monitor counts the
    /// curvature over the limit, and 0 for every controller but the first; `future` marks
    /// the part after `t`. The reference path comes first, keyed 65535.
    ///
    /// Within a stretch, a sample closer than `tolerance` (m) to the last point written is
    /// left out (the stretch's ends never are): the view passes a fraction of a screen
    /// pixel, so that a path has as many points as it can show (a Fig. 5 frame: 15 000
    /// samples, a few thousand points). 0 writes every sample.
    pub fn paths(&self, t: f64, tolerance: f64) -> Vec<u8> {
        let mut out = Vec::new();
        if self.reference_path.len() >= 4 {
            out.extend_from_slice(b"65535 ");
            for (k, p) in self.reference_path.chunks_exact(2).enumerate() {
                point(&mut out, if k == 0 { b'M' } else { b' ' }, p[0], p[1]);
            }
        }
        let points: usize = self.tracks().map(Track::len).sum();
        let stride = stride_for(points);
        let near = if tolerance.is_finite() && tolerance > 0.0 { tolerance * tolerance } else { 0.0 };
        for (g, group) in self.groups.iter().enumerate() {
            for tr in group.iter().flatten() {
                let (x, y, times) = (tr.column("x"), tr.column("y"), tr.column("t"));
                let n = x.len().min(y.len()).min(times.len()).min(tr.bins.len());
                let next = |k: usize| (k + stride).min(n - 1);
                let bin = |j: usize| if g == 0 { u32::from(tr.bins[j]) } else { 0 };
                let key_of = |j: usize| (g as u32) * 256 + bin(j) * 2 + u32::from(times[j] > t);
                let mut k = 0;
                let mut key = u32::MAX;
                let mut last = (f64::NAN, f64::NAN);
                while k + 1 < n {
                    let j = next(k);
                    if key_of(j) != key {
                        key = key_of(j);
                        if !out.is_empty() {
                            out.push(b'\n');
                        }
                        push_int(&mut out, i64::from(key));
                        point(&mut out, b' ', f64::NAN, 0.0);
                        point(&mut out, b'M', x[k], y[k]);
                        last = (x[k], y[k]);
                    }
                    let (dx, dy) = (x[j] - last.0, y[j] - last.1);
                    let ends = j + 1 >= n || key_of(next(j)) != key;
                    let close = dx * dx + dy * dy < near;
                    if ends || !close {
                        point(&mut out, b' ', x[j], y[j]);
                        last = (x[j], y[j]);
                    }
                    k = j;
                }
            }
        }
        out
    }
}

impl Playback {
    /// A run's track from its sample buffer.
    fn track_of(&self, samples: &Float64Array, vias: Vec<f64>) -> Track {
        let mut track = Track { flat: Float64Array::new(&samples.buffer()).to_vec(), bins: Vec::new(), vias };
        let limits = self.limits;
        let bin =
            |k: f64| if over_limit(&limits, k) { OVER } else { (k.abs() / limits.kappa_max * BINS).round() as u8 };
        track.bins = track.column("kappa").iter().map(|&k| bin(k)).collect();
        track
    }

    fn track(&self, group: u32, index: u32) -> Option<&Track> {
        self.groups.get(group as usize)?.get(index as usize)?.as_ref()
    }

    fn tracks(&self) -> impl Iterator<Item = &Track> {
        self.groups.iter().flatten().flatten()
    }
}

/// Appends `cmd x y` in path data units (`cmd` a space for an implicit line-to); only
/// `cmd` when `x` is NaN.
#[inline(never)]
fn point(out: &mut Vec<u8>, cmd: u8, x: f64, y: f64) {
    out.push(cmd);
    if x.is_nan() {
        return;
    }
    push_int(out, (x * UNITS).round() as i64);
    out.push(b' ');
    push_int(out, (y * UNITS).round() as i64);
}

/// Appends the decimal digits of `v`.
#[inline(never)]
fn push_int(out: &mut Vec<u8>, v: i64) {
    if v < 0 {
        out.push(b'-');
    }
    let mut digits = [0u8; 20];
    let mut n = v.unsigned_abs();
    let mut i = digits.len();
    loop {
        i -= 1;
        digits[i] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    out.extend_from_slice(&digits[i..]);
}

/// True if core's constraint monitor counts a curvature of `kappa` (1/m) over the limit.
fn over_limit(limits: &Limits, kappa: f64) -> bool {
    let mut monitor = Monitor::new(*limits);
    let command = Command { v: 1.0, omega: kappa };
    monitor.observe(command, command);
    monitor.violations.kappa > 0
}
