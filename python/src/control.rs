//! The control layer: inertia, gains, the three trackers (`L_E`, its dissipation and the
//! wrench over batches), the reference trajectories sampled at arrays of times, and the
//! realistic vehicle's thruster allocation over batches of wrenches.

use crate::batch::{Broadcast, Input, array, bad, check_finite, fill, map};
use crate::groups::{
    Array, Batch, PySE2, PySE2Cotangent, PySE3, PySE3Cotangent, PySO3, PySO3Cotangent,
};
use crate::scenarios::{config_arg, scenario_of_json};
use kirchhoff_dynamics::allocation::Allocator as _;
use kirchhoff_dynamics::controller::{Tracker, TrackingGains};
use kirchhoff_dynamics::gains::{SE2Gains, SE3Gains, SO3Gains};
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::tracking_error::{Desired, equivariant_error};
use kirchhoff_dynamics::trajectory::{CurveTrajectory, Trajectory, body_twist};
use kirchhoff_lie::nalgebra::{Matrix2, SMatrix, SVector};
use kirchhoff_lie::{Cotangent, LieGroup, Momentum, SE2, SE3, SO3, Twist};
use kirchhoff_sim::config::AnyScenario;
use kirchhoff_sim::realistic::{AnyAllocator, RealisticScenario};
use numpy::PyArrayMethods;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// A parameter the library refused, as a `ValueError`.
pub fn invalid(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// One `R x C` matrix argument (no batch axes).
pub fn matrix<const R: usize, const C: usize>(
    name: &'static str,
    x: &Bound<'_, PyAny>,
) -> PyResult<SMatrix<f64, R, C>> {
    let m = Input::read(name, x, &[R, C])?;
    if !m.shape.is_empty() {
        return Err(PyValueError::new_err(format!(
            "{name}: expected one {R}x{C} matrix, got a batch of shape {:?}",
            m.shape
        )));
    }
    m.finite(R * C)?;
    Ok(SMatrix::from_row_slice(&m.data()))
}

fn scalar(name: &'static str, x: f64) -> PyResult<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(PyValueError::new_err(format!("{name}: {x} is not finite")))
    }
}

/// The inertia of either dimension.
#[derive(Clone, Copy, Debug)]
// one value per Python object: 576 bytes against 144 is not worth a box
#[allow(clippy::large_enum_variant)]
pub enum AnyInertia {
    /// `SO(3)` or `SE(2)`.
    Three(Inertia<f64, 3>),
    /// `SE(3)`.
    Six(Inertia<f64, 6>),
}

/// A body's inertia `𝕀` (symmetric positive definite, 3x3 for SO(3) and SE(2), 6x6 for SE(3),
/// rotation first): `P = 𝕀 U`, `H = ½ Pᵀ 𝕀⁻¹ P`.
#[pyclass(name = "Inertia", module = "kirchhoff", frozen, from_py_object)]
#[derive(Clone, Copy, Debug)]
pub struct PyInertia(pub AnyInertia);

macro_rules! on_inertia {
    ($self:expr, $i:ident, $n:ident => $body:expr) => {
        match $self.0 {
            AnyInertia::Three($i) => {
                const $n: usize = 3;
                $body
            }
            AnyInertia::Six($i) => {
                const $n: usize = 6;
                $body
            }
        }
    };
}

