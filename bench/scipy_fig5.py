"""Fig. 5 with SciPy's solve_ivp against pathmanifold's integrators, at matched accuracy.

Integrates the paper's error dynamics (1) under the law (7)-(8) for the eight Fig. 5 starts
(e(0) = 2 m, theta(0) = alpha(0) = n pi/4, v_max = 0.5 m/s, kappa_max = 3 1/m, the paper's
gains) until e = 1 mm:

1. a reference with DOP853 at rtol 1e-13, atol 1e-15 (dense output);
2. SciPy's DOP853 over a sweep of tolerances: the time taken (best of REPEAT) and the worst
   position deviation from the reference on a 0.1 s grid;
3. pathmanifold's adaptive integrator over a sweep of tolerances: the time taken (from
   `pathmanifold bench --tolerances`, the eight runs with nothing recorded) and the worst
   deviation of its samples (`pathmanifold simulate --csv`, every 0.1 s); its RK4 at
   dt = 10 ms and 1 ms too;
4. for each of pathmanifold's points, SciPy's time at the same accuracy (interpolated in
   log-log along SciPy's sweep) and the ratio.

Usage: python3 bench/scipy_fig5.py [path/to/pathmanifold]   (needs numpy and SciPy, which
`./dev bench` installs, and runs this too; build the CLI first: cargo build --release -p
pathmanifold-cli)
"""

import csv
import io
import json
import math
import subprocess
import sys
import time

try:
    import numpy as np
    from scipy.integrate import solve_ivp
except ImportError as missing:
    sys.exit(f"bench/scipy_fig5.py needs numpy and SciPy ({missing}): `./dev bench` installs them "
             "(Debian's python3-scipy), or `apt-get install python3-scipy`, or `pip install numpy scipy`")

V_MAX, KAPPA_MAX = 0.5, 3.0
R = 1.0 / KAPPA_MAX
STARTS = [n * math.pi / 4 for n in range(-3, 5)]
GRID = 0.1  # s, where deviations are measured
CLI = sys.argv[1] if len(sys.argv) > 1 else "target/release/pathmanifold"


def rhs_for(k1, k2):
    def rhs(_t, s):
        e, th, al = s
        z1 = e - 2.0 * R * abs(math.sin(th))
        v = k1 * math.tanh(z1)
        th_dot = v * math.sin(al) / e
        w = k2 * math.tanh(th + al) + 2.0 * th_dot
        return [-v * math.cos(al), th_dot, th_dot - w]

    return rhs


def stop(_t, s):
    return s[0] - 1e-3


stop.terminal = True


def gains(th0):
    z1 = 2.0 - 2.0 * R * abs(math.sin(th0))
    return V_MAX, V_MAX * KAPPA_MAX * math.tanh(1.0 / z1)


def solve(th0, rtol, atol, dense=False):
    return solve_ivp(rhs_for(*gains(th0)), (0.0, 120.0), [2.0, th0, th0], method="DOP853", rtol=rtol, atol=atol,
                     events=stop, dense_output=dense)


def position(sol, t):
    e, th, _ = sol.sol(t)
    return np.array([-e * np.cos(th), -e * np.sin(th)])


def worst_deviation(ref, positions):
    """`positions`: one dict per start, time -> (x, y); compared where both exist."""
    worst = 0.0
    for sol, pos in zip(ref, positions):
        t_end = sol.t_events[0][0]
        for t, p in pos.items():
            if t <= t_end:
                worst = max(worst, float(np.hypot(*(position(sol, t) - np.array(p)))))
    return worst


# Best of this many: the machine's speed drifts within a run, and SciPy's times of one
# tolerance varied by 2x over three repetitions on the project's shared 2-core machine.
REPEAT = 9


