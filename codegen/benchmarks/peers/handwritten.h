// The three benchmark functions written by hand, with their Jacobians derived on paper from
// the groups' right Jacobians (rotations as quaternions [x, y, z, w], right perturbations
// R exp(δθ)): the baseline a careful engineer would write without a generator.
#pragma once
#include <cmath>

namespace hand {

struct Q {
  double x, y, z, w;
};

inline Q mul(const Q& a, const Q& b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
          a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}
inline Q conj(const Q& a) { return {-a.x, -a.y, -a.z, a.w}; }

// exp of a rotation vector; below θ² = 1e-8 sin(θ/2)/θ by its series (exact to rounding there)
inline Q exp(const double w[3]) {
  const double t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  double k, c;
  if (t2 < 1e-8) {
    k = 0.5 - t2 / 48.0;
    c = 1.0 - t2 / 8.0;
  } else {
    const double t = std::sqrt(t2);
    k = std::sin(0.5 * t) / t;
    c = std::cos(0.5 * t);
  }
  return {w[0] * k, w[1] * k, w[2] * k, c};
}

// log of a unit quaternion as a rotation vector of angle at most π
inline void log(const Q& q0, double out[3]) {
  Q q = q0.w < 0 ? Q{-q0.x, -q0.y, -q0.z, -q0.w} : q0;
  const double n2 = q.x * q.x + q.y * q.y + q.z * q.z;
  double k;
  if (n2 < 1e-16 * q.w * q.w) {
    k = 2.0 / q.w * (1.0 - n2 / (3.0 * q.w * q.w));
  } else {
    const double n = std::sqrt(n2);
    k = 2.0 * std::atan2(n, q.w) / n;
  }
  out[0] = q.x * k;
  out[1] = q.y * k;
  out[2] = q.z * k;
}

inline void matrix(const Q& q, double r[3][3]) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  r[0][0] = 1 - 2 * (y * y + z * z);
  r[0][1] = 2 * (x * y - w * z);
  r[0][2] = 2 * (x * z + w * y);
  r[1][0] = 2 * (x * y + w * z);
  r[1][1] = 1 - 2 * (x * x + z * z);
  r[1][2] = 2 * (y * z - w * x);
  r[2][0] = 2 * (x * z - w * y);
  r[2][1] = 2 * (y * z + w * x);
  r[2][2] = 1 - 2 * (x * x + y * y);
}

inline void skew(const double v[3], double s[3][3]) {
  s[0][0] = 0;
  s[0][1] = -v[2];
  s[0][2] = v[1];
  s[1][0] = v[2];
  s[1][1] = 0;
  s[1][2] = -v[0];
  s[2][0] = -v[1];
  s[2][1] = v[0];
  s[2][2] = 0;
}

// I + a [w]× + b [w]×², [w]×² = w wᵀ - |w|² I
inline void poly(const double w[3], double a, double b, double m[3][3]) {
  const double t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = b * w[i] * w[j] + (i == j ? 1 - b * t2 : 0.0);
  m[0][1] -= a * w[2];
  m[0][2] += a * w[1];
  m[1][0] += a * w[2];
  m[1][2] -= a * w[0];
  m[2][0] -= a * w[1];
  m[2][1] += a * w[0];
}

// J_r(w) = I - (1 - cos θ)/θ² [w]× + (θ - sin θ)/θ³ [w]×², with 1 - cos θ = 2 sin²(θ/2) and
// (θ - sin θ)/θ³ by its series below θ = 0.1 (where the closed form cancels)
inline void right_jacobian(const double w[3], double m[3][3]) {
  const double t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  const double t = std::sqrt(t2);
  const double h = std::sin(0.5 * t);
  const double a = t2 < 1e-8 ? 0.5 - t2 / 24.0 : 2 * h * h / t2;
  const double b = t2 < 1e-2
                       ? 1.0 / 6.0 - t2 * (1.0 / 120.0 - t2 * (1.0 / 5040.0 - t2 / 362880.0))
                       : (t - std::sin(t)) / (t2 * t);
  poly(w, -a, b, m);
}

// J_r⁻¹(w) = I + ½ [w]× + c [w]×², J_l⁻¹(w) = I - ½ [w]× + c [w]×²,
// c = (1 - (θ/2) cot(θ/2))/θ², by its series below θ = 0.2
inline void inverse_jacobians(const double w[3], double jr[3][3], double jl[3][3]) {
  const double t2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  double c;
  if (t2 < 4e-2) {
    c = 1.0 / 12.0 +
        t2 * (1.0 / 720.0 + t2 * (1.0 / 30240.0 + t2 * (1.0 / 1209600.0 + t2 / 47900160.0)));
  } else {
    const double h = 0.5 * std::sqrt(t2);
    c = (1 - h * std::cos(h) / std::sin(h)) / t2;
  }
  poly(w, 0.5, c, jr);
  poly(w, -0.5, c, jl);
}

