//! Declaring a function to generate: typed arguments, a body written once over the scalar, the
//! outputs and Jacobians wanted.
//!
//! 1. Declare the arguments with [`arguments!`](crate::arguments): a struct of the library's
//!    types ([`Kind`]s), generic over the scalar, whose field docs become the generated docs.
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

use crate::emit::count;
use crate::expr::{Expr, Graph, Node, TraceError};
use crate::kinds::{Kind, Output, Shape};
use kirchhoff_lie::{Dual, Real, Scalar};
use std::fmt;

/// One field of an argument struct, as the generator sees it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldInfo {
    /// The field's name (the generated field has the same name).
    pub name: &'static str,
    /// Its documentation.
    pub doc: String,
    /// Its storage.
    pub shape: Shape,
    /// Its tangent dimension (Jacobian columns).
    pub dof: usize,
    /// Whether it is a group element.
    pub group: bool,
    /// What the stored entries are.
    pub layout: &'static str,
    /// The type in the body, as written in the declaration.
    pub kind: &'static str,
}

impl FieldInfo {
    /// The field of a kind.
    pub fn of<S: Scalar, K: Kind<S>>(name: &'static str, doc: String, kind: &'static str) -> Self {
        Self {
            name,
            doc,
            shape: K::SHAPE,
            dof: K::DOF,
            group: K::GROUP,
            layout: K::LAYOUT,
            kind,
        }
    }
}

/// An argument struct, as the generator sees it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArgsInfo {
    /// The struct's name (the generated struct has the same name).
    pub name: &'static str,
    /// Its documentation.
    pub doc: String,
    /// Its fields, in storage order.
    pub fields: Vec<FieldInfo>,
}

impl ArgsInfo {
    /// The number of stored entries.
    pub fn len(&self) -> usize {
        self.fields.iter().map(|f| f.shape.len()).sum()
    }
    /// Whether there are no entries.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The index of a field.
    pub fn field(&self, name: &str) -> Option<usize> {
        self.fields.iter().position(|f| f.name == name)
    }
    /// The range of a field's entries in storage.
    pub fn range(&self, k: usize) -> std::ops::Range<usize> {
        let start: usize = self.fields[..k].iter().map(|f| f.shape.len()).sum();
        start..start + self.fields[k].shape.len()
    }
}

/// The arguments of a body: a struct of [`Kind`]s read from flat storage. Written by
/// [`arguments!`](crate::arguments), not by hand.
pub trait Arguments<S: Scalar>: Sized + Clone {
    /// The struct's description.
    fn info() -> ArgsInfo;
    /// The value of the stored entries (all fields, in order).
    fn read(entries: &[S]) -> Self;
    /// Field `k`'s tangent coordinates, if it is a plain kind.
    fn coordinates(&self, k: usize) -> Option<Vec<S>>;
}

/// Arguments over dual numbers, perturbed one field and one tangent direction at a time.
pub trait PerturbArguments<S: Scalar>: Arguments<Dual<S>> {
    /// Field `k` moved along its tangent direction `j` (see [`Perturb`](crate::kinds::Perturb)).
    fn perturb(&self, k: usize, j: usize) -> Self;
}

