//! The scene: everything a run needs except its start, validated once.
//!
//! A [`Scene`] can only be made valid: by [`Scene::posture`] (the paper's settings) or by
//! [`SceneBuilder::build`], the one place where limits, task, controller, actuator and
//! integration settings are checked. The simulator, the analysis and the runner take a
//! `Scene` and never check it again. Error fields are the scenario document's paths
//! (`limits.v_max`, `task.speed`, `controller.k2`, `sim.dt`), so a document compiled into
//! a scene and a scene built in code report a bad value the same way.

use super::Integrator;
use crate::error::Error;
use crate::geometry::{PolarError, Pose};
use crate::law::ControllerConfig;
use crate::model::{Actuator, Command, Limits, Task};
use crate::numeric::decimal::{Fixed, Plain, Sci, SciFixed, Shown, SixDigits};
use alloc::format;
use alloc::string::String;

/// Integration and stopping settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimConfig {
    /// Time step (s), within [`SimConfig::DT_RANGE`]: RK4's fixed step; the adaptive
    /// integrator samples every `dt * record_every`. Default 0.001.
    pub dt: f64,
    /// Longest simulated time (s), in `(0, MAX_DURATION]`. Default 60.
    pub duration: f64,
    /// Distance (m), `> 0`, under which a posture run has converged and stops, and under
    /// which a tracking run counts as converged. Default 0.001.
    pub stop_distance: f64,
    /// Record every n-th step (n >= 1); the first and last states are always recorded. Default 10.
    /// With the adaptive integrator, samples are taken every `dt * record_every` seconds.
    pub record_every: u32,
    /// How the run is integrated. Default: adaptive at 1e-10 m ([`Integrator::default`]).
    pub integrator: Integrator,
}

impl SimConfig {
    /// Smallest and largest accepted time step (s).
    pub const DT_RANGE: (f64, f64) = (1e-5, 0.05);
    /// Longest accepted duration (s).
    pub const MAX_DURATION: f64 = 3600.0;
    /// Most integration steps one run may take (`duration / dt`).
    pub const MAX_STEPS: f64 = 2e7;
    /// Most samples one run may record.
    pub const MAX_SAMPLES: usize = 200_000;

    /// Most samples a run with these settings records: `ceil(duration / dt / record_every)`
    /// plus the first and the last.
    pub fn max_samples(&self) -> f64 {
        libm::ceil(self.duration / self.dt / f64::from(self.record_every)) + 2.0
    }

    /// The steps a fixed-step run takes to the end of its duration (`None` when the steps
    /// are the integrator's to choose).
    fn fixed_steps(&self) -> Option<f64> {
        matches!(self.integrator, Integrator::Rk4).then(|| libm::ceil(self.duration / self.dt))
    }

    fn check(&self) -> Result<(), Error> {
        let dt = finite(self.dt, "sim.dt")?;
        let (lo, hi) = Self::DT_RANGE;
        if !(lo..=hi).contains(&dt) {
            return Err(Error::new("sim.dt", format!("{} s is outside [{}, {}] s", Plain(dt), Plain(lo), Plain(hi))));
        }
        let duration = positive(self.duration, "sim.duration")?;
        if duration > Self::MAX_DURATION {
            return Err(Error::new(
                "sim.duration",
                format!("{} s is longer than {} s", Plain(duration), Plain(Self::MAX_DURATION)),
            ));
        }
        let steps = duration / dt;
        if steps > Self::MAX_STEPS {
            return Err(Error::new(
                "sim.duration",
                format!(
                    "{} steps of sim.dt = {} s, at most {} per run",
                    Fixed(steps, 0),
                    Plain(dt),
                    Fixed(Self::MAX_STEPS, 0)
                ),
            ));
        }
        positive(self.stop_distance, "sim.stop_distance")?;
        if self.record_every == 0 {
            return Err(Error::new("sim.record_every", "must be >= 1"));
        }
        if let Integrator::Adaptive { tolerance } = self.integrator {
            let (lo, hi) = Integrator::TOLERANCE_RANGE;
            if !(tolerance.is_finite() && (lo..=hi).contains(&tolerance)) {
                return Err(Error::new(
                    "sim.tolerance",
                    format!("{} m is outside [{}, {}] m", Plain(tolerance), Sci(lo), Sci(hi)),
                ));
            }
        }
        let samples = steps / f64::from(self.record_every);
        if samples > Self::MAX_SAMPLES as f64 {
            return Err(Error::new(
                "sim.record_every",
                format!(
                    "would record {} samples per run, at most {}: raise record_every or shorten sim.duration",
                    Fixed(samples, 0),
                    Self::MAX_SAMPLES
                ),
            ));
        }
        Ok(())
    }
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            dt: 0.001,
            duration: 60.0,
            stop_distance: 0.001,
            record_every: 10,
            integrator: Integrator::default(),
        }
    }
}

