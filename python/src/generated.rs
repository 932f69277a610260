//! The generated functions of `kirchhoff-generated` on arrays of their argument fields (or of
//! their structs' storage), in f64 or f32: `control_law` also through its lanes forms
//! (`lanes = 2, 4, 8`), the others one element at a time. The fields of each struct come from its declaration (`kirchhoff-generated-functions`),
//! the one description the generator itself reads.

use crate::batch::{Broadcast, Input, SERIAL_BELOW, array, array_f32};
use kirchhoff_codegen::Arguments;
use kirchhoff_codegen::kinds::Shape;
use kirchhoff_generated as gen_;
use kirchhoff_generated_functions as decl;
use kirchhoff_generated_functions::promises::{Promise, promise};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rayon::prelude::*;

/// The argument struct of each function.
fn info(function: &str) -> PyResult<kirchhoff_codegen::ArgsInfo> {
    Ok(match function {
        "control_law" | "control_law_jacobian" | "closed_loop" | "closed_loop_jacobian" => {
            <decl::TrackingArgs<f64> as Arguments<f64>>::info()
        }
        "lyapunov" | "lyapunov_gradient" => <decl::LyapunovArgs<f64> as Arguments<f64>>::info(),
        "planar_law" | "planar_law_jacobian" => {
            <decl::planar::PlanarArgs<f64> as Arguments<f64>>::info()
        }
        _ => {
            return Err(PyValueError::new_err(format!(
                "unknown generated function {function:?}; the functions are {}",
                FUNCTIONS.join(", ")
            )));
        }
    })
}

/// The generated functions callable from Python.
pub const FUNCTIONS: [&str; 8] = [
    "control_law",
    "control_law_jacobian",
    "lyapunov",
    "lyapunov_gradient",
    "closed_loop",
    "closed_loop_jacobian",
    "planar_law",
    "planar_law_jacobian",
];

/// A field: `(name, shape, layout, doc)`.
type Field = (String, Vec<usize>, String, String);

/// The argument fields of a generated function, in storage order: `(name, shape, layout,
/// doc)` (shape `()` for a number, `(n,)` for a vector, `(r, c)` for a row-major matrix).
#[pyfunction]
pub fn fields(function: &str) -> PyResult<Vec<Field>> {
    let i = info(function)?;
    Ok(i.fields
        .iter()
        .map(|f| {
            let shape = match f.shape {
                Shape::Scalar => vec![],
                Shape::Vector(n) => vec![n],
                Shape::Matrix(r, c) => vec![r, c],
            };
            (
                f.name.to_string(),
                shape,
                f.layout.to_string(),
                f.doc.clone(),
            )
        })
        .collect())
}

/// Where the rows of arguments come from: `fill(k, row)` writes state `k`'s `len` entries.
pub struct Rows<'a, T> {
    /// The number of states.
    pub n: usize,
    /// Entries per state.
    pub len: usize,
    /// Writes the entries every state shares (the fields given once).
    pub init: &'a (dyn Fn(&mut [T]) + Sync),
    /// Writes one state's other entries.
    pub fill: &'a (dyn Fn(usize, &mut [T]) + Sync),
    /// The states' entries themselves, when they are stored one after another (no copy).
    pub direct: Option<&'a [T]>,
}

/// Runs `f` on blocks of `block` states (`block * len` entries in, `block * out` out), the
/// states from `start` to `end`, on the pool for large batches.
fn rows<T: Copy + Default + Send + Sync>(
    py: Python<'_>,
    src: &Rows<'_, T>,
    (start, end): (usize, usize),
    block: usize,
    out: usize,
    f: impl Fn(&[T], &mut [T]) + Sync + Send,
) -> PyResult<Vec<T>> {
    let blocks = (end - start) / block;
    let mut o = crate::batch::filled(crate::batch::count(&[blocks, block], out)?, T::default())?;
    // a buffer of `block` rows per task, the shared entries written once
    let buffer = || {
        let mut row = vec![T::default(); block * src.len];
        if src.direct.is_none() {
            row.chunks_mut(src.len).for_each(|r| (src.init)(r));
        }
        row
    };
    let run = |row: &mut Vec<T>, i: usize, o: &mut [T]| {
        if let Some(d) = src.direct {
            let k = start + i * block;
            return f(&d[k * src.len..(k + block) * src.len], o);
        }
        for l in 0..block {
            (src.fill)(
                start + i * block + l,
                &mut row[l * src.len..(l + 1) * src.len],
            );
        }
        f(row, o)
    };
    let serial = blocks * block < SERIAL_BELOW || rayon::current_num_threads() == 1;
    // calls `run` on the output's rows `first..` of one part of it
    let part = |o: &mut [T], first: usize| {
        if serial {
            let mut row = buffer();
            o.chunks_mut(block * out)
                .enumerate()
                .for_each(|(i, o)| run(&mut row, first + i, o));
        } else {
            o.par_chunks_mut(block * out)
                .enumerate()
                .with_min_len(64)
                .for_each_init(buffer, |row, (i, o)| run(row, first + i, o));
        }
    };
    if blocks * block < crate::batch::INTERRUPTIBLE_FROM {
        py.detach(|| part(&mut o, 0));
    } else {
        // in parts of about BLOCK states, between which a Ctrl-C stops it
        let per = (crate::batch::BLOCK / block).max(1);
        crate::batch::interruptible(py, |stop| {
            for (p, chunk) in o.chunks_mut(per * block * out).enumerate() {
                if stop.load(std::sync::atomic::Ordering::Relaxed) {
                    return;
                }
                part(chunk, p * per);
            }
        })?;
    }
    Ok(o)
}

