//! # kirchhoff-codegen
//!
//! Generates unrolled, allocation-free Rust for the controller, its Jacobian, the Lyapunov
//! function and the closed-loop vector field, by running the generic code of
//! `kirchhoff-dynamics` over a symbolic scalar:
//!
//! * [`expr`]: the symbolic scalar, a hash-consed DAG with simplification on construction
//!   (constant folding, identities, negation folding), factoring of common scalar factors,
//!   symbolic differentiation;
//! * [`functions`]: what is traced (the benchmark signature: quaternions, positions, momenta,
//!   feed-forward, `𝕀⁻¹`, gains), Jacobians by `Dual<Expr>` (from the form of the law whose
//!   derivatives are cheapest), values recomposed from the Jacobian where a function is affine;
//! * [`emit`]: dead-code elimination, shared subexpressions bound once, operation counts, Rust
//!   emission through `quote`, `syn` and `prettyplease`;
//! * [`emit_c`]: the same graphs as C99 (a header and a source), the same operations in the same
//!   order as the Rust, for C and C++ firmware.
//!
//! `cargo run -p kirchhoff-codegen -- ops` prints the counts; `-- export --scalar f32 --out DIR`
//! writes standalone files. The crate `kirchhoff-generated` runs this at build time.

pub mod emit;
pub mod emit_c;
pub mod expr;
pub mod functions;

pub use emit::{OpCount, Precision};
pub use expr::{Expr, Graph};
pub use functions::Traced;

/// The generated source for the given precisions.
pub fn generate(precisions: &[Precision]) -> Result<String, syn::Error> {
    emit::file(&functions::all(), precisions)
}

/// The standalone file `cargo run -p kirchhoff-codegen -- export` writes for one precision
/// (`no_std`, no dependencies): a header and [`generate`]'s source. The repository keeps the
/// f64 export as `generated/export/kirchhoff_generated_f64.rs`, for review; a test fails when it
/// is stale.
pub fn export(precision: Precision) -> Result<String, syn::Error> {
    let name = precision.name();
    Ok(format!(
        "//! Kirchhoff's generated controller code: `no_std`, no allocation, no dependencies.\n\
         //! Include with `mod kirchhoff_generated_{name};` and call \
         `kirchhoff_generated_{name}::{name}::control_law`.\n{}",
        generate(&[precision])?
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

/// The C99 header and source of every generated function in one precision
/// (`kirchhoff_generated_f64.h` and `.c`, [`export_file_stem`]); see [`emit_c`].
pub fn export_c(precision: Precision) -> (String, String) {
    emit_c::files(&functions::all(), precision)
}

/// The table `cargo run -p kirchhoff-codegen -- ops` prints: every generated function's
/// operation count (f64), one line each. The README quotes it; a test keeps the two equal.
pub fn ops_table() -> String {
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
    for t in functions::all() {
        let (_, c) = emit::function(&t, Precision::F64);
        out.push_str(&line(
            t.name,
            [c.total(), c.add, c.mul, c.div, c.neg, c.call].map(|n| n.to_string()),
        ));
    }
    out
}
