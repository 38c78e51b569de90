//! The scenario document (docs/scenario.md): serde types, defaults, and validation naming each field.

use crate::actuator::Actuator;
use crate::baselines::{Aicardi, Astolfi, Kanayama, ParkKuipers};
use crate::control::{Command, Limits};
use crate::controller::ControllerConfig;
use crate::error::Error;
use crate::metrics::SERIES;
use crate::path::Path;
use crate::polar::{PolarError, E_GUARD};
use crate::pose::Pose;
use crate::sim::{Run, Scene, SimConfig, DT_RANGE, MAX_SAMPLES, MAX_STEPS};
use crate::task::Task;
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// Most robots (starts) one scenario may hold.
pub const MAX_ROBOTS: usize = 1000;
/// Most samples one request may record over all its runs (robots times controllers): each
/// is 19 `f64`s, so this bounds the recording at about 610 MB.
pub const MAX_TOTAL_SAMPLES: usize = 4_000_000;
/// Longest accepted `sim.duration` (s).
pub const MAX_DURATION: f64 = 3600.0;

/// A scenario: limits, task, starts, controller, actuator and integration settings.
///
/// Every block but `starts` may be omitted and takes the documented defaults: the
/// paper's limits, posture regulation to the origin, the paper's gain rule, an ideal
/// actuator, `dt = 1 ms` for 60 s. Unknown fields are rejected when deserializing.
///
/// ```
/// let doc: pathmanifold::Scenario = serde_json::from_str(
///     r#"{ "starts": [ { "e": 2, "theta": 3.141592653589793, "alpha": 3.141592653589793 } ] }"#,
/// ).unwrap();
/// let runs = pathmanifold::simulate(&doc).unwrap();
/// assert!(runs[0].summary.converged);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// `"$schema"`: the JSON Schema this document follows (the examples name
    /// `../docs/scenario.schema.json`), so editors can find it; ignored by the simulation.
    #[serde(rename = "$schema", default, skip_serializing_if = "Option::is_none")]
    pub schema: Option<String>,
    /// Free text naming the scenario (shown by the page); not used by the simulation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Velocity and curvature limits.
    #[serde(default)]
    pub limits: LimitsDoc,
    /// The task.
    #[serde(default)]
    pub task: TaskDoc,
    /// One robot per entry, Cartesian or polar.
    pub starts: Vec<StartDoc>,
    /// The controller and its gains (default: Kim–Minor with the paper's rule).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub controller: Option<ControllerDoc>,
    /// Compare mode: several controllers run from the same starts (instead of `controller`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub controllers: Option<Vec<ControllerDoc>>,
    /// The actuator model.
    #[serde(default)]
    pub actuator: ActuatorDoc,
    /// Integration settings.
    #[serde(default)]
    pub sim: SimDoc,
}

/// `limits`: `v_max` (m/s) and `kappa_max` (1/m), both `> 0`. Defaults: 0.5 and 3.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LimitsDoc {
    /// Largest speed (m/s).
    pub v_max: f64,
    /// Largest curvature (1/m).
    pub kappa_max: f64,
}

impl Default for LimitsDoc {
    fn default() -> Self {
        LimitsDoc { v_max: Limits::PAPER.v_max, kappa_max: Limits::PAPER.kappa_max }
    }
}

/// A pose: `x`, `y` (m), `heading` (rad). Each defaults to 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PoseDoc {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
    /// Heading (rad).
    pub heading: f64,
}

impl PoseDoc {
    fn check(&self, field: &str) -> Result<Pose, Error> {
        finite(self.x, &format!("{field}.x"))?;
        finite(self.y, &format!("{field}.y"))?;
        finite(self.heading, &format!("{field}.heading"))?;
        Ok(Pose::new(self.x, self.y, self.heading))
    }
}

/// `task.type`: which task.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TaskKind {
    /// Posture regulation to `goal`.
    #[default]
    Posture,
    /// Trajectory tracking: the reference moves along `path` at `speed` by the clock.
    Trajectory,
    /// Path following: the reference moves along `path` at up to `speed`, waiting for a far robot.
    Path,
}

