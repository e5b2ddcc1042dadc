"""The Hertz moving-grid steps of the local wear (``wear.local``, ``normal: hertz``), compiled.

The same operations as ``contact.patch.simplified`` (``ellipse_pressure_kernel`` and
``transient_kernel``) on the local wear's grid, where two things are always true: the ellipse
is centred on the grid (x0 = y0 = 0) and the material moves by exactly one cell per step
(rolled = Δ, so the source of cell i is cell i + 1 of the previous step, no interpolation).
That lets every step be two flat, branch-free loops over all cells (select instead of if), which
LLVM vectorises; the general kernels branch per cell. Results equal theirs to round-off
(division by a and b replaced by multiplication with their inverses; the test compares the two).

Per step n, cells c = i·ny + j at (x_i, y_j):

* pressure: q = 1 − (y_j/b)² − (x_i/a)², p̂ = q (parabolic, FASTSIM) or √q (ellipsoidal) where
  q > 0, scaled to carry N: p = p̂ N / (Σ p̂ ΔxΔy);
* transient traction (Kalker's simplified theory): the source traction is cell c + ny's of the
  last step, loaded over dist = min(Δ, a_j − x_i) (a_j the strip's half-length, the leading
  edge), τ* = τ_src − (ξ/L1 − φy/L3, η/L2 + φ x_m/L3)·dist, clipped to μp; the slip of a
  clipped cell s = −L (τ* − τ)/Δ; out of contact τ = s = 0.

Outputs as ``store_step``: pressure, |τ| and |slip| per step and cell; the tractions carried. Or,
with a wear law that has a compiled per-cell form (``wear.cell``), the law evaluated in the loop
and its depth deposited on the rail samples directly: no (steps, cells) arrays are formed (their
memory traffic, not the arithmetic, was then the larger cost).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .cell import ARCHARD, archard_cell, cell_rate

__all__ = ["hertz_chunk"]

#: NumPy's error model: a division by zero gives inf instead of raising, so the loops have no early
#: exit and vectorise (with Python's, the clip's division alone kept them scalar: 2.7× slower)
_FAST = dict(cache=True, nogil=True, error_model="numpy", fastmath={"nsz", "arcp", "contract", "afn", "reassoc"})


@njit(**_FAST)
def hertz_chunk(
    n0, n1, normal, a, b, flex, mu, dx, area, x, y, parabolic, tx, ty, p_out, t_out, s_out, law, prm, v, wband, depth
):
    """Steps n0 … n1 − 1 of the moving grid. ``normal``, ``a``, ``b`` (n,) [N, m, m]; ``flex``
    (n, 6) L1, L2, L3 [m/Pa], ξ, η [-], φ [1/m]; μ, Δ [m], the cell area [m²]; cell centres x
    (nx,), y (ny,) [m]; ``tx``, ``ty`` (nx, ny) [Pa] the carried tractions (updated).

    ``law`` < 0: p_out, t_out, s_out (n1 − n0, nx, ny) receive the pressure [Pa], traction
    magnitude [Pa] and slip magnitude [-] of every step. ``law`` ≥ 0: the wear law of that code
    (``wear.cell``, constants ``prm``, speed v [m/s]) is evaluated at every cell instead and the
    depth it removes over the step, Δ Σ_j rate w_j (``wband`` (ny,) the lateral mean's weights),
    added to ``depth`` (n,) [m] at the rail sample under each cell (cell i at step n over sample
    n + i − (nx − 1)/2); the outputs are not written (they may be (1, nx, ny))."""
    nx, ny = tx.shape
    nc = nx * ny
    centre = (nx - 1) // 2
    xc = np.empty(nc)
    yc = np.empty(nc)
    for i in range(nx):
        for j in range(ny):
            xc[i * ny + j] = x[i]
            yc[i * ny + j] = y[j]
    # the carried tractions with ny zero cells past the end: the source of the last row
    sx_ = np.zeros(nc + ny)
    sy_ = np.zeros(nc + ny)
    nx_ = np.zeros(nc + ny)
    ny_ = np.zeros(nc + ny)
    for i in range(nx):
        for j in range(ny):
            sx_[i * ny + j] = tx[i, j]
            sy_[i * ny + j] = ty[i, j]
    q = np.empty(nc)
    hs = np.empty(ny)
    hc = np.empty(nc)
    pk = np.zeros(nc)
    tk = np.zeros(nc)
    sk = np.zeros(nc)
    rk = np.zeros(nc)
    inv_dx = 1.0 / dx
    for n in range(n0, n1):
        k = n - n0
        on_load = normal[n] > 0.0
        an = a[n]
        ia = 1.0 / an if on_load else 0.0
        ib = 1.0 / b[n] if on_load else 0.0
        # rows i with |x_i| < a hold the patch; the others are out of contact (p = τ = s = 0)
        lo, hi = 0, 0
        if on_load:
            lo, hi = nx, 0
            for i in range(nx):
                if abs(x[i]) < an:
                    lo = min(lo, i)
                    hi = i + 1
            lo = min(lo, hi)
        c0, c1 = lo * ny, hi * ny
        # the loops below run over views from 0, so that LLVM sees unit-stride, non-negative
        # indices and vectorises them
        mc = c1 - c0
        xv, yv, qv, hv = xc[c0:c1], yc[c0:c1], q[c0:c1], hc[c0:c1]
        tot = 0.0
        for c in range(mc):
            yr = yv[c] * ib
            xr = xv[c] * ia
            w = 1.0 - yr * yr - xr * xr
            w = w if w > 0.0 else 0.0
            if not parabolic:
                w = math.sqrt(w)
            qv[c] = w
            tot += w
        scale = normal[n] / (tot * area) if tot > 0.0 else 0.0
        l1, l2, l3 = flex[n, 0], flex[n, 1], flex[n, 2]
        xi, eta, phi = flex[n, 3], flex[n, 4], flex[n, 5]
        cx0, cy, cphi = xi / l1, eta / l2, phi / l3
        for j in range(ny):  # the strips' half-lengths a_j (leading edges), spread over their cells
            yr = y[j] * ib
            h2 = 1.0 - yr * yr
            hs[j] = an * math.sqrt(h2) if h2 > 0.0 else 0.0
        for i in range(lo, hi):
            for j in range(ny):
                hc[i * ny + j] = hs[j]
        srcx = sx_[ny + c0 : ny + c1]  # the source of cell c is cell c + ny
        srcy = sy_[ny + c0 : ny + c1]
        tnx, tny = nx_[c0:c1], ny_[c0:c1]
        pv, tv, sv = pk[c0:c1], tk[c0:c1], sk[c0:c1]
        for c in range(mc):
            p = qv[c] * scale
            on = p > 0.0
            room = hv[c] - xv[c]
            dist = room if (on and room < dx) else dx
            xm = xv[c] + 0.5 * dist
            ptx = srcx[c] - (cx0 - cphi * yv[c]) * dist
            pty = srcy[c] - (cy + cphi * xm) * dist
            bound = mu * p
            r = math.sqrt(ptx * ptx + pty * pty)
            slide = r > bound
            f = bound / r if slide else 1.0
            tnx[c] = ptx * f if on else 0.0
            tny[c] = pty * f if on else 0.0
            pv[c] = p
            # |τ| = μp when clipped, else |τ*|; |s| = (1 − f)/Δ |(L1 τx*, L2 τy*)|
            tv[c] = (bound if slide else r) if on else 0.0
            g = (1.0 - f) * inv_dx if on else 0.0
            sv[c] = g * math.sqrt(l1 * l1 * ptx * ptx + l2 * l2 * pty * pty)
        for c in range(c0):
            nx_[c] = ny_[c] = pk[c] = tk[c] = sk[c] = 0.0
        for c in range(c1, nc):
            nx_[c] = ny_[c] = pk[c] = tk[c] = sk[c] = 0.0
        if law < 0:
            po, to, so = p_out[k].reshape(nc), t_out[k].reshape(nc), s_out[k].reshape(nc)
            for c in range(nc):
                po[c] = pk[c]
                to[c] = tk[c]
                so[c] = sk[c]
        else:  # every cell, as the array route (a law may wear where nothing slides)
            if law == ARCHARD:  # a flat loop of selects: vectorised
                for c in range(nc):
                    rk[c] = archard_cell(prm, pk[c], sk[c], v)
            else:
                for c in range(nc):
                    rk[c] = cell_rate(law, prm, pk[c], tk[c], sk[c], v)
            for i in range(nx):
                row = n + i - centre
                if 0 <= row < depth.size:
                    acc = 0.0
                    for j in range(ny):
                        acc += rk[i * ny + j] * wband[j]
                    depth[row] += acc * dx
        sx_, nx_ = nx_, sx_
        sy_, ny_ = ny_, sy_
    for i in range(nx):
        for j in range(ny):
            tx[i, j] = sx_[i * ny + j]
            ty[i, j] = sy_[i * ny + j]
