//! One robot's run under the law: legs, stop rule, recording, stepped for animation or
//! run to the end. The evaluation of the closed loop is in [`eval`], the time step in
//! [`step`].

mod adaptive;
mod eval;
mod step;

use super::run::{Leg, Run, RunSummary};
use super::scene::{Scene, SimConfig};
use super::Integrator;
use crate::error::Error;
use crate::geometry::{Circle, PolarError, Pose};
use crate::law::{ControllerConfig, Gains, KimMinor, Law};
use crate::model::{Actuator, Limits, Task, Zone};
use crate::numeric::angle::wrap;
use crate::numeric::math::{clamp, SinCos};
use crate::record::{convergence_rate, Monitor, Recording, Sample};
use alloc::vec::Vec;
use eval::{Anchor, Eval, State};
use glam::DVec2;

/// Most samples a run claims room for with its first (longer runs grow as they go).
pub(super) const RESERVE_SAMPLES: f64 = 16_384.0;

/// A run in progress, stepped by [`Simulation::step`] (for animation) or to the end by
/// [`Simulation::run`].
///
/// ```
/// use pathmanifold::{Pose, Scene, Simulation};
/// let scene = Scene::posture(Pose::new(0.0, 0.0, 0.0)).unwrap();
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
    /// Distance (m) below which the bearing is held and the law drops `theta_dot`: the
    /// capture guard for RK4 while the run may be captured (see `step::capturable`; one the
    /// guard refuses goes on through R with the law's own [`PolarError::GUARD`]), that for
    /// the adaptive integrator (which locates the capture on its dense output, so the
    /// derivative must stay smooth across the guard).
    hold: f64,
    zone: Option<Zone>,
    /// Intermediate goals were planned for the run (the runner says so).
    planned: bool,
    tasks: Vec<Task>,
    legs: Vec<Leg>,
    law: Law,
    state: State,
    polar: PolarError,
    t: f64,
    steps: u64,
    substeps: u64,
    monitor: Monitor,
    samples: Recording,
    path_length: f64,
    below_since: Option<f64>,
    /// The adaptive run's final arrival was located on the dense output: it ended at the
    /// stop distance itself, where the distance evaluated may round to just above it.
    located_arrival: bool,
    /// Commanded |kappa| (1/m) from which an adaptive step's monitor also sees the command
    /// inside the step, its crest located (see [`Simulation::watching_peaks_above`]).
    peak_watch: f64,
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
    /// Stiff adaptive steps land on the recording grid (whether the run records or not, so
    /// that recording never changes a trajectory); see [`Simulation::judged_only`].
    lands: bool,
    /// Law evaluations so far (the work the run has taken).
    evaluations: u64,
    /// Adaptive steps taken at `dt` without error control (see `adaptive`).
    forced_steps: u64,
    /// The adaptive integrator's state (`None` for RK4), boxed: a step takes it out and puts
    /// it back, and moving its kilobyte of stages twice a step cost 5 % of the step.
    adaptive: Option<alloc::boxed::Box<adaptive::Adaptive>>,
}

impl Simulation {
    /// An intermediate leg ends within this fraction of the radius of its goal.
    pub const VIA_FRACTION: f64 = step::VIA_FRACTION;
    /// Tracking and following runs hold the polar angles below this fraction of
    /// `stop_distance` (the capture guard, see `docs/scenario.md`, *The singularity at e = 0*).
    pub const GUARD_FRACTION: f64 = step::GUARD_FRACTION;
    /// Most RK4 substeps one time step is split into.
    pub const MAX_SUBSTEPS: u32 = step::MAX_SUBSTEPS;

    /// Starts a run of `scene` from `start` (world pose; heading in rad, any value).
    ///
    /// Errors if the start is not finite or lies on the reference point (see
    /// [`Scene::check_start`]). The run goes straight for the task's reference: zones and
    /// intermediate goals are the runner's business (see [`crate::run`]).
    pub fn new(scene: &Scene, start: Pose) -> Result<Simulation, Error> {
        scene.check_start(&start)?;
        Ok(Self::build(scene, start, &[]))
    }

    /// A simulation of a checked scene through `vias` (intermediate goals, in order).
    pub(crate) fn build(scene: &Scene, start: Pose, vias: &[Pose]) -> Simulation {
        let radius = scene.radius();
        let mut tasks: Vec<Task> = vias.iter().map(|&goal| Task::Posture { goal }).collect();
        tasks.push(scene.task().clone());
        let controller = *scene.controller();
        let sim = *scene.sim();
        let mut sim = Simulation {
            limits: *scene.limits(),
            controller,
            actuator: *scene.actuator(),
            sim,
            radius,
            guard: if scene.task().is_posture() || !matches!(controller, ControllerConfig::KimMinor { .. }) {
                PolarError::GUARD
            } else {
                (Self::GUARD_FRACTION * sim.stop_distance).max(PolarError::GUARD)
            },
            hold: PolarError::GUARD,
            zone: None,
            planned: false,
            tasks,
            legs: Vec::new(),
            law: Law::KimMinor(KimMinor::new(Gains { k1: 0.0, k2: 0.0 }, radius)),
            state: State { pose: start, s: 0.0, actual: scene.actuator().initial_state(scene.initial_motion()) },
            polar: PolarError { e: 0.0, theta: 0.0, alpha: 0.0 },
            t: 0.0,
            steps: 0,
            substeps: 0,
            monitor: Monitor::new(*scene.limits()),
            samples: Recording::default(),
            path_length: 0.0,
            below_since: None,
            located_arrival: false,
            peak_watch: f64::INFINITY,
            last: None,
            captured: None,
            goal_trig: None,
            anchor: None,
            chain: 0,
            done: false,
            record: true,
            lands: true,
            evaluations: 0,
            forced_steps: 0,
            adaptive: match sim.integrator {
                Integrator::Rk4 => None,
                Integrator::Adaptive { tolerance } => Some(alloc::boxed::Box::new(adaptive::Adaptive::new(tolerance))),
            },
        };
        if sim.adaptive.is_none() {
            sim.hold = sim.guard;
        }
        sim.begin_leg();
        sim
    }

