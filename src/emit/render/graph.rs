//! `cg.svg`: the constraint graph drawn in layers from the table.

use super::{arrow_marker, heading, labelled_box, text_width};
use crate::emit::svg::{self, Svg};
use crate::plan::Plan;

/// The layer of each row (0 = table, 1…n = parts): the length of the longest
/// path to it over `edges`; rows on a cycle (none in a plan) go below the rest.
fn layers(size: usize, edges: &[(usize, usize)]) -> Vec<usize> {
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

const BOX_H: f64 = 28.0;
const ROW: f64 = 84.0;
const GAP: f64 = 28.0;
const SLOT: f64 = 14.0;
const MARGIN: f64 = 30.0;
const TOP: f64 = 56.0;

/// Where each edge passes through a layer: (edge, layer) → the slot's centre.
type Slots = std::collections::BTreeMap<(usize, u32), [f64; 2]>;

/// The constraint graph CG drawn in layers from the table: a node's layer is
/// the length of the longest path to it, nodes within a layer in taught
/// order; an edge that spans several layers bends through a slot in each.
pub fn constraint_graph_svg(plan: &Plan) -> String {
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
    let mut slots: Slots = Default::default();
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
    edge_lines(&mut svg, plan, &edges, &layer, &centre, &slots);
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

/// The edges, each from the bottom of its source's box through its slots to
/// the top of its target's.
fn edge_lines(
    svg: &mut Svg,
    plan: &Plan,
    edges: &[(usize, usize)],
    layer: &[usize],
    centre: &[[f64; 2]],
    slots: &Slots,
) {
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
}
