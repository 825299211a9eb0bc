//! Arithmetic: constants and expressions evaluated with their dimensions.
//!
//! A value is a number and the powers of length, angle and time it measures,
//! the number in the file's own units (its `units` line; mm, deg when it
//! declares none) so that an expression of whole millimetres stays whole:
//! `2 * pitch + 5 mm` is exactly `85 mm` when `pitch` is `40 mm`. Rates are
//! always per second, as the language writes them. A bare number has no
//! dimension; added to a quantity it is read in the file's default unit of
//! that quantity, as a bare number written alone is.

use super::super::error::SemaError;
use super::super::units::{Dimension, Kind, Units};
use super::chain::Chain;
use crate::base::number;
use crate::suggest;
use crate::syntax::Span;
use crate::syntax::ast::{ArithOp, BaseUnit, ConstDecl, Expr, ExprKind, Ident, Quantity, Unit};
use std::collections::HashMap;
use std::f64::consts::PI;

/// Powers of length, angle and time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) struct Dims {
    length: i32,
    angle: i32,
    time: i32,
}

impl Dims {
    const NONE: Dims = Dims {
        length: 0,
        angle: 0,
        time: 0,
    };
    const ANGLE: Dims = Dims {
        length: 0,
        angle: 1,
        time: 0,
    };

    fn of(unit: Unit) -> Dims {
        let mut d = Dims {
            time: -i32::from(unit.per_second),
            ..Dims::NONE
        };
        match Dimension::of(unit.base) {
            Dimension::Length => d.length += 1,
            Dimension::Angle => d.angle += 1,
            Dimension::Time => d.time += 1,
        }
        d
    }

    fn combine(self, other: Dims, sign: i32) -> Dims {
        Dims {
            length: self.length + sign * other.length,
            angle: self.angle + sign * other.angle,
            time: self.time + sign * other.time,
        }
    }

    fn is_none(self) -> bool {
        self == Dims::NONE
    }

    /// The quantity of the language these dimensions are, if any: a length,
    /// an angle or a time, or a length's or an angle's rate.
    fn kind(self) -> Option<Kind> {
        let rate = |t: i32| u8::try_from(-t).ok().filter(|k| *k <= 3);
        match (self.length, self.angle, self.time) {
            (1, 0, t) => rate(t).map(|k| Kind::new(Dimension::Length, k)),
            (0, 1, t) => rate(t).map(|k| Kind::new(Dimension::Angle, k)),
            (0, 0, 1) => Some(Kind::TIME),
            _ => None,
        }
    }

    /// `mm²`, `mm·deg`, `1/s`: how the dimensions read in the file's units.
    fn written(self, canon: &Canon) -> String {
        let power = |symbol: &str, p: i32| match p {
            1 => symbol.to_string(),
            2 => format!("{symbol}²"),
            3 => format!("{symbol}³"),
            p => format!("{symbol}^{p}"),
        };
        let parts = |sign: i32| {
            [
                (canon.length.symbol(), self.length),
                (canon.angle.symbol(), self.angle),
                ("s", self.time),
            ]
            .into_iter()
            .filter(|(_, p)| p.signum() == sign)
            .map(|(s, p)| power(s, p.abs()))
            .collect::<Vec<_>>()
            .join("·")
        };
        let (over, under) = (parts(1), parts(-1));
        match (over.is_empty(), under.is_empty()) {
            (true, true) => "a bare number".into(),
            (false, true) => over,
            (true, false) => format!("1/{under}"),
            (false, false) => format!("{over}/{under}"),
        }
    }

    /// "a length", or the units when no quantity of the language is this.
    fn phrase(self, canon: &Canon) -> String {
        match self.kind() {
            _ if self.is_none() => "a bare number".into(),
            Some(kind) => kind.phrase(),
            None => format!("`{}`", self.written(canon)),
        }
    }
}

/// A value: a number in the file's units, and what it measures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Value {
    pub value: f64,
    pub dims: Dims,
}

