//! Fixed-step RK4 simulation of one robot under the law, with legs, stop rule and recording.

use crate::actuator::Actuator;
use crate::angle::{unwrap, wrap};
use crate::control::{Command, Gains, Limits, PolarTrig};
use crate::controller::{ControllerConfig, Law};
use crate::error::Error;
use crate::manifold::{Circle, PathManifold};
use crate::math::{bearing_step, norm, SinCos, Tanh};
use crate::metrics::{convergence_rate, Monitor, Sample, Samples, Violations};
use crate::polar::{PolarError, E_GUARD};
use crate::pose::Pose;
use crate::task::{RefState, Task};
use crate::zone::{self, Zone, ZoneCheck};
use alloc::vec::Vec;
use glam::DVec2;

/// Smallest and largest accepted time step (s).
pub const DT_RANGE: (f64, f64) = (1e-5, 0.05);
/// Most integration steps one run may take (`duration / dt`).
pub const MAX_STEPS: f64 = 2e7;
/// Most samples one run may record.
pub const MAX_SAMPLES: usize = 200_000;
/// Most samples a run reserves room for before its first (longer runs grow as they go).
const RESERVE_SAMPLES: f64 = 16_384.0;

/// Integration and stopping settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimConfig {
    /// RK4 time step (s), within [`DT_RANGE`]. Default 0.001.
    pub dt: f64,
    /// Longest simulated time (s), `> 0`. Default 60.
    pub duration: f64,
    /// Distance (m), `> 0`, under which a posture run has converged and stops, and under
    /// which a tracking run counts as converged. Default 0.001.
    pub stop_distance: f64,
    /// Record every n-th step (n >= 1); the first and last states are always recorded. Default 10.
    pub record_every: u32,
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig { dt: 0.001, duration: 60.0, stop_distance: 0.001, record_every: 10 }
    }
}

/// Everything a run needs except its start. Build it directly or from a scenario document.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Velocity and curvature limits.
    pub limits: Limits,
    /// The task (its reference).
    pub task: Task,
    /// The controller and its parameters (default: Kim–Minor with the paper's rule).
    pub controller: ControllerConfig,
    /// Actuator model.
    pub actuator: Actuator,
    /// The robot's actual `(v, omega)` at `t = 0`, for a cascaded actuator (ignored by `Ideal`).
    pub initial_motion: Command,
    /// Integration settings.
    pub sim: SimConfig,
    /// Posture regulation only: plan intermediate goals for starts that need them.
    pub intermediate_goals: bool,
    /// Posture regulation only: measure each start's zone (16 short extra runs).
    pub zones: bool,
}

impl Scene {
    /// Posture regulation to `goal` with the paper's limits, gains and an ideal actuator.
    pub fn posture(goal: Pose) -> Scene {
        Scene {
            limits: Limits::PAPER,
            task: Task::Posture { goal },
            controller: ControllerConfig::default(),
            actuator: Actuator::Ideal,
            initial_motion: Command::default(),
            sim: SimConfig::default(),
            intermediate_goals: false,
            zones: true,
        }
    }

    /// The manifold radius in use (m).
    pub fn radius(&self) -> f64 {
        self.controller.radius(&self.limits)
    }
}

/// One leg of a run: towards an intermediate goal, or the task itself (the last leg).
#[derive(Clone, Debug, PartialEq)]
pub struct Leg {
    /// Reference pose at the leg's start (the intermediate goal, or the task's reference).
    pub goal: Pose,
    /// True for a leg towards an intermediate goal.
    pub intermediate: bool,
    /// Time the leg started (s).
    pub start_time: f64,
    /// Time the leg ended (s).
    pub end_time: f64,
    /// Kim–Minor's gains on this leg (`None` for the other controllers).
    pub gains: Option<Gains>,
    /// Circle chosen from the leg's `theta(0)`.
    pub circle: Circle,
    /// Polar error at the leg's start.
    pub start_error: PolarError,
}

