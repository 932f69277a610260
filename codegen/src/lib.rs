//! # kirchhoff-codegen
//!
//! Generates unrolled, allocation-free Rust and C from generic Rust: any function written over
//! the library's [`Scalar`] — a controller, its Jacobian, a Lyapunov function, an observer —
//! on the library's types. A function is declared by its typed arguments
//! ([`arguments!`]), a body generic over the scalar ([`Body`]) and the outputs and Jacobians
//! wanted ([`Function`]); [`build::run`] generates it from a build script as Rust
//! ([`build::run_c`] as C99, for a named set of functions, [`Declarations`]). The repository's
//! `docs/generator.md` walks through a complete example crate.
//!
//! * [`function`]: the declaration API, tracing and generation-time errors ([`Error`]);
//! * [`kinds`]: what an argument can be and how it is stored and perturbed;
//! * [`expr`]: the symbolic scalar, a hash-consed DAG with simplification on construction
//!   (constant folding, identities, negation folding), factoring of common scalar factors,
//!   symbolic differentiation;
//! * [`emit`]: dead-code elimination, shared subexpressions bound once, operation counts, Rust
//!   emission through `quote`, `syn` and `prettyplease`; [`emit_c`]: the same graphs as C99,
//!   the same operations in the same order;
//! * [`build`]: the build-script helper.
//!
//! The crate depends on `kirchhoff-lie` alone: the functions it generates are the user's. The
//! paper's own (what `kirchhoff-generated` compiles) are declared in
//! `kirchhoff-generated-functions`, whose `kirchhoff-generate` command prints their operation
//! counts (`ops`), their source (`print`), standalone files (`export`, `--lang c` for C) and their
//! footprint on a Cortex-M4F (`footprint`).
//!
//! ```
//! use kirchhoff_codegen::types::*;
//! use kirchhoff_codegen::{Body, Function, Precision, Scalar, arguments};
//!
//! arguments! {
//!     /// A spring-damper's inputs.
//!     pub struct SpringArgs {
//!         /// Position (m).
//!         x: Vector3,
//!         /// Velocity (m/s).
//!         v: Vector3,
//!         /// Stiffness (N/m).
//!         k: Scalar,
//!     }
//! }
//! /// `f = -k x - v / 2`.
//! struct Spring;
//! impl Body for Spring {
//!     type Args<S: Scalar> = SpringArgs<S>;
//!     type Output<S: Scalar> = Vector3<S>;
//!     fn eval<S: Scalar>(a: &SpringArgs<S>) -> Vector3<S> {
//!         // constants as S::from_f64 or S::half(); a scalar multiplies on the right
//!         -(a.x * a.k) - a.v * S::half()
//!     }
//! }
//! let f = Function::new::<Spring>("spring", "The spring-damper force.").jacobian(&["x", "v"]);
//! let rust = kirchhoff_codegen::generate(&[f], &[Precision::F32]).unwrap();
//! assert!(rust.contains("pub fn spring("));
//! ```

pub mod build;
pub mod emit;
pub mod emit_c;
pub mod expr;
pub mod function;
pub mod kinds;

pub use emit::{OpCount, Precision};
pub use expr::{Expr, Graph};
pub use function::{
    Affine, ArgsInfo, Arguments, Body, Error, FieldInfo, Function, PerturbArguments,
    StoreArguments, Traced,
};
pub use kinds::{Kind, Output, Perturb, QuatRotation, Shape, Store};
pub use kirchhoff_lie;
pub use kirchhoff_lie::Scalar;

/// The types an [`arguments!`] struct's fields and a body's output can have, to import with
/// `use kirchhoff_codegen::types::*`.
pub mod types {
    pub use crate::kinds::QuatRotation;
    pub use kirchhoff_lie::nalgebra::{
        Matrix2, Matrix2x3, Matrix3, Matrix3x2, Matrix4, Matrix6, SMatrix, SVector, Vector1,
        Vector2, Vector3, Vector4, Vector6,
    };
    pub use kirchhoff_lie::{
        Cotangent, Momentum, SE2, SE2Cotangent, SE3, SE3Cotangent, SO2, SO2Cotangent, SO3,
        SO3Cotangent, Twist, Wrench,
    };
}

/// Traces every function (in order; the first error is returned).
pub fn trace_all(functions: &[Function]) -> Result<Vec<Traced>, Error> {
    functions.iter().map(Function::trace).collect()
}

/// The generated Rust source of `functions`: a module per precision (`f64`, `f32`) with the
/// argument structs and the functions.
pub fn generate(functions: &[Function], precisions: &[Precision]) -> Result<String, Error> {
    emit::file(&trace_all(functions)?, precisions)
}