#[pymethods]
impl PyInertia {
    /// Validated: symmetric, positive definite, finite.
    #[new]
    fn new(matrix: &Bound<'_, PyAny>) -> PyResult<Self> {
        let shape = Input::read("matrix", matrix, &[])?.shape;
        match shape.as_slice() {
            [3, 3] => Ok(Self(AnyInertia::Three(
                Inertia::new(self::matrix("matrix", matrix)?).map_err(invalid)?,
            ))),
            [6, 6] => Ok(Self(AnyInertia::Six(
                Inertia::new(self::matrix("matrix", matrix)?).map_err(invalid)?,
            ))),
            s => Err(PyValueError::new_err(format!(
                "matrix: expected a 3x3 or 6x6 inertia, got shape {s:?}"
            ))),
        }
    }
    /// The BlueROV2 Heavy's inertia with added mass (the paper's vehicle).
    #[staticmethod]
    fn bluerov2() -> Self {
        Self(AnyInertia::Six(
            kirchhoff_dynamics::vehicle::bluerov2::inertia(),
        ))
    }
    /// CyberShip II's inertia on SE(2), rotation first `(r, u, v)`.
    #[staticmethod]
    fn cybership2() -> Self {
        Self(AnyInertia::Three(
            kirchhoff_dynamics::vehicle::cybership2::inertia(),
        ))
    }
    /// The dimension (3 or 6).
    #[getter]
    fn dof(&self) -> usize {
        on_inertia!(self, _i, N => N)
    }
    /// `𝕀`.
    fn matrix<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        on_inertia!(self, i, N => array(py, i.matrix().transpose().as_slice().to_vec(), &[], &[N, N]))
    }
    /// `𝕀⁻¹`.
    fn inverse<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        on_inertia!(self, i, N => array(py, i.inverse().transpose().as_slice().to_vec(), &[], &[N, N]))
    }
    /// `U = 𝕀⁻¹ P` of momenta `(..., N)`.
    fn velocity<'py>(&self, py: Python<'py>, momentum: &Bound<'py, PyAny>) -> PyResult<Array<'py>> {
        on_inertia!(self, i, N => crate::groups::tangent_map(py, "momentum", momentum, N, &[N], |p, o| {
            o.copy_from_slice(i.velocity(&Momentum(SVector::<f64, N>::from_column_slice(p))).0.as_slice())
        }))
    }
    /// `P = 𝕀 U` of twists `(..., N)`.
    fn momentum<'py>(&self, py: Python<'py>, twist: &Bound<'py, PyAny>) -> PyResult<Array<'py>> {
        on_inertia!(self, i, N => crate::groups::tangent_map(py, "twist", twist, N, &[N], |u, o| {
            o.copy_from_slice(i.momentum(&Twist(SVector::<f64, N>::from_column_slice(u))).0.as_slice())
        }))
    }
    /// `H = ½ Pᵀ 𝕀⁻¹ P` of momenta `(..., N)`.
    fn energy<'py>(&self, py: Python<'py>, momentum: &Bound<'py, PyAny>) -> PyResult<Array<'py>> {
        on_inertia!(self, i, N => crate::groups::tangent_map(py, "momentum", momentum, N, &[], |p, o| {
            o[0] = i.energy(&Momentum(SVector::<f64, N>::from_column_slice(p)))
        }))
    }
    fn __repr__(&self) -> String {
        on_inertia!(self, i, N => format!("Inertia({N}x{N}, diagonal {:?})", i.matrix().diagonal().as_slice()))
    }
}

impl PyInertia {
    fn six(&self) -> PyResult<Inertia<f64, 6>> {
        match self.0 {
            AnyInertia::Six(i) => Ok(i),
            AnyInertia::Three(_) => Err(PyValueError::new_err(
                "inertia: the SE(3) tracker needs a 6x6 inertia",
            )),
        }
    }
    fn three(&self, what: &str) -> PyResult<Inertia<f64, 3>> {
        match self.0 {
            AnyInertia::Three(i) => Ok(i),
            AnyInertia::Six(_) => Err(PyValueError::new_err(format!(
                "inertia: the {what} tracker needs a 3x3 inertia"
            ))),
        }
    }
}

/// The SE(3) tracker's gains `K^R_p, K^R_d, K^x_p, K^x_d` (3x3 each; `K^R_p` symmetric with
/// `tr(K) I - K` positive definite, the others symmetric positive definite).
#[pyclass(name = "SE3Gains", module = "kirchhoff", frozen, from_py_object)]
#[derive(Clone, Copy, Debug)]
pub struct PySE3Gains(pub SE3Gains<f64>);

#[pymethods]
impl PySE3Gains {
    #[new]
    fn new(
        k_rp: &Bound<'_, PyAny>,
        k_rd: &Bound<'_, PyAny>,
        k_xp: &Bound<'_, PyAny>,
        k_xd: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        SE3Gains::new(
            matrix("k_rp", k_rp)?,
            matrix("k_rd", k_rd)?,
            matrix("k_xp", k_xp)?,
            matrix("k_xd", k_xd)?,
        )
        .map(Self)
        .map_err(invalid)
    }
}

/// The SO(3) attitude tracker's gains `K^R_p, K^R_d` (3x3 each).
#[pyclass(name = "SO3Gains", module = "kirchhoff", frozen, from_py_object)]
#[derive(Clone, Copy, Debug)]
pub struct PySO3Gains(pub SO3Gains<f64>);

