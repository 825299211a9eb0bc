//! Phase 6: trajectories. A program lowered to segments of joint motion, each
//! rest to rest, all joints synchronized, time-optimal under the joints'
//! limits; sampled at a controller rate.

pub mod collide;
pub(crate) mod error;
pub mod lower;
pub mod path;
pub mod profile;
pub mod rrt;
pub mod solve;
pub mod steps;
pub mod timing;
pub mod topp;
pub mod validate;

pub use error::KinError;
pub use lower::lower;
pub use validate::Samples;

use crate::kin::{self, Frame};
use crate::sema::model::Robot;
use profile::{Limits, Profile};

/// How a segment moves the joints.
#[derive(Clone, Debug)]
pub enum Motion {
    /// Every joint from `from` to `to` along its own profile, all of the same duration.
    Joint { profiles: Vec<Profile> },
    /// The tool along a straight line from `from` to `to`, timed by a
    /// profile of the distance travelled; `nodes` are the joint values at
    /// most every millimetre along it (the branch each sample is solved on).
    Linear(Box<Line>),
    /// Standing still (the gripper closing or opening).
    Dwell,
    /// A path planned around an obstacle: straight legs in joint space,
    /// each from rest to rest.
    Planned(Vec<Leg>),
    /// A stretch of a timed joint path (a move through blended via points,
    /// which its steps share): from `start` into the path's time.
    Path {
        timed: std::sync::Arc<path::TimedPath>,
        start: f64,
    },
}

/// A straight leg of a planned path: the joints move from `from` to `to` in
/// proportion, `profile` the fraction covered (0 to 1), time-optimal under
/// every joint's limits.
#[derive(Clone, Debug)]
pub struct Leg {
    pub from: Vec<f64>,
    pub to: Vec<f64>,
    pub profile: Profile,
}

impl Leg {
    /// The leg from `from` to `to`, as fast as the joints' `limits` allow.
    pub fn new(from: &[f64], to: &[f64], limits: &[Limits]) -> Leg {
        let mut l = Limits {
            v: f64::INFINITY,
            a: f64::INFINITY,
            j: None,
        };
        for ((a, b), lim) in from.iter().zip(to).zip(limits) {
            let d = (b - a).abs();
            if d > 0.0 {
                l.v = l.v.min(lim.v / d);
                l.a = l.a.min(lim.a / d);
                if let Some(j) = lim.j {
                    l.j = Some(l.j.map_or(j / d, |k: f64| k.min(j / d)));
                }
            }
        }
        if !l.v.is_finite() {
            l = Limits {
                v: 1.0,
                a: 1.0,
                j: None,
            };
        }
        let duration = profile::min_time(1.0, &l);
        Leg {
            from: from.to_vec(),
            to: to.to_vec(),
            profile: Profile::new(1.0, duration, &l),
        }
    }

    /// Joint values, velocities and accelerations at local time `t`.
    fn state(&self, t: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let (s, v, a) = self.profile.at(t);
        let d = self.from.iter().zip(&self.to).map(|(a, b)| b - a);
        (
            self.from
                .iter()
                .zip(d.clone())
                .map(|(q, d)| q + s * d)
                .collect(),
            d.clone().map(|d| v * d).collect(),
            d.map(|d| a * d).collect(),
        )
    }
}

/// The leg of a planned path at local time `t`, and the time into it.
fn leg_at(legs: &[Leg], t: f64) -> Option<(&Leg, f64)> {
    let mut start = 0.0;
    for (i, leg) in legs.iter().enumerate() {
        let end = start + leg.profile.duration();
        if t < end || i + 1 == legs.len() {
            return Some((leg, t - start));
        }
        start = end;
    }
    None
}

/// A straight line of the tool, timed by the distance travelled along it
/// (time-optimal under the joints' limits, [`timing`]); `nodes` are the
/// joint values at most every millimetre along it (the branch each sample is
/// solved on).
#[derive(Clone, Debug)]
pub struct Line {
    pub from: Frame,
    pub to: Frame,
    pub timing: timing::Timing,
    pub nodes: Vec<Vec<f64>>,
}

impl Line {
    /// The distance the tool travels.
    pub fn length(&self) -> f64 {
        (self.to.translation.vector - self.from.translation.vector).norm()
    }
}

