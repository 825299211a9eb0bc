//! The pictures of `asmc render`: the constraint graph and the feasible
//! assembly tree (as DOT and drawn as SVG), the workcell seen from above and
//! the joints' motion against time. Every picture is deterministic: the same
//! program gives the same bytes (numbers are written with fixed decimals).
//!
//! What each file shows is described in `docs/pictures.md`.

use super::svg::{self, Svg, num};
use crate::geom::Scene;
use crate::geom::region::{Outline, Rect};
use crate::plan::Plan;
use crate::plan::graph::{self, TreeNode};
use crate::sema::model::Model;
use crate::traj::{Sample, Trajectory};

/// The most nodes of the assembly tree drawn in `tree.svg`.
pub const TREE_SVG_NODES: usize = 200;
/// The most nodes of the assembly tree written to `tree.dot`.
pub const TREE_DOT_NODES: usize = 500;
/// The rate at which `joints.svg` samples the trajectory, in samples per second.
pub const JOINT_RATE: f64 = 50.0;

/// Every picture of a compiled, planned program: `(file name, contents)`, by name.
pub fn render(
    model: &Model,
    plan: &Plan,
    trajectory: &Trajectory,
    scene: &Scene,
) -> Vec<(String, String)> {
    vec![
        ("cg.dot".into(), graph::constraint_graph_dot(plan)),
        ("cg.svg".into(), constraint_graph_svg(plan)),
        ("joints.svg".into(), joints_svg(trajectory)),
        ("topview.svg".into(), top_view_svg(model, scene)),
        (
            "tree.dot".into(),
            graph::assembly_tree_dot(plan, TREE_DOT_NODES),
        ),
        ("tree.svg".into(), assembly_tree_svg(plan, TREE_SVG_NODES)),
    ]
}

/// The colours of parts, by taught index (cycled).
const PALETTE: [&str; 10] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22",
    "#7f7f7f", "#393b79",
];

fn colour(i: usize) -> &'static str {
    PALETTE[i % PALETTE.len()]
}

/// An estimate of the width of `text` in pixels at `size` px (Helvetica-like).
fn text_width(text: &str, size: f64) -> f64 {
    text.chars().count() as f64 * size * 0.6
}

/// A filled arrowhead for `marker-end`, in `colour`.
fn arrow_marker(svg: &mut Svg, id: &str, colour: &str) {
    svg.open("defs", &[]);
    svg.open(
        "marker",
        &[
            ("id", &id),
            ("viewBox", &"0 0 10 10"),
            ("refX", &"10"),
            ("refY", &"5"),
            ("markerWidth", &"7"),
            ("markerHeight", &"7"),
            ("orient", &"auto"),
        ],
    );
    svg.leaf("path", &[("d", &"M0 0 L10 5 L0 10 Z"), ("fill", &colour)]);
    svg.close();
    svg.close();
}

/// A labelled rounded box centred at `(x, y)`.
fn labelled_box(
    svg: &mut Svg,
    class: &str,
    label: &str,
    centre: [f64; 2],
    size: [f64; 2],
    dashed: bool,
) {
    svg.open("g", &[("class", &class), ("data-name", &label)]);
    let (x, y) = (centre[0] - size[0] / 2.0, centre[1] - size[1] / 2.0);
    let mut attrs: Vec<(&str, &dyn svg::Value)> = vec![
        ("x", &x),
        ("y", &y),
        ("width", &size[0]),
        ("height", &size[1]),
        ("rx", &6.0),
        ("fill", &"#f4f7fb"),
        ("stroke", &"#34495e"),
        ("stroke-width", &1.2),
    ];
    if dashed {
        attrs.push(("stroke-dasharray", &"4 3"));
    }
    svg.leaf("rect", &attrs);
    let baseline = centre[1] + 4.0;
    svg.text(
        "text",
        &[
            ("x", &centre[0]),
            ("y", &baseline),
            ("text-anchor", &"middle"),
        ],
        label,
    );
    svg.close();
}

// ---------------------------------------------------------------------------
// The constraint graph

