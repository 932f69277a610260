//! SE(2), planar rigid motions `(R, x)`, with twists ordered `u = (ω, v)` (rotation first, as
//! for SE(3)): `ω` the yaw rate, `v = (v₁, v₂)` the body velocity.
//!
//! With `J = [[0, -1], [1, 0]]` (so `R J = J R` and `hat(ω) = ω J`):
//!
//! ```text
//! hat(ω, v) = [[ω J, v], [0, 0]]
//! Ad_(R,x)(ω, v) = (ω, R v - ω J x)              Ad_(R,x) = [[1, 0], [-J x, R]]
//! [(ω₁, v₁), (ω₂, v₂)] = (0, ω₁ J v₂ - ω₂ J v₁)  ad_(ω,v) = [[0, 0], [-J v, ω J]]
//! Ad* = Adᵀ, ad* = adᵀ
//! exp(ω, v) = (exp ω, V(ω) v),   V(ω) = (sin ω/ω) I + ((1 - cos ω)/ω) J
//! log(R, x) = (ω, V(ω)⁻¹ x),     V(ω)⁻¹ = (ω/2) cot(ω/2) I - (ω/2) J,   ω = log R ∈ (-π, π]
//! J_l(ω, v) = [[1, 0], [W(ω) (-J v), V(ω)]],  W(ω) = ((1 - cos ω)/ω²) I + ((ω - sin ω)/ω³) J
//! ```
//!
//! `J_l = Σₖ ad_uᵏ/(k+1)!` gives these blocks directly: `ad_u` is block lower triangular with
//! diagonal `(0, ω J)` and `J² = -I`, so the series of `ω J` sum to `V` and `W`. Every
//! coefficient is one of the stable forms of [`series`], so exp, log and the Jacobians
//! are accurate at `ω → 0` and up to `±π`.
//!
//! ```
//! use kirchhoff_lie::{LieGroup, SE2, Twist};
//! use kirchhoff_lie::nalgebra::Vector3;
//! // a quarter turn while moving 1 m forward along the arc
//! let u = Twist(Vector3::new(std::f64::consts::FRAC_PI_2, 1.0, 0.0));
//! let x = SE2::exp(&u);
//! assert!((x.rotation.angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
//! assert!((x.log().0 - u.0).abs().max() < 1e-15);
//! ```

use crate::algebra::{Momentum, Twist};
use crate::group::{
    JacobianDerivative, LieGroup, LieJacobians, Renormalize, cotangent_blocks_by_products,
};
use crate::scalar::{Real, Scalar};
use crate::se3::SE3;
use crate::series;
use crate::so2::SO2;
use nalgebra::{Matrix2, Matrix3, Matrix6, Vector2, Vector3, Vector6};

/// A planar rigid motion `(R, x) ∈ SE(2)`: `p ↦ R p + x`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SE2<S: Scalar> {
    /// The rotation `R`.
    pub rotation: SO2<S>,
    /// The translation `x`.
    pub translation: Vector2<S>,
}

/// `J v = (-v₂, v₁)`, the rotation by a quarter turn.
#[inline]
fn perp<S: Scalar>(v: &Vector2<S>) -> Vector2<S> {
    Vector2::new(-v[1], v[0])
}

/// `(a I + b J) v`.
#[inline]
fn ab_times<S: Scalar>(a: S, b: S, v: &Vector2<S>) -> Vector2<S> {
    v * a + perp(v) * b
}

/// `a I + b J` as a matrix.
#[inline]
fn ab_matrix<S: Scalar>(a: S, b: S) -> Matrix2<S> {
    Matrix2::new(a, -b, b, a)
}

impl SE2<f64> {
    /// The pose in another scalar type: each entry by `T::from_f64`, which is
    /// exactly for the scalars that hold every `f64` (dual numbers as constants, rationals,
    /// [`Lanes`](crate::Lanes) in every lane, symbolic constants), rounded for `f32`.
    pub fn cast<T: Scalar>(&self) -> SE2<T> {
        SE2::new(self.rotation.cast(), self.translation.map(T::from_f64))
    }
}

