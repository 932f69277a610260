//! # kirchhoff-generated-functions
//!
//! The functions `kirchhoff-generated` compiles, declared through `kirchhoff-codegen`'s public
//! API like any user's: the paper's SE(3) tracking law, Lyapunov function and closed loop with
//! their Jacobians (this file), and the planar vessel's law ([`planar`]); and what measures them
//! on a Cortex-M4F ([`embedded`]). The `kirchhoff-generate` command lists them (`ops`), prints
//! and exports them as Rust or C (`print`, `export`) and measures their flash and stack
//! (`footprint`).
//!
//! ```
//! let functions = kirchhoff_generated_functions::all();
//! assert!(functions.iter().any(|f| f.name() == "control_law"));
//! let table = kirchhoff_codegen::ops_table(&functions).unwrap();
//! assert!(table.starts_with("function"));
//! ```
//!
//! The SE(3) functions take the state in the coordinates `(R, x, π, p)`: the attitude as a unit
//! quaternion ([`QuatRotation`]: the value reads the quaternion, the Jacobian the matrix), the
//! position in the inertial frame. Their Jacobians are with respect to `(δθ, x, π, p)`, the
//! rotation perturbed on the right, `R exp(δθ^×)`. Two tested-equal forms are declared per
//! function ([`Function::jacobian_form`]): the value from `Q_E` by the quaternion product
//! ([`se3::error_pose`], cheapest to evaluate), the Jacobian from the form with body-frame
//! gains ([`se3_body_frame_law`], cheapest to differentiate); since the law is affine in
//! `(x, π, p)`, its value next to the Jacobian is recomposed from it ([`Function::affine`]).

pub mod embedded;
pub mod planar;
pub mod promises;

use kirchhoff_codegen::types::{
    Matrix3, Matrix6, QuatRotation, SE3, SE3Cotangent, SVector, Vector3,
};
use kirchhoff_codegen::{Affine, Body, Function, arguments};
use kirchhoff_dynamics::controller::{SE3Tracker, Tracker};
use kirchhoff_dynamics::equal_forms::se3_body_frame_law;
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::model::LiePoisson;
use kirchhoff_dynamics::tracking_error::{Desired, se3};
use kirchhoff_lie::{LieGroup, Momentum, Scalar, Wrench};

arguments! {
    /// The arguments of the SE(3) tracking law: the state `(R, x, π, p)`, the desired state and
    /// feed-forward, the inverse inertia and the gains.
    pub struct TrackingArgs {
        /// Attitude `R` (body to inertial).
        q: QuatRotation,
        /// Position `x` (inertial, m).
        x: Vector3,
        /// Angular momentum `π` (body).
        pi: Vector3,
        /// Linear momentum `p` (body).
        p: Vector3,
        /// Desired attitude `R_d`.
        q_d: QuatRotation,
        /// Desired position `x_d`.
        x_d: Vector3,
        /// Desired angular momentum `π_d`.
        pi_d: Vector3,
        /// Desired linear momentum `p_d`.
        p_d: Vector3,
        /// Feed-forward torque `τ_d` (`W_d = Ṗ_d - ad*_{U_d} P_d`, rotation part).
        tau_d: Vector3,
        /// Feed-forward force `f_d`.
        f_d: Vector3,
        /// Inverse inertia `𝕀⁻¹` (rotation first; symmetric positive definite).
        i_inv: Matrix6,
        /// Diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks).
        k_rp: Vector3,
        /// `K^R_d` (symmetric positive definite).
        k_rd: Matrix3,
        /// `K^x_p` (symmetric positive definite).
        k_xp: Matrix3,
        /// `K^x_d` (symmetric positive definite).
        k_xd: Matrix3,
    }
}

arguments! {
    /// The arguments of the SE(3) Lyapunov function: the state, the desired state, the inverse
    /// inertia and the stiffnesses.
    pub struct LyapunovArgs {
        /// Attitude `R` (body to inertial).
        q: QuatRotation,
        /// Position `x` (inertial, m).
        x: Vector3,
        /// Angular momentum `π` (body).
        pi: Vector3,
        /// Linear momentum `p` (body).
        p: Vector3,
        /// Desired attitude `R_d`.
        q_d: QuatRotation,
        /// Desired position `x_d`.
        x_d: Vector3,
        /// Desired angular momentum `π_d`.
        pi_d: Vector3,
        /// Desired linear momentum `p_d`.
        p_d: Vector3,
        /// Inverse inertia `𝕀⁻¹` (rotation first; symmetric positive definite).
        i_inv: Matrix6,
        /// Diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`).
        k_rp: Vector3,
        /// `K^x_p` (symmetric positive definite).
        k_xp: Matrix3,
    }
}

