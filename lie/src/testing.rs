//! A test kit for Lie groups (feature `testing`): one call checks a group over its scalar.
//!
//! A group implements [`GroupUnderTest`] (random elements and tangents, the numbers it stores,
//! and the tangents where its series switch) and a test calls [`test_suite`]:
//!
//! ```
//! use kirchhoff_lie::{SE2, testing::test_suite};
//! test_suite::<SE2<f64>, 3>(64);
//! ```
//!
//! [`test_suite`] runs, on `cases` random samples (proptest, shrinking to a minimal failure):
//!
//! - the group axioms: associativity, identity, inverse;
//! - `Ad` a homomorphism, `Ad*` a right action, the fast forms (`adjoint`, `coadjoint`,
//!   `bracket`, `coad`) equal to their matrices, the duality pairings
//!   `⟨Ad*_X P, u⟩ = ⟨P, Ad_X u⟩` and `⟨ad*_u P, v⟩ = ⟨P, [u, v]⟩`;
//! - the bracket: antisymmetry, Jacobi, `Ad_X [u, v] = [Ad_X u, Ad_X v]`, `u ↦ ad*_u P`
//!   antisymmetric; `vee(hat u) = u`;
//! - `X exp(u) X⁻¹ = exp(Ad_X u)`, `exp(log X) = X` for every element, `log(exp u) = u` inside
//!   the injectivity domain;
//! - `Ad_{exp u} = exp(ad_u)` against a reference matrix exponential (in f64);
//! - Jacobians: `J_l(u) = Σₖ ad_uᵏ/(k+1)!` against the series summed in f64,
//!   `J_l(u) = Ad_{exp u} J_r(u)`, `J J⁻¹ = I` for both, and first-order perturbation
//!   `exp(u + δ) ⊖ exp(u) = J_r(u) δ + O(δ²)` (and the left form) with a residual bounded by
//!   `|δ|²`, so that a wrong Jacobian fails by `O(|δ|)`;
//!
//! and, at every tangent of [`GroupUnderTest::edge_tangents`] (both sides of every series
//! switch point, angles at and near `±π`, long vectors), the exp/log and Jacobian identities
//! that hold there.
//!
//! Tolerances are multiples of the scalar's `EPSILON` ([`GroupUnderTest::tolerance`]), scaled by
//! the size of the values compared.

extern crate std;

use crate::algebra::{Momentum, Twist};
use crate::cotangent::{Cotangent, Dim, TwiceDim};
use crate::group::{LieGroup, LieJacobians};
use crate::scalar::{Real, Scalar};
use crate::se2::SE2;
use crate::se3::SE3;
use crate::so2::SO2;
use crate::so3::SO3;
use nalgebra::{DMatrix, SMatrix, Vector2, Vector3};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use std::format;
use std::vec::Vec;

const PI: f64 = core::f64::consts::PI;

/// What the kit needs to know about a group beyond [`LieJacobians`].
pub trait GroupUnderTest<const N: usize>: LieGroup<N> + 'static
where
    Self::Scalar: Real,
{
    /// Random elements, covering the whole group (for rotations: every axis, every angle).
    fn elements() -> BoxedStrategy<Self>;
    /// Random tangents `u` with `log(exp u) = u` (for rotations: angles below `π` by a margin
    /// of about `√ε`), covering every regime of the group's series.
    fn tangents() -> BoxedStrategy<Twist<Self::Scalar, N>>;
    /// The numbers the element stores, as f64 (compared entry by entry).
    fn coords(&self) -> Vec<f64>;
    /// Tangents at which closed forms switch to series or lose injectivity: both sides of every
    /// switch point, `±π` and just below, and long vectors. Those with `log(exp u) = u` are
    /// marked `true`.
    fn edge_tangents() -> Vec<(Twist<Self::Scalar, N>, bool)>;
    /// The base tolerance: `2000 ε`. Compositions of many operations may need more.
    fn tolerance() -> f64 {
        2000.0 * <Self::Scalar as Real>::EPSILON
    }
}

