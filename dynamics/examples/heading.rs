//! The user guide's controller of your own: a heading loop on SO(2), start to finish
//! (`cargo run --release -p kirchhoff-dynamics --example heading`). `docs/guide.md` quotes this
//! file; a test keeps the two equal.

use kirchhoff_dynamics::closed_loop::{ClosedLoop, StepSettings, simulate};
use kirchhoff_dynamics::controller::{Tracker, TrackingGains};
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::model::LiePoisson;
use kirchhoff_dynamics::trajectory::{Curve, CurveTrajectory};
use kirchhoff_lie::nalgebra::{Matrix1, Vector1};
use kirchhoff_lie::{Momentum, Real, SO2, SO2Cotangent, Scalar, Twist, Wrench};

fn main() {
    // 1. The group: SO(2) (or your own, `docs/adding-a-group.md`). 2. The inertia, validated.
    let inertia = Inertia::new(Matrix1::new(2.76)).unwrap(); // kg m², yaw with added inertia

    // 3. A potential with its minimum at the identity, its gradient, and a damping.
    struct Heading {
        k_p: f64,
        k_d: f64,
    }
    impl<S: Scalar> TrackingGains<SO2<S>, 1> for Heading {
        fn potential(&self, r: &SO2<S>) -> S {
            // k (1 - cos ψ) as a sum of squares: ½ k ((1 - cos ψ)² + sin² ψ)
            let a = S::one() - r.re();
            S::from_f64(self.k_p) * (a * a + r.im() * r.im()) * S::half()
        }
        fn potential_gradient(&self, r: &SO2<S>) -> Momentum<S, 1> {
            Momentum(Vector1::new(S::from_f64(self.k_p) * r.im())) // d/dt Φ = k sin ψ · ψ̇
        }
        fn damping(&self, u: &Twist<S, 1>) -> Wrench<S, 1> {
            Momentum(u.0 * S::from_f64(self.k_d))
        }
    }

    // 4. The desired trajectory, written once for every scalar: U_d, P_d, W_d by dual numbers.
    struct Sweep;
    impl Curve<1> for Sweep {
        type Group<T: Real> = SO2<T>;
        fn at<T: Real>(&self, t: T) -> SO2<T> {
            SO2::from_angle(T::from_f64(1.2) * (T::from_f64(0.3) * t).sin())
        }
    }

    // 5. The tracker, and 6. the closed loop, simulated with a Lie-group integrator.
    let tracker = Tracker::new(inertia, Heading { k_p: 8.0, k_d: 6.0 });
    let plant = LiePoisson::<SO2<f64>, 1>::new(inertia);
    let reference = CurveTrajectory::new(Sweep, inertia);
    let loop_ = ClosedLoop::new(&plant, &tracker, &reference);
    let x0 = SO2Cotangent::new(SO2::from_angle(2.0), Momentum::zero());
    let mut l = Vec::new();
    simulate(
        &loop_,
        x0,
        &StepSettings::new(1e-2, 20.0, 10).unwrap(),
        |s| l.push(s.lyapunov),
    )
    .unwrap();
    // the theorem: L_E never increases, and the heading converges (here by 15 orders in 20 s;
    // below about 1e-21 the round-off of the state makes L_E fluctuate)
    assert!(l.windows(2).all(|w| w[1] <= w[0] * (1.0 + 1e-12)));
    assert!(l.last().unwrap() / l[0] < 1e-15);
    println!("ok");
}
