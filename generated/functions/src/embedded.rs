//! The generated code on a microcontroller: builds the firmware of `generated/firmware` for a
//! Cortex-M4F (`thumbv7em-none-eabihf`), runs it on QEMU's `mps2-an386`, and reads what it
//! printed (every generated function's outputs on the paper's scenario, in f32 and f64, the
//! generic f32 tracker's, the stack each call used) and the flash size of each function from
//! the ELF's symbols. `cargo run -p kirchhoff-generated-functions -- footprint` prints [`footprint_table`];
//! the test `generated/tests/generated/embedded.rs` checks the values against the host.
//!
//! Needs the target (`rustup target add thumbv7em-none-eabihf`), the emulator (Debian's
//! `qemu-system-arm`) and `llvm-nm` (`rustup component add llvm-tools`): each missing one is an
//! error that says how to install it, never a skipped measurement.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

/// The target triple.
pub const TARGET: &str = "thumbv7em-none-eabihf";

/// What the firmware printed.
#[derive(Clone, Debug, Default)]
pub struct Report {
    /// `(precision, function, case, output bits)` of every generated function (f32 bits in the
    /// low 32 bits).
    pub values: Vec<(String, String, usize, Vec<u64>)>,
    /// `(case, bits)` of the generic f32 `Tracker::wrench`.
    pub generic: Vec<(usize, Vec<u32>)>,
    /// `(precision, function, bytes)`: the stack each call used.
    pub stack: Vec<(String, String, usize)>,
}

impl Report {
    /// The bits a function printed for a case.
    pub fn value(&self, precision: &str, function: &str, case: usize) -> Option<&[u64]> {
        self.values
            .iter()
            .find(|(p, f, c, _)| p == precision && f == function && *c == case)
            .map(|v| v.3.as_slice())
    }
}

fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("generated/functions/ is in the repository")
        .to_path_buf()
}

/// The firmware's folder.
pub fn firmware_dir() -> PathBuf {
    repository().join("generated/firmware")
}

/// Builds the firmware (release, LTO) into `target/firmware`; returns the ELF's path.
///
/// # Errors
///
/// The command that installs what is missing (the target, `llvm-tools`), or the build's own error.
pub fn build_firmware() -> Result<PathBuf, String> {
    let target_dir = repository().join("target/firmware");
    let out = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
        .current_dir(firmware_dir())
        .args([
            "build",
            "--release",
            "--locked",
            "--target",
            TARGET,
            "--target-dir",
        ])
        .arg(&target_dir)
        .output()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !out.status.success() {
        let err = String::from_utf8_lossy(&out.stderr);
        let hint = if err.contains("target may not be installed")
            || err.contains("can't find crate for `core`")
        {
            format!("\nthe target is missing: rustup target add {TARGET}")
        } else {
            String::new()
        };
        return Err(format!("the firmware does not build:\n{err}{hint}"));
    }
    Ok(target_dir.join(TARGET).join("release/kirchhoff-firmware"))
}

