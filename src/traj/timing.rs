//! The timing of a geometric path: time-optimal along it under the joints'
//! limits ([`super::topp`]), jerk-limited by a moving average when the joints have a
//! `jmax`, checked densely before it is taken, and the old bound of the whole
//! path by its worst point ([`Profile`]) where neither can be had.

use super::profile::{Limits, Profile, min_time};
use super::topp::{Derivatives, Filtered, GridPoint, Law};

/// How a path's parameter moves in time, from rest to rest.
#[derive(Clone, Debug, PartialEq)]
pub enum Timing {
    /// A rest-to-rest profile of the whole length under one speed,
    /// acceleration and jerk bound (the worst point's).
    Profile(Profile),
    /// Time-optimal under the joints' speed and acceleration limits (TOPP-RA).
    Optimal(Law),
    /// The time-optimal law smoothed to hold the joints' jerk limits.
    Smoothed(Filtered),
}

impl Timing {
    pub fn duration(&self) -> f64 {
        match self {
            Timing::Profile(p) => p.duration(),
            Timing::Optimal(l) => l.duration(),
            Timing::Smoothed(f) => f.duration(),
        }
    }

    /// The path parameter (from 0), its speed and its acceleration at `t`.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        match self {
            Timing::Profile(p) => p.at(t),
            Timing::Optimal(l) => l.at(t),
            Timing::Smoothed(f) => f.at(t),
        }
    }

    /// The fastest the path parameter goes.
    pub fn peak_speed(&self) -> f64 {
        match self {
            Timing::Profile(p) => p.peak_speed(),
            Timing::Optimal(l) => l.peak_speed(),
            Timing::Smoothed(f) => f.peak_speed(),
        }
    }

    /// The method's name: `profile`, `topp-ra` or `topp-ra+fir`.
    pub fn method(&self) -> &'static str {
        match self {
            Timing::Profile(_) => "profile",
            Timing::Optimal(_) => "topp-ra",
            Timing::Smoothed(_) => "topp-ra+fir",
        }
    }
}

/// Which side of a grid point a derivative is taken on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

/// A geometric path as the timing sees it: its joints' first and second
/// derivatives with respect to its parameter.
pub trait Shape {
    /// q′(s) and q″(s), on `side` of s where the second derivative jumps.
    fn derivatives(&self, s: f64, side: Side) -> Derivatives;
}

/// The fraction of each limit the optimal law is computed under: what lies
/// between the grid points, where the limits are not held exactly.
const MARGIN_V: f64 = 0.998;
const MARGIN_A: f64 = 0.995;
/// The share of a joint's jerk limit given to the path's own jerk (the rest
/// to the curvature terms q‴ṡ³ + 3q″ṡs̈).
const JERK_SHARE: f64 = 0.5;
/// How many times the margins are tightened before giving up.
const TRIES: usize = 8;

/// The fastest timing of `shape` on the grid `points` (its parameter values,
/// increasing, from 0), under `limits`: time-optimal under the speed and
/// acceleration limits, and smoothed for the jerk limits where a joint has
/// one; every limit checked at least 8 times per grid interval (every
/// 0.25 ms at most) from the exact law and the shape's derivatives. `None`
/// when no timing passes the check.
pub fn fastest(shape: &dyn Shape, points: &[f64], limits: &[Limits]) -> Option<Timing> {
    let grid: Vec<GridPoint> = points
        .iter()
        .map(|&s| GridPoint {
            s,
            left: shape.derivatives(s, Side::Left),
            right: shape.derivatives(s, Side::Right),
        })
        .collect();
    let jerk = limits.iter().any(|l| l.j.is_some());
    let (mut mv, mut ma, mut stretch) = (MARGIN_V, MARGIN_A, 1.0);
    for _ in 0..TRIES {
        let scaled: Vec<Limits> = limits
            .iter()
            .map(|l| Limits {
                v: l.v * mv,
                a: l.a * ma,
                j: l.j,
            })
            .collect();
        let law = Law::new(&grid, &scaled)?;
        let timing = if jerk {
            let tau = window(shape, limits, &law) * stretch;
            Timing::Smoothed(Filtered { law, tau })
        } else {
            Timing::Optimal(law)
        };
        let worst = check(shape, &timing, limits, grid.len());
        if worst.v <= 1.0 && worst.a <= 1.0 && worst.j <= 1.0 {
            return Some(timing);
        }
        if worst.v > 1.0 {
            mv /= worst.v * 1.002;
        }
        if worst.a > 1.0 {
            ma /= worst.a * 1.002;
        }
        if worst.j > 1.0 {
            stretch *= worst.j * 1.05;
        }
    }
    None
}

