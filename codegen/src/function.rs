//! Declaring a function to generate: typed arguments, a body written once over the scalar, the
//! outputs and Jacobians wanted.
//!
//! 1. Declare the arguments with [`arguments!`](crate::arguments): a struct of the library's
//!    types ([`Kind`](crate::Kind)s), generic over the scalar, whose field docs become the generated docs.
//! 2. Write the body: a [`Body`] is a type whose `eval` is generic Rust over
//!    [`Scalar`] (the field operations only, so that it can be traced).
//! 3. Declare the [`Function`]: its name and doc, optionally a Jacobian with respect to chosen
//!    arguments ([`Function::jacobian`]), and per-function choices (a cheaper form for the
//!    Jacobian, [`Function::jacobian_form`]; recomposition of an affine value,
//!    [`Function::affine`]; a positional wrapper, [`Function::positional`]).
//! 4. Generate: [`crate::build::write`] from a build script, or [`crate::generate`].
//!
//! The generator traces the body over [`Expr`] (the value) and over dual numbers of [`Expr`]
//! (one trace per Jacobian column, the argument perturbed by [`Perturb`](crate::kinds::Perturb)), simplifies, removes
//! dead code, factors, binds shared subexpressions once and emits. Whatever the body does that
//! generated code could not reproduce — a branch on a symbolic value, a division by the constant
//! zero, a non-finite constant, a panic — is an [`Error`] naming the function and the
//! arguments involved; operations outside [`Scalar`] (`sqrt`, `sin`, comparisons) do not
//! compile in a body:
//!
//! ```compile_fail,E0599
//! use kirchhoff_codegen::{Body, Scalar, arguments};
//! arguments! {
//!     /// One number.
//!     pub struct One {
//!         /// `x`
//!         x: Scalar,
//!     }
//! }
//! struct Root;
//! impl Body for Root {
//!     type Args<S: Scalar> = One<S>;
//!     type Output<S: Scalar> = S;
//!     fn eval<S: Scalar>(a: &One<S>) -> S {
//!         a.x.sqrt() // `Real`-only: the trace scalar has no square root
//!     }
//! }
//! ```

use crate::args::{ArgsInfo, Arguments, PerturbArguments, entry_names, entry_owners, inputs};
use crate::error::{Error, check_name, check_type_name};
use crate::expr::{Expr, Graph, Node, TraceError, explore, single_precision};
use crate::expr32::Expr32;
use crate::kinds::{Output, Shape};
use crate::schedule::count;
use crate::trace::Traced;
use kirchhoff_lie::{Dual, Real, Scalar};
use std::cell::Cell;

/// [`explore`] of a function of dual numbers: the real and dual parts joined alike.
fn explore_dual(f: &dyn Fn() -> Vec<Dual<Expr>>) -> Vec<Dual<Expr>> {
    let flat = explore(&|| f().into_iter().flat_map(|d| [d.re, d.du]).collect());
    flat.chunks(2).map(|p| Dual::new(p[0], p[1])).collect()
}

/// A function body: generic Rust over the scalar, traced by the generator.
///
/// ```
/// use kirchhoff_codegen::{Body, Scalar, arguments};
/// use kirchhoff_codegen::kirchhoff_lie::nalgebra::Vector3;
/// arguments! {
///     /// A spring.
///     pub struct Spring {
///         /// Stiffness `k` (N/m).
///         k: Scalar,
///         /// Displacement `x` (m).
///         x: Vector3,
///     }
/// }
/// /// `f = -k x`.
/// pub struct Force;
/// impl Body for Force {
///     type Args<S: Scalar> = Spring<S>;
///     type Output<S: Scalar> = Vector3<S>;
///     fn eval<S: Scalar>(a: &Spring<S>) -> Vector3<S> {
///         -a.x * a.k
///     }
/// }
/// ```
pub trait Body {
    /// The arguments (an [`arguments!`](crate::arguments) struct).
    type Args<S: Scalar>: Arguments<S>;
    /// The output.
    type Output<S: Scalar>: Output<S>;
    /// The body.
    fn eval<S: Scalar>(args: &Self::Args<S>) -> Self::Output<S>;
}

