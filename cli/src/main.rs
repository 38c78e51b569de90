//! `pathmanifold`: runs scenario documents from the command line (JSON in; JSON or CSV out).

use clap::{Args, CommandFactory, Parser, Subcommand, ValueHint};
use clap_complete::Shell;
use pathmanifold::analysis::{classify, sweep_each, Resolution, ZoneCheck};
use pathmanifold::document::{self, run_groups, Group, ResultDoc, Scenario};
use pathmanifold::glam::DVec2;
use pathmanifold::{Budget, Grid, Limits, Pose, Scene};
use std::fmt::Write as _;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The exit statuses, shown after the help of the commands that read a scenario.
macro_rules! exit_status {
    () => {
        "\
Exit status:
  0  success
  2  bad input or usage, with a message on stderr; bad scenario input gets one line,
     'pathmanifold: <field>: <what is wrong>'. A bad start does not stop the others:
     simulate prints their runs (the bad one's entry is an error object with its field
     and message) and then exits 2."
    };
}

/// Kim & Minor's path-manifold controller for curvature-limited unicycle robots
///
/// Runs scenario documents (JSON: a task, a controller, the robot's limits and its starts;
/// see docs/scenario.md) and prints what the robots did as JSON (simulate), CSV (simulate
/// --csv) or a table (simulate --summary); maps the zones of allowable initial conditions
/// (zones) and basins of attraction (sweep); times the simulator (bench). Run
/// 'pathmanifold <COMMAND> --help' for a command's flags.
///
/// Units throughout: lengths in m, times in s, angles in rad (headings counter-clockwise from
/// +x), speeds in m/s, turn rates in rad/s, curvatures in 1/m.
#[derive(Parser)]
#[command(name = "pathmanifold", bin_name = "pathmanifold", version, args_override_self = true)]
#[command(after_help = exit_status!(), max_term_width = 100)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Most law evaluations one command may take (its work budget; default 25000000, about
    /// a second). Past it the command stops with an error naming `sim`
    #[arg(long, global = true, value_name = "N")]
    budget: Option<u64>,
}

#[derive(Subcommand)]
enum Command {
    Simulate(SimulateArgs),
    Zones(ZonesArgs),
    Sweep(SweepArgs),
    Bench(BenchArgs),
    Completions(CompletionsArgs),
}

/// Run every start of a scenario and print the result document
///
/// Simulates each start of the scenario (for every controller when it compares several) and
/// prints the result document as JSON: per run its summary, legs and recorded sample series;
/// --csv prints the samples as CSV and --summary a table of the summaries instead.
#[derive(Args)]
#[command(after_help = exit_status!())]
#[command(after_long_help = concat!("\
Sample series (JSON 'samples' and --csv columns):
  t                            time [s]
  x, y, heading                robot position [m] and heading [rad], heading in (-pi, pi]
  e, theta, alpha              distance to the reference [m] and polar angles [rad]
  z1, z2                       manifold surface coordinates [m], [rad]
  v, omega, kappa              actual speed [m/s], turn rate [rad/s], curvature [1/m]
  v_cmd, omega_cmd, kappa_cmd  the control law's commands [m/s], [rad/s], [1/m]
  ref_x, ref_y, ref_heading    reference position [m] and heading [rad]
  leg                          leg index (0 unless intermediate goals were planned)

", exit_status!()))]
struct SimulateArgs {
    /// Scenario document (JSON), or '-' to read it from standard input
    #[arg(value_name = "FILE|-", value_hint = ValueHint::FilePath)]
    file: PathBuf,
    /// Print one CSV row per recorded sample instead of JSON
    ///
    /// Columns: run (after controller when the scenario compares several), then the sample
    /// series listed below.
    #[arg(long, conflicts_with = "summary")]
    csv: bool,
    /// Print a table of each run's summary instead of JSON
    ///
    /// Columns: converged, time to convergence [s], final distance e [m], peak speed [m/s], peak
    /// |curvature| [1/m] ('on the spot' for a turn without speed), path length [m], convergence
    /// rate [1/s], manifold circle (I or II; '-' for the laws without one), zone (1, 2, 3),
    /// number of legs, the integration steps whose command exceeded v_max and kappa_max (a
    /// count of steps, which depends on dt and the tolerance, not a time), and the adaptive
    /// steps taken without error control (forced; a run with any is warned on stderr).
    #[arg(long)]
    summary: bool,
    /// Indent the JSON output
    #[arg(long)]
    pretty: bool,
}