/// The layer of each row (0 = table, 1…n = parts): the length of the longest
/// path to it over `edges`; rows on a cycle (none in a plan) go below the rest.
pub fn layers(size: usize, edges: &[(usize, usize)]) -> Vec<usize> {
    let mut indegree = vec![0usize; size];
    let mut out: Vec<Vec<usize>> = vec![Vec::new(); size];
    for &(i, j) in edges {
        if i < size && j < size {
            out[i].push(j);
            indegree[j] += 1;
        }
    }
    let mut layer = vec![0usize; size];
    let mut done = vec![false; size];
    // Kahn's order, smallest index first, so that it is deterministic.
    let mut ready: std::collections::BTreeSet<usize> =
        (0..size).filter(|&i| indegree[i] == 0).collect();
    while let Some(i) = ready.pop_first() {
        done[i] = true;
        for &j in &out[i] {
            layer[j] = layer[j].max(layer[i] + 1);
            indegree[j] -= 1;
            if indegree[j] == 0 {
                ready.insert(j);
            }
        }
    }
    let deepest = layer.iter().copied().max().unwrap_or(0);
    for i in 0..size {
        if !done[i] {
            layer[i] = deepest + 1;
        }
    }
    layer
}

/// The constraint graph CG drawn in layers from the table: a node's layer is
/// the length of the longest path to it, nodes within a layer in taught
/// order; an edge that spans several layers bends through a slot in each.
pub fn constraint_graph_svg(plan: &Plan) -> String {
    const BOX_H: f64 = 28.0;
    const ROW: f64 = 84.0;
    const GAP: f64 = 28.0;
    const SLOT: f64 = 14.0;
    const MARGIN: f64 = 30.0;
    const TOP: f64 = 56.0;

    let size = plan.parts.len() + 1;
    let edges = plan.matrices.direct_constraints();
    let layer = layers(size, &edges);
    let depth = layer.iter().copied().max().unwrap_or(0) + 1;

    // What sits in each layer: nodes, and slots for edges passing through.
    #[derive(Clone, Copy)]
    enum Item {
        Node(usize),
        Slot(usize, u32),
    }
    // Sorted by key: a node by its index, a slot after the node it leads to.
    type Key = (usize, usize, usize);
    let mut rows: Vec<Vec<(Key, Item)>> = vec![Vec::new(); depth];
    for i in 0..size {
        rows[layer[i]].push(((i, 0, 0), Item::Node(i)));
    }
    for (e, &(i, j)) in edges.iter().enumerate() {
        for (k, row) in rows
            .iter_mut()
            .enumerate()
            .take(layer[j])
            .skip(layer[i] + 1)
        {
            row.push(((j, 1, i), Item::Slot(e, k as u32)));
        }
    }
    let width_of = |item: &Item| match item {
        Item::Node(i) => (text_width(plan.name(*i), 13.0) + 24.0).max(56.0),
        Item::Slot(..) => SLOT,
    };
    let mut row_widths = Vec::with_capacity(depth);
    for row in &mut rows {
        row.sort_by_key(|(key, _)| *key);
        let total: f64 = row.iter().map(|(_, item)| width_of(item)).sum::<f64>()
            + GAP * row.len().saturating_sub(1) as f64;
        row_widths.push(total);
    }
    let title = format!(
        "Constraint graph CG: {} direct constraint{}",
        edges.len(),
        if edges.len() == 1 { "" } else { "s" }
    );
    let width = (row_widths.iter().copied().fold(0.0, f64::max) + 2.0 * MARGIN)
        .max(text_width(&title, 15.0) + 2.0 * MARGIN);
    let height = TOP + depth as f64 * ROW - (ROW - BOX_H) + MARGIN;

    let mut centre = vec![[0.0; 2]; size];
    let mut box_width = vec![0.0; size];
    let mut slots: std::collections::BTreeMap<(usize, u32), [f64; 2]> = Default::default();
    for (r, row) in rows.iter().enumerate() {
        let y = TOP + BOX_H / 2.0 + r as f64 * ROW;
        let mut x = (width - row_widths[r]) / 2.0;
        for (_, item) in row {
            let w = width_of(item);
            match *item {
                Item::Node(i) => {
                    centre[i] = [x + w / 2.0, y];
                    box_width[i] = w;
                }
                Item::Slot(e, k) => {
                    slots.insert((e, k), [x + w / 2.0, y]);
                }
            }
            x += w + GAP;
        }
    }

    let mut svg = Svg::new(width, height);
    arrow_marker(&mut svg, "arrow", "#34495e");
    heading(&mut svg, MARGIN, &title);
    svg.open(
        "g",
        &[
            ("class", &"edges"),
            ("fill", &"none"),
            ("stroke", &"#34495e"),
            ("stroke-width", &1.4),
        ],
    );
    for (e, &(i, j)) in edges.iter().enumerate() {
        let mut path = vec![[centre[i][0], centre[i][1] + BOX_H / 2.0]];
        for k in layer[i] + 1..layer[j] {
            let s = slots[&(e, k as u32)];
            path.push([s[0], s[1] - BOX_H / 2.0]);
            path.push([s[0], s[1] + BOX_H / 2.0]);
        }
        path.push([centre[j][0], centre[j][1] - BOX_H / 2.0]);
        let points = svg::points(&path);
        svg.leaf(
            "polyline",
            &[
                ("class", &"edge"),
                ("data-from", &plan.name(i)),
                ("data-to", &plan.name(j)),
                ("points", &points),
                ("marker-end", &"url(#arrow)"),
            ],
        );
    }
    svg.close();
    for i in 0..size {
        labelled_box(
            &mut svg,
            "node",
            plan.name(i),
            centre[i],
            [box_width[i], BOX_H],
            false,
        );
    }
    svg.finish()
}

