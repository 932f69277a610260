//! The three functions, as bodies over `Real` on the library's own types: the math of each is
//! written here, once; the generator derives the value and every Jacobian from it.
//!
//! Rotations are unit quaternions `[x, y, z, w]` ([`QuatRotation`]); a rotation's Jacobian
//! columns (and a rotation output's rows) are the tangent `δθ` of `q ⊗ exp(δθ)`.
use kirchhoff_codegen::kirchhoff_lie::nalgebra::Quaternion;
use kirchhoff_codegen::kirchhoff_lie::{SO3, quaternion_exp, quaternion_log, quaternion_mul};
use kirchhoff_codegen::types::*;
use kirchhoff_codegen::{Function, Outputs, Real, RealBody, arguments};

fn conj<S: Real>(q: &Quaternion<S>) -> Quaternion<S> {
    Quaternion::new(q.coords[3], -q.coords[0], -q.coords[1], -q.coords[2])
}

fn matrix<S: Real>(q: &Quaternion<S>) -> Matrix3<S> {
    *SO3::from_unit_quaternion_unchecked(q).matrix()
}

arguments! {
    /// Two rotations and a fraction.
    pub struct QuatArgs {
        /// The start `q₀`.
        q0: QuatRotation,
        /// The end `q₁`.
        q1: QuatRotation,
        /// The fraction `α` (0 gives `q₀`, 1 gives `q₁`).
        alpha: Scalar,
    }
}

/// `q₀ ⊕ α (q₁ ⊖ q₀) = q₀ ⊗ exp(α log(q̄₀ ⊗ q₁))`.
pub struct QuatInterpolation;

impl RealBody for QuatInterpolation {
    type Args<S: Real> = QuatArgs<S>;
    type Output<S: Real> = QuatRotation<S>;
    fn eval<S: Real>(a: &QuatArgs<S>) -> QuatRotation<S> {
        let (q0, q1) = (a.q0.quaternion(), a.q1.quaternion());
        let w = quaternion_log(&quaternion_mul(&conj(q0), q1));
        QuatRotation::from_quaternion_unchecked(quaternion_mul(q0, &quaternion_exp(&(w * a.alpha))))
    }
}

arguments! {
    /// A preintegrated state, the biases and one IMU measurement.
    pub struct ImuArgs {
        /// The rotation `ᵢR_j` from frame `j` to the start frame `i`.
        i_r_j: QuatRotation,
        /// The position `ᵢp_j` (m).
        i_p_j: Vector3,
        /// The velocity `ᵢv_j` (m/s).
        i_v_j: Vector3,
        /// The gyroscope's bias (rad/s).
        gyro_bias: Vector3,
        /// The accelerometer's bias (m/s²).
        accelerometer_bias: Vector3,
        /// The measured angular velocity (rad/s).
        angular_velocity: Vector3,
        /// The measured linear acceleration (m/s²).
        linear_acceleration: Vector3,
        /// The step `Δt` (s).
        dt: Scalar,
    }
}

/// One preintegration step: `ᵢR_k = ᵢR_j exp((ω - b_g) Δt)`,
/// `ᵢp_k = ᵢp_j + ᵢv_j Δt + ᵢR_j (a - b_a) |Δt| Δt / 2`, `ᵢv_k = ᵢv_j + ᵢR_j (a - b_a) Δt`.
pub struct ImuIntegration;

impl RealBody for ImuIntegration {
    type Args<S: Real> = ImuArgs<S>;
    type Output<S: Real> = Outputs<(QuatRotation<S>, Vector3<S>, Vector3<S>)>;
    fn eval<S: Real>(a: &ImuArgs<S>) -> Self::Output<S> {
        let q = a.i_r_j.quaternion();
        let j_r_k = quaternion_exp(&((a.angular_velocity - a.gyro_bias) * a.dt));
        let accel = matrix(q) * (a.linear_acceleration - a.accelerometer_bias);
        let p = a.i_p_j + a.i_v_j * a.dt + accel * (a.dt.abs() * a.dt * S::half());
        let v = a.i_v_j + accel * a.dt;
        Outputs((
            QuatRotation::from_quaternion_unchecked(quaternion_mul(q, &j_r_k)),
            p,
            v,
        ))
    }
}

