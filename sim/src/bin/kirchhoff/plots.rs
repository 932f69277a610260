//! PNG and SVG plots with an embedded font (DejaVu Sans, `sim/assets/`), so they render on
//! a machine without system fonts.

use kirchhoff_sim::planar::SE2Sample;
use kirchhoff_sim::realistic::RealisticSample;
use kirchhoff_sim::record::Record;
use kirchhoff_sim::scenario::SE3Sample;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

const FONT: &[u8] = include_bytes!("../../../assets/DejaVuSans.ttf");
const SIZE: (u32, u32) = (1000, 700);

type Res = Result<(), String>;
/// Reads one component of a sample.
type Component<'a, R> = &'a dyn Fn(&R, usize) -> f64;

/// A recorded sample with a plot of its path: the 3D trajectory on SE(3), the path seen from
/// above on SE(2).
pub trait Plotted: Record {
    /// The path plot's file stem.
    const PATH_PLOT: &'static str;
    /// Draws the path.
    fn path<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, s: &[Self]) -> Res;
}

impl Plotted for SE3Sample {
    const PATH_PLOT: &'static str = "trajectory3d";
    fn path<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, s: &[Self]) -> Res {
        trajectory3d(root, s)
    }
}

impl Plotted for RealisticSample {
    const PATH_PLOT: &'static str = "trajectory3d";
    fn path<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, s: &[Self]) -> Res {
        let base: Vec<SE3Sample> = s.iter().map(|r| r.base).collect();
        trajectory3d(root, &base)
    }
}

impl Plotted for SE2Sample {
    const PATH_PLOT: &'static str = "path";
    fn path<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, s: &[Self]) -> Res {
        top_down(root, s)
    }
}

/// A tick label: up to six decimals (trailing zeros dropped), scientific beyond `10⁴` or below `10⁻³`, and never `-0` nor
/// the round-off of a tick meant to be 0 (`-1.4e-17`: below `10⁻¹²` is 0).
pub fn tick(v: &f64) -> String {
    let a = v.abs();
    if a < 1e-12 {
        return "0".into();
    }
    let s = if !(1e-3..1e4).contains(&a) {
        format!("{v:.1e}")
    } else {
        let t = format!("{v:.6}");
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    };
    if s == "-0" { "0".into() } else { s }
}

fn err<E: std::fmt::Display>(e: E) -> String {
    format!("plotting failed: {e}")
}

/// Registers the embedded font as `sans-serif` (harmless if done twice).
pub fn register_font() {
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
}

/// Draws every plot as PNG and SVG (with the thrusts and their bounds, when the vehicle has
/// thrusters); returns the file names, or an error naming the file.
pub fn all<R: Plotted>(
    out: &Path,
    samples: &[R],
    thrust_bounds: Option<&(Vec<f64>, Vec<f64>)>,
) -> Result<Vec<String>, String> {
    // registering twice (several runs in one process) is harmless
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    let mut files = Vec::new();
    macro_rules! both {
        ($name:expr, $f:expr) => {{
            for ext in ["png", "svg"] {
                let name = format!("{}.{ext}", $name);
                let p = out.join(&name);
                let named = |e: String| format!("{}: {e}", p.display());
                if ext == "png" {
                    let root = BitMapBackend::new(&p, SIZE).into_drawing_area();
                    root.fill(&WHITE).map_err(err).map_err(named)?;
                    $f(&root).map_err(named)?;
                    root.present().map_err(err).map_err(named)?;
                } else {
                    let root = SVGBackend::new(&p, SIZE).into_drawing_area();
                    root.fill(&WHITE).map_err(err).map_err(named)?;
                    $f(&root).map_err(named)?;
                    root.present().map_err(err).map_err(named)?;
                }
                files.push(name);
            }
        }};
    }
    both!("lyapunov", |r| lyapunov(r, samples));
    both!("tracking_error", |r| tracking_error(r, samples));
    both!(R::PATH_PLOT, |r| R::path(r, samples));
    both!("momenta", |r| momenta(r, samples));
    both!("inputs", |r| inputs(r, samples));
    if let Some(b) = thrust_bounds {
        both!("thrusters", |r| thrusters(r, samples, b));
    }
    Ok(files)
}

