//! Compiling a scenario document into validated scenes and start poses.
//!
//! This is where the document's *shape* is checked: which fields each `type` uses and
//! needs, the start forms, the list of controllers, and the caps on one request. What the
//! values mean is checked once, by [`SceneBuilder::build`], which names the same document
//! fields. The result, [`Compiled`], holds only valid scenes: the runner and the simulator
//! take them as they are.

use super::scenario::{
    ActuatorDoc, ActuatorKind, ControllerDoc, ControllerKind, IntegratorKind, PathDoc, PathKind, PoseDoc, Scenario,
    StartDoc, TaskDoc, TaskKind,
};
use crate::error::Error;
use crate::geometry::{Path, PolarError, Pose};
use crate::law::{Aicardi, Astolfi, ControllerConfig, Kanayama, ParkKuipers};
use crate::model::{Actuator, Command, Limits, Task};
use crate::numeric::decimal::{Fixed, Plain, Sci, SciFixed};
use crate::record::SERIES;
use crate::runner::RunOptions;
use crate::sim::{Integrator, Scene, SimConfig};
use alloc::format;
use alloc::string::String;
use alloc::vec::Vec;
use glam::DVec2;

/// The steering lag's default time constant (s): a car-like robot's steering takes a few
/// tenths of a second, and from 0.3 s on the Fig. 5 starts' actual curvature stays within
/// kappa_max although the law's first command does not (README, *Reproducing the paper*).
const STEERING_TAU_KAPPA: f64 = 0.3;

/// Most robots (starts) one scenario may hold.
pub const MAX_ROBOTS: usize = 1000;
/// Most controllers one compare-mode scenario may list.
pub const MAX_CONTROLLERS: usize = 8;
/// Most samples one request may record over all its runs (robots times controllers): each
/// is one `f64` per series, so this bounds the recording at about 610 MB.
pub const MAX_TOTAL_SAMPLES: usize = 4_000_000;

/// A value a document may hold that is valid but far from what a wheeled robot has: worth a
/// word next to the field (the page shows it), not an error.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// What the warning is about, for a caller that acts on one kind.
    pub kind: WarningKind,
    /// The field's path (`limits.kappa_max`, `controller.k2`, ...).
    pub field: String,
    /// What is unusual about it, in the user's words.
    pub message: String,
}

/// What a [`Warning`] is about: a caller that acts on one kind asks for it by this, not by
/// the fields it names (the page's κmax note names a tight reference, warned on
/// `task.path.curvature` or `task.path.radius`, as the likely cause of a command over the
/// limit).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WarningKind {
    /// A limit far from a wheeled robot's: `limits.kappa_max` a turn of radius outside
    /// 0.01 … 20 m, `limits.v_max` outside 0.01 … 5 m/s.
    FarLimit,
    /// A reference path turning at more than 75 % of `limits.kappa_max`.
    TightReference,
    /// A Kim–Minor gain past what keeps the commands within the limits: `k1` over the
    /// paper's rule `v_max - v_des`, `k2` over ten times `v_max kappa_max`.
    FastGain,
    /// A controller that leaves a robot where it is (Kanayama along path following's
    /// waiting reference).
    IdleController,
    /// A coarse integration: `sim.tolerance` over 1e-6 m, or RK4's `sim.dt` over 20 ms.
    CoarseIntegration,
    /// A run counted as converged over 5 cm from its goal (`sim.stop_distance`).
    LooseStop,
}

impl WarningKind {
    /// The kind's name, in snake case: `far_limit`, `tight_reference`, `fast_gain`,
    /// `idle_controller`, `coarse_integration`, `loose_stop`.
    pub fn name(self) -> &'static str {
        match self {
            Self::FarLimit => "far_limit",
            Self::TightReference => "tight_reference",
            Self::FastGain => "fast_gain",
            Self::IdleController => "idle_controller",
            Self::CoarseIntegration => "coarse_integration",
            Self::LooseStop => "loose_stop",
        }
    }
}