/// The window of the moving average: the path's jerk, (s̈(t) − s̈(t − τ)) / τ,
/// within its share of what the joints allow where the path is at t and at
/// t − τ (each joint's jerk limit over its |q′| there), found by iterating
/// τ ← max over t of |s̈(t) − s̈(t − τ)| / (the allowed jerk), from the
/// largest change of s̈ between two of 2 001 instants along the law.
fn window(shape: &dyn Shape, limits: &[Limits], law: &Law) -> f64 {
    let allowed = |s: f64| {
        let d = shape.derivatives(s, Side::Right);
        limits
            .iter()
            .zip(&d.d1)
            .filter_map(|(l, p)| {
                l.j.filter(|_| p.abs() > 1e-12)
                    .map(|j| JERK_SHARE * j / p.abs())
            })
            .fold(f64::INFINITY, f64::min)
    };
    let total = law.duration();
    let count = 2000;
    let times: Vec<f64> = (0..=count)
        .map(|i| total * i as f64 / count as f64)
        .collect();
    let mut tau = 1e-3f64;
    for &t in &times {
        let (s, _, u) = law.at(t);
        let (_, _, before) = law.at(t - total / count as f64);
        tau = tau.max((u - before).abs() / allowed(s));
    }
    for _ in 0..8 {
        let mut need = 1e-3f64;
        // t over the whole smoothed motion, [0, T + τ].
        for t in times.iter().copied().chain(times.iter().map(|t| t + tau)) {
            let (s1, _, u1) = law.at(t);
            let (s0, _, u0) = law.at(t - tau);
            need = need.max((u1 - u0).abs() / allowed(s1).min(allowed(s0)));
        }
        if need <= tau * 1.001 {
            break;
        }
        tau = need;
    }
    if tau.is_finite() { tau } else { 1e-3 }
}

/// The worst ratio of each kind of value to its limit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Worst {
    pub v: f64,
    pub a: f64,
    pub j: f64,
}

/// The joints' velocity and acceleration along `shape` timed by `timing`, at `t`.
fn state(shape: &dyn Shape, timing: &Timing, t: f64) -> (Vec<f64>, Vec<f64>) {
    let (s, sd, sdd) = timing.at(t);
    shape.derivatives(s, Side::Right).along(sd, sdd)
}

/// The worst ratios to the limits of the joints' velocity, acceleration and
/// (where limited) jerk, on a time grid of at least 8 points per grid
/// interval and at most 0.25 ms apart; the jerk by central differences of
/// the acceleration.
pub fn check(shape: &dyn Shape, timing: &Timing, limits: &[Limits], intervals: usize) -> Worst {
    let total = timing.duration();
    let count = (8 * intervals)
        .max((total / 2.5e-4).ceil() as usize)
        .max(16);
    let h = total / count as f64;
    let jerk = limits.iter().any(|l| l.j.is_some());
    let mut worst = Worst::default();
    for i in 0..=count {
        let t = i as f64 * h;
        let (v, a) = state(shape, timing, t);
        for (k, l) in limits.iter().enumerate() {
            worst.v = worst.v.max(v[k].abs() / l.v);
            worst.a = worst.a.max(a[k].abs() / l.a);
        }
        if jerk && i > 0 && i < count {
            let (_, before) = state(shape, timing, t - h / 2.0);
            let (_, after) = state(shape, timing, t + h / 2.0);
            for (k, l) in limits.iter().enumerate() {
                if let Some(jm) = l.j {
                    worst.j = worst.j.max(((after[k] - before[k]) / h).abs() / jm);
                }
            }
        }
    }
    worst
}

/// The grid of a path of `length`: `n` intervals, evenly spaced.
pub fn even(length: f64, n: usize) -> Vec<f64> {
    let n = n.max(1);
    (0..=n).map(|i| length * i as f64 / n as f64).collect()
}

/// The timing of `shape` under one bound for its whole length: the joints'
/// limits over the largest |q′| and |q″| on the grid (with 5 % kept for what
/// the grid misses, 10 % of the jerk), a rest-to-rest [`Profile`] of the
/// length. Slower than [`fastest`], and always found.
pub fn bounded(shape: &dyn Shape, points: &[f64], limits: &[Limits]) -> Timing {
    let n = limits.len();
    let (mut dq, mut ddq) = (vec![0.0f64; n], vec![0.0f64; n]);
    for &s in points {
        for side in [Side::Left, Side::Right] {
            let d = shape.derivatives(s, side);
            for k in 0..n {
                dq[k] = dq[k].max(d.d1[k].abs());
                ddq[k] = ddq[k].max(d.d2[k].abs());
            }
        }
    }
    let l = worst_bound(limits, &dq, &ddq);
    let length = points.last().copied().unwrap_or(0.0);
    Timing::Profile(Profile::new(length, min_time(length, &l), &l))
}

