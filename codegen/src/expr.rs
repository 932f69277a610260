//! A symbolic scalar: a handle into a hash-consed expression DAG.
//!
//! [`Expr`] implements [`kirchhoff_lie::Scalar`], so the generic Lie-group, error, controller and
//! model code runs on it unchanged and records what it computes. Every node is built through
//! [`Graph`]'s constructors, which simplify as they go — constant folding, identities with 0 and
//! 1, negation folded into subtraction and products, `x - x = 0`, `x / x = 1` — and hash-cons
//! (an operation on the same operands is the same node), which is common-subexpression
//! elimination by construction. Commutative operands are ordered, so `a b` and `b a` meet.
//! [`Graph::factor`] then factors common scalar factors out of sums where that saves operations
//! (`f x ± f y → f (x ± y)` for products used only by the sum).
//!
//! The graph is thread-local: trace inside [`Graph::trace`], which starts a fresh one.

use kirchhoff_lie::Scalar;
use num_traits::{One, Zero};
use std::cell::RefCell;
use std::collections::HashMap;
use std::fmt;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A node of the expression graph. Nodes compare and hash structurally, by the indices of their
/// operands (hash-consing); [`Expr`]'s own `==` is the traced, user-facing comparison.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Node {
    /// A constant (bit pattern of an `f64`, so that the node can be hashed).
    Const(u64),
    /// Input number `i`.
    Input(u32),
    /// `a + b`.
    Add(Expr, Expr),
    /// `a - b`.
    Sub(Expr, Expr),
    /// `a * b`.
    Mul(Expr, Expr),
    /// `a / b`.
    Div(Expr, Expr),
    /// `-a`.
    Neg(Expr),
}

impl Node {
    /// The node as plain numbers: its kind and operand indices (a constant's bits).
    fn key(&self) -> (u8, u64, u32) {
        match *self {
            Node::Const(b) => (0, b, 0),
            Node::Input(i) => (1, u64::from(i), 0),
            Node::Add(a, b) => (2, u64::from(a.0), b.0),
            Node::Sub(a, b) => (3, u64::from(a.0), b.0),
            Node::Mul(a, b) => (4, u64::from(a.0), b.0),
            Node::Div(a, b) => (5, u64::from(a.0), b.0),
            Node::Neg(a) => (6, u64::from(a.0), 0),
        }
    }
}

impl PartialEq for Node {
    fn eq(&self, o: &Node) -> bool {
        self.key() == o.key()
    }
}
impl Eq for Node {}
impl std::hash::Hash for Node {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        self.key().hash(h);
    }
}

/// A symbolic scalar: an index into the thread's current [`Graph`].
///
/// `==` between two symbolic values (and [`Zero::is_zero`] of one) is a branch on a value that
/// is not known when the code is generated: it answers as if the values differed and records a
/// [`TraceError`], so that the generator refuses the function instead of emitting code that
/// took one side of the branch. Comparing a value with itself, or two constants, is exact.
#[derive(Clone, Copy)]
pub struct Expr(pub(crate) u32);

impl Expr {
    /// Whether two handles are the same node of the graph (nodes are hash-consed, so equal
    /// expressions built twice are one node). Unlike `==`, it records no branch.
    pub fn same_node(self, other: Expr) -> bool {
        self.0 == other.0
    }
}

impl PartialEq for Expr {
    fn eq(&self, o: &Expr) -> bool {
        if self.0 == o.0 {
            return true;
        }
        match (self.as_constant(), o.as_constant()) {
            (Some(a), Some(b)) => a == b,
            _ => {
                record(TraceError::Branch {
                    operation: "==",
                    operands: vec![*self, *o],
                });
                false
            }
        }
    }
}