/// The outcome of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSummary {
    /// The final leg's reference was reached: `e < stop_distance` at the end.
    pub converged: bool,
    /// Time (s) from which `e` stayed below `stop_distance`; `None` if not converged.
    pub time: Option<f64>,
    /// Simulated time (s).
    pub duration: f64,
    /// Final distance error (m).
    pub final_e: f64,
    /// Peak commanded |v| (m/s).
    pub max_v: f64,
    /// Peak commanded |kappa| (1/m).
    pub max_abs_kappa: f64,
    /// Peak actual |v| (m/s).
    pub max_v_actual: f64,
    /// Peak actual |kappa| (1/m).
    pub max_abs_kappa_actual: f64,
    /// Distance driven (m).
    pub path_length: f64,
    /// Circle of the first leg.
    pub circle: Circle,
    /// Zone of the start (posture regulation only).
    pub zone: Option<Zone>,
    /// The controller's name (`kim_minor`, `aicardi`, ...).
    pub controller: &'static str,
    /// Kim–Minor's gains on the first leg (`None` for the other controllers).
    pub gains: Option<Gains>,
    /// Manifold radius (m).
    pub radius: f64,
    /// Steps over the limits (commanded).
    pub violations: Violations,
    /// Measured exponential convergence rate of `e` (1/s), see [`convergence_rate`].
    pub rate: Option<f64>,
    /// Integration steps taken.
    pub steps: u64,
    /// RK4 substeps taken (`>= steps`; more where the loop is stiff near a moving reference).
    pub substeps: u64,
    /// Time (s) at which a tracking or following run was captured (see [`GUARD_FRACTION`]).
    pub captured_at: Option<f64>,
}

/// A finished run: summary, legs and recorded samples.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// Summary metrics.
    pub summary: RunSummary,
    /// Legs in order (one unless intermediate goals were planned).
    pub legs: Vec<Leg>,
    /// Recorded series.
    pub samples: Samples,
}

#[derive(Clone, Copy, Debug)]
struct State {
    pose: Pose,
    s: f64,
    actual: Command,
}

#[derive(Clone, Copy, Debug)]
struct Eval {
    reference: RefState,
    polar: PolarError,
    command: Command,
    z1: f64,
    z2: f64,
    applied: Command,
    deriv: [f64; 6],
}

/// What the other three stages of an RK4 (sub)step take from its first, exact
/// evaluation: the headings' sines and cosines, the bearing and the law's `tanh` values.
#[derive(Clone, Copy, Debug)]
struct Anchor {
    heading: SinCos,
    ref_heading: SinCos,
    /// Unit vector from the robot to the reference (`None` inside the guard distance).
    bearing: Option<DVec2>,
    polar: PolarError,
    /// Kim–Minor's `tanh(z1)`, `tanh(z2)` (`None` for the other laws).
    tanh: Option<[Tanh; 2]>,
}

/// One in this many first evaluations of a (sub)step is exact (through `libm`); the ones
/// in between take their sines, bearing and `tanh` from the previous one's, as the inner
/// stages do (see [`crate::math`]). Each link adds at most about 2 ulp, so the chained
/// values stay within a few dozen ulp of the exact ones.
const EXACT_EVERY: u32 = 16;

/// What the first part of a step decided.
#[allow(clippy::large_enum_variant)] // returned once per step and consumed at once; a box would allocate
enum Prologue {
    /// The step is over: `true` if the run goes on (a leg began, a captured step was
    /// taken), `false` once it is done.
    Over(bool),
    /// Integrate `n` RK4 substeps of `h` from `x0`, whose first evaluation is `k1`.
    Integrate { x0: State, k1: Eval, n: u32, h: f64 },
}

