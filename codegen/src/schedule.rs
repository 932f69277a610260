//! Where each operation of a traced graph is computed: the branches a traced comparison became
//! are written as `if`/`else` blocks, so that a call computes only the side it takes.
//!
//! A *region* (the function's body, or one side of a branch) computes what its roots need
//! outside every branch: its *eager* nodes, which include the conditions. The selections among
//! them that share a condition (and that do not depend on one another) become one `if`/`else`
//! whose sides are regions of their own, binding all those selections at once. A node that two
//! sides need outside their own branches (the two sides of one branch, or sides of two) is
//! computed once, before them (it is *hoisted*: on every path through one branch it is computed
//! anyway); a branch both sides contain is hoisted whole, and its own sides scheduled where it
//! lands; a node only one side needs is computed there. Every node computed is pure IEEE
//! arithmetic, so where it is placed changes no bit of any result.
//!
//! The cost of a call depends on the path it takes: [`Paths`] has the worst and the cheapest
//! path and how many paths perform each number of operations, and the function's operation
//! count is its worst path's.

use crate::expr::{Expr, Graph, Node};
use crate::ops::OpCount;
use std::collections::BTreeMap;

/// A sequence of statements, in an order where each uses only what is bound before it.
#[derive(Debug, Default)]
pub(crate) struct Block {
    pub(crate) stmts: Vec<Stmt>,
    /// The operations of the block outside its branches.
    pub(crate) ops: OpCount,
}

impl Block {
    /// The path a call takes, deciding each condition by `holds`, and its operations.
    pub(crate) fn path(&self, holds: &dyn Fn(Expr) -> bool) -> Path {
        let mut path = Path {
            taken: Vec::new(),
            ops: self.ops,
        };
        for st in &self.stmts {
            if let Stmt::If {
                cond, then, other, ..
            } = st
            {
                let side = holds(*cond);
                let inner = if side { &then.0 } else { &other.0 }.path(holds);
                path.taken.push((cond.0, side));
                path.taken.extend(inner.taken);
                path.ops = path.ops + inner.ops;
            }
        }
        path
    }
}

/// One statement of a block.
#[derive(Debug)]
pub(crate) enum Stmt {
    /// `let t = …;` of a node used more than once (or a condition, named).
    Let(Expr),
    /// `if cond { … } else { … }`, binding `selects` to `then.1` or `other.1`.
    If {
        cond: Expr,
        selects: Vec<Expr>,
        then: Box<(Block, Vec<Expr>)>,
        other: Box<(Block, Vec<Expr>)>,
    },
}

/// One path through the branches: the outcome of each condition it meets, and its operations.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Path {
    /// The conditions met, in order (their node numbers, the `12` of `c12` in the code), with
    /// the side taken (`true`: the condition holds).
    pub taken: Vec<(u32, bool)>,
    /// The operations a call on this path performs.
    pub ops: OpCount,
}

/// The paths through a function's branches: the worst and the cheapest, and how many paths
/// perform each total number of operations.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Paths {
    /// The path with the most operations.
    pub worst: Path,
    /// The path with the fewest.
    pub best: Path,
    /// For each total number of operations, the number of paths with that total (saturating).
    pub totals: BTreeMap<usize, u128>,
}

impl Paths {
    fn single(ops: OpCount) -> Self {
        let path = Path {
            taken: Vec::new(),
            ops,
        };
        Self {
            worst: path.clone(),
            best: path,
            totals: BTreeMap::from([(ops.total(), 1)]),
        }
    }

    /// The number of paths (saturating).
    pub fn count(&self) -> u128 {
        self.totals
            .values()
            .fold(0u128, |a, b| a.saturating_add(*b))
    }

    /// Each path of `self` followed by each of `next`.
    fn then(&self, next: &Paths) -> Paths {
        let join = |a: &Path, b: &Path| {
            let mut taken = a.taken.clone();
            taken.extend(b.taken.iter().copied());
            Path {
                taken,
                ops: a.ops + b.ops,
            }
        };
        let mut totals = BTreeMap::new();
        for (ta, na) in &self.totals {
            for (tb, nb) in &next.totals {
                let n: &mut u128 = totals.entry(ta + tb).or_default();
                *n = n.saturating_add(na.saturating_mul(*nb));
            }
        }
        Paths {
            worst: join(&self.worst, &next.worst),
            best: join(&self.best, &next.best),
            totals,
        }
    }