/// The file's units: what values are held in, and what a bare number means.
pub(super) struct Canon<'u> {
    length: BaseUnit,
    angle: BaseUnit,
    units: &'u Units,
}

impl<'u> Canon<'u> {
    pub fn new(units: &'u Units) -> Canon<'u> {
        Canon {
            length: units
                .default_for(Dimension::Length)
                .unwrap_or(BaseUnit::Millimetre),
            angle: units
                .default_for(Dimension::Angle)
                .unwrap_or(BaseUnit::Degree),
            units,
        }
    }

    /// The unit values of `dimension` are held in (times in seconds).
    fn base(&self, dimension: Dimension) -> BaseUnit {
        match dimension {
            Dimension::Length => self.length,
            Dimension::Angle => self.angle,
            Dimension::Time => BaseUnit::Second,
        }
    }

    /// `value` written in `unit`, in the file's units.
    pub fn held(&self, value: f64, unit: Unit) -> f64 {
        convert(value, unit.base, self.base(Dimension::of(unit.base)))
    }

    /// The quantity of `kind` a value of it is, in the unit it is held in.
    fn unit_of(&self, kind: Kind) -> Unit {
        Unit {
            base: self.base(kind.dimension),
            per_second: kind.per_second,
        }
    }

    /// A value as a literal quantity: the unit it is held in, none for a bare
    /// number; `None` when the language has no such quantity.
    pub fn quantity(&self, v: Value, span: Span) -> Option<Quantity> {
        if v.dims.is_none() {
            return Some(Quantity::literal(v.value, None, span));
        }
        let kind = v.dims.kind()?;
        Some(Quantity::literal(v.value, Some(self.unit_of(kind)), span))
    }

    /// A `kind` held in the file's units, as a literal quantity.
    pub fn literal(&self, value: f64, kind: Kind, span: Span) -> Quantity {
        Quantity::literal(value, Some(self.unit_of(kind)), span)
    }

    /// An angle held in the file's unit, in degrees.
    pub fn degrees(&self, angle: f64) -> f64 {
        convert(angle, self.angle, BaseUnit::Degree)
    }

    /// A bare number read as a `kind`, in the file's default unit of it.
    pub fn bare(
        &self,
        value: f64,
        kind: Kind,
        span: Span,
        errors: &mut Vec<SemaError>,
    ) -> Option<f64> {
        let Some(default) = self.units.default_for(kind.dimension) else {
            errors.push(self.units.missing_unit(
                kind,
                format!("`{} {}`", number(value), self.unit_of(kind)),
                span,
            ));
            return None;
        };
        Some(convert(value, default, self.base(kind.dimension)))
    }
}

/// `value` in `from`, in `to` (of the same dimension): exact between metric
/// lengths and between seconds and milliseconds, whole factors multiplied.
fn convert(value: f64, from: BaseUnit, to: BaseUnit) -> f64 {
    // Each unit as a ratio of integers of its dimension's smallest (mm, ms),
    // or of the radian for angles.
    let scale = |u: BaseUnit| match u {
        BaseUnit::Millimetre | BaseUnit::Millisecond => 1.0,
        BaseUnit::Centimetre => 10.0,
        BaseUnit::Metre | BaseUnit::Second => 1000.0,
        BaseUnit::Radian => 1.0,
        BaseUnit::Degree => PI / 180.0,
    };
    if from == to {
        return value;
    }
    let (f, t) = (scale(from), scale(to));
    if f > t {
        value * (f / t)
    } else {
        value / (t / f)
    }
}

/// The functions of the language: name, arguments (`None`: one or more).
const FUNCTIONS: [(&str, Option<usize>); 11] = [
    ("sqrt", Some(1)),
    ("abs", Some(1)),
    ("sin", Some(1)),
    ("cos", Some(1)),
    ("tan", Some(1)),
    ("asin", Some(1)),
    ("acos", Some(1)),
    ("atan", Some(1)),
    ("atan2", Some(2)),
    ("min", None),
    ("max", None),
];

/// Names a constant cannot take: the units and functions, and `pi`.
pub(super) fn reserved(name: &str) -> Option<&'static str> {
    const UNITS: [&str; 7] = ["mm", "cm", "m", "deg", "rad", "s", "ms"];
    if UNITS.contains(&name) {
        Some("a unit")
    } else if FUNCTIONS.iter().any(|(f, _)| *f == name) {
        Some("a function")
    } else if name == "pi" {
        Some("the number π")
    } else {
        None
    }
}

