//! The build-script helper: generate declared functions into `OUT_DIR` and `include!` them.
//!
//! ```no_run
//! // build.rs of a crate with `kirchhoff-codegen` as a build dependency
//! # fn my_functions() -> Vec<kirchhoff_codegen::Function> { Vec::new() }
//! fn main() {
//!     kirchhoff_codegen::build::run("my_functions.rs", &my_functions());
//! }
//! // src/lib.rs: include!(concat!(env!("OUT_DIR"), "/my_functions.rs"));
//! ```
//!
//! The file has a module per precision, `f64` and `f32`, each with the argument structs and
//! the functions; it is `no_std` Rust without dependencies.

use crate::function::{Error, Function};
use crate::{Precision, generate};
use std::path::PathBuf;

/// Generates `functions` in `f64` and `f32` into `$OUT_DIR/file` (written only if it
/// changed), and returns its path.
pub fn write(file: &str, functions: &[Function]) -> Result<PathBuf, Error> {
    let code = generate(functions, &[Precision::F64, Precision::F32])?;
    let dir = std::env::var_os("OUT_DIR").ok_or_else(|| Error::Io {
        path: file.into(),
        message: "OUT_DIR is not set (call this from a build script)".into(),
    })?;
    let path = PathBuf::from(dir).join(file);
    if std::fs::read_to_string(&path).ok().as_deref() != Some(code.as_str()) {
        std::fs::write(&path, code).map_err(|e| Error::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
    }
    Ok(path)
}

/// [`write()`] for a build script's `main`: on an error, prints it as a cargo error (the build
/// fails with the message naming the function and the argument) and exits with failure.
pub fn run(file: &str, functions: &[Function]) {
    if let Err(e) = write(file, functions) {
        println!("cargo::error=kirchhoff-codegen: {e}");
        std::process::exit(1);
    }
}
