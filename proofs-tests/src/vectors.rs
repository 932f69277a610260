//! The reference vectors (`proofs-tests/vectors`, `docs/conformance.md`): loading them, and the
//! tolerance rule, exactly: `|got − expected| ≤ ulps · ulp(scale)` is decided over ℚ, with the
//! expected value's 34 digits taken as written.
//!
//! ```
//! use kirchhoff_proofs::vectors::{load, Precision};
//! let files = load().unwrap();
//! let so3 = files.iter().find(|f| f.group == "SO3" && f.family == "maps").unwrap();
//! let exp = &so3.quantities["exp"];
//! let zero = &exp.vectors[0];
//! assert_eq!(zero.inputs["u"], vec![0.0; 3]);
//! let identity = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
//! assert!(exp.check(zero, &identity, Precision::F64).pass);
//! ```

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The floating-point type an implementation computes in: the ulp of the rule and which vectors
/// apply (f32 skips inputs outside its normal range).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// 53-bit significand.
    F64,
    /// 24-bit significand.
    F32,
}

impl Precision {
    fn mantissa_bits(self) -> i64 {
        match self {
            Self::F64 => 52,
            Self::F32 => 23,
        }
    }
}

/// One file: a group (or tracker) and a family of quantities.
#[derive(Clone, Debug)]
pub struct File {
    /// Where it was read from.
    pub path: PathBuf,
    /// `"SO3"`, `"SE3Cotangent"`, …
    pub group: String,
    /// `"maps"`, `"operations"`, `"adjoints"`, `"jacobians"` or `"tracker"`.
    pub family: String,
    /// By name.
    pub quantities: BTreeMap<String, Quantity>,
}

/// A quantity's layout, tolerances and vectors.
#[derive(Clone, Debug)]
pub struct Quantity {
    /// The name (`"exp"`, `"wrench"`, …).
    pub name: String,
    /// The block of each output entry.
    pub block_of: Vec<usize>,
    /// Allowed error in f64 ulps of the block's scale.
    pub f64_ulps: f64,
    /// Allowed error in f32 ulps of the block's scale.
    pub f32_ulps: f64,
    /// The vectors.
    pub vectors: Vec<Vector>,
}

/// One input and its expected output.
#[derive(Clone, Debug)]
pub struct Vector {
    /// Why this input is here.
    pub why: String,
    /// The inputs by name, as the f64 numbers they are.
    pub inputs: BTreeMap<String, Vec<f64>>,
    /// The expected value, and any other correct one, exactly as decimals.
    pub expected: Vec<Vec<BigRational>>,
    /// Values also correct in f32 (`alternatives_f32`: a log on the other side of a half turn
    /// that f32 cannot tell apart).
    pub expected_f32: Vec<Vec<BigRational>>,
    /// The scale of each block in f64.
    pub scale: Vec<f64>,
    /// The scale of each block in f32 (larger only where a second-order effect of the inputs'
    /// rounding dominates).
    pub scale_f32: Vec<f64>,
}

/// What [`Quantity::check`] found.
#[derive(Clone, Copy, Debug)]
pub struct Outcome {
    /// The largest error, in ulps of its block's scale (against the nearest correct value).
    pub ulps: f64,
    /// Whether it is within the tolerance.
    pub pass: bool,
}

impl Vector {
    /// Whether the vector applies in this precision: in f32 every nonzero input must be a normal
    /// f32 number.
    pub fn applies(&self, p: Precision) -> bool {
        p == Precision::F64
            || self.inputs.values().flatten().all(|&x| {
                x == 0.0 || (x.abs() >= f32::MIN_POSITIVE as f64 && x.abs() <= f32::MAX as f64)
            })
    }
}

/// `2^⌊log₂ s⌋`, exactly.
fn power_of_two_below(s: f64) -> BigRational {
    let e = s.log2().floor() as i64;
    // guard the floating-point floor: 2^e ≤ s < 2^(e+1)
    let mut e = e;
    while pow2(e) > BigRational::from_float(s).unwrap() {
        e -= 1;
    }
    while pow2(e + 1) <= BigRational::from_float(s).unwrap() {
        e += 1;
    }
    pow2(e)
}

fn pow2(e: i64) -> BigRational {
    let two = BigRational::from_integer(BigInt::from(2));
    if e >= 0 {
        num_traits::pow(two, e as usize)
    } else {
        BigRational::one() / num_traits::pow(two, (-e) as usize)
    }
}