    /// A branch on `cond` between the paths of two sides.
    fn branch(cond: u32, yes: &Paths, no: &Paths) -> Paths {
        let tag = |p: &Path, side: bool| {
            let mut taken = vec![(cond, side)];
            taken.extend(p.taken.iter().copied());
            Path { taken, ops: p.ops }
        };
        let pick = |a: &Path, b: &Path, more: bool| {
            if (a.ops.total() >= b.ops.total()) == more {
                tag(a, true)
            } else {
                tag(b, false)
            }
        };
        let mut totals = yes.totals.clone();
        for (t, n) in &no.totals {
            let m: &mut u128 = totals.entry(*t).or_default();
            *m = m.saturating_add(*n);
        }
        Paths {
            worst: pick(&yes.worst, &no.worst, true),
            best: pick(&yes.best, &no.best, false),
            totals,
        }
    }

    /// What the docs of a generated function say of its operations: the count, and where it
    /// has branches, that it is the worst path's, with the cheapest and the number of paths.
    pub fn describe(&self) -> String {
        if self.worst.taken.is_empty() {
            return format!("{}", self.worst.ops);
        }
        let n = self.count();
        let paths = if n == u128::MAX {
            "more than 10^38 paths".to_string()
        } else {
            format!("{n} paths")
        };
        format!(
            "{} on the worst path; {} on the cheapest; {paths}",
            self.worst.ops,
            self.best.ops.total(),
        )
    }
}

/// The schedule of a graph's roots: its block, and the paths through it.
pub(crate) struct Schedule {
    pub(crate) block: Block,
    pub(crate) paths: Paths,
}

impl Schedule {
    /// The worst path's operations.
    pub(crate) fn worst(&self) -> OpCount {
        self.paths.worst.ops
    }
}

struct Ctx<'a> {
    g: &'a Graph,
    uses: Vec<u32>,
    /// Of each selection, how many selections on its own condition it depends on, through a
    /// chain (0 for most): selections on one condition at one level are one branch.
    level: Vec<u32>,
}

fn cost(n: &Node, c: &mut OpCount) {
    match n {
        Node::Add(..) | Node::Sub(..) => c.add += 1,
        Node::Mul(..) => c.mul += 1,
        Node::Div(..) => c.div += 1,
        Node::Neg(..) => c.neg += 1,
        Node::Sqrt(_) => c.sqrt += 1,
        Node::Sin(_) | Node::Cos(_) | Node::Atan2(..) => c.trig += 1,
        Node::Abs(_) => c.abs += 1,
        Node::Less(..) | Node::LessEq(..) | Node::Equal(..) | Node::IsFinite(_) => c.cmp += 1,
        Node::Select(..) | Node::Const(_) | Node::Input(_) => {}
    }
}

/// Whether a node used `uses` times is named in the code (a `let`, or bound by an `if`) rather
/// than written inline in its user: a branch's result, a condition, a node used more than once.
pub(crate) fn named(node: &Node, uses: u32) -> bool {
    match node {
        Node::Const(_) | Node::Input(_) => false,
        Node::Select(..) => true,
        n => n.is_condition() || uses > 1,
    }
}

/// Counts the operations needed for `roots`: of the worst path, where there are branches (each
/// computes only the side it takes).
pub fn count(g: &Graph, roots: &[Expr]) -> OpCount {
    schedule(g, roots).worst()
}

/// The schedule of `roots` in `g`.
pub(crate) fn schedule(g: &Graph, roots: &[Expr]) -> Schedule {
    let nodes = g.nodes();
    // the selections of each condition, then their levels by a pass over the nodes between
    // the first and the last of them
    let mut by_condition: BTreeMap<u32, Vec<usize>> = BTreeMap::new();
    for (i, n) in nodes.iter().enumerate() {
        if let Node::Select(c, ..) = n {
            by_condition.entry(c.0).or_default().push(i);
        }
    }
    let mut level = vec![0u32; nodes.len()];
    for (c, selects) in &by_condition {
        let (lo, hi) = (selects[0], selects[selects.len() - 1]);
        if lo == hi {
            continue;
        }
        let mut l = vec![0u32; hi - lo + 1];
        for i in lo..=hi {
            let below = nodes[i]
                .operands()
                .filter(|o| o.0 as usize >= lo)
                .map(|o| l[o.0 as usize - lo])
                .max()
                .unwrap_or(0);
            l[i - lo] = match nodes[i] {
                Node::Select(d, ..) if d.0 == *c => {
                    level[i] = below;
                    below + 1
                }
                _ => below,
            };
        }
    }
    let ctx = Ctx {
        g,
        uses: g.uses(roots),
        level,
    };
    let mut avail = vec![false; nodes.len()];
    let (block, paths) = ctx.region(roots, &mut avail);
    Schedule { block, paths }
}

