//! The generated Rust functions against the reference vectors of the SE(3) and SE(2) trackers
//! (`proofs-tests/vectors/tracker`, `docs/conformance.md`), in f64 and f32: `control_law` and
//! `planar_law` against the wrench, `lyapunov` against `L_E`, `closed_loop` against the closed
//! loop's vector field. The C functions are checked against the same vectors in `c_backend`.

use super::common::Args;
use kirchhoff_codegen::StoreArguments;
use kirchhoff_generated::{f32 as g32, f64 as g64};
use kirchhoff_generated_functions::{lyapunov_args, tracking_args};
use kirchhoff_proofs::vectors::{
    File, Precision, Record, Vector, is_the_repository_set, load, tracker,
};

/// The tracker files of SE(3) and SE(2).
pub fn tracker_files() -> (File, File) {
    let files = load().expect("the vectors load");
    let find = |g: &str| {
        files
            .iter()
            .find(|f| f.family == "tracker" && f.group == g)
            .cloned()
            .expect("a tracker file")
    };
    (find("SE3"), find("SE2"))
}

/// The generated functions' argument entries of an SE(3) vector: `(TrackingArgs, LyapunovArgs)`.
pub fn se3_storage(v: &Vector) -> (Vec<f64>, Vec<f64>) {
    let (x, d, t) = tracker::se3_case(v);
    let a = tracking_args(&x, &d, &t);
    (
        Args::of(&a).0.to_vec(),
        lyapunov_args(&a).storage().to_vec(),
    )
}

/// The planar law's argument entries of an SE(2) vector.
pub fn se2_storage(v: &Vector) -> Vec<f64> {
    use kirchhoff_generated_functions::planar::PlanarArgs;
    let (x, d, t) = tracker::se2_case(v);
    PlanarArgs {
        x,
        q_d: d.q,
        p_d: d.p,
        w_d: d.w,
        i_inv: *t.inertia.inverse(),
        k_rp: t.gains.k_rp,
        k_rd: t.gains.k_rd,
        k_xp: t.gains.k_xp,
        k_xd: t.gains.k_xd,
    }
    .storage()
    .to_vec()
}

/// Checks `got` for each applicable vector of a quantity of `file` and writes what it gave to
/// `record`; the failures as text.
pub fn check(
    file: &File,
    quantity: &str,
    p: Precision,
    got: impl Fn(&Vector) -> Vec<f64>,
    failures: &mut Vec<String>,
    record: &Record,
) -> usize {
    let q = &file.quantities[quantity];
    let mut n = 0;
    for v in q.vectors.iter().filter(|v| v.applies(p)) {
        let got = got(v);
        record.write(&file.group, quantity, &v.why, &got);
        let o = q.check(v, &got, p);
        n += 1;
        if !o.pass {
            failures.push(format!(
                "{} [{}]: {:.1} ulps ({p:?})",
                q.name, v.why, o.ulps
            ));
        }
    }
    n
}

fn f32s(s: &[f64]) -> Vec<f32> {
    s.iter().map(|&x| x as f32).collect()
}

/// A generated function's value at a vector, as f64.
type Value<'a> = Box<dyn Fn(&Vector) -> Vec<f64> + 'a>;

#[test]
fn generated_functions_pass_the_tracker_vectors() {
    let (se3, se2) = tracker_files();
    let mut failures = Vec::new();
    let mut n = 0;
    let w = |a: &[f32]| a.iter().map(|&x| x as f64).collect::<Vec<f64>>();
    let tracking64 =
        |v: &Vector| g64::TrackingArgs::from_storage(&se3_storage(v).0.try_into().unwrap());
    let tracking32 =
        |v: &Vector| g32::TrackingArgs::from_storage(&f32s(&se3_storage(v).0).try_into().unwrap());
    let functions: [(&File, &str, Precision, Value); 8] = [
        (
            &se3,
            "wrench",
            Precision::F64,
            Box::new(|v| g64::control_law(&tracking64(v)).to_vec()),
        ),
        (
            &se3,
            "lyapunov",
            Precision::F64,
            Box::new(|v| {
                vec![g64::lyapunov(&g64::LyapunovArgs::from_storage(
                    &se3_storage(v).1.try_into().unwrap(),
                ))]
            }),
        ),
        (
            &se3,
            "closed_loop",
            Precision::F64,
            Box::new(|v| g64::closed_loop(&tracking64(v)).to_vec()),
        ),
        (
            &se2,
            "wrench",
            Precision::F64,
            Box::new(|v| {
                g64::planar_law(&g64::PlanarArgs::from_storage(
                    &se2_storage(v).try_into().unwrap(),
                ))
                .to_vec()
            }),
        ),
        (
            &se3,
            "wrench",
            Precision::F32,
            Box::new(|v| w(&g32::control_law(&tracking32(v)))),
        ),
        (
            &se3,
            "lyapunov",
            Precision::F32,
            Box::new(|v| {
                vec![g32::lyapunov(&g32::LyapunovArgs::from_storage(
                    &f32s(&se3_storage(v).1).try_into().unwrap(),
                )) as f64]
            }),
        ),
        (
            &se3,
            "closed_loop",
            Precision::F32,
            Box::new(|v| w(&g32::closed_loop(&tracking32(v)))),
        ),
        (
            &se2,
            "wrench",
            Precision::F32,
            Box::new(|v| {
                w(&g32::planar_law(&g32::PlanarArgs::from_storage(
                    &f32s(&se2_storage(v)).try_into().unwrap(),
                )))
            }),
        ),
    ];
    let records = [
        Record::new("generated-rust-f64"),
        Record::new("generated-rust-f32"),
    ];
    for (file, quantity, p, value) in &functions {
        let record = &records[usize::from(*p == Precision::F32)];
        n += check(file, quantity, *p, value, &mut failures, record);
    }
    println!("{n} tracker vectors checked against the generated Rust functions");
    assert!(n >= 80 || !is_the_repository_set(), "only {n} vectors");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