/// `task`: what the robots are asked to do (default: posture regulation to the origin).
///
/// * `posture`: `goal` (default origin), `intermediate_goals` (default true);
/// * `trajectory`: `path`, `speed` (m/s, `0 <= speed < v_max`);
/// * `path`: `path`, `speed`, `wait_distance` (m, default 1).
///
/// A field that the chosen type does not use is an error.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskDoc {
    /// The task type.
    #[serde(rename = "type", default)]
    pub kind: TaskKind,
    /// Posture: the goal pose.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal: Option<PoseDoc>,
    /// Posture: plan intermediate goals for starts that need them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intermediate_goals: Option<bool>,
    /// Trajectory and path: the reference path.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path: Option<PathDoc>,
    /// Trajectory and path: reference speed `v_des` (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<f64>,
    /// Path: distance (m) beyond which the reference waits.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wait_distance: Option<f64>,
}

/// `path.type`: which kind of path.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PathKind {
    /// Endless arc of constant signed `curvature` from `start`.
    Arc,
    /// Endless straight line from `start`.
    Line,
    /// Lines through `points` with corners rounded by arcs of `radius`.
    Waypoints,
}

/// A reference path.
///
/// * `arc`: `start` (default origin), `curvature` (1/m, signed, `|curvature| <= kappa_max`);
/// * `line`: `start`;
/// * `waypoints`: `points` ([x, y] in m; at least two, no two consecutive equal),
///   `radius` (m, `>= 1 / kappa_max`, default `2 / kappa_max`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathDoc {
    /// The path type.
    #[serde(rename = "type")]
    pub kind: PathKind,
    /// Arc and line: start pose.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<PoseDoc>,
    /// Arc: signed curvature (1/m), positive to the left.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub curvature: Option<f64>,
    /// Waypoints: the points.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points: Option<Vec<[f64; 2]>>,
    /// Waypoints: corner radius (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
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

/// One start: either Cartesian `x`, `y`, `heading` (world; m, rad) or polar `e`, `theta`,
/// `alpha` relative to the reference at `t = 0` (m, rad).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StartDoc {
    /// x (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x: Option<f64>,
    /// y (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y: Option<f64>,
    /// Heading (rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading: Option<f64>,
    /// Distance error (m), `> 0`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub e: Option<f64>,
    /// Polar bearing theta (rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub theta: Option<f64>,
    /// Polar bearing alpha (rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha: Option<f64>,
}

impl StartDoc {
    /// A Cartesian start.
    pub fn pose(x: f64, y: f64, heading: f64) -> Self {
        StartDoc { x: Some(x), y: Some(y), heading: Some(heading), ..Default::default() }
    }

    /// A polar start.
    pub fn polar(e: f64, theta: f64, alpha: f64) -> Self {
        StartDoc { e: Some(e), theta: Some(theta), alpha: Some(alpha), ..Default::default() }
    }

