//! The law in a robot's control loop: a measured pose in, a `(v, omega)` command out, at
//! whatever rate the robot runs.
//!
//! [`KimMinor`] is stateless: it maps a polar error to a command. A control loop needs a
//! little state around it, which is what the simulator keeps for a run and what
//! [`ControlLoop`] keeps for a robot: the gains fixed once by the paper's rule from the
//! first pose's `z1(0)`, and the polar angles and the heading kept continuous from one
//! call to the next (the paper's worst case, `theta(0) = pi`, needs angles that are not
//! wrapped; see docs/scenario.md, *The paper's traps*). It holds a few numbers, copies,
//! and never allocates.

use super::{Gains, KimMinor, LawOutput};
use crate::error::Error;
use crate::geometry::{Circle, PathManifold, PolarError, Pose};
use crate::model::{Command, Limits, RefMotion, Task};
use crate::numeric::angle::unwrap;
use core::f64::consts::PI;

/// Kim–Minor's law (eqs. 7-8) with the paper's gain rule, as a robot's control loop runs
/// it: give it each new measured pose, get the command to apply until the next one.
///
/// Build it once with the limits, the task (or just the goal, [`ControlLoop::posture`]) and
/// the robot's first measured pose; then call [`ControlLoop::command`] every period (for a
/// moving reference, [`ControlLoop::command_to`] with the reference's pose and motion at
/// that instant). Between calls it keeps:
///
/// * the gains, fixed at construction: `k1 = v_max - v_des`,
///   `k2 = (v_max kappa_max - v_des kappa_des) tanh(1 / z1(0))` ([`Gains::paper_rule`]),
///   with the manifold radius `r = 1 / kappa_max`;
/// * the previous polar error, against which each new bearing `theta` is unwrapped
///   ([`PolarError::track`]), so `theta` and `alpha` never jump by `2 pi`;
/// * the previous heading, against which each measured heading is unwrapped: a pose
///   whose heading is wrapped into `(-pi, pi]` (what odometry or an IMU reports) gives the
///   same commands as the continuous heading. The reference's heading is unwrapped the
///   same way.
///
/// It neither allocates nor fails once built: [`ControlLoop::command`] is a few dozen
/// floating-point operations, one `sqrt`, one `atan2`, one `sincos`, one `sin` and two `tanh`. The
/// commands equal the simulator's along a run to rounding (the simulator's inner stages
/// take their sines and `tanh` from series, within a few ulp; see the tests).
///
/// The law is singular at `e = 0`: as the robot closes on a fixed goal, `theta` turns
/// ever faster. Stop the robot once [`ControlLoop::error`]`.e` is below your stop distance
/// (the simulator's default, [`crate::SimConfig`]'s `stop_distance`, is 1 mm); below
/// [`PolarError::GUARD`] (or the guard set by [`ControlLoop::with_guard`]) the loop holds
/// `theta` and drops the feed-forward term `2 theta_dot`, so its command stays finite.
///
/// ```
/// use pathmanifold::{ControlLoop, Limits, Pose};
/// // The paper's Fig. 5 worst case: 2 m in front of the goal, facing away from it.
/// let goal = Pose::new(0.0, 0.0, 0.0);
/// let mut ctl = ControlLoop::posture(&Limits::PAPER, goal, Pose::new(2.0, 0.0, 0.0)).unwrap();
/// assert_eq!(ctl.gains().k1, 0.5); // v_max - v_des
/// let cmd = ctl.command(Pose::new(2.0, 0.0, 0.0)); // (v, omega) to apply for one period
/// assert!(cmd.v > 0.0 && cmd.v <= 0.5);
/// assert!((cmd.kappa() - 1.44).abs() < 0.01); // the paper's kappa(0) for theta(0) = pi
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlLoop {
    law: KimMinor,
    reference: Pose,
    motion: RefMotion,
    polar: PolarError,
    heading: f64,
    circle: Circle,
    output: LawOutput,
}

impl ControlLoop {
    /// Posture regulation to `goal` under `limits`, from the robot's first measured pose
    /// `start`: [`ControlLoop::new`] with [`Task::Posture`].
    pub fn posture(limits: &Limits, goal: Pose, start: Pose) -> Result<ControlLoop, Error> {
        Self::new(limits, &Task::Posture { goal }, start)
    }

