//! The functions the generator emits, traced from the generic code of `kirchhoff-dynamics`.
//!
//! Each is the generic controller, Lyapunov function or closed-loop vector field run over
//! [`Expr`]; Jacobians come from generic code run over `Dual<Expr>` once per direction
//! (forward-mode differentiation traced symbolically; the primal parts hash-cons to the same
//! nodes, so nothing is computed twice). The rotation argument is perturbed on the right,
//! `R exp(δθ^×) ≈ R (I + δθ^×)`, so Jacobian columns are `(δθ, x, π, p)`.
//!
//! A function may be traced in two tested-equal forms: the control law's value is
//! [`Tracker::wrench_with_error`] with `Q_E` from the quaternion product (cheapest to evaluate),
//! its Jacobian comes from [`se3_body_frame_law`] (cheapest to differentiate), and since the law
//! is affine in `(x, π, p)` the value next to the Jacobian is recomposed from it.

use crate::emit::count;
use crate::expr::{Expr, Graph};
use kirchhoff_dynamics::controller::{SE3Tracker, Tracker};
use kirchhoff_dynamics::error::{Desired, se3};
use kirchhoff_dynamics::gains::SE3Gains;
use kirchhoff_dynamics::inertia::Inertia;
use kirchhoff_dynamics::model::LiePoisson;
use kirchhoff_dynamics::reference::se3_body_frame_law;
use kirchhoff_lie::nalgebra::{Matrix3, Matrix6, Quaternion, Vector3};
use kirchhoff_lie::{Dual, LieGroup, Momentum, SE3, SE3Cotangent, SO3, Scalar, skew};

/// The shape of an argument or output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// A scalar.
    Scalar,
    /// `[T; n]`.
    Vector(usize),
    /// `[[T; c]; r]` (row-major).
    Matrix(usize, usize),
}

impl Shape {
    /// Number of entries.
    pub fn len(self) -> usize {
        match self {
            Shape::Scalar => 1,
            Shape::Vector(n) => n,
            Shape::Matrix(r, c) => r * c,
        }
    }
    /// Whether the shape has no entries.
    pub fn is_empty(self) -> bool {
        self.len() == 0
    }
}

/// A function argument.
#[derive(Clone, Debug)]
pub struct Arg {
    /// Rust name.
    pub name: &'static str,
    /// Shape.
    pub shape: Shape,
    /// What it is.
    pub doc: &'static str,
}

/// A traced function: arguments (graph inputs in order), outputs, and the graph.
#[derive(Debug)]
pub struct Traced {
    /// Rust name.
    pub name: &'static str,
    /// Doc comment (what it computes, with the paper's equation labels).
    pub doc: String,
    /// Arguments; their entries are the graph's inputs, in order.
    pub args: Vec<Arg>,
    /// Outputs (returned as a tuple if more than one).
    pub outputs: Vec<(Shape, Vec<Expr>)>,
    /// The expression graph.
    pub graph: Graph,
}

