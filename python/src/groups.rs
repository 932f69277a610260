//! The group types: `SO2`, `SE2`, `SO3`, `SE3` and their cotangent groups, each one element or
//! a batch over leading axes, in the manner of `scipy.spatial.transform.Rotation` and jaxlie.

use crate::batch::{Broadcast, Input, array, bad, check_finite, fill, map};
use crate::element::{Acts, Element, Jacobian, Jacobians};
use kirchhoff_lie::nalgebra::{Matrix3, Matrix4, Quaternion, Vector2, Vector3};
use kirchhoff_lie::{
    EulerSequence, SE2, SE2Cotangent, SE3, SE3Cotangent, SO2, SO2Cotangent, SO3, SO3Cotangent,
};
use numpy::PyArrayDyn;
use pyo3::exceptions::{PyIndexError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PySlice, PyTuple};

/// Elements over a leading shape, C-ordered.
#[derive(Clone, Debug)]
pub struct Batch<G> {
    /// The elements.
    pub items: Vec<G>,
    /// The leading shape (`()` for one element).
    pub shape: Vec<usize>,
}

/// Arrays returned to Python.
pub type Array<'py> = Bound<'py, PyArrayDyn<f64>>;

impl<G: Element> Batch<G> {
    /// One element.
    pub fn one(g: G) -> Self {
        Self {
            items: vec![g],
            shape: vec![],
        }
    }

    /// Refuses a batch with an element that overflowed f64.
    pub fn checked(self, what: &str) -> PyResult<Self> {
        if G::UNBOUNDED
            && let Some(i) = self.items.iter().position(|g| !g.is_finite())
        {
            return Err(bad(what, &self.shape, i, "the result overflows f64"));
        }
        Ok(self)
    }

    /// `exp` of each row of `tangent`.
    pub fn exp(py: Python<'_>, tangent: &Bound<'_, PyAny>) -> PyResult<Self> {
        let u = Input::read("tangent", tangent, &[G::DOF])?;
        u.finite(G::DOF)?;
        let d = u.data();
        let n = G::DOF;
        let items = map(py, u.len(), |k| G::exp(&d[k * n..(k + 1) * n]))?;
        Self {
            items,
            shape: u.shape.clone(),
        }
        .checked("exp(tangent)")
    }

    /// Elements from their stored numbers, each checked.
    pub fn from_array(py: Python<'_>, a: &Bound<'_, PyAny>) -> PyResult<Self> {
        let x = Input::read("array", a, &[G::PARAMS])?;
        let d = x.data();
        let n = G::PARAMS;
        let read = map(py, x.len(), |k| G::read(&d[k * n..(k + 1) * n]))?;
        Self::collect(read, "array", &x.shape)
    }

    /// The elements of per-element results, or the first element's refusal.
    pub fn collect(read: Vec<Result<G, String>>, arg: &str, shape: &[usize]) -> PyResult<Self> {
        let mut items = Vec::with_capacity(read.len());
        for (i, r) in read.into_iter().enumerate() {
            items.push(r.map_err(|rule| bad(arg, shape, i, rule))?);
        }
        Ok(Self {
            items,
            shape: shape.to_vec(),
        })
    }