/// A named set of declared functions: what one generated Rust file, or one C header and source,
/// holds. Its name gives the files (`{name}_f64.rs`, `{name}_f32.h`, …) and the C include guard;
/// its symbol prefix (the name, unless set) the C symbols (`{prefix}_f64_control_law`), so that
/// two sets live in one firmware. The headers say where the declarations are and how to
/// regenerate the files.
///
/// ```
/// use kirchhoff_codegen::{Declarations, Precision};
/// let set = Declarations::new("attitude", Vec::new())
///     .origin("my_crate::functions::all()")
///     .regenerate("cargo build -p my-crate");
/// assert_eq!(set.file_stem(Precision::F32), "attitude_f32");
/// assert!(Declarations::new("Not-A-Name", Vec::new()).check().is_err());
/// ```
pub struct Declarations {
    name: String,
    prefix: Option<String>,
    origin: Option<String>,
    regenerate: Option<String>,
    /// The functions.
    pub functions: Vec<Function>,
}

impl Declarations {
    /// A set named `name` (snake case: it names files and C symbols).
    pub fn new(name: impl Into<String>, functions: Vec<Function>) -> Self {
        Self {
            name: name.into(),
            prefix: None,
            origin: None,
            regenerate: None,
            functions,
        }
    }
    /// The C symbols' prefix, when it is not the name.
    pub fn symbol_prefix_of(mut self, prefix: impl Into<String>) -> Self {
        self.prefix = Some(prefix.into());
        self
    }
    /// Where the declarations are, for the headers (`my_crate::functions::all()`).
    pub fn origin(mut self, origin: impl Into<String>) -> Self {
        self.origin = Some(origin.into());
        self
    }
    /// The command that regenerates the files, for the headers.
    pub fn regenerate(mut self, command: impl Into<String>) -> Self {
        self.regenerate = Some(command.into());
        self
    }
    /// The set's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The prefix of the C symbols (without the precision).
    pub fn symbol_prefix(&self) -> &str {
        self.prefix.as_deref().unwrap_or(&self.name)
    }
    /// The stem of the files of one precision: `{name}_f64`.
    pub fn file_stem(&self, precision: Precision) -> String {
        format!("{}_{}", self.name, precision.name())
    }
    /// Checks the name and the prefix (snake case, not a keyword of Rust, C or C++).
    pub fn check(&self) -> Result<(), Error> {
        function::check_name(&self.name, &self.name)?;
        function::check_name(&self.name, self.symbol_prefix())
    }
    /// The headers' text: what the code is, where it comes from, how to regenerate it.
    fn header_text(&self, scalar: &str, what: &str) -> String {
        let mut s = format!(
            "`{}` ({scalar}): generated by kirchhoff-codegen {}, {what}.",
            self.name,
            env!("CARGO_PKG_VERSION")
        );
        if let Some(o) = &self.origin {
            s.push_str(&format!("\nDeclared in `{o}`."));
        }
        match &self.regenerate {
            Some(r) => s.push_str(&format!("\nDo not edit; regenerate with `{r}`.")),
            None => s.push_str("\nDo not edit; regenerate it from the declarations."),
        }
        s
    }
}

/// The standalone Rust file of a set for one precision (`no_std`, no dependencies): a header
/// and [`generate`]'s source. The repository keeps the f64 export of the paper's functions as
/// `generated/export/kirchhoff_generated_f64.rs`, for review; a test fails when it is stale.
pub fn export(set: &Declarations, precision: Precision) -> Result<String, Error> {
    set.check()?;
    let stem = set.file_stem(precision);
    let header: String = set
        .header_text(precision.name(), "no_std, no allocation, no dependencies")
        .lines()
        .map(|l| format!("//! {l}\n"))
        .collect();
    Ok(format!(
        "{header}//! Include with `mod {stem};` and call `{stem}::{}::FUNCTION`.\n{}",
        precision.name(),
        generate(&set.functions, &[precision])?
    ))
}

/// The C99 header and source of a set in one precision (`{name}_f64.h` and `.c`,
/// [`Declarations::file_stem`]); see [`emit_c`].
pub fn export_c(set: &Declarations, precision: Precision) -> Result<(String, String), Error> {
    set.check()?;
    emit_c::files(set, &trace_all(&set.functions)?, precision)
}

/// The table `cargo run -p kirchhoff-generated-functions -- ops` prints: every function's operation count,
/// one line each, for any declaration set. The README quotes it for the paper's functions; a
/// test keeps the two equal.
pub fn ops_table(functions: &[Function]) -> Result<String, Error> {
    let line = |name: &str, c: [String; 6]| {
        format!(
            "{:<24} {:>6} {:>6} {:>6} {:>5} {:>5} {:>6}\n",
            name, c[0], c[1], c[2], c[3], c[4], c[5]
        )
    };
    let mut out = line(
        "function",
        ["total", "add", "mul", "div", "neg", "calls"].map(String::from),
    );
    for t in trace_all(functions)? {
        let c = t.ops();
        out.push_str(&line(
            &t.name,
            [c.total(), c.add, c.mul, c.div, c.neg, c.call].map(|n| n.to_string()),
        ));
    }
    Ok(out)
}