/// Everything a run needs except its start: limits, task, controller, actuator and
/// integration settings, valid by construction (see the module docs).
///
/// ```
/// use pathmanifold::{Limits, Path, Pose, Scene, Task};
/// // Track the unit-curvature arc at 0.1 m/s (the paper's Fig. 6).
/// let task = Task::Trajectory { path: Path::arc(Pose::new(0.0, 0.0, 0.0), 1.0), speed: 0.1 };
/// let scene = Scene::builder(task).limits(Limits::PAPER).build().unwrap();
/// assert_eq!(scene.radius(), 1.0 / 3.0);
/// // A reference faster than the robot is rejected, naming the field.
/// let fast = Task::Trajectory { path: Path::arc(Pose::new(0.0, 0.0, 0.0), 1.0), speed: 0.6 };
/// assert_eq!(Scene::builder(fast).build().unwrap_err().field, "task.speed");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    limits: Limits,
    task: Task,
    controller: ControllerConfig,
    actuator: Actuator,
    initial_motion: Command,
    sim: SimConfig,
}

impl Scene {
    /// Posture regulation to `goal` with the paper's limits and gain rule, an ideal
    /// actuator and the default [`SimConfig`]. Errors if `goal` is not finite.
    pub fn posture(goal: Pose) -> Result<Scene, Error> {
        Scene::builder(Task::Posture { goal }).build()
    }

    /// A builder for `task` with the paper's limits and gain rule, an ideal actuator and
    /// the default [`SimConfig`].
    pub fn builder(task: Task) -> SceneBuilder {
        SceneBuilder {
            limits: Limits::PAPER,
            task,
            controller: ControllerConfig::default(),
            actuator: Actuator::Ideal,
            initial_motion: Command::default(),
            sim: SimConfig::default(),
        }
    }

    /// A builder holding this scene's settings, to change some and build again.
    pub fn to_builder(&self) -> SceneBuilder {
        let s = self.clone();
        SceneBuilder {
            limits: s.limits,
            task: s.task,
            controller: s.controller,
            actuator: s.actuator,
            initial_motion: s.initial_motion,
            sim: s.sim,
        }
    }

    /// A scene from parts the crate has already validated (the analysis's check runs).
    pub(crate) fn trusted(limits: Limits, task: Task, controller: ControllerConfig, sim: SimConfig) -> Scene {
        Scene { limits, task, controller, actuator: Actuator::Ideal, initial_motion: Command::default(), sim }
    }

    /// The same scene integrated by `integrator`, which the caller has chosen within
    /// [`Integrator::TOLERANCE_RANGE`] (a looser tolerance for the basin maps' verdicts).
    pub(crate) fn with_integrator(&self, integrator: Integrator) -> Scene {
        Scene { sim: SimConfig { integrator, ..self.sim }, ..self.clone() }
    }

    /// Velocity and curvature limits.
    pub fn limits(&self) -> &Limits {
        &self.limits
    }

    /// The task (its reference).
    pub fn task(&self) -> &Task {
        &self.task
    }

    /// The controller and its parameters.
    pub fn controller(&self) -> &ControllerConfig {
        &self.controller
    }

