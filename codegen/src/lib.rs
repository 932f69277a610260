//! # kirchhoff-codegen
//!
//! Generates unrolled, allocation-free Rust and C from generic Rust: any function written over
//! the library's [`Scalar`] — a controller, its Jacobian, a Lyapunov function, an observer —
//! on the library's types. A function is declared by its typed arguments
//! ([`arguments!`]), a body generic over the scalar ([`Body`]) and the outputs and Jacobians
//! wanted ([`Function`]); [`build::run`] generates it from a build script as Rust
//! ([`build::run_c`] as C99, for a named set of functions, [`Declarations`]). The repository's
//! `docs/generator.md` walks through a complete example crate.
//!
//! * [`function`]: the declaration API, tracing and generation-time errors ([`Error`]);
//! * [`kinds`]: what an argument can be and how it is stored and perturbed;
//! * [`expr`]: the symbolic scalar, a hash-consed DAG with simplification on construction
//!   (constant folding, identities, negation folding), factoring of common scalar factors,
//!   symbolic differentiation;
//! * [`emit`]: dead-code elimination, shared subexpressions bound once, operation counts, Rust
//!   emission through `quote`, `syn` and `prettyplease`; [`emit_c`]: the same graphs as C99,
//!   the same operations in the same order;
//! * [`build`]: the build-script helper.
//!
//! The crate depends on `kirchhoff-lie` alone: the functions it generates are the user's. The
//! paper's own (what `kirchhoff-generated` compiles) are declared in
//! `kirchhoff-generated-functions`, whose `kirchhoff-generate` command prints their operation
//! counts (`ops`), their source (`print`), standalone files (`export`, `--lang c` for C) and their
//! footprint on a Cortex-M4F (`footprint`).
//!
//! ```
//! use kirchhoff_codegen::types::*;
//! use kirchhoff_codegen::{Body, Function, Precision, Scalar, arguments};
//!
//! arguments! {
//!     /// A spring-damper's inputs.
//!     pub struct SpringArgs {
//!         /// Position (m).
//!         x: Vector3,
//!         /// Velocity (m/s).
//!         v: Vector3,
//!         /// Stiffness (N/m).
//!         k: Scalar,
//!     }
//! }
//! /// `f = -k x - v / 2`.
//! struct Spring;
//! impl Body for Spring {
//!     type Args<S: Scalar> = SpringArgs<S>;
//!     type Output<S: Scalar> = Vector3<S>;
//!     fn eval<S: Scalar>(a: &SpringArgs<S>) -> Vector3<S> {
//!         // constants as S::from_f64 or S::half(); a scalar multiplies on the right
//!         -(a.x * a.k) - a.v * S::half()
//!     }
//! }
//! let f = Function::new::<Spring>("spring", "The spring-damper force.").jacobian(&["x", "v"]);
//! let rust = kirchhoff_codegen::generate(&[f], &[Precision::F32]).unwrap();
//! assert!(rust.contains("pub fn spring("));
//! ```

pub mod args;
pub mod build;
pub mod declarations;
pub mod emit;
pub mod emit_c;
pub mod error;
pub mod export;
pub mod expr;
pub mod expr32;
pub mod function;
pub mod kinds;
pub mod ops;
pub mod precision;
pub mod schedule;
pub mod trace;

pub use args::{ArgsInfo, Arguments, FieldInfo, PerturbArguments, StoreArguments};
pub use declarations::Declarations;
pub use emit::Precision;
pub use error::Error;
pub use export::{export, export_c, generate, ops_table, trace_all};
pub use expr::{Expr, Graph};
pub use function::{Affine, Body, Function, RealBody};
pub use kinds::{Kind, Output, Outputs, Perturb, QuatRotation, Shape, Store};
pub use kirchhoff_lie;
pub use kirchhoff_lie::{Real, Scalar};
pub use ops::OpCount;
pub use schedule::{Path, Paths};
pub use trace::Traced;

/// The types an [`arguments!`] struct's fields and a body's output can have, to import with
/// `use kirchhoff_codegen::types::*`.
pub mod types {
    pub use crate::kinds::QuatRotation;
    pub use kirchhoff_lie::nalgebra::{
        Matrix2, Matrix2x3, Matrix3, Matrix3x2, Matrix4, Matrix6, SMatrix, SVector, Vector1,
        Vector2, Vector3, Vector4, Vector6,
    };
    pub use kirchhoff_lie::{
        Cotangent, Momentum, SE2, SE2Cotangent, SE3, SE3Cotangent, SO2, SO2Cotangent, SO3,
        SO3Cotangent, Twist, Wrench,
    };
}