/// One failed check: what, and by how much.
fn close(a: &[f64], b: &[f64], tol: f64, what: &str) -> Result<(), TestCaseError> {
    let m = |v: &[f64]| v.iter().fold(0.0f64, |x, y| x.max(y.abs()));
    let scale = 1.0 + m(a).max(m(b));
    let d = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0f64, |x, y| if y.is_nan() { f64::NAN } else { x.max(y) });
    if a.len() != b.len() || d.is_nan() || d > tol * scale {
        return Err(TestCaseError::fail(format!(
            "{what}: difference {d:e} > {:e}\n  left:  {a:?}\n  right: {b:?}",
            tol * scale
        )));
    }
    Ok(())
}

fn v64<S: Real, const R: usize>(v: &nalgebra::SVector<S, R>) -> Vec<f64> {
    v.iter().map(|x| x.to_f64()).collect()
}

fn m64<S: Real, const R: usize, const C: usize>(m: &SMatrix<S, R, C>) -> Vec<f64> {
    m.iter().map(|x| x.to_f64()).collect()
}

fn dmat<S: Real, const N: usize>(m: &SMatrix<S, N, N>) -> DMatrix<f64> {
    DMatrix::from_iterator(N, N, m.iter().map(|x| x.to_f64()))
}

/// `Σₖ Aᵏ/(k+1)!`, the top-right block of `exp([[A, I], [0, 0]])`.
fn phi1(a: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let mut big = DMatrix::<f64>::zeros(2 * n, 2 * n);
    big.view_mut((0, 0), (n, n)).copy_from(a);
    big.view_mut((0, n), (n, n))
        .copy_from(&DMatrix::identity(n, n));
    big.exp().view((0, n), (n, n)).into_owned()
}

/// The identities that hold for every sample.
fn check_sample<G: GroupUnderTest<N>, const N: usize>(
    x: &G,
    y: &G,
    z: &G,
    u: &Twist<G::Scalar, N>,
    v: &Twist<G::Scalar, N>,
    p: &Momentum<G::Scalar, N>,
) -> Result<(), TestCaseError>
where
    G::Scalar: Real,
{
    let tol = G::tolerance();
    let e = G::identity();
    close(
        &x.compose(y).compose(z).coords(),
        &x.compose(&y.compose(z)).coords(),
        tol,
        "associativity (XY)Z = X(YZ)",
    )?;
    close(&x.compose(&e).coords(), &x.coords(), tol, "X E = X")?;
    close(&e.compose(x).coords(), &x.coords(), tol, "E X = X")?;
    close(
        &x.compose(&x.inverse()).coords(),
        &e.coords(),
        tol,
        "X X⁻¹ = E",
    )?;
    close(
        &x.inverse().compose(x).coords(),
        &e.coords(),
        tol,
        "X⁻¹ X = E",
    )?;
    close(
        &m64(&x.compose(y).adjoint_matrix()),
        &m64(&(x.adjoint_matrix() * y.adjoint_matrix())),
        tol,
        "Ad_XY = Ad_X Ad_Y",
    )?;
    close(
        &v64(&x.compose(y).coadjoint(p).0),
        &v64(&y.coadjoint(&x.coadjoint(p)).0),
        tol,
        "Ad*_XY = Ad*_Y Ad*_X",
    )?;
    close(
        &v64(&x.adjoint(u).0),
        &v64(&(x.adjoint_matrix() * u.0)),
        tol,
        "adjoint = Ad matrix",
    )?;
    close(
        &v64(&x.coadjoint(p).0),
        &v64(&(x.adjoint_matrix().transpose() * p.0)),
        tol,
        "coadjoint = Adᵀ",
    )?;
    close(
        &v64(&G::bracket(u, v).0),
        &v64(&(G::ad_matrix(u) * v.0)),
        tol,
        "bracket = ad matrix",
    )?;
    close(
        &v64(&G::coad(u, p).0),
        &v64(&(G::ad_matrix(u).transpose() * p.0)),
        tol,
        "coad = adᵀ",
    )?;
    close(
        &[x.coadjoint(p).pair(u).to_f64()],
        &[p.pair(&x.adjoint(u)).to_f64()],
        tol,
        "⟨Ad*_X P, u⟩ = ⟨P, Ad_X u⟩",
    )?;
    close(
        &[G::coad(u, p).pair(v).to_f64()],
        &[p.pair(&G::bracket(u, v)).to_f64()],
        tol,
        "⟨ad*_u P, v⟩ = ⟨P, [u, v]⟩",
    )?;
    let uv = G::bracket(u, v);
    close(
        &v64(&uv.0),
        &v64(&(-G::bracket(v, u)).0),
        tol,
        "[u, v] = -[v, u]",
    )?;
    let w = x.adjoint(v);
    let jacobi = G::bracket(u, &G::bracket(v, &w))
        + G::bracket(v, &G::bracket(&w, u))
        + G::bracket(&w, &G::bracket(u, v));
    close(&v64(&jacobi.0), &[0.0; N], tol, "Jacobi identity")?;
    close(
        &v64(&x.adjoint(&uv).0),
        &v64(&G::bracket(&x.adjoint(u), &x.adjoint(v)).0),
        tol,
        "Ad_X [u, v] = [Ad_X u, Ad_X v]",
    )?;
    let c = G::coad_by_momentum_matrix(p);
    close(
        &m64(&c),
        &m64(&(-c.transpose())),
        tol,
        "u ↦ ad*_u P is antisymmetric",
    )?;
    close(
        &v64(&G::vee(&G::hat(u)).0),
        &v64(&u.0),
        tol,
        "vee(hat u) = u",
    )?;
    close(
        &x.compose(&G::exp(u)).compose(&x.inverse()).coords(),
        &G::exp(&x.adjoint(u)).coords(),
        tol,
        "X exp(u) X⁻¹ = exp(Ad_X u)",
    )?;
    close(
        &G::exp(&x.log()).coords(),
        &x.coords(),
        tol,
        "exp(log X) = X",
    )?;
    check_exp_log::<G, N>(u, true, "")
}