/// The faster of [`fastest`] and [`bounded`]: the time-optimal law, unless
/// none passes the check or (smoothed for jerk, which may cost more than
/// the worst point's bound on a path whose speed limit changes sharply) it
/// is slower.
pub fn time(shape: &dyn Shape, points: &[f64], limits: &[Limits]) -> Timing {
    let safe = bounded(shape, points, limits);
    match fastest(shape, points, limits) {
        Some(t) if t.duration() <= safe.duration() => t,
        _ => safe,
    }
}

/// The limits of a path parameter along which the joints' derivatives are
/// at most `dq` and `ddq`: the joints' limits over them.
fn worst_bound(limits: &[Limits], dq: &[f64], ddq: &[f64]) -> Limits {
    let mut v = f64::INFINITY;
    let mut j = f64::INFINITY;
    for (k, l) in limits.iter().enumerate() {
        if dq[k] > 1e-12 {
            v = v.min(0.95 * l.v / dq[k]);
            if let Some(jm) = l.j {
                j = j.min(0.9 * jm / dq[k]);
            }
        }
    }
    // Curvature eats into the acceleration budget: a_j ≥ |q''| v² + |q'| a.
    let a = loop {
        let mut a = f64::INFINITY;
        for (k, l) in limits.iter().enumerate() {
            if dq[k] > 1e-12 {
                a = a.min((0.95 * l.a - ddq[k] * v * v) / dq[k]);
            }
        }
        if a > 0.0 || !v.is_finite() {
            break a;
        }
        v *= 0.5;
    };
    Limits {
        v: if v.is_finite() { v } else { 1.0 },
        a: if a.is_finite() && a > 0.0 { a } else { 1.0 },
        j: j.is_finite().then_some(j),
    }
}

/// A path given by joint values at evenly spaced parameters (a straight
/// line's nodes, solved every millimetre at most): its derivatives by
/// differences of the nodes (second order, one-sided at the ends),
/// interpolated linearly between them.
pub struct Nodes {
    h: f64,
    d1: Vec<Vec<f64>>,
    d2: Vec<Vec<f64>>,
}

impl Nodes {
    /// The nodes of a path of `length`, the first at 0 and the last at the end.
    pub fn new(nodes: &[Vec<f64>], length: f64) -> Nodes {
        let m = nodes.len();
        let n = nodes.first().map_or(0, Vec::len);
        let h = length / (m.max(2) - 1) as f64;
        let q = |i: usize, k: usize| nodes[i.min(m - 1)][k];
        let mut d1 = vec![vec![0.0; n]; m];
        let mut d2 = vec![vec![0.0; n]; m];
        if m >= 4 {
            for k in 0..n {
                for i in 0..m {
                    let (a, b) = if i == 0 {
                        (
                            (-3.0 * q(0, k) + 4.0 * q(1, k) - q(2, k)) / (2.0 * h),
                            (2.0 * q(0, k) - 5.0 * q(1, k) + 4.0 * q(2, k) - q(3, k)) / (h * h),
                        )
                    } else if i == m - 1 {
                        (
                            (3.0 * q(i, k) - 4.0 * q(i - 1, k) + q(i - 2, k)) / (2.0 * h),
                            (2.0 * q(i, k) - 5.0 * q(i - 1, k) + 4.0 * q(i - 2, k) - q(i - 3, k))
                                / (h * h),
                        )
                    } else {
                        (
                            (q(i + 1, k) - q(i - 1, k)) / (2.0 * h),
                            (q(i + 1, k) - 2.0 * q(i, k) + q(i - 1, k)) / (h * h),
                        )
                    };
                    d1[i][k] = a;
                    d2[i][k] = b;
                }
            }
        } else if m >= 2 {
            for k in 0..n {
                let slope = (q(m - 1, k) - q(0, k)) / length.max(1e-12);
                for row in &mut d1 {
                    row[k] = slope;
                }
            }
        }
        Nodes { h, d1, d2 }
    }

    /// The grid a line is timed on: its nodes, and at least 100 intervals.
    pub fn grid(&self, length: f64) -> Vec<f64> {
        even(length, (self.d1.len().saturating_sub(1)).max(100))
    }
}

impl Shape for Nodes {
    fn derivatives(&self, s: f64, _: Side) -> Derivatives {
        let m = self.d1.len();
        let x = (s / self.h).clamp(0.0, (m - 1) as f64);
        let i = (x.floor() as usize).min(m.saturating_sub(2));
        let w = x - i as f64;
        let mix = |v: &[Vec<f64>]| -> Vec<f64> {
            v[i].iter()
                .zip(&v[(i + 1).min(m - 1)])
                .map(|(a, b)| a + w * (b - a))
                .collect()
        };
        Derivatives {
            d1: mix(&self.d1),
            d2: mix(&self.d2),
        }
    }
}