#[pymethods]
impl PySO3Gains {
    #[new]
    fn new(k_rp: &Bound<'_, PyAny>, k_rd: &Bound<'_, PyAny>) -> PyResult<Self> {
        SO3Gains::new(matrix("k_rp", k_rp)?, matrix("k_rd", k_rd)?)
            .map(Self)
            .map_err(invalid)
    }
}

/// The SE(2) tracker's gains: `k^R_p, k^R_d` (numbers) and `K^x_p, K^x_d` (2x2).
#[pyclass(name = "SE2Gains", module = "kirchhoff", frozen, from_py_object)]
#[derive(Clone, Copy, Debug)]
pub struct PySE2Gains(pub SE2Gains<f64>);

#[pymethods]
impl PySE2Gains {
    #[new]
    fn new(
        k_rp: f64,
        k_rd: f64,
        k_xp: &Bound<'_, PyAny>,
        k_xd: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let (kp, kd): (Matrix2<f64>, Matrix2<f64>) = (matrix("k_xp", k_xp)?, matrix("k_xd", k_xd)?);
        SE2Gains::new(scalar("k_rp", k_rp)?, scalar("k_rd", k_rd)?, kp, kd)
            .map(Self)
            .map_err(invalid)
    }
}

/// `f(state, desired, out)` over the broadcast of a state batch, desired poses and arrays of
/// desired momenta and feed-forward wrenches.
#[allow(clippy::too_many_arguments)]
fn over_desired<'py, G, const N: usize>(
    py: Python<'py>,
    state: &Batch<Cotangent<G, N>>,
    q_d: &Batch<G>,
    p_d: &Bound<'py, PyAny>,
    w_d: Option<&Bound<'py, PyAny>>,
    tail: &[usize],
    f: impl Fn(&Cotangent<G, N>, &Desired<G, N>, &mut [f64]) + Sync + Send,
) -> PyResult<Array<'py>>
where
    G: LieGroup<N, Scalar = f64> + Send + Sync,
{
    let p = Input::read("p_d", p_d, &[N])?;
    p.finite(N)?;
    let w = match w_d {
        Some(w) => Some(Input::read("w_d", w, &[N])?),
        None => None,
    };
    if let Some(w) = &w {
        w.finite(N)?;
    }
    let empty: Vec<usize> = vec![];
    let wshape = w.as_ref().map_or(&empty, |w| &w.shape);
    let b = Broadcast::many(
        &["state", "q_d", "p_d", "w_d"],
        &[&state.shape, &q_d.shape, &p.shape, wshape],
    )?;
    let (pd, wd) = (p.data(), w.as_ref().map(|w| w.data()));
    let width: usize = tail.iter().product();
    let out = fill(py, b.len(), width, |k, o| {
        let j = b.idx(k, 2);
        let d = Desired {
            q: q_d.items[b.idx(k, 1)],
            p: Momentum(SVector::from_column_slice(&pd[j * N..(j + 1) * N])),
            w: match &wd {
                Some(wd) => {
                    let l = b.idx(k, 3);
                    Momentum(SVector::from_column_slice(&wd[l * N..(l + 1) * N]))
                }
                None => Momentum(SVector::zeros()),
            },
        };
        f(&state.items[b.idx(k, 0)], &d, o)
    })?;
    check_finite("the result", &b.shape, &out, width, "overflows f64")?;
    array(py, out, &b.shape, tail)
}

