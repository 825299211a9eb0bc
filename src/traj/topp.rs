//! Time-optimal path parameterisation by reachability analysis (TOPP-RA;
//! Pham and Pham, "A new approach to time-optimal path parameterization
//! based on reachability analysis", IEEE T-RO 2018).
//!
//! A geometric path q(s), s from 0 to its length, is given on a grid
//! s₀ < s₁ < … < s_N by each joint's derivatives q′(sᵢ) and q″(sᵢ). Along it
//! the joints move as q̇ = q′ ṡ and q̈ = q″ ṡ² + q′ s̈. With x = ṡ² (the squared
//! path speed) and u = s̈ (the path acceleration, constant on each interval,
//! so xᵢ₊₁ = xᵢ + 2Δᵢuᵢ), every limit is linear in (u, x):
//!
//! - speed: |q′ₖ| √x ≤ vₖ, i.e. x ≤ (vₖ / |q′ₖ|)²;
//! - acceleration: |q′ₖ u + q″ₖ x| ≤ aₖ, held at both ends of the interval
//!   (at sᵢ₊₁ with x + 2Δu: the "first-order interpolation" of the paper), so
//!   that a joint whose q′ changes along the interval is held at both.
//!
//! The **backward pass** computes the controllable sets Kᵢ = [0, kᵢ]: the
//! squared speeds at sᵢ from which the path can still be brought to rest at
//! its end (K_N = {0}). Each kᵢ is a linear programme in two variables, solved
//! exactly by eliminating u (Fourier–Motzkin: every pair of a lower and an
//! upper bound on u gives one bound on x); x = 0, u = 0 is always feasible, so
//! every set holds 0. The **forward pass** starts at rest and takes at each
//! stage the largest u that keeps the next speed in the next controllable set:
//! the greedy choice, which the paper proves time-optimal on the grid.
//!
//! Between grid points the path acceleration is constant, so the time of an
//! interval is 2Δ / (√xᵢ + √xᵢ₊₁) and the position inside it a parabola in
//! time: [`Law::at`] is exact. The limits hold at the grid points; between
//! them the caller keeps a margin and checks (see `traj::timing`).

use super::profile::Limits;

/// The derivatives of every joint with respect to the path parameter, at one
/// grid point: q′ and q″.
#[derive(Clone, Debug, PartialEq)]
pub struct Derivatives {
    pub d1: Vec<f64>,
    pub d2: Vec<f64>,
}

impl Derivatives {
    /// The joints' velocities and accelerations where the path parameter
    /// moves at `sd` and accelerates at `sdd`: q̇ = q′ṡ, q̈ = q″ṡ² + q′s̈.
    pub fn along(&self, sd: f64, sdd: f64) -> (Vec<f64>, Vec<f64>) {
        let v = self.d1.iter().map(|p| p * sd).collect();
        let a = self
            .d1
            .iter()
            .zip(&self.d2)
            .map(|(p, pp)| pp * sd * sd + p * sdd)
            .collect();
        (v, a)
    }
}

/// One grid point: its path parameter, and the derivatives of the path on
/// its two sides (the same on a smooth path; a path whose curvature jumps
/// there, where a blend meets a straight leg, has two).
#[derive(Clone, Debug, PartialEq)]
pub struct GridPoint {
    pub s: f64,
    pub left: Derivatives,
    pub right: Derivatives,
}

impl GridPoint {
    /// A point of a smooth path.
    pub fn smooth(s: f64, d1: Vec<f64>, d2: Vec<f64>) -> GridPoint {
        let d = Derivatives { d1, d2 };
        GridPoint {
            s,
            left: d.clone(),
            right: d,
        }
    }
}

/// The fastest timing of a path: the squared path speed xᵢ at each grid point
/// and the path acceleration uᵢ on each interval, from rest to rest.
#[derive(Clone, Debug, PartialEq)]
pub struct Law {
    s: Vec<f64>,
    x: Vec<f64>,
    u: Vec<f64>,
    /// The time at each grid point, from 0.
    t: Vec<f64>,
    /// ∫₀^tᵢ s dt at each grid point (for [`Filtered`]).
    area: Vec<f64>,
}

