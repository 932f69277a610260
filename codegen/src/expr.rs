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

/// The sides of selections a term of an adjoint came through: `(condition, outcome)`, by
/// condition.
type Guard = Vec<(u32, bool)>;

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
    /// `√a` (correctly rounded, as IEEE 754 requires).
    Sqrt(Expr),
    /// `sin a`.
    Sin(Expr),
    /// `cos a`.
    Cos(Expr),
    /// `atan2(a, b)`: the angle of `(b, a)`.
    Atan2(Expr, Expr),
    /// `|a|`.
    Abs(Expr),
    /// The condition `a < b` (1 or 0 as a number).
    Less(Expr, Expr),
    /// The condition `a <= b`.
    LessEq(Expr, Expr),
    /// The condition `a == b`.
    Equal(Expr, Expr),
    /// The condition that `a` is finite.
    IsFinite(Expr),
    /// `if c { a } else { b }`: the branch a traced comparison became.
    Select(Expr, Expr, Expr),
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
            Node::Sqrt(a) => (7, u64::from(a.0), 0),
            Node::Sin(a) => (8, u64::from(a.0), 0),
            Node::Cos(a) => (9, u64::from(a.0), 0),
            Node::Atan2(a, b) => (10, u64::from(a.0), b.0),
            Node::Abs(a) => (11, u64::from(a.0), 0),
            Node::Less(a, b) => (12, u64::from(a.0), b.0),
            Node::LessEq(a, b) => (13, u64::from(a.0), b.0),
            Node::IsFinite(a) => (14, u64::from(a.0), 0),
            Node::Equal(a, b) => (16, u64::from(a.0), b.0),
            // three operands: the first two packed, the third alone
            Node::Select(c, a, b) => (15, (u64::from(c.0) << 32) | u64::from(a.0), b.0),
        }
    }

    /// The node's operands, in order.
    pub(crate) fn operands(&self) -> impl Iterator<Item = Expr> {
        let (a, b, c) = match *self {
            Node::Const(_) | Node::Input(_) => (None, None, None),
            Node::Add(a, b)
            | Node::Sub(a, b)
            | Node::Mul(a, b)
            | Node::Div(a, b)
            | Node::Atan2(a, b)
            | Node::Less(a, b)
            | Node::LessEq(a, b)
            | Node::Equal(a, b) => (Some(a), Some(b), None),
            Node::Neg(a)
            | Node::Sqrt(a)
            | Node::Sin(a)
            | Node::Cos(a)
            | Node::Abs(a)
            | Node::IsFinite(a) => (Some(a), None, None),
            Node::Select(c, a, b) => (Some(c), Some(a), Some(b)),
        };
        [a, b, c].into_iter().flatten()
    }

    /// Whether the node is a condition (a boolean in generated code).
    pub(crate) fn is_condition(&self) -> bool {
        matches!(
            self,
            Node::Less(..) | Node::LessEq(..) | Node::Equal(..) | Node::IsFinite(_)
        )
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
            // a body over `Real` may branch: the comparison is traced
            _ if branching() => decide(with(|g| g.condition(Node::Equal(*self, *o)))),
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
    /// An operation that has no generated form, such as `to_f64` of a traced value (a number
    /// the generated code would only know when it runs).
    Unsupported {
        /// The operation.
        operation: &'static str,
        /// Its operand.
        operand: Expr,
    },
}

/// The decisions of one trace: the outcomes to take (`script`, by the order in which the
/// conditions are met) and the conditions met with the outcomes taken. See [`explore`].
#[derive(Default)]
struct Decisions {
    script: Vec<bool>,
    taken: Vec<(Expr, bool)>,
}

thread_local! {
    static DECISIONS: RefCell<Decisions> = RefCell::new(Decisions::default());
}

