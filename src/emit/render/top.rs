//! `topview.svg`: the workcell seen from above, the overlapping footprints in red.

use super::{arrow_marker, colour, heading, text_width};
use crate::emit::svg::{self, Svg};
use crate::geom::Scene;
use crate::geom::region::{Outline, Rect};
use crate::sema::model::Model;

const MARGIN: f64 = 30.0;
const TOP: f64 = 50.0;
const DRAWING: f64 = 720.0;
const LINE: f64 = 17.0;

/// The workcell seen from above: each part's footprint in its final pose
/// (holes included), labelled, the overlaps of footprints in translucent red
/// and listed in a legend, a scale bar in millimetres.
pub fn top_view_svg(model: &Model, scene: &Scene) -> String {
    let names: Vec<&str> = model.parts.iter().map(|p| p.name.as_str()).collect();
    let bounds: Vec<Option<Rect>> = scene.footprints.iter().map(|f| f.bounds()).collect();
    let view = View::around(&bounds);
    let pairs: Vec<(usize, usize)> = scene
        .overlapping_footprints()
        .into_iter()
        .map(|(a, b)| (a.0, b.0))
        .collect();
    let legend = Legend::new(&names, &pairs, MARGIN + view.draw[0] + 30.0);
    let width = legend.x + legend.width + MARGIN;
    let height = (TOP + view.draw[1] + 70.0).max(TOP + legend.height + MARGIN);

    let mut svg = Svg::new(width, height);
    heading(
        &mut svg,
        MARGIN,
        &format!(
            "Top view of {}: footprints in their final poses",
            model.program.name
        ),
    );
    let (frame_x, frame_y) = (MARGIN, TOP);
    svg.leaf(
        "rect",
        &[
            ("class", &"view"),
            ("x", &frame_x),
            ("y", &frame_y),
            ("width", &view.draw[0]),
            ("height", &view.draw[1]),
            ("fill", &"#fbfbf8"),
            ("stroke", &"#cccccc"),
        ],
    );
    footprints(&mut svg, scene, &names, &view);
    overlaps(&mut svg, scene, &names, &pairs, &view);
    labels(&mut svg, &bounds, &names, &view);
    let bar_y = TOP + view.draw[1] + 30.0;
    scale_bar(&mut svg, &view, bar_y);
    axes(&mut svg, MARGIN + view.draw[0] - 50.0, bar_y + 10.0);
    legend.draw(&mut svg, &names, &pairs);
    svg.finish()
}

/// The drawing's window on the workcell: metres to pixels, x to the right and
/// y up (SVG's y goes down, so it is flipped).
struct View {
    /// The part of the plane shown, metres.
    shown: Rect,
    /// Pixels per metre.
    scale: f64,
    /// The drawing's width and height, pixels.
    draw: [f64; 2],
}

impl View {
    /// The parts' bounds with a margin of 8 % of the larger side.
    fn around(bounds: &[Option<Rect>]) -> View {
        let all = bounds
            .iter()
            .flatten()
            .copied()
            .reduce(|a, b| a.union(&b))
            .unwrap_or(Rect {
                min: [-0.5, -0.5],
                max: [0.5, 0.5],
            });
        let side = (all.max[0] - all.min[0])
            .max(all.max[1] - all.min[1])
            .max(1e-3);
        let pad = side * 0.08;
        let shown = Rect {
            min: [all.min[0] - pad, all.min[1] - pad],
            max: [all.max[0] + pad, all.max[1] + pad],
        };
        let (view_w, view_h) = (shown.max[0] - shown.min[0], shown.max[1] - shown.min[1]);
        let scale = DRAWING / view_w.max(view_h);
        View {
            shown,
            scale,
            draw: [view_w * scale, view_h * scale],
        }
    }

    fn to_px(&self, p: [f64; 2]) -> [f64; 2] {
        [
            MARGIN + (p[0] - self.shown.min[0]) * self.scale,
            TOP + (self.shown.max[1] - p[1]) * self.scale,
        ]
    }

    /// The outlines as one SVG path, holes included.
    fn rings(&self, outlines: &[Outline]) -> String {
        let rings: Vec<Vec<[f64; 2]>> = outlines
            .iter()
            .flat_map(|o| std::iter::once(&o.exterior).chain(o.holes.iter()))
            .map(|ring| ring.iter().map(|&p| self.to_px(p)).collect())
            .collect();
        svg::rings_path(&rings)
    }
}

