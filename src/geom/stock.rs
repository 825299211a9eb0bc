//! The stock checks (E0208–E0210): every part waits in its stock pose on the
//! table's top face, clear of the table, of the other stocks and of the
//! assembly (the final pose of every other part).
//!
//! The pairs go through the broad phase ([`broad::Grid`], footprint boxes
//! first): a stock is compared with the stocks taught after it until the
//! first one it overlaps, then with the final poses until the first one it
//! overlaps. So n stocks at one pose cost n exact tests, not n²/2, and n
//! stocks apart cost none. A stock that is not on the table (E0208 with the
//! table, E0209, E0210) is not compared with anything else.
//!
//! Each kind is reported for at most [`MAX_REPORTED`] stocks, the first in
//! source order; the last one shown says how many more there are.

use super::error::GeomError;
use super::form::{self, Contact, Form, Overlap};
use super::region::{self, Rect};
use super::stack::{Aabb, Z_TOLERANCE};
use super::{EMPTY_RECT, Scene, broad, mm, mm2};
use crate::sema::model::{Model, Pose};

/// At most this many diagnostics of each kind (E0208, E0209, E0210).
pub const MAX_REPORTED: usize = 20;

/// A bottom face lies wholly on the table if the table's top misses at most
/// this fraction of its area (and at least [`region::AREA_TOLERANCE`]): areas
/// computed through the 2D Booleans agree to about 10⁻⁹ relative.
const AREA_RELATIVE: f64 = 1e-6;

/// The diagnostics of the stock poses of `model`, whose solids `scene` holds.
pub(super) fn check(model: &Model, scene: &Scene) -> Vec<GeomError> {
    let n = model.parts.len();
    let stocks: Vec<Form> = (0..n)
        .map(|i| scene.shapes[i].local.placed(&model.parts[i].stock))
        .collect();
    let bounds: Vec<Option<Aabb>> = stocks.iter().map(Form::bounds).collect();
    let table = Table {
        name: &model.table.name,
        stack: &scene.table_form,
        bounds: scene.table.bounds(),
        tops: scene.table.top_faces(),
    };
    let mut found = Found::default();
    let mut on_table = vec![false; n];
    for i in 0..n {
        let Some(b) = bounds[i] else { continue };
        let stock = Stock {
            name: &model.parts[i].name,
            stack: &stocks[i],
            bounds: b,
            pose: model.parts[i].stock,
            span: model.parts[i].stock_span,
        };
        on_table[i] = table.holds(&stock, &mut found);
    }
    // The footprint boxes of the stocks on the table, then of the final poses.
    let mut rects: Vec<Rect> = (0..n)
        .map(|i| match bounds[i] {
            Some(b) if on_table[i] => b.footprint(),
            _ => EMPTY_RECT,
        })
        .collect();
    rects.extend(scene.footprint_boxes());
    let grid = broad::Grid::new(&rects);
    let part = |i: usize| &model.parts[i];
    for i in (0..n).filter(|&i| on_table[i]) {
        let mut row = grid.row(i);
        let mut from = i + 1;
        while let Some(j) = row.next_at_least(from).filter(|&j| j < n) {
            from = j + 1;
            if let Some(overlap) = shared(&stocks[i], bounds[i], &stocks[j], bounds[j]) {
                // Reported at the stock written later, naming the earlier one.
                let (p, q) = if part(i).stock_span.start >= part(j).stock_span.start {
                    (i, j)
                } else {
                    (j, i)
                };
                let clear = clearing(&part(p).stock, bounds[p], bounds[q]);
                found.overlaps.push(GeomError::StockOverlap {
                    part: part(p).name.clone(),
                    other: format!("the stock of `{}`", part(q).name),
                    volume: overlap.text(),
                    span: part(p).stock_span,
                    help: format!(
                        "each part waits at its own spot on the table: move `{}` or `{}`{}",
                        part(p).name,
                        part(q).name,
                        clear.map_or(String::new(), |c| format!(
                            "; {c}, `{}` clears the stock of `{}`",
                            part(p).name,
                            part(q).name
                        ))
                    ),
                });
                break;
            }
        }
        let mut from = n;
        while let Some(k) = row.next_at_least(from) {
            from = k + 1;
            let j = k - n;
            if j == i {
                continue;
            }
            if let Some(overlap) = shared(&stocks[i], bounds[i], &scene.parts[j], scene.bounds[j]) {
                let clear = clearing(&part(i).stock, bounds[i], scene.bounds[j]);
                found.overlaps.push(GeomError::StockOverlap {
                    part: part(i).name.clone(),
                    other: format!("the final pose of `{}`", part(j).name),
                    volume: overlap.text(),
                    span: part(i).stock_span,
                    help: format!(
                        "the assembly would be built into it: move the stock off the assembly{}",
                        clear.map_or(String::new(), |c| format!(
                            "; {c}, it clears `{}`",
                            part(j).name
                        ))
                    ),
                });
                break;
            }
        }
    }
    found.into_errors()
}