/// One segment of the trajectory.
#[derive(Clone, Debug)]
pub struct Segment {
    pub motion: Motion,
    pub from: Vec<f64>,
    pub to: Vec<f64>,
    pub duration: f64,
    /// Whether the gripper is closed at the end of the segment: its commanded
    /// state during it (closed in the grasp dwell, open in the release dwell).
    pub closed: bool,
    /// The step it moves (its index in [`Trajectory::steps`]).
    pub step: usize,
}

/// A compiled program: its motion steps and the segments that move them
/// (a step of no motion has none).
#[derive(Clone, Debug)]
pub struct Trajectory {
    /// Shared: the lowering of a program's tasks one at a time makes many.
    pub robot: std::sync::Arc<Robot>,
    pub steps: Vec<steps::Step>,
    pub segments: Vec<Segment>,
}

/// The time a task takes, and each activity in it.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskTime {
    /// The task's label (`home` for the return home) and index.
    pub label: String,
    pub task: Option<usize>,
    pub total: f64,
    /// Seconds of each of [`steps::Activity::ALL`].
    pub activities: [f64; 5],
}

/// One sample of the trajectory.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub time: f64,
    pub positions: Vec<f64>,
    pub velocities: Vec<f64>,
    pub accelerations: Vec<f64>,
    pub closed: bool,
    /// The task's label (`home` for the return home) and the step's, e.g.
    /// `pick P1: descend`.
    pub task: String,
    pub step: String,
    /// The segment it falls in (its index in [`Trajectory::segments`]).
    pub segment: usize,
}

impl Trajectory {
    pub fn duration(&self) -> f64 {
        self.segments.iter().map(|s| s.duration).sum()
    }

    /// The step a segment moves.
    pub fn step_of(&self, segment: &Segment) -> &steps::Step {
        &self.steps[segment.step]
    }

    /// The step a sample falls in.
    pub fn step_at(&self, sample: &Sample) -> &steps::Step {
        self.step_of(&self.segments[sample.segment])
    }

    /// The cycle time of each task, in order: `(label, seconds)`.
    pub fn task_times(&self) -> Vec<(String, f64)> {
        self.breakdown()
            .into_iter()
            .map(|t| (t.label, t.total))
            .collect()
    }

    /// The time of each task, in order, and of each activity in it (in the
    /// order of [`steps::Activity::ALL`]).
    pub fn breakdown(&self) -> Vec<TaskTime> {
        let mut out: Vec<TaskTime> = Vec::new();
        for s in &self.segments {
            let step = self.step_of(s);
            let k = steps::Activity::ALL
                .iter()
                .position(|a| *a == step.kind.activity())
                .unwrap_or(0);
            if out.last().is_none_or(|t| t.label != step.task_label) {
                out.push(TaskTime {
                    label: step.task_label.clone(),
                    task: step.task,
                    total: 0.0,
                    activities: [0.0; 5],
                });
            }
            if let Some(t) = out.last_mut() {
                t.total += s.duration;
                t.activities[k] += s.duration;
            }
        }
        out
    }

    /// Joint values, velocities and accelerations of segment `i` at local time `t`.
    pub fn state(&self, i: usize, t: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let s = &self.segments[i];
        let n = s.from.len();
        match &s.motion {
            Motion::Dwell => (s.from.clone(), vec![0.0; n], vec![0.0; n]),
            Motion::Planned(legs) => leg_at(legs, t).map_or_else(
                || (s.from.clone(), vec![0.0; n], vec![0.0; n]),
                |(leg, t)| leg.state(t),
            ),
            Motion::Path { timed, start } => timed.state(start + t),
            Motion::Joint { profiles } => {
                let mut q = Vec::with_capacity(n);
                let mut qd = Vec::with_capacity(n);
                let mut qdd = Vec::with_capacity(n);
                for (k, p) in profiles.iter().enumerate() {
                    let (d, v, a) = p.at(t);
                    q.push(s.from[k] + d);
                    qd.push(v);
                    qdd.push(a);
                }
                (q, qd, qdd)
            }
            Motion::Linear(line) => {
                let length = line.length();
                let at = |u: f64| self.on_line(s, line, u);
                let (u, ud, udd) = line.timing.at(t);
                // dq/du and d²q/du² by central differences along the line,
                // the stencil kept inside it near its ends; a step of 0.1 mm
                // (or a thousandth of the line) keeps rounding out of q''.
                let h = (length / 1000.0).max(1e-4).min(length / 4.0);
                let c = u.clamp(h, (length - h).max(h));
                let (q0, qm, qp) = (at(u), at(c - h), at(c + h));
                let qc = at(c);
                let d = topp::Derivatives {
                    d1: (0..n).map(|k| (qp[k] - qm[k]) / (2.0 * h)).collect(),
                    d2: (0..n)
                        .map(|k| (qp[k] - 2.0 * qc[k] + qm[k]) / (h * h))
                        .collect(),
                };
                let (qd, qdd) = d.along(ud, udd);
                (q0, qd, qdd)
            }
        }
    }