macro_rules! flat {
    ($v:expr) => {
        $v.as_flattened()
    };
}

/// One generated function per scalar type: how many numbers it returns (value, then the
/// Jacobian row-major) and their shapes.
macro_rules! dispatch {
    ($m:ident, $t:ty, $function:expr, $d:expr, $py:expr, $lanes:expr) => {{
        use gen_::$m as g;
        let py = $py;
        let d: &Rows<'_, $t> = $d;
        macro_rules! one {
            ($args:ident, $n:expr, |$a:ident, $o:ident| $body:expr) => {
                rows(py, d, (0, d.n), 1, $n, |s, $o| {
                    let $a = g::$args::from_storage(s.try_into().expect("storage"));
                    $body
                })?
            };
        }
        match $function {
            "control_law" => (control_law_lanes!($m, $t, d, py, $lanes), vec![vec![6]]),
            "control_law_jacobian" => (
                one!(TrackingArgs, 6 + 72, |a, o| {
                    let (u, j) = g::control_law_jacobian(&a);
                    o[..6].copy_from_slice(&u);
                    o[6..].copy_from_slice(flat!(j));
                }),
                vec![vec![6], vec![6, 12]],
            ),
            "lyapunov" => (
                one!(LyapunovArgs, 1, |a, o| o[0] = g::lyapunov(&a)),
                vec![vec![]],
            ),
            "lyapunov_gradient" => (
                one!(LyapunovArgs, 13, |a, o| {
                    let (l, j) = g::lyapunov_gradient(&a);
                    o[0] = l;
                    o[1..].copy_from_slice(&j);
                }),
                vec![vec![], vec![12]],
            ),
            "closed_loop" => (
                one!(TrackingArgs, 12, |a, o| o
                    .copy_from_slice(&g::closed_loop(&a))),
                vec![vec![12]],
            ),
            "closed_loop_jacobian" => (
                one!(TrackingArgs, 12 + 144, |a, o| {
                    let (f, j) = g::closed_loop_jacobian(&a);
                    o[..12].copy_from_slice(&f);
                    o[12..].copy_from_slice(flat!(j));
                }),
                vec![vec![12], vec![12, 12]],
            ),
            "planar_law" => (
                one!(PlanarArgs, 3, |a, o| o.copy_from_slice(&g::planar_law(&a))),
                vec![vec![3]],
            ),
            "planar_law_jacobian" => (
                one!(PlanarArgs, 3 + 18, |a, o| {
                    let (u, j) = g::planar_law_jacobian(&a);
                    o[..3].copy_from_slice(&u);
                    o[3..].copy_from_slice(flat!(j));
                }),
                vec![vec![3], vec![3, 6]],
            ),
            _ => unreachable!("checked by info()"),
        }
    }};
}

/// `control_law` over rows, `lanes` rows at a time through the lanes form (1: the scalar
/// function); the rows left over go through the scalar function.
macro_rules! control_law_lanes {
    (f64, $t:ty, $d:expr, $py:expr, $lanes:expr) => {
        lanes_of!($t, $d, $py, $lanes, f64; 2 => f64x2, 4 => f64x4, 8 => f64x8)
    };
    (f32, $t:ty, $d:expr, $py:expr, $lanes:expr) => {
        lanes_of!($t, $d, $py, $lanes, f32; 2 => f32x2, 4 => f32x4, 8 => f32x8)
    };
}

