//! Kirchhoff's generated controller code: `no_std`, no allocation, no dependencies.
//! Include with `mod kirchhoff_generated_f64;` and call `kirchhoff_generated_f64::f64::control_law`.
/// The generated functions in `f64`: written by `kirchhoff-codegen` from the generic code of `kirchhoff-dynamics` (do not edit; regenerate).
pub mod f64 {
    /// The tracking law `u = (τ, f)` (`eq:tau_input`, `eq:f_input`; the coordinate-free form of `docs/math.md`, section 6) of the equivariant error (`eq:err_def`), with `R_E = R(q ⊗ q_d⁻¹)` from the quaternion product and the shaped wrench taken in the inertial frame.
    ///
    /// Arguments:
    /// * `q`: attitude `R` as a unit quaternion, order `x, y, z, w` (used as given, not renormalised: a norm of `1 + δ` moves `R` by `O(δ)`; `q` and `-q` give the same result)
    /// * `x`: position `x` (inertial)
    /// * `pi`: angular momentum `π` (body)
    /// * `p`: linear momentum `p` (body)
    /// * `q_d`: desired attitude `R_d`, unit quaternion `x, y, z, w` (as `q`)
    /// * `x_d`: desired position `x_d`
    /// * `pi_d`: desired angular momentum `π_d`
    /// * `p_d`: desired linear momentum `p_d`
    /// * `tau_d`: feed-forward torque `τ_d`
    /// * `f_d`: feed-forward force `f_d`
    /// * `i_inv`: inverse inertia `𝕀⁻¹` (6x6, rotation first; symmetric positive definite)
    /// * `k_rp`: diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks)
    /// * `k_rd`: `K^R_d` (symmetric positive definite)
    /// * `k_xp`: `K^x_p` (symmetric positive definite)
    /// * `k_xd`: `K^x_d` (symmetric positive definite)
    ///
    /// Operations: 470 (226 additions and subtractions, 244 multiplications, 0 divisions, 0 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(
        clippy::too_many_arguments,
        clippy::similar_names,
        clippy::unreadable_literal
    )]
    pub fn control_law(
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
        let t105 = q_3 * q_d_3 + q_0 * q_d_0 + q_1 * q_d_1 + q_2 * q_d_2;
        let t112 = q_0 * q_d_3 - q_3 * q_d_0 - q_1 * q_d_2 + q_2 * q_d_1;
        let t119 = q_1 * q_d_3 - q_3 * q_d_1 - q_2 * q_d_0 + q_0 * q_d_2;
        let t126 = q_2 * q_d_3 - q_3 * q_d_2 - q_0 * q_d_1 + q_1 * q_d_0;
        let t127 = t112 + t112;
        let t128 = t119 + t119;
        let t129 = t126 + t126;
        let t131 = t119 * t128;
        let t132 = t126 * t129;
        let t133 = t112 * t128;
        let t134 = t112 * t129;
        let t135 = t119 * t129;
        let t136 = t105 * t127;
        let t137 = t105 * t128;
        let t138 = t105 * t129;
        let t139 = 1.0 - t112 * t127;
        let t141 = 1.0 - (t131 + t132);
        let t142 = t133 - t138;
        let t143 = t134 + t137;
        let t144 = t133 + t138;
        let t145 = t139 - t132;
        let t146 = t135 - t136;
        let t147 = t134 - t137;
        let t148 = t135 + t136;
        let t149 = t139 - t131;
        let t165 = x_0 - (x_d_0 * t141 + x_d_1 * t142 + x_d_2 * t143);
        let t166 = x_1 - (x_d_0 * t144 + x_d_1 * t145 + x_d_2 * t146);
        let t167 = x_2 - (x_d_0 * t147 + x_d_1 * t148 + x_d_2 * t149);
        let t168 = q_d_0 + q_d_0;
        let t169 = q_d_1 + q_d_1;
        let t170 = q_d_2 + q_d_2;
        let t172 = q_d_1 * t169;
        let t173 = q_d_2 * t170;
        let t174 = q_d_0 * t169;
        let t175 = q_d_0 * t170;
        let t176 = q_d_1 * t170;
        let t177 = q_d_3 * t168;
        let t178 = q_d_3 * t169;
        let t179 = q_d_3 * t170;
        let t180 = 1.0 - q_d_0 * t168;
        let t182 = 1.0 - (t172 + t173);
        let t183 = t174 - t179;
        let t184 = t175 + t178;
        let t185 = t174 + t179;
        let t186 = t180 - t173;
        let t187 = t176 - t177;
        let t188 = t175 - t178;
        let t189 = t176 + t177;
        let t190 = t180 - t172;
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
        let t339 = t182 * t252 + t183 * t254 + t184 * t256;
        let t341 = t185 * t252 + t186 * t254 + t187 * t256;
        let t343 = t188 * t252 + t189 * t254 + t190 * t256;
        let t368 = x_d_1 * t343 - x_d_2 * t341 + t182 * t258 + t183 * t260 + t184 * t262;
        let t369 = x_d_2 * t339 - x_d_0 * t343 + t185 * t258 + t186 * t260 + t187 * t262;
        let t370 = x_d_0 * t341 - x_d_1 * t339 + t188 * t258 + t189 * t260 + t190 * t262;
        let t424 = k_xp_0_0 * t165 + k_xp_0_1 * t166 + k_xp_0_2 * t167;
        let t426 = k_xp_1_0 * t165 + k_xp_1_1 * t166 + k_xp_1_2 * t167;
        let t428 = k_xp_2_0 * t165 + k_xp_2_1 * t166 + k_xp_2_2 * t167;
        let t447 = k_xd_0_0 * t368 + k_xd_0_1 * t369 + k_xd_0_2 * t370 + t147 * t428
            + t141 * t424 + t144 * t426;
        let t448 = k_xd_1_0 * t368 + k_xd_1_1 * t369 + k_xd_1_2 * t370 + t148 * t428
            + t142 * t424 + t145 * t426;
        let t449 = k_xd_2_0 * t368 + k_xd_2_1 * t369 + k_xd_2_2 * t370 + t149 * t428
            + t143 * t424 + t146 * t426;
        let t459 = k_rd_0_0 * t339 + k_rd_0_1 * t341 + k_rd_0_2 * t343
            + 0.5 * (k_rp_2 * t148 - k_rp_1 * t146) - (x_d_1 * t449 - x_d_2 * t448);
        let t460 = k_rd_1_0 * t339 + k_rd_1_1 * t341 + k_rd_1_2 * t343
            + 0.5 * (k_rp_0 * t143 - k_rp_2 * t147) - (x_d_2 * t447 - x_d_0 * t449);
        let t461 = k_rd_2_0 * t339 + k_rd_2_1 * t341 + k_rd_2_2 * t343
            + 0.5 * (k_rp_1 * t144 - k_rp_0 * t142) - (x_d_0 * t448 - x_d_1 * t447);
        [
            tau_d_0 - (t192 * t322 - t193 * t320 + t195 * t328 - t196 * t326)
                - (pi_d_1 * t256 - pi_d_2 * t254 + p_d_1 * t262 - p_d_2 * t260)
                - (t188 * t461 + t182 * t459 + t185 * t460),
            tau_d_1 - (t193 * t318 - t191 * t322 + t196 * t324 - t194 * t328)
                - (pi_d_2 * t252 - pi_d_0 * t256 + p_d_2 * t258 - p_d_0 * t262)
                - (t189 * t461 + t183 * t459 + t186 * t460),
            tau_d_2 - (t191 * t320 - t192 * t318 + t194 * t326 - t195 * t324)
                - (pi_d_0 * t254 - pi_d_1 * t252 + p_d_0 * t260 - p_d_1 * t258)
                - (t190 * t461 + t184 * t459 + t187 * t460),
            f_d_0 - (t195 * t322 - t196 * t320) - (p_d_1 * t256 - p_d_2 * t254)
                - (t188 * t449 + t182 * t447 + t185 * t448),
            f_d_1 - (t196 * t318 - t194 * t322) - (p_d_2 * t252 - p_d_0 * t256)
                - (t189 * t449 + t183 * t447 + t186 * t448),
            f_d_2 - (t194 * t320 - t195 * t318) - (p_d_0 * t254 - p_d_1 * t252)
                - (t190 * t449 + t184 * t447 + t187 * t448),
        ]
    }
    /// The tracking law `u = (τ, f)` (`eq:tau_input`, `eq:f_input`) and its 6x12 Jacobian with respect to `(δθ, x, π, p)`, the rotation perturbed on the right, `R exp(δθ^×)`, traced from the form with body-frame gains. The value is recomposed from the Jacobian about zero position and momentum error: it is affine in `(x, π, p)`.
    ///
    /// Arguments:
    /// * `q`: attitude `R` as a unit quaternion, order `x, y, z, w` (used as given, not renormalised: a norm of `1 + δ` moves `R` by `O(δ)`; `q` and `-q` give the same result)
    /// * `x`: position `x` (inertial)
    /// * `pi`: angular momentum `π` (body)
    /// * `p`: linear momentum `p` (body)
    /// * `q_d`: desired attitude `R_d`, unit quaternion `x, y, z, w` (as `q`)
    /// * `x_d`: desired position `x_d`
    /// * `pi_d`: desired angular momentum `π_d`
    /// * `p_d`: desired linear momentum `p_d`
    /// * `tau_d`: feed-forward torque `τ_d`
    /// * `f_d`: feed-forward force `f_d`
    /// * `i_inv`: inverse inertia `𝕀⁻¹` (6x6, rotation first; symmetric positive definite)
    /// * `k_rp`: diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks)
    /// * `k_rd`: `K^R_d` (symmetric positive definite)
    /// * `k_xp`: `K^x_p` (symmetric positive definite)
    /// * `k_xd`: `K^x_d` (symmetric positive definite)
    ///
    /// Operations: 1345 (619 additions and subtractions, 699 multiplications, 0 divisions, 27 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(
        clippy::too_many_arguments,
        clippy::similar_names,
        clippy::unreadable_literal
    )]
    pub fn control_law_jacobian(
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
        let t230 = x_d_0 * t136 + x_d_1 * t139 + x_d_2 * t142;
        let t232 = x_d_0 * t137 + x_d_1 * t140 + x_d_2 * t143;
        let t234 = x_d_0 * t138 + x_d_1 * t141 + x_d_2 * t144;
        let t246 = t115 * t232 + t218 * t234;
        let t249 = t118 * t232 + t219 * t234;
        let t252 = t120 * t234 - t121 * t232;
        let t255 = x_0 - t113 * t230 - t114 * t232 - t115 * t234;
        let t258 = x_1 - t116 * t230 - t117 * t232 - t118 * t234;
        let t261 = x_2 - t119 * t230 - t120 * t232 - t121 * t234;
        let t272 = k_rd_0_0 * t136 + k_rd_0_1 * t139 + k_rd_0_2 * t142;
        let t274 = k_rd_1_0 * t136 + k_rd_1_1 * t139 + k_rd_1_2 * t142;
        let t276 = k_rd_2_0 * t136 + k_rd_2_1 * t139 + k_rd_2_2 * t142;
        let t287 = k_rd_0_0 * t137 + k_rd_0_1 * t140 + k_rd_0_2 * t143;
        let t289 = k_rd_1_0 * t137 + k_rd_1_1 * t140 + k_rd_1_2 * t143;
        let t291 = k_rd_2_0 * t137 + k_rd_2_1 * t140 + k_rd_2_2 * t143;
        let t302 = k_rd_0_0 * t138 + k_rd_0_1 * t141 + k_rd_0_2 * t144;
        let t304 = k_rd_1_0 * t138 + k_rd_1_1 * t141 + k_rd_1_2 * t144;
        let t306 = k_rd_2_0 * t138 + k_rd_2_1 * t141 + k_rd_2_2 * t144;
        let t312 = t142 * t276 + t136 * t272 + t139 * t274;
        let t318 = t142 * t291 + t136 * t287 + t139 * t289;
        let t324 = t142 * t306 + t136 * t302 + t139 * t304;
        let t330 = t143 * t276 + t137 * t272 + t140 * t274;
        let t336 = t143 * t291 + t137 * t287 + t140 * t289;
        let t342 = t143 * t306 + t137 * t302 + t140 * t304;
        let t348 = t144 * t276 + t138 * t272 + t141 * t274;
        let t354 = t144 * t291 + t138 * t287 + t141 * t289;
        let t360 = t144 * t306 + t138 * t302 + t141 * t304;
        let t371 = k_xd_0_0 * t136 + k_xd_0_1 * t139 + k_xd_0_2 * t142;
        let t373 = k_xd_1_0 * t136 + k_xd_1_1 * t139 + k_xd_1_2 * t142;
        let t375 = k_xd_2_0 * t136 + k_xd_2_1 * t139 + k_xd_2_2 * t142;
        let t386 = k_xd_0_0 * t137 + k_xd_0_1 * t140 + k_xd_0_2 * t143;
        let t388 = k_xd_1_0 * t137 + k_xd_1_1 * t140 + k_xd_1_2 * t143;
        let t390 = k_xd_2_0 * t137 + k_xd_2_1 * t140 + k_xd_2_2 * t143;
        let t401 = k_xd_0_0 * t138 + k_xd_0_1 * t141 + k_xd_0_2 * t144;
        let t403 = k_xd_1_0 * t138 + k_xd_1_1 * t141 + k_xd_1_2 * t144;
        let t405 = k_xd_2_0 * t138 + k_xd_2_1 * t141 + k_xd_2_2 * t144;
        let t411 = t142 * t375 + t136 * t371 + t139 * t373;
        let t417 = t142 * t390 + t136 * t386 + t139 * t388;
        let t423 = t142 * t405 + t136 * t401 + t139 * t403;
        let t429 = t143 * t375 + t137 * t371 + t140 * t373;
        let t435 = t143 * t390 + t137 * t386 + t140 * t388;
        let t441 = t143 * t405 + t137 * t401 + t140 * t403;
        let t447 = t144 * t375 + t138 * t371 + t141 * t373;
        let t453 = t144 * t390 + t138 * t386 + t141 * t388;
        let t459 = t144 * t405 + t138 * t401 + t141 * t403;
        let t477 = k_xp_0_0 * t255 + k_xp_0_1 * t258 + k_xp_0_2 * t261;
        let t479 = k_xp_0_2 * t252 - k_xp_0_0 * t246 - k_xp_0_1 * t249;
        let t482 = k_xp_1_0 * t255 + k_xp_1_1 * t258 + k_xp_1_2 * t261;
        let t484 = k_xp_1_2 * t252 - k_xp_1_0 * t246 - k_xp_1_1 * t249;
        let t487 = k_xp_2_0 * t255 + k_xp_2_1 * t258 + k_xp_2_2 * t261;
        let t489 = k_xp_2_2 * t252 - k_xp_2_0 * t246 - k_xp_2_1 * t249;
        let t492 = t116 * t482;
        let t498 = t119 * t489 + t113 * t479 + t116 * t484;
        let t501 = t115 * t477;
        let t505 = t120 * t487;
        let t522 = t121 * t487 + t120 * t489 + t114 * t479 + t501 + t117 * t484
            + t118 * t482;
        let t541 = t121 * t489 + t115 * t479 + t218 * t477 + t118 * t484 + t219 * t482;
        let t542 = t541 - t505;
        let t543 = k_rp_0 * t113;
        let t544 = k_rp_1 * t116;
        let t545 = k_rp_2 * t119;
        let t546 = k_rp_0 * t114;
        let t547 = k_rp_0 * t115;
        let t548 = k_rp_1 * t117;
        let t549 = k_rp_1 * t118;
        let t550 = k_rp_2 * t120;
        let t551 = k_rp_2 * t121;
        let t552 = k_rp_0 * t218;
        let t553 = k_rp_1 * t219;
        let t555 = t139 * t544;
        let t564 = t142 * t550;
        let t568 = t142 * t551 + t136 * t547 + t139 * t549;
        let t578 = t143 * t545 + t137 * t543 + t140 * t544;
        let t580 = t137 * t547;
        let t583 = t143 * t550;
        let t591 = t141 * t544;
        let t594 = t138 * t547;
        let t601 = t144 * t550 + t138 * t546 + t141 * t548;
        let t642 = t107 - t106;
        let t643 = t102 - t111;
        let t648 = t115 * t230 - t113 * t234;
        let t650 = t230 * t642 + t116 * t234;
        let t652 = t230 * t643 + t119 * t234;
        let t663 = k_xp_0_0 * t648 - k_xp_0_1 * t650 - k_xp_0_2 * t652;
        let t665 = k_xp_1_0 * t648 - k_xp_1_1 * t650 - k_xp_1_2 * t652;
        let t667 = k_xp_2_0 * t648 - k_xp_2_1 * t650 - k_xp_2_2 * t652;
        let t684 = t487 * t643 + t119 * t667 + t113 * t663 + t116 * t665 + t482 * t642;
        let t685 = t684 - t501;
        let t691 = t120 * t667 + t114 * t663 + t117 * t665;
        let t709 = t121 * t667 + t119 * t487 + t113 * t477 + t115 * t663 + t492
            + t118 * t665;
        let t710 = k_rp_1 * t642;
        let t711 = k_rp_2 * t643;
        let t743 = t112 - 1.0;
        let t744 = t108 - t105;
        let t749 = t114 * t230 + t232 * t743;
        let t751 = t116 * t232 - t117 * t230;
        let t753 = t120 * t230 + t232 * t744;
        let t764 = k_xp_0_1 * t751 - k_xp_0_0 * t749 - k_xp_0_2 * t753;
        let t766 = k_xp_1_1 * t751 - k_xp_1_0 * t749 - k_xp_1_2 * t753;
        let t768 = k_xp_2_1 * t751 - k_xp_2_0 * t749 - k_xp_2_2 * t753;
        let t786 = t119 * t768 + t505 + t114 * t477 + t113 * t764 + t117 * t482
            + t116 * t766;
        let t801 = t487 * t744 + t120 * t768 + t114 * t764 + t477 * t743 + t117 * t766;
        let t802 = t801 - t492;
        let t808 = t121 * t768 + t115 * t764 + t118 * t766;
        let t809 = k_rp_0 * t743;
        let t810 = k_rp_2 * t744;
        let t847 = k_xp_2_0 * t119 + k_xp_0_0 * t113 + k_xp_1_0 * t116;
        let t853 = k_xp_2_0 * t120 + k_xp_0_0 * t114 + k_xp_1_0 * t117;
        let t859 = k_xp_2_0 * t121 + k_xp_0_0 * t115 + k_xp_1_0 * t118;
        let t862 = t232 * t859 - t234 * t853;
        let t865 = t234 * t847 - t230 * t859;
        let t868 = t230 * t853 - t232 * t847;
        let t877 = k_xp_2_1 * t119 + k_xp_0_1 * t113 + k_xp_1_1 * t116;
        let t883 = k_xp_2_1 * t120 + k_xp_0_1 * t114 + k_xp_1_1 * t117;
        let t889 = k_xp_2_1 * t121 + k_xp_0_1 * t115 + k_xp_1_1 * t118;
        let t892 = t232 * t889 - t234 * t883;
        let t895 = t234 * t877 - t230 * t889;
        let t898 = t230 * t883 - t232 * t877;
        let t907 = k_xp_2_2 * t119 + k_xp_0_2 * t113 + k_xp_1_2 * t116;
        let t913 = k_xp_2_2 * t120 + k_xp_0_2 * t114 + k_xp_1_2 * t117;
        let t919 = k_xp_2_2 * t121 + k_xp_0_2 * t115 + k_xp_1_2 * t118;
        let t922 = t232 * t919 - t234 * t913;
        let t925 = t234 * t907 - t230 * t919;
        let t928 = t230 * t913 - t232 * t907;
        let t939 = i_inv_3_0 + i_inv_2_0 * t232 - i_inv_1_0 * t234;
        let t941 = i_inv_4_0 + i_inv_0_0 * t234 - i_inv_2_0 * t230;
        let t943 = i_inv_5_0 + i_inv_1_0 * t230 - i_inv_0_0 * t232;
        let t954 = t411 * t939 + t417 * t941 + t423 * t943;
        let t956 = t429 * t939 + t435 * t941 + t441 * t943;
        let t958 = t447 * t939 + t453 * t941 + t459 * t943;
        let t992 = pi_d_1 + t324;
        let t996 = t318 - pi_d_2;
        let t1005 = i_inv_2_0 * t992 + i_inv_0_0 * t312 + t234 * t956 + p_d_1 * i_inv_5_0
            - t232 * t958 - p_d_2 * i_inv_4_0 + i_inv_1_0 * t996;
        let t1012 = pi_d_2 + t330;
        let t1023 = t210 + t153 + t234 * t954 + p_d_0 * i_inv_5_0 - p_d_2 * i_inv_3_0
            - i_inv_1_0 * t336 - i_inv_2_0 * t342 - t230 * t958 - i_inv_0_0 * t1012;
        let t1038 = t348 - pi_d_1;
        let t1047 = i_inv_2_0 * t360 + i_inv_1_0 * t354 + t232 * t954 + t208 + t152
            + p_d_0 * i_inv_4_0 - t230 * t956 - p_d_1 * i_inv_3_0 + i_inv_0_0 * t1038;
        let t1049 = p_d_2 * i_inv_1_0 - p_d_1 * i_inv_2_0 - t954;
        let t1050 = p_d_0 * i_inv_2_0 - p_d_2 * i_inv_0_0 - t956;
        let t1051 = p_d_1 * i_inv_0_0 - p_d_0 * i_inv_1_0 - t958;
        let t1059 = i_inv_3_1 + i_inv_2_1 * t232 - i_inv_1_1 * t234;
        let t1061 = i_inv_4_1 + i_inv_0_1 * t234 - i_inv_2_1 * t230;
        let t1063 = i_inv_5_1 + i_inv_1_1 * t230 - i_inv_0_1 * t232;
        let t1074 = t411 * t1059 + t417 * t1061 + t423 * t1063;
        let t1076 = t429 * t1059 + t435 * t1061 + t441 * t1063;
        let t1078 = t447 * t1059 + t453 * t1061 + t459 * t1063;
        let t1129 = i_inv_2_1 * t324 + i_inv_0_1 * t312 + t234 * t1076 + t210 + t161
            + p_d_1 * i_inv_5_1 - t232 * t1078 - p_d_2 * i_inv_4_1 + i_inv_1_1 * t996;
        let t1137 = t342 - pi_d_0;
        let t1148 = i_inv_2_1 * t1137 + i_inv_1_1 * t336 + t230 * t1078
            + p_d_2 * i_inv_3_1 - t234 * t1074 - p_d_0 * i_inv_5_1 + i_inv_0_1 * t1012;
        let t1156 = pi_d_0 + t354;
        let t1166 = t206 + t157 + t230 * t1076 + p_d_1 * i_inv_3_1 - p_d_0 * i_inv_4_1
            - i_inv_0_1 * t348 - i_inv_2_1 * t360 - t232 * t1074 - i_inv_1_1 * t1156;
        let t1167 = p_d_2 * i_inv_1_1 - p_d_1 * i_inv_2_1 - t1074;
        let t1168 = p_d_0 * i_inv_2_1 - p_d_2 * i_inv_0_1 - t1076;
        let t1169 = p_d_1 * i_inv_0_1 - p_d_0 * i_inv_1_1 - t1078;
        let t1177 = i_inv_3_2 + i_inv_2_2 * t232 - i_inv_1_2 * t234;
        let t1179 = i_inv_4_2 + i_inv_0_2 * t234 - i_inv_2_2 * t230;
        let t1181 = i_inv_5_2 + i_inv_1_2 * t230 - i_inv_0_2 * t232;
        let t1192 = t411 * t1177 + t417 * t1179 + t423 * t1181;
        let t1194 = t429 * t1177 + t435 * t1179 + t441 * t1181;
        let t1196 = t447 * t1177 + t453 * t1179 + t459 * t1181;
        let t1241 = t208 + t171 + t232 * t1196 + p_d_2 * i_inv_4_2 - p_d_1 * i_inv_5_2
            - i_inv_0_2 * t312 - i_inv_1_2 * t318 - t234 * t1194 - i_inv_2_2 * t992;
        let t1263 = i_inv_1_2 * t336 + i_inv_0_2 * t330 + t230 * t1196 + t206 + t169
            + p_d_2 * i_inv_3_2 - t234 * t1192 - p_d_0 * i_inv_5_2 + i_inv_2_2 * t1137;
        let t1282 = i_inv_1_2 * t1156 + i_inv_2_2 * t360 + t232 * t1192
            + p_d_0 * i_inv_4_2 - t230 * t1194 - p_d_1 * i_inv_3_2 + i_inv_0_2 * t1038;
        let t1284 = p_d_2 * i_inv_1_2 - p_d_1 * i_inv_2_2 - t1192;
        let t1285 = p_d_0 * i_inv_2_2 - p_d_2 * i_inv_0_2 - t1194;
        let t1286 = p_d_1 * i_inv_0_2 - p_d_0 * i_inv_1_2 - t1196;
        let t1294 = i_inv_3_3 + i_inv_2_3 * t232 - i_inv_1_3 * t234;
        let t1296 = i_inv_4_3 + i_inv_0_3 * t234 - i_inv_2_3 * t230;
        let t1298 = i_inv_5_3 + i_inv_1_3 * t230 - i_inv_0_3 * t232;
        let t1309 = t411 * t1294 + t417 * t1296 + t423 * t1298;
        let t1311 = t429 * t1294 + t435 * t1296 + t441 * t1298;
        let t1313 = t447 * t1294 + t453 * t1296 + t459 * t1298;
        let t1336 = p_d_1 * i_inv_0_3;
        let t1357 = i_inv_2_3 * t992 + i_inv_0_3 * t312 + t234 * t1311
            + p_d_1 * i_inv_5_3 - t232 * t1313 - p_d_2 * i_inv_4_3 + i_inv_1_3 * t996;
        let t1379 = i_inv_2_3 * (pi_d_0 - t342) + t216 + t191 + t234 * t1309
            - p_d_2 * i_inv_3_3 - i_inv_1_3 * t336 - t230 * t1313 - i_inv_0_3 * t1012;
        let t1402 = i_inv_1_3 * t1156 + i_inv_2_3 * t360 + t232 * t1309 + t189 + t214
            - t230 * t1311 - p_d_1 * i_inv_3_3 + i_inv_0_3 * t1038;
        let t1404 = p_d_2 * i_inv_1_3 - p_d_1 * i_inv_2_3 - t1309;
        let t1405 = t185 + t210 - p_d_2 * i_inv_0_3 - t1311;
        let t1408 = t1313 + t183 + t208;
        let t1418 = i_inv_3_4 + i_inv_2_4 * t232 - i_inv_1_4 * t234;
        let t1420 = i_inv_4_4 + i_inv_0_4 * t234 - i_inv_2_4 * t230;
        let t1422 = i_inv_5_4 + i_inv_1_4 * t230 - i_inv_0_4 * t232;
        let t1433 = t411 * t1418 + t417 * t1420 + t423 * t1422;
        let t1435 = t429 * t1418 + t435 * t1420 + t441 * t1422;
        let t1437 = t447 * t1418 + t453 * t1420 + t459 * t1422;
        let t1457 = p_d_2 * i_inv_1_4;
        let t1486 = i_inv_2_4 * t992 + i_inv_0_4 * t312 + t234 * t1435 + t203 + t216
            - t232 * t1437 - p_d_2 * i_inv_4_4 + i_inv_1_4 * t996;
        let t1504 = i_inv_2_4 * t1137 + i_inv_1_4 * t336 + t230 * t1437
            + p_d_2 * i_inv_3_4 - t234 * t1433 - p_d_0 * i_inv_5_4 + i_inv_0_4 * t1012;
        let t1526 = i_inv_0_4 * (pi_d_1 - t348) + t212 + t199 + t230 * t1435
            - p_d_0 * i_inv_4_4 - i_inv_2_4 * t360 - t232 * t1433 - i_inv_1_4 * t1156;
        let t1529 = t1433 + t197 + t210;
        let t1532 = p_d_0 * i_inv_2_4 - p_d_2 * i_inv_0_4 - t1435;
        let t1533 = t193 + t206 - p_d_0 * i_inv_1_4 - t1437;
        let t1541 = i_inv_3_5 + i_inv_2_5 * t232 - i_inv_1_5 * t234;
        let t1543 = i_inv_4_5 + i_inv_0_5 * t234 - i_inv_2_5 * t230;
        let t1545 = i_inv_5_5 + i_inv_1_5 * t230 - i_inv_0_5 * t232;
        let t1556 = t411 * t1541 + t417 * t1543 + t423 * t1545;
        let t1558 = t429 * t1541 + t435 * t1543 + t441 * t1545;
        let t1560 = t447 * t1541 + t453 * t1543 + t459 * t1545;
        let t1581 = p_d_0 * i_inv_2_5;
        let t1608 = i_inv_1_5 * (pi_d_2 - t318) + t214 + t213 + t232 * t1560
            - p_d_1 * i_inv_5_5 - i_inv_0_5 * t312 - t234 * t1558 - i_inv_2_5 * t992;
        let t1630 = i_inv_2_5 * t1137 + i_inv_1_5 * t336 + t230 * t1560 + t211 + t212
            - t234 * t1556 - p_d_0 * i_inv_5_5 + i_inv_0_5 * t1012;
        let t1649 = i_inv_1_5 * t1156 + i_inv_2_5 * t360 + t232 * t1556
            + p_d_0 * i_inv_4_5 - t230 * t1558 - p_d_1 * i_inv_3_5 + i_inv_0_5 * t1038;
        let t1651 = t207 + t208 - p_d_1 * i_inv_2_5 - t1556;
        let t1654 = t1558 + t205 + t206;
        let t1657 = p_d_1 * i_inv_0_5 - p_d_0 * i_inv_1_5 - t1560;
        (
            [
                tau_d_0 - 0.5 * (t601 - t143 * t551 - t580 - t140 * t549) + t255 * t862
                    + t258 * t892 + t261 * t922 - t145 * t1005 - t146 * t1129
                    + t147 * t1241 - t148 * t1357 - t149 * t1486 + t150 * t1608,
                tau_d_1 - 0.5 * (t568 - t144 * t545 - t138 * t543 - t591) + t255 * t865
                    + t258 * t895 + t261 * t925 + t145 * t1023 - t146 * t1148
                    - t147 * t1263 + t148 * t1379 - t149 * t1504 - t150 * t1630,
                tau_d_2 - 0.5 * (t578 - t564 - t136 * t546 - t139 * t548) + t255 * t868
                    + t258 * t898 + t261 * t928 - t145 * t1047 + t146 * t1166
                    - t147 * t1282 - t148 * t1402 + t149 * t1526 - t150 * t1649,
                f_d_0 - t255 * t847 - t258 * t877 - t261 * t907 + t145 * t1049
                    + t146 * t1167 + t147 * t1284 + t148 * t1404 - t149 * (t1529 - t1457)
                    + t150 * t1651,
                f_d_1 - t255 * t853 - t258 * t883 - t261 * t913 + t145 * t1050
                    + t146 * t1168 + t147 * t1285 + t148 * t1405 + t149 * t1532
                    - t150 * (t1654 - t1581),
                f_d_2 - t255 * t859 - t258 * t889 - t261 * t919 + t145 * t1051
                    + t146 * t1169 + t147 * t1286 - t148 * (t1408 - t1336) + t149 * t1533
                    + t150 * t1657,
            ],
            [
                [
                    t232 * t542 - t234 * t522
                        - 0.5
                            * (t144 * t551 + t594 + t583 + t141 * t549 - t137 * t552
                                - t140 * t553),
                    0.5 * t578 + t232 * t709 - t234 * t691,
                    t232 * t808 - t234 * t802 - 0.5 * (t138 * t809 + t144 * t810 - t591),
                    t862,
                    t892,
                    t922,
                    -t1005,
                    -t1129,
                    t1241,
                    -t1357,
                    -t1486,
                    t1608,
                ],
                [
                    t234 * t498 - t230 * t542 - 0.5 * (t136 * t552 + t139 * t553 - t564),
                    t234 * t685 - t230 * t709
                        - 0.5
                            * (t142 * t545 + t136 * t543 + t555 + t594 - t144 * t711
                                - t141 * t710),
                    0.5 * t601 + t234 * t786 - t230 * t808,
                    t865,
                    t895,
                    t925,
                    t1023,
                    -t1148,
                    -t1263,
                    t1379,
                    -t1504,
                    -t1630,
                ],
                [
                    0.5 * t568 + t230 * t522 - t232 * t498,
                    t230 * t691 - t232 * t685 - 0.5 * (t140 * t710 + t143 * t711 - t580),
                    t230 * t802 - t232 * t786
                        - 0.5
                            * (t583 + t137 * t546 + t555 + t140 * t548 - t142 * t810
                                - t136 * t809),
                    t868,
                    t898,
                    t928,
                    -t1047,
                    t1166,
                    -t1282,
                    -t1402,
                    t1526,
                    -t1649,
                ],
                [
                    -t498,
                    t501 - t684,
                    -t786,
                    -t847,
                    -t877,
                    -t907,
                    t1049,
                    t1167,
                    t1284,
                    t1404,
                    t1457 - t1529,
                    t1651,
                ],
                [
                    -t522,
                    -t691,
                    t492 - t801,
                    -t853,
                    -t883,
                    -t913,
                    t1050,
                    t1168,
                    t1285,
                    t1405,
                    t1532,
                    t1581 - t1654,
                ],
                [
                    t505 - t541,
                    -t709,
                    -t808,
                    -t859,
                    -t889,
                    -t919,
                    t1051,
                    t1169,
                    t1286,
                    t1336 - t1408,
                    t1533,
                    t1657,
                ],
            ],
        )
    }
    /// The Lyapunov function `L_E = H_E + ½ tr(K^R_p (I - R_E)) + ½ x_Eᵀ K^x_p x_E` (the theorem's proof, with the halves of the corrected form; `eq:error_hamiltonian`), evaluated as a sum of squares.
    ///
    /// Arguments:
    /// * `q`: attitude `R` as a unit quaternion, order `x, y, z, w` (used as given, not renormalised: a norm of `1 + δ` moves `R` by `O(δ)`; `q` and `-q` give the same result)
    /// * `x`: position `x` (inertial)
    /// * `pi`: angular momentum `π` (body)
    /// * `p`: linear momentum `p` (body)
    /// * `q_d`: desired attitude `R_d`, unit quaternion `x, y, z, w` (as `q`)
    /// * `x_d`: desired position `x_d`
    /// * `pi_d`: desired angular momentum `π_d`
    /// * `p_d`: desired linear momentum `p_d`
    /// * `i_inv`: inverse inertia `𝕀⁻¹` (6x6, rotation first; symmetric positive definite)
    /// * `k_rp`: diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks)
    /// * `k_xp`: `K^x_p` (symmetric positive definite)
    ///
    /// Operations: 202 (100 additions and subtractions, 102 multiplications, 0 divisions, 0 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(
        clippy::too_many_arguments,
        clippy::similar_names,
        clippy::unreadable_literal
    )]
    pub fn lyapunov(
        q: &[f64; 4],
        x: &[f64; 3],
        pi: &[f64; 3],
        p: &[f64; 3],
        q_d: &[f64; 4],
        x_d: &[f64; 3],
        pi_d: &[f64; 3],
        p_d: &[f64; 3],
        i_inv: &[[f64; 6]; 6],
        k_rp: &[f64; 3],
        k_xp: &[[f64; 3]; 3],
    ) -> f64 {
        let [q_0, q_1, q_2, q_3] = *q;
        let [x_0, x_1, x_2] = *x;
        let [pi_0, pi_1, pi_2] = *pi;
        let [p_0, p_1, p_2] = *p;
        let [q_d_0, q_d_1, q_d_2, q_d_3] = *q_d;
        let [x_d_0, x_d_1, x_d_2] = *x_d;
        let [pi_d_0, pi_d_1, pi_d_2] = *pi_d;
        let [p_d_0, p_d_1, p_d_2] = *p_d;
        let [[i_inv_0_0, i_inv_0_1, i_inv_0_2, i_inv_0_3, i_inv_0_4, i_inv_0_5],
        [i_inv_1_0, i_inv_1_1, i_inv_1_2, i_inv_1_3, i_inv_1_4, i_inv_1_5], [i_inv_2_0,
        i_inv_2_1, i_inv_2_2, i_inv_2_3, i_inv_2_4, i_inv_2_5], [i_inv_3_0, i_inv_3_1,
        i_inv_3_2, i_inv_3_3, i_inv_3_4, i_inv_3_5], [i_inv_4_0, i_inv_4_1, i_inv_4_2,
        i_inv_4_3, i_inv_4_4, i_inv_4_5], [i_inv_5_0, i_inv_5_1, i_inv_5_2, i_inv_5_3,
        i_inv_5_4, i_inv_5_5]] = *i_inv;
        let [k_rp_0, k_rp_1, k_rp_2] = *k_rp;
        let [[k_xp_0_0, k_xp_0_1, k_xp_0_2], [k_xp_1_0, k_xp_1_1, k_xp_1_2], [k_xp_2_0,
        k_xp_2_1, k_xp_2_2]] = *k_xp;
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
        (k_rp_1 * (t239 * t239 + t238 * t238 + t125 * t125)
            + k_rp_0 * (t121 * t121 + t236 * t236 + t237 * t237)
            + k_rp_2 * (t240 * t240 + t120 * t120 + t241 * t241)) * 0.25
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
                    + t147 * (k_xp_1_0 * t144 + k_xp_1_1 * t147 + k_xp_1_2 * t150)
                    + t144 * (k_xp_0_0 * t144 + k_xp_0_1 * t147 + k_xp_0_2 * t150)
                    + t150 * (k_xp_2_0 * t144 + k_xp_2_1 * t147 + k_xp_2_2 * t150))
    }
    /// The Lyapunov function `L_E` and its gradient with respect to `(δθ, x, π, p)` (right perturbation of `R`). The value is the primal part of the form the Jacobian is traced from.
    ///
    /// Arguments:
    /// * `q`: attitude `R` as a unit quaternion, order `x, y, z, w` (used as given, not renormalised: a norm of `1 + δ` moves `R` by `O(δ)`; `q` and `-q` give the same result)
    /// * `x`: position `x` (inertial)
    /// * `pi`: angular momentum `π` (body)
    /// * `p`: linear momentum `p` (body)
    /// * `q_d`: desired attitude `R_d`, unit quaternion `x, y, z, w` (as `q`)
    /// * `x_d`: desired position `x_d`
    /// * `pi_d`: desired angular momentum `π_d`
    /// * `p_d`: desired linear momentum `p_d`
    /// * `i_inv`: inverse inertia `𝕀⁻¹` (6x6, rotation first; symmetric positive definite)
    /// * `k_rp`: diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks)
    /// * `k_xp`: `K^x_p` (symmetric positive definite)
    ///
    /// Operations: 632 (297 additions and subtractions, 335 multiplications, 0 divisions, 0 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(
        clippy::too_many_arguments,
        clippy::similar_names,
        clippy::unreadable_literal
    )]
    pub fn lyapunov_gradient(
        q: &[f64; 4],
        x: &[f64; 3],
        pi: &[f64; 3],
        p: &[f64; 3],
        q_d: &[f64; 4],
        x_d: &[f64; 3],
        pi_d: &[f64; 3],
        p_d: &[f64; 3],
        i_inv: &[[f64; 6]; 6],
        k_rp: &[f64; 3],
        k_xp: &[[f64; 3]; 3],
    ) -> (f64, [f64; 12]) {
        let [q_0, q_1, q_2, q_3] = *q;
        let [x_0, x_1, x_2] = *x;
        let [pi_0, pi_1, pi_2] = *pi;
        let [p_0, p_1, p_2] = *p;
        let [q_d_0, q_d_1, q_d_2, q_d_3] = *q_d;
        let [x_d_0, x_d_1, x_d_2] = *x_d;
        let [pi_d_0, pi_d_1, pi_d_2] = *pi_d;
        let [p_d_0, p_d_1, p_d_2] = *p_d;
        let [[i_inv_0_0, i_inv_0_1, i_inv_0_2, i_inv_0_3, i_inv_0_4, i_inv_0_5],
        [i_inv_1_0, i_inv_1_1, i_inv_1_2, i_inv_1_3, i_inv_1_4, i_inv_1_5], [i_inv_2_0,
        i_inv_2_1, i_inv_2_2, i_inv_2_3, i_inv_2_4, i_inv_2_5], [i_inv_3_0, i_inv_3_1,
        i_inv_3_2, i_inv_3_3, i_inv_3_4, i_inv_3_5], [i_inv_4_0, i_inv_4_1, i_inv_4_2,
        i_inv_4_3, i_inv_4_4, i_inv_4_5], [i_inv_5_0, i_inv_5_1, i_inv_5_2, i_inv_5_3,
        i_inv_5_4, i_inv_5_5]] = *i_inv;
        let [k_rp_0, k_rp_1, k_rp_2] = *k_rp;
        let [[k_xp_0_0, k_xp_0_1, k_xp_0_2], [k_xp_1_0, k_xp_1_1, k_xp_1_2], [k_xp_2_0,
        k_xp_2_1, k_xp_2_2]] = *k_xp;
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
                * (k_rp_1 * (t333 * t333 + t262 * t262 + t270 * t270)
                    + k_rp_0 * (t243 * t243 + t329 * t329 + t247 * t247)
                    + k_rp_2 * (t289 * t289 + t285 * t285 + t337 * t337))
                + 0.5
                    * (t122 * t183 + t123 * t185 + t124 * t187 + t125 * t189
                        + t126 * t191 + t127 * t193 + t323 * t428 + t320 * t423
                        + t326 * t433),
            [
                0.25
                    * (k_rp_1 * (t356 + t356 - t359 - t359 - t362 - t362)
                        + k_rp_0 * (t343 + t343 - t340 - t340 - t346 - t346)
                        + k_rp_2 * (t375 + t375 + t372 + t372 + t378 + t378))
                    + 0.5
                        * (t323 * (k_xp_1_2 * t317 - k_xp_1_0 * t309 - k_xp_1_1 * t313)
                            + t320
                                * (k_xp_0_2 * t317 - k_xp_0_0 * t309 - k_xp_0_1 * t313)
                            + t326
                                * (k_xp_2_2 * t317 - k_xp_2_0 * t309 - k_xp_2_1 * t313)
                            + t317 * t433 - t309 * t423 - t313 * t428),
                0.25
                    * (k_rp_1 * (t518 + t518 - t514 - t514 - t516 - t516)
                        + k_rp_0 * (t504 + t504 + t502 + t502 + t506 + t506)
                        + k_rp_2 * (t528 + t528 - t526 - t526 - t530 - t530))
                    + 0.5
                        * (t323 * (k_xp_1_0 * t494 - k_xp_1_1 * t496 - k_xp_1_2 * t498)
                            + t423 * t494
                            + t320
                                * (k_xp_0_0 * t494 - k_xp_0_1 * t496 - k_xp_0_2 * t498)
                            + t326
                                * (k_xp_2_0 * t494 - k_xp_2_1 * t496 - k_xp_2_2 * t498)
                            - t433 * t498 - t428 * t496),
                0.25
                    * (k_rp_1 * (t627 + t627 + t625 + t625 + t629 + t629)
                        + k_rp_0 * (t617 + t617 - t613 - t613 - t615 - t615)
                        + k_rp_2 * (t637 + t637 - t639 - t639 - t641 - t641))
                    + 0.5
                        * (t428 * t607
                            + t323
                                * (k_xp_1_1 * t607 - k_xp_1_0 * t605 - k_xp_1_2 * t609)
                            + t320
                                * (k_xp_0_1 * t607 - k_xp_0_0 * t605 - k_xp_0_2 * t609)
                            + t326
                                * (k_xp_2_1 * t607 - k_xp_2_0 * t605 - k_xp_2_2 * t609)
                            - t433 * t609 - t423 * t605),
                0.5 * (k_xp_1_0 * t323 + t423 + t403 + k_xp_2_0 * t326),
                0.5 * (t428 + t413 + k_xp_0_1 * t320 + k_xp_2_1 * t326),
                0.5 * (k_xp_1_2 * t323 + k_xp_0_2 * t320 + t431 + t433),
                0.5
                    * (t128 + t183 + i_inv_1_0 * t123 + i_inv_2_0 * t124
                        + i_inv_3_0 * t125 + i_inv_4_0 * t126 + i_inv_5_0 * t127),
                0.5
                    * (t185 + t136 + i_inv_0_1 * t122 + i_inv_2_1 * t124
                        + i_inv_3_1 * t125 + i_inv_4_1 * t126 + i_inv_5_1 * t127),
                0.5
                    * (t187 + t150 + i_inv_0_2 * t122 + i_inv_1_2 * t123
                        + i_inv_3_2 * t125 + i_inv_4_2 * t126 + i_inv_5_2 * t127),
                0.5
                    * (t189 + t164 + i_inv_0_3 * t122 + i_inv_1_3 * t123
                        + i_inv_2_3 * t124 + i_inv_4_3 * t126 + i_inv_5_3 * t127),
                0.5
                    * (t191 + t178 + i_inv_0_4 * t122 + i_inv_1_4 * t123
                        + i_inv_2_4 * t124 + i_inv_3_4 * t125 + i_inv_5_4 * t127),
                0.5
                    * (t193 + t192 + i_inv_0_5 * t122 + i_inv_1_5 * t123
                        + i_inv_2_5 * t124 + i_inv_3_5 * t125 + i_inv_4_5 * t126),
            ],
        )
    }
    /// The closed-loop vector field `(ω, R v, π̇, ṗ)` of the ideal model (`eq:se3_dynamics`) under the tracking law, at frozen desired state.
    ///
    /// Arguments:
    /// * `q`: attitude `R` as a unit quaternion, order `x, y, z, w` (used as given, not renormalised: a norm of `1 + δ` moves `R` by `O(δ)`; `q` and `-q` give the same result)
    /// * `x`: position `x` (inertial)
    /// * `pi`: angular momentum `π` (body)
    /// * `p`: linear momentum `p` (body)
    /// * `q_d`: desired attitude `R_d`, unit quaternion `x, y, z, w` (as `q`)
    /// * `x_d`: desired position `x_d`
    /// * `pi_d`: desired angular momentum `π_d`
    /// * `p_d`: desired linear momentum `p_d`
    /// * `tau_d`: feed-forward torque `τ_d`
    /// * `f_d`: feed-forward force `f_d`
    /// * `i_inv`: inverse inertia `𝕀⁻¹` (6x6, rotation first; symmetric positive definite)
    /// * `k_rp`: diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks)
    /// * `k_rd`: `K^R_d` (symmetric positive definite)
    /// * `k_xp`: `K^x_p` (symmetric positive definite)
    /// * `k_xd`: `K^x_d` (symmetric positive definite)
    ///
    /// Operations: 610 (294 additions and subtractions, 316 multiplications, 0 divisions, 0 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(
        clippy::too_many_arguments,
        clippy::similar_names,
        clippy::unreadable_literal
    )]
    pub fn closed_loop(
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
    ) -> [f64; 12] {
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
        let t191 = q_d_0 + q_d_0;
        let t192 = q_d_1 + q_d_1;
        let t193 = q_d_2 + q_d_2;
        let t195 = q_d_1 * t192;
        let t196 = q_d_2 * t193;
        let t197 = q_d_0 * t192;
        let t198 = q_d_0 * t193;
        let t199 = q_d_1 * t193;
        let t200 = q_d_3 * t191;
        let t201 = q_d_3 * t192;
        let t202 = q_d_3 * t193;
        let t203 = 1.0 - q_d_0 * t191;
        let t205 = 1.0 - (t195 + t196);
        let t206 = t197 - t202;
        let t207 = t198 + t201;
        let t208 = t197 + t202;
        let t209 = t203 - t196;
        let t210 = t199 - t200;
        let t211 = t198 - t201;
        let t212 = t199 + t200;
        let t213 = t203 - t195;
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
        let t362 = t205 * t275 + t206 * t277 + t207 * t279;
        let t364 = t208 * t275 + t209 * t277 + t210 * t279;
        let t366 = t211 * t275 + t212 * t277 + t213 * t279;
        let t391 = x_d_1 * t366 - x_d_2 * t364 + t205 * t281 + t206 * t283 + t207 * t285;
        let t392 = x_d_2 * t362 - x_d_0 * t366 + t208 * t281 + t209 * t283 + t210 * t285;
        let t393 = x_d_0 * t364 - x_d_1 * t362 + t211 * t281 + t212 * t283 + t213 * t285;
        let t447 = k_xp_0_0 * t188 + k_xp_0_1 * t189 + k_xp_0_2 * t190;
        let t449 = k_xp_1_0 * t188 + k_xp_1_1 * t189 + k_xp_1_2 * t190;
        let t451 = k_xp_2_0 * t188 + k_xp_2_1 * t189 + k_xp_2_2 * t190;
        let t470 = k_xd_0_0 * t391 + k_xd_0_1 * t392 + k_xd_0_2 * t393 + t170 * t451
            + t164 * t447 + t167 * t449;
        let t471 = k_xd_1_0 * t391 + k_xd_1_1 * t392 + k_xd_1_2 * t393 + t171 * t451
            + t165 * t447 + t168 * t449;
        let t472 = k_xd_2_0 * t391 + k_xd_2_1 * t392 + k_xd_2_2 * t393 + t172 * t451
            + t166 * t447 + t169 * t449;
        let t482 = k_rd_0_0 * t362 + k_rd_0_1 * t364 + k_rd_0_2 * t366
            + 0.5 * (k_rp_2 * t171 - k_rp_1 * t169) - (x_d_1 * t472 - x_d_2 * t471);
        let t483 = k_rd_1_0 * t362 + k_rd_1_1 * t364 + k_rd_1_2 * t366
            + 0.5 * (k_rp_0 * t166 - k_rp_2 * t170) - (x_d_2 * t470 - x_d_0 * t472);
        let t484 = k_rd_2_0 * t362 + k_rd_2_1 * t364 + k_rd_2_2 * t366
            + 0.5 * (k_rp_1 * t167 - k_rp_0 * t165) - (x_d_0 * t471 - x_d_1 * t470);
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
            tau_d_0 - (t215 * t345 - t216 * t343 + t218 * t351 - t219 * t349)
                - (pi_d_1 * t279 - pi_d_2 * t277 + p_d_1 * t285 - p_d_2 * t283)
                - (t211 * t484 + t205 * t482 + t208 * t483) + pi_1 * t652 - pi_2 * t650
                + p_1 * t658 - p_2 * t656,
            tau_d_1 - (t216 * t341 - t214 * t345 + t219 * t347 - t217 * t351)
                - (pi_d_2 * t275 - pi_d_0 * t279 + p_d_2 * t281 - p_d_0 * t285)
                - (t212 * t484 + t206 * t482 + t209 * t483) + pi_2 * t648 - pi_0 * t652
                + p_2 * t654 - p_0 * t658,
            tau_d_2 - (t214 * t343 - t215 * t341 + t217 * t349 - t218 * t347)
                - (pi_d_0 * t277 - pi_d_1 * t275 + p_d_0 * t283 - p_d_1 * t281)
                - (t213 * t484 + t207 * t482 + t210 * t483) + pi_0 * t650 - pi_1 * t648
                + p_0 * t656 - p_1 * t654,
            f_d_0 - (t218 * t345 - t219 * t343) - (p_d_1 * t279 - p_d_2 * t277)
                - (t211 * t472 + t205 * t470 + t208 * t471) + p_1 * t652 - p_2 * t650,
            f_d_1 - (t219 * t341 - t217 * t345) - (p_d_2 * t275 - p_d_0 * t279)
                - (t212 * t472 + t206 * t470 + t209 * t471) + p_2 * t648 - p_0 * t652,
            f_d_2 - (t217 * t343 - t218 * t341) - (p_d_0 * t277 - p_d_1 * t275)
                - (t213 * t472 + t207 * t470 + t210 * t471) + p_0 * t650 - p_1 * t648,
        ]
    }
    /// The closed-loop vector field `(ω, R v, π̇, ṗ)` and its 12x12 Jacobian with respect to `(δθ, x, π, p)`: for implicit integration and linear stability analysis. The value is the primal part of the form the Jacobian is traced from.
    ///
    /// Arguments:
    /// * `q`: attitude `R` as a unit quaternion, order `x, y, z, w` (used as given, not renormalised: a norm of `1 + δ` moves `R` by `O(δ)`; `q` and `-q` give the same result)
    /// * `x`: position `x` (inertial)
    /// * `pi`: angular momentum `π` (body)
    /// * `p`: linear momentum `p` (body)
    /// * `q_d`: desired attitude `R_d`, unit quaternion `x, y, z, w` (as `q`)
    /// * `x_d`: desired position `x_d`
    /// * `pi_d`: desired angular momentum `π_d`
    /// * `p_d`: desired linear momentum `p_d`
    /// * `tau_d`: feed-forward torque `τ_d`
    /// * `f_d`: feed-forward force `f_d`
    /// * `i_inv`: inverse inertia `𝕀⁻¹` (6x6, rotation first; symmetric positive definite)
    /// * `k_rp`: diagonal `(k₁, k₂, k₃)` of `K^R_p` (needs `kᵢ + kⱼ > 0` for `i ≠ j`, as `SE3Gains::new` checks)
    /// * `k_rd`: `K^R_d` (symmetric positive definite)
    /// * `k_xp`: `K^x_p` (symmetric positive definite)
    /// * `k_xd`: `K^x_d` (symmetric positive definite)
    ///
    /// Operations: 1711 (820 additions and subtractions, 876 multiplications, 0 divisions, 15 negations, 0 function calls).
    #[inline]
    #[must_use]
    #[allow(
        clippy::too_many_arguments,
        clippy::similar_names,
        clippy::unreadable_literal
    )]
    pub fn closed_loop_jacobian(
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
    ) -> ([f64; 12], [[f64; 12]; 12]) {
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
        let t99 = q_0 + q_0;
        let t100 = q_1 + q_1;
        let t101 = q_2 + q_2;
        let t103 = q_1 * t100;
        let t104 = q_2 * t101;
        let t105 = q_0 * t100;
        let t106 = q_0 * t101;
        let t107 = q_1 * t101;
        let t108 = q_3 * t99;
        let t109 = q_3 * t100;
        let t110 = q_3 * t101;
        let t112 = 1.0 - q_0 * t99;
        let t113 = t103 + t104;
        let t114 = 1.0 - t113;
        let t115 = t105 - t110;
        let t116 = t106 + t109;
        let t117 = t105 + t110;
        let t118 = t112 - t104;
        let t119 = t107 - t108;
        let t120 = t106 - t109;
        let t121 = t107 + t108;
        let t122 = t112 - t103;
        let t123 = q_d_0 + q_d_0;
        let t124 = q_d_1 + q_d_1;
        let t125 = q_d_2 + q_d_2;
        let t127 = q_d_1 * t124;
        let t128 = q_d_2 * t125;
        let t129 = q_d_0 * t124;
        let t130 = q_d_0 * t125;
        let t131 = q_d_1 * t125;
        let t132 = q_d_3 * t123;
        let t133 = q_d_3 * t124;
        let t134 = q_d_3 * t125;
        let t135 = 1.0 - q_d_0 * t123;
        let t137 = 1.0 - t127 - t128;
        let t138 = t129 - t134;
        let t139 = t130 + t133;
        let t140 = t129 + t134;
        let t141 = t135 - t128;
        let t142 = t131 - t132;
        let t143 = t130 - t133;
        let t144 = t131 + t132;
        let t145 = t135 - t127;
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
        let t414 = t110 - t105;
        let t415 = t104 - t112;
        let t426 = x_d_0 * t137 + x_d_1 * t140 + x_d_2 * t143;
        let t428 = x_d_0 * t138 + x_d_1 * t141 + x_d_2 * t144;
        let t430 = x_d_0 * t139 + x_d_1 * t142 + x_d_2 * t145;
        let t442 = t116 * t428 + t414 * t430;
        let t445 = t119 * t428 + t415 * t430;
        let t448 = t121 * t430 - t122 * t428;
        let t451 = x_0 - t114 * t426 - t115 * t428 - t116 * t430;
        let t454 = x_1 - t117 * t426 - t118 * t428 - t119 * t430;
        let t457 = x_2 - t120 * t426 - t121 * t428 - t122 * t430;
        let t468 = k_rd_0_0 * t137 + k_rd_0_1 * t140 + k_rd_0_2 * t143;
        let t470 = k_rd_1_0 * t137 + k_rd_1_1 * t140 + k_rd_1_2 * t143;
        let t472 = k_rd_2_0 * t137 + k_rd_2_1 * t140 + k_rd_2_2 * t143;
        let t483 = k_rd_0_0 * t138 + k_rd_0_1 * t141 + k_rd_0_2 * t144;
        let t485 = k_rd_1_0 * t138 + k_rd_1_1 * t141 + k_rd_1_2 * t144;
        let t487 = k_rd_2_0 * t138 + k_rd_2_1 * t141 + k_rd_2_2 * t144;
        let t498 = k_rd_0_0 * t139 + k_rd_0_1 * t142 + k_rd_0_2 * t145;
        let t500 = k_rd_1_0 * t139 + k_rd_1_1 * t142 + k_rd_1_2 * t145;
        let t502 = k_rd_2_0 * t139 + k_rd_2_1 * t142 + k_rd_2_2 * t145;
        let t508 = t143 * t472 + t137 * t468 + t140 * t470;
        let t514 = t143 * t487 + t137 * t483 + t140 * t485;
        let t520 = t143 * t502 + t137 * t498 + t140 * t500;
        let t526 = t144 * t472 + t138 * t468 + t141 * t470;
        let t532 = t144 * t487 + t138 * t483 + t141 * t485;
        let t538 = t144 * t502 + t138 * t498 + t141 * t500;
        let t544 = t145 * t472 + t139 * t468 + t142 * t470;
        let t550 = t145 * t487 + t139 * t483 + t142 * t485;
        let t556 = t145 * t502 + t139 * t498 + t142 * t500;
        let t567 = k_xd_0_0 * t137 + k_xd_0_1 * t140 + k_xd_0_2 * t143;
        let t569 = k_xd_1_0 * t137 + k_xd_1_1 * t140 + k_xd_1_2 * t143;
        let t571 = k_xd_2_0 * t137 + k_xd_2_1 * t140 + k_xd_2_2 * t143;
        let t582 = k_xd_0_0 * t138 + k_xd_0_1 * t141 + k_xd_0_2 * t144;
        let t584 = k_xd_1_0 * t138 + k_xd_1_1 * t141 + k_xd_1_2 * t144;
        let t586 = k_xd_2_0 * t138 + k_xd_2_1 * t141 + k_xd_2_2 * t144;
        let t597 = k_xd_0_0 * t139 + k_xd_0_1 * t142 + k_xd_0_2 * t145;
        let t599 = k_xd_1_0 * t139 + k_xd_1_1 * t142 + k_xd_1_2 * t145;
        let t601 = k_xd_2_0 * t139 + k_xd_2_1 * t142 + k_xd_2_2 * t145;
        let t607 = t143 * t571 + t137 * t567 + t140 * t569;
        let t613 = t143 * t586 + t137 * t582 + t140 * t584;
        let t619 = t143 * t601 + t137 * t597 + t140 * t599;
        let t625 = t144 * t571 + t138 * t567 + t141 * t569;
        let t631 = t144 * t586 + t138 * t582 + t141 * t584;
        let t637 = t144 * t601 + t138 * t597 + t141 * t599;
        let t643 = t145 * t571 + t139 * t567 + t142 * t569;
        let t649 = t145 * t586 + t139 * t582 + t142 * t584;
        let t655 = t145 * t601 + t139 * t597 + t142 * t599;
        let t663 = t213 + t211 * t428 - t209 * t430;
        let t665 = t215 + t207 * t430 - t211 * t426;
        let t667 = t217 + t209 * t426 - t207 * t428;
        let t694 = k_xp_0_0 * t451 + k_xp_0_1 * t454 + k_xp_0_2 * t457;
        let t696 = k_xp_0_2 * t448 - k_xp_0_0 * t442 - k_xp_0_1 * t445;
        let t699 = k_xp_1_0 * t451 + k_xp_1_1 * t454 + k_xp_1_2 * t457;
        let t701 = k_xp_1_2 * t448 - k_xp_1_0 * t442 - k_xp_1_1 * t445;
        let t704 = k_xp_2_0 * t451 + k_xp_2_1 * t454 + k_xp_2_2 * t457;
        let t706 = k_xp_2_2 * t448 - k_xp_2_0 * t442 - k_xp_2_1 * t445;
        let t707 = t114 * t694;
        let t709 = t117 * t699;
        let t711 = t120 * t704;
        let t715 = t120 * t706 + t114 * t696 + t117 * t701;
        let t716 = t115 * t694;
        let t718 = t116 * t694;
        let t719 = t118 * t699;
        let t721 = t119 * t699;
        let t722 = t121 * t704;
        let t724 = t122 * t704;
        let t739 = t724 + t121 * t706 + t115 * t696 + t718 + t118 * t701 + t721;
        let t754 = t122 * t706 + t116 * t696 + t414 * t694 + t119 * t701 + t415 * t699;
        let t755 = t754 - t722;
        let t770 = t711 + t619 * t667 + t613 * t665 + t607 * t663 + t707 + t709;
        let t785 = t722 + t637 * t667 + t631 * t665 + t625 * t663 + t716 + t719;
        let t800 = t724 + t655 * t667 + t649 * t665 + t643 * t663 + t718 + t721;
        let t804 = k_rp_0 * t114;
        let t805 = k_rp_1 * t117;
        let t806 = k_rp_2 * t120;
        let t807 = k_rp_0 * t115;
        let t808 = k_rp_0 * t116;
        let t809 = k_rp_1 * t118;
        let t810 = k_rp_1 * t119;
        let t811 = k_rp_2 * t121;
        let t812 = k_rp_2 * t122;
        let t813 = k_rp_0 * t414;
        let t814 = k_rp_1 * t415;
        let t816 = t140 * t805;
        let t822 = t143 * t811;
        let t826 = t143 * t812 + t137 * t808 + t140 * t810;
        let t836 = t144 * t806 + t138 * t804 + t141 * t805;
        let t838 = t138 * t808;
        let t841 = t144 * t811;
        let t846 = t142 * t805;
        let t849 = t139 * t808;
        let t856 = t145 * t811 + t139 * t807 + t142 * t809;
        let t896 = pi_d_1 + t520;
        let t899 = pi_d_2 + t526;
        let t902 = pi_d_0 + t550;
        let t907 = pi_d_2 - t514;
        let t946 = pi_d_0 - t538;
        let t985 = pi_d_1 - t544;
        let t1063 = t108 - t107;
        let t1064 = t103 - t112;
        let t1069 = t116 * t426 - t114 * t430;
        let t1071 = t426 * t1063 + t117 * t430;
        let t1073 = t426 * t1064 + t120 * t430;
        let t1084 = k_xp_0_0 * t1069 - k_xp_0_1 * t1071 - k_xp_0_2 * t1073;
        let t1086 = k_xp_1_0 * t1069 - k_xp_1_1 * t1071 - k_xp_1_2 * t1073;
        let t1088 = k_xp_2_0 * t1069 - k_xp_2_1 * t1071 - k_xp_2_2 * t1073;
        let t1103 = t704 * t1064 + t120 * t1088 + t114 * t1084 + t117 * t1086
            + t699 * t1063;
        let t1104 = t1103 - t718;
        let t1110 = t121 * t1088 + t115 * t1084 + t118 * t1086;
        let t1128 = t122 * t1088 + t711 + t707 + t116 * t1084 + t709 + t119 * t1086;
        let t1129 = k_rp_1 * t1063;
        let t1130 = k_rp_2 * t1064;
        let t1172 = t113 - 1.0;
        let t1173 = t109 - t106;
        let t1178 = t115 * t426 + t428 * t1172;
        let t1180 = t117 * t428 - t118 * t426;
        let t1182 = t121 * t426 + t428 * t1173;
        let t1193 = k_xp_0_1 * t1180 - k_xp_0_0 * t1178 - k_xp_0_2 * t1182;
        let t1195 = k_xp_1_1 * t1180 - k_xp_1_0 * t1178 - k_xp_1_2 * t1182;
        let t1197 = k_xp_2_1 * t1180 - k_xp_2_0 * t1178 - k_xp_2_2 * t1182;
        let t1215 = t120 * t1197 + t722 + t716 + t114 * t1193 + t719 + t117 * t1195;
        let t1230 = t704 * t1173 + t121 * t1197 + t115 * t1193 + t694 * t1172
            + t118 * t1195;
        let t1231 = t1230 - t709;
        let t1237 = t122 * t1197 + t116 * t1193 + t119 * t1195;
        let t1238 = k_rp_0 * t1172;
        let t1239 = k_rp_2 * t1173;
        let t1286 = k_xp_2_0 * t120 + k_xp_0_0 * t114 + k_xp_1_0 * t117;
        let t1292 = k_xp_2_0 * t121 + k_xp_0_0 * t115 + k_xp_1_0 * t118;
        let t1298 = k_xp_2_0 * t122 + k_xp_0_0 * t116 + k_xp_1_0 * t119;
        let t1316 = k_xp_2_1 * t120 + k_xp_0_1 * t114 + k_xp_1_1 * t117;
        let t1322 = k_xp_2_1 * t121 + k_xp_0_1 * t115 + k_xp_1_1 * t118;
        let t1328 = k_xp_2_1 * t122 + k_xp_0_1 * t116 + k_xp_1_1 * t119;
        let t1346 = k_xp_2_2 * t120 + k_xp_0_2 * t114 + k_xp_1_2 * t117;
        let t1352 = k_xp_2_2 * t121 + k_xp_0_2 * t115 + k_xp_1_2 * t118;
        let t1358 = k_xp_2_2 * t122 + k_xp_0_2 * t116 + k_xp_1_2 * t119;
        let t1378 = i_inv_3_0 + i_inv_2_0 * t428 - i_inv_1_0 * t430;
        let t1380 = i_inv_4_0 + i_inv_0_0 * t430 - i_inv_2_0 * t426;
        let t1382 = i_inv_5_0 + i_inv_1_0 * t426 - i_inv_0_0 * t428;
        let t1393 = t607 * t1378 + t613 * t1380 + t619 * t1382;
        let t1395 = t625 * t1378 + t631 * t1380 + t637 * t1382;
        let t1397 = t643 * t1378 + t649 * t1380 + t655 * t1382;
        let t1413 = pi_1 - t520 - pi_d_1;
        let t1415 = pi_d_2 - pi_2 - t514;
        let t1417 = p_d_2 - p_2;
        let t1440 = t899 - pi_2;
        let t1442 = p_d_0 - p_0;
        let t1469 = p_d_1 - p_1;
        let t1529 = i_inv_3_1 + i_inv_2_1 * t428 - i_inv_1_1 * t430;
        let t1531 = i_inv_4_1 + i_inv_0_1 * t430 - i_inv_2_1 * t426;
        let t1533 = i_inv_5_1 + i_inv_1_1 * t426 - i_inv_0_1 * t428;
        let t1544 = t607 * t1529 + t613 * t1531 + t619 * t1533;
        let t1546 = t625 * t1529 + t631 * t1531 + t637 * t1533;
        let t1548 = t643 * t1529 + t649 * t1531 + t655 * t1533;
        let t1590 = pi_2 - t526 - pi_d_2;
        let t1592 = pi_d_0 - pi_0 - t538;
        let t1616 = t902 - pi_0;
        let t1676 = i_inv_3_2 + i_inv_2_2 * t428 - i_inv_1_2 * t430;
        let t1678 = i_inv_4_2 + i_inv_0_2 * t430 - i_inv_2_2 * t426;
        let t1680 = i_inv_5_2 + i_inv_1_2 * t426 - i_inv_0_2 * t428;
        let t1691 = t607 * t1676 + t613 * t1678 + t619 * t1680;
        let t1693 = t625 * t1676 + t631 * t1678 + t637 * t1680;
        let t1695 = t643 * t1676 + t649 * t1678 + t655 * t1680;
        let t1709 = t896 - pi_1;
        let t1762 = pi_0 - t550 - pi_d_0;
        let t1764 = pi_d_1 - pi_1 - t544;
        let t1822 = i_inv_3_3 + i_inv_2_3 * t428 - i_inv_1_3 * t430;
        let t1824 = i_inv_4_3 + i_inv_0_3 * t430 - i_inv_2_3 * t426;
        let t1826 = i_inv_5_3 + i_inv_1_3 * t426 - i_inv_0_3 * t428;
        let t1837 = t607 * t1822 + t613 * t1824 + t619 * t1826;
        let t1839 = t625 * t1822 + t631 * t1824 + t637 * t1826;
        let t1841 = t643 * t1822 + t649 * t1824 + t655 * t1826;
        let t1968 = i_inv_3_4 + i_inv_2_4 * t428 - i_inv_1_4 * t430;
        let t1970 = i_inv_4_4 + i_inv_0_4 * t430 - i_inv_2_4 * t426;
        let t1972 = i_inv_5_4 + i_inv_1_4 * t426 - i_inv_0_4 * t428;
        let t1983 = t607 * t1968 + t613 * t1970 + t619 * t1972;
        let t1985 = t625 * t1968 + t631 * t1970 + t637 * t1972;
        let t1987 = t643 * t1968 + t649 * t1970 + t655 * t1972;
        let t2114 = i_inv_3_5 + i_inv_2_5 * t428 - i_inv_1_5 * t430;
        let t2116 = i_inv_4_5 + i_inv_0_5 * t430 - i_inv_2_5 * t426;
        let t2118 = i_inv_5_5 + i_inv_1_5 * t426 - i_inv_0_5 * t428;
        let t2129 = t607 * t2114 + t613 * t2116 + t619 * t2118;
        let t2131 = t625 * t2114 + t631 * t2116 + t637 * t2118;
        let t2133 = t643 * t2114 + t649 * t2116 + t655 * t2118;
        (
            [
                t370,
                t372,
                t374,
                t114 * t376 + t115 * t378 + t116 * t380,
                t117 * t376 + t118 * t378 + t119 * t380,
                t120 * t376 + t121 * t378 + t122 * t380,
                t209 * t907 + p_1 * t380 + pi_1 * t374 + tau_d_0 + t148 * t275
                    + t151 * t281 + p_d_2 * t215 + t428 * t800 - pi_2 * t372 - p_2 * t378
                    - t147 * t277 - t150 * t283 - p_d_1 * t217 - t207 * t508
                    - 0.5 * (t856 - t144 * t812 - t838 - t141 * t810) - t430 * t785
                    - t211 * t896,
                t211 * t946 + p_2 * t376 + pi_2 * t370 + tau_d_1 + t146 * t277
                    + t149 * t283 + p_d_0 * t217 + t430 * t770 - pi_0 * t374 - p_0 * t380
                    - t148 * t273 - t151 * t279 - p_d_2 * t213 - t209 * t532
                    - 0.5 * (t826 - t145 * t806 - t139 * t804 - t846) - t426 * t800
                    - t207 * t899,
                t207 * t985 + p_0 * t378 + pi_0 * t372 + tau_d_2 + t147 * t273
                    + t150 * t279 + p_d_1 * t213 + t426 * t785 - pi_1 * t370 - p_1 * t376
                    - t146 * t275 - t149 * t281 - p_d_0 * t215 - t211 * t556
                    - 0.5 * (t836 - t822 - t137 * t807 - t140 * t809) - t428 * t770
                    - t209 * t902,
                p_1 * t374 + f_d_0 + t151 * t275 + p_d_2 * t209 - p_2 * t372
                    - t150 * t277 - p_d_1 * t211 - t770,
                p_2 * t370 + f_d_1 + t149 * t277 + p_d_0 * t211 - p_0 * t374
                    - t151 * t273 - p_d_2 * t207 - t785,
                p_0 * t372 + f_d_2 + t150 * t273 + p_d_1 * t207 - p_1 * t370
                    - t149 * t275 - p_d_0 * t209 - t800,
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
                    t116 * t378 + t380 * t414,
                    t114 * t380 - t116 * t376,
                    t115 * t376 + t378 * t1172,
                    0.0,
                    0.0,
                    0.0,
                    i_inv_3_0 * t114 + i_inv_4_0 * t115 + i_inv_5_0 * t116,
                    i_inv_3_1 * t114 + i_inv_4_1 * t115 + i_inv_5_1 * t116,
                    i_inv_3_2 * t114 + i_inv_4_2 * t115 + i_inv_5_2 * t116,
                    i_inv_3_3 * t114 + i_inv_4_3 * t115 + i_inv_5_3 * t116,
                    i_inv_3_4 * t114 + i_inv_4_4 * t115 + i_inv_5_4 * t116,
                    i_inv_3_5 * t114 + i_inv_4_5 * t115 + i_inv_5_5 * t116,
                ],
                [
                    t119 * t378 + t380 * t415,
                    t376 * t1063 + t117 * t380,
                    t118 * t376 - t117 * t378,
                    0.0,
                    0.0,
                    0.0,
                    i_inv_3_0 * t117 + i_inv_4_0 * t118 + i_inv_5_0 * t119,
                    i_inv_3_1 * t117 + i_inv_4_1 * t118 + i_inv_5_1 * t119,
                    i_inv_3_2 * t117 + i_inv_4_2 * t118 + i_inv_5_2 * t119,
                    i_inv_3_3 * t117 + i_inv_4_3 * t118 + i_inv_5_3 * t119,
                    i_inv_3_4 * t117 + i_inv_4_4 * t118 + i_inv_5_4 * t119,
                    i_inv_3_5 * t117 + i_inv_4_5 * t118 + i_inv_5_5 * t119,
                ],
                [
                    t122 * t378 - t121 * t380,
                    t376 * t1064 + t120 * t380,
                    t121 * t376 + t378 * t1173,
                    0.0,
                    0.0,
                    0.0,
                    i_inv_3_0 * t120 + i_inv_4_0 * t121 + i_inv_5_0 * t122,
                    i_inv_3_1 * t120 + i_inv_4_1 * t121 + i_inv_5_1 * t122,
                    i_inv_3_2 * t120 + i_inv_4_2 * t121 + i_inv_5_2 * t122,
                    i_inv_3_3 * t120 + i_inv_4_3 * t121 + i_inv_5_3 * t122,
                    i_inv_3_4 * t120 + i_inv_4_4 * t121 + i_inv_5_4 * t122,
                    i_inv_3_5 * t120 + i_inv_4_5 * t121 + i_inv_5_5 * t122,
                ],
                [
                    t428 * t755 - t430 * t739
                        - 0.5
                            * (t145 * t812 + t849 + t841 + t142 * t810 - t138 * t813
                                - t141 * t814),
                    0.5 * t836 + t428 * t1128 - t430 * t1110,
                    t428 * t1237 - t430 * t1231
                        - 0.5 * (t139 * t1238 + t145 * t1239 - t846),
                    t428 * t1298 - t430 * t1292,
                    t428 * t1328 - t430 * t1322,
                    t428 * t1358 - t430 * t1352,
                    i_inv_4_0 * t1417 + i_inv_1_0 * t1415 + t428 * t1397
                        + i_inv_5_0 * t150 + i_inv_2_0 * t1413 - i_inv_0_0 * t508
                        - t430 * t1395,
                    i_inv_4_1 * t1417 + t374 + t325 + t428 * t1548 + i_inv_5_1 * t150
                        - i_inv_0_1 * t508 - i_inv_2_1 * t520 - t430 * t1546 - t277
                        - t228 - i_inv_1_1 * (pi_2 + t514 - pi_d_2),
                    i_inv_5_2 * t150 + t275 + t238 + t428 * t1695 + i_inv_4_2 * t1417
                        - i_inv_0_2 * t508 - i_inv_1_2 * t514 - t430 * t1693 - t335
                        - t372 - i_inv_2_2 * t1709,
                    i_inv_4_3 * t1417 + i_inv_1_3 * t1415 + t428 * t1841
                        + i_inv_5_3 * t150 + i_inv_2_3 * t1413 - i_inv_0_3 * t508
                        - t430 * t1839,
                    i_inv_1_4 * t1415 + t367 + t380 + t428 * t1987 + i_inv_4_4 * t1417
                        + i_inv_2_4 * t1413 - i_inv_0_4 * t508 - t430 * t1985 - t283
                        - t270,
                    i_inv_1_5 * (t907 - pi_2) + t281 + t280 + t428 * t2133
                        + i_inv_5_5 * t150 - i_inv_0_5 * t508 - t430 * t2131 - t377
                        - t378 - i_inv_2_5 * t1709,
                ],
                [
                    t430 * t715 - t426 * t755 - 0.5 * (t137 * t813 + t140 * t814 - t822),
                    t430 * t1104 - t426 * t1128
                        - 0.5
                            * (t143 * t806 + t137 * t804 + t816 + t849 - t145 * t1130
                                - t142 * t1129),
                    0.5 * t856 + t430 * t1215 - t426 * t1237,
                    t430 * t1286 - t426 * t1298,
                    t430 * t1316 - t426 * t1328,
                    t430 * t1346 - t426 * t1358,
                    i_inv_3_0 * t151 + t277 + t220 + t430 * t1393 + i_inv_5_0 * t1442
                        - i_inv_1_0 * t532 - i_inv_2_0 * t538 - t426 * t1397 - t317
                        - t374 - i_inv_0_0 * t1440,
                    i_inv_5_1 * t1442 + i_inv_2_1 * t1592 + t430 * t1544
                        + i_inv_3_1 * t151 + i_inv_0_1 * t1590 - i_inv_1_1 * t532
                        - t426 * t1548,
                    i_inv_5_2 * t1442 + t370 + t333 + t430 * t1691 + i_inv_3_2 * t151
                        - i_inv_0_2 * t526 - i_inv_1_2 * t532 - t426 * t1695 - t273
                        - t236 - i_inv_2_2 * (pi_0 + t538 - pi_d_0),
                    i_inv_2_3 * (t946 - pi_0) + t283 + t258 + t430 * t1837
                        + i_inv_3_3 * t151 - i_inv_1_3 * t532 - t426 * t1841 - t355
                        - t380 - i_inv_0_3 * t1440,
                    i_inv_5_4 * t1442 + i_inv_2_4 * t1592 + t430 * t1983
                        + i_inv_3_4 * t151 + i_inv_0_4 * t1590 - i_inv_1_4 * t532
                        - t426 * t1987,
                    i_inv_2_5 * t1592 + t375 + t376 + t430 * t2129 + i_inv_5_5 * t1442
                        + i_inv_0_5 * t1590 - i_inv_1_5 * t532 - t426 * t2133 - t279
                        - t278,
                ],
                [
                    0.5 * t826 + t426 * t739 - t428 * t715,
                    t426 * t1110 - t428 * t1104
                        - 0.5 * (t141 * t1129 + t144 * t1130 - t838),
                    t426 * t1231 - t428 * t1215
                        - 0.5
                            * (t841 + t138 * t807 + t816 + t141 * t809 - t143 * t1239
                                - t137 * t1238),
                    t426 * t1292 - t428 * t1286,
                    t426 * t1322 - t428 * t1316,
                    t426 * t1352 - t428 * t1346,
                    i_inv_3_0 * t1469 + t372 + t316 + t426 * t1395 + i_inv_4_0 * t149
                        - i_inv_1_0 * t550 - i_inv_2_0 * t556 - t428 * t1393 - t275
                        - t219 - i_inv_0_0 * (pi_1 + t544 - pi_d_1),
                    i_inv_4_1 * t149 + t273 + t224 + t426 * t1546 + i_inv_3_1 * t1469
                        - i_inv_0_1 * t544 - i_inv_2_1 * t556 - t428 * t1544 - t321
                        - t370 - i_inv_1_1 * t1616,
                    i_inv_3_2 * t1469 + i_inv_0_2 * t1764 + t426 * t1693
                        + i_inv_4_2 * t149 + i_inv_1_2 * t1762 - i_inv_2_2 * t556
                        - t428 * t1691,
                    i_inv_0_3 * t1764 + t353 + t378 + t426 * t1839 + i_inv_3_3 * t1469
                        + i_inv_1_3 * t1762 - i_inv_2_3 * t556 - t428 * t1837 - t281
                        - t256,
                    i_inv_0_4 * (t985 - pi_1) + t279 + t266 + t426 * t1985
                        + i_inv_4_4 * t149 - i_inv_2_4 * t556 - t428 * t1983 - t363
                        - t376 - i_inv_1_4 * t1616,
                    i_inv_3_5 * t1469 + i_inv_0_5 * t1764 + t426 * t2131
                        + i_inv_4_5 * t149 + i_inv_1_5 * t1762 - i_inv_2_5 * t556
                        - t428 * t2129,
                ],
                [
                    -t715,
                    t718 - t1103,
                    -t1215,
                    -t1286,
                    -t1316,
                    -t1346,
                    i_inv_2_0 * t150 + i_inv_1_0 * t1417 - t1393,
                    i_inv_2_1 * t150 + i_inv_1_1 * t1417 - t1544,
                    i_inv_2_2 * t150 + i_inv_1_2 * t1417 - t1691,
                    i_inv_2_3 * t150 + i_inv_1_3 * t1417 - t1837,
                    t361 + t374 - t1983 - t277 - t264 - i_inv_1_4 * t151,
                    t274 + t275 - t2129 - t371 - t372 - i_inv_2_5 * t1469,
                ],
                [
                    -t739,
                    -t1110,
                    t709 - t1230,
                    -t1292,
                    -t1322,
                    -t1352,
                    i_inv_0_0 * t151 + i_inv_2_0 * t1442 - t1395,
                    i_inv_0_1 * t151 + i_inv_2_1 * t1442 - t1546,
                    i_inv_0_2 * t151 + i_inv_2_2 * t1442 - t1693,
                    t252 + t277 - t1839 - t349 - t374 - i_inv_0_3 * t1417,
                    i_inv_0_4 * t151 + i_inv_2_4 * t1442 - t1985,
                    t369 + t370 - t2131 - t273 - t272 - i_inv_2_5 * t149,
                ],
                [
                    t722 - t754,
                    -t1128,
                    -t1237,
                    -t1298,
                    -t1328,
                    -t1358,
                    i_inv_1_0 * t149 + i_inv_0_0 * t1469 - t1397,
                    i_inv_1_1 * t149 + i_inv_0_1 * t1469 - t1548,
                    i_inv_1_2 * t149 + i_inv_0_2 * t1469 - t1695,
                    t347 + t372 - t1841 - t275 - t250 - i_inv_0_3 * t150,
                    t260 + t273 - t1987 - t357 - t370 - i_inv_1_4 * t1442,
                    i_inv_1_5 * t149 + i_inv_0_5 * t1469 - t2133,
                ],
            ],
        )
    }
}