/// The exp/log identities at a tangent `u` (`log(exp u) = u` only where `injective`) and
/// `Ad_{exp u} = exp(ad_u)`.
fn check_exp_log<G: GroupUnderTest<N>, const N: usize>(
    u: &Twist<G::Scalar, N>,
    injective: bool,
    at: &str,
) -> Result<(), TestCaseError>
where
    G::Scalar: Real,
{
    let tol = G::tolerance();
    let x = G::exp(u);
    close(
        &G::exp(&x.log()).coords(),
        &x.coords(),
        tol,
        &format!("exp(log(exp u)) = exp u{at}"),
    )?;
    if injective {
        close(
            &v64(&x.log().0),
            &v64(&u.0),
            tol,
            &format!("log(exp u) = u{at}"),
        )?;
    }
    // references in f64: exp(ad_u) and Σ ad_uᵏ/(k+1)!, from the f64 value of ad_u
    let ad = dmat(&G::ad_matrix(u));
    let norm = 1.0 + ad.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    // a reference built from a rounded ad_u is itself only good to about ε |ad_u|²
    let rtol = tol * norm;
    close(
        &m64(&x.adjoint_matrix()),
        ad.clone().exp().as_slice(),
        rtol,
        &format!("Ad_exp(u) = exp(ad_u){at}"),
    )
}