macro_rules! lanes_of {
    ($t:ty, $d:expr, $py:expr, $lanes:expr, $one:ident; $($w:literal => $m:ident),*) => {{
        use gen_::$one as one;
        let len = one::TrackingArgs::LEN;
        let scalar = |s: &[$t], o: &mut [$t]| {
            o.copy_from_slice(&one::control_law(&one::TrackingArgs::from_storage(s.try_into().expect("storage"))))
        };
        let n = $d.n;
        match $lanes {
            $($w => {
                // whole blocks of $w states through the lanes form, the rest one at a time
                let full = n / $w * $w;
                let mut out = rows($py, $d, (0, full), $w, 6, |s, o| {
                    let states: [one::TrackingArgs; $w] = core::array::from_fn(|l| {
                        one::TrackingArgs::from_storage(s[l * len..(l + 1) * len].try_into().expect("storage"))
                    });
                    let u = gen_::$m::control_law(&gen_::$m::TrackingArgs::from_lanes(&states));
                    for (k, c) in u.iter().enumerate() {
                        for l in 0..$w {
                            o[l * 6 + k] = c.0[l];
                        }
                    }
                })?;
                out.extend(rows($py, $d, (full, n), 1, 6, scalar)?);
                out
            })*
            _ => rows($py, $d, (0, n), 1, 6, scalar)?,
        }
    }};
}