/// What two solids share, their boxes compared first.
fn shared(a: &Form, ab: Option<Aabb>, b: &Form, bb: Option<Aabb>) -> Option<Overlap> {
    let (ab, bb) = (ab?, bb?);
    let apart = (0..3)
        .any(|d| ab.max[d] <= bb.min[d] + Z_TOLERANCE || bb.max[d] <= ab.min[d] + Z_TOLERANCE);
    if apart {
        return None;
    }
    form::overlap(a, b)
}

/// The shortest move along x or y that takes the footprint box `mine` of a
/// stock at `pose` clear of the box `other`, as "moved 40 mm along +x, to
/// (…) mm".
fn clearing(pose: &Pose, mine: Option<Aabb>, other: Option<Aabb>) -> Option<String> {
    let (a, b) = (mine?.footprint(), other?.footprint());
    let moves = [
        (b.max[0] - a.min[0], [1.0, 0.0], "+x"),
        (a.max[0] - b.min[0], [-1.0, 0.0], "-x"),
        (b.max[1] - a.min[1], [0.0, 1.0], "+y"),
        (a.max[1] - b.min[1], [0.0, -1.0], "-y"),
    ];
    let (d, dir, axis) = moves.into_iter().min_by(|m, n| m.0.total_cmp(&n.0))?;
    let to = [
        pose.position[0] + d * dir[0],
        pose.position[1] + d * dir[1],
        pose.position[2],
    ];
    Some(format!("moved {} mm along {axis}, to {}", mm(d), at(to)))
}

/// A position in millimetres, as the help texts give it: `(200, -20, 0) mm`.
fn at(p: [f64; 3]) -> String {
    format!("({}, {}, {}) mm", mm(p[0]), mm(p[1]), mm(p[2]))
}

/// A stock being checked: the part's solid at its stock pose.
struct Stock<'s> {
    name: &'s str,
    stack: &'s Form,
    bounds: Aabb,
    pose: Pose,
    span: crate::syntax::Span,
}

/// The workcell's table, with its faces looking up.
struct Table<'s> {
    name: &'s str,
    stack: &'s Form,
    bounds: Option<Aabb>,
    tops: Vec<(f64, region::Region)>,
}