// ---------------------------------------------------------------------------
// The feasible assembly tree

/// The feasible assembly tree drawn top-down, a row per depth, the leaves
/// evenly spaced; cut after `budget` nodes, with a note when it is.
pub fn assembly_tree_svg(plan: &Plan, budget: usize) -> String {
    const BOX_H: f64 = 22.0;
    const ROW: f64 = 56.0;
    const MARGIN: f64 = 30.0;
    const TOP: f64 = 56.0;

    let (root, cut) = graph::assembly_tree(plan, budget);
    struct Placed {
        label: String,
        x: f64,
        depth: usize,
        parent: Option<usize>,
        leaf: bool,
    }
    let label_width = std::iter::once(plan.table.as_str())
        .chain(plan.parts.iter().map(String::as_str))
        .map(|name| text_width(name, 11.0) + 14.0)
        .fold(36.0, f64::max);
    let pitch = label_width + 8.0;
    fn place(
        plan: &Plan,
        node: &TreeNode,
        depth: usize,
        parent: Option<usize>,
        pitch: f64,
        leaves: &mut usize,
        out: &mut Vec<Placed>,
    ) -> f64 {
        let me = out.len();
        out.push(Placed {
            label: node
                .part
                .map_or(plan.table.clone(), |p| plan.parts[p].clone()),
            x: 0.0,
            depth,
            parent,
            leaf: node.children.is_empty(),
        });
        let x = if node.children.is_empty() {
            *leaves += 1;
            MARGIN + pitch / 2.0 + (*leaves - 1) as f64 * pitch
        } else {
            let xs: Vec<f64> = node
                .children
                .iter()
                .map(|c| place(plan, c, depth + 1, Some(me), pitch, leaves, out))
                .collect();
            (xs[0] + xs[xs.len() - 1]) / 2.0
        };
        out[me].x = x;
        x
    }
    let mut nodes = Vec::new();
    let mut leaves = 0;
    place(plan, &root, 0, None, pitch, &mut leaves, &mut nodes);

    let complete = plan.parts.len();
    let sequences = plan
        .sequence_count()
        .map_or("uncounted".to_string(), |c| c.to_string());
    let title = format!(
        "Feasible assembly tree: {sequences} sequence{}",
        if sequences == "1" { "" } else { "s" }
    );
    let note = format!("cut after {budget} nodes");
    let deepest = nodes.iter().map(|n| n.depth).max().unwrap_or(0);
    let width = (2.0 * MARGIN + leaves as f64 * pitch)
        .max(text_width(&title, 15.0) + 2.0 * MARGIN)
        .max(text_width(&note, 13.0) + 2.0 * MARGIN);
    let mut height = TOP + deepest as f64 * ROW + BOX_H + MARGIN;
    if cut {
        height += 24.0;
    }
    let y_of = |depth: usize| TOP + BOX_H / 2.0 + depth as f64 * ROW;

    let mut svg = Svg::new(width, height);
    heading(&mut svg, MARGIN, &title);
    svg.open(
        "g",
        &[
            ("class", &"tree-edges"),
            ("stroke", &"#34495e"),
            ("stroke-width", &1.0),
        ],
    );
    for node in &nodes {
        if let Some(p) = node.parent {
            let parent = &nodes[p];
            let (x1, y1) = (parent.x, y_of(parent.depth) + BOX_H / 2.0);
            let (x2, y2) = (node.x, y_of(node.depth) - BOX_H / 2.0);
            svg.leaf(
                "line",
                &[
                    ("class", &"tree-edge"),
                    ("x1", &x1),
                    ("y1", &y1),
                    ("x2", &x2),
                    ("y2", &y2),
                ],
            );
        }
    }
    svg.close();
    svg.open("g", &[("font-size", &11usize)]);
    for node in &nodes {
        // A leaf short of the last part is where the tree was cut.
        let unfinished = node.leaf && node.depth < complete;
        labelled_box(
            &mut svg,
            if unfinished {
                "tree-node cut-here"
            } else {
                "tree-node"
            },
            &node.label,
            [node.x, y_of(node.depth)],
            [label_width, BOX_H],
            unfinished,
        );
    }
    svg.close();
    if cut {
        let y = height - MARGIN + 4.0;
        svg.text(
            "text",
            &[
                ("class", &"cut"),
                ("x", &MARGIN),
                ("y", &y),
                ("font-size", &13usize),
                ("fill", &"#c0392b"),
            ],
            &format!("{note} (dashed boxes: branches not drawn)"),
        );
    }
    svg.finish()
}

