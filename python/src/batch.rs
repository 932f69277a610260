//! Batches of values over leading axes: reading numpy arrays, broadcasting one batch against
//! another, running an element-wise map in Rust (the GIL released, on every core for large
//! batches), and the `ValueError`s that name the argument, the index and the rule.

use numpy::{
    AllowTypeChange, PyArray, PyArrayDyn, PyArrayLikeDyn, PyArrayMethods, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyMemoryError, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// Below this many elements a map runs on the calling thread, with the GIL held (releasing it
/// and waking the pool cost more than the work).
pub const SERIAL_BELOW: usize = 2048;
/// Elements per task on the pool.
const CHUNK: usize = 1024;
/// From this many elements a map runs on a worker thread while the calling thread checks for
/// signals (Ctrl-C), in blocks of [`BLOCK`] elements.
pub const INTERRUPTIBLE_FROM: usize = 1 << 16;
/// Elements per block between two looks at the stop flag (a few milliseconds of work).
pub const BLOCK: usize = 1 << 16;

/// The product of a shape's axes, or a `MemoryError` when it overflows (numpy's own answer to
/// an array too large to allocate).
pub fn count(shape: &[usize], per_element: usize) -> PyResult<usize> {
    shape
        .iter()
        .try_fold(per_element, |acc, &d| acc.checked_mul(d))
        .ok_or_else(|| {
            PyMemoryError::new_err(format!(
                "a batch of shape {shape:?} (with {per_element} entries each) has more entries \
                 than this machine can address"
            ))
        })
}

/// A shape argument as numpy takes one: `None` (one element), an integer `n` (`(n,)`) or a
/// sequence of non-negative integers.
///
/// # Errors
///
/// `TypeError` for anything else, `ValueError` for a negative axis.
pub fn shape_arg(name: &str, shape: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<usize>> {
    let Some(s) = shape.filter(|s| !s.is_none()) else {
        return Ok(Vec::new());
    };
    let axes: Vec<i64> = if let Ok(n) = s.extract::<i64>() {
        vec![n]
    } else {
        s.extract().map_err(|_| {
            PyTypeError::new_err(format!(
                "{name}: expected an integer or a sequence of integers, got {}",
                s.repr().map_or_else(|_| "?".into(), |r| r.to_string())
            ))
        })?
    };
    axes.iter()
        .map(|&n| {
            usize::try_from(n).map_err(|_| {
                PyValueError::new_err(format!("{name}: negative dimensions are not allowed ({n})"))
            })
        })
        .collect()
}

/// A vector of `n` copies of `value`, or a `MemoryError` when it cannot be allocated (where
/// `vec!` would abort the interpreter).
pub fn filled<T: Clone>(n: usize, value: T) -> PyResult<Vec<T>> {
    let mut v = reserved(n)?;
    v.resize(n, value);
    Ok(v)
}

/// An empty vector with room for `n` items, or a `MemoryError`: when the allocator refuses,
/// and before asking it, when the request exceeds the machine's memory and swap. The
/// allocator (mimalloc) reserves address space without committing it, so a request of
/// terabytes would succeed and the process be killed when its pages are touched; numpy,
/// through the system's allocator, raises `MemoryError` for it.
pub fn reserved<T>(n: usize) -> PyResult<Vec<T>> {
    let bytes = n as f64 * std::mem::size_of::<T>() as f64;
    let refuse = || {
        PyMemoryError::new_err(format!(
            "cannot allocate {n} items of {} bytes ({bytes:.3e} bytes)",
            std::mem::size_of::<T>()
        ))
    };
    if machine_memory().is_some_and(|m| bytes > m) {
        return Err(refuse());
    }
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| refuse())?;
    Ok(v)
}

/// The machine's memory and swap in bytes (Linux `/proc/meminfo`), read once; `None` where
/// the system does not say.
fn machine_memory() -> Option<f64> {
    static MEMORY: std::sync::OnceLock<Option<f64>> = std::sync::OnceLock::new();
    *MEMORY.get_or_init(|| {
        let info = std::fs::read_to_string("/proc/meminfo").ok()?;
        let kib = |key: &str| -> Option<f64> {
            info.lines()
                .find(|l| l.starts_with(key))?
                .split_whitespace()
                .nth(1)?
                .parse()
                .ok()
        };
        Some((kib("MemTotal:")? + kib("SwapTotal:").unwrap_or(0.0)) * 1024.0)
    })
}

/// Runs `work` on a worker thread while this one (without the GIL) wakes every 20 ms to check
/// for signals: a Ctrl-C sets the stop flag `work` watches, waits for it to return, and raises
/// `KeyboardInterrupt`. A panic in `work` is a `RuntimeError`, never pyo3's `PanicException`.
///
/// # Errors
///
/// `KeyboardInterrupt` (or what a signal handler raised), or `RuntimeError` for a panic.
pub fn interruptible<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&AtomicBool) -> T + Send,
) -> PyResult<T> {
    let stop = AtomicBool::new(false);
    let caller = std::thread::current();
    std::thread::scope(|s| {
        let worker = s.spawn(|| {
            let r = work(&stop);
            caller.unpark();
            r
        });
        loop {
            py.detach(|| std::thread::park_timeout(std::time::Duration::from_millis(20)));
            if worker.is_finished() {
                return worker.join().map_err(|p| panicked(&*p));
            }
            if let Err(e) = py.check_signals() {
                stop.store(true, Ordering::Relaxed);
                let _ = py.detach(|| worker.join());
                return Err(e);
            }
        }
    })
}