/// Map the zones of allowable initial conditions around a goal
///
/// Classifies start positions on an N x N grid covering [-EXTENT, EXTENT]^2 m around a goal at
/// the origin into the paper's zones (Sec. V-B) and prints CSV x,y,zone (x, y in m; the goal's
/// own cell has an empty zone). Zone 3: inside the manifold circle of radius 1/kappa_max through
/// the goal, where converging needs reverse motion. Zone 1: posture runs from 16 initial headings
/// all keep the peak commanded |kappa| within 1.1 kappa_max. Zone 2: the rest.
#[derive(Args)]
struct ZonesArgs {
    /// Speed limit v_max [m/s]
    #[arg(long, value_name = "M/S", default_value = "0.5", value_parser = positive, allow_hyphen_values = true)]
    v_max: f64,
    /// Curvature limit kappa_max [1/m]; the manifold circles have radius 1/kappa_max
    #[arg(long, value_name = "1/M", default_value = "3", value_parser = positive, allow_hyphen_values = true)]
    kappa_max: f64,
    /// Half-width of the square grid [m]
    #[arg(long, value_name = "M", default_value = "1.5", value_parser = positive, allow_hyphen_values = true)]
    extent: f64,
    /// Grid cells along each axis, a whole number in [1, 201]
    #[arg(long, value_name = "N", default_value = "31", value_parser = zone_cells, allow_hyphen_values = true)]
    cells: usize,
    /// Heading of the goal [rad]; 0 faces +x
    #[arg(long, value_name = "RAD", default_value = "0", value_parser = finite, allow_hyphen_values = true)]
    heading: f64,
}

