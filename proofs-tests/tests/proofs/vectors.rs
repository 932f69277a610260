//! The reference vectors (`proofs-tests/vectors`, `docs/conformance.md`) against `kirchhoff-lie`
//! and `kirchhoff-dynamics` in f64 and f32, and against the generated Rust functions in f64:
//! every vector of every quantity the crates provide passes its tolerance; the quantities they
//! do not provide are listed, and the list is checked to be exactly those.

use kirchhoff_dynamics::controller::{SE2Tracker, SE3Tracker, SO3Tracker, Tracker};
use kirchhoff_dynamics::model::{LiePoisson, Plant};
use kirchhoff_dynamics::tracking_error::Desired;
use kirchhoff_lie::nalgebra::{Matrix3, SMatrix, SVector, Vector2, Vector3};
use kirchhoff_lie::{
    Cotangent, Dim, LieGroup, LieJacobians, Momentum, Real, SE2, SE3, SO2, SO3, TwiceDim, Twist,
};
use kirchhoff_proofs::vectors::{
    File, Precision, Record, Vector, is_the_repository_set, load, tracker,
};

/// A group as the files lay it out.
trait Layout<const N: usize>: LieGroup<N> {
    /// The element from the file's input layout.
    fn element(x: &[Self::Scalar]) -> Self;
    /// The element in the file's output layout.
    fn out(&self) -> Vec<f64>;
    /// `X · p`, where defined.
    fn act(&self, _p: &[Self::Scalar]) -> Option<Vec<f64>> {
        None
    }
    /// The element from its matrix (`log_from_matrix`), where the files have one.
    fn from_matrix(_m: &[Self::Scalar]) -> Option<Self> {
        None
    }
    /// The number of input numbers of an element.
    const ELEMENT_LEN: usize;
}

fn f<S: Real>(x: &[S]) -> Vec<f64> {
    x.iter().map(|v| v.to_f64()).collect()
}

fn rows<S: Real, const R: usize, const C: usize>(m: &SMatrix<S, R, C>) -> Vec<f64> {
    (0..R)
        .flat_map(|i| (0..C).map(move |j| m[(i, j)].to_f64()))
        .collect()
}

impl<S: Real> Layout<1> for SO2<S> {
    const ELEMENT_LEN: usize = 2;
    fn element(x: &[S]) -> Self {
        tracker::so2(x)
    }
    fn out(&self) -> Vec<f64> {
        vec![self.re().to_f64(), self.im().to_f64()]
    }
    fn act(&self, p: &[S]) -> Option<Vec<f64>> {
        Some(f(self.act(&Vector2::new(p[0], p[1])).as_slice()))
    }
}

impl<S: Real> Layout<3> for SE2<S> {
    const ELEMENT_LEN: usize = 4;
    fn element(x: &[S]) -> Self {
        tracker::se2(x)
    }
    fn out(&self) -> Vec<f64> {
        let mut v = self.rotation.out();
        v.extend(f(self.translation.as_slice()));
        v
    }
    fn act(&self, p: &[S]) -> Option<Vec<f64>> {
        Some(f(self.act(&Vector2::new(p[0], p[1])).as_slice()))
    }
}

impl<S: Real> Layout<3> for SO3<S> {
    const ELEMENT_LEN: usize = 4;
    fn element(x: &[S]) -> Self {
        tracker::so3(x)
    }
    fn out(&self) -> Vec<f64> {
        rows(self.matrix())
    }
    fn act(&self, p: &[S]) -> Option<Vec<f64>> {
        Some(f(self.act(&Vector3::new(p[0], p[1], p[2])).as_slice()))
    }
    fn from_matrix(m: &[S]) -> Option<Self> {
        Some(SO3::from_matrix(Matrix3::from_row_slice(&m[..9])).expect("a rotation matrix"))
    }
}

impl<S: Real> Layout<6> for SE3<S> {
    const ELEMENT_LEN: usize = 7;
    fn element(x: &[S]) -> Self {
        tracker::se3(x)
    }
    fn out(&self) -> Vec<f64> {
        let mut v = self.rotation.out();
        v.extend(f(self.translation.as_slice()));
        v
    }
    fn act(&self, p: &[S]) -> Option<Vec<f64>> {
        Some(f(self.act(&Vector3::new(p[0], p[1], p[2])).as_slice()))
    }
    fn from_matrix(m: &[S]) -> Option<Self> {
        Some(SE3::new(
            <SO3<S> as Layout<3>>::from_matrix(&m[..9])?,
            Vector3::new(m[9], m[10], m[11]),
        ))
    }
}

impl<G, const N: usize, const M: usize> Layout<M> for Cotangent<G, N>
where
    G: Layout<N> + LieJacobians<N>,
    G::Scalar: Real,
    Dim<N>: TwiceDim<M>,
{
    const ELEMENT_LEN: usize = G::ELEMENT_LEN + N;
    fn element(x: &[G::Scalar]) -> Self {
        let k = G::ELEMENT_LEN;
        Cotangent::new(
            G::element(&x[..k]),
            Momentum(SVector::from_column_slice(&x[k..])),
        )
    }
    fn out(&self) -> Vec<f64> {
        let mut v = self.q.out();
        v.extend(f(self.p.0.as_slice()));
        v
    }
}

