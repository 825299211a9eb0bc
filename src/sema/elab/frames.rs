//! Frames: named frames and placed parts' own frames, and the poses written
//! in them taken to the world.
//!
//! A frame is a position and a turn about z, like every pose of the
//! language. `frame F at (x, y, z) yaw a [in G]` names one; a part's own
//! frame is its final pose, the `at` of its `place`. A pose `p in F` is `F`
//! composed with `p`: its position turned by `F`'s yaw and moved to `F`'s
//! origin, its yaw added to `F`'s (a pose without a yaw has `F`'s, except a
//! `move`'s target, which keeps the held part's turn wherever it is written).
//! Frames may be written in frames, in any order, but not in a cycle.

use super::chain::Chain;
use super::eval::Canon;
use super::walk::Use;
use crate::sema::error::SemaError;
use crate::sema::units::{Dimension, Kind};
use crate::suggest;
use crate::syntax::ast::{
    Axis, Dim, Direction, File, Ident, Item, JointAxis, OpKind, Point3, Pose, Quantity,
};
use std::collections::HashMap;

/// A pose in the world, in the file's units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct World {
    position: [f64; 3],
    yaw: f64,
}

/// A frame's pose as written (evaluated, in its own frame).
enum Source {
    Frame(Pose),
    Part(Pose),
    /// A part the program never places: it has no final pose.
    Unplaced,
}

/// The frames of a file, each taken to the world once, on first use.
pub(super) struct Frames<'c> {
    canon: &'c Canon<'c>,
    sources: HashMap<String, Source>,
    /// Frames taken to the world: `None` for one that failed (reported once).
    world: HashMap<String, Option<World>>,
    /// The frames being taken to the world.
    chain: Chain,
    /// The names a pose may be written in, for "did you mean".
    names: Vec<String>,
}

impl<'c> Frames<'c> {
    /// The frames of an evaluated file (every quantity a literal).
    pub fn new(file: &File, canon: &'c Canon<'c>) -> Frames<'c> {
        let mut sources = HashMap::new();
        for item in &file.items {
            match item {
                Item::Frame(f) => {
                    sources
                        .entry(f.name.name.clone())
                        .or_insert_with(|| Source::Frame(f.pose.clone()));
                }
                Item::Part(p) => {
                    sources
                        .entry(p.name.name.clone())
                        .or_insert(Source::Unplaced);
                }
                _ => {}
            }
        }
        for item in &file.items {
            let Item::Program(program) = item else {
                continue;
            };
            for op in program.tasks.iter().flat_map(|t| &t.ops) {
                if let OpKind::Place { part, at, .. } = &op.kind
                    && let Some(source @ Source::Unplaced) = sources.get_mut(&part.name)
                {
                    *source = Source::Part(at.clone());
                }
            }
        }
        let mut names: Vec<String> = sources.keys().cloned().collect();
        names.sort_unstable();
        Frames {
            canon,
            sources,
            world: HashMap::new(),
            chain: Chain::new("frame"),
            names,
        }
    }

    /// The world pose of the frame `name`, or a diagnostic at its use.
    fn frame(&mut self, name: &Ident, errors: &mut Vec<SemaError>) -> Option<World> {
        let key = name.name.as_str();
        let Some(source) = self.sources.get(key) else {
            let help = match suggest::closest(key, self.names.iter().map(String::as_str)) {
                Some(s) => format!("did you mean `{s}`?"),
                None => format!(
                    "a pose is written in a `frame` (`frame {key} at (0, 0, 0)`) or in a part the program places"
                ),
            };
            errors.push(SemaError::Undefined {
                kind: "frame or part",
                name: key.to_string(),
                span: name.span,
                help,
            });
            return None;
        };
        let pose = match source {
            Source::Frame(p) | Source::Part(p) => p.clone(),
            Source::Unplaced => {
                errors.push(SemaError::NoFinalPose {
                    part: key.to_string(),
                    span: name.span,
                });
                return None;
            }
        };
        if let Some(done) = self.world.get(key) {
            return *done;
        }
        if let Err(failed) = self.chain.enter(key, name.span, errors) {
            // Every frame of a cycle fails, reported once.
            for s in failed {
                self.world.insert(s, None);
            }
            return None;
        }
        let world = self.world_of(&pose, Use::Other, errors);
        self.chain.leave();
        self.world.insert(key.to_string(), world);
        world
    }

    /// A pose in the world: its frame's composed with it.
    fn world_of(&mut self, pose: &Pose, use_: Use, errors: &mut Vec<SemaError>) -> Option<World> {
        let local = self.local(pose, errors)?;
        let Some(frame) = &pose.frame else {
            return Some(local.world);
        };
        let outer = self.frame(frame, errors)?;
        let (s, c) = sin_cos_degrees(self.canon.degrees(outer.yaw));
        let [x, y, z] = local.world.position;
        Some(World {
            position: [
                outer.position[0] + (c * x - s * y),
                outer.position[1] + (s * x + c * y),
                outer.position[2] + z,
            ],
            yaw: match (use_, local.has_yaw) {
                (Use::MoveTarget, false) => f64::NAN,
                _ => outer.yaw + local.world.yaw,
            },
        })
    }

    /// A pose's own numbers, in the file's units; `None` (reported by
    /// `sema`, or here for a bare number without a default unit) when one is
    /// not a length or an angle as it must be.
    fn local(&self, pose: &Pose, errors: &mut Vec<SemaError>) -> Option<Local> {
        let length = |q: &Quantity, errors: &mut Vec<SemaError>| self.read(q, Kind::LENGTH, errors);
        let [x, y, z] = &pose.position.coords;
        let (x, y, z) = (length(x, errors), length(y, errors), length(z, errors));
        let yaw = match &pose.yaw {
            Some(yaw) => self.read(yaw, Kind::ANGLE, errors)?,
            None => 0.0,
        };
        Some(Local {
            world: World {
                position: [x?, y?, z?],
                yaw,
            },
            has_yaw: pose.yaw.is_some(),
        })
    }

    fn read(&self, q: &Quantity, kind: Kind, errors: &mut Vec<SemaError>) -> Option<f64> {
        if q.value.is_nan() {
            return None;
        }
        match q.unit {
            Some(unit) if Dimension::of(unit.base) == kind.dimension && unit.per_second == 0 => {
                Some(self.canon.held(q.value, unit))
            }
            // `sema` reports the wrong unit where it is written.
            Some(_) => None,
            None => self.canon.bare(q.value, kind, q.span, errors),
        }
    }

    /// Take every pose written in a frame to the world, in place: its numbers
    /// become the world's, in the file's units, and it is in no frame.
    pub fn apply(&mut self, pose: &mut Pose, use_: Use, errors: &mut Vec<SemaError>) {
        if pose.frame.is_none() {
            return;
        }
        let world = self.world_of(pose, use_, errors);
        let span = |q: &Quantity| q.span;
        let spans = pose.position.coords.each_ref().map(span);
        let yaw_span = pose.yaw.as_ref().map_or(pose.span, span);
        pose.frame = None;
        let Some(world) = world else {
            // Failed, and reported: nothing more is said of this pose.
            for q in &mut pose.position.coords {
                *q = Quantity::literal(f64::NAN, None, q.span);
            }
            pose.yaw = None;
            return;
        };
        for (k, q) in pose.position.coords.iter_mut().enumerate() {
            *q = self
                .canon
                .literal(world.position[k], Kind::LENGTH, spans[k]);
        }
        pose.yaw =
            (!world.yaw.is_nan()).then(|| self.canon.literal(world.yaw, Kind::ANGLE, yaw_span));
    }
}