fn time_range<R: Record>(s: &[R]) -> std::ops::Range<f64> {
    0.0..s.last().map_or(1.0, |l| l.t().max(1e-9))
}

/// `log10` of a positive quantity, a zero as `-300`.
fn log10(v: f64) -> f64 {
    v.max(1e-300).log10()
}

/// A curve of `(t, value)` points, its colour and its legend's label (if any).
type Curve<'a> = (Vec<(f64, f64)>, RGBColor, Option<&'a str>);

/// Curves of `log10` values against time, the labelled ones named in a legend.
fn log_plot<DB: DrawingBackend, R: Record>(
    root: &DrawingArea<DB, Shift>,
    s: &[R],
    caption: &str,
    y_desc: &str,
    curves: Vec<Curve<'_>>,
) -> Res {
    let (lo, hi) = curves
        .iter()
        .flat_map(|c| &c.0)
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    let mut c = ChartBuilder::on(root)
        .caption(caption, ("sans-serif", 26))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(time_range(s), (lo.floor() - 0.5)..(hi.ceil() + 0.5))
        .map_err(err)?;
    c.configure_mesh()
        .x_desc("t (s)")
        .y_desc(y_desc)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(err)?;
    let mut legend = false;
    for (points, col, label) in curves {
        let drawn = c
            .draw_series(LineSeries::new(points, col.stroke_width(2)))
            .map_err(err)?;
        if let Some(label) = label {
            drawn
                .label(label)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], col.stroke_width(2)));
            legend = true;
        }
    }
    if legend {
        c.configure_series_labels()
            .label_font(("sans-serif", 16))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

fn lyapunov<DB: DrawingBackend, R: Record>(root: &DrawingArea<DB, Shift>, s: &[R]) -> Res {
    let points = s.iter().map(|x| (x.t(), log10(x.lyapunov()))).collect();
    log_plot(
        root,
        s,
        "Lyapunov function log10 L_E(t)",
        "log10 L (L in J)",
        vec![(points, BLUE, None)],
    )
}

/// The position error (m) and the attitude error (rad) against time, on a log scale.
fn tracking_error<DB: DrawingBackend, R: Record>(root: &DrawingArea<DB, Shift>, s: &[R]) -> Res {
    let error = |k: usize| -> Vec<(f64, f64)> {
        s.iter()
            .map(|x| {
                let e = x.errors();
                (x.t(), log10(if k == 0 { e.0 } else { e.1 }))
            })
            .collect()
    };
    log_plot(
        root,
        s,
        "Tracking error against time",
        "log10 of the error",
        vec![
            (
                error(0),
                RGBColor(200, 30, 30),
                Some("position error |x - x_d| (m)"),
            ),
            (error(1), BLUE, Some("attitude error |log(R_d^T R)| (rad)")),
        ],
    )
}

fn bounds(v: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = v.fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
    let pad = 0.05 * (hi - lo).max(1e-9);
    (lo - pad)..(hi + pad)
}

fn trajectory3d<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, s: &[SE3Sample]) -> Res {
    let coord = |k: usize| {
        s.iter()
            .flat_map(move |x| [x.x.q.translation[k], x.desired.q.translation[k]])
    };
    // the frame is z-down: the vertical axis shows height, -z
    let (xr, yr) = (bounds(coord(0)), bounds(coord(1)));
    let zr = bounds(coord(2).map(|z| -z));
    let span = [xr.end - xr.start, yr.end - yr.start, zr.end - zr.start]
        .into_iter()
        .fold(0.0, f64::max);
    let mut c = ChartBuilder::on(root)
        .caption(
            "Position: desired (red) and actual (blue, dashed), attitude frames; up is -z",
            ("sans-serif", 22),
        )
        .margin(10)
        .build_cartesian_3d(xr.clone(), zr.clone(), yr.clone())
        .map_err(err)?;
    c.with_projection(|mut p| {
        p.yaw = 0.6;
        p.pitch = 0.35;
        p.scale = 0.85;
        p.into_matrix()
    });
    c.configure_axes()
        .x_formatter(&tick)
        .y_formatter(&tick)
        .z_formatter(&tick)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(err)?;
    // axis titles at the far end of each axis (plotters' 3D axes have no descriptions)
    let (x1, y1, z1) = (xr.end, yr.end, zr.end);
    let (x0, y0, z0) = (xr.start, yr.start, zr.start);
    let title = ("sans-serif", 16).into_font().color(&BLACK);
    for (text, at) in [
        ("x (m)", (x1, z0, y0)),
        ("y (m)", (x0, z0, y1)),
        ("-z (m)", (x0, z1, y0)),
    ] {
        c.draw_series(std::iter::once(Text::new(text, at, title.clone())))
            .map_err(err)?;
    }
    let p3 = |v: &kirchhoff_lie::nalgebra::Vector3<f64>| (v[0], -v[2], v[1]);
    c.draw_series(LineSeries::new(
        s.iter().map(|x| p3(&x.desired.q.translation)),
        RED.stroke_width(2),
    ))
    .map_err(err)?
    .label("desired position x_d")
    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED.stroke_width(2)));
    c.draw_series(DashedLineSeries::new(
        s.iter().map(|x| p3(&x.x.q.translation)),
        8,
        6,
        BLUE.stroke_width(2),
    ))
    .map_err(err)?
    .label("actual position x (dashed)")
    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLUE.stroke_width(2)));
    let every = (s.len() / 12).max(1);
    let len = 0.06 * span;
    let colors = [
        RGBColor(230, 120, 0),
        RGBColor(0, 150, 60),
        RGBColor(130, 0, 160),
    ];
    for (k, col) in colors.iter().enumerate() {
        let mut first = true;
        for x in s.iter().step_by(every) {
            for q in [&x.desired.q, &x.x.q] {
                let a = q.translation;
                let b = a + q.rotation.matrix().column(k) * len;
                let drawn = c
                    .draw_series(LineSeries::new([p3(&a), p3(&b)], col.stroke_width(2)))
                    .map_err(err)?;
                if first {
                    let col = *col;
                    drawn
                        .label(
                            [
                                "body x axis (surge)",
                                "body y axis (sway)",
                                "body z axis (heave)",
                            ][k],
                        )
                        .legend(move |(x, y)| {
                            PathElement::new([(x, y), (x + 20, y)], col.stroke_width(2))
                        });
                    first = false;
                }
            }
        }
    }
    c.configure_series_labels()
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    Ok(())
}