/// One RK4 substep for each of `N` runs at once, stage by stage: lane `l` advances
/// `sims[l]` by `h[l]` from `x[l]`, whose first evaluation is `k[l]` (its anchor in
/// `sims[l].anchor`). Returns each new state and the distance driven. The lanes are
/// independent; interleaving them only lets their dependency chains overlap.
#[inline(always)]
fn rk4_lanes<const N: usize>(sims: [&Simulation; N], x: [&State; N], k: [&Eval; N], h: [f64; N]) -> [(State, f64); N] {
    let mut k2 = [[0.0; 6]; N];
    for l in 0..N {
        k2[l] = sims[l].stage(x[l], &k[l].deriv, 0.5 * h[l], &k[l].polar);
    }
    let mut k3 = [[0.0; 6]; N];
    for l in 0..N {
        k3[l] = sims[l].stage(x[l], &k2[l], 0.5 * h[l], &k[l].polar);
    }
    let mut k4 = [[0.0; 6]; N];
    for l in 0..N {
        k4[l] = sims[l].stage(x[l], &k3[l], h[l], &k[l].polar);
    }
    let mut out = [(*x[0], 0.0); N];
    for l in 0..N {
        let mut d = [0.0; 6];
        for (j, dj) in d.iter_mut().enumerate() {
            *dj = (k[l].deriv[j] + 2.0 * (k2[l][j] + k3[l][j]) + k4[l][j]) / 6.0;
        }
        let next = Simulation::offset(x[l], &d, h[l]);
        out[l] = (next, norm(next.pose.position - x[l].pose.position));
    }
    out
}

/// An intermediate leg ends within this fraction of the radius of its goal.
pub const VIA_FRACTION: f64 = 0.25;

/// Tracking and following runs hold the polar angles below `GUARD_FRACTION * stop_distance`.
///
/// Near a moving reference the closed loop has a fast mode of rate about
/// `(2 |v| + v_r) / e` (lateral offsets are corrected along ever smaller manifold
/// circles), so it grows stiff as `e -> 0`. Each step is split into RK4 substeps that
/// resolve that rate (at most [`MAX_SUBSTEPS`]). Below the guard the run is *captured*:
/// the bearing carries no information a real sensor could give, so the robot rides
/// with the reference frame at its last offset, commanded with the law's equilibrium
/// `v = v_r`, `omega = omega_r`, and `e` stays there.
pub const GUARD_FRACTION: f64 = 0.01;

/// Most RK4 substeps one time step is split into.
pub const MAX_SUBSTEPS: u32 = 1000;

/// A run in progress, stepped by [`Simulation::step`] (for animation) or to the end by
/// [`Simulation::run`].
///
/// ```
/// use pathmanifold::{Pose, Scene, Simulation};
/// let scene = Scene::posture(Pose::new(0.0, 0.0, 0.0));
/// let run = Simulation::new(&scene, Pose::new(-2.0, 0.0, 0.0)).unwrap().run();
/// assert!(run.summary.converged);
/// assert!(run.summary.max_v <= 0.5);
/// ```
#[derive(Clone, Debug)]
pub struct Simulation {
    limits: Limits,
    controller: ControllerConfig,
    actuator: Actuator,
    sim: SimConfig,
    radius: f64,
    guard: f64,
    zone: Option<Zone>,
    tasks: Vec<Task>,
    legs: Vec<Leg>,
    law: Law,
    state: State,
    polar: PolarError,
    t: f64,
    steps: u64,
    substeps: u64,
    monitor: Monitor,
    samples: Samples,
    path_length: f64,
    below_since: Option<f64>,
    /// The reference pose and distance of the last step's first evaluation.
    last: Option<(Pose, f64)>,
    captured: Option<(DVec2, f64, f64)>,
    /// The last first evaluation's values, and how many first evaluations in a row have
    /// been chained from their predecessor's (see [`EXACT_EVERY`]).
    anchor: Option<Anchor>,
    chain: u32,
    /// Sine and cosine of a fixed reference's heading (posture legs), computed once.
    goal_trig: Option<SinCos>,
    done: bool,
    record: bool,
}

/// Checks a start (the scene is checked already) and measures its zone: posture tasks
/// with `scene.zones` only.
pub(crate) fn admit(scene: &Scene, start: &Pose) -> Result<Option<Zone>, Error> {
    if !start.is_finite() {
        return Err(Error::new("start", "not finite"));
    }
    let Task::Posture { goal } = &scene.task else { return Ok(None) };
    Ok(scene.zones.then(|| zone::classify(&scene.limits, scene.radius(), start, goal, &ZoneCheck::default())))
}

/// True if the scene plans intermediate goals: a posture task with `intermediate_goals`.
pub(crate) fn plans_detours(scene: &Scene) -> bool {
    scene.intermediate_goals && scene.task.is_posture()
}

