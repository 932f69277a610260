//! The symbolic engine: simplification rules, hash-consing, factoring, symbolic derivatives
//! against dual numbers.

use kirchhoff_codegen::schedule::count;
use kirchhoff_codegen::{Expr, Graph};
use kirchhoff_lie::{Dual, Scalar};

/// The same node (handles compared by index: `==` of traced values is a branch the generator
/// refuses).
macro_rules! same {
    ($a:expr, $b:expr $(, $m:literal)?) => {
        assert!(($a).same_node($b) $(, $m)?)
    };
}
macro_rules! differ {
    ($a:expr, $b:expr $(, $m:literal)?) => {
        assert!(!($a).same_node($b) $(, $m)?)
    };
}

#[test]
fn simplification_rules() {
    let ((), _) = Graph::trace(|| {
        let [a, b] = Graph::inputs::<2>("v");
        let (zero, one) = (Expr::constant(0.0), Expr::constant(1.0));
        same!(a + zero, a);
        same!(zero + a, a);
        same!(a * one, a);
        same!(a * zero, zero);
        same!(a - a, zero);
        same!(a / a, one);
        same!(-(-a), a);
        same!(a + (-b), a - b);
        same!(a - (-b), a + b);
        same!((-a) * (-b), a * b);
        same!(a * b, b * a, "commutative operands are ordered");
        same!(a + b, b + a);
        same!(-(a - b), b - a);
        same!(
            Expr::constant(2.0) * Expr::constant(3.0),
            Expr::constant(6.0)
        );
        same!(
            (a / Expr::constant(4.0)),
            a * Expr::constant(0.25),
            "exact reciprocal of a power of two"
        );
        differ!(
            (a / Expr::constant(3.0)),
            a * Expr::constant(1.0 / 3.0),
            "1/3 is not exact: keep the division"
        );
        same!(Expr::ratio(1, 2), Expr::constant(0.5));
        // hash-consing: the same expression twice is one node
        let e1 = a * b + a;
        let e2 = b * a + a;
        same!(e1, e2);
    });
}

/// `a x + b y - a z + (c a) w`: the two single-use products with the factor `a` become one,
/// `a (x - z) + b y + (c a) w` (7 operations instead of 8; `(c a) w` has the factors `c a` and
/// `w`), the value unchanged; a product used elsewhere is not factored.
#[test]
fn factoring_saves_operations_and_keeps_the_value() {
    let ((plain, shared), g) = Graph::trace(|| {
        let [a, b, c, x, y, z, w] = Graph::inputs::<7>("v");
        let plain = a * x + b * y - a * z + (c * a) * w;
        let ax = a * x;
        let shared = (ax + a * y, ax);
        (plain, shared)
    });
    let (f, r) = g.factor(&[plain]);
    assert_eq!(count(&g, &[plain]).total(), 8);
    assert_eq!(count(&f, &r).total(), 7, "{:?}", count(&f, &r));
    let v = [1.5, -2.0, 0.25, 3.0, -1.0, 0.5, 2.0];
    let want = g.evaluate(&[plain], &v)[0];
    assert!((f.evaluate(&r, &v)[0] - want).abs() <= 1e-15 * want.abs());
    // `a x` is an output too: factoring `a x + a y` would add an operation
    let (f, r) = g.factor(&[shared.0, shared.1]);
    assert_eq!(
        count(&f, &r).total(),
        count(&g, &[shared.0, shared.1]).total()
    );
}

#[test]
fn symbolic_derivative_equals_dual_numbers() {
    // f(a, b) = (a b + 3) / (a - b)² - a³
    fn f<S: Scalar>(a: S, b: S) -> S {
        let d = a - b;
        (a * b + S::from_i32(3)) / (d * d) - a * a * a
    }
    let ((fa, fb, fe), g) = Graph::trace(|| {
        let [a, b] = Graph::inputs::<2>("v");
        let e = f(a, b);
        (Graph::derivative(e, a), Graph::derivative(e, b), e)
    });
    for (a, b) in [(0.3, -1.2), (2.0, 0.5), (-1.5, 4.0)] {
        let v = g.evaluate(&[fe, fa, fb], &[a, b]);
        assert!((v[0] - f(a, b)).abs() < 1e-12);
        let da = f(Dual::variable(a), Dual::constant(b)).du;
        let db = f(Dual::constant(a), Dual::variable(b)).du;
        assert!(
            (v[1] - da).abs() < 1e-12 * (1.0 + da.abs()),
            "{} vs {da}",
            v[1]
        );
        assert!((v[2] - db).abs() < 1e-12 * (1.0 + db.abs()));
    }
}
