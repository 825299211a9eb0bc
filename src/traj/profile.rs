//! Time-optimal rest-to-rest motion of one joint, in closed form.
//!
//! Under velocity and acceleration limits the profile is a trapezoid (or a
//! triangle); with a jerk limit too, a seven-phase S-curve. The minimum
//! duration is closed form; a joint that must take longer (to finish with the
//! slowest joint of its segment) keeps its acceleration and jerk and cruises
//! slower, the cruise speed found in closed form (trapezoid) or by bisection
//! of a monotone function (S-curve).

/// The limits of one joint (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    pub v: f64,
    pub a: f64,
    pub j: Option<f64>,
}

impl Limits {
    /// The same limits scaled by `k` (velocity k, acceleration k², jerk k³),
    /// which stretches every motion in time by 1/k.
    pub fn scaled(self, k: f64) -> Limits {
        Limits {
            v: self.v * k,
            a: self.a * k * k,
            j: self.j.map(|j| j * k * k * k),
        }
    }
}

/// One phase of constant jerk, starting at acceleration `a0`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Phase {
    duration: f64,
    a0: f64,
    jerk: f64,
}

/// A rest-to-rest motion over a distance, as phases of constant jerk.
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    /// +1 or −1: the direction of the motion.
    sign: f64,
    phases: Vec<Phase>,
    /// Time, position and velocity at the start of each phase.
    starts: Vec<(f64, f64, f64)>,
    duration: f64,
    distance: f64,
}

/// The time to accelerate from rest to `v` (and, by symmetry, the distance
/// covered meanwhile is `v · t / 2`).
fn accel_time(v: f64, l: &Limits) -> f64 {
    match l.j {
        None => v / l.a,
        Some(j) if v >= l.a * l.a / j => v / l.a + l.a / j,
        Some(j) => 2.0 * (v / j).sqrt(),
    }
}

/// The highest speed reachable over `d` with no cruise.
fn no_cruise_speed(d: f64, l: &Limits) -> f64 {
    match l.j {
        None => (l.a * d).sqrt(),
        Some(j) => {
            let triangular = (d * d * j / 4.0).cbrt();
            if triangular <= l.a * l.a / j {
                triangular
            } else {
                let b = l.a * l.a / j;
                0.5 * (-b + (b * b + 4.0 * l.a * d).sqrt())
            }
        }
    }
}

/// The minimum time to move `d ≥ 0` from rest to rest.
pub fn min_time(d: f64, l: &Limits) -> f64 {
    if d <= 0.0 {
        return 0.0;
    }
    let v = l.v.min(no_cruise_speed(d, l));
    accel_time(v, l) + d / v
}

