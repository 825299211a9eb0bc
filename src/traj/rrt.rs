//! A deterministic joint-space path planner, for when a robot's default path
//! between two configurations collides.
//!
//! RRT-Connect (Kuffner & LaValle, ICRA 2000): one tree grows from the start
//! and one from the goal; each round one EXTENDs a step toward a random sample
//! and the other CONNECTs greedily toward the new node, then they swap roles.
//! The path found is shortened by random shortcuts between points on its legs
//! (Geraerts & Overmars' partial shortcuts, which subsume shortcuts between
//! waypoints), then a last pass drops every waypoint whose neighbours see
//! each other.
//!
//! Distances are `max_j weight_j * |Δq_j|`; with weights `1 / vmax_j` a step is
//! the time the slowest joint needs. Nearest neighbours are found by a linear
//! scan, O(nodes) per query: the trees hold at most `checks / 2 + 2` nodes,
//! a few thousand under the default budget, where a scan is cheaper than an index.
//!
//! Byte-deterministic: the only randomness is a splitmix64 stream seeded by
//! the caller, and nothing depends on time or hash order.

/// What the planner asks of the robot and its cell.
pub trait Space {
    /// The number of joints.
    fn dims(&self) -> usize;
    /// Joint `j`'s range (lo, hi), in its unit (rad or m).
    fn range(&self, j: usize) -> (f64, f64);
    /// Joint `j`'s weight in the metric: the planner measures a step as
    /// max_j weight_j * |Δq_j| (the caller passes 1 / vmax_j, so a step is a time).
    fn weight(&self, j: usize) -> f64;
    /// Whether configuration `q` is free of collisions.
    fn free(&mut self, q: &[f64]) -> bool;
    /// Whether the straight joint-space motion from `a` to `b` (both free) is free;
    /// the caller certifies it (continuous check), the planner trusts it.
    fn free_motion(&mut self, a: &[f64], b: &[f64]) -> bool;
}

/// How much work the planner may do.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Budget {
    /// The most tree extensions (iterations of the main loop).
    pub iterations: usize,
    /// The longest edge of a tree, in the metric (seconds, with weights 1/vmax).
    pub step: f64,
    /// Rounds of random shortcutting.
    pub shortcuts: usize,
    /// The most calls of `free` + `free_motion` in all, a hard bound on the work.
    pub checks: usize,
}

impl Default for Budget {
    /// 5000 iterations, steps of 0.25, 100 shortcuts, 50 000 checks.
    fn default() -> Budget {
        Budget {
            iterations: 5000,
            step: 0.25,
            shortcuts: 100,
            checks: 50_000,
        }
    }
}

/// A path found: waypoints from start to goal (both included, exactly the
/// values passed in), each straight joint-space leg free.
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    /// The configurations, start first and goal last.
    pub waypoints: Vec<Vec<f64>>,
    /// The iterations of the main loop used (0 when the direct motion is free).
    pub iterations: usize,
    /// The calls of `free` + `free_motion` made, smoothing included.
    pub checks: usize,
}

/// Why no path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoPath {
    /// The start configuration collides.
    StartBlocked,
    /// The goal configuration collides.
    GoalBlocked,
    /// The iterations or the checks ran out (the figures are those used).
    Budget {
        /// The iterations of the main loop done.
        iterations: usize,
        /// The calls of `free` + `free_motion` made.
        checks: usize,
    },
    /// No joints, a start or goal of the wrong length, outside its range or
    /// not finite, a range not finite or reversed, a weight not finite and
    /// positive, a span `weight * (hi - lo)` not finite, or a step not finite
    /// and positive.
    BadInput,
}

/// Plan from `start` to `goal` with the seed `seed`.
///
/// Checks that the start, then the goal, is free; tries the direct motion
/// and returns `[start, goal]` if it is free; otherwise grows the trees,
/// then smooths. Never makes more than `budget.checks` calls of `free` +
/// `free_motion`. A start or goal outside its range is [`NoPath::BadInput`].
///
/// `free_motion` must not depend on direction: legs of the goal tree are
/// checked from child to parent and travelled the other way. Every leg
/// returned has itself passed `free_motion`.
pub fn plan(
    space: &mut impl Space,
    start: &[f64],
    goal: &[f64],
    budget: &Budget,
    seed: u64,
) -> Result<Path, NoPath> {
    let mut p = Planner::new(space, start, goal, budget, seed)?;
    let (raw, iterations) = p.search(start, goal, budget.iterations)?;
    let waypoints = match iterations {
        0 => raw,
        _ => p.smooth(raw, budget.shortcuts),
    };
    let checks = p.used;
    Ok(Path {
        waypoints,
        iterations,
        checks,
    })
}

