"""Non-Hertzian normal contact of the local wear (``local_normal: nonhertz_fast``): KP on the moving grid.

At every step n the gap on the moving grid is the nominal quadratic gap of the contact point,
A x² + B y² (Johnson's A, B of the ``ContactModel``: ½ the curvature sums 1/Rx, 1/Ry), minus
the rail roughness under each cell (laterally coherent; cell i lies over rail sample
n + i − c, samples beyond the record take the end values), shifted so that its minimum is zero
(the approach is measured from the first point of contact). The pressure is the Kik–Piotrowski
solution (``contact.patch.kp_normal.kp_solve_kernel``) at the load N(n), with the penetration
factor ε that gives the Hertz area for the nominal curvatures (``hertz_penetration_factor``).
The tangential update is that of the ``nonhertz_fast`` patch solver: Kalker's coefficients at
the equivalent ellipse of the KP patch (a_e = 3π Σa_j² / (8 Σa_j), b_e = area/(π a_e);
log(a_e/b_e) quantised to 1e-4 as the solver does), FASTSIM flexibilities at (a_e, b_e) made
per strip (L ∝ a_j, ``strip_flexibilities``), the KP leading edge and half-length per strip.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from numba import njit

from ..contact.kalker import kalker_coefficients
from ..contact.patch.kp_normal import _force, hertz_penetration_factor, influence_table, kp_solve_kernel
from ..contact.patch.simplified import transient_kernel

__all__ = ["KPSetup", "kp_setup", "kp_chunk", "kalker_table"]

#: log(a/b) step of the Kalker-coefficient table (the quantisation of ``NonHertzFast``)
KALKER_LOG_STEP = 1e-4
#: half-range of log(a_e/b_e) around the nominal value covered by the table (a factor e^1.5 ≈ 4.5)
KALKER_LOG_RANGE = 1.5
#: relative load tolerance and iterations of the KP load iteration (the solver's defaults)
KP_TOL, KP_MAXIT = 1e-10, 60
#: N(δ) of the KP model jumps where a cell enters the contact (~1e-6 N relative on the wear grids):
#: an iteration stopped by KP_MAXIT fails only if N(δ) misses the load by more than this
#: (the pressure is scaled to carry the load exactly in any case)
KP_LOAD_FAIL = 1e-3


@lru_cache(maxsize=8)
def kalker_table(log_aob_centre: float, nu: float) -> tuple[int, np.ndarray]:
    """(k0, C (m, 3)): Kalker's C11, C22, C23 at log(a/b) = (k0 + k)·1e-4, k = 0 … m − 1."""
    k_c = int(round(log_aob_centre / KALKER_LOG_STEP))
    half = int(round(KALKER_LOG_RANGE / KALKER_LOG_STEP))
    k0 = k_c - half
    keys = np.round((k0 + np.arange(2 * half + 1)) * KALKER_LOG_STEP, 4)
    c = np.ascontiguousarray(np.asarray(kalker_coefficients(np.exp(keys), nu), dtype=float).T)
    c.setflags(write=False)
    return k0, c


class KPSetup:
    """Constants of the KP chunk kernel for one contact and one moving grid."""

    __slots__ = ("quad", "eps", "table", "e_star", "g", "k0", "ctab")

    def __init__(self, quad, eps, table, e_star, g, k0, ctab):
        self.quad, self.eps, self.table, self.e_star = quad, eps, table, e_star
        self.g, self.k0, self.ctab = g, k0, ctab


def kp_setup(contact_model, xc, yc, dx, dy) -> KPSetup:
    """Nominal gap A x² + B y² on the cells, calibrated ε, influence table, Kalker table."""
    pt = contact_model.point
    ca, cb = float(pt.curvature_x_1_m), float(pt.curvature_y_1_m)  # Johnson A, B: h = A x² + B y²
    quad = np.ascontiguousarray(ca * xc[:, None] ** 2 + cb * yc[None, :] ** 2)
    eps = hertz_penetration_factor(2.0 * ca, 2.0 * cb, contact_model.e_star_pa)
    table = influence_table(xc.size, yc.size, float(dx), float(dy))
    k0, ctab = kalker_table(round(math.log(contact_model.hertz.a_over_b), 4), float(contact_model.poisson_ratio))
    return KPSetup(quad, eps, table, contact_model.e_star_pa, contact_model.shear_modulus_pa, k0, ctab)


@njit(cache=True)
def store_step(k, p, work, p_out, t_out, s_out, tx, ty):
    """Keep step k's pressure, |τ| and |slip| (work rows τx, τy, sx, sy) and carry its traction."""
    nx, ny = p.shape
    for i in range(nx):
        for j in range(ny):
            p_out[k, i, j] = p[i, j]
            # tractions ≤ 1e12 Pa and slips ≤ 1: no overflow to guard against (hypot is 3× slower)
            tx_, ty_, sx_, sy_ = work[0, i, j], work[1, i, j], work[2, i, j], work[3, i, j]
            t_out[k, i, j] = math.sqrt(tx_ * tx_ + ty_ * ty_)
            s_out[k, i, j] = math.sqrt(sx_ * sx_ + sy_ * sy_)
            tx[i, j] = work[0, i, j]
            ty[i, j] = work[1, i, j]