    /// The actuator model.
    pub fn actuator(&self) -> &Actuator {
        &self.actuator
    }

    /// The robot's actual `(v, omega)` at `t = 0` (for a cascaded actuator).
    pub fn initial_motion(&self) -> Command {
        self.initial_motion
    }

    /// Integration settings.
    pub fn sim(&self) -> &SimConfig {
        &self.sim
    }

    /// The fewest law evaluations one run of this scene takes, as known before it runs: RK4
    /// along a reference that never stops runs to the end of the duration, one evaluation a
    /// step at least; any other run may end at once (0). [`Budget::afford`](crate::Budget::afford)
    /// refuses a request whose least work passes its budget before any of it is done.
    pub fn least_evaluations(&self) -> f64 {
        match self.sim.fixed_steps() {
            Some(steps) if !self.task.has_end() => steps,
            _ => 0.0,
        }
    }

    /// The manifold radius in use (m): the controller's, else `1 / kappa_max`.
    pub fn radius(&self) -> f64 {
        self.controller.radius(&self.limits)
    }

    /// Checks a start pose for this scene: finite, and off the reference point at `t = 0`
    /// (where `theta` is undefined). Error fields are relative to the start (`x`, `heading`).
    pub fn check_start(&self, start: &Pose) -> Result<(), Error> {
        coordinate(start.position.x, "x")?;
        coordinate(start.position.y, "y")?;
        finite(start.heading, "heading")?;
        if (start.position - self.task.initial_reference().position).length() < PolarError::GUARD {
            return Err(Error::new("", "the start is at the reference point (e = 0), where theta is undefined"));
        }
        Ok(())
    }
}

/// The settings of a [`Scene`], checked by [`SceneBuilder::build`]. Every field has the
/// default of [`Scene::builder`]; set them directly or with the chained methods.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneBuilder {
    /// Velocity and curvature limits: both finite and `> 0`.
    pub limits: Limits,
    /// The task: finite poses; for a moving reference `0 <= speed < v_max` and a path no
    /// tighter than `kappa_max`; for path following `wait_distance > 0`.
    pub task: Task,
    /// The controller: parameters as [`ControllerConfig::check`] requires.
    pub controller: ControllerConfig,
    /// The actuator: time constants `>= sim.dt`.
    pub actuator: Actuator,
    /// The robot's actual `(v, omega)` at `t = 0`: finite.
    pub initial_motion: Command,
    /// Integration settings, within the ranges of [`SimConfig`].
    pub sim: SimConfig,
}

impl SceneBuilder {
    /// Sets the limits.
    pub fn limits(mut self, limits: Limits) -> Self {
        self.limits = limits;
        self
    }

    /// Sets the controller.
    pub fn controller(mut self, controller: ControllerConfig) -> Self {
        self.controller = controller;
        self
    }

    /// Sets the actuator and the robot's actual `(v, omega)` at `t = 0`.
    pub fn actuator(mut self, actuator: Actuator, initial_motion: Command) -> Self {
        self.actuator = actuator;
        self.initial_motion = initial_motion;
        self
    }

    /// Sets the integration settings.
    pub fn sim(mut self, sim: SimConfig) -> Self {
        self.sim = sim;
        self
    }