arguments! {
    /// A rolling-shutter camera on an IMU, a world point and the time of its image row.
    pub struct CameraArgs {
        /// The IMU's attitude `w_R_imu`.
        world_r_imu: QuatRotation,
        /// The IMU's position `w_t_imu` (m).
        world_t_imu: Vector3,
        /// The camera's attitude on the IMU `imu_R_cam`.
        imu_r_cam: QuatRotation,
        /// The camera's position on the IMU `imu_t_cam` (m).
        imu_t_cam: Vector3,
        /// The IMU's angular velocity (rad/s, IMU frame).
        angular_velocity_imu: Vector3,
        /// The IMU's velocity (m/s, world frame).
        world_v_imu: Vector3,
        /// The point `p_w` (m, world frame).
        p_world: Vector3,
        /// The time of the point's row from the image's reference time (s).
        row_time: Scalar,
        /// The OpenCV model `(f_x, f_y, c_x, c_y, k₁, k₂, k₃, p₁, p₂)`.
        camera: SVector<9>,
    }
}

/// The pixel of a world point seen by a rolling-shutter camera: the IMU's pose moved to the
/// row's time at constant velocity, the camera's pose on it, and the OpenCV projection with
/// radial (`k₁ r² + k₂ r⁴ + k₃ r⁶`) and tangential (`p₁`, `p₂`) distortion.
pub struct RollingShutterCamera;

impl RealBody for RollingShutterCamera {
    type Args<S: Real> = CameraArgs<S>;
    type Output<S: Real> = Vector2<S>;
    fn eval<S: Real>(a: &CameraArgs<S>) -> Vector2<S> {
        let r_row = quaternion_mul(
            a.world_r_imu.quaternion(),
            &quaternion_exp(&(a.angular_velocity_imu * a.row_time)),
        );
        let t_row = a.world_t_imu + a.world_v_imu * a.row_time;
        let r_cam = quaternion_mul(&r_row, a.imu_r_cam.quaternion());
        let t_cam = t_row + matrix(&r_row) * a.imu_t_cam;
        let p = matrix(&r_cam).tr_mul(&(a.p_world - t_cam));
        let (x, y) = (p[0] / p[2], p[1] / p[2]);
        let c = &a.camera;
        let (fx, fy, cx, cy, k1, k2, k3, p1, p2) =
            (c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8]);
        let r2 = x * x + y * y;
        let radial = S::one() + k1 * r2 + k2 * (r2 * r2) + k3 * (r2 * r2 * r2);
        let two = S::two();
        let xd = radial * x + two * p1 * x * y + p2 * (r2 + two * x * x);
        let yd = radial * y + two * p1 * (r2 + two * y * y) + p2 * x * y;
        Vector2::new(xd * fx + cx, yd * fy + cy)
    }
}

/// What to generate: each function with its Jacobians (a rotation's columns its tangent).
pub fn functions() -> Vec<Function> {
    vec![
        Function::real::<QuatInterpolation>(
            "quat_interpolation",
            "`q₀ ⊕ α (q₁ ⊖ q₀)` and its Jacobian in `(q₀, q₁)` (3x6).",
        )
        .finite()
        .jacobian(&["q0", "q1"]),
        Function::real::<ImuIntegration>(
            "imu_integration",
            "One preintegration step `(ᵢR_k, ᵢp_k, ᵢv_k)` and its Jacobian (9x21) in the state \
             `(ᵢR_j, ᵢp_j, ᵢv_j)`, the biases `(b_g, b_a)` and the measurements `(ω, a)`.",
        )
        .finite()
        .jacobian(&[
            "i_r_j",
            "i_p_j",
            "i_v_j",
            "gyro_bias",
            "accelerometer_bias",
            "angular_velocity",
            "linear_acceleration",
        ]),
        Function::real::<RollingShutterCamera>(
            "rolling_shutter_camera",
            "The pixel `(u, v)` and its Jacobian (2x21) in the IMU's attitude and position, the \
             camera's attitude and position on it, the angular velocity, the velocity and the \
             point.",
        )
        .finite()
        .jacobian(&[
            "world_r_imu",
            "world_t_imu",
            "imu_r_cam",
            "imu_t_cam",
            "angular_velocity_imu",
            "world_v_imu",
            "p_world",
        ]),
    ]
}
