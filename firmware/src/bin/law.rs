//! The law alone, as a robot runs it: the [`ControlLoop`] and nothing of the simulator.
//!
//! The robot here is a model written in this file: each period the command is held for
//! 10 ms (a zero-order hold, what a motor controller does with a setpoint) and the
//! unicycle drives the exact arc it gives; its heading is reported wrapped into
//! `(-pi, pi]`, as odometry reports it. The global allocator refuses every allocation:
//! this binary runs to the end only because building the loop and computing the commands
//! never allocate. It prints the convergence time and the peaks, then exits QEMU with
//! status 0 (1 on failure).
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use panic_semihosting as _;
use pathmanifold::{wrap, Command, ControlLoop, Limits, Pose};
use pathmanifold_firmware::{self as fw, NoHeap};

#[global_allocator]
static HEAP: NoHeap = NoHeap;

/// The robot: `pose` after `dt` seconds of `command`, on the exact arc; heading wrapped.
fn drive(pose: Pose, command: Command, dt: f64) -> Pose {
    let heading = pose.heading + command.omega * dt;
    let next = Pose { heading, ..pose };
    let (d0, d1) = (pose.direction(), next.direction());
    let step = if command.omega.abs() > 1e-9 {
        let r = command.v / command.omega;
        pathmanifold::glam::DVec2::new(r * (d1.y - d0.y), r * (d0.x - d1.x))
    } else {
        command.v * dt * d0
    };
    Pose { position: pose.position + step, heading: wrap(heading) }
}

#[entry]
fn main() -> ! {
    hprintln!("pathmanifold law-only firmware on {}: Fig. 5, theta(0) = pi, 100 Hz, no heap", fw::BOARD);
    let mut pose = fw::start();
    let Ok(mut ctl) = ControlLoop::posture(&Limits::PAPER, fw::GOAL, pose) else {
        // (Not reached: the error would need a heap for its message.)
        fw::exit(false)
    };
    let periods = (fw::DURATION / fw::DT) as u32;
    let (mut peak_v, mut peak_kappa, mut min_v, mut peak_theta) = (0.0f64, 0.0f64, f64::INFINITY, 0.0f64);
    let mut converged = None;
    for k in 0..periods {
        let command = ctl.command(pose);
        if ctl.error().e < fw::STOP_DISTANCE {
            converged = Some(k);
            break;
        }
        peak_v = peak_v.max(command.v.abs());
        min_v = min_v.min(command.v);
        peak_kappa = peak_kappa.max(command.kappa().abs());
        peak_theta = peak_theta.max(ctl.error().theta);
        pose = drive(pose, command, fw::DT);
    }
    let Some(k) = converged else {
        hprintln!("FAILED: e = {:e} m after {} s", ctl.error().e, fw::DURATION);
        fw::exit(false)
    };
    hprintln!("converged: {:.2} s ({k} periods of 10 ms), final e = {:.3e} m", f64::from(k) * fw::DT, ctl.error().e);
    hprintln!("peak |v|: {peak_v:.4} m/s, min v: {min_v:.4} m/s, peak |kappa|: {peak_kappa:.4} 1/m");
    // Wrapped angles would stop at pi; the paper's path turns theta past it (Fig. 5(c)).
    hprintln!("theta: from pi up to {peak_theta:.4} rad (kept continuous), {:.4} rad at the end", ctl.error().theta);
    hprintln!(
        "memory: no heap (every allocation fails), stack peak {} of {} bytes",
        fw::stack_used(),
        fw::stack_room()
    );
    let ok = peak_v <= 0.5 && min_v >= 0.0 && peak_kappa <= 3.0;
    if !ok {
        hprintln!("FAILED: a command is over a limit, or reverses");
        fw::exit(false)
    }
    hprintln!("ok");
    fw::exit(true)
}