/// Something the traced code did that generated code cannot reproduce. Recorded while tracing
/// (the trace itself goes on, so that the error can name the arguments involved) and turned
/// into a generation error by the generator.
#[derive(Clone, Debug, PartialEq)]
pub enum TraceError {
    /// A comparison of symbolic values (`==`, `is_zero`): a branch the generated code could not
    /// take.
    Branch {
        /// The operation.
        operation: &'static str,
        /// Its operands.
        operands: Vec<Expr>,
    },
    /// A division whose divisor is the constant zero.
    DivisionByZero {
        /// The numerator.
        numerator: Expr,
    },
    /// A constant that is not finite (written in the body, or folded from finite ones).
    NonFinite {
        /// The value.
        value: f64,
    },
}

thread_local! {
    static ERRORS: RefCell<Vec<TraceError>> = const { RefCell::new(Vec::new()) };
}

fn record(e: TraceError) {
    ERRORS.with(|v| v.borrow_mut().push(e));
}

impl fmt::Debug for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "t{}", self.0)
    }
}

/// The expression DAG: nodes in creation order (operands before users) and the hash-cons table.
#[derive(Default, Debug)]
pub struct Graph {
    nodes: Vec<Node>,
    table: HashMap<Node, Expr>,
    inputs: Vec<String>,
}

thread_local! {
    static GRAPH: RefCell<Graph> = RefCell::new(Graph::default());
}

impl Graph {
    /// Runs `f` on a fresh graph and returns its result with the graph. Errors recorded while
    /// tracing (see [`TraceError`]) are dropped: use [`Graph::trace_checked`] to see them.
    pub fn trace<R>(f: impl FnOnce() -> R) -> (R, Graph) {
        let (r, g, _) = Self::trace_checked(f);
        (r, g)
    }

    /// [`Graph::trace`], also returning what the traced code did that generated code cannot
    /// reproduce (empty for a function that can be generated).
    pub fn trace_checked<R>(f: impl FnOnce() -> R) -> (R, Graph, Vec<TraceError>) {
        GRAPH.with(|g| *g.borrow_mut() = Graph::default());
        ERRORS.with(|v| v.borrow_mut().clear());
        let r = f();
        let g = GRAPH.with(|g| std::mem::take(&mut *g.borrow_mut()));
        let errors = ERRORS.with(|v| std::mem::take(&mut *v.borrow_mut()));
        (r, g, errors)
    }

    /// A new named input.
    pub fn input(name: impl Into<String>) -> Expr {
        GRAPH.with(|g| {
            let mut g = g.borrow_mut();
            let i = g.inputs.len() as u32;
            g.inputs.push(name.into());
            g.intern(Node::Input(i))
        })
    }

    /// `n` inputs named `name[0]`, ..., `name[n-1]`.
    pub fn inputs<const N: usize>(name: &str) -> [Expr; N] {
        std::array::from_fn(|i| Self::input(format!("{name}[{i}]")))
    }

    /// The nodes, operands first.
    pub(crate) fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The input names, in order.
    pub fn input_names(&self) -> &[String] {
        &self.inputs
    }

    /// The node behind `e`.
    pub(crate) fn node(&self, e: Expr) -> Node {
        self.nodes[e.0 as usize]
    }

    fn intern(&mut self, n: Node) -> Expr {
        if let Some(e) = self.table.get(&n) {
            return *e;
        }
        let e = Expr(self.nodes.len() as u32);
        self.nodes.push(n);
        self.table.insert(n, e);
        e
    }

    fn constant_of(&self, e: Expr) -> Option<f64> {
        match self.nodes[e.0 as usize] {
            Node::Const(b) => Some(f64::from_bits(b)),
            _ => None,
        }
    }

    fn neg_of(&self, e: Expr) -> Option<Expr> {
        match self.nodes[e.0 as usize] {
            Node::Neg(a) => Some(a),
            _ => None,
        }
    }

    fn constant(&mut self, c: f64) -> Expr {
        // one zero: -0.0 and 0.0 are the same constant in generated code
        let c = if c == 0.0 { 0.0 } else { c };
        if !c.is_finite() {
            record(TraceError::NonFinite { value: c });
        }
        self.intern(Node::Const(c.to_bits()))
    }