inline void matmul(const double a[3][3], const double b[3][3], double c[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
}

// q₀ ⊕ α (q₁ ⊖ q₀); d = [D₀ | D₁] (3x6, row-major):
// D₀ = R(τ)ᵀ - α J_r(τ) J_l⁻¹(w), D₁ = α J_r(τ) J_r⁻¹(w), w = log(q̄₀ q₁), τ = α w
inline void quat_interpolation(const double* in, double* q_out, double* d) {
  const Q q0{in[0], in[1], in[2], in[3]}, q1{in[4], in[5], in[6], in[7]};
  const double alpha = in[8];
  double w[3];
  log(mul(conj(q0), q1), w);
  const double tau[3] = {alpha * w[0], alpha * w[1], alpha * w[2]};
  const Q e = exp(tau);
  const Q q = mul(q0, e);
  q_out[0] = q.x;
  q_out[1] = q.y;
  q_out[2] = q.z;
  q_out[3] = q.w;
  double r[3][3], jr[3][3], jri[3][3], jli[3][3], a[3][3], b[3][3];
  matrix(e, r);
  right_jacobian(tau, jr);
  inverse_jacobians(w, jri, jli);
  matmul(jr, jli, a);
  matmul(jr, jri, b);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      d[i * 6 + j] = r[j][i] - alpha * a[i][j];
      d[i * 6 + 3 + j] = alpha * b[i][j];
    }
}

// one preintegration step; d (9x21, row-major) in (θ_j, p_j, v_j, b_g, b_a, ω, a)
inline void imu_integration(const double* in, double* state, double* d) {
  const Q r{in[0], in[1], in[2], in[3]};
  const double* p = in + 4;
  const double* v = in + 7;
  const double* bg = in + 10;
  const double* ba = in + 13;
  const double* om = in + 16;
  const double* ac = in + 19;
  const double dt = in[22];
  const double wdt[3] = {(om[0] - bg[0]) * dt, (om[1] - bg[1]) * dt, (om[2] - bg[2]) * dt};
  const double a[3] = {ac[0] - ba[0], ac[1] - ba[1], ac[2] - ba[2]};
  const Q dr = exp(wdt);
  const Q q = mul(r, dr);
  double m[3][3];
  matrix(r, m);
  const double h = std::fabs(dt) * dt * 0.5;
  double ra[3];
  for (int i = 0; i < 3; ++i) ra[i] = m[i][0] * a[0] + m[i][1] * a[1] + m[i][2] * a[2];
  state[0] = q.x;
  state[1] = q.y;
  state[2] = q.z;
  state[3] = q.w;
  for (int i = 0; i < 3; ++i) {
    state[4 + i] = p[i] + v[i] * dt + ra[i] * h;
    state[7 + i] = v[i] + ra[i] * dt;
  }
  for (int i = 0; i < 9 * 21; ++i) d[i] = 0;
  double drm[3][3], jr[3][3], sa[3][3], rsa[3][3];
  matrix(dr, drm);
  right_jacobian(wdt, jr);
  skew(a, sa);
  matmul(m, sa, rsa);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      d[i * 21 + j] = drm[j][i];                // θ_k / θ_j = ΔRᵀ
      d[i * 21 + 9 + j] = -jr[i][j] * dt;       // θ_k / b_g
      d[i * 21 + 15 + j] = jr[i][j] * dt;       // θ_k / ω
      d[(3 + i) * 21 + j] = -rsa[i][j] * h;     // p_k / θ_j
      d[(3 + i) * 21 + 12 + j] = -m[i][j] * h;  // p_k / b_a
      d[(3 + i) * 21 + 18 + j] = m[i][j] * h;   // p_k / a
      d[(6 + i) * 21 + j] = -rsa[i][j] * dt;    // v_k / θ_j
      d[(6 + i) * 21 + 12 + j] = -m[i][j] * dt;
      d[(6 + i) * 21 + 18 + j] = m[i][j] * dt;
    }
  for (int i = 0; i < 3; ++i) {
    d[(3 + i) * 21 + 3 + i] = 1;   // p_k / p_j
    d[(3 + i) * 21 + 6 + i] = dt;  // p_k / v_j
    d[(6 + i) * 21 + 6 + i] = 1;   // v_k / v_j
  }
}

