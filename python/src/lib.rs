//! The Python package `kirchhoff`'s compiled module (`kirchhoff._kirchhoff`): thin wrappers over
//! the Rust crates, on numpy arrays. The package's docs are `python/README.md` and the
//! docstrings; the types are in `kirchhoff/_kirchhoff.pyi`.

// pyo3's `multiple-pymethods` expands a `cfg(target_os = "qnx")` that this toolchain does not list
#![allow(unexpected_cfgs)]

use pyo3::prelude::*;

mod batch;
mod control;
mod element;
mod env;
mod generated;
mod groups;
mod scenarios;

#[pymodule]
fn _kirchhoff(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    groups::register(m)?;
    control::register(m)?;
    scenarios::register(m)?;
    generated::register(m)?;
    env::register(m)?;
    Ok(())
}

#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;
