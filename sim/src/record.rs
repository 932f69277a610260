//! What a run records of each sample, per vehicle: the CSV columns, the errors the summary
//! prints, the wrench against the actuator limits, and the momenta the plots show.

use crate::planar::SE2Sample;
use crate::realistic::RealisticSample;
use crate::scenario::SE3Sample;
use kirchhoff_lie::LieGroup;
use std::io::Write;

/// The longest value `{:e}` prints for an f64 (`-2.2250738585072014e-308`), and a comma.
pub const MAX_FIELD: usize = 25;

/// A recorded sample of some vehicle.
pub trait Record: Copy {
    /// What the run is, for the summary's first line.
    const TITLE: &'static str;
    /// The CSV columns.
    fn header() -> Vec<String>;
    /// The CSV values, in the order of [`header`](Self::header).
    fn values(&self, out: &mut Vec<f64>);
    /// Time (s).
    fn t(&self) -> f64;
    /// `L_E`.
    fn lyapunov(&self) -> f64;
    /// Position (m), attitude or heading (rad) and momentum errors.
    fn errors(&self) -> (f64, f64, f64);
    /// Component `k` of the wrench, rotation first.
    fn wrench(&self, k: usize) -> f64;
    /// Their names (`tau1`, …, `f3`).
    const WRENCH_NAMES: &'static [&'static str];
    /// The body axis of each component, for legends (`roll (x)`, …, `heave (z)`).
    const AXES: &'static [&'static str];
    /// The actuators' limits on them.
    fn limits() -> &'static [f64];
    /// How many components are rotational (the plots put them in their own panel).
    const ROTATIONAL: usize;
    /// Component `k` of the momentum and of the desired momentum, rotation first.
    fn momenta(&self, k: usize) -> (f64, f64);
    /// The thrust of each thruster (N), for a vehicle flown through its thrusters (empty
    /// otherwise).
    fn thrusts(&self) -> &[f64] {
        &[]
    }
    /// Control samples so far at which the allocation hit a thruster's bound, and all control
    /// samples so far (for a vehicle flown through thrusters).
    fn saturation(&self) -> Option<(usize, usize)> {
        None
    }

    /// Writes one CSV row, through `buf` (cleared first, so one buffer serves a whole run).
    ///
    /// # Errors
    ///
    /// The writer's I/O error.
    fn row(&self, buf: &mut Vec<f64>, out: &mut impl Write) -> std::io::Result<()> {
        buf.clear();
        self.values(buf);
        for (i, v) in buf.iter().enumerate() {
            if i > 0 {
                out.write_all(b",")?;
            }
            write!(out, "{v:e}")?;
        }
        out.write_all(b"\n")
    }
}

fn named(prefix: &str, n: usize) -> impl Iterator<Item = String> + '_ {
    (1..=n).map(move |i| format!("{prefix}{i}"))
}

