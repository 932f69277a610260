"""Regenerates Kirchhoff's reference vectors (`docs/conformance.md` is their guide).

    python proofs-tests/vectors/generate.py            # rewrite the files
    python proofs-tests/vectors/generate.py --check    # fail (exit 1) if any file is stale

Every expected value is computed here, in arbitrary precision with mpmath, from the definitions
of the groups as matrix groups, not from Kirchhoff's f64 code: `Ad_X u = (X û X⁻¹)^∨`,
`ad_u v = [û, v̂]^∨`, the Jacobians as the series `J_l(u) = Σ ad_uᵏ/(k+1)!`, exp in closed form
and log by its own construction; each is checked against another construction in `self_check`.
The working precision of each vector grows with the digits its inputs can cancel (1300 digits at
1e-300), and each value is computed twice, at that precision and 20 digits more, and must agree
to 34 significant digits of its block's scale. The inputs are f64 numbers and are taken exactly.
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing
import os
import random
import sys
import time
import zlib
from decimal import ROUND_HALF_EVEN, Context, Decimal
from pathlib import Path

import mpmath
from mpmath import mp, mpf

SCHEMA = "kirchhoff-vectors/1"
DIGITS = 34
HERE = Path(__file__).resolve().parent
PI = math.pi

# ---------------------------------------------------------------------------------------------
# linear algebra on lists of mpf (row-major lists of lists)


def zeros(r, c):
    return [[mpf(0)] * c for _ in range(r)]


def eye(n):
    m = zeros(n, n)
    for i in range(n):
        m[i][i] = mpf(1)
    return m


def mat_mul(a, b):
    bt = list(zip(*b))
    return [[mpmath.fdot(row, col) for col in bt] for row in a]


def mat_vec(a, v):
    return [mpmath.fdot(row, v) for row in a]


def mat_add(a, b, s=1):
    return [[x + s * y for x, y in zip(ra, rb)] for ra, rb in zip(a, b)]


def scale(a, s):
    return [[x * s for x in r] for r in a]


def transpose(a):
    return [list(r) for r in zip(*a)]


_INVERSES: dict = {}


def inverse(a):
    """The inverse, computed 20 digits beyond the working precision; entries below the working
    precision of the largest (elimination's rounding where the exact entry is zero: the
    inverses of the block-triangular Jacobians) are zero. Remembered (the sensitivities ask
    for the same inverse many times)."""
    key = (mp.prec, tuple(tuple(r) for r in a))
    if key not in _INVERSES:
        _INVERSES[key] = _inverse(a)
    return _INVERSES[key]


def _inverse(a):
    with mp.workdps(mp.dps + 20):
        m = [list(r) for r in mpmath.inverse(mpmath.matrix(a)).tolist()]
    big = max(abs(x) for x in flat(m))
    floor = big * mpf(10) ** -(mp.dps - 5)
    return [[+x if abs(x) > floor else mpf(0) for x in r] for r in m]


def solve(a, b):
    return list(mpmath.lu_solve(mpmath.matrix(a), mpmath.matrix(b)))


def block(a, b, c, d):
    return [ra + rb for ra, rb in zip(a, b)] + [rc + rd for rc, rd in zip(c, d)]


def dot(u, v):
    return mpmath.fdot(u, v)


def skew3(w):
    return [[mpf(0), -w[2], w[1]], [w[2], mpf(0), -w[0]], [-w[1], w[0], mpf(0)]]


def norm(v):
    return mpmath.sqrt(dot(v, v))


def flat(m):
    return [x for r in m for x in r]


# ---------------------------------------------------------------------------------------------
# the groups as matrix groups: elements are homogeneous matrices, twists lists (rotation first)


class Group:
    """A matrix Lie group: `hat`, `vee`, `exp`, `log`, the element layouts of the files."""

    name: str
    dim: int
    blocks: list[int]  # the twist's (rotation, translation) split
    mat: int  # size of the homogeneous matrix

    def compose(self, x, y):
        return mat_mul(x, y)

    def inverse(self, x):
        return inverse(x)

    def adjoint(self, x):
        xi = self.inverse(x)
        cols = [self.vee(mat_mul(mat_mul(x, self.hat(e)), xi)) for e in self.basis()]
        return transpose(cols)

    def ad(self, u):
        hu = self.hat(u)
        cols = [
            self.vee(mat_add(mat_mul(hu, self.hat(e)), mat_mul(self.hat(e), hu), -1))
            for e in self.basis()
        ]
        return transpose(cols)

    def basis(self):
        return [[mpf(1) if i == j else mpf(0) for i in range(self.dim)] for j in range(self.dim)]

    def act(self, x, p):
        n = self.mat
        if self.blocks == [self.dim]:  # rotations
            return mat_vec(x, p)
        rt = [row[: n - 1] for row in x[: n - 1]]
        return [a + row[n - 1] for a, row in zip(mat_vec(rt, p), x[: n - 1])]


class SO2(Group):
    name, dim, blocks, mat = "SO2", 1, [1], 2
    element_in = "[re, im]: the unit complex number cos θ + i sin θ (normalised exactly)"
    element_out = "[re, im] = [cos θ, sin θ]"
    out_blocks = [2]

    def hat(self, u):
        return [[mpf(0), -u[0]], [u[0], mpf(0)]]

    def vee(self, a):
        return [a[1][0]]

    def element(self, v):
        r = mpmath.hypot(v[0], v[1])
        c, s = v[0] / r, v[1] / r
        return [[c, -s], [s, c]]

    def out(self, x):
        return [x[0][0], x[1][0]]

    def exp(self, u):
        return [[mpmath.cos(u[0]), -mpmath.sin(u[0])], [mpmath.sin(u[0]), mpmath.cos(u[0])]]

    def log(self, x):
        c, s = x[0][0], x[1][0]
        t = mpmath.atan2(s, c)
        alts = [[-t]] if s == 0 and c < 0 else []
        return [t], alts


def v2(theta):
    """SE(2)'s `V(θ) = [[sin θ/θ, -(1 - cos θ)/θ], [(1 - cos θ)/θ, sin θ/θ]]`."""
    if theta == 0:
        return eye(2)
    a, b = mpmath.sin(theta) / theta, (1 - mpmath.cos(theta)) / theta
    return [[a, -b], [b, a]]


class SE2(Group):
    name, dim, blocks, mat = "SE2", 3, [1, 2], 3
    element_in = "[re, im, x, y]: rotation as a unit complex number (normalised exactly), translation"
    element_out = "[cos θ, sin θ, x, y]"
    out_blocks = [2, 2]

    def hat(self, u):
        w, a, b = u
        z = mpf(0)
        return [[z, -w, a], [w, z, b], [z, z, z]]

    def vee(self, a):
        return [a[1][0], a[0][2], a[1][2]]

    def element(self, v):
        r = SO2().element(v[:2])
        return [r[0] + [mpf(v[2])], r[1] + [mpf(v[3])], [mpf(0), mpf(0), mpf(1)]]

    def out(self, x):
        return [x[0][0], x[1][0], x[0][2], x[1][2]]

    def exp(self, u):
        r = SO2().exp(u[:1])
        t = mat_vec(v2(u[0]), u[1:])
        return [r[0] + [t[0]], r[1] + [t[1]], [mpf(0), mpf(0), mpf(1)]]

    def log(self, x):
        (t,), alts = SO2().log([row[:2] for row in x[:2]])
        trans = [x[0][2], x[1][2]]
        out = [[t] + solve(v2(t), trans)]
        out += [[a[0]] + solve(v2(a[0]), trans) for a in alts]
        return out[0], out[1:]


def quat_matrix(q):
    x, y, z, w = q
    n = mpmath.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return [
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ]


def rodrigues(w):
    t = norm(w)
    if t == 0:
        return eye(3)
    k = skew3(w)
    return mat_add(mat_add(eye(3), scale(k, mpmath.sin(t) / t)), scale(mat_mul(k, k), (1 - mpmath.cos(t)) / t**2))


def so3_left_jacobian(w):
    t = norm(w)
    if t == 0:
        return eye(3)
    k = skew3(w)
    a = (1 - mpmath.cos(t)) / t**2
    b = (t - mpmath.sin(t)) / t**3
    return mat_add(mat_add(eye(3), scale(k, a)), scale(mat_mul(k, k), b))


def polar(m):
    """The orthogonal polar factor of a near-orthogonal matrix, by Newton's iteration."""
    x = m
    for _ in range(200):
        nxt = scale(mat_add(x, transpose(inverse(x))), mpf(1) / 2)
        d = max(abs(a - b) for a, b in zip(flat(nxt), flat(x)))
        x = nxt
        if d < mpf(10) ** (-mp.dps + 5):
            break
    return x


