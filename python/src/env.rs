//! A batch of independent vehicles stepped at once: for learning and Monte-Carlo users. Each
//! env flies the scenario's plant (the ideal Kirchhoff model, or with the realistic scenario's
//! damping and current) with a wrench or the eight thrusts held for one step of `dt`, from an
//! initial error drawn as a sweep draws it, deterministic in `(seed, env, episode)`.

use crate::batch::{Input, SERIAL_BELOW, array};
use crate::control::invalid;
use crate::groups::{Array, Batch, PySE3Cotangent};
use crate::scenarios::{config_arg, scenario_of_json};
use kirchhoff_dynamics::controller::SE3Tracker;
use kirchhoff_dynamics::integrator::rkmk4_step;
use kirchhoff_dynamics::model::Kirchhoff;
use kirchhoff_dynamics::sampled::Held;
use kirchhoff_dynamics::tracking_error::{Desired, equivariant_error};
use kirchhoff_dynamics::trajectory::{HelixTrajectory, Trajectory};
use kirchhoff_dynamics::vehicle::thrusters::Thrusters;
use kirchhoff_lie::nalgebra::{SVector, Vector3};
use kirchhoff_lie::{Cotangent, LieGroup, Momentum, SE3, SE3Cotangent, SO3, Twist};
use kirchhoff_sim::config::AnyScenario;
use kirchhoff_sim::sweep::SweepSpec;
use numpy::{PyArray, PyArrayDyn, PyArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use rayon::prelude::*;

/// One env's state.
#[derive(Clone, Copy, Debug)]
struct Vehicle {
    x: SE3Cotangent<f64>,
    t: f64,
    episode: u64,
    l0: f64,
    done: bool,
}

/// What the action is.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Action {
    Wrench,
    Thrusts,
}

/// The observation of one env: the equivariant error `(log Q_E, P_E)` (12 numbers, rotation
/// first).
fn observe(x: &SE3Cotangent<f64>, d: &Desired<SE3<f64>, 6>, out: &mut [f64]) {
    let e = x.right_error(&Cotangent::new(d.q, d.p));
    out[..6].copy_from_slice(e.q.log().0.as_slice());
    out[6..].copy_from_slice(e.p.0.as_slice());
}

/// `N` vehicles on the scenario's helix, stepped together.
#[pyclass(name = "BatchEnv", module = "kirchhoff", frozen)]
pub struct BatchEnv {
    plant: Kirchhoff<f64>,
    tracker: SE3Tracker<f64>,
    helix: HelixTrajectory,
    thrusters: Thrusters<8>,
    action: Action,
    dt: f64,
    substeps: usize,
    horizon: f64,
    spec: SweepSpec,
    divergence: f64,
    autoreset: bool,
    /// The number of envs.
    n: usize,
    /// The seed and the envs.
    state: std::sync::Mutex<(u64, Vec<Vehicle>)>,
}

