//! Generates the attitude law declared in `src/attitude.rs` into `OUT_DIR/attitude.rs`.
#[path = "src/attitude.rs"]
mod attitude;

fn main() {
    kirchhoff_codegen::build::run("attitude.rs", &attitude::functions());
    println!("cargo::rerun-if-changed=src/attitude.rs");
}