def so3_log(r):
    """`log R` by angle and axis: θ from atan2 of the skew and symmetric parts, the axis from the
    skew part, or near π from the symmetric part with the skew part's sign; at π both signs."""
    s = [(r[2][1] - r[1][2]) / 2, (r[0][2] - r[2][0]) / 2, (r[1][0] - r[0][1]) / 2]
    c = (r[0][0] + r[1][1] + r[2][2] - 1) / 2
    sn = norm(s)
    t = mpmath.atan2(sn, c)
    if t == 0:
        return [mpf(0)] * 3, []
    if c > 0:
        return [x * t / sn for x in s], []
    b = [[(r[i][j] + r[j][i]) / 2 - (c if i == j else 0) for j in range(3)] for i in range(3)]
    j = max(range(3), key=lambda i: b[i][i])
    a = [b[i][j] / mpmath.sqrt(b[j][j] * (1 - c)) for i in range(3)]
    side = dot(a, s)
    if side < 0:
        a = [-x for x in a]
    w = [x * t for x in a]
    return w, ([[-x for x in w]] if side == 0 else [])


class SO3(Group):
    name, dim, blocks, mat = "SO3", 3, [3], 3
    element_in = "[x, y, z, w]: a unit quaternion, scalar last (normalised exactly)"
    element_out = "the rotation matrix, row-major"
    out_blocks = [9]

    def hat(self, u):
        return skew3(u)

    def vee(self, a):
        return [a[2][1], a[0][2], a[1][0]]

    def element(self, v):
        return quat_matrix([mpf(x) for x in v])

    def from_matrix(self, v):
        return polar([[mpf(v[3 * i + j]) for j in range(3)] for i in range(3)])

    def out(self, x):
        return flat(x)

    def exp(self, u):
        return rodrigues(u)

    def log(self, x):
        return so3_log(x)


class SE3(Group):
    name, dim, blocks, mat = "SE3", 6, [3, 3], 4
    element_in = (
        "[qx, qy, qz, qw, x, y, z]: rotation as a unit quaternion, scalar last (normalised "
        "exactly), translation"
    )
    element_out = "[R (row-major, 9), x (3)]"
    out_blocks = [9, 3]

    def hat(self, u):
        k = skew3(u[:3])
        return [k[0] + [u[3]], k[1] + [u[4]], k[2] + [u[5]], [mpf(0)] * 4]

    def vee(self, a):
        return [a[2][1], a[0][2], a[1][0], a[0][3], a[1][3], a[2][3]]

    @staticmethod
    def make(r, t):
        return [r[i] + [t[i]] for i in range(3)] + [[mpf(0), mpf(0), mpf(0), mpf(1)]]

    def element(self, v):
        return self.make(quat_matrix([mpf(x) for x in v[:4]]), [mpf(x) for x in v[4:]])

    def from_matrix(self, v):
        return self.make(SO3().from_matrix(v[:9]), [mpf(x) for x in v[9:]])

    def out(self, x):
        return flat([r[:3] for r in x[:3]]) + [x[i][3] for i in range(3)]

    def exp(self, u):
        return self.make(rodrigues(u[:3]), mat_vec(so3_left_jacobian(u[:3]), u[3:]))

    def log(self, x):
        r = [row[:3] for row in x[:3]]
        t = [x[i][3] for i in range(3)]
        w, alts = so3_log(r)
        out = [w + solve(so3_left_jacobian(w), t)]
        out += [a + solve(so3_left_jacobian(a), t) for a in alts]
        return out[0], out[1:]


_JACOBIANS: dict = {}


def series_left_jacobian(ad):
    """`J_l = f(ad)`, `f(z) = Σ_k zᵏ/(k+1)! = (eᶻ - 1)/z`: the series at `ad/2ˢ` (norm below
    1/2, summed until the terms fall below the working precision), then `s` doublings
    `f(2z) = f(z)(eᶻ + 1)/2` with `eᶻ = 1 + z f(z)`, ten digits beyond the working precision
    (each value is computed again 20 digits higher, and the two must agree)."""
    key = (mp.prec, tuple(tuple(r) for r in ad))
    if key in _JACOBIANS:
        return _JACOBIANS[key]
    n = len(ad)
    size = max(abs(x) for x in flat(ad))
    s = max(0, int(mpmath.ceil(mpmath.log(size, 2))) + 1) if size > 0 else 0
    with mp.workdps(mp.dps + 10 + s):
        a = scale(ad, mpf(2) ** -s)
        eps = mpf(10) ** (-mp.dps)
        term, total = eye(n), eye(n)
        k = 0
        while True:
            k += 1
            term = scale(mat_mul(term, a), mpf(1) / (k + 1))
            total = mat_add(total, term)
            if max(abs(x) for x in flat(term)) < eps and k > 3:
                break
        for _ in range(s):
            e = mat_add(eye(n), mat_mul(a, total))
            total = scale(mat_mul(total, mat_add(e, eye(n))), mpf(1) / 2)
            a = scale(a, 2)
    out = [[+x for x in row] for row in total]
    _JACOBIANS[key] = out
    return out


class Cotangent:
    """`G ⋉ g*`: `(Q₁, P₁)(Q₂, P₂) = (Q₁Q₂, Ad*_{Q₂} P₁ + P₂)` with `Ad*_Q = Ad_Qᵀ`; exp is the
    one-parameter subgroup `(exp ξ, J_l(ξ)ᵀ η)`."""

    def __init__(self, g: Group):
        self.g = g
        self.name = g.name + "Cotangent"
        self.dim = 2 * g.dim
        self.blocks = g.blocks + g.blocks
        self.element_in = g.element_in + ", then the momentum P (dual-algebra coordinates)"
        self.element_out = g.element_out + ", then P"
        self.out_blocks = g.out_blocks + g.blocks

    def jl(self, xi):
        if self.g.name == "SE3":
            return se3_left_jacobian(xi)
        return series_left_jacobian(self.g.ad(xi))

    def split(self, u):
        return u[: self.g.dim], u[self.g.dim :]

    def element(self, v):
        k = len(v) - self.g.dim
        return (self.g.element(v[:k]), [mpf(x) for x in v[k:]])

    def out(self, x):
        return self.g.out(x[0]) + list(x[1])

    def compose(self, x, y):
        return (self.g.compose(x[0], y[0]), [a + b for a, b in zip(mat_vec(transpose(self.g.adjoint(y[0])), x[1]), y[1])])

    def inverse(self, x):
        qi = self.g.inverse(x[0])
        return (qi, [-a for a in mat_vec(transpose(self.g.adjoint(qi)), x[1])])

    def exp(self, u):
        xi, eta = self.split(u)
        return (self.g.exp(xi), mat_vec(transpose(self.jl(xi)), eta))

    def log(self, x):
        xi, alts = self.g.log(x[0])
        out = [xi + solve(transpose(self.jl(xi)), x[1])]
        out += [a + solve(transpose(self.jl(a)), x[1]) for a in alts]
        return out[0], out[1:]

    def coad_by_momentum(self, p):
        """`C_P`, the matrix of `ξ ↦ ad*_ξ P = ad_ξᵀ P`."""
        return transpose([mat_vec(transpose(self.g.ad(e)), p) for e in self.g.basis()])

    def adjoint(self, x):
        """`[[Ad_Q, 0], [Ad*_{Q⁻¹} C_P, Ad*_{Q⁻¹}]]` (checked against `X exp(εu) X⁻¹`)."""
        a = self.g.adjoint(x[0])
        ci = transpose(self.g.adjoint(self.g.inverse(x[0])))
        n = self.g.dim
        return block(a, zeros(n, n), mat_mul(ci, self.coad_by_momentum(x[1])), ci)

    def ad(self, u):
        """`[[ad_ζ, 0], [C_μ, -ad*_ζ]]` (checked against the derivative of `Ad_{exp(tu)}`)."""
        zeta, mu = self.split(u)
        n = self.g.dim
        a = self.g.ad(zeta)
        return block(a, zeros(n, n), self.coad_by_momentum(mu), scale(transpose(a), -1))


def se3_left_jacobian(u):
    """SE(3)'s left Jacobian in closed form `[[J, 0], [Q, J]]` (the coupling block `Q` of Barfoot,
    "State Estimation for Robotics", eq. 7.86, rotation first); checked against the series."""
    w, v = u[:3], u[3:]
    j = so3_left_jacobian(w)
    t = norm(w)
    W, V = skew3(w), skew3(v)
    q = scale(V, mpf(1) / 2)
    if t != 0:
        c1 = (t - mpmath.sin(t)) / t**3
        c2 = (t * t / 2 + mpmath.cos(t) - 1) / t**4
        c3 = (2 * t - 3 * mpmath.sin(t) + t * mpmath.cos(t)) / (2 * t**5)
        WV, VW, WW = mat_mul(W, V), mat_mul(V, W), mat_mul(W, W)
        WVW = mat_mul(WV, W)
        q = mat_add(q, scale(mat_add(mat_add(WV, VW), WVW), c1))
        q = mat_add(q, scale(mat_add(mat_add(mat_mul(WW, V), mat_mul(VW, W)), WVW, -3), c2))
        q = mat_add(q, scale(mat_add(mat_mul(WVW, W), mat_mul(W, WVW)), c3))
    return block(j, zeros(3, 3), q, j)


GROUPS = [SO2(), SE2(), SO3(), SE3()]

# ---------------------------------------------------------------------------------------------
# precision, sensitivity, formatting