    /// The rows `f` writes, `width` numbers per element.
    pub fn rows<'py>(
        &self,
        py: Python<'py>,
        tail: &[usize],
        f: impl Fn(&G, &mut [f64]) + Sync + Send,
    ) -> PyResult<Array<'py>> {
        let width = tail.iter().product();
        let out = fill(py, self.items.len(), width, |k, o| f(&self.items[k], o))?;
        array(py, out, &self.shape, tail)
    }

    /// Element by element with another batch, broadcast.
    pub fn zip(
        &self,
        py: Python<'_>,
        other: &Self,
        names: (&str, &str),
        f: impl Fn(&G, &G) -> G + Sync + Send,
    ) -> PyResult<Self> {
        let b = Broadcast::new(names, &self.shape, &other.shape)?;
        let items = map(py, b.len(), |k| {
            let (i, j) = b.at(k);
            f(&self.items[i], &other.items[j])
        })?;
        Self {
            items,
            shape: b.shape.clone(),
        }
        .checked(names.0)
    }

    /// `f(X, row)` for the rows of an array argument, broadcast against the batch.
    #[allow(clippy::too_many_arguments)]
    pub fn with_rows<'py>(
        &self,
        py: Python<'py>,
        arg: &'static str,
        x: &Bound<'py, PyAny>,
        width: usize,
        tail: &[usize],
        f: impl Fn(&G, &[f64], &mut [f64]) + Sync + Send,
    ) -> PyResult<Array<'py>> {
        let x = Input::read(arg, x, &[width])?;
        x.finite(width)?;
        let b = Broadcast::new(("the group element", arg), &self.shape, &x.shape)?;
        let d = x.data();
        let w: usize = tail.iter().product();
        let out = fill(py, b.len(), w, |k, o| {
            let (i, j) = b.at(k);
            f(&self.items[i], &d[j * width..(j + 1) * width], o)
        })?;
        check_finite("the result", &b.shape, &out, w, "overflows f64")?;
        array(py, out, &b.shape, tail)
    }

    /// The sub-batch at `index` (an integer or a slice over the first axis).
    pub fn index(&self, index: &Bound<'_, PyAny>) -> PyResult<Self> {
        let Some((&n, rest)) = self.shape.split_first() else {
            return Err(PyTypeError::new_err("a single element cannot be indexed"));
        };
        let stride: usize = rest.iter().product();
        if let Ok(i) = index.extract::<isize>() {
            let k = if i < 0 { i + n as isize } else { i };
            if k < 0 || k >= n as isize {
                return Err(PyIndexError::new_err(format!(
                    "index {i} is out of range for a batch of {n}"
                )));
            }
            let k = k as usize;
            return Ok(Self {
                items: self.items[k * stride..(k + 1) * stride].to_vec(),
                shape: rest.to_vec(),
            });
        }
        if let Ok(s) = index.cast::<PySlice>() {
            let ind = s.indices(n as isize)?;
            let mut items = Vec::with_capacity(ind.slicelength * stride);
            let mut k = ind.start;
            for _ in 0..ind.slicelength {
                let k0 = k as usize;
                items.extend_from_slice(&self.items[k0 * stride..(k0 + 1) * stride]);
                k += ind.step;
            }
            let mut shape = self.shape.clone();
            shape[0] = ind.slicelength;
            return Ok(Self { items, shape });
        }
        // anything else numpy takes on the leading axes (boolean masks, index arrays, tuples):
        // the positions it selects from the elements' flat numbering
        let py = index.py();
        let np = py.import("numpy")?;
        let positions = np
            .call_method1("arange", (self.items.len(),))?
            .call_method1("reshape", (PyTuple::new(py, &self.shape)?,))?;
        let chosen = np.call_method1("asarray", (positions.get_item(index)?,))?;
        let shape: Vec<usize> = chosen.getattr("shape")?.extract()?;
        let flat: Vec<usize> = chosen
            .call_method0("ravel")?
            .call_method0("tolist")?
            .extract()?;
        Ok(Self {
            items: flat.iter().map(|&k| self.items[k]).collect(),
            shape,
        })
    }
}

/// What `X @ y` does with a `y` that is not of `X`'s type: a group acts on points
/// (`X @ points` is `X.act(points)`, as in jaxlie); a cotangent group has no such action.
pub trait MatmulOther {
    /// `X @ other`.
    ///
    /// # Errors
    ///
    /// A `TypeError` unless the type acts on points.
    fn matmul_other(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let _ = py;
        Err(PyTypeError::new_err(format!(
            "@ composes two elements of one group, not with {}",
            other.get_type().name()?
        )))
    }
}

/// The tangent map `f` of each row of `x` (`width` numbers in, `tail` out).
pub fn tangent_map<'py>(
    py: Python<'py>,
    arg: &'static str,
    x: &Bound<'py, PyAny>,
    width: usize,
    tail: &[usize],
    f: impl Fn(&[f64], &mut [f64]) + Sync + Send,
) -> PyResult<Array<'py>> {
    let x = Input::read(arg, x, &[width])?;
    x.finite(width)?;
    let d = x.data();
    let w: usize = tail.iter().product();
    let out = fill(py, x.len(), w, |k, o| f(&d[k * width..(k + 1) * width], o))?;
    check_finite("the result", &x.shape, &out, w, "overflows f64")?;
    array(py, out, &x.shape, tail)
}

/// Two tangent rows at a time, broadcast.
pub fn tangent_map2<'py>(
    py: Python<'py>,
    args: (&'static str, &'static str),
    x: &Bound<'py, PyAny>,
    y: &Bound<'py, PyAny>,
    width: usize,
    f: impl Fn(&[f64], &[f64], &mut [f64]) + Sync + Send,
) -> PyResult<Array<'py>> {
    let (x, y) = (
        Input::read(args.0, x, &[width])?,
        Input::read(args.1, y, &[width])?,
    );
    x.finite(width)?;
    y.finite(width)?;
    let b = Broadcast::new(args, &x.shape, &y.shape)?;
    let (dx, dy) = (x.data(), y.data());
    let out = fill(py, b.len(), width, |k, o| {
        let (i, j) = b.at(k);
        f(
            &dx[i * width..(i + 1) * width],
            &dy[j * width..(j + 1) * width],
            o,
        )
    })?;
    check_finite("the result", &b.shape, &out, width, "overflows f64")?;
    array(py, out, &b.shape, &[width])
}