/// A function body over [`Real`]: like [`Body`], and it may also call `sqrt`, `sin`, `cos`,
/// `atan2`, `abs`, compare values and test finiteness, so it can call the library's `exp`,
/// `log`, `rplus`, `rminus` and Jacobians of every group. A comparison of traced values is a
/// branch: the generator traces each side ([`Function::real`]).
///
/// ```
/// use kirchhoff_codegen::{Function, Real, RealBody, arguments};
/// use kirchhoff_codegen::kirchhoff_lie::nalgebra::Vector3;
/// use kirchhoff_codegen::kirchhoff_lie::{LieGroup, SO3, Twist};
/// arguments! {
///     /// A rotation vector.
///     pub struct Rotvec {
///         /// `θ` (rad).
///         theta: Vector3,
///     }
/// }
/// /// `log(exp(θ))`: the rotation vector of angle at most π.
/// pub struct Wrap;
/// impl RealBody for Wrap {
///     type Args<S: Real> = Rotvec<S>;
///     type Output<S: Real> = Vector3<S>;
///     fn eval<S: Real>(a: &Rotvec<S>) -> Vector3<S> {
///         SO3::exp(&Twist(a.theta)).log().0
///     }
/// }
/// let t = Function::real::<Wrap>("wrap", "`log(exp(θ))`.").trace().unwrap();
/// assert!(t.ops().cmp > 0 && t.ops().trig > 0, "{}", t.ops());
/// // each side of each branch computes what the generic code computes, to the bit
/// for theta in [[0.0, 0.0, 0.0], [1e-9, 0.0, 0.0], [0.3, -0.2, 0.1], [3.0, 0.5, 0.1]] {
///     let generic = SO3::exp(&Twist(Vector3::from(theta))).log().0;
///     let traced = t.evaluate(&theta);
///     assert_eq!(traced[0], generic.as_slice().to_vec());
/// }
/// ```
pub trait RealBody {
    /// The arguments (an [`arguments!`](crate::arguments) struct).
    type Args<S: Real>: Arguments<S>;
    /// The output.
    type Output<S: Real>: Output<S>;
    /// The body.
    fn eval<S: Real>(args: &Self::Args<S>) -> Self::Output<S>;
}

fn value_of_real<B: RealBody>(e: &[Expr]) -> Vec<Expr> {
    let mut out = Vec::new();
    B::eval(&B::Args::<Expr>::read(e)).entries(&mut out);
    out
}

fn dual_of_real<B: RealBody>(e: &[Dual<Expr>], seeds: &[Seed]) -> Vec<Dual<Expr>>
where
    B::Args<Dual<Expr>>: PerturbArguments<Expr>,
{
    let mut out = Vec::new();
    B::eval(&perturbed(B::Args::<Dual<Expr>>::read(e), seeds, |x| x)).entries(&mut out);
    out
}

/// The arguments moved along every seeded direction `(field, direction, seed)`.
fn perturbed<S: Scalar, A: PerturbArguments<S>>(a: A, seeds: &[Seed], s: fn(Expr) -> S) -> A {
    seeds
        .iter()
        .fold(a, |a, &(k, j, e)| a.perturb_by(k, j, s(e)))
}

/// [`value_of_real`] traced as `f32` code ([`Expr32`]).
fn value_of_real32<B: RealBody>(e: &[Expr]) -> Vec<Expr> {
    let args: Vec<Expr32> = e.iter().map(|x| Expr32(*x)).collect();
    let mut out = Vec::new();
    B::eval(&B::Args::<Expr32>::read(&args)).entries(&mut out);
    out.into_iter().map(|x| x.0).collect()
}

/// [`dual_of_real`] traced as `f32` code ([`Expr32`]).
fn dual_of_real32<B: RealBody>(e: &[Dual<Expr>], seeds: &[Seed]) -> Vec<Dual<Expr>>
where
    B::Args<Dual<Expr32>>: PerturbArguments<Expr32>,
{
    let args: Vec<Dual<Expr32>> = e
        .iter()
        .map(|d| Dual::new(Expr32(d.re), Expr32(d.du)))
        .collect();
    let mut out = Vec::new();
    B::eval(&perturbed(
        B::Args::<Dual<Expr32>>::read(&args),
        seeds,
        Expr32,
    ))
    .entries(&mut out);
    out.into_iter().map(|d| Dual::new(d.re.0, d.du.0)).collect()
}

/// A body that is affine in some plain arguments, with a point about which it is cheap to
/// evaluate: see [`Function::affine`].
pub trait Affine: Body {
    /// The expansion point: the arguments with the affine ones moved to where most of the body
    /// vanishes. Only the fields named in [`Function::affine`] are read from the result.
    fn expansion_point<S: Scalar>(args: &Self::Args<S>) -> Self::Args<S>;
}

type ValueFn = fn(&[Expr]) -> Vec<Expr>;
/// A tangent direction `(field, direction)` and its seed: 1 for one column of a forward-mode
/// Jacobian, a symbolic input for the one pass a reverse-mode Jacobian is read from.
type Seed = (usize, usize, Expr);
/// The body over dual numbers at the arguments moved along the seeded directions.
type DualFn = fn(&[Dual<Expr>], &[Seed]) -> Vec<Dual<Expr>>;
/// The Jacobian's rows of a column from the output's entries and their derivatives
/// ([`Output::rows`]).
type RowsFn = fn(&[Expr], &[Expr]) -> Vec<Expr>;

