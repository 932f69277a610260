//! How the command fails: the exit code of each kind of failure ([`Code`]), the error a run
//! returns ([`RunError`]), and the writes whose failure is one.

use std::io::Write;
use std::path::Path;

/// The exit code of each kind of failure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Code {
    /// The run stopped before its horizon; what it computed was written, marked incomplete.
    Stopped = 1,
    /// Invalid arguments or configuration: nothing written.
    Invalid = 2,
    /// The output could not be written: the previous results are intact.
    Io = 3,
    /// Another run holds the output folder's lock.
    Busy = 4,
}

/// A failed run: what to print and the exit code.
#[derive(Debug)]
pub struct RunError {
    /// The exit code.
    pub code: Code,
    /// The message for stderr.
    pub message: String,
}

impl RunError {
    /// An error with its code.
    pub fn new(code: Code, message: impl Into<String>) -> Self {
        Self {
            code,
            message: message.into(),
        }
    }
}

/// Prints to stdout, reporting a closed or full stdout as an error instead of panicking.
pub fn print_stdout(text: &str) -> Result<(), RunError> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| RunError::new(Code::Io, format!("cannot write to stdout: {e}")))
}

pub fn io_err(what: &str, path: &Path, e: impl std::fmt::Display) -> RunError {
    RunError::new(Code::Io, format!("cannot {what} {}: {e}", path.display()))
}