/// The intermediate goals a start needs, judged from its direct run; empty when the
/// direct run is the answer. Only for a start inside the manifold circles (Zone 3), or
/// one whose direct run breaks `kappa_max (1 + tolerance)` or does not converge.
pub(crate) fn detour(scene: &Scene, start: &Pose, direct: &RunSummary) -> Vec<Pose> {
    let Task::Posture { goal } = &scene.task else { return Vec::new() };
    let check = ZoneCheck::default();
    let radius = scene.radius();
    let limit = scene.limits.kappa_max * (1.0 + check.tolerance);
    // Inside a manifold circle (Zone 3, z1(0) <= 0) the law drives backwards: the paper
    // needs z1(0) > 0 for forward motion, so such a start always gets a detour.
    let p = PolarError::from_poses(start, goal);
    let inside = PathManifold::new(radius).z1(p.e, p.theta) <= 0.0;
    if !inside && direct.converged && direct.max_abs_kappa <= limit {
        return Vec::new();
    }
    crate::plan::intermediate_goals(&scene.limits, radius, start, goal, &check)
}

/// What [`prepare`] found for a start.
struct Prepared {
    zone: Option<Zone>,
    /// Intermediate goals, in order.
    vias: Vec<Pose>,
    /// The direct run, when it had to be run to decide and is the answer.
    direct: Option<Run>,
}

/// Checks the scene and start, measures the zone, and plans intermediate goals where the
/// scene asks for them (see [`detour`]).
fn prepare(scene: &Scene, start: &Pose) -> Result<Prepared, Error> {
    crate::scenario::check_scene(scene)?;
    let zone = admit(scene, start)?;
    if !plans_detours(scene) {
        return Ok(Prepared { zone, vias: Vec::new(), direct: None });
    }
    let direct = Simulation::build(scene, *start, &[], zone).run();
    let vias = detour(scene, start, &direct.summary);
    let direct = vias.is_empty().then_some(direct);
    Ok(Prepared { zone, vias, direct })
}

/// Runs `scene` from `start` to the end, planning intermediate goals where the scene
/// asks for them (see [`Simulation::new`]); the direct run is reused when it is the answer.
/// [`crate::run_starts`] runs many starts the same way, faster.
pub fn run(scene: &Scene, start: Pose) -> Result<Run, Error> {
    let p = prepare(scene, &start)?;
    Ok(match p.direct {
        Some(run) => run,
        None => Simulation::build(scene, start, &p.vias, p.zone).run(),
    })
}

impl Simulation {
    /// Starts a run of `scene` from `start` (world pose; heading in rad, any value).
    ///
    /// Errors name the scene field at fault (limits, gains, radius, sim settings).
    /// On a posture task the start's zone is measured when `scene.zones` is set; with
    /// `scene.intermediate_goals`, intermediate goals are planned when the direct run
    /// from the start breaks the curvature bound (see [`run`] and [`crate::plan`]).
    pub fn new(scene: &Scene, start: Pose) -> Result<Simulation, Error> {
        let p = prepare(scene, &start)?;
        Ok(Self::build(scene, start, &p.vias, p.zone))
    }

    /// A simulation of a checked scene through `vias` (intermediate goals, in order).
    pub(crate) fn build(scene: &Scene, start: Pose, vias: &[Pose], zone: Option<Zone>) -> Simulation {
        let radius = scene.radius();
        let mut tasks: Vec<Task> = vias.iter().map(|&goal| Task::Posture { goal }).collect();
        tasks.push(scene.task.clone());
        let mut sim = Simulation {
            limits: scene.limits,
            controller: scene.controller,
            actuator: scene.actuator,
            sim: scene.sim,
            radius,
            guard: if scene.task.is_posture() || !matches!(scene.controller, ControllerConfig::KimMinor { .. }) {
                E_GUARD
            } else {
                (GUARD_FRACTION * scene.sim.stop_distance).max(E_GUARD)
            },
            zone,
            tasks,
            legs: Vec::new(),
            law: Law::KimMinor(crate::KimMinor::new(Gains { k1: 0.0, k2: 0.0 }, radius)),
            state: State { pose: start, s: 0.0, actual: scene.initial_motion },
            polar: PolarError { e: 0.0, theta: 0.0, alpha: 0.0 },
            t: 0.0,
            steps: 0,
            substeps: 0,
            monitor: Monitor::new(scene.limits),
            samples: Samples::default(),
            path_length: 0.0,
            below_since: None,
            last: None,
            captured: None,
            goal_trig: None,
            anchor: None,
            chain: 0,
            done: false,
            record: true,
        };
        sim.begin_leg();
        sim
    }

