//! The states the firmware evaluates: samples of the paper's closed-loop scenario (the
//! BlueROV2 on the helix from the 4.8 rad initial error) and of the planar scenario (CyberShip
//! II on the figure-eight), as the stored entries of each generated argument struct. Shared by
//! the firmware's build script, which embeds them, and the host test, which recomputes the
//! reference values from them.

use kirchhoff_codegen::StoreArguments;
use kirchhoff_generated_functions::planar::planar_args;
use kirchhoff_generated_functions::{lyapunov_args, tracking_args};
use kirchhoff_sim::planar::PlanarScenario;
use kirchhoff_sim::scenario::Scenario;

/// Times of the samples (s): the large initial error, the transient, near convergence.
pub const TIMES: [f64; 8] = [0.0, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 30.0];

/// One case: the entries of `TrackingArgs`, `LyapunovArgs` and `PlanarArgs`.
pub struct Case {
    /// `TrackingArgs` (the SE(3) law, its Jacobian, the closed loop).
    pub tracking: Vec<f64>,
    /// `LyapunovArgs`.
    pub lyapunov: Vec<f64>,
    /// `PlanarArgs`.
    pub planar: Vec<f64>,
}

fn nearest<T>(samples: &[T], time: impl Fn(&T) -> f64, t: f64) -> &T {
    samples
        .iter()
        .min_by(|a, b| (time(a) - t).abs().total_cmp(&(time(b) - t).abs()))
        .expect("samples")
}

/// The cases at each of [`TIMES`].
pub fn cases() -> Vec<Case> {
    let run = Scenario::paper()
        .build()
        .expect("the paper's scenario is valid");
    let samples = run.samples().expect("the paper's scenario integrates");
    let planar = PlanarScenario::cybership2()
        .build()
        .expect("the planar scenario is valid");
    let planar_samples = planar.samples().expect("the planar scenario integrates");
    TIMES
        .iter()
        .map(|&t| {
            let s = nearest(&samples, |s| s.t, t);
            let a = tracking_args(&s.x, &s.desired, &run.tracker);
            let p = nearest(&planar_samples, |s| s.t, t);
            Case {
                tracking: a.storage(),
                lyapunov: lyapunov_args(&a).storage(),
                planar: planar_args(&p.x, &p.desired, &planar.tracker).storage(),
            }
        })
        .collect()
}