/// The sum of the legs' lengths in the metric (the path's time, with weights
/// 1/vmax). Legs are measured over the joints both ends and the space share.
pub fn length(space: &impl Space, path: &[Vec<f64>]) -> f64 {
    let weights: Vec<f64> = (0..space.dims()).map(|j| space.weight(j)).collect();
    path.windows(2)
        .map(|l| distance(&weights, &l[0], &l[1]))
        .sum()
}

fn distance(weights: &[f64], a: &[f64], b: &[f64]) -> f64 {
    let joints = weights.iter().zip(a.iter().zip(b));
    joints
        .map(|(w, (x, y))| w * (x - y).abs())
        .fold(0.0, f64::max)
}

/// The checks budget ran out.
struct Exhausted;

/// splitmix64 (Steele, Lea & Flood 2014): small, fast, fixed by the seed.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let z = (self.0 ^ (self.0 >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        let z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), from the top 53 bits.
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A tree of configurations; node 0 is the root, its own parent.
struct Tree {
    nodes: Vec<Vec<f64>>,
    parent: Vec<usize>,
}

impl Tree {
    fn new(root: &[f64]) -> Tree {
        Tree {
            nodes: vec![root.to_vec()],
            parent: vec![0],
        }
    }

    fn add(&mut self, q: Vec<f64>, parent: usize) -> usize {
        self.nodes.push(q);
        self.parent.push(parent);
        self.nodes.len() - 1
    }

    /// The configurations from node `i` up to the root.
    fn branch(&self, mut i: usize) -> Vec<Vec<f64>> {
        let mut out = vec![self.nodes[i].clone()];
        while i != 0 {
            i = self.parent[i];
            out.push(self.nodes[i].clone());
        }
        out
    }
}

/// The path through the meeting nodes, start tree first. The meeting
/// configuration is in both trees: the goal tree's copy is dropped unless it
/// is the goal itself, so start and goal stay the caller's values.
fn join(trees: &[Tree; 2], i0: usize, i1: usize) -> Vec<Vec<f64>> {
    let mut path = trees[0].branch(i0);
    path.reverse();
    let mut tail = trees[1].branch(i1).into_iter();
    if i1 != 0 {
        tail.next();
    } else if path.len() > 1 {
        path.pop();
    }
    path.extend(tail);
    path
}

/// One planning run: the space behind a counter of checks, the validated
/// ranges and weights (read once), and the random stream.
struct Planner<'s, S> {
    space: &'s mut S,
    ranges: Vec<(f64, f64)>,
    weights: Vec<f64>,
    step: f64,
    rng: Rng,
    used: usize,
    limit: usize,
}

impl<'s, S: Space> Planner<'s, S> {
    fn new(
        space: &'s mut S,
        start: &[f64],
        goal: &[f64],
        budget: &Budget,
        seed: u64,
    ) -> Result<Self, NoPath> {
        let (n, step) = (space.dims(), budget.step);
        let step_ok = step.is_finite() && step > 0.0;
        if n == 0 || start.len() != n || goal.len() != n || !step_ok {
            return Err(NoPath::BadInput);
        }
        let (ranges, weights): (Vec<_>, Vec<_>) =
            (0..n).map(|j| (space.range(j), space.weight(j))).unzip();
        for (j, (&(lo, hi), &w)) in ranges.iter().zip(&weights).enumerate() {
            // A finite span keeps every distance finite, so no NaN can arise.
            let span_ok = lo.is_finite() && hi.is_finite() && (w * (hi - lo)).is_finite();
            let inside = |v: f64| lo <= v && v <= hi; // false for NaN, and if lo > hi
            if !(span_ok && w.is_finite() && w > 0.0 && inside(start[j]) && inside(goal[j])) {
                return Err(NoPath::BadInput);
            }
        }
        let (rng, used, limit) = (Rng(seed), 0, budget.checks);
        Ok(Planner {
            space,
            ranges,
            weights,
            step,
            rng,
            used,
            limit,
        })
    }