/// The planar path seen from above: desired (red) and actual (blue, dashed), with heading marks.
fn top_down<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, s: &[SE2Sample]) -> Res {
    let coord = |k: usize| {
        s.iter()
            .flat_map(move |x| [x.x.q.translation[k], x.desired.q.translation[k]])
    };
    let (xr, yr) = (bounds(coord(0)), bounds(coord(1)));
    // equal scales on both axes
    let span = (xr.end - xr.start).max(yr.end - yr.start);
    let (cx, cy) = ((xr.start + xr.end) / 2.0, (yr.start + yr.end) / 2.0);
    let half = 0.5 * span * 1.05;
    let mut c = ChartBuilder::on(root)
        .caption(
            "Path from above: desired (red) and actual (blue, dashed); marks show the heading",
            ("sans-serif", 22),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (cx - half)..(cx + half),
            (cy - half * 0.7)..(cy + half * 0.7),
        )
        .map_err(err)?;
    c.configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(err)?;
    let p2 = |v: &kirchhoff_lie::nalgebra::Vector2<f64>| (v[0], v[1]);
    c.draw_series(LineSeries::new(
        s.iter().map(|x| p2(&x.desired.q.translation)),
        RED.stroke_width(2),
    ))
    .map_err(err)?;
    c.draw_series(DashedLineSeries::new(
        s.iter().map(|x| p2(&x.x.q.translation)),
        8,
        6,
        BLUE.stroke_width(2),
    ))
    .map_err(err)?;
    let every = (s.len() / 24).max(1);
    let len = 0.04 * span;
    for x in s.iter().step_by(every) {
        for (q, col) in [(&x.desired.q, RED), (&x.x.q, BLUE)] {
            let a = q.translation;
            let b = a + q
                .rotation
                .act(&kirchhoff_lie::nalgebra::Vector2::new(len, 0.0));
            c.draw_series(LineSeries::new([p2(&a), p2(&b)], col.stroke_width(3)))
                .map_err(err)?;
        }
    }
    Ok(())
}

