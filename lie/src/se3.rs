//! SE(3), rigid motions `(R, x)`, with twists ordered `u = (ω, v)` (rotation first).
//!
//! ```text
//! hat(ω, v) = [[ω^×, v], [0, 0]]     Ad_(R,x) = [[R, 0], [x^× R, R]]     ad_(ω,v) = [[ω^×, 0], [v^×, ω^×]]
//! Ad*_(R,x) = [[Rᵀ, -Rᵀx^×], [0, Rᵀ]]                                     ad*_(ω,v) = [[-ω^×, -v^×], [0, -ω^×]]
//! exp(ω, v) = (exp ω, J_l(ω) v),      log(R, x) = (ω, J_l(ω)⁻¹ x),  ω = log R.
//! ```
//!
//! ```
//! use kirchhoff_lie::{LieGroup, SE3, Twist};
//! use kirchhoff_lie::nalgebra::Vector6;
//! // a screw motion: a turn of 3 rad about an oblique axis while translating
//! let u = Twist(Vector6::new(1.2, -2.4, 1.2, 0.5, 1.0, -0.3));
//! let x = SE3::exp(&u);
//! assert!((x.log().0 - u.0).abs().max() < 1e-14);
//! // ⊕ and ⊖ (Solà): x ⊕ δ ⊖ x = δ
//! let d = Twist(Vector6::new(1e-3, 0.0, -2e-3, 0.01, 0.0, 0.02));
//! assert!((x.rplus(&d).rminus(&x).0 - d.0).abs().max() < 1e-15);
//! ```

use crate::algebra::{Momentum, Twist, skew};
use crate::group::{InvariantForm, JacobianDerivative, LieGroup, LieJacobians, Renormalize};
use crate::scalar::{Real, Scalar};
use crate::series;
use crate::so3::SO3;
use nalgebra::{Matrix3, Matrix4, Matrix6, Vector3};

/// A rigid motion `(R, x) ∈ SE(3)`: `p ↦ R p + x`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SE3<S: Scalar> {
    /// The rotation `R`.
    pub rotation: SO3<S>,
    /// The translation `x`.
    pub translation: Vector3<S>,
}

impl SE3<f64> {
    /// The pose in another scalar type: each entry by `T::from_f64`, which is
    /// exactly for the scalars that hold every `f64` (dual numbers as constants, rationals,
    /// [`Lanes`](crate::Lanes) in every lane, symbolic constants), rounded for `f32`.
    pub fn cast<T: Scalar>(&self) -> SE3<T> {
        SE3::new(self.rotation.cast(), self.translation.map(T::from_f64))
    }
}

impl<S: Scalar> SE3<S> {
    /// `(R, x)`.
    #[inline]
    pub fn new(rotation: SO3<S>, translation: Vector3<S>) -> Self {
        Self {
            rotation,
            translation,
        }
    }
    /// The action on points, `R p + x`.
    #[inline]
    pub fn act(&self, p: &Vector3<S>) -> Vector3<S> {
        self.rotation.act(p) + self.translation
    }
    /// The homogeneous matrix `[[R, x], [0, 1]]`.
    pub fn to_homogeneous(&self) -> Matrix4<S> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(self.rotation.matrix());
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.translation);
        m
    }
}

fn blocks<S: Scalar>(a: &Matrix3<S>, b: &Matrix3<S>, c: &Matrix3<S>, d: &Matrix3<S>) -> Matrix6<S> {
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(a);
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(b);
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(c);
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(d);
    m
}

impl<S: Scalar> LieGroup<6> for SE3<S> {
    type Scalar = S;
    type Algebra = Matrix4<S>;