    /// Joint values of segment `i` at local time `t` (what [`Trajectory::state`]
    /// gives first, alone).
    pub fn positions(&self, i: usize, t: f64) -> Vec<f64> {
        let s = &self.segments[i];
        match &s.motion {
            Motion::Dwell => s.from.clone(),
            Motion::Planned(legs) => {
                leg_at(legs, t).map_or_else(|| s.from.clone(), |(l, t)| l.state(t).0)
            }
            Motion::Path { timed, start } => timed.positions(start + t),
            Motion::Joint { profiles } => profiles
                .iter()
                .zip(&s.from)
                .map(|(p, q)| q + p.at(t).0)
                .collect(),
            Motion::Linear(line) => self.on_line(s, line, line.timing.at(t).0),
        }
    }

    /// The joint values `u` along a segment's line.
    fn on_line(&self, s: &Segment, line: &Line, u: f64) -> Vec<f64> {
        let length = line.length();
        let f = if length > 0.0 {
            (u / length).clamp(0.0, 1.0)
        } else {
            1.0
        };
        // The thesis robot's closed form is continuous along a line: its seed
        // only picks θ1's and the roll's turn, and the segment's start has
        // always picked it.
        let seed = match self.robot.kind {
            crate::sema::model::RobotKind::Cylindrical { .. } => s.from.clone(),
            _ => node_at(&line.nodes, f),
        };
        kin::inverse(&self.robot, &solve::along(&line.from, &line.to, f), &seed).unwrap_or(seed)
    }

    /// The number of samples at `rate` Hz (see [`Trajectory::samples`]),
    /// without computing them.
    pub fn sample_count(&self, rate: f64) -> u64 {
        let (count, tail) = self.sample_grid(rate);
        count + 1 + u64::from(tail)
    }

    /// The sample grid at `rate` Hz: the last index `count` of the times
    /// `i / rate`, and whether the end itself follows as one more sample.
    fn sample_grid(&self, rate: f64) -> (u64, bool) {
        let total = self.duration();
        let step = 1.0 / rate;
        let count = (total / step).floor() as u64;
        (count, total - count as f64 * step > 1e-9)
    }

    /// Samples at `rate` Hz from 0 to the end, the last sample at the end
    /// exactly; times strictly increase. Computed one at a time, as they are
    /// consumed: a trajectory file is written in memory independent of its
    /// length. Each is checked by [`validate::Validator`] before it is
    /// yielded; the first that breaks a joint's limits is yielded as the
    /// error, and the samples end there.
    pub fn samples(&self, rate: f64) -> Samples<'_> {
        Samples::new(self.grid(rate), self)
    }

    /// The samples at `rate` Hz, unchecked: for the validator alone.
    fn grid(&self, rate: f64) -> Grid<'_> {
        let (count, tail) = self.sample_grid(rate);
        Grid {
            trajectory: self,
            step: 1.0 / rate,
            next: 0,
            count,
            tail,
            segment: 0,
            start: 0.0,
        }
    }

    /// Check every sample at `rate` Hz, keeping none: the number of samples,
    /// or the first violation.
    pub fn validate(&self, rate: f64) -> Result<u64, Box<KinError>> {
        let mut count = 0;
        for sample in self.samples(rate) {
            sample?;
            count += 1;
        }
        Ok(count)
    }

    /// `rate`, or a lower one at which the cycle has at most
    /// [`PICTURE_SAMPLES`] samples: what a picture of a long cycle is drawn at.
    pub fn picture_rate(&self, rate: f64) -> f64 {
        rate.min(PICTURE_SAMPLES / self.duration().max(1e-9))
    }

    /// Every sample at `rate` Hz, collected (for the pictures and the
    /// tests), or the first that fails the validator.
    pub fn sample(&self, rate: f64) -> Result<Vec<Sample>, Box<KinError>> {
        self.samples(rate).collect()
    }
}