    /// The control loop for `task` under `limits`, from the robot's first measured pose
    /// `start` (m, rad; the heading may have any value).
    ///
    /// The task gives the reference at `s = 0` ([`Task::initial_reference`]), which the
    /// loop holds until [`ControlLoop::command_to`] moves it, and the design reference
    /// `(v_des, kappa_des)` of the gain rule ([`Task::design_reference`]); the task itself
    /// is taken as valid (a [`crate::Scene`]'s task is: [`crate::SceneBuilder::build`]
    /// checked it). The angles of the first error are wrapped into `(-pi, pi]`, so
    /// `theta(0) = pi` (in front of the goal, facing away) picks Circle I as the paper does.
    ///
    /// Errors, naming the field: `limits.v_max` or `limits.kappa_max` not finite and
    /// `> 0`; `start.x`, `start.y` or `start.heading` not finite; `start` within
    /// [`PolarError::GUARD`] of the reference (`theta` is undefined there: a robot that
    /// is already at its goal has nothing to do); `controller.k1` or `controller.k2` not
    /// positive (a reference faster or tighter than the limits allow). Only this error
    /// path allocates (the error's text); a loop that was built never does.
    pub fn new(limits: &Limits, task: &Task, start: Pose) -> Result<ControlLoop, Error> {
        for (v, field) in [(limits.v_max, "limits.v_max"), (limits.kappa_max, "limits.kappa_max")] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::new(field, "must be finite and > 0"));
            }
        }
        let coordinates =
            [(start.position.x, "start.x"), (start.position.y, "start.y"), (start.heading, "start.heading")];
        for (v, field) in coordinates {
            if !v.is_finite() {
                return Err(Error::new(field, "not finite"));
            }
        }
        let reference = task.initial_reference();
        let polar = PolarError::from_poses(&start, &reference);
        if polar.e < PolarError::GUARD {
            return Err(Error::new("start", "the start is at the reference point (e = 0), where theta is undefined"));
        }
        let radius = limits.min_radius();
        let (v_des, kappa_des) = task.design_reference();
        let gains = Gains::paper_rule(limits, v_des, kappa_des, PathManifold::new(radius).z1(polar.e, polar.theta));
        if let Err(which) = gains.check() {
            return Err(Error::new(
                alloc::format!("controller.{which}"),
                "the paper's rule gives a gain <= 0: the reference is faster or tighter than the limits allow",
            ));
        }
        Ok(ControlLoop {
            law: KimMinor::new(gains, radius),
            reference,
            motion: RefMotion::default(),
            polar,
            // The heading that makes alpha = theta - phi + phi_r hold with both angles wrapped.
            heading: polar.theta - polar.alpha + reference.heading,
            circle: Circle::for_theta0(polar.theta),
            output: LawOutput::default(),
        })
    }

    /// The same loop with a larger singularity guard (m): below it `theta` is held and the
    /// feed-forward term is dropped (see [`KimMinor::with_guard`]). Near a moving reference
    /// the simulator uses `Simulation::GUARD_FRACTION * stop_distance` (0.01 mm by default).
    /// Values below [`PolarError::GUARD`] (and NaN) act as that guard.
    pub fn with_guard(mut self, guard: f64) -> Self {
        self.law = self.law.with_guard(guard);
        self
    }

    /// The command for the robot's measured `pose`, towards the reference the loop holds
    /// (the goal of a posture task): `v` (m/s), `omega` (rad/s), `|v| <= k1 + v_r`.
    ///
    /// Call it once per control period with the newest pose; the robot's heading may be
    /// wrapped or continuous (it is unwrapped against the previous call's). A pose that is
    /// not finite (a sensor fault) gives the zero command (stop) and leaves the loop as it
    /// was, so the next good pose continues from the last good one.
    pub fn command(&mut self, pose: Pose) -> Command {
        let (reference, motion) = (self.reference, self.motion);
        self.command_to(pose, reference, motion)
    }

    /// The command for the robot's measured `pose` towards a reference now at `reference`
    /// and moving with `motion` (`v_r` m/s, `omega_r` rad/s): trajectory tracking and path
    /// following, where the caller advances the reference (e.g. `Task::reference` at
    /// `s = v_des t`). The loop holds the new reference for later [`ControlLoop::command`]
    /// calls. Both headings may be wrapped or continuous.
    ///
    /// A pose, reference or motion that is not finite gives the zero command (stop) and
    /// leaves the loop as it was.
    pub fn command_to(&mut self, pose: Pose, reference: Pose, motion: RefMotion) -> Command {
        if !(pose.is_finite() && reference.is_finite() && motion.v_r.is_finite() && motion.omega_r.is_finite()) {
            return Command::default();
        }
        let robot = Pose { heading: continuous(pose.heading, self.heading), ..pose };
        let reference = Pose { heading: continuous(reference.heading, self.reference.heading), ..reference };
        let polar = PolarError::track(&robot, &reference, &self.polar, self.law.guard);
        let output = self.law.evaluate(&polar, motion);
        *self = ControlLoop { reference, motion, polar, heading: robot.heading, output, ..*self };
        output.command
    }

    /// The polar error at the last measured pose (the first pose's before any command):
    /// `e` (m) and the continuous angles `theta`, `alpha` (rad).
    pub fn error(&self) -> PolarError {
        self.polar
    }

    /// What the law computed at the last measured pose: the command, the sliding surfaces
    /// `z1` (m) and `z2` (rad) and `theta_dot` (rad/s); all zero before the first command.
    pub fn output(&self) -> LawOutput {
        self.output
    }

    /// The gains fixed at construction (the paper's rule).
    pub fn gains(&self) -> Gains {
        self.law.gains
    }

    /// The law as evaluated (gains, manifold radius `1 / kappa_max`, guard).
    pub fn law(&self) -> &KimMinor {
        &self.law
    }

    /// The manifold circle the first pose's `theta(0)` selects (reported, as the simulator
    /// reports a run's; the law needs no choice of its own: the continuous angles make it).
    pub fn circle(&self) -> Circle {
        self.circle
    }

    /// The robot's continuous heading at the last measured pose (rad).
    pub fn heading(&self) -> f64 {
        self.heading
    }

    /// The reference the loop holds: its pose (heading continuous) and motion.
    pub fn reference(&self) -> (Pose, RefMotion) {
        (self.reference, self.motion)
    }
}

