//! What weight and buoyancy cost the realistic BlueROV2 Heavy, and what each restoring law buys
//! (`docs/math.md`, section 11): the scenario `bluerov2-realistic` (60 s) without restoring
//! forces, and with Wu's (2 N net buoyancy, a 2.26 N m righting moment) left to the observer,
//! compensated and credited, on the paper's error and on the body-frame one. Prints the
//! README's table.
//!
//! `cargo run --release -p kirchhoff-sim --example restoring_study`

use kirchhoff_dynamics::body_frame::ErrorFrame;
use kirchhoff_dynamics::restoring::{Restoring, RestoringLaw};
use kirchhoff_sim::realistic::RealisticScenario;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!(
        "| restoring forces | law | error | peak thrust (N) | RMS thrust (N) | RMS position error, 30-60 s (mm) | largest attitude error, 30-60 s (mrad) |"
    );
    println!("| --- | --- | --- | ---: | ---: | ---: | ---: |");
    // (b) with K^R_p lowered by the righting moment's stiffness, K^R_p,zz - 2 c₃: the same
    // stiffness at the identity as (a), the righting moment supplying c₃ of it in roll and pitch
    let rows = [
        (false, RestoringLaw::Ignore, ErrorFrame::Spatial, false),
        (true, RestoringLaw::Ignore, ErrorFrame::Spatial, false),
        (true, RestoringLaw::Compensate, ErrorFrame::Spatial, false),
        (true, RestoringLaw::Credit, ErrorFrame::Spatial, false),
        (true, RestoringLaw::Credit, ErrorFrame::Spatial, true),
        (true, RestoringLaw::Compensate, ErrorFrame::Body, false),
        (true, RestoringLaw::Credit, ErrorFrame::Body, false),
    ];
    for (on, law, frame, retuned) in rows {
        let mut s = RealisticScenario::bluerov2();
        if !on {
            s.model_terms.restoring = Restoring::default();
        }
        if retuned {
            s.gains.k_rp[(2, 2)] -= 2.0 * s.model_terms.restoring.righting_stiffness();
        }
        s.controller.restoring = law;
        s.controller.frame = frame;
        let c = s.build()?.cost()?;
        let name = |l: RestoringLaw| match l {
            RestoringLaw::Ignore if on => "uncompensated (observer only)",
            RestoringLaw::Ignore => "none",
            RestoringLaw::Compensate => "(a) compensate",
            RestoringLaw::Credit if retuned => "(b) credit, K^R_p,zz - 2c₃",
            RestoringLaw::Credit => "(b) credit",
        };
        let frame = match frame {
            ErrorFrame::Spatial => "paper's",
            ErrorFrame::Body => "body-frame",
        };
        println!(
            "| {} | {} | {frame} | {:.1} | {:.2} | {:.2} | {:.2} |",
            if on { "Wu's" } else { "off" },
            name(law),
            c.peak_thrust,
            c.rms_thrust,
            c.rms_position_error * 1e3,
            c.max_attitude_error * 1e3,
        );
    }
    Ok(())
}
