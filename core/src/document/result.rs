//! The result document (docs/scenario.md, *The result document*): runs as JSON and CSV.

use crate::error::Error;
use crate::geometry::{Circle, Pose};
use crate::numeric::angle::wrap;
use crate::numeric::decimal::Plain;
use crate::record::{Samples, Violations, SERIES};
use crate::sim::{Leg, Run, RunSummary};
use alloc::string::String;
use alloc::vec::Vec;
use core::fmt::Write as _;
use serde::ser::{SerializeMap, SerializeStruct};
use serde::{Serialize, Serializer};

/// The runs of one controller (one group per controller in compare mode).
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    /// The controller's label (its `label`, else its type).
    pub label: String,
    /// The controller's type name.
    pub controller: &'static str,
    /// One entry per start, in order: its run, or the error that start got.
    pub runs: Vec<Result<Run, Error>>,
}

impl Group {
    /// The runs of the valid starts, with their start indices.
    pub fn ok_runs(&self) -> impl Iterator<Item = (usize, &Run)> {
        self.runs.iter().enumerate().filter_map(|(i, r)| r.as_ref().ok().map(|r| (i, r)))
    }

    /// The errors of the bad starts.
    pub fn errors(&self) -> impl Iterator<Item = &Error> {
        self.runs.iter().filter_map(|r| r.as_ref().err())
    }
}

/// The result document: `{ "runs": [ ... ] }`, one entry per start, in order: a run
/// `{ "summary", "legs", "samples" }`, or `{ "error": { "field", "message" } }` for a start
/// that was rejected. In compare mode also `"groups": [ { "label", "controller", "runs" } ]`,
/// one per controller (`runs` then repeats the first group's).
#[derive(Clone, Copy, Debug)]
pub struct ResultDoc<'a> {
    /// Every controller's runs (one group unless in compare mode).
    pub groups: &'a [Group],
}

impl<'a> ResultDoc<'a> {
    /// The document for `groups`.
    pub fn of_groups(groups: &'a [Group]) -> Self {
        ResultDoc { groups }
    }
}

struct Entries<'a>(&'a [Result<Run, Error>]);

impl Serialize for Entries<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.iter().map(Entry))
    }
}

struct Entry<'a>(&'a Result<Run, Error>);

impl Serialize for Entry<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.0 {
            Ok(run) => run.serialize(s),
            Err(e) => {
                #[derive(Serialize)]
                struct Failure<'a> {
                    field: &'a str,
                    message: &'a str,
                }
                let mut st = s.serialize_struct("Entry", 1)?;
                st.serialize_field("error", &Failure { field: &e.field, message: &e.message })?;
                st.end()
            }
        }
    }
}

impl Serialize for ResultDoc<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Result", 2)?;
        st.serialize_field("runs", &Entries(self.groups.first().map_or(&[], |g| g.runs.as_slice())))?;
        if self.groups.len() > 1 {
            st.serialize_field("groups", self.groups)?;
        }
        st.end()
    }
}

impl Serialize for Group {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Group", 3)?;
        st.serialize_field("label", &self.label)?;
        st.serialize_field("controller", self.controller)?;
        st.serialize_field("runs", &Entries(&self.runs))?;
        st.end()
    }
}

impl Serialize for Run {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Run", 3)?;
        st.serialize_field("summary", &self.summary)?;
        st.serialize_field("legs", &self.legs)?;
        st.serialize_field("samples", &self.samples)?;
        st.end()
    }
}

impl Serialize for Samples {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(SERIES.len()))?;
        for (name, values) in self.series() {
            m.serialize_entry(name, values)?;
        }
        m.end()
    }
}

#[derive(Serialize)]
struct SummaryDoc<'a> {
    converged: bool,
    time: Option<f64>,
    duration: f64,
    final_e: f64,
    max_v: f64,
    max_abs_kappa: f64,
    max_v_actual: f64,
    max_abs_kappa_actual: f64,
    path_length: f64,
    circle: &'a Circle,
    planned: bool,
    zone: Option<u8>,
    controller: &'a str,
    k1: Option<f64>,
    k2: Option<f64>,
    radius: f64,
    violations: &'a Violations,
    rate: Option<f64>,
    closing_in: bool,
    steps: u64,
    substeps: u64,
    captured_at: Option<f64>,
    evaluations: u64,
    forced_steps: u64,
    integrator: &'a str,
}