/// The constants of a file and their values, each evaluated once, on first
/// use or in file order, with every problem reported where it is written.
pub(super) struct Evaluator<'f, 'u> {
    pub canon: Canon<'u>,
    decls: HashMap<&'f str, &'f ConstDecl>,
    /// Evaluated constants: `None` for one that failed (reported once).
    values: HashMap<&'f str, Option<Value>>,
    /// The constants being evaluated.
    chain: Chain,
}

impl<'f, 'u> Evaluator<'f, 'u> {
    pub fn new(
        decls: impl IntoIterator<Item = &'f ConstDecl>,
        units: &'u Units,
        errors: &mut Vec<SemaError>,
    ) -> Evaluator<'f, 'u> {
        let mut map: HashMap<&str, &ConstDecl> = HashMap::new();
        for decl in decls {
            let name = decl.name.name.as_str();
            if let Some(what) = reserved(name) {
                errors.push(SemaError::ReservedName {
                    name: name.to_string(),
                    what,
                    span: decl.name.span,
                });
                continue;
            }
            match map.get(name) {
                Some(first) => errors.push(SemaError::Duplicate {
                    kind: "constant",
                    name: name.to_string(),
                    span: decl.name.span,
                    first: first.name.span,
                }),
                None => {
                    map.insert(name, decl);
                }
            }
        }
        Evaluator {
            canon: Canon::new(units),
            decls: map,
            values: HashMap::new(),
            chain: Chain::new("constant"),
        }
    }

    /// The value of a constant's declaration (each evaluated once).
    pub fn declared(&mut self, decl: &'f ConstDecl, errors: &mut Vec<SemaError>) -> Option<Value> {
        self.resolve(decl, decl.name.span, errors)
    }

    /// The value of a constant, used at `used_at` (where a cycle is shown).
    fn resolve(
        &mut self,
        decl: &'f ConstDecl,
        used_at: Span,
        errors: &mut Vec<SemaError>,
    ) -> Option<Value> {
        let name = decl.name.name.as_str();
        if !self.decls.get(name).is_some_and(|d| std::ptr::eq(*d, decl)) {
            return None;
        }
        if let Some(done) = self.values.get(name) {
            return *done;
        }
        if let Err(failed) = self.chain.enter(name, used_at, errors) {
            self.fail(failed);
            return None;
        }
        let value = self.quantity(&decl.value, errors);
        self.chain.leave();
        self.values.insert(name, value);
        value
    }

    /// The value of a quantity as written.
    pub fn quantity(&mut self, q: &Quantity, errors: &mut Vec<SemaError>) -> Option<Value> {
        match &q.expr {
            Some(e) => self.eval(e, errors),
            None => Some(self.literal(q.value, q.unit)),
        }
    }

    fn literal(&self, value: f64, unit: Option<Unit>) -> Value {
        match unit {
            Some(unit) => Value {
                value: self.canon.held(value, unit),
                dims: Dims::of(unit),
            },
            None => Value {
                value,
                dims: Dims::NONE,
            },
        }
    }

