//! Kirchhoff's generated code: `no_std`, no allocation, no dependencies.
//! Include with `mod kirchhoff_generated_f64;` and call, for example, `kirchhoff_generated_f64::f64::control_law`.
/// The generated functions in `f64`: written by `kirchhoff-codegen` from generic Rust (do not edit; regenerate).
///
/// Storage: every argument is a field of plain arrays; a matrix is `[[T; columns]; rows]` (row-major); a rotation is a unit quaternion `[x, y, z, w]` (SO(2): `[cos θ, sin θ]`), used as given. Jacobian columns of a group argument are its tangent coordinates under the right perturbation `X exp(δ)` (rotation first), of a plain argument its entries; the Jacobian is `n x m` for `n` outputs and `m` columns.
pub mod f64 {
    /// The arguments of the SE(3) tracking law: the state `(R, x, π, p)`, the desired state and
    /// feed-forward, the inverse inertia and the gains.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct TrackingArgs {
        /// Attitude `R` (body to inertial).
        ///
        /// `QuatRotation`: unit quaternion `[x, y, z, w]`. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub q: [f64; 4],
        /// Position `x` (inertial, m).
        ///
        /// `Vector3`: entries.
        pub x: [f64; 3],
        /// Angular momentum `π` (body).
        ///
        /// `Vector3`: entries.
        pub pi: [f64; 3],
        /// Linear momentum `p` (body).
        ///
        /// `Vector3`: entries.
        pub p: [f64; 3],
        /// Desired attitude `R_d`.
        ///
        /// `QuatRotation`: unit quaternion `[x, y, z, w]`. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub q_d: [f64; 4],
        /// Desired position `x_d`.
        ///
        /// `Vector3`: entries.
        pub x_d: [f64; 3],
        /// Desired angular momentum `π_d`.
        ///
        /// `Vector3`: entries.
        pub pi_d: [f64; 3],
        /// Desired linear momentum `p_d`.
        ///
        /// `Vector3`: entries.
        pub p_d: [f64; 3],
        /// Feed-forward torque `τ_d` (`W_d = Ṗ_d - ad*_{U_d} P_d`, rotation part).
        ///
        /// `Vector3`: entries.
        pub tau_d: [f64; 3],
        /// Feed-forward force `f_d`.
        ///
        /// `Vector3`: entries.
        pub f_d: [f64; 3],
        /// Inverse inertia `𝕀⁻¹` (rotation first; symmetric positive definite).
        ///
        /// `Matrix6`: row-major.
        pub i_inv: [[f64; 6]; 6],
        /// Diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks).
        ///
        /// `Vector3`: entries.
        pub k_rp: [f64; 3],
        /// `K^R_d` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_rd: [[f64; 3]; 3],
        /// `K^x_p` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_xp: [[f64; 3]; 3],
        /// `K^x_d` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_xd: [[f64; 3]; 3],
    }
    impl TrackingArgs {
        /// The number of stored entries.
        pub const LEN: usize = 98;
        /// The arguments from their entries in storage order (the fields in order, each
        /// flattened row-major).
        #[must_use]
        #[allow(
            clippy::too_many_lines,
            clippy::similar_names,
            clippy::many_single_char_names
        )]
        pub const fn from_storage(s: &[f64; 98]) -> Self {
            let [q_0, q_1, q_2, q_3, x_0, x_1, x_2, pi_0, pi_1, pi_2, p_0, p_1, p_2,
            q_d_0, q_d_1, q_d_2, q_d_3, x_d_0, x_d_1, x_d_2, pi_d_0, pi_d_1, pi_d_2,
            p_d_0, p_d_1, p_d_2, tau_d_0, tau_d_1, tau_d_2, f_d_0, f_d_1, f_d_2,
            i_inv_0_0, i_inv_0_1, i_inv_0_2, i_inv_0_3, i_inv_0_4, i_inv_0_5, i_inv_1_0,
            i_inv_1_1, i_inv_1_2, i_inv_1_3, i_inv_1_4, i_inv_1_5, i_inv_2_0, i_inv_2_1,
            i_inv_2_2, i_inv_2_3, i_inv_2_4, i_inv_2_5, i_inv_3_0, i_inv_3_1, i_inv_3_2,
            i_inv_3_3, i_inv_3_4, i_inv_3_5, i_inv_4_0, i_inv_4_1, i_inv_4_2, i_inv_4_3,
            i_inv_4_4, i_inv_4_5, i_inv_5_0, i_inv_5_1, i_inv_5_2, i_inv_5_3, i_inv_5_4,
            i_inv_5_5, k_rp_0, k_rp_1, k_rp_2, k_rd_0_0, k_rd_0_1, k_rd_0_2, k_rd_1_0,
            k_rd_1_1, k_rd_1_2, k_rd_2_0, k_rd_2_1, k_rd_2_2, k_xp_0_0, k_xp_0_1,
            k_xp_0_2, k_xp_1_0, k_xp_1_1, k_xp_1_2, k_xp_2_0, k_xp_2_1, k_xp_2_2,
            k_xd_0_0, k_xd_0_1, k_xd_0_2, k_xd_1_0, k_xd_1_1, k_xd_1_2, k_xd_2_0,
            k_xd_2_1, k_xd_2_2] = *s;
            Self {
                q: [q_0, q_1, q_2, q_3],
                x: [x_0, x_1, x_2],
                pi: [pi_0, pi_1, pi_2],
                p: [p_0, p_1, p_2],
                q_d: [q_d_0, q_d_1, q_d_2, q_d_3],
                x_d: [x_d_0, x_d_1, x_d_2],
                pi_d: [pi_d_0, pi_d_1, pi_d_2],
                p_d: [p_d_0, p_d_1, p_d_2],
                tau_d: [tau_d_0, tau_d_1, tau_d_2],
                f_d: [f_d_0, f_d_1, f_d_2],
                i_inv: [
                    [i_inv_0_0, i_inv_0_1, i_inv_0_2, i_inv_0_3, i_inv_0_4, i_inv_0_5],
                    [i_inv_1_0, i_inv_1_1, i_inv_1_2, i_inv_1_3, i_inv_1_4, i_inv_1_5],
                    [i_inv_2_0, i_inv_2_1, i_inv_2_2, i_inv_2_3, i_inv_2_4, i_inv_2_5],
                    [i_inv_3_0, i_inv_3_1, i_inv_3_2, i_inv_3_3, i_inv_3_4, i_inv_3_5],
                    [i_inv_4_0, i_inv_4_1, i_inv_4_2, i_inv_4_3, i_inv_4_4, i_inv_4_5],
                    [i_inv_5_0, i_inv_5_1, i_inv_5_2, i_inv_5_3, i_inv_5_4, i_inv_5_5],
                ],
                k_rp: [k_rp_0, k_rp_1, k_rp_2],
                k_rd: [
                    [k_rd_0_0, k_rd_0_1, k_rd_0_2],
                    [k_rd_1_0, k_rd_1_1, k_rd_1_2],
                    [k_rd_2_0, k_rd_2_1, k_rd_2_2],
                ],
                k_xp: [
                    [k_xp_0_0, k_xp_0_1, k_xp_0_2],
                    [k_xp_1_0, k_xp_1_1, k_xp_1_2],
                    [k_xp_2_0, k_xp_2_1, k_xp_2_2],
                ],
                k_xd: [
                    [k_xd_0_0, k_xd_0_1, k_xd_0_2],
                    [k_xd_1_0, k_xd_1_1, k_xd_1_2],
                    [k_xd_2_0, k_xd_2_1, k_xd_2_2],
                ],
            }
        }
        /// The entries in storage order.
        #[must_use]
        #[allow(
            clippy::too_many_lines,
            clippy::similar_names,
            clippy::many_single_char_names
        )]
        pub const fn to_storage(&self) -> [f64; 98] {
            let Self {
                q: [q_0,
                q_1,
                q_2,
                q_3,
                ],
                x: [x_0,
                x_1,
                x_2,
                ],
                pi: [pi_0,
                pi_1,
                pi_2,
                ],
                p: [p_0,
                p_1,
                p_2,
                ],
                q_d: [q_d_0,
                q_d_1,
                q_d_2,
                q_d_3,
                ],
                x_d: [x_d_0,
                x_d_1,
                x_d_2,
                ],
                pi_d: [pi_d_0,
                pi_d_1,
                pi_d_2,
                ],
                p_d: [p_d_0,
                p_d_1,
                p_d_2,
                ],
                tau_d: [tau_d_0,
                tau_d_1,
                tau_d_2,
                ],
                f_d: [f_d_0,
                f_d_1,
                f_d_2,
                ],
                i_inv: [[i_inv_0_0,
                i_inv_0_1,
                i_inv_0_2,
                i_inv_0_3,
                i_inv_0_4,
                i_inv_0_5,
                ],
                [i_inv_1_0,
                i_inv_1_1,
                i_inv_1_2,
                i_inv_1_3,
                i_inv_1_4,
                i_inv_1_5,
                ],
                [i_inv_2_0,
                i_inv_2_1,
                i_inv_2_2,
                i_inv_2_3,
                i_inv_2_4,
                i_inv_2_5,
                ],
                [i_inv_3_0,
                i_inv_3_1,
                i_inv_3_2,
                i_inv_3_3,
                i_inv_3_4,
                i_inv_3_5,
                ],
                [i_inv_4_0,
                i_inv_4_1,
                i_inv_4_2,
                i_inv_4_3,
                i_inv_4_4,
                i_inv_4_5,
                ],
                [i_inv_5_0,
                i_inv_5_1,
                i_inv_5_2,
                i_inv_5_3,
                i_inv_5_4,
                i_inv_5_5,
                ],
                ],
                k_rp: [k_rp_0,
                k_rp_1,
                k_rp_2,
                ],
                k_rd: [[k_rd_0_0,
                k_rd_0_1,
                k_rd_0_2,
                ],
                [k_rd_1_0,
                k_rd_1_1,
                k_rd_1_2,
                ],
                [k_rd_2_0,
                k_rd_2_1,
                k_rd_2_2,
                ],
                ],
                k_xp: [[k_xp_0_0,
                k_xp_0_1,
                k_xp_0_2,
                ],
                [k_xp_1_0,
                k_xp_1_1,
                k_xp_1_2,
                ],
                [k_xp_2_0,
                k_xp_2_1,
                k_xp_2_2,
                ],
                ],
                k_xd: [[k_xd_0_0,
                k_xd_0_1,
                k_xd_0_2,
                ],
                [k_xd_1_0,
                k_xd_1_1,
                k_xd_1_2,
                ],
                [k_xd_2_0,
                k_xd_2_1,
                k_xd_2_2,
                ],
                ],
            } = *self;
            [
                q_0,
                q_1,
                q_2,
                q_3,
                x_0,
                x_1,
                x_2,
                pi_0,
                pi_1,
                pi_2,
                p_0,
                p_1,
                p_2,
                q_d_0,
                q_d_1,
                q_d_2,
                q_d_3,
                x_d_0,
                x_d_1,
                x_d_2,
                pi_d_0,
                pi_d_1,
                pi_d_2,
                p_d_0,
                p_d_1,
                p_d_2,
                tau_d_0,
                tau_d_1,
                tau_d_2,
                f_d_0,
                f_d_1,
                f_d_2,
                i_inv_0_0,
                i_inv_0_1,
                i_inv_0_2,
                i_inv_0_3,
                i_inv_0_4,
                i_inv_0_5,
                i_inv_1_0,
                i_inv_1_1,
                i_inv_1_2,
                i_inv_1_3,
                i_inv_1_4,
                i_inv_1_5,
                i_inv_2_0,
                i_inv_2_1,
                i_inv_2_2,
                i_inv_2_3,
                i_inv_2_4,
                i_inv_2_5,
                i_inv_3_0,
                i_inv_3_1,
                i_inv_3_2,
                i_inv_3_3,
                i_inv_3_4,
                i_inv_3_5,
                i_inv_4_0,
                i_inv_4_1,
                i_inv_4_2,
                i_inv_4_3,
                i_inv_4_4,
                i_inv_4_5,
                i_inv_5_0,
                i_inv_5_1,
                i_inv_5_2,
                i_inv_5_3,
                i_inv_5_4,
                i_inv_5_5,
                k_rp_0,
                k_rp_1,
                k_rp_2,
                k_rd_0_0,
                k_rd_0_1,
                k_rd_0_2,
                k_rd_1_0,
                k_rd_1_1,
                k_rd_1_2,
                k_rd_2_0,
                k_rd_2_1,
                k_rd_2_2,
                k_xp_0_0,
                k_xp_0_1,
                k_xp_0_2,
                k_xp_1_0,
                k_xp_1_1,
                k_xp_1_2,
                k_xp_2_0,
                k_xp_2_1,
                k_xp_2_2,
                k_xd_0_0,
                k_xd_0_1,
                k_xd_0_2,
                k_xd_1_0,
                k_xd_1_1,
                k_xd_1_2,
                k_xd_2_0,
                k_xd_2_1,
                k_xd_2_2,
            ]
        }
    }
    /// The arguments of the SE(3) Lyapunov function: the state, the desired state, the inverse
    /// inertia and the stiffnesses.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct LyapunovArgs {
        /// Attitude `R` (body to inertial).
        ///
        /// `QuatRotation`: unit quaternion `[x, y, z, w]`. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub q: [f64; 4],
        /// Position `x` (inertial, m).
        ///
        /// `Vector3`: entries.
        pub x: [f64; 3],
        /// Angular momentum `π` (body).
        ///
        /// `Vector3`: entries.
        pub pi: [f64; 3],
        /// Linear momentum `p` (body).
        ///
        /// `Vector3`: entries.
        pub p: [f64; 3],
        /// Desired attitude `R_d`.
        ///
        /// `QuatRotation`: unit quaternion `[x, y, z, w]`. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub q_d: [f64; 4],
        /// Desired position `x_d`.
        ///
        /// `Vector3`: entries.
        pub x_d: [f64; 3],
        /// Desired angular momentum `π_d`.
        ///
        /// `Vector3`: entries.
        pub pi_d: [f64; 3],
        /// Desired linear momentum `p_d`.
        ///
        /// `Vector3`: entries.
        pub p_d: [f64; 3],
        /// Inverse inertia `𝕀⁻¹` (rotation first; symmetric positive definite).
        ///
        /// `Matrix6`: row-major.
        pub i_inv: [[f64; 6]; 6],
        /// Diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`).
        ///
        /// `Vector3`: entries.
        pub k_rp: [f64; 3],
        /// `K^x_p` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_xp: [[f64; 3]; 3],
    }
    impl LyapunovArgs {
        /// The number of stored entries.
        pub const LEN: usize = 74;
        /// The arguments from their entries in storage order (the fields in order, each
        /// flattened row-major).
        #[must_use]
        #[allow(
            clippy::too_many_lines,
            clippy::similar_names,
            clippy::many_single_char_names
        )]
        pub const fn from_storage(s: &[f64; 74]) -> Self {
            let [q_0, q_1, q_2, q_3, x_0, x_1, x_2, pi_0, pi_1, pi_2, p_0, p_1, p_2,
            q_d_0, q_d_1, q_d_2, q_d_3, x_d_0, x_d_1, x_d_2, pi_d_0, pi_d_1, pi_d_2,
            p_d_0, p_d_1, p_d_2, i_inv_0_0, i_inv_0_1, i_inv_0_2, i_inv_0_3, i_inv_0_4,
            i_inv_0_5, i_inv_1_0, i_inv_1_1, i_inv_1_2, i_inv_1_3, i_inv_1_4, i_inv_1_5,
            i_inv_2_0, i_inv_2_1, i_inv_2_2, i_inv_2_3, i_inv_2_4, i_inv_2_5, i_inv_3_0,
            i_inv_3_1, i_inv_3_2, i_inv_3_3, i_inv_3_4, i_inv_3_5, i_inv_4_0, i_inv_4_1,
            i_inv_4_2, i_inv_4_3, i_inv_4_4, i_inv_4_5, i_inv_5_0, i_inv_5_1, i_inv_5_2,
            i_inv_5_3, i_inv_5_4, i_inv_5_5, k_rp_0, k_rp_1, k_rp_2, k_xp_0_0, k_xp_0_1,
            k_xp_0_2, k_xp_1_0, k_xp_1_1, k_xp_1_2, k_xp_2_0, k_xp_2_1, k_xp_2_2] = *s;
            Self {
                q: [q_0, q_1, q_2, q_3],
                x: [x_0, x_1, x_2],
                pi: [pi_0, pi_1, pi_2],
                p: [p_0, p_1, p_2],
                q_d: [q_d_0, q_d_1, q_d_2, q_d_3],
                x_d: [x_d_0, x_d_1, x_d_2],
                pi_d: [pi_d_0, pi_d_1, pi_d_2],
                p_d: [p_d_0, p_d_1, p_d_2],
                i_inv: [
                    [i_inv_0_0, i_inv_0_1, i_inv_0_2, i_inv_0_3, i_inv_0_4, i_inv_0_5],
                    [i_inv_1_0, i_inv_1_1, i_inv_1_2, i_inv_1_3, i_inv_1_4, i_inv_1_5],
                    [i_inv_2_0, i_inv_2_1, i_inv_2_2, i_inv_2_3, i_inv_2_4, i_inv_2_5],
                    [i_inv_3_0, i_inv_3_1, i_inv_3_2, i_inv_3_3, i_inv_3_4, i_inv_3_5],
                    [i_inv_4_0, i_inv_4_1, i_inv_4_2, i_inv_4_3, i_inv_4_4, i_inv_4_5],
                    [i_inv_5_0, i_inv_5_1, i_inv_5_2, i_inv_5_3, i_inv_5_4, i_inv_5_5],
                ],
                k_rp: [k_rp_0, k_rp_1, k_rp_2],
                k_xp: [
                    [k_xp_0_0, k_xp_0_1, k_xp_0_2],
                    [k_xp_1_0, k_xp_1_1, k_xp_1_2],
                    [k_xp_2_0, k_xp_2_1, k_xp_2_2],
                ],
            }
        }
        /// The entries in storage order.
        #[must_use]
        #[allow(
            clippy::too_many_lines,
            clippy::similar_names,
            clippy::many_single_char_names
        )]
        pub const fn to_storage(&self) -> [f64; 74] {
            let Self {
                q: [q_0,
                q_1,
                q_2,
                q_3,
                ],
                x: [x_0,
                x_1,
                x_2,
                ],
                pi: [pi_0,
                pi_1,
                pi_2,
                ],
                p: [p_0,
                p_1,
                p_2,
                ],
                q_d: [q_d_0,
                q_d_1,
                q_d_2,
                q_d_3,
                ],
                x_d: [x_d_0,
                x_d_1,
                x_d_2,
                ],
                pi_d: [pi_d_0,
                pi_d_1,
                pi_d_2,
                ],
                p_d: [p_d_0,
                p_d_1,
                p_d_2,
                ],
                i_inv: [[i_inv_0_0,
                i_inv_0_1,
                i_inv_0_2,
                i_inv_0_3,
                i_inv_0_4,
                i_inv_0_5,
                ],
                [i_inv_1_0,
                i_inv_1_1,
                i_inv_1_2,
                i_inv_1_3,
                i_inv_1_4,
                i_inv_1_5,
                ],
                [i_inv_2_0,
                i_inv_2_1,
                i_inv_2_2,
                i_inv_2_3,
                i_inv_2_4,
                i_inv_2_5,
                ],
                [i_inv_3_0,
                i_inv_3_1,
                i_inv_3_2,
                i_inv_3_3,
                i_inv_3_4,
                i_inv_3_5,
                ],
                [i_inv_4_0,
                i_inv_4_1,
                i_inv_4_2,
                i_inv_4_3,
                i_inv_4_4,
                i_inv_4_5,
                ],
                [i_inv_5_0,
                i_inv_5_1,
                i_inv_5_2,
                i_inv_5_3,
                i_inv_5_4,
                i_inv_5_5,
                ],
                ],
                k_rp: [k_rp_0,
                k_rp_1,
                k_rp_2,
                ],
                k_xp: [[k_xp_0_0,
                k_xp_0_1,
                k_xp_0_2,
                ],
                [k_xp_1_0,
                k_xp_1_1,
                k_xp_1_2,
                ],
                [k_xp_2_0,
                k_xp_2_1,
                k_xp_2_2,
                ],
                ],
            } = *self;
            [
                q_0,
                q_1,
                q_2,
                q_3,
                x_0,
                x_1,
                x_2,
                pi_0,
                pi_1,
                pi_2,
                p_0,
                p_1,
                p_2,
                q_d_0,
                q_d_1,
                q_d_2,
                q_d_3,
                x_d_0,
                x_d_1,
                x_d_2,
                pi_d_0,
                pi_d_1,
                pi_d_2,
                p_d_0,
                p_d_1,
                p_d_2,
                i_inv_0_0,
                i_inv_0_1,
                i_inv_0_2,
                i_inv_0_3,
                i_inv_0_4,
                i_inv_0_5,
                i_inv_1_0,
                i_inv_1_1,
                i_inv_1_2,
                i_inv_1_3,
                i_inv_1_4,
                i_inv_1_5,
                i_inv_2_0,
                i_inv_2_1,
                i_inv_2_2,
                i_inv_2_3,
                i_inv_2_4,
                i_inv_2_5,
                i_inv_3_0,
                i_inv_3_1,
                i_inv_3_2,
                i_inv_3_3,
                i_inv_3_4,
                i_inv_3_5,
                i_inv_4_0,
                i_inv_4_1,
                i_inv_4_2,
                i_inv_4_3,
                i_inv_4_4,
                i_inv_4_5,
                i_inv_5_0,
                i_inv_5_1,
                i_inv_5_2,
                i_inv_5_3,
                i_inv_5_4,
                i_inv_5_5,
                k_rp_0,
                k_rp_1,
                k_rp_2,
                k_xp_0_0,
                k_xp_0_1,
                k_xp_0_2,
                k_xp_1_0,
                k_xp_1_1,
                k_xp_1_2,
                k_xp_2_0,
                k_xp_2_1,
                k_xp_2_2,
            ]
        }
    }
    /// The arguments of the planar tracking law: the state, the desired state and feed-forward,
    /// the inverse inertia and the gains.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct PlanarArgs {
        /// The state `(Q, P)`: pose in the plane, body momentum `(π, p₁, p₂)`.
        ///
        /// `SE2Cotangent`: the configuration's storage, then the momentum coordinates. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub x: [f64; 7],
        /// The desired pose `Q_d`.
        ///
        /// `SE2`: `[cos θ, sin θ, x₁, x₂]`. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub q_d: [f64; 4],
        /// The desired momentum `P_d`.
        ///
        /// `Momentum < 3>`: coordinates.
        pub p_d: [f64; 3],
        /// The feed-forward wrench `W_d = Ṗ_d - ad*_{U_d} P_d` (yaw moment, surge and sway force).
        ///
        /// `Momentum < 3>`: coordinates.
        pub w_d: [f64; 3],
        /// Inverse inertia `𝕀⁻¹` (yaw first; symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub i_inv: [[f64; 3]; 3],
        /// Heading stiffness `k^R_p` (positive).
        ///
        /// `Scalar`: a scalar.
        pub k_rp: f64,
        /// Heading damping `k^R_d` (positive).
        ///
        /// `Scalar`: a scalar.
        pub k_rd: f64,
        /// Position stiffness `K^x_p` (symmetric positive definite).
        ///
        /// `Matrix2`: row-major.
        pub k_xp: [[f64; 2]; 2],
        /// Position damping `K^x_d` (symmetric positive definite).
        ///
        /// `Matrix2`: row-major.
        pub k_xd: [[f64; 2]; 2],
    }
    impl PlanarArgs {
        /// The number of stored entries.
        pub const LEN: usize = 36;
        /// The arguments from their entries in storage order (the fields in order, each
        /// flattened row-major).
        #[must_use]
        #[allow(
            clippy::too_many_lines,
            clippy::similar_names,
            clippy::many_single_char_names
        )]
        pub const fn from_storage(s: &[f64; 36]) -> Self {
            let [x_0, x_1, x_2, x_3, x_4, x_5, x_6, q_d_0, q_d_1, q_d_2, q_d_3, p_d_0,
            p_d_1, p_d_2, w_d_0, w_d_1, w_d_2, i_inv_0_0, i_inv_0_1, i_inv_0_2,
            i_inv_1_0, i_inv_1_1, i_inv_1_2, i_inv_2_0, i_inv_2_1, i_inv_2_2, k_rp, k_rd,
            k_xp_0_0, k_xp_0_1, k_xp_1_0, k_xp_1_1, k_xd_0_0, k_xd_0_1, k_xd_1_0,
            k_xd_1_1] = *s;
            Self {
                x: [x_0, x_1, x_2, x_3, x_4, x_5, x_6],
                q_d: [q_d_0, q_d_1, q_d_2, q_d_3],
                p_d: [p_d_0, p_d_1, p_d_2],
                w_d: [w_d_0, w_d_1, w_d_2],
                i_inv: [
                    [i_inv_0_0, i_inv_0_1, i_inv_0_2],
                    [i_inv_1_0, i_inv_1_1, i_inv_1_2],
                    [i_inv_2_0, i_inv_2_1, i_inv_2_2],
                ],
                k_rp,
                k_rd,
                k_xp: [[k_xp_0_0, k_xp_0_1], [k_xp_1_0, k_xp_1_1]],
                k_xd: [[k_xd_0_0, k_xd_0_1], [k_xd_1_0, k_xd_1_1]],
            }
        }
        /// The entries in storage order.
        #[must_use]
        #[allow(
            clippy::too_many_lines,
            clippy::similar_names,
            clippy::many_single_char_names
        )]
        pub const fn to_storage(&self) -> [f64; 36] {
            let Self {
                x: [x_0,
                x_1,
                x_2,
                x_3,
                x_4,
                x_5,
                x_6,
                ],
                q_d: [q_d_0,
                q_d_1,
                q_d_2,
                q_d_3,
                ],
                p_d: [p_d_0,
                p_d_1,
                p_d_2,
                ],
                w_d: [w_d_0,
                w_d_1,
                w_d_2,
                ],
                i_inv: [[i_inv_0_0,
                i_inv_0_1,
                i_inv_0_2,
                ],
                [i_inv_1_0,
                i_inv_1_1,
                i_inv_1_2,
                ],
                [i_inv_2_0,
                i_inv_2_1,
                i_inv_2_2,
                ],
                ],
                k_rp,
                k_rd,
                k_xp: [[k_xp_0_0,
                k_xp_0_1,
                ],
                [k_xp_1_0,
                k_xp_1_1,
                ],
                ],
                k_xd: [[k_xd_0_0,
                k_xd_0_1,
                ],
                [k_xd_1_0,
                k_xd_1_1,
                ],
                ],
            } = *self;
            [
                x_0,
                x_1,
                x_2,
                x_3,
                x_4,
                x_5,
                x_6,
                q_d_0,
                q_d_1,
                q_d_2,
                q_d_3,
                p_d_0,
                p_d_1,
                p_d_2,
                w_d_0,
                w_d_1,
                w_d_2,
                i_inv_0_0,
                i_inv_0_1,
                i_inv_0_2,
                i_inv_1_0,
                i_inv_1_1,
                i_inv_1_2,
                i_inv_2_0,
                i_inv_2_1,
                i_inv_2_2,
                k_rp,
                k_rd,
                k_xp_0_0,
                k_xp_0_1,
                k_xp_1_0,
                k_xp_1_1,
                k_xd_0_0,
                k_xd_0_1,
                k_xd_1_0,
                k_xd_1_1,
            ]
        }
    }
    /// The tracking law `u = (τ, f)` (`eq:tau_input`, `eq:f_input`; the coordinate-free form of `docs/math.md`, section 6) of the equivariant error (`eq:err_def`), with `R_E = R(q ⊗ q_d⁻¹)` from the quaternion product and the shaped wrench taken in the inertial frame.
    ///
    /// Arguments: [`TrackingArgs`].
    ///
    /// Operations: 470 (226 additions and subtractions, 244 multiplications, 0 divisions, 0 negations, 0 function calls).
    #[inline]
    #[must_use]
    pub fn control_law(args: &TrackingArgs) -> [f64; 6] {
        control_law_positional(
            &args.q,
            &args.x,
            &args.pi,
            &args.p,
            &args.q_d,
            &args.x_d,
            &args.pi_d,
            &args.p_d,
            &args.tau_d,
            &args.f_d,
            &args.i_inv,
            &args.k_rp,
            &args.k_rd,
            &args.k_xp,
            &args.k_xd,
        )
    }
    /// [`control_law`] with each field of [`TrackingArgs`] as its own argument, in order.
    #[inline]
    #[must_use]
    #[allow(clippy::similar_names, clippy::unreadable_literal, clippy::too_many_lines)]
    #[allow(clippy::too_many_arguments)]
    pub fn control_law_positional(
        q: &[f64; 4],
        x: &[f64; 3],
        pi: &[f64; 3],
        p: &[f64; 3],
        q_d: &[f64; 4],
        x_d: &[f64; 3],
        pi_d: &[f64; 3],
        p_d: &[f64; 3],
        tau_d: &[f64; 3],
        f_d: &[f64; 3],
        i_inv: &[[f64; 6]; 6],
        k_rp: &[f64; 3],
        k_rd: &[[f64; 3]; 3],
        k_xp: &[[f64; 3]; 3],
        k_xd: &[[f64; 3]; 3],
    ) -> [f64; 6] {
        let [q_0, q_1, q_2, q_3] = *q;
        let [x_0, x_1, x_2] = *x;
        let [pi_0, pi_1, pi_2] = *pi;
        let [p_0, p_1, p_2] = *p;
        let [q_d_0, q_d_1, q_d_2, q_d_3] = *q_d;
        let [x_d_0, x_d_1, x_d_2] = *x_d;
        let [pi_d_0, pi_d_1, pi_d_2] = *pi_d;
        let [p_d_0, p_d_1, p_d_2] = *p_d;
        let [tau_d_0, tau_d_1, tau_d_2] = *tau_d;
        let [f_d_0, f_d_1, f_d_2] = *f_d;
        let [[i_inv_0_0, i_inv_0_1, i_inv_0_2, i_inv_0_3, i_inv_0_4, i_inv_0_5],
        [i_inv_1_0, i_inv_1_1, i_inv_1_2, i_inv_1_3, i_inv_1_4, i_inv_1_5], [i_inv_2_0,
        i_inv_2_1, i_inv_2_2, i_inv_2_3, i_inv_2_4, i_inv_2_5], [i_inv_3_0, i_inv_3_1,
        i_inv_3_2, i_inv_3_3, i_inv_3_4, i_inv_3_5], [i_inv_4_0, i_inv_4_1, i_inv_4_2,
        i_inv_4_3, i_inv_4_4, i_inv_4_5], [i_inv_5_0, i_inv_5_1, i_inv_5_2, i_inv_5_3,
        i_inv_5_4, i_inv_5_5]] = *i_inv;
        let [k_rp_0, k_rp_1, k_rp_2] = *k_rp;
        let [[k_rd_0_0, k_rd_0_1, k_rd_0_2], [k_rd_1_0, k_rd_1_1, k_rd_1_2], [k_rd_2_0,
        k_rd_2_1, k_rd_2_2]] = *k_rd;
        let [[k_xp_0_0, k_xp_0_1, k_xp_0_2], [k_xp_1_0, k_xp_1_1, k_xp_1_2], [k_xp_2_0,
        k_xp_2_1, k_xp_2_2]] = *k_xp;
        let [[k_xd_0_0, k_xd_0_1, k_xd_0_2], [k_xd_1_0, k_xd_1_1, k_xd_1_2], [k_xd_2_0,
        k_xd_2_1, k_xd_2_2]] = *k_xd;
        let t99 = q_d_0 + q_d_0;
        let t100 = q_d_1 + q_d_1;
        let t101 = q_d_2 + q_d_2;
        let t103 = q_d_1 * t100;
        let t104 = q_d_2 * t101;
        let t105 = q_d_0 * t100;
        let t106 = q_d_0 * t101;
        let t107 = q_d_1 * t101;
        let t108 = q_d_3 * t99;
        let t109 = q_d_3 * t100;
        let t110 = q_d_3 * t101;
        let t111 = 1.0 - q_d_0 * t99;
        let t113 = 1.0 - (t103 + t104);
        let t114 = t105 - t110;
        let t115 = t106 + t109;
        let t116 = t105 + t110;
        let t117 = t111 - t104;
        let t118 = t107 - t108;
        let t119 = t106 - t109;
        let t120 = t107 + t108;
        let t121 = t111 - t103;
        let t128 = q_3 * q_d_3 + q_0 * q_d_0 + q_1 * q_d_1 + q_2 * q_d_2;
        let t135 = q_0 * q_d_3 - q_3 * q_d_0 - q_1 * q_d_2 + q_2 * q_d_1;
        let t142 = q_1 * q_d_3 - q_3 * q_d_1 - q_2 * q_d_0 + q_0 * q_d_2;
        let t149 = q_2 * q_d_3 - q_3 * q_d_2 - q_0 * q_d_1 + q_1 * q_d_0;
        let t150 = t135 + t135;
        let t151 = t142 + t142;
        let t152 = t149 + t149;
        let t154 = t142 * t151;
        let t155 = t149 * t152;
        let t156 = t135 * t151;
        let t157 = t135 * t152;
        let t158 = t142 * t152;
        let t159 = t128 * t150;
        let t160 = t128 * t151;
        let t161 = t128 * t152;
        let t162 = 1.0 - t135 * t150;
        let t164 = 1.0 - (t154 + t155);
        let t165 = t156 - t161;
        let t166 = t157 + t160;
        let t167 = t156 + t161;
        let t168 = t162 - t155;
        let t169 = t158 - t159;
        let t170 = t157 - t160;
        let t171 = t158 + t159;
        let t172 = t162 - t154;
        let t188 = x_0 - (x_d_0 * t164 + x_d_1 * t165 + x_d_2 * t166);
        let t189 = x_1 - (x_d_0 * t167 + x_d_1 * t168 + x_d_2 * t169);
        let t190 = x_2 - (x_d_0 * t170 + x_d_1 * t171 + x_d_2 * t172);
        let t191 = pi_0 - pi_d_0;
        let t192 = pi_1 - pi_d_1;
        let t193 = pi_2 - pi_d_2;
        let t194 = p_0 - p_d_0;
        let t195 = p_1 - p_d_1;
        let t196 = p_2 - p_d_2;
        let t252 = i_inv_0_0 * t191 + i_inv_0_1 * t192 + i_inv_0_2 * t193
            + i_inv_0_3 * t194 + i_inv_0_4 * t195 + i_inv_0_5 * t196;
        let t254 = i_inv_1_0 * t191 + i_inv_1_1 * t192 + i_inv_1_2 * t193
            + i_inv_1_3 * t194 + i_inv_1_4 * t195 + i_inv_1_5 * t196;
        let t256 = i_inv_2_0 * t191 + i_inv_2_1 * t192 + i_inv_2_2 * t193
            + i_inv_2_3 * t194 + i_inv_2_4 * t195 + i_inv_2_5 * t196;
        let t258 = i_inv_3_0 * t191 + i_inv_3_1 * t192 + i_inv_3_2 * t193
            + i_inv_3_3 * t194 + i_inv_3_4 * t195 + i_inv_3_5 * t196;
        let t260 = i_inv_4_0 * t191 + i_inv_4_1 * t192 + i_inv_4_2 * t193
            + i_inv_4_3 * t194 + i_inv_4_4 * t195 + i_inv_4_5 * t196;
        let t262 = i_inv_5_0 * t191 + i_inv_5_1 * t192 + i_inv_5_2 * t193
            + i_inv_5_3 * t194 + i_inv_5_4 * t195 + i_inv_5_5 * t196;
        let t318 = pi_d_0 * i_inv_0_0 + pi_d_1 * i_inv_0_1 + pi_d_2 * i_inv_0_2
            + p_d_0 * i_inv_0_3 + p_d_1 * i_inv_0_4 + p_d_2 * i_inv_0_5;
        let t320 = pi_d_0 * i_inv_1_0 + pi_d_1 * i_inv_1_1 + pi_d_2 * i_inv_1_2
            + p_d_0 * i_inv_1_3 + p_d_1 * i_inv_1_4 + p_d_2 * i_inv_1_5;
        let t322 = pi_d_0 * i_inv_2_0 + pi_d_1 * i_inv_2_1 + pi_d_2 * i_inv_2_2
            + p_d_0 * i_inv_2_3 + p_d_1 * i_inv_2_4 + p_d_2 * i_inv_2_5;
        let t324 = pi_d_0 * i_inv_3_0 + pi_d_1 * i_inv_3_1 + pi_d_2 * i_inv_3_2
            + p_d_0 * i_inv_3_3 + p_d_1 * i_inv_3_4 + p_d_2 * i_inv_3_5;
        let t326 = pi_d_0 * i_inv_4_0 + pi_d_1 * i_inv_4_1 + pi_d_2 * i_inv_4_2
            + p_d_0 * i_inv_4_3 + p_d_1 * i_inv_4_4 + p_d_2 * i_inv_4_5;
        let t328 = pi_d_0 * i_inv_5_0 + pi_d_1 * i_inv_5_1 + pi_d_2 * i_inv_5_2
            + p_d_0 * i_inv_5_3 + p_d_1 * i_inv_5_4 + p_d_2 * i_inv_5_5;
        let t339 = t113 * t252 + t114 * t254 + t115 * t256;
        let t341 = t116 * t252 + t117 * t254 + t118 * t256;
        let t343 = t119 * t252 + t120 * t254 + t121 * t256;
        let t368 = x_d_1 * t343 - x_d_2 * t341
            + (t113 * t258 + t114 * t260 + t115 * t262);
        let t369 = x_d_2 * t339 - x_d_0 * t343
            + (t116 * t258 + t117 * t260 + t118 * t262);
        let t370 = x_d_0 * t341 - x_d_1 * t339
            + (t119 * t258 + t120 * t260 + t121 * t262);
        let t424 = k_xp_0_0 * t188 + k_xp_0_1 * t189 + k_xp_0_2 * t190;
        let t426 = k_xp_1_0 * t188 + k_xp_1_1 * t189 + k_xp_1_2 * t190;
        let t428 = k_xp_2_0 * t188 + k_xp_2_1 * t189 + k_xp_2_2 * t190;
        let t447 = k_xd_0_0 * t368 + k_xd_0_1 * t369 + k_xd_0_2 * t370
            + (t170 * t428 + (t164 * t424 + t167 * t426));
        let t448 = k_xd_1_0 * t368 + k_xd_1_1 * t369 + k_xd_1_2 * t370
            + (t171 * t428 + (t165 * t424 + t168 * t426));
        let t449 = k_xd_2_0 * t368 + k_xd_2_1 * t369 + k_xd_2_2 * t370
            + (t172 * t428 + (t166 * t424 + t169 * t426));
        let t459 = k_rd_0_0 * t339 + k_rd_0_1 * t341 + k_rd_0_2 * t343
            + 0.5 * (k_rp_2 * t171 - k_rp_1 * t169) - (x_d_1 * t449 - x_d_2 * t448);
        let t460 = k_rd_1_0 * t339 + k_rd_1_1 * t341 + k_rd_1_2 * t343
            + 0.5 * (k_rp_0 * t166 - k_rp_2 * t170) - (x_d_2 * t447 - x_d_0 * t449);
        let t461 = k_rd_2_0 * t339 + k_rd_2_1 * t341 + k_rd_2_2 * t343
            + 0.5 * (k_rp_1 * t167 - k_rp_0 * t165) - (x_d_0 * t448 - x_d_1 * t447);
        [
            tau_d_0 - (t192 * t322 - t193 * t320 + (t195 * t328 - t196 * t326))
                - (pi_d_1 * t256 - pi_d_2 * t254 + (p_d_1 * t262 - p_d_2 * t260))
                - (t119 * t461 + (t113 * t459 + t116 * t460)),
            tau_d_1 - (t193 * t318 - t191 * t322 + (t196 * t324 - t194 * t328))
                - (pi_d_2 * t252 - pi_d_0 * t256 + (p_d_2 * t258 - p_d_0 * t262))
                - (t120 * t461 + (t114 * t459 + t117 * t460)),
            tau_d_2 - (t191 * t320 - t192 * t318 + (t194 * t326 - t195 * t324))
                - (pi_d_0 * t254 - pi_d_1 * t252 + (p_d_0 * t260 - p_d_1 * t258))
                - (t121 * t461 + (t115 * t459 + t118 * t460)),
            f_d_0 - (t195 * t322 - t196 * t320) - (p_d_1 * t256 - p_d_2 * t254)
                - (t119 * t449 + (t113 * t447 + t116 * t448)),
            f_d_1 - (t196 * t318 - t194 * t322) - (p_d_2 * t252 - p_d_0 * t256)
                - (t120 * t449 + (t114 * t447 + t117 * t448)),
            f_d_2 - (t194 * t320 - t195 * t318) - (p_d_0 * t254 - p_d_1 * t252)
                - (t121 * t449 + (t115 * t447 + t118 * t448)),
        ]
    }
    /// The tracking law `u = (τ, f)` (`eq:tau_input`, `eq:f_input`) and its 6x12 Jacobian with respect to `(δθ, x, π, p)`, the rotation perturbed on the right, `R exp(δθ^×)`, traced from the form with body-frame gains. The Jacobian's columns are 0-2: `q` (tangent, right perturbation), 3-5: `x`, 6-8: `pi`, 9-11: `p` (`12` in all). The value is recomposed from the Jacobian about the expansion point: it is affine in those arguments.
    ///
    /// Arguments: [`TrackingArgs`].
    ///
    /// Operations: 1345 (619 additions and subtractions, 699 multiplications, 0 divisions, 27 negations, 0 function calls).
    #[inline]
    #[must_use]
    pub fn control_law_jacobian(args: &TrackingArgs) -> ([f64; 6], [[f64; 12]; 6]) {
        control_law_jacobian_positional(
            &args.q,
            &args.x,
            &args.pi,
            &args.p,
            &args.q_d,
            &args.x_d,
            &args.pi_d,
            &args.p_d,
            &args.tau_d,
            &args.f_d,
            &args.i_inv,
            &args.k_rp,
            &args.k_rd,
            &args.k_xp,
            &args.k_xd,
        )
    }
    /// [`control_law_jacobian`] with each field of [`TrackingArgs`] as its own argument, in order.
    #[inline]
    #[must_use]
    #[allow(clippy::similar_names, clippy::unreadable_literal, clippy::too_many_lines)]
    #[allow(clippy::too_many_arguments)]
    pub fn control_law_jacobian_positional(
        q: &[f64; 4],
        x: &[f64; 3],
        pi: &[f64; 3],
        p: &[f64; 3],
        q_d: &[f64; 4],
        x_d: &[f64; 3],
        pi_d: &[f64; 3],
        p_d: &[f64; 3],
        tau_d: &[f64; 3],
        f_d: &[f64; 3],
        i_inv: &[[f64; 6]; 6],
        k_rp: &[f64; 3],
        k_rd: &[[f64; 3]; 3],
        k_xp: &[[f64; 3]; 3],
        k_xd: &[[f64; 3]; 3],
    ) -> ([f64; 6], [[f64; 12]; 6]) {
        let [q_0, q_1, q_2, q_3] = *q;
        let [x_0, x_1, x_2] = *x;
        let [pi_0, pi_1, pi_2] = *pi;
        let [p_0, p_1, p_2] = *p;
        let [q_d_0, q_d_1, q_d_2, q_d_3] = *q_d;
        let [x_d_0, x_d_1, x_d_2] = *x_d;
        let [pi_d_0, pi_d_1, pi_d_2] = *pi_d;
        let [p_d_0, p_d_1, p_d_2] = *p_d;
        let [tau_d_0, tau_d_1, tau_d_2] = *tau_d;
        let [f_d_0, f_d_1, f_d_2] = *f_d;
        let [[i_inv_0_0, i_inv_0_1, i_inv_0_2, i_inv_0_3, i_inv_0_4, i_inv_0_5],
        [i_inv_1_0, i_inv_1_1, i_inv_1_2, i_inv_1_3, i_inv_1_4, i_inv_1_5], [i_inv_2_0,
        i_inv_2_1, i_inv_2_2, i_inv_2_3, i_inv_2_4, i_inv_2_5], [i_inv_3_0, i_inv_3_1,
        i_inv_3_2, i_inv_3_3, i_inv_3_4, i_inv_3_5], [i_inv_4_0, i_inv_4_1, i_inv_4_2,
        i_inv_4_3, i_inv_4_4, i_inv_4_5], [i_inv_5_0, i_inv_5_1, i_inv_5_2, i_inv_5_3,
        i_inv_5_4, i_inv_5_5]] = *i_inv;
        let [k_rp_0, k_rp_1, k_rp_2] = *k_rp;
        let [[k_rd_0_0, k_rd_0_1, k_rd_0_2], [k_rd_1_0, k_rd_1_1, k_rd_1_2], [k_rd_2_0,
        k_rd_2_1, k_rd_2_2]] = *k_rd;
        let [[k_xp_0_0, k_xp_0_1, k_xp_0_2], [k_xp_1_0, k_xp_1_1, k_xp_1_2], [k_xp_2_0,
        k_xp_2_1, k_xp_2_2]] = *k_xp;
        let [[k_xd_0_0, k_xd_0_1, k_xd_0_2], [k_xd_1_0, k_xd_1_1, k_xd_1_2], [k_xd_2_0,
        k_xd_2_1, k_xd_2_2]] = *k_xd;
        let t98 = q_0 + q_0;
        let t99 = q_1 + q_1;
        let t100 = q_2 + q_2;
        let t102 = q_1 * t99;
        let t103 = q_2 * t100;
        let t104 = q_0 * t99;
        let t105 = q_0 * t100;
        let t106 = q_1 * t100;
        let t107 = q_3 * t98;
        let t108 = q_3 * t99;
        let t109 = q_3 * t100;
        let t111 = 1.0 - q_0 * t98;
        let t112 = t102 + t103;
        let t113 = 1.0 - t112;
        let t114 = t104 - t109;
        let t115 = t105 + t108;
        let t116 = t104 + t109;
        let t117 = t111 - t103;
        let t118 = t106 - t107;
        let t119 = t105 - t108;
        let t120 = t106 + t107;
        let t121 = t111 - t102;
        let t122 = q_d_0 + q_d_0;
        let t123 = q_d_1 + q_d_1;
        let t124 = q_d_2 + q_d_2;
        let t126 = q_d_1 * t123;
        let t127 = q_d_2 * t124;
        let t128 = q_d_0 * t123;
        let t129 = q_d_0 * t124;
        let t130 = q_d_1 * t124;
        let t131 = q_d_3 * t122;
        let t132 = q_d_3 * t123;
        let t133 = q_d_3 * t124;
        let t134 = 1.0 - q_d_0 * t122;
        let t136 = 1.0 - t126 - t127;
        let t137 = t128 - t133;
        let t138 = t129 + t132;
        let t139 = t128 + t133;
        let t140 = t134 - t127;
        let t141 = t130 - t131;
        let t142 = t129 - t132;
        let t143 = t130 + t131;
        let t144 = t134 - t126;
        let t145 = pi_0 - pi_d_0;
        let t146 = pi_1 - pi_d_1;
        let t147 = pi_2 - pi_d_2;
        let t148 = p_0 - p_d_0;
        let t149 = p_1 - p_d_1;
        let t150 = p_2 - p_d_2;
        let t152 = pi_d_0 * i_inv_1_0;
        let t153 = pi_d_0 * i_inv_2_0;
        let t157 = pi_d_1 * i_inv_0_1;
        let t161 = pi_d_1 * i_inv_2_1;
        let t169 = pi_d_2 * i_inv_0_2;
        let t171 = pi_d_2 * i_inv_1_2;
        let t183 = p_d_0 * i_inv_1_3;
        let t185 = p_d_0 * i_inv_2_3;
        let t189 = p_d_0 * i_inv_4_3;
        let t191 = p_d_0 * i_inv_5_3;
        let t193 = p_d_1 * i_inv_0_4;
        let t197 = p_d_1 * i_inv_2_4;
        let t199 = p_d_1 * i_inv_3_4;
        let t203 = p_d_1 * i_inv_5_4;
        let t205 = p_d_2 * i_inv_0_5;
        let t206 = pi_d_0 * i_inv_0_0 + t157 + t169 + p_d_0 * i_inv_0_3 + t193 + t205;
        let t207 = p_d_2 * i_inv_1_5;
        let t208 = t152 + pi_d_1 * i_inv_1_1 + t171 + t183 + p_d_1 * i_inv_1_4 + t207;
        let t210 = t153 + t161 + pi_d_2 * i_inv_2_2 + t185 + t197 + p_d_2 * i_inv_2_5;
        let t211 = p_d_2 * i_inv_3_5;
        let t212 = pi_d_0 * i_inv_3_0 + pi_d_1 * i_inv_3_1 + pi_d_2 * i_inv_3_2
            + p_d_0 * i_inv_3_3 + t199 + t211;
        let t213 = p_d_2 * i_inv_4_5;
        let t214 = pi_d_0 * i_inv_4_0 + pi_d_1 * i_inv_4_1 + pi_d_2 * i_inv_4_2 + t189
            + p_d_1 * i_inv_4_4 + t213;
        let t216 = pi_d_0 * i_inv_5_0 + pi_d_1 * i_inv_5_1 + pi_d_2 * i_inv_5_2 + t191
            + t203 + p_d_2 * i_inv_5_5;
        let t218 = t109 - t104;
        let t219 = t103 - t111;
        let t225 = x_d_2 * t142 + (x_d_0 * t136 + x_d_1 * t139);
        let t231 = x_d_2 * t143 + (x_d_0 * t137 + x_d_1 * t140);
        let t237 = x_d_2 * t144 + (x_d_0 * t138 + x_d_1 * t141);
        let t248 = k_rd_0_0 * t136 + k_rd_0_1 * t139 + k_rd_0_2 * t142;
        let t250 = k_rd_1_0 * t136 + k_rd_1_1 * t139 + k_rd_1_2 * t142;
        let t252 = k_rd_2_0 * t136 + k_rd_2_1 * t139 + k_rd_2_2 * t142;
        let t263 = k_rd_0_0 * t137 + k_rd_0_1 * t140 + k_rd_0_2 * t143;
        let t265 = k_rd_1_0 * t137 + k_rd_1_1 * t140 + k_rd_1_2 * t143;
        let t267 = k_rd_2_0 * t137 + k_rd_2_1 * t140 + k_rd_2_2 * t143;
        let t278 = k_rd_0_0 * t138 + k_rd_0_1 * t141 + k_rd_0_2 * t144;
        let t280 = k_rd_1_0 * t138 + k_rd_1_1 * t141 + k_rd_1_2 * t144;
        let t282 = k_rd_2_0 * t138 + k_rd_2_1 * t141 + k_rd_2_2 * t144;
        let t288 = t142 * t252 + (t136 * t248 + t139 * t250);
        let t294 = t142 * t267 + (t136 * t263 + t139 * t265);
        let t300 = t142 * t282 + (t136 * t278 + t139 * t280);
        let t306 = t143 * t252 + (t137 * t248 + t140 * t250);
        let t312 = t143 * t267 + (t137 * t263 + t140 * t265);
        let t318 = t143 * t282 + (t137 * t278 + t140 * t280);
        let t324 = t144 * t252 + (t138 * t248 + t141 * t250);
        let t330 = t144 * t267 + (t138 * t263 + t141 * t265);
        let t336 = t144 * t282 + (t138 * t278 + t141 * t280);
        let t347 = k_xd_0_0 * t136 + k_xd_0_1 * t139 + k_xd_0_2 * t142;
        let t349 = k_xd_1_0 * t136 + k_xd_1_1 * t139 + k_xd_1_2 * t142;
        let t351 = k_xd_2_0 * t136 + k_xd_2_1 * t139 + k_xd_2_2 * t142;
        let t362 = k_xd_0_0 * t137 + k_xd_0_1 * t140 + k_xd_0_2 * t143;
        let t364 = k_xd_1_0 * t137 + k_xd_1_1 * t140 + k_xd_1_2 * t143;
        let t366 = k_xd_2_0 * t137 + k_xd_2_1 * t140 + k_xd_2_2 * t143;
        let t377 = k_xd_0_0 * t138 + k_xd_0_1 * t141 + k_xd_0_2 * t144;
        let t379 = k_xd_1_0 * t138 + k_xd_1_1 * t141 + k_xd_1_2 * t144;
        let t381 = k_xd_2_0 * t138 + k_xd_2_1 * t141 + k_xd_2_2 * t144;
        let t387 = t142 * t351 + (t136 * t347 + t139 * t349);
        let t393 = t142 * t366 + (t136 * t362 + t139 * t364);
        let t399 = t142 * t381 + (t136 * t377 + t139 * t379);
        let t405 = t143 * t351 + (t137 * t347 + t140 * t349);
        let t411 = t143 * t366 + (t137 * t362 + t140 * t364);
        let t417 = t143 * t381 + (t137 * t377 + t140 * t379);
        let t423 = t144 * t351 + (t138 * t347 + t141 * t349);
        let t429 = t144 * t366 + (t138 * t362 + t141 * t364);
        let t435 = t144 * t381 + (t138 * t377 + t141 * t379);
        let t447 = t115 * t231 + t218 * t237;
        let t450 = t118 * t231 + t219 * t237;
        let t455 = x_0 - t113 * t225 - t114 * t231 - t115 * t237;
        let t458 = x_1 - t116 * t225 - t117 * t231 - t118 * t237;
        let t461 = x_2 - t119 * t225 - t120 * t231 - t121 * t237;
        let t462 = t120 * t237 - t121 * t231;
        let t480 = k_xp_0_0 * t455 + k_xp_0_1 * t458 + k_xp_0_2 * t461;
        let t482 = k_xp_0_2 * t462 - k_xp_0_0 * t447 - k_xp_0_1 * t450;
        let t485 = k_xp_1_0 * t455 + k_xp_1_1 * t458 + k_xp_1_2 * t461;
        let t487 = k_xp_1_2 * t462 - k_xp_1_0 * t447 - k_xp_1_1 * t450;
        let t490 = k_xp_2_0 * t455 + k_xp_2_1 * t458 + k_xp_2_2 * t461;
        let t492 = k_xp_2_2 * t462 - k_xp_2_0 * t447 - k_xp_2_1 * t450;
        let t495 = t116 * t485;
        let t501 = t119 * t492 + (t113 * t482 + t116 * t487);
        let t504 = t115 * t480;
        let t508 = t120 * t490;
        let t525 = t121 * t490
            + (t120 * t492 + (t114 * t482 + (t504 + (t117 * t487 + t118 * t485))));
        let t544 = t121 * t492
            + (t115 * t482 + (t218 * t480 + (t118 * t487 + t219 * t485)));
        let t545 = t544 - t508;
        let t546 = k_rp_0 * t113;
        let t547 = k_rp_1 * t116;
        let t548 = k_rp_2 * t119;
        let t549 = k_rp_0 * t114;
        let t550 = k_rp_0 * t115;
        let t551 = k_rp_1 * t117;
        let t552 = k_rp_1 * t118;
        let t553 = k_rp_2 * t120;
        let t554 = k_rp_2 * t121;
        let t555 = k_rp_0 * t218;
        let t556 = k_rp_1 * t219;
        let t558 = t139 * t547;
        let t567 = t142 * t553;
        let t571 = t142 * t554 + (t136 * t550 + t139 * t552);
        let t581 = t143 * t548 + (t137 * t546 + t140 * t547);
        let t583 = t137 * t550;
        let t586 = t143 * t553;
        let t594 = t141 * t547;
        let t597 = t138 * t550;
        let t604 = t144 * t553 + (t138 * t549 + t141 * t551);
        let t645 = t107 - t106;
        let t646 = t102 - t111;
        let t652 = t225 * t645 + t116 * t237;
        let t654 = t225 * t646 + t119 * t237;
        let t655 = t115 * t225 - t113 * t237;
        let t666 = k_xp_0_0 * t655 - k_xp_0_1 * t652 - k_xp_0_2 * t654;
        let t668 = k_xp_1_0 * t655 - k_xp_1_1 * t652 - k_xp_1_2 * t654;
        let t670 = k_xp_2_0 * t655 - k_xp_2_1 * t652 - k_xp_2_2 * t654;
        let t687 = t490 * t646
            + (t119 * t670 + (t113 * t666 + (t116 * t668 + t485 * t645)));
        let t688 = t687 - t504;
        let t694 = t120 * t670 + (t114 * t666 + t117 * t668);
        let t712 = t121 * t670
            + (t119 * t490 + (t113 * t480 + (t115 * t666 + (t495 + t118 * t668))));
        let t713 = k_rp_1 * t645;
        let t714 = k_rp_2 * t646;
        let t746 = t112 - 1.0;
        let t747 = t108 - t105;
        let t752 = t114 * t225 + t231 * t746;
        let t755 = t120 * t225 + t231 * t747;
        let t756 = t116 * t231 - t117 * t225;
        let t767 = k_xp_0_1 * t756 - k_xp_0_0 * t752 - k_xp_0_2 * t755;
        let t769 = k_xp_1_1 * t756 - k_xp_1_0 * t752 - k_xp_1_2 * t755;
        let t771 = k_xp_2_1 * t756 - k_xp_2_0 * t752 - k_xp_2_2 * t755;
        let t789 = t119 * t771
            + (t508 + (t114 * t480 + (t113 * t767 + (t117 * t485 + t116 * t769))));
        let t804 = t490 * t747
            + (t120 * t771 + (t114 * t767 + (t480 * t746 + t117 * t769)));
        let t805 = t804 - t495;
        let t811 = t121 * t771 + (t115 * t767 + t118 * t769);
        let t812 = k_rp_0 * t746;
        let t813 = k_rp_2 * t747;
        let t850 = k_xp_2_0 * t119 + (k_xp_0_0 * t113 + k_xp_1_0 * t116);
        let t856 = k_xp_2_0 * t120 + (k_xp_0_0 * t114 + k_xp_1_0 * t117);
        let t862 = k_xp_2_0 * t121 + (k_xp_0_0 * t115 + k_xp_1_0 * t118);
        let t865 = t231 * t862 - t237 * t856;
        let t868 = t237 * t850 - t225 * t862;
        let t871 = t225 * t856 - t231 * t850;
        let t880 = k_xp_2_1 * t119 + (k_xp_0_1 * t113 + k_xp_1_1 * t116);
        let t886 = k_xp_2_1 * t120 + (k_xp_0_1 * t114 + k_xp_1_1 * t117);
        let t892 = k_xp_2_1 * t121 + (k_xp_0_1 * t115 + k_xp_1_1 * t118);
        let t895 = t231 * t892 - t237 * t886;
        let t898 = t237 * t880 - t225 * t892;
        let t901 = t225 * t886 - t231 * t880;
        let t910 = k_xp_2_2 * t119 + (k_xp_0_2 * t113 + k_xp_1_2 * t116);
        let t916 = k_xp_2_2 * t120 + (k_xp_0_2 * t114 + k_xp_1_2 * t117);
        let t922 = k_xp_2_2 * t121 + (k_xp_0_2 * t115 + k_xp_1_2 * t118);
        let t925 = t231 * t922 - t237 * t916;
        let t928 = t237 * t910 - t225 * t922;
        let t931 = t225 * t916 - t231 * t910;
        let t942 = i_inv_3_0 + i_inv_2_0 * t231 - i_inv_1_0 * t237;
        let t944 = i_inv_4_0 + i_inv_0_0 * t237 - i_inv_2_0 * t225;
        let t946 = i_inv_5_0 + i_inv_1_0 * t225 - i_inv_0_0 * t231;
        let t957 = t387 * t942 + t393 * t944 + t399 * t946;
        let t959 = t405 * t942 + t411 * t944 + t417 * t946;
        let t961 = t423 * t942 + t429 * t944 + t435 * t946;
        let t995 = pi_d_1 + t300;
        let t999 = t294 - pi_d_2;
        let t1008 = i_inv_2_0 * t995
            + (i_inv_0_0 * t288 + (t237 * t959 + p_d_1 * i_inv_5_0) - t231 * t961
                - p_d_2 * i_inv_4_0 + i_inv_1_0 * t999);
        let t1015 = pi_d_2 + t306;
        let t1026 = t210 + (t153 + (t237 * t957 + p_d_0 * i_inv_5_0)) - p_d_2 * i_inv_3_0
            - i_inv_1_0 * t312 - i_inv_2_0 * t318 - t225 * t961 - i_inv_0_0 * t1015;
        let t1041 = t324 - pi_d_1;
        let t1050 = i_inv_2_0 * t336
            + (i_inv_1_0 * t330 + (t231 * t957 + (t208 + (t152 + p_d_0 * i_inv_4_0))))
            - t225 * t959 - p_d_1 * i_inv_3_0 + i_inv_0_0 * t1041;
        let t1052 = p_d_2 * i_inv_1_0 - p_d_1 * i_inv_2_0 - t957;
        let t1053 = p_d_0 * i_inv_2_0 - p_d_2 * i_inv_0_0 - t959;
        let t1054 = p_d_1 * i_inv_0_0 - p_d_0 * i_inv_1_0 - t961;
        let t1062 = i_inv_3_1 + i_inv_2_1 * t231 - i_inv_1_1 * t237;
        let t1064 = i_inv_4_1 + i_inv_0_1 * t237 - i_inv_2_1 * t225;
        let t1066 = i_inv_5_1 + i_inv_1_1 * t225 - i_inv_0_1 * t231;
        let t1077 = t387 * t1062 + t393 * t1064 + t399 * t1066;
        let t1079 = t405 * t1062 + t411 * t1064 + t417 * t1066;
        let t1081 = t423 * t1062 + t429 * t1064 + t435 * t1066;
        let t1132 = i_inv_2_1 * t300
            + (i_inv_0_1 * t288 + (t237 * t1079 + (t210 + (t161 + p_d_1 * i_inv_5_1))))
            - t231 * t1081 - p_d_2 * i_inv_4_1 + i_inv_1_1 * t999;
        let t1140 = t318 - pi_d_0;
        let t1151 = i_inv_2_1 * t1140
            + (i_inv_1_1 * t312 + (t225 * t1081 + p_d_2 * i_inv_3_1) - t237 * t1077
                - p_d_0 * i_inv_5_1 + i_inv_0_1 * t1015);
        let t1159 = pi_d_0 + t330;
        let t1169 = t206 + (t157 + (t225 * t1079 + p_d_1 * i_inv_3_1))
            - p_d_0 * i_inv_4_1 - i_inv_0_1 * t324 - i_inv_2_1 * t336 - t231 * t1077
            - i_inv_1_1 * t1159;
        let t1170 = p_d_2 * i_inv_1_1 - p_d_1 * i_inv_2_1 - t1077;
        let t1171 = p_d_0 * i_inv_2_1 - p_d_2 * i_inv_0_1 - t1079;
        let t1172 = p_d_1 * i_inv_0_1 - p_d_0 * i_inv_1_1 - t1081;
        let t1180 = i_inv_3_2 + i_inv_2_2 * t231 - i_inv_1_2 * t237;
        let t1182 = i_inv_4_2 + i_inv_0_2 * t237 - i_inv_2_2 * t225;
        let t1184 = i_inv_5_2 + i_inv_1_2 * t225 - i_inv_0_2 * t231;
        let t1195 = t387 * t1180 + t393 * t1182 + t399 * t1184;
        let t1197 = t405 * t1180 + t411 * t1182 + t417 * t1184;
        let t1199 = t423 * t1180 + t429 * t1182 + t435 * t1184;
        let t1244 = t208 + (t171 + (t231 * t1199 + p_d_2 * i_inv_4_2))
            - p_d_1 * i_inv_5_2 - i_inv_0_2 * t288 - i_inv_1_2 * t294 - t237 * t1197
            - i_inv_2_2 * t995;
        let t1266 = i_inv_1_2 * t312
            + (i_inv_0_2 * t306 + (t225 * t1199 + (t206 + (t169 + p_d_2 * i_inv_3_2))))
            - t237 * t1195 - p_d_0 * i_inv_5_2 + i_inv_2_2 * t1140;
        let t1285 = i_inv_1_2 * t1159
            + (i_inv_2_2 * t336 + (t231 * t1195 + p_d_0 * i_inv_4_2) - t225 * t1197
                - p_d_1 * i_inv_3_2 + i_inv_0_2 * t1041);
        let t1287 = p_d_2 * i_inv_1_2 - p_d_1 * i_inv_2_2 - t1195;
        let t1288 = p_d_0 * i_inv_2_2 - p_d_2 * i_inv_0_2 - t1197;
        let t1289 = p_d_1 * i_inv_0_2 - p_d_0 * i_inv_1_2 - t1199;
        let t1297 = i_inv_3_3 + i_inv_2_3 * t231 - i_inv_1_3 * t237;
        let t1299 = i_inv_4_3 + i_inv_0_3 * t237 - i_inv_2_3 * t225;
        let t1301 = i_inv_5_3 + i_inv_1_3 * t225 - i_inv_0_3 * t231;
        let t1312 = t387 * t1297 + t393 * t1299 + t399 * t1301;
        let t1314 = t405 * t1297 + t411 * t1299 + t417 * t1301;
        let t1316 = t423 * t1297 + t429 * t1299 + t435 * t1301;
        let t1339 = p_d_1 * i_inv_0_3;
        let t1360 = i_inv_2_3 * t995
            + (i_inv_0_3 * t288 + (t237 * t1314 + p_d_1 * i_inv_5_3) - t231 * t1316
                - p_d_2 * i_inv_4_3 + i_inv_1_3 * t999);
        let t1382 = i_inv_2_3 * (pi_d_0 - t318)
            + (t216 + (t191 + t237 * t1312) - p_d_2 * i_inv_3_3 - i_inv_1_3 * t312
                - t225 * t1316 - i_inv_0_3 * t1015);
        let t1405 = i_inv_1_3 * t1159
            + (i_inv_2_3 * t336 + (t231 * t1312 + (t189 + t214)) - t225 * t1314
                - p_d_1 * i_inv_3_3 + i_inv_0_3 * t1041);
        let t1407 = p_d_2 * i_inv_1_3 - p_d_1 * i_inv_2_3 - t1312;
        let t1408 = t185 + t210 - p_d_2 * i_inv_0_3 - t1314;
        let t1411 = t1316 + (t183 + t208);
        let t1421 = i_inv_3_4 + i_inv_2_4 * t231 - i_inv_1_4 * t237;
        let t1423 = i_inv_4_4 + i_inv_0_4 * t237 - i_inv_2_4 * t225;
        let t1425 = i_inv_5_4 + i_inv_1_4 * t225 - i_inv_0_4 * t231;
        let t1436 = t387 * t1421 + t393 * t1423 + t399 * t1425;
        let t1438 = t405 * t1421 + t411 * t1423 + t417 * t1425;
        let t1440 = t423 * t1421 + t429 * t1423 + t435 * t1425;
        let t1460 = p_d_2 * i_inv_1_4;
        let t1489 = i_inv_2_4 * t995
            + (i_inv_0_4 * t288 + (t237 * t1438 + (t203 + t216)) - t231 * t1440
                - p_d_2 * i_inv_4_4 + i_inv_1_4 * t999);
        let t1507 = i_inv_2_4 * t1140
            + (i_inv_1_4 * t312 + (t225 * t1440 + p_d_2 * i_inv_3_4) - t237 * t1436
                - p_d_0 * i_inv_5_4 + i_inv_0_4 * t1015);
        let t1529 = i_inv_0_4 * (pi_d_1 - t324)
            + (t212 + (t199 + t225 * t1438) - p_d_0 * i_inv_4_4 - i_inv_2_4 * t336
                - t231 * t1436 - i_inv_1_4 * t1159);
        let t1532 = t1436 + (t197 + t210);
        let t1535 = p_d_0 * i_inv_2_4 - p_d_2 * i_inv_0_4 - t1438;
        let t1536 = t193 + t206 - p_d_0 * i_inv_1_4 - t1440;
        let t1544 = i_inv_3_5 + i_inv_2_5 * t231 - i_inv_1_5 * t237;
        let t1546 = i_inv_4_5 + i_inv_0_5 * t237 - i_inv_2_5 * t225;
        let t1548 = i_inv_5_5 + i_inv_1_5 * t225 - i_inv_0_5 * t231;
        let t1559 = t387 * t1544 + t393 * t1546 + t399 * t1548;
        let t1561 = t405 * t1544 + t411 * t1546 + t417 * t1548;
        let t1563 = t423 * t1544 + t429 * t1546 + t435 * t1548;
        let t1584 = p_d_0 * i_inv_2_5;
        let t1611 = i_inv_1_5 * (pi_d_2 - t294)
            + (t214 + (t213 + t231 * t1563) - p_d_1 * i_inv_5_5 - i_inv_0_5 * t288
                - t237 * t1561 - i_inv_2_5 * t995);
        let t1633 = i_inv_2_5 * t1140
            + (i_inv_1_5 * t312 + (t225 * t1563 + (t211 + t212)) - t237 * t1559
                - p_d_0 * i_inv_5_5 + i_inv_0_5 * t1015);
        let t1652 = i_inv_1_5 * t1159
            + (i_inv_2_5 * t336 + (t231 * t1559 + p_d_0 * i_inv_4_5) - t225 * t1561
                - p_d_1 * i_inv_3_5 + i_inv_0_5 * t1041);
        let t1654 = t207 + t208 - p_d_1 * i_inv_2_5 - t1559;
        let t1657 = t1561 + (t205 + t206);
        let t1660 = p_d_1 * i_inv_0_5 - p_d_0 * i_inv_1_5 - t1563;
        (
            [
                tau_d_0 - 0.5 * (t604 - t143 * t554 - t583 - t140 * t552) + t455 * t865
                    + t458 * t895 + t461 * t925 - t145 * t1008 - t146 * t1132
                    + t147 * t1244 - t148 * t1360 - t149 * t1489 + t150 * t1611,
                tau_d_1 - 0.5 * (t571 - t144 * t548 - t138 * t546 - t594) + t455 * t868
                    + t458 * t898 + t461 * t928 + t145 * t1026 - t146 * t1151
                    - t147 * t1266 + t148 * t1382 - t149 * t1507 - t150 * t1633,
                tau_d_2 - 0.5 * (t581 - t567 - t136 * t549 - t139 * t551) + t455 * t871
                    + t458 * t901 + t461 * t931 - t145 * t1050 + t146 * t1169
                    - t147 * t1285 - t148 * t1405 + t149 * t1529 - t150 * t1652,
                f_d_0 - t455 * t850 - t458 * t880 - t461 * t910 + t145 * t1052
                    + t146 * t1170 + t147 * t1287 + t148 * t1407 - t149 * (t1532 - t1460)
                    + t150 * t1654,
                f_d_1 - t455 * t856 - t458 * t886 - t461 * t916 + t145 * t1053
                    + t146 * t1171 + t147 * t1288 + t148 * t1408 + t149 * t1535
                    - t150 * (t1657 - t1584),
                f_d_2 - t455 * t862 - t458 * t892 - t461 * t922 + t145 * t1054
                    + t146 * t1172 + t147 * t1289 - t148 * (t1411 - t1339) + t149 * t1536
                    + t150 * t1660,
            ],
            [
                [
                    t231 * t545 - t237 * t525
                        - 0.5
                            * (t144 * t554 + (t597 + (t586 + t141 * t552)) - t137 * t555
                                - t140 * t556),
                    0.5 * t581 + t231 * t712 - t237 * t694,
                    t231 * t811 - t237 * t805 - 0.5 * (t138 * t812 + t144 * t813 - t594),
                    t865,
                    t895,
                    t925,
                    -t1008,
                    -t1132,
                    t1244,
                    -t1360,
                    -t1489,
                    t1611,
                ],
                [
                    t237 * t501 - t225 * t545 - 0.5 * (t136 * t555 + t139 * t556 - t567),
                    t237 * t688 - t225 * t712
                        - 0.5
                            * (t142 * t548 + (t136 * t546 + (t558 + t597)) - t144 * t714
                                - t141 * t713),
                    0.5 * t604 + t237 * t789 - t225 * t811,
                    t868,
                    t898,
                    t928,
                    t1026,
                    -t1151,
                    -t1266,
                    t1382,
                    -t1507,
                    -t1633,
                ],
                [
                    0.5 * t571 + t225 * t525 - t231 * t501,
                    t225 * t694 - t231 * t688 - 0.5 * (t140 * t713 + t143 * t714 - t583),
                    t225 * t805 - t231 * t789
                        - 0.5
                            * (t586 + (t137 * t549 + (t558 + t140 * t551)) - t142 * t813
                                - t136 * t812),
                    t871,
                    t901,
                    t931,
                    -t1050,
                    t1169,
                    -t1285,
                    -t1405,
                    t1529,
                    -t1652,
                ],
                [
                    -t501,
                    t504 - t687,
                    -t789,
                    -t850,
                    -t880,
                    -t910,
                    t1052,
                    t1170,
                    t1287,
                    t1407,
                    t1460 - t1532,
                    t1654,
                ],
                [
                    -t525,
                    -t694,
                    t495 - t804,
                    -t856,
                    -t886,
                    -t916,
                    t1053,
                    t1171,
                    t1288,
                    t1408,
                    t1535,
                    t1584 - t1657,
                ],
                [
                    t508 - t544,
                    -t712,
                    -t811,
                    -t862,
                    -t892,
                    -t922,
                    t1054,
                    t1172,
                    t1289,
                    t1339 - t1411,
                    t1536,
                    t1660,
                ],
            ],
        )
    }
    /// The Lyapunov function `L_E = H_E + ½ tr(K^R_p (I - R_E)) + ½ x_Eᵀ K^x_p x_E` (the theorem's proof, with the halves of the corrected form; `eq:error_hamiltonian`), evaluated as a sum of squares.
    ///
    /// Arguments: [`LyapunovArgs`].
    ///
    /// Operations: 202 (100 additions and subtractions, 102 multiplications, 0 divisions, 0 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(clippy::similar_names, clippy::unreadable_literal, clippy::too_many_lines)]
    pub fn lyapunov(args: &LyapunovArgs) -> f64 {
        let LyapunovArgs {
            q: [q_0,
            q_1,
            q_2,
            q_3,
            ],
            x: [x_0,
            x_1,
            x_2,
            ],
            pi: [pi_0,
            pi_1,
            pi_2,
            ],
            p: [p_0,
            p_1,
            p_2,
            ],
            q_d: [q_d_0,
            q_d_1,
            q_d_2,
            q_d_3,
            ],
            x_d: [x_d_0,
            x_d_1,
            x_d_2,
            ],
            pi_d: [pi_d_0,
            pi_d_1,
            pi_d_2,
            ],
            p_d: [p_d_0,
            p_d_1,
            p_d_2,
            ],
            i_inv: [[i_inv_0_0,
            i_inv_0_1,
            i_inv_0_2,
            i_inv_0_3,
            i_inv_0_4,
            i_inv_0_5,
            ],
            [i_inv_1_0,
            i_inv_1_1,
            i_inv_1_2,
            i_inv_1_3,
            i_inv_1_4,
            i_inv_1_5,
            ],
            [i_inv_2_0,
            i_inv_2_1,
            i_inv_2_2,
            i_inv_2_3,
            i_inv_2_4,
            i_inv_2_5,
            ],
            [i_inv_3_0,
            i_inv_3_1,
            i_inv_3_2,
            i_inv_3_3,
            i_inv_3_4,
            i_inv_3_5,
            ],
            [i_inv_4_0,
            i_inv_4_1,
            i_inv_4_2,
            i_inv_4_3,
            i_inv_4_4,
            i_inv_4_5,
            ],
            [i_inv_5_0,
            i_inv_5_1,
            i_inv_5_2,
            i_inv_5_3,
            i_inv_5_4,
            i_inv_5_5,
            ],
            ],
            k_rp: [k_rp_0,
            k_rp_1,
            k_rp_2,
            ],
            k_xp: [[k_xp_0_0,
            k_xp_0_1,
            k_xp_0_2,
            ],
            [k_xp_1_0,
            k_xp_1_1,
            k_xp_1_2,
            ],
            [k_xp_2_0,
            k_xp_2_1,
            k_xp_2_2,
            ],
            ],
        } = *args;
        let t81 = q_3 * q_d_3 + q_0 * q_d_0 + q_1 * q_d_1 + q_2 * q_d_2;
        let t88 = q_0 * q_d_3 - q_3 * q_d_0 - q_1 * q_d_2 + q_2 * q_d_1;
        let t95 = q_1 * q_d_3 - q_3 * q_d_1 - q_2 * q_d_0 + q_0 * q_d_2;
        let t102 = q_2 * q_d_3 - q_3 * q_d_2 - q_0 * q_d_1 + q_1 * q_d_0;
        let t103 = t88 + t88;
        let t104 = t95 + t95;
        let t105 = t102 + t102;
        let t107 = t95 * t104;
        let t108 = t102 * t105;
        let t109 = t88 * t104;
        let t110 = t88 * t105;
        let t111 = t95 * t105;
        let t112 = t81 * t103;
        let t113 = t81 * t104;
        let t114 = t81 * t105;
        let t115 = 1.0 - t88 * t103;
        let t118 = 1.0 - t107 - t108;
        let t120 = t110 + t113;
        let t121 = t109 + t114;
        let t122 = t115 - t108;
        let t125 = t111 + t112;
        let t126 = t115 - t107;
        let t144 = x_0 - x_d_0 * t118 - x_d_1 * (t109 - t114) - x_d_2 * t120;
        let t147 = x_1 - x_d_0 * t121 - x_d_1 * t122 - x_d_2 * (t111 - t112);
        let t150 = x_2 - x_d_0 * (t110 - t113) - x_d_1 * t125 - x_d_2 * t126;
        let t151 = pi_0 - pi_d_0;
        let t152 = pi_1 - pi_d_1;
        let t153 = pi_2 - pi_d_2;
        let t154 = p_0 - p_d_0;
        let t155 = p_1 - p_d_1;
        let t156 = p_2 - p_d_2;
        let t236 = 1.0 - t118;
        let t237 = t113 - t110;
        let t238 = t114 - t109;
        let t239 = 1.0 - t122;
        let t240 = t112 - t111;
        let t241 = 1.0 - t126;
        (k_rp_1 * (t239 * t239 + (t238 * t238 + t125 * t125))
            + (k_rp_0 * (t121 * t121 + (t236 * t236 + t237 * t237))
                + k_rp_2 * (t240 * t240 + (t120 * t120 + t241 * t241)))) * 0.25
            + 0.5
                * (t151
                    * (i_inv_0_0 * t151 + i_inv_0_1 * t152 + i_inv_0_2 * t153
                        + i_inv_0_3 * t154 + i_inv_0_4 * t155 + i_inv_0_5 * t156)
                    + t152
                        * (i_inv_1_0 * t151 + i_inv_1_1 * t152 + i_inv_1_2 * t153
                            + i_inv_1_3 * t154 + i_inv_1_4 * t155 + i_inv_1_5 * t156)
                    + t153
                        * (i_inv_2_0 * t151 + i_inv_2_1 * t152 + i_inv_2_2 * t153
                            + i_inv_2_3 * t154 + i_inv_2_4 * t155 + i_inv_2_5 * t156)
                    + t154
                        * (i_inv_3_0 * t151 + i_inv_3_1 * t152 + i_inv_3_2 * t153
                            + i_inv_3_3 * t154 + i_inv_3_4 * t155 + i_inv_3_5 * t156)
                    + t155
                        * (i_inv_4_0 * t151 + i_inv_4_1 * t152 + i_inv_4_2 * t153
                            + i_inv_4_3 * t154 + i_inv_4_4 * t155 + i_inv_4_5 * t156)
                    + t156
                        * (i_inv_5_0 * t151 + i_inv_5_1 * t152 + i_inv_5_2 * t153
                            + i_inv_5_3 * t154 + i_inv_5_4 * t155 + i_inv_5_5 * t156)
                    + (t147 * (k_xp_1_0 * t144 + k_xp_1_1 * t147 + k_xp_1_2 * t150)
                        + (t144 * (k_xp_0_0 * t144 + k_xp_0_1 * t147 + k_xp_0_2 * t150)
                            + t150
                                * (k_xp_2_0 * t144 + k_xp_2_1 * t147 + k_xp_2_2 * t150))))
    }
    /// The Lyapunov function `L_E` and its gradient with respect to `(δθ, x, π, p)` (right perturbation of `R`). The Jacobian's columns are 0-2: `q` (tangent, right perturbation), 3-5: `x`, 6-8: `pi`, 9-11: `p` (`12` in all). The value is the primal part of the form the Jacobian is traced from.
    ///
    /// Arguments: [`LyapunovArgs`].
    ///
    /// Operations: 632 (297 additions and subtractions, 335 multiplications, 0 divisions, 0 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(clippy::similar_names, clippy::unreadable_literal, clippy::too_many_lines)]
    pub fn lyapunov_gradient(args: &LyapunovArgs) -> (f64, [f64; 12]) {
        let LyapunovArgs {
            q: [q_0,
            q_1,
            q_2,
            q_3,
            ],
            x: [x_0,
            x_1,
            x_2,
            ],
            pi: [pi_0,
            pi_1,
            pi_2,
            ],
            p: [p_0,
            p_1,
            p_2,
            ],
            q_d: [q_d_0,
            q_d_1,
            q_d_2,
            q_d_3,
            ],
            x_d: [x_d_0,
            x_d_1,
            x_d_2,
            ],
            pi_d: [pi_d_0,
            pi_d_1,
            pi_d_2,
            ],
            p_d: [p_d_0,
            p_d_1,
            p_d_2,
            ],
            i_inv: [[i_inv_0_0,
            i_inv_0_1,
            i_inv_0_2,
            i_inv_0_3,
            i_inv_0_4,
            i_inv_0_5,
            ],
            [i_inv_1_0,
            i_inv_1_1,
            i_inv_1_2,
            i_inv_1_3,
            i_inv_1_4,
            i_inv_1_5,
            ],
            [i_inv_2_0,
            i_inv_2_1,
            i_inv_2_2,
            i_inv_2_3,
            i_inv_2_4,
            i_inv_2_5,
            ],
            [i_inv_3_0,
            i_inv_3_1,
            i_inv_3_2,
            i_inv_3_3,
            i_inv_3_4,
            i_inv_3_5,
            ],
            [i_inv_4_0,
            i_inv_4_1,
            i_inv_4_2,
            i_inv_4_3,
            i_inv_4_4,
            i_inv_4_5,
            ],
            [i_inv_5_0,
            i_inv_5_1,
            i_inv_5_2,
            i_inv_5_3,
            i_inv_5_4,
            i_inv_5_5,
            ],
            ],
            k_rp: [k_rp_0,
            k_rp_1,
            k_rp_2,
            ],
            k_xp: [[k_xp_0_0,
            k_xp_0_1,
            k_xp_0_2,
            ],
            [k_xp_1_0,
            k_xp_1_1,
            k_xp_1_2,
            ],
            [k_xp_2_0,
            k_xp_2_1,
            k_xp_2_2,
            ],
            ],
        } = *args;
        let t74 = q_0 + q_0;
        let t75 = q_1 + q_1;
        let t76 = q_2 + q_2;
        let t78 = q_1 * t75;
        let t79 = q_2 * t76;
        let t80 = q_0 * t75;
        let t81 = q_0 * t76;
        let t82 = q_1 * t76;
        let t83 = q_3 * t74;
        let t84 = q_3 * t75;
        let t85 = q_3 * t76;
        let t87 = 1.0 - q_0 * t74;
        let t88 = t78 + t79;
        let t89 = 1.0 - t88;
        let t90 = t80 - t85;
        let t91 = t81 + t84;
        let t92 = t80 + t85;
        let t93 = t87 - t79;
        let t94 = t82 - t83;
        let t95 = t81 - t84;
        let t96 = t82 + t83;
        let t97 = t87 - t78;
        let t98 = q_d_0 + q_d_0;
        let t99 = q_d_1 + q_d_1;
        let t100 = q_d_2 + q_d_2;
        let t102 = q_d_1 * t99;
        let t103 = q_d_2 * t100;
        let t104 = q_d_0 * t99;
        let t105 = q_d_0 * t100;
        let t106 = q_d_1 * t100;
        let t107 = q_d_3 * t98;
        let t108 = q_d_3 * t99;
        let t109 = q_d_3 * t100;
        let t110 = 1.0 - q_d_0 * t98;
        let t113 = 1.0 - t102 - t103;
        let t114 = t104 - t109;
        let t115 = t105 + t108;
        let t116 = t104 + t109;
        let t117 = t110 - t103;
        let t118 = t106 - t107;
        let t119 = t105 - t108;
        let t120 = t106 + t107;
        let t121 = t110 - t102;
        let t122 = pi_0 - pi_d_0;
        let t123 = pi_1 - pi_d_1;
        let t124 = pi_2 - pi_d_2;
        let t125 = p_0 - p_d_0;
        let t126 = p_1 - p_d_1;
        let t127 = p_2 - p_d_2;
        let t128 = i_inv_0_0 * t122;
        let t136 = i_inv_1_1 * t123;
        let t150 = i_inv_2_2 * t124;
        let t164 = i_inv_3_3 * t125;
        let t178 = i_inv_4_4 * t126;
        let t183 = t128 + i_inv_0_1 * t123 + i_inv_0_2 * t124 + i_inv_0_3 * t125
            + i_inv_0_4 * t126 + i_inv_0_5 * t127;
        let t185 = i_inv_1_0 * t122 + t136 + i_inv_1_2 * t124 + i_inv_1_3 * t125
            + i_inv_1_4 * t126 + i_inv_1_5 * t127;
        let t187 = i_inv_2_0 * t122 + i_inv_2_1 * t123 + t150 + i_inv_2_3 * t125
            + i_inv_2_4 * t126 + i_inv_2_5 * t127;
        let t189 = i_inv_3_0 * t122 + i_inv_3_1 * t123 + i_inv_3_2 * t124 + t164
            + i_inv_3_4 * t126 + i_inv_3_5 * t127;
        let t191 = i_inv_4_0 * t122 + i_inv_4_1 * t123 + i_inv_4_2 * t124
            + i_inv_4_3 * t125 + t178 + i_inv_4_5 * t127;
        let t192 = i_inv_5_5 * t127;
        let t193 = i_inv_5_0 * t122 + i_inv_5_1 * t123 + i_inv_5_2 * t124
            + i_inv_5_3 * t125 + i_inv_5_4 * t126 + t192;
        let t208 = t85 - t80;
        let t209 = t79 - t87;
        let t220 = x_d_0 * t113 + x_d_1 * t116 + x_d_2 * t119;
        let t222 = x_d_0 * t114 + x_d_1 * t117 + x_d_2 * t120;
        let t224 = x_d_0 * t115 + x_d_1 * t118 + x_d_2 * t121;
        let t243 = t92 * t113 + t93 * t114 + t94 * t115;
        let t247 = t95 * t113 + t96 * t114 + t97 * t115;
        let t262 = t89 * t116 + t90 * t117 + t91 * t118;
        let t270 = t95 * t116 + t96 * t117 + t97 * t118;
        let t285 = t89 * t119 + t90 * t120 + t91 * t121;
        let t289 = t92 * t119 + t93 * t120 + t94 * t121;
        let t309 = t91 * t222 + t208 * t224;
        let t313 = t94 * t222 + t209 * t224;
        let t317 = t96 * t224 - t97 * t222;
        let t320 = x_0 - t89 * t220 - t90 * t222 - t91 * t224;
        let t323 = x_1 - t92 * t220 - t93 * t222 - t94 * t224;
        let t326 = x_2 - t95 * t220 - t96 * t222 - t97 * t224;
        let t329 = 1.0 - t89 * t113 - t90 * t114 - t91 * t115;
        let t333 = 1.0 - t92 * t116 - t93 * t117 - t94 * t118;
        let t337 = 1.0 - t95 * t119 - t96 * t120 - t97 * t121;
        let t340 = (t91 * t114 + t115 * t208) * t329;
        let t343 = t243 * (t94 * t114 + t115 * t209);
        let t346 = t247 * (t96 * t115 - t97 * t114);
        let t356 = t262 * (t91 * t117 + t118 * t208);
        let t359 = (t94 * t117 + t118 * t209) * t333;
        let t362 = t270 * (t96 * t118 - t97 * t117);
        let t372 = t285 * (t91 * t120 + t121 * t208);
        let t375 = t289 * (t94 * t120 + t121 * t209);
        let t378 = t337 * (t96 * t121 - t97 * t120);
        let t403 = k_xp_0_0 * t320;
        let t413 = k_xp_1_1 * t323;
        let t423 = t403 + k_xp_0_1 * t323 + k_xp_0_2 * t326;
        let t428 = k_xp_1_0 * t320 + t413 + k_xp_1_2 * t326;
        let t431 = k_xp_2_2 * t326;
        let t433 = k_xp_2_0 * t320 + k_xp_2_1 * t323 + t431;
        let t464 = t83 - t82;
        let t465 = t78 - t87;
        let t494 = t91 * t220 - t89 * t224;
        let t496 = t220 * t464 + t92 * t224;
        let t498 = t220 * t465 + t95 * t224;
        let t502 = t329 * (t91 * t113 - t89 * t115);
        let t504 = t243 * (t113 * t464 + t92 * t115);
        let t506 = t247 * (t113 * t465 + t95 * t115);
        let t514 = t262 * (t91 * t116 - t89 * t118);
        let t516 = t333 * (t116 * t464 + t92 * t118);
        let t518 = t270 * (t116 * t465 + t95 * t118);
        let t526 = t285 * (t91 * t119 - t89 * t121);
        let t528 = t289 * (t119 * t464 + t92 * t121);
        let t530 = t337 * (t119 * t465 + t95 * t121);
        let t575 = t88 - 1.0;
        let t576 = t84 - t81;
        let t605 = t90 * t220 + t222 * t575;
        let t607 = t92 * t222 - t93 * t220;
        let t609 = t96 * t220 + t222 * t576;
        let t613 = t329 * (t90 * t113 + t114 * t575);
        let t615 = t243 * (t92 * t114 - t93 * t113);
        let t617 = t247 * (t96 * t113 + t114 * t576);
        let t625 = t262 * (t90 * t116 + t117 * t575);
        let t627 = t333 * (t92 * t117 - t93 * t116);
        let t629 = t270 * (t96 * t116 + t117 * t576);
        let t637 = t285 * (t90 * t119 + t120 * t575);
        let t639 = t289 * (t92 * t120 - t93 * t119);
        let t641 = t337 * (t96 * t119 + t120 * t576);
        (
            0.25
                * (k_rp_1 * (t333 * t333 + (t262 * t262 + t270 * t270))
                    + (k_rp_0 * (t243 * t243 + (t329 * t329 + t247 * t247))
                        + k_rp_2 * (t289 * t289 + (t285 * t285 + t337 * t337))))
                + 0.5
                    * (t122 * t183 + t123 * t185 + t124 * t187 + t125 * t189
                        + t126 * t191 + t127 * t193
                        + (t323 * t428 + (t320 * t423 + t326 * t433))),
            [
                0.25
                    * (k_rp_1 * (t356 + t356 - t359 - t359 - t362 - t362)
                        + (k_rp_0 * (t343 + t343 - t340 - t340 - t346 - t346)
                            + k_rp_2
                                * (t375 + (t375 + (t372 + (t372 + (t378 + t378)))))))
                    + 0.5
                        * (t323 * (k_xp_1_2 * t317 - k_xp_1_0 * t309 - k_xp_1_1 * t313)
                            + (t320
                                * (k_xp_0_2 * t317 - k_xp_0_0 * t309 - k_xp_0_1 * t313)
                                + (t326
                                    * (k_xp_2_2 * t317 - k_xp_2_0 * t309 - k_xp_2_1 * t313)
                                    + t317 * t433) - t309 * t423) - t313 * t428),
                0.25
                    * (k_rp_1 * (t518 + t518 - t514 - t514 - t516 - t516)
                        + (k_rp_0 * (t504 + (t504 + (t502 + (t502 + (t506 + t506)))))
                            + k_rp_2 * (t528 + t528 - t526 - t526 - t530 - t530)))
                    + 0.5
                        * (t323 * (k_xp_1_0 * t494 - k_xp_1_1 * t496 - k_xp_1_2 * t498)
                            + (t423 * t494
                                + (t320
                                    * (k_xp_0_0 * t494 - k_xp_0_1 * t496 - k_xp_0_2 * t498)
                                    + (t326
                                        * (k_xp_2_0 * t494 - k_xp_2_1 * t496 - k_xp_2_2 * t498)
                                        - t433 * t498))) - t428 * t496),
                0.25
                    * (k_rp_1 * (t627 + (t627 + (t625 + (t625 + (t629 + t629)))))
                        + (k_rp_0 * (t617 + t617 - t613 - t613 - t615 - t615)
                            + k_rp_2 * (t637 + t637 - t639 - t639 - t641 - t641)))
                    + 0.5
                        * (t428 * t607
                            + (t323
                                * (k_xp_1_1 * t607 - k_xp_1_0 * t605 - k_xp_1_2 * t609)
                                + (t320
                                    * (k_xp_0_1 * t607 - k_xp_0_0 * t605 - k_xp_0_2 * t609)
                                    + (t326
                                        * (k_xp_2_1 * t607 - k_xp_2_0 * t605 - k_xp_2_2 * t609)
                                        - t433 * t609) - t423 * t605))),
                0.5 * (k_xp_1_0 * t323 + (t423 + (t403 + k_xp_2_0 * t326))),
                0.5 * (t428 + (t413 + (k_xp_0_1 * t320 + k_xp_2_1 * t326))),
                0.5 * (k_xp_1_2 * t323 + (k_xp_0_2 * t320 + (t431 + t433))),
                0.5
                    * (t128 + t183 + i_inv_1_0 * t123 + i_inv_2_0 * t124
                        + i_inv_3_0 * t125 + i_inv_4_0 * t126 + i_inv_5_0 * t127),
                0.5
                    * (t185 + (t136 + i_inv_0_1 * t122) + i_inv_2_1 * t124
                        + i_inv_3_1 * t125 + i_inv_4_1 * t126 + i_inv_5_1 * t127),
                0.5
                    * (t187 + (t150 + (i_inv_0_2 * t122 + i_inv_1_2 * t123))
                        + i_inv_3_2 * t125 + i_inv_4_2 * t126 + i_inv_5_2 * t127),
                0.5
                    * (t189
                        + (t164
                            + (i_inv_0_3 * t122 + i_inv_1_3 * t123 + i_inv_2_3 * t124))
                        + i_inv_4_3 * t126 + i_inv_5_3 * t127),
                0.5
                    * (t191
                        + (t178
                            + (i_inv_0_4 * t122 + i_inv_1_4 * t123 + i_inv_2_4 * t124
                                + i_inv_3_4 * t125)) + i_inv_5_4 * t127),
                0.5
                    * (t193
                        + (t192
                            + (i_inv_0_5 * t122 + i_inv_1_5 * t123 + i_inv_2_5 * t124
                                + i_inv_3_5 * t125 + i_inv_4_5 * t126))),
            ],
        )
    }
    /// The closed-loop vector field `(ω, R v, π̇, ṗ)` of the ideal model (`eq:se3_dynamics`) under the tracking law, at frozen desired state.
    ///
    /// Arguments: [`TrackingArgs`].
    ///
    /// Operations: 610 (294 additions and subtractions, 316 multiplications, 0 divisions, 0 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(clippy::similar_names, clippy::unreadable_literal, clippy::too_many_lines)]
    pub fn closed_loop(args: &TrackingArgs) -> [f64; 12] {
        let TrackingArgs {
            q: [q_0,
            q_1,
            q_2,
            q_3,
            ],
            x: [x_0,
            x_1,
            x_2,
            ],
            pi: [pi_0,
            pi_1,
            pi_2,
            ],
            p: [p_0,
            p_1,
            p_2,
            ],
            q_d: [q_d_0,
            q_d_1,
            q_d_2,
            q_d_3,
            ],
            x_d: [x_d_0,
            x_d_1,
            x_d_2,
            ],
            pi_d: [pi_d_0,
            pi_d_1,
            pi_d_2,
            ],
            p_d: [p_d_0,
            p_d_1,
            p_d_2,
            ],
            tau_d: [tau_d_0,
            tau_d_1,
            tau_d_2,
            ],
            f_d: [f_d_0,
            f_d_1,
            f_d_2,
            ],
            i_inv: [[i_inv_0_0,
            i_inv_0_1,
            i_inv_0_2,
            i_inv_0_3,
            i_inv_0_4,
            i_inv_0_5,
            ],
            [i_inv_1_0,
            i_inv_1_1,
            i_inv_1_2,
            i_inv_1_3,
            i_inv_1_4,
            i_inv_1_5,
            ],
            [i_inv_2_0,
            i_inv_2_1,
            i_inv_2_2,
            i_inv_2_3,
            i_inv_2_4,
            i_inv_2_5,
            ],
            [i_inv_3_0,
            i_inv_3_1,
            i_inv_3_2,
            i_inv_3_3,
            i_inv_3_4,
            i_inv_3_5,
            ],
            [i_inv_4_0,
            i_inv_4_1,
            i_inv_4_2,
            i_inv_4_3,
            i_inv_4_4,
            i_inv_4_5,
            ],
            [i_inv_5_0,
            i_inv_5_1,
            i_inv_5_2,
            i_inv_5_3,
            i_inv_5_4,
            i_inv_5_5,
            ],
            ],
            k_rp: [k_rp_0,
            k_rp_1,
            k_rp_2,
            ],
            k_rd: [[k_rd_0_0,
            k_rd_0_1,
            k_rd_0_2,
            ],
            [k_rd_1_0,
            k_rd_1_1,
            k_rd_1_2,
            ],
            [k_rd_2_0,
            k_rd_2_1,
            k_rd_2_2,
            ],
            ],
            k_xp: [[k_xp_0_0,
            k_xp_0_1,
            k_xp_0_2,
            ],
            [k_xp_1_0,
            k_xp_1_1,
            k_xp_1_2,
            ],
            [k_xp_2_0,
            k_xp_2_1,
            k_xp_2_2,
            ],
            ],
            k_xd: [[k_xd_0_0,
            k_xd_0_1,
            k_xd_0_2,
            ],
            [k_xd_1_0,
            k_xd_1_1,
            k_xd_1_2,
            ],
            [k_xd_2_0,
            k_xd_2_1,
            k_xd_2_2,
            ],
            ],
        } = *args;
        let t98 = q_0 + q_0;
        let t99 = q_1 + q_1;
        let t100 = q_2 + q_2;
        let t102 = q_1 * t99;
        let t103 = q_2 * t100;
        let t104 = q_0 * t99;
        let t105 = q_0 * t100;
        let t106 = q_1 * t100;
        let t107 = q_3 * t98;
        let t108 = q_3 * t99;
        let t109 = q_3 * t100;
        let t111 = 1.0 - q_0 * t98;
        let t122 = q_d_0 + q_d_0;
        let t123 = q_d_1 + q_d_1;
        let t124 = q_d_2 + q_d_2;
        let t126 = q_d_1 * t123;
        let t127 = q_d_2 * t124;
        let t128 = q_d_0 * t123;
        let t129 = q_d_0 * t124;
        let t130 = q_d_1 * t124;
        let t131 = q_d_3 * t122;
        let t132 = q_d_3 * t123;
        let t133 = q_d_3 * t124;
        let t134 = 1.0 - q_d_0 * t122;
        let t136 = 1.0 - (t126 + t127);
        let t137 = t128 - t133;
        let t138 = t129 + t132;
        let t139 = t128 + t133;
        let t140 = t134 - t127;
        let t141 = t130 - t131;
        let t142 = t129 - t132;
        let t143 = t130 + t131;
        let t144 = t134 - t126;
        let t151 = q_3 * q_d_3 + q_0 * q_d_0 + q_1 * q_d_1 + q_2 * q_d_2;
        let t158 = q_0 * q_d_3 - q_3 * q_d_0 - q_1 * q_d_2 + q_2 * q_d_1;
        let t165 = q_1 * q_d_3 - q_3 * q_d_1 - q_2 * q_d_0 + q_0 * q_d_2;
        let t172 = q_2 * q_d_3 - q_3 * q_d_2 - q_0 * q_d_1 + q_1 * q_d_0;
        let t173 = t158 + t158;
        let t174 = t165 + t165;
        let t175 = t172 + t172;
        let t177 = t165 * t174;
        let t178 = t172 * t175;
        let t179 = t158 * t174;
        let t180 = t158 * t175;
        let t181 = t165 * t175;
        let t182 = t151 * t173;
        let t183 = t151 * t174;
        let t184 = t151 * t175;
        let t185 = 1.0 - t158 * t173;
        let t187 = 1.0 - (t177 + t178);
        let t188 = t179 - t184;
        let t189 = t180 + t183;
        let t190 = t179 + t184;
        let t191 = t185 - t178;
        let t192 = t181 - t182;
        let t193 = t180 - t183;
        let t194 = t181 + t182;
        let t195 = t185 - t177;
        let t211 = x_0 - (x_d_0 * t187 + x_d_1 * t188 + x_d_2 * t189);
        let t212 = x_1 - (x_d_0 * t190 + x_d_1 * t191 + x_d_2 * t192);
        let t213 = x_2 - (x_d_0 * t193 + x_d_1 * t194 + x_d_2 * t195);
        let t214 = pi_0 - pi_d_0;
        let t215 = pi_1 - pi_d_1;
        let t216 = pi_2 - pi_d_2;
        let t217 = p_0 - p_d_0;
        let t218 = p_1 - p_d_1;
        let t219 = p_2 - p_d_2;
        let t275 = i_inv_0_0 * t214 + i_inv_0_1 * t215 + i_inv_0_2 * t216
            + i_inv_0_3 * t217 + i_inv_0_4 * t218 + i_inv_0_5 * t219;
        let t277 = i_inv_1_0 * t214 + i_inv_1_1 * t215 + i_inv_1_2 * t216
            + i_inv_1_3 * t217 + i_inv_1_4 * t218 + i_inv_1_5 * t219;
        let t279 = i_inv_2_0 * t214 + i_inv_2_1 * t215 + i_inv_2_2 * t216
            + i_inv_2_3 * t217 + i_inv_2_4 * t218 + i_inv_2_5 * t219;
        let t281 = i_inv_3_0 * t214 + i_inv_3_1 * t215 + i_inv_3_2 * t216
            + i_inv_3_3 * t217 + i_inv_3_4 * t218 + i_inv_3_5 * t219;
        let t283 = i_inv_4_0 * t214 + i_inv_4_1 * t215 + i_inv_4_2 * t216
            + i_inv_4_3 * t217 + i_inv_4_4 * t218 + i_inv_4_5 * t219;
        let t285 = i_inv_5_0 * t214 + i_inv_5_1 * t215 + i_inv_5_2 * t216
            + i_inv_5_3 * t217 + i_inv_5_4 * t218 + i_inv_5_5 * t219;
        let t341 = pi_d_0 * i_inv_0_0 + pi_d_1 * i_inv_0_1 + pi_d_2 * i_inv_0_2
            + p_d_0 * i_inv_0_3 + p_d_1 * i_inv_0_4 + p_d_2 * i_inv_0_5;
        let t343 = pi_d_0 * i_inv_1_0 + pi_d_1 * i_inv_1_1 + pi_d_2 * i_inv_1_2
            + p_d_0 * i_inv_1_3 + p_d_1 * i_inv_1_4 + p_d_2 * i_inv_1_5;
        let t345 = pi_d_0 * i_inv_2_0 + pi_d_1 * i_inv_2_1 + pi_d_2 * i_inv_2_2
            + p_d_0 * i_inv_2_3 + p_d_1 * i_inv_2_4 + p_d_2 * i_inv_2_5;
        let t347 = pi_d_0 * i_inv_3_0 + pi_d_1 * i_inv_3_1 + pi_d_2 * i_inv_3_2
            + p_d_0 * i_inv_3_3 + p_d_1 * i_inv_3_4 + p_d_2 * i_inv_3_5;
        let t349 = pi_d_0 * i_inv_4_0 + pi_d_1 * i_inv_4_1 + pi_d_2 * i_inv_4_2
            + p_d_0 * i_inv_4_3 + p_d_1 * i_inv_4_4 + p_d_2 * i_inv_4_5;
        let t351 = pi_d_0 * i_inv_5_0 + pi_d_1 * i_inv_5_1 + pi_d_2 * i_inv_5_2
            + p_d_0 * i_inv_5_3 + p_d_1 * i_inv_5_4 + p_d_2 * i_inv_5_5;
        let t362 = t136 * t275 + t137 * t277 + t138 * t279;
        let t364 = t139 * t275 + t140 * t277 + t141 * t279;
        let t366 = t142 * t275 + t143 * t277 + t144 * t279;
        let t391 = x_d_1 * t366 - x_d_2 * t364
            + (t136 * t281 + t137 * t283 + t138 * t285);
        let t392 = x_d_2 * t362 - x_d_0 * t366
            + (t139 * t281 + t140 * t283 + t141 * t285);
        let t393 = x_d_0 * t364 - x_d_1 * t362
            + (t142 * t281 + t143 * t283 + t144 * t285);
        let t447 = k_xp_0_0 * t211 + k_xp_0_1 * t212 + k_xp_0_2 * t213;
        let t449 = k_xp_1_0 * t211 + k_xp_1_1 * t212 + k_xp_1_2 * t213;
        let t451 = k_xp_2_0 * t211 + k_xp_2_1 * t212 + k_xp_2_2 * t213;
        let t470 = k_xd_0_0 * t391 + k_xd_0_1 * t392 + k_xd_0_2 * t393
            + (t193 * t451 + (t187 * t447 + t190 * t449));
        let t471 = k_xd_1_0 * t391 + k_xd_1_1 * t392 + k_xd_1_2 * t393
            + (t194 * t451 + (t188 * t447 + t191 * t449));
        let t472 = k_xd_2_0 * t391 + k_xd_2_1 * t392 + k_xd_2_2 * t393
            + (t195 * t451 + (t189 * t447 + t192 * t449));
        let t482 = k_rd_0_0 * t362 + k_rd_0_1 * t364 + k_rd_0_2 * t366
            + 0.5 * (k_rp_2 * t194 - k_rp_1 * t192) - (x_d_1 * t472 - x_d_2 * t471);
        let t483 = k_rd_1_0 * t362 + k_rd_1_1 * t364 + k_rd_1_2 * t366
            + 0.5 * (k_rp_0 * t189 - k_rp_2 * t193) - (x_d_2 * t470 - x_d_0 * t472);
        let t484 = k_rd_2_0 * t362 + k_rd_2_1 * t364 + k_rd_2_2 * t366
            + 0.5 * (k_rp_1 * t190 - k_rp_0 * t188) - (x_d_0 * t471 - x_d_1 * t470);
        let t648 = pi_0 * i_inv_0_0 + pi_1 * i_inv_0_1 + pi_2 * i_inv_0_2
            + p_0 * i_inv_0_3 + p_1 * i_inv_0_4 + p_2 * i_inv_0_5;
        let t650 = pi_0 * i_inv_1_0 + pi_1 * i_inv_1_1 + pi_2 * i_inv_1_2
            + p_0 * i_inv_1_3 + p_1 * i_inv_1_4 + p_2 * i_inv_1_5;
        let t652 = pi_0 * i_inv_2_0 + pi_1 * i_inv_2_1 + pi_2 * i_inv_2_2
            + p_0 * i_inv_2_3 + p_1 * i_inv_2_4 + p_2 * i_inv_2_5;
        let t654 = pi_0 * i_inv_3_0 + pi_1 * i_inv_3_1 + pi_2 * i_inv_3_2
            + p_0 * i_inv_3_3 + p_1 * i_inv_3_4 + p_2 * i_inv_3_5;
        let t656 = pi_0 * i_inv_4_0 + pi_1 * i_inv_4_1 + pi_2 * i_inv_4_2
            + p_0 * i_inv_4_3 + p_1 * i_inv_4_4 + p_2 * i_inv_4_5;
        let t658 = pi_0 * i_inv_5_0 + pi_1 * i_inv_5_1 + pi_2 * i_inv_5_2
            + p_0 * i_inv_5_3 + p_1 * i_inv_5_4 + p_2 * i_inv_5_5;
        [
            t648,
            t650,
            t652,
            (1.0 - (t102 + t103)) * t654 + (t104 - t109) * t656 + (t105 + t108) * t658,
            (t104 + t109) * t654 + (t111 - t103) * t656 + (t106 - t107) * t658,
            (t105 - t108) * t654 + (t106 + t107) * t656 + (t111 - t102) * t658,
            tau_d_0 - (t215 * t345 - t216 * t343 + (t218 * t351 - t219 * t349))
                - (pi_d_1 * t279 - pi_d_2 * t277 + (p_d_1 * t285 - p_d_2 * t283))
                - (t142 * t484 + (t136 * t482 + t139 * t483))
                + (pi_1 * t652 - pi_2 * t650 + (p_1 * t658 - p_2 * t656)),
            tau_d_1 - (t216 * t341 - t214 * t345 + (t219 * t347 - t217 * t351))
                - (pi_d_2 * t275 - pi_d_0 * t279 + (p_d_2 * t281 - p_d_0 * t285))
                - (t143 * t484 + (t137 * t482 + t140 * t483))
                + (pi_2 * t648 - pi_0 * t652 + (p_2 * t654 - p_0 * t658)),
            tau_d_2 - (t214 * t343 - t215 * t341 + (t217 * t349 - t218 * t347))
                - (pi_d_0 * t277 - pi_d_1 * t275 + (p_d_0 * t283 - p_d_1 * t281))
                - (t144 * t484 + (t138 * t482 + t141 * t483))
                + (pi_0 * t650 - pi_1 * t648 + (p_0 * t656 - p_1 * t654)),
            f_d_0 - (t218 * t345 - t219 * t343) - (p_d_1 * t279 - p_d_2 * t277)
                - (t142 * t472 + (t136 * t470 + t139 * t471))
                + (p_1 * t652 - p_2 * t650),
            f_d_1 - (t219 * t341 - t217 * t345) - (p_d_2 * t275 - p_d_0 * t279)
                - (t143 * t472 + (t137 * t470 + t140 * t471))
                + (p_2 * t648 - p_0 * t652),
            f_d_2 - (t217 * t343 - t218 * t341) - (p_d_0 * t277 - p_d_1 * t275)
                - (t144 * t472 + (t138 * t470 + t141 * t471)) + (p_0 * t650 - p_1 * t648),
        ]
    }
    /// The closed-loop vector field `(ω, R v, π̇, ṗ)` and its 12x12 Jacobian with respect to `(δθ, x, π, p)`: for implicit integration and linear stability analysis. The Jacobian's columns are 0-2: `q` (tangent, right perturbation), 3-5: `x`, 6-8: `pi`, 9-11: `p` (`12` in all). The value is the primal part of the form the Jacobian is traced from.
    ///
    /// Arguments: [`TrackingArgs`].
    ///
    /// Operations: 1711 (820 additions and subtractions, 876 multiplications, 0 divisions, 15 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(clippy::similar_names, clippy::unreadable_literal, clippy::too_many_lines)]
    pub fn closed_loop_jacobian(args: &TrackingArgs) -> ([f64; 12], [[f64; 12]; 12]) {
        let TrackingArgs {
            q: [q_0,
            q_1,
            q_2,
            q_3,
            ],
            x: [x_0,
            x_1,
            x_2,
            ],
            pi: [pi_0,
            pi_1,
            pi_2,
            ],
            p: [p_0,
            p_1,
            p_2,
            ],
            q_d: [q_d_0,
            q_d_1,
            q_d_2,
            q_d_3,
            ],
            x_d: [x_d_0,
            x_d_1,
            x_d_2,
            ],
            pi_d: [pi_d_0,
            pi_d_1,
            pi_d_2,
            ],
            p_d: [p_d_0,
            p_d_1,
            p_d_2,
            ],
            tau_d: [tau_d_0,
            tau_d_1,
            tau_d_2,
            ],
            f_d: [f_d_0,
            f_d_1,
            f_d_2,
            ],
            i_inv: [[i_inv_0_0,
            i_inv_0_1,
            i_inv_0_2,
            i_inv_0_3,
            i_inv_0_4,
            i_inv_0_5,
            ],
            [i_inv_1_0,
            i_inv_1_1,
            i_inv_1_2,
            i_inv_1_3,
            i_inv_1_4,
            i_inv_1_5,
            ],
            [i_inv_2_0,
            i_inv_2_1,
            i_inv_2_2,
            i_inv_2_3,
            i_inv_2_4,
            i_inv_2_5,
            ],
            [i_inv_3_0,
            i_inv_3_1,
            i_inv_3_2,
            i_inv_3_3,
            i_inv_3_4,
            i_inv_3_5,
            ],
            [i_inv_4_0,
            i_inv_4_1,
            i_inv_4_2,
            i_inv_4_3,
            i_inv_4_4,
            i_inv_4_5,
            ],
            [i_inv_5_0,
            i_inv_5_1,
            i_inv_5_2,
            i_inv_5_3,
            i_inv_5_4,
            i_inv_5_5,
            ],
            ],
            k_rp: [k_rp_0,
            k_rp_1,
            k_rp_2,
            ],
            k_rd: [[k_rd_0_0,
            k_rd_0_1,
            k_rd_0_2,
            ],
            [k_rd_1_0,
            k_rd_1_1,
            k_rd_1_2,
            ],
            [k_rd_2_0,
            k_rd_2_1,
            k_rd_2_2,
            ],
            ],
            k_xp: [[k_xp_0_0,
            k_xp_0_1,
            k_xp_0_2,
            ],
            [k_xp_1_0,
            k_xp_1_1,
            k_xp_1_2,
            ],
            [k_xp_2_0,
            k_xp_2_1,
            k_xp_2_2,
            ],
            ],
            k_xd: [[k_xd_0_0,
            k_xd_0_1,
            k_xd_0_2,
            ],
            [k_xd_1_0,
            k_xd_1_1,
            k_xd_1_2,
            ],
            [k_xd_2_0,
            k_xd_2_1,
            k_xd_2_2,
            ],
            ],
        } = *args;
        let t98 = q_0 + q_0;
        let t99 = q_1 + q_1;
        let t100 = q_2 + q_2;
        let t102 = q_1 * t99;
        let t103 = q_2 * t100;
        let t104 = q_0 * t99;
        let t105 = q_0 * t100;
        let t106 = q_1 * t100;
        let t107 = q_3 * t98;
        let t108 = q_3 * t99;
        let t109 = q_3 * t100;
        let t111 = 1.0 - q_0 * t98;
        let t112 = t102 + t103;
        let t113 = 1.0 - t112;
        let t114 = t104 - t109;
        let t115 = t105 + t108;
        let t116 = t104 + t109;
        let t117 = t111 - t103;
        let t118 = t106 - t107;
        let t119 = t105 - t108;
        let t120 = t106 + t107;
        let t121 = t111 - t102;
        let t122 = q_d_0 + q_d_0;
        let t123 = q_d_1 + q_d_1;
        let t124 = q_d_2 + q_d_2;
        let t126 = q_d_1 * t123;
        let t127 = q_d_2 * t124;
        let t128 = q_d_0 * t123;
        let t129 = q_d_0 * t124;
        let t130 = q_d_1 * t124;
        let t131 = q_d_3 * t122;
        let t132 = q_d_3 * t123;
        let t133 = q_d_3 * t124;
        let t134 = 1.0 - q_d_0 * t122;
        let t136 = 1.0 - t126 - t127;
        let t137 = t128 - t133;
        let t138 = t129 + t132;
        let t139 = t128 + t133;
        let t140 = t134 - t127;
        let t141 = t130 - t131;
        let t142 = t129 - t132;
        let t143 = t130 + t131;
        let t144 = t134 - t126;
        let t146 = pi_0 - pi_d_0;
        let t147 = pi_1 - pi_d_1;
        let t148 = pi_2 - pi_d_2;
        let t149 = p_0 - p_d_0;
        let t150 = p_1 - p_d_1;
        let t151 = p_2 - p_d_2;
        let t207 = i_inv_0_0 * t146 + i_inv_0_1 * t147 + i_inv_0_2 * t148
            + i_inv_0_3 * t149 + i_inv_0_4 * t150 + i_inv_0_5 * t151;
        let t209 = i_inv_1_0 * t146 + i_inv_1_1 * t147 + i_inv_1_2 * t148
            + i_inv_1_3 * t149 + i_inv_1_4 * t150 + i_inv_1_5 * t151;
        let t211 = i_inv_2_0 * t146 + i_inv_2_1 * t147 + i_inv_2_2 * t148
            + i_inv_2_3 * t149 + i_inv_2_4 * t150 + i_inv_2_5 * t151;
        let t213 = i_inv_3_0 * t146 + i_inv_3_1 * t147 + i_inv_3_2 * t148
            + i_inv_3_3 * t149 + i_inv_3_4 * t150 + i_inv_3_5 * t151;
        let t215 = i_inv_4_0 * t146 + i_inv_4_1 * t147 + i_inv_4_2 * t148
            + i_inv_4_3 * t149 + i_inv_4_4 * t150 + i_inv_4_5 * t151;
        let t217 = i_inv_5_0 * t146 + i_inv_5_1 * t147 + i_inv_5_2 * t148
            + i_inv_5_3 * t149 + i_inv_5_4 * t150 + i_inv_5_5 * t151;
        let t219 = pi_d_0 * i_inv_1_0;
        let t220 = pi_d_0 * i_inv_2_0;
        let t224 = pi_d_1 * i_inv_0_1;
        let t228 = pi_d_1 * i_inv_2_1;
        let t236 = pi_d_2 * i_inv_0_2;
        let t238 = pi_d_2 * i_inv_1_2;
        let t250 = p_d_0 * i_inv_1_3;
        let t252 = p_d_0 * i_inv_2_3;
        let t256 = p_d_0 * i_inv_4_3;
        let t258 = p_d_0 * i_inv_5_3;
        let t260 = p_d_1 * i_inv_0_4;
        let t264 = p_d_1 * i_inv_2_4;
        let t266 = p_d_1 * i_inv_3_4;
        let t270 = p_d_1 * i_inv_5_4;
        let t272 = p_d_2 * i_inv_0_5;
        let t273 = pi_d_0 * i_inv_0_0 + t224 + t236 + p_d_0 * i_inv_0_3 + t260 + t272;
        let t274 = p_d_2 * i_inv_1_5;
        let t275 = t219 + pi_d_1 * i_inv_1_1 + t238 + t250 + p_d_1 * i_inv_1_4 + t274;
        let t277 = t220 + t228 + pi_d_2 * i_inv_2_2 + t252 + t264 + p_d_2 * i_inv_2_5;
        let t278 = p_d_2 * i_inv_3_5;
        let t279 = pi_d_0 * i_inv_3_0 + pi_d_1 * i_inv_3_1 + pi_d_2 * i_inv_3_2
            + p_d_0 * i_inv_3_3 + t266 + t278;
        let t280 = p_d_2 * i_inv_4_5;
        let t281 = pi_d_0 * i_inv_4_0 + pi_d_1 * i_inv_4_1 + pi_d_2 * i_inv_4_2 + t256
            + p_d_1 * i_inv_4_4 + t280;
        let t283 = pi_d_0 * i_inv_5_0 + pi_d_1 * i_inv_5_1 + pi_d_2 * i_inv_5_2 + t258
            + t270 + p_d_2 * i_inv_5_5;
        let t316 = pi_0 * i_inv_1_0;
        let t317 = pi_0 * i_inv_2_0;
        let t321 = pi_1 * i_inv_0_1;
        let t325 = pi_1 * i_inv_2_1;
        let t333 = pi_2 * i_inv_0_2;
        let t335 = pi_2 * i_inv_1_2;
        let t347 = p_0 * i_inv_1_3;
        let t349 = p_0 * i_inv_2_3;
        let t353 = p_0 * i_inv_4_3;
        let t355 = p_0 * i_inv_5_3;
        let t357 = p_1 * i_inv_0_4;
        let t361 = p_1 * i_inv_2_4;
        let t363 = p_1 * i_inv_3_4;
        let t367 = p_1 * i_inv_5_4;
        let t369 = p_2 * i_inv_0_5;
        let t370 = pi_0 * i_inv_0_0 + t321 + t333 + p_0 * i_inv_0_3 + t357 + t369;
        let t371 = p_2 * i_inv_1_5;
        let t372 = t316 + pi_1 * i_inv_1_1 + t335 + t347 + p_1 * i_inv_1_4 + t371;
        let t374 = t317 + t325 + pi_2 * i_inv_2_2 + t349 + t361 + p_2 * i_inv_2_5;
        let t375 = p_2 * i_inv_3_5;
        let t376 = pi_0 * i_inv_3_0 + pi_1 * i_inv_3_1 + pi_2 * i_inv_3_2
            + p_0 * i_inv_3_3 + t363 + t375;
        let t377 = p_2 * i_inv_4_5;
        let t378 = pi_0 * i_inv_4_0 + pi_1 * i_inv_4_1 + pi_2 * i_inv_4_2 + t353
            + p_1 * i_inv_4_4 + t377;
        let t380 = pi_0 * i_inv_5_0 + pi_1 * i_inv_5_1 + pi_2 * i_inv_5_2 + t355 + t367
            + p_2 * i_inv_5_5;
        let t414 = t109 - t104;
        let t415 = t103 - t111;
        let t421 = x_d_2 * t142 + (x_d_0 * t136 + x_d_1 * t139);
        let t427 = x_d_2 * t143 + (x_d_0 * t137 + x_d_1 * t140);
        let t433 = x_d_2 * t144 + (x_d_0 * t138 + x_d_1 * t141);
        let t444 = k_rd_0_0 * t136 + k_rd_0_1 * t139 + k_rd_0_2 * t142;
        let t446 = k_rd_1_0 * t136 + k_rd_1_1 * t139 + k_rd_1_2 * t142;
        let t448 = k_rd_2_0 * t136 + k_rd_2_1 * t139 + k_rd_2_2 * t142;
        let t459 = k_rd_0_0 * t137 + k_rd_0_1 * t140 + k_rd_0_2 * t143;
        let t461 = k_rd_1_0 * t137 + k_rd_1_1 * t140 + k_rd_1_2 * t143;
        let t463 = k_rd_2_0 * t137 + k_rd_2_1 * t140 + k_rd_2_2 * t143;
        let t474 = k_rd_0_0 * t138 + k_rd_0_1 * t141 + k_rd_0_2 * t144;
        let t476 = k_rd_1_0 * t138 + k_rd_1_1 * t141 + k_rd_1_2 * t144;
        let t478 = k_rd_2_0 * t138 + k_rd_2_1 * t141 + k_rd_2_2 * t144;
        let t484 = t142 * t448 + (t136 * t444 + t139 * t446);
        let t490 = t142 * t463 + (t136 * t459 + t139 * t461);
        let t496 = t142 * t478 + (t136 * t474 + t139 * t476);
        let t502 = t143 * t448 + (t137 * t444 + t140 * t446);
        let t508 = t143 * t463 + (t137 * t459 + t140 * t461);
        let t514 = t143 * t478 + (t137 * t474 + t140 * t476);
        let t520 = t144 * t448 + (t138 * t444 + t141 * t446);
        let t526 = t144 * t463 + (t138 * t459 + t141 * t461);
        let t532 = t144 * t478 + (t138 * t474 + t141 * t476);
        let t543 = k_xd_0_0 * t136 + k_xd_0_1 * t139 + k_xd_0_2 * t142;
        let t545 = k_xd_1_0 * t136 + k_xd_1_1 * t139 + k_xd_1_2 * t142;
        let t547 = k_xd_2_0 * t136 + k_xd_2_1 * t139 + k_xd_2_2 * t142;
        let t558 = k_xd_0_0 * t137 + k_xd_0_1 * t140 + k_xd_0_2 * t143;
        let t560 = k_xd_1_0 * t137 + k_xd_1_1 * t140 + k_xd_1_2 * t143;
        let t562 = k_xd_2_0 * t137 + k_xd_2_1 * t140 + k_xd_2_2 * t143;
        let t573 = k_xd_0_0 * t138 + k_xd_0_1 * t141 + k_xd_0_2 * t144;
        let t575 = k_xd_1_0 * t138 + k_xd_1_1 * t141 + k_xd_1_2 * t144;
        let t577 = k_xd_2_0 * t138 + k_xd_2_1 * t141 + k_xd_2_2 * t144;
        let t583 = t142 * t547 + (t136 * t543 + t139 * t545);
        let t589 = t142 * t562 + (t136 * t558 + t139 * t560);
        let t595 = t142 * t577 + (t136 * t573 + t139 * t575);
        let t601 = t143 * t547 + (t137 * t543 + t140 * t545);
        let t607 = t143 * t562 + (t137 * t558 + t140 * t560);
        let t613 = t143 * t577 + (t137 * t573 + t140 * t575);
        let t619 = t144 * t547 + (t138 * t543 + t141 * t545);
        let t625 = t144 * t562 + (t138 * t558 + t141 * t560);
        let t631 = t144 * t577 + (t138 * t573 + t141 * t575);
        let t643 = t115 * t427 + t414 * t433;
        let t646 = t118 * t427 + t415 * t433;
        let t651 = x_0 - t113 * t421 - t114 * t427 - t115 * t433;
        let t654 = x_1 - t116 * t421 - t117 * t427 - t118 * t433;
        let t657 = x_2 - t119 * t421 - t120 * t427 - t121 * t433;
        let t658 = t120 * t433 - t121 * t427;
        let t666 = t213 + t211 * t427 - t209 * t433;
        let t668 = t215 + t207 * t433 - t211 * t421;
        let t670 = t217 + t209 * t421 - t207 * t427;
        let t697 = k_xp_0_0 * t651 + k_xp_0_1 * t654 + k_xp_0_2 * t657;
        let t699 = k_xp_0_2 * t658 - k_xp_0_0 * t643 - k_xp_0_1 * t646;
        let t702 = k_xp_1_0 * t651 + k_xp_1_1 * t654 + k_xp_1_2 * t657;
        let t704 = k_xp_1_2 * t658 - k_xp_1_0 * t643 - k_xp_1_1 * t646;
        let t707 = k_xp_2_0 * t651 + k_xp_2_1 * t654 + k_xp_2_2 * t657;
        let t709 = k_xp_2_2 * t658 - k_xp_2_0 * t643 - k_xp_2_1 * t646;
        let t710 = t113 * t697;
        let t712 = t116 * t702;
        let t714 = t119 * t707;
        let t718 = t119 * t709 + (t113 * t699 + t116 * t704);
        let t719 = t114 * t697;
        let t721 = t115 * t697;
        let t722 = t117 * t702;
        let t724 = t118 * t702;
        let t725 = t120 * t707;
        let t727 = t121 * t707;
        let t742 = t727 + (t120 * t709 + (t114 * t699 + (t721 + (t117 * t704 + t724))));
        let t757 = t121 * t709
            + (t115 * t699 + (t414 * t697 + (t118 * t704 + t415 * t702)));
        let t758 = t757 - t725;
        let t773 = t714 + (t595 * t670 + (t589 * t668 + (t583 * t666 + (t710 + t712))));
        let t788 = t725 + (t613 * t670 + (t607 * t668 + (t601 * t666 + (t719 + t722))));
        let t803 = t727 + (t631 * t670 + (t625 * t668 + (t619 * t666 + (t721 + t724))));
        let t807 = k_rp_0 * t113;
        let t808 = k_rp_1 * t116;
        let t809 = k_rp_2 * t119;
        let t810 = k_rp_0 * t114;
        let t811 = k_rp_0 * t115;
        let t812 = k_rp_1 * t117;
        let t813 = k_rp_1 * t118;
        let t814 = k_rp_2 * t120;
        let t815 = k_rp_2 * t121;
        let t816 = k_rp_0 * t414;
        let t817 = k_rp_1 * t415;
        let t819 = t139 * t808;
        let t825 = t142 * t814;
        let t829 = t142 * t815 + (t136 * t811 + t139 * t813);
        let t839 = t143 * t809 + (t137 * t807 + t140 * t808);
        let t841 = t137 * t811;
        let t844 = t143 * t814;
        let t849 = t141 * t808;
        let t852 = t138 * t811;
        let t859 = t144 * t814 + (t138 * t810 + t141 * t812);
        let t899 = pi_d_1 + t496;
        let t902 = pi_d_2 + t502;
        let t905 = pi_d_0 + t526;
        let t910 = pi_d_2 - t490;
        let t949 = pi_d_0 - t514;
        let t988 = pi_d_1 - t520;
        let t1066 = t107 - t106;
        let t1067 = t102 - t111;
        let t1073 = t421 * t1066 + t116 * t433;
        let t1075 = t421 * t1067 + t119 * t433;
        let t1076 = t115 * t421 - t113 * t433;
        let t1087 = k_xp_0_0 * t1076 - k_xp_0_1 * t1073 - k_xp_0_2 * t1075;
        let t1089 = k_xp_1_0 * t1076 - k_xp_1_1 * t1073 - k_xp_1_2 * t1075;
        let t1091 = k_xp_2_0 * t1076 - k_xp_2_1 * t1073 - k_xp_2_2 * t1075;
        let t1106 = t707 * t1067
            + (t119 * t1091 + (t113 * t1087 + (t116 * t1089 + t702 * t1066)));
        let t1107 = t1106 - t721;
        let t1113 = t120 * t1091 + (t114 * t1087 + t117 * t1089);
        let t1131 = t121 * t1091
            + (t714 + (t710 + (t115 * t1087 + (t712 + t118 * t1089))));
        let t1132 = k_rp_1 * t1066;
        let t1133 = k_rp_2 * t1067;
        let t1175 = t112 - 1.0;
        let t1176 = t108 - t105;
        let t1181 = t114 * t421 + t427 * t1175;
        let t1184 = t120 * t421 + t427 * t1176;
        let t1185 = t116 * t427 - t117 * t421;
        let t1196 = k_xp_0_1 * t1185 - k_xp_0_0 * t1181 - k_xp_0_2 * t1184;
        let t1198 = k_xp_1_1 * t1185 - k_xp_1_0 * t1181 - k_xp_1_2 * t1184;
        let t1200 = k_xp_2_1 * t1185 - k_xp_2_0 * t1181 - k_xp_2_2 * t1184;
        let t1218 = t119 * t1200
            + (t725 + (t719 + (t113 * t1196 + (t722 + t116 * t1198))));
        let t1233 = t707 * t1176
            + (t120 * t1200 + (t114 * t1196 + (t697 * t1175 + t117 * t1198)));
        let t1234 = t1233 - t712;
        let t1240 = t121 * t1200 + (t115 * t1196 + t118 * t1198);
        let t1241 = k_rp_0 * t1175;
        let t1242 = k_rp_2 * t1176;
        let t1289 = k_xp_2_0 * t119 + (k_xp_0_0 * t113 + k_xp_1_0 * t116);
        let t1295 = k_xp_2_0 * t120 + (k_xp_0_0 * t114 + k_xp_1_0 * t117);
        let t1301 = k_xp_2_0 * t121 + (k_xp_0_0 * t115 + k_xp_1_0 * t118);
        let t1319 = k_xp_2_1 * t119 + (k_xp_0_1 * t113 + k_xp_1_1 * t116);
        let t1325 = k_xp_2_1 * t120 + (k_xp_0_1 * t114 + k_xp_1_1 * t117);
        let t1331 = k_xp_2_1 * t121 + (k_xp_0_1 * t115 + k_xp_1_1 * t118);
        let t1349 = k_xp_2_2 * t119 + (k_xp_0_2 * t113 + k_xp_1_2 * t116);
        let t1355 = k_xp_2_2 * t120 + (k_xp_0_2 * t114 + k_xp_1_2 * t117);
        let t1361 = k_xp_2_2 * t121 + (k_xp_0_2 * t115 + k_xp_1_2 * t118);
        let t1381 = i_inv_3_0 + i_inv_2_0 * t427 - i_inv_1_0 * t433;
        let t1383 = i_inv_4_0 + i_inv_0_0 * t433 - i_inv_2_0 * t421;
        let t1385 = i_inv_5_0 + i_inv_1_0 * t421 - i_inv_0_0 * t427;
        let t1396 = t583 * t1381 + t589 * t1383 + t595 * t1385;
        let t1398 = t601 * t1381 + t607 * t1383 + t613 * t1385;
        let t1400 = t619 * t1381 + t625 * t1383 + t631 * t1385;
        let t1416 = pi_1 - t496 - pi_d_1;
        let t1418 = pi_d_2 - pi_2 - t490;
        let t1420 = p_d_2 - p_2;
        let t1443 = t902 - pi_2;
        let t1445 = p_d_0 - p_0;
        let t1472 = p_d_1 - p_1;
        let t1532 = i_inv_3_1 + i_inv_2_1 * t427 - i_inv_1_1 * t433;
        let t1534 = i_inv_4_1 + i_inv_0_1 * t433 - i_inv_2_1 * t421;
        let t1536 = i_inv_5_1 + i_inv_1_1 * t421 - i_inv_0_1 * t427;
        let t1547 = t583 * t1532 + t589 * t1534 + t595 * t1536;
        let t1549 = t601 * t1532 + t607 * t1534 + t613 * t1536;
        let t1551 = t619 * t1532 + t625 * t1534 + t631 * t1536;
        let t1593 = pi_2 - t502 - pi_d_2;
        let t1595 = pi_d_0 - pi_0 - t514;
        let t1619 = t905 - pi_0;
        let t1679 = i_inv_3_2 + i_inv_2_2 * t427 - i_inv_1_2 * t433;
        let t1681 = i_inv_4_2 + i_inv_0_2 * t433 - i_inv_2_2 * t421;
        let t1683 = i_inv_5_2 + i_inv_1_2 * t421 - i_inv_0_2 * t427;
        let t1694 = t583 * t1679 + t589 * t1681 + t595 * t1683;
        let t1696 = t601 * t1679 + t607 * t1681 + t613 * t1683;
        let t1698 = t619 * t1679 + t625 * t1681 + t631 * t1683;
        let t1712 = t899 - pi_1;
        let t1765 = pi_0 - t526 - pi_d_0;
        let t1767 = pi_d_1 - pi_1 - t520;
        let t1825 = i_inv_3_3 + i_inv_2_3 * t427 - i_inv_1_3 * t433;
        let t1827 = i_inv_4_3 + i_inv_0_3 * t433 - i_inv_2_3 * t421;
        let t1829 = i_inv_5_3 + i_inv_1_3 * t421 - i_inv_0_3 * t427;
        let t1840 = t583 * t1825 + t589 * t1827 + t595 * t1829;
        let t1842 = t601 * t1825 + t607 * t1827 + t613 * t1829;
        let t1844 = t619 * t1825 + t625 * t1827 + t631 * t1829;
        let t1971 = i_inv_3_4 + i_inv_2_4 * t427 - i_inv_1_4 * t433;
        let t1973 = i_inv_4_4 + i_inv_0_4 * t433 - i_inv_2_4 * t421;
        let t1975 = i_inv_5_4 + i_inv_1_4 * t421 - i_inv_0_4 * t427;
        let t1986 = t583 * t1971 + t589 * t1973 + t595 * t1975;
        let t1988 = t601 * t1971 + t607 * t1973 + t613 * t1975;
        let t1990 = t619 * t1971 + t625 * t1973 + t631 * t1975;
        let t2117 = i_inv_3_5 + i_inv_2_5 * t427 - i_inv_1_5 * t433;
        let t2119 = i_inv_4_5 + i_inv_0_5 * t433 - i_inv_2_5 * t421;
        let t2121 = i_inv_5_5 + i_inv_1_5 * t421 - i_inv_0_5 * t427;
        let t2132 = t583 * t2117 + t589 * t2119 + t595 * t2121;
        let t2134 = t601 * t2117 + t607 * t2119 + t613 * t2121;
        let t2136 = t619 * t2117 + t625 * t2119 + t631 * t2121;
        (
            [
                t370,
                t372,
                t374,
                t113 * t376 + t114 * t378 + t115 * t380,
                t116 * t376 + t117 * t378 + t118 * t380,
                t119 * t376 + t120 * t378 + t121 * t380,
                t209 * t910
                    + (p_1 * t380
                        + (pi_1 * t374
                            + (tau_d_0
                                + (t148 * t275
                                    + (t151 * t281 + (p_d_2 * t215 + t427 * t803))))))
                    - pi_2 * t372 - p_2 * t378 - t147 * t277 - t150 * t283 - p_d_1 * t217
                    - t207 * t484 - 0.5 * (t859 - t143 * t815 - t841 - t140 * t813)
                    - t433 * t788 - t211 * t899,
                t211 * t949
                    + (p_2 * t376
                        + (pi_2 * t370
                            + (tau_d_1
                                + (t146 * t277
                                    + (t149 * t283 + (p_d_0 * t217 + t433 * t773))))))
                    - pi_0 * t374 - p_0 * t380 - t148 * t273 - t151 * t279 - p_d_2 * t213
                    - t209 * t508 - 0.5 * (t829 - t144 * t809 - t138 * t807 - t849)
                    - t421 * t803 - t207 * t902,
                t207 * t988
                    + (p_0 * t378
                        + (pi_0 * t372
                            + (tau_d_2
                                + (t147 * t273
                                    + (t150 * t279 + (p_d_1 * t213 + t421 * t788))))))
                    - pi_1 * t370 - p_1 * t376 - t146 * t275 - t149 * t281 - p_d_0 * t215
                    - t211 * t532 - 0.5 * (t839 - t825 - t136 * t810 - t139 * t812)
                    - t427 * t773 - t209 * t905,
                p_1 * t374 + (f_d_0 + (t151 * t275 + p_d_2 * t209)) - p_2 * t372
                    - t150 * t277 - p_d_1 * t211 - t773,
                p_2 * t370 + (f_d_1 + (t149 * t277 + p_d_0 * t211)) - p_0 * t374
                    - t151 * t273 - p_d_2 * t207 - t788,
                p_0 * t372 + (f_d_2 + (t150 * t273 + p_d_1 * t207)) - p_1 * t370
                    - t149 * t275 - p_d_0 * t209 - t803,
            ],
            [
                [
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    i_inv_0_0,
                    i_inv_0_1,
                    i_inv_0_2,
                    i_inv_0_3,
                    i_inv_0_4,
                    i_inv_0_5,
                ],
                [
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    i_inv_1_0,
                    i_inv_1_1,
                    i_inv_1_2,
                    i_inv_1_3,
                    i_inv_1_4,
                    i_inv_1_5,
                ],
                [
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    i_inv_2_0,
                    i_inv_2_1,
                    i_inv_2_2,
                    i_inv_2_3,
                    i_inv_2_4,
                    i_inv_2_5,
                ],
                [
                    t115 * t378 + t380 * t414,
                    t113 * t380 - t115 * t376,
                    t114 * t376 + t378 * t1175,
                    0.0,
                    0.0,
                    0.0,
                    i_inv_3_0 * t113 + i_inv_4_0 * t114 + i_inv_5_0 * t115,
                    i_inv_3_1 * t113 + i_inv_4_1 * t114 + i_inv_5_1 * t115,
                    i_inv_3_2 * t113 + i_inv_4_2 * t114 + i_inv_5_2 * t115,
                    i_inv_3_3 * t113 + i_inv_4_3 * t114 + i_inv_5_3 * t115,
                    i_inv_3_4 * t113 + i_inv_4_4 * t114 + i_inv_5_4 * t115,
                    i_inv_3_5 * t113 + i_inv_4_5 * t114 + i_inv_5_5 * t115,
                ],
                [
                    t118 * t378 + t380 * t415,
                    t376 * t1066 + t116 * t380,
                    t117 * t376 - t116 * t378,
                    0.0,
                    0.0,
                    0.0,
                    i_inv_3_0 * t116 + i_inv_4_0 * t117 + i_inv_5_0 * t118,
                    i_inv_3_1 * t116 + i_inv_4_1 * t117 + i_inv_5_1 * t118,
                    i_inv_3_2 * t116 + i_inv_4_2 * t117 + i_inv_5_2 * t118,
                    i_inv_3_3 * t116 + i_inv_4_3 * t117 + i_inv_5_3 * t118,
                    i_inv_3_4 * t116 + i_inv_4_4 * t117 + i_inv_5_4 * t118,
                    i_inv_3_5 * t116 + i_inv_4_5 * t117 + i_inv_5_5 * t118,
                ],
                [
                    t121 * t378 - t120 * t380,
                    t376 * t1067 + t119 * t380,
                    t120 * t376 + t378 * t1176,
                    0.0,
                    0.0,
                    0.0,
                    i_inv_3_0 * t119 + i_inv_4_0 * t120 + i_inv_5_0 * t121,
                    i_inv_3_1 * t119 + i_inv_4_1 * t120 + i_inv_5_1 * t121,
                    i_inv_3_2 * t119 + i_inv_4_2 * t120 + i_inv_5_2 * t121,
                    i_inv_3_3 * t119 + i_inv_4_3 * t120 + i_inv_5_3 * t121,
                    i_inv_3_4 * t119 + i_inv_4_4 * t120 + i_inv_5_4 * t121,
                    i_inv_3_5 * t119 + i_inv_4_5 * t120 + i_inv_5_5 * t121,
                ],
                [
                    t427 * t758 - t433 * t742
                        - 0.5
                            * (t144 * t815 + (t852 + (t844 + t141 * t813)) - t137 * t816
                                - t140 * t817),
                    0.5 * t839 + t427 * t1131 - t433 * t1113,
                    t427 * t1240 - t433 * t1234
                        - 0.5 * (t138 * t1241 + t144 * t1242 - t849),
                    t427 * t1301 - t433 * t1295,
                    t427 * t1331 - t433 * t1325,
                    t427 * t1361 - t433 * t1355,
                    i_inv_4_0 * t1420
                        + (i_inv_1_0 * t1418
                            + (t427 * t1400 + (i_inv_5_0 * t150 + i_inv_2_0 * t1416))
                            - i_inv_0_0 * t484 - t433 * t1398),
                    i_inv_4_1 * t1420
                        + (t374 + (t325 + (t427 * t1551 + i_inv_5_1 * t150)))
                        - i_inv_0_1 * t484 - i_inv_2_1 * t496 - t433 * t1549 - t277
                        - t228 - i_inv_1_1 * (pi_2 + t490 - pi_d_2),
                    i_inv_5_2 * t150
                        + (t275 + (t238 + (t427 * t1698 + i_inv_4_2 * t1420)))
                        - i_inv_0_2 * t484 - i_inv_1_2 * t490 - t433 * t1696 - t335
                        - t372 - i_inv_2_2 * t1712,
                    i_inv_4_3 * t1420
                        + (i_inv_1_3 * t1418
                            + (t427 * t1844 + (i_inv_5_3 * t150 + i_inv_2_3 * t1416))
                            - i_inv_0_3 * t484 - t433 * t1842),
                    i_inv_1_4 * t1418
                        + (t367
                            + (t380
                                + (t427 * t1990 + (i_inv_4_4 * t1420 + i_inv_2_4 * t1416))))
                        - i_inv_0_4 * t484 - t433 * t1988 - t283 - t270,
                    i_inv_1_5 * (t910 - pi_2)
                        + (t281 + (t280 + (t427 * t2136 + i_inv_5_5 * t150)))
                        - i_inv_0_5 * t484 - t433 * t2134 - t377 - t378
                        - i_inv_2_5 * t1712,
                ],
                [
                    t433 * t718 - t421 * t758 - 0.5 * (t136 * t816 + t139 * t817 - t825),
                    t433 * t1107 - t421 * t1131
                        - 0.5
                            * (t142 * t809 + (t136 * t807 + (t819 + t852)) - t144 * t1133
                                - t141 * t1132),
                    0.5 * t859 + t433 * t1218 - t421 * t1240,
                    t433 * t1289 - t421 * t1301,
                    t433 * t1319 - t421 * t1331,
                    t433 * t1349 - t421 * t1361,
                    i_inv_3_0 * t151
                        + (t277 + (t220 + (t433 * t1396 + i_inv_5_0 * t1445)))
                        - i_inv_1_0 * t508 - i_inv_2_0 * t514 - t421 * t1400 - t317
                        - t374 - i_inv_0_0 * t1443,
                    i_inv_5_1 * t1445
                        + (i_inv_2_1 * t1595
                            + (t433 * t1547 + (i_inv_3_1 * t151 + i_inv_0_1 * t1593))
                            - i_inv_1_1 * t508 - t421 * t1551),
                    i_inv_5_2 * t1445
                        + (t370 + (t333 + (t433 * t1694 + i_inv_3_2 * t151)))
                        - i_inv_0_2 * t502 - i_inv_1_2 * t508 - t421 * t1698 - t273
                        - t236 - i_inv_2_2 * (pi_0 + t514 - pi_d_0),
                    i_inv_2_3 * (t949 - pi_0)
                        + (t283 + (t258 + (t433 * t1840 + i_inv_3_3 * t151)))
                        - i_inv_1_3 * t508 - t421 * t1844 - t355 - t380
                        - i_inv_0_3 * t1443,
                    i_inv_5_4 * t1445
                        + (i_inv_2_4 * t1595
                            + (t433 * t1986 + (i_inv_3_4 * t151 + i_inv_0_4 * t1593))
                            - i_inv_1_4 * t508 - t421 * t1990),
                    i_inv_2_5 * t1595
                        + (t375
                            + (t376
                                + (t433 * t2132 + (i_inv_5_5 * t1445 + i_inv_0_5 * t1593))))
                        - i_inv_1_5 * t508 - t421 * t2136 - t279 - t278,
                ],
                [
                    0.5 * t829 + t421 * t742 - t427 * t718,
                    t421 * t1113 - t427 * t1107
                        - 0.5 * (t140 * t1132 + t143 * t1133 - t841),
                    t421 * t1234 - t427 * t1218
                        - 0.5
                            * (t844 + (t137 * t810 + (t819 + t140 * t812)) - t142 * t1242
                                - t136 * t1241),
                    t421 * t1295 - t427 * t1289,
                    t421 * t1325 - t427 * t1319,
                    t421 * t1355 - t427 * t1349,
                    i_inv_3_0 * t1472
                        + (t372 + (t316 + (t421 * t1398 + i_inv_4_0 * t149)))
                        - i_inv_1_0 * t526 - i_inv_2_0 * t532 - t427 * t1396 - t275
                        - t219 - i_inv_0_0 * (pi_1 + t520 - pi_d_1),
                    i_inv_4_1 * t149
                        + (t273 + (t224 + (t421 * t1549 + i_inv_3_1 * t1472)))
                        - i_inv_0_1 * t520 - i_inv_2_1 * t532 - t427 * t1547 - t321
                        - t370 - i_inv_1_1 * t1619,
                    i_inv_3_2 * t1472
                        + (i_inv_0_2 * t1767
                            + (t421 * t1696 + (i_inv_4_2 * t149 + i_inv_1_2 * t1765))
                            - i_inv_2_2 * t532 - t427 * t1694),
                    i_inv_0_3 * t1767
                        + (t353
                            + (t378
                                + (t421 * t1842 + (i_inv_3_3 * t1472 + i_inv_1_3 * t1765))))
                        - i_inv_2_3 * t532 - t427 * t1840 - t281 - t256,
                    i_inv_0_4 * (t988 - pi_1)
                        + (t279 + (t266 + (t421 * t1988 + i_inv_4_4 * t149)))
                        - i_inv_2_4 * t532 - t427 * t1986 - t363 - t376
                        - i_inv_1_4 * t1619,
                    i_inv_3_5 * t1472
                        + (i_inv_0_5 * t1767
                            + (t421 * t2134 + (i_inv_4_5 * t149 + i_inv_1_5 * t1765))
                            - i_inv_2_5 * t532 - t427 * t2132),
                ],
                [
                    -t718,
                    t721 - t1106,
                    -t1218,
                    -t1289,
                    -t1319,
                    -t1349,
                    i_inv_2_0 * t150 + i_inv_1_0 * t1420 - t1396,
                    i_inv_2_1 * t150 + i_inv_1_1 * t1420 - t1547,
                    i_inv_2_2 * t150 + i_inv_1_2 * t1420 - t1694,
                    i_inv_2_3 * t150 + i_inv_1_3 * t1420 - t1840,
                    t361 + t374 - t1986 - t277 - t264 - i_inv_1_4 * t151,
                    t274 + t275 - t2132 - t371 - t372 - i_inv_2_5 * t1472,
                ],
                [
                    -t742,
                    -t1113,
                    t712 - t1233,
                    -t1295,
                    -t1325,
                    -t1355,
                    i_inv_0_0 * t151 + i_inv_2_0 * t1445 - t1398,
                    i_inv_0_1 * t151 + i_inv_2_1 * t1445 - t1549,
                    i_inv_0_2 * t151 + i_inv_2_2 * t1445 - t1696,
                    t252 + t277 - t1842 - t349 - t374 - i_inv_0_3 * t1420,
                    i_inv_0_4 * t151 + i_inv_2_4 * t1445 - t1988,
                    t369 + t370 - t2134 - t273 - t272 - i_inv_2_5 * t149,
                ],
                [
                    t725 - t757,
                    -t1131,
                    -t1240,
                    -t1301,
                    -t1331,
                    -t1361,
                    i_inv_1_0 * t149 + i_inv_0_0 * t1472 - t1400,
                    i_inv_1_1 * t149 + i_inv_0_1 * t1472 - t1551,
                    i_inv_1_2 * t149 + i_inv_0_2 * t1472 - t1698,
                    t347 + t372 - t1844 - t275 - t250 - i_inv_0_3 * t150,
                    t260 + t273 - t1990 - t357 - t370 - i_inv_1_4 * t1445,
                    i_inv_1_5 * t149 + i_inv_0_5 * t1472 - t2136,
                ],
            ],
        )
    }
    /// The planar tracking law `W = (τ, f₁, f₂)` on SE(2) (the coordinate-free law of `docs/math.md`, section 6, for a surface vessel).
    ///
    /// Arguments: [`PlanarArgs`].
    ///
    /// Operations: 117 (53 additions and subtractions, 64 multiplications, 0 divisions, 0 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(clippy::similar_names, clippy::unreadable_literal, clippy::too_many_lines)]
    pub fn planar_law(args: &PlanarArgs) -> [f64; 3] {
        let PlanarArgs {
            x: [x_0,
            x_1,
            x_2,
            x_3,
            x_4,
            x_5,
            x_6,
            ],
            q_d: [q_d_0,
            q_d_1,
            q_d_2,
            q_d_3,
            ],
            p_d: [p_d_0,
            p_d_1,
            p_d_2,
            ],
            w_d: [w_d_0,
            w_d_1,
            w_d_2,
            ],
            i_inv: [[i_inv_0_0,
            i_inv_0_1,
            i_inv_0_2,
            ],
            [i_inv_1_0,
            i_inv_1_1,
            i_inv_1_2,
            ],
            [i_inv_2_0,
            i_inv_2_1,
            i_inv_2_2,
            ],
            ],
            k_rp,
            k_rd,
            k_xp: [[k_xp_0_0,
            k_xp_0_1,
            ],
            [k_xp_1_0,
            k_xp_1_1,
            ],
            ],
            k_xd: [[k_xd_0_0,
            k_xd_0_1,
            ],
            [k_xd_1_0,
            k_xd_1_1,
            ],
            ],
        } = *args;
        let t38 = q_d_0 * q_d_2 + q_d_1 * q_d_3;
        let t41 = q_d_1 * q_d_2 - q_d_0 * q_d_3;
        let t44 = x_0 * q_d_0 + x_1 * q_d_1;
        let t45 = x_0 * q_d_1;
        let t46 = x_1 * q_d_0;
        let t47 = t46 - t45;
        let t54 = x_2 - (x_0 * t38 + x_1 * t41);
        let t55 = x_3 + (x_0 * t41 - x_1 * t38);
        let t56 = x_4 - p_d_0;
        let t57 = x_5 - p_d_1;
        let t58 = x_6 - p_d_2;
        let t69 = i_inv_0_0 * t56 + i_inv_0_1 * t57 + i_inv_0_2 * t58;
        let t71 = i_inv_1_0 * t56 + i_inv_1_1 * t57 + i_inv_1_2 * t58;
        let t73 = i_inv_2_0 * t56 + i_inv_2_1 * t57 + i_inv_2_2 * t58;
        let t84 = p_d_0 * i_inv_0_0 + p_d_1 * i_inv_0_1 + p_d_2 * i_inv_0_2;
        let t97 = q_d_0 * t71 - q_d_1 * t73 + q_d_3 * t69;
        let t98 = q_d_1 * t71 + q_d_0 * t73 - q_d_2 * t69;
        let t109 = k_xp_0_0 * t54 + k_xp_0_1 * t55;
        let t111 = k_xp_1_0 * t54 + k_xp_1_1 * t55;
        let t121 = k_xd_0_0 * t97 + k_xd_0_1 * t98 + (t44 * t109 + t47 * t111);
        let t122 = k_xd_1_0 * t97 + k_xd_1_1 * t98 + (t109 * (t45 - t46) + t44 * t111);
        [
            w_d_0
                - (t57 * (p_d_0 * i_inv_2_0 + p_d_1 * i_inv_2_1 + p_d_2 * i_inv_2_2)
                    - t58 * (p_d_0 * i_inv_1_0 + p_d_1 * i_inv_1_1 + p_d_2 * i_inv_1_2))
                - (p_d_1 * t73 - p_d_2 * t71)
                - (k_rd * t69 + k_rp * t47 - (q_d_2 * t122 - q_d_3 * t121)),
            w_d_1 - t58 * t84 - p_d_2 * t69 - (q_d_0 * t121 + q_d_1 * t122),
            w_d_2 - t84 * (p_d_1 - x_5) + p_d_1 * t69 - (q_d_0 * t122 - q_d_1 * t121),
        ]
    }
    /// The planar tracking law `W` and its 3x6 Jacobian with respect to the state `(Q, P)`: `(δθ, δv₁, δv₂)` on the right, then the momentum. The Jacobian's columns are 0-5: `x` (tangent, right perturbation) (`6` in all).
    ///
    /// Arguments: [`PlanarArgs`].
    ///
    /// Operations: 298 (126 additions and subtractions, 166 multiplications, 0 divisions, 6 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(clippy::similar_names, clippy::unreadable_literal, clippy::too_many_lines)]
    pub fn planar_law_jacobian(args: &PlanarArgs) -> ([f64; 3], [[f64; 6]; 3]) {
        let PlanarArgs {
            x: [x_0,
            x_1,
            x_2,
            x_3,
            x_4,
            x_5,
            x_6,
            ],
            q_d: [q_d_0,
            q_d_1,
            q_d_2,
            q_d_3,
            ],
            p_d: [p_d_0,
            p_d_1,
            p_d_2,
            ],
            w_d: [w_d_0,
            w_d_1,
            w_d_2,
            ],
            i_inv: [[i_inv_0_0,
            i_inv_0_1,
            i_inv_0_2,
            ],
            [i_inv_1_0,
            i_inv_1_1,
            i_inv_1_2,
            ],
            [i_inv_2_0,
            i_inv_2_1,
            i_inv_2_2,
            ],
            ],
            k_rp,
            k_rd,
            k_xp: [[k_xp_0_0,
            k_xp_0_1,
            ],
            [k_xp_1_0,
            k_xp_1_1,
            ],
            ],
            k_xd: [[k_xd_0_0,
            k_xd_0_1,
            ],
            [k_xd_1_0,
            k_xd_1_1,
            ],
            ],
        } = *args;
        let t38 = q_d_0 * q_d_2 + q_d_1 * q_d_3;
        let t41 = q_d_1 * q_d_2 - q_d_0 * q_d_3;
        let t44 = x_0 * q_d_0 + x_1 * q_d_1;
        let t45 = x_0 * q_d_1;
        let t46 = x_1 * q_d_0;
        let t47 = t46 - t45;
        let t50 = x_0 * t38 + x_1 * t41;
        let t51 = x_1 * t38;
        let t52 = x_0 * t41;
        let t54 = x_2 - t50;
        let t56 = x_3 + t52 - t51;
        let t57 = x_4 - p_d_0;
        let t58 = x_5 - p_d_1;
        let t59 = x_6 - p_d_2;
        let t70 = i_inv_0_0 * t57 + i_inv_0_1 * t58 + i_inv_0_2 * t59;
        let t72 = i_inv_1_0 * t57 + i_inv_1_1 * t58 + i_inv_1_2 * t59;
        let t74 = i_inv_2_0 * t57 + i_inv_2_1 * t58 + i_inv_2_2 * t59;
        let t78 = p_d_1 * i_inv_0_1;
        let t82 = p_d_1 * i_inv_2_1;
        let t84 = p_d_2 * i_inv_0_2;
        let t85 = p_d_0 * i_inv_0_0 + t78 + t84;
        let t86 = p_d_2 * i_inv_1_2;
        let t87 = p_d_0 * i_inv_1_0 + p_d_1 * i_inv_1_1 + t86;
        let t89 = p_d_0 * i_inv_2_0 + t82 + p_d_2 * i_inv_2_2;
        let t98 = q_d_0 * t72 - q_d_1 * t74 + q_d_3 * t70;
        let t99 = q_d_1 * t72 + q_d_0 * t74 - q_d_2 * t70;
        let t110 = k_xp_0_0 * t54 + k_xp_0_1 * t56;
        let t112 = k_xp_1_0 * t54 + k_xp_1_1 * t56;
        let t113 = t44 * t110;
        let t116 = t45 - t46;
        let t117 = t110 * t116;
        let t118 = t44 * t112;
        let t123 = t47 * t112 + (k_xd_0_0 * t98 + k_xd_0_1 * t99 + t113);
        let t125 = t118 + (k_xd_1_0 * t98 + k_xd_1_1 * t99 + t117);
        let t164 = t51 - t52;
        let t168 = k_xp_0_0 * t164 - k_xp_0_1 * t50;
        let t170 = k_xp_1_0 * t164 - k_xp_1_1 * t50;
        let t176 = t47 * t170 + (t118 + (t117 + t44 * t168));
        let t186 = t44 * t170 - t113 + t116 * (t112 + t168);
        let t202 = x_0 * k_xp_0_0 + x_1 * k_xp_0_1;
        let t204 = x_0 * k_xp_1_0 + x_1 * k_xp_1_1;
        let t207 = t44 * t202 + t47 * t204;
        let t210 = t116 * t202 + t44 * t204;
        let t224 = x_0 * k_xp_0_1 - x_1 * k_xp_0_0;
        let t226 = x_0 * k_xp_1_1 - x_1 * k_xp_1_0;
        let t229 = t44 * t224 + t47 * t226;
        let t232 = t116 * t224 + t44 * t226;
        let t251 = q_d_0 * i_inv_1_0 - q_d_1 * i_inv_2_0 + q_d_3 * i_inv_0_0;
        let t252 = q_d_1 * i_inv_1_0 + q_d_0 * i_inv_2_0 - q_d_2 * i_inv_0_0;
        let t256 = k_xd_0_0 * t251 + k_xd_0_1 * t252;
        let t258 = k_xd_1_0 * t251 + k_xd_1_1 * t252;
        let t291 = q_d_0 * i_inv_1_1 - q_d_1 * i_inv_2_1 + q_d_3 * i_inv_0_1;
        let t292 = q_d_1 * i_inv_1_1 + q_d_0 * i_inv_2_1 - q_d_2 * i_inv_0_1;
        let t296 = k_xd_0_0 * t291 + k_xd_0_1 * t292;
        let t298 = k_xd_1_0 * t291 + k_xd_1_1 * t292;
        let t333 = q_d_0 * i_inv_1_2 - q_d_1 * i_inv_2_2 + q_d_3 * i_inv_0_2;
        let t334 = q_d_1 * i_inv_1_2 + q_d_0 * i_inv_2_2 - q_d_2 * i_inv_0_2;
        let t338 = k_xd_0_0 * t333 + k_xd_0_1 * t334;
        let t340 = k_xd_1_0 * t333 + k_xd_1_1 * t334;
        (
            [
                q_d_2 * t125
                    + (p_d_2 * t72 + (t59 * t87 + (w_d_0 - t58 * t89) - p_d_1 * t74)
                        - k_rd * t70 - k_rp * t47) - q_d_3 * t123,
                w_d_1 - t59 * t85 - p_d_2 * t70 - q_d_0 * t123 - q_d_1 * t125,
                q_d_1 * t123 + (w_d_2 - t85 * (p_d_1 - x_5) + p_d_1 * t70 - q_d_0 * t125),
            ],
            [
                [
                    q_d_2 * t186 - q_d_3 * t176 - k_rp * t44,
                    q_d_2 * t210 - q_d_3 * t207,
                    q_d_2 * t232 - q_d_3 * t229,
                    q_d_2 * t258
                        + (p_d_2 * i_inv_1_0 - p_d_1 * i_inv_2_0 - i_inv_0_0 * k_rd)
                        - q_d_3 * t256,
                    p_d_2 * i_inv_1_1
                        - (t82
                            + (t89
                                + (q_d_3 * t296 + (i_inv_0_1 * k_rd - q_d_2 * t298)))),
                    q_d_2 * t340 + (t86 + (t87 - p_d_1 * i_inv_2_2) - i_inv_0_2 * k_rd)
                        - q_d_3 * t338,
                ],
                [
                    -(q_d_0 * t176 + q_d_1 * t186),
                    -(q_d_0 * t207 + q_d_1 * t210),
                    -(q_d_0 * t229 + q_d_1 * t232),
                    -(q_d_0 * t256 + q_d_1 * t258 + p_d_2 * i_inv_0_0),
                    -(q_d_0 * t296 + q_d_1 * t298 + p_d_2 * i_inv_0_1),
                    -(t85 + (t84 + (q_d_0 * t338 + q_d_1 * t340))),
                ],
                [
                    q_d_1 * t176 - q_d_0 * t186,
                    q_d_1 * t207 - q_d_0 * t210,
                    q_d_1 * t229 - q_d_0 * t232,
                    q_d_1 * t256 + (p_d_1 * i_inv_0_0 - q_d_0 * t258),
                    q_d_1 * t296 + (t78 + t85 - q_d_0 * t298),
                    q_d_1 * t338 + (p_d_1 * i_inv_0_2 - q_d_0 * t340),
                ],
            ],
        )
    }
}
/// The lanes form in `f64`, 2 lanes: the functions of module `f64` on 2 states at once, each scalar a `Lanes` (structure of arrays).
pub mod f64x2 {
    /// Independent values side by side; every operation acts on each lane.
    #[derive(Clone, Copy, Debug, PartialEq)]
    #[repr(transparent)]
    pub struct Lanes(pub [f64; 2]);
    impl Lanes {
        /// Every lane `c`.
        #[inline(always)]
        #[must_use]
        pub const fn splat(c: f64) -> Self {
            Self([c; 2])
        }
        /// Entry `k` of each lane's storage.
        #[inline]
        #[must_use]
        pub fn gather<const N: usize>(s: &[[f64; N]; 2], k: usize) -> Self {
            let mut r = [0.0; 2];
            for (x, row) in r.iter_mut().zip(s) {
                *x = match row.get(k) {
                    Some(v) => *v,
                    None => 0.0,
                };
            }
            Self(r)
        }
    }
    impl core::ops::Add for Lanes {
        type Output = Self;
        #[inline(always)]
        fn add(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x += y;
            }
            Self(r)
        }
    }
    impl core::ops::Sub for Lanes {
        type Output = Self;
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x -= y;
            }
            Self(r)
        }
    }
    impl core::ops::Mul for Lanes {
        type Output = Self;
        #[inline(always)]
        fn mul(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x *= y;
            }
            Self(r)
        }
    }
    impl core::ops::Div for Lanes {
        type Output = Self;
        #[inline(always)]
        fn div(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x /= y;
            }
            Self(r)
        }
    }
    impl core::ops::Neg for Lanes {
        type Output = Self;
        #[inline(always)]
        fn neg(self) -> Self {
            let mut r = self.0;
            for x in &mut r {
                *x = -*x;
            }
            Self(r)
        }
    }
    /// The arguments of the SE(3) tracking law: the state `(R, x, π, p)`, the desired state and
    /// feed-forward, the inverse inertia and the gains.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct TrackingArgs {
        /// Attitude `R` (body to inertial).
        ///
        /// `QuatRotation`: unit quaternion `[x, y, z, w]`. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub q: [Lanes; 4],
        /// Position `x` (inertial, m).
        ///
        /// `Vector3`: entries.
        pub x: [Lanes; 3],
        /// Angular momentum `π` (body).
        ///
        /// `Vector3`: entries.
        pub pi: [Lanes; 3],
        /// Linear momentum `p` (body).
        ///
        /// `Vector3`: entries.
        pub p: [Lanes; 3],
        /// Desired attitude `R_d`.
        ///
        /// `QuatRotation`: unit quaternion `[x, y, z, w]`. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub q_d: [Lanes; 4],
        /// Desired position `x_d`.
        ///
        /// `Vector3`: entries.
        pub x_d: [Lanes; 3],
        /// Desired angular momentum `π_d`.
        ///
        /// `Vector3`: entries.
        pub pi_d: [Lanes; 3],
        /// Desired linear momentum `p_d`.
        ///
        /// `Vector3`: entries.
        pub p_d: [Lanes; 3],
        /// Feed-forward torque `τ_d` (`W_d = Ṗ_d - ad*_{U_d} P_d`, rotation part).
        ///
        /// `Vector3`: entries.
        pub tau_d: [Lanes; 3],
        /// Feed-forward force `f_d`.
        ///
        /// `Vector3`: entries.
        pub f_d: [Lanes; 3],
        /// Inverse inertia `𝕀⁻¹` (rotation first; symmetric positive definite).
        ///
        /// `Matrix6`: row-major.
        pub i_inv: [[Lanes; 6]; 6],
        /// Diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks).
        ///
        /// `Vector3`: entries.
        pub k_rp: [Lanes; 3],
        /// `K^R_d` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_rd: [[Lanes; 3]; 3],
        /// `K^x_p` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_xp: [[Lanes; 3]; 3],
        /// `K^x_d` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_xd: [[Lanes; 3]; 3],
    }
    impl TrackingArgs {
        /// The arguments of `W` states side by side: lane `l` is `states[l]`.
        #[must_use]
        #[allow(
            clippy::too_many_lines,
            clippy::similar_names,
            clippy::many_single_char_names
        )]
        pub fn from_lanes(states: &[super::f64::TrackingArgs; 2]) -> Self {
            let st: [[f64; 98]; 2] = states.map(|a| a.to_storage());
            let q_0 = Lanes::gather(&st, 0);
            let q_1 = Lanes::gather(&st, 1);
            let q_2 = Lanes::gather(&st, 2);
            let q_3 = Lanes::gather(&st, 3);
            let x_0 = Lanes::gather(&st, 4);
            let x_1 = Lanes::gather(&st, 5);
            let x_2 = Lanes::gather(&st, 6);
            let pi_0 = Lanes::gather(&st, 7);
            let pi_1 = Lanes::gather(&st, 8);
            let pi_2 = Lanes::gather(&st, 9);
            let p_0 = Lanes::gather(&st, 10);
            let p_1 = Lanes::gather(&st, 11);
            let p_2 = Lanes::gather(&st, 12);
            let q_d_0 = Lanes::gather(&st, 13);
            let q_d_1 = Lanes::gather(&st, 14);
            let q_d_2 = Lanes::gather(&st, 15);
            let q_d_3 = Lanes::gather(&st, 16);
            let x_d_0 = Lanes::gather(&st, 17);
            let x_d_1 = Lanes::gather(&st, 18);
            let x_d_2 = Lanes::gather(&st, 19);
            let pi_d_0 = Lanes::gather(&st, 20);
            let pi_d_1 = Lanes::gather(&st, 21);
            let pi_d_2 = Lanes::gather(&st, 22);
            let p_d_0 = Lanes::gather(&st, 23);
            let p_d_1 = Lanes::gather(&st, 24);
            let p_d_2 = Lanes::gather(&st, 25);
            let tau_d_0 = Lanes::gather(&st, 26);
            let tau_d_1 = Lanes::gather(&st, 27);
            let tau_d_2 = Lanes::gather(&st, 28);
            let f_d_0 = Lanes::gather(&st, 29);
            let f_d_1 = Lanes::gather(&st, 30);
            let f_d_2 = Lanes::gather(&st, 31);
            let i_inv_0_0 = Lanes::gather(&st, 32);
            let i_inv_0_1 = Lanes::gather(&st, 33);
            let i_inv_0_2 = Lanes::gather(&st, 34);
            let i_inv_0_3 = Lanes::gather(&st, 35);
            let i_inv_0_4 = Lanes::gather(&st, 36);
            let i_inv_0_5 = Lanes::gather(&st, 37);
            let i_inv_1_0 = Lanes::gather(&st, 38);
            let i_inv_1_1 = Lanes::gather(&st, 39);
            let i_inv_1_2 = Lanes::gather(&st, 40);
            let i_inv_1_3 = Lanes::gather(&st, 41);
            let i_inv_1_4 = Lanes::gather(&st, 42);
            let i_inv_1_5 = Lanes::gather(&st, 43);
            let i_inv_2_0 = Lanes::gather(&st, 44);
            let i_inv_2_1 = Lanes::gather(&st, 45);
            let i_inv_2_2 = Lanes::gather(&st, 46);
            let i_inv_2_3 = Lanes::gather(&st, 47);
            let i_inv_2_4 = Lanes::gather(&st, 48);
            let i_inv_2_5 = Lanes::gather(&st, 49);
            let i_inv_3_0 = Lanes::gather(&st, 50);
            let i_inv_3_1 = Lanes::gather(&st, 51);
            let i_inv_3_2 = Lanes::gather(&st, 52);
            let i_inv_3_3 = Lanes::gather(&st, 53);
            let i_inv_3_4 = Lanes::gather(&st, 54);
            let i_inv_3_5 = Lanes::gather(&st, 55);
            let i_inv_4_0 = Lanes::gather(&st, 56);
            let i_inv_4_1 = Lanes::gather(&st, 57);
            let i_inv_4_2 = Lanes::gather(&st, 58);
            let i_inv_4_3 = Lanes::gather(&st, 59);
            let i_inv_4_4 = Lanes::gather(&st, 60);
            let i_inv_4_5 = Lanes::gather(&st, 61);
            let i_inv_5_0 = Lanes::gather(&st, 62);
            let i_inv_5_1 = Lanes::gather(&st, 63);
            let i_inv_5_2 = Lanes::gather(&st, 64);
            let i_inv_5_3 = Lanes::gather(&st, 65);
            let i_inv_5_4 = Lanes::gather(&st, 66);
            let i_inv_5_5 = Lanes::gather(&st, 67);
            let k_rp_0 = Lanes::gather(&st, 68);
            let k_rp_1 = Lanes::gather(&st, 69);
            let k_rp_2 = Lanes::gather(&st, 70);
            let k_rd_0_0 = Lanes::gather(&st, 71);
            let k_rd_0_1 = Lanes::gather(&st, 72);
            let k_rd_0_2 = Lanes::gather(&st, 73);
            let k_rd_1_0 = Lanes::gather(&st, 74);
            let k_rd_1_1 = Lanes::gather(&st, 75);
            let k_rd_1_2 = Lanes::gather(&st, 76);
            let k_rd_2_0 = Lanes::gather(&st, 77);
            let k_rd_2_1 = Lanes::gather(&st, 78);
            let k_rd_2_2 = Lanes::gather(&st, 79);
            let k_xp_0_0 = Lanes::gather(&st, 80);
            let k_xp_0_1 = Lanes::gather(&st, 81);
            let k_xp_0_2 = Lanes::gather(&st, 82);
            let k_xp_1_0 = Lanes::gather(&st, 83);
            let k_xp_1_1 = Lanes::gather(&st, 84);
            let k_xp_1_2 = Lanes::gather(&st, 85);
            let k_xp_2_0 = Lanes::gather(&st, 86);
            let k_xp_2_1 = Lanes::gather(&st, 87);
            let k_xp_2_2 = Lanes::gather(&st, 88);
            let k_xd_0_0 = Lanes::gather(&st, 89);
            let k_xd_0_1 = Lanes::gather(&st, 90);
            let k_xd_0_2 = Lanes::gather(&st, 91);
            let k_xd_1_0 = Lanes::gather(&st, 92);
            let k_xd_1_1 = Lanes::gather(&st, 93);
            let k_xd_1_2 = Lanes::gather(&st, 94);
            let k_xd_2_0 = Lanes::gather(&st, 95);
            let k_xd_2_1 = Lanes::gather(&st, 96);
            let k_xd_2_2 = Lanes::gather(&st, 97);
            Self {
                q: [q_0, q_1, q_2, q_3],
                x: [x_0, x_1, x_2],
                pi: [pi_0, pi_1, pi_2],
                p: [p_0, p_1, p_2],
                q_d: [q_d_0, q_d_1, q_d_2, q_d_3],
                x_d: [x_d_0, x_d_1, x_d_2],
                pi_d: [pi_d_0, pi_d_1, pi_d_2],
                p_d: [p_d_0, p_d_1, p_d_2],
                tau_d: [tau_d_0, tau_d_1, tau_d_2],
                f_d: [f_d_0, f_d_1, f_d_2],
                i_inv: [
                    [i_inv_0_0, i_inv_0_1, i_inv_0_2, i_inv_0_3, i_inv_0_4, i_inv_0_5],
                    [i_inv_1_0, i_inv_1_1, i_inv_1_2, i_inv_1_3, i_inv_1_4, i_inv_1_5],
                    [i_inv_2_0, i_inv_2_1, i_inv_2_2, i_inv_2_3, i_inv_2_4, i_inv_2_5],
                    [i_inv_3_0, i_inv_3_1, i_inv_3_2, i_inv_3_3, i_inv_3_4, i_inv_3_5],
                    [i_inv_4_0, i_inv_4_1, i_inv_4_2, i_inv_4_3, i_inv_4_4, i_inv_4_5],
                    [i_inv_5_0, i_inv_5_1, i_inv_5_2, i_inv_5_3, i_inv_5_4, i_inv_5_5],
                ],
                k_rp: [k_rp_0, k_rp_1, k_rp_2],
                k_rd: [
                    [k_rd_0_0, k_rd_0_1, k_rd_0_2],
                    [k_rd_1_0, k_rd_1_1, k_rd_1_2],
                    [k_rd_2_0, k_rd_2_1, k_rd_2_2],
                ],
                k_xp: [
                    [k_xp_0_0, k_xp_0_1, k_xp_0_2],
                    [k_xp_1_0, k_xp_1_1, k_xp_1_2],
                    [k_xp_2_0, k_xp_2_1, k_xp_2_2],
                ],
                k_xd: [
                    [k_xd_0_0, k_xd_0_1, k_xd_0_2],
                    [k_xd_1_0, k_xd_1_1, k_xd_1_2],
                    [k_xd_2_0, k_xd_2_1, k_xd_2_2],
                ],
            }
        }
    }
    /// The lanes form of [`super::f64::control_law`]: 2 states side by side, lane `l` of each output that function of lane `l` of the arguments, bit for bit.
    #[inline]
    #[must_use]
    #[allow(clippy::similar_names, clippy::unreadable_literal, clippy::too_many_lines)]
    pub fn control_law(args: &TrackingArgs) -> [Lanes; 6] {
        let TrackingArgs {
            q: [q_0,
            q_1,
            q_2,
            q_3,
            ],
            x: [x_0,
            x_1,
            x_2,
            ],
            pi: [pi_0,
            pi_1,
            pi_2,
            ],
            p: [p_0,
            p_1,
            p_2,
            ],
            q_d: [q_d_0,
            q_d_1,
            q_d_2,
            q_d_3,
            ],
            x_d: [x_d_0,
            x_d_1,
            x_d_2,
            ],
            pi_d: [pi_d_0,
            pi_d_1,
            pi_d_2,
            ],
            p_d: [p_d_0,
            p_d_1,
            p_d_2,
            ],
            tau_d: [tau_d_0,
            tau_d_1,
            tau_d_2,
            ],
            f_d: [f_d_0,
            f_d_1,
            f_d_2,
            ],
            i_inv: [[i_inv_0_0,
            i_inv_0_1,
            i_inv_0_2,
            i_inv_0_3,
            i_inv_0_4,
            i_inv_0_5,
            ],
            [i_inv_1_0,
            i_inv_1_1,
            i_inv_1_2,
            i_inv_1_3,
            i_inv_1_4,
            i_inv_1_5,
            ],
            [i_inv_2_0,
            i_inv_2_1,
            i_inv_2_2,
            i_inv_2_3,
            i_inv_2_4,
            i_inv_2_5,
            ],
            [i_inv_3_0,
            i_inv_3_1,
            i_inv_3_2,
            i_inv_3_3,
            i_inv_3_4,
            i_inv_3_5,
            ],
            [i_inv_4_0,
            i_inv_4_1,
            i_inv_4_2,
            i_inv_4_3,
            i_inv_4_4,
            i_inv_4_5,
            ],
            [i_inv_5_0,
            i_inv_5_1,
            i_inv_5_2,
            i_inv_5_3,
            i_inv_5_4,
            i_inv_5_5,
            ],
            ],
            k_rp: [k_rp_0,
            k_rp_1,
            k_rp_2,
            ],
            k_rd: [[k_rd_0_0,
            k_rd_0_1,
            k_rd_0_2,
            ],
            [k_rd_1_0,
            k_rd_1_1,
            k_rd_1_2,
            ],
            [k_rd_2_0,
            k_rd_2_1,
            k_rd_2_2,
            ],
            ],
            k_xp: [[k_xp_0_0,
            k_xp_0_1,
            k_xp_0_2,
            ],
            [k_xp_1_0,
            k_xp_1_1,
            k_xp_1_2,
            ],
            [k_xp_2_0,
            k_xp_2_1,
            k_xp_2_2,
            ],
            ],
            k_xd: [[k_xd_0_0,
            k_xd_0_1,
            k_xd_0_2,
            ],
            [k_xd_1_0,
            k_xd_1_1,
            k_xd_1_2,
            ],
            [k_xd_2_0,
            k_xd_2_1,
            k_xd_2_2,
            ],
            ],
        } = *args;
        let t99 = q_d_0 + q_d_0;
        let t100 = q_d_1 + q_d_1;
        let t101 = q_d_2 + q_d_2;
        let t103 = q_d_1 * t100;
        let t104 = q_d_2 * t101;
        let t105 = q_d_0 * t100;
        let t106 = q_d_0 * t101;
        let t107 = q_d_1 * t101;
        let t108 = q_d_3 * t99;
        let t109 = q_d_3 * t100;
        let t110 = q_d_3 * t101;
        let t111 = Lanes::splat(1.0) - q_d_0 * t99;
        let t113 = Lanes::splat(1.0) - (t103 + t104);
        let t114 = t105 - t110;
        let t115 = t106 + t109;
        let t116 = t105 + t110;
        let t117 = t111 - t104;
        let t118 = t107 - t108;
        let t119 = t106 - t109;
        let t120 = t107 + t108;
        let t121 = t111 - t103;
        let t128 = q_3 * q_d_3 + q_0 * q_d_0 + q_1 * q_d_1 + q_2 * q_d_2;
        let t135 = q_0 * q_d_3 - q_3 * q_d_0 - q_1 * q_d_2 + q_2 * q_d_1;
        let t142 = q_1 * q_d_3 - q_3 * q_d_1 - q_2 * q_d_0 + q_0 * q_d_2;
        let t149 = q_2 * q_d_3 - q_3 * q_d_2 - q_0 * q_d_1 + q_1 * q_d_0;
        let t150 = t135 + t135;
        let t151 = t142 + t142;
        let t152 = t149 + t149;
        let t154 = t142 * t151;
        let t155 = t149 * t152;
        let t156 = t135 * t151;
        let t157 = t135 * t152;
        let t158 = t142 * t152;
        let t159 = t128 * t150;
        let t160 = t128 * t151;
        let t161 = t128 * t152;
        let t162 = Lanes::splat(1.0) - t135 * t150;
        let t164 = Lanes::splat(1.0) - (t154 + t155);
        let t165 = t156 - t161;
        let t166 = t157 + t160;
        let t167 = t156 + t161;
        let t168 = t162 - t155;
        let t169 = t158 - t159;
        let t170 = t157 - t160;
        let t171 = t158 + t159;
        let t172 = t162 - t154;
        let t188 = x_0 - (x_d_0 * t164 + x_d_1 * t165 + x_d_2 * t166);
        let t189 = x_1 - (x_d_0 * t167 + x_d_1 * t168 + x_d_2 * t169);
        let t190 = x_2 - (x_d_0 * t170 + x_d_1 * t171 + x_d_2 * t172);
        let t191 = pi_0 - pi_d_0;
        let t192 = pi_1 - pi_d_1;
        let t193 = pi_2 - pi_d_2;
        let t194 = p_0 - p_d_0;
        let t195 = p_1 - p_d_1;
        let t196 = p_2 - p_d_2;
        let t252 = i_inv_0_0 * t191 + i_inv_0_1 * t192 + i_inv_0_2 * t193
            + i_inv_0_3 * t194 + i_inv_0_4 * t195 + i_inv_0_5 * t196;
        let t254 = i_inv_1_0 * t191 + i_inv_1_1 * t192 + i_inv_1_2 * t193
            + i_inv_1_3 * t194 + i_inv_1_4 * t195 + i_inv_1_5 * t196;
        let t256 = i_inv_2_0 * t191 + i_inv_2_1 * t192 + i_inv_2_2 * t193
            + i_inv_2_3 * t194 + i_inv_2_4 * t195 + i_inv_2_5 * t196;
        let t258 = i_inv_3_0 * t191 + i_inv_3_1 * t192 + i_inv_3_2 * t193
            + i_inv_3_3 * t194 + i_inv_3_4 * t195 + i_inv_3_5 * t196;
        let t260 = i_inv_4_0 * t191 + i_inv_4_1 * t192 + i_inv_4_2 * t193
            + i_inv_4_3 * t194 + i_inv_4_4 * t195 + i_inv_4_5 * t196;
        let t262 = i_inv_5_0 * t191 + i_inv_5_1 * t192 + i_inv_5_2 * t193
            + i_inv_5_3 * t194 + i_inv_5_4 * t195 + i_inv_5_5 * t196;
        let t318 = pi_d_0 * i_inv_0_0 + pi_d_1 * i_inv_0_1 + pi_d_2 * i_inv_0_2
            + p_d_0 * i_inv_0_3 + p_d_1 * i_inv_0_4 + p_d_2 * i_inv_0_5;
        let t320 = pi_d_0 * i_inv_1_0 + pi_d_1 * i_inv_1_1 + pi_d_2 * i_inv_1_2
            + p_d_0 * i_inv_1_3 + p_d_1 * i_inv_1_4 + p_d_2 * i_inv_1_5;
        let t322 = pi_d_0 * i_inv_2_0 + pi_d_1 * i_inv_2_1 + pi_d_2 * i_inv_2_2
            + p_d_0 * i_inv_2_3 + p_d_1 * i_inv_2_4 + p_d_2 * i_inv_2_5;
        let t324 = pi_d_0 * i_inv_3_0 + pi_d_1 * i_inv_3_1 + pi_d_2 * i_inv_3_2
            + p_d_0 * i_inv_3_3 + p_d_1 * i_inv_3_4 + p_d_2 * i_inv_3_5;
        let t326 = pi_d_0 * i_inv_4_0 + pi_d_1 * i_inv_4_1 + pi_d_2 * i_inv_4_2
            + p_d_0 * i_inv_4_3 + p_d_1 * i_inv_4_4 + p_d_2 * i_inv_4_5;
        let t328 = pi_d_0 * i_inv_5_0 + pi_d_1 * i_inv_5_1 + pi_d_2 * i_inv_5_2
            + p_d_0 * i_inv_5_3 + p_d_1 * i_inv_5_4 + p_d_2 * i_inv_5_5;
        let t339 = t113 * t252 + t114 * t254 + t115 * t256;
        let t341 = t116 * t252 + t117 * t254 + t118 * t256;
        let t343 = t119 * t252 + t120 * t254 + t121 * t256;
        let t368 = x_d_1 * t343 - x_d_2 * t341
            + (t113 * t258 + t114 * t260 + t115 * t262);
        let t369 = x_d_2 * t339 - x_d_0 * t343
            + (t116 * t258 + t117 * t260 + t118 * t262);
        let t370 = x_d_0 * t341 - x_d_1 * t339
            + (t119 * t258 + t120 * t260 + t121 * t262);
        let t424 = k_xp_0_0 * t188 + k_xp_0_1 * t189 + k_xp_0_2 * t190;
        let t426 = k_xp_1_0 * t188 + k_xp_1_1 * t189 + k_xp_1_2 * t190;
        let t428 = k_xp_2_0 * t188 + k_xp_2_1 * t189 + k_xp_2_2 * t190;
        let t447 = k_xd_0_0 * t368 + k_xd_0_1 * t369 + k_xd_0_2 * t370
            + (t170 * t428 + (t164 * t424 + t167 * t426));
        let t448 = k_xd_1_0 * t368 + k_xd_1_1 * t369 + k_xd_1_2 * t370
            + (t171 * t428 + (t165 * t424 + t168 * t426));
        let t449 = k_xd_2_0 * t368 + k_xd_2_1 * t369 + k_xd_2_2 * t370
            + (t172 * t428 + (t166 * t424 + t169 * t426));
        let t459 = k_rd_0_0 * t339 + k_rd_0_1 * t341 + k_rd_0_2 * t343
            + Lanes::splat(0.5) * (k_rp_2 * t171 - k_rp_1 * t169)
            - (x_d_1 * t449 - x_d_2 * t448);
        let t460 = k_rd_1_0 * t339 + k_rd_1_1 * t341 + k_rd_1_2 * t343
            + Lanes::splat(0.5) * (k_rp_0 * t166 - k_rp_2 * t170)
            - (x_d_2 * t447 - x_d_0 * t449);
        let t461 = k_rd_2_0 * t339 + k_rd_2_1 * t341 + k_rd_2_2 * t343
            + Lanes::splat(0.5) * (k_rp_1 * t167 - k_rp_0 * t165)
            - (x_d_0 * t448 - x_d_1 * t447);
        [
            tau_d_0 - (t192 * t322 - t193 * t320 + (t195 * t328 - t196 * t326))
                - (pi_d_1 * t256 - pi_d_2 * t254 + (p_d_1 * t262 - p_d_2 * t260))
                - (t119 * t461 + (t113 * t459 + t116 * t460)),
            tau_d_1 - (t193 * t318 - t191 * t322 + (t196 * t324 - t194 * t328))
                - (pi_d_2 * t252 - pi_d_0 * t256 + (p_d_2 * t258 - p_d_0 * t262))
                - (t120 * t461 + (t114 * t459 + t117 * t460)),
            tau_d_2 - (t191 * t320 - t192 * t318 + (t194 * t326 - t195 * t324))
                - (pi_d_0 * t254 - pi_d_1 * t252 + (p_d_0 * t260 - p_d_1 * t258))
                - (t121 * t461 + (t115 * t459 + t118 * t460)),
            f_d_0 - (t195 * t322 - t196 * t320) - (p_d_1 * t256 - p_d_2 * t254)
                - (t119 * t449 + (t113 * t447 + t116 * t448)),
            f_d_1 - (t196 * t318 - t194 * t322) - (p_d_2 * t252 - p_d_0 * t256)
                - (t120 * t449 + (t114 * t447 + t117 * t448)),
            f_d_2 - (t194 * t320 - t195 * t318) - (p_d_0 * t254 - p_d_1 * t252)
                - (t121 * t449 + (t115 * t447 + t118 * t448)),
        ]
    }
}
/// The lanes form in `f64`, 4 lanes: the functions of module `f64` on 4 states at once, each scalar a `Lanes` (structure of arrays).
pub mod f64x4 {
    /// Independent values side by side; every operation acts on each lane.
    #[derive(Clone, Copy, Debug, PartialEq)]
    #[repr(transparent)]
    pub struct Lanes(pub [f64; 4]);
    impl Lanes {
        /// Every lane `c`.
        #[inline(always)]
        #[must_use]
        pub const fn splat(c: f64) -> Self {
            Self([c; 4])
        }
        /// Entry `k` of each lane's storage.
        #[inline]
        #[must_use]
        pub fn gather<const N: usize>(s: &[[f64; N]; 4], k: usize) -> Self {
            let mut r = [0.0; 4];
            for (x, row) in r.iter_mut().zip(s) {
                *x = match row.get(k) {
                    Some(v) => *v,
                    None => 0.0,
                };
            }
            Self(r)
        }
    }
    impl core::ops::Add for Lanes {
        type Output = Self;
        #[inline(always)]
        fn add(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x += y;
            }
            Self(r)
        }
    }
    impl core::ops::Sub for Lanes {
        type Output = Self;
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x -= y;
            }
            Self(r)
        }
    }
    impl core::ops::Mul for Lanes {
        type Output = Self;
        #[inline(always)]
        fn mul(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x *= y;
            }
            Self(r)
        }
    }
    impl core::ops::Div for Lanes {
        type Output = Self;
        #[inline(always)]
        fn div(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x /= y;
            }
            Self(r)
        }
    }
    impl core::ops::Neg for Lanes {
        type Output = Self;
        #[inline(always)]
        fn neg(self) -> Self {
            let mut r = self.0;
            for x in &mut r {
                *x = -*x;
            }
            Self(r)
        }
    }
    /// The arguments of the SE(3) tracking law: the state `(R, x, π, p)`, the desired state and
    /// feed-forward, the inverse inertia and the gains.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct TrackingArgs {
        /// Attitude `R` (body to inertial).
        ///
        /// `QuatRotation`: unit quaternion `[x, y, z, w]`. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub q: [Lanes; 4],
        /// Position `x` (inertial, m).
        ///
        /// `Vector3`: entries.
        pub x: [Lanes; 3],
        /// Angular momentum `π` (body).
        ///
        /// `Vector3`: entries.
        pub pi: [Lanes; 3],
        /// Linear momentum `p` (body).
        ///
        /// `Vector3`: entries.
        pub p: [Lanes; 3],
        /// Desired attitude `R_d`.
        ///
        /// `QuatRotation`: unit quaternion `[x, y, z, w]`. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub q_d: [Lanes; 4],
        /// Desired position `x_d`.
        ///
        /// `Vector3`: entries.
        pub x_d: [Lanes; 3],
        /// Desired angular momentum `π_d`.
        ///
        /// `Vector3`: entries.
        pub pi_d: [Lanes; 3],
        /// Desired linear momentum `p_d`.
        ///
        /// `Vector3`: entries.
        pub p_d: [Lanes; 3],
        /// Feed-forward torque `τ_d` (`W_d = Ṗ_d - ad*_{U_d} P_d`, rotation part).
        ///
        /// `Vector3`: entries.
        pub tau_d: [Lanes; 3],
        /// Feed-forward force `f_d`.
        ///
        /// `Vector3`: entries.
        pub f_d: [Lanes; 3],
        /// Inverse inertia `𝕀⁻¹` (rotation first; symmetric positive definite).
        ///
        /// `Matrix6`: row-major.
        pub i_inv: [[Lanes; 6]; 6],
        /// Diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks).
        ///
        /// `Vector3`: entries.
        pub k_rp: [Lanes; 3],
        /// `K^R_d` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_rd: [[Lanes; 3]; 3],
        /// `K^x_p` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_xp: [[Lanes; 3]; 3],
        /// `K^x_d` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_xd: [[Lanes; 3]; 3],
    }
    impl TrackingArgs {
        /// The arguments of `W` states side by side: lane `l` is `states[l]`.
        #[must_use]
        #[allow(
            clippy::too_many_lines,
            clippy::similar_names,
            clippy::many_single_char_names
        )]
        pub fn from_lanes(states: &[super::f64::TrackingArgs; 4]) -> Self {
            let st: [[f64; 98]; 4] = states.map(|a| a.to_storage());
            let q_0 = Lanes::gather(&st, 0);
            let q_1 = Lanes::gather(&st, 1);
            let q_2 = Lanes::gather(&st, 2);
            let q_3 = Lanes::gather(&st, 3);
            let x_0 = Lanes::gather(&st, 4);
            let x_1 = Lanes::gather(&st, 5);
            let x_2 = Lanes::gather(&st, 6);
            let pi_0 = Lanes::gather(&st, 7);
            let pi_1 = Lanes::gather(&st, 8);
            let pi_2 = Lanes::gather(&st, 9);
            let p_0 = Lanes::gather(&st, 10);
            let p_1 = Lanes::gather(&st, 11);
            let p_2 = Lanes::gather(&st, 12);
            let q_d_0 = Lanes::gather(&st, 13);
            let q_d_1 = Lanes::gather(&st, 14);
            let q_d_2 = Lanes::gather(&st, 15);
            let q_d_3 = Lanes::gather(&st, 16);
            let x_d_0 = Lanes::gather(&st, 17);
            let x_d_1 = Lanes::gather(&st, 18);
            let x_d_2 = Lanes::gather(&st, 19);
            let pi_d_0 = Lanes::gather(&st, 20);
            let pi_d_1 = Lanes::gather(&st, 21);
            let pi_d_2 = Lanes::gather(&st, 22);
            let p_d_0 = Lanes::gather(&st, 23);
            let p_d_1 = Lanes::gather(&st, 24);
            let p_d_2 = Lanes::gather(&st, 25);
            let tau_d_0 = Lanes::gather(&st, 26);
            let tau_d_1 = Lanes::gather(&st, 27);
            let tau_d_2 = Lanes::gather(&st, 28);
            let f_d_0 = Lanes::gather(&st, 29);
            let f_d_1 = Lanes::gather(&st, 30);
            let f_d_2 = Lanes::gather(&st, 31);
            let i_inv_0_0 = Lanes::gather(&st, 32);
            let i_inv_0_1 = Lanes::gather(&st, 33);
            let i_inv_0_2 = Lanes::gather(&st, 34);
            let i_inv_0_3 = Lanes::gather(&st, 35);
            let i_inv_0_4 = Lanes::gather(&st, 36);
            let i_inv_0_5 = Lanes::gather(&st, 37);
            let i_inv_1_0 = Lanes::gather(&st, 38);
            let i_inv_1_1 = Lanes::gather(&st, 39);
            let i_inv_1_2 = Lanes::gather(&st, 40);
            let i_inv_1_3 = Lanes::gather(&st, 41);
            let i_inv_1_4 = Lanes::gather(&st, 42);
            let i_inv_1_5 = Lanes::gather(&st, 43);
            let i_inv_2_0 = Lanes::gather(&st, 44);
            let i_inv_2_1 = Lanes::gather(&st, 45);
            let i_inv_2_2 = Lanes::gather(&st, 46);
            let i_inv_2_3 = Lanes::gather(&st, 47);
            let i_inv_2_4 = Lanes::gather(&st, 48);
            let i_inv_2_5 = Lanes::gather(&st, 49);
            let i_inv_3_0 = Lanes::gather(&st, 50);
            let i_inv_3_1 = Lanes::gather(&st, 51);
            let i_inv_3_2 = Lanes::gather(&st, 52);
            let i_inv_3_3 = Lanes::gather(&st, 53);
            let i_inv_3_4 = Lanes::gather(&st, 54);
            let i_inv_3_5 = Lanes::gather(&st, 55);
            let i_inv_4_0 = Lanes::gather(&st, 56);
            let i_inv_4_1 = Lanes::gather(&st, 57);
            let i_inv_4_2 = Lanes::gather(&st, 58);
            let i_inv_4_3 = Lanes::gather(&st, 59);
            let i_inv_4_4 = Lanes::gather(&st, 60);
            let i_inv_4_5 = Lanes::gather(&st, 61);
            let i_inv_5_0 = Lanes::gather(&st, 62);
            let i_inv_5_1 = Lanes::gather(&st, 63);
            let i_inv_5_2 = Lanes::gather(&st, 64);
            let i_inv_5_3 = Lanes::gather(&st, 65);
            let i_inv_5_4 = Lanes::gather(&st, 66);
            let i_inv_5_5 = Lanes::gather(&st, 67);
            let k_rp_0 = Lanes::gather(&st, 68);
            let k_rp_1 = Lanes::gather(&st, 69);
            let k_rp_2 = Lanes::gather(&st, 70);
            let k_rd_0_0 = Lanes::gather(&st, 71);
            let k_rd_0_1 = Lanes::gather(&st, 72);
            let k_rd_0_2 = Lanes::gather(&st, 73);
            let k_rd_1_0 = Lanes::gather(&st, 74);
            let k_rd_1_1 = Lanes::gather(&st, 75);
            let k_rd_1_2 = Lanes::gather(&st, 76);
            let k_rd_2_0 = Lanes::gather(&st, 77);
            let k_rd_2_1 = Lanes::gather(&st, 78);
            let k_rd_2_2 = Lanes::gather(&st, 79);
            let k_xp_0_0 = Lanes::gather(&st, 80);
            let k_xp_0_1 = Lanes::gather(&st, 81);
            let k_xp_0_2 = Lanes::gather(&st, 82);
            let k_xp_1_0 = Lanes::gather(&st, 83);
            let k_xp_1_1 = Lanes::gather(&st, 84);
            let k_xp_1_2 = Lanes::gather(&st, 85);
            let k_xp_2_0 = Lanes::gather(&st, 86);
            let k_xp_2_1 = Lanes::gather(&st, 87);
            let k_xp_2_2 = Lanes::gather(&st, 88);
            let k_xd_0_0 = Lanes::gather(&st, 89);
            let k_xd_0_1 = Lanes::gather(&st, 90);
            let k_xd_0_2 = Lanes::gather(&st, 91);
            let k_xd_1_0 = Lanes::gather(&st, 92);
            let k_xd_1_1 = Lanes::gather(&st, 93);
            let k_xd_1_2 = Lanes::gather(&st, 94);
            let k_xd_2_0 = Lanes::gather(&st, 95);
            let k_xd_2_1 = Lanes::gather(&st, 96);
            let k_xd_2_2 = Lanes::gather(&st, 97);
            Self {
                q: [q_0, q_1, q_2, q_3],
                x: [x_0, x_1, x_2],
                pi: [pi_0, pi_1, pi_2],
                p: [p_0, p_1, p_2],
                q_d: [q_d_0, q_d_1, q_d_2, q_d_3],
                x_d: [x_d_0, x_d_1, x_d_2],
                pi_d: [pi_d_0, pi_d_1, pi_d_2],
                p_d: [p_d_0, p_d_1, p_d_2],
                tau_d: [tau_d_0, tau_d_1, tau_d_2],
                f_d: [f_d_0, f_d_1, f_d_2],
                i_inv: [
                    [i_inv_0_0, i_inv_0_1, i_inv_0_2, i_inv_0_3, i_inv_0_4, i_inv_0_5],
                    [i_inv_1_0, i_inv_1_1, i_inv_1_2, i_inv_1_3, i_inv_1_4, i_inv_1_5],
                    [i_inv_2_0, i_inv_2_1, i_inv_2_2, i_inv_2_3, i_inv_2_4, i_inv_2_5],
                    [i_inv_3_0, i_inv_3_1, i_inv_3_2, i_inv_3_3, i_inv_3_4, i_inv_3_5],
                    [i_inv_4_0, i_inv_4_1, i_inv_4_2, i_inv_4_3, i_inv_4_4, i_inv_4_5],
                    [i_inv_5_0, i_inv_5_1, i_inv_5_2, i_inv_5_3, i_inv_5_4, i_inv_5_5],
                ],
                k_rp: [k_rp_0, k_rp_1, k_rp_2],
                k_rd: [
                    [k_rd_0_0, k_rd_0_1, k_rd_0_2],
                    [k_rd_1_0, k_rd_1_1, k_rd_1_2],
                    [k_rd_2_0, k_rd_2_1, k_rd_2_2],
                ],
                k_xp: [
                    [k_xp_0_0, k_xp_0_1, k_xp_0_2],
                    [k_xp_1_0, k_xp_1_1, k_xp_1_2],
                    [k_xp_2_0, k_xp_2_1, k_xp_2_2],
                ],
                k_xd: [
                    [k_xd_0_0, k_xd_0_1, k_xd_0_2],
                    [k_xd_1_0, k_xd_1_1, k_xd_1_2],
                    [k_xd_2_0, k_xd_2_1, k_xd_2_2],
                ],
            }
        }
    }
    /// The lanes form of [`super::f64::control_law`]: 4 states side by side, lane `l` of each output that function of lane `l` of the arguments, bit for bit.
    #[inline]
    #[must_use]
    #[allow(clippy::similar_names, clippy::unreadable_literal, clippy::too_many_lines)]
    pub fn control_law(args: &TrackingArgs) -> [Lanes; 6] {
        let TrackingArgs {
            q: [q_0,
            q_1,
            q_2,
            q_3,
            ],
            x: [x_0,
            x_1,
            x_2,
            ],
            pi: [pi_0,
            pi_1,
            pi_2,
            ],
            p: [p_0,
            p_1,
            p_2,
            ],
            q_d: [q_d_0,
            q_d_1,
            q_d_2,
            q_d_3,
            ],
            x_d: [x_d_0,
            x_d_1,
            x_d_2,
            ],
            pi_d: [pi_d_0,
            pi_d_1,
            pi_d_2,
            ],
            p_d: [p_d_0,
            p_d_1,
            p_d_2,
            ],
            tau_d: [tau_d_0,
            tau_d_1,
            tau_d_2,
            ],
            f_d: [f_d_0,
            f_d_1,
            f_d_2,
            ],
            i_inv: [[i_inv_0_0,
            i_inv_0_1,
            i_inv_0_2,
            i_inv_0_3,
            i_inv_0_4,
            i_inv_0_5,
            ],
            [i_inv_1_0,
            i_inv_1_1,
            i_inv_1_2,
            i_inv_1_3,
            i_inv_1_4,
            i_inv_1_5,
            ],
            [i_inv_2_0,
            i_inv_2_1,
            i_inv_2_2,
            i_inv_2_3,
            i_inv_2_4,
            i_inv_2_5,
            ],
            [i_inv_3_0,
            i_inv_3_1,
            i_inv_3_2,
            i_inv_3_3,
            i_inv_3_4,
            i_inv_3_5,
            ],
            [i_inv_4_0,
            i_inv_4_1,
            i_inv_4_2,
            i_inv_4_3,
            i_inv_4_4,
            i_inv_4_5,
            ],
            [i_inv_5_0,
            i_inv_5_1,
            i_inv_5_2,
            i_inv_5_3,
            i_inv_5_4,
            i_inv_5_5,
            ],
            ],
            k_rp: [k_rp_0,
            k_rp_1,
            k_rp_2,
            ],
            k_rd: [[k_rd_0_0,
            k_rd_0_1,
            k_rd_0_2,
            ],
            [k_rd_1_0,
            k_rd_1_1,
            k_rd_1_2,
            ],
            [k_rd_2_0,
            k_rd_2_1,
            k_rd_2_2,
            ],
            ],
            k_xp: [[k_xp_0_0,
            k_xp_0_1,
            k_xp_0_2,
            ],
            [k_xp_1_0,
            k_xp_1_1,
            k_xp_1_2,
            ],
            [k_xp_2_0,
            k_xp_2_1,
            k_xp_2_2,
            ],
            ],
            k_xd: [[k_xd_0_0,
            k_xd_0_1,
            k_xd_0_2,
            ],
            [k_xd_1_0,
            k_xd_1_1,
            k_xd_1_2,
            ],
            [k_xd_2_0,
            k_xd_2_1,
            k_xd_2_2,
            ],
            ],
        } = *args;
        let t99 = q_d_0 + q_d_0;
        let t100 = q_d_1 + q_d_1;
        let t101 = q_d_2 + q_d_2;
        let t103 = q_d_1 * t100;
        let t104 = q_d_2 * t101;
        let t105 = q_d_0 * t100;
        let t106 = q_d_0 * t101;
        let t107 = q_d_1 * t101;
        let t108 = q_d_3 * t99;
        let t109 = q_d_3 * t100;
        let t110 = q_d_3 * t101;
        let t111 = Lanes::splat(1.0) - q_d_0 * t99;
        let t113 = Lanes::splat(1.0) - (t103 + t104);
        let t114 = t105 - t110;
        let t115 = t106 + t109;
        let t116 = t105 + t110;
        let t117 = t111 - t104;
        let t118 = t107 - t108;
        let t119 = t106 - t109;
        let t120 = t107 + t108;
        let t121 = t111 - t103;
        let t128 = q_3 * q_d_3 + q_0 * q_d_0 + q_1 * q_d_1 + q_2 * q_d_2;
        let t135 = q_0 * q_d_3 - q_3 * q_d_0 - q_1 * q_d_2 + q_2 * q_d_1;
        let t142 = q_1 * q_d_3 - q_3 * q_d_1 - q_2 * q_d_0 + q_0 * q_d_2;
        let t149 = q_2 * q_d_3 - q_3 * q_d_2 - q_0 * q_d_1 + q_1 * q_d_0;
        let t150 = t135 + t135;
        let t151 = t142 + t142;
        let t152 = t149 + t149;
        let t154 = t142 * t151;
        let t155 = t149 * t152;
        let t156 = t135 * t151;
        let t157 = t135 * t152;
        let t158 = t142 * t152;
        let t159 = t128 * t150;
        let t160 = t128 * t151;
        let t161 = t128 * t152;
        let t162 = Lanes::splat(1.0) - t135 * t150;
        let t164 = Lanes::splat(1.0) - (t154 + t155);
        let t165 = t156 - t161;
        let t166 = t157 + t160;
        let t167 = t156 + t161;
        let t168 = t162 - t155;
        let t169 = t158 - t159;
        let t170 = t157 - t160;
        let t171 = t158 + t159;
        let t172 = t162 - t154;
        let t188 = x_0 - (x_d_0 * t164 + x_d_1 * t165 + x_d_2 * t166);
        let t189 = x_1 - (x_d_0 * t167 + x_d_1 * t168 + x_d_2 * t169);
        let t190 = x_2 - (x_d_0 * t170 + x_d_1 * t171 + x_d_2 * t172);
        let t191 = pi_0 - pi_d_0;
        let t192 = pi_1 - pi_d_1;
        let t193 = pi_2 - pi_d_2;
        let t194 = p_0 - p_d_0;
        let t195 = p_1 - p_d_1;
        let t196 = p_2 - p_d_2;
        let t252 = i_inv_0_0 * t191 + i_inv_0_1 * t192 + i_inv_0_2 * t193
            + i_inv_0_3 * t194 + i_inv_0_4 * t195 + i_inv_0_5 * t196;
        let t254 = i_inv_1_0 * t191 + i_inv_1_1 * t192 + i_inv_1_2 * t193
            + i_inv_1_3 * t194 + i_inv_1_4 * t195 + i_inv_1_5 * t196;
        let t256 = i_inv_2_0 * t191 + i_inv_2_1 * t192 + i_inv_2_2 * t193
            + i_inv_2_3 * t194 + i_inv_2_4 * t195 + i_inv_2_5 * t196;
        let t258 = i_inv_3_0 * t191 + i_inv_3_1 * t192 + i_inv_3_2 * t193
            + i_inv_3_3 * t194 + i_inv_3_4 * t195 + i_inv_3_5 * t196;
        let t260 = i_inv_4_0 * t191 + i_inv_4_1 * t192 + i_inv_4_2 * t193
            + i_inv_4_3 * t194 + i_inv_4_4 * t195 + i_inv_4_5 * t196;
        let t262 = i_inv_5_0 * t191 + i_inv_5_1 * t192 + i_inv_5_2 * t193
            + i_inv_5_3 * t194 + i_inv_5_4 * t195 + i_inv_5_5 * t196;
        let t318 = pi_d_0 * i_inv_0_0 + pi_d_1 * i_inv_0_1 + pi_d_2 * i_inv_0_2
            + p_d_0 * i_inv_0_3 + p_d_1 * i_inv_0_4 + p_d_2 * i_inv_0_5;
        let t320 = pi_d_0 * i_inv_1_0 + pi_d_1 * i_inv_1_1 + pi_d_2 * i_inv_1_2
            + p_d_0 * i_inv_1_3 + p_d_1 * i_inv_1_4 + p_d_2 * i_inv_1_5;
        let t322 = pi_d_0 * i_inv_2_0 + pi_d_1 * i_inv_2_1 + pi_d_2 * i_inv_2_2
            + p_d_0 * i_inv_2_3 + p_d_1 * i_inv_2_4 + p_d_2 * i_inv_2_5;
        let t324 = pi_d_0 * i_inv_3_0 + pi_d_1 * i_inv_3_1 + pi_d_2 * i_inv_3_2
            + p_d_0 * i_inv_3_3 + p_d_1 * i_inv_3_4 + p_d_2 * i_inv_3_5;
        let t326 = pi_d_0 * i_inv_4_0 + pi_d_1 * i_inv_4_1 + pi_d_2 * i_inv_4_2
            + p_d_0 * i_inv_4_3 + p_d_1 * i_inv_4_4 + p_d_2 * i_inv_4_5;
        let t328 = pi_d_0 * i_inv_5_0 + pi_d_1 * i_inv_5_1 + pi_d_2 * i_inv_5_2
            + p_d_0 * i_inv_5_3 + p_d_1 * i_inv_5_4 + p_d_2 * i_inv_5_5;
        let t339 = t113 * t252 + t114 * t254 + t115 * t256;
        let t341 = t116 * t252 + t117 * t254 + t118 * t256;
        let t343 = t119 * t252 + t120 * t254 + t121 * t256;
        let t368 = x_d_1 * t343 - x_d_2 * t341
            + (t113 * t258 + t114 * t260 + t115 * t262);
        let t369 = x_d_2 * t339 - x_d_0 * t343
            + (t116 * t258 + t117 * t260 + t118 * t262);
        let t370 = x_d_0 * t341 - x_d_1 * t339
            + (t119 * t258 + t120 * t260 + t121 * t262);
        let t424 = k_xp_0_0 * t188 + k_xp_0_1 * t189 + k_xp_0_2 * t190;
        let t426 = k_xp_1_0 * t188 + k_xp_1_1 * t189 + k_xp_1_2 * t190;
        let t428 = k_xp_2_0 * t188 + k_xp_2_1 * t189 + k_xp_2_2 * t190;
        let t447 = k_xd_0_0 * t368 + k_xd_0_1 * t369 + k_xd_0_2 * t370
            + (t170 * t428 + (t164 * t424 + t167 * t426));
        let t448 = k_xd_1_0 * t368 + k_xd_1_1 * t369 + k_xd_1_2 * t370
            + (t171 * t428 + (t165 * t424 + t168 * t426));
        let t449 = k_xd_2_0 * t368 + k_xd_2_1 * t369 + k_xd_2_2 * t370
            + (t172 * t428 + (t166 * t424 + t169 * t426));
        let t459 = k_rd_0_0 * t339 + k_rd_0_1 * t341 + k_rd_0_2 * t343
            + Lanes::splat(0.5) * (k_rp_2 * t171 - k_rp_1 * t169)
            - (x_d_1 * t449 - x_d_2 * t448);
        let t460 = k_rd_1_0 * t339 + k_rd_1_1 * t341 + k_rd_1_2 * t343
            + Lanes::splat(0.5) * (k_rp_0 * t166 - k_rp_2 * t170)
            - (x_d_2 * t447 - x_d_0 * t449);
        let t461 = k_rd_2_0 * t339 + k_rd_2_1 * t341 + k_rd_2_2 * t343
            + Lanes::splat(0.5) * (k_rp_1 * t167 - k_rp_0 * t165)
            - (x_d_0 * t448 - x_d_1 * t447);
        [
            tau_d_0 - (t192 * t322 - t193 * t320 + (t195 * t328 - t196 * t326))
                - (pi_d_1 * t256 - pi_d_2 * t254 + (p_d_1 * t262 - p_d_2 * t260))
                - (t119 * t461 + (t113 * t459 + t116 * t460)),
            tau_d_1 - (t193 * t318 - t191 * t322 + (t196 * t324 - t194 * t328))
                - (pi_d_2 * t252 - pi_d_0 * t256 + (p_d_2 * t258 - p_d_0 * t262))
                - (t120 * t461 + (t114 * t459 + t117 * t460)),
            tau_d_2 - (t191 * t320 - t192 * t318 + (t194 * t326 - t195 * t324))
                - (pi_d_0 * t254 - pi_d_1 * t252 + (p_d_0 * t260 - p_d_1 * t258))
                - (t121 * t461 + (t115 * t459 + t118 * t460)),
            f_d_0 - (t195 * t322 - t196 * t320) - (p_d_1 * t256 - p_d_2 * t254)
                - (t119 * t449 + (t113 * t447 + t116 * t448)),
            f_d_1 - (t196 * t318 - t194 * t322) - (p_d_2 * t252 - p_d_0 * t256)
                - (t120 * t449 + (t114 * t447 + t117 * t448)),
            f_d_2 - (t194 * t320 - t195 * t318) - (p_d_0 * t254 - p_d_1 * t252)
                - (t121 * t449 + (t115 * t447 + t118 * t448)),
        ]
    }
}
/// The lanes form in `f64`, 8 lanes: the functions of module `f64` on 8 states at once, each scalar a `Lanes` (structure of arrays).
pub mod f64x8 {
    /// Independent values side by side; every operation acts on each lane.
    #[derive(Clone, Copy, Debug, PartialEq)]
    #[repr(transparent)]
    pub struct Lanes(pub [f64; 8]);
    impl Lanes {
        /// Every lane `c`.
        #[inline(always)]
        #[must_use]
        pub const fn splat(c: f64) -> Self {
            Self([c; 8])
        }
        /// Entry `k` of each lane's storage.
        #[inline]
        #[must_use]
        pub fn gather<const N: usize>(s: &[[f64; N]; 8], k: usize) -> Self {
            let mut r = [0.0; 8];
            for (x, row) in r.iter_mut().zip(s) {
                *x = match row.get(k) {
                    Some(v) => *v,
                    None => 0.0,
                };
            }
            Self(r)
        }
    }
    impl core::ops::Add for Lanes {
        type Output = Self;
        #[inline(always)]
        fn add(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x += y;
            }
            Self(r)
        }
    }
    impl core::ops::Sub for Lanes {
        type Output = Self;
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x -= y;
            }
            Self(r)
        }
    }
    impl core::ops::Mul for Lanes {
        type Output = Self;
        #[inline(always)]
        fn mul(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x *= y;
            }
            Self(r)
        }
    }
    impl core::ops::Div for Lanes {
        type Output = Self;
        #[inline(always)]
        fn div(self, o: Self) -> Self {
            let mut r = self.0;
            for (x, y) in r.iter_mut().zip(o.0) {
                *x /= y;
            }
            Self(r)
        }
    }
    impl core::ops::Neg for Lanes {
        type Output = Self;
        #[inline(always)]
        fn neg(self) -> Self {
            let mut r = self.0;
            for x in &mut r {
                *x = -*x;
            }
            Self(r)
        }
    }
    /// The arguments of the SE(3) tracking law: the state `(R, x, π, p)`, the desired state and
    /// feed-forward, the inverse inertia and the gains.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct TrackingArgs {
        /// Attitude `R` (body to inertial).
        ///
        /// `QuatRotation`: unit quaternion `[x, y, z, w]`. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub q: [Lanes; 4],
        /// Position `x` (inertial, m).
        ///
        /// `Vector3`: entries.
        pub x: [Lanes; 3],
        /// Angular momentum `π` (body).
        ///
        /// `Vector3`: entries.
        pub pi: [Lanes; 3],
        /// Linear momentum `p` (body).
        ///
        /// `Vector3`: entries.
        pub p: [Lanes; 3],
        /// Desired attitude `R_d`.
        ///
        /// `QuatRotation`: unit quaternion `[x, y, z, w]`. Used as given (not renormalised: a norm of `1 + δ` moves the result by `O(δ)`).
        pub q_d: [Lanes; 4],
        /// Desired position `x_d`.
        ///
        /// `Vector3`: entries.
        pub x_d: [Lanes; 3],
        /// Desired angular momentum `π_d`.
        ///
        /// `Vector3`: entries.
        pub pi_d: [Lanes; 3],
        /// Desired linear momentum `p_d`.
        ///
        /// `Vector3`: entries.
        pub p_d: [Lanes; 3],
        /// Feed-forward torque `τ_d` (`W_d = Ṗ_d - ad*_{U_d} P_d`, rotation part).
        ///
        /// `Vector3`: entries.
        pub tau_d: [Lanes; 3],
        /// Feed-forward force `f_d`.
        ///
        /// `Vector3`: entries.
        pub f_d: [Lanes; 3],
        /// Inverse inertia `𝕀⁻¹` (rotation first; symmetric positive definite).
        ///
        /// `Matrix6`: row-major.
        pub i_inv: [[Lanes; 6]; 6],
        /// Diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks).
        ///
        /// `Vector3`: entries.
        pub k_rp: [Lanes; 3],
        /// `K^R_d` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_rd: [[Lanes; 3]; 3],
        /// `K^x_p` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_xp: [[Lanes; 3]; 3],
        /// `K^x_d` (symmetric positive definite).
        ///
        /// `Matrix3`: row-major.
        pub k_xd: [[Lanes; 3]; 3],
    }
    impl TrackingArgs {
        /// The arguments of `W` states side by side: lane `l` is `states[l]`.
        #[must_use]
        #[allow(
            clippy::too_many_lines,
            clippy::similar_names,
            clippy::many_single_char_names
        )]
        pub fn from_lanes(states: &[super::f64::TrackingArgs; 8]) -> Self {
            let st: [[f64; 98]; 8] = states.map(|a| a.to_storage());
            let q_0 = Lanes::gather(&st, 0);
            let q_1 = Lanes::gather(&st, 1);
            let q_2 = Lanes::gather(&st, 2);
            let q_3 = Lanes::gather(&st, 3);
            let x_0 = Lanes::gather(&st, 4);
            let x_1 = Lanes::gather(&st, 5);
            let x_2 = Lanes::gather(&st, 6);
            let pi_0 = Lanes::gather(&st, 7);
            let pi_1 = Lanes::gather(&st, 8);
            let pi_2 = Lanes::gather(&st, 9);
            let p_0 = Lanes::gather(&st, 10);
            let p_1 = Lanes::gather(&st, 11);
            let p_2 = Lanes::gather(&st, 12);
            let q_d_0 = Lanes::gather(&st, 13);
            let q_d_1 = Lanes::gather(&st, 14);
            let q_d_2 = Lanes::gather(&st, 15);
            let q_d_3 = Lanes::gather(&st, 16);
            let x_d_0 = Lanes::gather(&st, 17);
            let x_d_1 = Lanes::gather(&st, 18);
            let x_d_2 = Lanes::gather(&st, 19);
            let pi_d_0 = Lanes::gather(&st, 20);
            let pi_d_1 = Lanes::gather(&st, 21);
            let pi_d_2 = Lanes::gather(&st, 22);
            let p_d_0 = Lanes::gather(&st, 23);
            let p_d_1 = Lanes::gather(&st, 24);
            let p_d_2 = Lanes::gather(&st, 25);
            let tau_d_0 = Lanes::gather(&st, 26);
            let tau_d_1 = Lanes::gather(&st, 27);
            let tau_d_2 = Lanes::gather(&st, 28);
            let f_d_0 = Lanes::gather(&st, 29);
            let f_d_1 = Lanes::gather(&st, 30);
            let f_d_2 = Lanes::gather(&st, 31);
            let i_inv_0_0 = Lanes::gather(&st, 32);
            let i_inv_0_1 = Lanes::gather(&st, 33);
            let i_inv_0_2 = Lanes::gather(&st, 34);
            let i_inv_0_3 = Lanes::gather(&st, 35);
            let i_inv_0_4 = Lanes::gather(&st, 36);
            let i_inv_0_5 = Lanes::gather(&st, 37);
            let i_inv_1_0 = Lanes::gather(&st, 38);
            let i_inv_1_1 = Lanes::gather(&st, 39);
            let i_inv_1_2 = Lanes::gather(&st, 40);
            let i_inv_1_3 = Lanes::gather(&st, 41);
            let i_inv_1_4 = Lanes::gather(&st, 42);
            let i_inv_1_5 = Lanes::gather(&st, 43);
            let i_inv_2_0 = Lanes::gather(&st, 44);
            let i_inv_2_1 = Lanes::gather(&st, 45);
            let i_inv_2_2 = Lanes::gather(&st, 46);
            let i_inv_2_3 = Lanes::gather(&st, 47);
            let i_inv_2_4 = Lanes::gather(&st, 48);
            let i_inv_2_5 = Lanes::gather(&st, 49);
            let i_inv_3_0 = Lanes::gather(&st, 50);
            let i_inv_3_1 = Lanes::gather(&st, 51);
            let i_inv_3_2 = Lanes::gather(&st, 52);
            let i_inv_3_3 = Lanes::gather(&st, 53);
            let i_inv_3_4 = Lanes::gather(&st, 54);
            let i_inv_3_5 = Lanes::gather(&st, 55);
            let i_inv_4_0 = Lanes::gather(&st, 56);
            let i_inv_4_1 = Lanes::gather(&st, 57);
            let i_inv_4_2 = Lanes::gather(&st, 58);
            let i_inv_4_3 = Lanes::gather(&st, 59);
            let i_inv_4_4 = Lanes::gather(&st, 60);
            let i_inv_4_5 = Lanes::gather(&st, 61);
            let i_inv_5_0 = Lanes::gather(&st, 62);
            let i_inv_5_1 = Lanes::gather(&st, 63);
            let i_inv_5_2 = Lanes::gather(&st, 64);
            let i_inv_5_3 = Lanes::gather(&st, 65);
            let i_inv_5_4 = Lanes::gather(&st, 66);
            let i_inv_5_5 = Lanes::gather(&st, 67);
            let k_rp_0 = Lanes::gather(&st, 68);
            let k_rp_1 = Lanes::gather(&st, 69);
            let k_rp_2 = Lanes::gather(&st, 70);
            let k_rd_0_0 = Lanes::gather(&st, 71);
            let k_rd_0_1 = Lanes::gather(&st, 72);
            let k_rd_0_2 = Lanes::gather(&st, 73);
            let k_rd_1_0 = Lanes::gather(&st, 74);
            let k_rd_1_1 = Lanes::gather(&st, 75);
            let k_rd_1_2 = Lanes::gather(&st, 76);
            let k_rd_2_0 = Lanes::gather(&st, 77);
            let k_rd_2_1 = Lanes::gather(&st, 78);
            let k_rd_2_2 = Lanes::gather(&st, 79);
            let k_xp_0_0 = Lanes::gather(&st, 80);
            let k_xp_0_1 = Lanes::gather(&st, 81);
            let k_xp_0_2 = Lanes::gather(&st, 82);
            let k_xp_1_0 = Lanes::gather(&st, 83);
            let k_xp_1_1 = Lanes::gather(&st, 84);
            let k_xp_1_2 = Lanes::gather(&st, 85);
            let k_xp_2_0 = Lanes::gather(&st, 86);
            let k_xp_2_1 = Lanes::gather(&st, 87);
            let k_xp_2_2 = Lanes::gather(&st, 88);
            let k_xd_0_0 = Lanes::gather(&st, 89);
            let k_xd_0_1 = Lanes::gather(&st, 90);
            let k_xd_0_2 = Lanes::gather(&st, 91);
            let k_xd_1_0 = Lanes::gather(&st, 92);
            let k_xd_1_1 = Lanes::gather(&st, 93);
            let k_xd_1_2 = Lanes::gather(&st, 94);
            let k_xd_2_0 = Lanes::gather(&st, 95);
            let k_xd_2_1 = Lanes::gather(&st, 96);
            let k_xd_2_2 = Lanes::gather(&st, 97);
            Self {
                q: [q_0, q_1, q_2, q_3],
                x: [x_0, x_1, x_2],
                pi: [pi_0, pi_1, pi_2],
                p: [p_0, p_1, p_2],
                q_d: [q_d_0, q_d_1, q_d_2, q_d_3],
                x_d: [x_d_0, x_d_1, x_d_2],
                pi_d: [pi_d_0, pi_d_1, pi_d_2],
                p_d: [p_d_0, p_d_1, p_d_2],
                tau_d: [tau_d_0, tau_d_1, tau_d_2],
                f_d: [f_d_0, f_d_1, f_d_2],
                i_inv: [
                    [i_inv_0_0, i_inv_0_1, i_inv_0_2, i_inv_0_3, i_inv_0_4, i_inv_0_5],
                    [i_inv_1_0, i_inv_1_1, i_inv_1_2, i_inv_1_3, i_inv_1_4, i_inv_1_5],
                    [i_inv_2_0, i_inv_2_1, i_inv_2_2, i_inv_2_3, i_inv_2_4, i_inv_2_5],
                    [i_inv_3_0, i_inv_3_1, i_inv_3_2, i_inv_3_3, i_inv_3_4, i_inv_3_5],
                    [i_inv_4_0, i_inv_4_1, i_inv_4_2, i_inv_4_3, i_inv_4_4, i_inv_4_5],
                    [i_inv_5_0, i_inv_5_1, i_inv_5_2, i_inv_5_3, i_inv_5_4, i_inv_5_5],
                ],
                k_rp: [k_rp_0, k_rp_1, k_rp_2],
                k_rd: [
                    [k_rd_0_0, k_rd_0_1, k_rd_0_2],
                    [k_rd_1_0, k_rd_1_1, k_rd_1_2],
                    [k_rd_2_0, k_rd_2_1, k_rd_2_2],
                ],
                k_xp: [
                    [k_xp_0_0, k_xp_0_1, k_xp_0_2],
                    [k_xp_1_0, k_xp_1_1, k_xp_1_2],
                    [k_xp_2_0, k_xp_2_1, k_xp_2_2],
                ],
                k_xd: [
                    [k_xd_0_0, k_xd_0_1, k_xd_0_2],
                    [k_xd_1_0, k_xd_1_1, k_xd_1_2],
                    [k_xd_2_0, k_xd_2_1, k_xd_2_2],
                ],
            }
        }
    }
    /// The lanes form of [`super::f64::control_law`]: 8 states side by side, lane `l` of each output that function of lane `l` of the arguments, bit for bit.
    #[inline]
    #[must_use]
    #[allow(clippy::similar_names, clippy::unreadable_literal, clippy::too_many_lines)]
    pub fn control_law(args: &TrackingArgs) -> [Lanes; 6] {
        let TrackingArgs {
            q: [q_0,
            q_1,
            q_2,
            q_3,
            ],
            x: [x_0,
            x_1,
            x_2,
            ],
            pi: [pi_0,
            pi_1,
            pi_2,
            ],
            p: [p_0,
            p_1,
            p_2,
            ],
            q_d: [q_d_0,
            q_d_1,
            q_d_2,
            q_d_3,
            ],
            x_d: [x_d_0,
            x_d_1,
            x_d_2,
            ],
            pi_d: [pi_d_0,
            pi_d_1,
            pi_d_2,
            ],
            p_d: [p_d_0,
            p_d_1,
            p_d_2,
            ],
            tau_d: [tau_d_0,
            tau_d_1,
            tau_d_2,
            ],
            f_d: [f_d_0,
            f_d_1,
            f_d_2,
            ],
            i_inv: [[i_inv_0_0,
            i_inv_0_1,
            i_inv_0_2,
            i_inv_0_3,
            i_inv_0_4,
            i_inv_0_5,
            ],
            [i_inv_1_0,
            i_inv_1_1,
            i_inv_1_2,
            i_inv_1_3,
            i_inv_1_4,
            i_inv_1_5,
            ],
            [i_inv_2_0,
            i_inv_2_1,
            i_inv_2_2,
            i_inv_2_3,
            i_inv_2_4,
            i_inv_2_5,
            ],
            [i_inv_3_0,
            i_inv_3_1,
            i_inv_3_2,
            i_inv_3_3,
            i_inv_3_4,
            i_inv_3_5,
            ],
            [i_inv_4_0,
            i_inv_4_1,
            i_inv_4_2,
            i_inv_4_3,
            i_inv_4_4,
            i_inv_4_5,
            ],
            [i_inv_5_0,
            i_inv_5_1,
            i_inv_5_2,
            i_inv_5_3,
            i_inv_5_4,
            i_inv_5_5,
            ],
            ],
            k_rp: [k_rp_0,
            k_rp_1,
            k_rp_2,
            ],
            k_rd: [[k_rd_0_0,
            k_rd_0_1,
            k_rd_0_2,
            ],
            [k_rd_1_0,
            k_rd_1_1,
            k_rd_1_2,
            ],
            [k_rd_2_0,
            k_rd_2_1,
            k_rd_2_2,
            ],
            ],
            k_xp: [[k_xp_0_0,
            k_xp_0_1,
            k_xp_0_2,
            ],
            [k_xp_1_0,
            k_xp_1_1,
            k_xp_1_2,
            ],
            [k_xp_2_0,
            k_xp_2_1,
            k_xp_2_2,
            ],
            ],
            k_xd: [[k_xd_0_0,
            k_xd_0_1,
            k_xd_0_2,
            ],
            [k_xd_1_0,
            k_xd_1_1,
            k_xd_1_2,
            ],
            [k_xd_2_0,
            k_xd_2_1,
            k_xd_2_2,
            ],
            ],
        } = *args;
        let t99 = q_d_0 + q_d_0;
        let t100 = q_d_1 + q_d_1;
        let t101 = q_d_2 + q_d_2;
        let t103 = q_d_1 * t100;
        let t104 = q_d_2 * t101;
        let t105 = q_d_0 * t100;
        let t106 = q_d_0 * t101;
        let t107 = q_d_1 * t101;
        let t108 = q_d_3 * t99;
        let t109 = q_d_3 * t100;
        let t110 = q_d_3 * t101;
        let t111 = Lanes::splat(1.0) - q_d_0 * t99;
        let t113 = Lanes::splat(1.0) - (t103 + t104);
        let t114 = t105 - t110;
        let t115 = t106 + t109;
        let t116 = t105 + t110;
        let t117 = t111 - t104;
        let t118 = t107 - t108;
        let t119 = t106 - t109;
        let t120 = t107 + t108;
        let t121 = t111 - t103;
        let t128 = q_3 * q_d_3 + q_0 * q_d_0 + q_1 * q_d_1 + q_2 * q_d_2;
        let t135 = q_0 * q_d_3 - q_3 * q_d_0 - q_1 * q_d_2 + q_2 * q_d_1;
        let t142 = q_1 * q_d_3 - q_3 * q_d_1 - q_2 * q_d_0 + q_0 * q_d_2;
        let t149 = q_2 * q_d_3 - q_3 * q_d_2 - q_0 * q_d_1 + q_1 * q_d_0;
        let t150 = t135 + t135;
        let t151 = t142 + t142;
        let t152 = t149 + t149;
        let t154 = t142 * t151;
        let t155 = t149 * t152;
        let t156 = t135 * t151;
        let t157 = t135 * t152;
        let t158 = t142 * t152;
        let t159 = t128 * t150;
        let t160 = t128 * t151;
        let t161 = t128 * t152;
        let t162 = Lanes::splat(1.0) - t135 * t150;
        let t164 = Lanes::splat(1.0) - (t154 + t155);
        let t165 = t156 - t161;
        let t166 = t157 + t160;
        let t167 = t156 + t161;
        let t168 = t162 - t155;
        let t169 = t158 - t159;
        let t170 = t157 - t160;
        let t171 = t158 + t159;
        let t172 = t162 - t154;
        let t188 = x_0 - (x_d_0 * t164 + x_d_1 * t165 + x_d_2 * t166);
        let t189 = x_1 - (x_d_0 * t167 + x_d_1 * t168 + x_d_2 * t169);
        let t190 = x_2 - (x_d_0 * t170 + x_d_1 * t171 + x_d_2 * t172);
        let t191 = pi_0 - pi_d_0;
        let t192 = pi_1 - pi_d_1;
        let t193 = pi_2 - pi_d_2;
        let t194 = p_0 - p_d_0;
        let t195 = p_1 - p_d_1;
        let t196 = p_2 - p_d_2;
        let t252 = i_inv_0_0 * t191 + i_inv_0_1 * t192 + i_inv_0_2 * t193
            + i_inv_0_3 * t194 + i_inv_0_4 * t195 + i_inv_0_5 * t196;
        let t254 = i_inv_1_0 * t191 + i_inv_1_1 * t192 + i_inv_1_2 * t193
            + i_inv_1_3 * t194 + i_inv_1_4 * t195 + i_inv_1_5 * t196;
        let t256 = i_inv_2_0 * t191 + i_inv_2_1 * t192 + i_inv_2_2 * t193
            + i_inv_2_3 * t194 + i_inv_2_4 * t195 + i_inv_2_5 * t196;
        let t258 = i_inv_3_0 * t191 + i_inv_3_1 * t192 + i_inv_3_2 * t193
            + i_inv_3_3 * t194 + i_inv_3_4 * t195 + i_inv_3_5 * t196;
        let t260 = i_inv_4_0 * t191 + i_inv_4_1 * t192 + i_inv_4_2 * t193
            + i_inv_4_3 * t194 + i_inv_4_4 * t195 + i_inv_4_5 * t196;
        let t262 = i_inv_5_0 * t191 + i_inv_5_1 * t192 + i_inv_5_2 * t193
            + i_inv_5_3 * t194 + i_inv_5_4 * t195 + i_inv_5_5 * t196;
        let t318 = pi_d_0 * i_inv_0_0 + pi_d_1 * i_inv_0_1 + pi_d_2 * i_inv_0_2
            + p_d_0 * i_inv_0_3 + p_d_1 * i_inv_0_4 + p_d_2 * i_inv_0_5;
        let t320 = pi_d_0 * i_inv_1_0 + pi_d_1 * i_inv_1_1 + pi_d_2 * i_inv_1_2
            + p_d_0 * i_inv_1_3 + p_d_1 * i_inv_1_4 + p_d_2 * i_inv_1_5;
        let t322 = pi_d_0 * i_inv_2_0 + pi_d_1 * i_inv_2_1 + pi_d_2 * i_inv_2_2
            + p_d_0 * i_inv_2_3 + p_d_1 * i_inv_2_4 + p_d_2 * i_inv_2_5;
        let t324 = pi_d_0 * i_inv_3_0 + pi_d_1 * i_inv_3_1 + pi_d_2 * i_inv_3_2
            + p_d_0 * i_inv_3_3 + p_d_1 * i_inv_3_4 + p_d_2 * i_inv_3_5;
        let t326 = pi_d_0 * i_inv_4_0 + pi_d_1 * i_inv_4_1 + pi_d_2 * i_inv_4_2
            + p_d_0 * i_inv_4_3 + p_d_1 * i_inv_4_4 + p_d_2 * i_inv_4_5;
        let t328 = pi_d_0 * i_inv_5_0 + pi_d_1 * i_inv_5_1 + pi_d_2 * i_inv_5_2
            + p_d_0 * i_inv_5_3 + p_d_1 * i_inv_5_4 + p_d_2 * i_inv_5_5;
        let t339 = t113 * t252 + t114 * t254 + t115 * t256;
        let t341 = t116 * t252 + t117 * t254 + t118 * t256;
        let t343 = t119 * t252 + t120 * t254 + t121 * t256;
        let t368 = x_d_1 * t343 - x_d_2 * t341
            + (t113 * t258 + t114 * t260 + t115 * t262);
        let t369 = x_d_2 * t339 - x_d_0 * t343
            + (t116 * t258 + t117 * t260 + t118 * t262);
        let t370 = x_d_0 * t341 - x_d_1 * t339
            + (t119 * t258 + t120 * t260 + t121 * t262);
        let t424 = k_xp_0_0 * t188 + k_xp_0_1 * t189 + k_xp_0_2 * t190;
        let t426 = k_xp_1_0 * t188 + k_xp_1_1 * t189 + k_xp_1_2 * t190;
        let t428 = k_xp_2_0 * t188 + k_xp_2_1 * t189 + k_xp_2_2 * t190;
        let t447 = k_xd_0_0 * t368 + k_xd_0_1 * t369 + k_xd_0_2 * t370
            + (t170 * t428 + (t164 * t424 + t167 * t426));
        let t448 = k_xd_1_0 * t368 + k_xd_1_1 * t369 + k_xd_1_2 * t370
            + (t171 * t428 + (t165 * t424 + t168 * t426));
        let t449 = k_xd_2_0 * t368 + k_xd_2_1 * t369 + k_xd_2_2 * t370
            + (t172 * t428 + (t166 * t424 + t169 * t426));
        let t459 = k_rd_0_0 * t339 + k_rd_0_1 * t341 + k_rd_0_2 * t343
            + Lanes::splat(0.5) * (k_rp_2 * t171 - k_rp_1 * t169)
            - (x_d_1 * t449 - x_d_2 * t448);
        let t460 = k_rd_1_0 * t339 + k_rd_1_1 * t341 + k_rd_1_2 * t343
            + Lanes::splat(0.5) * (k_rp_0 * t166 - k_rp_2 * t170)
            - (x_d_2 * t447 - x_d_0 * t449);
        let t461 = k_rd_2_0 * t339 + k_rd_2_1 * t341 + k_rd_2_2 * t343
            + Lanes::splat(0.5) * (k_rp_1 * t167 - k_rp_0 * t165)
            - (x_d_0 * t448 - x_d_1 * t447);
        [
            tau_d_0 - (t192 * t322 - t193 * t320 + (t195 * t328 - t196 * t326))
                - (pi_d_1 * t256 - pi_d_2 * t254 + (p_d_1 * t262 - p_d_2 * t260))
                - (t119 * t461 + (t113 * t459 + t116 * t460)),
            tau_d_1 - (t193 * t318 - t191 * t322 + (t196 * t324 - t194 * t328))
                - (pi_d_2 * t252 - pi_d_0 * t256 + (p_d_2 * t258 - p_d_0 * t262))
                - (t120 * t461 + (t114 * t459 + t117 * t460)),
            tau_d_2 - (t191 * t320 - t192 * t318 + (t194 * t326 - t195 * t324))
                - (pi_d_0 * t254 - pi_d_1 * t252 + (p_d_0 * t260 - p_d_1 * t258))
                - (t121 * t461 + (t115 * t459 + t118 * t460)),
            f_d_0 - (t195 * t322 - t196 * t320) - (p_d_1 * t256 - p_d_2 * t254)
                - (t119 * t449 + (t113 * t447 + t116 * t448)),
            f_d_1 - (t196 * t318 - t194 * t322) - (p_d_2 * t252 - p_d_0 * t256)
                - (t120 * t449 + (t114 * t447 + t117 * t448)),
            f_d_2 - (t194 * t320 - t195 * t318) - (p_d_0 * t254 - p_d_1 * t252)
                - (t121 * t449 + (t115 * t447 + t118 * t448)),
        ]
    }
}
