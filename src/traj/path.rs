//! Geometric paths in joint space: straight legs between waypoints, each
//! corner rounded by a blend, parameterised by their length in joint space
//! (so |q′| = 1 along a leg). A blend is a quintic Bézier curve from a point
//! δ before the corner on the leg in to a point δ after it on the leg out,
//! its control points on the two legs (¹⁄₅ and ²⁄₅ of the way in from each
//! end): it leaves and joins the legs with their direction, the same speed
//! and no curvature, so q′ and q″ are continuous along the whole path (and a
//! jerk-limited timing meets no jump of acceleration where a blend begins).
//! A corner with δ = 0 is a stop: the path is cut there into pieces, each
//! timed from rest to rest.

use super::profile::Limits;
use super::timing::{self, Shape, Side, Timing};
use super::topp::Derivatives;

/// One piece of a path.
#[derive(Clone, Debug, PartialEq)]
enum Piece {
    /// From `from` along the unit `dir` for `length`.
    Straight {
        from: Vec<f64>,
        dir: Vec<f64>,
        length: f64,
    },
    /// The quintic Bézier curve of control points `p`, of parameter length
    /// `length` (2δ).
    Blend { p: [Vec<f64>; 6], length: f64 },
}

/// A path through waypoints in joint space, its corners rounded.
#[derive(Clone, Debug, PartialEq)]
pub struct JointPath {
    pieces: Vec<Piece>,
    /// The parameter where each piece starts, and where the last ends.
    starts: Vec<f64>,
    /// The parameter at each of the points after the first: the end of the
    /// path, or the middle of the corner's blend (a repeated point's, the
    /// point it repeats).
    marks: Vec<f64>,
}

const BINOMIAL5: [f64; 6] = [1.0, 5.0, 10.0, 10.0, 5.0, 1.0];

fn sub(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x - y).collect()
}

/// The distance between two points of joint space.
pub(crate) fn distance(a: &[f64], b: &[f64]) -> f64 {
    norm(&sub(a, b))
}