/// The Jacobians at a tangent `u`: against the series `Σ ad_uᵏ/(k+1)!`, `J_l = Ad_exp(u) J_r`,
/// and their inverses.
fn check_jacobians<G: GroupUnderTest<N> + LieJacobians<N>, const N: usize>(
    u: &Twist<G::Scalar, N>,
    at: &str,
) -> Result<(), TestCaseError>
where
    G::Scalar: Real,
{
    let tol = G::tolerance();
    let x = G::exp(u);
    let ad = dmat(&G::ad_matrix(u));
    let norm = 1.0 + ad.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let rtol = tol * norm;
    let jl = G::left_jacobian(u);
    let jr = G::right_jacobian(u);
    close(
        &m64(&jl),
        phi1(&ad).as_slice(),
        rtol,
        &format!("J_l(u) = Σ ad_uᵏ/(k+1)!{at}"),
    )?;
    close(
        &m64(&jl),
        &m64(&(x.adjoint_matrix() * jr)),
        rtol,
        &format!("J_l(u) = Ad_exp(u) J_r(u){at}"),
    )?;
    let id = SMatrix::<G::Scalar, N, N>::identity();
    for (name, j, ji) in [
        ("J_l J_l⁻¹ = I", jl, G::left_jacobian_inverse(u)),
        ("J_r J_r⁻¹ = I", jr, G::right_jacobian_inverse(u)),
    ] {
        let scale = 1.0 + m64(&ji).iter().fold(0.0f64, |a, b| a.max(b.abs()));
        close(
            &m64(&(j * ji)),
            &m64(&id),
            tol * scale * norm,
            &format!("{name}{at}"),
        )?;
    }
    Ok(())
}

/// `exp(u + hδ) ⊖ exp(u) = h J_r(u) δ + O(h²)` and
/// `log(exp(u + hδ) exp(u)⁻¹) = h J_l(u) δ + O(h²)`: the residual must be below a multiple of
/// `(h |δ|)²`, so that a Jacobian wrong by `O(1)` fails by a factor `1/h`.
fn perturbation<G: GroupUnderTest<N> + LieJacobians<N>, const N: usize>(
    u: &Twist<G::Scalar, N>,
    d: &Twist<G::Scalar, N>,
) -> Result<(), TestCaseError>
where
    G::Scalar: Real,
{
    let eps = <G::Scalar as Real>::EPSILON;
    let h = eps.cbrt();
    let dn = d.0.iter().fold(0.0f64, |a, b| a.max(b.to_f64().abs()));
    if dn == 0.0 {
        return Ok(());
    }
    let d = *d * <G::Scalar as Scalar>::from_f64(h / dn);
    let un = 1.0 + u.0.iter().fold(0.0f64, |a, b| a.max(b.to_f64().abs()));
    // second-order term (curvature grows with |u|) plus rounding of the log of a difference
    let bound = 16.0 * h * h * un * un + G::tolerance() * un;
    let (x, xd) = (G::exp(u), G::exp(&(*u + d)));
    let right = xd.rminus(&x);
    close(
        &v64(&right.0),
        &v64(&(G::right_jacobian(u) * d.0)),
        bound,
        &format!("exp(u + δ) ⊖ exp(u) = J_r(u) δ + O(δ²), |δ| = {h:e}"),
    )?;
    let left = xd.compose(&x.inverse()).log();
    close(
        &v64(&left.0),
        &v64(&(G::left_jacobian(u) * d.0)),
        bound,
        &format!("log(exp(u + δ) exp(u)⁻¹) = J_l(u) δ + O(δ²), |δ| = {h:e}"),
    )
}

/// Runs the kit on `G`, Jacobians included, over `cases` random samples and at every edge
/// tangent; panics with the first failure (shrunk to a minimal case) and what it checked, at
/// the caller's line.
#[track_caller]
pub fn test_suite<G: GroupUnderTest<N> + LieJacobians<N>, const N: usize>(cases: u32)
where
    G::Scalar: Real,
{
    run::<G, N>(
        cases,
        |u, injective, at| {
            check_exp_log::<G, N>(u, injective, at)?;
            check_jacobians::<G, N>(u, at)
        },
        |u, v| {
            check_jacobians::<G, N>(u, "")?;
            perturbation::<G, N>(u, v)
        },
    );
}