    /// The world pose of this start for a reference at `reference` at `t = 0`.
    pub fn resolve(&self, reference: &Pose) -> Result<Pose, Error> {
        let cart = [("x", self.x), ("y", self.y), ("heading", self.heading)];
        let polar = [("e", self.e), ("theta", self.theta), ("alpha", self.alpha)];
        let any = |fs: &[(&str, Option<f64>)]| fs.iter().any(|(_, v)| v.is_some());
        let get = |fs: &[(&'static str, Option<f64>)], kind: &str| -> Result<[f64; 3], Error> {
            let mut out = [0.0; 3];
            for (slot, (name, v)) in out.iter_mut().zip(fs) {
                let v = v.ok_or_else(|| Error::new(*name, format!("missing (a {kind} start needs {})", names(fs))))?;
                *slot = finite(v, name)?;
            }
            Ok(out)
        };
        let pose = match (any(&cart), any(&polar)) {
            (true, true) => return Err(Error::new("", "give either x, y, heading or e, theta, alpha, not both")),
            (false, false) => return Err(Error::new("", "empty start: give x, y, heading or e, theta, alpha")),
            (true, false) => {
                let [x, y, heading] = get(&cart, "Cartesian")?;
                Pose::new(x, y, heading)
            }
            (false, true) => {
                let [e, theta, alpha] = get(&polar, "polar")?;
                if e < 0.0 {
                    return Err(Error::new("e", "negative distance"));
                }
                PolarError { e, theta, alpha }.robot_pose(reference)
            }
        };
        if (pose.position - reference.position).length() < E_GUARD {
            let field = if any(&cart) { "x" } else { "e" };
            return Err(Error::new(field, "the start is at the reference point (e = 0), where theta is undefined"));
        }
        Ok(pose)
    }
}

fn names(fs: &[(&str, Option<f64>)]) -> String {
    let v: Vec<&str> = fs.iter().map(|(n, _)| *n).collect();
    v.join(", ")
}

/// `controller.type`: which law.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControllerKind {
    /// Kim & Minor 2008, eqs. (7)-(8): `k1`, `k2`, `radius`.
    #[default]
    KimMinor,
    /// Aicardi et al. 1995: `gamma`, `k`, `h`.
    Aicardi,
    /// Astolfi 1999 in Siegwart & Nourbakhsh's form: `k_rho`, `k_alpha`, `k_beta`, `reverse`, `v_clamp`, `omega_clamp`.
    Astolfi,
    /// Park & Kuipers 2011 as in nav2: `k_phi`, `k_delta`, `beta`, `lambda`, `slowdown_radius`,
    /// `deceleration_max`, `v_linear_min`, `v_linear_max`, `v_angular_max`.
    ParkKuipers,
    /// Kanayama et al. 1990 (tracking and path tasks): `k_x`, `k_y`, `k_theta`.
    Kanayama,
}

/// `controller`: the law and its parameters; `null` or absent takes the default (for
/// Kim–Minor, the paper's rule). Parameters of another type are an error.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerDoc {
    /// The law.
    #[serde(rename = "type", default)]
    pub kind: ControllerKind,
    /// A label for compare mode (default: the type).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    /// Kim–Minor k1 (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k1: Option<f64>,
    /// Kim–Minor k2 (rad/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k2: Option<f64>,
    /// Kim–Minor manifold radius (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Aicardi gamma (1/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma: Option<f64>,
    /// Aicardi k (1/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k: Option<f64>,
    /// Aicardi h.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h: Option<f64>,
    /// Astolfi k_rho (1/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_rho: Option<f64>,
    /// Astolfi k_alpha (1/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_alpha: Option<f64>,
    /// Astolfi k_beta (1/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_beta: Option<f64>,
    /// Astolfi: drive backwards when the goal is behind.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reverse: Option<bool>,
    /// Astolfi |v| clamp (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_clamp: Option<f64>,
    /// Astolfi |omega| clamp (rad/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub omega_clamp: Option<f64>,
    /// Park–Kuipers k_phi.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_phi: Option<f64>,
    /// Park–Kuipers k_delta.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_delta: Option<f64>,
    /// Park–Kuipers beta.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta: Option<f64>,
    /// Park–Kuipers lambda.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lambda: Option<f64>,
    /// Park–Kuipers slowdown radius (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slowdown_radius: Option<f64>,
    /// Park–Kuipers deceleration limit (m/s²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub deceleration_max: Option<f64>,
    /// Park–Kuipers minimum speed (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_linear_min: Option<f64>,
    /// Park–Kuipers maximum speed (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_linear_max: Option<f64>,
    /// Park–Kuipers maximum |omega| (rad/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_angular_max: Option<f64>,
    /// Kanayama K_x (1/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_x: Option<f64>,
    /// Kanayama K_y (1/m²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_y: Option<f64>,
    /// Kanayama K_theta (1/m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_theta: Option<f64>,
}

impl ControllerDoc {
    /// Kim–Minor with the paper's rule, every parameter unset.
    pub const DEFAULT: ControllerDoc = ControllerDoc {
        kind: ControllerKind::KimMinor,
        label: None,
        k1: None,
        k2: None,
        radius: None,
        gamma: None,
        k: None,
        h: None,
        k_rho: None,
        k_alpha: None,
        k_beta: None,
        reverse: None,
        v_clamp: None,
        omega_clamp: None,
        k_phi: None,
        k_delta: None,
        beta: None,
        lambda: None,
        slowdown_radius: None,
        deceleration_max: None,
        v_linear_min: None,
        v_linear_max: None,
        v_angular_max: None,
        k_x: None,
        k_y: None,
        k_theta: None,
    };