/// Footprints, in the taught order (the first placed at the bottom).
fn footprints(svg: &mut Svg, scene: &Scene, names: &[&str], view: &View) {
    svg.open("g", &[("class", &"footprints"), ("stroke-width", &1.2)]);
    for (i, footprint) in scene.footprints.iter().enumerate() {
        let d = view.rings(&footprint.polygons());
        svg.leaf(
            "path",
            &[
                ("class", &"footprint"),
                ("data-part", &names[i]),
                ("d", &d),
                ("fill", &colour(i)),
                ("fill-opacity", &0.22),
                ("stroke", &colour(i)),
                ("fill-rule", &"evenodd"),
            ],
        );
    }
    svg.close();
}

/// Where footprints overlap, in translucent red.
fn overlaps(svg: &mut Svg, scene: &Scene, names: &[&str], pairs: &[(usize, usize)], view: &View) {
    svg.open("g", &[("class", &"overlaps")]);
    for &(a, b) in pairs {
        let region = scene.footprints[a].intersection(&scene.footprints[b]);
        let d = view.rings(&region.polygons());
        let both = format!("{} {}", names[a], names[b]);
        svg.leaf(
            "path",
            &[
                ("class", &"overlap"),
                ("data-parts", &both),
                ("d", &d),
                ("fill", &"#e41a1c"),
                ("fill-opacity", &0.12),
                ("stroke", &"#e41a1c"),
                ("stroke-opacity", &0.7),
                ("stroke-width", &0.8),
                ("fill-rule", &"evenodd"),
            ],
        );
    }
    svg.close();
}

/// Labels at the centres of the parts' bounds, moved down where they would collide.
fn labels(svg: &mut Svg, bounds: &[Option<Rect>], names: &[&str], view: &View) {
    svg.open(
        "g",
        &[
            ("class", &"labels"),
            ("text-anchor", &"middle"),
            ("font-size", &12usize),
        ],
    );
    let mut taken: Vec<[f64; 4]> = Vec::new();
    for (i, b) in bounds.iter().enumerate() {
        let Some(b) = b else { continue };
        let c = view.to_px([(b.min[0] + b.max[0]) / 2.0, (b.min[1] + b.max[1]) / 2.0]);
        let half = text_width(names[i], 12.0) / 2.0 + 2.0;
        let mut y = c[1];
        let clashes = |y: f64, taken: &[[f64; 4]]| {
            taken.iter().any(|t| {
                c[0] - half < t[2] && t[0] < c[0] + half && y - 8.0 < t[3] && t[1] < y + 8.0
            })
        };
        let mut tries = 0;
        while clashes(y, &taken) && tries < 50 {
            y += 15.0;
            tries += 1;
        }
        taken.push([c[0] - half, y - 8.0, c[0] + half, y + 8.0]);
        let baseline = y + 4.0;
        svg.text(
            "text",
            &[
                ("class", &"part-label"),
                ("x", &c[0]),
                ("y", &baseline),
                ("stroke", &"white"),
                ("stroke-width", &3.0),
                ("stroke-opacity", &0.8),
                ("paint-order", &"stroke"),
            ],
            names[i],
        );
    }
    svg.close();
}

/// The scale bar, in millimetres, under the drawing at height `by`.
fn scale_bar(svg: &mut Svg, view: &View, by: f64) {
    let view_mm = (view.shown.max[0] - view.shown.min[0]) * 1000.0;
    let bar_mm = svg::nice_step(view_mm, 5.0);
    let bar_px = bar_mm / 1000.0 * view.scale;
    let bx = MARGIN;
    svg.open(
        "g",
        &[
            ("class", &"scale-bar"),
            ("stroke", &"#222222"),
            ("stroke-width", &1.5),
        ],
    );
    let (bx2, tick_top, tick_bottom) = (bx + bar_px, by - 5.0, by + 5.0);
    svg.leaf(
        "line",
        &[("x1", &bx), ("y1", &by), ("x2", &bx2), ("y2", &by)],
    );
    for x in [bx, bx + bar_px / 2.0, bx2] {
        svg.leaf(
            "line",
            &[
                ("x1", &x),
                ("y1", &tick_top),
                ("x2", &x),
                ("y2", &tick_bottom),
            ],
        );
    }
    let label_x = bx2 + 8.0;
    let label_y = by + 4.0;
    svg.text(
        "text",
        &[
            ("x", &label_x),
            ("y", &label_y),
            ("stroke", &"none"),
            ("fill", &"#222222"),
        ],
        &format!("{} mm", svg::tick_label(bar_mm, bar_mm)),
    );
    svg.close();
}