    fn neg(&mut self, a: Expr) -> Expr {
        if let Some(c) = self.constant_of(a) {
            return self.constant(-c);
        }
        if let Some(x) = self.neg_of(a) {
            return x;
        }
        if let Node::Sub(x, y) = self.node(a) {
            return self.sub(y, x);
        }
        self.intern(Node::Neg(a))
    }

    fn add(&mut self, a: Expr, b: Expr) -> Expr {
        match (self.constant_of(a), self.constant_of(b)) {
            (Some(x), Some(y)) => return self.constant(x + y),
            (Some(0.0), _) => return b,
            (_, Some(0.0)) => return a,
            _ => {}
        }
        match (self.neg_of(a), self.neg_of(b)) {
            (Some(x), Some(y)) => {
                let s = self.add(x, y);
                return self.neg(s);
            }
            (_, Some(y)) => return self.sub(a, y),
            (Some(x), _) => return self.sub(b, x),
            _ => {}
        }
        let (a, b) = if a.0 <= b.0 { (a, b) } else { (b, a) };
        self.intern(Node::Add(a, b))
    }

    fn sub(&mut self, a: Expr, b: Expr) -> Expr {
        if a.0 == b.0 {
            return self.constant(0.0);
        }
        match (self.constant_of(a), self.constant_of(b)) {
            (Some(x), Some(y)) => return self.constant(x - y),
            (Some(0.0), _) => return self.neg(b),
            (_, Some(0.0)) => return a,
            _ => {}
        }
        if let Some(y) = self.neg_of(b) {
            return self.add(a, y);
        }
        if let Some(x) = self.neg_of(a) {
            let s = self.add(x, b);
            return self.neg(s);
        }
        self.intern(Node::Sub(a, b))
    }

    fn mul(&mut self, a: Expr, b: Expr) -> Expr {
        match (self.constant_of(a), self.constant_of(b)) {
            (Some(x), Some(y)) => return self.constant(x * y),
            (Some(0.0), _) | (_, Some(0.0)) => return self.constant(0.0),
            (Some(1.0), _) => return b,
            (_, Some(1.0)) => return a,
            (Some(-1.0), _) => return self.neg(b),
            (_, Some(-1.0)) => return self.neg(a),
            _ => {}
        }
        match (self.neg_of(a), self.neg_of(b)) {
            (Some(x), Some(y)) => return self.mul(x, y),
            (Some(x), None) => {
                let m = self.mul(x, b);
                return self.neg(m);
            }
            (None, Some(y)) => {
                let m = self.mul(a, y);
                return self.neg(m);
            }
            _ => {}
        }
        let (a, b) = if a.0 <= b.0 { (a, b) } else { (b, a) };
        self.intern(Node::Mul(a, b))
    }

    fn div(&mut self, a: Expr, b: Expr) -> Expr {
        if self.constant_of(b) == Some(0.0) {
            record(TraceError::DivisionByZero { numerator: a });
        } else if a.0 == b.0 {
            return self.constant(1.0);
        }
        match (self.constant_of(a), self.constant_of(b)) {
            (Some(x), Some(y)) if y != 0.0 => return self.constant(x / y),
            (Some(0.0), _) => return self.constant(0.0),
            (_, Some(1.0)) => return a,
            (_, Some(-1.0)) => return self.neg(a),
            // division by a constant power of two is an exact multiplication
            (_, Some(y))
                if y != 0.0
                    && (1.0 / y) * y == 1.0
                    && (1.0 / y).to_bits() & 0x000f_ffff_ffff_ffff == 0 =>
            {
                let r = self.constant(1.0 / y);
                return self.mul(a, r);
            }
            _ => {}
        }
        if let Some(x) = self.neg_of(a) {
            let d = self.div(x, b);
            return self.neg(d);
        }
        self.intern(Node::Div(a, b))
    }