macro_rules! group {
    ($py:ident, $name:literal, $g:ty, $doc:literal) => {
        #[doc = $doc]
        #[pyclass(name = $name, module = "kirchhoff", frozen)]
        #[derive(Clone, Debug)]
        pub struct $py(pub Batch<$g>);

        #[pymethods]
        impl $py {
            /// The group's dimension (tangent coordinates, rotation first).
            #[classattr]
            const DOF: usize = <$g as Element>::DOF;
            /// The numbers `as_array` stores per element.
            #[classattr]
            const PARAMS: usize = <$g as Element>::PARAMS;

            /// The identity, one element or a batch of the given shape.
            #[staticmethod]
            #[pyo3(signature = (shape = None))]
            fn identity(shape: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
                let shape = crate::batch::shape_arg("shape", shape)?;
                let n = crate::batch::count(&shape, <$g as Element>::PARAMS)?
                    / <$g as Element>::PARAMS.max(1);
                Ok(Self(Batch {
                    items: crate::batch::filled(n, <$g as Element>::identity())?,
                    shape,
                }))
            }
            /// `exp(u)` of tangent coordinates of shape `(..., DOF)` (rotation first).
            #[staticmethod]
            fn exp(py: Python<'_>, tangent: &Bound<'_, PyAny>) -> PyResult<Self> {
                Batch::exp(py, tangent).map(Self)
            }
            /// Elements from their stored numbers (`as_array`), each checked.
            #[staticmethod]
            fn from_array(py: Python<'_>, array: &Bound<'_, PyAny>) -> PyResult<Self> {
                Batch::from_array(py, array).map(Self)
            }
            /// The stored numbers, shape `(..., PARAMS)`.
            fn as_array<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
                self.0
                    .rows(py, &[<$g as Element>::PARAMS], |g, o| g.write(o))
            }
            /// `log(X)`, shape `(..., DOF)`.
            fn log<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
                self.0.rows(py, &[<$g as Element>::DOF], |g, o| g.log(o))
            }
            /// `X⁻¹`.
            fn inverse(&self, py: Python<'_>) -> PyResult<Self> {
                let items = map(py, self.0.items.len(), |k| self.0.items[k].inverse())?;
                Batch {
                    items,
                    shape: self.0.shape.clone(),
                }
                .checked("inverse")
                .map(Self)
            }
            /// `X Y`, broadcast over the leading axes.
            fn compose(&self, py: Python<'_>, other: PyRef<'_, Self>) -> PyResult<Self> {
                self.0
                    .zip(py, &other.0, ("self", "other"), |a, b| a.compose(b))
                    .map(Self)
            }
            /// `X @ Y` composes; `X @ points` acts on points (the groups, as `act`).
            fn __matmul__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
                match other.cast::<Self>() {
                    Ok(o) => Ok(self
                        .compose(py, o.borrow())?
                        .into_pyobject(py)?
                        .into_any()
                        .unbind()),
                    Err(_) => MatmulOther::matmul_other(self, py, other),
                }
            }
            /// Exact equality of the stored numbers, element by element (broadcast): a bool for
            /// one element, a bool array for a batch. Use `approx_equal`-style tolerances for
            /// computed values.
            fn __eq__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
                let Ok(o) = other.cast::<Self>() else {
                    return Ok(py.NotImplemented());
                };
                let (a, b) = (self.as_array(py)?, o.borrow().as_array(py)?);
                let same = a
                    .rich_compare(&b, pyo3::basic::CompareOp::Eq)?
                    .call_method1("all", (-1,))?;
                Ok(
                    if self.0.shape.is_empty() && o.borrow().0.shape.is_empty() {
                        same.extract::<bool>()?
                            .into_pyobject(py)?
                            .to_owned()
                            .into_any()
                            .unbind()
                    } else {
                        same.unbind()
                    },
                )
            }
            fn __ne__(&self, py: Python<'_>, other: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
                let eq = self.__eq__(py, other)?.into_bound(py);
                if eq.is(py.NotImplemented().bind(py)) {
                    return Ok(eq.unbind());
                }
                match eq.extract::<bool>() {
                    Ok(b) if eq.is_instance_of::<pyo3::types::PyBool>() => {
                        Ok((!b).into_pyobject(py)?.to_owned().into_any().unbind())
                    }
                    _ => Ok(py
                        .import("numpy")?
                        .call_method1("logical_not", (eq,))?
                        .unbind()),
                }
            }
            /// Pickling: `from_array` of the stored numbers.
            fn __reduce__<'py>(
                &self,
                py: Python<'py>,
            ) -> PyResult<(Bound<'py, PyAny>, (Array<'py>,))> {
                Ok((
                    py.get_type::<Self>().getattr("from_array")?,
                    (self.as_array(py)?,),
                ))
            }
            /// A copy is the same immutable value.
            fn __copy__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
                slf
            }
            fn __deepcopy__<'a>(slf: PyRef<'a, Self>, _memo: &Bound<'_, PyAny>) -> PyRef<'a, Self> {
                slf
            }
            fn __mul__(&self, py: Python<'_>, other: PyRef<'_, Self>) -> PyResult<Self> {
                self.compose(py, other)
            }
            /// `X ⊕ u = X exp(u)`.
            fn rplus(&self, py: Python<'_>, tangent: &Bound<'_, PyAny>) -> PyResult<Self> {
                let e = Batch::<$g>::exp(py, tangent)?;
                self.0
                    .zip(py, &e, ("self", "tangent"), |a, b| a.compose(b))
                    .map(Self)
            }
            /// `Y ⊖ X = log(X⁻¹ Y)`, called on `Y`.
            fn rminus<'py>(&self, py: Python<'py>, other: PyRef<'_, Self>) -> PyResult<Array<'py>> {
                let d = self.0.zip(py, &other.0, ("self", "other"), |y, x| {
                    x.inverse().compose(y)
                })?;
                d.rows(py, &[<$g as Element>::DOF], |g, o| g.log(o))
            }
            /// `Ad_X`, shape `(..., DOF, DOF)`.
            fn adjoint_matrix<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
                let n = <$g as Element>::DOF;
                self.0.rows(py, &[n, n], |g, o| g.adjoint(o))
            }
            /// `Ad_X u`, broadcast.
            fn adjoint<'py>(
                &self,
                py: Python<'py>,
                tangent: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                let n = <$g as Element>::DOF;
                self.0
                    .with_rows(py, "tangent", tangent, n, &[n], |g, u, o| {
                        g.adjoint_apply(u, o)
                    })
            }
            /// `Ad*_X = Ad_Xᵀ`, shape `(..., DOF, DOF)`.
            fn coadjoint_matrix<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
                let n = <$g as Element>::DOF;
                self.0.rows(py, &[n, n], |g, o| {
                    g.adjoint(o);
                    for i in 0..n {
                        for j in 0..i {
                            o.swap(i * n + j, j * n + i);
                        }
                    }
                })
            }
            /// `Ad*_X P = Ad_Xᵀ P` of momenta or wrenches, broadcast.
            fn coadjoint<'py>(
                &self,
                py: Python<'py>,
                momentum: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                let n = <$g as Element>::DOF;
                self.0
                    .with_rows(py, "momentum", momentum, n, &[n], |g, p, o| {
                        g.coadjoint_apply(p, o)
                    })
            }
            /// `ad_u`, shape `(..., DOF, DOF)`: `ad_u v = [u, v]`.
            #[staticmethod]
            fn ad_matrix<'py>(
                py: Python<'py>,
                tangent: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                let n = <$g as Element>::DOF;
                tangent_map(py, "tangent", tangent, n, &[n, n], <$g as Element>::ad)
            }
            /// `ad*_u = ad_uᵀ`, shape `(..., DOF, DOF)`.
            #[staticmethod]
            fn coad_matrix<'py>(
                py: Python<'py>,
                tangent: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                let n = <$g as Element>::DOF;
                tangent_map(py, "tangent", tangent, n, &[n, n], |u, o| {
                    <$g as Element>::ad(u, o);
                    for i in 0..n {
                        for j in 0..i {
                            o.swap(i * n + j, j * n + i);
                        }
                    }
                })
            }
            /// `[u, v] = ad_u v`, broadcast.
            #[staticmethod]
            fn bracket<'py>(
                py: Python<'py>,
                u: &Bound<'py, PyAny>,
                v: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                tangent_map2(
                    py,
                    ("u", "v"),
                    u,
                    v,
                    <$g as Element>::DOF,
                    <$g as Element>::bracket,
                )
            }
            /// `ad*_u P`, broadcast (Lie–Poisson: `Ṗ = ad*_U P + W`).
            #[staticmethod]
            fn coad<'py>(
                py: Python<'py>,
                tangent: &Bound<'py, PyAny>,
                momentum: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                tangent_map2(
                    py,
                    ("tangent", "momentum"),
                    tangent,
                    momentum,
                    <$g as Element>::DOF,
                    <$g as Element>::coad_apply,
                )
            }
            /// The leading shape (`()` for one element).
            #[getter]
            fn shape<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
                PyTuple::new(py, &self.0.shape)
            }
            fn __len__(&self) -> PyResult<usize> {
                self.0
                    .shape
                    .first()
                    .copied()
                    .ok_or_else(|| PyTypeError::new_err("a single element has no len()"))
            }
            fn __getitem__(&self, index: &Bound<'_, PyAny>) -> PyResult<Self> {
                self.0.index(index).map(Self)
            }
            fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
                if self.0.shape.is_empty() {
                    let a = self.as_array(py)?;
                    Ok(format!("{}({})", $name, a.str()?))
                } else {
                    Ok(format!("{}(batch of shape {:?})", $name, self.0.shape))
                }
            }
        }
    };
}