    fn name(&mut self, name: &Ident, errors: &mut Vec<SemaError>) -> Option<Value> {
        let key = name.name.as_str();
        if key == "pi" {
            return Some(Value {
                value: PI,
                dims: Dims::NONE,
            });
        }
        let Some(&decl) = self.decls.get(key) else {
            let not_a_number = ["nan", "inf", "infinity"].contains(&key.to_lowercase().as_str());
            let help = match suggest::closest(key, self.decls.keys().copied()) {
                _ if not_a_number => "a value is a finite number, e.g. `40`".to_string(),
                Some(s) => format!("did you mean `{s}`?"),
                None if self.decls.is_empty() => {
                    format!("declare it before or after its use: `const {key} = 40 mm`")
                }
                None => format!("declare it: `const {key} = 40 mm`"),
            };
            errors.push(SemaError::Undefined {
                kind: "constant",
                name: key.to_string(),
                span: name.span,
                help,
            });
            return None;
        };
        self.resolve(decl, name.span, errors)
    }

    /// Constants that fail together (a cycle's), each reported once.
    fn fail(&mut self, failed: Vec<String>) {
        for s in failed {
            if let Some((&key, _)) = self.decls.get_key_value(s.as_str()) {
                self.values.insert(key, None);
            }
        }
    }

    fn eval(&mut self, e: &Expr, errors: &mut Vec<SemaError>) -> Option<Value> {
        match &e.kind {
            ExprKind::Number { value, unit } => Some(self.literal(*value, *unit)),
            ExprKind::Name(name) => self.name(name, errors),
            ExprKind::Neg(inner) => self.eval(inner, errors).map(|v| Value {
                value: -v.value,
                ..v
            }),
            ExprKind::Binary { op, lhs, rhs } => {
                let (a, b) = (self.eval(lhs, errors), self.eval(rhs, errors));
                let (a, b) = (a?, b?);
                let value = match op {
                    ArithOp::Add | ArithOp::Sub => {
                        let what = if *op == ArithOp::Add {
                            "add"
                        } else {
                            "subtract"
                        };
                        let (a, b, dims) =
                            self.alike((a, lhs.span), (b, rhs.span), what, errors)?;
                        Value {
                            value: if *op == ArithOp::Add { a + b } else { a - b },
                            dims,
                        }
                    }
                    ArithOp::Mul => Value {
                        value: a.value * b.value,
                        dims: a.dims.combine(b.dims, 1),
                    },
                    ArithOp::Div => {
                        if b.value == 0.0 {
                            return self.undefined("a division by zero", rhs.span, errors);
                        }
                        Value {
                            value: a.value / b.value,
                            dims: a.dims.combine(b.dims, -1),
                        }
                    }
                };
                self.finite(value, e.span, errors)
            }
            ExprKind::Call { function, args } => self.call(function, args, e.span, errors),
        }
    }

    /// Two operands that must measure the same (a sum's, a `min`'s): their
    /// numbers in one unit and what they measure. A bare number takes the
    /// other's dimension, in the file's default unit of it.
    fn alike(
        &self,
        (a, a_span): (Value, Span),
        (b, b_span): (Value, Span),
        what: &str,
        errors: &mut Vec<SemaError>,
    ) -> Option<(f64, f64, Dims)> {
        if a.dims == b.dims {
            return Some((a.value, b.value, a.dims));
        }
        let adopt = |bare: Value, at: Span, like: Value, errors: &mut Vec<SemaError>| {
            like.dims
                .kind()
                .and_then(|kind| self.canon.bare(bare.value, kind, at, errors))
        };
        if a.dims.is_none() && b.dims.kind().is_some() {
            return Some((adopt(a, a_span, b, errors)?, b.value, b.dims));
        }
        if b.dims.is_none() && a.dims.kind().is_some() {
            return Some((a.value, adopt(b, b_span, a, errors)?, a.dims));
        }
        errors.push(SemaError::MixedDimensions {
            what: what.to_string(),
            left: a.dims.phrase(&self.canon),
            right: b.dims.phrase(&self.canon),
            left_span: a_span,
            right_span: b_span,
        });
        None
    }