fn norm(a: &[f64]) -> f64 {
    a.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn offset(q: &[f64], dir: &[f64], d: f64) -> Vec<f64> {
    q.iter().zip(dir).map(|(q, u)| q + d * u).collect()
}

impl JointPath {
    /// The path through `points` (at least two), the corner at `points[i]`
    /// (0 < i < n − 1) cut `deltas[i − 1]` along each leg (at most half of
    /// either leg; 0: a sharp corner, where the path stops). Repeated points
    /// are dropped.
    pub fn new(points: &[Vec<f64>], deltas: &[f64]) -> JointPath {
        let mut pts: Vec<&Vec<f64>> = Vec::new();
        let mut cuts: Vec<f64> = Vec::new();
        // The kept point each of `points` is (a repeated one, the one before).
        let mut kept: Vec<usize> = Vec::with_capacity(points.len());
        for (i, p) in points.iter().enumerate() {
            if pts.last().is_some_and(|q| norm(&sub(p, q)) < 1e-12) {
                kept.push(pts.len() - 1);
                continue;
            }
            kept.push(pts.len());
            // The cut of the corner at this point (none at the ends).
            let cut = i.checked_sub(1).and_then(|j| deltas.get(j));
            cuts.push(cut.copied().unwrap_or(0.0));
            pts.push(p);
        }
        let legs: Vec<(Vec<f64>, f64)> = pts
            .windows(2)
            .map(|w| {
                let d = sub(w[1], w[0]);
                let l = norm(&d);
                (d.iter().map(|x| x / l).collect(), l)
            })
            .collect();
        let corner = |j: usize| -> f64 {
            // The corner at pts[j], between legs j − 1 and j.
            if j == 0 || j >= legs.len() {
                return 0.0;
            }
            let asked = cuts.get(j).copied().unwrap_or(0.0).max(0.0);
            asked.min(0.5 * legs[j - 1].1).min(0.5 * legs[j].1)
        };
        let mut pieces = Vec::new();
        let mut marks = Vec::new();
        let mut s = 0.0;
        let mut starts = vec![0.0];
        for (j, (dir, length)) in legs.iter().enumerate() {
            let (din, dout) = (corner(j), corner(j + 1));
            let from = offset(pts[j], dir, din);
            let straight = length - din - dout;
            if straight > 0.0 {
                pieces.push(Piece::Straight {
                    from,
                    dir: dir.clone(),
                    length: straight,
                });
                s += straight;
                starts.push(s);
            }
            if dout > 0.0 {
                let corner = pts[j + 1];
                let next = &legs[j + 1].0;
                let p = [
                    offset(corner, dir, -dout),
                    offset(corner, dir, -0.6 * dout),
                    offset(corner, dir, -0.2 * dout),
                    offset(corner, next, 0.2 * dout),
                    offset(corner, next, 0.6 * dout),
                    offset(corner, next, dout),
                ];
                pieces.push(Piece::Blend {
                    p,
                    length: 2.0 * dout,
                });
                marks.push(s + dout);
                s += 2.0 * dout;
                starts.push(s);
            } else {
                marks.push(s);
            }
        }
        // One mark per point after the first: a repeated point's is the one
        // it repeats (0 for the start).
        let marks = kept
            .iter()
            .skip(1)
            .map(|&j| j.checked_sub(1).map_or(0.0, |m| marks[m]))
            .collect();
        JointPath {
            pieces,
            starts,
            marks,
        }
    }

    /// The path through `points`, each corner cut `fraction` (at most ½)
    /// of the shorter leg at it.
    pub fn rounded(points: &[Vec<f64>], fraction: f64) -> JointPath {
        let deltas: Vec<f64> = points
            .windows(3)
            .map(|w| {
                fraction.clamp(0.0, 0.5) * norm(&sub(&w[1], &w[0])).min(norm(&sub(&w[2], &w[1])))
            })
            .collect();
        JointPath::new(points, &deltas)
    }

    /// The path's length in joint space.
    pub fn length(&self) -> f64 {
        self.starts.last().copied().unwrap_or(0.0)
    }

    /// The parameter at each of the points after the first (the middle of
    /// its blend at a rounded corner; a repeated point's, the point it
    /// repeats), one per point given.
    pub fn marks(&self) -> &[f64] {
        &self.marks
    }

    /// The parameters where the path must stop: its ends and its sharp corners.
    pub fn stops(&self) -> Vec<f64> {
        let mut out = vec![0.0];
        for (i, w) in self.pieces.windows(2).enumerate() {
            if let (Piece::Straight { dir: a, .. }, Piece::Straight { dir: b, .. }) = (&w[0], &w[1])
                && norm(&sub(a, b)) > 1e-12
            {
                out.push(self.starts[i + 1]);
            }
        }
        out.push(self.length());
        out
    }

    /// The piece at `s` and the parameter into it; at a boundary, the piece
    /// before it (`Left`) or after it (`Right`).
    fn piece(&self, s: f64, side: Side) -> (&Piece, f64) {
        let n = self.pieces.len();
        let i = match side {
            Side::Right => self.starts.partition_point(|&a| a <= s),
            Side::Left => self.starts.partition_point(|&a| a < s),
        }
        .saturating_sub(1)
        .min(n - 1);
        (&self.pieces[i], s - self.starts[i])
    }

    /// The joint values at `s`.
    pub fn at(&self, s: f64) -> Vec<f64> {
        self.evaluate(s.clamp(0.0, self.length()), Side::Right).0
    }

    /// q, q′ and q″ at `s`.
    fn evaluate(&self, s: f64, side: Side) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let (piece, local) = self.piece(s, side);
        match piece {
            Piece::Straight { from, dir, length } => {
                let l = local.clamp(0.0, *length);
                (offset(from, dir, l), dir.clone(), vec![0.0; dir.len()])
            }
            Piece::Blend { p, length } => {
                let w = (local / length).clamp(0.0, 1.0);
                let n = p[0].len();
                let (mut q, mut d1, mut d2) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
                let v = 1.0 - w;
                for (i, pi) in p.iter().enumerate() {
                    let b = BINOMIAL5[i] * v.powi(5 - i as i32) * w.powi(i as i32);
                    for k in 0..n {
                        q[k] += b * pi[k];
                    }
                }
                // B′ = 5 Σ C(4,i) v^(4−i) wⁱ (Pᵢ₊₁ − Pᵢ), B″ = 20 Σ C(3,i) … Δ²Pᵢ.
                const B4: [f64; 5] = [1.0, 4.0, 6.0, 4.0, 1.0];
                const B3: [f64; 4] = [1.0, 3.0, 3.0, 1.0];
                for i in 0..5 {
                    let b = 5.0 * B4[i] * v.powi(4 - i as i32) * w.powi(i as i32) / length;
                    for k in 0..n {
                        d1[k] += b * (p[i + 1][k] - p[i][k]);
                    }
                }
                for i in 0..4 {
                    let b =
                        20.0 * B3[i] * v.powi(3 - i as i32) * w.powi(i as i32) / (length * length);
                    for k in 0..n {
                        d2[k] += b * (p[i + 2][k] - 2.0 * p[i + 1][k] + p[i][k]);
                    }
                }
                (q, d1, d2)
            }
        }
    }

    /// The grid a stretch [a, b] of the path is timed on: `per_piece`
    /// intervals along each straight piece and each blend in it, the pieces' ends
    /// among them; from 0 (the stretch's start).
    pub fn grid(&self, a: f64, b: f64, per_piece: usize) -> Vec<f64> {
        let mut out = vec![0.0];
        for i in 0..self.pieces.len() {
            let (lo, hi) = (self.starts[i].max(a), self.starts[i + 1].min(b));
            if hi <= lo {
                continue;
            }
            for k in 1..=per_piece {
                out.push(lo - a + (hi - lo) * k as f64 / per_piece as f64);
            }
        }
        out
    }
}