impl Profile {
    /// The motion over `distance` (signed) in exactly `duration`, which must
    /// be at least [`min_time`] of `|distance|`.
    pub fn new(distance: f64, duration: f64, l: &Limits) -> Profile {
        let d = distance.abs();
        let sign = if distance < 0.0 { -1.0 } else { 1.0 };
        if d <= 0.0 || duration <= 0.0 {
            return Profile::rest(distance, duration.max(0.0));
        }
        let peak = l.v.min(no_cruise_speed(d, l));
        // The cruise speed that makes the motion last `duration`.
        let v = match l.j {
            None => {
                // d = v (T − v/a): the smaller root.
                let (a, t) = (l.a, duration);
                let disc = (a * a * t * t - 4.0 * a * d).max(0.0);
                ((a * t - disc.sqrt()) / 2.0).min(peak)
            }
            Some(_) => {
                // T(v) = accel_time(v) + d/v decreases on (0, peak]: bisect.
                let (mut lo, mut hi) = (0.0, peak);
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if mid <= 0.0 || accel_time(mid, l) + d / mid > duration {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                hi
            }
        };
        let t_acc = accel_time(v, l);
        let cruise = (duration - 2.0 * t_acc).max(0.0);
        let phases = match l.j {
            None => vec![
                Phase {
                    duration: t_acc,
                    a0: l.a,
                    jerk: 0.0,
                },
                Phase {
                    duration: cruise,
                    a0: 0.0,
                    jerk: 0.0,
                },
                Phase {
                    duration: t_acc,
                    a0: -l.a,
                    jerk: 0.0,
                },
            ],
            Some(j) => {
                let a_peak = l.a.min((v * j).sqrt());
                let t_j = a_peak / j;
                let t_a = (t_acc - 2.0 * t_j).max(0.0);
                vec![
                    Phase {
                        duration: t_j,
                        a0: 0.0,
                        jerk: j,
                    },
                    Phase {
                        duration: t_a,
                        a0: a_peak,
                        jerk: 0.0,
                    },
                    Phase {
                        duration: t_j,
                        a0: a_peak,
                        jerk: -j,
                    },
                    Phase {
                        duration: cruise,
                        a0: 0.0,
                        jerk: 0.0,
                    },
                    Phase {
                        duration: t_j,
                        a0: 0.0,
                        jerk: -j,
                    },
                    Phase {
                        duration: t_a,
                        a0: -a_peak,
                        jerk: 0.0,
                    },
                    Phase {
                        duration: t_j,
                        a0: -a_peak,
                        jerk: j,
                    },
                ]
            }
        };
        let mut starts = Vec::with_capacity(phases.len());
        let (mut t, mut s, mut vel) = (0.0, 0.0, 0.0);
        for p in &phases {
            starts.push((t, s, vel));
            let tau = p.duration;
            s += vel * tau + p.a0 * tau * tau / 2.0 + p.jerk * tau * tau * tau / 6.0;
            vel += p.a0 * tau + p.jerk * tau * tau / 2.0;
            t += tau;
        }
        Profile {
            sign,
            phases,
            starts,
            duration,
            distance,
        }
    }

    /// Standing still for `duration` (a distance of zero, or a dwell).
    fn rest(distance: f64, duration: f64) -> Profile {
        Profile {
            sign: 1.0,
            phases: Vec::new(),
            starts: Vec::new(),
            duration,
            distance: if distance == 0.0 { 0.0 } else { distance },
        }
    }

    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The highest speed of the motion: it is reached where a phase ends
    /// (the acceleration changes sign only there).
    pub fn peak_speed(&self) -> f64 {
        self.starts
            .iter()
            .map(|&(_, _, v)| v.abs())
            .chain(
                self.phases
                    .last()
                    .zip(self.starts.last())
                    .map(|(p, &(t0, _, v0))| {
                        let tau = self.duration - t0;
                        (v0 + p.a0 * tau + p.jerk * tau * tau / 2.0).abs()
                    }),
            )
            .fold(0.0, f64::max)
    }

    /// Position (from the start), velocity and acceleration at time `t`.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        if self.phases.is_empty() {
            return (
                if t >= self.duration {
                    self.distance
                } else {
                    0.0
                },
                0.0,
                0.0,
            );
        }
        if t >= self.duration {
            return (self.distance, 0.0, 0.0);
        }
        let t = t.max(0.0);
        let i = self
            .starts
            .partition_point(|(t0, _, _)| *t0 <= t)
            .saturating_sub(1);
        let (t0, s0, v0) = self.starts[i];
        let p = self.phases[i];
        let tau = t - t0;
        let s = s0 + v0 * tau + p.a0 * tau * tau / 2.0 + p.jerk * tau * tau * tau / 6.0;
        let v = v0 + p.a0 * tau + p.jerk * tau * tau / 2.0;
        let a = p.a0 + p.jerk * tau;
        (self.sign * s, self.sign * v, self.sign * a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const L: Limits = Limits {
        v: 2.0,
        a: 4.0,
        j: None,
    };

    #[test]
    fn trapezoid_and_triangle_minimum_times() {
        // Long move: accelerate 0.5 s over 0.5, cruise, decelerate: T = d/v + v/a.
        assert!((min_time(3.0, &L) - 2.0).abs() < 1e-15);
        // Short move: a triangle, T = 2√(d/a).
        assert!((min_time(0.25, &L) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn a_profile_ends_where_it_should_when_it_should() {
        for (d, extra) in [(3.0, 0.0), (3.0, 0.7), (-0.25, 0.0), (0.01, 2.0)] {
            let t = min_time(f64::abs(d), &L) + extra;
            let p = Profile::new(d, t, &L);
            let (s, v, _) = p.at(t - 1e-12);
            assert!(
                (s - d).abs() < 1e-9 && v.abs() < 1e-9,
                "d {d} extra {extra}: s {s} v {v}"
            );
        }
    }

    #[test]
    fn s_curve_respects_jerk_and_ends_at_rest() {
        let l = Limits {
            v: 1.0,
            a: 2.0,
            j: Some(10.0),
        };
        for d in [0.01, 0.3, 2.0] {
            let t = min_time(d, &l);
            let p = Profile::new(d, t, &l);
            let (s, v, a) = p.at(t - 1e-12);
            assert!(
                (s - d).abs() < 1e-9 && v.abs() < 1e-9 && a.abs() < 1e-6,
                "{d}: {s} {v} {a}"
            );
            let stretched = Profile::new(d, t * 1.5, &l);
            let (s, v, _) = stretched.at(t * 1.5 - 1e-12);
            assert!(
                (s - d).abs() < 1e-9 && v.abs() < 1e-9,
                "{d} stretched: {s} {v}"
            );
        }
    }
}
