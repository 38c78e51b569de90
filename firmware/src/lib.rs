//! What the two firmware binaries share: the run they make (the paper's Fig. 5 worst
//! case in a 100 Hz loop), the heap allocator that measures its peak, the stack's
//! high-water mark, and the exit through semihosting.
//!
//! * `fig5` (`src/bin/fig5.rs`): the core's own simulator steps the robot, the
//!   [`ControlLoop`](pathmanifold::ControlLoop) computes the command at every period from
//!   the pose, and the run's fingerprint is printed to be compared with the native and
//!   wasm builds' (`tests/fingerprints.json`, entry `firmware`).
//! * `law` (`src/bin/law.rs`): the control loop alone against a robot model written here,
//!   with a global allocator that refuses every allocation.
#![no_std]

use core::alloc::{GlobalAlloc, Layout};
use core::f64::consts::PI;
use core::sync::atomic::{AtomicUsize, Ordering};
use cortex_m_semihosting::debug;
use pathmanifold::{Error, Integrator, Limits, PolarError, Pose, Scene, SimConfig, Task};

/// The control period (s): a 100 Hz loop.
pub const DT: f64 = 0.01;
/// Longest run (s); the Fig. 5 `theta(0) = pi` start converges in about 43 s.
pub const DURATION: f64 = 60.0;
/// A posture run has converged (and stops) below this distance (m).
pub const STOP_DISTANCE: f64 = 0.001;
/// Every 50th step is recorded (every 0.5 s), plus the first and the last state.
///
/// Sized for the smallest board's RAM: a sample is 19 `f64` (152 bytes), and the simulator
/// reserves room for the whole run up front, `DURATION / DT / RECORD_EVERY + 2 = 122`
/// samples (18.5 KiB), then moves the 87 it recorded into a buffer of their own (13.2 KiB)
/// while the first still exists: about 32 KiB at the peak. Every 10th step (the scenario
/// default) would need 91 KiB for the reservation alone.
pub const RECORD_EVERY: u32 = 50;
/// Most samples a run with these settings records (`SimConfig::max_samples`).
pub const MAX_SAMPLES: usize = 122;
/// The heap (bytes): the measured peak of the `fig5` run is printed by it and stated in
/// the README; this leaves about a quarter of it spare.
pub const HEAP_SIZE: usize = 40 * 1024;
/// The goal: the origin, facing +x.
pub const GOAL: Pose = Pose::new(0.0, 0.0, 0.0);
/// The name of the board the binary was linked for (`build.rs`).
pub const BOARD: &str = env!("PATHMANIFOLD_BOARD");

/// The start: the paper's Fig. 5 worst case, `e = 2` m, `theta = alpha = pi`, resolved
/// as the scenario document resolves a polar start ([`PolarError::robot_pose`]): about
/// `(2, 0)` facing +x, away from the goal.
pub fn start() -> Pose {
    PolarError { e: 2.0, theta: PI, alpha: PI }.robot_pose(&GOAL)
}

/// The settings of the run (the `firmware` scenario of `tests/src/lib.rs`): fixed RK4
/// steps of [`DT`], as the 100 Hz loop takes them.
#[allow(clippy::needless_update)] // SimConfig may grow settings; their defaults are the scenario's
pub fn sim_config() -> SimConfig {
    SimConfig {
        dt: DT,
        duration: DURATION,
        stop_distance: STOP_DISTANCE,
        record_every: RECORD_EVERY,
        integrator: Integrator::Rk4,
        ..SimConfig::default()
    }
}

/// The scene: posture regulation to [`GOAL`] with the paper's limits (`v_max = 0.5` m/s,
/// `kappa_max = 3` 1/m), its gain rule, an ideal actuator and [`sim_config`]. Zones and
/// intermediate goals are the runner's and are not used: the run is the direct one.
pub fn scene() -> Result<Scene, Error> {
    Scene::builder(Task::Posture { goal: GOAL }).limits(Limits::PAPER).sim(sim_config()).build()
}

/// A linked-list first-fit heap ([`embedded_alloc::LlffHeap`]) that remembers the most
/// bytes it ever had in use.
pub struct MeteredHeap {
    heap: embedded_alloc::LlffHeap,
    peak: AtomicUsize,
}

impl MeteredHeap {
    /// An empty heap; call [`MeteredHeap::init`] before the first allocation.
    pub const fn empty() -> Self {
        MeteredHeap { heap: embedded_alloc::LlffHeap::empty(), peak: AtomicUsize::new(0) }
    }

    /// Gives the heap its memory, once, before anything allocates.
    ///
    /// # Safety
    ///
    /// `start..start + size` must be memory that nothing else uses, for the whole program.
    pub unsafe fn init(&self, start: usize, size: usize) {
        // SAFETY: as the caller promises.
        unsafe { self.heap.init(start, size) }
    }

    /// Bytes in use now.
    pub fn used(&self) -> usize {
        self.heap.used()
    }

    /// The most bytes ever in use at once.
    pub fn peak(&self) -> usize {
        self.peak.load(Ordering::Relaxed)
    }
}

// SAFETY: forwards to the LLFF heap, which is a sound allocator; the counter only reads.
unsafe impl GlobalAlloc for MeteredHeap {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's layout contract is passed on unchanged.
        let ptr = unsafe { self.heap.alloc(layout) };
        if !ptr.is_null() {
            self.peak.fetch_max(self.heap.used(), Ordering::Relaxed);
        }
        ptr
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `alloc` above with this layout.
        unsafe { self.heap.dealloc(ptr, layout) }
    }
}

/// A global allocator that refuses every allocation (it returns null, so an allocation
/// ends the program with the panic "memory allocation failed"): the `law` binary's proof
/// that the control loop never allocates.
pub struct NoHeap;

// SAFETY: returning null is always a valid answer of `alloc`; nothing is ever handed out.
unsafe impl GlobalAlloc for NoHeap {
    unsafe fn alloc(&self, _layout: Layout) -> *mut u8 {
        core::ptr::null_mut()
    }

    unsafe fn dealloc(&self, _ptr: *mut u8, _layout: Layout) {}
}

/// Most bytes of stack used so far: the part of the region between `_stack_end` and
/// `_stack_start` (cortex-m-rt's symbols) whose paint (`STACK_PAINT_VALUE`, feature
/// `paint-stack`) has been overwritten.
pub fn stack_used() -> usize {
    extern "C" {
        static _stack_end: u32;
        static _stack_start: u32;
    }
    let bottom = (&raw const _stack_end) as usize;
    let top = (&raw const _stack_start) as usize;
    let mut addr = bottom;
    // SAFETY: every word between the two symbols is RAM of this program, painted at reset;
    // volatile reads, since the compiler knows nothing of what the stack wrote there.
    while addr < top && unsafe { core::ptr::read_volatile(addr as *const u32) } == cortex_m_rt::STACK_PAINT_VALUE {
        addr += 4;
    }
    top - addr
}

/// Bytes between the end of the statics and the top of RAM (the room the stack has).
pub fn stack_room() -> usize {
    extern "C" {
        static _stack_end: u32;
        static _stack_start: u32;
    }
    (&raw const _stack_start) as usize - (&raw const _stack_end) as usize
}

/// Ends the program: QEMU exits with status 0 for `true`, 1 for `false` (semihosting).
pub fn exit(success: bool) -> ! {
    debug::exit(if success { debug::EXIT_SUCCESS } else { debug::EXIT_FAILURE });
    // Not reached under QEMU; on a board without a debugger, stop here.
    loop {
        cortex_m::asm::bkpt();
    }
}