@njit(cache=True)
def _flex_of_patch(half, area, g, k0, ctab, fl):
    """Per-strip (L1, L2, L3) of ``NonHertzFast`` for the KP patch (strip half-lengths, area)."""
    ny = half.size
    s1, s2, s3 = 0.0, 0.0, 0.0
    for j in range(ny):
        s1 += half[j]
        s2 += half[j] * half[j]
        s3 += half[j] ** 3
    if s1 <= 0.0:
        for j in range(ny):
            fl[0, j], fl[1, j], fl[2, j] = 1.0, 1.0, 1.0
        return
    ae = 3.0 * math.pi * s2 / (8.0 * s1)
    be = area / (math.pi * ae)
    k = int(round(math.log(ae / be) / 1e-4)) - k0
    k = min(max(k, 0), ctab.shape[0] - 1)
    c11, c22, c23 = ctab[k, 0], ctab[k, 1], ctab[k, 2]
    l1 = 8.0 * ae / (3.0 * c11 * g)
    l2 = 8.0 * ae / (3.0 * c22 * g)
    l3 = math.pi * ae * math.sqrt(ae / be) / (4.0 * g * c23)
    for j in range(ny):
        if half[j] > 0.0:
            f1, f3 = half[j] * s1 / s2, half[j] * s2 / s3
        else:
            f1, f3 = 1.0, 1.0
        fl[0, j], fl[1, j], fl[2, j] = l1 * f1, l2 * f1, l3 * f3


@njit(cache=True, nogil=True)
def kp_chunk(
    n0,
    n1,
    normal,
    rough,
    creep,
    d_guess,
    half_cells,
    quad,
    x,
    y,
    dx,
    dy,
    eps,
    table,
    e_star,
    g,
    k0,
    ctab,
    mu,
    tx,
    ty,
    work,
    state,
    p_out,
    t_out,
    s_out,
):
    """Transient steps n0..n1-1 with the KP pressure; fills p, |τ|, |slip| (m, nx, ny); carries (tx, ty).

    ``creep`` (n, 3) ξ, η, φ; ``rough`` (n,) roughness at the rail samples [m]; ``d_guess`` (n,) a
    first approach [m] (used when the previous step had no contact); ``state`` = [previous δ,
    steps touching the grid border, steps whose load iteration failed, first such step, steps
    stopped by the iteration limit within ``KP_LOAD_FAIL``]."""
    nx, ny = tx.shape
    n_rec = rough.size
    p = np.zeros((nx, ny))
    lead = np.zeros((nx, ny))
    half = np.zeros(ny)
    gap = np.empty((nx, ny))
    gap_p, gap_l, gap_h = np.empty((nx, ny)), np.empty((nx, ny)), np.empty(ny)
    stick = np.zeros((nx, ny), dtype=np.bool_)
    c = np.array([0.0, 0.0, 0.0, mu, dx, dx * dy])
    fl = np.ones((3, ny))
    for n in range(n0, n1):
        k = n - n0
        if normal[n] > 0.0:
            gmin = 1e300
            for i in range(nx):
                s = min(max(n + i - half_cells, 0), n_rec - 1)
                r = rough[s]
                for j in range(ny):
                    v = quad[i, j] - r
                    gap[i, j] = v
                    if v < gmin:
                        gmin = v
            for i in range(nx):
                for j in range(ny):
                    gap[i, j] -= gmin
            d0 = state[0] if state[0] > 0.0 else d_guess[n]
            d, _, area, _, conv, edge = kp_solve_kernel(
                gap, x, dx, dy, eps, d0, normal[n], table, e_star, KP_TOL, KP_MAXIT, p, lead, half
            )
            state[0] = d
            failed = False
            if not conv:
                # the pressure is already scaled to the load: N(δ) before scaling from the shape at δ
                nd = _force(gap, x, dx, dy, eps, d, table, e_star, gap_p, gap_l, gap_h)[0]
                failed = not (abs(nd - normal[n]) <= KP_LOAD_FAIL * normal[n])
                state[4] += 1
            if edge or failed:
                if state[3] < 0.0:
                    state[3] = n
                if edge:
                    state[1] += 1
                if failed:
                    state[2] += 1
            _flex_of_patch(half, area, g, k0, ctab, fl)
        else:
            p[:, :] = 0.0
            lead[:, :] = 0.0
            state[0] = 0.0
        c[0], c[1], c[2] = creep[n, 0], creep[n, 1], creep[n, 2]
        transient_kernel(tx, ty, dx, p, lead, x, y, c, fl, work, stick)
        store_step(k, p, work, p_out, t_out, s_out, tx, ty)