    /// The controller this block describes; errors name fields relative to the block.
    pub fn config(&self) -> Result<ControllerConfig, Error> {
        let d = self;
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
        let groups: [(ControllerKind, &[(&str, bool)]); 5] = [
            (ControllerKind::KimMinor, &km),
            (ControllerKind::Aicardi, &ai),
            (ControllerKind::Astolfi, &ast),
            (ControllerKind::ParkKuipers, &pk),
            (ControllerKind::Kanayama, &kn),
        ];
        let name = ControllerConfig::from_kind(d.kind).name();
        for (kind, fields) in groups {
            if kind != d.kind {
                if let Some((field, _)) = fields.iter().find(|(_, s)| *s) {
                    return Err(Error::new(*field, format!("not a parameter of type '{name}'")));
                }
            }
        }
        Ok(match ControllerConfig::from_kind(d.kind) {
            ControllerConfig::KimMinor { .. } => ControllerConfig::KimMinor { k1: d.k1, k2: d.k2, radius: d.radius },
            ControllerConfig::Aicardi(a) => ControllerConfig::Aicardi(Aicardi {
                gamma: d.gamma.unwrap_or(a.gamma),
                k: d.k.unwrap_or(a.k),
                h: d.h.unwrap_or(a.h),
            }),
            ControllerConfig::Astolfi(a) => ControllerConfig::Astolfi(Astolfi {
                k_rho: d.k_rho.unwrap_or(a.k_rho),
                k_alpha: d.k_alpha.unwrap_or(a.k_alpha),
                k_beta: d.k_beta.unwrap_or(a.k_beta),
                reverse: d.reverse.unwrap_or(a.reverse),
                v_clamp: d.v_clamp,
                omega_clamp: d.omega_clamp,
            }),
            ControllerConfig::ParkKuipers(p) => ControllerConfig::ParkKuipers(ParkKuipers {
                k_phi: d.k_phi.unwrap_or(p.k_phi),
                k_delta: d.k_delta.unwrap_or(p.k_delta),
                beta: d.beta.unwrap_or(p.beta),
                lambda: d.lambda.unwrap_or(p.lambda),
                slowdown_radius: d.slowdown_radius.unwrap_or(p.slowdown_radius),
                deceleration_max: d.deceleration_max,
                v_linear_min: d.v_linear_min.unwrap_or(p.v_linear_min),
                v_linear_max: d.v_linear_max.unwrap_or(p.v_linear_max),
                v_angular_max: d.v_angular_max.unwrap_or(p.v_angular_max),
            }),
            ControllerConfig::Kanayama(k) => ControllerConfig::Kanayama(Kanayama {
                k_x: d.k_x.unwrap_or(k.k_x),
                k_y: d.k_y.unwrap_or(k.k_y),
                k_theta: d.k_theta.unwrap_or(k.k_theta),
            }),
        })
    }
}

impl Default for ControllerDoc {
    fn default() -> Self {
        ControllerDoc::DEFAULT
    }
}

/// `actuator.type`: which model.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ActuatorKind {
    /// The robot moves exactly as commanded.
    #[default]
    Ideal,
    /// First-order lags on v and omega (the paper's cascade).
    FirstOrder,
}

/// `actuator`: ideal, or `first_order` with `tau_v`, `tau_omega` (s, `>= sim.dt`,
/// default 0.1) and the robot's initial `v0` (m/s), `omega0` (rad/s) (default 0).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActuatorDoc {
    /// The model.
    #[serde(rename = "type", default)]
    pub kind: ActuatorKind,
    /// Speed time constant (s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tau_v: Option<f64>,
    /// Turn-rate time constant (s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tau_omega: Option<f64>,
    /// Initial actual speed (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v0: Option<f64>,
    /// Initial actual turn rate (rad/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub omega0: Option<f64>,
}