def extra_digits(values):
    """Digits the closed forms can cancel for these inputs: `θ⁴` relative at `θ = 1e-300`."""
    small = [abs(x) for x in values if x != 0]
    lo = min(small) if small else 1.0
    return max(0, int(-5 * math.log10(lo))) if lo < 1 else 0


def fmt(x, digits=DIGITS):
    """`x` to `digits` significant digits, correctly rounded from its exact binary value, ties to
    even (IEEE's rule), as `d.ddd…e±N` (no exponent when it is 0). Written here rather than by
    `mpmath.nstr`, whose rounding of ties changed between mpmath 1.3 and 1.4: the files must not
    depend on the version installed."""
    if x == 0:
        return "0"
    sign, man, exp, _ = x._mpf_
    exact = Decimal(man << exp) if exp >= 0 else Decimal(man * 5**-exp).scaleb(exp, Context(prec=10**6))
    rounded = Context(prec=digits, rounding=ROUND_HALF_EVEN).plus(exact.copy_negate() if sign else exact)
    mantissa, power = format(rounded, f".{digits - 1}e").split("e")
    return mantissa if int(power) == 0 else f"{mantissa}e{int(power):+d}"


def written(v, c, block_scale):
    """An entry as the file writes it: to 34 significant digits where its two evaluations (at
    the working precision and 20 digits beyond) agree to that many, otherwise (an entry that is
    rounding at the block's scale, such as L_E where it is exactly zero) to 34 digits of the
    block's scale."""
    if v == c or abs(v - c) <= abs(c) * mpf(10) ** -(DIGITS + 1):
        return fmt(c)
    step = mpf(10) ** (int(mpmath.floor(mpmath.log10(block_scale))) - DIGITS)
    return fmt(mpmath.nint(c / step) * step)


def fscale(x):
    return float(fmt(x, 3))



def vector_blocks(lengths):
    """The block of each entry of a vector split into consecutive parts."""
    return [k for k, n in enumerate(lengths) for _ in range(n)]


def matrix_blocks(rows, cols):
    """The block of each entry of a row-major matrix split into row and column parts."""
    r, c = vector_blocks(rows), vector_blocks(cols)
    return [i * len(cols) + j for i in r for j in c]


def scales(value, kappa, block_of):
    """Per block: the largest magnitude of the value and of its sensitivity in it; a block that is
    zero is measured on the whole output's scale."""
    out = [mpf(0)] * (max(block_of) + 1)
    for v, k, b in zip(value, kappa, block_of):
        out[b] = max(out[b], abs(v), k)
    whole = max(out)
    return [m if m != 0 else whole for m in out]


def sensitivity(fn, vals, n_out):
    """`(Σⱼ |∂fᵢ/∂xⱼ| |xⱼ|, Σⱼ |∂²fᵢ/∂xⱼ²| xⱼ²/2)`, so that `κᵢ = first + ε second` is what a
    one-ulp relative change `ε` of each input does to the output, to first order and, where
    that vanishes (a minimum such as L_E at the desired state), to second; by central
    differences in the inputs' logarithms (zeros do not move). Where the value has alternatives
    (a log at exactly π), each perturbed value is differenced against the correct value nearest
    to it, so that κ is the sensitivity of each branch rather than the jump between them."""
    first_order, second_order = [mpf(0)] * n_out, [mpf(0)] * n_out
    with mp.workdps(30 + extra_digits([x for a in vals for x in a])):
        h = mpf(10) ** -12
        base, alts = fn(*[[mpf(c) for c in arg] for arg in vals])
        correct = [base, *alts]
        for ai, a in enumerate(vals):
            for j, x in enumerate(a):
                if x == 0:
                    continue
                outs = []
                for s in (1, -1):
                    b = [[mpf(c) for c in arg] for arg in vals]
                    b[ai][j] = mpf(x) * (1 + s * h)
                    outs.append(fn(*b)[0])
                if not alts:
                    for i in range(n_out):
                        first_order[i] += abs(outs[0][i] - outs[1][i]) / (2 * h)
                        second_order[i] += abs(outs[0][i] + outs[1][i] - 2 * base[i]) / (2 * h * h)
                    continue
                dev = []
                for o in outs:
                    c = min(correct, key=lambda c: max(abs(p - q) for p, q in zip(o, c)))
                    dev.append([p - q for p, q in zip(o, c)])
                for i in range(n_out):
                    first_order[i] += abs(dev[0][i] - dev[1][i]) / (2 * h)
                    second_order[i] += abs(dev[0][i] + dev[1][i]) / (2 * h * h)
    return first_order, second_order


def sensitivity_by_blocks(fn, vals, blocks, n_out):
    """κ as [`sensitivity`], but with the first block of the one input (a twist's rotation part)
    scaled as a whole rather than entry by entry: the Jacobians' series is too slow to
    differentiate entry by entry, and their conditioning in it is that of the angle. The
    Jacobians are affine in each later block (a translation, a momentum), so each of those
    entries' first-order term is exact: `|x_j ∂f/∂x_j| = |f(x) - f(x with x_j = 0)|`, which sees
    a cancellation between entries (`η·v` where its terms are much larger than it) that scaling
    the block as a whole hides."""
    first_order, second_order = [mpf(0)] * n_out, [mpf(0)] * n_out
    (u,) = vals
    with mp.workdps(30 + extra_digits(u)):
        h = mpf(10) ** -12
        base = fn([mpf(c) for c in u])[0]
        n = blocks[0]
        if any(x != 0 for x in u[:n]):
            outs = []
            for s in (1, -1):
                b = [mpf(c) * (1 + s * h) if k < n else mpf(c) for k, c in enumerate(u)]
                outs.append(fn(b)[0])
            for i in range(n_out):
                first_order[i] += abs(outs[0][i] - outs[1][i]) / (2 * h)
                second_order[i] += abs(outs[0][i] + outs[1][i] - 2 * base[i]) / (2 * h * h)
        for j in range(n, len(u)):
            if u[j] == 0:
                continue
            zeroed = fn([mpf(0) if k == j else mpf(c) for k, c in enumerate(u)])[0]
            for i in range(n_out):
                first_order[i] += abs(base[i] - zeroed[i])
    return first_order, second_order


class Quantity:
    """One quantity of a file: its inputs, output layout, blocks, tolerance and vectors."""

    def __init__(self, name, description, inputs, output, block_of, fn, ulps, ulps32, kappa=True, f32_flip=None):
        self.name, self.description = name, description
        self.inputs, self.output, self.block_of = inputs, output, block_of
        self.fn, self.ulps, self.ulps32, self.kappa = fn, ulps, ulps32, kappa
        # inputs -> the same inputs with the rotation inverted, where f32 cannot tell the two
        # sides of a half turn apart (`half_turn_flip`), else None
        self.f32_flip = f32_flip
        self.vectors = []

    def add(self, why, *args):
        vals = [[float(x) for x in a] for a in args]
        dps = 50 + extra_digits([x for v in vals for x in v])
        with mp.workdps(dps):
            value, alts = self.fn(*[[mpf(x) for x in v] for v in vals])
        with mp.workdps(dps + 20):
            check, _ = self.fn(*[[mpf(x) for x in v] for v in vals])
        assert len(value) == len(self.block_of), (self.name, len(value))
        if isinstance(self.kappa, list):
            assert not alts, self.name
            first, second = sensitivity_by_blocks(self.fn, vals, self.kappa, len(value))
        elif self.kappa:
            first, second = sensitivity(self.fn, vals, len(value))
        else:
            first, second = [mpf(0)] * len(value), [mpf(0)] * len(value)
        kappa = {p: [a + mpf(2) ** -bits * b for a, b in zip(first, second)] for p, bits in (("f64", 52), ("f32", 23))}
        sc = scales(value, kappa["f64"], self.block_of)
        sc32 = scales(value, kappa["f32"], self.block_of)
        for v, c, b in zip(value, check, self.block_of):
            assert abs(v - c) <= sc[b] * mpf(10) ** -(DIGITS + 1), (self.name, why, v, c, b, sc, vals)
        vec = {"why": why}
        vec.update({k: v for k, v in zip(self.inputs, vals)})
        vec["expected"] = [written(v, c, sc[b]) for v, c, b in zip(value, check, self.block_of)]
        if alts:
            with mp.workdps(dps + 20):
                _, alts_check = self.fn(*[[mpf(x) for x in v] for v in vals])
            vec["alternatives"] = [
                [written(v, c, sc[b]) for v, c, b in zip(a, ac, self.block_of)]
                for a, ac in zip(alts, alts_check)
            ]
        flipped = self.f32_flip(vals) if self.f32_flip and not alts else None
        if flipped is not None:
            with mp.workdps(dps):
                other, _ = self.fn(*[[mpf(x) for x in v] for v in flipped])
            with mp.workdps(dps + 20):
                other_check, _ = self.fn(*[[mpf(x) for x in v] for v in flipped])
            vec["alternatives_f32"] = [[written(v, c, sc32[b]) for v, c, b in zip(other, other_check, self.block_of)]]
        vec["scale"] = [fscale(s) for s in sc]
        vec["scale_f32"] = [fscale(s) for s in sc32]
        self.vectors.append(vec)

    def to_json(self):
        return {
            "description": self.description,
            "inputs": self.inputs,
            "output": self.output,
            "block_of": self.block_of,
            "tolerance": {"f64_ulps": self.ulps, "f32_ulps": self.ulps32},
            "vectors": self.vectors,
        }


