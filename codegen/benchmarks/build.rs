//! Generates the functions of `src/functions.rs` into `OUT_DIR/benchmarks.rs` (Rust, f64) and
//! `OUT_DIR/benchmarks_f64.h` and `.c` (C99, linked with -lm).
#[path = "src/functions.rs"]
mod functions;

fn main() {
    let out = std::path::PathBuf::from(std::env::var_os("OUT_DIR").expect("run by cargo"));
    let rust = kirchhoff_codegen::generate(
        &functions::functions(),
        &[kirchhoff_codegen::Precision::F64],
    )
    .unwrap_or_else(|e| panic!("{e}"));
    std::fs::write(out.join("benchmarks.rs"), rust).expect("OUT_DIR is writable");
    let set = kirchhoff_codegen::Declarations::new("benchmarks", functions::functions())
        .origin("kirchhoff-codegen-benchmarks, src/functions.rs")
        .regenerate("cargo build -p kirchhoff-codegen-benchmarks");
    kirchhoff_codegen::build::run_c(&set, &[kirchhoff_codegen::Precision::F64]);
    println!("cargo::rerun-if-changed=src/functions.rs");
}
