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
//!   Ad, ad, Ad\*, ad\*, Jacobians), named after Solà et al., "A micro Lie theory";
//!   [`JacobianDerivative`], the derivative of `J_l`, from which the cotangent groups' Jacobians
//!   are built.
//! * [`Twist`] and [`Momentum`]/[`Wrench`]: algebra and dual-algebra elements, distinct types
//!   with the pairing [`Momentum::pair`].
//! * [`SO2`], [`SE2`], [`SO3`], [`SE3`], and [`Cotangent`] of each ([`SO2Cotangent`],
//!   [`SE2Cotangent`], [`SO3Cotangent`], [`SE3Cotangent`]).
//!
//! Conventions (rotation first): `u = (ω, v)`, `P = (π, p)`,
//! `Ad_(R,x) = [[R, 0], [x^× R, R]]`, `ad_(ω,v) = [[ω^×, 0], [v^×, ω^×]]`,
//! `Ad* = Adᵀ`, `ad* = adᵀ`.
//!
//! ```
//! use kirchhoff_lie::nalgebra::Vector3;
//! use kirchhoff_lie::{LieGroup, LieJacobians, Momentum, SE3, SO3, Twist};
//!
//! // a pose from a twist (rotation first), and one from a rotation and a translation
//! let g: SE3<f64> = SE3::exp(&Twist::join(Vector3::new(0.3, -0.2, 1.1), Vector3::new(1.0, 2.0, 0.5)));
//! let h = SE3::new(SO3::exp(&Twist(Vector3::new(0.0, 0.0, 3.0))), Vector3::x());
//! // compose, invert, log: exp(log(g)) = g
//! let e = g.compose(&h).compose(&h.inverse());
//! assert!((e.log().0 - g.log().0).norm() < 1e-12);
//! // twists and momenta are distinct types; the pairing ⟨P, u⟩ is invariant: ⟨Ad*_g P, u⟩ = ⟨P, Ad_g u⟩
//! let u = Twist::join(Vector3::new(0.1, 0.2, 0.3), Vector3::new(-1.0, 0.5, 2.0));
//! let p = Momentum::join(Vector3::new(2.0, -1.0, 0.5), Vector3::new(0.3, 0.3, -4.0));
//! assert!((g.coadjoint(&p).pair(&u) - p.pair(&g.adjoint(&u))).abs() < 1e-12);
//! // the right Jacobian of exp: exp(ξ + δ) ≈ exp(ξ) exp(J_r(ξ) δ)
//! let jr = SE3::<f64>::right_jacobian(&u);
//! assert!(jr.iter().all(|x| x.is_finite()));
//! ```
//!
//! `#![no_std]`, no allocation.
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]
#![forbid(unsafe_code)]

pub mod algebra;
pub mod convert;
pub mod cotangent;
pub mod dual;
pub mod error;
pub mod euler;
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
pub use euler::{EulerSequence, EulerSequenceError};
pub use group::{InvariantForm, JacobianDerivative, LieGroup, LieJacobians, Renormalize};
pub use lanes::{Lanes, Pack};
pub use nalgebra;
pub use scalar::{Real, Scalar};
pub use se2::SE2;
pub use se3::SE3;
pub use so2::SO2;
pub use so3::{SO3, quaternion_exp, quaternion_log, quaternion_mul, quaternion_mul_conj};
