//! Reference paths: constant-curvature arcs and lines, and waypoint paths rounded by tangent arcs.

use crate::geometry::Pose;
use crate::numeric::angle::{sinc, wrap};
use crate::numeric::decimal::{Fixed, Plain};
use crate::numeric::math::clamp;
use alloc::string::String;
use alloc::vec::Vec;
use glam::DVec2;

/// One piece of a path: starts at `start`, runs `length` metres at constant `curvature`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Pose at the start of the segment (heading continuous along the path).
    pub start: Pose,
    /// Arc length (m), `> 0`; `f64::INFINITY` for an endless arc or line.
    pub length: f64,
    /// Signed curvature (1/m), positive turning left; 0 for a straight line.
    pub curvature: f64,
}

impl Segment {
    /// Pose `s` metres along the segment (`s` may exceed `length`: the arc continues).
    ///
    /// Uses the chord form `p = p0 + s sinc(kappa s / 2) [cos, sin](phi0 + kappa s / 2)`,
    /// exact for any curvature including 0.
    pub fn pose_at(&self, s: f64) -> Pose {
        let half = 0.5 * self.curvature * s;
        let mid = self.start.heading + half;
        let chord = s * sinc(half);
        let (sin, cos) = libm::sincos(mid);
        Pose { position: self.start.position + chord * DVec2::new(cos, sin), heading: self.start.heading + 2.0 * half }
    }
}

/// Where a path is at arc length `s`: its pose and curvature (1/m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathPoint {
    /// Pose on the path (heading continuous along the path).
    pub pose: Pose,
    /// Signed curvature at that point (1/m); 0 past the end of a finite path.
    pub curvature: f64,
    /// True once `s` has reached the end of a finite path.
    pub at_end: bool,
}

/// A path made of constant-curvature segments, parametrized by arc length (m).
///
/// An arc or line path is one endless segment. A waypoint path is lines joined by
/// circular fillets (G1-continuous, curvature piecewise constant and never above
/// `1 / radius`); it ends at its last waypoint, where the reference stops.
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    segments: Vec<Segment>,
    /// Cumulative arc length at the start of each segment (m).
    starts: Vec<f64>,
    /// The corner radius of a waypoint path (m); `None` for an arc or line.
    corner_radius: Option<f64>,
}

/// Why waypoints could not be made into a path. `index` is the offending waypoint.
#[derive(Clone, Debug, PartialEq)]
pub struct PathError {
    /// Index into the waypoint list.
    pub index: usize,
    /// What is wrong.
    pub message: String,
}

impl Path {
    /// An endless arc of signed `curvature` (1/m) from `start`; curvature 0 is a straight line.
    pub fn arc(start: Pose, curvature: f64) -> Path {
        Path {
            segments: alloc::vec![Segment { start, length: f64::INFINITY, curvature }],
            starts: alloc::vec![0.0],
            corner_radius: None,
        }
    }

    /// An endless straight line from `start`.
    pub fn line(start: Pose) -> Path {
        Path::arc(start, 0.0)
    }