    /// Turns recording of samples off (for sweeps that only need the summary).
    pub fn without_samples(mut self) -> Self {
        self.record = false;
        self
    }

    fn begin_leg(&mut self) {
        let index = self.legs.len();
        let task = &self.tasks[index];
        let reference = task.reference(self.state.s, |_| 0.0).pose;
        // Wrap once at the start of a leg, then keep everything continuous (trap 1).
        let polar = PolarError::from_poses(&self.state.pose, &reference);
        self.state.pose.heading = polar.theta - polar.alpha + reference.heading;
        self.polar = polar;
        self.law = self.controller.law(&self.limits, task, &polar, self.guard);
        self.goal_trig = task.is_posture().then(|| SinCos::of(reference.heading));
        let gains = self.law.gains();
        self.legs.push(Leg {
            goal: reference,
            intermediate: index + 1 < self.tasks.len(),
            start_time: self.t,
            end_time: self.t,
            gains,
            circle: Circle::for_theta0(polar.theta),
            start_error: polar,
        });
        self.last = None;
        self.anchor = None;
    }

    fn task(&self) -> &Task {
        &self.tasks[self.legs.len() - 1]
    }

    /// The law and the state derivative at `x`: exactly through `libm` when `near` is
    /// `None` (returning the [`Anchor`] for the step's other stages), else from `near`'s
    /// values (see [`crate::math`]). `previous` is the polar error the bearing unwraps against.
    #[inline(always)]
    fn eval(&self, x: &State, previous: &PolarError, near: Option<&Anchor>) -> (Eval, Anchor) {
        let task = self.task();
        let reference = task.reference(x.s, |r| norm(x.pose.position - r.position));
        let rp = reference.pose;
        let heading = match near {
            Some(a) => a.heading.near(x.pose.heading),
            None => SinCos::of(x.pose.heading),
        };
        let ref_heading = match (self.goal_trig, near) {
            (Some(goal), _) => goal,
            (None, Some(a)) => a.ref_heading.near(rp.heading),
            (None, None) => SinCos::of(rp.heading),
        };
        let d = rp.position - x.pose.position;
        let e = norm(d);
        let inv_e = 1.0 / e;
        let (polar, trig, bearing) = if e >= self.guard {
            // The bearing's direction is the unit vector from the robot to the reference:
            // theta and alpha are that bearing less phi_r and less phi, so their sines and
            // cosines follow from angle differences without calling sin or cos again.
            // Products with d run alongside the square root and the division; one multiply by
            // 1 / e after them (rather than first making the unit vector) shortens the chain.
            let turned = near.and_then(|a| Some((a, bearing_step(a.bearing?, d, inv_e)?)));
            let theta = match turned {
                Some((a, turn)) => a.polar.theta + turn - (rp.heading - a.ref_heading.angle),
                None => unwrap(libm::atan2(d.y, d.x) - rp.heading, previous.theta),
            };
            let (sr, cr) = (ref_heading.sin, ref_heading.cos);
            let trig = PolarTrig {
                sin_theta: (d.y * cr - d.x * sr) * inv_e,
                cos_theta: (d.x * cr + d.y * sr) * inv_e,
                sin_alpha: (d.y * heading.cos - d.x * heading.sin) * inv_e,
            };
            (PolarError { e, theta, alpha: theta - x.pose.heading + rp.heading }, trig, Some(d * inv_e))
        } else {
            // Too close for a bearing: hold theta (see PolarError::track).
            let theta = previous.theta;
            let polar = PolarError { e, theta, alpha: theta - x.pose.heading + rp.heading };
            (polar, PolarTrig::of(&polar), None)
        };
        let z1 = PathManifold::new(self.radius).z1_sin(polar.e, trig.sin_theta);
        let z2 = PathManifold::z2(polar.theta, polar.alpha);
        if self.captured.is_some() {
            // Riding with the reference: the law's equilibrium command, see GUARD_FRACTION.
            let m = reference.motion;
            let command = Command { v: m.v_r, omega: m.omega_r };
            let deriv = [0.0, 0.0, 0.0, m.v_r, 0.0, 0.0];
            let anchor = Anchor { heading, ref_heading, bearing, polar, tanh: None };
            return (Eval { reference, polar, command, z1, z2, applied: command, deriv }, anchor);
        }
        let (command, tanh) =
            self.law.command_near(&polar, &trig, &reference, inv_e, near.and_then(|a| a.tanh.as_ref()));
        let applied = self.actuator.applied(x.actual, command);
        let rate = self.actuator.rate(x.actual, command);
        let deriv =
            [applied.v * heading.cos, applied.v * heading.sin, applied.omega, reference.motion.v_r, rate.v, rate.omega];
        let anchor = Anchor { heading, ref_heading, bearing, polar, tanh };
        (Eval { reference, polar, command, z1, z2, applied, deriv }, anchor)
    }