/// The axes, x to the right and y up, from `(ax, ay)`.
fn axes(svg: &mut Svg, ax: f64, ay: f64) {
    arrow_marker(svg, "axis", "#222222");
    svg.open(
        "g",
        &[
            ("class", &"axes"),
            ("stroke", &"#222222"),
            ("stroke-width", &1.2),
        ],
    );
    let (ax2, ay2) = (ax + 34.0, ay - 34.0);
    svg.leaf(
        "line",
        &[
            ("x1", &ax),
            ("y1", &ay),
            ("x2", &ax2),
            ("y2", &ay),
            ("marker-end", &"url(#axis)"),
        ],
    );
    svg.leaf(
        "line",
        &[
            ("x1", &ax),
            ("y1", &ay),
            ("x2", &ax),
            ("y2", &ay2),
            ("marker-end", &"url(#axis)"),
        ],
    );
    let (xl, yl) = (ax2 + 4.0, ay + 4.0);
    svg.text("text", &[("x", &xl), ("y", &yl), ("stroke", &"none")], "x");
    let (xl, yl) = (ax - 3.0, ay2 - 4.0);
    svg.text("text", &[("x", &xl), ("y", &yl), ("stroke", &"none")], "y");
    svg.close();
}

/// The legend, to the right of the drawing: the parts, then the overlapping pairs.
struct Legend {
    x: f64,
    width: f64,
    height: f64,
    overlaps_title: String,
}

fn pair_text(names: &[&str], (a, b): (usize, usize)) -> String {
    format!("{} × {}", names[a], names[b])
}

impl Legend {
    fn new(names: &[&str], pairs: &[(usize, usize)], x: f64) -> Legend {
        let overlaps_title = format!(
            "Overlapping footprints: {} pair{}",
            pairs.len(),
            if pairs.len() == 1 { "" } else { "s" }
        );
        let width = names
            .iter()
            .map(|n| text_width(n, 12.0) + 24.0)
            .chain(
                pairs
                    .iter()
                    .map(|&p| text_width(&pair_text(names, p), 12.0) + 24.0),
            )
            .chain([text_width(&overlaps_title, 12.0)])
            .fold(160.0, f64::max);
        let height = (names.len() + pairs.len()) as f64 * LINE + 3.0 * LINE;
        Legend {
            x,
            width,
            height,
            overlaps_title,
        }
    }

    fn draw(&self, svg: &mut Svg, names: &[&str], pairs: &[(usize, usize)]) {
        let legend_x = self.x;
        svg.open("g", &[("class", &"legend")]);
        let mut y = TOP + 12.0;
        svg.text(
            "text",
            &[("x", &legend_x), ("y", &y), ("font-weight", &"bold")],
            "Parts (taught order)",
        );
        for (i, name) in names.iter().enumerate() {
            y += LINE;
            swatch(svg, legend_x, y, colour(i));
            let tx = legend_x + 18.0;
            svg.text("text", &[("x", &tx), ("y", &y)], name);
        }
        y += 1.5 * LINE;
        svg.text(
            "text",
            &[("x", &legend_x), ("y", &y), ("font-weight", &"bold")],
            &self.overlaps_title,
        );
        for &pair in pairs {
            y += LINE;
            swatch(svg, legend_x, y, "#e41a1c");
            let tx = legend_x + 18.0;
            svg.text(
                "text",
                &[("class", &"pair"), ("x", &tx), ("y", &y)],
                &pair_text(names, pair),
            );
        }
        svg.close();
    }
}

/// A legend's square of colour, on the line whose baseline is `y`.
fn swatch(svg: &mut Svg, x: f64, y: f64, colour: &str) {
    let sy = y - 10.0;
    svg.leaf(
        "rect",
        &[
            ("x", &x),
            ("y", &sy),
            ("width", &12.0),
            ("height", &12.0),
            ("fill", &colour),
            ("fill-opacity", &0.35),
            ("stroke", &colour),
        ],
    );
}