/// The `RuntimeError` for a panic caught at the boundary.
pub fn panicked(payload: &(dyn std::any::Any + Send)) -> PyErr {
    let what = payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "no message".into());
    PyRuntimeError::new_err(format!(
        "internal error in kirchhoff (a Rust panic: {what}); please report it"
    ))
}

/// `arg[i, j]`: an element's index in a batch of the given leading shape.
pub fn index_name(arg: &str, shape: &[usize], flat: usize) -> String {
    if shape.is_empty() {
        return arg.to_string();
    }
    let mut idx = vec![0; shape.len()];
    let mut k = flat;
    for (d, n) in shape.iter().enumerate().rev() {
        idx[d] = k % n.max(&1);
        k /= n.max(&1);
    }
    let parts: Vec<String> = idx.iter().map(|i| i.to_string()).collect();
    format!("{arg}[{}]", parts.join(", "))
}

/// A `ValueError` about element `flat` of argument `arg`.
pub fn bad(arg: &str, shape: &[usize], flat: usize, rule: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("{}: {rule}", index_name(arg, shape, flat)))
}

/// An array argument read as f64, C-ordered, with its leading shape (everything before the
/// trailing `tail` axes).
pub struct Input<'py> {
    array: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    /// The leading shape.
    pub shape: Vec<usize>,
    name: &'static str,
    len: usize,
}

impl<'py> Input<'py> {
    /// Reads `x` (any array-like) whose last axes must be `tail`.
    pub fn read(name: &'static str, x: &Bound<'py, PyAny>, tail: &[usize]) -> PyResult<Self> {
        let type_error = || {
            PyTypeError::new_err(format!(
                "{name}: expected an array of numbers, got {}",
                x.get_type()
                    .name()
                    .map_or_else(|_| "?".into(), |n| n.to_string())
            ))
        };
        // numpy would drop an imaginary part with only a warning (an f64 array, the common
        // case, is told apart first without asking numpy: the call overhead of one element)
        let np = x.py().import("numpy")?;
        let kind: String = if x.cast::<numpy::PyArrayDyn<f64>>().is_ok() {
            "f".into()
        } else if let Ok(a) = x.cast::<numpy::PyUntypedArray>() {
            a.dtype().getattr("kind")?.extract()?
        } else if x.is_instance_of::<pyo3::types::PyComplex>() {
            "c".into()
        } else if x.is_instance_of::<pyo3::types::PyList>()
            || x.is_instance_of::<pyo3::types::PyTuple>()
        {
            np.call_method1("asarray", (x,))
                .and_then(|a| a.getattr("dtype")?.getattr("kind")?.extract())
                .unwrap_or_default()
        } else {
            String::new()
        };
        if kind == "c" {
            return Err(PyTypeError::new_err(format!(
                "{name}: complex numbers are not accepted (numpy would drop the imaginary part); \
                 pass the real part (x.real) if that is what you mean"
            )));
        }
        let mut array: PyArrayLikeDyn<'py, f64, AllowTypeChange> =
            x.extract().map_err(|_| type_error())?;
        // a strided view is copied once by numpy (ndarray's iterator over dynamic dimensions
        // costs far more per entry)
        if !array.is_c_contiguous() {
            let copy = np.call_method1("ascontiguousarray", (x, "float64"))?;
            array = copy.extract().map_err(|_| type_error())?;
        }
        let dims = array.shape().to_vec();
        let ok = dims.len() >= tail.len() && dims[dims.len() - tail.len()..] == *tail;
        if !ok {
            return Err(PyValueError::new_err(format!(
                "{name}: expected shape (..., {}), got {:?}",
                tail.iter()
                    .map(|d| d.to_string())
                    .collect::<Vec<_>>()
                    .join(", "),
                dims
            )));
        }
        let shape = dims[..dims.len() - tail.len()].to_vec();
        let len = count(&shape, 1)?;
        Ok(Self {
            array,
            shape,
            name,
            len,
        })
    }