impl BatchEnv {
    /// Runs `f` on the seed and the envs with their lock held and the GIL released. A thread
    /// that waits for the lock never holds the GIL, so calls from several threads are
    /// serialised and cannot deadlock (a thread holding the lock and waiting for the GIL while
    /// another holds the GIL and waits for the lock).
    fn with_state<T: Send>(
        &self,
        py: Python<'_>,
        f: impl FnOnce(&mut u64, &mut Vec<Vehicle>) -> T + Send,
    ) -> T {
        py.detach(|| {
            let mut g = self
                .state
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            let (seed, st) = &mut *g;
            f(seed, st)
        })
    }
    /// Env `env`'s initial state in episode `episode` of seed `seed`, and its `L_E`.
    fn initial(&self, seed: u64, env: usize, episode: u64) -> (SE3Cotangent<f64>, f64) {
        let spec = SweepSpec { seed, ..self.spec };
        let v = spec.variation(((episode as usize) << 20) ^ env);
        let d0 = self.helix.desired(0.0);
        let axis = Vector3::from(v.axis) * v.angle;
        let q = SE3::new(
            d0.q.rotation.compose(&SO3::exp(&Twist(axis))),
            d0.q.translation + Vector3::from(v.position),
        );
        let x = Cotangent::new(q, d0.p + Momentum(SVector::from(v.momentum)));
        (x, self.lyapunov(&x, &d0))
    }
    /// `L_E` of a state against a desired sample.
    fn lyapunov(&self, x: &SE3Cotangent<f64>, d: &Desired<SE3<f64>, 6>) -> f64 {
        self.tracker
            .lyapunov(&equivariant_error(x, d, &self.tracker.inertia))
    }
    /// One env's step: `(reward, terminated, truncated)`, the observation written.
    fn step_one(
        &self,
        seed: u64,
        v: &mut Vehicle,
        env: usize,
        a: &[f64],
        obs: &mut [f64],
    ) -> (f64, bool, bool) {
        if v.done {
            // only with autoreset: without it, `step` refuses an env that ended
            v.episode += 1;
            let (x, l0) = self.initial(seed, env, v.episode);
            *v = Vehicle {
                x,
                t: 0.0,
                episode: v.episode,
                l0,
                done: false,
            };
            observe(&v.x, &self.helix.desired(0.0), obs);
            return (0.0, false, false);
        }
        let w = match self.action {
            Action::Wrench => Momentum(SVector::from_column_slice(a)),
            Action::Thrusts => {
                let (lo, hi) = self.thrusters.bounds();
                let t: [f64; 8] = core::array::from_fn(|i| a[i].clamp(lo[i], hi[i]));
                self.thrusters.wrench(&t)
            }
        };
        let flow = Held {
            plant: &self.plant,
            w,
        };
        let h = self.dt / self.substeps as f64;
        let mut x = v.x;
        for k in 0..self.substeps {
            x = rkmk4_step(&flow, v.t + k as f64 * h, &x, h);
        }
        // one desired sample for both L_E and the observation
        let d = self.helix.desired(v.t + self.dt);
        let l = self.lyapunov(&x, &d);
        observe(&x, &d, obs);
        let finite = l.is_finite() && obs.iter().all(|o| o.is_finite());
        if finite {
            v.x = x;
            v.t += self.dt;
        } else {
            // the env keeps its last finite state and time, and is observed there
            observe(&v.x, &self.helix.desired(v.t), obs);
        }
        let terminated = !finite || l > self.divergence * v.l0.max(1.0);
        let truncated = !terminated && v.t >= self.horizon - 1e-9 * self.dt;
        v.done = terminated || truncated;
        (
            if finite { -l } else { -f64::MAX.sqrt() },
            terminated,
            truncated,
        )
    }
}

