//! Each group's element as a row of numbers (`as_array`), read back with the checks of the
//! library's checked constructors, and the group operations on rows. Written once per group
//! through the `kirchhoff-lie` traits; nothing here computes anything the library does not.

use kirchhoff_lie::nalgebra::{Matrix2, Matrix3, SMatrix, SVector, Vector2, Vector3};
use kirchhoff_lie::{
    Cotangent, LieGroup, LieJacobians, Momentum, SE2, SE2Cotangent, SE3, SE3Cotangent, SO2,
    SO2Cotangent, SO3, SO3Cotangent, Twist,
};

/// One of the four Jacobians of `exp`.
#[derive(Clone, Copy, Debug)]
pub enum Jacobian {
    /// `J_l(u)`.
    Left,
    /// `J_r(u)`.
    Right,
    /// `J_l(u)⁻¹`.
    LeftInverse,
    /// `J_r(u)⁻¹`.
    RightInverse,
}

/// A group element as the Python types see it: `DOF` tangent coordinates, `PARAMS` stored
/// numbers.
pub trait Element: Copy + Send + Sync + 'static {
    /// The group's dimension (tangent coordinates, rotation first).
    const DOF: usize;
    /// The stored numbers of one element (`as_array`'s last axis).
    const PARAMS: usize;
    /// Whether a product can overflow f64 (translations and momenta can; rotations cannot).
    const UNBOUNDED: bool;
    /// Writes the stored numbers.
    fn write(&self, out: &mut [f64]);
    /// Reads stored numbers, refusing what is not an element (the rule it breaks).
    fn read(p: &[f64]) -> Result<Self, String>;
    /// `E`.
    fn identity() -> Self;
    /// `X Y`.
    fn compose(&self, o: &Self) -> Self;
    /// `X⁻¹`.
    fn inverse(&self) -> Self;
    /// `exp(u)` of finite coordinates.
    fn exp(u: &[f64]) -> Self;
    /// `log(X)`.
    fn log(&self, out: &mut [f64]);
    /// `Ad_X`, row-major.
    fn adjoint(&self, out: &mut [f64]);
    /// `Ad_X u`.
    fn adjoint_apply(&self, u: &[f64], out: &mut [f64]);
    /// `Ad*_X P = Ad_Xᵀ P`.
    fn coadjoint_apply(&self, p: &[f64], out: &mut [f64]);
    /// `ad_u`, row-major.
    fn ad(u: &[f64], out: &mut [f64]);
    /// `[u, v]`.
    fn bracket(u: &[f64], v: &[f64], out: &mut [f64]);
    /// `ad*_u P`.
    fn coad_apply(u: &[f64], p: &[f64], out: &mut [f64]);
    /// Whether every stored number is finite.
    fn is_finite(&self) -> bool {
        let mut b = [0.0; 32];
        self.write(&mut b[..Self::PARAMS]);
        b[..Self::PARAMS].iter().all(|v| v.is_finite())
    }
}

/// Groups with the Jacobians of `exp`.
pub trait Jacobians: Element {
    /// The Jacobian, row-major.
    fn jacobian(which: Jacobian, u: &[f64], out: &mut [f64]);
    /// Why the inverse Jacobian `which` does not exist at `u`, if it does not (the library's
    /// `try_left_jacobian_inverse`).
    fn singular(which: Jacobian, u: &[f64]) -> Option<String>;
}

/// Groups acting on points of `POINT` coordinates, with a matrix form of `MATRIX` x `MATRIX`.
pub trait Acts: Element {
    /// The points' dimension.
    const POINT: usize;
    /// The side of the matrix form (homogeneous for SE(n)).
    const MATRIX: usize;
    /// `X p`.
    fn act(&self, p: &[f64], out: &mut [f64]);
    /// The matrix, row-major.
    fn matrix(&self, out: &mut [f64]);
}

fn put<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>, out: &mut [f64]) {
    for i in 0..R {
        for j in 0..C {
            out[i * C + j] = m[(i, j)];
        }
    }
}