/// Basin map: run the scenario's controllers from a grid of starts
///
/// Runs the scenario's task and controller(s) from every cell of a grid of start positions and
/// each heading, without intermediate goals, and prints one CSV row per start and controller.
/// The scenario's own starts are ignored and the goal's cell is skipped.
#[derive(Args)]
#[command(after_help = exit_status!())]
#[command(after_long_help = concat!("\
Columns:
  controller     the controller's label
  x, y           start position [m]
  heading        initial heading [rad]
  converged      true or false
  within_limits  peak |v| <= v_max and peak |kappa| <= 1.1 kappa_max (the zone check's tolerance)
  time           time to convergence [s], empty if the run did not converge
  max_v          peak speed [m/s]
  max_abs_kappa  peak |curvature| [1/m]
  path_length    length of the path driven [m]

", exit_status!()))]
struct SweepArgs {
    /// Scenario document (JSON), or '-' to read it from standard input
    #[arg(value_name = "FILE|-", value_hint = ValueHint::FilePath)]
    file: PathBuf,
    /// Range of the start positions' x [m]
    #[arg(long, value_name = "MIN,MAX", default_value = "-2,2", value_parser = range, allow_hyphen_values = true)]
    x: (f64, f64),
    /// Range of the start positions' y [m]
    #[arg(long, value_name = "MIN,MAX", default_value = "-2,2", value_parser = range, allow_hyphen_values = true)]
    y: (f64, f64),
    /// Grid cells along x and y (NX alone: NX x NX), whole numbers in [1, 256]
    #[arg(long, value_name = "NX[,NY]", default_value = "21", value_parser = sweep_cells, allow_hyphen_values = true)]
    cells: (usize, usize),
    /// Initial headings run from every cell [rad], comma-separated
    #[arg(long, value_name = "H1,H2,...", default_value = "0", value_parser = headings, allow_hyphen_values = true)]
    headings: Headings,
    /// Judge each cell as the zone checks judge a run, as the page's basin maps do: an
    /// adaptive scenario at the looser of its tolerance and 1e-6 m, each peak |kappa|
    /// located inside the steps near the limit (a reference that stops at a path's end: at
    /// its own tolerance, peaks at the steps' ends), the stiff steps near a moving reference
    /// not cut at every recording instant. 1.3 to 3.5 times faster on the page's presets;
    /// the verdicts (converged,
    /// within_limits) differ from the exact runs' in under 0.1 % of the cells, mostly where
    /// the exact steps missed a crest of |kappa|; times and peaks to five digits
    #[arg(long)]
    verdicts: bool,
}

/// Time the simulator on the benchmark scenarios
///
/// Times the shared workloads (Fig. 5 and Fig. 6 with RK4 and the adaptive integrator, the
/// 64 x 64 basin maps, the two elementary-function floors of one RK4 step; the best of 5 runs
/// each, 2 for the maps) and prints for each the time [ms], the steps and the steps per second.
#[derive(Args)]
struct BenchArgs {
    /// Run each benchmark once instead of keeping the best of its repeats
    #[arg(long)]
    quick: bool,
    /// Instead of the table, time Fig. 5 (8 robots to 1 mm, nothing recorded) with the
    /// adaptive integrator at each tolerance (m) and print one JSON line each (for
    /// bench/scipy_fig5.py)
    #[arg(long, value_name = "TOL1,...", value_delimiter = ',')]
    tolerances: Option<Vec<f64>>,
    /// Time only these workloads, by id (an unknown id lists them), for a harness that
    /// interleaves them with their wasm runs
    #[arg(long, value_name = "ID1,...", value_delimiter = ',')]
    only: Option<Vec<String>>,
}

/// Print a shell completion script
///
/// Writes a completion script for SHELL to standard output; install it where your shell looks
/// for completions.
#[derive(Args)]
#[command(after_help = "\
Examples:
  pathmanifold completions bash > ~/.local/share/bash-completion/completions/pathmanifold
  pathmanifold completions zsh > ~/.zfunc/_pathmanifold      # with ~/.zfunc in $fpath
  pathmanifold completions fish > ~/.config/fish/completions/pathmanifold.fish")]
struct CompletionsArgs {
    /// The shell to complete for
    #[arg(value_name = "SHELL")]
    shell: Shell,
}

/// The initial headings of `sweep --headings` [rad].
#[derive(Clone)]
struct Headings(Vec<f64>);

fn main() -> ExitCode {
    // Usage errors print clap's message and exit 2; --help and --version exit 0.
    let cli = Cli::parse();
    let mut out = std::io::stdout().lock();
    match run(cli, &mut out) {
        Ok(()) => ExitCode::SUCCESS,
        Err(msg) => {
            let _ = out.flush();
            eprintln!("pathmanifold: {msg}");
            ExitCode::from(2)
        }
    }
}

fn run(cli: Cli, out: &mut impl Write) -> Result<(), String> {
    let budget = cli.budget.unwrap_or(Budget::DEFAULT_LIMIT);
    match cli.command {
        // A bare `pathmanifold` explains itself, as `pathmanifold --help` does.
        None => write_out(out, &Cli::command().render_long_help().to_string()),
        Some(Command::Simulate(args)) => simulate(&args, budget, out),
        Some(Command::Zones(args)) => zones(&args, budget, out),
        Some(Command::Sweep(args)) => sweep(&args, budget, out),
        Some(Command::Bench(args)) => bench(&args, out),
        Some(Command::Completions(args)) => {
            let mut script = Vec::new();
            clap_complete::generate(args.shell, &mut Cli::command(), "pathmanifold", &mut script);
            write_out(out, &String::from_utf8_lossy(&script))
        }
    }
}

/// The error line for a core error; a budget error says how to raise the budget.
fn message(e: &pathmanifold::Error) -> String {
    match e.kind {
        pathmanifold::ErrorKind::Budget => format!("{e} (or raise the budget with --budget N)"),
        _ => e.to_string(),
    }
}

fn simulate(args: &SimulateArgs, budget: u64, out: &mut impl Write) -> Result<(), String> {
    let (csv, summary, pretty) = (args.csv, args.summary, args.pretty);
    let text = read_input(&args.file)?;
    let scenario = parse(&text)?;
    let mut compiled = scenario.compile().map_err(|e| message(&e))?;
    compiled.options.budget = budget;
    // Valid values far from a wheeled robot's (the page shows the same warnings).
    for w in &compiled.warnings {
        eprintln!("pathmanifold: warning: {}: {}", w.field, w.message);
    }
    let groups = run_groups(&compiled).map_err(|e| message(&e))?;
    let body = if csv {
        document::csv(&groups)
    } else if summary {
        groups
            .iter()
            .map(|g| {
                if groups.len() > 1 {
                    // A label's line breaks and quotes escaped: the heading stays one line.
                    format!("controller {}\n{}", g.label.escape_debug(), summary_table(g))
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
    forced_warnings(&groups, &compiled.warnings);
    closing_in_notes(&groups, compiled.scene().sim().duration);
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

fn read_input(file: &Path) -> Result<String, String> {
    const LIMIT: u64 = 16 << 20;
    let mut text = String::new();
    let res = if file.as_os_str() == "-" {
        std::io::stdin().take(LIMIT + 1).read_to_string(&mut text)
    } else {
        std::fs::File::open(file).and_then(|f| f.take(LIMIT + 1).read_to_string(&mut text))
    };
    let file = file.display();
    res.map_err(|e| format!("{file}: {e}"))?;
    if text.len() as u64 > LIMIT {
        return Err(format!("{file}: larger than {} MiB", LIMIT >> 20));
    }
    Ok(text)
}

/// Parses a scenario, naming the JSON path of the first bad field.
fn parse(text: &str) -> Result<Scenario, String> {
    Scenario::from_json(text).map_err(|e| e.to_string())
}

/// Warns of every run with steps taken without error control: its trajectory is not as
/// accurate as `sim.tolerance` asks (a warned value, if any, the likely cause).
fn forced_warnings(groups: &[Group], warnings: &[pathmanifold::document::Warning]) {
    let cause =
        warnings.first().map_or_else(String::new, |w| format!("; the likely cause is {} (warned above)", w.field));
    for (who, i, run) in each_run(groups) {
        let m = &run.summary;
        if m.forced_steps > 0 {
            eprintln!(
                "pathmanifold: warning: {who}run {i}: {} of {} steps were taken at sim.dt without error control (no \
                 step a thousand times shorter met sim.tolerance): the trajectory may be off by more than the tolerance{cause}",
                m.forced_steps, m.steps
            );
        }
    }
}

/// Every run of every group, with how a note names its controller: `controller LABEL, ` in
/// compare mode (the label escaped, as the summary's heading writes it), nothing otherwise.
fn each_run(groups: &[Group]) -> impl Iterator<Item = (String, usize, &pathmanifold::Run)> {
    groups.iter().flat_map(move |g| {
        let who = if groups.len() > 1 { format!("controller {}, ", g.label.escape_debug()) } else { String::new() };
        g.ok_runs().map(move |(i, run)| (who.clone(), i, run))
    })
}

/// Notes, on stderr, of the runs that ran out of `sim.duration` while still closing in on
/// their goal (a summary's `closing_in`): not a failure of the law, a run too short.
fn closing_in_notes(groups: &[Group], duration: f64) {
    for (who, i, run) in each_run(groups).filter(|(_, _, r)| r.summary.closing_in) {
        eprintln!(
            "pathmanifold: note: {who}run {i} had not converged when it ended at sim.duration = {duration} s, still {:.4} \
             m away and closing in: a longer sim.duration shows it arrive",
            run.summary.final_e
        );
    }
}

fn summary_table(group: &Group) -> String {
    let mut s = String::from(
        "run  converged  time[s]  final_e[m]  max_v[m/s]  max|kappa|[1/m]  path[m]  rate[1/s]  circle  zone  legs  \
         over_v[steps]  over_kappa[steps]  forced[steps]\n",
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
        // (A value that rounds to zero is written without its sign: 0.000, not -0.000.)
        let opt = |v: Option<f64>, p: usize| {
            let unsigned = |v: f64| if (v * 10f64.powi(p as i32)).round() == 0.0 { 0.0 } else { v };
            v.map_or_else(|| String::from("-"), |v| format!("{:.p$}", unsigned(v)))
        };
        // Core records |kappa| = 1e9 1/m for a turn without speed.
        let kappa =
            if m.max_abs_kappa >= 1e6 { String::from("on the spot") } else { format!("{:.3}", m.max_abs_kappa) };
        let circle = if m.controller == "kim_minor" { format!("{:?}", m.circle) } else { String::from("-") };
        let _ = writeln!(
            s,
            "{i:>3}  {:>9}  {:>7}  {:>10.2e}  {:>10.3}  {kappa:>15}  {:>7.3}  {:>9}  {circle:>6}  {:>4}  {:>4}  {:>13}  {:>17}  {:>13}",
            m.converged,
            opt(m.time, 2),
            m.final_e,
            m.max_v,
            m.path_length,
            opt(m.rate, 3),
            m.zone.map_or_else(|| String::from("-"), |z| (z as u8).to_string()),
            run.legs.len(),
            m.violations.v,
            m.violations.kappa,
            m.forced_steps
        );
    }
    s
}

fn bench(args: &BenchArgs, out: &mut impl Write) -> Result<(), String> {
    use pathmanifold::bench as b;
    use std::time::Instant;
    if let Some(tolerances) = &args.tolerances {
        let mut s = String::new();
        for &tolerance in tolerances {
            let doc = b::fig5_adaptive(tolerance, u32::MAX);
            let runs = pathmanifold::document::simulate(&doc).map_err(|e| e.to_string())?;
            let evaluations: u64 = runs.iter().map(|r| r.summary.evaluations).sum();
            // Best of at least 0.3 s of repetitions.
            let (mut best, mut spent) = (f64::INFINITY, 0.0);
            while spent < 0.3 {
                let t0 = Instant::now();
                std::hint::black_box(b::run_scenario(&doc));
                let dt = t0.elapsed().as_secs_f64();
                best = best.min(dt);
                spent += dt;
            }
            let _ =
                writeln!(s, "{{\"tolerance\": {tolerance:e}, \"ms\": {}, \"evaluations\": {evaluations}}}", best * 1e3);
        }
        return write_out(out, &s);
    }
    let chosen: Vec<&b::Workload> = match &args.only {
        None => b::WORKLOADS.iter().collect(),
        Some(ids) => ids
            .iter()
            .map(|id| {
                b::WORKLOADS.iter().find(|w| w.id == id).ok_or_else(|| {
                    let known: Vec<&str> = b::WORKLOADS.iter().map(|w| w.id).collect();
                    format!("--only: unknown workload '{id}' (one of {})", known.join(", "))
                })
            })
            .collect::<Result<_, _>>()?,
    };
    let mut s = String::from("benchmark                      time [ms]   steps        steps/s\n");
    for w in chosen {
        // Best of the workload's repeats (one with --quick): (seconds, steps).
        let (secs, steps) = (0..if args.quick { 1 } else { w.repeat })
            .map(|_| {
                let t0 = Instant::now();
                let steps = b::run(w.id).unwrap_or(0);
                (t0.elapsed().as_secs_f64(), steps)
            })
            .fold((f64::INFINITY, 0), |best, x| if x.0 < best.0 { x } else { best });
        let _ = writeln!(s, "{:<28} {:>10.2} {steps:>10} {:>14.0}", w.label, secs * 1e3, steps as f64 / secs);
    }
    s.push_str("(basin map: steps = cells; floors: steps = RK4 steps' worth of elementary functions,\n");
    s.push_str(" A: the 24 values one step needs, each through libm; B: as this simulator computes them)\n");
    write_out(out, &s)
}

fn sweep(args: &SweepArgs, budget: u64, out: &mut impl Write) -> Result<(), String> {
    let (xs, ys, (nx, ny), Headings(headings)) = (args.x, args.y, args.cells, &args.headings);
    let scenario = parse(&read_input(&args.file)?)?;
    let compiled = scenario.compile_scene().map_err(|e| e.to_string())?;
    let step = |lo: f64, hi: f64, n: usize| if n > 1 { (hi - lo) / (n - 1) as f64 } else { 0.0 };
    let grid =
        Grid { min: DVec2::new(xs.0, ys.0), step: DVec2::new(step(xs.0, xs.1, nx), step(ys.0, ys.1, ny)), nx, ny };
    let mut s = String::from("controller,x,y,heading,converged,within_limits,time,max_v,max_abs_kappa,path_length\n");
    let resolution = if args.verdicts { Resolution::Verdicts } else { Resolution::Exact };
    let scenes: Vec<&Scene> = compiled.scenes.iter().map(|(_, scene)| scene).collect();
    let maps = sweep_each(&scenes, &grid, headings, resolution, &Budget::new(budget)).map_err(|e| message(&e))?;
    for ((label, _), cells) in compiled.scenes.iter().zip(&maps) {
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

fn zones(args: &ZonesArgs, budget: u64, out: &mut impl Write) -> Result<(), String> {
    let ZonesArgs { v_max, kappa_max, extent, cells: n, heading } = *args;
    let budget = Budget::new(budget);
    let limits = Limits { v_max, kappa_max };
    let goal = Pose::new(0.0, 0.0, heading);
    // The limits as a scenario's are checked (its ranges), named by this command's flags.
    if let Err(e) = pathmanifold::Scene::builder(pathmanifold::Task::Posture { goal }).limits(limits).build() {
        let flag = e.field.replace("limits.", "--").replace('_', "-");
        return Err(format!("{flag}: {}", e.message));
    }
    if extent > 1e6 {
        return Err(format!(
            "--extent: {extent} m reaches farther than 1e6 m from the origin, the bound of a start's x and y"
        ));
    }
    // The budget's advice for this command: it has no scenario to shorten.
    let budget_advice = format!(
        "zones: the map needs more than {} law evaluations and was stopped: use fewer --cells, or raise the budget \
         with --budget N",
        budget.limit()
    );
    let zones_message = |e: &pathmanifold::Error| match e.kind {
        pathmanifold::ErrorKind::Budget => budget_advice.clone(),
        _ => message(e),
    };
    let mut s = String::from("x,y,zone\n");
    for j in 0..n {
        for i in 0..n {
            let at = |k: usize| if n == 1 { 0.0 } else { -extent + 2.0 * extent * k as f64 / (n - 1) as f64 };
            let (x, y) = (at(i), at(j));
            let p = Pose::new(x, y, 0.0);
            let z = if (x * x + y * y).sqrt() < 1e-9 {
                String::from("")
            } else {
                (classify(&limits, 1.0 / kappa_max, &p, &goal, &ZoneCheck::default(), &budget)
                    .map_err(|e| zones_message(&e))? as u8)
                    .to_string()
            };
            let _ = writeln!(s, "{x},{y},{z}");
        }
    }
    write_out(out, &s)
}

// Value parsers: clap reports their message as "invalid value '<v>' for '<flag>': <message>".

/// A finite number.
fn finite(value: &str) -> Result<f64, String> {
    value.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| format!("'{value}' is not a finite number"))
}

/// A finite number > 0.
fn positive(value: &str) -> Result<f64, String> {
    Some(finite(value)?).filter(|v| *v > 0.0).ok_or_else(|| String::from("must be > 0"))
}

/// `zones --cells`: a whole number in [1, 201].
fn zone_cells(value: &str) -> Result<usize, String> {
    let n = finite(value)?;
    if !(1.0..=201.0).contains(&n) || n.fract() != 0.0 {
        return Err(String::from("must be a whole number in [1, 201]"));
    }
    Ok(n as usize)
}

/// A comma-separated list of finite numbers (blanks around each allowed).
fn list(value: &str) -> Result<Vec<f64>, String> {
    value
        .split(',')
        .map(|v| {
            let v = v.trim();
            v.parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| format!("'{v}' is not a finite number"))
        })
        .collect()
}

/// `sweep --x`, `--y`: MIN,MAX with MIN <= MAX.
fn range(value: &str) -> Result<(f64, f64), String> {
    match list(value)?[..] {
        [lo, hi] if lo <= hi => Ok((lo, hi)),
        _ => Err(String::from("give MIN,MAX with MIN <= MAX")),
    }
}

/// `sweep --cells`: NX or NX,NY, whole numbers in [1, 256].
fn sweep_cells(value: &str) -> Result<(usize, usize), String> {
    let whole = |c: f64| (1.0..=256.0).contains(&c) && c.fract() == 0.0;
    match list(value)?[..] {
        [n] if whole(n) => Ok((n as usize, n as usize)),
        [nx, ny] if whole(nx) && whole(ny) => Ok((nx as usize, ny as usize)),
        _ => Err(String::from("give NX or NX,NY, whole numbers in [1, 256]")),
    }
}

/// `sweep --headings`: H1,H2,... [rad].
fn headings(value: &str) -> Result<Headings, String> {
    list(value).map(Headings)
}