    /// The number of elements.
    pub fn len(&self) -> usize {
        self.len
    }

    /// The entries, C-ordered (borrowed when the array is contiguous, copied otherwise).
    pub fn data(&self) -> std::borrow::Cow<'_, [f64]> {
        match self.array.as_slice() {
            Ok(s) => std::borrow::Cow::Borrowed(s),
            Err(_) => std::borrow::Cow::Owned(self.array.as_array().iter().copied().collect()),
        }
    }

    /// Refuses a non-finite entry, naming the first element that has one.
    pub fn finite(&self, width: usize) -> PyResult<()> {
        let data = self.data();
        check_finite(self.name, &self.shape, &data, width, "is not finite")
    }
}

/// Whether every entry is finite: a branch-free OR over the exponent bits (all ones for an
/// infinity or a NaN), which vectorises, unlike a short-circuiting test per entry.
#[inline]
pub fn all_finite(data: &[f64]) -> bool {
    const EXP: u64 = 0x7ff0_0000_0000_0000;
    data.iter()
        .fold(0u64, |acc, v| acc | u64::from(v.to_bits() & EXP == EXP))
        == 0
}

/// Refuses the first element (of `width` entries) with a non-finite entry.
pub fn check_finite(
    name: &str,
    shape: &[usize],
    data: &[f64],
    width: usize,
    rule: &str,
) -> PyResult<()> {
    if all_finite(data) {
        return Ok(());
    }
    let width = width.max(1);
    let first = data.chunks(width).position(|c| !all_finite(c)).unwrap_or(0);
    Err(bad(name, shape, first, rule))
}

/// `out[k] = f(k)` for every `k < n`, on the pool for large `n`, with the GIL released
/// (interruptible by Ctrl-C from [`INTERRUPTIBLE_FROM`] elements).
///
/// # Errors
///
/// `MemoryError` when the output cannot be allocated, `KeyboardInterrupt` on Ctrl-C.
pub fn map<T: Send, F: Fn(usize) -> T + Sync + Send>(
    py: Python<'_>,
    n: usize,
    f: F,
) -> PyResult<Vec<T>> {
    let mut out = reserved(n)?;
    let serial = rayon::current_num_threads() == 1;
    let block = |out: &mut Vec<T>, r: std::ops::Range<usize>| {
        if serial {
            out.extend(r.map(&f));
        } else {
            out.par_extend(r.into_par_iter().with_min_len(CHUNK).map(&f));
        }
    };
    if n < SERIAL_BELOW {
        out.extend((0..n).map(&f));
    } else if n < INTERRUPTIBLE_FROM {
        py.detach(|| block(&mut out, 0..n));
    } else {
        interruptible(py, |stop| {
            for start in (0..n).step_by(BLOCK) {
                if stop.load(Ordering::Relaxed) {
                    return;
                }
                block(&mut out, start..(start + BLOCK).min(n));
            }
        })?;
    }
    Ok(out)
}

/// Fills `width` outputs per element, `f(k, out)` for every `k < n` (as [`map`]).
///
/// # Errors
///
/// `MemoryError` when the output cannot be allocated, `KeyboardInterrupt` on Ctrl-C.
pub fn fill<F: Fn(usize, &mut [f64]) + Sync + Send>(
    py: Python<'_>,
    n: usize,
    width: usize,
    f: F,
) -> PyResult<Vec<f64>> {
    let mut out = filled(count(&[n], width)?, 0.0)?;
    if width == 0 {
        return Ok(out);
    }
    let serial = rayon::current_num_threads() == 1;
    let block = |out: &mut [f64], first: usize| {
        if serial {
            out.chunks_mut(width)
                .enumerate()
                .for_each(|(k, o)| f(first + k, o));
        } else {
            out.par_chunks_mut(width)
                .with_min_len(CHUNK)
                .enumerate()
                .for_each(|(k, o)| f(first + k, o));
        }
    };
    if n < SERIAL_BELOW {
        out.chunks_mut(width).enumerate().for_each(|(k, o)| f(k, o));
    } else if n < INTERRUPTIBLE_FROM {
        py.detach(|| block(&mut out, 0));
    } else {
        interruptible(py, |stop| {
            for (b, part) in out.chunks_mut(BLOCK * width).enumerate() {
                if stop.load(Ordering::Relaxed) {
                    return;
                }
                block(part, b * BLOCK);
            }
        })?;
    }
    Ok(out)
}