    /// The state derivative at `x + h d` (an inner RK4 stage), from the (sub)step's anchor.
    #[inline(always)]
    fn stage(&self, x: &State, d: &[f64; 6], h: f64, previous: &PolarError) -> [f64; 6] {
        self.eval(&Self::offset(x, d, h), previous, self.anchor.as_ref()).0.deriv
    }

    /// The first evaluation of a (sub)step: exact every [`EXACT_EVERY`]-th time, chained
    /// from the previous first evaluation (one (sub)step away) in between.
    #[inline(always)]
    /// Its anchor is left in `self.anchor` for the (sub)step's other stages.
    fn first_eval(&mut self, x: &State, previous: &PolarError) -> Eval {
        let near = self.anchor.as_ref().filter(|_| self.chain + 1 < EXACT_EVERY);
        let chained = near.is_some();
        let (ev, anchor) = self.eval(x, previous, near);
        self.chain = if chained { self.chain + 1 } else { 0 };
        self.anchor = Some(anchor);
        ev
    }

    fn polar_at(&self, x: &State, previous: &PolarError) -> PolarError {
        let reference = self.task().reference(x.s, |r| norm(x.pose.position - r.position));
        PolarError::track(&x.pose, &reference.pose, previous, self.guard)
    }

    fn offset(x: &State, d: &[f64; 6], h: f64) -> State {
        State {
            pose: Pose::new(x.pose.position.x + h * d[0], x.pose.position.y + h * d[1], x.pose.heading + h * d[2]),
            s: x.s + h * d[3],
            actual: Command { v: x.actual.v + h * d[4], omega: x.actual.omega + h * d[5] },
        }
    }

    fn sample(&self, ev: &Eval) -> Sample {
        let cmd = ev.command;
        let kappa_cmd = cmd.kappa();
        Sample {
            t: self.t,
            x: self.state.pose.position.x,
            y: self.state.pose.position.y,
            heading: wrap(self.state.pose.heading),
            e: ev.polar.e,
            theta: ev.polar.theta,
            alpha: ev.polar.alpha,
            z1: ev.z1,
            z2: ev.z2,
            v: ev.applied.v,
            omega: ev.applied.omega,
            kappa: if ev.applied == cmd { kappa_cmd } else { ev.applied.kappa() },
            v_cmd: cmd.v,
            omega_cmd: cmd.omega,
            kappa_cmd,
            ref_x: ev.reference.pose.position.x,
            ref_y: ev.reference.pose.position.y,
            ref_heading: wrap(ev.reference.pose.heading),
            leg: (self.legs.len() - 1) as f64,
        }
    }

    /// Time simulated so far (s).
    pub fn time(&self) -> f64 {
        self.t
    }

    /// True once the run has stopped (converged posture, ended reference, or duration).
    pub fn is_done(&self) -> bool {
        self.done
    }

    /// The robot's current pose (heading continuous).
    pub fn pose(&self) -> Pose {
        self.state.pose
    }