def scipy_sweep(ref):
    rows = []
    for rtol in [1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12]:
        atol = rtol * 1e-3
        best = math.inf
        for _ in range(REPEAT):
            t0 = time.perf_counter()
            for th0 in STARTS:
                solve(th0, rtol, atol)
            best = min(best, time.perf_counter() - t0)
        positions = []
        evals = 0
        for th0, r in zip(STARTS, ref):
            sol = solve(th0, rtol, atol, dense=True)
            evals += sol.nfev
            t_end = sol.t_events[0][0]
            grid = np.arange(0.0, t_end, GRID)
            positions.append({round(t, 6): tuple(position(sol, t)) for t in grid})
        rows.append({"rtol": rtol, "ms": best * 1e3, "dev": worst_deviation(ref, positions), "evals": evals})
    return rows


def ours(sim):
    doc = json.load(open("examples/fig5.json"))
    doc["sim"] = {**doc.get("sim", {}), **sim, "zones": False}
    doc["task"] = {**doc.get("task", {}), "intermediate_goals": False}
    doc.pop("$schema", None)
    out = subprocess.run([CLI, "simulate", "-", "--csv"], input=json.dumps(doc), capture_output=True, text=True,
                         check=True).stdout
    positions = [dict() for _ in STARTS]
    for row in csv.DictReader(io.StringIO(out)):
        positions[int(row["run"])][round(float(row["t"]), 6)] = (float(row["x"]), float(row["y"]))
    return positions


def interpolate_time(sweep, dev):
    """SciPy's time (ms) at accuracy `dev`, log-log along its sweep (None outside it)."""
    pts = sorted((r["dev"], r["ms"]) for r in sweep if r["dev"] > 0)
    for (d0, t0), (d1, t1) in zip(pts, pts[1:]):
        if d0 <= dev <= d1:
            f = (math.log(dev) - math.log(d0)) / (math.log(d1) - math.log(d0))
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0)))
    return None


def main():
    ref = [solve(th0, 1e-13, 1e-15, dense=True) for th0 in STARTS]
    finals = [sol.t_events[0][0] for sol in ref]
    np.testing.assert_allclose(finals, [46.65, 44.31, 29.60, 16.39, 29.60, 44.31, 46.65, 42.76], atol=0.02)
    sweep = scipy_sweep(ref)
    print("SciPy solve_ivp DOP853, Fig. 5, 8 starts to e = 1 mm (atol = rtol / 1000)")
    print(f"  {'rtol':>8} {'time [ms]':>10} {'evaluations':>12} {'worst deviation [m]':>20}")
    for r in sweep:
        print(f"  {r['rtol']:>8.0e} {r['ms']:>10.2f} {r['evals']:>12} {r['dev']:>20.2e}")

    tolerances = [1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11]
    timing = subprocess.run([CLI, "bench", "--tolerances", ",".join(f"{t:e}" for t in tolerances)],
                            capture_output=True, text=True, check=True).stdout
    timed = {json.loads(line)["tolerance"]: json.loads(line) for line in timing.splitlines()}
    print("\npathmanifold adaptive (DOP853), the same runs, nothing recorded (time), samples every 0.1 s (deviation)")
    print(f"  {'tolerance':>9} {'time [ms]':>10} {'evaluations':>12} {'worst deviation [m]':>20}"
          f" {'SciPy at that accuracy [ms]':>28} {'ratio':>7}")
    for tol in tolerances:
        dev = worst_deviation(ref, ours({"integrator": "adaptive", "tolerance": tol, "dt": 0.01, "record_every": 10}))
        t = timed[tol]
        scipy_ms = interpolate_time(sweep, dev)
        ratio = f"{scipy_ms / t['ms']:7.0f}" if scipy_ms else "      -"
        scipy_text = f"{scipy_ms:28.2f}" if scipy_ms else f"{'outside the sweep':>28}"
        print(f"  {tol:>9.0e} {t['ms']:>10.3f} {t['evaluations']:>12} {dev:>20.2e} {scipy_text} {ratio}")
    for dt, every in [(0.01, 10), (0.001, 100)]:
        dev = worst_deviation(ref, ours({"integrator": "rk4", "dt": dt, "record_every": every}))
        print(f"  RK4 dt = {dt * 1e3:g} ms: worst deviation {dev:.2e} m")


if __name__ == "__main__":
    main()