/// Runs the kit on a group without closed-form Jacobians (every check but those of
/// [`LieJacobians`]).
#[track_caller]
pub fn test_group_axioms<G: GroupUnderTest<N>, const N: usize>(cases: u32)
where
    G::Scalar: Real,
{
    run::<G, N>(cases, check_exp_log::<G, N>, |_, _| Ok(()));
}

type Check = Result<(), TestCaseError>;

#[track_caller]
fn run<G: GroupUnderTest<N>, const N: usize>(
    cases: u32,
    at_edge: impl Fn(&Twist<G::Scalar, N>, bool, &str) -> Check,
    extra: impl Fn(&Twist<G::Scalar, N>, &Twist<G::Scalar, N>) -> Check,
) where
    G::Scalar: Real,
{
    for (u, injective) in G::edge_tangents() {
        let norm = u.0.iter().fold(0.0f64, |a, b| a.max(b.to_f64().abs()));
        let at = format!(" at the edge tangent {:?} (max |uᵢ| = {norm:e})", v64(&u.0));
        if let Err(e) = at_edge(&u, injective, &at) {
            panic!("{}: {e}", core::any::type_name::<G>());
        }
    }
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    });
    let momenta = proptest::collection::vec(-5.0..5.0f64, N)
        .prop_map(|v| Momentum::from_fn(|i| <G::Scalar as Scalar>::from_f64(v[i])));
    let strategy = (
        G::elements(),
        G::elements(),
        G::elements(),
        G::tangents(),
        G::tangents(),
        momenta,
    );
    if let Err(e) = runner.run(&strategy, |(x, y, z, u, v, p)| {
        check_sample::<G, N>(&x, &y, &z, &u, &v, &p)?;
        extra(&u, &v)
    }) {
        panic!("{}: {e}", core::any::type_name::<G>());
    }
}

/// Rotation angles where the crate's series switch, both sides by a relative `1e-3`, for a
/// scalar: `EPS_ROOT[5]` (the `sinc`-type closed forms), the 1 rad switch of the cancelling
/// forms, and the quaternion-log switch `2 atan(EPS_ROOT[3])`; with angles near zero.
pub fn switch_angles<S: Real>() -> Vec<f64> {
    let switches = [
        S::EPS_ROOT[5],
        crate::series::CANCELLATION_SWITCH,
        2.0 * S::EPS_ROOT[3].atan(),
    ];
    let mut v: Vec<f64> = switches
        .iter()
        .flat_map(|t| [t * (1.0 - 1e-3), t * (1.0 + 1e-3)])
        .collect();
    v.extend([0.0, 1e-12, 1e-6, 1e-3, 0.5, 2.0]);
    v
}

/// Angles at the injectivity boundary: just below `π` (by `√ε`), and `π` itself.
pub fn boundary_angles<S: Real>() -> [f64; 2] {
    [PI - 1e-9 * (S::EPSILON / f64::EPSILON).sqrt(), PI]
}

/// Angles of every regime: near zero, straddling every switch point, generic, near and at `π`,
/// and above `2π` (for elements).
pub fn angles<S: Real>() -> BoxedStrategy<f64> {
    prop_oneof![
        (-12.0..-3.0f64).prop_map(|e| 10f64.powf(e)),
        proptest::sample::select(switch_angles::<S>()),
        0.0..PI,
        (1.0..9.0f64).prop_map(|e| PI - 10f64.powf(-e)),
        Just(PI),
        2.0 * PI..4.0 * PI,
    ]
    .boxed()
}

/// Angles strictly inside the injectivity radius: up to `π - 1e-9` in f64 (the same margin in
/// units of `√ε` for other scalars).
pub fn injective_angles<S: Real>() -> BoxedStrategy<f64> {
    let limit = boundary_angles::<S>()[0];
    angles::<S>()
        .prop_filter("inside π", move |t| *t <= limit)
        .boxed()
}

/// A unit vector in a random direction.
pub fn unit_vector() -> BoxedStrategy<Vector3<f64>> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not degenerate", |(a, b, c)| a * a + b * b + c * c > 1e-2)
        .prop_map(|(a, b, c)| Vector3::new(a, b, c).normalize())
        .boxed()
}