    /// Lines through `points` (m) with each corner rounded by a tangent arc of `radius` (m).
    ///
    /// Errors: fewer than 2 points, a non-finite point or radius, a point equal to the one before it, a corner that
    /// turns back on itself (about 180 degrees), or segments too short to hold the
    /// tangent arcs of `radius` at their ends.
    pub fn waypoints(points: &[DVec2], radius: f64) -> Result<Path, PathError> {
        let err = |index: usize, message: String| Err(PathError { index, message });
        if points.len() < 2 {
            return err(0, alloc::format!("needs at least 2 points, got {}", points.len()));
        }
        if let Some(i) = points.iter().position(|p| !p.is_finite()) {
            return err(i, String::from("not finite"));
        }
        if !(radius.is_finite() && radius > 0.0) {
            return err(0, alloc::format!("the corner radius must be finite and > 0, got {}", Plain(radius)));
        }
        let mut dirs = Vec::with_capacity(points.len() - 1);
        let mut lens = Vec::with_capacity(points.len() - 1);
        for (i, w) in points.windows(2).enumerate() {
            let d = w[1] - w[0];
            let len = d.length();
            if len < 1e-9 {
                return err(i + 1, alloc::format!("duplicates point {i}"));
            }
            dirs.push(libm::atan2(d.y, d.x));
            lens.push(len);
        }
        // Turn angle and tangent length at each interior vertex.
        let mut turns = alloc::vec![0.0; points.len()];
        let mut tangents = alloc::vec![0.0; points.len()];
        for i in 1..points.len() - 1 {
            let turn = wrap(dirs[i] - dirs[i - 1]);
            if libm::fabs(turn) > core::f64::consts::PI - 1e-6 {
                return err(i, String::from("the path turns back on itself here"));
            }
            turns[i] = turn;
            tangents[i] = radius * libm::tan(0.5 * libm::fabs(turn));
        }
        for i in 0..lens.len() {
            let need = tangents[i] + tangents[i + 1];
            if need > lens[i] + 1e-12 {
                return err(
                    i + 1,
                    alloc::format!(
                        "segment from point {i} is {} m long but rounding its corners with radius {} m needs {} m",
                        Fixed(lens[i], 3),
                        Fixed(radius, 3),
                        Fixed(need, 3)
                    ),
                );
            }
        }
        let mut segments = Vec::new();
        let mut heading = dirs[0];
        let mut pose = Pose { position: points[0], heading };
        for i in 0..lens.len() {
            let straight = lens[i] - tangents[i] - tangents[i + 1];
            if straight > 1e-12 {
                let seg = Segment { start: pose, length: straight, curvature: 0.0 };
                pose = seg.pose_at(straight);
                segments.push(seg);
            }
            let turn = turns[i + 1];
            if turn != 0.0 {
                let seg = Segment {
                    start: pose,
                    length: radius * libm::fabs(turn),
                    curvature: libm::copysign(1.0 / radius, turn),
                };
                heading += turn;
                pose = seg.pose_at(seg.length);
                pose.heading = heading;
                segments.push(seg);
            }
        }
        let mut starts = Vec::with_capacity(segments.len());
        let mut acc = 0.0;
        for seg in &segments {
            starts.push(acc);
            acc += seg.length;
        }
        Ok(Path { segments, starts, corner_radius: Some(radius) })
    }

    /// Total arc length (m); infinite for an arc or line.
    pub fn length(&self) -> f64 {
        match (self.starts.last(), self.segments.last()) {
            (Some(s), Some(seg)) => s + seg.length,
            _ => 0.0,
        }
    }

    /// The corner radius (m) of a path made by [`Path::waypoints`]; `None` for an arc or line.
    pub fn corner_radius(&self) -> Option<f64> {
        self.corner_radius
    }

    /// The start pose of the path (m, rad).
    pub fn start(&self) -> Pose {
        self.segments[0].start
    }

    /// The segments, in order.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// Largest |curvature| along the path (1/m).
    pub fn max_abs_curvature(&self) -> f64 {
        self.segments.iter().fold(0.0, |m, s| f64::max(m, libm::fabs(s.curvature)))
    }

    /// The first arc length (m) after `s` where the curvature may jump: the start of the
    /// next segment (a fillet's start or end), or the end of a finite path (where the
    /// reference stops). `None` on an arc or a line, and past the end.
    pub fn next_break(&self, s: f64) -> Option<f64> {
        let total = self.length();
        self.starts.iter().skip(1).copied().chain(total.is_finite().then_some(total)).find(|&b| b > s)
    }

    /// Pose and curvature at arc length `s` (m), clamped to `[0, length]`.
    pub fn at(&self, s: f64) -> PathPoint {
        let (seg, along, at_end) = self.locate(s);
        PathPoint { pose: seg.pose_at(along), curvature: if at_end { 0.0 } else { seg.curvature }, at_end }
    }

    /// The curvature (1/m) at arc length `s` (m) and whether `s` is at the end, as
    /// [`Path::at`] gives them, without the pose.
    pub fn curvature_at(&self, s: f64) -> (f64, bool) {
        let (seg, _, at_end) = self.locate(s);
        (if at_end { 0.0 } else { seg.curvature }, at_end)
    }

    /// The segment at arc length `s` (clamped), the length along it, and whether `s` is at
    /// the end of the path.
    fn locate(&self, s: f64) -> (&Segment, f64, bool) {
        let total = self.length();
        let s = clamp(s, 0.0, total);
        let i = match self.starts.binary_search_by(|a| a.total_cmp(&s)) {
            Ok(i) => i,
            Err(i) => i.saturating_sub(1),
        };
        (&self.segments[i.min(self.segments.len() - 1)], s - self.starts[i], s >= total)
    }