/// The samples of a trajectory, in time order, unchecked: what
/// [`Samples`] checks (see [`Trajectory::samples`]).
pub(crate) struct Grid<'a> {
    trajectory: &'a Trajectory,
    step: f64,
    /// The index of the next sample on the grid `i * step`.
    next: u64,
    count: u64,
    /// The end of the cycle is one more sample, after the grid.
    tail: bool,
    /// The segment of the last sample and its start time.
    segment: usize,
    start: f64,
}

impl Iterator for Grid<'_> {
    type Item = Sample;

    fn next(&mut self) -> Option<Sample> {
        let t = if self.next <= self.count {
            self.next as f64 * self.step
        } else if self.tail && self.next == self.count + 1 {
            self.trajectory.duration()
        } else {
            return None;
        };
        self.next += 1;
        let segments = &self.trajectory.segments;
        while self.segment + 1 < segments.len() && t >= self.start + segments[self.segment].duration
        {
            self.start += segments[self.segment].duration;
            self.segment += 1;
        }
        let s = segments.get(self.segment)?;
        let step = self.trajectory.step_of(s);
        let (positions, velocities, accelerations) =
            self.trajectory.state(self.segment, t - self.start);
        Some(Sample {
            time: t,
            positions,
            velocities,
            accelerations,
            closed: s.closed,
            task: step.task_label.clone(),
            step: step.label.clone(),
            segment: self.segment,
        })
    }
}

/// The most samples a trajectory file holds.
pub const MAX_SAMPLES: u64 = 10_000_000;

/// The most samples a picture draws (a joint plot, an animation).
pub const PICTURE_SAMPLES: f64 = 100_000.0;

impl Trajectory {
    /// The number of samples at `rate` Hz, or why a file of them is refused
    /// (more than [`MAX_SAMPLES`]); `span` is the program's.
    pub fn samples_within_limit(
        &self,
        rate: f64,
        span: crate::syntax::Span,
    ) -> Result<u64, Box<KinError>> {
        let samples = self.sample_count(rate);
        if samples <= MAX_SAMPLES {
            return Ok(samples);
        }
        Err(Box::new(KinError::TooManySamples {
            cycle: format!("{:.3} s", self.duration()),
            rate: format!("{rate}"),
            samples,
            limit: MAX_SAMPLES,
            span,
        }))
    }
}

/// The limits of each joint of a robot, scaled by `k`.
pub fn joint_limits(robot: &Robot, k: f64) -> Vec<Limits> {
    robot
        .joints
        .iter()
        .map(|j| {
            Limits {
                v: j.vmax,
                a: j.amax,
                j: j.jmax,
            }
            .scaled(k)
        })
        .collect()
}

/// The joint values a fraction `f` along a line's nodes, interpolated
/// between the two nearest: the seed a sample there is solved from.
fn node_at(nodes: &[Vec<f64>], f: f64) -> Vec<f64> {
    let last = nodes.len().saturating_sub(1);
    let x = f * last as f64;
    let i = (x.floor() as usize).min(last.saturating_sub(1));
    match (nodes.get(i), nodes.get(i + 1)) {
        (Some(a), Some(b)) => {
            let w = x - i as f64;
            a.iter().zip(b).map(|(a, b)| a + w * (b - a)).collect()
        }
        (Some(a), None) => a.clone(),
        _ => Vec::new(),
    }
}

/// The synchronized, time-optimal rest-to-rest motion between joint values.
pub fn joint_motion(from: &[f64], to: &[f64], limits: &[Limits]) -> (Motion, f64) {
    let duration = from
        .iter()
        .zip(to)
        .zip(limits)
        .map(|((a, b), l)| profile::min_time((b - a).abs(), l))
        .fold(0.0, f64::max);
    let profiles = from
        .iter()
        .zip(to)
        .zip(limits)
        .map(|((a, b), l)| Profile::new(b - a, duration, l))
        .collect();
    (Motion::Joint { profiles }, duration)
}