const STATE: [(&str, Shape, &str); 4] = [
    (
        "q",
        Shape::Vector(4),
        "attitude `R` as a unit quaternion, order `x, y, z, w` (used as given, not renormalised: a norm of `1 + δ` moves `R` by `O(δ)`; `q` and `-q` give the same result)",
    ),
    ("x", Shape::Vector(3), "position `x` (inertial)"),
    ("pi", Shape::Vector(3), "angular momentum `π` (body)"),
    ("p", Shape::Vector(3), "linear momentum `p` (body)"),
];
const DESIRED: [(&str, Shape, &str); 4] = [
    (
        "q_d",
        Shape::Vector(4),
        "desired attitude `R_d`, unit quaternion `x, y, z, w` (as `q`)",
    ),
    ("x_d", Shape::Vector(3), "desired position `x_d`"),
    ("pi_d", Shape::Vector(3), "desired angular momentum `π_d`"),
    ("p_d", Shape::Vector(3), "desired linear momentum `p_d`"),
];
const FEED_FORWARD: [(&str, Shape, &str); 2] = [
    ("tau_d", Shape::Vector(3), "feed-forward torque `τ_d`"),
    ("f_d", Shape::Vector(3), "feed-forward force `f_d`"),
];
const INERTIA: (&str, Shape, &str) = (
    "i_inv",
    Shape::Matrix(6, 6),
    "inverse inertia `𝕀⁻¹` (6x6, rotation first; symmetric positive definite)",
);
const K_RP: (&str, Shape, &str) = (
    "k_rp",
    Shape::Vector(3),
    "diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks)",
);
const K_RD: (&str, Shape, &str) = (
    "k_rd",
    Shape::Matrix(3, 3),
    "`K^R_d` (symmetric positive definite)",
);
const K_XP: (&str, Shape, &str) = (
    "k_xp",
    Shape::Matrix(3, 3),
    "`K^x_p` (symmetric positive definite)",
);
const K_XD: (&str, Shape, &str) = (
    "k_xd",
    Shape::Matrix(3, 3),
    "`K^x_d` (symmetric positive definite)",
);

/// Argument values of the SE(3) functions, over any scalar.
#[derive(Clone, Copy)]
struct Values<S: Scalar> {
    x: SE3Cotangent<S>,
    /// `Q_E = Q Q_d⁻¹`, from the quaternion product (see [`se3::error_pose`]).
    q_e: SE3<S>,
    d: Desired<SE3<S>, 6>,
    tracker: SE3Tracker<S>,
}

fn inputs_of(args: &[(&'static str, Shape, &'static str)]) -> (Vec<Arg>, Vec<Vec<Expr>>) {
    let mut out = Vec::new();
    let mut vals = Vec::new();
    for (name, shape, doc) in args {
        out.push(Arg {
            name,
            shape: *shape,
            doc,
        });
        let v: Vec<Expr> = match shape {
            Shape::Scalar => vec![Graph::input(name.to_string())],
            Shape::Vector(n) => (0..*n)
                .map(|i| Graph::input(format!("{name}_{i}")))
                .collect(),
            Shape::Matrix(r, c) => (0..r * c)
                .map(|k| Graph::input(format!("{name}_{}_{}", k / c, k % c)))
                .collect(),
        };
        vals.push(v);
    }
    (out, vals)
}

fn quaternion<S: Scalar>(q: &[S]) -> Quaternion<S> {
    Quaternion::new(q[3], q[0], q[1], q[2])
}
fn v3<S: Scalar>(v: &[S]) -> Vector3<S> {
    Vector3::new(v[0], v[1], v[2])
}
fn m3<S: Scalar>(v: &[S]) -> Matrix3<S> {
    Matrix3::from_row_slice(v)
}
fn mom<S: Scalar>(a: &[S], b: &[S]) -> Momentum<S, 6> {
    Momentum::join(v3(a), v3(b))
}

/// Builds the typed values from the argument values, looked up by name (absent feed-forward and
/// gains are zero).
fn values<S: Scalar>(args: &[Arg], a: &[Vec<S>]) -> Values<S> {
    let get = |name: &str| {
        args.iter()
            .position(|x| x.name == name)
            .map(|i| a[i].as_slice())
    };
    let zeros = vec![S::zero(); 36];
    let arg = |name: &str| get(name).unwrap_or(&zeros);
    let rot = |q: &[S]| SO3::from_unit_quaternion_unchecked(&quaternion(q));
    let x = SE3Cotangent::new(
        SE3::new(rot(arg("q")), v3(arg("x"))),
        mom(arg("pi"), arg("p")),
    );
    let q_e = se3::error_pose(
        &quaternion(arg("q")),
        &v3(arg("x")),
        &quaternion(arg("q_d")),
        &v3(arg("x_d")),
    );
    let d = Desired {
        q: SE3::new(rot(arg("q_d")), v3(arg("x_d"))),
        p: mom(arg("pi_d"), arg("p_d")),
        w: mom(arg("tau_d"), arg("f_d")),
    };
    let inv = Matrix6::from_row_slice(arg("i_inv"));
    // the controller, the error and the Lyapunov function read only 𝕀⁻¹
    let inertia = Inertia::from_parts_unchecked(Matrix6::zeros(), inv);
    let gains = SE3Gains {
        k_rp: Matrix3::from_diagonal(&v3(arg("k_rp"))),
        k_rd: m3(&arg("k_rd")[..9]),
        k_xp: m3(&arg("k_xp")[..9]),
        k_xd: m3(&arg("k_xd")[..9]),
    };
    Values {
        x,
        q_e,
        d,
        tracker: Tracker { inertia, gains },
    }
}

