"""Compiled pieces of the pass kernel (numba): the contact law of a wheelset's two contacts over
one step, the element search, the uniform-grid interpolation and the small dense solve, shared
by the stepping loop ``kernel_multi.run_multi`` (which steps one or several wheelsets).

Scheme ("exponential"): every linear mode is advanced exactly with inputs that vary
linearly over the step (first-order hold, second-order accurate), and the contact forces at
the end of the step are found implicitly: the contact quantities at t_{n+1} are affine in
the unknown forces F_{n+1} (free response + step compliance S·F), so a small Newton
(chord) iteration on the force components (f_x, f_y, N per contact) solves
F = law(y_free + S F). Linear parts are unconditionally stable; the stiff Hertz spring and
the creep "dampers" are implicit, so the step is limited by accuracy only (checks.py).

Status codes of the stepping loop: 0 ok, 1 non-finite state, 2 contact iteration did not
converge, 3 force blew up (> f_limit), 4 contact point left the track.

The contact quantities and forces are those of ``corrugation.dynamics.contact_law``, compiled
here. ``Samples`` is the single-wheelset pass's view of the samples.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from ..contact.laws import scalar
from .contact_law import FIT_CREEPAGE, FIT_LOAD, FIT_OF_INPUT, HERTZ_C, N_POLES, TRANSIENT, laws_for

#: fast-math without 'nnan'/'ninf': the non-finite checks must survive optimisation; 'reassoc'
#: lets the reductions over modes vectorise
FAST = dict(cache=True, nogil=True, fastmath={"nsz", "arcp", "contract", "afn", "reassoc"})


def _pos_pow(x, p):
    """``scalar.pos_pow`` with the laws' two exponents as roots (x√x, ∛x): within two ulp of
    x**p and several times cheaper than the general power, which the step calls a dozen times."""
    if x <= 0.0:
        return 0.0
    if p == 1.5:
        return x * math.sqrt(x)
    if p == 1.0 / 3.0:
        return np.cbrt(x)
    return x**p


def _norm2(a, b):
    """√(a² + b²): the forces here are bounded (|f| < 1e12 N), so hypot's overflow guard, a
    library call, is not needed."""
    return math.sqrt(a * a + b * b)


_LAW = laws_for({"pos_pow": _pos_pow, "norm2": _norm2, "select": scalar.select}, wrap=njit(inline="always", **FAST))
_root = njit(inline="always", **FAST)(_pos_pow)
_quantities = _LAW.contact_quantities
_forces = _LAW.contact_forces
_lag_time = _LAW.contact_lag_time
_forces_at = _LAW.contact_forces_at
_normal_force = _LAW.normal_force
_filter_time_of_root = _LAW.filter_time_of_root
_filter_output = _LAW.filter_output

#: Roughness on the uniform grid s0 + i·ds [m]: values (2, n) [m].
RoughnessArrays = namedtuple("RoughnessArrays", "s0 ds values")
#: Output samples (every ``sample_every``-th step), filled from index 0: t (n,), x (n,),
#: F (n, 6), aux (n, 6) steady fx, fy, mz, creep (n, 2, 3) ξ, η, φ, uw, ur (n, 2, 3) wheel and
#: rail displacements, rough (n, 2), Z (n, m), w (n, n_out) wheelset outputs, dy (n, 2) the
#: contacts' lateral shift Δy [m] (``contact_law.geometry_shift``).
Samples = namedtuple("Samples", "t x F aux creep uw ur rough Z w dy")


@njit(cache=True)
def _element(node_x, x):
    lo, hi = 0, len(node_x) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if node_x[mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo, (x - node_x[lo]) / (node_x[lo + 1] - node_x[lo])


@njit(cache=True)
def _interp_uniform(x0, dx, values, x):
    pos = (x - x0) / dx
    i = int(math.floor(pos))
    n = len(values)
    if i < 0:
        return values[0]
    if i >= n - 1:
        return values[n - 1]
    t = pos - i
    return values[i] * (1.0 - t) + values[i + 1] * t


@njit(**FAST)
def _invert(J, piv, col, x, Jinv):
    """Jinv = J⁻¹ of a small dense J (J is overwritten by its LU factors; piv, col, x work of
    length n): formed once per chord Jacobian, so that every Newton iteration is one
    matrix–vector product instead of a pivoted triangular solve."""
    n = J.shape[0]
    _lu_factor(J, piv)
    for j in range(n):
        for i in range(n):
            col[i] = 1.0 if i == j else 0.0
        _lu_solve(J, piv, col, x)
        for i in range(n):
            Jinv[i, j] = x[i]


@njit(**FAST)
def _lu_factor(J, piv):
    """In-place LU factorisation with partial pivoting of a small dense J (row swaps to ``piv``)."""
    n = J.shape[0]
    for k in range(n):
        p = k
        for i in range(k + 1, n):
            if abs(J[i, k]) > abs(J[p, k]):
                p = i
        piv[k] = p
        if p != k:
            for j in range(n):
                J[k, j], J[p, j] = J[p, j], J[k, j]
        d = J[k, k]
        for i in range(k + 1, n):
            f = J[i, k] / d
            J[i, k] = f
            for j in range(k + 1, n):
                J[i, j] -= f * J[k, j]


@njit(**FAST)
def _lu_solve(LU, piv, b, x):
    """x = J⁻¹ b from ``_lu_factor``'s LU and pivots (b is overwritten)."""
    n = len(b)
    for k in range(n):
        p = piv[k]
        if p != k:
            b[k], b[p] = b[p], b[k]
        for i in range(k + 1, n):
            b[i] -= LU[i, k] * b[k]
    for i in range(n - 1, -1, -1):
        acc = b[i]
        for j in range(i + 1, n):
            acc -= LU[i, j] * x[j]
        x[i] = acc / LU[i, i]