    #[inline]
    fn identity() -> Self {
        Self::new(SO3::identity(), Vector3::zeros())
    }
    #[inline]
    fn compose(&self, o: &Self) -> Self {
        Self::new(self.rotation.compose(&o.rotation), self.act(&o.translation))
    }
    #[inline]
    fn inverse(&self) -> Self {
        let ri = self.rotation.inverse();
        Self::new(ri, -ri.act(&self.translation))
    }
    fn hat(u: &Twist<S, 6>) -> Matrix4<S> {
        let (w, v) = u.split();
        let mut m = Matrix4::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&skew(&w));
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&v);
        m
    }
    fn vee(a: &Matrix4<S>) -> Twist<S, 6> {
        Twist::join(
            Vector3::new(a[(2, 1)], a[(0, 2)], a[(1, 0)]),
            Vector3::new(a[(0, 3)], a[(1, 3)], a[(2, 3)]),
        )
    }
    fn adjoint_matrix(&self) -> Matrix6<S> {
        let r = self.rotation.matrix();
        blocks(r, &Matrix3::zeros(), &(skew(&self.translation) * r), r)
    }
    /// `Ad_(R,x)(ω, v) = (Rω, x × Rω + Rv)`.
    #[inline]
    fn adjoint(&self, u: &Twist<S, 6>) -> Twist<S, 6> {
        let (w, v) = u.split();
        let rw = self.rotation.act(&w);
        Twist::join(rw, self.translation.cross(&rw) + self.rotation.act(&v))
    }
    /// `Ad*_(R,x)(π, p) = (Rᵀ(π - x × p), Rᵀp)`.
    #[inline]
    fn coadjoint(&self, p: &Momentum<S, 6>) -> Momentum<S, 6> {
        let (pi, p) = p.split();
        let r = self.rotation.matrix();
        Momentum::join(r.tr_mul(&(pi - self.translation.cross(&p))), r.tr_mul(&p))
    }
    fn ad_matrix(u: &Twist<S, 6>) -> Matrix6<S> {
        let (w, v) = u.split();
        let (wx, vx) = (skew(&w), skew(&v));
        blocks(&wx, &Matrix3::zeros(), &vx, &wx)
    }
    /// `[(ω₁, v₁), (ω₂, v₂)] = (ω₁ × ω₂, ω₁ × v₂ - ω₂ × v₁)`.
    #[inline]
    fn bracket(a: &Twist<S, 6>, b: &Twist<S, 6>) -> Twist<S, 6> {
        let (w1, v1) = a.split();
        let (w2, v2) = b.split();
        Twist::join(w1.cross(&w2), w1.cross(&v2) - w2.cross(&v1))
    }
    /// `ad*_(ω,v)(π, p) = (-ω × π - v × p, -ω × p) = (π × ω + p × v, p × ω)`.
    #[inline]
    fn coad(u: &Twist<S, 6>, m: &Momentum<S, 6>) -> Momentum<S, 6> {
        let (w, v) = u.split();
        let (pi, p) = m.split();
        Momentum::join(pi.cross(&w) + p.cross(&v), p.cross(&w))
    }

    /// `R = exp(ω^×)`, `x = J_l(ω) v`. From `θ = 1e100` ([`series::LARGE_ANGLE_SQ`]), or
    /// where `ω^×² v` overflows (a translation near `f64::MAX`), with the unit axis `u`:
    /// `x = (u·v) u + (sin θ/θ) v⊥ + ((1 - cos θ)/θ) u × v` (`v⊥ = (u × v) × u`); so every
    /// finite twist whose image is finite gives it.
    fn exp(u: &Twist<S, 6>) -> Self
    where
        S: Real,
    {
        let (w, v) = u.split();
        let e: [S; 12] = S::branch(|| {
            let t2 = w.dot(&w);
            let finite = u.0.iter().all(|x| x.is_finite());
            let g = if finite && series::is_large(t2) {
                Self::exp_large(&w, &v)
            } else {
                let g = Self::exp_small(&w, &v, t2);
                if finite && !g.translation.iter().all(|x| x.is_finite()) {
                    Self::exp_large(&w, &v)
                } else {
                    g
                }
            };
            let (r, t) = (g.rotation.matrix(), g.translation);
            core::array::from_fn(|i| if i < 9 { r[i] } else { t[i - 9] })
        });
        Self::new(
            SO3::from_matrix_unchecked(nalgebra::Matrix3::from_column_slice(&e[..9])),
            nalgebra::Vector3::new(e[9], e[10], e[11]),
        )
    }

    fn log(&self) -> Twist<S, 6>
    where
        S: Real,
    {
        let w = self.rotation.log();
        Twist::join(w.0, SO3::left_jacobian_inverse(&w) * self.translation)
    }
}