    fn distance(&self, a: &[f64], b: &[f64]) -> f64 {
        distance(&self.weights, a, b)
    }

    fn length(&self, path: &[Vec<f64>]) -> f64 {
        path.windows(2).map(|l| self.distance(&l[0], &l[1])).sum()
    }

    /// A configuration uniform in the ranges (clamped: rounding may overshoot).
    fn sample(&mut self) -> Vec<f64> {
        let rng = &mut self.rng;
        let ranges = self.ranges.iter();
        ranges
            .map(|&(lo, hi)| (lo + rng.unit() * (hi - lo)).clamp(lo, hi))
            .collect()
    }

    /// The point a step from `a` toward `b`, or `b` itself if nearer; `d` is
    /// their distance. Clamped, since rounding may overshoot a range's end.
    fn steer(&self, a: &[f64], b: &[f64], d: f64) -> Vec<f64> {
        if d <= self.step {
            return b.to_vec();
        }
        self.lerp(a, b, self.step / d)
    }

    /// The nearest node of `tree` to `q`, the first of equals: a linear scan.
    fn nearest(&self, tree: &Tree, q: &[f64]) -> usize {
        let mut best = (0, f64::INFINITY);
        for (i, node) in tree.nodes.iter().enumerate() {
            let d = self.distance(node, q);
            if d < best.1 {
                best = (i, d);
            }
        }
        best.0
    }

    /// One call of the space, counted; refused once the checks are spent.
    fn check(&mut self, call: impl FnOnce(&mut S) -> bool) -> Result<bool, Exhausted> {
        if self.used >= self.limit {
            return Err(Exhausted);
        }
        self.used += 1;
        Ok(call(self.space))
    }

    fn motion(&mut self, a: &[f64], b: &[f64]) -> Result<bool, Exhausted> {
        self.check(|s| s.free_motion(a, b))
    }

    /// Whether `q` is free and reachable in a straight line from `from`. A
    /// step that rounding leaves in place is refused unchecked, so that the
    /// CONNECT loop always moves.
    fn edge(&mut self, from: &[f64], q: &[f64]) -> Result<bool, Exhausted> {
        if from == q {
            return Ok(false);
        }
        Ok(self.check(|s| s.free(q))? && self.motion(from, q)?)
    }

    /// The raw path (direct, or through the trees) and the iterations used.
    fn search(
        &mut self,
        start: &[f64],
        goal: &[f64],
        most: usize,
    ) -> Result<(Vec<Vec<f64>>, usize), NoPath> {
        let ran_out = |p: &Self, iterations| NoPath::Budget {
            iterations,
            checks: p.used,
        };
        let ends = [(start, NoPath::StartBlocked), (goal, NoPath::GoalBlocked)];
        for (q, blocked) in ends {
            match self.check(|s| s.free(q)) {
                Ok(true) => {}
                Ok(false) => return Err(blocked),
                Err(Exhausted) => return Err(ran_out(self, 0)),
            }
        }
        match self.motion(start, goal) {
            Ok(true) => return Ok((vec![start.to_vec(), goal.to_vec()], 0)),
            Ok(false) => {}
            Err(Exhausted) => return Err(ran_out(self, 0)),
        }
        let mut trees = [Tree::new(start), Tree::new(goal)];
        let mut iterations = 0;
        match self.grow(&mut trees, most, &mut iterations) {
            Ok(Some((i0, i1))) => Ok((join(&trees, i0, i1), iterations)),
            Ok(None) | Err(Exhausted) => Err(ran_out(self, iterations)),
        }
    }

    /// The RRT-Connect loop; on success, the meeting nodes in trees 0 and 1.
    fn grow(
        &mut self,
        trees: &mut [Tree; 2],
        most: usize,
        iterations: &mut usize,
    ) -> Result<Option<(usize, usize)>, Exhausted> {
        let [t0, t1] = trees;
        while *iterations < most {
            *iterations += 1;
            // The trees swap roles each round: the start tree extends on odd ones.
            let from_start = !iterations.is_multiple_of(2);
            let (a, b) = if from_start {
                (&mut *t0, &mut *t1)
            } else {
                (&mut *t1, &mut *t0)
            };
            // Goal bias: every 10th extension of each tree aims at the other's root.
            let target = match iterations.div_ceil(2).is_multiple_of(10) {
                true => b.nodes[0].clone(),
                false => self.sample(),
            };
            let Some(new) = self.extend(a, &target)? else {
                continue;
            };
            let Some(meet) = self.connect(b, &a.nodes[new])? else {
                continue;
            };
            return Ok(Some(if from_start { (new, meet) } else { (meet, new) }));
        }
        Ok(None)
    }