/// A constraint α u + β x ≤ γ.
#[derive(Clone, Copy, Debug)]
struct Half {
    alpha: f64,
    beta: f64,
    gamma: f64,
}

/// Below this |q′| a joint does not bound the path speed (rad or m per unit of s).
const FLAT: f64 = 1e-12;

/// The constraints of stage i on (u, x): the joints' limits at both ends of
/// the interval, and x ≥ 0.
fn stage(a: &GridPoint, b: &GridPoint, limits: &[Limits], out: &mut Vec<Half>) {
    out.clear();
    let delta = b.s - a.s;
    for (k, l) in limits.iter().enumerate() {
        let (p, pp) = (a.right.d1[k], a.right.d2[k]);
        if p.abs() > FLAT {
            let v2 = (l.v / p) * (l.v / p);
            out.push(Half {
                alpha: 0.0,
                beta: 1.0,
                gamma: v2,
            });
        }
        // At the start: q′ u + q″ x.
        out.push(Half {
            alpha: p,
            beta: pp,
            gamma: l.a,
        });
        out.push(Half {
            alpha: -p,
            beta: -pp,
            gamma: l.a,
        });
        // At the end: q′ u + q″ (x + 2Δu).
        let (p, pp) = (b.left.d1[k], b.left.d2[k]);
        out.push(Half {
            alpha: p + 2.0 * delta * pp,
            beta: pp,
            gamma: l.a,
        });
        out.push(Half {
            alpha: -(p + 2.0 * delta * pp),
            beta: -pp,
            gamma: l.a,
        });
    }
    out.push(Half {
        alpha: 0.0,
        beta: -1.0,
        gamma: 0.0,
    });
}

/// The largest x of the constraints and `next`: x + 2Δu ∈ [0, next].
fn controllable(halves: &[Half], delta: f64, next: f64) -> f64 {
    let mut all: Vec<Half> = halves.to_vec();
    all.push(Half {
        alpha: 2.0 * delta,
        beta: 1.0,
        gamma: next,
    });
    all.push(Half {
        alpha: -2.0 * delta,
        beta: -1.0,
        gamma: 0.0,
    });
    let mut best = f64::INFINITY;
    for p in &all {
        if p.alpha.abs() <= f64::MIN_POSITIVE {
            if p.beta > 0.0 {
                best = best.min(p.gamma / p.beta);
            }
            continue;
        }
        if p.alpha > 0.0 {
            continue;
        }
        // p bounds u from below, q from above: eliminate u.
        for q in all.iter().filter(|q| q.alpha > f64::MIN_POSITIVE) {
            let c = q.alpha * p.beta - p.alpha * q.beta;
            let d = q.alpha * p.gamma - p.alpha * q.gamma;
            if c > 0.0 {
                best = best.min(d / c);
            }
        }
    }
    best.max(0.0)
}

/// The range of u the constraints leave at `x`, with x + 2Δu ∈ [0, next].
fn accelerations(halves: &[Half], x: f64, delta: f64, next: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (-x / (2.0 * delta), (next - x) / (2.0 * delta));
    for h in halves {
        if h.alpha > f64::MIN_POSITIVE {
            hi = hi.min((h.gamma - h.beta * x) / h.alpha);
        } else if h.alpha < -f64::MIN_POSITIVE {
            lo = lo.max((h.gamma - h.beta * x) / h.alpha);
        }
    }
    (lo, hi)
}