impl Ctx<'_> {
    fn node(&self, e: Expr) -> Node {
        self.g.nodes()[e.0 as usize]
    }

    fn leaf(&self, e: Expr) -> bool {
        matches!(self.node(e), Node::Const(_) | Node::Input(_))
    }

    fn bound(&self, e: Expr) -> bool {
        named(&self.node(e), self.uses[e.0 as usize])
    }

    /// The nodes `roots` need that are not in `stop`, marked in `mark`: through the sides of
    /// selections too when `deep`, otherwise only their conditions.
    fn closure(&self, roots: &[Expr], stop: &[bool], deep: bool, mark: &mut [bool]) {
        let mut stack: Vec<Expr> = roots.to_vec();
        while let Some(e) = stack.pop() {
            let i = e.0 as usize;
            if mark[i] || stop[i] || self.leaf(e) {
                continue;
            }
            mark[i] = true;
            match self.node(e) {
                Node::Select(c, a, b) => {
                    stack.push(c);
                    if deep {
                        stack.extend([a, b]);
                    }
                }
                n => stack.extend(n.operands()),
            }
        }
    }

    /// A region computing `roots` given the nodes marked in `avail` (bound by enclosing
    /// regions): its block and its paths.
    fn region(&self, roots: &[Expr], avail: &mut [bool]) -> (Block, Paths) {
        let n = avail.len();
        let mut hoisted: Vec<Expr> = Vec::new();
        let (eager, groups) = loop {
            let mut eager = vec![false; n];
            let start: Vec<Expr> = roots.iter().chain(&hoisted).copied().collect();
            self.closure(&start, avail, false, &mut eager);
            // the selections, grouped by condition and level
            let mut groups: BTreeMap<(u32, u32), Vec<Expr>> = BTreeMap::new();
            for (i, &m) in eager.iter().enumerate() {
                if let (true, Node::Select(c, ..)) = (m, self.g.nodes()[i]) {
                    groups
                        .entry((c.0, self.level[i]))
                        .or_default()
                        .push(Expr(i as u32));
                }
            }
            // a node two groups need is hoisted
            let stop: Vec<bool> = (0..n).map(|i| avail[i] || eager[i]).collect();
            let mut seen = vec![u32::MAX; n];
            let mut twice: Vec<Expr> = Vec::new();
            let mut hoist = vec![false; n];
            // each side of each group (`2k` and `2k + 1`): a node two of them need is hoisted
            // (both sides of one branch included: every path through it computes the node, so
            // computing it before the branch costs no path anything)
            for (k, selects) in groups.values().enumerate() {
                for side in 0..2 {
                    let mut mark = vec![false; n];
                    let roots: Vec<Expr> = selects
                        .iter()
                        .map(|s| match self.node(*s) {
                            Node::Select(_, a, b) => [a, b][side],
                            _ => unreachable!("grouped nodes are selections"),
                        })
                        .collect();
                    self.closure(&roots, &stop, true, &mut mark);
                    let id = (2 * k + side) as u32;
                    for (i, m) in mark.iter().enumerate() {
                        if *m {
                            if seen[i] == u32::MAX {
                                seen[i] = id;
                            } else if seen[i] != id && !hoist[i] {
                                // (by index: `Expr`'s `==` is a traced comparison)
                                hoist[i] = true;
                                twice.push(Expr(i as u32));
                            }
                        }
                    }
                }
            }
            // a shared branch is hoisted whole, and what its sides compute is scheduled in
            // them where it lands (the next round hoists what is still shared then)
            let mut inner = vec![false; n];
            for x in &twice {
                if let Node::Select(_, a, b) = self.node(*x) {
                    self.closure(&[a, b], &stop, true, &mut inner);
                }
            }
            twice.retain(|x| !inner[x.0 as usize]);
            if twice.is_empty() {
                break (eager, groups);
            }
            hoisted.extend(twice);
        };
        // the region's own operations, and its statements in dependency order
        let mut base = OpCount::default();
        for (i, m) in eager.iter().enumerate() {
            if *m {
                cost(&self.g.nodes()[i], &mut base);
            }
        }
        let groups: Vec<(Expr, Vec<Expr>)> = groups
            .into_iter()
            .map(|((c, _), selects)| (Expr(c), selects))
            .collect();
        let mut inner = avail.to_vec();
        for (i, m) in eager.iter().enumerate() {
            inner[i] |= *m;
        }
        // each group's sides, scheduled as regions
        let mut sides = Vec::new();
        for (_, selects) in &groups {
            let pick = |first: bool| -> Vec<Expr> {
                selects
                    .iter()
                    .map(|s| match self.node(*s) {
                        Node::Select(_, a, b) => {
                            if first {
                                a
                            } else {
                                b
                            }
                        }
                        _ => unreachable!("grouped nodes are selections"),
                    })
                    .collect()
            };
            let (a, b) = (pick(true), pick(false));
            let mut ia = inner.clone();
            let then = self.region(&a, &mut ia);
            let mut ib = inner.clone();
            let other = self.region(&b, &mut ib);
            sides.push(((then.0, a, then.1), (other.0, b, other.1)));
        }
        let order = self.order(&eager, avail, &groups);
        // paths: the base, then each branch's sides in order
        let mut paths = Paths::single(base);
        let mut sides: Vec<Option<_>> = sides.into_iter().map(Some).collect();
        let mut block = Block {
            stmts: Vec::new(),
            ops: base,
        };
        for item in order {
            match item {
                Item::Let(e) => block.stmts.push(Stmt::Let(e)),
                Item::Group(k) => {
                    let ((tb, ta, tp), (ob, oa, op)) =
                        sides[k].take().expect("each group is emitted once");
                    let cond = groups[k].0;
                    paths = paths.then(&Paths::branch(cond.0, &tp, &op));
                    block.stmts.push(Stmt::If {
                        cond,
                        selects: groups[k].1.clone(),
                        then: Box::new((tb, ta)),
                        other: Box::new((ob, oa)),
                    });
                }
            }
        }
        for (i, m) in eager.iter().enumerate() {
            avail[i] |= *m;
        }
        (block, paths)
    }

    /// The region's statements in an order where each comes after what it uses: the `let`s of
    /// its bound nodes and its branches, the earliest node first among those ready (so that a
    /// graph without branches keeps its nodes' order).
    fn order(&self, eager: &[bool], outer: &[bool], groups: &[(Expr, Vec<Expr>)]) -> Vec<Item> {
        let n = eager.len();
        let mut items: Vec<(u32, Item)> = Vec::new();
        let mut item_of: Vec<Option<usize>> = vec![None; n];
        for (k, (_, selects)) in groups.iter().enumerate() {
            for s in selects {
                item_of[s.0 as usize] = Some(items.len());
            }
            items.push((selects[0].0, Item::Group(k)));
        }
        for (i, m) in eager.iter().enumerate() {
            let e = Expr(i as u32);
            if *m && item_of[i].is_none() && self.bound(e) {
                item_of[i] = Some(items.len());
                items.push((e.0, Item::Let(e)));
            }
        }
        // each item's dependencies: the nearest statements below it (through inline nodes)
        let mut waiting = vec![0usize; items.len()];
        let mut users: Vec<Vec<usize>> = vec![Vec::new(); items.len()];
        for (k, (_, item)) in items.iter().enumerate() {
            let mut stack: Vec<Expr> = match item {
                Item::Let(e) => self.node(*e).operands().collect(),
                Item::Group(g) => {
                    let mut v = vec![groups[*g].0];
                    for s in &groups[*g].1 {
                        if let Node::Select(_, a, b) = self.node(*s) {
                            v.extend([a, b]);
                        }
                    }
                    v
                }
            };
            let mut seen = vec![false; n];
            let mut deps = Vec::new();
            while let Some(x) = stack.pop() {
                let j = x.0 as usize;
                if seen[j] || self.leaf(x) || outer[j] {
                    continue;
                }
                seen[j] = true;
                match item_of[j] {
                    Some(d) if eager[j] => {
                        if d != k && !deps.contains(&d) {
                            deps.push(d);
                        }
                    }
                    _ => stack.extend(self.node(x).operands()),
                }
            }
            waiting[k] = deps.len();
            for d in deps {
                users[d].push(k);
            }
        }
        let mut ready: std::collections::BinaryHeap<std::cmp::Reverse<(u32, usize)>> = items
            .iter()
            .enumerate()
            .filter(|(k, _)| waiting[*k] == 0)
            .map(|(k, (key, _))| std::cmp::Reverse((*key, k)))
            .collect();
        let mut order = Vec::with_capacity(items.len());
        while let Some(std::cmp::Reverse((_, k))) = ready.pop() {
            order.push(k);
            for &u in &users[k] {
                waiting[u] -= 1;
                if waiting[u] == 0 {
                    ready.push(std::cmp::Reverse((items[u].0, u)));
                }
            }
        }
        debug_assert_eq!(order.len(), items.len(), "the statements form no cycle");
        let mut slots: Vec<Option<Item>> = items.into_iter().map(|(_, i)| Some(i)).collect();
        order.into_iter().filter_map(|k| slots[k].take()).collect()
    }
}

enum Item {
    Let(Expr),
    Group(usize),
}
