//! Units: every quantity converted to SI (m, rad, s) against what it must be.

use super::error::SemaError;
use crate::syntax::Span;
use crate::syntax::ast::{BaseUnit, Quantity, Range, Unit, UnitsDecl};
use crate::syntax::printer;

/// What a quantity measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dimension {
    Length,
    Angle,
    Time,
}

impl Dimension {
    pub fn of(base: BaseUnit) -> Dimension {
        match base {
            BaseUnit::Millimetre | BaseUnit::Centimetre | BaseUnit::Metre => Dimension::Length,
            BaseUnit::Degree | BaseUnit::Radian => Dimension::Angle,
            BaseUnit::Second | BaseUnit::Millisecond => Dimension::Time,
        }
    }

    /// 0, 1, 2 for a length, an angle, a time.
    fn index(self) -> usize {
        self as usize
    }

    /// The SI unit: `m`, `rad`, `s`.
    pub(crate) fn si_symbol(self) -> &'static str {
        match self {
            Dimension::Length => "m",
            Dimension::Angle => "rad",
            Dimension::Time => "s",
        }
    }

    pub(crate) fn noun(self) -> &'static str {
        match self {
            Dimension::Length => "length",
            Dimension::Angle => "angle",
            Dimension::Time => "time",
        }
    }
}

/// A dimension, possibly per second (`per_second` = 1, 2, 3 for a velocity,
/// an acceleration, a jerk).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Kind {
    pub dimension: Dimension,
    pub per_second: u8,
}

impl Kind {
    pub const LENGTH: Kind = Kind::new(Dimension::Length, 0);
    pub const ANGLE: Kind = Kind::new(Dimension::Angle, 0);
    pub const TIME: Kind = Kind::new(Dimension::Time, 0);

    pub const fn new(dimension: Dimension, per_second: u8) -> Kind {
        Kind {
            dimension,
            per_second,
        }
    }

    /// "a length", "an angular velocity", "a time".
    pub fn phrase(self) -> String {
        let rate = match self.per_second {
            0 => None,
            1 => Some("velocity"),
            2 => Some("acceleration"),
            _ => Some("jerk"),
        };
        match (self.dimension, rate) {
            (Dimension::Length, None) => "a length".into(),
            (Dimension::Angle, None) => "an angle".into(),
            (Dimension::Time, None) => "a time".into(),
            (Dimension::Length, Some(r)) => format!("a linear {r}"),
            (Dimension::Angle, Some(r)) => format!("an angular {r}"),
            (Dimension::Time, Some(r)) => format!("a time {r}"),
        }
    }

    fn example(self) -> String {
        let (value, unit) = match self.dimension {
            Dimension::Length => ("40", "mm"),
            Dimension::Angle => ("90", "deg"),
            Dimension::Time => ("0.2", "s"),
        };
        match self.per_second {
            0 => format!("`{value} {unit}`"),
            1 => format!("`{value} {unit}/s`"),
            n => format!("`{value} {unit}/s{n}`"),
        }
    }
}

/// The factor that takes a value in `base` to SI.
pub(crate) fn factor(base: BaseUnit) -> f64 {
    match base {
        BaseUnit::Millimetre | BaseUnit::Millisecond => 1e-3,
        BaseUnit::Centimetre => 1e-2,
        BaseUnit::Metre | BaseUnit::Radian | BaseUnit::Second => 1.0,
        BaseUnit::Degree => std::f64::consts::PI / 180.0,
    }
}

/// The default units of a file, from its `units` line.
#[derive(Clone, Debug, Default)]
pub struct Units {
    length: Option<BaseUnit>,
    angle: Option<BaseUnit>,
    time: Option<BaseUnit>,
}

impl Units {
    pub fn from_decl(decl: Option<&UnitsDecl>, errors: &mut Vec<SemaError>) -> Units {
        let mut units = Units::default();
        let Some(decl) = decl else { return units };
        let mut first = [None; 3];
        for name in &decl.units {
            if name.unit.per_second > 0 {
                // Reported; its base unit still serves, so that bare numbers
                // do not each report a missing unit.
                errors.push(SemaError::RateAsDefault {
                    unit: name.unit.to_string(),
                    span: name.span,
                });
            }
            let dimension = Dimension::of(name.unit.base);
            let (slot, index) = match dimension {
                Dimension::Length => (&mut units.length, 0),
                Dimension::Angle => (&mut units.angle, 1),
                Dimension::Time => (&mut units.time, 2),
            };
            match first[index] {
                Some(first) => errors.push(SemaError::ConflictingUnits {
                    what: dimension.noun(),
                    span: name.span,
                    first,
                }),
                None => {
                    first[index] = Some(name.span);
                    *slot = Some(name.unit.base);
                }
            }
        }
        units
    }

    pub(crate) fn default_for(&self, dimension: Dimension) -> Option<BaseUnit> {
        match dimension {
            Dimension::Length => self.length,
            Dimension::Angle => self.angle,
            Dimension::Time => self.time,
        }
    }

    /// `q` in SI, or a diagnostic when it is not a `kind`. A value that failed
    /// reads as NaN, so that no later comparison reports it a second time.
    pub fn si(&self, q: &Quantity, kind: Kind, errors: &mut Vec<SemaError>) -> f64 {
        self.si_with(q, q.unit, kind, errors)
    }