// the pixel of a world point seen by a rolling-shutter camera; d (2x21, row-major) in
// (θ_wi, t_wi, θ_ic, t_ic, ω, v, p_w)
inline void rolling_shutter_camera(const double* in, double* pix, double* d) {
  const Q r_wi{in[0], in[1], in[2], in[3]};
  const double* t_wi = in + 4;
  const Q r_ic{in[7], in[8], in[9], in[10]};
  const double* t_ic = in + 11;
  const double* om = in + 14;
  const double* vel = in + 17;
  const double* pw = in + 20;
  const double t = in[23];
  const double* cam = in + 24;
  const double wt[3] = {om[0] * t, om[1] * t, om[2] * t};
  const Q dr = exp(wt);
  const Q r_row = mul(r_wi, dr);
  const Q r_cam = mul(r_row, r_ic);
  double mrow[3][3], mcam[3][3], mic[3][3], mdr[3][3];
  matrix(r_row, mrow);
  matrix(r_cam, mcam);
  matrix(r_ic, mic);
  matrix(dr, mdr);
  double tc[3], rel[3], p[3];
  for (int i = 0; i < 3; ++i)
    tc[i] = t_wi[i] + vel[i] * t + mrow[i][0] * t_ic[0] + mrow[i][1] * t_ic[1] + mrow[i][2] * t_ic[2];
  for (int i = 0; i < 3; ++i) rel[i] = pw[i] - tc[i];
  for (int i = 0; i < 3; ++i) p[i] = mcam[0][i] * rel[0] + mcam[1][i] * rel[1] + mcam[2][i] * rel[2];
  const double iz = 1.0 / p[2];
  const double x = p[0] * iz, y = p[1] * iz;
  const double fx = cam[0], fy = cam[1], cx = cam[2], cy = cam[3], k1 = cam[4], k2 = cam[5],
               k3 = cam[6], p1 = cam[7], p2 = cam[8];
  const double r2 = x * x + y * y;
  const double radial = 1 + k1 * r2 + k2 * (r2 * r2) + k3 * (r2 * r2 * r2);
  const double dr2 = k1 + 2 * k2 * r2 + 3 * k3 * r2 * r2;
  pix[0] = (radial * x + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)) * fx + cx;
  pix[1] = (radial * y + 2 * p1 * (r2 + 2 * y * y) + p2 * x * y) * fy + cy;
  // d pixel / d (x, y), then d (x, y) / d p
  const double dxx = radial + 2 * x * x * dr2 + 2 * p1 * y + 6 * p2 * x;
  const double dxy = 2 * x * y * dr2 + 2 * p1 * x + 2 * p2 * y;
  const double dyx = 2 * x * y * dr2 + 4 * p1 * x + p2 * y;
  const double dyy = radial + 2 * y * y * dr2 + 12 * p1 * y + p2 * x;
  double jp[2][3];
  const double dd[2][2] = {{dxx * fx, dxy * fx}, {dyx * fy, dyy * fy}};
  for (int i = 0; i < 2; ++i) {
    jp[i][0] = dd[i][0] * iz;
    jp[i][1] = dd[i][1] * iz;
    jp[i][2] = -(dd[i][0] * x + dd[i][1] * y) * iz;
  }
  // d p / d inputs: M = [p]× R_icᵀ + R_icᵀ [t_ic]×, θ_wi: M ΔRᵀ, ω: M J_r(ω t) t,
  // t_wi: -R_camᵀ, θ_ic: [p]×, t_ic: -R_icᵀ, v: -R_camᵀ t, p_w: R_camᵀ
  double sp[3][3], st[3][3], ict[3][3], m1[3][3], m2[3][3], mm[3][3], jr[3][3], drt[3][3];
  skew(p, sp);
  skew(t_ic, st);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      ict[i][j] = mic[j][i];
      drt[i][j] = mdr[j][i];
    }
  matmul(sp, ict, m1);
  matmul(ict, st, m2);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) mm[i][j] = m1[i][j] + m2[i][j];
  double dwi[3][3], dom[3][3];
  matmul(mm, drt, dwi);
  right_jacobian(wt, jr);
  matmul(mm, jr, dom);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) {
      double a = 0, b = 0, c = 0, e = 0, f = 0, g = 0;
      for (int k = 0; k < 3; ++k) {
        a += jp[i][k] * dwi[k][j];
        b += jp[i][k] * mcam[j][k];
        c += jp[i][k] * sp[k][j];
        e += jp[i][k] * mic[j][k];
        f += jp[i][k] * dom[k][j];
      }
      g = b;
      d[i * 21 + j] = a;
      d[i * 21 + 3 + j] = -b;
      d[i * 21 + 6 + j] = c;
      d[i * 21 + 9 + j] = -e;
      d[i * 21 + 12 + j] = f * t;
      d[i * 21 + 15 + j] = -b * t;
      d[i * 21 + 18 + j] = g;
    }
}

}  // namespace hand