fn rows_of<O: Output<Expr>>(value: &[Expr], d: &[Expr]) -> Vec<Expr> {
    let mut out = Vec::new();
    O::rows(value, d, &mut out);
    out
}
type ExpansionFn = fn(&[Expr]) -> Arguments0;

/// The coordinates of every field at an expansion point (`None` for group fields).
type Arguments0 = Vec<Option<Vec<Expr>>>;

fn value_of<B: Body>(e: &[Expr]) -> Vec<Expr> {
    let mut out = Vec::new();
    B::eval(&B::Args::<Expr>::read(e)).entries(&mut out);
    out
}

fn dual_of<B: Body>(e: &[Dual<Expr>], seeds: &[Seed]) -> Vec<Dual<Expr>>
where
    B::Args<Dual<Expr>>: PerturbArguments<Expr>,
{
    let mut out = Vec::new();
    B::eval(&perturbed(B::Args::<Dual<Expr>>::read(e), seeds, |x| x)).entries(&mut out);
    out
}

fn expansion_of<B: Affine>(e: &[Expr]) -> Arguments0 {
    let a0 = B::expansion_point(&B::Args::<Expr>::read(e));
    (0..B::Args::<Expr>::info().fields.len())
        .map(|k| a0.coordinates(k))
        .collect()
}

/// The ways `trace` has of computing a function's value; it emits the cheapest (the value and
/// the Jacobian counted together).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum ValueForm {
    /// The body, traced over the plain scalar.
    Body,
    /// The primal part of the dual trace the Jacobian comes from.
    JacobianPrimal,
    /// Recomposed from the Jacobian about the expansion point ([`Function::affine`]).
    Recomposed,
}

/// The ways of computing a value, each with its form.
type Candidates = Vec<(ValueForm, Vec<Expr>)>;
/// An affine recomposition's check: the derivatives it reads and the arguments they must not
/// depend on.
type AffineCheck = (Vec<Expr>, Vec<Expr>);

/// The cheapest way found of emitting a function: its count, its value and its Jacobian.
struct Choice {
    total: usize,
    form: ValueForm,
    value: Vec<Expr>,
    jac: Option<Vec<Expr>>,
}

#[derive(Clone)]
struct Form {
    info: ArgsInfo,
    output: Shape,
    rows: RowsFn,
    value: ValueFn,
    dual: DualFn,
    /// The body traced as `f32` code, for a body over `Real` (whose switch points are the
    /// precision's).
    single: Option<(ValueFn, DualFn)>,
}

impl Form {
    fn value(&self, single: bool) -> ValueFn {
        match (single, self.single) {
            (true, Some((v, _))) => v,
            _ => self.value,
        }
    }
    fn dual(&self, single: bool) -> DualFn {
        match (single, self.single) {
            (true, Some((_, d))) => d,
            _ => self.dual,
        }
    }
}

fn form<B: Body>() -> Form
where
    B::Args<Dual<Expr>>: PerturbArguments<Expr>,
{
    Form {
        info: B::Args::<Expr>::info(),
        output: <B::Output<Expr> as Output<Expr>>::SHAPE,
        rows: rows_of::<B::Output<Expr>>,
        value: value_of::<B>,
        dual: dual_of::<B>,
        single: None,
    }
}

fn form_real<B: RealBody>() -> Form
where
    B::Args<Dual<Expr>>: PerturbArguments<Expr>,
    B::Args<Dual<Expr32>>: PerturbArguments<Expr32>,
{
    Form {
        info: B::Args::<Expr>::info(),
        output: <B::Output<Expr> as Output<Expr>>::SHAPE,
        rows: rows_of::<B::Output<Expr>>,
        value: value_of_real::<B>,
        dual: dual_of_real::<B>,
        single: Some((value_of_real32::<B>, dual_of_real32::<B>)),
    }
}