impl<S: Scalar> SE2<S> {
    /// `(R, x)`.
    #[inline]
    pub fn new(rotation: SO2<S>, translation: Vector2<S>) -> Self {
        Self {
            rotation,
            translation,
        }
    }
    /// The action on points, `R p + x`.
    #[inline]
    pub fn act(&self, p: &Vector2<S>) -> Vector2<S> {
        self.rotation.act(p) + self.translation
    }
    /// The homogeneous matrix `[[R, x], [0, 1]]`.
    pub fn to_homogeneous(&self) -> Matrix3<S> {
        let r = self.rotation.matrix();
        let x = &self.translation;
        Matrix3::new(
            r[(0, 0)],
            r[(0, 1)],
            x[0],
            r[(1, 0)],
            r[(1, 1)],
            x[1],
            S::zero(),
            S::zero(),
            S::one(),
        )
    }
    /// Splits a twist `(ω, v)`.
    #[inline]
    fn parts(u: &Twist<S, 3>) -> (S, Vector2<S>) {
        (u.0[0], Vector2::new(u.0[1], u.0[2]))
    }
    #[inline]
    fn twist(w: S, v: Vector2<S>) -> Twist<S, 3> {
        Twist(Vector3::new(w, v[0], v[1]))
    }
    /// `(π, p)` from a momentum.
    #[inline]
    fn momentum_parts(m: &Momentum<S, 3>) -> (S, Vector2<S>) {
        (m.0[0], Vector2::new(m.0[1], m.0[2]))
    }
}

impl<S: Real> SE2<S> {
    /// `V(ω) = (sin ω/ω) I + ((1 - cos ω)/ω) J` as its two coefficients; from `|ω| = 1e100`
    /// ([`series::LARGE_ANGLE_SQ`]) from `sin ω` and `1 - cos ω = 2 sin²(ω/2)` directly, so that
    /// no `ω²` overflows.
    #[inline]
    fn v_coefficients(w: S) -> (S, S) {
        let [a, b] = S::branch(|| {
            let t2 = w * w;
            if series::is_large(t2) && w.is_finite() {
                let (sin, versine) = series::sin_versine(w);
                [sin / w, versine / w]
            } else {
                [series::sinc(t2), w * series::one_minus_cos_by_sq(t2)]
            }
        });
        (a, b)
    }
    /// `V(ω)⁻¹ = (ω/2) cot(ω/2) I - (ω/2) J` as its two coefficients
    /// (`(ω/2) cot(ω/2) = 1 - ω² (1 - (ω/2) cot(ω/2))/ω²`, the stable coefficient of SO(3)'s
    /// inverse Jacobian).
    #[inline]
    fn v_inverse_coefficients(w: S) -> (S, S) {
        let t2 = w * w;
        (
            S::one() - t2 * series::inv_jacobian_coeff(t2),
            -w * S::half(),
        )
    }
    /// `W(ω) = ((1 - cos ω)/ω²) I + ((ω - sin ω)/ω³) J` as its two coefficients.
    #[inline]
    fn w_coefficients(w: S) -> (S, S) {
        let t2 = w * w;
        (
            series::one_minus_cos_by_sq(t2),
            w * series::theta_minus_sin_by_cube(t2),
        )
    }
}

impl<S: Scalar> LieGroup<3> for SE2<S> {
    type Scalar = S;
    type Algebra = Matrix3<S>;

