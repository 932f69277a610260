//! The group of `docs/adding-a-group.md`, a heading and a depth (`SO(2) × ℝ`), checked by the
//! test kit (`cargo run --release -p kirchhoff-lie --features testing --example yaw_depth`).
//! The guide quotes this file; a test keeps the two equal.
// the guide documents the group; the example is its code
#![allow(missing_docs)]

use kirchhoff_lie::nalgebra::{Matrix2, Vector2};
use kirchhoff_lie::{LieGroup, LieJacobians, Real, SO2, Scalar, Twist};
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YawDepth<S: Scalar> {
    heading: SO2<S>,
    depth: S,
}
impl<S: Scalar> YawDepth<S> {
    pub fn new(heading: SO2<S>, depth: S) -> Self {
        Self { heading, depth }
    }
}
impl<S: Scalar> LieGroup<2> for YawDepth<S> {
    type Scalar = S;
    type Algebra = (Matrix2<S>, S);
    fn identity() -> Self {
        Self::new(SO2::identity(), S::zero())
    }
    fn compose(&self, o: &Self) -> Self {
        Self::new(self.heading.compose(&o.heading), self.depth + o.depth)
    }
    fn inverse(&self) -> Self {
        Self::new(self.heading.inverse(), -self.depth)
    }
    fn hat(u: &Twist<S, 2>) -> (Matrix2<S>, S) {
        (SO2::hat(&Twist::from_fn(|_| u.0[0])), u.0[1])
    }
    fn vee(a: &(Matrix2<S>, S)) -> Twist<S, 2> {
        Twist(Vector2::new(a.0[(1, 0)], a.1))
    }
    fn adjoint_matrix(&self) -> Matrix2<S> {
        Matrix2::identity()
    }
    fn ad_matrix(_: &Twist<S, 2>) -> Matrix2<S> {
        Matrix2::zeros()
    }
    fn exp(u: &Twist<S, 2>) -> Self
    where
        S: Real,
    {
        Self::new(SO2::from_angle(u.0[0]), u.0[1])
    }
    fn log(&self) -> Twist<S, 2>
    where
        S: Real,
    {
        Twist(Vector2::new(self.heading.angle(), self.depth))
    }
}
impl<S: Scalar> LieJacobians<2> for YawDepth<S> {
    fn left_jacobian(_: &Twist<S, 2>) -> Matrix2<S>
    where
        S: Real,
    {
        Matrix2::identity()
    }
    fn left_jacobian_inverse(_: &Twist<S, 2>) -> Matrix2<S>
    where
        S: Real,
    {
        Matrix2::identity()
    }
}
use kirchhoff_lie::Cotangent;
use kirchhoff_lie::testing::{
    GroupUnderTest, boundary_angles, injective_angles, test_group_axioms, test_suite,
};
use proptest::prelude::*;

impl<S: Real> GroupUnderTest<2> for YawDepth<S> {
    fn elements() -> BoxedStrategy<Self> {
        (-10.0..10.0f64, -100.0..100.0f64)
            .prop_map(|(t, z)| YawDepth::new(SO2::from_angle(S::from_f64(t)), S::from_f64(z)))
            .boxed()
    }
    fn tangents() -> BoxedStrategy<Twist<S, 2>> {
        (injective_angles::<S>(), any::<bool>(), -100.0..100.0f64)
            .prop_map(|(t, neg, z)| {
                let t = if neg { -t } else { t };
                Twist(Vector2::new(S::from_f64(t), S::from_f64(z)))
            })
            .boxed()
    }
    fn coords(&self) -> Vec<f64> {
        vec![
            self.heading.re().to_f64(),
            self.heading.im().to_f64(),
            self.depth.to_f64(),
        ]
    }
    /// No series here; the edges are the headings at and just below `±π`.
    fn edge_tangents() -> Vec<(Twist<S, 2>, bool)> {
        let [below, pi] = boundary_angles::<S>();
        let t = |a: f64| Twist(Vector2::new(S::from_f64(a), S::from_f64(-3.0)));
        vec![
            (t(below), true),
            (t(-below), true),
            (t(pi), false),
            (t(-pi), false),
        ]
    }
}

fn main() {
    test_suite::<YawDepth<f64>, 2>(64);
    test_suite::<YawDepth<f32>, 2>(64);
    // the phase space of a mechanical system on the group comes for free
    test_group_axioms::<Cotangent<YawDepth<f64>, 2>, 4>(64);
    println!("ok");
}