/// SE(3): `t, R11..R33, x1..x3, pi1..pi3, p1..p3, Rd11..Rd33, xd1..xd3, pid1..pid3, pd1..pd3,
/// tau1..tau3, f1..f3, L` (`Rij` is row i, column j).
impl Record for SE3Sample {
    const TITLE: &'static str = "BlueROV2 Heavy tracking a helix";
    fn header() -> Vec<String> {
        let m =
            |p: &'static str| (1..=3).flat_map(move |i| (1..=3).map(move |j| format!("{p}{i}{j}")));
        let mut h = vec!["t".to_string()];
        for (r, x, pi, p) in [("R", "x", "pi", "p"), ("Rd", "xd", "pid", "pd")] {
            h.extend(m(r));
            h.extend(named(x, 3));
            h.extend(named(pi, 3));
            h.extend(named(p, 3));
        }
        h.extend(named("tau", 3));
        h.extend(named("f", 3));
        h.push("L".into());
        h
    }
    fn values(&self, out: &mut Vec<f64>) {
        out.push(self.t);
        for (q, p) in [(&self.x.q, &self.x.p), (&self.desired.q, &self.desired.p)] {
            let r = q.rotation.matrix();
            for i in 0..3 {
                for j in 0..3 {
                    out.push(r[(i, j)]);
                }
            }
            out.extend(q.translation.iter());
            out.extend(p.0.iter());
        }
        out.extend(self.wrench.0.iter());
        out.push(self.lyapunov);
    }
    fn t(&self) -> f64 {
        self.t
    }
    fn lyapunov(&self) -> f64 {
        self.lyapunov
    }
    fn errors(&self) -> (f64, f64, f64) {
        let d = &self.desired.q;
        (
            (self.x.q.translation - d.translation).norm(),
            d.rotation
                .inverse()
                .compose(&self.x.q.rotation)
                .log()
                .0
                .norm(),
            (self.x.p - self.desired.p).0.norm(),
        )
    }
    fn wrench(&self, k: usize) -> f64 {
        self.wrench.get(k)
    }
    const WRENCH_NAMES: &'static [&'static str] = &["tau1", "tau2", "tau3", "f1", "f2", "f3"];
    const AXES: &'static [&'static str] = &[
        "roll (x)",
        "pitch (y)",
        "yaw (z)",
        "surge (x)",
        "sway (y)",
        "heave (z)",
    ];
    fn limits() -> &'static [f64] {
        &kirchhoff_dynamics::vehicle::bluerov2::WRENCH_LIMITS
    }
    const ROTATIONAL: usize = 3;
    fn momenta(&self, k: usize) -> (f64, f64) {
        (self.x.p.get(k), self.desired.p.get(k))
    }
}

/// SE(2): `t, psi, x1, x2, pi, p1, p2, psid, xd1, xd2, pid, pd1, pd2, tau, f1, f2, L` (heading
/// `ψ` in `(-π, π]`, positions in the inertial frame, momenta and wrench in the body frame).
impl Record for SE2Sample {
    const TITLE: &'static str = "CyberShip II tracking a figure-eight";
    fn header() -> Vec<String> {
        let mut h = vec!["t".to_string()];
        for (psi, x, pi, p) in [("psi", "x", "pi", "p"), ("psid", "xd", "pid", "pd")] {
            h.push(psi.into());
            h.extend(named(x, 2));
            h.push(pi.into());
            h.extend(named(p, 2));
        }
        h.push("tau".into());
        h.extend(named("f", 2));
        h.push("L".into());
        h
    }
    fn values(&self, out: &mut Vec<f64>) {
        out.push(self.t);
        for (q, p) in [(&self.x.q, &self.x.p), (&self.desired.q, &self.desired.p)] {
            out.push(q.rotation.angle());
            out.extend(q.translation.iter());
            out.extend(p.0.iter());
        }
        out.extend(self.wrench.0.iter());
        out.push(self.lyapunov);
    }
    fn t(&self) -> f64 {
        self.t
    }
    fn lyapunov(&self) -> f64 {
        self.lyapunov
    }
    fn errors(&self) -> (f64, f64, f64) {
        let d = &self.desired.q;
        (
            (self.x.q.translation - d.translation).norm(),
            d.rotation.inverse().compose(&self.x.q.rotation).log().0[0].abs(),
            (self.x.p - self.desired.p).0.norm(),
        )
    }
    fn wrench(&self, k: usize) -> f64 {
        self.wrench.get(k)
    }
    const WRENCH_NAMES: &'static [&'static str] = &["tau", "f1", "f2"];
    const AXES: &'static [&'static str] = &["yaw", "surge (x)", "sway (y)"];
    fn limits() -> &'static [f64] {
        &kirchhoff_dynamics::vehicle::cybership2::WRENCH_LIMITS
    }
    const ROTATIONAL: usize = 1;
    fn momenta(&self, k: usize) -> (f64, f64) {
        (self.x.p.get(k), self.desired.p.get(k))
    }
}

