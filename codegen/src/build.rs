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
//!
//! For C and C++ firmware, [`run_c`] writes a named set's header and source into `OUT_DIR`
//! (`{name}_f32.h` and `.c`), for the build script to compile (with the `cc` crate, say) or copy;
//! [`crate::ops_table`] gives the operation counts of any set.
//!
//! ```no_run
//! # fn my_functions() -> Vec<kirchhoff_codegen::Function> { Vec::new() }
//! use kirchhoff_codegen::{Declarations, Precision};
//! fn main() {
//!     let set = Declarations::new("attitude", my_functions()).origin("my_crate::functions");
//!     // OUT_DIR/attitude_f32.h and attitude_f32.c, symbols attitude_f32_…
//!     let files = kirchhoff_codegen::build::run_c(&set, &[Precision::F32]);
//!     println!("cargo::warning=wrote {}", files[0].display());
//! }
//! ```

use crate::declarations::Declarations;
use crate::emit::Precision;
use crate::error::Error;
use crate::export::{export_c, generate};
use crate::function::Function;
use std::path::{Path, PathBuf};

fn out_dir(file: &str) -> Result<PathBuf, Error> {
    std::env::var_os("OUT_DIR")
        .map(PathBuf::from)
        .ok_or_else(|| Error::Io {
            path: file.into(),
            message: "OUT_DIR is not set (call this from a build script)".into(),
        })
}

/// Writes `text` to `path` unless it already holds it (so that cargo does not rebuild).
fn write_if_changed(path: &Path, text: &str) -> Result<(), Error> {
    if std::fs::read_to_string(path).ok().as_deref() != Some(text) {
        std::fs::write(path, text).map_err(|e| Error::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
    }
    Ok(())
}

/// Generates `functions` in `f64` and `f32` into `$OUT_DIR/file` (written only if it
/// changed), and returns its path.
///
/// # Errors
///
/// [`Error`] when a function cannot be generated (it names the function and the argument), or when
/// the file cannot be written (`OUT_DIR` unset, a failed write).
pub fn write(file: &str, functions: &[Function]) -> Result<PathBuf, Error> {
    let code = generate(functions, &[Precision::F64, Precision::F32])?;
    let path = out_dir(file)?.join(file);
    write_if_changed(&path, &code)?;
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

/// Writes the C99 header and source of `set` in each precision into `$OUT_DIR`
/// (`{name}_f64.h`, `{name}_f64.c`, …, written only if they changed); returns their paths,
/// header then source for each precision.
///
/// # Errors
///
/// [`Error`] when a function cannot be generated, the set's name is invalid, or a file cannot be
/// written.
pub fn write_c(set: &Declarations, precisions: &[Precision]) -> Result<Vec<PathBuf>, Error> {
    write_c_in(&out_dir(set.name())?, set, precisions)
}

/// [`write_c`] into another folder (an embedded project's source tree).
///
/// # Errors
///
/// [`Error`] when a function cannot be generated, the set's name is invalid, or a file cannot be
/// written in `dir`.
pub fn write_c_in(
    dir: &Path,
    set: &Declarations,
    precisions: &[Precision],
) -> Result<Vec<PathBuf>, Error> {
    let mut paths = Vec::new();
    for &p in precisions {
        let (h, c) = export_c(set, p)?;
        let stem = set.file_stem(p);
        for (ext, text) in [("h", h), ("c", c)] {
            let path = dir.join(format!("{stem}.{ext}"));
            write_if_changed(&path, &text)?;
            paths.push(path);
        }
    }
    Ok(paths)
}

/// [`write_c`] for a build script's `main`: on an error, prints it as a cargo error and exits
/// with failure; returns the paths written.
pub fn run_c(set: &Declarations, precisions: &[Precision]) -> Vec<PathBuf> {
    match write_c(set, precisions) {
        Ok(paths) => paths,
        Err(e) => {
            println!("cargo::error=kirchhoff-codegen: {e}");
            std::process::exit(1);
        }
    }
}