/// Lifts the values to dual numbers with the state perturbed along coordinate `j` of
/// `(δθ, x, π, p)` (see [`seed`]); the error pose is recomposed from the perturbed state,
/// `Q_E = Q Q_d⁻¹`, so every path from `R` carries the perturbation.
fn perturbed(args: &[Arg], a: &[Vec<Expr>], j: usize) -> Values<Dual<Expr>> {
    let lifted: Vec<Vec<Dual<Expr>>> = a
        .iter()
        .map(|v| v.iter().map(|e| Dual::constant(*e)).collect())
        .collect();
    let mut v = values(args, &lifted);
    v.x = seed(&v.x, j);
    v.q_e = v.x.q.compose(&v.d.q.inverse());
    v
}

/// Seeds direction `j` of `(δθ, x, π, p)` in a state of dual numbers (rotation perturbed on the
/// right: `R (I + ε e_j^×)`, exactly orthogonal to first order).
pub fn seed<S: Scalar>(x: &SE3Cotangent<Dual<S>>, j: usize) -> SE3Cotangent<Dual<S>> {
    let mut y = *x;
    let one = Dual::new(S::zero(), S::one());
    if j < 3 {
        let mut e = Vector3::zeros();
        e[j] = one;
        let r = y.q.rotation.matrix() * (Matrix3::identity() + skew(&e));
        y.q.rotation = SO3::from_matrix_unchecked(r);
    } else if j < 6 {
        y.q.translation[j - 3].du = S::one();
    } else if j < 12 {
        y.p.0[j - 6].du = S::one();
    }
    y
}

/// A state as dual constants, seeded along direction `j` of `(δθ, x, π, p)` (see [`seed`]).
pub fn perturb<S: Scalar>(x: &SE3Cotangent<S>, j: usize) -> SE3Cotangent<Dual<S>> {
    let c = |v: S| Dual::constant(v);
    let lifted = SE3Cotangent::new(
        SE3::new(
            SO3::from_matrix_unchecked(x.q.rotation.matrix().map(c)),
            x.q.translation.map(c),
        ),
        Momentum(x.p.0.map(c)),
    );
    seed(&lifted, j)
}

fn control<S: Scalar>(v: &Values<S>) -> Vec<S> {
    v.tracker
        .wrench_with_error(&v.x, &v.d, &v.q_e)
        .0
        .iter()
        .copied()
        .collect()
}

/// The law in the form with body-frame gains ([`se3_body_frame_law`]), whose derivatives are
/// cheap: the Jacobian of `u` is traced from it.
fn control_body<S: Scalar>(v: &Values<S>) -> Vec<S> {
    se3_body_frame_law(&v.x, &v.d, &v.tracker.inertia, &v.tracker.gains)
        .0
        .iter()
        .copied()
        .collect()
}

/// The values at the expansion point of an affine law: `x⁰ = R R_dᵀ x_d` (zero position error,
/// `x_E = x - R b` in [`se3_body_frame_law`], the same nodes) and `P⁰ = P_d`.
fn expansion_point(v: &Values<Expr>) -> Values<Expr> {
    let b = v.d.q.rotation.matrix().tr_mul(&v.d.q.translation);
    let mut v0 = *v;
    v0.x.q.translation = v.x.q.rotation.matrix() * b;
    v0.x.p = v.d.p;
    v0
}