/// A compiled scenario: one valid scene per controller, each start's world pose (or its
/// own error), and the runner's options.
#[derive(Clone, Debug, PartialEq)]
pub struct Compiled {
    /// One scene per controller, with its label (its `label`, else its type), in the
    /// document's order: one unless in compare mode.
    pub scenes: Vec<(String, Scene)>,
    /// Each start's world pose, or the error that start got (fields `starts[i]...`).
    pub starts: Vec<Result<Pose, Error>>,
    /// Zones and intermediate goals, as the document asks.
    pub options: RunOptions,
    /// Valid values far from a wheeled robot's, worth a word (see [`Warning`]).
    pub warnings: Vec<Warning>,
}

impl Compiled {
    /// The first controller's scene.
    pub fn scene(&self) -> &Scene {
        &self.scenes[0].1
    }

    /// Every start's pose, or the first bad start's error.
    pub fn poses(&self) -> Result<Vec<Pose>, Error> {
        self.starts.iter().cloned().collect()
    }
}

impl Scenario {
    /// Validates the document and builds its scenes and start poses.
    ///
    /// A document-level error (limits, task, controllers, actuator, sim, no starts, too
    /// many) is the `Err`. A bad start is not: its entry in [`Compiled::starts`] is its
    /// error, e.g. `starts[2].heading: missing`, and the other starts stand.
    pub fn compile(&self) -> Result<Compiled, Error> {
        self.compile_with(true, usize::MAX)
    }

    /// Like [`Scenario::compile`] for a request that brings its own starts (a basin map) or
    /// needs only the scene (the reference, the manifold's radius): the document's `starts`
    /// may be empty, are not compiled ([`Compiled::starts`] is empty) and do not count
    /// towards the bound on the samples recorded, for they are not run. Their number is
    /// still held to [`MAX_ROBOTS`].
    pub fn compile_scene(&self) -> Result<Compiled, Error> {
        self.compile_with(false, 0)
    }

    /// Like [`Scenario::compile`] for a request that runs only the first `limit` starts (the
    /// page's lab, which simulates 200): [`Compiled::starts`] holds those, the bound on the
    /// samples recorded in all ([`MAX_TOTAL_SAMPLES`]) counts those, and the document's
    /// own bound on its robots ([`MAX_ROBOTS`]) still holds for all of them.
    pub fn compile_first(&self, limit: usize) -> Result<Compiled, Error> {
        self.compile_with(true, limit)
    }