/// A stretch [start, start + length] of a path, as the timing sees it (its
/// parameter from 0).
pub struct Stretch<'a> {
    pub path: &'a JointPath,
    pub start: f64,
}

impl Shape for Stretch<'_> {
    fn derivatives(&self, s: f64, side: Side) -> Derivatives {
        let (_, d1, d2) = self.path.evaluate(self.start + s, side);
        Derivatives { d1, d2 }
    }
}

impl JointPath {
    /// q, q′ and q″ at `s` (the piece after a boundary).
    pub fn derivatives(&self, s: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        self.evaluate(s.clamp(0.0, self.length()), Side::Right)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_blend_joins_its_legs_with_their_direction_and_no_curvature() {
        let pts = vec![vec![0.0, 0.0], vec![1.0, 0.0], vec![1.0, 1.0]];
        let path = JointPath::new(&pts, &[0.2]);
        // 0.8 straight, the 0.4 blend, 0.8 straight.
        assert!((path.length() - 2.0).abs() < 1e-12);
        assert_eq!(path.marks(), &[1.0, 2.0]);
        for s in [0.8, 1.2] {
            let (_, l1, l2) = path.evaluate(s, Side::Left);
            let (_, r1, r2) = path.evaluate(s, Side::Right);
            for k in 0..2 {
                assert!((l1[k] - r1[k]).abs() < 1e-12, "q′ at {s}");
                assert!((l2[k] - r2[k]).abs() < 1e-9, "q″ at {s}");
            }
        }
        // The blend stays within the corner's square, near the corner.
        let mid = path.at(1.0);
        assert!(mid[0] < 1.0 && mid[0] > 0.8 && mid[1] > 0.0 && mid[1] < 0.2);
        // Its q′ matches a difference of q.
        let h = 1e-6;
        let (_, d1, _) = path.evaluate(1.1, Side::Right);
        let (a, b) = (path.at(1.1 - h), path.at(1.1 + h));
        for k in 0..2 {
            assert!(((b[k] - a[k]) / (2.0 * h) - d1[k]).abs() < 1e-6);
        }
    }

    #[test]
    fn a_repeated_point_keeps_its_mark() {
        let pts = vec![vec![0.0], vec![0.0], vec![1.0], vec![1.0], vec![3.0]];
        let path = JointPath::new(&pts, &[0.0, 0.0, 0.0]);
        assert_eq!(path.marks(), &[0.0, 1.0, 1.0, 3.0]);
    }

    #[test]
    fn a_sharp_corner_is_a_stop() {
        let pts = vec![vec![0.0], vec![1.0], vec![0.0]];
        let path = JointPath::new(&pts, &[0.0]);
        assert_eq!(path.stops(), vec![0.0, 1.0, 2.0]);
    }
}

/// A joint path timed: each stretch between two stops from rest to rest,
/// time-optimal along it ([`timing::time`]).
#[derive(Clone, Debug, PartialEq)]
pub struct TimedPath {
    pub path: JointPath,
    /// Each stretch: the parameter and the time it starts at, and its timing.
    stretches: Vec<(f64, f64, Timing)>,
}

/// Intervals of the timing grid along each piece of a joint path.
pub const PER_PIECE: usize = 100;

impl TimedPath {
    /// The path timed under `limits`.
    pub fn new(path: JointPath, limits: &[Limits]) -> TimedPath {
        let stops = path.stops();
        let mut stretches = Vec::with_capacity(stops.len());
        let mut t = 0.0;
        for w in stops.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b <= a {
                continue;
            }
            let grid = path.grid(a, b, PER_PIECE);
            let shape = Stretch {
                path: &path,
                start: a,
            };
            let timing = timing::time(&shape, &grid, limits);
            let d = timing.duration();
            stretches.push((a, t, timing));
            t += d;
        }
        TimedPath { path, stretches }
    }