/// `bluerov2-realistic`: the SE(3) columns (`tau1..f3` the wrench the thrusters give), then the
/// thrusts `T1..T8` (N) and the wrench the controller asked for, `tauc1..tauc3, fc1..fc3`.
impl Record for RealisticSample {
    const TITLE: &'static str =
        "BlueROV2 Heavy with thrusters, sampled control and a current, tracking a helix";
    fn header() -> Vec<String> {
        let mut h = SE3Sample::header();
        h.extend(named("T", 8));
        h.extend(named("tauc", 3));
        h.extend(named("fc", 3));
        h
    }
    fn values(&self, out: &mut Vec<f64>) {
        self.base.values(out);
        out.extend(self.control.thrusts);
        out.extend(self.control.commanded.0.iter());
    }
    fn t(&self) -> f64 {
        self.base.t
    }
    fn lyapunov(&self) -> f64 {
        self.base.lyapunov
    }
    fn errors(&self) -> (f64, f64, f64) {
        self.base.errors()
    }
    fn wrench(&self, k: usize) -> f64 {
        self.base.wrench(k)
    }
    const WRENCH_NAMES: &'static [&'static str] = SE3Sample::WRENCH_NAMES;
    const AXES: &'static [&'static str] = SE3Sample::AXES;
    fn limits() -> &'static [f64] {
        SE3Sample::limits()
    }
    const ROTATIONAL: usize = 3;
    fn momenta(&self, k: usize) -> (f64, f64) {
        self.base.momenta(k)
    }
    fn thrusts(&self) -> &[f64] {
        &self.control.thrusts
    }
    fn saturation(&self) -> Option<(usize, usize)> {
        Some(self.saturation)
    }
}

/// Two consecutive samples count as a rise of `L` when the second exceeds the first by more
/// than this fraction of the larger.
pub const RISE_TOLERANCE: f64 = 1e-12;

/// The summary's numbers, accumulated sample by sample.
pub struct Summary<R> {
    /// Samples seen.
    pub samples: usize,
    /// The first sample.
    pub first: Option<R>,
    /// The last sample.
    pub last: Option<R>,
    /// Consecutive pairs where `L` rose by more than [`RISE_TOLERANCE`] of the larger.
    pub rises: usize,
    /// The largest such rise: `(L_{k+1} - L_k, L_k, t_{k+1})`.
    pub largest_rise: Option<(f64, f64, f64)>,
    /// The first such rise: `(L_{k+1} - L_k, L_k, t_{k+1})`.
    pub first_rise: Option<(f64, f64, f64)>,
    /// Peak `|wrench|` per component.
    pub peak: Vec<f64>,
    /// Peak thrust of each thruster, most negative and most positive (N).
    pub peak_thrust: Vec<(f64, f64)>,
}

impl<R: Record> Summary<R> {
    /// No samples yet.
    pub fn new() -> Self {
        Self {
            samples: 0,
            first: None,
            last: None,
            rises: 0,
            largest_rise: None,
            first_rise: None,
            peak: vec![0.0; R::WRENCH_NAMES.len()],
            peak_thrust: Vec::new(),
        }
    }
    /// Takes one more sample.
    pub fn push(&mut self, s: &R) {
        if let Some(prev) = &self.last {
            let (a, b) = (prev.lyapunov(), s.lyapunov());
            if b - a > RISE_TOLERANCE * a.max(b) {
                self.rises += 1;
                if self.first_rise.is_none() {
                    self.first_rise = Some((b - a, a, s.t()));
                }
                if self.largest_rise.is_none_or(|(r, _, _)| b - a > r) {
                    self.largest_rise = Some((b - a, a, s.t()));
                }
            }
        }
        // a NaN is kept, not skipped (the drivers stop before recording one)
        for (k, p) in self.peak.iter_mut().enumerate() {
            let w = s.wrench(k).abs();
            if w.is_nan() || w > *p {
                *p = w;
            }
        }
        let t = s.thrusts();
        if self.peak_thrust.len() < t.len() {
            self.peak_thrust.resize(t.len(), (0.0, 0.0));
        }
        for (p, x) in self.peak_thrust.iter_mut().zip(t) {
            *p = (p.0.min(*x), p.1.max(*x));
        }

        if self.first.is_none() {
            self.first = Some(*s);
        }
        self.last = Some(*s);
        self.samples += 1;
    }
}

impl<R: Record> Default for Summary<R> {
    fn default() -> Self {
        Self::new()
    }
}
