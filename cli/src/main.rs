//! `pathmanifold`: runs scenario documents from the command line (JSON in; JSON or CSV out).

use pathmanifold::{zone, Limits, Pose, ResultDoc, Scenario, ZoneCheck};
use std::fmt::Write as _;
use std::io::{Read, Write};
use std::process::ExitCode;

const HELP: &str = "\
pathmanifold - Kim & Minor's path-manifold controller for curvature-limited unicycle robots

USAGE:
    pathmanifold simulate <FILE|-> [--csv | --summary] [--pretty]
    pathmanifold zones [--v-max M/S] [--kappa-max 1/M] [--extent M] [--cells N] [--heading RAD]
    pathmanifold sweep <FILE|-> [--x MIN,MAX] [--y MIN,MAX] [--cells NX[,NY]] [--headings H1,H2,...]
    pathmanifold bench [--quick]
    pathmanifold help

COMMANDS:
    simulate   Run every start of a scenario document (JSON; '-' reads stdin) and print
               the result document as JSON. --csv prints one row per recorded sample
               (columns: run, then the sample series); --summary prints a table of each
               run's summary; --pretty indents the JSON.
    zones      Print the allowable-initial-condition zones (1, 2, 3; paper Sec. V-B) of
               start positions around a goal at the origin facing +x, as CSV x,y,zone over
               an N x N grid covering [-extent, extent]^2 (defaults: limits 0.5 m/s and
               3 1/m, extent 1.5 m, 31 cells).
    sweep      Basin map: run the scenario's task and controller(s) from every cell of a
               grid of start positions (default [-2, 2] m square, 21 x 21 cells) and each
               heading (rad, default 0), without intermediate goals, and print CSV
               controller,x,y,heading,converged,within_limits,time,max_v,max_abs_kappa,
               path_length. within_limits: peak |v| <= v_max and peak |kappa| <=
               1.1 kappa_max (the zone check's tolerance). The scenario's starts are ignored.
    bench      Time the benchmark scenarios (Fig. 5 at dt = 1 ms and 10 ms to convergence,
               a 64 x 64 basin map) and the transcendental floor of one RK4 step, and print
               steps per second; --quick runs each once.

EXIT STATUS:
    0 success; 2 bad input or usage, with a one-line message on stderr naming the field.
    A bad start does not stop the others: simulate prints their runs (the bad one's
    entry is an error object with its field and message) and then exits 2.
";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut out = std::io::stdout().lock();
    match run(&args, &mut out) {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            let _ = out.flush();
            eprintln!("pathmanifold: {msg}");
            ExitCode::from(2)
        }
    }
}

fn run(args: &[String], out: &mut impl Write) -> Result<(), String> {
    let io = |e: std::io::Error| format!("output: {e}");
    match args.first().map(String::as_str) {
        None | Some("help" | "--help" | "-h") => out.write_all(HELP.as_bytes()).map_err(io),
        Some("simulate") => simulate(&args[1..], out),
        Some("zones") => zones(&args[1..], out),
        Some("sweep") => sweep(&args[1..], out),
        Some("bench") => bench(&args[1..], out),
        Some(other) => Err(format!("unknown command '{other}' (try 'pathmanifold help')")),
    }
}

fn simulate(args: &[String], out: &mut impl Write) -> Result<(), String> {
    let (mut file, mut csv, mut summary, mut pretty) = (None, false, false, false);
    for a in args {
        match a.as_str() {
            "--csv" => csv = true,
            "--summary" => summary = true,
            "--pretty" => pretty = true,
            "--help" | "-h" => return out.write_all(HELP.as_bytes()).map_err(|e| e.to_string()),
            f if !f.starts_with("--") || f == "-" => {
                if file.replace(f).is_some() {
                    return Err(String::from("simulate: give one scenario file"));
                }
            }
            f => return Err(format!("simulate: unknown flag '{f}'")),
        }
    }
    let file = file.ok_or("simulate: missing scenario file (or '-' for stdin)")?;
    if csv && summary {
        return Err(String::from("simulate: --csv and --summary exclude each other"));
    }
    let text = read_input(file)?;
    let scenario = parse(&text)?;
    let groups = pathmanifold::simulate_groups(&scenario).map_err(|e| e.to_string())?;
    let body = if csv {
        pathmanifold::csv(&groups)
    } else if summary {
        groups
            .iter()
            .map(|g| {
                if groups.len() > 1 {
                    format!("controller {}\n{}", g.label, summary_table(g))
                } else {
                    summary_table(g)
                }
            })
            .collect::<Vec<_>>()
            .join("\n")
    } else {
        let doc = ResultDoc::of_groups(&groups);
        let mut s = if pretty { serde_json::to_string_pretty(&doc) } else { serde_json::to_string(&doc) }
            .map_err(|e| format!("output: {e}"))?;
        s.push('\n');
        s
    };
    write_out(out, &body)?;
    // Bad starts did not stop the good ones: their runs are out; now name what was wrong.
    let errors: Vec<String> = groups.first().map(|g| g.errors().map(|e| e.to_string()).collect()).unwrap_or_default();
    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors.join("; "))
    }
}

