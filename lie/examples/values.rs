//! The groups' values as JSON, for checking another implementation against this crate: reads a
//! list of `{"group", "u", "v"}` from stdin and prints, for each, what `kirchhoff-lie` computes
//! of `X = exp(u)` and `Y = exp(v)` (elements as the Python package's `as_array` lays them out,
//! matrices row-major), with round-trip floats. The Python package's tests compare with it bit
//! for bit (`python/tests/test_groups.py`).
//!
//! `echo '[{"group": "SO3", "u": [0.1, 0.2, 0.3], "v": [0, 0, 1]}]' | cargo run -p kirchhoff-lie --example values`

use kirchhoff_lie::nalgebra::{SMatrix, SVector};
use kirchhoff_lie::{LieJacobians, SE2, SE3, SO2, SO3, Twist};
use serde_json::{Value, json};
use std::io::Read;

fn rows<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> Vec<f64> {
    (0..R)
        .flat_map(|i| (0..C).map(move |j| m[(i, j)]))
        .collect()
}

fn values<G: LieJacobians<N, Scalar = f64>, const N: usize>(
    u: &[f64],
    v: &[f64],
    params: impl Fn(&G) -> Vec<f64>,
) -> Value {
    let (u, v) = (
        Twist(SVector::<f64, N>::from_column_slice(u)),
        Twist(SVector::<f64, N>::from_column_slice(v)),
    );
    let (x, y) = (G::exp(&u), G::exp(&v));
    json!({
        "exp": params(&x),
        "log": x.log().0.as_slice(),
        "compose": params(&x.compose(&y)),
        "inverse": params(&x.inverse()),
        "adjoint": rows(&x.adjoint_matrix()),
        "adjoint_apply": x.adjoint(&v).0.as_slice(),
        "ad": rows(&G::ad_matrix(&u)),
        "bracket": G::bracket(&u, &v).0.as_slice(),
        "left_jacobian": rows(&G::left_jacobian(&u)),
        "right_jacobian": rows(&G::right_jacobian(&u)),
        "left_jacobian_inverse": rows(&G::left_jacobian_inverse(&u)),
        "right_jacobian_inverse": rows(&G::right_jacobian_inverse(&u)),
    })
}

fn main() {
    let mut text = String::new();
    std::io::stdin().read_to_string(&mut text).expect("stdin");
    let requests: Vec<Value> = serde_json::from_str(&text).expect("a JSON list");
    let out: Vec<Value> = requests
        .iter()
        .map(|r| {
            let f = |k: &str| -> Vec<f64> {
                r[k].as_array()
                    .expect("numbers")
                    .iter()
                    .map(|x| x.as_f64().expect("a number"))
                    .collect()
            };
            let (u, v) = (f("u"), f("v"));
            match r["group"].as_str().expect("a group") {
                "SO2" => values::<SO2<f64>, 1>(&u, &v, |g| vec![g.re(), g.im()]),
                "SE2" => values::<SE2<f64>, 3>(&u, &v, |g| {
                    vec![
                        g.rotation.re(),
                        g.rotation.im(),
                        g.translation[0],
                        g.translation[1],
                    ]
                }),
                "SO3" => values::<SO3<f64>, 3>(&u, &v, |g| rows(g.matrix())),
                "SE3" => values::<SE3<f64>, 6>(&u, &v, |g| {
                    let mut p = rows(g.rotation.matrix());
                    p.extend(g.translation.iter());
                    p
                }),
                other => panic!("unknown group {other}"),
            }
        })
        .collect();
    println!("{}", serde_json::to_string(&out).expect("JSON"));
}