impl<S: Real> SE3<S> {
    /// exp by the `θ²` coefficients (below [`series::LARGE_ANGLE_SQ`]).
    #[inline]
    fn exp_small(w: &Vector3<S>, v: &Vector3<S>, t2: S) -> Self {
        // R = I + A k + B k², V = J_l(ω) = I + B k + C k², coefficients shared
        let (a, b, c) = (
            series::sinc(t2),
            series::one_minus_cos_by_sq(t2),
            series::theta_minus_sin_by_cube(t2),
        );
        let k = skew(w);
        let kk = k * k;
        let r = Matrix3::identity() + k * a + kk * b;
        let kv = w.cross(v);
        let translation = v + kv * b + w.cross(&kv) * c;
        Self::new(SO3::from_matrix_unchecked(r), translation)
    }

    /// exp by the unit axis (any finite angle).
    fn exp_large(w: &Vector3<S>, v: &Vector3<S>) -> Self {
        let (theta, axis) = series::large_angle(w);
        let (sin, versine) = series::sin_versine(theta);
        let k = skew(&axis);
        let r = Matrix3::identity() + k * sin + k * k * versine;
        // x = (u·v) u + (sin θ/θ) v⊥ + ((1 - cos θ)/θ) u × v, with v⊥ = (u × v) × u: no
        // difference of nearly equal terms
        let uv = axis.cross(v);
        let perp = uv.cross(&axis);
        let translation = axis * axis.dot(v) + perp * (sin / theta) + uv * (versine / theta);
        Self::new(SO3::from_matrix_unchecked(r), translation)
    }

    /// The coupling block `Q(ω, v)` of the SE(3) left Jacobian (Barfoot and Furgale 2014, with our
    /// rotation-first ordering): `J_l(ω, v) = [[J_l(ω), 0], [Q(ω, v), J_l(ω)]]`.
    pub fn jacobian_coupling(u: &Twist<S, 6>) -> Matrix3<S> {
        let (w, v) = u.split();
        let t2 = w.dot(&w);
        let (wx, vx) = (skew(&w), skew(&v));
        let wv = wx * vx;
        let vw = vx * wx;
        let wvw = wv * wx;
        let wwv = wx * wv;
        let vww = vw * wx;
        let wvww = wvw * wx;
        let wwvw = wwv * wx;
        vx * S::half()
            + (wv + vw + wvw) * series::theta_minus_sin_by_cube(t2)
            + (wwv + vww - wvw * S::from_i32(3)) * series::cos_taylor2_by_quartic(t2)
            + (wvww + wwvw) * series::sin_taylor_by_quintic(t2)
    }
}

impl<S: Scalar> SE3<S> {
    /// `∂Q(ω, v)/∂ω [δ]`, the derivative of [`SE3::jacobian_coupling`] in `ω` along `δ`: each
    /// coefficient's derivative in `θ²` ([`series`]'s `_derivative` functions) times
    /// `d θ² = 2 ω·δ`, plus each coefficient times the derivative of its matrix product.
    fn jacobian_coupling_derivative(w: &Vector3<S>, v: &Vector3<S>, d: &Vector3<S>) -> Matrix3<S>
    where
        S: Real,
    {
        let t2 = w.dot(w);
        let dt2 = S::two() * w.dot(d);
        let (wx, vx, dx) = (skew(w), skew(v), skew(d));
        let (wv, vw) = (wx * vx, vx * wx);
        let wvw = wv * wx;
        // the products of the coupling block and their derivatives along δ (ω^× → δ^×)
        let p1 = wv + vw + wvw;
        let d1 = dx * vx + vx * dx + dx * vw + wv * dx;
        let p2 = wx * wv + vw * wx - wvw * S::from_i32(3);
        let d2 =
            dx * wv + wx * dx * vx + vx * dx * wx + vw * dx - (dx * vw + wv * dx) * S::from_i32(3);
        let p3 = wvw * wx + wx * wvw;
        let d3 = dx * vw * wx + wv * dx * wx + wvw * dx + dx * wvw + wx * dx * vw + wx * wv * dx;
        let (c1, c2, c3) = (
            series::theta_minus_sin_by_cube(t2),
            series::cos_taylor2_by_quartic(t2),
            series::sin_taylor_by_quintic(t2),
        );
        let (e1, e2, e3) = (
            series::theta_minus_sin_by_cube_derivative(t2),
            series::cos_taylor2_by_quartic_derivative(t2),
            series::sin_taylor_by_quintic_derivative(t2),
        );
        p1 * (e1 * dt2) + d1 * c1 + p2 * (e2 * dt2) + d2 * c2 + p3 * (e3 * dt2) + d3 * c3
    }
}