/// Arguments whose values can be stored: how a caller fills a generated struct from library
/// values (`Args::from_storage` of the generated code takes these entries).
pub trait StoreArguments<S: Real>: Arguments<S> {
    /// The stored entries, in order.
    fn storage(&self) -> Vec<S>;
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

/// A body that is affine in some plain arguments, with a point about which it is cheap to
/// evaluate: see [`Function::affine`].
pub trait Affine: Body {
    /// The expansion point: the arguments with the affine ones moved to where most of the body
    /// vanishes. Only the fields named in [`Function::affine`] are read from the result.
    fn expansion_point<S: Scalar>(args: &Self::Args<S>) -> Self::Args<S>;
}

/// Why a function cannot be generated. Each names the function, and the argument where there
/// is one.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A name that cannot be used in generated Rust and C.
    InvalidName {
        /// The function.
        function: String,
        /// The name.
        name: String,
        /// Why.
        reason: &'static str,
    },
    /// Two fields whose entries get the same local name in the generated code (`x: Vector3`
    /// gives `x_0`, `x_1`, `x_2`, which a scalar `x_0` would shadow).
    NameCollision {
        /// The function.
        function: String,
        /// The local both would define.
        local: String,
        /// The two fields.
        fields: (String, String),
    },
    /// Two functions, or two different argument structs, with the same name.
    Duplicate {
        /// The name.
        name: String,
    },
    /// A Jacobian or an affine recomposition asked for an argument the struct does not have.
    UnknownArgument {
        /// The function.
        function: String,
        /// The argument asked for.
        argument: String,
        /// The arguments there are.
        available: Vec<&'static str>,
    },
    /// An argument named twice in one request.
    RepeatedArgument {
        /// The function.
        function: String,
        /// The argument.
        argument: String,
    },
    /// A Jacobian with respect to no argument.
    EmptyJacobian {
        /// The function.
        function: String,
    },
    /// An affine recomposition that cannot apply: a group argument, an argument the Jacobian
    /// is not taken with respect to, no Jacobian, or columns that depend on the argument.
    NotAffine {
        /// The function.
        function: String,
        /// The argument.
        argument: String,
        /// Why.
        reason: &'static str,
    },
    /// A form (for the Jacobian or the recomposition) with other arguments or output.
    FormMismatch {
        /// The function.
        function: String,
        /// Which form.
        form: &'static str,
    },
    /// A branch on a symbolic value (`==` or `is_zero` of a traced scalar).
    SymbolicBranch {
        /// The function.
        function: String,
        /// The operation.
        operation: &'static str,
        /// The arguments the compared values depend on.
        arguments: Vec<&'static str>,
    },
    /// A division by the constant zero.
    DivisionByZero {
        /// The function.
        function: String,
        /// The arguments the numerator depends on.
        arguments: Vec<&'static str>,
    },
    /// A non-finite constant.
    NonFinite {
        /// The function.
        function: String,
        /// The value.
        value: f64,
    },
    /// The body panicked while it was traced.
    Panicked {
        /// The function.
        function: String,
        /// The panic's message.
        message: String,
    },
    /// The generated file cannot be written.
    Io {
        /// The file.
        path: String,
        /// The system's message.
        message: String,
    },
    /// The emitted code does not parse (a defect of the generator).
    Syntax {
        /// The parser's message.
        message: String,
    },
}

