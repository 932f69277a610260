//! Prints, as JSON, the operations each benchmark function performs on the path ordinary inputs
//! take (no angle near a switch point), for `peers/compare.py`.
#[path = "../functions.rs"]
mod functions;

fn main() {
    let q = |v: [f64; 4]| {
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        v.map(|x| x / n)
    };
    let (a, b) = (q([0.1, 0.2, -0.3, 0.9]), q([-0.2, 0.5, 0.1, 0.8]));
    let inputs: [Vec<f64>; 3] = [
        [&a[..], &b[..], &[0.3]].concat(),
        [
            &a[..],
            &[
                0.5, -0.2, 0.1, 0.3, 0.2, -0.1, 0.01, 0.0, -0.02, 0.0, 0.01, 0.03, 0.4, -0.3, 0.2,
                0.1, 9.8, 0.2, 0.005,
            ],
        ]
        .concat(),
        [
            &a[..],
            &[1.0, 2.0, 0.5],
            &b[..],
            &[
                0.05, 0.0, 0.02, 0.3, -0.2, 0.1, 1.0, 0.5, 0.0, 3.0, 1.0, 8.0, 0.01, 420.0, 410.0,
                320.0, 240.0, 0.05, 0.01, 0.001, 0.001, -0.001,
            ],
        ]
        .concat(),
    ];
    let mut out = Vec::new();
    for (f, x) in functions::functions().into_iter().zip(inputs) {
        let t = f.trace().expect("the benchmark functions trace");
        out.push(format!("\"{}\": {}", f.name(), t.path_at(&x).ops.total()));
    }
    println!("{{{}}}", out.join(", "));
}