/// The four Jacobians of `exp` as static methods, for a group and for its cotangent group.
macro_rules! jacobian_methods {
    ($py:ident, $g:ty) => {
        #[pymethods]
        impl $py {
            /// `J_l(u)`: `exp(u + δ) ≈ exp(J_l(u) δ) exp(u)`.
            #[staticmethod]
            fn left_jacobian<'py>(
                py: Python<'py>,
                tangent: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                jacobian::<$g>(py, tangent, Jacobian::Left)
            }
            /// `J_r(u)`: `exp(u + δ) ≈ exp(u) exp(J_r(u) δ)` (right perturbation).
            #[staticmethod]
            fn right_jacobian<'py>(
                py: Python<'py>,
                tangent: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                jacobian::<$g>(py, tangent, Jacobian::Right)
            }
            /// `J_l(u)⁻¹`.
            #[staticmethod]
            fn left_jacobian_inverse<'py>(
                py: Python<'py>,
                tangent: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                jacobian::<$g>(py, tangent, Jacobian::LeftInverse)
            }
            /// `J_r(u)⁻¹`.
            #[staticmethod]
            fn right_jacobian_inverse<'py>(
                py: Python<'py>,
                tangent: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                jacobian::<$g>(py, tangent, Jacobian::RightInverse)
            }
        }
    };
}

