//! # kirchhoff-codegen
//!
//! Generates unrolled, allocation-free Rust and C from generic Rust: any function written over
//! the library's [`Scalar`] — a controller, its Jacobian, a Lyapunov function, an observer —
//! on the library's types. A function is declared by its typed arguments
//! ([`arguments!`]), a body generic over the scalar ([`Body`]) and the outputs and Jacobians
//! wanted ([`Function`]); [`build::write`] generates it from a build script. See the README
//! section "Generating code for your own function" for a complete example.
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

/// The standalone file `cargo run -p kirchhoff-generated-functions -- export` writes for one precision
/// (`no_std`, no dependencies): a header and [`generate`]'s source. The repository keeps the
/// f64 export of the paper's functions (`kirchhoff_generated_functions::all`) as `generated/export/kirchhoff_generated_f64.rs`, for
/// review; a test fails when it is stale.
pub fn export(functions: &[Function], precision: Precision) -> Result<String, Error> {
    let name = precision.name();
    Ok(format!(
        "//! Kirchhoff's generated code: `no_std`, no allocation, no dependencies.\n\
         //! Include with `mod kirchhoff_generated_{name};` and call, for example, \
         `kirchhoff_generated_{name}::{name}::control_law`.\n{}",
        generate(functions, &[precision])?
    ))
}

/// The name of [`export`]'s file: `kirchhoff_generated_f64.rs` or `kirchhoff_generated_f32.rs`.
pub fn export_file_name(precision: Precision) -> String {
    format!("{}.rs", export_file_stem(precision))
}

/// The stem of the exported files: `kirchhoff_generated_f64`.
pub fn export_file_stem(precision: Precision) -> String {
    format!("kirchhoff_generated_{}", precision.name())
}

/// The C99 header and source of `functions` in one precision (`kirchhoff_generated_f64.h`
/// and `.c`, [`export_file_stem`]); see [`emit_c`].
pub fn export_c(functions: &[Function], precision: Precision) -> Result<(String, String), Error> {
    emit_c::files(&trace_all(functions)?, precision)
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