fn list(a: &[&str]) -> String {
    if a.is_empty() {
        "no argument (constants only)".into()
    } else {
        a.iter()
            .map(|s| format!("`{s}`"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidName {
                function,
                name,
                reason,
            } => write!(f, "{function}: the name `{name}` cannot be used: {reason}"),
            Error::NameCollision {
                function,
                local,
                fields,
            } => write!(
                f,
                "{function}: fields `{}` and `{}` both give the generated local `{local}` (an \
                 entry of a vector or matrix field is named `field_i`); rename one of them",
                fields.0, fields.1
            ),
            Error::Duplicate { name } => write!(
                f,
                "`{name}` is declared twice (functions and argument structs need distinct names)"
            ),
            Error::UnknownArgument {
                function,
                argument,
                available,
            } => write!(
                f,
                "{function}: no argument `{argument}` (the arguments are {})",
                list(available)
            ),
            Error::RepeatedArgument { function, argument } => {
                write!(f, "{function}: argument `{argument}` is named twice")
            }
            Error::EmptyJacobian { function } => {
                write!(f, "{function}: a Jacobian with respect to no argument")
            }
            Error::NotAffine {
                function,
                argument,
                reason,
            } => write!(
                f,
                "{function}: cannot recompose the value as affine in `{argument}`: {reason}"
            ),
            Error::FormMismatch { function, form } => write!(
                f,
                "{function}: the {form} form has other arguments or another output than the function"
            ),
            Error::SymbolicBranch {
                function,
                operation,
                arguments,
            } => write!(
                f,
                "{function}: the body branches on a traced value (`{operation}` of values depending on {}); generated code cannot take a branch decided by its inputs",
                list(arguments)
            ),
            Error::DivisionByZero {
                function,
                arguments,
            } => write!(
                f,
                "{function}: division by zero (the numerator depends on {})",
                list(arguments)
            ),
            Error::NonFinite { function, value } => {
                write!(f, "{function}: the constant {value} is not finite")
            }
            Error::Panicked { function, message } => {
                write!(f, "{function}: the body panicked while traced: {message}")
            }
            Error::Io { path, message } => write!(f, "cannot write {path}: {message}"),
            Error::Syntax { message } => write!(f, "generated code does not parse: {message}"),
        }
    }
}

impl std::error::Error for Error {}

type ValueFn = fn(&[Expr]) -> Vec<Expr>;
type DualFn = fn(&[Dual<Expr>], usize, usize) -> Vec<Dual<Expr>>;
type ExpansionFn = fn(&[Expr]) -> Arguments0;

/// The coordinates of every field at an expansion point (`None` for group fields).
type Arguments0 = Vec<Option<Vec<Expr>>>;

fn value_of<B: Body>(e: &[Expr]) -> Vec<Expr> {
    let mut out = Vec::new();
    B::eval(&B::Args::<Expr>::read(e)).entries(&mut out);
    out
}

fn dual_of<B: Body>(e: &[Dual<Expr>], k: usize, j: usize) -> Vec<Dual<Expr>>
where
    B::Args<Dual<Expr>>: PerturbArguments<Expr>,
{
    let mut out = Vec::new();
    B::eval(&B::Args::<Dual<Expr>>::read(e).perturb(k, j)).entries(&mut out);
    out
}

fn expansion_of<B: Affine>(e: &[Expr]) -> Arguments0 {
    let a0 = B::expansion_point(&B::Args::<Expr>::read(e));
    (0..B::Args::<Expr>::info().fields.len())
        .map(|k| a0.coordinates(k))
        .collect()
}

#[derive(Clone)]
struct Form {
    info: ArgsInfo,
    output: Shape,
    value: ValueFn,
    dual: DualFn,
}

fn form<B: Body>() -> Form
where
    B::Args<Dual<Expr>>: PerturbArguments<Expr>,
{
    Form {
        info: B::Args::<Expr>::info(),
        output: <B::Output<Expr> as Output<Expr>>::SHAPE,
        value: value_of::<B>,
        dual: dual_of::<B>,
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
}

impl Function {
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
    pub fn trace(&self) -> Result<Traced, Error> {
        let wrt = self.check()?;
        let info = &self.main.info;
        let run = || {
            Graph::trace_checked(|| {
                let inputs = inputs(info);
                let mut candidates = vec![(self.main.value)(&inputs)];
                let n = candidates[0].len();
                let mut jac = None;
                let mut affine = None;
                if !wrt.is_empty() {
                    let lifted: Vec<Dual<Expr>> =
                        inputs.iter().map(|e| Dual::constant(*e)).collect();
                    let dual = self.jacobian_form.as_ref().unwrap_or(&self.main).dual;
                    // columns[c][r]: ∂ output r / ∂ tangent coordinate c
                    let mut columns: Vec<Vec<Dual<Expr>>> = Vec::new();
                    let mut owner = Vec::new();
                    for &k in &wrt {
                        for j in 0..info.fields[k].dof {
                            columns.push(dual(&lifted, k, j));
                            owner.push((k, j));
                        }
                    }
                    candidates.push(columns[0].iter().map(|c| c.re).collect());
                    if let Some((names, f, at)) = &self.affine {
                        let a0 = at(&inputs);
                        let mut e0 = inputs.clone();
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
                        let f0 = (f.value)(&e0);
                        candidates.push(
                            (0..n)
                                .map(|r| {
                                    dz.iter()
                                        .fold(f0[r], |acc, (c, d)| acc + columns[*c][r].du * *d)
                                })
                                .collect(),
                        );
                        let used: Vec<Expr> = dz
                            .iter()
                            .flat_map(|(c, _)| columns[*c].iter().map(|d| d.du))
                            .collect();
                        affine = Some((used, state));
                    }
                    jac = Some(
                        (0..n)
                            .flat_map(|r| columns.iter().map(move |c| c[r].du))
                            .collect::<Vec<Expr>>(),
                    );
                }
                (candidates, jac, affine)
            })
        };
        let ((candidates, jac, affine), graph, errors) =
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
        let mut affine_used = false;
        if let Some((columns, state)) = &affine {
            if graph.depends_on(columns, state) {
                let (names, _, _) = self.affine.as_ref().expect("affine was asked for");
                return Err(Error::NotAffine {
                    function: self.name.clone(),
                    argument: names.join(", "),
                    reason: "its Jacobian columns depend on it",
                });
            }
            affine_used = true;
        }
        let total = |f: &Vec<Expr>| {
            let roots: Vec<Expr> = f.iter().chain(jac.iter().flatten()).copied().collect();
            count(&graph, &roots).total()
        };
        let (chosen, f) = candidates
            .iter()
            .enumerate()
            .min_by_key(|(_, f)| total(f))
            .map(|(i, f)| (i, f.clone()))
            .unwrap_or_default();
        let n = f.len();
        let mut doc = self.doc.clone();
        let mut outputs = vec![(self.main.output, f)];
        if let Some(jac) = jac {
            let m = jac.len() / n.max(1);
            doc.push_str(&self.jacobian_doc(&wrt));
            if chosen > 0 {
                doc.push_str(if chosen == 1 {
                    " The value is the primal part of the form the Jacobian is traced from."
                } else {
                    " The value is recomposed from the Jacobian about the expansion point: it \
                     is affine in those arguments."
                });
            }
            let _ = affine_used;
            let shape = if self.main.output == Shape::Scalar {
                Shape::Vector(m)
            } else {
                Shape::Matrix(n, m)
            };
            outputs.push((shape, jac));
        }
        // factor common scalar factors (where a product is used only by the sum)
        let roots: Vec<Expr> = outputs
            .iter()
            .flat_map(|(_, v)| v.iter().copied())
            .collect();
        let (graph, roots) = graph.factor(&roots);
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
        })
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

/// The names of an argument struct's entries, in storage order: `x` for a scalar, `x_0`, `x_1`,
/// … for a vector, `m_0_1` for a matrix entry. The graph's inputs and the generated code's
/// locals have these names.
pub fn entry_names(info: &ArgsInfo) -> Vec<String> {
    let mut out = Vec::new();
    for f in &info.fields {
        match f.shape {
            Shape::Scalar => out.push(f.name.to_string()),
            Shape::Vector(n) => out.extend((0..n).map(|i| format!("{}_{i}", f.name))),
            Shape::Matrix(r, c) => {
                out.extend((0..r * c).map(|k| format!("{}_{}_{}", f.name, k / c, k % c)))
            }
        }
    }
    out
}

/// The field each entry of [`entry_names`] belongs to.
fn entry_owners(info: &ArgsInfo) -> Vec<&'static str> {
    info.fields
        .iter()
        .flat_map(|f| std::iter::repeat_n(f.name, f.shape.len()))
        .collect()
}

fn inputs(info: &ArgsInfo) -> Vec<Expr> {
    entry_names(info).into_iter().map(Graph::input).collect()
}

const KEYWORDS: &[&str] = &[
    // Rust
    "as",
    "async",
    "await",
    "break",
    "const",
    "continue",
    "crate",
    "dyn",
    "else",
    "enum",
    "extern",
    "false",
    "fn",
    "for",
    "gen",
    "if",
    "impl",
    "in",
    "let",
    "loop",
    "match",
    "mod",
    "move",
    "mut",
    "pub",
    "ref",
    "return",
    "self",
    "static",
    "struct",
    "super",
    "trait",
    "true",
    "type",
    "unsafe",
    "use",
    "where",
    "while",
    "abstract",
    "become",
    "box",
    "do",
    "final",
    "macro",
    "override",
    "priv",
    "try",
    "typeof",
    "unsized",
    "virtual",
    "yield", // C99
    "auto",
    "case",
    "char",
    "default",
    "double",
    "float",
    "goto",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "short",
    "signed",
    "sizeof",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "_Bool",
    "_Complex",
    "_Imaginary",
    "bool", // C++ (the C header is
    // included from C++ too)
    "alignas",
    "alignof",
    "and",
    "and_eq",
    "asm",
    "bitand",
    "bitor",
    "catch",
    "char8_t",
    "char16_t",
    "char32_t",
    "class",
    "co_await",
    "co_return",
    "co_yield",
    "compl",
    "concept",
    "consteval",
    "constexpr",
    "constinit",
    "const_cast",
    "decltype",
    "delete",
    "dynamic_cast",
    "explicit",
    "export",
    "friend",
    "mutable",
    "namespace",
    "new",
    "noexcept",
    "not",
    "not_eq",
    "nullptr",
    "operator",
    "or",
    "or_eq",
    "private",
    "protected",
    "public",
    "reinterpret_cast",
    "requires",
    "static_assert",
    "static_cast",
    "template",
    "this",
    "thread_local",
    "throw",
    "typeid",
    "typename",
    "using",
    "wchar_t",
    "xor",
    "xor_eq", // the generated code's own names
    "args",
    "out",
    "out0",
    "out1",
];

/// A function or field name: lower-case snake case, not a keyword of Rust or C, and not a name
/// the generated code uses itself (`t12` temporaries, `args`, `out`).
pub(crate) fn check_name(function: &str, name: &str) -> Result<(), Error> {
    let bad = |reason| {
        Err(Error::InvalidName {
            function: function.into(),
            name: name.into(),
            reason,
        })
    };
    let mut chars = name.chars();
    if !chars.next().is_some_and(|c| c.is_ascii_lowercase())
        || !name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
    {
        return bad("names are lower-case ASCII letters, digits and `_`, starting with a letter");
    }
    if KEYWORDS.contains(&name) {
        return bad("it is a keyword of Rust, C or C++, or a name of the generated code");
    }
    if name.len() > 1 && name.starts_with('t') && name[1..].chars().all(|c| c.is_ascii_digit()) {
        return bad("names `t<digits>` are the generated code's temporaries");
    }
    Ok(())
}

/// A struct name: CamelCase ASCII.
fn check_type_name(function: &str, name: &str) -> Result<(), Error> {
    if !name.chars().next().is_some_and(|c| c.is_ascii_uppercase())
        || !name.chars().all(|c| c.is_ascii_alphanumeric())
    {
        return Err(Error::InvalidName {
            function: function.into(),
            name: name.into(),
            reason: "argument structs are CamelCase ASCII",
        });
    }
    Ok(())
}

/// A traced function: arguments, outputs, and the graph.
#[derive(Debug)]
pub struct Traced {
    /// Rust name.
    pub name: String,
    /// Doc comment (what it computes, the Jacobian's columns).
    pub doc: String,
    /// The argument struct; its entries are the graph's inputs, in order.
    pub args: ArgsInfo,
    /// Outputs: the value, then the Jacobian if asked for (returned as a tuple if two).
    pub outputs: Vec<(Shape, Vec<Expr>)>,
    /// The expression graph.
    pub graph: Graph,
    /// Whether a positional wrapper is emitted.
    pub positional: bool,
    /// The lane widths it is also emitted in.
    pub lanes: Vec<usize>,
}

impl Traced {
    /// The operations of the emitted function.
    pub fn ops(&self) -> crate::OpCount {
        let roots: Vec<Expr> = self
            .outputs
            .iter()
            .flat_map(|(_, v)| v.iter().copied())
            .collect();
        count(&self.graph, &roots)
    }

    /// Evaluates the outputs at stored argument entries (in `f64`, the operations of the graph
    /// before emission): for tests.
    pub fn evaluate(&self, entries: &[f64]) -> Vec<Vec<f64>> {
        self.outputs
            .iter()
            .map(|(_, v)| self.graph.evaluate(v, entries))
            .collect()
    }
}

/// Declares an argument struct for [`Body::Args`]: a struct generic over the scalar whose
/// fields are [`Kind`]s, with the traits the generator needs. Field types are written without
/// the scalar (`SO3`, `Vector3`, `SMatrix<3, 4>`, `Momentum<6>`, `Scalar` for the scalar
/// itself); every field needs a doc comment, which the generated struct repeats.
///
/// ```
/// use kirchhoff_codegen::arguments;
/// use kirchhoff_codegen::types::*;
/// arguments! {
///     /// An attitude and a rate.
///     pub struct Attitude {
///         /// Attitude `R`.
///         r: SO3,
///         /// Body rate `ω` (rad/s).
///         omega: Vector3,
///     }
/// }
/// let a: Attitude<f64> = kirchhoff_codegen::Arguments::read(&[0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0]);
/// assert_eq!(a.omega.y, 2.0);
/// ```
#[macro_export]
macro_rules! arguments {
    (
        $(#[doc = $doc:literal])*
        $vis:vis struct $name:ident {
            $(
                $(#[doc = $fdoc:literal])+
                $field:ident : $kind:ident $(<$($p:tt),*>)?
            ),* $(,)?
        }
    ) => {
        $(#[doc = $doc])*
        $vis struct $name<S: $crate::Scalar> {
            $(
                $(#[doc = $fdoc])+
                pub $field: $crate::__kind!(S; $kind $(<$($p),*>)?),
            )*
        }

        impl<S: $crate::Scalar> ::core::clone::Clone for $name<S> {
            fn clone(&self) -> Self {
                *self
            }
        }
        impl<S: $crate::Scalar> ::core::marker::Copy for $name<S> {}
        impl<S: $crate::Scalar> ::core::fmt::Debug for $name<S> {
            fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                f.debug_struct(stringify!($name))
                    $(.field(stringify!($field), &self.$field))*
                    .finish()
            }
        }

        impl<S: $crate::Scalar> $crate::Arguments<S> for $name<S> {
            fn info() -> $crate::ArgsInfo {
                $crate::ArgsInfo {
                    name: stringify!($name),
                    doc: $crate::function::doc_text(&[$($doc),*]),
                    fields: vec![$(
                        $crate::FieldInfo::of::<S, $crate::__kind!(S; $kind $(<$($p),*>)?)>(
                            stringify!($field),
                            $crate::function::doc_text(&[$($fdoc),+]),
                            stringify!($kind $(<$($p),*>)?),
                        )
                    ),*],
                }
            }
            #[allow(unused_assignments)]
            fn read(e: &[S]) -> Self {
                let mut at = 0usize;
                $(
                    let $field = {
                        let n = <$crate::__kind!(S; $kind $(<$($p),*>)?) as $crate::Kind<S>>::SHAPE.len();
                        let v = <$crate::__kind!(S; $kind $(<$($p),*>)?) as $crate::Kind<S>>::read(&e[at..at + n]);
                        at += n;
                        v
                    };
                )*
                Self { $($field),* }
            }
            #[allow(unused_assignments)]
            fn coordinates(&self, k: usize) -> Option<Vec<S>> {
                let mut i = 0usize;
                $(
                    if k == i {
                        return $crate::Kind::<S>::coordinates(&self.$field);
                    }
                    i += 1;
                )*
                None
            }
        }

        impl<S: $crate::Scalar> $crate::PerturbArguments<S> for $name<$crate::kirchhoff_lie::Dual<S>> {
            #[allow(unused_assignments)]
            fn perturb(&self, k: usize, j: usize) -> Self {
                let mut a = *self;
                let mut i = 0usize;
                $(
                    if k == i {
                        a.$field = $crate::kinds::Perturb::<S>::perturb(&self.$field, j);
                    }
                    i += 1;
                )*
                a
            }
        }

        impl<S: $crate::kirchhoff_lie::Real> $crate::StoreArguments<S> for $name<S> {
            fn storage(&self) -> Vec<S> {
                let mut out = Vec::new();
                $( $crate::kinds::Store::<S>::store(&self.$field, &mut out); )*
                out
            }
        }
    };
}

/// The type of a field of [`arguments!`]: `Scalar` is the scalar, `T<P…>` is `T<S, P…>`.
#[doc(hidden)]
#[macro_export]
macro_rules! __kind {
    ($s:ident; Scalar) => { $s };
    ($s:ident; $kind:ident) => { $kind<$s> };
    ($s:ident; $kind:ident <$($p:tt),*>) => { $kind<$s, $($p),*> };
}