/// Points and matrices, for a group acting on points.
macro_rules! action_methods {
    ($py:ident, $g:ty) => {
        #[pymethods]
        impl $py {
            /// `X p` of points of shape `(..., POINT)`, broadcast.
            fn act<'py>(
                &self,
                py: Python<'py>,
                points: &Bound<'py, PyAny>,
            ) -> PyResult<Array<'py>> {
                let n = <$g as Acts>::POINT;
                self.0.with_rows(py, "points", points, n, &[n], |g, p, o| {
                    <$g as Acts>::act(g, p, o)
                })
            }
            /// The matrix (homogeneous for SE(n)), shape `(..., MATRIX, MATRIX)`.
            fn as_matrix<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
                let n = <$g as Acts>::MATRIX;
                self.0.rows(py, &[n, n], |g, o| <$g as Acts>::matrix(g, o))
            }
        }
        impl MatmulOther for $py {
            fn matmul_other(
                &self,
                py: Python<'_>,
                other: &Bound<'_, PyAny>,
            ) -> PyResult<Py<PyAny>> {
                Ok(self.act(py, other)?.into_any().unbind())
            }
        }
    };
}

fn jacobian<'py, G: Jacobians>(
    py: Python<'py>,
    tangent: &Bound<'py, PyAny>,
    which: Jacobian,
) -> PyResult<Array<'py>> {
    let n = G::DOF;
    if matches!(which, Jacobian::LeftInverse | Jacobian::RightInverse) {
        // refused, naming the element, where the inverse does not exist
        let x = Input::read("tangent", tangent, &[n])?;
        x.finite(n)?;
        if let Some((k, why)) = x
            .data()
            .chunks(n)
            .enumerate()
            .find_map(|(k, u)| G::singular(which, u).map(|w| (k, w)))
        {
            return Err(crate::batch::bad("tangent", &x.shape, k, why));
        }
    }
    tangent_map(py, "tangent", tangent, n, &[n, n], |u, o| {
        G::jacobian(which, u, o)
    })
}

group!(
    PySO2,
    "SO2",
    SO2<f64>,
    "Planar rotations, stored as `(cos θ, sin θ)`."
);
group!(
    PySE2,
    "SE2",
    SE2<f64>,
    "Planar poses, stored as `(cos θ, sin θ, x₁, x₂)`; tangent `(ω, v₁, v₂)`."
);
group!(
    PySO3,
    "SO3",
    SO3<f64>,
    "Rotations in 3D, stored as `R` row-major (9 numbers)."
);
group!(
    PySE3,
    "SE3",
    SE3<f64>,
    "Poses in 3D, stored as `R` row-major then `x` (12 numbers); tangent `(ω, v)`, rotation first."
);
group!(
    PySO2Cotangent,
    "SO2Cotangent",
    SO2Cotangent<f64>,
    "`SO(2) ⋉ so(2)*`: `(R, P)`, stored as SO2's numbers then `P`."
);
group!(
    PySE2Cotangent,
    "SE2Cotangent",
    SE2Cotangent<f64>,
    "`SE(2) ⋉ se(2)*`: `(Q, P)`, stored as SE2's numbers then `P`."
);
group!(
    PySO3Cotangent,
    "SO3Cotangent",
    SO3Cotangent<f64>,
    "`SO(3) ⋉ so(3)*`: `(R, P)`, stored as SO3's numbers then `P`."
);
group!(
    PySE3Cotangent,
    "SE3Cotangent",
    SE3Cotangent<f64>,
    "`SE(3) ⋉ se(3)*`, the phase space of the paper: `(Q, P)`, stored as SE3's numbers then `P = (π, p)`."
);
jacobian_methods!(PySO2, SO2<f64>);
jacobian_methods!(PySE2, SE2<f64>);
jacobian_methods!(PySO3, SO3<f64>);
jacobian_methods!(PySE3, SE3<f64>);
jacobian_methods!(PySO2Cotangent, SO2Cotangent<f64>);
jacobian_methods!(PySE2Cotangent, SE2Cotangent<f64>);
jacobian_methods!(PySO3Cotangent, SO3Cotangent<f64>);
jacobian_methods!(PySE3Cotangent, SE3Cotangent<f64>);
action_methods!(PySO2, SO2<f64>);
action_methods!(PySE2, SE2<f64>);
action_methods!(PySO3, SO3<f64>);
action_methods!(PySE3, SE3<f64>);

#[pymethods]
impl PySO2 {
    /// Rotations by angles (rad), any shape.
    #[staticmethod]
    fn from_angle(py: Python<'_>, angle: &Bound<'_, PyAny>) -> PyResult<Self> {
        let a = Input::read("angle", angle, &[])?;
        a.finite(1)?;
        let d = a.data();
        let items = map(py, a.len(), |k| SO2::from_angle(d[k]))?;
        Ok(Self(Batch {
            items,
            shape: a.shape.clone(),
        }))
    }
    /// Rotations from rotation matrices `(..., 2, 2)`, checked (`|RᵀR − I| ≤ 1e-9`, `det R > 0`).
    #[staticmethod]
    fn from_matrix(py: Python<'_>, matrix: &Bound<'_, PyAny>) -> PyResult<Self> {
        let m = Input::read("matrix", matrix, &[2, 2])?;
        let d = m.data();
        let read = map(py, m.len(), |k| {
            let r = &d[4 * k..4 * k + 4];
            SO2::from_matrix(kirchhoff_lie::nalgebra::Matrix2::new(
                r[0], r[1], r[2], r[3],
            ))
            .map_err(|e| e.to_string())
        })?;
        Batch::collect(read, "matrix", &m.shape).map(Self)
    }
    /// The angles in `(-π, π]`.
    fn angle<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        self.0.rows(py, &[], |g, o| o[0] = g.angle())
    }
}