impl Quantity {
    /// The tolerance rule on one vector's output (`got` in the file's layout, as f64).
    ///
    /// # Panics
    ///
    /// When an expected value is not finite (the vector files hold finite values).
    pub fn check(&self, v: &Vector, got: &[f64], p: Precision) -> Outcome {
        let tol = match p {
            Precision::F64 => self.f64_ulps,
            Precision::F32 => self.f32_ulps,
        };
        if got.len() != self.block_of.len() || got.iter().any(|x| !x.is_finite()) {
            return Outcome {
                ulps: f64::INFINITY,
                pass: false,
            };
        }
        // a zero scale (an output that is exactly zero) asks for exactly zero
        let scale = match p {
            Precision::F64 => &v.scale,
            Precision::F32 => &v.scale_f32,
        };
        let ulp: Vec<Option<BigRational>> = scale
            .iter()
            .map(|&s| (s > 0.0).then(|| power_of_two_below(s) / pow2(p.mantissa_bits())))
            .collect();
        let extra: &[Vec<BigRational>] = match p {
            Precision::F64 => &[],
            Precision::F32 => &v.expected_f32,
        };
        let best = v
            .expected
            .iter()
            .chain(extra)
            .map(|e| {
                got.iter()
                    .zip(e)
                    .zip(&self.block_of)
                    .map(|((g, e), &b)| {
                        let d = (BigRational::from_float(*g).unwrap() - e).abs();
                        match &ulp[b] {
                            Some(u) => (d / u).to_f64().unwrap_or(f64::INFINITY),
                            None if d.is_zero() => 0.0,
                            None => f64::INFINITY,
                        }
                    })
                    .fold(0.0, f64::max)
            })
            .fold(f64::INFINITY, f64::min);
        Outcome {
            ulps: best,
            pass: best <= tol,
        }
    }
}

/// A decimal such as `-4.97e-301` as the rational it writes.
pub fn decimal(s: &str) -> Option<BigRational> {
    let (mant, exp) = match s.find(['e', 'E']) {
        Some(i) => (&s[..i], s[i + 1..].parse::<i64>().ok()?),
        None => (s, 0),
    };
    let neg = mant.starts_with('-');
    let mant = mant.trim_start_matches(['-', '+']);
    let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
    let digits: BigInt = format!("{int}{frac}").parse().ok()?;
    let e = exp - frac.len() as i64;
    let ten = BigRational::from_integer(BigInt::from(10));
    let scale = if e >= 0 {
        num_traits::pow(ten, e as usize)
    } else {
        BigRational::one() / num_traits::pow(ten, (-e) as usize)
    };
    let v = BigRational::from_integer(digits) * scale;
    Some(if neg { -v } else { v })
}

/// The environment variable naming another folder of vector files to check instead of the
/// repository's (the conformance scan, `proofs-tests/conformance/scan.py`, sets it).
pub const FOLDER_VARIABLE: &str = "KIRCHHOFF_VECTORS";

/// The environment variable naming a folder where each check also writes the values it was given
/// ([`Record`]), for the scan's report.
pub const RECORD_VARIABLE: &str = "KIRCHHOFF_VECTORS_RECORD";

/// The folder the vectors are in: `proofs-tests/vectors`, or [`FOLDER_VARIABLE`]'s folder.
pub fn folder() -> PathBuf {
    match std::env::var_os(FOLDER_VARIABLE) {
        Some(f) if !f.is_empty() => PathBuf::from(f),
        _ => Path::new(env!("CARGO_MANIFEST_DIR")).join("vectors"),
    }
}

/// Whether [`load`] reads the repository's own vectors (and so the counts a test may assert
/// about them hold).
pub fn is_the_repository_set() -> bool {
    folder() == Path::new(env!("CARGO_MANIFEST_DIR")).join("vectors")
}

/// The values one implementation gave, written as JSON lines to
/// `$KIRCHHOFF_VECTORS_RECORD/<implementation>.jsonl` when that variable is set (and nowhere
/// otherwise): `{"group", "quantity", "why", "got"}` per vector, `got` as the f64 numbers
/// (shortest round-trip form, `null` for a non-finite entry).
pub struct Record {
    out: Option<std::sync::Mutex<std::io::BufWriter<std::fs::File>>>,
}

impl Record {
    /// The record of `implementation` (`"crates-f64"`, …); inert without [`RECORD_VARIABLE`].
    ///
    /// # Panics
    ///
    /// When the variable is set and the file cannot be created.
    pub fn new(implementation: &str) -> Self {
        let out = std::env::var_os(RECORD_VARIABLE)
            .filter(|d| !d.is_empty())
            .map(|d| {
                let d = PathBuf::from(d);
                std::fs::create_dir_all(&d).expect("the record folder");
                let f = std::fs::File::create(d.join(format!("{implementation}.jsonl")))
                    .expect("the record file");
                std::sync::Mutex::new(std::io::BufWriter::new(f))
            });
        Self { out }
    }