    /// `∂e/∂x` for an input `x`, symbolically (forward accumulation with memoisation, through
    /// the same simplifying constructors). Returns the derivative expression.
    pub fn derivative(e: Expr, x: Expr) -> Expr {
        GRAPH.with(|g| {
            let mut g = g.borrow_mut();
            let mut memo: HashMap<u32, Expr> = HashMap::new();
            g.diff(e, x, &mut memo)
        })
    }

    fn diff(&mut self, e: Expr, x: Expr, memo: &mut HashMap<u32, Expr>) -> Expr {
        if let Some(d) = memo.get(&e.0) {
            return *d;
        }
        let d = match self.node(e) {
            Node::Const(_) => self.constant(0.0),
            Node::Input(_) => self.constant(if e.0 == x.0 { 1.0 } else { 0.0 }),
            Node::Add(a, b) => {
                let (da, db) = (self.diff(a, x, memo), self.diff(b, x, memo));
                self.add(da, db)
            }
            Node::Sub(a, b) => {
                let (da, db) = (self.diff(a, x, memo), self.diff(b, x, memo));
                self.sub(da, db)
            }
            Node::Mul(a, b) => {
                let (da, db) = (self.diff(a, x, memo), self.diff(b, x, memo));
                let (l, r) = (self.mul(da, b), self.mul(a, db));
                self.add(l, r)
            }
            Node::Div(a, b) => {
                // (a/b)' = (a' - (a/b) b') / b
                let (da, db) = (self.diff(a, x, memo), self.diff(b, x, memo));
                let m = self.mul(e, db);
                let n = self.sub(da, m);
                self.div(n, b)
            }
            Node::Neg(a) => {
                let da = self.diff(a, x, memo);
                self.neg(da)
            }
        };
        memo.insert(e.0, d);
        d
    }

    /// Factors common scalar factors where it saves an operation: `f x ± f y → f (x ± y)` when
    /// both products are used only by that sum (otherwise they are computed anyway and the
    /// rewrite would add one). Rebuilds the graph through the simplifying constructors until no
    /// rewrite applies; returns the new graph and the images of `roots`. Rounding changes at the
    /// level of an ulp of the terms.
    pub fn factor(&self, roots: &[Expr]) -> (Graph, Vec<Expr>) {
        let (mut g, mut roots) = self.rebuild(roots, false);
        loop {
            let before = g.live_operations(&roots);
            let (h, r) = g.rebuild(&roots, true);
            if h.live_operations(&r) >= before {
                return (g, roots);
            }
            (g, roots) = (h, r);
        }
    }

    /// The number of operations reachable from `roots`.
    fn live_operations(&self, roots: &[Expr]) -> usize {
        let uses = self.uses(roots);
        self.nodes
            .iter()
            .zip(&uses)
            .filter(|(n, u)| **u > 0 && !matches!(n, Node::Const(_) | Node::Input(_)))
            .count()
    }

    /// Use counts of the nodes reachable from `roots` (roots count once each; zero means dead).
    pub fn uses(&self, roots: &[Expr]) -> Vec<u32> {
        let mut uses = vec![0u32; self.nodes.len()];
        for r in roots {
            uses[r.0 as usize] += 1;
        }
        for i in (0..self.nodes.len()).rev() {
            if uses[i] == 0 {
                continue;
            }
            match self.nodes[i] {
                Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => {
                    uses[a.0 as usize] += 1;
                    uses[b.0 as usize] += 1;
                }
                Node::Neg(a) => uses[a.0 as usize] += 1,
                Node::Const(_) | Node::Input(_) => {}
            }
        }
        uses
    }