/// The outcome of a traced condition: a constant decides itself; a condition already met in
/// this trace takes the same outcome again; a new one takes the script's next outcome (`true`
/// past its end) and is recorded.
fn decide(cond: Expr) -> bool {
    if let Some(c) = Expr::as_constant(cond) {
        return c != 0.0;
    }
    DECISIONS.with(|d| {
        let mut d = d.borrow_mut();
        if let Some((_, outcome)) = d.taken.iter().find(|(c, _)| c.0 == cond.0) {
            return *outcome;
        }
        let outcome = d.script.get(d.taken.len()).copied().unwrap_or(true);
        d.taken.push((cond, outcome));
        outcome
    })
}

/// Traces `f` along every path its traced conditions can take, and joins the paths' outputs
/// into one: `Select(c, then, else)` at each condition, nested as the conditions are met.
///
/// `f` runs once per path and once more per condition (to meet it): a function with `k`
/// independent conditions on a path runs about `2k` times. A condition met again on the same
/// path takes the outcome it took first, so contradictory paths are never traced; each path's
/// operations are those of the generic code on that path, in the same order.
pub(crate) fn explore(f: &dyn Fn() -> Vec<Expr>) -> Vec<Expr> {
    fn run(f: &dyn Fn() -> Vec<Expr>, script: &[bool]) -> (Vec<Expr>, Vec<(Expr, bool)>) {
        let saved = DECISIONS.with(|d| {
            std::mem::replace(
                &mut *d.borrow_mut(),
                Decisions {
                    script: script.to_vec(),
                    taken: Vec::new(),
                },
            )
        });
        let out = f();
        let taken = DECISIONS.with(|d| std::mem::replace(&mut *d.borrow_mut(), saved).taken);
        (out, taken)
    }
    fn paths(f: &dyn Fn() -> Vec<Expr>, script: &mut Vec<bool>) -> Vec<Expr> {
        let (out, taken) = run(f, script);
        if taken.len() <= script.len() {
            return out;
        }
        let cond = taken[script.len()].0;
        script.push(true);
        let then = paths(f, script);
        script.pop();
        script.push(false);
        let other = paths(f, script);
        script.pop();
        then.iter()
            .zip(&other)
            .map(|(a, b)| with(|g| g.select(cond, *a, *b)))
            .collect()
    }
    paths(f, &mut Vec::new())
}

thread_local! {
    static ERRORS: RefCell<Vec<TraceError>> = const { RefCell::new(Vec::new()) };
}