macro_rules! tracker {
    ($py:ident, $name:literal, $g:ty, $n:literal, $k:ty, $kpy:ident, $state:ident, $grp:ident, $doc:literal) => {
        #[doc = $doc]
        #[pyclass(name = $name, module = "kirchhoff", frozen)]
        #[derive(Clone, Copy, Debug)]
        pub struct $py(pub Tracker<$g, $n, $k>);

        #[pymethods]
        impl $py {
            /// The body-frame wrench `W = (τ, f)` of the tracking law, `(..., N)`, for states,
            /// desired poses `Q_d`, momenta `P_d` and feed-forward wrenches `W_d`, broadcast.
            fn wrench<'py>(
                &self,
                py: Python<'py>,
                state: PyRef<'_, $state>,
                q_d: PyRef<'_, $grp>,
                p_d: &Bound<'py, PyAny>,
                w_d: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                over_desired(py, &state.0, &q_d.0, p_d, Some(w_d), &[$n], |x, d, o| {
                    o.copy_from_slice(self.0.wrench(x, d).0.as_slice())
                })
            }
            /// `L_E = H_E + Φ(Q_E)`, `(...)`.
            fn lyapunov<'py>(
                &self,
                py: Python<'py>,
                state: PyRef<'_, $state>,
                q_d: PyRef<'_, $grp>,
                p_d: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                over_desired(py, &state.0, &q_d.0, p_d, None, &[], |x, d, o| {
                    o[0] = self.0.lyapunov(&equivariant_error(x, d, &self.0.inertia))
                })
            }
            /// The dissipation `U_Eᵀ K_d U_E = −L̇_E` on the ideal plant, `(...)`.
            fn dissipation<'py>(
                &self,
                py: Python<'py>,
                state: PyRef<'_, $state>,
                q_d: PyRef<'_, $grp>,
                p_d: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                over_desired(py, &state.0, &q_d.0, p_d, None, &[], |x, d, o| {
                    o[0] = self
                        .0
                        .dissipation(&equivariant_error(x, d, &self.0.inertia))
                })
            }
            /// The potential `Φ(Q_E)` of error poses, `(...)`.
            fn potential<'py>(
                &self,
                py: Python<'py>,
                q_e: PyRef<'_, $grp>,
            ) -> PyResult<Array<'py>> {
                q_e.0.rows(py, &[], |q, o| o[0] = self.0.gains.potential(q))
            }
            /// The inertia the tracker is designed for.
            #[getter]
            fn inertia(&self) -> PyInertia {
                PyInertia(self.0.inertia.into())
            }
        }
    };
}

impl From<Inertia<f64, 6>> for AnyInertia {
    fn from(i: Inertia<f64, 6>) -> Self {
        Self::Six(i)
    }
}
impl From<Inertia<f64, 3>> for AnyInertia {
    fn from(i: Inertia<f64, 3>) -> Self {
        Self::Three(i)
    }
}

tracker!(
    PySE3Tracker,
    "SE3Tracker",
    SE3<f64>,
    6,
    SE3Gains<f64>,
    PySE3Gains,
    PySE3Cotangent,
    PySE3,
    "The paper's energy-based tracker on SE(3) (`eq:tau_input`, `eq:f_input`; `L̇_E = −U_Eᵀ K_d U_E`)."
);
tracker!(
    PySO3Tracker,
    "SO3Tracker",
    SO3<f64>,
    3,
    SO3Gains<f64>,
    PySO3Gains,
    PySO3Cotangent,
    PySO3,
    "The same law on SO(3): attitude tracking of a rigid body."
);
tracker!(
    PySE2Tracker,
    "SE2Tracker",
    SE2<f64>,
    3,
    SE2Gains<f64>,
    PySE2Gains,
    PySE2Cotangent,
    PySE2,
    "The same law on SE(2): a planar vessel, tangent `(ω, v₁, v₂)`."
);

#[pymethods]
impl PySE3Tracker {
    #[new]
    fn new(inertia: PyInertia, gains: PySE3Gains) -> PyResult<Self> {
        Ok(Self(Tracker::new(inertia.six()?, gains.0)))
    }
    /// The tracker of the paper's scenario (`bluerov2-helix`), or of a scenario given as a dict.
    #[staticmethod]
    #[pyo3(signature = (config = None))]
    fn from_scenario(config: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        match scenario_of_json(config_arg(config)?.as_deref())? {
            AnyScenario::Helix(s) => Ok(Self(s.build().map_err(invalid)?.tracker)),
            AnyScenario::Realistic(s) => Ok(Self(s.build().map_err(invalid)?.tracker)),
            AnyScenario::Planar(_) => Err(PyValueError::new_err(
                "config: a planar scenario has an SE2Tracker",
            )),
        }
    }
}

#[pymethods]
impl PySO3Tracker {
    #[new]
    fn new(inertia: PyInertia, gains: PySO3Gains) -> PyResult<Self> {
        Ok(Self(Tracker::new(inertia.three("SO(3)")?, gains.0)))
    }
}

