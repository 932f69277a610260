//! The paper's scenario with the generated controller in the loop gives the generic trajectory
//! to round-off; the f32 law along it agrees with f64.

use super::common::Args;
use kirchhoff_dynamics::integrator::{PhaseFlow, rkmk4_step};
use kirchhoff_dynamics::model::Plant;
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_dynamics::trajectory::Trajectory;
use kirchhoff_lie::{LieGroup, Momentum, SE3, SE3Cotangent, Twist};
use kirchhoff_sim::scenario::{Run, Scenario};

/// The closed loop with the generated f64 law.
struct Generated<'a>(&'a Run);

impl PhaseFlow<SE3<f64>, 6> for Generated<'_> {
    fn rates(&self, t: f64, x: &SE3Cotangent<f64>) -> (Twist<f64, 6>, Momentum<f64, 6>) {
        let d: Desired<SE3<f64>, 6> = self.0.helix.desired(t);
        let u = Args::new(x, &d, &self.0.tracker).control_law();
        self.0.plant.rates(x, &Momentum::from_fn(|i| u[i]))
    }
}

#[test]
fn scenario_with_the_generated_controller_matches_the_generic_one() {
    let run = Scenario::paper().build().unwrap();
    let generic = run.samples().expect("the scenario integrates");
    let flow = Generated(&run);
    let h = run.settings.step();
    let mut x = run.x0;
    let mut worst = 0.0f64;
    let mut k_out = 0;
    for k in 0..run.settings.steps() {
        x = rkmk4_step(&flow, k as f64 * h, &x, h);
        if (k + 1) % run.settings.output_every() == 0 {
            k_out += 1;
            let g = &generic[k_out].x;
            let dq = g.q.inverse().compose(&x.q).log().0.norm();
            let dp = (g.p - x.p).0.norm();
            worst = worst.max(dq + dp);
        }
    }
    // the closed loop contracts, so round-off differences (different association orders) stay
    // at round-off
    assert!(
        worst < 1e-10,
        "generated and generic trajectories differ by {worst:e}"
    );
}

#[test]
fn f32_law_along_the_paper_scenario() {
    let run = Scenario::paper().build().unwrap();
    let mut worst = 0.0f64;
    for s in run
        .samples()
        .expect("the scenario integrates")
        .iter()
        .step_by(50)
    {
        let a = Args::new(&s.x, &s.desired, &run.tracker);
        let u64 = a.control_law();
        let u32 = a.control_law_f32();
        let scale = 1.0 + u64.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for k in 0..6 {
            worst = worst.max((u32[k] as f64 - u64[k]).abs() / scale);
        }
    }
    // stated tolerance: 1e-4 of the wrench scale along the scenario (observed: 2.4e-5, at the
    // initial 4.8 rad error where the wrench is largest)
    assert!(
        worst < 1e-4,
        "f32 deviates by {worst:e} of the wrench scale"
    );
}