fn record(e: TraceError) {
    // past a traced condition, a division by zero or an infinite constant is what the generic
    // code computes on that path (in IEEE arithmetic), and the path may be one no input takes
    // (two conditions that exclude each other): it is emitted as it is, not refused
    let in_branch = DECISIONS.with(|d| !d.borrow().taken.is_empty());
    if in_branch
        && matches!(
            e,
            TraceError::DivisionByZero { .. } | TraceError::NonFinite { .. }
        )
    {
        return;
    }
    // a body over `Real` may hold an infinite constant as the generic code does (the f32
    // value of `1e200` is infinite, and comparisons with it are what the generic f32 code
    // makes)
    if branching() && matches!(e, TraceError::NonFinite { .. }) {
        return;
    }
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
    /// Whether the trace is of a body over `Real` ([`Graph::trace_faithful`]).
    static FAITHFUL: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    /// Whether the trace is of a body over `Real` with the rewrites exact for finite values
    /// ([`Graph::trace_finite`]).
    static FINITE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

thread_local! {
    /// Whether constants are being folded for `f32` code ([`crate::expr32::Expr32`]).
    static SINGLE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f` folding constants in `f32` (the operations of [`crate::expr32::Expr32`]).
pub(crate) fn single_precision<R>(f: impl FnOnce() -> R) -> R {
    let before = SINGLE.with(|c| c.replace(true));
    let r = f();
    SINGLE.with(|c| c.set(before));
    r
}

/// A folded constant as the code's precision computes it: in `f32`, each operand and the
/// result rounded to `f32` (`f32` arithmetic is correctly rounded, so this is the `f32`
/// operation), and the math functions `libm`'s `f32` ones.
fn fold(f64_op: impl Fn(f64, f64) -> f64, f32_op: impl Fn(f32, f32) -> f32, x: f64, y: f64) -> f64 {
    if SINGLE.with(std::cell::Cell::get) {
        f64::from(f32_op(x as f32, y as f32))
    } else {
        f64_op(x, y)
    }
}

/// Whether the current trace must compute exactly what the generic code computes (a body over
/// `Real`): then no rewrite that could change a result is made, not even the sign of a zero
/// (`x + 0 → x` would turn the generic code's `-0 + 0 = +0` into `-0`), and comparisons of
/// traced values are traced conditions rather than errors.
fn faithful() -> bool {
    FAITHFUL.with(std::cell::Cell::get)
}

/// Whether comparisons of traced values are traced conditions (a body over `Real`, faithful or
/// with finite rewrites).
fn branching() -> bool {
    faithful() || FINITE.with(std::cell::Cell::get)
}

impl Graph {
    /// Runs `f` on a fresh graph and returns its result with the graph. Errors recorded while
    /// tracing (see [`TraceError`]) are dropped: use [`Graph::trace_checked`] to see them.
    pub fn trace<R>(f: impl FnOnce() -> R) -> (R, Graph) {
        let (r, g, _) = Self::trace_checked(f);
        (r, g)
    }

    /// [`Graph::trace_checked`] of a body over `Real`: comparisons are traced conditions and
    /// only the rewrites that keep every result to the bit are made (each side of a branch is
    /// traced, and the two joined by a selection).
    pub fn trace_faithful<R>(f: impl FnOnce() -> R) -> (R, Graph, Vec<TraceError>) {
        let before = FAITHFUL.with(|c| c.replace(true));
        let r = Self::trace_checked(f);
        FAITHFUL.with(|c| c.set(before));
        r
    }

    /// [`Graph::trace_faithful`] but for the rewrites that are exact for finite values up to
    /// the sign of a zero: `x · 0 → 0`, `x ± 0 → x`, `x - x → 0`, `-(x - y) → y - x` (not
    /// `x / x → 1`, wrong at zero). Each path then computes the generic code's bits wherever
    /// its intermediate values are finite and no result depends on the sign of a zero.
    pub fn trace_finite<R>(f: impl FnOnce() -> R) -> (R, Graph, Vec<TraceError>) {
        let before = FINITE.with(|c| c.replace(true));
        let r = Self::trace_checked(f);
        FINITE.with(|c| c.set(before));
        r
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

    /// Keeps the names of the first `n` inputs: inputs made after them (the seeds of a
    /// reverse-mode Jacobian) must be dead in what is emitted or evaluated.
    pub(crate) fn truncate_inputs(&mut self, n: usize) {
        self.inputs.truncate(n);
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
        // one zero: -0.0 and 0.0 are the same constant in generated code (but a faithful
        // trace keeps the sign, which the generic code keeps)
        let c = if c == 0.0 && !faithful() { 0.0 } else { c };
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
        // -(x - y) is y - x but for the sign of a zero
        if let Node::Sub(x, y) = self.node(a)
            && !faithful()
        {
            return self.sub(y, x);
        }
        self.intern(Node::Neg(a))
    }

    fn add(&mut self, a: Expr, b: Expr) -> Expr {
        let exact = faithful();
        match (self.constant_of(a), self.constant_of(b)) {
            (Some(x), Some(y)) => return self.constant(fold(|a, b| a + b, |a, b| a + b, x, y)),
            // x + 0 is x but for x = -0
            (Some(0.0), _) if !exact => return b,
            (_, Some(0.0)) if !exact => return a,
            _ => {}
        }
        match (self.neg_of(a), self.neg_of(b)) {
            (Some(x), Some(y)) if !exact => {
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
        let exact = faithful();
        // x - x is 0 but for an infinite or NaN x
        if a.0 == b.0 && !exact {
            return self.constant(0.0);
        }
        match (self.constant_of(a), self.constant_of(b)) {
            (Some(x), Some(y)) => return self.constant(fold(|a, b| a - b, |a, b| a - b, x, y)),
            // 0 - x is -x but for x = +0
            (Some(0.0), _) if !exact => return self.neg(b),
            // x - (+0) is x; x - (-0) = x + 0 is not, for x = -0
            (_, Some(z)) if z == 0.0 && (!exact || z.is_sign_positive()) => return a,
            _ => {}
        }
        if let Some(y) = self.neg_of(b) {
            return self.add(a, y);
        }
        if let Some(x) = self.neg_of(a)
            && !exact
        {
            let s = self.add(x, b);
            return self.neg(s);
        }
        self.intern(Node::Sub(a, b))
    }

    fn mul(&mut self, a: Expr, b: Expr) -> Expr {
        match (self.constant_of(a), self.constant_of(b)) {
            (Some(x), Some(y)) => return self.constant(fold(|a, b| a * b, |a, b| a * b, x, y)),
            // 0 x is 0 but for the sign, and an infinite or NaN x
            (Some(0.0), _) | (_, Some(0.0)) if !faithful() => return self.constant(0.0),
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
        // `x / x → 1` and `0 / x → 0` are wrong at `x = 0` even for finite values
        let exact = branching();
        if self.constant_of(b) == Some(0.0) {
            record(TraceError::DivisionByZero { numerator: a });
        } else if a.0 == b.0 && !exact {
            return self.constant(1.0);
        }
        match (self.constant_of(a), self.constant_of(b)) {
            (Some(x), Some(y)) if y != 0.0 => {
                return self.constant(fold(|a, b| a / b, |a, b| a / b, x, y));
            }
            (Some(0.0), _) if !exact => return self.constant(0.0),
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

    fn unary(&mut self, n: Node, a: Expr, f: fn(f64) -> f64) -> Expr {
        match self.constant_of(a) {
            Some(x) => self.constant(f(x)),
            None => self.intern(n),
        }
    }

    fn sqrt(&mut self, a: Expr) -> Expr {
        self.unary(Node::Sqrt(a), a, |x| {
            fold(|x, _| libm::sqrt(x), |x, _| libm::sqrtf(x), x, 0.0)
        })
    }
    fn sin(&mut self, a: Expr) -> Expr {
        self.unary(Node::Sin(a), a, |x| {
            fold(|x, _| libm::sin(x), |x, _| libm::sinf(x), x, 0.0)
        })
    }
    fn cos(&mut self, a: Expr) -> Expr {
        self.unary(Node::Cos(a), a, |x| {
            fold(|x, _| libm::cos(x), |x, _| libm::cosf(x), x, 0.0)
        })
    }
    fn abs(&mut self, a: Expr) -> Expr {
        if let Some(x) = self.neg_of(a) {
            return self.abs(x);
        }
        self.unary(Node::Abs(a), a, libm::fabs)
    }
    fn atan2(&mut self, a: Expr, b: Expr) -> Expr {
        match (self.constant_of(a), self.constant_of(b)) {
            (Some(y), Some(x)) => self.constant(fold(libm::atan2, libm::atan2f, y, x)),
            _ => self.intern(Node::Atan2(a, b)),
        }
    }
    fn condition(&mut self, n: Node) -> Expr {
        let truth = |c: bool| if c { 1.0 } else { 0.0 };
        let folded = match n {
            Node::Less(a, b) if a.0 == b.0 => Some(0.0),
            Node::LessEq(a, b) | Node::Equal(a, b) if a.0 == b.0 => None, // false for a NaN
            Node::Equal(a, b) => self
                .constant_of(a)
                .zip(self.constant_of(b))
                .map(|(x, y)| truth(x == y)),
            Node::Less(a, b) => self
                .constant_of(a)
                .zip(self.constant_of(b))
                .map(|(x, y)| truth(x < y)),
            Node::LessEq(a, b) => self
                .constant_of(a)
                .zip(self.constant_of(b))
                .map(|(x, y)| truth(x <= y)),
            Node::IsFinite(a) => self.constant_of(a).map(|x| truth(x.is_finite())),
            _ => None,
        };
        match folded {
            Some(c) => self.constant(c),
            None => self.intern(n),
        }
    }
    fn select(&mut self, c: Expr, a: Expr, b: Expr) -> Expr {
        if a.0 == b.0 {
            return a;
        }
        match self.constant_of(c) {
            Some(x) if x != 0.0 => a,
            Some(_) => b,
            None => self.intern(Node::Select(c, a, b)),
        }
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

    /// Reverse accumulation: the coefficients `∂rᵢ/∂sⱼ` of expressions `roots` that are
    /// linear in the inputs `seeds` (the dual parts of a forward pass whose directions were
    /// seeded with symbolic inputs), built through the same simplifying constructors. Each
    /// root's adjoints are propagated from the root down, through the sums, negations,
    /// selections, and products and quotients by seed-free factors that a forward pass makes.
    /// `None` if a root is not of that form (then the caller keeps forward mode).
    pub(crate) fn transpose(roots: &[Expr], seeds: &[Expr]) -> Option<Vec<Vec<Expr>>> {
        with(|g| g.transpose_in(roots, seeds))
    }

    fn transpose_in(&mut self, roots: &[Expr], seeds: &[Expr]) -> Option<Vec<Vec<Expr>>> {
        let upto = roots.iter().map(|e| e.0 as usize + 1).max().unwrap_or(0);
        // the nodes that depend on a seed, and the check that each is linear in the seeds
        let mut linear = vec![false; upto];
        for s in seeds {
            if let Some(l) = linear.get_mut(s.0 as usize) {
                *l = true;
            }
        }
        let zero_or = |linear: &[bool], g: &Graph, e: Expr| {
            linear[e.0 as usize] || g.constant_of(e) == Some(0.0)
        };
        for i in 0..upto {
            let n = self.nodes[i];
            if linear[i] || !n.operands().any(|e| linear[e.0 as usize]) {
                continue;
            }
            let ok = match n {
                Node::Add(a, b) | Node::Sub(a, b) => {
                    zero_or(&linear, self, a) && zero_or(&linear, self, b)
                }
                Node::Mul(a, b) => linear[a.0 as usize] != linear[b.0 as usize],
                Node::Div(a, b) => !linear[b.0 as usize] && linear[a.0 as usize],
                Node::Neg(_) => true,
                Node::Select(c, a, b) => {
                    !linear[c.0 as usize] && zero_or(&linear, self, a) && zero_or(&linear, self, b)
                }
                _ => false,
            };
            if !ok {
                return None;
            }
            linear[i] = true;
        }
        let zero = self.constant(0.0);
        let one = self.constant(1.0);
        let mut out = Vec::with_capacity(roots.len());
        for r in roots {
            if !linear[r.0 as usize] {
                // a constant dual part: zero, or the roots are not linear
                if self.constant_of(*r) != Some(0.0) {
                    return None;
                }
                out.push(vec![zero; seeds.len()]);
                continue;
            }
            // each node's adjoint as terms, each under the guard (the sides of the selections)
            // it came through: a side's factors can be infinite or NaN where it is not taken,
            // so a term is computed only on its side and joined by selections at the seeds
            let mut adj: Vec<Vec<(Guard, Expr)>> = vec![Vec::new(); r.0 as usize + 1];
            adj[r.0 as usize].push((Vec::new(), one));
            for i in (0..=r.0 as usize).rev() {
                // (a seed keeps its terms: they are the result)
                if !linear[i] || adj[i].is_empty() || matches!(self.nodes[i], Node::Input(_)) {
                    continue;
                }
                let terms = std::mem::take(&mut adj[i]);
                let mut acc = |g: &mut Graph, x: Expr, guard: Guard, v: Expr| {
                    if !linear[x.0 as usize] {
                        return;
                    }
                    let list = &mut adj[x.0 as usize];
                    match list.iter_mut().find(|(h, _)| *h == guard) {
                        Some((_, p)) => *p = g.add(*p, v),
                        None => list.push((guard, v)),
                    }
                };
                for (guard, a) in terms {
                    match self.nodes[i] {
                        Node::Add(x, y) => {
                            acc(self, x, guard.clone(), a);
                            acc(self, y, guard, a);
                        }
                        Node::Sub(x, y) => {
                            acc(self, x, guard.clone(), a);
                            let m = self.neg(a);
                            acc(self, y, guard, m);
                        }
                        Node::Neg(x) => {
                            let m = self.neg(a);
                            acc(self, x, guard, m);
                        }
                        Node::Mul(x, y) => {
                            let (l, f) = if linear[x.0 as usize] { (x, y) } else { (y, x) };
                            let m = self.mul(a, f);
                            acc(self, l, guard, m);
                        }
                        Node::Div(x, y) => {
                            let m = self.div(a, y);
                            acc(self, x, guard, m);
                        }
                        Node::Select(c, x, y) => {
                            for (side, outcome) in [(x, true), (y, false)] {
                                match guard.iter().find(|(d, _)| *d == c.0) {
                                    // a side the guard excludes
                                    Some((_, o)) if *o != outcome => {}
                                    Some(_) => acc(self, side, guard.clone(), a),
                                    None => {
                                        let mut g = guard.clone();
                                        let at = g.partition_point(|(d, _)| *d < c.0);
                                        g.insert(at, (c.0, outcome));
                                        acc(self, side, g, a);
                                    }
                                }
                            }
                        }
                        _ => {}
                    }
                }
            }
            out.push(
                seeds
                    .iter()
                    .map(|s| {
                        let terms = adj.get(s.0 as usize).cloned().unwrap_or_default();
                        self.join_guarded(terms)
                    })
                    .collect(),
            );
        }
        Some(out)
    }

    /// The sum of guarded terms as selections: the unguarded terms added, the others split on
    /// their first condition into `select(c, then, else)`, each side joined the same way.
    fn join_guarded(&mut self, terms: Vec<(Guard, Expr)>) -> Expr {
        let mut sum: Option<Expr> = None;
        let mut rest: Vec<(Guard, Expr)> = Vec::new();
        for (g, e) in terms {
            if g.is_empty() {
                sum = Some(match sum {
                    Some(p) => self.add(p, e),
                    None => e,
                });
            } else {
                rest.push((g, e));
            }
        }
        while let Some(c) = rest.first().map(|(g, _)| g[0].0) {
            let (mut then, mut other, mut keep) = (Vec::new(), Vec::new(), Vec::new());
            for (g, e) in rest {
                if g[0].0 == c {
                    let side = if g[0].1 { &mut then } else { &mut other };
                    side.push((g[1..].to_vec(), e));
                } else {
                    keep.push((g, e));
                }
            }
            rest = keep;
            let (t, o) = (self.join_guarded(then), self.join_guarded(other));
            let s = self.select(Expr(c), t, o);
            sum = Some(match sum {
                Some(p) => self.add(p, s),
                None => s,
            });
        }
        sum.unwrap_or_else(|| self.constant(0.0))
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
            Node::Sqrt(a) => {
                // a' / (2 √a)
                let da = self.diff(a, x, memo);
                let twice = self.add(e, e);
                self.div(da, twice)
            }
            Node::Sin(a) => {
                let da = self.diff(a, x, memo);
                let c = self.cos(a);
                self.mul(da, c)
            }
            Node::Cos(a) => {
                let da = self.diff(a, x, memo);
                let s = self.sin(a);
                let m = self.mul(da, s);
                self.neg(m)
            }
            Node::Atan2(a, b) => {
                // (b a' - a b') / (b² + a²)
                let (da, db) = (self.diff(a, x, memo), self.diff(b, x, memo));
                let (l, r) = (self.mul(b, da), self.mul(a, db));
                let n = self.sub(l, r);
                let (bb, aa) = (self.mul(b, b), self.mul(a, a));
                let d = self.add(bb, aa);
                self.div(n, d)
            }
            Node::Abs(a) => {
                let da = self.diff(a, x, memo);
                let zero = self.constant(0.0);
                let negative = self.condition(Node::Less(a, zero));
                let flipped = self.neg(da);
                self.select(negative, flipped, da)
            }
            Node::Less(..) | Node::LessEq(..) | Node::Equal(..) | Node::IsFinite(_) => {
                self.constant(0.0)
            }
            Node::Select(c, a, b) => {
                let (da, db) = (self.diff(a, x, memo), self.diff(b, x, memo));
                self.select(c, da, db)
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
            for o in self.nodes[i].operands() {
                uses[o.0 as usize] += 1;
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
                Node::Sqrt(a) => g.sqrt(m(a)),
                Node::Sin(a) => g.sin(m(a)),
                Node::Cos(a) => g.cos(m(a)),
                Node::Abs(a) => g.abs(m(a)),
                Node::Atan2(a, b) => g.atan2(m(a), m(b)),
                Node::Less(a, b) => g.condition(Node::Less(m(a), m(b))),
                Node::LessEq(a, b) => g.condition(Node::LessEq(m(a), m(b))),
                Node::IsFinite(a) => g.condition(Node::IsFinite(m(a))),
                Node::Equal(a, b) => g.condition(Node::Equal(m(a), m(b))),
                Node::Select(c, a, b) => g.select(m(c), m(a), m(b)),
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
                n => stack.extend(n.operands()),
            }
        }
        false
    }

    /// [`Graph::evaluate`] in `f32` arithmetic and `libm`'s `f32` functions.
    pub fn evaluate_f32(&self, outputs: &[Expr], inputs: &[f32]) -> Vec<f32> {
        let mut v = vec![0.0f32; self.nodes.len()];
        let upto = outputs.iter().map(|e| e.0 as usize + 1).max().unwrap_or(0);
        let b = |c: bool| if c { 1.0 } else { 0.0 };
        for (i, n) in self.nodes.iter().enumerate().take(upto) {
            let x = |e: Expr| v[e.0 as usize];
            v[i] = match *n {
                Node::Const(c) => f64::from_bits(c) as f32,
                Node::Input(k) => inputs.get(k as usize).copied().unwrap_or(f32::NAN),
                Node::Add(a, c) => x(a) + x(c),
                Node::Sub(a, c) => x(a) - x(c),
                Node::Mul(a, c) => x(a) * x(c),
                Node::Div(a, c) => x(a) / x(c),
                Node::Neg(a) => -x(a),
                Node::Sqrt(a) => libm::sqrtf(x(a)),
                Node::Sin(a) => libm::sinf(x(a)),
                Node::Cos(a) => libm::cosf(x(a)),
                Node::Abs(a) => libm::fabsf(x(a)),
                Node::Atan2(a, c) => libm::atan2f(x(a), x(c)),
                Node::Less(a, c) => b(x(a) < x(c)),
                Node::LessEq(a, c) => b(x(a) <= x(c)),
                Node::Equal(a, c) => b(x(a) == x(c)),
                Node::IsFinite(a) => b(x(a).is_finite()),
                Node::Select(c, a, d) => {
                    if x(c) != 0.0 {
                        x(a)
                    } else {
                        x(d)
                    }
                }
            };
        }
        outputs.iter().map(|e| v[e.0 as usize]).collect()
    }

    /// Evaluates expressions at given input values (for tests: the trace computes what the
    /// generic code computes).
    pub fn evaluate(&self, outputs: &[Expr], inputs: &[f64]) -> Vec<f64> {
        let mut v = vec![0.0; self.nodes.len()];
        let upto = outputs.iter().map(|e| e.0 as usize + 1).max().unwrap_or(0);
        for (i, n) in self.nodes.iter().enumerate().take(upto) {
            v[i] = match *n {
                Node::Const(b) => f64::from_bits(b),
                Node::Input(k) => inputs.get(k as usize).copied().unwrap_or(f64::NAN),
                Node::Add(a, b) => v[a.0 as usize] + v[b.0 as usize],
                Node::Sub(a, b) => v[a.0 as usize] - v[b.0 as usize],
                Node::Mul(a, b) => v[a.0 as usize] * v[b.0 as usize],
                Node::Div(a, b) => v[a.0 as usize] / v[b.0 as usize],
                Node::Neg(a) => -v[a.0 as usize],
                Node::Sqrt(a) => libm::sqrt(v[a.0 as usize]),
                Node::Sin(a) => libm::sin(v[a.0 as usize]),
                Node::Cos(a) => libm::cos(v[a.0 as usize]),
                Node::Abs(a) => libm::fabs(v[a.0 as usize]),
                Node::Atan2(a, b) => libm::atan2(v[a.0 as usize], v[b.0 as usize]),
                Node::Less(a, b) => f64::from(u8::from(v[a.0 as usize] < v[b.0 as usize])),
                Node::LessEq(a, b) => f64::from(u8::from(v[a.0 as usize] <= v[b.0 as usize])),
                Node::IsFinite(a) => f64::from(u8::from(v[a.0 as usize].is_finite())),
                Node::Equal(a, b) => f64::from(u8::from(v[a.0 as usize] == v[b.0 as usize])),
                Node::Select(c, a, b) => {
                    if v[c.0 as usize] != 0.0 {
                        v[a.0 as usize]
                    } else {
                        v[b.0 as usize]
                    }
                }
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
            None if branching() => *self == Expr::constant(0.0),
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

/// Comparisons of traced values are traced conditions: each is answered as the
/// path being traced says, and the generator traces both answers.
impl PartialOrd for Expr {
    fn partial_cmp(&self, o: &Expr) -> Option<std::cmp::Ordering> {
        use std::cmp::Ordering;
        Some(if self.lt(o) {
            Ordering::Less
        } else if o.lt(self) {
            Ordering::Greater
        } else {
            Ordering::Equal
        })
    }
    fn lt(&self, o: &Expr) -> bool {
        decide(with(|g| g.condition(Node::Less(*self, *o))))
    }
    fn le(&self, o: &Expr) -> bool {
        decide(with(|g| g.condition(Node::LessEq(*self, *o))))
    }
    fn gt(&self, o: &Expr) -> bool {
        o.lt(self)
    }
    fn ge(&self, o: &Expr) -> bool {
        o.le(self)
    }
}

/// The traced scalar as an `f64`: the library's switch points (`EPS_ROOT`) and tolerances are
/// `f64`'s, and `sqrt`, `sin`, `cos`, `atan2` and `abs` are nodes that generated code computes
/// with the library's own `libm` functions.
impl kirchhoff_lie::Real for Expr {
    const EPSILON: f64 = <f64 as kirchhoff_lie::Real>::EPSILON;
    const EPS_ROOT: [f64; 8] = <f64 as kirchhoff_lie::Real>::EPS_ROOT;
    const ORTHONORMAL_TOL: f64 = <f64 as kirchhoff_lie::Real>::ORTHONORMAL_TOL;
    fn sqrt(self) -> Self {
        with(|g| g.sqrt(self))
    }
    fn sin(self) -> Self {
        with(|g| g.sin(self))
    }
    fn cos(self) -> Self {
        with(|g| g.cos(self))
    }
    fn atan2(self, x: Self) -> Self {
        with(|g| g.atan2(self, x))
    }
    fn abs(self) -> Self {
        with(|g| g.abs(self))
    }
    fn to_f64(self) -> f64 {
        match self.as_constant() {
            Some(c) => c,
            None => {
                record(TraceError::Unsupported {
                    operation: "to_f64",
                    operand: self,
                });
                f64::NAN
            }
        }
    }
    fn is_finite(self) -> bool {
        decide(with(|g| g.condition(Node::IsFinite(self))))
    }
    /// Each side of each branch `f` takes, traced and joined here (see the trait).
    fn branch<const N: usize>(f: impl Fn() -> [Self; N]) -> [Self; N] {
        let v = explore(&|| f().to_vec());
        std::array::from_fn(|i| v[i])
    }
}