#[pymethods]
impl PySE2Tracker {
    #[new]
    fn new(inertia: PyInertia, gains: PySE2Gains) -> PyResult<Self> {
        Ok(Self(Tracker::new(inertia.three("SE(2)")?, gains.0)))
    }
    /// The tracker of `cybership2-figure-eight`, or of a planar scenario given as a dict.
    #[staticmethod]
    #[pyo3(signature = (config = None))]
    fn from_scenario(config: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let json = config_arg(config)?
            .unwrap_or_else(|| r#"{"scenario": "cybership2-figure-eight"}"#.to_string());
        match scenario_of_json(Some(&json))? {
            AnyScenario::Planar(s) => Ok(Self(s.build().map_err(invalid)?.tracker)),
            _ => Err(PyValueError::new_err(
                "config: the SE2Tracker is the planar scenario's",
            )),
        }
    }
}

/// Samples a trajectory at the times of `t`: `(Q_d, U_d, P_d, W_d)`, with the curve's body
/// twist `U_d` (from which `P_d = 𝕀 U_d` was formed).
fn sample<'py, G, T, const N: usize>(
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
    traj: &T,
    twist: impl Fn(f64) -> SVector<f64, N> + Sync,
) -> PyResult<(Batch<G>, Array<'py>, Array<'py>, Array<'py>)>
where
    G: crate::element::Element + LieGroup<N, Scalar = f64>,
    T: Trajectory<G, N> + Sync,
{
    let t = Input::read("t", t, &[])?;
    t.finite(1)?;
    let d = t.data();
    let samples: Vec<(Desired<G, N>, SVector<f64, N>)> =
        map(py, t.len(), |k| (traj.desired(d[k]), twist(d[k])))?;
    let q = Batch {
        items: samples.iter().map(|s| s.0.q).collect(),
        shape: t.shape.clone(),
    }
    .checked("the pose at t")?;
    let (mut u, mut p, mut w) = (Vec::new(), Vec::new(), Vec::new());
    for (d, twist) in &samples {
        u.extend_from_slice(twist.as_slice());
        p.extend_from_slice(d.p.0.as_slice());
        w.extend_from_slice(d.w.0.as_slice());
    }
    for v in [&u, &p, &w] {
        check_finite("t", &t.shape, v, N, "the desired state overflows f64")?;
    }
    Ok((
        q,
        array(py, u, &t.shape, &[N])?,
        array(py, p, &t.shape, &[N])?,
        array(py, w, &t.shape, &[N])?,
    ))
}

/// The helix of a scenario (`bluerov2-helix` by default) at times `t`: `(Q_d, U_d, P_d, W_d)`.
#[pyfunction]
#[pyo3(signature = (t, config = None))]
pub fn helix<'py>(
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
    config: Option<&Bound<'py, PyAny>>,
) -> PyResult<(PySE3, Array<'py>, Array<'py>, Array<'py>)> {
    let (helix, inertia) = match scenario_of_json(config_arg(config)?.as_deref())? {
        AnyScenario::Helix(s) => (s.helix, s.vehicle),
        AnyScenario::Realistic(s) => (s.helix, s.vehicle),
        AnyScenario::Planar(_) => {
            return Err(PyValueError::new_err(
                "config: a planar scenario follows a figure-eight",
            ));
        }
    };
    let traj = helix.trajectory(&inertia);
    let u_d = helix.body_twist().0;
    let (q, u, p, w) = sample(py, t, &traj, |_| u_d)?;
    Ok((PySE3(q), u, p, w))
}