/// The y range of a panel: all the values, unless the first instants (a start far from the
/// trajectory) reach more than four times beyond what follows; then what follows, and the
/// caption says where the start was cut.
fn panel_range(
    values: &[(f64, f64)],
    always: &[f64],
    t_end: f64,
) -> (std::ops::Range<f64>, Option<f64>) {
    let all = bounds(values.iter().map(|v| v.1).chain(always.iter().copied()));
    let later = bounds(
        values
            .iter()
            .filter(|v| v.0 > 0.02 * t_end)
            .map(|v| v.1)
            .chain(always.iter().copied()),
    );
    let width = |r: &std::ops::Range<f64>| r.end - r.start;
    if later.start.is_finite() && width(&all) > 4.0 * width(&later) {
        let peak = values.iter().fold(0.0f64, |m, v| m.max(v.1.abs()));
        (later, Some(peak))
    } else {
        (all, None)
    }
}

/// One panel of components `range` against time, with their desired values or limits; each
/// component in its colour, named in the legend.
#[allow(clippy::too_many_arguments)]
fn component_panel<DB: DrawingBackend, R: Record>(
    area: &DrawingArea<DB, Shift>,
    s: &[R],
    title: &str,
    unit: &str,
    range: std::ops::Range<usize>,
    actual: Component<'_, R>,
    desired: Option<Component<'_, R>>,
    limits: Option<&[f64]>,
) -> Res {
    let mut vals: Vec<(f64, f64)> = s
        .iter()
        .flat_map(|x| {
            range
                .clone()
                .map(|k| (x.t(), actual(x, k)))
                .collect::<Vec<_>>()
        })
        .collect();
    if let Some(d) = desired {
        vals.extend(
            s.iter()
                .flat_map(|x| range.clone().map(|k| (x.t(), d(x, k))).collect::<Vec<_>>()),
        );
    }
    let always: Vec<f64> = limits
        .map(|l| range.clone().flat_map(|k| [l[k], -l[k]]).collect())
        .unwrap_or_default();
    let (y, cut) = panel_range(&vals, &always, time_range(s).end);
    let caption = match cut {
        Some(peak) if peak < 1e4 => format!("{title}; start cut (peak {peak:.3})"),
        Some(peak) => format!("{title}; start cut (peak {peak:.2e})"),
        None => title.to_string(),
    };
    let mut c = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 17))
        .margin(8)
        .x_label_area_size(35)
        .y_label_area_size(55)
        .build_cartesian_2d(time_range(s), y)
        .map_err(err)?;
    c.configure_mesh()
        .label_style(("sans-serif", 14))
        .x_desc("t (s)")
        .y_desc(unit)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .draw()
        .map_err(err)?;
    const COLORS: [RGBColor; 3] = [
        RGBColor(200, 30, 30),
        RGBColor(30, 140, 30),
        RGBColor(30, 30, 200),
    ];
    for (i, k) in range.clone().enumerate() {
        let col = COLORS[i % 3];
        let name = R::AXES[k];
        if let Some(d) = desired {
            c.draw_series(LineSeries::new(
                s.iter().map(|x| (x.t(), d(x, k))),
                col.mix(0.75).stroke_width(3),
            ))
            .map_err(err)?;
        }
        c.draw_series(DashedLineSeries::new(
            s.iter().map(|x| (x.t(), actual(x, k))),
            if desired.is_some() { 6 } else { 1_000_000 },
            4,
            col.stroke_width(2),
        ))
        .map_err(err)?
        .label(name)
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], col.stroke_width(2)));
        if let Some(l) = limits {
            for sign in [1.0, -1.0] {
                c.draw_series(DashedLineSeries::new(
                    [(0.0, sign * l[k]), (time_range(s).end, sign * l[k])],
                    10,
                    6,
                    col.stroke_width(1),
                ))
                .map_err(err)?;
            }
        }
    }
    c.configure_series_labels()
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    Ok(())
}

