//! The crate needs nothing: no dependencies, `no_std`, no `alloc`, and the generated source uses
//! neither `std` nor indexing.

#[test]
fn crate_has_no_dependencies_and_is_no_std() {
    let manifest = include_str!("../../Cargo.toml");
    let deps = manifest
        .split("[dependencies]")
        .nth(1)
        .expect("a [dependencies] table")
        .split("\n[")
        .next()
        .unwrap();
    assert!(deps.trim().is_empty(), "runtime dependencies: {deps}");
    let lib = include_str!("../../src/lib.rs");
    assert!(lib.contains("#![no_std]") && lib.contains("#![forbid(unsafe_code)]"));
    assert!(!lib.contains("extern crate"));
}

#[test]
fn generated_source_uses_no_std_alloc_or_indexing() {
    let code = kirchhoff_codegen::generate(
        &kirchhoff_generated_functions::all(),
        &[
            kirchhoff_codegen::Precision::F64,
            kirchhoff_codegen::Precision::F32,
        ],
    )
    .unwrap();
    for forbidden in [
        "std::",
        "alloc",
        "extern crate",
        "Vec<",
        "vec!",
        "Box<",
        "unwrap",
        "panic",
        "unsafe",
        ".sqrt",
        "libm",
    ] {
        assert!(
            !code.contains(forbidden),
            "generated code contains {forbidden:?}"
        );
    }
    // no indexing expressions: inputs are destructured from arrays
    assert!(!code.contains("]["), "generated code indexes arrays");
    assert!(
        code.matches("pub fn control_law(").count() == 2 + 6,
        "f64 and f32 variants, and six lanes forms"
    );
}