    /// One step of `tree` toward `target`: the new node, or None if blocked.
    fn extend(&mut self, tree: &mut Tree, target: &[f64]) -> Result<Option<usize>, Exhausted> {
        let near = self.nearest(tree, target);
        let d = self.distance(&tree.nodes[near], target);
        if d <= 0.0 {
            return Ok(None); // already there: nothing new to connect to
        }
        let q = self.steer(&tree.nodes[near], target, d);
        Ok(self.edge(&tree.nodes[near], &q)?.then(|| tree.add(q, near)))
    }

    /// Steps of `tree` toward `target` until it is reached (the node equal to
    /// it) or blocked (None). Bounded by the checks, two per step.
    fn connect(&mut self, tree: &mut Tree, target: &[f64]) -> Result<Option<usize>, Exhausted> {
        let mut at = self.nearest(tree, target);
        loop {
            let d = self.distance(&tree.nodes[at], target);
            if d <= 0.0 {
                return Ok(Some(at));
            }
            let q = self.steer(&tree.nodes[at], target, d);
            if !self.edge(&tree.nodes[at], &q)? {
                return Ok(None);
            }
            at = tree.add(q, at);
        }
    }

    /// Random shortcuts, then a pass dropping each waypoint whose neighbours
    /// see each other; when the checks run out, what is found so far is kept.
    /// The result is never longer than `raw` as [`length`] measures it: each
    /// change shortens it, and a last comparison catches any rounding.
    fn smooth(&mut self, raw: Vec<Vec<f64>>, rounds: usize) -> Vec<Vec<f64>> {
        let mut path = raw.clone();
        for _ in 0..rounds {
            if let Err(Exhausted) = self.shortcut(&mut path) {
                break;
            }
        }
        let path = self.prune(path);
        match self.length(&path) <= self.length(&raw) {
            true => path,
            false => raw,
        }
    }

    /// One shortcut between two random points of the path (the partial
    /// shortcut of Geraerts & Overmars): points on legs, not only waypoints,
    /// so the path keeps tightening once few waypoints are left. Taken only if
    /// strictly shorter, so the path never grows longer; the two part-legs
    /// are checked too, so that every leg returned has passed `free_motion`.
    fn shortcut(&mut self, path: &mut Vec<Vec<f64>>) -> Result<(), Exhausted> {
        let total = self.length(path);
        let (u, v) = (self.rng.unit() * total, self.rng.unit() * total);
        let (Some((i, pu)), Some((k, pv))) = (self.at(path, u.min(v)), self.at(path, u.max(v)))
        else {
            return Ok(());
        };
        if k <= i {
            return Ok(()); // one leg: already straight
        }
        let (a, b) = (&path[i], &path[k + 1]); // i < k < path.len() - 1
        let via = self.distance(&pu, &path[i + 1])
            + self.length(&path[i + 1..=k])
            + self.distance(&path[k], &pv);
        if self.distance(&pu, &pv) < via
            && self.motion(&pu, &pv)?
            && self.motion(a, &pu)?
            && self.motion(&pv, b)?
        {
            path.splice(i + 1..=k, [pu, pv]);
        }
        Ok(())
    }

    /// The point at arc length `s` along `path`, with the index of its leg.
    fn at(&self, path: &[Vec<f64>], s: f64) -> Option<(usize, Vec<f64>)> {
        let mut start = 0.0;
        for (i, leg) in path.windows(2).enumerate() {
            let d = self.distance(&leg[0], &leg[1]);
            if s < start + d {
                return Some((i, self.lerp(&leg[0], &leg[1], (s - start) / d)));
            }
            start += d;
        }
        None
    }