impl Serialize for RunSummary {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        SummaryDoc {
            converged: self.converged,
            time: self.time,
            duration: self.duration,
            final_e: self.final_e,
            max_v: self.max_v,
            max_abs_kappa: self.max_abs_kappa,
            max_v_actual: self.max_v_actual,
            max_abs_kappa_actual: self.max_abs_kappa_actual,
            path_length: self.path_length,
            circle: &self.circle,
            planned: self.planned,
            zone: self.zone.map(|z| z as u8),
            controller: self.controller,
            k1: self.gains.map(|g| g.k1),
            k2: self.gains.map(|g| g.k2),
            radius: self.radius,
            violations: &self.violations,
            rate: self.rate,
            closing_in: self.closing_in,
            steps: self.steps,
            substeps: self.substeps,
            captured_at: self.captured_at,
            evaluations: self.evaluations,
            forced_steps: self.forced_steps,
            integrator: self.integrator,
        }
        .serialize(s)
    }
}

#[derive(Serialize)]
struct PoseOut {
    x: f64,
    y: f64,
    heading: f64,
}

impl From<&Pose> for PoseOut {
    fn from(p: &Pose) -> Self {
        PoseOut { x: p.position.x, y: p.position.y, heading: wrap(p.heading) }
    }
}

#[derive(Serialize)]
struct PolarOut {
    e: f64,
    theta: f64,
    alpha: f64,
}

impl Serialize for Leg {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Leg", 8)?;
        st.serialize_field("goal", &PoseOut::from(&self.goal))?;
        st.serialize_field("intermediate", &self.intermediate)?;
        st.serialize_field("start_time", &self.start_time)?;
        st.serialize_field("end_time", &self.end_time)?;
        st.serialize_field("k1", &self.gains.map(|g| g.k1))?;
        st.serialize_field("k2", &self.gains.map(|g| g.k2))?;
        st.serialize_field("circle", &self.circle)?;
        let p = self.start_error;
        st.serialize_field("start_error", &PolarOut { e: p.e, theta: p.theta, alpha: p.alpha })?;
        st.end()
    }
}

/// The runs as a flat CSV table: a header `run,t,x,...` (the names in [`SERIES`])
/// and one row per recorded sample, runs in order. In compare mode (several groups) a
/// first column `controller` holds each group's label. Rejected starts have no rows (their
/// `run` index is skipped). Numbers use Rust's shortest
/// round-trip formatting, so the table reads back bit for bit.
pub fn csv(groups: &[Group]) -> String {
    let labelled = groups.len() > 1;
    let mut s = String::from(if labelled { "controller,run" } else { "run" });
    for series in SERIES {
        s.push(',');
        s.push_str(series.name);
    }
    s.push('\n');
    for group in groups {
        csv_rows(&mut s, labelled.then_some(group.label.as_str()), &group.runs);
    }
    s
}

/// `text` as one CSV field (RFC 4180): quoted, its quotes doubled, when it holds a comma,
/// a quote or a line break (a controller's label may).
fn csv_text(s: &mut String, text: &str) {
    if text.contains([',', '"', '\n', '\r']) {
        s.push('"');
        s.push_str(&text.replace('"', "\"\""));
        s.push('"');
    } else {
        s.push_str(text);
    }
}

fn csv_rows(s: &mut String, label: Option<&str>, runs: &[Result<Run, Error>]) {
    for (i, run) in runs.iter().enumerate().filter_map(|(i, r)| r.as_ref().ok().map(|r| (i, r))) {
        let cols: Vec<&[f64]> = run.samples.series().map(|(_, c)| c).collect();
        for row in 0..run.samples.len() {
            if let Some(l) = label {
                csv_text(s, l);
                s.push(',');
            }
            let _ = write!(s, "{i}");
            for c in &cols {
                let _ = write!(s, ",{}", Plain(c[row]));
            }
            s.push('\n');
        }
    }
}