    fn compile_with(&self, need_starts: bool, limit: usize) -> Result<Compiled, Error> {
        let limits = Limits { v_max: self.limits.v_max, kappa_max: self.limits.kappa_max };
        let (task, intermediate_goals) = task(&self.task, &limits)?;
        let controllers = controllers(self, &limits)?;
        let (actuator, initial_motion) = actuator(&self.actuator)?;
        let s = self.sim;
        if let (Some(IntegratorKind::Rk4), Some(_)) = (s.integrator, s.tolerance) {
            return Err(Error::new("sim.tolerance", "not used by integrator 'rk4'"));
        }
        let sim = |controller: &ControllerConfig| SimConfig {
            dt: s.dt,
            duration: s.duration,
            stop_distance: s.stop_distance,
            record_every: s.record_every,
            integrator: match s.integrator.unwrap_or_else(|| default_integrator(controller)) {
                IntegratorKind::Rk4 => Integrator::Rk4,
                IntegratorKind::Adaptive => {
                    Integrator::Adaptive { tolerance: s.tolerance.unwrap_or(Integrator::DEFAULT_TOLERANCE) }
                }
            },
        };
        let mut scenes = Vec::with_capacity(controllers.len());
        for (field, label, controller) in controllers {
            let sim = sim(&controller);
            let scene = Scene::builder(task.clone())
                .limits(limits)
                .controller(controller)
                .actuator(actuator, initial_motion)
                .sim(sim)
                .build()
                // The builder names `controller.*`; in compare mode it is `controllers[i].*`.
                .map_err(|e| match e.field.strip_prefix("controller") {
                    Some(rest) if field != "controller" => Error { field: format!("{field}{rest}"), ..e },
                    _ => e,
                })?;
            scenes.push((label, scene));
        }
        if need_starts && self.starts.is_empty() {
            return Err(Error::new("starts", "empty: give at least one start"));
        }
        if self.starts.len() > MAX_ROBOTS {
            return Err(Error::new("starts", format!("{} robots, at most {MAX_ROBOTS}", self.starts.len())));
        }
        // Every run may record up to duration / dt / record_every samples (plus the first and
        // the last); all of them stay in memory until the request is answered.
        let run = &self.starts[..self.starts.len().min(limit)];
        let runs = run.len() * scenes.len();
        let per_run = scenes[0].1.sim().max_samples();
        let total = runs as f64 * per_run;
        if total > MAX_TOTAL_SAMPLES as f64 {
            return Err(Error::new(
                "sim.record_every",
                format!(
                    "{runs} runs of up to {} samples would record {}, at most {MAX_TOTAL_SAMPLES} in \
                     all (about {} MB): raise record_every, shorten sim.duration or run fewer starts",
                    Fixed(per_run, 0),
                    Fixed(total, 0),
                    MAX_TOTAL_SAMPLES * SERIES.len() * 8 / 1_000_000
                ),
            ));
        }
        let first = &scenes[0].1;
        let reference = first.task().initial_reference();
        let starts = run
            .iter()
            .enumerate()
            .map(|(i, st)| start(st, first, &reference).map_err(|e| e.within(&format!("starts[{i}]"))))
            .collect();
        let options = RunOptions { zones: s.zones, intermediate_goals, ..RunOptions::default() };
        let warnings = warnings(&scenes);
        Ok(Compiled { scenes, starts, options, warnings })
    }
}

/// A reference path tighter than this share of `kappa_max` gets a warning: Fig. 6's runs
/// converge at 0.133 1/s with `kappa_des = 2` (of 3), 0.100 at 2.25, 0.065 at 2.5, where
/// they have not converged in the preset's 60 s (about 0.4 (1 - kappa_des / kappa_max) 1/s);
/// from 2.9 on they pass through the reference with |kappa| peaks of 1e3 to 1e5 1/m, where
/// the integrators disagree (the bearing is singular at e = 0).
const TIGHT_REFERENCE: f64 = 0.75;

/// The field of a reference path that turns tighter than [`TIGHT_REFERENCE`] of
/// `kappa_max` (an arc's `curvature`, a waypoint path's corner `radius`) and the share.
fn tight_reference(scene: &Scene) -> Option<(&'static str, f64)> {
    let path = match scene.task() {
        Task::Trajectory { path, .. } | Task::PathFollowing { path, .. } => path,
        Task::Posture { .. } => return None,
    };
    let share = path.max_abs_curvature() / scene.limits().kappa_max;
    let field = if path.corner_radius().is_some() { "task.path.radius" } else { "task.path.curvature" };
    (share > TIGHT_REFERENCE).then_some((field, share))
}

