//! The ground floor: the small types and the number formatting that every
//! phase shares — the axes, the Boolean operations of CSG, the kinds of joint,
//! and numbers printed in their shortest exact form, in mm and in degrees.
//!
//! It depends on nothing in the crate; `syntax` uses these types in its tree
//! (and re-exports them from `syntax::ast`), and `sema`, `geom`, `kin` and
//! `traj` take them from here.

/// An axis of the frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Dim {
    X,
    Y,
    Z,
}

impl Dim {
    pub fn index(self) -> usize {
        match self {
            Dim::X => 0,
            Dim::Y => 1,
            Dim::Z => 2,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Dim::X => "x",
            Dim::Y => "y",
            Dim::Z => "z",
        }
    }
}

/// A regularized Boolean set operation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoolOp {
    Union,
    Difference,
    Intersection,
}

impl BoolOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BoolOp::Union => "+",
            BoolOp::Difference => "-",
            BoolOp::Intersection => "&",
        }
    }

    /// Binding strength: `&` binds tighter than `+` and `-`.
    pub fn precedence(self) -> u8 {
        match self {
            BoolOp::Union | BoolOp::Difference => 1,
            BoolOp::Intersection => 2,
        }
    }
}

/// The kind of a robot joint: turning about its axis or sliding along it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    Revolute,
    Prismatic,
}

impl JointKind {
    pub fn keyword(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        }
    }
}

/// Print a number in its shortest form that reads back to the same value.
pub fn number(value: f64) -> String {
    let magnitude = value.abs();
    if value.fract() == 0.0 && magnitude < 1e15 {
        format!("{}", value as i64)
    } else if !(1e-4..1e15).contains(&magnitude) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

/// Powers of ten by exponent, exact, for rounding to a number of decimal places.
const SCALE: [f64; 7] = [1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6];

/// `value` rounded to `places` decimals (at most 6), printed shortest.
pub fn rounded(value: f64, places: usize) -> String {
    let scale = SCALE[places];
    number((value * scale).round() / scale)
}

/// A length in metres printed in millimetres, rounded to `places` decimals,
/// without its unit: `mm(0.0125, 3)` is `12.5`.
pub fn mm(metres: f64, places: usize) -> String {
    rounded(metres * 1e3, places)
}

/// An angle in radians printed in degrees, rounded to `places` decimals,
/// with its unit: `deg(FRAC_PI_2, 3)` is `90 deg`.
pub fn deg(radians: f64, places: usize) -> String {
    format!("{} deg", rounded(radians.to_degrees(), places))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_print_shortest_and_exact() {
        assert_eq!(number(40.0), "40");
        assert_eq!(number(-170.0), "-170");
        assert_eq!(number(0.1), "0.1");
        assert_eq!(number(2.5e-7), "2.5e-7");
        assert_eq!(number(1e300), "1e300");
        assert_eq!(number(1e15), "1e15");
        assert_eq!(number(-1.5e16), "-1.5e16");
        assert_eq!(number(0.00012), "0.00012");
        for v in [0.1, 1.0 / 3.0, 123456.789, 1e15, 9.999e14, -0.0] {
            assert_eq!(number(v).parse::<f64>().unwrap(), v);
        }
    }

    #[test]
    fn lengths_and_angles_round_to_their_places() {
        assert_eq!(mm(0.0125, 3), "12.5");
        assert_eq!(mm(0.123_456_78, 4), "123.4568");
        assert_eq!(deg(std::f64::consts::FRAC_PI_2, 3), "90 deg");
        assert_eq!(deg(-1.0, 6), "-57.29578 deg");
        assert_eq!(rounded(75.0234, 3), "75.023");
    }
}