impl Table<'_> {
    /// Whether the stock rests on the table's top with its whole bottom face,
    /// sharing no volume with it; if not, what is wrong goes into `found`.
    fn holds(&self, stock: &Stock<'_>, found: &mut Found) -> bool {
        let near = self
            .bounds
            .is_some_and(|t| t.footprint().overlaps(&stock.bounds.footprint()));
        if !near {
            found
                .off
                .push(self.off(stock, "nothing of the table is under it".into()));
            return false;
        }
        if let Some(overlap) = form::overlap(stock.stack, self.stack) {
            found.overlaps.push(self.sunk(stock, overlap));
            return false;
        }
        let Some(contact) = form::contact(stock.stack, self.stack) else {
            match form::gap_below(stock.stack, self.stack) {
                Some(gap) if gap > Z_TOLERANCE => {
                    let mut to = stock.pose.position;
                    to[2] -= gap;
                    found.floats.push(GeomError::StockFloats {
                        part: stock.name.to_string(),
                        table: self.name.to_string(),
                        gap: format!("{} mm", mm(gap)),
                        span: stock.span,
                        help: format!(
                            "lower it by {} mm, so that it rests on the table: at {}",
                            mm(gap),
                            at(to)
                        ),
                    });
                }
                _ => found
                    .off
                    .push(self.off(stock, "no face of it lies on the table's top".into())),
            }
            return false;
        };
        // Between stacks, the lowest face against the contact; a body's
        // footprint against the table's top.
        let (whole, on, what) = match (stock.stack, contact) {
            (Form::Prisms(s), Contact::Area(area)) => {
                let lowest: f64 = s
                    .bottom_faces()
                    .iter()
                    .filter(|(z, _)| *z <= stock.bounds.min[2] + Z_TOLERANCE)
                    .map(|(_, face)| face.area())
                    .sum();
                (lowest, area, "bottom face")
            }
            _ => {
                let footprint = stock.stack.footprint();
                let top = self
                    .tops
                    .iter()
                    .fold(region::Region::empty(), |acc, (_, f)| acc.union(f));
                (footprint.area(), footprint.overlap_area(&top), "footprint")
            }
        };
        let overhang = whole - on;
        if overhang > region::AREA_TOLERANCE.max(AREA_RELATIVE * whole) {
            let measured = format!(
                "{} mm² of its {what} ({} %) is not over the table's top",
                mm2(overhang),
                crate::base::rounded(100.0 * overhang / whole, 1)
            );
            found.off.push(self.off(stock, measured));
            return false;
        }
        true
    }

    /// E0208 with the table: how far to raise the stock, if its footprint is
    /// under the table's top.
    fn sunk(&self, stock: &Stock<'_>, overlap: Overlap) -> GeomError {
        let footprint = stock.stack.footprint();
        let top = self
            .tops
            .iter()
            .filter(|(_, face)| face.overlaps(&footprint))
            .map(|(z, _)| *z)
            .fold(f64::NEG_INFINITY, f64::max);
        let rise = top - stock.bounds.min[2];
        let help = if rise > Z_TOLERANCE {
            let mut to = stock.pose.position;
            to[2] += rise;
            format!(
                "raise it by {} mm, so that its bottom lies on the table's top: at {}",
                mm(rise),
                at(to)
            )
        } else {
            "move it so that its bottom lies on the table's top".to_string()
        };
        GeomError::StockOverlap {
            part: stock.name.to_string(),
            other: format!("the table `{}`", self.name),
            volume: overlap.text(),
            span: stock.span,
            help,
        }
    }

    /// E0210, with a pose that puts the stock's footprint box within the box
    /// of the table's top face nearest its bottom in height, where it fits.
    fn off(&self, stock: &Stock<'_>, measured: String) -> GeomError {
        let bottom = stock.bounds.min[2];
        let face = self
            .tops
            .iter()
            .filter_map(|(z, face)| face.bounds().map(|r| (*z, r)))
            .min_by(|a, b| (a.0 - bottom).abs().total_cmp(&(b.0 - bottom).abs()));
        let fp = stock.bounds.footprint();
        let inside = |lo: f64, hi: f64, tlo: f64, thi: f64| {
            if hi - lo > thi - tlo {
                None
            } else if lo < tlo {
                Some(tlo - lo)
            } else if hi > thi {
                Some(thi - hi)
            } else {
                Some(0.0)
            }
        };
        let to = face.and_then(|(z, t)| {
            let dx = inside(fp.min[0], fp.max[0], t.min[0], t.max[0])?;
            let dy = inside(fp.min[1], fp.max[1], t.min[1], t.max[1])?;
            let p = stock.pose.position;
            Some([p[0] + dx, p[1] + dy, p[2] + z - bottom])
        });
        let help = match to {
            Some(to) => format!(
                "a part waits with its whole bottom face on the table's top: move it onto the table, e.g. to {}",
                at(to)
            ),
            None => {
                "a part waits with its whole bottom face on the table's top: move it onto the table"
                    .to_string()
            }
        };
        GeomError::StockOffTable {
            part: stock.name.to_string(),
            table: self.name.to_string(),
            measured,
            span: stock.span,
            help,
        }
    }
}