/// The library values of an argument struct: state, desired sample and tracker.
struct Values<S: Scalar> {
    x: SE3Cotangent<S>,
    d: Desired<SE3<S>, 6>,
    tracker: SE3Tracker<S>,
}

#[allow(clippy::too_many_arguments)]
fn values<S: Scalar>(
    q: &QuatRotation<S>,
    x: &Vector3<S>,
    pi: &Vector3<S>,
    p: &Vector3<S>,
    q_d: &QuatRotation<S>,
    x_d: &Vector3<S>,
    pi_d: &Vector3<S>,
    p_d: &Vector3<S>,
    w_d: Wrench<S, 6>,
    i_inv: &Matrix6<S>,
    gains: SE3Gains<S>,
) -> Values<S> {
    Values {
        x: SE3Cotangent::new(SE3::new(*q.so3(), *x), Momentum::join(*pi, *p)),
        d: Desired {
            q: SE3::new(*q_d.so3(), *x_d),
            p: Momentum::join(*pi_d, *p_d),
            w: w_d,
        },
        // the controller, the error and the Lyapunov function read only 𝕀⁻¹
        tracker: Tracker::new(
            Inertia::from_parts_unchecked(Matrix6::zeros(), *i_inv),
            gains,
        ),
    }
}

impl<S: Scalar> TrackingArgs<S> {
    fn values(&self) -> Values<S> {
        let gains = SE3Gains {
            k_rp: Matrix3::from_diagonal(&self.k_rp),
            k_rd: self.k_rd,
            k_xp: self.k_xp,
            k_xd: self.k_xd,
        };
        let w_d = Momentum::join(self.tau_d, self.f_d);
        values(
            &self.q,
            &self.x,
            &self.pi,
            &self.p,
            &self.q_d,
            &self.x_d,
            &self.pi_d,
            &self.p_d,
            w_d,
            &self.i_inv,
            gains,
        )
    }
    /// `Q_E = Q Q_d⁻¹` from the quaternion product.
    fn error_pose(&self) -> SE3<S> {
        let (q, q_d) = (self.q.quaternion(), self.q_d.quaternion());
        se3::error_pose(q, &self.x, q_d, &self.x_d)
    }
}

impl<S: Scalar> LyapunovArgs<S> {
    fn values(&self) -> Values<S> {
        let z = Matrix3::zeros();
        let gains = SE3Gains {
            k_rp: Matrix3::from_diagonal(&self.k_rp),
            k_rd: z,
            k_xp: self.k_xp,
            k_xd: z,
        };
        values(
            &self.q,
            &self.x,
            &self.pi,
            &self.p,
            &self.q_d,
            &self.x_d,
            &self.pi_d,
            &self.p_d,
            Momentum::zero(),
            &self.i_inv,
            gains,
        )
    }
}

/// `u = (τ, f)` with `Q_E` from the quaternion product ([`Tracker::wrench_with_error`]).
pub struct ControlLaw;
impl Body for ControlLaw {
    type Args<S: Scalar> = TrackingArgs<S>;
    type Output<S: Scalar> = Wrench<S, 6>;
    fn eval<S: Scalar>(a: &TrackingArgs<S>) -> Wrench<S, 6> {
        let v = a.values();
        v.tracker.wrench_with_error(&v.x, &v.d, &a.error_pose())
    }
}

/// `u = (τ, f)` in the form with body-frame gains ([`se3_body_frame_law`]): cheap to
/// differentiate, and affine in `(x, π, p)`.
pub struct ControlLawBodyFrame;
impl Body for ControlLawBodyFrame {
    type Args<S: Scalar> = TrackingArgs<S>;
    type Output<S: Scalar> = Wrench<S, 6>;
    fn eval<S: Scalar>(a: &TrackingArgs<S>) -> Wrench<S, 6> {
        let v = a.values();
        se3_body_frame_law(&v.x, &v.d, &v.tracker.inertia, &v.tracker.gains)
    }
}
impl Affine for ControlLawBodyFrame {
    /// Zero position and momentum error: `x⁰ = R R_dᵀ x_d` (the same nodes as `x_E = x - R b`
    /// in [`se3_body_frame_law`]), `P⁰ = P_d`.
    fn expansion_point<S: Scalar>(a: &TrackingArgs<S>) -> TrackingArgs<S> {
        let b = a.q_d.so3().matrix().tr_mul(&a.x_d);
        TrackingArgs {
            x: a.q.so3().matrix() * b,
            pi: a.pi_d,
            p: a.p_d,
            ..*a
        }
    }
}

