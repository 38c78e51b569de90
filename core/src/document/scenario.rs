//! The scenario document's shape: serde types with the document's defaults.
//!
//! These types are the document as written (JSON text, a JS object, ...): which blocks
//! and fields exist, their defaults, and numbers read as finite numbers (see
//! [`super::number`]). What the values mean and which combinations are valid is
//! [`super::compile`]'s business; the contract is written out in `docs/scenario.md`
//! and `docs/scenario.schema.json`.

use super::{name, number};
use crate::model::Limits;
use crate::sim::SimConfig;
use alloc::string::String;
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

/// A scenario: limits, task, starts, controller, actuator and integration settings.
///
/// Every block but `starts` may be omitted and takes the documented defaults: the
/// paper's limits, posture regulation to the origin, the paper's gain rule, an ideal
/// actuator, `dt = 1 ms` for 60 s. Unknown fields are rejected when deserializing.
///
/// ```
/// use pathmanifold::document::{simulate, Scenario};
/// let doc = Scenario::from_json(r#"{ "starts": [ { "e": 2, "theta": 3.141592653589793, "alpha": 3.141592653589793 } ] }"#)
///     .unwrap();
/// let runs = simulate(&doc).unwrap();
/// assert!(runs[0].summary.converged);
/// ```
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a scenario document: an object with starts and, optionally, limits, task, controller, actuator, sim"
)]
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
    /// One robot per entry, Cartesian or polar (at least one; see [`StartDoc`]).
    #[serde(default)]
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
#[serde(deny_unknown_fields, default, expecting = "the limits: an object with v_max (m/s) and kappa_max (1/m)")]
pub struct LimitsDoc {
    /// Largest speed (m/s).
    #[serde(deserialize_with = "number::finite")]
    pub v_max: f64,
    /// Largest curvature (1/m).
    #[serde(deserialize_with = "number::finite")]
    pub kappa_max: f64,
}

impl Default for LimitsDoc {
    fn default() -> Self {
        LimitsDoc { v_max: Limits::PAPER.v_max, kappa_max: Limits::PAPER.kappa_max }
    }
}

/// A pose: `x`, `y` (m), `heading` (rad). Each defaults to 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default, expecting = "a pose: an object with x, y (m) and heading (rad)")]
pub struct PoseDoc {
    /// x (m).
    #[serde(deserialize_with = "number::finite")]
    pub x: f64,
    /// y (m).
    #[serde(deserialize_with = "number::finite")]
    pub y: f64,
    /// Heading (rad).
    #[serde(deserialize_with = "number::finite")]
    pub heading: f64,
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
#[serde(deny_unknown_fields, expecting = "a task: an object with type (posture, trajectory or path) and its fields")]
pub struct TaskDoc {
    /// The task type.
    #[serde(rename = "type", default, deserialize_with = "name::kind")]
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
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub speed: Option<f64>,
    /// Path: distance (m) beyond which the reference waits.
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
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
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, expecting = "a path: an object with type (arc, line or waypoints) and its fields")]
pub struct PathDoc {
    /// The path type (required).
    #[serde(
        rename = "type",
        default,
        deserialize_with = "name::optional_kind",
        skip_serializing_if = "Option::is_none"
    )]
    pub kind: Option<PathKind>,
    /// Arc and line: start pose.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<PoseDoc>,
    /// Arc: signed curvature (1/m), positive to the left.
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub curvature: Option<f64>,
    /// Waypoints: the points.
    #[serde(default, deserialize_with = "number::points", skip_serializing_if = "Option::is_none")]
    pub points: Option<Vec<[f64; 2]>>,
    /// Waypoints: corner radius (m).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
}

