"""Compiled per-cell forms of the wear laws, for kernels that evaluate the law inside their loop.

A law that has one returns ``(code, params)`` from :meth:`WearLaw.cell_law` (a float array of
its constants, packed as below); :func:`cell_rate` evaluates law ``code`` at one cell. Each
equals its law's :meth:`~corrugation.wear.base.WearLaw.rate` element by element — the same
operations in the same order (``tests/wear/test_cell.py``). Laws without a compiled form return
None, and the kernels that need one fall back to the array route.

======  =========  ==========================================================================
code    law        params
======  =========  ==========================================================================
0       archard    v1, v2 [m/s], k_mild, k_severe, k_oxidative, k_seizure [-], p_lim, H [Pa]
1       tgamma     1e-3/ρ [m³/kg] (K in µg/(m·mm²) → m/m), n, n upper limits [N/mm²], slopes, intercepts
======  =========  ==========================================================================
"""

from __future__ import annotations

from numba import njit

ARCHARD = 0
TGAMMA = 1


@njit(inline="always", cache=True)
def archard_cell(prm, p, s, v):
    """Archard rate k p s / H [m/m] at pressure p [Pa], slip s [-], speed v [m/s]: max(p, 0),
    |s|, k of the map's regime (sliding velocity s·v against v1, v2; seizure above p_lim)."""
    if p < 0.0:  # np.maximum(p, 0): NaN passes through
        p = 0.0
    s = abs(s)
    sv = s * v
    k = prm[2] if sv < prm[0] else (prm[3] if sv < prm[1] else prm[4])
    if p >= prm[6]:
        k = prm[5]
    r = k * p * s / prm[7]
    return 0.0 if r < 0.0 else r


@njit(inline="always", cache=True)
def tgamma_cell(prm, t, s):
    """T-gamma rate [m/m] at traction t [Pa] and slip s [-]: K(|t||s|·1e-6 N/mm²)·1e-3/ρ, K the
    piecewise-linear regimes (the first whose upper limit exceeds the index; the last beyond)."""
    x = abs(t) * abs(s) * 1e-6
    n = int(prm[1])
    i = 0
    while i < n and prm[2 + i] <= x:  # searchsorted(upper, x, side="right")
        i += 1
    if i > n - 1:
        i = n - 1
    k = prm[2 + n + i] * x + prm[2 + 2 * n + i]
    r = (k if k > 0.0 else 0.0) * prm[0]
    return 0.0 if r < 0.0 else r


@njit(inline="always", cache=True)
def cell_rate(code, prm, p, t, s, v):
    """Wear depth per rolled length [m/m] of law ``code`` (module table) at one cell."""
    if code == ARCHARD:
        return archard_cell(prm, p, s, v)
    return tgamma_cell(prm, t, s)