macro_rules! via_lie {
    ($n:literal) => {
        const DOF: usize = $n;
        #[inline]
        fn identity() -> Self {
            <Self as LieGroup<$n>>::identity()
        }
        #[inline]
        fn compose(&self, o: &Self) -> Self {
            <Self as LieGroup<$n>>::compose(self, o)
        }
        #[inline]
        fn inverse(&self) -> Self {
            <Self as LieGroup<$n>>::inverse(self)
        }
        #[inline]
        fn exp(u: &[f64]) -> Self {
            <Self as LieGroup<$n>>::exp(&Twist(SVector::<f64, $n>::from_column_slice(u)))
        }
        #[inline]
        fn log(&self, out: &mut [f64]) {
            out.copy_from_slice(<Self as LieGroup<$n>>::log(self).0.as_slice());
        }
        fn adjoint(&self, out: &mut [f64]) {
            put(&<Self as LieGroup<$n>>::adjoint_matrix(self), out);
        }
        fn adjoint_apply(&self, u: &[f64], out: &mut [f64]) {
            let u = Twist(SVector::<f64, $n>::from_column_slice(u));
            out.copy_from_slice(<Self as LieGroup<$n>>::adjoint(self, &u).0.as_slice());
        }
        fn coadjoint_apply(&self, p: &[f64], out: &mut [f64]) {
            let p = Momentum(SVector::<f64, $n>::from_column_slice(p));
            out.copy_from_slice(<Self as LieGroup<$n>>::coadjoint(self, &p).0.as_slice());
        }
        fn ad(u: &[f64], out: &mut [f64]) {
            let u = Twist(SVector::<f64, $n>::from_column_slice(u));
            put(&<Self as LieGroup<$n>>::ad_matrix(&u), out);
        }
        fn bracket(u: &[f64], v: &[f64], out: &mut [f64]) {
            let u = Twist(SVector::<f64, $n>::from_column_slice(u));
            let v = Twist(SVector::<f64, $n>::from_column_slice(v));
            out.copy_from_slice(<Self as LieGroup<$n>>::bracket(&u, &v).0.as_slice());
        }
        fn coad_apply(u: &[f64], p: &[f64], out: &mut [f64]) {
            let u = Twist(SVector::<f64, $n>::from_column_slice(u));
            let p = Momentum(SVector::<f64, $n>::from_column_slice(p));
            out.copy_from_slice(<Self as LieGroup<$n>>::coad(&u, &p).0.as_slice());
        }
    };
}

macro_rules! jacobians {
    ($t:ty, $n:literal) => {
        impl Jacobians for $t {
            fn jacobian(which: Jacobian, u: &[f64], out: &mut [f64]) {
                let u = Twist(SVector::<f64, $n>::from_column_slice(u));
                let m = match which {
                    Jacobian::Left => <$t as LieJacobians<$n>>::left_jacobian(&u),
                    Jacobian::Right => <$t as LieJacobians<$n>>::right_jacobian(&u),
                    Jacobian::LeftInverse => <$t as LieJacobians<$n>>::left_jacobian_inverse(&u),
                    Jacobian::RightInverse => <$t as LieJacobians<$n>>::right_jacobian_inverse(&u),
                };
                put(&m, out);
            }
            fn singular(which: Jacobian, u: &[f64]) -> Option<String> {
                let u = Twist(SVector::<f64, $n>::from_column_slice(u));
                let checked = match which {
                    Jacobian::LeftInverse => {
                        <$t as LieJacobians<$n>>::try_left_jacobian_inverse(&u)
                    }
                    Jacobian::RightInverse => {
                        <$t as LieJacobians<$n>>::try_right_jacobian_inverse(&u)
                    }
                    Jacobian::Left | Jacobian::Right => return None,
                };
                checked.err().map(|e| e.to_string())
            }
        }
    };
}

fn finite(p: &[f64], what: &str) -> Result<(), String> {
    if p.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(format!("{what} is not finite"))
    }
}

/// `SO(2)`: `(cos θ, sin θ)`.
impl Element for SO2<f64> {
    const PARAMS: usize = 2;
    const UNBOUNDED: bool = false;
    fn write(&self, out: &mut [f64]) {
        out[0] = self.re();
        out[1] = self.im();
    }
    /// A unit complex number to within the orthonormality tolerance.
    fn read(p: &[f64]) -> Result<Self, String> {
        SO2::from_matrix(Matrix2::new(p[0], -p[1], p[1], p[0]))
            .map_err(|e| format!("(cos θ, sin θ) is not a rotation: {e}"))
    }
    via_lie!(1);
}
jacobians!(SO2<f64>, 1);
impl Acts for SO2<f64> {
    const POINT: usize = 2;
    const MATRIX: usize = 2;
    fn act(&self, p: &[f64], out: &mut [f64]) {
        out.copy_from_slice(SO2::act(self, &Vector2::new(p[0], p[1])).as_slice());
    }
    fn matrix(&self, out: &mut [f64]) {
        put(&SO2::matrix(self), out);
    }
}

