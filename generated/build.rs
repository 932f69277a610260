//! Runs the generator: traces the generic controller of `kirchhoff-dynamics` and writes the
//! functions into `OUT_DIR/generated.rs`, included by `src/lib.rs`.

use kirchhoff_codegen::Precision;

fn main() {
    let code = match kirchhoff_codegen::generate(&[Precision::F64, Precision::F32]) {
        Ok(c) => c,
        Err(e) => {
            println!("cargo::error=generated code does not parse: {e}");
            return;
        }
    };
    let out = std::path::PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    if let Err(e) = std::fs::write(out.join("generated.rs"), code) {
        println!("cargo::error=cannot write generated.rs: {e}");
    }
    println!("cargo::rerun-if-changed=build.rs");
}