    /// The current reference pose.
    pub fn reference(&self) -> Pose {
        self.last
            .map(|(reference, _)| reference)
            .unwrap_or_else(|| self.eval(&self.state, &self.polar, None).0.reference.pose)
    }

    /// The current polar error (angles continuous).
    pub fn error(&self) -> PolarError {
        self.polar_at(&self.state, &self.polar)
    }

    /// The monitor so far.
    pub fn monitor(&self) -> &Monitor {
        &self.monitor
    }

    /// Advances one time step; returns `false` (and does nothing) once the run is done.
    ///
    /// Each call first evaluates the law at the current state (monitoring and, every
    /// `record_every` steps, recording it), applies the stop rules, then takes one
    /// RK4 step of the robot, reference parameter and actuator states.
    pub fn step(&mut self) -> bool {
        let prologue = self.prologue();
        self.complete(prologue)
    }

    /// Advances `a` and `b` one step each, exactly as [`Simulation::step`] would, with
    /// their RK4 stages interleaved when both take a single substep: the two dependency
    /// chains then overlap in the CPU (1.35x natively, about 1.3x in wasm).
    pub(crate) fn step_pair(a: &mut Simulation, b: &mut Simulation) -> [bool; 2] {
        match (a.prologue(), b.prologue()) {
            (
                Prologue::Integrate { x0: xa, k1: ka, n: 1, h: ha },
                Prologue::Integrate { x0: xb, k1: kb, n: 1, h: hb },
            ) => {
                let [(na, da), (nb, db)] = rk4_lanes([&*a, &*b], [&xa, &xb], [&ka, &kb], [ha, hb]);
                a.end_step(na, da, &ka.polar, 1);
                b.end_step(nb, db, &kb.polar, 1);
                [true, true]
            }
            (pa, pb) => [a.complete(pa), b.complete(pb)],
        }
    }

    #[inline(always)]
    fn complete(&mut self, prologue: Prologue) -> bool {
        match prologue {
            Prologue::Over(more) => more,
            Prologue::Integrate { x0, k1, n, h } => {
                self.integrate(x0, k1, n, h);
                true
            }
        }
    }

    /// The first part of a step: the first evaluation, monitoring, recording, stop rules,
    /// legs, capture; then how to integrate (or that the step is over).
    #[inline(always)]
    fn prologue(&mut self) -> Prologue {
        if self.done {
            return Prologue::Over(false);
        }
        let x0 = self.state;
        let previous = self.polar;
        let k1 = self.first_eval(&x0, &previous);
        let first = self.last.is_none();
        self.last = Some((k1.reference.pose, k1.polar.e));
        self.monitor.observe(k1.command, k1.applied);
        let e = k1.polar.e;
        let stop = self.sim.stop_distance;
        let last_leg = self.legs.len() == self.tasks.len();
        if e < stop && last_leg {
            self.below_since.get_or_insert(self.t);
        } else {
            self.below_since = None;
        }
        if self.record && (first || self.steps % u64::from(self.sim.record_every) == 0) {
            if self.samples.is_empty() {
                // Room for the whole run up front (up to a point): no copies as it grows.
                let expected = self.sim.duration / self.sim.dt / f64::from(self.sim.record_every) + 2.0;
                self.samples.reserve(expected.clamp(0.0, RESERVE_SAMPLES) as usize);
            }
            self.samples.push(&self.sample(&k1));
        }
        let reference_stopped = self.task().is_posture() || (k1.reference.motion.v_r == 0.0 && self.task().has_end());
        let arrived = if last_leg { reference_stopped && e < stop } else { e < VIA_FRACTION * self.radius };
        if arrived && !last_leg {
            if let Some(leg) = self.legs.last_mut() {
                leg.end_time = self.t;
            }
            self.begin_leg();
            return Prologue::Over(true);
        }
        if arrived || self.t >= self.sim.duration - 0.5 * self.sim.dt {
            self.finish(&k1);
            return Prologue::Over(false);
        }
        let v_r = k1.reference.motion.v_r;
        if self.captured.is_none()
            && !self.task().is_posture()
            && matches!(self.law, Law::KimMinor(_))
            && e < self.guard
        {
            let reference = &k1.reference.pose;
            self.captured = Some((reference.to_local(x0.pose.position), x0.pose.heading - reference.heading, self.t));
        }
        if let Some((offset, dheading, _)) = self.captured {
            let h = self.sim.dt;
            // s' = v_r is constant while captured (e is frozen), so one Euler step is exact.
            let s1 = x0.s + h * v_r;
            let reference = self.task().reference(s1, |_| e).pose;
            let pose = Pose { position: reference.to_world(offset), heading: reference.heading + dheading };
            self.path_length += norm(pose.position - x0.pose.position);
            self.state = State { pose, s: s1, actual: k1.command };
            self.steps += 1;
            self.substeps += 1;
            self.t = self.steps as f64 * h;
            self.polar = self.polar_at(&self.state, &k1.polar);
            return Prologue::Over(true);
        }
        let stiff = self.law.stiffness(k1.command, v_r, e) * self.sim.dt;
        let n = if stiff > 1.0 { libm::ceil(stiff).min(f64::from(MAX_SUBSTEPS)) as u32 } else { 1 };
        Prologue::Integrate { x0, k1, n, h: self.sim.dt / f64::from(n) }
    }