/// A function to generate: a body, its name and doc, the Jacobian wanted and per-function
/// choices. See the [module documentation](self).
///
/// ```
/// use kirchhoff_codegen::{Body, Function, Scalar, arguments};
/// use kirchhoff_codegen::kirchhoff_lie::nalgebra::Vector3;
/// # arguments! {
/// #     /// A spring.
/// #     pub struct Spring {
/// #         /// Stiffness `k` (N/m).
/// #         k: Scalar,
/// #         /// Displacement `x` (m).
/// #         x: Vector3,
/// #     }
/// # }
/// # pub struct Force;
/// # impl Body for Force {
/// #     type Args<S: Scalar> = Spring<S>;
/// #     type Output<S: Scalar> = Vector3<S>;
/// #     fn eval<S: Scalar>(a: &Spring<S>) -> Vector3<S> {
/// #         -a.x * a.k
/// #     }
/// # }
/// let f = Function::new::<Force>("spring_force", "The force `f = -k x`.").jacobian(&["x"]);
/// let t = f.trace().unwrap();
/// // f = -k x: three products and their negations; ∂f/∂x = -k I: one more negation, shared
/// let ops = t.ops();
/// assert_eq!((ops.mul, ops.neg, ops.total()), (3, 4, 7), "{ops:?}");
/// assert!(Function::new::<Force>("f", "").jacobian(&["y"]).trace().is_err());
/// ```
#[derive(Clone)]
pub struct Function {
    name: String,
    doc: String,
    main: Form,
    jacobian: Option<Vec<String>>,
    jacobian_form: Option<Form>,
    affine: Option<(Vec<String>, Form, ExpansionFn)>,
    positional: bool,
    lanes: Vec<usize>,
    /// Whether every output must be the generic code's to the bit: no rewrite that changes a
    /// rounding (factoring) is made.
    faithful: bool,
    /// For a body over `Real`: whether the rewrites exact for finite values are made
    /// ([`Function::finite`]).
    finite: bool,
}

impl Function {
    /// The function `name` computing `B`'s output, a body over [`Real`]: its branches are
    /// traced on both sides and joined by selections, and no rewrite that changes a rounding is
    /// made, so that each path computes exactly what the generic code computes on it.
    pub fn real<B: RealBody>(name: &str, doc: &str) -> Self
    where
        B::Args<Dual<Expr>>: PerturbArguments<Expr>,
        B::Args<Dual<Expr32>>: PerturbArguments<Expr32>,
    {
        Self {
            name: name.into(),
            doc: doc.into(),
            main: form_real::<B>(),
            jacobian: None,
            jacobian_form: None,
            affine: None,
            positional: false,
            lanes: Vec::new(),
            faithful: true,
            finite: false,
        }
    }

    /// The function `name` computing `B`'s output; `doc` says what it computes (the generated
    /// doc adds the arguments, the Jacobian's columns and the operation count).
    pub fn new<B: Body>(name: &str, doc: &str) -> Self
    where
        B::Args<Dual<Expr>>: PerturbArguments<Expr>,
    {
        Self {
            name: name.into(),
            doc: doc.into(),
            main: form::<B>(),
            jacobian: None,
            jacobian_form: None,
            affine: None,
            positional: false,
            lanes: Vec::new(),
            faithful: false,
            finite: false,
        }
    }

    /// Also output the Jacobian with respect to these arguments, in this order: a group
    /// argument contributes its tangent coordinates (right perturbation, `X exp(δ)`), a plain
    /// one its entries. The function then returns `(value, jacobian)`, the Jacobian `n x m` for
    /// an output of `n` entries and `m` columns (a vector of `m` for a scalar output).
    pub fn jacobian(mut self, wrt: &[&str]) -> Self {
        self.jacobian = Some(wrt.iter().map(|s| s.to_string()).collect());
        self
    }

    /// Trace the Jacobian from another body with the same arguments and output, which the
    /// caller has tested to compute the same function (written so that its derivatives are
    /// cheaper). The value is then the cheapest of this body, the other's primal part and the
    /// affine recomposition.
    pub fn jacobian_form<B: Body>(mut self) -> Self
    where
        B::Args<Dual<Expr>>: PerturbArguments<Expr>,
    {
        self.jacobian_form = Some(form::<B>());
        self
    }

    /// The value is affine in these plain arguments (which must be among the Jacobian's): then
    /// `f(a) = f(a⁰) + ∂f/∂a · (a - a⁰)` with `f(a⁰)` from `B` at its
    /// [`expansion_point`](Affine::expansion_point), where most of it vanishes, and the
    /// Jacobian columns at hand. Checked on the graph: those columns must not depend on the
    /// arguments. Used if it is the cheapest value.
    pub fn affine<B: Affine>(mut self, args: &[&str]) -> Self
    where
        B::Args<Dual<Expr>>: PerturbArguments<Expr>,
    {
        self.affine = Some((
            args.iter().map(|s| s.to_string()).collect(),
            form::<B>(),
            expansion_of::<B>,
        ));
        self
    }

    /// For a body over [`Real`]: also make the rewrites that are exact for finite values up to
    /// the sign of a zero (`x · 0 → 0`, `x ± 0 → x`, `x - x → 0`), which the generic code
    /// cannot make for itself. Every path then returns the generic code's bits wherever its
    /// intermediate values are finite, but for the sign of a zero result (and what depends on
    /// it); the code is shorter, above all the Jacobian's, whose perturbed arguments otherwise
    /// carry their `x · 0` terms through every column. Without it (the default) every bit is
    /// the generic code's, signed zeros and non-finite values included. A body over `Scalar`
    /// has these rewrites already.
    pub fn finite(mut self) -> Self {
        self.finite = true;
        self
    }

