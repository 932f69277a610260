//! Arguments of the generated functions from the generic types; strategies from the reference
//! suite (`kirchhoff-proofs`).

pub use kirchhoff_proofs::strategies::{desired, spd, state};

use kirchhoff_codegen::{Arguments, Body, StoreArguments};
use kirchhoff_dynamics::controller::{SE3Tracker, Tracker};
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_dynamics::vehicle;
use kirchhoff_generated::{f32 as g32, f64 as g64};
use kirchhoff_generated_functions::{ControlLaw, TrackingArgs, lyapunov_args, tracking_args};
use kirchhoff_lie::nalgebra::{Matrix3, Vector3};
use kirchhoff_lie::{SE3, SE3Cotangent, Scalar};
use kirchhoff_proofs::rational::Q;
use proptest::prelude::*;

/// The arguments of the SE(3) functions, as the generated struct's storage (filled from the
/// library values by the declaration's own `StoreArguments`: the layout is written once, by
/// the generator).
#[derive(Clone, Copy, Debug)]
pub struct Args(pub [f64; g64::TrackingArgs::LEN]);

impl Args {
    /// The arguments at a state, desired sample and controller.
    pub fn new(x: &SE3Cotangent<f64>, d: &Desired<SE3<f64>, 6>, t: &SE3Tracker<f64>) -> Self {
        Self::of(&tracking_args(x, d, t))
    }

    /// The arguments of library values.
    pub fn of(a: &TrackingArgs<f64>) -> Self {
        Self(
            a.storage()
                .try_into()
                .expect("the generated struct's length"),
        )
    }

    /// The generated f64 struct.
    pub fn tracking(&self) -> g64::TrackingArgs {
        g64::TrackingArgs::from_storage(&self.0)
    }

    /// The arguments with the generated struct changed by `f`.
    pub fn with(&self, f: impl FnOnce(&mut g64::TrackingArgs)) -> Self {
        let mut g = self.tracking();
        f(&mut g);
        Self(g.to_storage())
    }

    /// The library values.
    pub fn library(&self) -> TrackingArgs<f64> {
        TrackingArgs::read(&self.0)
    }

    /// The generated f64 struct of the Lyapunov functions.
    pub fn lyapunov(&self) -> g64::LyapunovArgs {
        let s = lyapunov_args(&self.library()).storage();
        g64::LyapunovArgs::from_storage(&s.try_into().expect("the generated struct's length"))
    }

    /// `u` from the generated f64 code.
    pub fn control_law(&self) -> [f64; 6] {
        g64::control_law(&self.tracking())
    }

    /// `u` and its 6x12 Jacobian from the generated f64 code.
    pub fn control_law_jacobian(&self) -> ([f64; 6], [[f64; 12]; 6]) {
        g64::control_law_jacobian(&self.tracking())
    }

    /// `u` from the generated f32 code, the arguments rounded to f32.
    pub fn control_law_f32(&self) -> [f32; 6] {
        g32::control_law(&g32::TrackingArgs::from_storage(&self.0.map(|x| x as f32)))
    }

    /// The arguments rounded to f32 (as f64 values): what [`Args::control_law_f32`] computes
    /// with.
    pub fn rounded_to_f32(&self) -> Self {
        Self(self.0.map(|x| x as f32 as f64))
    }

    /// `u` of these very arguments, computed exactly over the rationals by the declaration's
    /// body (the generic `Tracker::wrench_with_error`, with `Q_E` from
    /// `error::se3::error_pose`, as the generator traces it) and rounded once to f64: the
    /// reference the floating-point evaluations are measured against.
    pub fn exact_control_law(&self) -> [f64; 6] {
        Q::scope(|| {
            let a = TrackingArgs::<Q>::read(&self.0.map(Q::from_f64));
            let w = ControlLaw::eval(&a);
            std::array::from_fn(|i| w.0[i].to_f64())
        })
    }
}

/// `max|a - b| / (ε max|b|)`: the error of `a` in units of the last place of `b`'s largest
/// component (`ε` the machine epsilon `a` was computed with).
pub fn ulps_of_scale(a: &[f64], b: &[f64], eps: f64) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let d = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    d / (eps * scale)
}

/// A random controller on the BlueROV2 (diagonal `K^R_p`, as in the benchmark signature).
pub fn tracker() -> impl Strategy<Value = SE3Tracker<f64>> {
    (
        proptest::array::uniform3(0.5..10.0f64),
        spd(5.0),
        spd(5.0),
        spd(5.0),
    )
        .prop_map(|(k, a, b, c)| Tracker {
            inertia: vehicle::bluerov2::inertia(),
            gains: SE3Gains::new(Matrix3::from_diagonal(&Vector3::from(k)), a, b, c)
                .expect("valid gains"),
        })
}

/// `|a - b| ≤ tol · (1 + max|b|)`.
pub fn close(a: &[f64], b: &[f64], tol: f64) -> Result<(), String> {
    let scale = 1.0 + b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let d = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    if d <= tol * scale {
        Ok(())
    } else {
        Err(format!("difference {d:e} > {:e}", tol * scale))
    }
}