    fn lerp(&self, a: &[f64], b: &[f64], t: f64) -> Vec<f64> {
        let ends = a.iter().zip(b).zip(&self.ranges);
        ends.map(|((x, y), &(lo, hi))| (x + (y - x) * t).clamp(lo, hi))
            .collect()
    }

    /// Drops each interior waypoint the last kept one can skip: a linear pass.
    fn prune(&mut self, path: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
        let mut kept: Vec<Vec<f64>> = Vec::with_capacity(path.len());
        let mut rest = path.into_iter().peekable();
        while let Some(q) = rest.next() {
            if let (Some(last), Some(next)) = (kept.last(), rest.peek()) {
                let (into, out) = (self.distance(last, &q), self.distance(&q, next));
                // Once the checks run out, every remaining waypoint is kept.
                if into <= 0.0 || matches!(self.bridge(last, next, into + out), Ok(true)) {
                    continue;
                }
            }
            kept.push(q);
        }
        kept
    }

    /// Whether `a` and `b` may be joined directly in place of legs `via` long:
    /// no longer (the metric is a norm, so this fails only by rounding) and free.
    fn bridge(&mut self, a: &[f64], b: &[f64], via: f64) -> Result<bool, Exhausted> {
        if self.distance(a, b) > via {
            return Ok(false);
        }
        self.motion(a, b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Equal ranges and unit weights, with closed boxes as obstacles; motions
    /// are checked by sampling every 1e-3 in the metric (the test's stand-in
    /// for the caller's certified check). Counts every call.
    struct Boxes {
        dims: usize,
        range: (f64, f64),
        boxes: Vec<(Vec<f64>, Vec<f64>)>,
        calls: usize,
    }

    impl Boxes {
        fn new(dims: usize, range: (f64, f64), boxes: &[(&[f64], &[f64])]) -> Boxes {
            let boxes = boxes
                .iter()
                .map(|(lo, hi)| (lo.to_vec(), hi.to_vec()))
                .collect();
            Boxes {
                dims,
                range,
                boxes,
                calls: 0,
            }
        }

        fn hits(&self, q: &[f64]) -> bool {
            let inside = |(lo, hi): &(Vec<f64>, Vec<f64>)| {
                q.iter()
                    .zip(lo.iter().zip(hi))
                    .all(|(x, (l, h))| l <= x && x <= h)
            };
            self.boxes.iter().any(inside)
        }

        fn leg_clear(&self, a: &[f64], b: &[f64]) -> bool {
            let n = (distance(&vec![1.0; self.dims], a, b) / 1e-3)
                .ceil()
                .max(1.0) as usize;
            (0..=n).all(|k| {
                let t = k as f64 / n as f64;
                let q: Vec<f64> = a.iter().zip(b).map(|(x, y)| x + (y - x) * t).collect();
                !self.hits(&q)
            })
        }

        fn path_clear(&self, path: &[Vec<f64>]) -> bool {
            path.windows(2).all(|leg| self.leg_clear(&leg[0], &leg[1]))
        }
    }

    impl Space for Boxes {
        fn dims(&self) -> usize {
            self.dims
        }
        fn range(&self, _: usize) -> (f64, f64) {
            self.range
        }
        fn weight(&self, _: usize) -> f64 {
            1.0
        }
        fn free(&mut self, q: &[f64]) -> bool {
            self.calls += 1;
            !self.hits(q)
        }
        fn free_motion(&mut self, a: &[f64], b: &[f64]) -> bool {
            self.calls += 1;
            self.leg_clear(a, b)
        }
    }

    const UNIT: (f64, f64) = (0.0, 1.0);
    const WALL: (&[f64], &[f64]) = (&[0.45, 0.0], &[0.55, 0.8]);
    const A: [f64; 2] = [0.1, 0.1];
    const B: [f64; 2] = [0.9, 0.1];

    #[test]
    fn crosses_a_wall_through_the_gap_above() {
        let mut space = Boxes::new(2, UNIT, &[WALL]);
        let path = plan(&mut space, &A, &B, &Budget::default(), 7).unwrap();
        assert!(space.path_clear(&path.waypoints));
        assert_eq!(path.waypoints.first(), Some(&A.to_vec()));
        assert_eq!(path.waypoints.last(), Some(&B.to_vec()));
        let top = path.waypoints.iter().map(|q| q[1]).fold(0.0, f64::max);
        assert!(top > 0.8, "highest waypoint y = {top}");
        // Seed 7: 51 iterations, 225 checks, 4 waypoints, length 1.540 (the
        // optimum is 1.5: 0.7 up, 0.1 across, 0.7 down), highest y 0.836.
        assert_eq!(
            (path.iterations, path.checks, path.waypoints.len()),
            (51, 225, 4)
        );
        assert_eq!(path.checks, space.calls);
    }

    #[test]
    fn same_seed_same_path_bit_for_bit() {
        let run = |seed| {
            plan(
                &mut Boxes::new(2, UNIT, &[WALL]),
                &A,
                &B,
                &Budget::default(),
                seed,
            )
            .unwrap()
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3).waypoints, run(4).waypoints);
    }

    #[test]
    fn free_direct_motion_is_two_waypoints_and_no_iterations() {
        let mut space = Boxes::new(2, UNIT, &[]);
        let path = plan(&mut space, &A, &B, &Budget::default(), 1).unwrap();
        assert_eq!(
            path,
            Path {
                waypoints: vec![A.to_vec(), B.to_vec()],
                iterations: 0,
                checks: 3
            }
        );
    }

    #[test]
    fn enclosed_goal_exhausts_the_budget() {
        // A closed ring of walls 0.05 thick around the goal (0.5, 0.5).
        let ring: [(&[f64], &[f64]); 4] = [
            (&[0.3, 0.3], &[0.7, 0.35]),
            (&[0.3, 0.65], &[0.7, 0.7]),
            (&[0.3, 0.3], &[0.35, 0.7]),
            (&[0.65, 0.3], &[0.7, 0.7]),
        ];
        let mut space = Boxes::new(2, UNIT, &ring);
        let budget = Budget {
            checks: 10_000,
            ..Budget::default()
        };
        let err = plan(&mut space, &A, &[0.5, 0.5], &budget, 1).unwrap_err();
        assert_eq!(
            err,
            NoPath::Budget {
                iterations: 3598,
                checks: 10_000
            }
        );
        // The count is the test space's own: the bound holds at the source.
        assert_eq!(space.calls, 10_000);
    }

    #[test]
    fn blocked_ends_and_bad_input() {
        let budget = Budget::default();
        let mut space = Boxes::new(2, UNIT, &[WALL]);
        assert_eq!(
            plan(&mut space, &[0.5, 0.5], &B, &budget, 1),
            Err(NoPath::StartBlocked)
        );
        assert_eq!(
            plan(&mut space, &A, &[0.5, 0.5], &budget, 1),
            Err(NoPath::GoalBlocked)
        );
        // A NaN, a short start, a start out of range, a zero step.
        let bad: [(&[f64], f64); 4] = [
            (&[f64::NAN, 0.1], 0.25),
            (&[0.1], 0.25),
            (&[1.5, 0.1], 0.25),
            (&A, 0.0),
        ];
        for (start, step) in bad {
            let budget = Budget { step, ..budget };
            assert_eq!(
                plan(&mut space, start, &B, &budget, 1),
                Err(NoPath::BadInput)
            );
        }
        let mut reversed = Boxes::new(2, (1.0, 0.0), &[]);
        assert_eq!(
            plan(&mut reversed, &A, &B, &budget, 1),
            Err(NoPath::BadInput)
        );
        let mut empty = Boxes::new(0, UNIT, &[]);
        assert_eq!(
            plan(&mut empty, &[], &[], &budget, 1),
            Err(NoPath::BadInput)
        );
        assert_eq!(space.calls, 3, "bad input costs no checks");
    }

    #[test]
    fn shortcuts_never_lengthen_and_near_the_optimum() {
        let square: (&[f64], &[f64]) = (&[0.3, 0.3], &[0.7, 0.7]);
        let (start, goal) = ([0.2, 0.5], [0.8, 0.5]);
        let budget = Budget::default();
        // The optimum in the max metric goes over a side: 0.2 up to a corner,
        // 0.4 along, 0.2 down, 0.8 in all.
        let (mut worst, mut sum) = (0.0_f64, 0.0);
        for seed in 0..20 {
            let mut space = Boxes::new(2, UNIT, &[square]);
            let mut p = Planner::new(&mut space, &start, &goal, &budget, seed).unwrap();
            let (raw, _) = p.search(&start, &goal, budget.iterations).unwrap();
            let smoothed = p.smooth(raw.clone(), budget.shortcuts);
            let (raw_len, len) = (p.length(&raw), p.length(&smoothed));
            assert!(len <= raw_len, "seed {seed}: {len} > {raw_len}");
            assert!(space.path_clear(&smoothed), "seed {seed}");
            worst = worst.max(len / 0.8);
            sum += len / 0.8;
        }
        // Measured: raw paths 1.146 long on average (1.43 times the optimum);
        // smoothed, the worst is 1.063 times the optimum and the mean 1.033.
        assert!(
            worst <= 1.5 && sum / 20.0 <= 1.1,
            "worst {worst}, mean {}",
            sum / 20.0
        );
    }

    #[test]
    fn checks_running_out_while_smoothing_keep_the_path() {
        let budget = Budget::default();
        let mut space = Boxes::new(2, UNIT, &[WALL]);
        let mut p = Planner::new(&mut space, &A, &B, &budget, 7).unwrap();
        let (raw, _) = p.search(&A, &B, budget.iterations).unwrap();
        // Seed 7 finds its raw path in 151 checks; allow 2 more.
        let (found, cut) = (
            p.used,
            Budget {
                checks: p.used + 2,
                ..budget
            },
        );
        assert_eq!((found, raw.len()), (151, 10));
        let path = plan(&mut Boxes::new(2, UNIT, &[WALL]), &A, &B, &cut, 7).unwrap();
        assert_eq!(path.checks, 153);
        assert!(length(&space, &path.waypoints) <= length(&space, &raw));
        assert!(space.path_clear(&path.waypoints));
    }

    #[test]
    fn six_joints_detour_around_a_wall_in_two() {
        use std::f64::consts::PI;
        let wall: (&[f64], &[f64]) = (
            &[-0.2, -4.0, -4.0, -4.0, -4.0, -4.0],
            &[0.2, 1.0, 4.0, 4.0, 4.0, 4.0],
        );
        let mut space = Boxes::new(6, (-PI, PI), &[wall]);
        let start = [-1.0, 0.0, 0.5, -0.5, 1.0, 0.0];
        let goal = [1.0, 0.0, -0.5, 0.5, -1.0, 0.3];
        let path = plan(&mut space, &start, &goal, &Budget::default(), 11).unwrap();
        assert!(space.path_clear(&path.waypoints));
        // Seed 11: 367 iterations, 996 checks, 4 waypoints, length 2.721.
        assert_eq!(
            (path.iterations, path.checks, path.waypoints.len()),
            (367, 996, 4)
        );
    }

    fn free_point(rng: &mut Rng, space: &Boxes) -> Option<[f64; 2]> {
        (0..100)
            .map(|_| [rng.unit(), rng.unit()])
            .find(|q| !space.hits(q))
    }

    #[test]
    fn every_returned_leg_is_free_over_fifty_seeds() {
        let mut rng = Rng(1000);
        let budget = Budget {
            iterations: 2000,
            checks: 20_000,
            ..Budget::default()
        };
        let (mut found, mut planned) = (0, 0);
        for seed in 0..50 {
            let mut space = Boxes::new(2, UNIT, &[]);
            for _ in 0..3 {
                let (x, y, size) = (rng.unit(), rng.unit(), 0.2 + 0.3 * rng.unit());
                space.boxes.push((
                    vec![x - size / 2.0, y - size / 2.0],
                    vec![x + size / 2.0, y + size / 2.0],
                ));
            }
            let ends = (free_point(&mut rng, &space), free_point(&mut rng, &space));
            let (Some(start), Some(goal)) = ends else {
                continue;
            };
            if let Ok(path) = plan(&mut space, &start, &goal, &budget, seed) {
                assert!(space.path_clear(&path.waypoints), "seed {seed}");
                let ends = path.waypoints.first().zip(path.waypoints.last());
                assert_eq!(ends, Some((&start.to_vec(), &goal.to_vec())));
                found += 1;
                planned += usize::from(path.iterations > 0);
            }
        }
        // Every case has free ends; 25 of the 50 need the trees, and all succeed.
        assert_eq!((found, planned), (50, 25));
    }
}