/// Writes `body`; a closed pipe (`pathmanifold ... | head`) is not an error.
fn write_out(out: &mut impl Write, body: &str) -> Result<(), String> {
    match out.write_all(body.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(format!("output: {e}")),
        _ => Ok(()),
    }
}

fn read_input(file: &str) -> Result<String, String> {
    const LIMIT: u64 = 16 << 20;
    let mut text = String::new();
    let res = if file == "-" {
        std::io::stdin().take(LIMIT + 1).read_to_string(&mut text)
    } else {
        std::fs::File::open(file).and_then(|f| f.take(LIMIT + 1).read_to_string(&mut text))
    };
    res.map_err(|e| format!("{file}: {e}"))?;
    if text.len() as u64 > LIMIT {
        return Err(format!("{file}: larger than {} MiB", LIMIT >> 20));
    }
    Ok(text)
}

/// Parses a scenario, naming the JSON path of the first bad field.
fn parse(text: &str) -> Result<Scenario, String> {
    let mut de = serde_json::Deserializer::from_str(text);
    let scenario = Scenario::deserialize_named(&mut de).map_err(|e| e.to_string())?;
    de.end().map_err(|e| format!("trailing input: {e}"))?;
    Ok(scenario)
}

fn summary_table(group: &pathmanifold::Group) -> String {
    let mut s = String::from(
        "run  converged  time[s]  final_e[m]  max_v[m/s]  max|kappa|[1/m]  path[m]  rate[1/s]  circle  zone  legs\n",
    );
    for (i, entry) in group.runs.iter().enumerate() {
        let run = match entry {
            Ok(run) => run,
            Err(e) => {
                let _ = writeln!(s, "{i:>3}  error: {e}");
                continue;
            }
        };
        let m = &run.summary;
        let opt = |v: Option<f64>, p: usize| v.map_or_else(|| String::from("-"), |v| format!("{v:.p$}"));
        let _ = writeln!(
            s,
            "{i:>3}  {:>9}  {:>7}  {:>10.2e}  {:>10.3}  {:>15.3}  {:>7.3}  {:>9}  {:>6}  {:>4}  {:>4}",
            m.converged,
            opt(m.time, 2),
            m.final_e,
            m.max_v,
            m.max_abs_kappa,
            m.path_length,
            opt(m.rate, 3),
            format!("{:?}", m.circle),
            m.zone.map_or_else(|| String::from("-"), |z| (z as u8).to_string()),
            run.legs.len()
        );
    }
    s
}

fn bench(args: &[String], out: &mut impl Write) -> Result<(), String> {
    use pathmanifold::bench as b;
    use std::time::Instant;
    let quick = match args {
        [] => false,
        [q] if q == "--quick" => true,
        _ => return Err(String::from("bench: the only flag is --quick")),
    };
    let repeat = if quick { 1 } else { 5 };
    // Best of `repeat` runs: (seconds, steps).
    let time = |f: &dyn Fn() -> u64| -> (f64, u64) {
        (0..repeat)
            .map(|_| {
                let t0 = Instant::now();
                let steps = f();
                (t0.elapsed().as_secs_f64(), steps)
            })
            .fold((f64::INFINITY, 0), |best, x| if x.0 < best.0 { x } else { best })
    };
    let mut s = String::from("benchmark                      time [ms]   steps        steps/s\n");
    let mut row = |name: &str, (secs, steps): (f64, u64)| {
        let _ = writeln!(s, "{name:<28} {:>10.2} {steps:>10} {:>14.0}", secs * 1e3, steps as f64 / secs);
    };
    for (name, doc) in [
        ("fig5 dt=1ms", b::fig5(0.001, 10)),
        ("fig5 dt=10ms (page)", b::fig5(0.01, 2)),
        ("fig5 dt=10ms unrecorded", b::fig5(0.01, u32::MAX)),
    ] {
        row(name, time(&|| b::run_scenario(&doc)));
    }
    row("basin map 64x64 dt=10ms", time(&|| b::run_sweep() as u64));
    let n = 200_000;
    let floor = |f: fn(u64) -> f64| {
        time(&|| {
            std::hint::black_box(f(n));
            n
        })
    };
    row("floor A: 24 libm calls/step", floor(b::transcendental_floor));
    row("floor B: the step's own", floor(b::elementary_floor));
    s.push_str("(basin map: steps = cells; floors: steps = RK4 steps' worth of elementary functions,\n");
    s.push_str(" A: the 24 values one step needs, each through libm; B: as this simulator computes them)\n");
    write_out(out, &s)
}