    /// The same simulation, reporting `zone` as its start's zone (the runner measures it)
    /// and whether intermediate goals were planned for it.
    pub(crate) fn with_plan(mut self, zone: Option<Zone>, planned: bool) -> Self {
        self.zone = zone;
        self.planned = planned;
        self
    }

    /// Has an adaptive run's monitor see the crest of the commanded |kappa| inside each step
    /// that begins or ends with |kappa| at or above `kappa` (1/m), located on the dense
    /// output, as well as the steps' ends: where a peak of |kappa| near a bound is what a run
    /// is judged by (the zone checks), a step's ends alone can miss its crest by a few tenths
    /// of a per cent. Only the peak `max_abs_kappa` sees the crest (not the violation
    /// counts, which count steps). No effect on RK4 runs (their monitor sees every `dt`) or
    /// on the trajectory.
    pub(crate) fn watching_peaks_above(mut self, kappa: f64) -> Self {
        self.peak_watch = kappa;
        self
    }

    /// Turns recording of samples off (for sweeps that only need the summary).
    pub fn without_samples(mut self) -> Self {
        self.record = false;
        self
    }

    /// A run that is only judged (the verdict sweeps): it records nothing, and its stiff
    /// adaptive steps (near a moving reference) are as long as their error allows instead of
    /// landing on the recording grid. The grid is there for the samples' sake (interpolating
    /// across a stiff step would disturb the fast mode the command is sensitive to) and is
    /// kept by unrecorded runs too, so that recording never changes a trajectory; a judged
    /// run's trajectory is therefore not the recorded run's, but within its tolerance of it.
    /// Where the run watches its peaks ([`Simulation::watching_peaks_above`]) and a stiff
    /// step begins with |kappa| at or above the watch, the step still lands, so that its
    /// crest is searched on an interpolant as short as an exact run's (a stiff step that only
    /// rises into the watch is searched on its own, as long as its error allowed; on the
    /// presets' maps none did). No effect on RK4 runs.
    pub(crate) fn judged_only(mut self) -> Self {
        self.record = false;
        self.lands = false;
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
        self.law = self.controller.law(&self.limits, task, &polar, self.hold);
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

    /// Records sample `s`. The first claims room for the whole run (up to
    /// [`RESERVE_SAMPLES`]), so that the recording does not move as it grows.
    fn record(&mut self, s: Sample) {
        if self.samples.is_empty() {
            let expected = self.sim.duration / self.sim.dt / f64::from(self.sim.record_every) + 2.0;
            self.samples.reserve(clamp(expected, 0.0, RESERVE_SAMPLES) as usize);
        }
        self.samples.push(&s);
    }

    fn sample(&self, ev: &Eval) -> Sample {
        self.sample_at(self.t, &self.state, ev)
    }

    /// The sample of evaluation `ev` at state `x` and time `t` (s).
    fn sample_at(&self, t: f64, x: &State, ev: &Eval) -> Sample {
        let cmd = ev.command;
        let kappa_cmd = cmd.kappa();
        Sample {
            t,
            x: x.pose.position.x,
            y: x.pose.position.y,
            heading: wrap(x.pose.heading),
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

    /// Law evaluations so far (the run's work).
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// The monitor so far.
    pub fn monitor(&self) -> &Monitor {
        &self.monitor
    }

    fn finish(&mut self, ev: &Eval) {
        self.done = true;
        if let Some(leg) = self.legs.last_mut() {
            leg.end_time = self.t;
        }
        let recorded_now = self.samples.last_time() == Some(self.t);
        if self.record && !recorded_now {
            self.record(self.sample(ev));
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
        let converged = self.done
            && self.legs.len() == self.tasks.len()
            && (final_e < self.sim.stop_distance || self.located_arrival);
        let samples = self.samples.into_samples();
        let rate = match (samples.get("t"), samples.get("e")) {
            (Some(t), Some(e)) => convergence_rate(t, e, 10.0 * self.guard),
            _ => None,
        };
        // Out of time: stopped by the duration (RK4's rule, which the adaptive end at the
        // duration itself meets too), not by an arrival or capture, on the last leg (a leg
        // towards an intermediate goal measures e and its rate to that goal, not the task's).
        let out_of_time = self.done
            && !converged
            && self.legs.len() == self.tasks.len()
            && self.t >= self.sim.duration - 0.5 * self.sim.dt;
        let forward =
            !self.tasks[0].is_posture() || samples.get("z1").and_then(|z| z.first()).is_some_and(|&z| z > 0.0);
        let closing_in = out_of_time
            && forward
            && RunSummary::closing_in_at(rate, final_e, self.sim.stop_distance, self.sim.duration);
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
            planned: self.planned,
            zone: self.zone,
            controller: self.controller.name(),
            gains: first.gains,
            radius: self.radius,
            violations: self.monitor.violations,
            rate,
            closing_in,
            steps: self.steps,
            substeps: self.substeps,
            captured_at: self.captured.map(|c| c.2),
            evaluations: self.evaluations,
            forced_steps: self.forced_steps,
            integrator: self.sim.integrator.name(),
        };
        Run { summary, legs: self.legs, samples }
    }
}