@njit(inline="always", **FAST)
def _pole_weights(tau, h):
    """Exact first-order-hold weights of one input-filter pole ẋ = (u − x)/τ over a step h with u
    linear from u0 to u1: x1 = e x0 + (1 − e) u0 + (1 − (1 − e)/r)(u1 − u0), r = h/τ, e = e^{−r};
    τ ≤ 0 (no contact): x1 = u1, weights (0, 1, 1)."""
    if tau > 0.0:
        r = h / tau
        e = math.exp(-r)
        return e, 1.0 - e, 1.0 - (1.0 - e) / r
    return 0.0, 1.0, 1.0


@njit(inline="always", **FAST)
def _filter_weights(k, cube, fit, f, h, V):
    """The weights of fit f's three poles (``TRANSIENT``) at the new normal force N, ``cube`` = ∛N:
    τ_i a/V (``filter_time_of_root``). Formed once per fit and evaluation: the creepages ξ, η, φ
    share theirs (one exponential per pole, not three, and one root for all)."""
    e0, a0, b0 = _pole_weights(_filter_time_of_root(k, cube, fit[f, 0, 0], V), h)
    e1, a1, b1 = _pole_weights(_filter_time_of_root(k, cube, fit[f, 0, 1], V), h)
    e2, a2, b2 = _pole_weights(_filter_time_of_root(k, cube, fit[f, 0, 2], V), h)
    return (e0, e1, e2), (a0, a1, a2), (b0, b1, b2)


@njit(inline="always", **FAST)
def _filter_step(u1, u0, xf, out_xf, p, j, wts, fit, f):
    """One step of input j of contact p's filter (``TRANSIENT``) with the weights ``wts`` of its
    fit f (``_filter_weights``); new pole states to out_xf[p, j]; returns u_f. Whole arrays and
    indices: no views in the Newton loop."""
    we, wa, wb = wts
    for i in range(N_POLES):
        out_xf[p, j, i] = we[i] * xf[p, j, i] + wa[i] * u0 + wb[i] * (u1 - u0)
    return _filter_output(
        u1, out_xf[p, j, 0], out_xf[p, j, 1], out_xf[p, j, 2], fit[f, 1, 0], fit[f, 1, 1], fit[f, 1, 2]
    )


@njit(**FAST)
def _contact_law(y, F_prev, fss_prev, consts, h, V, fit, xf, uf, out_F, out_aux, out_xf, w=0):
    """Forces F (6) of wheelset ``w``'s two contacts from their contact quantities y (per contact
    δ, ξ, η, φ) at t_{n+1}. Every array holds all wheelsets (contact p = 2w + c: y[4p:], F[3p:],
    consts[p], xf[p], …): indexing, not slicing, keeps the Newton loop free of array views.

    Lag (``TAU_UNIT`` > 0): the tangential forces lag, ḟ = (f_ss − f)/τ, τ ∝ a ∝ N^⅓, with f_ss
    linear over the step (exact for that). Input filters (``TRANSIENT``): each pole state of the
    inputs (N, ξ, η, φ) follows ẋ = (u − x)/τ_i with u linear over the step from ``uf`` (exact
    for that; τ_i = τ_i a/V at the new N, 0 without contact: x = u), written to ``out_xf``, and
    F = law(N_f, ξ_f, η_f, φ_f). out_aux per contact: the law's f_x, f_y and m_z."""
    for c in range(2):
        p = 2 * w + c
        k = consts[p]
        if k[TRANSIENT] > 0.5:
            N = _normal_force(y[4 * p], k[HERTZ_C])
            cube = _root(N, 1.0 / 3.0)
            w_load = _filter_weights(k, cube, fit, FIT_LOAD, h, V)
            w_creep = _filter_weights(k, cube, fit, FIT_CREEPAGE, h, V)
            u = (N, y[4 * p + 1], y[4 * p + 2], y[4 * p + 3])
            f0, f1, f2, f3 = FIT_OF_INPUT
            nf = _filter_step(u[0], uf[p, 0], xf, out_xf, p, 0, w_load if f0 == FIT_LOAD else w_creep, fit, f0)
            xif = _filter_step(u[1], uf[p, 1], xf, out_xf, p, 1, w_load if f1 == FIT_LOAD else w_creep, fit, f1)
            etaf = _filter_step(u[2], uf[p, 2], xf, out_xf, p, 2, w_load if f2 == FIT_LOAD else w_creep, fit, f2)
            phif = _filter_step(u[3], uf[p, 3], xf, out_xf, p, 3, w_load if f3 == FIT_LOAD else w_creep, fit, f3)
            fx, fy, mz = _forces_at(k, N, nf, xif, etaf, phif)
            gx, gy = fx, fy
        else:
            fx, fy, N, mz = _forces(k, y[4 * p], y[4 * p + 1], y[4 * p + 2], y[4 * p + 3])
            tau = _lag_time(k, N)
            if tau > 0.0:
                r = h / tau
                e = math.exp(-r)
                wt = 1.0 - (1.0 - e) / r
                gx = e * F_prev[3 * p] + (1.0 - e) * fss_prev[3 * p] + wt * (fx - fss_prev[3 * p])
                gy = e * F_prev[3 * p + 1] + (1.0 - e) * fss_prev[3 * p + 1] + wt * (fy - fss_prev[3 * p + 1])
            else:
                gx, gy = fx, fy
        out_F[3 * p] = gx
        out_F[3 * p + 1] = gy
        out_F[3 * p + 2] = N
        out_aux[3 * p] = fx
        out_aux[3 * p + 1] = fy
        out_aux[3 * p + 2] = mz