    /// The live part of the graph rebuilt through the constructors, optionally factoring.
    fn rebuild(&self, roots: &[Expr], factor: bool) -> (Graph, Vec<Expr>) {
        let uses = self.uses(roots);
        let mut g = Graph {
            inputs: self.inputs.clone(),
            ..Graph::default()
        };
        // inputs first, in order, so that input numbers are kept
        for k in 0..self.inputs.len() {
            g.intern(Node::Input(k as u32));
        }
        let mut map: Vec<Expr> = vec![Expr(0); self.nodes.len()];
        let single_product = |e: Expr| match self.nodes[e.0 as usize] {
            Node::Mul(x, y) if uses[e.0 as usize] == 1 => Some((x, y)),
            _ => None,
        };
        for (i, n) in self.nodes.iter().enumerate() {
            if uses[i] == 0 {
                continue;
            }
            let m = |e: Expr| map[e.0 as usize];
            map[i] = match *n {
                Node::Const(b) => g.constant(f64::from_bits(b)),
                Node::Input(k) => Expr(k),
                Node::Add(a, b) | Node::Sub(a, b) if !factor => {
                    if matches!(n, Node::Add(..)) {
                        g.add(m(a), m(b))
                    } else {
                        g.sub(m(a), m(b))
                    }
                }
                Node::Add(..) | Node::Sub(..) => {
                    // the signed terms of the sum, opening single-use inner sums
                    let mut terms = Vec::new();
                    self.signed_terms(Expr(i as u32), true, &uses, true, &mut terms);
                    // the factor shared by most single-use products among the terms
                    let products: Vec<Option<(Expr, Expr)>> =
                        terms.iter().map(|(_, e)| single_product(*e)).collect();
                    let mut best: Option<(Expr, usize)> = None;
                    for (x, y) in products.iter().flatten() {
                        for f in [*x, *y] {
                            let k = products
                                .iter()
                                .flatten()
                                .filter(|(p, q)| p.0 == f.0 || q.0 == f.0)
                                .count();
                            if k >= 2 && best.is_none_or(|(_, b)| k > b) {
                                best = Some((f, k));
                            }
                        }
                    }
                    let mut acc: Option<Expr> = None;
                    let mut push = |g: &mut Graph, plus: bool, e: Expr| {
                        acc = Some(match (acc, plus) {
                            (None, true) => e,
                            (None, false) => g.neg(e),
                            (Some(a), true) => g.add(a, e),
                            (Some(a), false) => g.sub(a, e),
                        });
                    };
                    match best {
                        Some((f, _)) => {
                            let mut inner: Option<Expr> = None;
                            let mut first_sign = true;
                            for ((plus, e), pr) in terms.iter().zip(&products) {
                                match pr {
                                    Some((p, q)) if p.0 == f.0 || q.0 == f.0 => {
                                        let x = m(if p.0 == f.0 { *q } else { *p });
                                        inner = Some(match inner {
                                            None => {
                                                first_sign = *plus;
                                                x
                                            }
                                            Some(a) if *plus == first_sign => g.add(a, x),
                                            Some(a) => g.sub(a, x),
                                        });
                                    }
                                    _ => push(&mut g, *plus, m(*e)),
                                }
                            }
                            let fx = match inner {
                                Some(x) => g.mul(m(f), x),
                                None => m(f),
                            };
                            push(&mut g, first_sign, fx);
                        }
                        None => {
                            for (plus, e) in &terms {
                                push(&mut g, *plus, m(*e));
                            }
                        }
                    }
                    acc.unwrap_or_else(|| g.constant(0.0))
                }
                Node::Mul(a, b) => g.mul(m(a), m(b)),
                Node::Div(a, b) => g.div(m(a), m(b)),
                Node::Neg(a) => g.neg(m(a)),
            };
        }
        let roots = roots.iter().map(|r| map[r.0 as usize]).collect();
        (g, roots)
    }

    /// The signed terms of the sum at `e`, opening `Add`/`Sub` operands used only here.
    fn signed_terms(
        &self,
        e: Expr,
        plus: bool,
        uses: &[u32],
        root: bool,
        out: &mut Vec<(bool, Expr)>,
    ) {
        let open = root || uses[e.0 as usize] == 1;
        match self.nodes[e.0 as usize] {
            Node::Add(a, b) if open => {
                self.signed_terms(a, plus, uses, false, out);
                self.signed_terms(b, plus, uses, false, out);
            }
            Node::Sub(a, b) if open => {
                self.signed_terms(a, plus, uses, false, out);
                self.signed_terms(b, !plus, uses, false, out);
            }
            _ => out.push((plus, e)),
        }
    }