/// `sim`: integration settings (see [`SimConfig`] for meanings and defaults).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimDoc {
    /// RK4 step (s), in `[1e-5, 0.05]`.
    pub dt: f64,
    /// Longest simulated time (s), in `(0, 3600]`.
    pub duration: f64,
    /// Convergence distance (m), `> 0`.
    pub stop_distance: f64,
    /// Record every n-th step, `>= 1`.
    pub record_every: u32,
    /// Measure each posture start's zone (Sec. V-B; 16 short extra runs per start). Default true.
    pub zones: bool,
}

impl Default for SimDoc {
    fn default() -> Self {
        let d = SimConfig::default();
        SimDoc {
            dt: d.dt,
            duration: d.duration,
            stop_distance: d.stop_distance,
            record_every: d.record_every,
            zones: true,
        }
    }
}

fn finite(v: f64, field: &str) -> Result<f64, Error> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::new(field, "not finite"))
    }
}

fn positive(v: f64, field: &str) -> Result<f64, Error> {
    if finite(v, field)? > 0.0 {
        Ok(v)
    } else {
        Err(Error::new(field, format!("must be > 0, got {v}")))
    }
}

/// A validated scenario: the scene and each robot's world start pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Compiled {
    /// Everything but the starts, with the first controller.
    pub scene: Scene,
    /// World start poses, in the document's order.
    pub starts: Vec<Pose>,
    /// Every controller to run, labelled (one unless in compare mode).
    pub controllers: Vec<(String, ControllerConfig)>,
}

/// Most controllers one compare-mode scenario may list.
pub const MAX_CONTROLLERS: usize = 8;

/// The runs of one controller (one group per controller in compare mode).
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    /// The controller's label (its `label`, else its type).
    pub label: String,
    /// The controller's type name.
    pub controller: &'static str,
    /// One entry per start, in order: its run, or the error that start got.
    pub runs: Vec<Result<Run, Error>>,
}

impl Group {
    /// The runs of the valid starts, with their start indices.
    pub fn ok_runs(&self) -> impl Iterator<Item = (usize, &Run)> {
        self.runs.iter().enumerate().filter_map(|(i, r)| r.as_ref().ok().map(|r| (i, r)))
    }

    /// The errors of the bad starts.
    pub fn errors(&self) -> impl Iterator<Item = &Error> {
        self.runs.iter().filter_map(|r| r.as_ref().err())
    }
}

impl Scenario {
    /// Deserializes a scenario from any serde deserializer (JSON text, a JS object, ...),
    /// naming the path of the first bad field: `starts[2].heading: invalid type ...`.
    pub fn deserialize_named<'de, D: serde::Deserializer<'de>>(deserializer: D) -> Result<Scenario, Error>
    where
        D::Error: core::fmt::Display,
    {
        serde_path_to_error::deserialize(deserializer).map_err(|e| {
            let path = e.path().to_string();
            let message = e.into_inner().to_string();
            // serde reports a missing field at its parent: name the field itself.
            if let Some(rest) = message.strip_prefix("missing field `") {
                if let Some((name, tail)) = rest.split_once('`') {
                    let field = if path == "." { String::from(name) } else { format!("{path}.{name}") };
                    return Error::new(field, format!("missing{tail}"));
                }
            }
            Error::new(if path == "." { String::new() } else { path }, message)
        })
    }

    /// Like [`Scenario::compile`] without the starts (a sweep brings its own): `starts`
    /// may be empty, and the returned `starts` are then empty.
    pub fn compile_scene(&self) -> Result<Compiled, Error> {
        let (compiled, starts) = self.compile_with(self.starts.is_empty())?;
        Ok(Compiled { starts: starts.into_iter().filter_map(Result::ok).collect(), ..compiled })
    }

    /// Validates the document and builds the scene and start poses.
    ///
    /// Every error names the field at fault, e.g. `starts[2].heading: not finite`.
    pub fn compile(&self) -> Result<Compiled, Error> {
        let (compiled, starts) = self.compile_with(false)?;
        Ok(Compiled { starts: starts.into_iter().collect::<Result<Vec<_>, _>>()?, ..compiled })
    }