/// Random arguments of the planar law: a pose and momentum on Cybership II, a desired sample,
/// random gains.
pub fn planar_args() -> impl Strategy<Value = kirchhoff_generated_functions::planar::PlanarArgs<f64>>
{
    use kirchhoff_generated_functions::planar::PlanarArgs;
    use kirchhoff_lie::nalgebra::{Matrix2, Vector2};
    use kirchhoff_lie::{Momentum, SE2, SE2Cotangent, SO2};
    let pose = (-3.2..3.2f64, -5.0..5.0f64, -5.0..5.0f64)
        .prop_map(|(a, x, y)| SE2::new(SO2::from_angle(a), Vector2::new(x, y)));
    let mom = proptest::array::uniform3(-3.0..3.0f64).prop_map(|m| Momentum::from_fn(|i| m[i]));
    let spd2 = (0.5..5.0f64, 0.5..5.0f64, -0.4..0.4f64)
        .prop_map(|(a, b, c)| Matrix2::new(a, c * a.min(b), c * a.min(b), b));
    (
        pose.clone(),
        mom.clone(),
        pose,
        mom.clone(),
        mom,
        (0.5..20.0f64, 0.5..20.0f64),
        spd2.clone(),
        spd2,
    )
        .prop_map(
            |(q, p, q_d, p_d, w_d, (k_rp, k_rd), k_xp, k_xd)| PlanarArgs {
                x: SE2Cotangent::new(q, p),
                q_d,
                p_d,
                w_d,
                i_inv: *kirchhoff_dynamics::vehicle::cybership2::inertia().inverse(),
                k_rp,
                k_rd,
                k_xp,
                k_xd,
            },
        )
}

/// Outputs as one flat list of f64.
pub trait Flat {
    fn flat(&self, out: &mut Vec<f64>);
}
impl Flat for f64 {
    fn flat(&self, out: &mut Vec<f64>) {
        out.push(*self);
    }
}
impl Flat for f32 {
    fn flat(&self, out: &mut Vec<f64>) {
        out.push(f64::from(*self));
    }
}
impl<T: Flat, const N: usize> Flat for [T; N] {
    fn flat(&self, out: &mut Vec<f64>) {
        self.iter().for_each(|x| x.flat(out));
    }
}
impl<A: Flat, B: Flat> Flat for (A, B) {
    fn flat(&self, out: &mut Vec<f64>) {
        self.0.flat(out);
        self.1.flat(out);
    }
}

/// Every generated Rust function by name, called on stored entries (converted to the module's
/// scalar); an unknown name fails, so the list covers `functions::all()`.
#[macro_export]
macro_rules! rust_outputs {
    ($m:ident, $ty:ty, $name:expr, $s:expr) => {{
        use kirchhoff_generated::$m as k;
        use $crate::generated::common::Flat as _;
        let s: Vec<$ty> = $s.iter().map(|x| *x as $ty).collect();
        let mut v = Vec::new();
        macro_rules! call {
            ($args:ident, $f:ident) => {
                k::$f(&k::$args::from_storage(&s[..].try_into().expect("length"))).flat(&mut v)
            };
        }
        match $name {
            "control_law" => call!(TrackingArgs, control_law),
            "control_law_jacobian" => call!(TrackingArgs, control_law_jacobian),
            "lyapunov" => call!(LyapunovArgs, lyapunov),
            "lyapunov_gradient" => call!(LyapunovArgs, lyapunov_gradient),
            "closed_loop" => call!(TrackingArgs, closed_loop),
            "closed_loop_jacobian" => call!(TrackingArgs, closed_loop_jacobian),
            "planar_law" => call!(PlanarArgs, planar_law),
            "planar_law_jacobian" => call!(PlanarArgs, planar_law_jacobian),
            other => panic!("a generated function this test does not call: {other}"),
        }
        v
    }};
}

/// The derivative at 0 of `f` by central differences with one Richardson extrapolation,
/// `(4 D(h/2) - D(h)) / 3` with `D(h) = (f(h) - f(-h)) / 2h`: truncation `O(h⁴)`, round-off
/// about `ε |f| / h`, so that `h = 1e-3` leaves about `1e-12 |f|` for smooth `f` (a plain
/// central difference at `h = 1e-6` leaves `1e-10 |f|` of round-off and fails a `1e-6`
/// tolerance where `|f|` is large against the derivative).
pub fn derivative(f: impl Fn(f64) -> Vec<f64>, h: f64) -> Vec<f64> {
    let d = |h: f64| -> Vec<f64> {
        let (p, m) = (f(h), f(-h));
        p.iter().zip(&m).map(|(p, m)| (p - m) / (2.0 * h)).collect()
    };
    let (coarse, fine) = (d(h), d(h / 2.0));
    fine.iter()
        .zip(&coarse)
        .map(|(f, c)| (4.0 * f - c) / 3.0)
        .collect()
}
