//! Which integrator a run uses: fixed-step RK4 or error-controlled steps.

/// How a run is integrated (`sim.integrator` in the scenario document). The default is
/// [`Integrator::Adaptive`] at [`Integrator::DEFAULT_TOLERANCE`]: as accurate as RK4 at
/// dt = 1 ms on the paper's figures (better: 5e-10 m against 5e-9 m on Fig. 5) with 10 to 30
/// times fewer law evaluations on every example (docs/speed.md).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Classical RK4 at the fixed step `dt`, split into substeps that resolve the loop's
    /// fast mode near a moving reference. Every `dt` the law is evaluated, monitored and
    /// (every `record_every` steps) recorded.
    Rk4,
    /// Error-controlled steps: Dormand–Prince 8(5,3) (DOP853), and the linearly implicit
    /// ROS34PW2 where the loop is stiff near a moving reference. `tolerance` (m) bounds each
    /// step's estimated local error: in x, y and the path parameter in metres, in the
    /// heading in radians per metre of tolerance, in the actuator's v and omega in m/s and
    /// rad/s per second. Samples are taken from the dense output on the grid `dt
    /// record_every`; the stop rule and the legs' ends are located on it. In
    /// `[1e-12, 1e-3]`.
    Adaptive {
        /// Local error tolerance per step (m).
        tolerance: f64,
    },
}

impl Default for Integrator {
    fn default() -> Self {
        Integrator::Adaptive { tolerance: Integrator::DEFAULT_TOLERANCE }
    }
}

impl Integrator {
    /// Smallest and largest accepted tolerance of [`Integrator::Adaptive`] (m).
    pub const TOLERANCE_RANGE: (f64, f64) = (1e-12, 1e-3);
    /// The adaptive integrator's default tolerance (m).
    pub const DEFAULT_TOLERANCE: f64 = 1e-10;
    /// The shortest actuator lag (s) the adaptive integrator accepts. A lag is a mode of rate
    /// `1 / tau`; far below the robot's own time scales its error-controlled steps shrink
    /// with it (work grows as `1 / tau`), and at `1 / tau` beyond a float's range the model
    /// has no meaning. A lag that short is an ideal actuator at the scale of these robots.
    pub const MIN_LAG: f64 = 1e-3;

    /// The document's name: `"rk4"` or `"adaptive"`.
    pub fn name(&self) -> &'static str {
        match self {
            Integrator::Rk4 => "rk4",
            Integrator::Adaptive { .. } => "adaptive",
        }
    }
}
