//! Generates the attitude law declared in `src/attitude.rs` into `OUT_DIR/attitude.rs`, and as
//! C99 into `OUT_DIR/attitude_f32.h` and `.c`.
#[path = "src/attitude.rs"]
mod attitude;

fn main() {
    kirchhoff_codegen::build::run("attitude.rs", &attitude::functions());
    // the same functions as C99 for C or C++ firmware: OUT_DIR/attitude_f32.h and .c
    let set = kirchhoff_codegen::Declarations::new("attitude", attitude::functions())
        .origin("kirchhoff-codegen-example, src/attitude.rs")
        .regenerate("cargo build -p kirchhoff-codegen-example");
    kirchhoff_codegen::build::run_c(&set, &[kirchhoff_codegen::Precision::F32]);
    println!("cargo::rerun-if-changed=src/attitude.rs");
}