    /// Whether any of `roots` reaches any of the `inputs` in the DAG. Structural: `false` proves
    /// that the roots do not depend on those inputs.
    pub fn depends_on(&self, roots: &[Expr], inputs: &[Expr]) -> bool {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<Expr> = roots.to_vec();
        while let Some(e) = stack.pop() {
            let i = e.0 as usize;
            if seen[i] {
                continue;
            }
            seen[i] = true;
            match self.nodes[i] {
                Node::Const(_) => {}
                Node::Input(_) => {
                    if inputs.iter().any(|i| i.0 == e.0) {
                        return true;
                    }
                }
                Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => {
                    stack.push(a);
                    stack.push(b);
                }
                Node::Neg(a) => stack.push(a),
            }
        }
        false
    }

    /// Evaluates expressions at given input values (for tests: the trace computes what the
    /// generic code computes).
    pub fn evaluate(&self, outputs: &[Expr], inputs: &[f64]) -> Vec<f64> {
        let mut v = vec![0.0; self.nodes.len()];
        let upto = outputs.iter().map(|e| e.0 as usize + 1).max().unwrap_or(0);
        for (i, n) in self.nodes.iter().enumerate().take(upto) {
            v[i] = match *n {
                Node::Const(b) => f64::from_bits(b),
                Node::Input(k) => inputs[k as usize],
                Node::Add(a, b) => v[a.0 as usize] + v[b.0 as usize],
                Node::Sub(a, b) => v[a.0 as usize] - v[b.0 as usize],
                Node::Mul(a, b) => v[a.0 as usize] * v[b.0 as usize],
                Node::Div(a, b) => v[a.0 as usize] / v[b.0 as usize],
                Node::Neg(a) => -v[a.0 as usize],
            };
        }
        outputs.iter().map(|e| v[e.0 as usize]).collect()
    }
}

fn with<R>(f: impl FnOnce(&mut Graph) -> R) -> R {
    GRAPH.with(|g| f(&mut g.borrow_mut()))
}

impl Expr {
    /// A constant.
    pub fn constant(c: f64) -> Self {
        with(|g| g.constant(c))
    }
    /// The constant value, if this is a constant.
    pub fn as_constant(self) -> Option<f64> {
        with(|g| g.constant_of(self))
    }
}

impl Add for Expr {
    type Output = Expr;
    fn add(self, o: Expr) -> Expr {
        with(|g| g.add(self, o))
    }
}
impl Sub for Expr {
    type Output = Expr;
    fn sub(self, o: Expr) -> Expr {
        with(|g| g.sub(self, o))
    }
}
impl Mul for Expr {
    type Output = Expr;
    fn mul(self, o: Expr) -> Expr {
        with(|g| g.mul(self, o))
    }
}
impl Div for Expr {
    type Output = Expr;
    fn div(self, o: Expr) -> Expr {
        with(|g| g.div(self, o))
    }
}
impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        with(|g| g.neg(self))
    }
}
macro_rules! assign {
    ($($tr:ident $f:ident $op:tt),*) => {$(
        impl $tr for Expr {
            fn $f(&mut self, o: Expr) {
                *self = *self $op o;
            }
        }
    )*};
}
assign!(AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /);

impl Zero for Expr {
    fn zero() -> Self {
        Expr::constant(0.0)
    }
    fn is_zero(&self) -> bool {
        match self.as_constant() {
            Some(c) => c == 0.0,
            None => {
                record(TraceError::Branch {
                    operation: "is_zero",
                    operands: vec![*self],
                });
                false
            }
        }
    }
}
impl One for Expr {
    fn one() -> Self {
        Expr::constant(1.0)
    }
}

impl Scalar for Expr {
    fn from_i32(n: i32) -> Self {
        Expr::constant(n as f64)
    }
    fn from_f64(x: f64) -> Self {
        Expr::constant(x)
    }
}
