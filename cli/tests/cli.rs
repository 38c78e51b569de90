//! The `pathmanifold` binary: outputs, exit codes and one-line errors.

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_pathmanifold"))
}

fn with_stdin(args: &[&str], input: &str) -> Output {
    let mut child =
        bin().args(args).stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("runs");
    child.stdin.take().expect("stdin").write_all(input.as_bytes()).expect("writes");
    child.wait_with_output().expect("finishes")
}

fn example(name: &str) -> String {
    format!("{}/../examples/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn simulate_prints_the_result_document() {
    let out = bin().args(["simulate", &example("fig6.json")]).output().expect("runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let runs = doc["runs"].as_array().expect("runs");
    assert_eq!(runs.len(), 3);
    for run in runs {
        assert_eq!(run["summary"]["converged"], true);
        for name in [
            "t",
            "x",
            "y",
            "heading",
            "e",
            "theta",
            "alpha",
            "z1",
            "z2",
            "v",
            "omega",
            "kappa",
            "ref_x",
            "ref_y",
            "ref_heading",
        ] {
            assert!(run["samples"][name].is_array(), "series {name}");
        }
    }
    assert!((runs[0]["summary"]["k1"].as_f64().unwrap() - 0.4).abs() < 1e-12);
}

#[test]
fn csv_has_one_row_per_sample_and_a_header() {
    let out = bin().args(["simulate", &example("fig6.json"), "--csv"]).output().expect("runs");
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf8");
    let mut lines = text.lines();
    let header = lines.next().expect("header");
    assert!(header.starts_with("run,t,x,y,heading,e,theta,alpha,z1,z2,v,omega,kappa"));
    let cols = header.split(',').count();
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 3 * 6001, "60 s at 10 ms, three runs");
    assert!(rows.iter().all(|r| r.split(',').count() == cols));
}

#[test]
fn a_run_out_of_time_while_closing_in_gets_a_note_not_an_error() {
    // Fig. 6's arc at v_des = 0.45 m/s needs about 250 s; 40 s leaves the robot on its way.
    let doc = r#"{ "task": { "type": "trajectory", "path": { "type": "arc", "curvature": 1.0 }, "speed": 0.45 },
                  "starts": [ { "e": 0.5, "theta": 0, "alpha": 0 } ], "sim": { "duration": DURATION } }"#;
    let out = with_stdin(&["simulate", "-", "--summary"], &doc.replace("DURATION", "40"));
    assert!(out.status.success());
    let err = String::from_utf8(out.stderr).expect("utf8");
    assert!(
        err.starts_with("pathmanifold: note: run 0 had not converged when it ended at sim.duration = 40 s, still 0.3")
            && err.trim_end().ends_with("m away and closing in: a longer sim.duration shows it arrive"),
        "{err}"
    );
    let out = with_stdin(&["simulate", "-", "--summary"], &doc.replace("DURATION", "300"));
    assert!(out.status.success() && out.stderr.is_empty(), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn summary_table_lists_every_run() {
    let out = bin().args(["simulate", &example("fig5.json"), "--summary"]).output().expect("runs");
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf8");
    assert_eq!(text.lines().count(), 9);
    assert_eq!(text.matches(" true ").count(), 8);
}

#[test]
fn warnings_and_forced_steps_go_to_stderr_and_the_exit_status_stays_0() {
    let out = with_stdin(
        &["simulate", "-", "--summary"],
        r#"{ "starts": [ { "x": 2, "y": 0, "heading": 0 } ], "limits": { "v_max": 1e6 }, "sim": { "duration": 2 } }"#,
    );
    assert!(out.status.success());
    let err = String::from_utf8(out.stderr).expect("utf8");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 2, "{err}");
    assert!(lines[0].starts_with("pathmanifold: warning: limits.v_max: 1000000 m/s is far from"), "{err}");
    assert!(lines[1].starts_with("pathmanifold: warning: run 0: 2000 of 2000 steps were taken at sim.dt"), "{err}");
    assert!(lines[1].ends_with("the likely cause is limits.v_max (warned above)"), "{err}");
    let table = String::from_utf8(out.stdout).expect("utf8");
    assert!(table.lines().next().unwrap().ends_with("over_v[steps]  over_kappa[steps]  forced[steps]"), "{table}");
    assert!(table.lines().nth(1).unwrap().ends_with(" 2000"), "{table}");
    // The laws without a manifold have no circle; Aicardi's turn without speed reads so.
    let out = bin().args(["simulate", &example("compare.json"), "--summary"]).output().expect("runs");
    let table = String::from_utf8(out.stdout).expect("utf8");
    let aicardi = table.split("controller aicardi\n").nth(1).expect("aicardi's table");
    assert!(aicardi.lines().nth(2).unwrap().contains("on the spot"), "{aicardi}");
    assert!(aicardi.lines().skip(1).take(3).all(|l| l.contains("       -  ")), "{aicardi}");
}

#[test]
fn bad_input_exits_2_with_one_line_naming_the_field() {
    for (input, field) in [
        (r#"{ "starts": [ { "x": 1, "y": 0, "heading": "north" } ] }"#, "starts[0].heading"),
        (r#"{ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "sim": { "dt": 1 } }"#, "sim.dt"),
        (r#"{ "starts": [ { "x": 1, "y": 0, "heading": 0 } ], "extra": 1 }"#, "extra"),
        (r#"{ "starts": [ { "x": 1, "y": 0, "heading": 0 } ] } trailing"#, "trailing"),
        ("not json", ""),
        ("", ""),
    ] {
        let out = with_stdin(&["simulate", "-"], input);
        assert_eq!(out.status.code(), Some(2), "{input}");
        let err = String::from_utf8(out.stderr).expect("utf8");
        assert_eq!(err.lines().count(), 1, "one line: {err}");
        assert!(err.starts_with(&format!("pathmanifold: {field}")), "{input}: {err}");
        assert!(out.stdout.is_empty());
    }
}

#[test]
fn usage_errors_exit_2() {
    // clap's messages: an "error:" line naming what is wrong, then usage and a pointer to --help.
    for (args, named) in [
        (&["frobnicate"][..], "'frobnicate'"),
        (&["simulate"], "<FILE|->"),
        (&["simulate", "a.json", "b.json"], "'b.json'"),
        (&["simulate", "-", "--fast"], "'--fast'"),
        (&["simulate", "-", "--csv", "--summary"], "'--csv' cannot be used with '--summary'"),
        (&["zones", "--cells", "x"], "'--cells <N>': 'x' is not a finite number"),
        (&["zones", "--cells", "0"], "'--cells <N>': must be a whole number in [1, 201]"),
        (&["zones", "--extent", "-1"], "'--extent <M>': must be > 0"),
        (&["bench", "--fast"], "'--fast'"),
        (&["completions", "tcsh"], "'tcsh'"),
    ] {
        let out = bin().args(args).output().expect("runs");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?}");
        let err = String::from_utf8(out.stderr).expect("utf8");
        let first = err.lines().next().unwrap_or_default();
        assert!(first.starts_with("error: ") && err.contains(named), "{args:?}: {err}");
        assert!(err.contains("--help"), "{args:?}: {err}");
    }
    let missing = bin().args(["simulate", "/nonexistent/scenario.json"]).output().expect("runs");
    assert_eq!(missing.status.code(), Some(2));
    let err = String::from_utf8(missing.stderr).expect("utf8");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("pathmanifold: /nonexistent/scenario.json: "), "{err}");
}

#[test]
fn version_prints_the_name_and_version() {
    for args in [&["--version"][..], &["-V"]] {
        let out = bin().args(args).output().expect("runs");
        assert!(out.status.success(), "{args:?}");
        assert_eq!(String::from_utf8(out.stdout).unwrap(), format!("pathmanifold {}\n", env!("CARGO_PKG_VERSION")));
    }
}

#[test]
fn every_command_has_help_naming_its_flags_and_units() {
    for (cmd, flags) in [
        ("simulate", &["<FILE|->", "--csv", "--summary", "--pretty", "[m/s]", "[1/m]", "[rad]"][..]),
        ("zones", &["--v-max", "--kappa-max", "--extent", "--cells", "--heading", "[m/s]", "[1/m]", "[rad]"]),
        ("sweep", &["<FILE|->", "--x", "--y", "--cells", "--headings", "MIN,MAX", "NX[,NY]", "[m]", "[rad]"]),
        ("bench", &["--quick"]),
        ("completions", &["<SHELL>", "bash", "zsh", "fish", "elvish", "powershell"]),
    ] {
        for help in [vec![cmd, "--help"], vec!["help", cmd]] {
            let out = bin().args(&help).output().expect("runs");
            assert!(out.status.success(), "{help:?}");
            let text = String::from_utf8(out.stdout).expect("utf8");
            assert!(text.contains(&format!("Usage: pathmanifold {cmd}")), "{help:?}: {text}");
            for flag in flags {
                assert!(text.contains(flag), "{help:?} mentions {flag}: {text}");
            }
        }
        let short = bin().args([cmd, "-h"]).output().expect("runs");
        assert!(short.status.success(), "{cmd} -h");
    }
    let zones = bin().args(["zones", "--help"]).output().expect("runs");
    let text = String::from_utf8(zones.stdout).unwrap();
    assert!(text.contains("[default: 0.5]") && text.contains("[default: 31]"), "{text}");
}

#[test]
fn bare_command_prints_the_help() {
    let out = bin().output().expect("runs");
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf8");
    for cmd in ["simulate", "zones", "sweep", "bench", "completions", "--version", "Exit status"] {
        assert!(text.contains(cmd), "{cmd}: {text}");
    }
}

#[test]
fn mistyped_commands_and_flags_get_a_suggestion() {
    for (args, similar) in [
        (&["simulat", "x.json"][..], "tip: a similar subcommand exists: 'simulate'"),
        (&["zone"], "tip: a similar subcommand exists: 'zones'"),
        (&["simulate", "-", "--sumary"], "tip: a similar argument exists: '--summary'"),
        (&["zones", "--kappa_max", "3"], "tip: a similar argument exists: '--kappa-max'"),
        (&["sweep", "-", "--heading", "0"], "tip: a similar argument exists: '--headings'"),
    ] {
        let out = bin().args(args).stdin(Stdio::null()).output().expect("runs");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?}");
        let err = String::from_utf8(out.stderr).expect("utf8");
        assert!(err.starts_with("error: ") && err.contains(similar), "{args:?}: {err}");
    }
}

#[test]
fn negative_values_are_values_not_flags() {
    let out = bin().args(["zones", "--cells", "3", "--heading", "-0.5e-1"]).output().expect("runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(String::from_utf8(out.stdout).unwrap().lines().count(), 1 + 9);
    let out = bin()
        .args([
            "sweep",
            &example("fig5.json"),
            "--x",
            "-1,-0.5",
            "--y=-0.5,0.5",
            "--cells",
            "2",
            "--headings",
            "-1.57, 0",
        ])
        .output()
        .expect("runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(String::from_utf8(out.stdout).unwrap().lines().count(), 1 + 4 * 2);
}

#[test]
fn completions_name_every_command() {
    let out = bin().args(["completions", "bash"]).output().expect("runs");
    assert!(out.status.success());
    let script = String::from_utf8(out.stdout).expect("utf8");
    assert!(script.contains("complete -F _pathmanifold"), "a bash completion script");
    for word in ["simulate", "zones", "sweep", "bench", "completions", "--summary", "--kappa-max", "--headings"] {
        assert!(script.contains(word), "{word}");
    }
    for shell in ["zsh", "fish", "elvish", "powershell"] {
        let out = bin().args(["completions", shell]).output().expect("runs");
        assert!(out.status.success(), "{shell}");
        let script = String::from_utf8(out.stdout).expect("utf8");
        assert!(script.contains("pathmanifold") && script.contains("simulate"), "{shell}");
    }
}

#[test]
fn help_documents_every_command() {
    let out = bin().arg("--help").output().expect("runs");
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf8");
    for cmd in ["simulate", "zones", "--csv", "--summary", "sweep", "bench", "completions", "--version"] {
        assert!(text.contains(cmd), "{cmd}");
    }
}

#[test]
fn zones_marks_the_manifold_circles_as_zone_three() {
    let out = bin().args(["zones", "--cells", "5", "--extent", "1"]).output().expect("runs");
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf8");
    assert!(text.contains("-1,-1,1\n") || text.contains("-1,-1,2\n"), "{text}");
    // (0, 0.5) lies inside Circle II of radius 1/3 (centre (0, 1/3)).
    assert!(text.contains("0,0.5,3\n"), "{text}");
}

#[test]
fn zones_holds_its_limits_to_a_scenarios_ranges_and_says_what_to_do_past_the_budget() {
    // Found by a review: --kappa-max 1e300 ran for 13.6 s before the budget stopped it, and
    // the budget's advice spoke of a scenario this command does not have.
    for (args, want) in [
        (["zones", "--kappa-max", "1e300"], "pathmanifold: --kappa-max: 1e300 1/m is outside [1e-9, 1e9] 1/m"),
        (["zones", "--v-max", "1e300"], "pathmanifold: --v-max: 1e300 m/s is outside [1e-9, 1e9] m/s"),
        (["zones", "--extent", "2e6"], "pathmanifold: --extent: 2000000 m reaches farther than 1e6 m"),
        (["zones", "--budget", "1000"], "use fewer --cells, or raise the budget with --budget N"),
    ] {
        let out = bin().args(args).output().expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
}

#[test]
fn compare_mode_groups_runs_by_controller() {
    let out = bin().args(["simulate", &example("compare.json")]).output().expect("runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let groups = doc["groups"].as_array().expect("groups");
    let labels: Vec<&str> = groups.iter().map(|g| g["label"].as_str().unwrap()).collect();
    assert_eq!(labels, ["kim_minor", "aicardi", "astolfi", "park_kuipers"]);
    assert_eq!(doc["runs"], groups[0]["runs"], "runs repeats the first group");
    let csv = bin().args(["simulate", &example("compare.json"), "--csv"]).output().expect("runs");
    let text = String::from_utf8(csv.stdout).unwrap();
    assert!(text.starts_with("controller,run,t,"));
    assert!(text.lines().skip(1).any(|l| l.starts_with("park_kuipers,2,")));
}

#[test]
fn sweep_prints_one_row_per_cell_and_controller() {
    let out = bin()
        .args(["sweep", &example("compare.json"), "--x", "-1,1", "--y", "-1,1", "--cells", "3", "--headings", "0,3.14"])
        .output()
        .expect("runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let rows: Vec<&str> = text.lines().collect();
    assert_eq!(rows[0], "controller,x,y,heading,converged,within_limits,time,max_v,max_abs_kappa,path_length");
    // 3 x 3 positions, less the goal, times 2 headings, times 4 controllers.
    assert_eq!(rows.len() - 1, 8 * 2 * 4);
    for flags in [&["--cells", "0"][..], &["--x", "1,-1"], &["--headings", "north"]] {
        let bad = bin().arg("sweep").arg(example("compare.json")).args(flags).output().expect("runs");
        assert_eq!(bad.status.code(), Some(2), "{flags:?}");
    }
}

#[test]
fn bench_quick_prints_steps_per_second() {
    let out = bin().args(["bench", "--quick"]).output().expect("runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    for name in ["fig5 dt=1ms", "fig5 dt=10ms (page)", "basin map 64x64", "floor"] {
        let line = text.lines().find(|l| l.starts_with(name)).unwrap_or_else(|| panic!("{name} in {text}"));
        let rate: f64 = line.split_whitespace().last().unwrap().parse().unwrap();
        assert!(rate > 0.0, "{line}");
    }
}

#[test]
fn a_bad_start_keeps_the_good_runs_and_still_exits_2() {
    let input = r#"{ "starts": [ { "x": -2, "y": 0, "heading": 0 }, { "x": 0, "y": 0, "heading": 0 }, { "x": 2, "y": 1, "heading": 0 } ] }"#;
    let out = with_stdin(&["simulate", "-"], input);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1);
    assert!(err.starts_with("pathmanifold: starts[1].x: the start is at the reference point"), "{err}");
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("the result document is still printed");
    let runs = doc["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 3);
    assert_eq!(runs[0]["summary"]["converged"], true);
    assert_eq!(runs[1]["error"]["field"], "starts[1].x");
    assert_eq!(runs[2]["summary"]["converged"], true);
}