fn rotation_translation<G: Element, R: Element, const T: usize>(
    py: Python<'_>,
    rotation: &Batch<R>,
    translation: &Bound<'_, PyAny>,
    make: impl Fn(&R, &[f64]) -> G + Sync + Send,
) -> PyResult<Batch<G>> {
    let x = Input::read("translation", translation, &[T])?;
    x.finite(T)?;
    let b = Broadcast::new(("rotation", "translation"), &rotation.shape, &x.shape)?;
    let d = x.data();
    let items = map(py, b.len(), |k| {
        let (i, j) = b.at(k);
        make(&rotation.items[i], &d[j * T..(j + 1) * T])
    })?;
    Ok(Batch {
        items,
        shape: b.shape.clone(),
    })
}

/// `(ω, v)` joined into tangent coordinates `(..., 1 + N)` or `(..., 3 + N)`, rotation first:
/// each read as floats with its trailing axis checked (`ω` of SE(2) is a scalar per element),
/// the leading axes broadcast.
fn join_coords<'py>(
    py: Python<'py>,
    omega: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    omega_len: Option<usize>,
    v_len: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let np = py.import("numpy")?;
    let as_float = |x: &Bound<'py, PyAny>| np.call_method1("asarray", (x, "float64"));
    let mut w = as_float(omega)?;
    let v = as_float(v)?;
    let trailing = |a: &Bound<'py, PyAny>| -> PyResult<Option<usize>> {
        let shape: Vec<usize> = a.getattr("shape")?.extract()?;
        Ok(shape.last().copied())
    };
    match omega_len {
        Some(n) if trailing(&w)? != Some(n) => {
            return Err(PyValueError::new_err(format!(
                "omega: expected shape (..., {n}), got {}",
                w.getattr("shape")?.repr()?
            )));
        }
        Some(_) => {}
        // a planar rate: one number per element
        None => {
            w = w.call_method1(
                "__getitem__",
                ((pyo3::types::PyEllipsis::get(py), py.None()),),
            )?
        }
    }
    if trailing(&v)? != Some(v_len) {
        return Err(PyValueError::new_err(format!(
            "v: expected shape (..., {v_len}), got {}",
            v.getattr("shape")?.repr()?
        )));
    }
    let lead = |a: &Bound<'py, PyAny>| -> PyResult<Bound<'py, PyAny>> {
        a.getattr("shape")?
            .call_method1("__getitem__", (PySlice::new(py, 0, -1, 1),))
    };
    let shape = np.call_method1("broadcast_shapes", (lead(&w)?, lead(&v)?))?;
    let grow = |a: &Bound<'py, PyAny>, n: usize| -> PyResult<Bound<'py, PyAny>> {
        let full = shape.call_method1("__add__", (PyTuple::new(py, [n])?,))?;
        np.call_method1("broadcast_to", (a, full))
    };
    let n_w = omega_len.unwrap_or(1);
    np.call_method1(
        "concatenate",
        (PyTuple::new(py, [grow(&w, n_w)?, grow(&v, v_len)?])?, -1),
    )
}

#[pymethods]
impl PySE2 {
    /// `exp(u)` of `u = (ω, v₁, v₂)` given by its parts, with keywords so that the order is
    /// never guessed: `omega` of shape `(...)`, `v` of shape `(..., 2)`, broadcast.
    #[staticmethod]
    #[pyo3(signature = (*, omega, v))]
    fn exp_coords(
        py: Python<'_>,
        omega: &Bound<'_, PyAny>,
        v: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let u = join_coords(py, omega, v, None, 2)?;
        Batch::exp(py, &u).map(Self)
    }
    /// `log(Q)` as its parts `(ω, v)`: shapes `(...)` and `(..., 2)`.
    fn log_coords<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let u = self.log(py)?.into_any();
        let ellipsis = pyo3::types::PyEllipsis::get(py);
        Ok((
            u.get_item((ellipsis, 0))?,
            u.get_item((ellipsis, PySlice::new(py, 1, 3, 1)))?,
        ))
    }
    /// Poses from rotations and translations `(..., 2)`, broadcast.
    #[staticmethod]
    fn from_rotation_translation(
        py: Python<'_>,
        rotation: PyRef<'_, PySO2>,
        translation: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        rotation_translation::<_, _, 2>(py, &rotation.0, translation, |r, t| {
            SE2::new(*r, Vector2::new(t[0], t[1]))
        })
        .map(Self)
    }
    /// Poses from homogeneous matrices `(..., 3, 3)`, checked.
    #[staticmethod]
    fn from_matrix(py: Python<'_>, matrix: &Bound<'_, PyAny>) -> PyResult<Self> {
        let m = Input::read("matrix", matrix, &[3, 3])?;
        let d = m.data();
        let read = map(py, m.len(), |k| {
            let r = Matrix3::from_row_slice(&d[9 * k..9 * k + 9]);
            SE2::try_from(r).map_err(|e| e.to_string())
        })?;
        Batch::collect(read, "matrix", &m.shape).map(Self)
    }
    /// The rotations.
    fn rotation(&self) -> PySO2 {
        PySO2(Batch {
            items: self.0.items.iter().map(|g| g.rotation).collect(),
            shape: self.0.shape.clone(),
        })
    }
    /// The translations, `(..., 2)`.
    fn translation<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        self.0
            .rows(py, &[2], |g, o| o.copy_from_slice(g.translation.as_slice()))
    }
}