/// `angle` plus the multiple of `2 pi` that brings it closest to `previous` (rad): `angle`
/// itself, bit for bit, when it is already within `pi` of `previous` (a continuous input
/// stays exactly as given), else [`unwrap`].
fn continuous(angle: f64, previous: f64) -> f64 {
    let d = angle - previous;
    if d > -PI && d <= PI {
        angle
    } else {
        unwrap(angle, previous)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Path;
    use crate::numeric::angle::wrap;
    use crate::sim::{Run, Scene, SimConfig, Simulation};

    const GOAL: Pose = Pose::new(0.0, 0.0, 0.0);

    /// `f64` series `name` of a run's samples.
    fn series<'a>(run: &'a Run, name: &str) -> &'a [f64] {
        run.samples.get(name).unwrap_or_else(|| panic!("series {name}"))
    }

    /// A run recording every fixed RK4 step at dt = 10 ms (a 100 Hz loop).
    #[allow(clippy::needless_update)] // SimConfig may grow settings: their defaults
    fn every_step(task: Task) -> Scene {
        let sim = SimConfig {
            dt: 0.01,
            duration: 60.0,
            stop_distance: 0.001,
            record_every: 1,
            integrator: crate::sim::Integrator::Rk4,
            ..SimConfig::default()
        };
        Scene::builder(task).sim(sim).build().unwrap()
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * (1.0 + b.abs())
    }

    /// Replays a posture run's recorded poses through a control loop and checks every
    /// command and error against the simulator's, to `tol` (relative).
    fn replay_posture(start: Pose, wrapped_heading: bool, tol: f64) -> usize {
        let scene = every_step(Task::Posture { goal: GOAL });
        let run = Simulation::new(&scene, start).unwrap().run();
        assert!(run.summary.converged);
        let mut ctl = ControlLoop::posture(scene.limits(), GOAL, start).unwrap();
        assert_eq!(Some(ctl.gains()), run.legs[0].gains, "the paper's rule, bit for bit");
        assert_eq!(ctl.circle(), run.summary.circle);
        let (x, y, heading) = (series(&run, "x"), series(&run, "y"), series(&run, "heading"));
        let mut continuous_heading = run.legs[0].start_error.theta - run.legs[0].start_error.alpha;
        for i in 0..x.len() {
            // The samples' headings are wrapped; rebuild a continuous one for the other case.
            continuous_heading = unwrap(heading[i], continuous_heading);
            let h = if wrapped_heading { heading[i] } else { continuous_heading };
            let cmd = ctl.command(Pose::new(x[i], y[i], h));
            let p = ctl.error();
            let out = ctl.output();
            let want = |name: &str| series(&run, name)[i];
            let t = want("t");
            assert!(close(cmd.v, want("v_cmd"), tol), "v at t = {t}: {} vs {}", cmd.v, want("v_cmd"));
            assert!(
                close(cmd.omega, want("omega_cmd"), tol),
                "omega at t = {t}: {} vs {}",
                cmd.omega,
                want("omega_cmd")
            );
            assert!(close(p.e, want("e"), tol) && close(p.theta, want("theta"), tol), "e, theta at t = {t}");
            assert!(close(p.alpha, want("alpha"), tol), "alpha at t = {t}: {} vs {}", p.alpha, want("alpha"));
            assert!(close(out.z1, want("z1"), tol) && close(out.z2, want("z2"), tol), "z at t = {t}");
            assert!(close(wrap(ctl.heading()), heading[i], tol), "heading at t = {t}");
        }
        x.len()
    }

    #[test]
    fn commands_equal_the_simulators_along_the_fig5_runs() {
        for n in -3..=4 {
            let theta = f64::from(n) * PI / 4.0;
            let start = PolarError { e: 2.0, theta, alpha: theta }.robot_pose(&GOAL);
            let steps = replay_posture(start, false, 1e-13);
            assert!(steps > 1000, "theta(0) = {theta}: {steps} steps");
        }
    }

    #[test]
    fn wrapped_headings_give_the_same_commands() {
        // theta(0) = pi: theta peaks at 3.61 rad, so the bearing and the heading both cross
        // +-pi, and the samples' wrapped headings jump by 2 pi where the run's do not.
        let start = PolarError { e: 2.0, theta: PI, alpha: PI }.robot_pose(&GOAL);
        replay_posture(start, true, 1e-13);
        replay_posture(Pose::new(-1.0, 0.8, 2.5), true, 1e-13);
    }

    #[test]
    fn continuous_input_is_used_bit_for_bit() {
        assert_eq!(continuous(3.0, 2.9), 3.0);
        assert_eq!(continuous(-3.0, 3.0), -3.0 + 2.0 * PI);
        assert_eq!(continuous(10.0, 9.0), 10.0);
        assert!((continuous(-PI + 0.1, PI - 0.1) - (PI + 0.1)).abs() < 1e-15);
    }

    #[test]
    fn tracking_commands_equal_the_simulators_until_capture() {
        // Fig. 6: the unit-curvature arc at 0.1 m/s, start Q1; the reference comes from the samples.
        let speed = 0.1;
        let task = Task::Trajectory { path: Path::arc(GOAL, 1.0), speed };
        let scene = every_step(task.clone());
        let start = PolarError { e: 0.5, theta: -PI / 12.0, alpha: 0.0 }.robot_pose(&GOAL);
        let run = Simulation::new(&scene, start).unwrap().run();
        let guard = Simulation::GUARD_FRACTION * scene.sim().stop_distance;
        let mut ctl = ControlLoop::new(scene.limits(), &task, start).unwrap().with_guard(guard);
        assert_eq!(Some(ctl.gains()), run.legs[0].gains);
        let captured = run.summary.captured_at.unwrap_or(f64::INFINITY);
        let (t, x, y, heading) = (series(&run, "t"), series(&run, "x"), series(&run, "y"), series(&run, "heading"));
        let (rx, ry, rh) = (series(&run, "ref_x"), series(&run, "ref_y"), series(&run, "ref_heading"));
        let motion = RefMotion { v_r: speed, omega_r: speed * 1.0 };
        let mut checked = 0;
        for i in (0..t.len()).take_while(|&i| t[i] < captured) {
            let cmd = ctl.command_to(Pose::new(x[i], y[i], heading[i]), Pose::new(rx[i], ry[i], rh[i]), motion);
            let (v, omega) = (series(&run, "v_cmd")[i], series(&run, "omega_cmd")[i]);
            // Close to the moving reference (e down to 1e-5 m) theta_dot divides the few-ulp
            // differences of the simulator's series by e: a looser bound than for posture.
            assert!(close(cmd.v, v, 1e-9) && close(cmd.omega, omega, 1e-9), "t = {}: {cmd:?} vs {v}, {omega}", t[i]);
            checked += 1;
        }
        assert!(checked > 2000, "{checked}");
    }

    #[test]
    fn command_holds_the_reference_command_to_moved() {
        let task = Task::Trajectory { path: Path::arc(GOAL, 1.0), speed: 0.1 };
        let mut a = ControlLoop::new(&Limits::PAPER, &task, Pose::new(-0.5, 0.1, 0.0)).unwrap();
        let mut b = a;
        let (reference, motion) = (Pose::new(0.01, 0.0, 0.01), RefMotion { v_r: 0.1, omega_r: 0.1 });
        a.command_to(Pose::new(-0.49, 0.1, 0.0), reference, motion);
        b.command_to(Pose::new(-0.49, 0.1, 0.0), reference, motion);
        assert_eq!(a.reference(), (reference, motion));
        assert_eq!(a.command(Pose::new(-0.48, 0.1, 0.0)), b.command_to(Pose::new(-0.48, 0.1, 0.0), reference, motion));
    }

    #[test]
    fn a_bad_pose_stops_the_robot_and_changes_nothing() {
        let mut ctl = ControlLoop::posture(&Limits::PAPER, GOAL, Pose::new(1.0, 0.5, 0.3)).unwrap();
        let before = ctl.command(Pose::new(1.0, 0.5, 0.3));
        let kept = ctl;
        for bad in [Pose::new(f64::NAN, 0.5, 0.3), Pose::new(1.0, f64::INFINITY, 0.3), Pose::new(1.0, 0.5, f64::NAN)] {
            assert_eq!(ctl.command(bad), Command::default());
            assert_eq!(ctl, kept);
        }
        let moved = RefMotion { v_r: f64::NAN, omega_r: 0.0 };
        assert_eq!(ctl.command_to(Pose::new(1.0, 0.5, 0.3), GOAL, moved), Command::default());
        assert_eq!(ctl, kept);
        assert_eq!(ctl.command(Pose::new(1.0, 0.5, 0.3)), before);
    }

    #[test]
    fn near_the_goal_the_command_stays_finite() {
        let mut ctl = ControlLoop::posture(&Limits::PAPER, GOAL, Pose::new(1.0, 0.5, 0.3)).unwrap();
        for e in [1e-3, 1e-6, 1e-9, 1e-12, 0.0] {
            let cmd = ctl.command(Pose::new(e, 0.0, 0.0));
            assert!(cmd.v.is_finite() && cmd.omega.is_finite(), "e = {e}: {cmd:?}");
            assert!(ctl.error().theta.is_finite());
        }
    }

    #[test]
    fn bad_settings_are_named() {
        let start = Pose::new(1.0, 0.0, 0.0);
        let field =
            |limits: Limits, task: Task, start: Pose| ControlLoop::new(&limits, &task, start).unwrap_err().field;
        let posture = || Task::Posture { goal: GOAL };
        assert_eq!(field(Limits { v_max: 0.0, kappa_max: 3.0 }, posture(), start), "limits.v_max");
        assert_eq!(field(Limits { v_max: 0.5, kappa_max: f64::NAN }, posture(), start), "limits.kappa_max");
        assert_eq!(field(Limits::PAPER, posture(), Pose::new(f64::NAN, 0.0, 0.0)), "start.x");
        assert_eq!(field(Limits::PAPER, posture(), Pose::new(1.0, 0.0, f64::INFINITY)), "start.heading");
        assert_eq!(field(Limits::PAPER, posture(), Pose::new(0.0, 0.0, 1.0)), "start");
        let fast = Task::Trajectory { path: Path::arc(GOAL, 1.0), speed: 0.5 };
        assert_eq!(field(Limits::PAPER, fast, start), "controller.k1");
    }

    #[test]
    fn a_closed_loop_with_held_commands_converges() {
        // What a robot does: the command is held for one 10 ms period (zero-order hold),
        // the unicycle drives an arc, the loop sees the new pose.
        let dt = 0.01;
        let mut pose = PolarError { e: 2.0, theta: PI, alpha: PI }.robot_pose(&GOAL);
        let mut ctl = ControlLoop::posture(&Limits::PAPER, GOAL, pose).unwrap();
        let mut steps = 0;
        while ctl.error().e >= 1e-3 || steps == 0 {
            let cmd = ctl.command(pose);
            assert!(cmd.v >= 0.0 && cmd.v <= 0.5 && cmd.kappa().abs() < 3.0, "{cmd:?}");
            let (s0, c0) = libm::sincos(pose.heading);
            let heading = pose.heading + cmd.omega * dt;
            let (s1, c1) = libm::sincos(heading);
            let (dx, dy) = if cmd.omega.abs() > 1e-9 {
                let r = cmd.v / cmd.omega;
                (r * (s1 - s0), r * (c0 - c1))
            } else {
                (cmd.v * dt * c0, cmd.v * dt * s0)
            };
            pose = Pose::new(pose.position.x + dx, pose.position.y + dy, wrap(heading));
            steps += 1;
            assert!(steps < 6000, "not converged in 60 s");
        }
        // The simulator's RK4 of the continuous-time law: 42.76 s at dt = 1 ms.
        assert!((f64::from(steps) * dt - 42.76).abs() < 0.5, "{steps} steps");
    }
}