// ---------------------------------------------------------------------------
// The top view

/// The workcell seen from above: each part's footprint in its final pose
/// (holes included), labelled, the overlaps of footprints in translucent red
/// and listed in a legend, a scale bar in millimetres.
pub fn top_view_svg(model: &Model, scene: &Scene) -> String {
    const MARGIN: f64 = 30.0;
    const TOP: f64 = 50.0;
    const DRAWING: f64 = 720.0;
    const LINE: f64 = 17.0;

    let names: Vec<&str> = model.parts.iter().map(|p| p.name.as_str()).collect();
    let bounds: Vec<Option<Rect>> = scene.footprints.iter().map(|f| f.bounds()).collect();
    let all = bounds
        .iter()
        .flatten()
        .copied()
        .reduce(|a, b| a.union(&b))
        .unwrap_or(Rect {
            min: [-0.5, -0.5],
            max: [0.5, 0.5],
        });
    // The view: the parts' bounds with a margin of 8 % of the larger side.
    let side = (all.max[0] - all.min[0])
        .max(all.max[1] - all.min[1])
        .max(1e-3);
    let pad = side * 0.08;
    let view = Rect {
        min: [all.min[0] - pad, all.min[1] - pad],
        max: [all.max[0] + pad, all.max[1] + pad],
    };
    let (view_w, view_h) = (view.max[0] - view.min[0], view.max[1] - view.min[1]);
    let scale = DRAWING / view_w.max(view_h);
    let (draw_w, draw_h) = (view_w * scale, view_h * scale);
    // x to the right, y up: SVG's y goes down, so it is flipped.
    let to_px = |p: [f64; 2]| {
        [
            MARGIN + (p[0] - view.min[0]) * scale,
            TOP + (view.max[1] - p[1]) * scale,
        ]
    };
    let rings = |outlines: &[Outline]| -> String {
        let rings: Vec<Vec<[f64; 2]>> = outlines
            .iter()
            .flat_map(|o| std::iter::once(&o.exterior).chain(o.holes.iter()))
            .map(|ring| ring.iter().map(|&p| to_px(p)).collect())
            .collect();
        svg::rings_path(&rings)
    };

    let pairs: Vec<(usize, usize)> = scene
        .overlapping_footprints()
        .into_iter()
        .map(|(a, b)| (a.0, b.0))
        .collect();

    // The legend, to the right of the drawing.
    let legend_x = MARGIN + draw_w + 30.0;
    let pair_text = |&(a, b): &(usize, usize)| format!("{} × {}", names[a], names[b]);
    let overlaps_title = format!(
        "Overlapping footprints: {} pair{}",
        pairs.len(),
        if pairs.len() == 1 { "" } else { "s" }
    );
    let legend_w = names
        .iter()
        .map(|n| text_width(n, 12.0) + 24.0)
        .chain(pairs.iter().map(|p| text_width(&pair_text(p), 12.0) + 24.0))
        .chain([text_width(&overlaps_title, 12.0)])
        .fold(160.0, f64::max);
    let legend_h = (names.len() + pairs.len()) as f64 * LINE + 3.0 * LINE;
    let width = legend_x + legend_w + MARGIN;
    let height = (TOP + draw_h + 70.0).max(TOP + legend_h + MARGIN);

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
            ("width", &draw_w),
            ("height", &draw_h),
            ("fill", &"#fbfbf8"),
            ("stroke", &"#cccccc"),
        ],
    );

    // Footprints, in the taught order (the first placed at the bottom).
    svg.open("g", &[("class", &"footprints"), ("stroke-width", &1.2)]);
    for (i, footprint) in scene.footprints.iter().enumerate() {
        let d = rings(&footprint.polygons());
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

    // Where footprints overlap, in translucent red.
    svg.open("g", &[("class", &"overlaps")]);
    for &(a, b) in &pairs {
        let region = scene.footprints[a].intersection(&scene.footprints[b]);
        let d = rings(&region.polygons());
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

    // Labels at the centres of the parts' bounds, moved down where they would collide.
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
        let c = to_px([(b.min[0] + b.max[0]) / 2.0, (b.min[1] + b.max[1]) / 2.0]);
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

    // The scale bar, in millimetres, and the axes.
    let view_mm = view_w * 1000.0;
    let bar_mm = svg::nice_step(view_mm, 5.0);
    let bar_px = bar_mm / 1000.0 * scale;
    let (bx, by) = (MARGIN, TOP + draw_h + 30.0);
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
    // x to the right and y up, drawn at the right end of the bar's line.
    let ax = MARGIN + draw_w - 50.0;
    let ay = by + 10.0;
    arrow_marker(&mut svg, "axis", "#222222");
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

    // The legend: the parts, then the overlapping pairs.
    svg.open("g", &[("class", &"legend")]);
    let mut y = TOP + 12.0;
    svg.text(
        "text",
        &[("x", &legend_x), ("y", &y), ("font-weight", &"bold")],
        "Parts (taught order)",
    );
    for (i, name) in names.iter().enumerate() {
        y += LINE;
        let sy = y - 10.0;
        svg.leaf(
            "rect",
            &[
                ("x", &legend_x),
                ("y", &sy),
                ("width", &12.0),
                ("height", &12.0),
                ("fill", &colour(i)),
                ("fill-opacity", &0.35),
                ("stroke", &colour(i)),
            ],
        );
        let tx = legend_x + 18.0;
        svg.text("text", &[("x", &tx), ("y", &y)], name);
    }
    y += 1.5 * LINE;
    svg.text(
        "text",
        &[("x", &legend_x), ("y", &y), ("font-weight", &"bold")],
        &overlaps_title,
    );
    for pair in &pairs {
        y += LINE;
        let sy = y - 10.0;
        svg.leaf(
            "rect",
            &[
                ("x", &legend_x),
                ("y", &sy),
                ("width", &12.0),
                ("height", &12.0),
                ("fill", &"#e41a1c"),
                ("fill-opacity", &0.35),
                ("stroke", &"#e41a1c"),
            ],
        );
        let tx = legend_x + 18.0;
        svg.text(
            "text",
            &[("class", &"pair"), ("x", &tx), ("y", &y)],
            &pair_text(pair),
        );
    }
    svg.close();
    svg.finish()
}

// ---------------------------------------------------------------------------
// The joints against time

/// The polyline with the points that lie within a tenth of a pixel of the
/// simplified line left out (Ramer–Douglas–Peucker): the same drawing, a
/// smaller file.
fn simplify(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    const TOLERANCE: f64 = 0.1;
    if points.len() < 3 {
        return points.to_vec();
    }
    let mut keep = vec![false; points.len()];
    keep[0] = true;
    keep[points.len() - 1] = true;
    let mut spans = vec![(0, points.len() - 1)];
    while let Some((first, last)) = spans.pop() {
        let (a, b) = (points[first], points[last]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let length = dx.hypot(dy);
        let distance = |p: [f64; 2]| {
            if length > 0.0 {
                ((p[0] - a[0]) * dy - (p[1] - a[1]) * dx).abs() / length
            } else {
                (p[0] - a[0]).hypot(p[1] - a[1])
            }
        };
        let mut farthest = (0.0, first);
        for (k, &p) in points.iter().enumerate().take(last).skip(first + 1) {
            let d = distance(p);
            if d > farthest.0 {
                farthest = (d, k);
            }
        }
        if farthest.0 > TOLERANCE {
            keep[farthest.1] = true;
            spans.push((first, farthest.1));
            spans.push((farthest.1, last));
        }
    }
    points
        .iter()
        .zip(keep)
        .filter_map(|(&p, k)| k.then_some(p))
        .collect()
}

/// Ticks of `[lo, hi]` at multiples of `step`.
fn ticks(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// For each joint, a plot of its position (solid) and velocity (dashed, on
/// its own axis at the right) against time, sampled at [`JOINT_RATE`] (lower
/// for a cycle so long that it would draw more than 100 000 samples); a
/// vertical line where the task changes, labelled with the task.
pub fn joints_svg(trajectory: &Trajectory) -> String {
    const WIDTH: f64 = 960.0;
    const LEFT: f64 = 80.0;
    const RIGHT: f64 = 80.0;
    const HEAD: f64 = 54.0;
    const PLOT_H: f64 = 170.0;
    const FOOT: f64 = 40.0;
    const TOP: f64 = 44.0;

    let rate = trajectory.picture_rate(JOINT_RATE);
    let samples = trajectory.sample(rate);
    let joints = &trajectory.robot.joints;
    let duration = trajectory.duration();
    let span_t = if duration > 0.0 { duration } else { 1.0 };
    let plot_w = WIDTH - LEFT - RIGHT;
    let block = HEAD + PLOT_H + FOOT;
    let height = TOP + joints.len() as f64 * block + 10.0;
    // Where the task changes: (index of the first sample of the new task).
    let changes: Vec<usize> = (1..samples.len())
        .filter(|&i| samples[i].task != samples[i - 1].task)
        .collect();
    let t_step = svg::nice_step(span_t, 12.0);

    let mut svg = Svg::new(WIDTH, height);
    heading(
        &mut svg,
        LEFT,
        &format!(
            "Joint motion: {} joints, cycle {duration:.3} s, sampled at {} Hz",
            joints.len(),
            (rate * 1000.0).round() / 1000.0
        ),
    );
    for (k, joint) in joints.iter().enumerate() {
        let (factor, unit, vunit) = match joint.unit() {
            "rad" => (180.0 / std::f64::consts::PI, "deg", "deg/s"),
            _ => (1000.0, "mm", "mm/s"),
        };
        let top = TOP + k as f64 * block + HEAD;
        let bottom = top + PLOT_H;
        let right = LEFT + plot_w;
        let value = |s: &Sample| s.positions.get(k).copied().unwrap_or(0.0) * factor;
        let speed = |s: &Sample| s.velocities.get(k).copied().unwrap_or(0.0) * factor;

        // The position axis: the samples' range, widened to whole ticks.
        let (mut lo, mut hi) = samples
            .iter()
            .map(value)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                (l.min(v), h.max(v))
            });
        if !(lo.is_finite() && hi.is_finite()) {
            (lo, hi) = (0.0, 1.0);
        }
        if hi - lo < 1e-6 {
            (lo, hi) = (lo - 1.0, hi + 1.0);
        }
        let p_step = svg::nice_step(hi - lo, 4.0);
        let (lo, hi) = (
            (lo / p_step).floor() * p_step,
            (hi / p_step).ceil() * p_step,
        );
        // The velocity axis: symmetric about zero.
        let v_peak = samples.iter().map(|s| speed(s).abs()).fold(0.0, f64::max);
        let v_peak = if v_peak > 1e-9 { v_peak } else { 1.0 };
        let v_step = svg::nice_step(2.0 * v_peak, 4.0);
        let v_max = (v_peak / v_step).ceil() * v_step;

        let x_of = |t: f64| LEFT + t / span_t * plot_w;
        let y_of = |v: f64| bottom - (v - lo) / (hi - lo) * PLOT_H;
        let yv_of = |v: f64| bottom - (v + v_max) / (2.0 * v_max) * PLOT_H;

        svg.open(
            "g",
            &[("class", &"plot"), ("data-joint", &joint.name.as_str())],
        );
        let title_y = top - HEAD + 16.0;
        svg.text(
            "text",
            &[("x", &LEFT), ("y", &title_y), ("font-weight", &"bold")],
            &format!(
                "{}  ({}): position [{unit}] solid, velocity [{vunit}] dashed",
                joint.name,
                match joint.unit() {
                    "rad" => "revolute",
                    _ => "prismatic",
                }
            ),
        );
        svg.leaf(
            "rect",
            &[
                ("class", &"frame"),
                ("x", &LEFT),
                ("y", &top),
                ("width", &plot_w),
                ("height", &PLOT_H),
                ("fill", &"none"),
                ("stroke", &"#444444"),
            ],
        );
        // Grid and ticks: time below, position left, velocity right.
        svg.open("g", &[("class", &"ticks"), ("font-size", &10usize)]);
        for t in ticks(0.0, span_t, t_step) {
            let x = x_of(t);
            let (y1, y2, ty) = (bottom, bottom + 4.0, bottom + 15.0);
            svg.leaf(
                "line",
                &[
                    ("x1", &x),
                    ("y1", &top),
                    ("x2", &x),
                    ("y2", &bottom),
                    ("stroke", &"#eeeeee"),
                ],
            );
            svg.leaf(
                "line",
                &[
                    ("x1", &x),
                    ("y1", &y1),
                    ("x2", &x),
                    ("y2", &y2),
                    ("stroke", &"#444444"),
                ],
            );
            svg.text(
                "text",
                &[("x", &x), ("y", &ty), ("text-anchor", &"middle")],
                &svg::tick_label(t, t_step),
            );
        }
        let time_x = LEFT + plot_w / 2.0;
        let time_y = bottom + 30.0;
        svg.text(
            "text",
            &[("x", &time_x), ("y", &time_y), ("text-anchor", &"middle")],
            "time [s]",
        );
        for v in ticks(lo, hi, p_step) {
            let y = y_of(v);
            let (x1, ty) = (LEFT - 4.0, y + 3.5);
            let tx = LEFT - 7.0;
            svg.leaf(
                "line",
                &[
                    ("x1", &LEFT),
                    ("y1", &y),
                    ("x2", &right),
                    ("y2", &y),
                    ("stroke", &"#eeeeee"),
                ],
            );
            svg.leaf(
                "line",
                &[
                    ("x1", &x1),
                    ("y1", &y),
                    ("x2", &LEFT),
                    ("y2", &y),
                    ("stroke", &"#444444"),
                ],
            );
            svg.text(
                "text",
                &[("x", &tx), ("y", &ty), ("text-anchor", &"end")],
                &svg::tick_label(v, p_step),
            );
        }
        for v in ticks(-v_max, v_max, v_step) {
            let y = yv_of(v);
            let (x2, tx, ty) = (right + 4.0, right + 7.0, y + 3.5);
            svg.leaf(
                "line",
                &[
                    ("x1", &right),
                    ("y1", &y),
                    ("x2", &x2),
                    ("y2", &y),
                    ("stroke", &"#444444"),
                ],
            );
            svg.text(
                "text",
                &[("x", &tx), ("y", &ty), ("fill", &"#555555")],
                &svg::tick_label(v, v_step),
            );
        }
        let mid = (top + bottom) / 2.0;
        let (ux, vx) = (LEFT - 52.0, right + 58.0);
        let rotate_left = format!("rotate(-90 {} {})", num(ux), num(mid));
        let rotate_right = format!("rotate(90 {} {})", num(vx), num(mid));
        svg.text(
            "text",
            &[
                ("x", &ux),
                ("y", &mid),
                ("text-anchor", &"middle"),
                ("transform", &rotate_left),
            ],
            &format!("position [{unit}]"),
        );
        svg.text(
            "text",
            &[
                ("x", &vx),
                ("y", &mid),
                ("text-anchor", &"middle"),
                ("transform", &rotate_right),
                ("fill", &"#555555"),
            ],
            &format!("velocity [{vunit}]"),
        );
        svg.close();

        // Task boundaries, labelled with the task that begins; the first task at t = 0.
        svg.open("g", &[("class", &"tasks"), ("font-size", &10usize)]);
        let mut row_end = [f64::NEG_INFINITY; 2];
        let mut label = |svg: &mut Svg, x: f64, task: &str| {
            let w = text_width(task, 10.0);
            let row = if x >= row_end[0] + 3.0 { 0 } else { 1 };
            row_end[row] = x + 3.0 + w;
            let (tx, ty) = (x + 3.0, top - 18.0 + row as f64 * 12.0);
            svg.text("text", &[("class", &"task"), ("x", &tx), ("y", &ty)], task);
        };
        if let Some(first) = samples.first() {
            label(&mut svg, LEFT, &first.task);
        }
        for &i in &changes {
            let x = x_of(samples[i].time);
            let task = samples[i].task.as_str();
            svg.leaf(
                "line",
                &[
                    ("class", &"boundary"),
                    ("data-task", &task),
                    ("x1", &x),
                    ("y1", &top),
                    ("x2", &x),
                    ("y2", &bottom),
                    ("stroke", &"#888888"),
                    ("stroke-dasharray", &"3 3"),
                ],
            );
            label(&mut svg, x, task);
        }
        svg.close();

        // The curves: velocity dashed, position solid on top.
        let velocity: Vec<[f64; 2]> = samples
            .iter()
            .map(|s| [x_of(s.time), yv_of(speed(s))])
            .collect();
        let position: Vec<[f64; 2]> = samples
            .iter()
            .map(|s| [x_of(s.time), y_of(value(s))])
            .collect();
        let (velocity, position) = (
            svg::points(&simplify(&velocity)),
            svg::points(&simplify(&position)),
        );
        svg.leaf(
            "polyline",
            &[
                ("class", &"velocity"),
                ("points", &velocity),
                ("fill", &"none"),
                ("stroke", &"#d62728"),
                ("stroke-width", &1.0),
                ("stroke-dasharray", &"5 3"),
            ],
        );
        svg.leaf(
            "polyline",
            &[
                ("class", &"position"),
                ("points", &position),
                ("fill", &"none"),
                ("stroke", &"#1f77b4"),
                ("stroke-width", &1.6),
            ],
        );
        svg.close();
    }
    svg.finish()
}

/// A picture's title, in bold at the top.
fn heading(svg: &mut Svg, x: f64, text: &str) {
    svg.text(
        "text",
        &[
            ("x", &x),
            ("y", &28.0),
            ("font-size", &15usize),
            ("font-weight", &"bold"),
        ],
        text,
    );
}