fn twist<S: Scalar, const N: usize>(v: &[f64]) -> Twist<S, N> {
    Twist::from_fn(|i| S::from_f64(v[i]))
}

/// A rotation vector from an angle strategy and a random axis.
fn rotation_vector(angles: BoxedStrategy<f64>) -> BoxedStrategy<[f64; 3]> {
    (angles, unit_vector())
        .prop_map(|(t, a)| [a.x * t, a.y * t, a.z * t])
        .boxed()
}

/// `(signed angle, translation)` tangents of a planar group.
fn planar(angles: BoxedStrategy<f64>) -> BoxedStrategy<[f64; 3]> {
    (angles, any::<bool>(), -3.0..3.0f64, -3.0..3.0f64)
        .prop_map(|(t, neg, a, b)| [if neg { -t } else { t }, a, b])
        .boxed()
}

fn spatial(angles: BoxedStrategy<f64>) -> BoxedStrategy<[f64; 6]> {
    (
        rotation_vector(angles),
        proptest::array::uniform3(-3.0..3.0f64),
    )
        .prop_map(|(w, v)| [w[0], w[1], w[2], v[0], v[1], v[2]])
        .boxed()
}

/// Edge tangents from angles: `make(angle, injective)` for every switch and boundary angle.
fn edges<T>(s: [f64; 2], switches: Vec<f64>, make: impl Fn(f64) -> T) -> Vec<(T, bool)> {
    let mut v: Vec<(T, bool)> = switches.into_iter().map(|t| (make(t), true)).collect();
    v.push((make(s[0]), true));
    v.push((make(s[1]), false));
    // long vectors wrap
    v.push((make(3.0 * PI + 0.25), false));
    v
}

/// Coordinates `c` followed by further values (a translation, a momentum).
fn with<'a, S: Real + 'a>(mut c: Vec<f64>, more: impl Iterator<Item = &'a S>) -> Vec<f64> {
    c.extend(more.map(|x| x.to_f64()));
    c
}

/// An oblique fixed axis for the edge tangents.
fn axis() -> Vector3<f64> {
    Vector3::new(0.48, -0.6, 0.64)
}

impl<S: Real> GroupUnderTest<1> for SO2<S> {
    fn elements() -> BoxedStrategy<Self> {
        (-4.0 * PI..4.0 * PI)
            .prop_map(|t| SO2::from_angle(S::from_f64(t)))
            .boxed()
    }
    fn tangents() -> BoxedStrategy<Twist<S, 1>> {
        (injective_angles::<S>(), any::<bool>())
            .prop_map(|(t, neg)| twist(&[if neg { -t } else { t }]))
            .boxed()
    }
    fn coords(&self) -> Vec<f64> {
        std::vec![self.re().to_f64(), self.im().to_f64()]
    }
    fn edge_tangents() -> Vec<(Twist<S, 1>, bool)> {
        let mut v = edges(boundary_angles::<S>(), switch_angles::<S>(), |t| {
            twist::<S, 1>(&[t])
        });
        v.extend(edges(boundary_angles::<S>(), std::vec![], |t| {
            twist::<S, 1>(&[-t])
        }));
        v
    }
}

impl<S: Real> GroupUnderTest<3> for SE2<S> {
    fn elements() -> BoxedStrategy<Self> {
        planar(angles::<S>())
            .prop_map(|u| SE2::exp(&twist(&u)))
            .boxed()
    }
    fn tangents() -> BoxedStrategy<Twist<S, 3>> {
        planar(injective_angles::<S>())
            .prop_map(|u| twist(&u))
            .boxed()
    }
    fn coords(&self) -> Vec<f64> {
        with(self.rotation.coords(), self.translation.iter())
    }
    fn edge_tangents() -> Vec<(Twist<S, 3>, bool)> {
        let v = Vector2::new(1.3, -0.7);
        let mut e = edges(boundary_angles::<S>(), switch_angles::<S>(), |t| {
            twist::<S, 3>(&[t, v[0], v[1]])
        });
        e.extend(edges(boundary_angles::<S>(), std::vec![], |t| {
            twist::<S, 3>(&[-t, v[0], v[1]])
        }));
        e
    }
}

