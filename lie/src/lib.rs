//! # kirchhoff-lie
//!
//! Lie groups for geometric control, generic over the scalar: SO(2), SE(2), SO(3), SE(3), and the semidirect
//! cotangent group `G ⋉ g*` of any of them, the phase space on which the right-invariant
//! tracking error of Hampsey, van Goor, Banavar and Mahony (IFAC 2026) is defined.
//!
//! * [`Scalar`] / [`Real`]: the scalar traits (`f64`, `f32`, [`Dual`], and downstream exact and
//!   symbolic scalars). Group operations used by controllers are branch-free and need only
//!   [`Scalar`].
//! * [`LieGroup`], [`LieJacobians`]: the group interface (compose, inverse, exp, log, hat, vee,
//!   Ad, ad, Ad\*, ad\*, Jacobians), named after Solà et al., "A micro Lie theory".
//! * [`Twist`] and [`Momentum`]/[`Wrench`]: algebra and dual-algebra elements, distinct types
//!   with the pairing [`Momentum::pair`].
//! * [`SO2`], [`SE2`], [`SO3`], [`SE3`], and [`Cotangent`] of each ([`SO2Cotangent`],
//!   [`SE2Cotangent`], [`SO3Cotangent`], [`SE3Cotangent`]).
//!
//! Conventions (rotation first): `u = (ω, v)`, `P = (π, p)`,
//! `Ad_(R,x) = [[R, 0], [x^× R, R]]`, `ad_(ω,v) = [[ω^×, 0], [v^×, ω^×]]`,
//! `Ad* = Adᵀ`, `ad* = adᵀ`.
//!
//! `#![no_std]`, no allocation.
#![no_std]
#![forbid(unsafe_code)]

pub mod algebra;
pub mod convert;
pub mod cotangent;
pub mod dual;
pub mod error;
pub mod group;
pub mod lanes;
pub mod scalar;
pub mod se2;
pub mod se3;
pub mod series;
pub mod so2;
pub mod so3;
#[cfg(feature = "testing")]
pub mod testing;

/// `docs/adding-a-group.md`, whose examples run as doctests.
#[cfg(all(doctest, feature = "testing"))]
#[doc = include_str!("../../docs/adding-a-group.md")]
pub struct AddingAGroup;

pub use algebra::{Momentum, Twist, Wrench, skew, skew_part_vee, unskew};
pub use cotangent::{
    Cotangent, Dim, SE2Cotangent, SE3Cotangent, SO2Cotangent, SO3Cotangent, TwiceDim,
};
pub use dual::Dual;
pub use error::LieError;
pub use group::{LieGroup, LieJacobians};
pub use lanes::{Lanes, Pack};
pub use nalgebra;
pub use scalar::{Real, Scalar};
pub use se2::SE2;
pub use se3::SE3;
pub use so2::SO2;
pub use so3::{SO3, quaternion_mul_conj};