#[pymethods]
impl PySO3 {
    /// Rotations of unit quaternions `[x, y, z, w]` (scalar last, as scipy), shape `(..., 4)`:
    /// any nonzero finite quaternion, normalised.
    #[staticmethod]
    fn from_quat(py: Python<'_>, quat: &Bound<'_, PyAny>) -> PyResult<Self> {
        let q = Input::read("quat", quat, &[4])?;
        let d = q.data();
        let read = map(py, q.len(), |k| {
            let c = &d[4 * k..4 * k + 4];
            SO3::from_quaternion(&Quaternion::new(c[3], c[0], c[1], c[2]))
                .map_err(|e| e.to_string())
        })?;
        Batch::collect(read, "quat", &q.shape).map(Self)
    }
    /// The unit quaternions `[x, y, z, w]` with `w ≥ 0`, shape `(..., 4)`.
    fn as_quat<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        self.0.rows(py, &[4], |g, o| {
            o.copy_from_slice(g.to_quaternion().coords.as_slice())
        })
    }
    /// Rotations from matrices `(..., 3, 3)`: checked (`|RᵀR − I|ᵢⱼ ≤ 1e-9`, `det R > 0`), or
    /// with `normalize=True` the nearest rotation of any well-conditioned matrix with `det > 0`.
    #[staticmethod]
    #[pyo3(signature = (matrix, normalize = false))]
    fn from_matrix(py: Python<'_>, matrix: &Bound<'_, PyAny>, normalize: bool) -> PyResult<Self> {
        let m = Input::read("matrix", matrix, &[3, 3])?;
        let d = m.data();
        let read = map(py, m.len(), |k| {
            let r = Matrix3::from_row_slice(&d[9 * k..9 * k + 9]);
            if normalize {
                SO3::from_matrix_normalized(r).map_err(|e| e.to_string())
            } else {
                SO3::from_matrix(r).map_err(|e| {
                    format!(
                        "{e}; pass normalize=True for the nearest rotation (scipy's \
                         Rotation.from_matrix orthonormalises by default; here a matrix that is \
                         not a rotation is refused unless asked)"
                    )
                })
            }
        })?;
        Batch::collect(read, "matrix", &m.shape).map(Self)
    }
    /// The rotations of Euler angles `(..., 3)` (radians, finite) about `axes` (each 0, 1 or
    /// 2), intrinsic or extrinsic: `kirchhoff_lie::SO3::from_euler`. The package's
    /// `SO3.from_euler(seq, angles, degrees)` reads scipy's sequence text and calls this.
    #[staticmethod]
    fn _from_euler(
        py: Python<'_>,
        axes: [usize; 3],
        intrinsic: bool,
        angles: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let seq = EulerSequence::new(axes, intrinsic)
            .map_err(|e| PyValueError::new_err(format!("seq: {e}")))?;
        let a = Input::read("angles", angles, &[3])?;
        a.finite(3)?;
        let d = a.data();
        let items = map(py, a.len(), |k| {
            SO3::from_euler(seq, [d[3 * k], d[3 * k + 1], d[3 * k + 2]])
        })?;
        Ok(Self(Batch {
            items,
            shape: a.shape.clone(),
        }))
    }
    /// The Euler angles `(..., 3)` of the rotations about `axes`, intrinsic or extrinsic, and
    /// whether any is at gimbal lock: `kirchhoff_lie::SO3::to_euler` (the package's
    /// `as_euler` warns on the flag, as scipy does).
    fn _as_euler<'py>(
        &self,
        py: Python<'py>,
        axes: [usize; 3],
        intrinsic: bool,
    ) -> PyResult<(Array<'py>, bool)> {
        let seq = EulerSequence::new(axes, intrinsic)
            .map_err(|e| PyValueError::new_err(format!("seq: {e}")))?;
        let locked = std::sync::atomic::AtomicBool::new(false);
        let out = self.0.rows(py, &[3], |g, o| {
            let (angles, lock) = g.to_euler(seq);
            if lock {
                locked.store(true, std::sync::atomic::Ordering::Relaxed);
            }
            o.copy_from_slice(&angles);
        })?;
        Ok((out, locked.into_inner()))
    }
    /// Rotations by rotation vectors (`exp`), as scipy's `from_rotvec`.
    #[staticmethod]
    fn from_rotvec(py: Python<'_>, rotvec: &Bound<'_, PyAny>) -> PyResult<Self> {
        Batch::exp(py, rotvec).map(Self)
    }
}

