//! From declared functions to files: the Rust source ([`generate`], [`export`]), the C header
//! and source ([`export_c`]) and the operation table ([`ops_table`]).

use crate::declarations::Declarations;
use crate::emit::{self, Precision};
use crate::emit_c;
use crate::error::Error;
use crate::function::Function;
use crate::trace::Traced;

/// Traces every function (in order; the first error is returned).
///
/// # Errors
///
/// The first function's [`Error`] that cannot be traced ([`Function::trace`]).
pub fn trace_all(functions: &[Function]) -> Result<Vec<Traced>, Error> {
    functions.iter().map(Function::trace).collect()
}

/// The generated Rust source of `functions`: a module per precision (`f64`, `f32`) with the
/// argument structs and the functions.
///
/// # Errors
///
/// [`Error`] when a function cannot be traced or two argument structs of one name differ.
pub fn generate(functions: &[Function], precisions: &[Precision]) -> Result<String, Error> {
    emit::file(&trace_all(functions)?, precisions)
}

/// The standalone Rust file of a set for one precision (`no_std`, no dependencies): a header
/// and [`generate`]'s source. The repository keeps the f64 export of the paper's functions as
/// `generated/export/kirchhoff_generated_f64.rs`, for review; a test fails when it is stale.
///
/// # Errors
///
/// [`Error`] for an invalid set name, or a function that cannot be traced.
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
///
/// # Errors
///
/// [`Error`] for an invalid set name, or a function that cannot be traced.
pub fn export_c(set: &Declarations, precision: Precision) -> Result<(String, String), Error> {
    set.check()?;
    emit_c::files(set, &trace_all(&set.functions)?, precision)
}

/// The table `cargo run -p kirchhoff-generated-functions -- ops` prints: every function's operation count,
/// one line each, for any declaration set. The README quotes it for the paper's functions; a
/// test keeps the two equal.
///
/// # Errors
///
/// The first function's [`Error`] that cannot be traced.
pub fn ops_table(functions: &[Function]) -> Result<String, Error> {
    let line = |name: &str, c: [String; 5]| {
        format!(
            "{:<24} {:>6} {:>6} {:>6} {:>5} {:>5}\n",
            name, c[0], c[1], c[2], c[3], c[4]
        )
    };
    let mut out = line(
        "function",
        ["total", "add", "mul", "div", "neg"].map(String::from),
    );
    for t in trace_all(functions)? {
        let c = t.ops();
        out.push_str(&line(
            &t.name,
            [c.total(), c.add, c.mul, c.div, c.neg].map(|n| n.to_string()),
        ));
    }
    Ok(out)
}
