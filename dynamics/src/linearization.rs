//! Linearisations of the SE(3) loop in the coordinates `(δθ, x, π, p)` (the rotation perturbed
//! on the right, `R exp(δθ^×)`, the position inertial, the momenta body-frame), by dual numbers
//! of the generic code: the plant's `A`, `B`, the law's `K`, the continuous closed loop
//! `A + BK` and the sampled one `e^{AT} + ∫₀ᵀ e^{As} ds B K` (`docs/math.md`, section 10). Used by
//! the study of the inertial origin (`cargo run --release -p kirchhoff-sim --example
//! origin_study`).

use crate::controller::SE3Tracker;
use crate::model::LiePoisson;
use crate::tracking_error::Desired;
#[cfg(feature = "study")]
use kirchhoff_lie::nalgebra::DMatrix;
use kirchhoff_lie::nalgebra::{Matrix3, SMatrix, Vector3};
use kirchhoff_lie::{Dual, Momentum, SE3, SE3Cotangent, SO3, Scalar, Wrench, skew};

/// A state as dual constants, seeded along coordinate `j` of `(δθ, x, π, p)`: the rotation
/// `R (I + ε e_j^×)` (exactly orthogonal to first order), the others plainly.
pub fn perturb<S: Scalar>(x: &SE3Cotangent<S>, j: usize) -> SE3Cotangent<Dual<S>> {
    let c = |v: S| Dual::constant(v);
    let mut y = SE3Cotangent::new(
        SE3::new(
            SO3::from_matrix_unchecked(x.q.rotation.matrix().map(c)),
            x.q.translation.map(c),
        ),
        Momentum(x.p.0.map(c)),
    );
    let one = Dual::new(S::zero(), S::one());
    if j < 3 {
        let mut e = Vector3::zeros();
        e[j] = one;
        let r = y.q.rotation.matrix() * (Matrix3::identity() + skew(&e));
        y.q.rotation = SO3::from_matrix_unchecked(r);
    } else if j < 6 {
        y.q.translation[j - 3].du = S::one();
    } else if j < 12 {
        y.p.0[j - 6].du = S::one();
    }
    y
}

/// `(ω, R v, π̇, ṗ)` of the ideal plant under a wrench.
fn rates<S: Scalar>(
    plant: &LiePoisson<SE3<S>, 6>,
    x: &SE3Cotangent<S>,
    w: &Wrench<S, 6>,
) -> [S; 12] {
    let (u, pdot) = plant.lie_poisson(&x.p, w);
    let (om, v) = u.split();
    let xdot = x.q.rotation.act(&v);
    core::array::from_fn(|i| match i {
        0..3 => om[i],
        3..6 => xdot[i - 3],
        _ => pdot.0[i - 6],
    })
}

/// The ideal plant's `A = ∂(ω, Rv, π̇, ṗ)/∂(δθ, x, π, p)` (12 x 12) and `B = ∂/∂W` (12 x 6) at a
/// state under a wrench.
pub fn plant(
    plant: &LiePoisson<SE3<f64>, 6>,
    x: &SE3Cotangent<f64>,
    w: &Wrench<f64, 6>,
) -> (SMatrix<f64, 12, 12>, SMatrix<f64, 12, 6>) {
    let dp = LiePoisson::<SE3<Dual<f64>>, 6>::new(plant.inertia.cast());
    let wd = Momentum(w.0.map(Dual::constant));
    let mut a = SMatrix::zeros();
    for j in 0..12 {
        let r = rates(&dp, &perturb(x, j), &wd);
        for i in 0..12 {
            a[(i, j)] = r[i].du;
        }
    }
    let xd = perturb(x, 12);
    let mut b = SMatrix::zeros();
    for j in 0..6 {
        let mut wj = wd;
        wj.0[j].du = 1.0;
        let r = rates(&dp, &xd, &wj);
        for i in 0..12 {
            b[(i, j)] = r[i].du;
        }
    }
    (a, b)
}

/// The paper's law's Jacobian `K = ∂W/∂(δθ, x, π, p)` (6 x 12) at a state and desired sample.
pub fn law(
    tracker: &SE3Tracker<f64>,
    x: &SE3Cotangent<f64>,
    d: &Desired<SE3<f64>, 6>,
) -> SMatrix<f64, 6, 12> {
    let dt = SE3Tracker::new(tracker.inertia.cast(), tracker.gains.cast());
    let dd = d.cast();
    jacobian(x, |y| dt.wrench(y, &dd))
}

/// The slowest decay rate `min -Re λ` (1/s) of the frozen-time linearised closed loop `A + B K`
/// of the ideal plant at the desired sample `d`, under the paper's law or the body-frame law
/// (same inertia and gains). NaN where the eigenvalues cannot be computed or one has a
/// non-negative real part. A sweep uses it to warn of a horizon too short to converge in.
pub fn slowest_rate(
    tracker: &SE3Tracker<f64>,
    frame: crate::body_frame::ErrorFrame,
    plant_model: &LiePoisson<SE3<f64>, 6>,
    d: &Desired<SE3<f64>, 6>,
) -> f64 {
    let x = d.state();
    let (a, b) = plant(plant_model, &x, &d.w);
    let k = match frame {
        crate::body_frame::ErrorFrame::Spatial => law(tracker, &x, d),
        crate::body_frame::ErrorFrame::Body => {
            let t = crate::body_frame::BodyFrameTracker::new(
                tracker.inertia.cast(),
                tracker.gains.cast(),
            );
            let dd = d.cast();
            jacobian(&x, |y| t.wrench(y, &dd))
        }
    };
    let eigenvalues = (a + b * k).complex_eigenvalues();
    // `f64::min` passes over a NaN: an eigenvalue that is not finite makes the rate NaN
    if eigenvalues
        .iter()
        .any(|z| !(z.re.is_finite() && z.im.is_finite()))
    {
        return f64::NAN;
    }
    let slowest = eigenvalues
        .iter()
        .map(|z| -z.re)
        .fold(f64::INFINITY, f64::min);
    if slowest > 0.0 { slowest } else { f64::NAN }
}