/// One start: either Cartesian `x`, `y`, `heading` (world; m, rad) or polar `e`, `theta`,
/// `alpha` relative to the reference at `t = 0` (m, rad).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a start: an object with x, y (m), heading (rad), or with e (m), theta, alpha (rad)"
)]
pub struct StartDoc {
    /// x (m).
    #[serde(default, deserialize_with = "number::optional_start", skip_serializing_if = "Option::is_none")]
    pub x: Option<f64>,
    /// y (m).
    #[serde(default, deserialize_with = "number::optional_start", skip_serializing_if = "Option::is_none")]
    pub y: Option<f64>,
    /// Heading (rad).
    #[serde(default, deserialize_with = "number::optional_start", skip_serializing_if = "Option::is_none")]
    pub heading: Option<f64>,
    /// Distance error (m), `> 0`.
    #[serde(default, deserialize_with = "number::optional_start", skip_serializing_if = "Option::is_none")]
    pub e: Option<f64>,
    /// Polar bearing theta (rad).
    #[serde(default, deserialize_with = "number::optional_start", skip_serializing_if = "Option::is_none")]
    pub theta: Option<f64>,
    /// Polar bearing alpha (rad).
    #[serde(default, deserialize_with = "number::optional_start", skip_serializing_if = "Option::is_none")]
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
#[serde(
    deny_unknown_fields,
    expecting = "a controller: an object with type (kim_minor, aicardi, astolfi, park_kuipers or kanayama) and its parameters"
)]
pub struct ControllerDoc {
    /// The law.
    #[serde(rename = "type", default, deserialize_with = "name::kind")]
    pub kind: ControllerKind,
    /// A label for compare mode (default: the type).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    /// Kim–Minor k1 (m/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub k1: Option<f64>,
    /// Kim–Minor k2 (rad/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub k2: Option<f64>,
    /// Kim–Minor manifold radius (m).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Aicardi gamma (1/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub gamma: Option<f64>,
    /// Aicardi k (1/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub k: Option<f64>,
    /// Aicardi h.
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub h: Option<f64>,
    /// Astolfi k_rho (1/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub k_rho: Option<f64>,
    /// Astolfi k_alpha (1/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub k_alpha: Option<f64>,
    /// Astolfi k_beta (1/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub k_beta: Option<f64>,
    /// Astolfi: drive backwards when the goal is behind.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reverse: Option<bool>,
    /// Astolfi |v| clamp (m/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub v_clamp: Option<f64>,
    /// Astolfi |omega| clamp (rad/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub omega_clamp: Option<f64>,
    /// Park–Kuipers k_phi.
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub k_phi: Option<f64>,
    /// Park–Kuipers k_delta.
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub k_delta: Option<f64>,
    /// Park–Kuipers beta.
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub beta: Option<f64>,
    /// Park–Kuipers lambda.
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub lambda: Option<f64>,
    /// Park–Kuipers slowdown radius (m).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub slowdown_radius: Option<f64>,
    /// Park–Kuipers deceleration limit (m/s²).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub deceleration_max: Option<f64>,
    /// Park–Kuipers minimum speed (m/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub v_linear_min: Option<f64>,
    /// Park–Kuipers maximum speed (m/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub v_linear_max: Option<f64>,
    /// Park–Kuipers maximum |omega| (rad/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub v_angular_max: Option<f64>,
    /// Kanayama K_x (1/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub k_x: Option<f64>,
    /// Kanayama K_y (1/m²).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub k_y: Option<f64>,
    /// Kanayama K_theta (1/m).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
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
    /// First-order lags on v and omega (the paper's cascade, a differential drive).
    FirstOrder,
    /// First-order lags on v and the steering's curvature kappa (a car-like robot).
    Steering,
}

/// `actuator`: ideal, or `first_order` with `tau_v`, `tau_omega` (s, `>= sim.dt`,
/// default 0.1) and the robot's initial `v0` (m/s), `omega0` (rad/s) (default 0).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "an actuator: an object with type (ideal, first_order or steering) and its fields"
)]
pub struct ActuatorDoc {
    /// The model.
    #[serde(rename = "type", default, deserialize_with = "name::kind")]
    pub kind: ActuatorKind,
    /// Speed time constant (s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub tau_v: Option<f64>,
    /// Turn-rate time constant (s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub tau_omega: Option<f64>,
    /// Initial actual speed (m/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub v0: Option<f64>,
    /// Initial actual turn rate (rad/s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub omega0: Option<f64>,
    /// Steering: the curvature's time constant (s).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub tau_kappa: Option<f64>,
    /// Steering: the steering's curvature at t = 0 (1/m).
    #[serde(default, deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub kappa0: Option<f64>,
}

/// `sim`: integration settings (see [`SimConfig`] for meanings and defaults).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(
    deny_unknown_fields,
    default,
    expecting = "the integration settings: an object with dt, duration, stop_distance (s, m), record_every, zones"
)]
pub struct SimDoc {
    /// RK4 step (s), in `[1e-5, 0.05]`.
    #[serde(deserialize_with = "number::finite")]
    pub dt: f64,
    /// Longest simulated time (s), in `(0, 3600]`.
    #[serde(deserialize_with = "number::finite")]
    pub duration: f64,
    /// Convergence distance (m), `> 0`.
    #[serde(deserialize_with = "number::finite")]
    pub stop_distance: f64,
    /// Record every n-th step, `>= 1`.
    #[serde(deserialize_with = "number::count")]
    pub record_every: u32,
    /// Measure each posture start's zone (Sec. V-B; 16 short extra runs per start). Default true.
    pub zones: bool,
    /// The integrator: `adaptive` (error-controlled; the default) or `rk4` (fixed steps of `dt`).
    #[serde(deserialize_with = "name::optional_kind", skip_serializing_if = "Option::is_none")]
    pub integrator: Option<IntegratorKind>,
    /// The adaptive integrator's local error tolerance per step (m), in `[1e-12, 1e-3]`; default 1e-10.
    #[serde(deserialize_with = "number::optional", skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
}

/// `sim.integrator`: which integrator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IntegratorKind {
    /// Classical RK4 at the fixed step `sim.dt`.
    Rk4,
    /// Error-controlled steps (DOP853, and ROS34PW2 where the loop is stiff) to `sim.tolerance`.
    Adaptive,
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
            integrator: None,
            tolerance: None,
        }
    }
}