def single(f):
    """A function of one value with no alternatives."""
    return lambda *a: (f(*a), [])


# ---------------------------------------------------------------------------------------------
# inputs chosen where implementations break

RNG = random.Random(20261217)
EPS = 2.0**-52
EPS32 = 2.0**-23


def unit(n):
    while True:
        v = [RNG.gauss(0, 1) for _ in range(n)]
        r = math.sqrt(sum(x * x for x in v))
        if r > 0.1:
            return [x / r for x in v]


def both_sides(s):
    return [("below", s * (1 - 2.0**-40)), ("above", s * (1 + 2.0**-40))]


# Kirchhoff's own switch points (in θ) and ones common elsewhere
SWITCHES = {
    "Kirchhoff sinc, f64 (EPS_ROOT[5])": EPS ** (1 / 6),
    "Kirchhoff (1 - cos θ)/θ², f64": 2 * EPS ** (1 / 6),
    "Kirchhoff log, f64 (EPS_ROOT[3])": 2 * EPS ** (1 / 4),
    "Kirchhoff cancelling series (θ = 1)": 1.0,
    "Kirchhoff sinc, f32": EPS32 ** (1 / 6),
    "Kirchhoff log, f32": 2 * EPS32 ** (1 / 4),
    "1e-10": 1e-10,
    "sqrt(eps)": math.sqrt(EPS),
    "1e-6": 1e-6,
    "1e-5": 1e-5,
    "1e-3": 1e-3,
    "1e-2": 1e-2,
}

TINY = [1e-300, 1e-200, 1e-100, 1e-50, 1e-20, 1e-15, 1e-12, 1e-8, 1e-4, 1e-2]


def angles(jacobian_inverse=False, large=True):
    out = [("zero", 0.0)]
    out += [(f"tiny {t:g}", t) for t in TINY]
    for name, s in SWITCHES.items():
        out += [(f"{side} switch {name}", v) for side, v in both_sides(s)]
    out += [(f"pi - 1e-{k}", PI - 10.0**-k) for k in range(1, 16)]
    out += [("pi (f64, below pi)", PI), ("next f64 above pi", math.nextafter(PI, 4.0))]
    if jacobian_inverse:
        out += [("4", 4.0), ("5", 5.0), ("2 pi - 0.3", 2 * PI - 0.3)]
    elif large:
        out += [("4", 4.0), ("2 pi - 1e-3", 2 * PI - 1e-3), ("2 pi", 2 * PI), ("7", 7.0), ("10", 10.0)]
        out += [("100", 100.0), ("1e3", 1e3), ("1e4", 1e4), ("1e5", 1e5)]
    else:
        out += [("4", 4.0), ("2 pi", 2 * PI), ("10", 10.0), ("50", 50.0)]
    return out


def rotvecs(**kw):
    out = []
    for i, (why, t) in enumerate(angles(**kw)):
        axis = [1.0, 0.0, 0.0] if i % 7 == 3 else unit(3)
        out.append((why + (" (x axis)" if i % 7 == 3 else ""), [t * a for a in axis]))
    return out


def f64(x):
    return float(x)


def quat_of(theta, axis):
    """The f64 quaternion nearest to the rotation by θ about a unit axis, scalar last."""
    with mp.workdps(60):
        h = mpf(theta) / 2
        s, c = mpmath.sin(h), mpmath.cos(h)
        return [f64(s * a) for a in axis] + [f64(c)]


def rotation_f64(theta, axis):
    """The f64 rotation matrix nearest to the exact one (orthonormal to an ulp), row-major."""
    with mp.workdps(60):
        w = [mpf(theta) * mpf(a) for a in axis]
        return [f64(x) for x in flat(rodrigues(w))]


def quaternions():
    out = [("identity", [0.0, 0.0, 0.0, 1.0]), ("identity as w = -1", [0.0, 0.0, 0.0, -1.0])]
    for why, t in angles(large=False)[1:]:
        if t > PI + 1e-9:
            continue
        out.append((why, quat_of(t, unit(3))))
    a = unit(3)
    out.append(("pi exactly, oblique axis, w = +0", [a[0], a[1], a[2], 0.0]))
    a = unit(3)
    out.append(("pi exactly, oblique axis, w = -0", [a[0], a[1], a[2], -0.0]))
    out.append(("pi exactly about x", [1.0, 0.0, 0.0, 0.0]))
    for t in (1e-8, 0.5, 3.0):
        q = quat_of(t, unit(3))
        out.append((f"w < 0 (the quaternion -q of angle {t:g})", [-x for x in q]))
    out.append(("w = -1 + tiny", [1e-9, 0.0, 0.0, -math.sqrt(1 - 1e-18)]))
    return out


def matrices():
    out = [("identity", [1.0, 0, 0, 0, 1, 0, 0, 0, 1])]
    for why, t in angles(large=False)[1:]:
        if t > PI + 1e-9:
            continue
        out.append((why + ", rounded (orthonormal to an ulp)", rotation_f64(t, unit(3))))
    out.append(("pi exactly about (1, 1, 0)/sqrt 2", [0.0, 1, 0, 1, 0, 0, 0, 0, -1]))
    out.append(("pi exactly about (1, -1, 0)/sqrt 2", [0.0, -1, 0, -1, 0, 0, 0, 0, -1]))
    out.append(("pi exactly about z", [-1.0, 0, 0, 0, -1, 0, 0, 0, 1]))
    a = unit(3)
    out.append(("pi about an oblique axis, rounded (symmetric, so exactly pi)", rotation_f64(PI, a)))
    return out


def translations():
    return [
        ("unit translation", [RNG.uniform(-1, 1) for _ in range(3)]),
        ("translation 1e-10", [1e-10 * RNG.uniform(-1, 1) for _ in range(3)]),
        ("translation 1e10", [1e10 * RNG.uniform(-1, 1) for _ in range(3)]),
        ("translation 1e3", [1e3 * RNG.uniform(-1, 1) for _ in range(3)]),
    ]