/// The valid values of a compiled scenario that are far from what a wheeled robot has, or
/// outside what the paper's results assume (a reference turning close to `kappa_max`).
fn warnings(scenes: &[(String, Scene)]) -> Vec<Warning> {
    let mut out = Vec::new();
    let mut warn = |kind, field: &str, message: String| out.push(Warning { kind, field: field.into(), message });
    let Some((_, scene)) = scenes.first() else { return out };
    let l = scene.limits();
    let radius = 1.0 / l.kappa_max;
    if !(0.01..=20.0).contains(&radius) {
        warn(
            WarningKind::FarLimit,
            "limits.kappa_max",
            format!(
                "{} 1/m is a tightest turn of radius {} m, far from a wheeled robot's (the paper's: 0.33 m)",
                Plain(l.kappa_max),
                SciFixed(radius, 3)
            ),
        );
    }
    if !(0.01..=5.0).contains(&l.v_max) {
        warn(
            WarningKind::FarLimit,
            "limits.v_max",
            format!("{} m/s is far from a wheeled robot's top speed (the paper's: 0.5 m/s)", Plain(l.v_max)),
        );
    }
    if let Some((field, share)) = tight_reference(scene) {
        warn(
            WarningKind::TightReference,
            field,
            format!(
                "the reference turns at {} % of limits.kappa_max, leaving the robot little curvature to correct \
                 its error with: runs converge slowly or not at all, and one that passes through the reference \
                 commands |kappa| far over the limit (the paper's bounds hold for references well inside the limits)",
                Fixed(100.0 * share, 0)
            ),
        );
    }
    for (i, (_, scene)) in scenes.iter().enumerate() {
        let field = |name: &str| {
            if scenes.len() > 1 {
                format!("controllers[{i}].{name}")
            } else {
                format!("controller.{name}")
            }
        };
        if let ControllerConfig::KimMinor { k1, k2, .. } = scene.controller() {
            let turn = l.v_max * l.kappa_max;
            if let Some(k2) = k2.filter(|k2| *k2 > 10.0 * turn) {
                warn(
                    WarningKind::FastGain,
                    &field("k2"),
                    format!(
                        "{} rad/s is more than ten times v_max kappa_max = {} rad/s, the most the paper's rule gives: \
                         the angle correction will turn the robot that fast",
                        Plain(k2),
                        Plain(turn)
                    ),
                );
            }
            // |v| = |k1 tanh z1 + ...| reaches k1 + v_des: the paper's rule k1 = v_max - v_des
            // is the largest that keeps |v| <= v_max (found by a review: k1 = 5 drove every
            // Fig. 5 robot at about 5 m/s, unwarned, where the warning waited for ten times v_max).
            let (v_des, _) = scene.task().design_reference();
            let most = l.v_max - v_des;
            if let Some(k1) = k1.filter(|k1| *k1 > most * (1.0 + 1e-9)) {
                let most = libm::round(most * 1e9) / 1e9; // (written without 0.049999999999999996)
                warn(
                    WarningKind::FastGain,
                    &field("k1"),
                    format!(
                        "{} m/s is more than v_max - v_des = {} m/s, the paper's rule: the law will command \
                         speeds above v_max (up to k1 + v_des)",
                        Plain(k1),
                        Plain(most)
                    ),
                );
            }
        }
        if matches!(scene.controller(), ControllerConfig::Kanayama { .. })
            && matches!(scene.task(), crate::model::Task::PathFollowing { .. })
        {
            warn(
                WarningKind::IdleController,
                &field("type"),
                String::from(
                    "kanayama tracks a moving reference, and path following's reference waits (v_r = 0) for a robot \
                     farther than task.wait_distance: such a robot beside its reference gets v = omega = 0 and stays",
                ),
            );
        }
    }
    match scene.sim().integrator {
        Integrator::Adaptive { tolerance } if tolerance > 1e-6 => warn(
            WarningKind::CoarseIntegration,
            "sim.tolerance",
            format!(
                "{} m per step: the trajectory may be off by more than a micrometre (the default is 1e-10 m)",
                Sci(tolerance)
            ),
        ),
        Integrator::Rk4 if scene.sim().dt > 0.02 => warn(
            WarningKind::CoarseIntegration,
            "sim.dt",
            format!("{} s: RK4 at this step is coarse; the paper's figures use 1 ms", Plain(scene.sim().dt)),
        ),
        _ => {}
    }
    if scene.sim().stop_distance > 0.05 {
        warn(
            WarningKind::LooseStop,
            "sim.stop_distance",
            format!("{} m: a run counts as converged that far from its goal", Plain(scene.sim().stop_distance)),
        );
    }
    out
}

/// The integrator a controller runs with when the document names none: the adaptive one,
/// but for Astolfi's law, whose command switches (driving backwards when the goal is behind,
/// and clamped): on a switching surface the error control can only chatter, where RK4's
/// fixed step chatters at `dt` for a hundredth of the work.
fn default_integrator(controller: &ControllerConfig) -> IntegratorKind {
    match controller {
        ControllerConfig::Astolfi(_) => IntegratorKind::Rk4,
        _ => IntegratorKind::Adaptive,
    }
}