/// `L_E` with `Q_E` from the quaternion product ([`Tracker::lyapunov_with_error`]).
pub struct Lyapunov;
impl Body for Lyapunov {
    type Args<S: Scalar> = LyapunovArgs<S>;
    type Output<S: Scalar> = S;
    fn eval<S: Scalar>(a: &LyapunovArgs<S>) -> S {
        let v = a.values();
        let q_e = se3::error_pose(a.q.quaternion(), &a.x, a.q_d.quaternion(), &a.x_d);
        v.tracker.lyapunov_with_error(&v.x, &v.d, &q_e)
    }
}

/// `L_E` with `Q_E = Q Q_d⁻¹` from the matrices (cheap to differentiate in `R`).
pub struct LyapunovMatrixForm;
impl Body for LyapunovMatrixForm {
    type Args<S: Scalar> = LyapunovArgs<S>;
    type Output<S: Scalar> = S;
    fn eval<S: Scalar>(a: &LyapunovArgs<S>) -> S {
        let v = a.values();
        v.tracker
            .lyapunov_with_error(&v.x, &v.d, &v.x.q.compose(&v.d.q.inverse()))
    }
}

/// `(ω, R v, π̇, ṗ)`: the ideal model's vector field (`eq:se3_dynamics`) under a wrench.
fn vector_field<S: Scalar>(v: &Values<S>, w: &Wrench<S, 6>) -> SVector<S, 12> {
    let plant = LiePoisson::<SE3<S>, 6>::new(v.tracker.inertia);
    let (u, pdot) = plant.lie_poisson(&v.x.p, w);
    let (om, vel) = u.split();
    let xdot = v.x.q.rotation.act(&vel);
    SVector::from_iterator(om.iter().chain(xdot.iter()).chain(pdot.0.iter()).copied())
}

/// The closed loop under [`ControlLaw`].
pub struct ClosedLoop;
impl Body for ClosedLoop {
    type Args<S: Scalar> = TrackingArgs<S>;
    type Output<S: Scalar> = SVector<S, 12>;
    fn eval<S: Scalar>(a: &TrackingArgs<S>) -> SVector<S, 12> {
        let v = a.values();
        vector_field(
            &v,
            &v.tracker.wrench_with_error(&v.x, &v.d, &a.error_pose()),
        )
    }
}

/// The closed loop under [`ControlLawBodyFrame`].
pub struct ClosedLoopBodyFrame;
impl Body for ClosedLoopBodyFrame {
    type Args<S: Scalar> = TrackingArgs<S>;
    type Output<S: Scalar> = SVector<S, 12>;
    fn eval<S: Scalar>(a: &TrackingArgs<S>) -> SVector<S, 12> {
        let v = a.values();
        let w = se3_body_frame_law(&v.x, &v.d, &v.tracker.inertia, &v.tracker.gains);
        vector_field(&v, &w)
    }
}

/// The state coordinates of the SE(3) Jacobians.
pub const STATE: [&str; 4] = ["q", "x", "pi", "p"];