impl Frames<'_> {
    /// Take a direction written in a frame to the world's, in place: an axis
    /// turned by a quarter turn is an axis again, exactly; otherwise it
    /// becomes the vector it is.
    pub fn turn(&mut self, d: &mut Direction, errors: &mut Vec<SemaError>) {
        let Some(frame) = d.frame.take() else { return };
        let Some(world) = self.frame(&frame, errors) else {
            return;
        };
        let (s, c) = sin_cos_degrees(self.canon.degrees(world.yaw));
        let v = match &d.dir {
            JointAxis::Axis(a) => {
                let mut v = [0.0; 3];
                v[a.dim.index()] = if a.negative { -1.0 } else { 1.0 };
                v
            }
            JointAxis::Vector(p) => p.coords.each_ref().map(|q| q.value),
        };
        let turned = [c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]];
        let axis = (0..3)
            .find(|&k| turned[k].abs() == 1.0 && turned.iter().filter(|x| **x == 0.0).count() == 2);
        d.dir = match (axis, &d.dir) {
            (Some(k), JointAxis::Axis(a)) => JointAxis::Axis(Axis {
                dim: [Dim::X, Dim::Y, Dim::Z][k],
                negative: turned[k] < 0.0,
                span: a.span,
            }),
            _ => {
                let span = d.span;
                JointAxis::Vector(Point3 {
                    coords: turned.map(|x| Quantity::literal(x, None, span)),
                    span,
                })
            }
        };
    }
}

struct Local {
    world: World,
    has_yaw: bool,
}

/// `(sin, cos)` of an angle in degrees, exact at the quarter turns (so that a
/// frame turned by 90° moves whole millimetres to whole millimetres).
fn sin_cos_degrees(degrees: f64) -> (f64, f64) {
    let turns = degrees / 90.0;
    if turns == turns.round() && turns.abs() < 1e15 {
        return match (turns as i64).rem_euclid(4) {
            0 => (0.0, 1.0),
            1 => (1.0, 0.0),
            2 => (0.0, -1.0),
            _ => (-1.0, 0.0),
        };
    }
    degrees.to_radians().sin_cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quarter_turns_are_exact() {
        assert_eq!(sin_cos_degrees(0.0), (0.0, 1.0));
        assert_eq!(sin_cos_degrees(90.0), (1.0, 0.0));
        assert_eq!(sin_cos_degrees(-90.0), (-1.0, 0.0));
        assert_eq!(sin_cos_degrees(540.0), (0.0, -1.0));
        let (s, c) = sin_cos_degrees(30.0);
        assert!((s - 0.5).abs() < 1e-15 && (c - 0.75f64.sqrt()).abs() < 1e-15);
    }
}