/// The figure-eight of a planar scenario (`cybership2-figure-eight` by default) at times `t`.
#[pyfunction]
#[pyo3(signature = (t, config = None))]
pub fn figure_eight<'py>(
    py: Python<'py>,
    t: &Bound<'py, PyAny>,
    config: Option<&Bound<'py, PyAny>>,
) -> PyResult<(PySE2, Array<'py>, Array<'py>, Array<'py>)> {
    let json = config_arg(config)?
        .unwrap_or_else(|| r#"{"scenario": "cybership2-figure-eight"}"#.to_string());
    let AnyScenario::Planar(s) = scenario_of_json(Some(&json))? else {
        return Err(PyValueError::new_err(
            "config: the figure-eight is the planar scenario's",
        ));
    };
    let traj = CurveTrajectory::new(s.figure_eight, s.vessel);
    let curve = s.figure_eight;
    let (q, u, p, w) = sample::<SE2<f64>, _, 3>(py, t, &traj, |t| body_twist(&curve, t).0)?;
    Ok((PySE2(q), u, p, w))
}

/// The realistic vehicle's thrusters and allocation (`bluerov2-realistic`'s, or a realistic
/// scenario's given as a dict): wrenches to the thrusts of its eight thrusters and back.
#[pyclass(name = "Allocator", module = "kirchhoff", frozen)]
pub struct PyAllocator {
    allocator: AnyAllocator,
    thrusters: kirchhoff_dynamics::vehicle::thrusters::Thrusters<8>,
}

#[pymethods]
impl PyAllocator {
    #[new]
    #[pyo3(signature = (config = None))]
    fn new(config: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let json = config_arg(config)?
            .unwrap_or_else(|| r#"{"scenario": "bluerov2-realistic"}"#.to_string());
        let s: RealisticScenario = match scenario_of_json(Some(&json))? {
            AnyScenario::Realistic(s) => s,
            _ => {
                return Err(PyValueError::new_err(
                    "config: the allocator is the realistic scenario's",
                ));
            }
        };
        let run = s.build().map_err(invalid)?;
        Ok(Self {
            allocator: run.allocator,
            thrusters: run.thrusters,
        })
    }
    /// The thrusts `(..., 8)` (N, within their bounds) for wrenches `(..., 6)`, the wrenches
    /// they give, and whether some thrust is at a bound.
    fn allocate<'py>(
        &self,
        py: Python<'py>,
        wrench: &Bound<'py, PyAny>,
    ) -> PyResult<(Array<'py>, Array<'py>, Bound<'py, numpy::PyArrayDyn<bool>>)> {
        let w = Input::read("wrench", wrench, &[6])?;
        w.finite(6)?;
        let d = w.data();
        let a = map(py, w.len(), |k| {
            self.allocator
                .allocate(&Momentum(SVector::from_column_slice(&d[6 * k..6 * k + 6])))
        })?;
        let mut thrusts = Vec::with_capacity(a.len() * 8);
        let mut given = Vec::with_capacity(a.len() * 6);
        for x in &a {
            thrusts.extend_from_slice(&x.thrusts);
            given.extend_from_slice(x.wrench.0.as_slice());
        }
        if let Some(i) = thrusts
            .chunks(8)
            .position(|c| !c.iter().all(|v| v.is_finite()))
        {
            return Err(bad("wrench", &w.shape, i, "the allocation is not finite"));
        }
        let sat: Vec<bool> = a.iter().map(|x| x.saturated).collect();
        let sat = numpy::PyArray::from_vec(py, sat).reshape(w.shape.clone())?;
        Ok((
            array(py, thrusts, &w.shape, &[8])?,
            array(py, given, &w.shape, &[6])?,
            sat,
        ))
    }
    /// The wrench `B t` of thrusts `(..., 8)`.
    fn wrench<'py>(&self, py: Python<'py>, thrusts: &Bound<'py, PyAny>) -> PyResult<Array<'py>> {
        crate::groups::tangent_map(py, "thrusts", thrusts, 8, &[6], |t, o| {
            let t: [f64; 8] = t.try_into().expect("eight thrusts");
            o.copy_from_slice(self.thrusters.wrench(&t).0.as_slice())
        })
    }
    /// The thrust bounds `(lower, upper)`, `(8,)` each (N).
    fn bounds<'py>(&self, py: Python<'py>) -> PyResult<(Array<'py>, Array<'py>)> {
        let (lo, hi) = self.thrusters.bounds();
        Ok((
            array(py, lo.to_vec(), &[], &[8])?,
            array(py, hi.to_vec(), &[], &[8])?,
        ))
    }
    /// The allocation matrix `B` (6x8: column `i` is thruster `i`'s wrench per newton).
    fn matrix<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        let b = self.thrusters.allocation_matrix();
        array(py, b.transpose().as_slice().to_vec(), &[], &[6, 8])
    }
}

/// Adds the control types to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyInertia>()?;
    m.add_class::<PySE3Gains>()?;
    m.add_class::<PySO3Gains>()?;
    m.add_class::<PySE2Gains>()?;
    m.add_class::<PySE3Tracker>()?;
    m.add_class::<PySO3Tracker>()?;
    m.add_class::<PySE2Tracker>()?;
    m.add_class::<PyAllocator>()?;
    m.add_function(wrap_pyfunction!(helix, m)?)?;
    m.add_function(wrap_pyfunction!(figure_eight, m)?)?;
    Ok(())
}