impl Law {
    /// The time-optimal timing of the path on `grid` under `limits` (speed and
    /// acceleration; a jerk limit is not held here), from rest to rest; `None`
    /// when the path cannot be travelled (a point where the speed must be 0,
    /// or a grid of fewer than two points).
    pub fn new(grid: &[GridPoint], limits: &[Limits]) -> Option<Law> {
        let n = grid.len();
        if n < 2 {
            return None;
        }
        let mut halves = Vec::new();
        // Backward: the controllable sets [0, k_i].
        let mut k = vec![0.0; n];
        for i in (0..n - 1).rev() {
            stage(&grid[i], &grid[i + 1], limits, &mut halves);
            let delta = grid[i + 1].s - grid[i].s;
            if delta <= 0.0 {
                return None;
            }
            k[i] = controllable(&halves, delta, k[i + 1]);
        }
        // Forward: the largest acceleration that stays controllable.
        let mut x = vec![0.0; n];
        let mut u = vec![0.0; n - 1];
        for i in 0..n - 1 {
            stage(&grid[i], &grid[i + 1], limits, &mut halves);
            let delta = grid[i + 1].s - grid[i].s;
            let (lo, hi) = accelerations(&halves, x[i], delta, k[i + 1]);
            // Rounding can leave the range empty by a hair: keep inside the next set.
            let ui = hi.max(lo.min(hi));
            let next = (x[i] + 2.0 * delta * ui).clamp(0.0, k[i + 1]);
            u[i] = (next - x[i]) / (2.0 * delta);
            x[i + 1] = next;
        }
        // K_N = {0}: the forward pass ends at rest (this only removes rounding).
        x[n - 1] = 0.0;
        u[n - 2] = -x[n - 2] / (2.0 * (grid[n - 1].s - grid[n - 2].s));
        let s: Vec<f64> = grid.iter().map(|g| g.s).collect();
        let mut t = vec![0.0; n];
        let mut area = vec![0.0; n];
        for i in 0..n - 1 {
            let (a, b) = (x[i].sqrt(), x[i + 1].sqrt());
            if a + b <= 0.0 {
                return None;
            }
            let dt = 2.0 * (s[i + 1] - s[i]) / (a + b);
            if !dt.is_finite() {
                return None;
            }
            t[i + 1] = t[i] + dt;
            area[i + 1] = area[i] + s[i] * dt + a * dt * dt / 2.0 + u[i] * dt * dt * dt / 6.0;
        }
        Some(Law { s, x, u, t, area })
    }

    pub fn duration(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }

    /// The interval that time `t` falls in, and the time into it.
    fn interval(&self, t: f64) -> (usize, f64) {
        let i = self
            .t
            .partition_point(|&ti| ti <= t)
            .saturating_sub(1)
            .min(self.u.len().saturating_sub(1));
        (i, t - self.t[i])
    }

    /// The path parameter, speed and acceleration at time `t` (clamped to the
    /// ends: at rest before the start and after the end).
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        if t <= 0.0 {
            return (self.s[0], 0.0, 0.0);
        }
        if t >= self.duration() {
            return (self.s[self.s.len() - 1], 0.0, 0.0);
        }
        let (i, tau) = self.interval(t);
        let v0 = self.x[i].sqrt();
        let s = self.s[i] + v0 * tau + self.u[i] * tau * tau / 2.0;
        let v = (v0 + self.u[i] * tau).max(0.0);
        (s.clamp(self.s[i], self.s[i + 1]), v, self.u[i])
    }

    /// ∫₀ᵗ s dt (s held at its ends outside the motion).
    fn area(&self, t: f64) -> f64 {
        if t <= 0.0 {
            return self.s[0] * t;
        }
        let total = self.duration();
        if t >= total {
            return self.area[self.area.len() - 1] + self.s[self.s.len() - 1] * (t - total);
        }
        let (i, tau) = self.interval(t);
        let v0 = self.x[i].sqrt();
        self.area[i] + self.s[i] * tau + v0 * tau * tau / 2.0 + self.u[i] * tau * tau * tau / 6.0
    }

    /// The fastest the path parameter goes.
    pub fn peak_speed(&self) -> f64 {
        self.x.iter().fold(0.0f64, |m, &x| m.max(x)).sqrt()
    }

    /// The largest |s̈|.
    pub fn peak_acceleration(&self) -> f64 {
        self.u.iter().fold(0.0f64, |m, &u| m.max(u.abs()))
    }
}