    /// Points along the path every `step` metres up to `max_len` (m), for drawing. An
    /// endless arc stops after one turn, which it then retraces: an hour's reference drawn
    /// in full was 69 dashed loops on top of each other (Fig. 6), whose rasterizing held a
    /// page for 100 ms and more.
    pub fn polyline(&self, step: f64, max_len: f64) -> Vec<DVec2> {
        let turn = match self.segments.as_slice() {
            [arc] if arc.curvature != 0.0 && arc.length.is_infinite() => {
                core::f64::consts::TAU / libm::fabs(arc.curvature)
            }
            _ => f64::INFINITY,
        };
        let end = self.length().min(max_len).min(turn);
        let n = clamp(libm::ceil(end / step), 1.0, 100_000.0) as usize;
        (0..=n).map(|k| self.at(end * k as f64 / n as f64).pose.position).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn an_arc_is_drawn_once_round_a_line_to_its_length() {
        let arc = Path::arc(Pose::new(0.0, 0.0, 0.0), -2.0);
        let pts = arc.polyline(0.01, 432.0);
        let turn = PI; // 2 pi / |kappa|
        assert_eq!(pts.len(), libm::ceil(turn / 0.01) as usize + 1);
        assert!(pts.last().unwrap().length() < 1e-9, "back at the start after one turn");
        let line = Path::line(Pose::new(0.0, 0.0, 0.0)).polyline(0.5, 10.0);
        assert_eq!((line.len(), line.last().unwrap().x), (21, 10.0));
        let short = Path::arc(Pose::new(0.0, 0.0, 0.0), 1.0).polyline(0.01, 1.0);
        assert!((short.last().unwrap().length() - 2.0 * (0.5f64).sin()).abs() < 1e-12, "a part of a turn as asked");
    }

    #[test]
    fn unit_arc_returns_to_start_after_one_turn() {
        let p = Path::arc(Pose::new(0.0, 0.0, 0.0), 1.0);
        let q = p.at(2.0 * PI).pose;
        assert!(q.position.length() < 1e-12);
        assert!((q.heading - 2.0 * PI).abs() < 1e-12);
        let top = p.at(PI).pose.position;
        assert!((top - DVec2::new(0.0, 2.0)).length() < 1e-12);
    }

    #[test]
    fn the_next_break_is_a_corner_s_ends_or_the_path_s_end() {
        let pts = [DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0), DVec2::new(2.0, 2.0)];
        let p = Path::waypoints(&pts, 0.5).expect("valid");
        let (fillet, total) = (0.5 * PI / 2.0, p.length());
        assert_eq!(p.next_break(0.0), Some(1.5));
        assert_eq!(p.next_break(1.5), Some(1.5 + fillet), "strictly after s");
        assert_eq!(p.next_break(2.0), Some(1.5 + fillet));
        assert_eq!(p.next_break(1.5 + fillet), Some(total));
        assert_eq!(p.next_break(total), None);
        assert_eq!(Path::arc(Pose::new(0.0, 0.0, 0.0), 1.0).next_break(0.0), None);
        assert_eq!(Path::line(Pose::new(0.0, 0.0, 0.0)).next_break(3.0), None);
    }

    #[test]
    fn waypoint_corner_is_rounded_tangentially() {
        let pts = [DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0), DVec2::new(2.0, 2.0)];
        let p = Path::waypoints(&pts, 0.5).expect("valid");
        assert_eq!(p.segments().len(), 3);
        let expected = 1.5 + 0.5 * PI / 2.0 + 1.5;
        assert!((p.length() - expected).abs() < 1e-12);
        let end = p.at(p.length());
        assert!((end.pose.position - pts[2]).length() < 1e-12);
        assert!((end.pose.heading - PI / 2.0).abs() < 1e-12);
        assert!(end.at_end);
        assert_eq!(p.max_abs_curvature(), 2.0);
    }

    #[test]
    fn waypoints_reject_duplicates_short_segments_and_reversal() {
        let d = |x, y| DVec2::new(x, y);
        assert_eq!(Path::waypoints(&[d(0.0, 0.0)], 0.5).unwrap_err().index, 0);
        assert_eq!(Path::waypoints(&[d(0.0, 0.0), d(0.0, 0.0)], 0.5).unwrap_err().index, 1);
        assert_eq!(Path::waypoints(&[d(0.0, 0.0), d(1.0, 0.0), d(0.0, 0.0)], 0.5).unwrap_err().index, 1);
        let short = Path::waypoints(&[d(0.0, 0.0), d(0.2, 0.0), d(0.2, 0.2)], 0.5).unwrap_err();
        assert!(short.message.contains("needs"), "{}", short.message);
    }
}