impl<S: Real> GroupUnderTest<3> for SO3<S> {
    fn elements() -> BoxedStrategy<Self> {
        rotation_vector(angles::<S>())
            .prop_map(|w| SO3::exp(&twist(&w)))
            .boxed()
    }
    fn tangents() -> BoxedStrategy<Twist<S, 3>> {
        rotation_vector(injective_angles::<S>())
            .prop_map(|w| twist(&w))
            .boxed()
    }
    fn coords(&self) -> Vec<f64> {
        self.matrix().iter().map(|x| x.to_f64()).collect()
    }
    fn edge_tangents() -> Vec<(Twist<S, 3>, bool)> {
        let a = axis();
        edges(boundary_angles::<S>(), switch_angles::<S>(), |t| {
            twist::<S, 3>(&[a.x * t, a.y * t, a.z * t])
        })
    }
}

impl<S: Real> GroupUnderTest<6> for SE3<S> {
    fn elements() -> BoxedStrategy<Self> {
        spatial(angles::<S>())
            .prop_map(|u| SE3::exp(&twist(&u)))
            .boxed()
    }
    fn tangents() -> BoxedStrategy<Twist<S, 6>> {
        spatial(injective_angles::<S>())
            .prop_map(|u| twist(&u))
            .boxed()
    }
    fn coords(&self) -> Vec<f64> {
        with(self.rotation.coords(), self.translation.iter())
    }
    fn edge_tangents() -> Vec<(Twist<S, 6>, bool)> {
        let a = axis();
        edges(boundary_angles::<S>(), switch_angles::<S>(), |t| {
            twist::<S, 6>(&[a.x * t, a.y * t, a.z * t, 1.3, -0.7, 2.1])
        })
    }
    /// The SE(3) Jacobian's coupling block composes many products.
    fn tolerance() -> f64 {
        8000.0 * S::EPSILON
    }
}

/// The cotangent group of any tested group: elements `(Q, P)` with `Q` from `G` and random
/// momenta, tangents `(ξ, η)` with `ξ` from `G`.
impl<G, const N: usize, const M: usize> GroupUnderTest<M> for Cotangent<G, N>
where
    G: GroupUnderTest<N> + LieJacobians<N>,
    Dim<N>: TwiceDim<M>,
    G::Scalar: Real,
{
    fn elements() -> BoxedStrategy<Self> {
        (G::elements(), proptest::collection::vec(-4.0..4.0f64, N))
            .prop_map(|(q, p)| {
                Cotangent::new(
                    q,
                    Momentum::from_fn(|i| <G::Scalar as Scalar>::from_f64(p[i])),
                )
            })
            .boxed()
    }
    fn tangents() -> BoxedStrategy<Twist<G::Scalar, M>> {
        (G::tangents(), proptest::collection::vec(-2.0..2.0f64, N))
            .prop_map(|(xi, eta)| {
                Self::join(
                    &xi,
                    &Momentum::from_fn(|i| <G::Scalar as Scalar>::from_f64(eta[i])),
                )
            })
            .boxed()
    }
    fn coords(&self) -> Vec<f64> {
        with(self.q.coords(), self.p.0.iter())
    }
    fn edge_tangents() -> Vec<(Twist<G::Scalar, M>, bool)> {
        let eta = Momentum::from_fn(|i| <G::Scalar as Scalar>::from_f64(0.7 - 0.3 * i as f64));
        G::edge_tangents()
            .into_iter()
            .map(|(xi, inj)| (Self::join(&xi, &eta), inj))
            .collect()
    }
    /// Four times the base group's: the cotangent operations compose its maps.
    fn tolerance() -> f64 {
        4.0 * G::tolerance()
    }
}