fn lyapunov<S: Scalar>(v: &Values<S>) -> Vec<S> {
    vec![v.tracker.lyapunov_with_error(&v.x, &v.d, &v.q_e)]
}

/// `(ω, R v, π̇, ṗ)`: the closed-loop vector field of the ideal model in the coordinates
/// `(δθ, x, π, p)` (body-frame rotation rate, inertial velocity, momentum rates).
fn closed_loop<S: Scalar>(v: &Values<S>) -> Vec<S> {
    vector_field(v, &v.tracker.wrench_with_error(&v.x, &v.d, &v.q_e))
}

/// [`closed_loop`] with the law in the form with body-frame gains (for the Jacobian).
fn closed_loop_body<S: Scalar>(v: &Values<S>) -> Vec<S> {
    let w = se3_body_frame_law(&v.x, &v.d, &v.tracker.inertia, &v.tracker.gains);
    vector_field(v, &w)
}

fn vector_field<S: Scalar>(v: &Values<S>, w: &Momentum<S, 6>) -> Vec<S> {
    let plant = LiePoisson::<SE3<S>, 6>::new(v.tracker.inertia);
    let (u, pdot) = plant.lie_poisson(&v.x.p, w);
    let (om, vel) = u.split();
    let xdot = v.x.q.rotation.act(&vel);
    om.iter()
        .chain(xdot.iter())
        .chain(pdot.0.iter())
        .copied()
        .collect()
}

type ValueForm = fn(&Values<Expr>) -> Vec<Expr>;

/// How a function is traced: its value, the form its Jacobian is traced from (the same
/// function, possibly written differently: tests check they agree), and whether the value is
/// affine in `(x, π, p)`. With a Jacobian, the value emitted is the cheapest (in total
/// operations) of the value form, the primal part of the Jacobian form and the recomposition;
/// the function's doc says which.
#[derive(Clone, Copy)]
struct Forms {
    value: ValueForm,
    jacobian: fn(&Values<Dual<Expr>>) -> Vec<Dual<Expr>>,
    /// Set if the value is affine in `(x, π, p)`: with the Jacobian at hand,
    /// `f = f(x⁰, P⁰) + ∂f/∂(x, π, p) · (x - x⁰, P - P⁰)`, with `f(x⁰, P⁰)` from this form at the
    /// [`expansion_point`], where most of it vanishes. Checked on the graph: those Jacobian
    /// columns must not reach the inputs `x`, `π`, `p`.
    affine: Option<ValueForm>,
}