/// Errors for fields set that the block's type does not use.
fn unused(block: &str, kind: &str, fields: &[(&str, bool)]) -> Result<(), Error> {
    match fields.iter().find(|(_, set)| *set) {
        Some((name, _)) => Err(Error::new(format!("{block}.{name}"), format!("not used by type '{kind}'"))),
        None => Ok(()),
    }
}

fn required<T: Copy>(v: Option<T>, field: &str, kind: &str) -> Result<T, Error> {
    v.ok_or_else(|| Error::new(field, format!("missing (type '{kind}' needs it)")))
}

fn pose(p: &PoseDoc) -> Pose {
    Pose::new(p.x, p.y, p.heading)
}

/// The task and whether posture starts plan intermediate goals (`None`: the default, Kim–Minor
/// only).
fn task(t: &TaskDoc, limits: &Limits) -> Result<(Task, Option<bool>), Error> {
    let need_path = |kind: &str| {
        t.path.as_ref().ok_or_else(|| Error::new("task.path", format!("missing (type '{kind}' needs it)")))
    };
    Ok(match t.kind {
        TaskKind::Posture => {
            let set = [
                ("path", t.path.is_some()),
                ("speed", t.speed.is_some()),
                ("wait_distance", t.wait_distance.is_some()),
            ];
            unused("task", "posture", &set)?;
            (Task::Posture { goal: pose(&t.goal.unwrap_or_default()) }, t.intermediate_goals)
        }
        TaskKind::Trajectory => {
            let set = [
                ("goal", t.goal.is_some()),
                ("intermediate_goals", t.intermediate_goals.is_some()),
                ("wait_distance", t.wait_distance.is_some()),
            ];
            unused("task", "trajectory", &set)?;
            let path = path(need_path("trajectory")?, limits)?;
            (Task::Trajectory { path, speed: required(t.speed, "task.speed", "trajectory")? }, None)
        }
        TaskKind::Path => {
            unused(
                "task",
                "path",
                &[("goal", t.goal.is_some()), ("intermediate_goals", t.intermediate_goals.is_some())],
            )?;
            let path = path(need_path("path")?, limits)?;
            let speed = required(t.speed, "task.speed", "path")?;
            (Task::PathFollowing { path, speed, wait_distance: t.wait_distance.unwrap_or(1.0) }, None)
        }
    })
}

fn path(doc: &PathDoc, limits: &Limits) -> Result<Path, Error> {
    let kind =
        doc.kind.ok_or_else(|| Error::new("task.path.type", "missing: give \"arc\", \"line\" or \"waypoints\""))?;
    let start = || pose(&doc.start.unwrap_or_default());
    match kind {
        PathKind::Arc => {
            unused("task.path", "arc", &[("points", doc.points.is_some()), ("radius", doc.radius.is_some())])?;
            Ok(Path::arc(start(), required(doc.curvature, "task.path.curvature", "arc")?))
        }
        PathKind::Line => {
            let set = [
                ("curvature", doc.curvature.is_some()),
                ("points", doc.points.is_some()),
                ("radius", doc.radius.is_some()),
            ];
            unused("task.path", "line", &set)?;
            Ok(Path::line(start()))
        }
        PathKind::Waypoints => {
            unused(
                "task.path",
                "waypoints",
                &[("start", doc.start.is_some()), ("curvature", doc.curvature.is_some())],
            )?;
            let points = doc
                .points
                .as_deref()
                .ok_or_else(|| Error::new("task.path.points", "missing (type 'waypoints' needs it)"))?;
            // The default corner radius is twice the tightest turn. With limits that are
            // not valid (the scene's builder names them) any radius will do meanwhile.
            let tightest = 1.0 / limits.kappa_max;
            // (A radius given as 1 / kappa_max rounded is that: see Limits::radius_from.)
            let radius = match doc.radius {
                Some(r) => limits.radius_from(r).unwrap_or(r),
                None if tightest.is_finite() && tightest > 0.0 => 2.0 * tightest,
                None => 1e-9,
            };
            if !(radius.is_finite() && radius > 0.0) {
                return Err(Error::new("task.path.radius", format!("must be > 0, got {}", Plain(radius))));
            }
            let pts: Vec<DVec2> = points.iter().map(|&[x, y]| DVec2::new(x, y)).collect();
            Path::waypoints(&pts, radius).map_err(|e| {
                let field = if points.len() < 2 {
                    String::from("task.path.points")
                } else {
                    format!("task.path.points[{}]", e.index)
                };
                Error::new(field, e.message)
            })
        }
    }
}

