//! The paper's Fig. 5 worst case (`e = 2` m, `theta = alpha = pi`) in a robot's 100 Hz
//! control loop on a Cortex-M, with the core's own simulator in place of the robot.
//!
//! Every period the [`ControlLoop`] gets the robot's pose and returns `(v, omega)`; the
//! [`Simulation`] (RK4, dt = 10 ms) moves the robot one period on. At the end the firmware
//! prints the run's trajectory fingerprint (to be equal to the `firmware` entry of
//! `tests/fingerprints.json`, which the native and the wasm builds compute), its convergence
//! time and peaks, how far the control loop's commands are from the simulator's own, and
//! what memory it used; then it exits QEMU with status 0 (1 on any failure).
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use panic_semihosting as _;
use pathmanifold::{Command, ControlLoop, Simulation};
use pathmanifold_firmware::{self as fw, MeteredHeap};

#[global_allocator]
static HEAP: MeteredHeap = MeteredHeap::empty();

#[entry]
fn main() -> ! {
    {
        static mut HEAP_MEMORY: [core::mem::MaybeUninit<u8>; fw::HEAP_SIZE] =
            [core::mem::MaybeUninit::uninit(); fw::HEAP_SIZE];
        // SAFETY: the buffer is used by nothing else, and this runs once, before any allocation.
        unsafe { HEAP.init(&raw mut HEAP_MEMORY as usize, fw::HEAP_SIZE) }
    }
    hprintln!("pathmanifold firmware on {}: Fig. 5, e = 2 m, theta = alpha = pi, 100 Hz (dt = 10 ms)", fw::BOARD);
    let scene = match fw::scene() {
        Ok(scene) => scene,
        Err(e) => fail(format_args!("scene: {e}")),
    };
    let start = fw::start();
    let mut sim = match Simulation::new(&scene, start) {
        Ok(sim) => sim,
        Err(e) => fail(format_args!("start: {e}")),
    };
    let mut ctl = match ControlLoop::posture(scene.limits(), fw::GOAL, start) {
        Ok(ctl) => ctl,
        Err(e) => fail(format_args!("control loop: {e}")),
    };

    // The control loop's commands at the steps the simulator records, to compare after the run.
    let mut recorded = [Command::default(); fw::MAX_SAMPLES];
    let (mut n, mut step) = (0usize, 0u32);
    let (mut peak_v, mut peak_kappa) = (0.0f64, 0.0f64);
    loop {
        // One period: the pose in, the command out ...
        let command = ctl.command(sim.pose());
        peak_v = peak_v.max(command.v.abs());
        peak_kappa = peak_kappa.max(command.kappa().abs());
        let more = sim.step(); // ... and the robot moves on (or the run ends here).
        if step % fw::RECORD_EVERY == 0 || !more {
            if n == recorded.len() {
                fail(format_args!("more than {} recorded steps", fw::MAX_SAMPLES));
            }
            recorded[n] = command;
            n += 1;
        }
        if !more {
            break;
        }
        step += 1;
    }
    // The last state was recorded twice above if it fell on a recorded step: count it once.
    if step % fw::RECORD_EVERY == 0 {
        n -= 1;
    }

    let run = sim.into_run();
    let s = &run.summary;
    let series = |name| run.samples.get(name).unwrap_or(&[]);
    let (v_cmd, omega_cmd) = (series("v_cmd"), series("omega_cmd"));
    if v_cmd.len() != n {
        fail(format_args!("the simulator recorded {} samples, the loop {n}", v_cmd.len()));
    }
    let (mut dv, mut domega) = (0.0f64, 0.0f64);
    for (c, (&v, &omega)) in recorded[..n].iter().zip(v_cmd.iter().zip(omega_cmd)) {
        dv = dv.max((c.v - v).abs());
        domega = domega.max((c.omega - omega).abs());
    }
    let Some(time) = s.time.filter(|_| s.converged) else {
        fail(format_args!("did not converge: e = {:e} m after {} s", s.final_e, s.duration));
    };
    hprintln!("fingerprint: {:016x}", run.samples.fingerprint());
    hprintln!("converged: {time:.2} s (e < {} m), {} steps, final e = {:.3e} m", fw::STOP_DISTANCE, s.steps, s.final_e);
    hprintln!("peak |v|: {:.4} m/s (v_max 0.5), peak |kappa|: {:.4} 1/m (kappa_max 3)", s.max_v, s.max_abs_kappa);
    hprintln!("gains: k1 = {:.4} m/s, k2 = {:.4} rad/s, circle {:?}", ctl.gains().k1, ctl.gains().k2, s.circle);
    hprintln!("control loop: peak |v| {peak_v:.4} m/s, peak |kappa| {peak_kappa:.4} 1/m; at the {n} recorded steps");
    hprintln!(
        "  its commands differ from the simulator's by at most |dv| = {dv:.1e} m/s, |domega| = {domega:.1e} rad/s"
    );
    hprintln!(
        "memory: heap peak {} of {} bytes ({} in use at the end), stack peak {} of {} bytes, {} samples recorded",
        HEAP.peak(),
        fw::HEAP_SIZE,
        HEAP.used(),
        fw::stack_used(),
        fw::stack_room(),
        run.samples.len()
    );
    let within = s.max_v <= 0.5 && s.max_abs_kappa <= 3.0 && dv < 1e-12 && domega < 1e-12;
    if !within {
        fail(format_args!("over a limit, or the control loop disagrees with the simulator"));
    }
    hprintln!("ok");
    fw::exit(true)
}

fn fail(why: core::fmt::Arguments) -> ! {
    hprintln!("FAILED: {why}");
    fw::exit(false)
}