def twist_samples(g, rv):
    """Twists of `g` with the rotation parts `rv`."""
    out = []
    for i, (why, w) in enumerate(rv):
        if g.name == "SO2":
            out.append((why, [norm3(w) * (1 if i % 2 else -1)]))
        elif g.name == "SE2":
            v = [RNG.uniform(-2, 2) for _ in range(2)]
            out.append((why, [norm3(w) * (1 if i % 2 else -1)] + v))
        elif g.name == "SO3":
            out.append((why, w))
        else:
            out.append((why, w + [RNG.uniform(-2, 2) for _ in range(3)]))
    if g.name in ("SE2", "SE3"):
        n = g.dim - g.blocks[0]
        for s in (1e-10, 1e10):
            for why, w in rv[:: max(1, len(rv) // 4)]:
                rot = [norm3(w)] if g.name == "SE2" else w
                out.append((why + f", translation part {s:g}", rot + [s * RNG.uniform(-1, 1) for _ in range(n)]))
    return out


def norm3(w):
    return math.sqrt(sum(x * x for x in w))


def elements(g):
    """Elements in the file layout: special ones first, then random ones."""
    if g.name == "SO2":
        out = [("identity", [1.0, 0.0]), ("pi, +0", [-1.0, 0.0]), ("pi, -0", [-1.0, -0.0])]
        for why, t in angles(large=False)[1:]:
            if t <= PI:
                out.append((why, [math.cos(t), math.sin(t)]))
        out += [("pi - 1e-15 below the axis", [math.cos(PI - 1e-15), -math.sin(PI - 1e-15)])]
        out += [("just below the negative real axis, im = -1e-300", [-1.0, -1e-300])]
        return out
    if g.name == "SE2":
        base = elements(SO2())
        out = []
        for i, (why, c) in enumerate(base):
            tw, t = translations()[i % 4]
            out.append((f"{why}, {tw}", c + t[:2]))
        return out
    if g.name == "SO3":
        return quaternions()
    out = []
    for i, (why, q) in enumerate(quaternions()):
        tw, t = translations()[i % 4]
        out.append((f"{why}, {tw}", q + t))
    return out


def momenta(g, k):
    s = [1.0, 1e-8, 1e8, 1e3][k % 4]
    return [s * RNG.uniform(-1, 1) for _ in range(g.dim)], f"momentum scale {s:g}"


# f32 cannot tell the sides of a half turn apart within this many radians of it: 16 f32 ulps of
# a quaternion's entries (the maps' tolerance) move its rotation by up to 2·16·2⁻²³ = 2⁻¹⁸
HALF_TURN_F32 = 2.0**-18


def half_turn_flip(layout):
    """For a log whose input's rotation is within `HALF_TURN_F32` of a half turn (the generator
    asks only where the value has no alternatives: exactly at one, it has both): the same inputs with the rotation inverted (a
    quaternion conjugated, a matrix transposed; exact in f32 too), whose log is the value on
    the other side of the half turn, a correct value in f32. `layout` is "quaternion" or
    "matrix"; the entries after the rotation (translation, momentum) are kept."""
    def flip(vals):
        (x,) = vals
        if layout == "quaternion":
            v, w = x[:3], x[3]
            angle = 2 * math.atan2(math.sqrt(sum(a * a for a in v)), abs(w))
            out = [-a for a in v] + [w] + list(x[4:])
        else:
            angle = math.acos(max(-1.0, min(1.0, (x[0] + x[4] + x[8] - 1) / 2)))
            out = [x[3 * (i % 3) + i // 3] for i in range(9)] + list(x[9:])
        if PI - angle >= HALF_TURN_F32:
            return None
        return [out]
    return flip


def group_files(g):
    """The four families of a base group."""
    tb = vector_blocks(g.blocks)
    eb = vector_blocks(g.out_blocks)
    mb = matrix_blocks(g.blocks, g.blocks)
    n = g.dim
    twist = f"twist, {n} numbers, rotation first"
    elin, elout = g.element_in, g.element_out
    rows = f"{n}x{n} matrix, row-major"

    maps = [
        Quantity("exp", "exp(u)", {"u": twist}, elout, eb, single(lambda u: g.out(g.exp(u))), 16, 16),
        Quantity("log", "log(X), the twist with rotation angle in [0, π]", {"x": elin}, twist, tb,
                 lambda x: g.log(g.element(x)), 16, 16,
                 f32_flip=half_turn_flip("quaternion") if g.name in ("SO3", "SE3") else None),
    ]
    if hasattr(g, "from_matrix"):
        maps.append(Quantity(
            "log_from_matrix",
            "log(X) of an element given by its matrix: the log of the matrix's orthogonal polar factor",
            {"matrix": "rotation matrix row-major" + (", then the translation" if g.name == "SE3" else "")},
            twist, tb, lambda m: g.log(g.from_matrix(m)), 16, 16, f32_flip=half_turn_flip("matrix")))
    ops = [
        Quantity("compose", "X Y", {"x": elin, "y": elin}, elout, eb,
                 single(lambda x, y: g.out(g.compose(g.element(x), g.element(y)))), 8, 8),
        Quantity("inverse", "X⁻¹", {"x": elin}, elout, eb,
                 single(lambda x: g.out(g.inverse(g.element(x)))), 8, 8),
        Quantity("act", "X · p: R p, or R p + t", {"x": elin, "point": f"{g.mat if g.blocks == [g.dim] else g.mat - 1} numbers"},
                 "the point", vector_blocks([g.mat if g.blocks == [g.dim] else g.mat - 1]),
                 single(lambda x, p: g.act(g.element(x), p)), 8, 8),
    ]
    adj = [
        Quantity("adjoint", "Ad_X, with Ad_X u = (X û X⁻¹)^∨", {"x": elin}, rows, mb,
                 single(lambda x: flat(g.adjoint(g.element(x)))), 8, 8),
        Quantity("coadjoint", "Ad*_X = Ad_Xᵀ, the dual map: ⟨Ad*_X P, u⟩ = ⟨P, Ad_X u⟩", {"x": elin}, rows, mb,
                 single(lambda x: flat(transpose(g.adjoint(g.element(x))))), 8, 8),
        Quantity("ad", "ad_u, with ad_u v = [u, v] = (û v̂ - v̂ û)^∨", {"u": twist}, rows, mb,
                 single(lambda u: flat(g.ad(u))), 8, 8),
        Quantity("coad", "ad*_u = ad_uᵀ", {"u": twist}, rows, mb,
                 single(lambda u: flat(transpose(g.ad(u)))), 8, 8),
        Quantity("bracket", "[u, v]", {"u": twist, "v": twist}, twist, tb,
                 single(lambda u, v: mat_vec(g.ad(u), v)), 8, 8),
    ]
    jac = jacobian_quantities(g.ad, n, mb, twist, rows, g.blocks)
    return {"maps": maps, "operations": ops, "adjoints": adj, "jacobians": jac}


def jacobian_quantities(ad, n, mb, twist, rows, blocks):
    jl = lambda u: series_left_jacobian(ad(u))
    jr = lambda u: series_left_jacobian(ad([-x for x in u]))
    return [
        Quantity("left_jacobian", "J_l(u) = Σ ad_uᵏ/(k+1)!: exp(u + δ) ≈ exp(J_l δ) exp(u)", {"u": twist}, rows, mb,
                 single(lambda u: flat(jl(u))), 32, 32, kappa=blocks),
        Quantity("right_jacobian", "J_r(u) = J_l(-u): exp(u + δ) ≈ exp(u) exp(J_r δ)", {"u": twist}, rows, mb,
                 single(lambda u: flat(jr(u))), 32, 32, kappa=blocks),
        Quantity("left_jacobian_inverse", "J_l(u)⁻¹", {"u": twist}, rows, mb,
                 single(lambda u: flat(inverse(jl(u)))), 32, 32, kappa=blocks),
        Quantity("right_jacobian_inverse", "J_r(u)⁻¹", {"u": twist}, rows, mb,
                 single(lambda u: flat(inverse(jr(u)))), 32, 32, kappa=blocks),
    ]


def fill_group(g, files):
    maps, ops, adj, jac = (files[k] for k in ("maps", "operations", "adjoints", "jacobians"))
    for why, u in twist_samples(g, rotvecs()):
        maps[0].add(why, u)
    for why, x in elements(g):
        maps[1].add(why, x)
    if len(maps) > 2:
        for i, (why, m) in enumerate(matrices()):
            if g.name == "SE3":
                tw, t = translations()[i % 4]
                maps[2].add(f"{why}, {tw}", m + t)
            else:
                maps[2].add(why, m)
    els = elements(g)
    picks = els[:: max(1, len(els) // 12)]
    for i, (why, x) in enumerate(picks):
        y_why, y = els[(7 * i + 5) % len(els)]
        ops[0].add(f"{why} times {y_why}", x, y)
        ops[1].add(why, x)
        d = g.mat if g.blocks == [g.dim] else g.mat - 1
        s = [1.0, 1e-10, 1e10, 1e3][i % 4]
        ops[2].add(f"{why}, point scale {s:g}", x, [s * RNG.uniform(-1, 1) for _ in range(d)])
        adj[0].add(why, x)
        adj[1].add(why, x)
    tw = twist_samples(g, rotvecs(large=False))
    for i, (why, u) in enumerate(tw[:: max(1, len(tw) // 12)]):
        adj[2].add(why, u)
        adj[3].add(why, u)
        adj[4].add(why, u, tw[(5 * i + 3) % len(tw)][1])
    for why, u in twist_samples(g, rotvecs(large=False)):
        jac[0].add(why, u)
        jac[1].add(why, u)
    for why, u in twist_samples(g, rotvecs(jacobian_inverse=True)):
        jac[2].add(why, u)
        jac[3].add(why, u)


def cotangent_files(c):
    g = c.g
    n = c.dim
    tb = vector_blocks(c.blocks)
    eb = vector_blocks(c.out_blocks)
    mb = matrix_blocks(c.blocks, c.blocks)
    twist = f"twist (ξ, η), {n} numbers: the {g.name} twist, then the dual-algebra part"
    rows = f"{n}x{n} matrix, row-major"
    maps = [
        Quantity("exp", "exp(ξ, η) = (exp ξ, J_l(ξ)ᵀ η)", {"u": twist}, c.element_out, eb,
                 single(lambda u: c.out(c.exp(u))), 16, 16),
        Quantity("log", "log(Q, P) = (log Q, J_l(log Q)⁻ᵀ P)", {"x": c.element_in}, twist, tb,
                 lambda x: c.log(c.element(x)), 16, 16,
                 f32_flip=half_turn_flip("quaternion") if g.name in ("SO3", "SE3") else None),
    ]
    ops = [
        Quantity("compose", "(Q₁, P₁)(Q₂, P₂) = (Q₁Q₂, Ad*_{Q₂} P₁ + P₂)", {"x": c.element_in, "y": c.element_in},
                 c.element_out, eb, single(lambda x, y: c.out(c.compose(c.element(x), c.element(y)))), 8, 8),
        Quantity("inverse", "(Q, P)⁻¹ = (Q⁻¹, -Ad*_{Q⁻¹} P)", {"x": c.element_in}, c.element_out, eb,
                 single(lambda x: c.out(c.inverse(c.element(x)))), 8, 8),
    ]
    adj = [
        Quantity("adjoint", "Ad_X = [[Ad_Q, 0], [Ad*_{Q⁻¹} C_P, Ad*_{Q⁻¹}]], C_P ξ = ad*_ξ P", {"x": c.element_in},
                 rows, mb, single(lambda x: flat(c.adjoint(c.element(x)))), 8, 8),
        Quantity("coadjoint", "Ad*_X = Ad_Xᵀ", {"x": c.element_in}, rows, mb,
                 single(lambda x: flat(transpose(c.adjoint(c.element(x))))), 8, 8),
        Quantity("ad", "ad_(ζ, μ) = [[ad_ζ, 0], [C_μ, -ad*_ζ]]", {"u": twist}, rows, mb,
                 single(lambda u: flat(c.ad(u))), 8, 8),
        Quantity("coad", "ad*_u = ad_uᵀ", {"u": twist}, rows, mb, single(lambda u: flat(transpose(c.ad(u)))), 8, 8),
        Quantity("bracket", "[u, v] = ad_u v", {"u": twist, "v": twist}, twist, tb,
                 single(lambda u, v: mat_vec(c.ad(u), v)), 8, 8),
    ]
    jac = jacobian_quantities(c.ad, n, mb, twist, rows, c.blocks)
    return {"maps": maps, "operations": ops, "adjoints": adj, "jacobians": jac}


def fill_cotangent(c):
    files = cotangent_files(c)
    g = c.g
    maps, ops, adj, jac = (files[k] for k in ("maps", "operations", "adjoints", "jacobians"))
    tw = twist_samples(g, rotvecs())
    for i, (why, u) in enumerate(tw[:: max(1, len(tw) // 24)]):
        p, pw = momenta(g, i)
        maps[0].add(f"{why}, {pw}", u + p)
    els = elements(g)
    for i, (why, x) in enumerate(els[:: max(1, len(els) // 24)]):
        p, pw = momenta(g, i)
        maps[1].add(f"{why}, {pw}", x + p)
    picks = els[:: max(1, len(els) // 10)]
    for i, (why, x) in enumerate(picks):
        p, pw = momenta(g, i)
        y_why, y = els[(7 * i + 5) % len(els)]
        q, qw = momenta(g, i + 1)
        ops[0].add(f"({why}, {pw}) times ({y_why}, {qw})", x + p, y + q)
        ops[1].add(f"{why}, {pw}", x + p)
        adj[0].add(f"{why}, {pw}", x + p)
        adj[1].add(f"{why}, {pw}", x + p)
    tws = twist_samples(g, rotvecs(large=False))
    sel = tws[:: max(1, len(tws) // 10)]
    for i, (why, u) in enumerate(sel):
        p, pw = momenta(g, i)
        adj[2].add(f"{why}, {pw}", u + p)
        adj[3].add(f"{why}, {pw}", u + p)
        v, vw = momenta(g, i + 2)
        adj[4].add(f"{why}, {pw}", u + p, sel[(3 * i + 1) % len(sel)][1] + v)
    for i, (why, u) in enumerate(sel):
        p, pw = momenta(g, i)
        jac[0].add(f"{why}, {pw}", u + p)
        jac[1].add(f"{why}, {pw}", u + p)
    inv = twist_samples(g, rotvecs(jacobian_inverse=True))
    for i, (why, u) in enumerate(inv[:: max(1, len(inv) // 10)]):
        p, pw = momenta(g, i)
        jac[2].add(f"{why}, {pw}", u + p)
        jac[3].add(f"{why}, {pw}", u + p)
    return files


# ---------------------------------------------------------------------------------------------
# the tracking controller, from the theorem's coordinate-free form (docs/math.md, section 6)

_MEMO: dict = {}


def tracker_all(g, args):
    """(wrench, L_E, dissipation, closed-loop vector field) of the tracker on `g`:
    `W = W_d + Ad*_{Q_d}[-ad*_{W̃} P_E - ad*_{U_E} Ad*_{Q_d⁻¹} P_d - K_d U_E - ∇Φ(Q_E)]` with
    `W̃ = Ad_{Q_d} U_d`, `P_E = Ad*_{Q_d⁻¹}(P - P_d)`, `U_E = Ad_{Q_d} 𝕀⁻¹(P - P_d)`,
    `Q_E = Q Q_d⁻¹`; `L_E = ½⟨P_E, U_E⟩ + Φ(Q_E)`; dissipation `⟨K_d U_E, U_E⟩`; the ideal plant
    `Ṗ = ad*_U P + W`, `U = 𝕀⁻¹ P`."""
    key = (g.name, mp.prec, tuple(tuple(a) for a in args))
    if key in _MEMO:
        return _MEMO[key]
    x, p, xd, pd, wd, m = args[:6]
    gains = args[6:]
    n = g.dim
    q, qd = g.element(x), g.element(xd)
    minv = inverse([m[i * n:(i + 1) * n] for i in range(n)])
    dp = [a - b for a, b in zip(p, pd)]
    du, ud = mat_vec(minv, dp), mat_vec(minv, pd)
    ad_qd = g.adjoint(qd)
    coad_qd_inv = transpose(g.adjoint(g.inverse(qd)))
    pe, ue, wt = mat_vec(coad_qd_inv, dp), mat_vec(ad_qd, du), mat_vec(ad_qd, ud)
    qe = g.compose(q, g.inverse(qd))
    phi, grad = potential(g, qe, gains)
    damp = damping(g, ue, gains)
    coad = lambda u, v: mat_vec(transpose(g.ad(u)), v)
    inner = [
        -a - b - c - d
        for a, b, c, d in zip(coad(wt, pe), coad(ue, mat_vec(coad_qd_inv, pd)), damp, grad)
    ]
    w = [a + b for a, b in zip(wd, mat_vec(transpose(ad_qd), inner))]
    lyap = dot(pe, ue) / 2 + phi
    diss = dot(damp, ue)
    u = mat_vec(minv, p)
    pdot = [a + b for a, b in zip(coad(u, p), w)]
    if g.name == "SO3":
        rate = u
    else:
        k = g.blocks[0]
        rot = [row[: g.mat - 1] for row in q[: g.mat - 1]]
        rate = u[:k] + mat_vec(rot, u[k:])
    out = (w, [lyap], [diss], rate + pdot)
    _MEMO[key] = out
    return out


def potential(g, qe, gains):
    """`Φ(Q_E)` and its left-trivialised differential `∇Φ` (`d/dt Φ = ⟨∇Φ, U_E⟩`)."""
    if g.name == "SE2":
        k, kx = gains[0][0], [gains[2][:2], gains[2][2:]]
        c, s = qe[0][0], qe[1][0]
        t = [qe[0][2], qe[1][2]]
        rot = [row[:2] for row in qe[:2]]
        kt = mat_vec(kx, t)
        return k * (1 - c) + dot(t, kt) / 2, [k * s] + mat_vec(transpose(rot), kt)
    if g.name == "SO3":
        k = [gains[0][3 * i:3 * i + 3] for i in range(3)]
        r = qe
    else:
        k = [[gains[0][i] if i == j else mpf(0) for j in range(3)] for i in range(3)]
        r = [row[:3] for row in qe[:3]]
    kr = mat_mul(k, r)
    phi = (mpmath.fsum(k[i][i] for i in range(3)) - mpmath.fsum(kr[i][i] for i in range(3))) / 2
    grad = [(kr[2][1] - kr[1][2]) / 2, (kr[0][2] - kr[2][0]) / 2, (kr[1][0] - kr[0][1]) / 2]
    if g.name == "SO3":
        return phi, grad
    kx = [gains[2][3 * i:3 * i + 3] for i in range(3)]
    t = [qe[i][3] for i in range(3)]
    kt = mat_vec(kx, t)
    return phi + dot(t, kt) / 2, grad + mat_vec(transpose(r), kt)


def damping(g, ue, gains):
    if g.name == "SE2":
        kx = [gains[3][:2], gains[3][2:]]
        return [gains[1][0] * ue[0]] + mat_vec(kx, ue[1:])
    kr = [gains[1][3 * i:3 * i + 3] for i in range(3)]
    if g.name == "SO3":
        return mat_vec(kr, ue)
    kx = [gains[3][3 * i:3 * i + 3] for i in range(3)]
    return mat_vec(kr, ue[:3]) + mat_vec(kx, ue[3:])


def spd(n, diag, coupling):
    """A random symmetric positive-definite matrix, row-major."""
    a = [[RNG.uniform(-1, 1) * coupling for _ in range(n)] for _ in range(n)]
    m = [[sum(a[i][k] * a[j][k] for k in range(n)) + (diag[i] if i == j else 0) for j in range(n)] for i in range(n)]
    return [m[i][j] for i in range(n) for j in range(n)]


TRACKER_INPUTS = {
    "SE3": ["x", "p", "x_d", "p_d", "w_d", "inertia", "k_rp", "k_rd", "k_xp", "k_xd"],
    "SO3": ["x", "p", "x_d", "p_d", "w_d", "inertia", "k_rp", "k_rd"],
    "SE2": ["x", "p", "x_d", "p_d", "w_d", "inertia", "k_rp", "k_rd", "k_xp", "k_xd"],
}


def tracker_file(g):
    names = TRACKER_INPUTS[g.name]
    qs = tracker_quantities(g)
    for why, args in tracker_cases(g):
        vals = [args[k] for k in names]
        for q in qs:
            q.add(why, *vals)
    return qs


def tracker_quantities(g):
    """The four quantities of a tracker's file, without vectors."""
    n = g.dim
    names = TRACKER_INPUTS[g.name]
    desc = {
        "x": g.element_in, "p": f"momentum P, {n} numbers", "x_d": "desired element, same layout",
        "p_d": "desired momentum P_d", "w_d": "feed-forward wrench W_d = Ṗ_d - ad*_{U_d} P_d",
        "inertia": f"𝕀, {n}x{n} symmetric positive definite, row-major",
        "k_rp": {"SE3": "diagonal of K^R_p (3)", "SO3": "K^R_p, 3x3 symmetric, row-major", "SE2": "k^R_p (1)"}[g.name],
        "k_rd": {"SE3": "K^R_d, 3x3", "SO3": "K^R_d, 3x3", "SE2": "k^R_d (1)"}[g.name],
        "k_xp": {"SE3": "K^x_p, 3x3", "SE2": "K^x_p, 2x2"}.get(g.name),
        "k_xd": {"SE3": "K^x_d, 3x3", "SE2": "K^x_d, 2x2"}.get(g.name),
    }
    inputs = {k: desc[k] for k in names}
    tb = vector_blocks(g.blocks)
    rate = "(ω, ẋ = R v)" if g.name != "SO3" else "ω"
    qs = [
        Quantity("wrench", "the tracking law's body-frame wrench W", inputs, f"wrench, {n} numbers", tb,
                 single(lambda *a: tracker_all(g, a)[0]), 256, 256),
        Quantity("lyapunov", "L_E = H_E + Φ(Q_E)", inputs, "one number", [0],
                 single(lambda *a: tracker_all(g, a)[1]), 256, 256),
        Quantity("dissipation", "⟨K_d U_E, U_E⟩ = -dL_E/dt", inputs, "one number", [0],
                 single(lambda *a: tracker_all(g, a)[2]), 256, 256),
        Quantity("closed_loop", f"the closed loop's vector field on the ideal plant: {rate}, then Ṗ", inputs,
                 f"{2 * n} numbers", vector_blocks(g.blocks + g.blocks),
                 single(lambda *a: tracker_all(g, a)[3]), 256, 256),
    ]
    return qs


def tracker_cases(g):
    n = g.dim
    els = elements(g)
    if g.name == "SE3":
        def inertia():
            return spd(6, [0.3, 0.4, 0.35, 12.0, 25.0, 24.0], 0.3)
        def gains(s=1.0):
            k = [s * RNG.uniform(1, 8) for _ in range(3)]
            return {"k_rp": k, "k_rd": spd(3, [2 * s] * 3, 0.3), "k_xp": spd(3, [5 * s] * 3, 0.5), "k_xd": spd(3, [10 * s] * 3, 0.5)}
    elif g.name == "SO3":
        def inertia():
            return spd(3, [0.3, 0.4, 0.35], 0.2)
        def gains(s=1.0):
            return {"k_rp": spd(3, [4 * s] * 3, 0.6), "k_rd": spd(3, [2 * s] * 3, 0.3)}
    else:
        def inertia():
            return spd(3, [2.0, 25.0, 30.0], 0.5)
        def gains(s=1.0):
            return {"k_rp": [s * 4.0], "k_rd": [s * 3.0], "k_xp": spd(2, [5 * s] * 2, 0.5), "k_xd": spd(2, [8 * s] * 2, 0.5)}

    def mom(s=1.0):
        return [s * RNG.uniform(-1, 1) for _ in range(n)]

    def case(why, x, xd, p=None, pd=None, s=1.0, gs=1.0):
        pd = pd if pd is not None else mom(s)
        p = p if p is not None else mom(s)
        d = {"x": x, "p": p, "x_d": xd, "p_d": pd, "w_d": mom(s), "inertia": inertia()}
        d.update(gains(gs))
        return why, d

    out = []
    x0 = els[len(els) // 2][1]
    pd = mom()
    out.append(case("at the desired state", x0, x0, p=pd, pd=pd))
    for i in range(5):
        out.append(case(f"random error {i}", els[(3 * i + 7) % len(els)][1], els[(5 * i + 2) % len(els)][1]))
    near_pi = [e for e in els if "pi - 1e-6" in e[0] or "pi - 1e-12" in e[0]]
    for why, x in near_pi:
        out.append(case(f"attitude error {why} from the identity", x, els[0][1]))
    exact = [e for e in els if "pi exactly" in e[0] or e[0].startswith("pi, +0")]
    if exact:
        out.append(case(f"attitude error {exact[0][0]}", exact[0][1], els[0][1]))
    tiny = [e for e in els if "tiny 1e-08" in e[0]]
    if tiny:
        out.append(case("error 1e-8 (attitude), momentum error 1e-8", tiny[0][1], els[0][1], p=[1e-8] * n, pd=[0.0] * n))
    if g.name != "SO3":
        k = g.blocks[0]
        far = list(els[4][1])
        far[-(n - k):] = [1000.0 * RNG.uniform(-1, 1) for _ in range(n - k)]
        far2 = list(far)
        far2[-(n - k):] = [a + RNG.uniform(-1, 1) for a in far[-(n - k):]]
        out.append(case("1000 m from the origin", far2, far))
    out.append(case("momentum scale 1e4", els[9][1], els[3][1], s=1e4))
    out.append(case("gains 1e-3", els[6][1], els[11][1], gs=1e-3))
    out.append(case("gains 1e3", els[8][1], els[2][1], gs=1e3))
    return out


# ---------------------------------------------------------------------------------------------
# files

CONVENTIONS = {
    "twist": "rotation first: SO(2) ω; SE(2) (ω, v_x, v_y); SO(3) ω; SE(3) (ω, v); a cotangent "
    "group's twist is (ξ, η), the group's twist then its dual-algebra part",
    "hat": "SE(3) û = [[ω^×, v], [0, 0]], SE(2) û = [[0, -ω, v_x], [ω, 0, v_y], [0, 0, 0]]; "
    "elements act on points as homogeneous matrices, so an element maps body coordinates to "
    "world coordinates",
    "quaternion": "[x, y, z, w], scalar last; the input's exact normalisation is the element, "
    "and q and -q are the same rotation",
    "matrices": "row-major",
    "log": "rotation angle in [0, π]; where the angle is exactly π both logarithms are correct "
    "and the second is listed in 'alternatives'",
    "jacobians": "J_r: exp(u + δ) = exp(u) exp(J_r(u) δ + O(δ²)); J_l: exp(u + δ) = "
    "exp(J_l(u) δ + O(δ²)) exp(u); J_l(u) = Σ_k ad_uᵏ/(k+1)!, J_r(u) = J_l(-u)",
    "adjoint": "Ad_X u = (X û X⁻¹)^∨; ad_u v = [u, v] = (û v̂ - v̂ û)^∨",
    "coadjoint": "Ad*_X = Ad_Xᵀ and ad*_u = ad_uᵀ (the dual maps, ⟨Ad*_X P, u⟩ = ⟨P, Ad_X u⟩); "
    "not Ad_{X⁻¹}ᵀ",
    "cotangent": "G ⋉ g*: (Q₁, P₁)(Q₂, P₂) = (Q₁Q₂, Ad*_{Q₂} P₁ + P₂), exp(ξ, η) = "
    "(exp ξ, J_l(ξ)ᵀ η)",
}

RULE = (
    "A vector passes when every output entry i has |got_i - expected_i| <= ulps * "
    "ulp(scale[block_of[i]]), with ulp(s) = 2^(floor(log2 s) - 52) in f64 and "
    "2^(floor(log2 s) - 23) in f32, for expected or for one of the alternatives (in f32 also "
    "for one of 'alternatives_f32': the log on the other side of a half turn, for a rotation "
    "within 2^-18 rad of one, which 16 f32 ulps of its input can cross). Each block's "
    "scale is the largest magnitude in it of the expected value and of its sensitivity "
    "κ_i = Σ_j (|∂f_i/∂x_j| |x_j| + ε |∂²f_i/∂x_j²| x_j²/2), ε the precision's ulp of 1 "
    "(so 'scale' is f64's, 'scale_f32' f32's): what one ulp of each input can change, to first "
    "order and, where that vanishes (L_E at its minimum), to second (for the Jacobians, each block of u is scaled as a whole instead of each entry; "
    "where there are alternatives, each perturbed value against the correct value nearest to it); "
    "an algorithm exact on inputs already rounded cannot be asked for more. A block that is "
    "zero uses the whole output's scale, and a zero scale asks for exactly zero. In f32, "
    "inputs are rounded to f32 first, and vectors with an input that is nonzero below f32's "
    "smallest normal number or above its largest are skipped."
)


def dump(meta, quantities):
    """The file's text: the header indented, one vector per line."""
    lines = ["{"]
    for k, v in meta.items():
        lines.append(f"  {json.dumps(k)}: {json.dumps(v, ensure_ascii=False)},")
    lines.append('  "quantities": {')
    for qi, q in enumerate(quantities):
        d = q.to_json()
        vectors = d.pop("vectors")
        lines.append(f"    {json.dumps(q.name)}: {{")
        for k, v in d.items():
            lines.append(f"      {json.dumps(k)}: {json.dumps(v, ensure_ascii=False)},")
        lines.append('      "vectors": [')
        for vi, vec in enumerate(vectors):
            comma = "," if vi + 1 < len(vectors) else ""
            lines.append(f"        {json.dumps(vec, ensure_ascii=False)}{comma}")
        lines.append("      ]")
        lines.append("    }" + ("," if qi + 1 < len(quantities) else ""))
    lines.append("  }")
    lines.append("}")
    return "\n".join(lines) + "\n"


def meta(group, family, g):
    m = {
        "schema": SCHEMA,
        "group": group,
        "family": family,
        "regenerate": "python proofs-tests/vectors/generate.py",
        "guide": "docs/conformance.md",
        "digits": DIGITS,
        "element_input": g.element_in,
        "element_output": g.element_out,
        "conventions": CONVENTIONS,
        "tolerance_rule": RULE,
    }
    return m


def slug(name):
    return name.lower().replace("cotangent", "-cotangent")


def jobs():
    """The independent parts of the set, each with its own seed: a group's four files, a
    cotangent group's, a tracker's."""
    out = [(g.name, "group") for g in GROUPS] + [(g.name + "Cotangent", "cotangent") for g in GROUPS]
    out += [(f"tracker-{n}", "tracker") for n in ("SE3", "SO3", "SE2")]
    # the longest first, so that the pool finishes together
    cost = ["SE3Cotangent", "SE3", "tracker-SE3", "SO3Cotangent", "SE2Cotangent", "tracker-SO3", "tracker-SE2"]
    return sorted(out, key=lambda j: cost.index(j[0]) if j[0] in cost else len(cost))


def build_job(job):
    global RNG
    name, kind = job
    RNG = random.Random(zlib.crc32(name.encode()))
    files = {}
    if kind == "group":
        g = next(g for g in GROUPS if g.name == name)
        fam = group_files(g)
        fill_group(g, fam)
        for family, qs in fam.items():
            files[f"{slug(g.name)}/{family}.json"] = dump(meta(g.name, family, g), qs)
    elif kind == "cotangent":
        c = Cotangent(next(g for g in GROUPS if g.name + "Cotangent" == name))
        for family, qs in fill_cotangent(c).items():
            files[f"{slug(c.name)}/{family}.json"] = dump(meta(c.name, family, c), qs)
    else:
        g = {"SE3": SE3(), "SO3": SO3(), "SE2": SE2()}[name.split("-")[1]]
        m = meta(g.name, "tracker", g)
        m["conventions"] = dict(CONVENTIONS, tracker=tracker_all.__doc__.split("\n", 1)[1].strip())
        files[f"tracker/{slug(g.name)}.json"] = dump(m, tracker_file(g))
    return files


def build(only=None, processes=None):
    """Every file's path (relative to this folder) and text, the jobs run in parallel."""
    todo = [j for j in jobs() if not only or j[0] in only]
    files = {}
    with multiprocessing.Pool(processes or os.cpu_count()) as pool:
        start = time.monotonic()
        for done, part in enumerate(pool.imap_unordered(build_job, todo), 1):
            files.update(part)
            print(f"  {done}/{len(todo)} parts, {time.monotonic() - start:.0f} s: {', '.join(sorted(part))}",
                  file=sys.stderr, flush=True)
    return dict(sorted(files.items()))


def self_check():
    """Each construction against another, at 60 digits: exp against the matrix exponential, log
    against exp, the Jacobian series against derivatives of exp and log, the closed-form SE(3)
    Jacobian against the series, the cotangent Ad and ad against derivatives of the group law,
    ∇Φ against the derivative of Φ, and the theorem's dL_E/dt = -dissipation on every tracker."""
    r = random.Random(7)
    tol = mpf(10) ** -30
    with mp.workdps(60):
        def close(a, b, what):
            d = max(abs(x - y) for x, y in zip(flat(a) if isinstance(a[0], list) else a, flat(b) if isinstance(b[0], list) else b))
            assert d < tol, (what, d)

        def d_dt(f, h=mpf(10) ** -25):
            return [(a - b) / (2 * h) for a, b in zip(f(h), f(-h))]

        for g in GROUPS + [Cotangent(g) for g in GROUPS]:
            for _ in range(3):
                u = [mpf(r.uniform(-1.5, 1.5)) for _ in range(g.dim)]
                x = g.exp(u)
                if isinstance(g, Group):
                    close(x, [list(row) for row in mpmath.expm(mpmath.matrix(g.hat(u))).tolist()], g.name + " exp")
                    close(g.log(x)[0], u, g.name + " log")
                    close(g.exp(g.log(x)[0]), x, g.name + " exp log")
                else:
                    close(c_flat(g.exp([2 * a for a in u])), c_flat(g.compose(x, x)), g.name + " one-parameter subgroup")
                    close(g.log(x)[0], u, g.name + " log")
                    y = g.exp([mpf(r.uniform(-1, 1)) for _ in range(g.dim)])
                    ad_num = transpose([d_dt(lambda h: g.log(g.compose(g.compose(y, g.exp([h * b for b in e])), g.inverse(y)))[0]) for e in basis(g.dim)])
                    close(g.adjoint(y), ad_num, g.name + " Ad")
                    for j, e in enumerate(basis(g.dim)):
                        col = d_dt(lambda h: mat_vec(g.adjoint(g.exp([h * a for a in u])), e), h=mpf(10) ** -20)
                        close(col, [row[j] for row in g.ad(u)], g.name + " ad")
                jl = series_left_jacobian(g.ad(u))
                num = transpose([d_dt(lambda h: g.log(g.compose(g.exp([a + h * b for a, b in zip(u, e)]), g.inverse(x)))[0]) for e in basis(g.dim)])
                close(jl, num, g.name + " J_l")
                if g.name == "SO3":
                    close(jl, so3_left_jacobian(u), "SO3 closed-form J_l")
                if g.name == "SE3":
                    close(jl, se3_left_jacobian(u), "SE3 closed-form J_l")
        for g in (SE3(), SO3(), SE2()):
            for why, args in tracker_cases(g)[:4]:
                vals = [[mpf(x) for x in args[k]] for k in TRACKER_INPUTS[g.name]]
                w, (lyap,), (diss,), rate = tracker_all(g, vals)
                n = g.dim
                m = [vals[5][i * n:(i + 1) * n] for i in range(n)]
                minv = inverse(m)
                u = mat_vec(minv, vals[1])
                ud = mat_vec(minv, vals[3])
                pdot = rate[n:]
                pddot = [a + b for a, b in zip(mat_vec(transpose(g.ad(ud)), vals[3]), vals[4])]
                q, qd = g.element(vals[0]), g.element(vals[2])

                def lyap_at(h):
                    qh = g.compose(q, g.exp([h * a for a in u]))
                    qdh = g.compose(qd, g.exp([h * a for a in ud]))
                    st = [element_layout(g, qh), [a + h * b for a, b in zip(vals[1], pdot)],
                          element_layout(g, qdh), [a + h * b for a, b in zip(vals[3], pddot)]] + vals[4:]
                    return tracker_all(g, st)[1]
                dl = d_dt(lyap_at, h=mpf(10) ** -20)[0]
                assert abs(dl + diss) < mpf(10) ** -25 * max(1, abs(diss)), (g.name, why, dl, diss)


def basis(n):
    return [[mpf(1) if i == j else mpf(0) for i in range(n)] for j in range(n)]


def c_flat(x):
    return flat(x[0]) + list(x[1])


def element_layout(g, x):
    """An element matrix back in the input layout (exact, for the self-check's flows)."""
    if g.name == "SO3":
        return quaternion_of(x)
    if g.name == "SE3":
        return quaternion_of([row[:3] for row in x[:3]]) + [x[i][3] for i in range(3)]
    return [x[0][0], x[1][0], x[0][2], x[1][2]]


def quaternion_of(r):
    w = mpmath.sqrt(max(mpf(0), 1 + r[0][0] + r[1][1] + r[2][2])) / 2
    assert w > mpf(1) / 10
    return [(r[2][1] - r[1][2]) / (4 * w), (r[0][2] - r[2][0]) / (4 * w), (r[1][0] - r[0][1]) / (4 * w), w]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", action="store_true", help="fail if a file differs from what this generates")
    ap.add_argument("--only", nargs="*", help="groups to generate (SO3, SE3Cotangent, tracker-SE3, ...)")
    ap.add_argument("--no-self-check", action="store_true")
    a = ap.parse_args()
    if not a.no_self_check:
        self_check()
    files = build(a.only)
    stale = []
    for rel, text in files.items():
        path = HERE / rel
        if a.check:
            if not path.exists() or path.read_text(encoding="utf-8") != text:
                stale.append(rel)
        else:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
    n = sum(t.count('"expected"') for t in files.values())
    if a.check:
        if stale:
            print(f"stale: {', '.join(stale)}; run python proofs-tests/vectors/generate.py", file=sys.stderr)
            sys.exit(1)
        print(f"{len(files)} files, {n} vectors: up to date")
    else:
        print(f"wrote {len(files)} files, {n} vectors")


if __name__ == "__main__":
    main()