#[pymethods]
impl BatchEnv {
    /// `num_envs` vehicles of a scenario (`bluerov2-helix` by default; `bluerov2-realistic`
    /// brings its damping, current and thrusters), actions `"wrench"` (6) or `"thrusts"` (8),
    /// held for `dt` and integrated by `substeps` RKMK4 steps; episodes end at the scenario's
    /// horizon or when `L_E` exceeds `divergence` times its initial value (at least 1).
    #[new]
    #[pyo3(signature = (num_envs, config = None, action = "wrench", dt = 0.01, substeps = 1, seed = 0, max_angle = std::f64::consts::PI, max_position = 1.0, max_momentum = 0.0, divergence = 1e6, autoreset = true))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        num_envs: usize,
        config: Option<&Bound<'_, PyAny>>,
        action: &str,
        dt: f64,
        substeps: usize,
        seed: u64,
        max_angle: f64,
        max_position: f64,
        max_momentum: f64,
        divergence: f64,
        autoreset: bool,
    ) -> PyResult<Self> {
        let (plant, tracker, helix, thrusters, horizon) =
            match scenario_of_json(config_arg(config)?.as_deref())? {
                AnyScenario::Helix(s) => {
                    let r = s.build().map_err(invalid)?;
                    (
                        r.plant,
                        r.tracker,
                        r.helix,
                        kirchhoff_dynamics::vehicle::bluerov2::thrusters(),
                        s.integrator.horizon,
                    )
                }
                AnyScenario::Realistic(s) => {
                    let r = s.build().map_err(invalid)?;
                    (
                        r.plant,
                        r.tracker,
                        r.helix,
                        r.thrusters,
                        s.integrator.horizon,
                    )
                }
                AnyScenario::Planar(_) => {
                    return Err(PyValueError::new_err(
                        "config: the batch env flies the SE(3) vehicle",
                    ));
                }
            };
        let action = match action {
            "wrench" => Action::Wrench,
            "thrusts" => Action::Thrusts,
            a => {
                return Err(PyValueError::new_err(format!(
                    "action: {a:?} is neither \"wrench\" nor \"thrusts\""
                )));
            }
        };
        if num_envs == 0 {
            return Err(PyValueError::new_err("num_envs: at least one env"));
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(PyValueError::new_err(format!(
                "dt: {dt} is not a positive duration"
            )));
        }
        if substeps == 0 {
            return Err(PyValueError::new_err("substeps: at least one"));
        }
        if !(divergence.is_finite() && divergence > 1.0) {
            return Err(PyValueError::new_err(format!(
                "divergence: {divergence} is not a factor above 1"
            )));
        }
        let spec = SweepSpec {
            seed,
            max_angle,
            max_position,
            max_momentum,
            ..SweepSpec::default()
        };
        spec.check().map_err(invalid)?;
        let env = Self {
            plant,
            tracker,
            helix,
            thrusters,
            action,
            dt,
            substeps,
            horizon,
            spec,
            divergence,
            autoreset,
            n: num_envs,
            state: std::sync::Mutex::new((seed, vec![])),
        };
        // the envs, and the observations a step returns, must fit
        crate::batch::reserved::<[f64; 12]>(num_envs)?;
        let mut init = crate::batch::reserved(num_envs)?;
        init.extend((0..num_envs).map(|i| {
            let (x, l0) = env.initial(seed, i, 0);
            Vehicle {
                x,
                t: 0.0,
                episode: 0,
                l0,
                done: false,
            }
        }));
        *env.state
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner) = (seed, init);
        Ok(env)
    }

    /// The number of envs.
    #[getter]
    fn num_envs(&self) -> usize {
        self.n
    }
    /// The action's length (6 for a wrench, 8 for thrusts).
    #[getter]
    fn action_dim(&self) -> usize {
        match self.action {
            Action::Wrench => 6,
            Action::Thrusts => 8,
        }
    }
    /// The action bounds: the thrusters' for thrusts, the vehicle's axis capability for a
    /// wrench, `(lower, upper)`.
    fn action_bounds<'py>(&self, py: Python<'py>) -> PyResult<(Array<'py>, Array<'py>)> {
        let (lo, hi): (Vec<f64>, Vec<f64>) = match self.action {
            Action::Thrusts => {
                let (lo, hi) = self.thrusters.bounds();
                (lo.to_vec(), hi.to_vec())
            }
            Action::Wrench => {
                let c = self.thrusters.axis_capability();
                (c.iter().map(|v| -v).collect(), c.to_vec())
            }
        };
        let n = lo.len();
        Ok((array(py, lo, &[], &[n])?, array(py, hi, &[], &[n])?))
    }
    /// Resets the envs whose entry in `mask` is true (all when `mask` is None), a new seed
    /// restarting the episode counts; returns the observations `(N, 12)`.
    #[pyo3(signature = (seed = None, mask = None))]
    fn reset<'py>(
        &self,
        py: Python<'py>,
        seed: Option<u64>,
        mask: Option<Vec<bool>>,
    ) -> PyResult<Array<'py>> {
        let n = self.n;
        if let Some(m) = &mask
            && m.len() != n
        {
            return Err(PyValueError::new_err(format!(
                "mask: {} entries for {n} envs",
                m.len()
            )));
        }
        let mut obs = crate::batch::filled(n * 12, 0.0)?;
        self.with_state(py, |current, st| {
            if let Some(s) = seed {
                *current = s;
            }
            for (i, v) in st.iter_mut().enumerate() {
                if mask.as_ref().is_none_or(|m| m[i]) {
                    // a new seed restarts the episodes; otherwise a used env starts its next one
                    let episode = if seed.is_some() {
                        0
                    } else {
                        v.episode + u64::from(v.t > 0.0 || v.done)
                    };
                    let (x, l0) = self.initial(*current, i, episode);
                    *v = Vehicle {
                        x,
                        t: 0.0,
                        episode,
                        l0,
                        done: false,
                    };
                }
            }
            for (v, o) in st.iter().zip(obs.chunks_mut(12)) {
                observe(&v.x, &self.helix.desired(v.t), o);
            }
        });
        array(py, obs, &[n], &[12])
    }
    /// Steps every env with its row of `actions` `(N, action_dim)`: `(observations (N, 12),
    /// rewards −L_E (N,), terminated (N,), truncated (N,))`. With autoreset an env that ended
    /// is reset at its next step (its action ignored, reward 0), as gymnasium's `NEXT_STEP`.
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &self,
        py: Python<'py>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<(
        Array<'py>,
        Array<'py>,
        Bound<'py, PyArrayDyn<bool>>,
        Bound<'py, PyArrayDyn<bool>>,
    )> {
        let width = self.action_dim();
        let a = Input::read("actions", actions, &[width])?;
        a.finite(width)?;
        let n = self.n;
        if a.shape != [n] {
            return Err(PyValueError::new_err(format!(
                "actions: expected shape ({n}, {width}), got {:?} + ({width},)",
                a.shape
            )));
        }
        let d = a.data();
        let mut obs = crate::batch::filled(n * 12, 0.0)?;
        let mut out = crate::batch::filled(n, (0.0, false, false))?;
        let autoreset = self.autoreset;
        let ended = self.with_state(py, |seed, st| {
            let seed = *seed;
            if !autoreset && let Some(i) = st.iter().position(|v| v.done) {
                return Some((i, st[i].t));
            }
            let work = |((i, v), (o, r)): (
                (usize, &mut Vehicle),
                (&mut [f64], &mut (f64, bool, bool)),
            )| {
                *r = self.step_one(seed, v, i, &d[i * width..(i + 1) * width], o);
            };
            if n < SERIAL_BELOW / 32 {
                st.iter_mut()
                    .enumerate()
                    .zip(obs.chunks_mut(12).zip(out.iter_mut()))
                    .for_each(work);
            } else {
                st.par_iter_mut()
                    .enumerate()
                    .zip(obs.par_chunks_mut(12).zip(out.par_iter_mut()))
                    .with_min_len(16)
                    .for_each(work);
            }
            None
        });
        if let Some((i, t)) = ended {
            return Err(PyRuntimeError::new_err(format!(
                "env {i} ended at t = {t} s (terminated or truncated) and autoreset is off: \
                 reset it first (reset(mask=...)); nothing was stepped"
            )));
        }
        let rewards: Vec<f64> = out.iter().map(|r| r.0).collect();
        let term: Vec<bool> = out.iter().map(|r| r.1).collect();
        let trunc: Vec<bool> = out.iter().map(|r| r.2).collect();
        Ok((
            array(py, obs, &[n], &[12])?,
            array(py, rewards, &[n], &[])?,
            PyArray::from_vec(py, term).reshape(vec![n])?,
            PyArray::from_vec(py, trunc).reshape(vec![n])?,
        ))
    }
    /// The vehicles' states `(Q, P)` (an env that ended on a non-finite step keeps its last
    /// finite state).
    fn state(&self, py: Python<'_>) -> PyResult<PySE3Cotangent> {
        let mut items = crate::batch::reserved(self.n)?;
        self.with_state(py, |_, st| items.extend(st.iter().map(|v| v.x)));
        Ok(PySE3Cotangent(Batch {
            items,
            shape: vec![self.n],
        }))
    }
    /// Each env's time in its episode (s); it stops when an episode ends without autoreset.
    fn time<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        let mut t = crate::batch::reserved(self.n)?;
        self.with_state(py, |_, st| t.extend(st.iter().map(|v| v.t)));
        array(py, t, &[self.n], &[])
    }
    /// The scenario's tracker's wrench for each env's state: the paper's law as a baseline
    /// policy, `(N, 6)`.
    fn tracker_wrench<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        let mut out = crate::batch::reserved(self.n * 6)?;
        self.with_state(py, |_, st| {
            for v in st.iter() {
                out.extend_from_slice(
                    self.tracker
                        .wrench(&v.x, &self.helix.desired(v.t))
                        .0
                        .as_slice(),
                );
            }
        });
        array(py, out, &[self.n], &[6])
    }
}

/// Adds the batch environment to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<BatchEnv>()
}