fn momenta<DB: DrawingBackend, R: Record>(root: &DrawingArea<DB, Shift>, s: &[R]) -> Res {
    let (a, b) = root.split_horizontally(SIZE.0 / 2);
    let n = R::WRENCH_NAMES.len();
    let actual = |x: &R, k: usize| x.momenta(k).0;
    let desired = |x: &R, k: usize| x.momenta(k).1;
    component_panel(
        &a,
        s,
        "π (dashed) and π_d (solid, lighter)",
        "π (kg m²/s)",
        0..R::ROTATIONAL,
        &actual,
        Some(&desired),
        None,
    )?;
    component_panel(
        &b,
        s,
        "p (dashed) and p_d (solid, lighter)",
        "p (kg m/s)",
        R::ROTATIONAL..n,
        &actual,
        Some(&desired),
        None,
    )
}

fn inputs<DB: DrawingBackend, R: Record>(root: &DrawingArea<DB, Shift>, s: &[R]) -> Res {
    let (a, b) = root.split_horizontally(SIZE.0 / 2);
    let n = R::WRENCH_NAMES.len();
    let w = |x: &R, k: usize| x.wrench(k);
    component_panel(
        &a,
        s,
        "torque τ, limits dashed",
        "τ (N m)",
        0..R::ROTATIONAL,
        &w,
        None,
        Some(R::limits()),
    )?;
    component_panel(
        &b,
        s,
        "force f, limits dashed",
        "f (N)",
        R::ROTATIONAL..n,
        &w,
        None,
        Some(R::limits()),
    )
}

/// The thrusts against time, one panel per group of four, with the bounds dashed.
fn thrusters<DB: DrawingBackend, R: Record>(
    root: &DrawingArea<DB, Shift>,
    s: &[R],
    bounds: &(Vec<f64>, Vec<f64>),
) -> Res {
    let n = s.first().map_or(0, |x| x.thrusts().len());
    let lo = bounds.0.iter().fold(0.0f64, |m, x| m.min(*x));
    let hi = bounds.1.iter().fold(0.0f64, |m, x| m.max(*x));
    let pad = 0.08 * (hi - lo);
    let panels = root.split_evenly((2, 1));
    let colors = [RED, BLUE, GREEN, MAGENTA];
    for (p, panel) in panels.iter().enumerate() {
        let title = if p == 0 {
            "thrusts T1-T4 (horizontal), N"
        } else {
            "thrusts T5-T8 (vertical), N"
        };
        let mut c = ChartBuilder::on(panel)
            .caption(title, ("sans-serif", 22))
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(55)
            .build_cartesian_2d(time_range(s), (lo - pad)..(hi + pad))
            .map_err(err)?;
        c.configure_mesh()
            .x_desc("t (s)")
            .y_desc("thrust (N)")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(err)?;
        for (j, i) in (4 * p..(4 * p + 4).min(n)).enumerate() {
            let color = colors[j % colors.len()];
            c.draw_series(LineSeries::new(
                s.iter().map(|x| (x.t(), x.thrusts()[i])),
                color.stroke_width(2),
            ))
            .map_err(err)?
            .label(format!("T{}", i + 1))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color));
        }
        let t1 = time_range(s).end;
        for b in [lo, hi] {
            c.draw_series(DashedLineSeries::new(
                vec![(0.0, b), (t1, b)],
                6,
                4,
                BLACK.stroke_width(1),
            ))
            .map_err(err)?;
        }
        c.configure_series_labels()
            .border_style(BLACK)
            .background_style(WHITE)
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(err)?;
    }
    Ok(())
}
