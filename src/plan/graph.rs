//! The constraint graph CG (Definition 5.4) and the feasible assembly tree
//! (Definition 5.5), as values and as Graphviz DOT.

use super::Plan;
use super::poset::{Bits, Wide, masks};
use petgraph::graph::{DiGraph, NodeIndex};
use std::fmt::Write;

/// The constraint graph: the table and the parts, an edge for each direct
/// precedence constraint (CM = 3).
pub fn constraint_graph(plan: &Plan) -> DiGraph<String, ()> {
    let mut g = DiGraph::new();
    let nodes: Vec<NodeIndex> = (0..=plan.parts.len())
        .map(|i| g.add_node(plan.name(i).to_string()))
        .collect();
    for (i, j) in plan.matrices.direct_constraints() {
        g.add_edge(nodes[i], nodes[j], ());
    }
    g
}

/// The constraint graph in DOT, laid out top-down from the table.
pub fn constraint_graph_dot(plan: &Plan) -> String {
    let g = constraint_graph(plan);
    let mut out =
        String::from("digraph CG {\n  rankdir=TB;\n  node [shape=box, fontname=\"Helvetica\"];\n");
    for n in g.node_indices() {
        writeln!(out, "  n{} [label=\"{}\"];", n.index(), g[n]).ok();
    }
    for e in g.edge_indices() {
        if let Some((a, b)) = g.edge_endpoints(e) {
            writeln!(out, "  n{} -> n{};", a.index(), b.index()).ok();
        }
    }
    out.push_str("}\n");
    out
}

/// A node of the feasible assembly tree: a part at a depth, its children.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TreeNode {
    /// Taught index of the part (`None` for the root, the table).
    pub part: Option<usize>,
    pub children: Vec<TreeNode>,
}

/// The feasible assembly tree, built depth first up to `budget` nodes.
/// Returns the tree and whether it was cut.
pub fn assembly_tree(plan: &Plan, budget: usize) -> (TreeNode, bool) {
    let mut left = budget;
    let mut cut = false;
    let mut root = TreeNode {
        part: None,
        children: Vec::new(),
    };
    let n = plan.poset.len();
    if n <= 128 {
        grow(
            &mut root,
            u128::empty(n),
            &masks::<u128>(&plan.poset),
            &mut left,
            &mut cut,
        );
    } else {
        grow(
            &mut root,
            Wide::empty(n),
            &masks::<Wide>(&plan.poset),
            &mut left,
            &mut cut,
        );
    }
    (root, cut)
}

fn grow<B: Bits>(node: &mut TreeNode, placed: B, masks: &[B], left: &mut usize, cut: &mut bool) {
    for (x, mask) in masks.iter().enumerate() {
        if placed.contains(x) || !mask.is_subset(&placed) {
            continue;
        }
        if *left == 0 {
            *cut = true;
            return;
        }
        *left -= 1;
        let mut child = TreeNode {
            part: Some(x),
            children: Vec::new(),
        };
        let mut next = placed.clone();
        next.insert(x);
        grow(&mut child, next, masks, left, cut);
        node.children.push(child);
    }
}

/// The tree drawn with box-drawing characters, one node a line.
pub fn assembly_tree_text(plan: &Plan, budget: usize) -> String {
    let (root, cut) = assembly_tree(plan, budget);
    let mut out = format!("{}\n", plan.table);
    fn walk(plan: &Plan, node: &TreeNode, prefix: &str, out: &mut String) {
        for (i, child) in node.children.iter().enumerate() {
            let last = i + 1 == node.children.len();
            let name = child
                .part
                .map_or(plan.table.as_str(), |p| plan.parts[p].as_str());
            writeln!(out, "{prefix}{}{name}", if last { "└── " } else { "├── " }).ok();
            let deeper = format!("{prefix}{}", if last { "    " } else { "│   " });
            walk(plan, child, &deeper, out);
        }
    }
    walk(plan, &root, "", &mut out);
    if cut {
        writeln!(out, "… cut after {budget} nodes").ok();
    }
    out
}

/// The tree in DOT, nodes numbered in the order of their expansion (depth first).
pub fn assembly_tree_dot(plan: &Plan, budget: usize) -> String {
    let (root, cut) = assembly_tree(plan, budget);
    let mut out = String::from(
        "digraph AT {\n  rankdir=TB;\n  node [shape=ellipse, fontname=\"Helvetica\"];\n",
    );
    writeln!(out, "  t0 [label=\"{}\"];", plan.table).ok();
    let mut next = 1;
    fn walk(plan: &Plan, node: &TreeNode, id: usize, next: &mut usize, out: &mut String) {
        for child in &node.children {
            let me = *next;
            *next += 1;
            let name = child.part.map_or("", |p| plan.parts[p].as_str());
            writeln!(out, "  t{me} [label=\"{name}\"];\n  t{id} -> t{me};").ok();
            walk(plan, child, me, next, out);
        }
    }
    walk(plan, &root, 0, &mut next, &mut out);
    if cut {
        writeln!(
            out,
            "  cut [shape=plaintext, label=\"cut after {budget} nodes\"];"
        )
        .ok();
    }
    out.push_str("}\n");
    out
}
