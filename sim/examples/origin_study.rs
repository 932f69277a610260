//! How the paper's controller depends on the inertial origin, and what re-anchoring changes
//! (`docs/math.md`, section 10): for the desired state of the default helix at `t = 0` placed
//! `D` metres from the origin (along the helix's radius), the stiffest eigenvalue of the frozen-time linearised closed loop
//! and the slowest control rate at which the sampled loop (zero-order hold) is stable, with the
//! origin fixed and re-anchored at the desired position, and for the continuous-time candidates
//! of `docs/math.md`, section 12: the damping scheduled on the distance (`K^x_d / (1 + |x_d|²)`,
//! in metres) and the body-frame law (`kirchhoff_dynamics::body_frame`). Prints the README's
//! table and writes `docs/img/origin.png`.
//!
//! `cargo run --release -p kirchhoff-sim --example origin_study`

use kirchhoff_dynamics::linearization::{OriginCandidate, origin_study};
use kirchhoff_dynamics::trajectory::Trajectory;
use kirchhoff_sim::scenario::Scenario;
use plotters::prelude::*;

/// Distances from the origin (m).
const DISTANCES: [f64; 14] = [
    0.0, 0.5, 1.0, 1.5, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 300.0, 500.0, 1000.0,
];

/// A rate to six significant digits (whole hertz above 10⁵): the bisection's `1e-8` leaves all of
/// them computed.
fn rate(hz: f64) -> String {
    if !hz.is_finite() || hz >= 1e5 {
        return format!("{hz:.0}");
    }
    let decimals = (5 - hz.log10().floor() as i32).max(0) as usize;
    format!("{hz:.decimals$}")
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let run = Scenario::paper().build()?;
    let d0 = run.helix.desired(0.0);
    // the desired position at `distance` from the origin, along the helix's initial radius
    let direction = d0.q.translation.normalize();
    let study = |distance: f64, candidate: OriginCandidate| {
        origin_study(
            &run.tracker,
            &run.plant.ideal,
            &d0,
            &direction,
            distance,
            candidate,
        )
    };
    println!(
        "| distance `|x_d|` (m) | stiffest `|λ|` (1/s), fixed origin | slowest stable rate (Hz), fixed origin | re-anchored per sample: `|λ|` | rate | damping scheduled: `|λ|` | rate | body-frame law: `|λ|` | rate |"
    );
    println!("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    let mut rows = Vec::new();
    for &dist in &DISTANCES {
        let (lf, rf) = study(dist, OriginCandidate::Fixed);
        let (la, ra) = study(dist, OriginCandidate::Reanchored);
        let (ls, rs) = study(dist, OriginCandidate::DampingScheduled);
        let (lb, rb) = study(dist, OriginCandidate::BodyFrame);
        println!(
            "| {dist} | {lf:.3} | {} | {la:.3} | {} | {ls:.3} | {} | {lb:.3} | {} |",
            rate(rf),
            rate(ra),
            rate(rs),
            rate(rb)
        );
        rows.push((dist, rf, ra, rs, rb));
    }
    let font = include_bytes!("../assets/DejaVuSans.ttf");
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, font);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/img/origin.png");
    let root = BitMapBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "slowest stable control rate against the distance from the origin",
            ("sans-serif", 22),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d((0.5f64..1500.0).log_scale(), (10.0f64..1e9).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("distance of the desired position from the inertial origin (m)")
        .y_desc("rate (Hz)")
        .draw()?;
    let pts = |f: fn(&(f64, f64, f64, f64, f64)) -> f64| -> Vec<(f64, f64)> {
        rows.iter()
            .filter(|r| r.0 > 0.0)
            .map(|r| (r.0, f(r)))
            .collect()
    };
    chart
        .draw_series(LineSeries::new(pts(|r| r.1), RED.stroke_width(2)))?
        .label("fixed origin (the paper)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
    chart
        .draw_series(LineSeries::new(pts(|r| r.2), BLUE.stroke_width(2)))?
        .label("re-anchored at the desired position at each sample")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
    chart
        .draw_series(LineSeries::new(pts(|r| r.3), MAGENTA.stroke_width(2)))?
        .label("damping scheduled on |x_d|")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], MAGENTA));
    chart
        .draw_series(LineSeries::new(pts(|r| r.4), GREEN.stroke_width(2)))?
        .label("body-frame law (continuous time)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GREEN));
    chart
        .draw_series(LineSeries::new(
            vec![(0.5, 100.0), (1500.0, 100.0)],
            BLACK.stroke_width(1),
        ))?
        .label("100 Hz")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE)
        .draw()?;
    root.present()?;
    println!("wrote {path}");
    Ok(())
}