/// The paper's SE(3) functions.
pub fn se3() -> Vec<Function> {
    vec![
        Function::new::<ControlLaw>(
            "control_law",
            "The tracking law `u = (τ, f)` (`eq:tau_input`, `eq:f_input`; the coordinate-free form \
             of `docs/math.md`, section 6) of the equivariant error (`eq:err_def`), with \
             `R_E = R(q ⊗ q_d⁻¹)` from the quaternion product and the shaped wrench taken in the \
             inertial frame.",
        )
        .positional()
        .lanes(&[2, 4, 8]),
        Function::new::<ControlLaw>(
            "control_law_jacobian",
            "The tracking law `u = (τ, f)` (`eq:tau_input`, `eq:f_input`) and its 6x12 Jacobian \
             with respect to `(δθ, x, π, p)`, the rotation perturbed on the right, `R exp(δθ^×)`, \
             traced from the form with body-frame gains.",
        )
        .jacobian(&STATE)
        .jacobian_form::<ControlLawBodyFrame>()
        .affine::<ControlLawBodyFrame>(&["x", "pi", "p"])
        .positional(),
        Function::new::<Lyapunov>(
            "lyapunov",
            "The Lyapunov function `L_E = H_E + ½ tr(K^R_p (I - R_E)) + ½ x_Eᵀ K^x_p x_E` (the \
             theorem's proof, with the halves of the corrected form; `eq:error_hamiltonian`), \
             evaluated as a sum of squares.",
        ),
        Function::new::<Lyapunov>(
            "lyapunov_gradient",
            "The Lyapunov function `L_E` and its gradient with respect to `(δθ, x, π, p)` (right \
             perturbation of `R`).",
        )
        .jacobian(&STATE)
        .jacobian_form::<LyapunovMatrixForm>(),
        Function::new::<ClosedLoop>(
            "closed_loop",
            "The closed-loop vector field `(ω, R v, π̇, ṗ)` of the ideal model (`eq:se3_dynamics`) \
             under the tracking law, at frozen desired state.",
        ),
        Function::new::<ClosedLoop>(
            "closed_loop_jacobian",
            "The closed-loop vector field `(ω, R v, π̇, ṗ)` and its 12x12 Jacobian with respect to \
             `(δθ, x, π, p)`: for implicit integration and linear stability analysis.",
        )
        .jacobian(&STATE)
        .jacobian_form::<ClosedLoopBodyFrame>(),
    ]
}

/// Every function `kirchhoff-generated` compiles: [`se3()`] and [`planar::all`].
pub fn all() -> Vec<Function> {
    let mut v = se3();
    v.extend(planar::all());
    v
}

/// The arguments of the SE(3) functions at a state, desired sample and controller (for tests
/// and benchmarks; `TrackingArgs::storage` gives the generated struct's entries).
pub fn tracking_args(
    x: &SE3Cotangent<f64>,
    d: &Desired<SE3<f64>, 6>,
    tracker: &SE3Tracker<f64>,
) -> TrackingArgs<f64> {
    let (pi, p) = x.p.split();
    let (pi_d, p_d) = d.p.split();
    let (tau_d, f_d) = d.w.split();
    let g = &tracker.gains;
    TrackingArgs {
        q: QuatRotation::from_so3(&x.q.rotation),
        x: x.q.translation,
        pi,
        p,
        q_d: QuatRotation::from_so3(&d.q.rotation),
        x_d: d.q.translation,
        pi_d,
        p_d,
        tau_d,
        f_d,
        i_inv: *tracker.inertia.inverse(),
        k_rp: g.k_rp.diagonal(),
        k_rd: g.k_rd,
        k_xp: g.k_xp,
        k_xd: g.k_xd,
    }
}

/// The Lyapunov arguments of the same values.
pub fn lyapunov_args(a: &TrackingArgs<f64>) -> LyapunovArgs<f64> {
    LyapunovArgs {
        q: a.q,
        x: a.x,
        pi: a.pi,
        p: a.p,
        q_d: a.q_d,
        x_d: a.x_d,
        pi_d: a.pi_d,
        p_d: a.p_d,
        i_inv: a.i_inv,
        k_rp: a.k_rp,
        k_xp: a.k_xp,
    }
}

/// The paper's functions as one named set: files `kirchhoff_generated_f64.rs`, `.h` and `.c`,
/// C symbols `kirchhoff_f64_…`.
pub fn declarations() -> kirchhoff_codegen::Declarations {
    kirchhoff_codegen::Declarations::new("kirchhoff_generated", all())
        .symbol_prefix_of("kirchhoff")
        .origin("kirchhoff_generated_functions::all() (generated/functions/src)")
        .regenerate("cargo run -p kirchhoff-generated-functions -- export (see --help)")
}

/// A state as dual constants, seeded along direction `j` of the SE(3) functions' coordinates
/// `(δθ, x, π, p)` (the generic code's dual-number Jacobians in tests and benchmarks): the one
/// of `kirchhoff-dynamics`.
pub use kirchhoff_dynamics::linearization::perturb;
