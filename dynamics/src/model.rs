//! Lie–Poisson mechanics on the phase space `G ⋉ g*`, and the Kirchhoff equations on SE(3).
//!
//! ```text
//! Q̇ = Q U^∧,   Ṗ = ad*_U P + W,   U = 𝕀⁻¹ P                              (eq:se3_dynamics)
//! Ṙ = R ω^×,  ẋ = R v,  π̇ = -ω × π - v × p + τ,  ṗ = -ω × p + f        (SE(3) components)
//! ```
//!
//! [`LiePoisson`] is the ideal model for any group (branch-free: it can be traced). [`Kirchhoff`]
//! adds optional terms to the SE(3) model that the paper's controller does not know about, to
//! study robustness: Wu's linear and quadratic damping, a constant current (entering the damping
//! through the relative velocity), a constant disturbance wrench given in the inertial frame, and
//! gravity and buoyancy with offset centres ([`Restoring`], the gradient of a potential).

use crate::inertia::Inertia;
use crate::restoring::Restoring;
use core::marker::PhantomData;
use kirchhoff_lie::nalgebra::Vector3;
use kirchhoff_lie::{
    Cotangent, LieGroup, Momentum, Real, SE2, SE3, SE3Cotangent, Scalar, Twist, Wrench,
};

/// A mechanical system with a wrench input: the left-trivialised velocity `U` (so `Q̇ = Q U^∧`)
/// and the momentum rate `Ṗ` at a state `(Q, P)` under input `W`.
pub trait Plant<G: LieGroup<N>, const N: usize> {
    /// `(U, Ṗ)` at `x = (Q, P)` under the body-frame wrench `w`.
    fn rates(
        &self,
        x: &Cotangent<G, N>,
        w: &Wrench<G::Scalar, N>,
    ) -> (Twist<G::Scalar, N>, Momentum<G::Scalar, N>);
    /// The inertia the system's kinetic energy is defined by.
    fn inertia(&self) -> &Inertia<G::Scalar, N>;
}

/// The ideal Lie–Poisson system `Ṗ = ad*_U P + W` on any group (`eq:se3_dynamics` for SE(3)).
#[derive(Clone, Copy, Debug)]
pub struct LiePoisson<G: LieGroup<N>, const N: usize> {
    /// The inertia.
    pub inertia: Inertia<G::Scalar, N>,
    group: PhantomData<G>,
}

impl<G: LieGroup<N>, const N: usize> LiePoisson<G, N> {
    /// The ideal system with inertia `𝕀`.
    pub fn new(inertia: Inertia<G::Scalar, N>) -> Self {
        Self {
            inertia,
            group: PhantomData,
        }
    }
    /// `(U, Ṗ) = (𝕀⁻¹P, ad*_U P + W)`.
    #[inline]
    pub fn lie_poisson(
        &self,
        p: &Momentum<G::Scalar, N>,
        w: &Wrench<G::Scalar, N>,
    ) -> (Twist<G::Scalar, N>, Momentum<G::Scalar, N>) {
        let u = self.inertia.velocity(p);
        (u, G::coad(&u, p) + *w)
    }
}

impl<G: LieGroup<N>, const N: usize> Plant<G, N> for LiePoisson<G, N> {
    #[inline]
    fn rates(
        &self,
        x: &Cotangent<G, N>,
        w: &Wrench<G::Scalar, N>,
    ) -> (Twist<G::Scalar, N>, Momentum<G::Scalar, N>) {
        self.lie_poisson(&x.p, w)
    }
    fn inertia(&self) -> &Inertia<G::Scalar, N> {
        &self.inertia
    }
}

/// Optional model terms beyond the ideal fluid (all zero by default). Coefficients are ordered
/// rotation first, like twists: `(K_p, M_q, N_r, X_u, Y_v, Z_w)`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        deny_unknown_fields,
        default,
        bound = "S: serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct ModelTerms<S: Scalar> {
    /// Linear damping `D_l`, wrench `-D_l ⊙ U_r` (N s/m and N m s).
    pub linear_damping: [S; 6],
    /// Quadratic damping `D_q`, wrench `-D_q ⊙ |U_r| ⊙ U_r` (N s²/m² and N m s²).
    pub quadratic_damping: [S; 6],
    /// A constant current in the inertial frame (m/s): damping acts on `U_r = (ω, v - Rᵀ v_c)`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::list"))]
    pub current: Vector3<S>,
    /// A constant disturbance force in the inertial frame, applied at the body origin (N).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::list"))]
    pub disturbance_force: Vector3<S>,
    /// A constant disturbance torque in the inertial frame (N m).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::list"))]
    pub disturbance_torque: Vector3<S>,
    /// Weight and buoyancy with their centres: the wrench `-∇V(Q)` (`eq:restoring`).
    pub restoring: Restoring<S>,
}

impl<S: Scalar> Default for ModelTerms<S> {
    fn default() -> Self {
        Self {
            linear_damping: [S::zero(); 6],
            quadratic_damping: [S::zero(); 6],
            current: Vector3::zeros(),
            disturbance_force: Vector3::zeros(),
            disturbance_torque: Vector3::zeros(),
            restoring: Restoring::default(),
        }
    }
}

impl<S: Real> ModelTerms<S> {
    /// Whether every term is zero (the paper's ideal-fluid model).
    pub fn is_zero(&self) -> bool {
        let z = S::zero();
        self.linear_damping
            .iter()
            .chain(&self.quadratic_damping)
            .all(|c| *c == z)
            && self.current == Vector3::zeros()
            && self.disturbance_force == Vector3::zeros()
            && self.disturbance_torque == Vector3::zeros()
            && self.restoring.is_zero()
    }