/// `SE(2)`: `(cos θ, sin θ, x₁, x₂)`.
impl Element for SE2<f64> {
    const PARAMS: usize = 4;
    const UNBOUNDED: bool = true;
    fn write(&self, out: &mut [f64]) {
        self.rotation.write(&mut out[..2]);
        out[2..].copy_from_slice(self.translation.as_slice());
    }
    fn read(p: &[f64]) -> Result<Self, String> {
        let r = SO2::read(&p[..2])?;
        finite(&p[2..], "the translation")?;
        Ok(SE2::new(r, Vector2::new(p[2], p[3])))
    }
    via_lie!(3);
}
jacobians!(SE2<f64>, 3);
impl Acts for SE2<f64> {
    const POINT: usize = 2;
    const MATRIX: usize = 3;
    fn act(&self, p: &[f64], out: &mut [f64]) {
        out.copy_from_slice(SE2::act(self, &Vector2::new(p[0], p[1])).as_slice());
    }
    fn matrix(&self, out: &mut [f64]) {
        put(&self.to_homogeneous(), out);
    }
}

/// `SO(3)`: `R`, row-major.
impl Element for SO3<f64> {
    const PARAMS: usize = 9;
    const UNBOUNDED: bool = false;
    fn write(&self, out: &mut [f64]) {
        put(self.matrix(), out);
    }
    fn read(p: &[f64]) -> Result<Self, String> {
        SO3::from_matrix(Matrix3::from_row_slice(p))
            .map_err(|e| format!("R is not a rotation: {e}"))
    }
    via_lie!(3);
}
jacobians!(SO3<f64>, 3);
impl Acts for SO3<f64> {
    const POINT: usize = 3;
    const MATRIX: usize = 3;
    #[inline]
    fn act(&self, p: &[f64], out: &mut [f64]) {
        out.copy_from_slice(SO3::act(self, &Vector3::new(p[0], p[1], p[2])).as_slice());
    }
    fn matrix(&self, out: &mut [f64]) {
        put(SO3::matrix(self), out);
    }
}

/// `SE(3)`: `R` row-major, then `x`.
impl Element for SE3<f64> {
    const PARAMS: usize = 12;
    const UNBOUNDED: bool = true;
    fn write(&self, out: &mut [f64]) {
        self.rotation.write(&mut out[..9]);
        out[9..].copy_from_slice(self.translation.as_slice());
    }
    fn read(p: &[f64]) -> Result<Self, String> {
        let r = SO3::read(&p[..9])?;
        finite(&p[9..], "the translation")?;
        Ok(SE3::new(r, Vector3::new(p[9], p[10], p[11])))
    }
    via_lie!(6);
}
jacobians!(SE3<f64>, 6);
impl Acts for SE3<f64> {
    const POINT: usize = 3;
    const MATRIX: usize = 4;
    fn act(&self, p: &[f64], out: &mut [f64]) {
        out.copy_from_slice(SE3::act(self, &Vector3::new(p[0], p[1], p[2])).as_slice());
    }
    fn matrix(&self, out: &mut [f64]) {
        put(&self.to_homogeneous(), out);
    }
}

macro_rules! cotangent {
    ($t:ty, $g:ty, $n:literal, $m:literal) => {
        /// `G ⋉ g*`: the element of `G`, then `P`.
        impl Element for $t {
            const PARAMS: usize = <$g as Element>::PARAMS + $n;
            const UNBOUNDED: bool = true;
            fn write(&self, out: &mut [f64]) {
                let k = <$g as Element>::PARAMS;
                self.q.write(&mut out[..k]);
                out[k..].copy_from_slice(self.p.0.as_slice());
            }
            fn read(p: &[f64]) -> Result<Self, String> {
                let k = <$g as Element>::PARAMS;
                let q = <$g as Element>::read(&p[..k])?;
                finite(&p[k..], "the momentum P")?;
                Ok(Cotangent::new(
                    q,
                    Momentum(SVector::<f64, $n>::from_column_slice(&p[k..])),
                ))
            }
            via_lie!($m);
        }
    };
}
cotangent!(SO2Cotangent<f64>, SO2<f64>, 1, 2);
cotangent!(SE2Cotangent<f64>, SE2<f64>, 3, 6);
cotangent!(SO3Cotangent<f64>, SO3<f64>, 3, 6);
cotangent!(SE3Cotangent<f64>, SE3<f64>, 6, 12);
jacobians!(SO2Cotangent<f64>, 2);
jacobians!(SE2Cotangent<f64>, 6);
jacobians!(SO3Cotangent<f64>, 6);
jacobians!(SE3Cotangent<f64>, 12);
