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

/// Loads numpy's array API now, at import, rather than at the first array a call returns: the
/// numpy crate loads it lazily by running Python code (numpy's version check), and a Ctrl-C
/// arriving then would make it panic in the middle of a call. Here the imports fail as
/// imports do (`KeyboardInterrupt`), and a failure of the API itself is a `RuntimeError`.
fn load_numpy(py: Python<'_>) -> PyResult<()> {
    py.import("numpy")?;
    py.import("numpy.lib")?;
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        numpy::PyArray1::<f64>::zeros(py, 0, false);
    }))
    .map_err(|p| {
        pyo3::exceptions::PyRuntimeError::new_err(format!(
            "numpy's array API could not be loaded: {}",
            p.downcast_ref::<String>()
                .map_or("no message", String::as_str)
        ))
    })
}

#[pymodule]
fn _kirchhoff(m: &Bound<'_, PyModule>) -> PyResult<()> {
    load_numpy(m.py())?;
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