/// The Jacobian `∂W/∂(δθ, x, π, p)` (6 x 12) at `x` of any law written over dual numbers (the
/// body-frame tracker's, a scheduled one, ...).
pub fn jacobian(
    x: &SE3Cotangent<f64>,
    wrench: impl Fn(&SE3Cotangent<Dual<f64>>) -> Wrench<Dual<f64>, 6>,
) -> SMatrix<f64, 6, 12> {
    let mut k = SMatrix::zeros();
    for j in 0..12 {
        let w = wrench(&perturb(x, j));
        for i in 0..6 {
            k[(i, j)] = w.0[i].du;
        }
    }
    k
}

#[cfg(feature = "study")]
/// The largest `|λ|` of a square matrix's eigenvalues (faer's eigensolver); NaN if it fails.
pub fn spectral_radius(m: &DMatrix<f64>) -> f64 {
    let f = faer::Mat::<f64>::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)]);
    match f.eigenvalues() {
        Ok(e) => e.iter().map(|z| z.norm()).fold(0.0, f64::max),
        Err(_) => f64::NAN,
    }
}

#[cfg(feature = "study")]
/// The sampled closed loop over a period `T`: `e^{AT} + ∫₀ᵀ e^{As} ds B K`, from the
/// exponential of `[[A, B], [0, 0]] T`.
pub fn sampled(
    a: &SMatrix<f64, 12, 12>,
    b: &SMatrix<f64, 12, 6>,
    k: &SMatrix<f64, 6, 12>,
    period: f64,
) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(18, 18);
    m.view_mut((0, 0), (12, 12)).copy_from(&(a * period));
    m.view_mut((0, 12), (12, 6)).copy_from(&(b * period));
    let e = m.exp();
    let phi = e.view((0, 0), (12, 12)).into_owned();
    let gamma = e.view((0, 12), (12, 6)).into_owned();
    phi + gamma * DMatrix::from_iterator(6, 12, k.iter().copied())
}

#[cfg(feature = "study")]
/// The largest control period for which the sampled loop is stable (spectral radius below
/// `1 + 1e-9`: the slow modes' eigenvalues are within round-off of 1 at tiny periods):
/// scanned on a logarithmic grid from `1e-10` s and refined by bisection to a relative `1e-8`
/// (so that every digit the studies print was computed); `f64::INFINITY`
/// if stable up to 10 s, `0` if unstable at `1e-10` s.
pub fn sampled_limit(
    a: &SMatrix<f64, 12, 12>,
    b: &SMatrix<f64, 12, 6>,
    k: &SMatrix<f64, 6, 12>,
) -> f64 {
    let stable = |t: f64| spectral_radius(&sampled(a, b, k, t)) < 1.0 + 1e-9;
    let mut lo = 1e-10;
    if !stable(lo) {
        return 0.0;
    }
    let mut hi = lo;
    while stable(hi) {
        lo = hi;
        hi *= 1.5;
        if hi > 10.0 {
            return f64::INFINITY;
        }
    }
    while hi / lo > 1.0 + 1e-8 {
        let mid = libm::sqrt(lo * hi);
        if stable(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

#[cfg(feature = "study")]
/// The laws of the study of the inertial origin (`docs/math.md`, sections 10 and 12).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OriginCandidate {
    /// The paper's law about a fixed origin.
    Fixed,
    /// The paper's law with the origin at the desired position (re-anchored at a sample).
    Reanchored,
    /// The paper's law with `K^x_d / (1 + |x_d|²)` (`|x_d|` in metres).
    DampingScheduled,
    /// The body-frame law ([`BodyFrameTracker`](crate::body_frame::BodyFrameTracker)).
    BodyFrame,
}

#[cfg(feature = "study")]
/// The frozen-time linearised loop at the desired sample `d` placed `distance` from the origin
/// along `direction` (unit): `(stiffest |λ|, slowest stable control rate in Hz)` of `candidate`.
pub fn origin_study(
    tracker: &SE3Tracker<f64>,
    plant_model: &LiePoisson<SE3<f64>, 6>,
    d: &Desired<SE3<f64>, 6>,
    direction: &Vector3<f64>,
    distance: f64,
    candidate: OriginCandidate,
) -> (f64, f64) {
    let (a, b) = plant(plant_model, &d.state(), &d.w);
    let mut d = *d;
    d.q.translation = match candidate {
        OriginCandidate::Reanchored => Vector3::zeros(),
        _ => direction * distance,
    };
    let k = match candidate {
        OriginCandidate::Fixed | OriginCandidate::Reanchored => law(tracker, &d.state(), &d),
        OriginCandidate::DampingScheduled => {
            let mut t = *tracker;
            t.gains.k_xd /= 1.0 + distance * distance;
            law(&t, &d.state(), &d)
        }
        OriginCandidate::BodyFrame => {
            let t = crate::body_frame::BodyFrameTracker::new(
                tracker.inertia.cast(),
                tracker.gains.cast(),
            );
            let dd = d.cast();
            jacobian(&d.state(), |y| t.wrench(y, &dd))
        }
    };
    let closed = DMatrix::from_iterator(12, 12, (a + b * k).iter().copied());
    (spectral_radius(&closed), 1.0 / sampled_limit(&a, &b, &k))
}