    #[inline]
    fn identity() -> Self {
        Self::new(SO2::identity(), Vector2::zeros())
    }
    #[inline]
    fn compose(&self, o: &Self) -> Self {
        Self::new(self.rotation.compose(&o.rotation), self.act(&o.translation))
    }
    #[inline]
    fn inverse(&self) -> Self {
        Self::new(
            self.rotation.inverse(),
            -self.rotation.act_inverse(&self.translation),
        )
    }
    fn hat(u: &Twist<S, 3>) -> Matrix3<S> {
        let (w, v) = Self::parts(u);
        let z = S::zero();
        Matrix3::new(z, -w, v[0], w, z, v[1], z, z, z)
    }
    fn vee(a: &Matrix3<S>) -> Twist<S, 3> {
        Twist(Vector3::new(a[(1, 0)], a[(0, 2)], a[(1, 2)]))
    }
    /// `[[1, 0], [-J x, R]]`.
    fn adjoint_matrix(&self) -> Matrix3<S> {
        let r = self.rotation.matrix();
        let c = -perp(&self.translation);
        Matrix3::new(
            S::one(),
            S::zero(),
            S::zero(),
            c[0],
            r[(0, 0)],
            r[(0, 1)],
            c[1],
            r[(1, 0)],
            r[(1, 1)],
        )
    }
    /// `Ad_(R,x)(ω, v) = (ω, R v - ω J x)`.
    #[inline]
    fn adjoint(&self, u: &Twist<S, 3>) -> Twist<S, 3> {
        let (w, v) = Self::parts(u);
        Self::twist(w, self.rotation.act(&v) - perp(&self.translation) * w)
    }
    /// `Ad*_(R,x)(π, p) = (π - (J x)ᵀ p, Rᵀ p)`.
    #[inline]
    fn coadjoint(&self, m: &Momentum<S, 3>) -> Momentum<S, 3> {
        let (pi, p) = Self::momentum_parts(m);
        let q = self.rotation.act_inverse(&p);
        Momentum(Vector3::new(
            pi - perp(&self.translation).dot(&p),
            q[0],
            q[1],
        ))
    }
    /// `[[0, 0], [-J v, ω J]]`.
    fn ad_matrix(u: &Twist<S, 3>) -> Matrix3<S> {
        let (w, v) = Self::parts(u);
        let z = S::zero();
        let c = -perp(&v);
        Matrix3::new(z, z, z, c[0], z, -w, c[1], w, z)
    }
    /// `[(ω₁, v₁), (ω₂, v₂)] = (0, ω₁ J v₂ - ω₂ J v₁)`.
    #[inline]
    fn bracket(a: &Twist<S, 3>, b: &Twist<S, 3>) -> Twist<S, 3> {
        let (w1, v1) = Self::parts(a);
        let (w2, v2) = Self::parts(b);
        Self::twist(S::zero(), perp(&v2) * w1 - perp(&v1) * w2)
    }
    /// `ad*_(ω,v)(π, p) = (-(J v)ᵀ p, -ω J p)` (since `Jᵀ = -J`).
    #[inline]
    fn coad(u: &Twist<S, 3>, m: &Momentum<S, 3>) -> Momentum<S, 3> {
        let (w, v) = Self::parts(u);
        let (_, p) = Self::momentum_parts(m);
        let q = -perp(&p) * w;
        Momentum(Vector3::new(-perp(&v).dot(&p), q[0], q[1]))
    }

    fn exp(u: &Twist<S, 3>) -> Self
    where
        S: Real,
    {
        let (w, v) = Self::parts(u);
        let (a, b) = Self::v_coefficients(w);
        Self::new(SO2::from_angle(w), ab_times(a, b, &v))
    }

    fn log(&self) -> Twist<S, 3>
    where
        S: Real,
    {
        let w = self.rotation.angle();
        let (a, b) = Self::v_inverse_coefficients(w);
        Self::twist(w, ab_times(a, b, &self.translation))
    }
}

impl<S: Scalar> LieJacobians<3> for SE2<S> {
    fn rotation_angle(u: &Twist<S, 3>) -> Option<S>
    where
        S: Real,
    {
        Some(u.0[0].abs())
    }

    /// `J_l(ω, v) = [[1, 0], [W(ω)(-J v), V(ω)]]`.
    fn left_jacobian(u: &Twist<S, 3>) -> Matrix3<S>
    where
        S: Real,
    {
        let (w, v) = Self::parts(u);
        let (va, vb) = Self::v_coefficients(w);
        let (wa, wb) = Self::w_coefficients(w);
        let c = ab_times(wa, wb, &-perp(&v));
        blocks(c, ab_matrix(va, vb))
    }
    /// `J_l⁻¹ = [[1, 0], [-V⁻¹ W (-J v), V⁻¹]]`.
    fn left_jacobian_inverse(u: &Twist<S, 3>) -> Matrix3<S>
    where
        S: Real,
    {
        let (w, v) = Self::parts(u);
        let (ia, ib) = Self::v_inverse_coefficients(w);
        let (wa, wb) = Self::w_coefficients(w);
        let c = -ab_times(ia, ib, &ab_times(wa, wb, &-perp(&v)));
        blocks(c, ab_matrix(ia, ib))
    }
}