    /// Checks every setting and returns the scene, or the first bad field (a scenario
    /// document path: `limits.kappa_max`, `task.path.curvature`, `controller.k_beta`, ...).
    pub fn build(self) -> Result<Scene, Error> {
        let l = self.limits;
        positive(l.v_max, "limits.v_max")?;
        positive(l.kappa_max, "limits.kappa_max")?;
        let (lo, hi) = Limits::RANGE;
        for (v, field, unit) in [(l.v_max, "limits.v_max", "m/s"), (l.kappa_max, "limits.kappa_max", "1/m")] {
            if !(lo..=hi).contains(&v) {
                return Err(Error::new(
                    field,
                    format!("{} {unit} is outside [{}, {}] {unit}", Shown(v), Sci(lo), Sci(hi)),
                ));
            }
        }
        // The larger of the two limits, relative to the paper's, is the one to name when
        // their product is at fault.
        let dominant = if l.v_max / Limits::PAPER.v_max >= l.kappa_max / Limits::PAPER.kappa_max {
            "limits.v_max"
        } else {
            "limits.kappa_max"
        };
        let turn = l.v_max * l.kappa_max;
        if !turn.is_finite() {
            return Err(Error::new(
                dominant,
                format!("v_max * kappa_max = {} rad/s is not a finite turn rate", Plain(turn)),
            ));
        }
        check_task(&self.task, &l)?;
        self.controller.check(&l, &self.task).map_err(|e| e.within("controller"))?;
        // The actuated state starts where the robot can be: within its own limits.
        within(self.initial_motion.v, l.v_max, "actuator.v0", "m/s", "limits.v_max")?;
        if let Actuator::Steering { kappa0, .. } = self.actuator {
            // Its turn rate is v0 * kappa0: within the limits when both are.
            within(kappa0, l.kappa_max, "actuator.kappa0", "1/m", "limits.kappa_max")?;
        } else {
            within(self.initial_motion.omega, turn, "actuator.omega0", "rad/s", "limits.v_max * limits.kappa_max")?;
        }
        self.sim.check()?;
        if let (Integrator::Rk4, ControllerConfig::KimMinor { k2, .. }) = (self.sim.integrator, self.controller) {
            // The law's angle gain is at most v_max kappa_max (the paper's rule) or the set k2:
            // RK4 resolves a decay of that rate only for dt * rate below about 2.8.
            let (rate, field) = match k2 {
                Some(k2) if k2 > turn => (k2, "controller.k2"),
                _ => (turn, dominant),
            };
            let dt = self.sim.dt;
            if rate * dt > RK4_RATE_LIMIT {
                let need = RK4_RATE_LIMIT / rate;
                let (field, hint) = if need >= SimConfig::DT_RANGE.0 {
                    (
                        "sim.dt",
                        format!("lower sim.dt to {} s or less, or use sim.integrator \"adaptive\"", SciFixed(need, 2)),
                    )
                } else {
                    (
                        field,
                        String::from("no sim.dt can resolve it: use sim.integrator \"adaptive\" or lower this value"),
                    )
                };
                return Err(Error::new(
                    field,
                    format!(
                        "the law turns at up to {} rad/s, too fast for RK4 at sim.dt = {} s: {hint}",
                        SciFixed(rate, 3),
                        Plain(dt)
                    ),
                ));
            }
        }
        let lags = match self.actuator {
            Actuator::Ideal => [].as_slice(),
            Actuator::FirstOrder { tau_v, tau_omega } => {
                &[(tau_v, "actuator.tau_v"), (tau_omega, "actuator.tau_omega")][..]
            }
            Actuator::Steering { tau_v, tau_kappa, .. } => {
                &[(tau_v, "actuator.tau_v"), (tau_kappa, "actuator.tau_kappa")][..]
            }
        };
        for &(tau, field) in lags {
            positive(tau, field)?;
            if tau < self.sim.dt && self.sim.integrator == Integrator::Rk4 {
                return Err(Error::new(
                    field,
                    format!("{} s is shorter than sim.dt = {} s", Plain(tau), Plain(self.sim.dt)),
                ));
            }
            if tau < Integrator::MIN_LAG && self.sim.integrator != Integrator::Rk4 {
                return Err(Error::new(
                    field,
                    format!(
                        "{} s is shorter than {} s, the shortest lag the adaptive integrator models: \
                         use actuator type \"ideal\" for an actuator that fast, or sim.integrator \"rk4\" \
                         with sim.dt <= the lag",
                        Shown(tau),
                        Plain(Integrator::MIN_LAG)
                    ),
                ));
            }
        }
        let SceneBuilder { limits, task, controller, actuator, initial_motion, sim } = self;
        Ok(Scene { limits, task, controller, actuator, initial_motion, sim })
    }
}