/// A [`Law`] smoothed by a moving average of width `tau` (a rectangular FIR
/// filter on the path parameter; Biagiotti and Melchiorri, "FIR filters for
/// online trajectory planning with time- and frequency-domain
/// specifications", 2012): s̃(t) = (1/τ) ∫ s over [t − τ, t]. Its speed is
/// the mean of the law's over the window, its acceleration the difference of
/// the law's speeds over τ, its jerk the difference of the law's
/// accelerations over τ, at most 2 max|s̈| / τ: a jerk-limited motion of the
/// same path, τ longer.
#[derive(Clone, Debug, PartialEq)]
pub struct Filtered {
    pub law: Law,
    pub tau: f64,
}

impl Filtered {
    pub fn duration(&self) -> f64 {
        self.law.duration() + self.tau
    }

    /// Path parameter, speed and acceleration at time `t`.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let tau = self.tau;
        if tau <= 0.0 {
            return self.law.at(t);
        }
        let t = t.clamp(0.0, self.duration());
        let s = (self.law.area(t) - self.law.area(t - tau)) / tau;
        let (s1, v1, _) = self.law.at(t);
        let (s0, v0, _) = self.law.at(t - tau);
        let lo = self.law.s[0];
        let hi = self.law.s[self.law.s.len() - 1];
        (s.clamp(lo, hi), (s1 - s0) / tau, (v1 - v0) / tau)
    }

    /// The fastest the path parameter goes (no more than the law's).
    pub fn peak_speed(&self) -> f64 {
        self.law.peak_speed()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn straight(length: f64, n: usize, dq: &[f64]) -> Vec<GridPoint> {
        (0..=n)
            .map(|i| {
                GridPoint::smooth(
                    length * i as f64 / n as f64,
                    dq.to_vec(),
                    vec![0.0; dq.len()],
                )
            })
            .collect()
    }

    #[test]
    fn a_straight_joint_leg_is_the_trapezoid() {
        // One joint, q = s: v 2, a 4 over 3 → T = d/v + v/a = 2 s.
        let limits = [Limits {
            v: 2.0,
            a: 4.0,
            j: None,
        }];
        let law = Law::new(&straight(3.0, 3000, &[1.0]), &limits).unwrap();
        assert!((law.duration() - 2.0).abs() < 2e-3, "{}", law.duration());
        // A triangle: 0.25 → 2√(d/a) = 0.5 s.
        let law = Law::new(&straight(0.25, 1000, &[1.0]), &limits).unwrap();
        assert!((law.duration() - 0.5).abs() < 1e-3, "{}", law.duration());
        // The ends at rest, the middle at full speed.
        assert_eq!(law.at(0.0).1, 0.0);
        assert_eq!(law.at(law.duration()).0, 0.25);
    }

    #[test]
    fn the_slowest_joint_bounds_a_coordinated_leg() {
        // q = (s, 2s): the second joint's limits bind, v 1 and a 2 along s.
        let l = Limits {
            v: 2.0,
            a: 4.0,
            j: None,
        };
        let law = Law::new(&straight(3.0, 3000, &[1.0, 2.0]), &[l, l]).unwrap();
        // d/v + v/a = 3 + 0.5.
        assert!((law.duration() - 3.5).abs() < 3e-3, "{}", law.duration());
    }

    #[test]
    fn a_filtered_law_ends_where_the_law_does_and_tau_later() {
        let l = Limits {
            v: 2.0,
            a: 4.0,
            j: None,
        };
        let law = Law::new(&straight(3.0, 300, &[1.0]), &[l]).unwrap();
        let f = Filtered {
            law: law.clone(),
            tau: 0.1,
        };
        assert!((f.duration() - law.duration() - 0.1).abs() < 1e-12);
        let (s, v, a) = f.at(f.duration());
        assert!((s - 3.0).abs() < 1e-9 && v.abs() < 1e-9 && a.abs() < 1e-9);
        assert_eq!(f.at(0.0), (0.0, 0.0, 0.0));
        // Its jerk, by differences, is at most 2 max|s̈| / τ.
        let h = 1e-4;
        let bound = 2.0 * law.peak_acceleration() / 0.1;
        let mut t = 0.0;
        while t < f.duration() - h {
            let j = (f.at(t + h).2 - f.at(t).2) / h;
            assert!(j.abs() <= bound * 1.001, "jerk {j} at {t}");
            t += 0.003;
        }
    }
}