    /// The body-frame wrench of the extra terms at state `(Q, P)` with velocity `u`.
    pub fn wrench(&self, q: &SE3<S>, u: &Twist<S, 6>) -> Wrench<S, 6> {
        let r = q.rotation.matrix();
        let (w, v) = u.split();
        let ur = Twist::<S, 6>::join(w, v - r.tr_mul(&self.current));
        let damping = Wrench::<S, 6>::from_fn(|i| {
            let c = ur.get(i);
            -(self.linear_damping[i] + self.quadratic_damping[i] * c.abs()) * c
        });
        damping
            + Wrench::join(
                r.tr_mul(&self.disturbance_torque),
                r.tr_mul(&self.disturbance_force),
            )
            + self.restoring.wrench(q)
    }
}

/// The Kirchhoff equations of a rigid body in an ideal fluid (`eq:se3_dynamics`), with optional
/// [`ModelTerms`].
#[derive(Clone, Copy, Debug)]
pub struct Kirchhoff<S: Scalar> {
    /// The ideal part.
    pub ideal: LiePoisson<SE3<S>, 6>,
    /// Extra terms; `None` is the paper's ideal fluid.
    pub terms: Option<ModelTerms<S>>,
}

impl<S: Real> Kirchhoff<S> {
    /// The ideal-fluid model with inertia `𝕀`.
    pub fn ideal(inertia: Inertia<S, 6>) -> Self {
        Self {
            ideal: LiePoisson::new(inertia),
            terms: None,
        }
    }
}

impl<S: Real> Plant<SE3<S>, 6> for Kirchhoff<S> {
    #[inline]
    fn rates(&self, x: &SE3Cotangent<S>, w: &Wrench<S, 6>) -> (Twist<S, 6>, Momentum<S, 6>) {
        let (u, pdot) = self.ideal.lie_poisson(&x.p, w);
        match &self.terms {
            None => (u, pdot),
            Some(terms) => (u, pdot + terms.wrench(&x.q, &u)),
        }
    }
    fn inertia(&self) -> &Inertia<S, 6> {
        &self.ideal.inertia
    }
}

/// Optional terms of a planar vessel on SE(2) (all zero: an ideal fluid): a linear damping
/// matrix (vessel models identify coupled, non-symmetric ones), quadratic damping, a current and
/// a disturbance, rotation first like twists.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        deny_unknown_fields,
        bound = "S: serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct PlanarTerms<S: Scalar> {
    /// `D_l`, wrench `-D_l U_r` (`U_r` the velocity relative to the water). Its symmetric part
    /// must be positive semidefinite for the damping to dissipate.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::rows"))]
    pub linear_damping: kirchhoff_lie::nalgebra::Matrix3<S>,
    /// `D_q`, wrench `-D_q ⊙ |U_r| ⊙ U_r`.
    pub quadratic_damping: [S; 3],
    /// A constant current in the inertial frame (m/s): `U_r = (ω, v - Rᵀ v_c)`.
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::list"))]
    pub current: kirchhoff_lie::nalgebra::Vector2<S>,
    /// A constant disturbance force in the inertial frame (N).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_matrix::list"))]
    pub disturbance_force: kirchhoff_lie::nalgebra::Vector2<S>,
    /// A constant disturbance moment about the vertical (N m).
    pub disturbance_torque: S,
}

impl<S: Scalar> Default for PlanarTerms<S> {
    fn default() -> Self {
        use kirchhoff_lie::nalgebra::{Matrix3, Vector2};
        Self {
            linear_damping: Matrix3::zeros(),
            quadratic_damping: [S::zero(); 3],
            current: Vector2::zeros(),
            disturbance_force: Vector2::zeros(),
            disturbance_torque: S::zero(),
        }
    }
}

impl<S: Real> PlanarTerms<S> {
    /// Whether every term is zero (an ideal fluid).
    pub fn is_zero(&self) -> bool {
        *self == Self::default()
    }

    /// The body-frame wrench of the extra terms at configuration `q` with velocity `u`.
    pub fn wrench(&self, q: &SE2<S>, u: &Twist<S, 3>) -> Wrench<S, 3> {
        use kirchhoff_lie::nalgebra::Vector3;
        let c = q.rotation.act_inverse(&self.current);
        let ur = Twist(Vector3::new(u.0[0], u.0[1] - c[0], u.0[2] - c[1]));
        let lin = self.linear_damping * ur.0;
        let f = q.rotation.act_inverse(&self.disturbance_force);
        let disturbance = [self.disturbance_torque, f[0], f[1]];
        Wrench::from_fn(|i| {
            let r = ur.get(i);
            -lin[i] - self.quadratic_damping[i] * r.abs() * r + disturbance[i]
        })
    }
}

/// A planar vessel: the Lie–Poisson equations on SE(2) (surge, sway and yaw with added mass,
/// the Kirchhoff form of Fossen's 3-DOF model) with optional [`PlanarTerms`].
#[derive(Clone, Copy, Debug)]
pub struct PlanarVessel<S: Scalar> {
    /// The ideal part.
    pub ideal: LiePoisson<SE2<S>, 3>,
    /// Extra terms; `None` is an ideal fluid.
    pub terms: Option<PlanarTerms<S>>,
}

impl<S: Real> Plant<SE2<S>, 3> for PlanarVessel<S> {
    #[inline]
    fn rates(&self, x: &Cotangent<SE2<S>, 3>, w: &Wrench<S, 3>) -> (Twist<S, 3>, Momentum<S, 3>) {
        let (u, pdot) = self.ideal.lie_poisson(&x.p, w);
        match &self.terms {
            None => (u, pdot),
            Some(terms) => (u, pdot + terms.wrench(&x.q, &u)),
        }
    }
    fn inertia(&self) -> &Inertia<S, 3> {
        &self.ideal.inertia
    }
}