/// RK4 resolves a decay of rate `lambda` for `lambda dt` up to about 2.8 (its stability
/// interval); this keeps a margin.
const RK4_RATE_LIMIT: f64 = 2.5;

fn check_pose(p: &Pose, field: &str) -> Result<(), Error> {
    coordinate(p.position.x, &format!("{field}.x"))?;
    coordinate(p.position.y, &format!("{field}.y"))?;
    finite(p.heading, &format!("{field}.heading"))?;
    Ok(())
}

/// Largest accepted |coordinate| of a position (m): a thousand kilometres. Beyond it the
/// doubles' spacing (about 1e-10 m at 1e6 m) approaches the integrator's tolerances.
pub(crate) const MAX_COORDINATE: f64 = 1e6;

/// A finite coordinate within [`MAX_COORDINATE`] of the origin.
fn coordinate(v: f64, field: &str) -> Result<f64, Error> {
    if finite(v, field)?.abs() > MAX_COORDINATE {
        return Err(Error::new(
            field,
            format!("{} m is farther than {} m from the origin", Shown(v), Sci(MAX_COORDINATE)),
        ));
    }
    Ok(v)
}

fn check_task(task: &Task, limits: &Limits) -> Result<(), Error> {
    let (path, speed) = match task {
        Task::Posture { goal } => return check_pose(goal, "task.goal"),
        Task::Trajectory { path, speed } => (path, *speed),
        Task::PathFollowing { path, speed, wait_distance } => {
            positive(*wait_distance, "task.wait_distance")?;
            (path, *speed)
        }
    };
    match path.corner_radius() {
        None => {
            check_pose(&path.start(), "task.path.start")?;
            let c = path.segments()[0].curvature;
            finite(c, "task.path.curvature")?;
            if libm::fabs(c) > limits.kappa_max {
                return Err(Error::new(
                    "task.path.curvature",
                    format!(
                        "{} 1/m turns tighter than limits.kappa_max = {} 1/m allows",
                        Plain(c),
                        Plain(limits.kappa_max)
                    ),
                ));
            }
        }
        Some(r) => {
            let end = path.at(path.length()).pose.position;
            for p in path.segments().iter().map(|seg| seg.start.position).chain([end]) {
                coordinate(p.x, "task.path.points")?;
                coordinate(p.y, "task.path.points")?;
            }
            // (A document's radius given as 1 / kappa_max rounded was read as that when its path
            // was built, Limits::radius_from; a path built in code gets no such reading.)
            if r < limits.min_radius() * (1.0 - 1e-12) {
                return Err(Error::new(
                    "task.path.radius",
                    format!(
                        "{} m is tighter than 1 / limits.kappa_max = {} m",
                        Plain(r),
                        SixDigits(limits.min_radius())
                    ),
                ));
            }
        }
    }
    finite(speed, "task.speed")?;
    if speed < 0.0 {
        return Err(Error::new("task.speed", "must be >= 0 (the paper's references move forward)"));
    }
    if speed >= limits.v_max {
        return Err(Error::new(
            "task.speed",
            format!("{} m/s is not below limits.v_max = {} m/s", Plain(speed), Plain(limits.v_max)),
        ));
    }
    Ok(())
}

fn finite(v: f64, field: &str) -> Result<f64, Error> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::new(field, "not finite"))
    }
}

/// `|v| <= limit`, named after the limit it exceeds.
fn within(v: f64, limit: f64, field: &str, unit: &str, limit_name: &str) -> Result<f64, Error> {
    if finite(v, field)?.abs() > limit {
        return Err(Error::new(
            field,
            format!(
                "|{}| {unit} is beyond {limit_name} = {} {unit}: the robot cannot start outside its limits",
                Shown(v),
                Shown(limit)
            ),
        ));
    }
    Ok(v)
}

fn positive(v: f64, field: &str) -> Result<f64, Error> {
    if finite(v, field)? > 0.0 {
        Ok(v)
    } else {
        Err(Error::new(field, format!("must be > 0, got {}", Shown(v))))
    }
}