/// Every controller to run: `(field, label, config)`.
fn controllers(doc: &Scenario, limits: &Limits) -> Result<Vec<(String, String, ControllerConfig)>, Error> {
    let docs: Vec<(String, &ControllerDoc)> = match (&doc.controller, &doc.controllers) {
        (Some(_), Some(_)) => return Err(Error::new("controllers", "give either controller or controllers, not both")),
        (_, Some(list)) if list.is_empty() => {
            return Err(Error::new("controllers", "empty: list at least one controller"))
        }
        (_, Some(list)) if list.len() > MAX_CONTROLLERS => {
            return Err(Error::new("controllers", format!("{} controllers, at most {MAX_CONTROLLERS}", list.len())))
        }
        (_, Some(list)) => list.iter().enumerate().map(|(i, d)| (format!("controllers[{i}]"), d)).collect(),
        (one, None) => {
            static DEFAULT: ControllerDoc = ControllerDoc::DEFAULT;
            alloc::vec![(String::from("controller"), one.as_ref().unwrap_or(&DEFAULT))]
        }
    };
    let mut out: Vec<(String, String, ControllerConfig)> = Vec::with_capacity(docs.len());
    // The field of the controller already labelled `label`, if any.
    let owner = |out: &[(String, String, ControllerConfig)], label: &str| {
        out.iter().find(|(_, l, _)| l == label).map(|(field, _, _)| field.clone())
    };
    for (field, d) in docs {
        let config = controller(d, limits).map_err(|e| e.within(&field))?;
        let label = match &d.label {
            Some(label) if label.trim().is_empty() => {
                return Err(Error::new(
                    format!("{field}.label"),
                    "empty: give the controller a name, or leave label out for its type's",
                ));
            }
            Some(label) => match owner(&out, label) {
                Some(other) => {
                    return Err(Error::new(
                        format!("{field}.label"),
                        format!("\"{label}\" is {other}'s label too: give each controller its own"),
                    ))
                }
                None => label.clone(),
            },
            // Unlabelled controllers of one type are told apart by number: "kim_minor 2".
            None => {
                let name = config.name();
                let mut label = String::from(name);
                for n in 2.. {
                    if owner(&out, &label).is_none() {
                        break;
                    }
                    label = format!("{name} {n}");
                }
                label
            }
        };
        out.push((field, label, config));
    }
    Ok(out)
}

