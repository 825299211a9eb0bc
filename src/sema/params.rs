//! The parameters an operation may carry: straight approach and depart
//! distances, an insertion direction, a speed.

use super::error::SemaError;
use super::model::Axis;
use super::units::{Kind, Units};
use crate::syntax::ast::{Dim, Direction, JointAxis, Quantity};
use crate::syntax::printer;

/// The longest approach, depart or insertion distance, m: a robot's reach.
pub const MAX_DISTANCE: f64 = 2.0;

/// An approach, depart or insertion distance in metres: above 0, at most
/// [`MAX_DISTANCE`].
pub fn distance(units: &Units, q: &Quantity, what: &str, errors: &mut Vec<SemaError>) -> f64 {
    let before = errors.len();
    let v = units.si(q, Kind::LENGTH, errors);
    if errors.len() == before && !(v > 0.0 && v <= MAX_DISTANCE) {
        errors.push(SemaError::OutOfRange {
            what: what.to_string(),
            bound: "above 0 and at most 2 m",
            value: printer::quantity(q),
            span: q.span,
            help: "a straight stretch of the gripper's motion: a few millimetres to a few hundred"
                .into(),
        });
    }
    v
}

/// A `blend` radius in metres: at least 0 (0: the tool stops at each via),
/// at most [`MAX_DISTANCE`].
pub fn blend(units: &Units, q: &Quantity, errors: &mut Vec<SemaError>) -> f64 {
    let before = errors.len();
    let v = units.si(q, Kind::LENGTH, errors);
    if errors.len() == before && !(0.0..=MAX_DISTANCE).contains(&v) {
        errors.push(SemaError::OutOfRange {
            what: "a blend radius".into(),
            bound: "at least 0 and at most 2 m",
            value: printer::quantity(q),
            span: q.span,
            help: "how far from a via point the tool may pass: a few millimetres to a few tens; `blend 0 mm` stops at every via".into(),
        });
    }
    if v.is_finite() {
        v.clamp(0.0, MAX_DISTANCE)
    } else {
        0.0
    }
}

/// `speed s%` as a fraction of the robot's limits, in (0, 1].
pub fn speed(q: &Quantity, errors: &mut Vec<SemaError>) -> f64 {
    if q.value.is_nan() {
        return 1.0;
    }
    if let Some(unit) = q.unit {
        errors.push(SemaError::WrongDimension {
            expected: "a percentage".into(),
            found: format!("a quantity in `{unit}`"),
            span: q.span,
            help: "a speed is a percentage of the robot's limits, e.g. `speed 50%`".into(),
        });
        return 1.0;
    }
    if !(q.value > 0.0 && q.value <= 100.0) {
        errors.push(SemaError::OutOfRange {
            what: "a speed".into(),
            bound: "above 0% and at most 100%",
            value: format!("{}%", printer::quantity(q)),
            span: q.span,
            help: "a speed scales the robot's velocity, acceleration and jerk limits down; 100% is the limits themselves".into(),
        });
        return 1.0;
    }
    q.value / 100.0
}

/// An insertion direction (in the world's frame once elaborated) as the axis
/// it is, or a diagnostic: the planner derives precedences along the axes.
pub fn axis(d: &Direction, errors: &mut Vec<SemaError>) -> Axis {
    let v = match &d.dir {
        JointAxis::Axis(a) => {
            return Axis {
                dim: a.dim,
                negative: a.negative,
            };
        }
        JointAxis::Vector(p) => p.coords.each_ref().map(|q| q.value),
    };
    if v.iter().any(|c| c.is_nan()) {
        return Axis::NEG_Z;
    }
    let norm = v.iter().map(|c| c * c).sum::<f64>().sqrt();
    let along = (0..3).find(|&k| (v[k].abs() - norm).abs() <= 1e-9 * norm && norm > 0.0);
    match along {
        Some(k) => Axis {
            dim: [Dim::X, Dim::Y, Dim::Z][k],
            negative: v[k] < 0.0,
        },
        None => {
            errors.push(SemaError::NotAnAxis {
                direction: printer::direction(d),
                span: d.span,
            });
            Axis::NEG_Z
        }
    }
}