impl<S: Scalar> SO3<S> {
    /// `D(J_l⁻¹)(ω)[δ] = -½ δ^× + c (ω^×δ^× + δ^×ω^×) + 2 (ω·δ) c' ω^×²`, from
    /// `J_l(ω)⁻¹ = I - ½ ω^× + c ω^×²` with `c = (1 - (θ/2) cot(θ/2))/θ²` and its derivative `c'`
    /// in `θ²` ([`series::inv_jacobian_coeff_derivative`]). It is SE(3)'s lower-left block of
    /// `J_l⁻¹` (as `Q` is of `J_l`), and cancels nowhere: at `θ = 1e5` the product
    /// `-J⁻¹ Q J⁻¹` forms entries near `θ²` for a block near `θ`.
    fn jacobian_inverse_derivative(w: &Vector3<S>, d: &Vector3<S>) -> Matrix3<S>
    where
        S: Real,
    {
        let t2 = w.dot(w);
        let (wx, dx) = (skew(w), skew(d));
        dx * -S::half()
            + (wx * dx + dx * wx) * series::inv_jacobian_coeff(t2)
            + wx * wx * (S::two() * w.dot(d) * series::inv_jacobian_coeff_derivative(t2))
    }

    /// The derivative of [`SO3::jacobian_inverse_derivative`] `(ω, v)` in `ω` along `d`:
    /// `2(ω·d) c' (ω^×v^× + v^×ω^×) + c (d^×v^× + v^×d^×) + 2 (d·v) c' ω^×²
    /// + 4 (ω·v)(ω·d) c'' ω^×² + 2 (ω·v) c' (d^×ω^× + ω^×d^×)`.
    fn jacobian_inverse_second_derivative(
        w: &Vector3<S>,
        v: &Vector3<S>,
        d: &Vector3<S>,
    ) -> Matrix3<S>
    where
        S: Real,
    {
        let t2 = w.dot(w);
        let (wx, vx, dx) = (skew(w), skew(v), skew(d));
        let c = series::inv_jacobian_coeff(t2);
        let c1 = series::inv_jacobian_coeff_derivative(t2);
        let c2 = series::inv_jacobian_coeff_second_derivative(t2);
        let (wv, wd) = (w.dot(v), w.dot(d));
        let two = S::two();
        (wx * vx + vx * wx) * (two * wd * c1)
            + (dx * vx + vx * dx) * c
            + wx * wx * (two * d.dot(v) * c1 + S::from_i32(4) * wv * wd * c2)
            + (dx * wx + wx * dx) * (two * wv * c1)
    }
}

/// SO(3)'s `DJ_l(ω)[δ]` is SE(3)'s coupling block `Q(ω, δ)`: SE(3)'s `ad_(ω,v)` is
/// `[[ω^×, 0], [v^×, ω^×]]`, so its `J_l = f(ad)` has the derivative of `f(ω^×) = J_l(ω)` along
/// `v^×` below the diagonal.
impl<S: Scalar> JacobianDerivative<3> for SO3<S> {
    fn left_jacobian_derivative(u: &Twist<S, 3>, delta: &Twist<S, 3>) -> Matrix3<S>
    where
        S: Real,
    {
        SE3::jacobian_coupling(&Twist::join(u.0, delta.0))
    }
    /// In closed form: `-½ δ^× + c (ω^×δ^× + δ^×ω^×) + 2 (ω·δ) c' ω^×²` (`docs/math.md`).
    fn left_jacobian_inverse_derivative(u: &Twist<S, 3>, delta: &Twist<S, 3>) -> Matrix3<S>
    where
        S: Real,
    {
        SO3::jacobian_inverse_derivative(&u.0, &delta.0)
    }
    /// `K = I`: `ad_ω = ω^×` is antisymmetric.
    fn invariant_form() -> Option<InvariantForm<S, 3>> {
        Some(InvariantForm::involution(Matrix3::identity()))
    }
}

