//! `kirchhoff-generate`: `ops` prints every generated function's operation count; `export` writes
//! standalone `.rs` files for an embedded project.

use clap::{Parser, Subcommand, ValueEnum};
use kirchhoff_codegen::Precision;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "kirchhoff-generate",
    version,
    about = "Generate allocation-free controller and Jacobian code"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum Scalar {
    F32,
    F64,
}

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Lang {
    Rust,
    C,
}

#[derive(Subcommand)]
enum Command {
    /// Print the operation count of every generated function.
    Ops,
    /// Build the Cortex-M4F firmware, run it on QEMU (mps2-an386) and print every function's
    /// flash and stack bytes in f32 and f64 (needs the thumbv7em-none-eabihf target,
    /// qemu-system-arm and llvm-tools).
    Footprint,
    /// Print the generated source (the code `kirchhoff-generated` compiles) to standard output.
    Print {
        /// The scalar type.
        #[arg(long, value_enum, default_value = "f64")]
        scalar: Scalar,
    },
    /// Write `kirchhoff_generated_<scalar>.rs` (no dependencies, `no_std`), or with `--lang c`
    /// the C99 header and source `kirchhoff_generated_<scalar>.h`/`.c`, into a directory.
    Export {
        /// The scalar type.
        #[arg(long, value_enum, default_value = "f64")]
        scalar: Scalar,
        /// The language.
        #[arg(long, value_enum, default_value = "rust")]
        lang: Lang,
        /// The output directory (created if missing).
        #[arg(long)]
        out: PathBuf,
    },
}

fn precision(s: Scalar) -> Precision {
    match s {
        Scalar::F32 => Precision::F32,
        Scalar::F64 => Precision::F64,
    }
}

fn fail(e: kirchhoff_codegen::Error) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::FAILURE
}

fn main() -> ExitCode {
    let functions = kirchhoff_generated_functions::all();
    match Cli::parse().command {
        Command::Ops => match kirchhoff_codegen::ops_table(&functions) {
            Ok(t) => {
                print!("{t}");
                ExitCode::SUCCESS
            }
            Err(e) => fail(e),
        },
        Command::Footprint => match kirchhoff_generated_functions::embedded::footprint_table() {
            Ok(t) => {
                print!("{t}");
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::FAILURE
            }
        },
        Command::Print { scalar } => {
            match kirchhoff_codegen::generate(&functions, &[precision(scalar)]) {
                Ok(code) => {
                    // a closed pipe (`| head`) is not an error
                    let _ = std::io::Write::write_all(&mut std::io::stdout(), code.as_bytes());
                    ExitCode::SUCCESS
                }
                Err(e) => fail(e),
            }
        }
        Command::Export { scalar, lang, out } => {
            let p = precision(scalar);
            let set = kirchhoff_generated_functions::declarations();
            let stem = set.file_stem(p);
            let files = match lang {
                Lang::Rust => match kirchhoff_codegen::export(&set, p) {
                    Ok(c) => vec![(format!("{stem}.rs"), c)],
                    Err(e) => return fail(e),
                },
                Lang::C => match kirchhoff_codegen::export_c(&set, p) {
                    Ok((h, c)) => vec![(format!("{stem}.h"), h), (format!("{stem}.c"), c)],
                    Err(e) => return fail(e),
                },
            };
            if let Err(e) = std::fs::create_dir_all(&out) {
                eprintln!("error: cannot create {}: {e}", out.display());
                return ExitCode::FAILURE;
            }
            for (name, text) in files {
                let path = out.join(name);
                if let Err(e) = std::fs::write(&path, text) {
                    eprintln!("error: cannot write {}: {e}", path.display());
                    return ExitCode::FAILURE;
                }
                println!("wrote {}", path.display());
            }
            ExitCode::SUCCESS
        }
    }
}