/// `DJ_l(ω, v)[(δω, δv)] = [[0, 0], [W'(ω) δω (-J v) + W(ω)(-J δv), V'(ω) δω]]`, with the
/// coefficients' derivatives: `V = a I + b J`, `a = sin ω/ω`, `b = ω (1 - cos ω)/ω²`;
/// `W = c I + d J`, `c = (1 - cos ω)/ω²`, `d = ω (ω - sin ω)/ω³`; each derivative in `ω` from
/// the derivative in `ω²` ([`series`]'s `_derivative` functions).
impl<S: Scalar> JacobianDerivative<3> for SE2<S> {
    fn left_jacobian_derivative(u: &Twist<S, 3>, delta: &Twist<S, 3>) -> Matrix3<S>
    where
        S: Real,
    {
        let (w, v) = Self::parts(u);
        let (dw, dv) = Self::parts(delta);
        let t2 = w * w;
        let two_w = S::two() * w;
        let h = series::one_minus_cos_by_sq(t2);
        let dh = series::one_minus_cos_by_sq_derivative(t2);
        let da = two_w * series::sinc_derivative(t2);
        let db = h + two_w * w * dh;
        let dc = two_w * dh;
        let dd = series::theta_minus_sin_by_cube(t2)
            + two_w * w * series::theta_minus_sin_by_cube_derivative(t2);
        let (c, d) = Self::w_coefficients(w);
        let col = ab_times(dc * dw, dd * dw, &-perp(&v)) + ab_times(c, d, &-perp(&dv));
        let m = ab_matrix(da * dw, db * dw);
        Matrix3::new(
            S::zero(),
            S::zero(),
            S::zero(),
            col[0],
            m[(0, 0)],
            m[(0, 1)],
            col[1],
            m[(1, 0)],
            m[(1, 1)],
        )
    }
    /// SE(3)'s blocks, restricted, except `X` from one radian up, which is by the products
    /// ([`cotangent_blocks_by_products`]).
    ///
    /// `se(2)` has no invariant form, and the products cancel where the translation or the
    /// momentum dominates a small turn. But `se(2) ⊂ se(3)` (a turn about `z`, a translation in
    /// the plane) and `se(2)* = se(3)*/ann(se(2))` is a quotient of SE(3)'s coadjoint
    /// representation (`ad*` of `se(2)` keeps the annihilator), so both blocks are SE(3)'s at
    /// the embedded twist and the momentum lifted by zeros, on the rows and columns
    /// `(ω_z, v_x, v_y)`. SE(3)'s `X` there holds `Q(ω, δv)` with `δv ∥ ω`, whose terms cancel
    /// at large angles (they are `O(1)` for a value `O(1/θ)`), where the products do not.
    fn cotangent_blocks(xi: &Twist<S, 3>, eta: &Momentum<S, 3>) -> (Matrix3<S>, Matrix3<S>)
    where
        S: Real,
    {
        const PLANE: [usize; 3] = [2, 3, 4];
        let z = S::zero();
        let u = Twist(Vector6::new(z, z, xi.0[0], xi.0[1], xi.0[2], z));
        let m = Momentum(Vector6::new(z, z, eta.0[0], eta.0[1], eta.0[2], z));
        let (x3, y3) = SE3::cotangent_blocks(&u, &m);
        let plane = |a: &Matrix6<S>| Matrix3::from_fn(|r, c| a[(PLANE[r], PLANE[c])]);
        let w = xi.0[0];
        let x: [S; 9] = S::branch(|| {
            let x = if w * w < S::one() {
                plane(&x3)
            } else {
                cotangent_blocks_by_products::<Self, 3>(xi, eta).0
            };
            core::array::from_fn(|k| x[k])
        });
        (Matrix3::from_column_slice(&x), plane(&y3))
    }
}

/// `[[1, 0], [c, D]]`.
fn blocks<S: Scalar>(c: Vector2<S>, d: Matrix2<S>) -> Matrix3<S> {
    Matrix3::new(
        S::one(),
        S::zero(),
        S::zero(),
        c[0],
        d[(0, 0)],
        d[(0, 1)],
        c[1],
        d[(1, 0)],
        d[(1, 1)],
    )
}

/// The projection the integrators apply after each step ([`Renormalize`]).
impl<S: Scalar> Renormalize for SE2<S> {
    fn renormalized(&self) -> Self {
        SE2::new(self.rotation.renormalized(), self.translation)
    }
}