/// Runs the firmware on `qemu-system-arm -machine mps2-an386` (at most `timeout`) and parses
/// its output; an error if the emulator is missing, the firmware fails or prints something
/// unexpected.
///
/// # Errors
///
/// The command that installs `qemu-system-arm` when it cannot run, or what went wrong: a timeout, a
/// failed exit, output that does not parse.
pub fn run_firmware(elf: &Path, timeout: Duration) -> Result<Report, String> {
    let mut child = Command::new("qemu-system-arm")
        .args([
            "-cpu",
            "cortex-m4",
            "-machine",
            "mps2-an386",
            "-nographic",
            "-monitor",
            "none",
            "-serial",
            "none",
            "-semihosting-config",
            "enable=on,target=native",
            "-kernel",
        ])
        .arg(elf)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .map_err(|e| {
            format!("cannot run qemu-system-arm ({e}): install it with `apt-get install qemu-system-arm`")
        })?;
    let start = std::time::Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(_)) => break,
            Ok(None) if start.elapsed() > timeout => {
                let _ = child.kill();
                return Err(format!("the firmware did not finish within {timeout:?}"));
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(20)),
            Err(e) => return Err(format!("waiting for qemu: {e}")),
        }
    }
    let out = child
        .wait_with_output()
        .map_err(|e| format!("reading qemu's output: {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() {
        return Err(format!(
            "the firmware failed ({}):\n{text}{}",
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    parse(&text)
}

fn parse(text: &str) -> Result<Report, String> {
    let mut r = Report::default();
    let mut done = false;
    let bad = |l: &str| format!("unexpected firmware output: {l:?}");
    let hex = |w: &str| u64::from_str_radix(w, 16).map_err(|_| bad(w));
    for line in text.lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        match w.as_slice() {
            ["value", p, f, case, bits @ ..] => r.values.push((
                p.to_string(),
                f.to_string(),
                case.parse().map_err(|_| bad(line))?,
                bits.iter().map(|b| hex(b)).collect::<Result<_, _>>()?,
            )),
            ["generic", "f32", "control_law", case, bits @ ..] => r.generic.push((
                case.parse().map_err(|_| bad(line))?,
                bits.iter()
                    .map(|b| hex(b).map(|v| v as u32))
                    .collect::<Result<_, _>>()?,
            )),
            ["stack", p, f, n] => r.stack.push((
                p.to_string(),
                f.to_string(),
                n.parse().map_err(|_| bad(line))?,
            )),
            ["done"] => done = true,
            [] => {}
            _ => return Err(bad(line)),
        }
    }
    if !done {
        return Err(format!("the firmware did not finish:\n{text}"));
    }
    Ok(r)
}

/// `llvm-nm` of the toolchain (`rustup component add llvm-tools`).
fn llvm_nm() -> Result<PathBuf, String> {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let sysroot = Command::new(&rustc)
        .args(["--print", "sysroot"])
        .output()
        .map_err(|e| format!("cannot run {rustc}: {e}"))?;
    let host = Command::new(&rustc)
        .args(["-vV"])
        .output()
        .map_err(|e| format!("cannot run {rustc}: {e}"))?;
    let host = String::from_utf8_lossy(&host.stdout)
        .lines()
        .find_map(|l| l.strip_prefix("host: ").map(str::to_string))
        .ok_or("rustc -vV names no host")?;
    let nm = PathBuf::from(String::from_utf8_lossy(&sysroot.stdout).trim())
        .join("lib/rustlib")
        .join(host)
        .join("bin/llvm-nm");
    if nm.exists() {
        Ok(nm)
    } else {
        Err(format!(
            "{} is missing: rustup component add llvm-tools",
            nm.display()
        ))
    }
}

/// Symbol sizes of the ELF: `(demangled name without hash, bytes)`.
fn symbols(elf: &Path) -> Result<Vec<(String, usize)>, String> {
    let out = Command::new(llvm_nm()?)
        .args(["-S", "-C", "--defined-only"])
        .arg(elf)
        .output()
        .map_err(|e| format!("cannot run llvm-nm: {e}"))?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    Ok(String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| {
            let mut w = l.splitn(4, ' ');
            let (_, size, _, name) = (w.next()?, w.next()?, w.next()?, w.next()?);
            let name = match name.rsplit_once("::h") {
                Some((n, h)) if h.len() == 16 => n,
                _ => name,
            };
            Some((name.to_string(), usize::from_str_radix(size, 16).ok()?))
        })
        .collect())
}

/// The flash bytes of a generated function: its out-of-line wrapper `footprint_<p>_<f>` (into
/// which the function is usually inlined) and the generated function itself where it stayed
/// out of line (`kirchhoff_generated::<p>::<f>`, and `<f>_positional`). Shared runtime code
/// (the soft-float routines of f64 on this FPU, `memcpy`) is not included: see
/// [`runtime_bytes`].
pub fn flash_bytes(symbols: &[(String, usize)], precision: &str, function: &str) -> usize {
    let names = [
        format!("footprint_{precision}_{function}"),
        format!("kirchhoff_generated::{precision}::{function}"),
        format!("kirchhoff_generated::{precision}::{function}_positional"),
    ];
    symbols
        .iter()
        .filter(|(n, _)| names.contains(n))
        .map(|(_, s)| *s)
        .sum()
}

/// The bytes of the shared soft-float routines in the image (`compiler_builtins::float`: the
/// Cortex-M4F's FPU is single precision, so f64 arithmetic calls them).
pub fn runtime_bytes(symbols: &[(String, usize)]) -> usize {
    symbols
        .iter()
        .filter(|(n, _)| n.starts_with("compiler_builtins::float::"))
        .map(|(_, s)| *s)
        .sum()
}

/// The footprint table (`cargo run -p kirchhoff-generated-functions -- footprint` prints it; the README
/// quotes it): operations, and flash and stack bytes of every generated function in f32 and
/// f64 on the Cortex-M4F. Builds and runs the firmware.
///
/// # Errors
///
/// What [`build_firmware`] and [`run_firmware`] return when the firmware cannot be built or run.
pub fn footprint_table() -> Result<String, String> {
    let elf = build_firmware()?;
    let report = run_firmware(&elf, Duration::from_secs(120))?;
    let syms = symbols(&elf)?;
    let traced = kirchhoff_codegen::trace_all(&crate::all()).map_err(|e| e.to_string())?;
    let mut s = format!(
        "{:<24} {:>5} {:>10} {:>10} {:>10} {:>10}\n",
        "function", "ops", "f32 flash", "f32 stack", "f64 flash", "f64 stack"
    );
    for t in &traced {
        let stack = |p: &str| {
            report
                .stack
                .iter()
                .find(|(q, f, _)| q == p && *f == t.name)
                .map(|s| s.2)
                .ok_or_else(|| format!("no stack measurement of {p} {}", t.name))
        };
        s.push_str(&format!(
            "{:<24} {:>5} {:>10} {:>10} {:>10} {:>10}\n",
            t.name,
            t.ops().total(),
            flash_bytes(&syms, "f32", &t.name),
            stack("f32")?,
            flash_bytes(&syms, "f64", &t.name),
            stack("f64")?,
        ));
    }
    s.push_str(&format!(
        "shared f64 soft-float routines: {} bytes\n",
        runtime_bytes(&syms)
    ));
    Ok(s)
}