    /// Also emit `NAME_positional`, taking each field as its own reference argument (the
    /// signature other code generators are compared on).
    pub fn positional(mut self) -> Self {
        self.positional = true;
        self
    }

    /// Also emit the function in lanes form for these widths (each from 2 to 16): in module
    /// `f64x4` (for width 4), every scalar is a `Lanes` of four independent states side by side
    /// (structure of arrays), so that each operation is one vector operation; lane `l` of every
    /// output is the scalar function of lane `l` of the arguments, bit for bit.
    pub fn lanes(mut self, widths: &[usize]) -> Self {
        self.lanes = widths.to_vec();
        self
    }

    /// The function's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The argument struct's description.
    pub fn args(&self) -> &ArgsInfo {
        &self.main.info
    }

    fn err_unknown(&self, a: &str) -> Error {
        Error::UnknownArgument {
            function: self.name.clone(),
            argument: a.into(),
            available: self.main.info.fields.iter().map(|f| f.name).collect(),
        }
    }

    /// Checks names and requests; the field indices of the Jacobian's arguments.
    fn check(&self) -> Result<Vec<usize>, Error> {
        check_name(&self.name, &self.name)?;
        check_type_name(&self.name, self.main.info.name)?;
        for f in &self.main.info.fields {
            check_name(&self.name, f.name)?;
        }
        // every entry's local (`x_0` of a vector `x`) must be distinct from every other's (a
        // scalar field `x_0`)
        let names = entry_names(&self.main.info);
        let owners = entry_owners(&self.main.info);
        for (i, a) in names.iter().enumerate() {
            if let Some(j) = names[..i].iter().position(|b| b == a) {
                return Err(Error::NameCollision {
                    function: self.name.clone(),
                    local: a.clone(),
                    fields: (owners[j].to_string(), owners[i].to_string()),
                });
            }
        }
        for (form, which) in [
            (&self.jacobian_form, "Jacobian"),
            (&self.affine.as_ref().map(|a| a.1.clone()), "affine"),
        ] {
            if let Some(g) = form
                && (g.info != self.main.info || g.output != self.main.output)
            {
                return Err(Error::FormMismatch {
                    function: self.name.clone(),
                    form: which,
                });
            }
        }
        if self.faithful && !self.lanes.is_empty() {
            return Err(Error::InvalidName {
                function: self.name.clone(),
                name: "lanes".into(),
                reason: "a body over Real branches, and lanes of one vector cannot take different \
                         branches: it has no lanes form",
            });
        }
        if let Some(&w) = self.lanes.iter().find(|w| !(2..=16).contains(*w)) {
            return Err(Error::InvalidName {
                function: self.name.clone(),
                name: format!("lanes({w})"),
                reason: "lane widths are from 2 to 16",
            });
        }
        let mut wrt = Vec::new();
        if let Some(names) = &self.jacobian {
            if names.is_empty() {
                return Err(Error::EmptyJacobian {
                    function: self.name.clone(),
                });
            }
            for a in names {
                let k = self.main.info.field(a).ok_or_else(|| self.err_unknown(a))?;
                if wrt.contains(&k) {
                    return Err(Error::RepeatedArgument {
                        function: self.name.clone(),
                        argument: a.clone(),
                    });
                }
                wrt.push(k);
            }
        }
        if let Some((names, _, _)) = &self.affine {
            for (i, a) in names.iter().enumerate() {
                let k = self.main.info.field(a).ok_or_else(|| self.err_unknown(a))?;
                let not = |reason| Error::NotAffine {
                    function: self.name.clone(),
                    argument: a.clone(),
                    reason,
                };
                if names[..i].contains(a) {
                    return Err(Error::RepeatedArgument {
                        function: self.name.clone(),
                        argument: a.clone(),
                    });
                }
                if self.main.info.fields[k].group {
                    return Err(not("it is a group element"));
                }
                if !wrt.contains(&k) {
                    return Err(not("the Jacobian is not taken with respect to it"));
                }
            }
        }
        Ok(wrt)
    }

    /// Traces the function: the graph of its outputs, simplified and factored.
    ///
    /// # Errors
    ///
    /// [`Error`] naming the function and the argument: an invalid name, a Jacobian with respect to
    /// an unknown argument, a branch on a traced value, a division by the constant zero, a
    /// non-finite constant, a body that panics, or an affine recomposition whose columns depend on
    /// the argument.
    ///
    /// # Panics
    ///
    /// Never: a body's panic is caught and returned as [`Error::Panicked`].
    pub fn trace(&self) -> Result<Traced, Error> {
        let mut t = self.trace_in(false)?;
        if self.main.single.is_some() {
            t.single = Some(Box::new(self.trace_in(true)?));
        }
        Ok(t)
    }