fn input<S: Real>(v: &Vector, name: &str) -> Vec<S> {
    v.inputs[name].iter().map(|&x| S::from_f64(x)).collect()
}

fn twist<S: Real, const N: usize>(x: &[S]) -> Twist<S, N> {
    Twist(SVector::from_column_slice(x))
}

/// A group quantity, or `None` if the crate does not provide it.
fn group_value<G, const N: usize>(q: &str, v: &Vector) -> Option<Vec<f64>>
where
    G: Layout<N>,
    G::Scalar: Real,
{
    let el = |k: &str| G::element(&input::<G::Scalar>(v, k));
    let tw = |k: &str| twist::<G::Scalar, N>(&input(v, k));
    Some(match q {
        "exp" => G::exp(&tw("u")).out(),
        "log" => f(el("x").log().0.as_slice()),
        "log_from_matrix" => f(G::from_matrix(&input(v, "matrix"))?.log().0.as_slice()),
        "compose" => el("x").compose(&el("y")).out(),
        "inverse" => el("x").inverse().out(),
        "act" => el("x").act(&input(v, "point"))?,
        "adjoint" => rows(&el("x").adjoint_matrix()),
        "coadjoint" => rows(&el("x").coadjoint_matrix()),
        "ad" => rows(&G::ad_matrix(&tw("u"))),
        "coad" => rows(&G::coad_matrix(&tw("u"))),
        "bracket" => f(G::bracket(&tw("u"), &tw("v")).0.as_slice()),
        _ => return None,
    })
}

fn jacobian_value<G, const N: usize>(q: &str, v: &Vector) -> Option<Vec<f64>>
where
    G: Layout<N> + LieJacobians<N>,
    G::Scalar: Real,
{
    let u = || twist::<G::Scalar, N>(&input(v, "u"));
    Some(rows(&match q {
        "left_jacobian" => G::left_jacobian(&u()),
        "right_jacobian" => G::right_jacobian(&u()),
        "left_jacobian_inverse" => G::left_jacobian_inverse(&u()),
        "right_jacobian_inverse" => G::right_jacobian_inverse(&u()),
        _ => return group_value::<G, N>(q, v),
    }))
}

/// The outputs of one tracker vector: `(wrench, L_E, dissipation, closed loop)`.
fn tracker_values<G, K, const N: usize>(
    v: &Vector,
    tracker: Tracker<G, N, K>,
    rate: impl Fn(&G, &Twist<G::Scalar, N>) -> Vec<f64>,
) -> [Vec<f64>; 4]
where
    G: Layout<N>,
    G::Scalar: Real,
    K: kirchhoff_dynamics::controller::TrackingGains<G, N>,
{
    let s = |k: &str| input::<G::Scalar>(v, k);
    let x = Cotangent::new(
        G::element(&s("x")),
        Momentum(SVector::from_column_slice(&s("p"))),
    );
    let d = Desired {
        q: G::element(&s("x_d")),
        p: Momentum(SVector::from_column_slice(&s("p_d"))),
        w: Momentum(SVector::from_column_slice(&s("w_d"))),
    };
    let out = tracker.control(&x, &d);
    let plant = LiePoisson::<G, N>::new(tracker.inertia);
    let (u, pdot) = plant.rates(&x, &out.wrench);
    let mut field = rate(&x.q, &u);
    field.extend(f(pdot.0.as_slice()));
    [
        f(out.wrench.0.as_slice()),
        vec![tracker.lyapunov(&out.error).to_f64()],
        vec![tracker.dissipation(&out.error).to_f64()],
        field,
    ]
}

fn quantity_index(q: &str) -> Option<usize> {
    ["wrench", "lyapunov", "dissipation", "closed_loop"]
        .iter()
        .position(|n| *n == q)
}

/// The trackers in f64 (`cast` gives f32), as `kirchhoff_proofs::vectors::tracker` builds them.
fn se3_tracker(v: &Vector) -> SE3Tracker<f64> {
    tracker::se3_case(v).2
}

fn so3_tracker(v: &Vector) -> SO3Tracker<f64> {
    tracker::so3_case(v).2
}

fn se2_tracker(v: &Vector) -> SE2Tracker<f64> {
    tracker::se2_case(v).2
}

fn se3_rate<S: Real>(q: &SE3<S>, u: &Twist<S, 6>) -> Vec<f64> {
    let (w, vel) = u.split();
    let mut r = f(w.as_slice());
    r.extend(f(q.rotation.act(&vel).as_slice()));
    r
}

fn se2_rate<S: Real>(q: &SE2<S>, u: &Twist<S, 3>) -> Vec<f64> {
    let vel = q.rotation.act(&Vector2::new(u.0[1], u.0[2]));
    vec![u.0[0].to_f64(), vel[0].to_f64(), vel[1].to_f64()]
}