    fn call(
        &mut self,
        function: &Ident,
        args: &[Expr],
        span: Span,
        errors: &mut Vec<SemaError>,
    ) -> Option<Value> {
        let name = function.name.as_str();
        let Some(&(_, arity)) = FUNCTIONS.iter().find(|(f, _)| *f == name) else {
            let help = match suggest::closest(name, FUNCTIONS.iter().map(|(f, _)| *f)) {
                Some(s) => format!("did you mean `{s}`?"),
                None => format!(
                    "the functions are {}",
                    FUNCTIONS
                        .iter()
                        .map(|(f, _)| format!("`{f}`"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            };
            errors.push(SemaError::BadCall {
                problem: format!("there is no function `{name}`"),
                span: function.span,
                help,
            });
            return None;
        };
        if arity.is_some_and(|n| n != args.len()) || args.is_empty() {
            let n = arity.unwrap_or(1);
            errors.push(SemaError::BadCall {
                problem: format!(
                    "`{name}` takes {}, not {}",
                    match arity {
                        Some(1) => "one argument".to_string(),
                        Some(n) => format!("{n} arguments"),
                        None => "one or more arguments".to_string(),
                    },
                    args.len()
                ),
                span,
                help: format!("write `{name}({})`", ["a", "b", "c"][..n.min(3)].join(", ")),
            });
            return None;
        }
        let values: Vec<Option<Value>> = args.iter().map(|a| self.eval(a, errors)).collect();
        let values: Vec<Value> = values.into_iter().collect::<Option<_>>()?;
        let spans: Vec<Span> = args.iter().map(|a| a.span).collect();
        let bare = |value: f64| Value {
            value,
            dims: Dims::NONE,
        };
        let value = match name {
            "sqrt" => {
                let v = values[0];
                if v.value < 0.0 {
                    return self.undefined(
                        "the square root of a negative number",
                        spans[0],
                        errors,
                    );
                }
                if [v.dims.length, v.dims.angle, v.dims.time]
                    .iter()
                    .any(|p| p % 2 != 0)
                {
                    errors.push(SemaError::NotAQuantity {
                        found: format!("the square root of `{}`", v.dims.written(&self.canon)),
                        span,
                        help: "a square root's argument must measure a square, such as `a * a + b * b` of lengths".into(),
                    });
                    return None;
                }
                Value {
                    value: v.value.sqrt(),
                    dims: Dims {
                        length: v.dims.length / 2,
                        angle: v.dims.angle / 2,
                        time: v.dims.time / 2,
                    },
                }
            }
            "abs" => Value {
                value: values[0].value.abs(),
                ..values[0]
            },
            "sin" | "cos" | "tan" => {
                let radians = self.radians(values[0], spans[0], name, errors)?;
                bare(match name {
                    "sin" => radians.sin(),
                    "cos" => radians.cos(),
                    _ => radians.tan(),
                })
            }
            "asin" | "acos" | "atan" => {
                let v = self.bare(values[0], spans[0], name, errors)?;
                if name != "atan" && !(-1.0..=1.0).contains(&v) {
                    return self.undefined(
                        &format!("`{name}` of {}, outside -1..1", number(v)),
                        spans[0],
                        errors,
                    );
                }
                self.angle(match name {
                    "asin" => v.asin(),
                    "acos" => v.acos(),
                    _ => v.atan(),
                })
            }
            "atan2" => {
                let (y, x, _) = self.alike(
                    (values[0], spans[0]),
                    (values[1], spans[1]),
                    "compare",
                    errors,
                )?;
                self.angle(y.atan2(x))
            }
            _ => {
                // min, max
                let mut best = values[0];
                let mut best_span = spans[0];
                for (v, s) in values.iter().zip(&spans).skip(1) {
                    let (a, b, dims) =
                        self.alike((best, best_span), (*v, *s), "compare", errors)?;
                    let pick_b = if name == "min" { b < a } else { b > a };
                    best = Value {
                        value: if pick_b { b } else { a },
                        dims,
                    };
                    best_span = if pick_b { *s } else { best_span };
                }
                best
            }
        };
        self.finite(value, span, errors)
    }

    /// An angle's value in radians; a bare number is one in the file's unit.
    fn radians(
        &self,
        v: Value,
        span: Span,
        function: &str,
        errors: &mut Vec<SemaError>,
    ) -> Option<f64> {
        let held = if v.dims.is_none() {
            self.canon.bare(v.value, Kind::ANGLE, span, errors)?
        } else if v.dims == Dims::ANGLE {
            v.value
        } else {
            errors.push(SemaError::WrongDimension {
                expected: "an angle".into(),
                found: v.dims.phrase(&self.canon),
                span,
                help: format!("`{function}` takes an angle, e.g. `{function}(30 deg)`"),
            });
            return None;
        };
        Some(convert(held, self.canon.angle, BaseUnit::Radian))
    }

    /// A number without dimension (a ratio), or a diagnostic.
    fn bare(
        &self,
        v: Value,
        span: Span,
        function: &str,
        errors: &mut Vec<SemaError>,
    ) -> Option<f64> {
        if v.dims.is_none() {
            return Some(v.value);
        }
        errors.push(SemaError::WrongDimension {
            expected: "a bare number".into(),
            found: v.dims.phrase(&self.canon),
            span,
            help: format!("`{function}` takes a ratio, e.g. `{function}(a / b)` of two lengths"),
        });
        None
    }

    /// An angle in radians, as a value in the file's unit of angle.
    fn angle(&self, radians: f64) -> Value {
        Value {
            value: convert(radians, BaseUnit::Radian, self.canon.angle),
            dims: Dims::ANGLE,
        }
    }

    fn finite(&self, v: Value, span: Span, errors: &mut Vec<SemaError>) -> Option<Value> {
        if v.value.is_finite() {
            Some(v)
        } else {
            self.undefined("a number too large to represent", span, errors)
        }
    }

    fn undefined(&self, what: &str, span: Span, errors: &mut Vec<SemaError>) -> Option<Value> {
        errors.push(SemaError::Undefinable {
            what: what.to_string(),
            span,
        });
        None
    }

    /// A value as the literal quantity sema reads, or a diagnostic when no
    /// quantity of the language is what it measures.
    pub fn as_quantity(
        &self,
        v: Value,
        span: Span,
        errors: &mut Vec<SemaError>,
    ) -> Option<Quantity> {
        let q = self.canon.quantity(v, span);
        if q.is_none() {
            errors.push(SemaError::NotAQuantity {
                found: format!("`{}`", v.dims.written(&self.canon)),
                span,
                help: "a value is a length, an angle, a time, a rate of one (`mm/s`, `deg/s2`) or a bare number: a length times a length is an area, which nothing in the language takes".into(),
            });
        }
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::ast::Item;

    /// The value of `expr` in a file with `head` (its units and constants),
    /// as `(number, unit)` the way sema reads it, or the codes of the errors.
    fn value(head: &str, expr: &str) -> Result<(f64, String), Vec<String>> {
        let text = format!("{head}\nconst result = {expr}\n");
        let file = crate::syntax::parse(&text).expect("parses");
        let mut errors = Vec::new();
        let units = Units::from_decl(file.units.as_ref(), &mut errors);
        let consts: Vec<&ConstDecl> = file
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Const(c) => Some(c),
                _ => None,
            })
            .collect();
        let mut ev = Evaluator::new(consts.iter().copied(), &units, &mut errors);
        let result = consts.last().expect("the result");
        let q = ev
            .declared(result, &mut errors)
            .and_then(|v| ev.as_quantity(v, Span::SYNTHETIC, &mut errors));
        let codes = || {
            use miette::Diagnostic;
            errors
                .iter()
                .map(|e| e.code().map_or(String::new(), |c| c.to_string()))
                .collect::<Vec<_>>()
        };
        match q {
            Some(q) if errors.is_empty() => {
                Ok((q.value, q.unit.map_or(String::new(), |u| u.to_string())))
            }
            _ => Err(codes()),
        }
    }

    fn ok(head: &str, expr: &str) -> (f64, String) {
        value(head, expr).unwrap_or_else(|e| panic!("{expr}: {e:?}"))
    }

    const MM: &str = "units mm deg\nconst pitch = 40 mm\nconst n = 6";

    #[test]
    fn lengths_stay_exact_in_the_files_unit() {
        assert_eq!(ok(MM, "2 * pitch + 5 mm"), (85.0, "mm".into()));
        // A bare number added to a length is one in the file's unit of length.
        assert_eq!(ok(MM, "pitch + 5"), (45.0, "mm".into()));
        assert_eq!(ok(MM, "1 m + 4 cm - pitch"), (1000.0, "mm".into()));
        assert_eq!(
            ok(MM, "sqrt(30 mm * 30 mm + pitch * pitch)"),
            (50.0, "mm".into())
        );
        assert_eq!(ok(MM, "-pitch / 2"), (-20.0, "mm".into()));
        assert_eq!(ok(MM, "min(pitch, 3 cm, 5 m)"), (30.0, "mm".into()));
        assert_eq!(ok("units m deg", "40 mm * 3"), (0.12, "m".into()));
    }

    #[test]
    fn angles_and_rates() {
        assert_eq!(ok(MM, "360 / n"), (60.0, String::new()));
        assert_eq!(ok(MM, "90 deg / n * 2"), (30.0, "deg".into()));
        assert_eq!(ok(MM, "10 mm / 2 s"), (5.0, "mm/s".into()));
        assert_eq!(ok(MM, "2 * 90 deg/s"), (180.0, "deg/s".into()));
        let (atan, unit) = ok(MM, "atan2(pitch, 40)");
        assert!((atan - 45.0).abs() < 1e-12 && unit == "deg", "{atan}");
        let (sin, unit) = ok(MM, "sin(30 deg) * pitch");
        assert!((sin - 20.0).abs() < 1e-12 && unit == "mm", "{sin}");
        // A bare number is an angle in the file's unit (degrees here).
        let (cos, _) = ok(MM, "cos(60)");
        assert!((cos - 0.5).abs() < 1e-12, "{cos}");
        let (rad, unit) = ok("units mm rad", "pi / 2 + 0 deg");
        assert!((rad - PI / 2.0).abs() < 1e-15 && unit == "rad");
    }

    #[test]
    fn wrong_values_are_coded() {
        let err = |expr: &str| value(MM, expr).expect_err(expr);
        assert_eq!(err("pitch + 30 deg"), ["asmc::E0114"]);
        assert_eq!(err("pitch * pitch"), ["asmc::E0115"]);
        assert_eq!(err("sqrt(pitch)"), ["asmc::E0115"]);
        assert_eq!(err("sin(pitch)"), ["asmc::E0110"]);
        assert_eq!(err("pitch / (n - 6)"), ["asmc::E0117"]);
        assert_eq!(err("asin(2)"), ["asmc::E0117"]);
        assert_eq!(err("sqrt(-4)"), ["asmc::E0117"]);
        assert_eq!(err("hypot(3, 4)"), ["asmc::E0116"]);
        assert_eq!(err("atan2(3)"), ["asmc::E0116"]);
        assert_eq!(err("pich"), ["asmc::E0101"]);
        assert_eq!(err("1e300 * 1e300"), ["asmc::E0117"]);
        // Without a default unit a bare number cannot join a length.
        assert_eq!(
            value("const pitch = 40 mm", "pitch + 5"),
            Err(vec!["asmc::E0111".to_string()])
        );
    }

    #[test]
    fn constants_resolve_in_any_order_but_not_in_a_cycle() {
        assert_eq!(
            ok("units mm deg\nconst a = b + 1\nconst b = 2 mm", "a * 2"),
            (6.0, "mm".into())
        );
        let cycle = value("units mm deg\nconst a = b + 1\nconst b = a", "a");
        assert_eq!(cycle, Err(vec!["asmc::E0106".to_string()]));
    }
}