    /// Writes one vector's values.
    ///
    /// # Panics
    ///
    /// When the file cannot be written.
    pub fn write(&self, group: &str, quantity: &str, why: &str, got: &[f64]) {
        use std::io::Write;
        if let Some(out) = &self.out {
            let line = serde_json::json!({
                "group": group, "quantity": quantity, "why": why, "got": got,
            });
            let mut out = out.lock().expect("the record");
            writeln!(out, "{line}").expect("the record is written");
        }
    }
}

impl Drop for Record {
    fn drop(&mut self) {
        use std::io::Write;
        if let Some(out) = &self.out
            && let Ok(mut out) = out.lock()
        {
            let _ = out.flush();
        }
    }
}

/// Every file, sorted by path.
///
/// # Errors
///
/// A message naming the file that cannot be read or parsed.
pub fn load() -> Result<Vec<File>, String> {
    let mut paths = Vec::new();
    for dir in std::fs::read_dir(folder()).map_err(|e| e.to_string())? {
        let dir = dir.map_err(|e| e.to_string())?.path();
        if dir.is_dir() {
            for f in std::fs::read_dir(&dir).map_err(|e| e.to_string())? {
                let f = f.map_err(|e| e.to_string())?.path();
                if f.extension().is_some_and(|e| e == "json") {
                    paths.push(f);
                }
            }
        }
    }
    paths.sort();
    paths.iter().map(|p| read(p)).collect()
}

fn read(path: &Path) -> Result<File, String> {
    let err = |m: &str| format!("{}: {m}", path.display());
    let text = std::fs::read_to_string(path).map_err(|e| err(&e.to_string()))?;
    let v: Value = serde_json::from_str(&text).map_err(|e| err(&e.to_string()))?;
    if v["schema"] != "kirchhoff-vectors/1" {
        return Err(err("not a kirchhoff-vectors/1 file"));
    }
    let s = |x: &Value| {
        x.as_str()
            .map(str::to_string)
            .ok_or_else(|| err("a string"))
    };
    let nums = |x: &Value| -> Result<Vec<f64>, String> {
        x.as_array()
            .ok_or_else(|| err("a list"))?
            .iter()
            .map(|n| n.as_f64().ok_or_else(|| err("a number")))
            .collect()
    };
    let decs = |x: &Value| -> Result<Vec<BigRational>, String> {
        x.as_array()
            .ok_or_else(|| err("a list"))?
            .iter()
            .map(|n| n.as_str().and_then(decimal).ok_or_else(|| err("a decimal")))
            .collect()
    };
    let mut quantities = BTreeMap::new();
    for (name, q) in v["quantities"]
        .as_object()
        .ok_or_else(|| err("quantities"))?
    {
        let inputs: Vec<String> = q["inputs"]
            .as_object()
            .ok_or_else(|| err("inputs"))?
            .keys()
            .cloned()
            .collect();
        let mut vectors = Vec::new();
        for vec in q["vectors"].as_array().ok_or_else(|| err("vectors"))? {
            let mut expected = vec![decs(&vec["expected"])?];
            if let Some(alts) = vec["alternatives"].as_array() {
                for a in alts {
                    expected.push(decs(a)?);
                }
            }
            let mut expected_f32 = Vec::new();
            if let Some(alts) = vec["alternatives_f32"].as_array() {
                for a in alts {
                    expected_f32.push(decs(a)?);
                }
            }
            vectors.push(Vector {
                why: s(&vec["why"])?,
                expected_f32,
                inputs: inputs
                    .iter()
                    .map(|k| Ok((k.clone(), nums(&vec[k])?)))
                    .collect::<Result<_, String>>()?,
                expected,
                scale: nums(&vec["scale"])?,
                scale_f32: nums(&vec["scale_f32"])?,
            });
        }
        let block_of = nums(&q["block_of"])?.iter().map(|&b| b as usize).collect();
        let t = &q["tolerance"];
        quantities.insert(
            name.clone(),
            Quantity {
                name: name.clone(),
                block_of,
                f64_ulps: t["f64_ulps"].as_f64().ok_or_else(|| err("f64_ulps"))?,
                f32_ulps: t["f32_ulps"].as_f64().ok_or_else(|| err("f32_ulps"))?,
                vectors,
            },
        );
    }
    Ok(File {
        path: path.to_path_buf(),
        group: s(&v["group"])?,
        family: s(&v["family"])?,
        quantities,
    })
}