fn so3_rate<S: Real>(_: &SO3<S>, u: &Twist<S, 3>) -> Vec<f64> {
    f(u.0.as_slice())
}

/// Kirchhoff's value of a quantity of a file in a precision, or `None` if not provided.
fn value(file: &File, q: &str, v: &Vector, p: Precision) -> Option<Vec<f64>> {
    macro_rules! both {
        ($f:ident, $g:ident, $n:literal) => {
            match p {
                Precision::F64 => $f::<$g<f64>, $n>(q, v),
                Precision::F32 => $f::<$g<f32>, $n>(q, v),
            }
        };
        ($f:ident, cotangent $g:ident, $n:literal) => {
            match p {
                Precision::F64 => $f::<Cotangent<$g<f64>, { $n / 2 }>, $n>(q, v),
                Precision::F32 => $f::<Cotangent<$g<f32>, { $n / 2 }>, $n>(q, v),
            }
        };
    }
    if file.family == "tracker" {
        let i = quantity_index(q)?;
        return Some(match (file.group.as_str(), p) {
            ("SE3", Precision::F64) => tracker_values(v, se3_tracker(v), se3_rate)[i].clone(),
            ("SE3", Precision::F32) => {
                tracker_values(v, se3_tracker(v).cast::<f32>(), se3_rate)[i].clone()
            }
            ("SO3", Precision::F64) => tracker_values(v, so3_tracker(v), so3_rate)[i].clone(),
            ("SO3", Precision::F32) => {
                tracker_values(v, so3_tracker(v).cast::<f32>(), so3_rate)[i].clone()
            }
            ("SE2", Precision::F64) => tracker_values(v, se2_tracker(v), se2_rate)[i].clone(),
            ("SE2", Precision::F32) => {
                tracker_values(v, se2_tracker(v).cast::<f32>(), se2_rate)[i].clone()
            }
            _ => return None,
        });
    }
    match file.group.as_str() {
        "SO2" => both!(jacobian_value, SO2, 1),
        "SE2" => both!(jacobian_value, SE2, 3),
        "SO3" => both!(jacobian_value, SO3, 3),
        "SE3" => both!(jacobian_value, SE3, 6),
        "SO2Cotangent" => both!(jacobian_value, cotangent SO2, 2),
        "SE2Cotangent" => both!(jacobian_value, cotangent SE2, 6),
        "SO3Cotangent" => both!(jacobian_value, cotangent SO3, 6),
        "SE3Cotangent" => both!(jacobian_value, cotangent SE3, 12),
        _ => None,
    }
}

/// What `kirchhoff-lie` does not provide, as `(group, family)`: nothing.
const NOT_PROVIDED: &[(&str, &str)] = &[];

/// Checks every vector in a precision; returns `(vectors checked, failures as text)`.
fn run(p: Precision) -> (usize, Vec<String>) {
    let files = load().expect("the vectors load");
    if is_the_repository_set() {
        assert_eq!(files.len(), 35, "the vector files");
    }
    let record = Record::new(match p {
        Precision::F64 => "crates-f64",
        Precision::F32 => "crates-f32",
    });
    let mut checked = 0;
    let mut failures = Vec::new();
    let mut missing = Vec::new();
    for file in &files {
        for (name, q) in &file.quantities {
            let mut worst = 0.0f64;
            for v in q.vectors.iter().filter(|v| v.applies(p)) {
                let Some(got) = value(file, name, v, p) else {
                    missing.push((file.group.clone(), file.family.clone()));
                    break;
                };
                record.write(&file.group, name, &v.why, &got);
                let o = q.check(v, &got, p);
                worst = worst.max(o.ulps);
                checked += 1;
                if !o.pass {
                    failures.push(format!(
                        "{} {} {name} [{}]: {:.1} ulps > {} ({p:?})",
                        file.group,
                        file.family,
                        v.why,
                        o.ulps,
                        match p {
                            Precision::F64 => q.f64_ulps,
                            Precision::F32 => q.f32_ulps,
                        }
                    ));
                }
            }
            println!("{p:?} {} {name}: worst {worst:.2} ulps", file.group);
        }
    }
    missing.dedup();
    // (of the files there are: a scan has only some families)
    let expected: Vec<(String, String)> = NOT_PROVIDED
        .iter()
        .map(|(g, f)| (g.to_string(), f.to_string()))
        .filter(|(g, f)| files.iter().any(|x| &x.group == g && &x.family == f))
        .collect();
    assert_eq!(
        missing, expected,
        "the quantities Kirchhoff does not provide"
    );
    (checked, failures)
}

#[test]
fn reference_vectors_f64() {
    let (n, failures) = run(Precision::F64);
    println!("{n} vectors checked in f64");
    assert!(n > 2000 || !is_the_repository_set(), "only {n} vectors");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn reference_vectors_f32() {
    let (n, failures) = run(Precision::F32);
    println!("{n} vectors checked in f32");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
