//! `tree.svg`: the feasible assembly tree drawn top-down.

use super::{heading, labelled_box, text_width};
use crate::emit::svg::Svg;
use crate::plan::Plan;
use crate::plan::graph::{self, TreeNode};

const BOX_H: f64 = 22.0;
const ROW: f64 = 56.0;
const MARGIN: f64 = 30.0;
const TOP: f64 = 56.0;

/// A node of the tree where it is drawn.
struct Placed {
    label: String,
    x: f64,
    depth: usize,
    parent: Option<usize>,
    leaf: bool,
}

/// Place `node` and its subtree at `depth`: each leaf at the next slot of
/// `pitch`, each inner node above the middle of its children; its x.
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

/// The feasible assembly tree drawn top-down, a row per depth, the leaves
/// evenly spaced; cut after `budget` nodes, with a note when it is.
pub fn assembly_tree_svg(plan: &Plan, budget: usize) -> String {
    let (root, cut) = graph::assembly_tree(plan, budget);
    let label_width = std::iter::once(plan.table.as_str())
        .chain(plan.parts.iter().map(String::as_str))
        .map(|name| text_width(name, 11.0) + 14.0)
        .fold(36.0, f64::max);
    let pitch = label_width + 8.0;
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