fn trace(
    name: &'static str,
    doc: &str,
    spec: &[(&'static str, Shape, &'static str)],
    forms: Forms,
    jacobian: bool,
) -> Traced {
    let ((args, candidates, jac, affine), graph) = Graph::trace(|| {
        let (args, vals) = inputs_of(spec);
        let v = values(&args, &vals);
        // candidates for the value: the value form, and with a Jacobian also the primal part of
        // the Jacobian form and (if affine) the recomposition; the cheapest total is emitted
        let mut candidates = vec![(forms.value)(&v)];
        let n = candidates[0].len();
        let mut jac = None;
        let mut affine = None;
        if jacobian {
            let cols: Vec<Vec<Dual<Expr>>> = (0..12)
                .map(|j| (forms.jacobian)(&perturbed(&args, &vals, j)))
                .collect();
            candidates.push(cols[0].iter().map(|c| c.re).collect());
            if let Some(at) = forms.affine {
                let v0 = expansion_point(&v);
                let f0 = at(&v0);
                let dz: Vec<Expr> = (0..3)
                    .map(|i| v.x.q.translation[i] - v0.x.q.translation[i])
                    .chain((0..6).map(|i| v.x.p.0[i] - v0.x.p.0[i]))
                    .collect();
                candidates.push(
                    (0..n)
                        .map(|r| {
                            dz.iter()
                                .enumerate()
                                .fold(f0[r], |acc, (k, dzk)| acc + cols[3 + k][r].du * *dzk)
                        })
                        .collect(),
                );
                let state: Vec<Expr> = ["x", "pi", "p"]
                    .iter()
                    .filter_map(|a| args.iter().position(|x| x.name == *a))
                    .flat_map(|i| vals[i].iter().copied())
                    .collect();
                let columns: Vec<Expr> = cols[3..].iter().flatten().map(|c| c.du).collect();
                affine = Some((columns, state));
            }
            jac = Some(
                (0..n)
                    .flat_map(|r| cols.iter().map(move |c| c[r].du))
                    .collect::<Vec<Expr>>(),
            );
        }
        (args, candidates, jac, affine)
    });
    if let Some((columns, state)) = &affine {
        assert!(
            !graph.depends_on(columns, state),
            "{name}: the Jacobian columns of (x, π, p) depend on them; the law is not affine"
        );
    }
    let total = |f: &Vec<Expr>| {
        let roots: Vec<Expr> = f.iter().chain(jac.iter().flatten()).copied().collect();
        count(&graph, &roots).total()
    };
    let (chosen, f) = candidates
        .iter()
        .enumerate()
        .min_by_key(|(_, f)| total(f))
        .map(|(i, f)| (i, f.clone()))
        .unwrap_or_default();
    let mut doc = doc.to_string();
    if jacobian {
        doc.push_str(match chosen {
            0 => " The value is computed as in the value-only function.",
            1 => " The value is the primal part of the form the Jacobian is traced from.",
            _ => {
                " The value is recomposed from the Jacobian about zero position and momentum \
                 error: it is affine in `(x, π, p)`."
            }
        });
    }
    let n = f.len();
    let mut outputs = vec![(
        if n == 1 {
            Shape::Scalar
        } else {
            Shape::Vector(n)
        },
        f,
    )];
    if let Some(jac) = jac {
        let shape = if n == 1 {
            Shape::Vector(12)
        } else {
            Shape::Matrix(n, 12)
        };
        outputs.push((shape, jac));
    }
    // factor common scalar factors (where a product is used only by the sum)
    let roots: Vec<Expr> = outputs
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .collect();
    let (graph, roots) = graph.factor(&roots);
    let mut roots = roots.into_iter();
    for (_, v) in &mut outputs {
        for e in v.iter_mut() {
            *e = roots.next().unwrap_or(*e);
        }
    }
    Traced {
        name,
        doc,
        args,
        outputs,
        graph,
    }
}

fn spec(
    ff: bool,
    gains: &[(&'static str, Shape, &'static str)],
) -> Vec<(&'static str, Shape, &'static str)> {
    let mut s: Vec<_> = STATE.iter().chain(DESIRED.iter()).copied().collect();
    if ff {
        s.extend(FEED_FORWARD);
    }
    s.push(INERTIA);
    s.extend_from_slice(gains);
    s
}

/// `u`: evaluated from the quaternion error, differentiated in the body-frame-gain form, affine.
const CONTROL: Forms = Forms {
    value: control::<Expr>,
    jacobian: control_body::<Dual<Expr>>,
    affine: Some(control_body::<Expr>),
};
const LYAPUNOV: Forms = Forms {
    value: lyapunov::<Expr>,
    jacobian: lyapunov::<Dual<Expr>>,
    affine: None,
};
const CLOSED_LOOP: Forms = Forms {
    value: closed_loop::<Expr>,
    jacobian: closed_loop_body::<Dual<Expr>>,
    affine: None,
};