/// The diagnostics found, by kind.
#[derive(Default)]
struct Found {
    overlaps: Vec<GeomError>,
    floats: Vec<GeomError>,
    off: Vec<GeomError>,
}

impl Found {
    /// Each kind's first [`MAX_REPORTED`] in source order, the last shown
    /// saying how many more there are.
    fn into_errors(self) -> Vec<GeomError> {
        let mut out = Vec::new();
        for (mut errors, what) in [
            (self.overlaps, "overlap"),
            (self.floats, "float"),
            (self.off, "are off the table"),
        ] {
            errors.sort_by_key(|e| match e {
                GeomError::StockOverlap { span, .. }
                | GeomError::StockFloats { span, .. }
                | GeomError::StockOffTable { span, .. } => span.start,
                _ => u32::MAX,
            });
            let more = errors.len().saturating_sub(MAX_REPORTED);
            errors.truncate(MAX_REPORTED);
            if more > 0
                && let Some(
                    GeomError::StockOverlap { help, .. }
                    | GeomError::StockFloats { help, .. }
                    | GeomError::StockOffTable { help, .. },
                ) = errors.last_mut()
            {
                help.push_str(&format!(
                    " ({more} more stocks that {what} are not shown: only the first {MAX_REPORTED} are)"
                ));
            }
            out.extend(errors);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bridge of `tests/ui/geom/clean_bridge.asm` (P1 and P2, 40 × 40 ×
    /// 20 mm, in stock at (-300, 300) and (-200, 300); the bar P3, 120 × 40 ×
    /// 10 mm, at (-300, 420); the table 1200 mm square, its top at z = 0)
    /// with one line replaced, and its stock diagnostics.
    fn stock_errors(line: &str, with: &str) -> Vec<GeomError> {
        let source = include_str!("../../tests/ui/geom/clean_bridge.asm");
        assert!(source.contains(line), "{line}");
        let ast = crate::syntax::parse(&source.replace(line, with)).expect("it parses");
        let model = crate::sema::analyse(&ast).model.expect("a model");
        let scene = Scene::build(&model).unwrap_or_else(|_| panic!("the scene builds"));
        check(&model, &scene)
    }

    fn only(errors: Vec<GeomError>) -> GeomError {
        assert_eq!(errors.len(), 1, "{errors:?}");
        errors.into_iter().next().expect("one")
    }

    #[test]
    fn the_clean_bridge_has_no_stock_diagnostics() {
        assert_eq!(stock_errors("", ""), vec![]);
    }

    #[test]
    fn a_stock_20_mm_into_another_overlaps_it_by_16000_mm3() {
        // P2 at x = -280 covers [-280, -240]: 20 × 40 × 20 mm of P1's [-300, -260].
        let e = only(stock_errors("stock P2 at (-200,", "stock P2 at (-280,"));
        let GeomError::StockOverlap {
            part,
            other,
            volume,
            help,
            ..
        } = e
        else {
            panic!("{e:?}")
        };
        assert_eq!((part.as_str(), other.as_str()), ("P2", "the stock of `P1`"));
        assert_eq!(volume, "16000 mm³");
        assert!(
            help.ends_with(
                "moved 20 mm along +x, to (-260, 300, 0) mm, `P2` clears the stock of `P1`"
            ),
            "{help}"
        );
    }

    #[test]
    fn a_stock_where_p1_is_placed_overlaps_its_final_pose_by_8000_mm3() {
        // P3's stock [180, 300] × [-40, 0] × [0, 10] meets P1 at [200, 240] × [-20, 20] × [0, 20].
        let e = only(stock_errors(
            "stock P3 at (-300, 420, 0)",
            "stock P3 at (180, -40, 0)",
        ));
        let GeomError::StockOverlap {
            other,
            volume,
            help,
            ..
        } = e
        else {
            panic!("{e:?}")
        };
        assert_eq!(other, "the final pose of `P1`");
        assert_eq!(volume, "8000 mm³");
        assert!(
            help.ends_with("moved 20 mm along -y, to (180, -60, 0) mm, it clears `P1`"),
            "{help}"
        );
    }

    #[test]
    fn a_stock_at_its_own_final_pose_is_not_an_overlap() {
        assert_eq!(
            stock_errors("stock P1 at (-300, 300, 0)", "stock P1 at (200, -20, 0)"),
            vec![]
        );
    }

    #[test]
    fn a_stock_50_mm_up_floats_by_50_mm() {
        let e = only(stock_errors(
            "stock P2 at (-200, 300, 0)",
            "stock P2 at (-200, 300, 50)",
        ));
        let GeomError::StockFloats { gap, help, .. } = e else {
            panic!("{e:?}")
        };
        assert_eq!(gap, "50 mm");
        assert!(help.ends_with("at (-200, 300, 0) mm"), "{help}");
    }

    #[test]
    fn a_stock_5_mm_down_overlaps_the_table_by_8000_mm3() {
        let e = only(stock_errors(
            "stock P1 at (-300, 300, 0)",
            "stock P1 at (-300, 300, -5)",
        ));
        let GeomError::StockOverlap {
            other,
            volume,
            help,
            ..
        } = e
        else {
            panic!("{e:?}")
        };
        assert_eq!(
            (other.as_str(), volume.as_str()),
            ("the table `Table`", "8000 mm³")
        );
        assert!(help.starts_with("raise it by 5 mm"), "{help}");
        assert!(help.ends_with("at (-300, 300, 0) mm"), "{help}");
    }

    #[test]
    fn a_stock_40_mm_over_the_edge_overhangs_by_1600_mm2() {
        // P3 at x = 520 covers [520, 640]: 40 of its 120 mm beyond the table's edge at 600.
        let e = only(stock_errors(
            "stock P3 at (-300, 420, 0)",
            "stock P3 at (520, 420, 0)",
        ));
        let GeomError::StockOffTable { measured, help, .. } = e else {
            panic!("{e:?}")
        };
        assert_eq!(
            measured,
            "1600 mm² of its bottom face (33.3 %) is not over the table's top"
        );
        assert!(help.ends_with("e.g. to (480, 420, 0) mm"), "{help}");
    }

    #[test]
    fn a_stock_beside_the_table_has_nothing_under_it() {
        let e = only(stock_errors(
            "stock P3 at (-300, 420, 0)",
            "stock P3 at (900, 0, 30)",
        ));
        let GeomError::StockOffTable { measured, help, .. } = e else {
            panic!("{e:?}")
        };
        assert_eq!(measured, "nothing of the table is under it");
        assert!(help.ends_with("e.g. to (480, 0, 0) mm"), "{help}");
    }

    #[test]
    fn each_kind_stops_at_20_and_counts_the_rest() {
        let errors: Vec<GeomError> = (0..25)
            .map(|i| GeomError::StockFloats {
                part: format!("P{i}"),
                table: "Table".into(),
                gap: "1 mm".into(),
                span: crate::syntax::Span {
                    start: 100 - i,
                    end: 101 - i,
                },
                help: "lower it".into(),
            })
            .collect();
        let shown = Found {
            floats: errors,
            ..Found::default()
        }
        .into_errors();
        assert_eq!(shown.len(), 20);
        // In source order: P24 first, P5 last, with the count.
        let names: Vec<&str> = shown
            .iter()
            .filter_map(|e| match e {
                GeomError::StockFloats { part, help, .. } => Some((part.as_str(), help)),
                _ => None,
            })
            .map(|(p, _)| p)
            .collect();
        assert_eq!((names[0], names[19]), ("P24", "P5"));
        let GeomError::StockFloats { help, .. } = &shown[19] else {
            panic!()
        };
        assert_eq!(
            help,
            "lower it (5 more stocks that float are not shown: only the first 20 are)"
        );
    }
}