/// The controller a block describes; errors name fields relative to the block.
fn controller(d: &ControllerDoc, limits: &Limits) -> Result<ControllerConfig, Error> {
    let set = |v: &Option<f64>| v.is_some();
    let km = [("k1", set(&d.k1)), ("k2", set(&d.k2)), ("radius", set(&d.radius))];
    let ai = [("gamma", set(&d.gamma)), ("k", set(&d.k)), ("h", set(&d.h))];
    let ast = [
        ("k_rho", set(&d.k_rho)),
        ("k_alpha", set(&d.k_alpha)),
        ("k_beta", set(&d.k_beta)),
        ("reverse", d.reverse.is_some()),
        ("v_clamp", set(&d.v_clamp)),
        ("omega_clamp", set(&d.omega_clamp)),
    ];
    let pk = [
        ("k_phi", set(&d.k_phi)),
        ("k_delta", set(&d.k_delta)),
        ("beta", set(&d.beta)),
        ("lambda", set(&d.lambda)),
        ("slowdown_radius", set(&d.slowdown_radius)),
        ("deceleration_max", set(&d.deceleration_max)),
        ("v_linear_min", set(&d.v_linear_min)),
        ("v_linear_max", set(&d.v_linear_max)),
        ("v_angular_max", set(&d.v_angular_max)),
    ];
    let kn = [("k_x", set(&d.k_x)), ("k_y", set(&d.k_y)), ("k_theta", set(&d.k_theta))];
    type Params<'a> = &'a [(&'a str, bool)];
    let groups: [(ControllerKind, &str, Params); 5] = [
        (ControllerKind::KimMinor, "kim_minor", &km),
        (ControllerKind::Aicardi, "aicardi", &ai),
        (ControllerKind::Astolfi, "astolfi", &ast),
        (ControllerKind::ParkKuipers, "park_kuipers", &pk),
        (ControllerKind::Kanayama, "kanayama", &kn),
    ];
    let name = groups.iter().find(|(kind, ..)| *kind == d.kind).map_or("", |(_, name, _)| *name);
    for (kind, _, fields) in groups {
        if kind != d.kind {
            if let Some((field, _)) = fields.iter().find(|(_, s)| *s) {
                return Err(Error::new(*field, format!("not a parameter of type '{name}'")));
            }
        }
    }
    Ok(match d.kind {
        // (A radius given as 1 / kappa_max rounded is that: see Limits::radius_from.)
        ControllerKind::KimMinor => ControllerConfig::KimMinor {
            k1: d.k1,
            k2: d.k2,
            radius: d.radius.map(|r| limits.radius_from(r).unwrap_or(r)),
        },
        ControllerKind::Aicardi => {
            let a = Aicardi::default();
            ControllerConfig::Aicardi(Aicardi {
                gamma: d.gamma.unwrap_or(a.gamma),
                k: d.k.unwrap_or(a.k),
                h: d.h.unwrap_or(a.h),
            })
        }
        ControllerKind::Astolfi => {
            let a = Astolfi::default();
            ControllerConfig::Astolfi(Astolfi {
                k_rho: d.k_rho.unwrap_or(a.k_rho),
                k_alpha: d.k_alpha.unwrap_or(a.k_alpha),
                k_beta: d.k_beta.unwrap_or(a.k_beta),
                reverse: d.reverse.unwrap_or(a.reverse),
                v_clamp: d.v_clamp,
                omega_clamp: d.omega_clamp,
            })
        }
        ControllerKind::ParkKuipers => {
            let p = ParkKuipers::default();
            ControllerConfig::ParkKuipers(ParkKuipers {
                k_phi: d.k_phi.unwrap_or(p.k_phi),
                k_delta: d.k_delta.unwrap_or(p.k_delta),
                beta: d.beta.unwrap_or(p.beta),
                lambda: d.lambda.unwrap_or(p.lambda),
                slowdown_radius: d.slowdown_radius.unwrap_or(p.slowdown_radius),
                deceleration_max: d.deceleration_max,
                v_linear_min: d.v_linear_min.unwrap_or(p.v_linear_min),
                v_linear_max: d.v_linear_max.unwrap_or(p.v_linear_max),
                v_angular_max: d.v_angular_max.unwrap_or(p.v_angular_max),
            })
        }
        ControllerKind::Kanayama => {
            let k = Kanayama::default();
            ControllerConfig::Kanayama(Kanayama {
                k_x: d.k_x.unwrap_or(k.k_x),
                k_y: d.k_y.unwrap_or(k.k_y),
                k_theta: d.k_theta.unwrap_or(k.k_theta),
            })
        }
    })
}

fn actuator(a: &ActuatorDoc) -> Result<(Actuator, Command), Error> {
    let set = |name: &'static str, v: Option<f64>| (name, v.is_some());
    let motion = Command { v: a.v0.unwrap_or(0.0), omega: a.omega0.unwrap_or(0.0) };
    Ok(match a.kind {
        ActuatorKind::Ideal => {
            let fields = [
                set("tau_v", a.tau_v),
                set("tau_omega", a.tau_omega),
                set("tau_kappa", a.tau_kappa),
                set("v0", a.v0),
                set("omega0", a.omega0),
                set("kappa0", a.kappa0),
            ];
            unused("actuator", "ideal", &fields)?;
            (Actuator::Ideal, Command::default())
        }
        ActuatorKind::FirstOrder => {
            unused("actuator", "first_order", &[set("tau_kappa", a.tau_kappa), set("kappa0", a.kappa0)])?;
            (Actuator::FirstOrder { tau_v: a.tau_v.unwrap_or(0.1), tau_omega: a.tau_omega.unwrap_or(0.1) }, motion)
        }
        ActuatorKind::Steering => {
            unused("actuator", "steering", &[set("tau_omega", a.tau_omega), set("omega0", a.omega0)])?;
            let kappa0 = a.kappa0.unwrap_or(0.0);
            let steering = Actuator::Steering {
                tau_v: a.tau_v.unwrap_or(0.1),
                tau_kappa: a.tau_kappa.unwrap_or(STEERING_TAU_KAPPA),
                kappa0,
            };
            (steering, Command { v: motion.v, omega: motion.v * kappa0 })
        }
    })
}

/// The world pose of a start for `scene`, whose reference at `t = 0` is `reference`.
/// Errors name fields relative to the start.
fn start(st: &StartDoc, scene: &Scene, reference: &Pose) -> Result<Pose, Error> {
    let cart = [("x", st.x), ("y", st.y), ("heading", st.heading)];
    let polar = [("e", st.e), ("theta", st.theta), ("alpha", st.alpha)];
    // A number that is not finite (JavaScript's NaN, or the text "NaN" in JSON) refuses
    // the start, named by its own field.
    for (name, v) in cart.iter().chain(&polar) {
        if let Some(v) = v.filter(|v| !v.is_finite()) {
            let shown = if v.is_nan() {
                "NaN"
            } else if v > 0.0 {
                "Infinity"
            } else {
                "-Infinity"
            };
            return Err(Error::new(*name, format!("not finite ({shown})")));
        }
    }
    let any = |fs: &[(&str, Option<f64>)]| fs.iter().any(|(_, v)| v.is_some());
    let get = |fs: &[(&'static str, Option<f64>)], kind: &str| -> Result<[f64; 3], Error> {
        let mut out = [0.0; 3];
        for (slot, (name, v)) in out.iter_mut().zip(fs) {
            let names: Vec<&str> = fs.iter().map(|(n, _)| *n).collect();
            *slot =
                v.ok_or_else(|| Error::new(*name, format!("missing (a {kind} start needs {})", names.join(", "))))?;
        }
        Ok(out)
    };
    let (pose, on_reference) = match (any(&cart), any(&polar)) {
        (true, true) => return Err(Error::new("", "give either x, y, heading or e, theta, alpha, not both")),
        (false, false) => return Err(Error::new("", "empty start: give x, y, heading or e, theta, alpha")),
        (true, false) => {
            let [x, y, heading] = get(&cart, "Cartesian")?;
            (Pose::new(x, y, heading), "x")
        }
        (false, true) => {
            let [e, theta, alpha] = get(&polar, "polar")?;
            if e < 0.0 {
                return Err(Error::new("e", "negative distance"));
            }
            (PolarError { e, theta, alpha }.robot_pose(reference), "e")
        }
    };
    // The scene's own check; a polar start's resolved position is named by its `e`, and a
    // start on the reference point by the field that put it there.
    scene.check_start(&pose).map_err(|e| match e.field.as_str() {
        "" => Error { field: on_reference.into(), ..e },
        "x" | "y" if on_reference == "e" => Error { field: "e".into(), ..e },
        _ => e,
    })?;
    Ok(pose)
}