    /// Like [`Scenario::compile`], but a bad start does not reject the document: each
    /// start resolves to its pose or to its own error (named `starts[i]...`).
    pub fn compile_each(&self) -> Result<(Compiled, Vec<Result<Pose, Error>>), Error> {
        self.compile_with(false)
    }

    fn compile_with(&self, no_starts: bool) -> Result<(Compiled, Vec<Result<Pose, Error>>), Error> {
        let limits = Limits {
            v_max: positive(self.limits.v_max, "limits.v_max")?,
            kappa_max: positive(self.limits.kappa_max, "limits.kappa_max")?,
        };
        let path = |doc: &PathDoc| -> Result<Path, Error> {
            let start = |p: &Option<PoseDoc>| p.unwrap_or_default().check("task.path.start");
            match doc.kind {
                PathKind::Arc => {
                    unused("task.path", "arc", &[("points", doc.points.is_some()), ("radius", doc.radius.is_some())])?;
                    let c = finite(required(doc.curvature, "task.path.curvature", "arc")?, "task.path.curvature")?;
                    if c.abs() > limits.kappa_max {
                        return Err(Error::new(
                            "task.path.curvature",
                            format!("|{c}| 1/m is tighter than limits.kappa_max = {} 1/m", limits.kappa_max),
                        ));
                    }
                    Ok(Path::arc(start(&doc.start)?, c))
                }
                PathKind::Line => {
                    unused(
                        "task.path",
                        "line",
                        &[
                            ("curvature", doc.curvature.is_some()),
                            ("points", doc.points.is_some()),
                            ("radius", doc.radius.is_some()),
                        ],
                    )?;
                    Ok(Path::line(start(&doc.start)?))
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
                    let min = 1.0 / limits.kappa_max;
                    let r = match doc.radius {
                        Some(r) => positive(r, "task.path.radius")?,
                        None => 2.0 * min,
                    };
                    if r < min * (1.0 - 1e-12) {
                        return Err(Error::new(
                            "task.path.radius",
                            format!("{r} m is tighter than 1 / limits.kappa_max = {min:.4} m"),
                        ));
                    }
                    let mut pts = Vec::with_capacity(points.len());
                    for (i, [x, y]) in points.iter().enumerate() {
                        finite(*x, &format!("task.path.points[{i}][0]"))?;
                        finite(*y, &format!("task.path.points[{i}][1]"))?;
                        pts.push(DVec2::new(*x, *y));
                    }
                    Path::waypoints(&pts, r).map_err(|e| {
                        let field = if points.len() < 2 {
                            String::from("task.path.points")
                        } else {
                            format!("task.path.points[{}]", e.index)
                        };
                        Error::new(field, e.message)
                    })
                }
            }
        };
        let speed = |s: Option<f64>, kind: &str| -> Result<f64, Error> {
            let s = finite(required(s, "task.speed", kind)?, "task.speed")?;
            if s < 0.0 {
                return Err(Error::new("task.speed", "must be >= 0 (the paper's references move forward)"));
            }
            if s >= limits.v_max {
                return Err(Error::new(
                    "task.speed",
                    format!("{s} m/s is not below limits.v_max = {} m/s", limits.v_max),
                ));
            }
            Ok(s)
        };
        let t = &self.task;
        let need_path = |kind: &str| {
            t.path.as_ref().ok_or_else(|| Error::new("task.path", format!("missing (type '{kind}' needs it)")))
        };
        let (task, intermediate_goals) = match t.kind {
            TaskKind::Posture => {
                unused(
                    "task",
                    "posture",
                    &[
                        ("path", t.path.is_some()),
                        ("speed", t.speed.is_some()),
                        ("wait_distance", t.wait_distance.is_some()),
                    ],
                )?;
                (
                    Task::Posture { goal: t.goal.unwrap_or_default().check("task.goal")? },
                    t.intermediate_goals.unwrap_or(true),
                )
            }
            TaskKind::Trajectory => {
                unused(
                    "task",
                    "trajectory",
                    &[
                        ("goal", t.goal.is_some()),
                        ("intermediate_goals", t.intermediate_goals.is_some()),
                        ("wait_distance", t.wait_distance.is_some()),
                    ],
                )?;
                (
                    Task::Trajectory { path: path(need_path("trajectory")?)?, speed: speed(t.speed, "trajectory")? },
                    false,
                )
            }
            TaskKind::Path => {
                unused(
                    "task",
                    "path",
                    &[("goal", t.goal.is_some()), ("intermediate_goals", t.intermediate_goals.is_some())],
                )?;
                let wait_distance = positive(t.wait_distance.unwrap_or(1.0), "task.wait_distance")?;
                (
                    Task::PathFollowing {
                        path: path(need_path("path")?)?,
                        speed: speed(t.speed, "path")?,
                        wait_distance,
                    },
                    false,
                )
            }
        };
        let docs: Vec<(String, &ControllerDoc)> = match (&self.controller, &self.controllers) {
            (Some(_), Some(_)) => {
                return Err(Error::new("controllers", "give either controller or controllers, not both"))
            }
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
        let mut controllers = Vec::with_capacity(docs.len());
        for (field, doc) in &docs {
            let config = doc.config().map_err(|e| e.within(field))?;
            let label = doc.label.clone().unwrap_or_else(|| String::from(config.name()));
            controllers.push((field.clone(), label, config));
        }
        let controller = controllers[0].2;
        let a = self.actuator;
        let (actuator, initial_motion) = match a.kind {
            ActuatorKind::Ideal => {
                unused(
                    "actuator",
                    "ideal",
                    &[
                        ("tau_v", a.tau_v.is_some()),
                        ("tau_omega", a.tau_omega.is_some()),
                        ("v0", a.v0.is_some()),
                        ("omega0", a.omega0.is_some()),
                    ],
                )?;
                (Actuator::Ideal, Command::default())
            }
            ActuatorKind::FirstOrder => (
                Actuator::FirstOrder { tau_v: a.tau_v.unwrap_or(0.1), tau_omega: a.tau_omega.unwrap_or(0.1) },
                Command {
                    v: finite(a.v0.unwrap_or(0.0), "actuator.v0")?,
                    omega: finite(a.omega0.unwrap_or(0.0), "actuator.omega0")?,
                },
            ),
        };
        let s = self.sim;
        let scene = Scene {
            limits,
            task,
            controller,
            actuator,
            initial_motion,
            sim: SimConfig {
                dt: s.dt,
                duration: s.duration,
                stop_distance: s.stop_distance,
                record_every: s.record_every,
            },
            intermediate_goals,
            zones: s.zones,
        };
        check_scene(&scene)?;
        for (field, _, config) in &controllers[1..] {
            config.check(&limits, &scene.task).map_err(|e| e.within(field))?;
        }
        let controllers: Vec<_> = controllers.into_iter().map(|(_, label, config)| (label, config)).collect();
        if self.starts.is_empty() && !no_starts {
            return Err(Error::new("starts", "empty: give at least one start"));
        }
        if self.starts.len() > MAX_ROBOTS {
            return Err(Error::new("starts", format!("{} robots, at most {MAX_ROBOTS}", self.starts.len())));
        }
        // Every run may record up to duration / dt / record_every samples (plus the first and
        // the last); all of them stay in memory until the request is answered.
        let runs = self.starts.len() * controllers.len();
        let per_run = libm::ceil(scene.sim.duration / scene.sim.dt / f64::from(scene.sim.record_every)) + 2.0;
        let total = runs as f64 * per_run;
        if total > MAX_TOTAL_SAMPLES as f64 {
            return Err(Error::new(
                "sim.record_every",
                format!(
                    "{runs} runs of up to {per_run:.0} samples would record {total:.0}, at most {MAX_TOTAL_SAMPLES} in \
                     all (about {} MB): raise record_every, shorten sim.duration or run fewer starts",
                    MAX_TOTAL_SAMPLES * SERIES.len() * 8 / 1_000_000
                ),
            ));
        }
        let reference = scene.task.initial_reference();
        let starts = self
            .starts
            .iter()
            .enumerate()
            .map(|(i, st)| st.resolve(&reference).map_err(|e| e.within(&format!("starts[{i}]"))))
            .collect();
        Ok((Compiled { scene, starts: Vec::new(), controllers }, starts))
    }
}

/// Checks a scene's limits, gains, radius, actuator and integration settings.
///
/// Field names are those of the scenario document (`controller.k2`, `sim.dt`, ...).
pub fn check_scene(scene: &Scene) -> Result<(), Error> {
    let l = scene.limits;
    positive(l.v_max, "limits.v_max")?;
    positive(l.kappa_max, "limits.kappa_max")?;
    scene.controller.check(&l, &scene.task).map_err(|e| e.within("controller"))?;
    let s = scene.sim;
    let dt = finite(s.dt, "sim.dt")?;
    if !(DT_RANGE.0..=DT_RANGE.1).contains(&dt) {
        return Err(Error::new("sim.dt", format!("{dt} s is outside [{}, {}] s", DT_RANGE.0, DT_RANGE.1)));
    }
    let duration = positive(s.duration, "sim.duration")?;
    if duration > MAX_DURATION {
        return Err(Error::new("sim.duration", format!("{duration} s is longer than {MAX_DURATION} s")));
    }
    let steps = duration / dt;
    if steps > MAX_STEPS {
        return Err(Error::new(
            "sim.duration",
            format!("{steps:.0} steps of sim.dt = {dt} s, at most {MAX_STEPS:.0} per run"),
        ));
    }
    positive(s.stop_distance, "sim.stop_distance")?;
    if s.record_every == 0 {
        return Err(Error::new("sim.record_every", "must be >= 1"));
    }
    let samples = steps / f64::from(s.record_every);
    if samples > MAX_SAMPLES as f64 {
        return Err(Error::new(
            "sim.record_every",
            format!("would record {samples:.0} samples per run, at most {MAX_SAMPLES}: raise record_every or shorten sim.duration"),
        ));
    }
    if let Actuator::FirstOrder { tau_v, tau_omega } = scene.actuator {
        for (tau, field) in [(tau_v, "actuator.tau_v"), (tau_omega, "actuator.tau_omega")] {
            positive(tau, field)?;
            if tau < dt {
                return Err(Error::new(field, format!("{tau} s is shorter than sim.dt = {dt} s")));
            }
        }
    }
    Ok(())
}

/// Validates `scenario` and runs every start, in order, with its (first) controller.
pub fn simulate(scenario: &Scenario) -> Result<Vec<Run>, Error> {
    let compiled = scenario.compile()?;
    run_all(&compiled.scene, &compiled.starts)
}

/// Validates `scenario` and runs every start with every controller it lists (compare
/// mode); a scenario with one `controller` gives one group.
///
/// A document-level error (limits, task, sim, controllers, the start count) rejects the
/// whole request. A bad start does not: its entry in each group is its own error, and
/// every valid start still runs (see [`Group::errors`]).
pub fn simulate_groups(scenario: &Scenario) -> Result<Vec<Group>, Error> {
    let (compiled, starts) = scenario.compile_each()?;
    Ok(compiled
        .controllers
        .iter()
        .map(|(label, controller)| {
            let scene = Scene { controller: *controller, ..compiled.scene.clone() };
            let valid: Vec<Pose> = starts.iter().filter_map(|s| s.as_ref().ok().copied()).collect();
            let mut ran = crate::batch::run_starts(&scene, &valid).into_iter();
            let runs = starts
                .iter()
                .enumerate()
                .map(|(i, start)| {
                    let missing = || Err(Error::new("", "internal: no run for this start"));
                    let run = start.clone().and_then(|_| ran.next().unwrap_or_else(missing));
                    run.map_err(|e| if start.is_err() { e } else { e.within(&format!("starts[{i}]")) })
                })
                .collect();
            Group { label: label.clone(), controller: controller.name(), runs }
        })
        .collect())
}

fn run_all(scene: &Scene, starts: &[Pose]) -> Result<Vec<Run>, Error> {
    crate::batch::run_starts(scene, starts)
        .into_iter()
        .enumerate()
        .map(|(i, run)| run.map_err(|e| e.within(&format!("starts[{i}]"))))
        .collect()
}