/// Every generated function.
pub fn all() -> Vec<Traced> {
    let all_gains = [K_RP, K_RD, K_XP, K_XD];
    let pot_gains = [K_RP, K_XP];
    vec![
        trace(
            "control_law",
            "The tracking law `u = (τ, f)` (`eq:tau_input`, `eq:f_input`; the coordinate-free form of \
             `docs/math.md`, section 6) of the equivariant error (`eq:err_def`), with \
             `R_E = R(q ⊗ q_d⁻¹)` from the quaternion product and the shaped wrench taken in the \
             inertial frame.",
            &spec(true, &all_gains),
            CONTROL,
            false,
        ),
        trace(
            "control_law_jacobian",
            "The tracking law `u = (τ, f)` (`eq:tau_input`, `eq:f_input`) and its 6x12 Jacobian with \
             respect to `(δθ, x, π, p)`, the rotation perturbed on the right, `R exp(δθ^×)`, traced \
             from the form with body-frame gains.",
            &spec(true, &all_gains),
            CONTROL,
            true,
        ),
        trace(
            "lyapunov",
            "The Lyapunov function `L_E = H_E + ½ tr(K^R_p (I - R_E)) + ½ x_Eᵀ K^x_p x_E` (the theorem's \
             proof, with the halves of the corrected form; `eq:error_hamiltonian`), evaluated as a sum of \
             squares.",
            &spec(false, &pot_gains),
            LYAPUNOV,
            false,
        ),
        trace(
            "lyapunov_gradient",
            "The Lyapunov function `L_E` and its gradient with respect to `(δθ, x, π, p)` (right \
             perturbation of `R`).",
            &spec(false, &pot_gains),
            LYAPUNOV,
            true,
        ),
        trace(
            "closed_loop",
            "The closed-loop vector field `(ω, R v, π̇, ṗ)` of the ideal model (`eq:se3_dynamics`) under \
             the tracking law, at frozen desired state.",
            &spec(true, &all_gains),
            CLOSED_LOOP,
            false,
        ),
        trace(
            "closed_loop_jacobian",
            "The closed-loop vector field `(ω, R v, π̇, ṗ)` and its 12x12 Jacobian with respect to \
             `(δθ, x, π, p)`: for implicit integration and linear stability analysis.",
            &spec(true, &all_gains),
            CLOSED_LOOP,
            true,
        ),
    ]
}

/// The flat argument values of the SE(3) functions at a state, desired sample and controller,
/// in the order of [`Traced::args`] (for tests and benchmarks).
pub fn flatten(
    x: &SE3Cotangent<f64>,
    d: &Desired<SE3<f64>, 6>,
    tracker: &SE3Tracker<f64>,
    args: &[Arg],
) -> Vec<f64> {
    let q = x.q.rotation.to_quaternion();
    let qd = d.q.rotation.to_quaternion();
    let g = &tracker.gains;
    let mut out = Vec::new();
    let row = |m: &Matrix3<f64>| (0..9).map(|k| m[(k / 3, k % 3)]).collect::<Vec<_>>();
    for a in args {
        let v: Vec<f64> = match a.name {
            "q" => q.coords.iter().copied().collect(),
            "x" => x.q.translation.iter().copied().collect(),
            "pi" => x.p.split().0.iter().copied().collect(),
            "p" => x.p.split().1.iter().copied().collect(),
            "q_d" => qd.coords.iter().copied().collect(),
            "x_d" => d.q.translation.iter().copied().collect(),
            "pi_d" => d.p.split().0.iter().copied().collect(),
            "p_d" => d.p.split().1.iter().copied().collect(),
            "tau_d" => d.w.split().0.iter().copied().collect(),
            "f_d" => d.w.split().1.iter().copied().collect(),
            "i_inv" => (0..36)
                .map(|k| tracker.inertia.inverse()[(k / 6, k % 6)])
                .collect(),
            "k_rp" => g.k_rp.diagonal().iter().copied().collect(),
            "k_rd" => row(&g.k_rd),
            "k_xp" => row(&g.k_xp),
            "k_xd" => row(&g.k_xd),
            other => panic!("unknown argument {other}"),
        };
        out.extend(v);
    }
    out
}