fn pair(flag: &str, value: &str) -> Result<Vec<f64>, String> {
    value
        .split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("{flag}: '{v}' is not a finite number"))
        })
        .collect()
}

fn sweep(args: &[String], out: &mut impl Write) -> Result<(), String> {
    let (mut file, mut xs, mut ys, mut cells, mut headings) =
        (None, vec![-2.0, 2.0], vec![-2.0, 2.0], vec![21.0, 21.0], vec![0.0]);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let slot = match a.as_str() {
            "--x" => &mut xs,
            "--y" => &mut ys,
            "--cells" => &mut cells,
            "--headings" => &mut headings,
            f if !f.starts_with("--") || f == "-" => {
                if file.replace(f).is_some() {
                    return Err(String::from("sweep: give one scenario file"));
                }
                continue;
            }
            f => return Err(format!("sweep: unknown flag '{f}'")),
        };
        let value = it.next().ok_or_else(|| format!("sweep: {a} needs a value"))?;
        *slot = pair(a, value)?;
    }
    let file = file.ok_or("sweep: missing scenario file (or '-' for stdin)")?;
    for (v, flag) in [(&xs, "--x"), (&ys, "--y")] {
        if v.len() != 2 || v[1] < v[0] {
            return Err(format!("{flag}: give MIN,MAX with MIN <= MAX"));
        }
    }
    if cells.len() == 1 {
        cells.push(cells[0]);
    }
    if cells.len() != 2 || cells.iter().any(|c| !(1.0..=256.0).contains(c) || c.fract() != 0.0) {
        return Err(String::from("--cells: give NX or NX,NY, whole numbers in [1, 256]"));
    }
    let scenario = parse(&read_input(file)?)?;
    let compiled = scenario.compile_scene().map_err(|e| e.to_string())?;
    let (nx, ny) = (cells[0] as usize, cells[1] as usize);
    let step = |lo: f64, hi: f64, n: usize| if n > 1 { (hi - lo) / (n - 1) as f64 } else { 0.0 };
    let grid = zone::Grid {
        min: pathmanifold::DVec2::new(xs[0], ys[0]),
        step: pathmanifold::DVec2::new(step(xs[0], xs[1], nx), step(ys[0], ys[1], ny)),
        nx,
        ny,
    };
    let mut s = String::from("controller,x,y,heading,converged,within_limits,time,max_v,max_abs_kappa,path_length\n");
    for (label, controller) in &compiled.controllers {
        let scene = pathmanifold::Scene { controller: *controller, ..compiled.scene.clone() };
        let cells = pathmanifold::sweep::sweep(&scene, &grid, &headings).map_err(|e| e.to_string())?;
        for c in cells.iter().flatten() {
            let time = c.time.map_or_else(String::new, |t| t.to_string());
            let _ = writeln!(
                s,
                "{label},{},{},{},{},{},{time},{},{},{}",
                c.x, c.y, c.heading, c.converged, c.within_limits, c.max_v, c.max_abs_kappa, c.path_length
            );
        }
    }
    write_out(out, &s)
}

fn zones(args: &[String], out: &mut impl Write) -> Result<(), String> {
    let (mut v_max, mut kappa_max, mut extent, mut cells, mut heading) = (0.5, 3.0, 1.5, 31.0, 0.0);
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let slot = match flag.as_str() {
            "--v-max" => &mut v_max,
            "--kappa-max" => &mut kappa_max,
            "--extent" => &mut extent,
            "--cells" => &mut cells,
            "--heading" => &mut heading,
            f => return Err(format!("zones: unknown flag '{f}'")),
        };
        let value = it.next().ok_or_else(|| format!("zones: {flag} needs a value"))?;
        *slot = value
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("{flag}: '{value}' is not a finite number"))?;
    }
    for (v, name) in [(v_max, "--v-max"), (kappa_max, "--kappa-max"), (extent, "--extent")] {
        if v <= 0.0 {
            return Err(format!("{name}: must be > 0"));
        }
    }
    if !(1.0..=201.0).contains(&cells) || cells.fract() != 0.0 {
        return Err(String::from("--cells: must be a whole number in [1, 201]"));
    }
    let limits = Limits { v_max, kappa_max };
    let goal = Pose::new(0.0, 0.0, heading);
    let n = cells as usize;
    let mut s = String::from("x,y,zone\n");
    for j in 0..n {
        for i in 0..n {
            let at = |k: usize| if n == 1 { 0.0 } else { -extent + 2.0 * extent * k as f64 / (n - 1) as f64 };
            let (x, y) = (at(i), at(j));
            let p = Pose::new(x, y, 0.0);
            let z = if (x * x + y * y).sqrt() < 1e-9 {
                String::from("")
            } else {
                (zone::classify(&limits, 1.0 / kappa_max, &p, &goal, &ZoneCheck::default()) as u8).to_string()
            };
            let _ = writeln!(s, "{x},{y},{z}");
        }
    }
    write_out(out, &s)
}