/// An array of shape `lead + tail` over `data`, without a copy (and without a second array
/// object when the shape is one axis).
fn shaped<'py, T: numpy::Element>(
    py: Python<'py>,
    data: Vec<T>,
    lead: &[usize],
    tail: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    let shape: Vec<usize> = lead.iter().chain(tail).copied().collect();
    let flat = PyArray::from_vec(py, data);
    if shape.len() == 1 {
        return Ok(flat.to_dyn().clone());
    }
    flat.reshape(shape)
}

/// An f64 array of shape `lead + tail` over `data`, without a copy.
pub fn array<'py>(
    py: Python<'py>,
    data: Vec<f64>,
    lead: &[usize],
    tail: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    shaped(py, data, lead, tail)
}

/// An f32 array of shape `lead + tail`.
pub fn array_f32<'py>(
    py: Python<'py>,
    data: Vec<f32>,
    lead: &[usize],
    tail: &[usize],
) -> PyResult<Bound<'py, PyArrayDyn<f32>>> {
    shaped(py, data, lead, tail)
}

/// The broadcast of leading shapes (numpy's rules), and for each output element the flat
/// index of its operand in each batch.
#[derive(Clone, Debug)]
pub struct Broadcast {
    /// The output's leading shape.
    pub shape: Vec<usize>,
    /// Per operand, its strides in the output's index space (0 along a broadcast axis).
    strides: Vec<Vec<usize>>,
    /// Whether every operand has the output's shape.
    same: bool,
    /// Per operand: its index is the output's (`Some(true)`), always 0 (`Some(false)`), or
    /// computed from the strides (`None`).
    fast: Vec<Option<bool>>,
}

impl Broadcast {
    /// Broadcasts `a` against `b`; a `ValueError` names both when they do not broadcast.
    pub fn new(names: (&str, &str), a: &[usize], b: &[usize]) -> PyResult<Self> {
        Self::many(&[names.0, names.1], &[a, b])
    }

    /// Broadcasts several shapes.
    pub fn many(names: &[&str], shapes: &[&[usize]]) -> PyResult<Self> {
        let d = shapes.iter().map(|s| s.len()).max().unwrap_or(0);
        let pad = |s: &[usize]| -> Vec<usize> {
            std::iter::repeat_n(1, d - s.len())
                .chain(s.iter().copied())
                .collect()
        };
        let padded: Vec<Vec<usize>> = shapes.iter().map(|s| pad(s)).collect();
        let mut shape = vec![1; d];
        for (k, p) in padded.iter().enumerate() {
            for (o, &x) in shape.iter_mut().zip(p) {
                if *o == 1 {
                    *o = x;
                } else if x != 1 && x != *o {
                    let list: Vec<String> = names
                        .iter()
                        .zip(shapes)
                        .map(|(n, s)| format!("{n} (batch shape {s:?})"))
                        .collect();
                    return Err(PyValueError::new_err(format!(
                        "{} do not broadcast ({} is the first that does not)",
                        list.join(", "),
                        names[k]
                    )));
                }
            }
        }
        let strides = padded
            .iter()
            .map(|s| {
                let mut st = vec![0; d];
                let mut acc = 1;
                for k in (0..d).rev() {
                    st[k] = if s[k] == 1 { 0 } else { acc };
                    acc *= s[k];
                }
                st
            })
            .collect();
        let fast = padded
            .iter()
            .map(|p| {
                if *p == shape {
                    Some(true)
                } else if p.iter().all(|&d| d == 1) {
                    Some(false)
                } else {
                    None
                }
            })
            .collect();
        count(&shape, 1)?;
        Ok(Self {
            same: padded.iter().all(|p| *p == shape),
            strides,
            shape,
            fast,
        })
    }

    /// The number of output elements.
    pub fn len(&self) -> usize {
        self.shape.iter().product()
    }

    /// The flat index in operand `op` of output element `k`.
    #[inline]
    pub fn idx(&self, k: usize, op: usize) -> usize {
        if self.same {
            return k;
        }
        match self.fast[op] {
            Some(true) => return k,
            Some(false) => return 0,
            None => {}
        }
        let st = &self.strides[op];
        let (mut i, mut rest) = (0, k);
        for d in (0..self.shape.len()).rev() {
            let n = self.shape[d];
            i += (rest % n) * st[d];
            rest /= n;
        }
        i
    }

    /// The two operands' flat indices of output element `k`.
    #[inline]
    pub fn at(&self, k: usize) -> (usize, usize) {
        (self.idx(k, 0), self.idx(k, 1))
    }
}