    /// `n` RK4 substeps of `h` from `x0` (first evaluation `k1`), then the step's end.
    #[inline(always)]
    fn integrate(&mut self, x0: State, k1: Eval, n: u32, h: f64) {
        let (mut x, mut k, mut driven) = (x0, k1, 0.0);
        for i in 0..n {
            if i > 0 {
                let previous = k.polar;
                k = self.first_eval(&x, &previous);
            }
            let [(next, d)] = rk4_lanes([&*self], [&x], [&k], [h]);
            driven += d;
            x = next;
        }
        self.end_step(x, driven, &k.polar, n);
    }

    #[inline(always)]
    fn end_step(&mut self, x: State, driven: f64, last: &PolarError, substeps: u32) {
        self.path_length += driven;
        self.state = x;
        self.steps += 1;
        self.substeps += u64::from(substeps);
        self.t = self.steps as f64 * self.sim.dt;
        // The next step's first evaluation computes the bearing at the new state; unwrapping
        // it against the last substep's is exact as long as it turned by less than pi.
        self.polar = *last;
    }

    fn finish(&mut self, ev: &Eval) {
        self.done = true;
        if let Some(leg) = self.legs.last_mut() {
            leg.end_time = self.t;
        }
        let recorded_now = self.samples.last_time() == Some(self.t);
        if self.record && !recorded_now {
            self.samples.push(&self.sample(ev));
        }
    }

    /// Steps until done and returns the finished run.
    pub fn run(mut self) -> Run {
        while self.step() {}
        self.into_run()
    }

    /// The run as it stands (call after [`Simulation::is_done`] for final figures).
    pub fn into_run(self) -> Run {
        let final_e = self.last.map(|(_, e)| e).unwrap_or(self.polar.e);
        let converged = self.done && self.legs.len() == self.tasks.len() && final_e < self.sim.stop_distance;
        let rate = match (self.samples.get("t"), self.samples.get("e")) {
            (Some(t), Some(e)) => convergence_rate(t, e, 10.0 * self.guard),
            _ => None,
        };
        let first = &self.legs[0];
        let summary = RunSummary {
            converged,
            time: if converged { self.below_since } else { None },
            duration: self.t,
            final_e,
            max_v: self.monitor.max_v,
            max_abs_kappa: self.monitor.max_abs_kappa,
            max_v_actual: self.monitor.max_v_actual,
            max_abs_kappa_actual: self.monitor.max_abs_kappa_actual,
            path_length: self.path_length,
            circle: first.circle,
            zone: self.zone,
            controller: self.controller.name(),
            gains: first.gains,
            radius: self.radius,
            violations: self.monitor.violations,
            rate,
            steps: self.steps,
            substeps: self.substeps,
            captured_at: self.captured.map(|c| c.2),
        };
        let mut samples = self.samples;
        samples.shrink_to_fit();
        Run { summary, legs: self.legs, samples }
    }
}