/// A tracker vector's values as the library's types (f64; `cast` gives f32): the state, the
/// desired sample and the tracker, its inertia inverted and its gains checked in f64.
pub mod tracker {
    use super::Vector;
    use kirchhoff_dynamics::controller::{SE2Tracker, SE3Tracker, SO3Tracker, Tracker};
    use kirchhoff_dynamics::gains::{SE2Gains, SE3Gains, SO3Gains};
    use kirchhoff_dynamics::inertia::Inertia;
    use kirchhoff_dynamics::tracking_error::Desired;
    use kirchhoff_lie::nalgebra::{
        Matrix2, Matrix3, Quaternion, SMatrix, SVector, Vector2, Vector3,
    };
    use kirchhoff_lie::{Cotangent, LieGroup, Momentum, Real, SE2, SE3, SO2, SO3};

    /// An SO(3) element from `[x, y, z, w]`.
    ///
    /// # Panics
    ///
    /// When the entries are not a rotation (a malformed vector).
    pub fn so3<S: Real>(x: &[S]) -> SO3<S> {
        SO3::from_quaternion(&Quaternion::new(x[3], x[0], x[1], x[2])).expect("a quaternion")
    }

    /// An SE(3) element from `[qx, qy, qz, qw, x, y, z]`.
    pub fn se3<S: Real>(x: &[S]) -> SE3<S> {
        SE3::new(so3(&x[..4]), Vector3::new(x[4], x[5], x[6]))
    }

    /// An SO(2) element from `[re, im]`.
    ///
    /// # Panics
    ///
    /// When the entries are not a unit complex number (a malformed vector).
    pub fn so2<S: Real>(x: &[S]) -> SO2<S> {
        SO2::from_complex(x[0], x[1]).expect("a unit complex number")
    }

    /// An SE(2) element from `[re, im, x, y]`.
    pub fn se2<S: Real>(x: &[S]) -> SE2<S> {
        SE2::new(so2(&x[..2]), Vector2::new(x[2], x[3]))
    }

    fn sample<G: LieGroup<N, Scalar = f64>, const N: usize>(
        v: &Vector,
        element: fn(&[f64]) -> G,
    ) -> (Cotangent<G, N>, Desired<G, N>) {
        let m = |k: &str| Momentum(SVector::<f64, N>::from_column_slice(&v.inputs[k]));
        (
            Cotangent::new(element(&v.inputs["x"]), m("p")),
            Desired {
                q: element(&v.inputs["x_d"]),
                p: m("p_d"),
                w: m("w_d"),
            },
        )
    }

    fn inertia<const N: usize>(v: &Vector) -> Inertia<f64, N> {
        Inertia::new(SMatrix::<f64, N, N>::from_row_slice(&v.inputs["inertia"]))
            .expect("an inertia")
    }

    fn m3(v: &Vector, k: &str) -> Matrix3<f64> {
        Matrix3::from_row_slice(&v.inputs[k])
    }

    /// The SE(3) tracker's vector (`K^R_p` is given by its diagonal).
    ///
    /// # Panics
    ///
    /// When a field of the vector is missing or invalid (a malformed vector).
    pub fn se3_case(
        v: &Vector,
    ) -> (
        Cotangent<SE3<f64>, 6>,
        Desired<SE3<f64>, 6>,
        SE3Tracker<f64>,
    ) {
        let (x, d) = sample(v, se3::<f64>);
        let k = Matrix3::from_diagonal(&Vector3::from_column_slice(&v.inputs["k_rp"]));
        let gains = SE3Gains::new(k, m3(v, "k_rd"), m3(v, "k_xp"), m3(v, "k_xd")).expect("gains");
        (x, d, Tracker::new(inertia(v), gains))
    }

    /// The SO(3) tracker's vector.
    ///
    /// # Panics
    ///
    /// When a field of the vector is missing or invalid (a malformed vector).
    pub fn so3_case(
        v: &Vector,
    ) -> (
        Cotangent<SO3<f64>, 3>,
        Desired<SO3<f64>, 3>,
        SO3Tracker<f64>,
    ) {
        let (x, d) = sample(v, so3::<f64>);
        let gains = SO3Gains::new(m3(v, "k_rp"), m3(v, "k_rd")).expect("gains");
        (x, d, Tracker::new(inertia(v), gains))
    }

    /// The SE(2) tracker's vector.
    ///
    /// # Panics
    ///
    /// When a field of the vector is missing or invalid (a malformed vector).
    pub fn se2_case(
        v: &Vector,
    ) -> (
        Cotangent<SE2<f64>, 3>,
        Desired<SE2<f64>, 3>,
        SE2Tracker<f64>,
    ) {
        let (x, d) = sample(v, se2::<f64>);
        let m2 = |k: &str| Matrix2::from_row_slice(&v.inputs[k]);
        let gains = SE2Gains::new(
            v.inputs["k_rp"][0],
            v.inputs["k_rd"][0],
            m2("k_xp"),
            m2("k_xd"),
        )
        .expect("gains");
        (x, d, Tracker::new(inertia(v), gains))
    }
}