    /// `q` in SI, reading a bare number in `inherited` (the unit written at the
    /// other end of a range) before the file's default.
    fn si_with(
        &self,
        q: &Quantity,
        inherited: Option<Unit>,
        kind: Kind,
        errors: &mut Vec<SemaError>,
    ) -> f64 {
        // A value that could not be computed has been reported where it is
        // written (no literal is NaN).
        if q.value.is_nan() {
            return f64::NAN;
        }
        let unit = match inherited {
            Some(unit) => unit,
            None => match self.default_for(kind.dimension) {
                Some(base) => Unit {
                    base,
                    per_second: kind.per_second,
                },
                None => {
                    errors.push(self.missing_unit(kind, kind.example(), q.span));
                    return f64::NAN;
                }
            },
        };
        let found = Kind::new(Dimension::of(unit.base), unit.per_second);
        if found != kind {
            errors.push(SemaError::WrongDimension {
                expected: kind.phrase(),
                found: format!("{} (`{unit}`)", found.phrase()),
                span: q.span,
                help: format!("write {} here", kind.phrase_with_example()),
            });
            return f64::NAN;
        }
        q.value * factor(unit.base)
    }

    /// A range in SI; a unit written after its high end alone applies to both.
    /// A range is one value to the user: a wrong or missing unit is reported once.
    pub fn range(&self, r: &Range, kind: Kind, errors: &mut Vec<SemaError>) -> (f64, f64) {
        if r.lo.unit.is_none() && r.hi.unit.is_none() && self.default_for(kind.dimension).is_none()
        {
            let whole = Quantity {
                span: r.span,
                ..r.hi.clone()
            };
            self.si(&whole, kind, errors);
            return (f64::NAN, f64::NAN);
        }
        let before = errors.len();
        let hi = self.si(&r.hi, kind, errors);
        if r.lo.unit.is_none() && errors.len() > before {
            return (f64::NAN, hi);
        }
        let lo = self.si_with(&r.lo, r.lo.unit.or(r.hi.unit), kind, errors);
        (lo, hi)
    }

    /// E0111 for a bare number `example` (with its unit: "`40 mm`") of a
    /// `kind` the file has no default unit for.
    pub(crate) fn missing_unit(&self, kind: Kind, example: String, span: Span) -> SemaError {
        let help = format!(
            "write the unit, e.g. {example}, or {}",
            self.units_line_fix(kind.dimension == Dimension::Time)
        );
        SemaError::MissingUnit {
            what: kind.phrase(),
            dimension: kind.dimension,
            example,
            span,
            help,
        }
    }

    /// One E0111 per dimension, at the first number of it without a unit (in
    /// source order), instead of one per number: a file without a `units`
    /// line has dozens. The help of the one kept counts the others and gives
    /// the `units` line that reads them all.
    pub fn one_missing_unit_per_dimension(&self, errors: &mut Vec<SemaError>) {
        let dimension_of = |e: &SemaError| match e {
            SemaError::MissingUnit { dimension, .. } => Some(*dimension),
            _ => None,
        };
        let mut count = [0usize; 3];
        for d in errors.iter().filter_map(dimension_of) {
            count[d.index()] += 1;
        }
        if count == [0; 3] {
            return;
        }
        let mut seen = [false; 3];
        errors.retain(|e| {
            dimension_of(e).is_none_or(|d| !std::mem::replace(&mut seen[d.index()], true))
        });
        let fix = self.units_line_fix(count[Dimension::Time.index()] > 0);
        for e in errors.iter_mut() {
            if let SemaError::MissingUnit {
                dimension,
                example,
                help,
                ..
            } = e
            {
                *help = match count[dimension.index()] - 1 {
                    0 => format!("write the unit, e.g. {example}, or {fix}"),
                    1 => format!(
                        "1 other number of the file has no unit of {} either; {fix}",
                        dimension.noun()
                    ),
                    others => format!(
                        "{others} other numbers of the file have no unit of {} either; {fix}",
                        dimension.noun()
                    ),
                };
            }
        }
    }

    /// "declare the file's units on its first line: `units mm deg`", or how
    /// to complete the line it has, keeping its units and adding `mm`, `deg`
    /// (and `s`, when a time is wanted) for the dimensions it lacks.
    fn units_line_fix(&self, time: bool) -> String {
        let mut line = String::from("units");
        for (unit, default) in [
            (self.length, Some(BaseUnit::Millimetre)),
            (self.angle, Some(BaseUnit::Degree)),
            (self.time, time.then_some(BaseUnit::Second)),
        ] {
            if let Some(u) = unit.or(default) {
                line.push(' ');
                line.push_str(u.symbol());
            }
        }
        if self.length.or(self.angle).or(self.time).is_some() {
            format!("complete the file's `units` line: `{line}`")
        } else {
            format!("declare the file's units on its first line: `{line}`")
        }
    }

    /// A non-empty range in SI, or a diagnostic.
    pub fn proper_range(&self, r: &Range, kind: Kind, errors: &mut Vec<SemaError>) -> (f64, f64) {
        let (lo, hi) = self.range(r, kind, errors);
        if lo >= hi {
            errors.push(SemaError::EmptyRange {
                lo: printer::quantity(&r.lo),
                hi: printer::quantity(&r.hi),
                span: r.span,
            });
        }
        (lo, hi)
    }
}

impl Kind {
    fn phrase_with_example(self) -> String {
        format!("{}, e.g. {}", self.phrase(), self.example())
    }
}