    /// [`Function::trace`] in `f64`, or for a body over `Real` as `f32` code (`single`).
    fn trace_in(&self, single: bool) -> Result<Traced, Error> {
        let wrt = self.check()?;
        let info = &self.main.info;
        let run = || {
            let trace = if self.finite && self.faithful {
                Graph::trace_finite
            } else if self.faithful {
                Graph::trace_faithful
            } else {
                Graph::trace_checked
            };
            trace(|| {
                let inputs = inputs(info);
                let value = explore(&|| (self.main.value(single))(&inputs));
                if wrt.is_empty() {
                    return vec![(vec![(ValueForm::Body, value)], None, None)];
                }
                let lifted: Vec<Dual<Expr>> = inputs.iter().map(|e| Dual::constant(*e)).collect();
                let dual = self
                    .jacobian_form
                    .as_ref()
                    .unwrap_or(&self.main)
                    .dual(single);
                let owner: Vec<(usize, usize)> = wrt
                    .iter()
                    .flat_map(|&k| (0..info.fields[k].dof).map(move |j| (k, j)))
                    .collect();
                // forward mode: one pass per column, seeded with 1;
                // columns[c][r]: ∂ output r / ∂ tangent coordinate c
                let one = Expr::constant(1.0);
                let forward: Vec<Vec<Dual<Expr>>> = owner
                    .iter()
                    .map(|&(k, j)| explore_dual(&|| dual(&lifted, &[(k, j, one)])))
                    .collect();
                // reverse mode: one pass with every direction seeded by a symbolic input, its
                // dual parts linear in the seeds, read off backwards (cheaper where the
                // outputs are fewer than the columns)
                let seeds: Vec<Expr> = (0..owner.len())
                    .map(|c| Graph::input(format!("seed[{c}]")))
                    .collect();
                let seeded: Vec<Seed> = owner
                    .iter()
                    .zip(&seeds)
                    .map(|(&(k, j), &s)| (k, j, s))
                    .collect();
                // the primal parts, then the rows by column (`explore` as the forward passes;
                // the library's branches are selections inside, which `transpose` keeps apart)
                let plain = Cell::new(true);
                let linear = Cell::new(true);
                // a faithful trace keeps `x · 0` terms in the dual parts, which are then not
                // linear in the seeds: reverse mode is tried where they fold (`.finite()` or
                // not faithful)
                let joined = if self.faithful && !self.finite {
                    linear.set(false);
                    Vec::new()
                } else {
                    explore(&|| {
                        let pass = dual(&lifted, &seeded);
                        let (re, du): (Vec<Expr>, Vec<Expr>) =
                            pass.iter().map(|d| (d.re, d.du)).unzip();
                        // the Jacobian's rows (a group output's tangent rows), linear in the seeds
                        let rows = (self.main.rows)(&re, &du);
                        if rows.len() != du.len() || rows.iter().zip(&du).any(|(a, b)| a.0 != b.0) {
                            plain.set(false);
                        }
                        let t = Graph::transpose(&rows, &seeds).unwrap_or_else(|| {
                            linear.set(false);
                            vec![vec![Expr::constant(0.0); seeds.len()]; rows.len()]
                        });
                        let mut out = re;
                        out.extend((0..owner.len()).flat_map(|c| t.iter().map(move |row| row[c])));
                        out
                    })
                };
                let reverse = linear.get().then(|| {
                    let n = value.len();
                    let re = joined[..n].to_vec();
                    let by_column: Vec<Vec<Expr>> = joined[n..]
                        .chunks((joined.len() - n) / owner.len().max(1))
                        .map(<[Expr]>::to_vec)
                        .collect();
                    // the entries' derivatives are the rows where the output is not a group
                    let raw = plain.get().then(|| by_column.clone());
                    (re, raw, by_column)
                });
                let forward = {
                    let raw: Vec<Vec<Expr>> = forward
                        .iter()
                        .map(|c| c.iter().map(|d| d.du).collect())
                        .collect();
                    let rows = forward
                        .iter()
                        .zip(&raw)
                        .map(|(c, du)| {
                            let re: Vec<Expr> = c.iter().map(|d| d.re).collect();
                            (self.main.rows)(&re, du)
                        })
                        .collect();
                    (forward[0].iter().map(|d| d.re).collect(), Some(raw), rows)
                };
                [Some(forward), reverse]
                    .into_iter()
                    .flatten()
                    .map(|(re, raw, rows)| {
                        let (candidates, jac, affine) = self.assemble(
                            single,
                            &inputs,
                            &value,
                            &owner,
                            &re,
                            raw.as_deref(),
                            &rows,
                        );
                        (candidates, Some(jac), affine)
                    })
                    .collect()
            })
        };
        // the f32 trace folds every constant in f32
        let run = || {
            if single { single_precision(run) } else { run() }
        };
        let (modes, mut graph, errors) =
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(run)).map_err(|p| {
                Error::Panicked {
                    function: self.name.clone(),
                    message: p
                        .downcast_ref::<&str>()
                        .map(|s| s.to_string())
                        .or_else(|| p.downcast_ref::<String>().cloned())
                        .unwrap_or_else(|| "(no message)".into()),
                }
            })?;
        if let Some(e) = errors.first() {
            return Err(self.trace_error(e, &graph));
        }
        // forward and, where its dual parts are linear in the seeds, reverse mode: each with
        // its ways of computing the value; the cheapest (value and Jacobian counted together)
        let mut best: Option<Choice> = None;
        let n_modes = modes.len();
        for (candidates, jac, affine) in modes {
            if let Some((columns, state)) = &affine
                && graph.depends_on(columns, state)
            {
                let (names, _, _) = self.affine.as_ref().expect("affine was asked for");
                return Err(Error::NotAffine {
                    function: self.name.clone(),
                    argument: names.join(", "),
                    reason: "its Jacobian columns depend on it",
                });
            }
            // a faithful value is the body's own: the primal part of the Jacobian's trace
            // computes the same function through the perturbed arguments, equal only to
            // rounding
            // within a mode, the cheapest value form as traced; across the modes, counted as
            // emitted (after factoring, which can change the order), so that each mode is
            // factored once
            let mut mode_best: Option<(usize, ValueForm, Vec<Expr>)> = None;
            for (form, f) in candidates {
                if self.faithful && form != ValueForm::Body {
                    continue;
                }
                let roots: Vec<Expr> = f.iter().chain(jac.iter().flatten()).copied().collect();
                let total = count(&graph, &roots).total();
                if mode_best.as_ref().is_none_or(|b| total < b.0) {
                    mode_best = Some((total, form, f));
                }
            }
            let Some((traced, form, f)) = mode_best else {
                continue;
            };
            let total = if self.faithful || n_modes == 1 {
                traced
            } else {
                let roots: Vec<Expr> = f.iter().chain(jac.iter().flatten()).copied().collect();
                let (g, r) = graph.factor(&roots);
                count(&g, &r).total()
            };
            if best.as_ref().is_none_or(|b| total < b.total) {
                best = Some(Choice {
                    total,
                    form,
                    value: f,
                    jac: jac.clone(),
                });
            }
        }
        let Choice {
            form: chosen,
            value: f,
            jac,
            ..
        } = best.unwrap_or(Choice {
            total: 0,
            form: ValueForm::Body,
            value: Vec::new(),
            jac: None,
        });
        // the seeds of the reverse pass are not arguments (nothing live reads them)
        graph.truncate_inputs(info.len());
        let mut doc = self.doc.clone();
        let mut outputs = vec![(self.main.output, f)];
        if let Some(jac) = jac {
            let m = wrt.iter().map(|&k| info.fields[k].dof).sum::<usize>();
            let n_rows = jac.len() / m.max(1);
            doc.push_str(&self.jacobian_doc(&wrt));
            doc.push_str(match chosen {
                ValueForm::Body => "",
                ValueForm::JacobianPrimal => {
                    " The value is the primal part of the form the Jacobian is traced from."
                }
                ValueForm::Recomposed => {
                    " The value is recomposed from the Jacobian about the expansion point: it \
                     is affine in those arguments."
                }
            });
            let shape = if self.main.output == Shape::Scalar {
                Shape::Vector(m)
            } else {
                Shape::Matrix(n_rows, m)
            };
            outputs.push((shape, jac));
        }
        // factor common scalar factors (where a product is used only by the sum)
        let roots: Vec<Expr> = outputs
            .iter()
            .flat_map(|(_, v)| v.iter().copied())
            .collect();
        let (graph, roots) = if self.faithful {
            (graph, roots)
        } else {
            graph.factor(&roots)
        };
        let mut roots = roots.into_iter();
        for (_, v) in &mut outputs {
            for e in v.iter_mut() {
                *e = roots.next().unwrap_or(*e);
            }
        }
        Ok(Traced {
            name: self.name.clone(),
            doc,
            args: info.clone(),
            outputs,
            graph,
            positional: self.positional,
            lanes: self.lanes.clone(),
            single: None,
        })
    }

    /// The ways of computing the value from one Jacobian: the candidates for the value, the
    /// row-major Jacobian and, for an affine recomposition, the derivatives it reads and the
    /// arguments they must not depend on. `re` is the primal part of the dual trace, `raw[c][r]`
    /// the derivative of output entry `r` along column `c` (whose direction is `owner[c]`;
    /// needed to recompose, absent where only a group output's rows are known), `rows[c]` the
    /// column's Jacobian rows.
    #[allow(clippy::too_many_arguments)]
    fn assemble(
        &self,
        single: bool,
        inputs: &[Expr],
        value: &[Expr],
        owner: &[(usize, usize)],
        re: &[Expr],
        raw: Option<&[Vec<Expr>]>,
        rows: &[Vec<Expr>],
    ) -> (Candidates, Vec<Expr>, Option<AffineCheck>) {
        let info = &self.main.info;
        let n = value.len();
        let mut candidates = vec![
            (ValueForm::Body, value.to_vec()),
            (ValueForm::JacobianPrimal, re.to_vec()),
        ];
        let mut affine = None;
        if let (Some((names, f, at)), Some(raw)) = (&self.affine, raw) {
            let a0 = at(inputs);
            let mut e0 = inputs.to_vec();
            let mut dz = Vec::new(); // (column, a - a⁰)
            let mut state = Vec::new();
            for name in names {
                let k = info.field(name).unwrap_or_default();
                let r = info.range(k);
                let c0 = a0[k].clone().unwrap_or_default();
                for (j, i) in r.enumerate() {
                    let x0 = c0.get(j).copied().unwrap_or(inputs[i]);
                    e0[i] = x0;
                    let c = owner.iter().position(|o| *o == (k, j)).unwrap_or(0);
                    dz.push((c, inputs[i] - x0));
                    state.push(inputs[i]);
                }
            }
            let f0 = explore(&|| (f.value(single))(&e0));
            candidates.push((
                ValueForm::Recomposed,
                (0..n)
                    .map(|r| dz.iter().fold(f0[r], |acc, (c, d)| acc + raw[*c][r] * *d))
                    .collect(),
            ));
            let used: Vec<Expr> = dz
                .iter()
                .flat_map(|(c, _)| raw[*c].iter().copied())
                .collect();
            affine = Some((used, state));
        }
        let n_rows = rows.first().map_or(0, Vec::len);
        let jac = (0..n_rows)
            .flat_map(|r| rows.iter().map(move |c| c[r]))
            .collect();
        (candidates, jac, affine)
    }

    fn jacobian_doc(&self, wrt: &[usize]) -> String {
        let info = &self.main.info;
        let mut c = 0;
        let parts: Vec<String> = wrt
            .iter()
            .map(|&k| {
                let f = &info.fields[k];
                let s = if f.dof == 1 {
                    format!("{c}: `{}`", f.name)
                } else {
                    format!("{}-{}: `{}`", c, c + f.dof - 1, f.name)
                };
                c += f.dof;
                if f.group {
                    format!("{s} (tangent, right perturbation)")
                } else {
                    s
                }
            })
            .collect();
        format!(
            " The Jacobian's columns are {} (`{c}` in all).",
            parts.join(", ")
        )
    }

    fn trace_error(&self, e: &TraceError, g: &Graph) -> Error {
        let function = self.name.clone();
        let args = |es: &[Expr]| depends(&self.main.info, g, es);
        match e {
            TraceError::Branch {
                operation,
                operands,
            } => Error::SymbolicBranch {
                function,
                operation,
                arguments: args(operands),
            },
            TraceError::DivisionByZero { numerator } => Error::DivisionByZero {
                function,
                arguments: args(&[*numerator]),
            },
            TraceError::NonFinite { value } => Error::NonFinite {
                function,
                value: *value,
            },
            TraceError::Unsupported { operation, operand } => Error::Untraceable {
                function,
                operation,
                arguments: args(&[*operand]),
            },
        }
    }
}

/// The fields whose inputs `es` reach.
fn depends(info: &ArgsInfo, g: &Graph, es: &[Expr]) -> Vec<&'static str> {
    let input = |i: usize| {
        g.nodes()
            .iter()
            .position(|n| matches!(n, Node::Input(x) if *x as usize == i))
            .map(|p| Expr(p as u32))
    };
    (0..info.fields.len())
        .filter(|&k| {
            let inputs: Vec<Expr> = info.range(k).filter_map(input).collect();
            g.depends_on(es, &inputs)
        })
        .map(|k| info.fields[k].name)
        .collect()
}

/// The text of doc-comment lines (`/// text` is `#[doc = " text"]`): one leading space of each
/// line removed, the lines joined.
#[doc(hidden)]
pub fn doc_text(lines: &[&str]) -> String {
    let v: Vec<&str> = lines
        .iter()
        .map(|l| l.strip_prefix(' ').unwrap_or(l))
        .collect();
    v.join("\n").trim().to_string()
}