/// Calls a generated function on its argument fields, in storage order, each `(...,
/// *field_shape)` and broadcast against the others (a constant such as the inertia is given
/// once, not per state), or on one storage array `(..., LEN)`; returns its outputs (the value,
/// then the Jacobian or gradient), each `(..., *shape)`, in f64 or f32.
#[pyfunction]
#[pyo3(signature = (function, args, dtype = "float64", lanes = 0))]
pub fn call<'py>(
    py: Python<'py>,
    function: &str,
    args: Vec<Bound<'py, PyAny>>,
    dtype: &str,
    lanes: usize,
) -> PyResult<Vec<Bound<'py, PyAny>>> {
    let i = info(function)?;
    let len = i.len();
    if !matches!(dtype, "float64" | "float32") {
        return Err(PyValueError::new_err(format!(
            "dtype: {dtype:?} is neither float64 nor float32"
        )));
    }
    // the lanes forms that exist: 2, 4 and 8 states per call, of control_law only
    match (function, lanes) {
        (_, 0 | 1) | ("control_law", 2 | 4 | 8) => {}
        ("control_law", n) => {
            return Err(PyValueError::new_err(format!(
                "lanes: control_law has lanes forms of 2, 4 and 8 states, not {n} (0, the \
                 default, is the scalar function)"
            )));
        }
        (f, n) => {
            return Err(PyValueError::new_err(format!(
                "lanes: {f} has no lanes form (only control_law has, of 2, 4 and 8 states), so \
                 lanes={n} does not apply"
            )));
        }
    }
    // either the packed storage, or one array per field
    let parts: Vec<(&'static str, usize)> = if args.len() == 1 {
        vec![("storage", len)]
    } else if args.len() == i.fields.len() {
        i.fields.iter().map(|f| (f.name, f.shape.len())).collect()
    } else {
        return Err(PyValueError::new_err(format!(
            "{function}: expected its {} fields or one storage array, got {} arrays",
            i.fields.len(),
            args.len()
        )));
    };
    let shapes: Vec<Vec<usize>> = if args.len() == 1 {
        vec![vec![len]]
    } else {
        i.fields
            .iter()
            .map(|f| match f.shape {
                Shape::Scalar => vec![],
                Shape::Vector(n) => vec![n],
                Shape::Matrix(r, c) => vec![r, c],
            })
            .collect()
    };
    let inputs = args
        .iter()
        .zip(&parts)
        .zip(&shapes)
        .map(|((a, (name, _)), s)| Input::read(name, a, s))
        .collect::<PyResult<Vec<_>>>()?;
    for (x, (_, w)) in inputs.iter().zip(&parts) {
        x.finite(*w)?;
    }
    // what each field promises (a unit quaternion, positive-definite gains and inertia),
    // checked on every element given
    let mut at = 0;
    for (k, f) in i.fields.iter().enumerate() {
        let w = f.shape.len();
        at += w;
        let p = promise(i.name, f.name);
        if p == Promise::Any {
            continue;
        }
        // in the packed storage, or its own array
        let (x, offset, width) = if inputs.len() == 1 {
            (&inputs[0], at - w, len)
        } else {
            (&inputs[k], 0, w)
        };
        for (e, row) in x.data().chunks(width).enumerate() {
            p.check(&row[offset..offset + w])
                .map_err(|why| crate::batch::bad(f.name, &x.shape, e, why))?;
        }
    }
    let names: Vec<&str> = parts.iter().map(|p| p.0).collect();
    let leads: Vec<&[usize]> = inputs.iter().map(|x| x.shape.as_slice()).collect();
    let b = Broadcast::many(&names, &leads)?;
    let data: Vec<_> = inputs.iter().map(|x| x.data()).collect();
    let widths: Vec<usize> = parts.iter().map(|p| p.1).collect();
    let lead = b.shape.clone();
    let n = b.len();
    let (b, data) = (&b, &data);
    // each field's place in a row; a field given once is written once per buffer
    let mut at = 0;
    let places: Vec<(usize, usize, usize)> = widths
        .iter()
        .enumerate()
        .map(|(f, w)| {
            at += w;
            (f, at - w, *w)
        })
        .collect();
    let (shared, varying): (Vec<_>, Vec<_>) =
        places.iter().partition(|(f, _, _)| inputs[*f].len() == 1);
    let (shared, varying) = (&shared, &varying);
    macro_rules! source {
        ($t:ty) => {
            (
                move |row: &mut [$t]| {
                    for &&(f, at, w) in shared {
                        for (r, v) in row[at..at + w].iter_mut().zip(&data[f][..w]) {
                            *r = *v as $t;
                        }
                    }
                },
                move |k: usize, row: &mut [$t]| {
                    for &&(f, at, w) in varying {
                        let j = b.idx(k, f) * w;
                        for (r, v) in row[at..at + w].iter_mut().zip(&data[f][j..j + w]) {
                            *r = *v as $t;
                        }
                    }
                },
            )
        };
    }
    match dtype {
        "float64" => {
            let (init, fill) = source!(f64);
            // one storage array, one state per row: read in place
            let direct = (data.len() == 1 && inputs[0].shape == lead).then(|| &*data[0]);
            let src = Rows {
                n,
                len,
                init: &init,
                fill: &fill,
                direct,
            };
            // the scalar function by default: from Python, packing states into lanes costs more
            // than the lanes save (docs/python.md measures both)
            let lanes = if lanes == 0 { 1 } else { lanes };
            let (flat, shapes) = dispatch!(f64, f64, function, &src, py, lanes);
            split_rows(flat, &lead, &shapes, |v, tail| {
                array(py, v, &lead, tail).map(|a| a.into_any())
            })
        }
        "float32" => {
            let (init, fill) = source!(f32);
            let src = Rows {
                n,
                len,
                init: &init,
                fill: &fill,
                direct: None,
            };
            let lanes = if lanes == 0 { 1 } else { lanes };
            let (flat, shapes) = dispatch!(f32, f32, function, &src, py, lanes);
            split_rows(flat, &lead, &shapes, |v, tail| {
                array_f32(py, v, &lead, tail).map(|a| a.into_any())
            })
        }
        other => Err(PyValueError::new_err(format!(
            "dtype: {other:?} is neither float64 nor float32"
        ))),
    }
}

/// Splits rows of concatenated outputs into one array per output.
fn split_rows<'py, T: Copy>(
    flat: Vec<T>,
    lead: &[usize],
    shapes: &[Vec<usize>],
    make: impl Fn(Vec<T>, &[usize]) -> PyResult<Bound<'py, PyAny>>,
) -> PyResult<Vec<Bound<'py, PyAny>>> {
    let widths: Vec<usize> = shapes.iter().map(|s| s.iter().product()).collect();
    let total: usize = widths.iter().sum();
    let n: usize = lead.iter().product();
    if shapes.len() == 1 {
        return Ok(vec![make(flat, &shapes[0])?]);
    }
    let mut outs = Vec::new();
    let mut start = 0;
    for (s, w) in shapes.iter().zip(&widths) {
        let mut v = Vec::with_capacity(n * w);
        for r in 0..n {
            v.extend_from_slice(&flat[r * total + start..r * total + start + w]);
        }
        outs.push(make(v, s)?);
        start += w;
    }
    Ok(outs)
}

/// Adds the generated functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(fields, m)?)?;
    m.add_function(wrap_pyfunction!(call, m)?)?;
    m.add("GENERATED_FUNCTIONS", FUNCTIONS.to_vec())?;
    Ok(())
}
