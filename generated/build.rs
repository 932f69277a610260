//! Runs the generator through its public build-script helper, exactly as any crate would: the
//! functions declared in `kirchhoff_generated_functions` (the paper's SE(3) functions and the
//! planar law) are written into `OUT_DIR/generated.rs`, included by `src/lib.rs`.

fn main() {
    kirchhoff_codegen::build::run("generated.rs", &kirchhoff_generated_functions::all());
    println!("cargo::rerun-if-changed=build.rs");
}
