//! Generates the attitude law declared in `src/attitude.rs` and the pointing step of
//! `src/pointing.rs` into `OUT_DIR/attitude.rs`, and as C99 into `OUT_DIR/attitude_f32.h` and
//! `.c` and `attitude_f64.h` and `.c`.
#[path = "src/attitude.rs"]
mod attitude;
#[path = "src/pointing.rs"]
mod pointing;

fn main() {
    // a body over Scalar (the attitude law) and one over Real (the pointing step)
    let functions = || {
        let mut f = attitude::functions();
        f.extend(pointing::functions());
        f
    };
    kirchhoff_codegen::build::run("attitude.rs", &functions());
    // the same functions as C99 for C or C++ firmware: OUT_DIR/attitude_f32.h and .c (and the
    // f64 ones), linked with -lm where a function calls math.h
    let set = kirchhoff_codegen::Declarations::new("attitude", functions())
        .origin("kirchhoff-codegen-example, src/attitude.rs")
        .regenerate("cargo build -p kirchhoff-codegen-example");
    kirchhoff_codegen::build::run_c(
        &set,
        &[
            kirchhoff_codegen::Precision::F32,
            kirchhoff_codegen::Precision::F64,
        ],
    );
    println!("cargo::rerun-if-changed=src/attitude.rs");
    println!("cargo::rerun-if-changed=src/pointing.rs");
}