    pub fn duration(&self) -> f64 {
        self.stretches
            .last()
            .map_or(0.0, |(_, t, timing)| t + timing.duration())
    }

    /// The stretch at time `t`.
    fn stretch(&self, t: f64) -> Option<&(f64, f64, Timing)> {
        let i = self
            .stretches
            .partition_point(|(_, t0, _)| *t0 <= t)
            .saturating_sub(1);
        self.stretches.get(i)
    }

    /// The path parameter, its speed and acceleration at `t`.
    fn parameter(&self, t: f64) -> (f64, f64, f64) {
        match self.stretch(t) {
            Some((s0, t0, timing)) => {
                let (s, v, a) = timing.at(t - t0);
                (s0 + s, v, a)
            }
            None => (0.0, 0.0, 0.0),
        }
    }

    /// Joint values, velocities and accelerations at `t`.
    pub fn state(&self, t: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let (s, sd, sdd) = self.parameter(t);
        let (q, d1, d2) = self.path.derivatives(s);
        let (v, a) = Derivatives { d1, d2 }.along(sd, sdd);
        (q, v, a)
    }

    /// Joint values at `t`.
    pub fn positions(&self, t: f64) -> Vec<f64> {
        self.path.at(self.parameter(t).0)
    }

    /// The time the path parameter reaches `s` (it never goes back).
    pub fn time_at(&self, s: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, self.duration());
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if self.parameter(mid).0 < s {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        hi
    }

    /// The fastest each joint goes between `t0` and `t1`, an upper bound:
    /// the steepest |q′| of the pieces there (a blend's by the convex hull of
    /// its derivative's control points) times the parameter's top speed.
    pub fn peak_speeds(&self, t0: f64, t1: f64) -> Vec<f64> {
        let (a, b) = (self.parameter(t0).0, self.parameter(t1).0);
        let top = self
            .stretches
            .iter()
            .map(|(_, _, t)| t.peak_speed())
            .fold(0.0, f64::max);
        let n = self.path.at(0.0).len();
        let mut out = vec![0.0f64; n];
        for (i, piece) in self.path.pieces.iter().enumerate() {
            if self.path.starts[i + 1] < a || self.path.starts[i] > b {
                continue;
            }
            for k in 0..n {
                let steepest = match piece {
                    Piece::Straight { dir, .. } => dir[k].abs(),
                    Piece::Blend { p, length } => {
                        p.windows(2)
                            .map(|w| (w[1][k] - w[0][k]).abs())
                            .fold(0.0, f64::max)
                            * 5.0
                            / length
                    }
                };
                out[k] = out[k].max(steepest * top);
            }
        }
        out
    }
}