#[pymethods]
impl PySE3 {
    /// `exp(u)` of `u = (ω, v)` given by its parts, with keywords so that the order is never
    /// guessed (jaxlie, manif, Sophus and Pinocchio store `(v, ω)`; Kirchhoff, as the paper,
    /// `(ω, v)`): `omega` and `v` of shape `(..., 3)`, broadcast.
    #[staticmethod]
    #[pyo3(signature = (*, omega, v))]
    fn exp_coords(
        py: Python<'_>,
        omega: &Bound<'_, PyAny>,
        v: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let u = join_coords(py, omega, v, Some(3), 3)?;
        Batch::exp(py, &u).map(Self)
    }
    /// `log(Q)` as its parts `(ω, v)`, each of shape `(..., 3)`.
    fn log_coords<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let u = self.log(py)?.into_any();
        let ellipsis = pyo3::types::PyEllipsis::get(py);
        Ok((
            u.get_item((ellipsis, PySlice::new(py, 0, 3, 1)))?,
            u.get_item((ellipsis, PySlice::new(py, 3, 6, 1)))?,
        ))
    }
    /// Poses from rotations and translations `(..., 3)`, broadcast.
    #[staticmethod]
    fn from_rotation_translation(
        py: Python<'_>,
        rotation: PyRef<'_, PySO3>,
        translation: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        rotation_translation::<_, _, 3>(py, &rotation.0, translation, |r, t| {
            SE3::new(*r, Vector3::new(t[0], t[1], t[2]))
        })
        .map(Self)
    }
    /// Poses from homogeneous matrices `(..., 4, 4)`, checked.
    #[staticmethod]
    fn from_matrix(py: Python<'_>, matrix: &Bound<'_, PyAny>) -> PyResult<Self> {
        let m = Input::read("matrix", matrix, &[4, 4])?;
        let d = m.data();
        let read = map(py, m.len(), |k| {
            let r = Matrix4::from_row_slice(&d[16 * k..16 * k + 16]);
            SE3::try_from(r).map_err(|e| e.to_string())
        })?;
        Batch::collect(read, "matrix", &m.shape).map(Self)
    }
    /// The rotations.
    fn rotation(&self) -> PySO3 {
        PySO3(Batch {
            items: self.0.items.iter().map(|g| g.rotation).collect(),
            shape: self.0.shape.clone(),
        })
    }
    /// The translations, `(..., 3)`.
    fn translation<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        self.0
            .rows(py, &[3], |g, o| o.copy_from_slice(g.translation.as_slice()))
    }
}

macro_rules! cotangent_methods {
    ($py:ident, $gpy:ident, $g:ty, $n:literal) => {
        impl MatmulOther for $py {}
        #[pymethods]
        impl $py {
            /// `(Q, P)` from group elements and momenta `(..., DOF / 2)`, broadcast.
            #[staticmethod]
            fn from_parts(
                py: Python<'_>,
                q: PyRef<'_, $gpy>,
                p: &Bound<'_, PyAny>,
            ) -> PyResult<Self> {
                rotation_translation::<_, _, $n>(py, &q.0, p, |q, p| {
                    kirchhoff_lie::Cotangent::new(
                        *q,
                        kirchhoff_lie::Momentum(
                            kirchhoff_lie::nalgebra::SVector::<f64, $n>::from_column_slice(p),
                        ),
                    )
                })
                .map(Self)
            }
            /// The group part `Q`.
            fn q(&self) -> $gpy {
                $gpy(Batch {
                    items: self.0.items.iter().map(|g| g.q).collect(),
                    shape: self.0.shape.clone(),
                })
            }
            /// The momentum part `P`, `(..., DOF / 2)`.
            fn p<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
                self.0
                    .rows(py, &[$n], |g, o| o.copy_from_slice(g.p.0.as_slice()))
            }
            /// The right-invariant error `(Q Q_d⁻¹, Ad*_{Q_d⁻¹}(P − P_d))` (`eq:err_def`), broadcast.
            fn right_error(&self, py: Python<'_>, desired: PyRef<'_, Self>) -> PyResult<Self> {
                self.0
                    .zip(py, &desired.0, ("self", "desired"), |x, d| x.right_error(d))
                    .map(Self)
            }
        }
    };
}
cotangent_methods!(PySO2Cotangent, PySO2, SO2<f64>, 1);
cotangent_methods!(PySE2Cotangent, PySE2, SE2<f64>, 3);
cotangent_methods!(PySO3Cotangent, PySO3, SO3<f64>, 3);
cotangent_methods!(PySE3Cotangent, PySE3, SE3<f64>, 6);

/// Adds the group types to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySO2>()?;
    m.add_class::<PySE2>()?;
    m.add_class::<PySO3>()?;
    m.add_class::<PySE3>()?;
    m.add_class::<PySO2Cotangent>()?;
    m.add_class::<PySE2Cotangent>()?;
    m.add_class::<PySO3Cotangent>()?;
    m.add_class::<PySE3Cotangent>()?;
    Ok(())
}