/// `DJ_l(ω, v)[(δω, δv)] = [[Q(ω, δω), 0], [∂Q(ω, v)/∂ω [δω] + Q(ω, δv), Q(ω, δω)]]`.
impl<S: Scalar> JacobianDerivative<6> for SE3<S> {
    fn left_jacobian_derivative(u: &Twist<S, 6>, delta: &Twist<S, 6>) -> Matrix6<S>
    where
        S: Real,
    {
        let (w, v) = u.split();
        let (dw, dv) = delta.split();
        let q = Self::jacobian_coupling(&Twist::join(w, dw));
        let lower = Self::jacobian_coupling_derivative(&w, &v, &dw)
            + Self::jacobian_coupling(&Twist::join(w, dv));
        blocks(&q, &Matrix3::zeros(), &lower, &q)
    }
    /// `[[D(J⁻¹)(ω)[δω], 0], [∂_ω D(J⁻¹)(ω)[v] [δω] + D(J⁻¹)(ω)[δv], D(J⁻¹)(ω)[δω]]]`, in closed
    /// form ([`SO3`]'s `D(J⁻¹)` and its derivative).
    fn left_jacobian_inverse_derivative(u: &Twist<S, 6>, delta: &Twist<S, 6>) -> Matrix6<S>
    where
        S: Real,
    {
        let (w, v) = u.split();
        let (dw, dv) = delta.split();
        let diag = SO3::jacobian_inverse_derivative(&w, &dw);
        let lower = SO3::jacobian_inverse_second_derivative(&w, &v, &dw)
            + SO3::jacobian_inverse_derivative(&w, &dv);
        blocks(&diag, &Matrix3::zeros(), &lower, &diag)
    }
    /// The Klein form `⟨(ω, v), (ω', v')⟩ = ω·v' + v·ω'`: `K = [[0, I], [I, 0]] = K⁻¹`.
    fn invariant_form() -> Option<InvariantForm<S, 6>> {
        let i = Matrix3::identity();
        Some(InvariantForm::involution(blocks(
            &Matrix3::zeros(),
            &i,
            &i,
            &Matrix3::zeros(),
        )))
    }
}

impl<S: Scalar> LieJacobians<6> for SE3<S> {
    fn rotation_angle(u: &Twist<S, 6>) -> Option<S>
    where
        S: Real,
    {
        let (w, _) = u.split();
        Some(w.dot(&w).sqrt())
    }

    fn left_jacobian(u: &Twist<S, 6>) -> Matrix6<S>
    where
        S: Real,
    {
        let (w, _) = u.split();
        let j = SO3::left_jacobian(&Twist(w));
        blocks(&j, &Matrix3::zeros(), &Self::jacobian_coupling(u), &j)
    }
    /// `J_l⁻¹ = [[J⁻¹, 0], [-J⁻¹ Q J⁻¹, J⁻¹]]`, the lower-left block in the closed form
    /// `-J⁻¹ Q(ω, v) J⁻¹ = D(J⁻¹)(ω)[v]` (since `Q(ω, v) = DJ_l(ω)[v]`), which does not cancel at
    /// large angles as the product does.
    fn left_jacobian_inverse(u: &Twist<S, 6>) -> Matrix6<S>
    where
        S: Real,
    {
        let (w, v) = u.split();
        let ji = SO3::left_jacobian_inverse(&Twist(w));
        let lower = SO3::jacobian_inverse_derivative(&w, &v);
        blocks(&ji, &Matrix3::zeros(), &lower, &ji)
    }
}

/// The projection the integrators apply after each step ([`Renormalize`]).
impl<S: Scalar> Renormalize for SE3<S> {
    fn renormalized(&self) -> Self {
        SE3::new(self.rotation.renormalized(), self.translation)
    }
}
