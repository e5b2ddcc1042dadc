"""Local wear on rail material points from transient simplified theory ("wear where it happens").

A pass gives, at every sample n (spacing Δ = V·dt·sample_every along the rail), the normal
force N and the creepages ξ, η, φ of a contact. Here the contact is re-solved *inside the
patch* on a grid that moves with the contact: cells of length Δ in x, so that between two
samples the material shifts by exactly one cell (the traction history is carried with the
rail/wheel material, Alonso & Giménez, Veh. Syst. Dyn. 46 (2008)), and ``strips`` strips
across the width. Each step uses the Hertz ellipse of N(t) (pressure: Kalker's parabolic
FASTSIM profile by default, or Hertz's ellipsoidal one; the traction bound is μp), Kalker's
flexibilities at that ellipse (L ∝ a(t)), and the transient traction update of
``contact.patch.simplified``. The wear law is evaluated cell by cell on the local pressure,
traction and slip, and the depth it removes over the step, rate·Δ, is deposited on the rail
point under that cell: cell i (centre x_i = (i − c)Δ) at sample n lies over rail sample
n + i − c. No smoothing is applied afterwards: the patch does the filtering.

The 1-D depth along the rail is the lateral mean over the nominal contact width 2b₀ (b₀ at
the pass's mean load): the band a laterally coherent roughness model tracks; wear outside
|y| < b₀ (a patch wider than nominal) is not part of that band.

Normal contact (``normal``, the pass's ``local_normal``): ``"hertz"`` (above: the ellipse of
N(t) on the nominal geometry, the rail roughness does not enter the patch) or
``"nonhertz_fast"`` (``wear.local_kp``): at every step the Kik–Piotrowski pressure on the
moving grid for the gap A x² + B y² (the contact point's curvatures) minus the rail
roughness under each cell (``roughness_m`` at the rail samples: cell i at step n over sample
n + i − c, as the deposit), at the load N(n); the transient update then uses the KP leading
edge and half-length per strip and the flexibilities of the ``nonhertz_fast`` solver
(equivalent ellipse, L ∝ a_j). The pressure profile is then KP's semi-ellipse per strip
(``pressure`` does not apply). The roughness given should be what the pass saw; with the
contact's ``patch_filter`` on it is already averaged over the patch once. On a smooth rail the
KP patch has the Hertz area but a/b = √(B/A) (band 2b₀ still Hertz's), and its wear is close to
``hertz`` with ``pressure="ellipsoidal"`` (KP's profile), not to the parabolic default: at the
small creepage of a traction pass the two Hertz profiles differ by ~1.7× in T-gamma wear
(tangent_flexible: 2.12e-10, ellipsoidal 1.23e-10, KP 1.17e-10 m per passage). Cost ≈ 40× hertz
(whose steps have a vectorised kernel of their own, ``local_hertz``).

``"exact"`` (``wear.local_exact``): at every step one transient step of the registry solver
``exact`` (Kalker's exact theory: half-space influence coefficients, normal and tangential) on
the same gap as ``nonhertz_fast`` (nominal quadratic minus the roughness under the cells), at
N(n), ξ, η, φ, from the steady solution at the first padded step. Slow: a Python loop, ≈ 20 ms
per step on 33 × 15 cells (~100× hertz), for short validation passes. On a smooth rail at 80 kN,
ξ = −3e-3 (pass_she, Δ = 0.5 mm, 15 strips) its T-gamma depth is 4.82e-9 m per passage against
4.44e-9 m with ``hertz`` (parabolic): +8.5 %.

One-way coupling: the forces that drive the pass dynamics come from the pass's own contact
law (Hertz + creep law + lag); this module re-evaluates the patch for the wear only.
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass

import numpy as np
from numba import njit

from ..contact.laws.fastsim import flexibilities
from ..errors import ModelError
from .local_hertz import hertz_chunk
from .local_kp import kp_chunk, kp_setup

__all__ = [
    "local_wear_along_rail",
    "local_wear_resampled",
    "local_patch_steps",
    "MovingGrid",
    "MIN_CELLS_ALONG",
    "LOCAL_NORMALS",
]

#: normal-contact models of the local wear
LOCAL_NORMALS = ("hertz", "nonhertz_fast", "exact")

#: fewest grid cells along the mean patch length 2a (else the pass sampling is too coarse)
MIN_CELLS_ALONG = 6


def local_wear_resampled(
    x_m, histories: dict, contact_model, wear_law, speed_m_s: float, cells_along: int = 16, **options
) -> tuple[np.ndarray, np.ndarray]:
    """Local wear on a rail grid fine enough for the patch: (s_m, depth_m) per passage [m].

    The pass histories (``histories``: ``normal_force_n``, ``xi``, ``eta``, ``phi_1_m`` and
    optionally ``a_m``, ``b_m``, ``roughness_m``, each (n,) at the samples ``x_m``) are interpolated linearly
    onto a uniform grid with ``cells_along`` cells per mean contact length 2a (or kept when the
    samples are already that fine), and :func:`local_wear_along_rail` runs on it.
    """
    x = np.asarray(x_m, dtype=float)
    N = np.maximum(np.asarray(histories["normal_force_n"], dtype=float), 0.0)
    if x.size < 2 or not np.any(N > 0):
        return x.copy(), np.zeros(x.size)
    a_mean = float(np.mean(contact_model.hertz.a_unit_m * np.cbrt(N[N > 0])))
    dx = float(x[1] - x[0])
    target = 2 * a_mean / cells_along
    if dx <= target * (1 + 1e-9):
        s = x
        h = histories
    else:
        s = np.arange(x[0], x[-1] + 0.5 * target, target)
        s = s[s <= x[-1] + 1e-12]
        h = {k: np.interp(s, x, np.asarray(v, dtype=float)) for k, v in histories.items()}
    depth = local_wear_along_rail(
        s,
        h["normal_force_n"],
        h["xi"],
        h["eta"],
        h["phi_1_m"],
        contact_model,
        wear_law,
        speed_m_s,
        a_m=h.get("a_m"),
        b_m=h.get("b_m"),
        roughness_m=h.get("roughness_m"),
        **options,
    )
    return s.copy(), depth


_Prepared = namedtuple("_Prepared", "grid N a b flex mu parabolic rough hz kp exact")
_NO_LAW = np.zeros(1)
_NO_DEPTH = np.zeros(0)


@dataclass(frozen=True)
class MovingGrid:
    """The grid moving with the contact: ``pad`` steps before the record's first sample (and after
    its last), ``steps`` in all, cell centres ``xc`` (nx,) = (i − ``half_cells``) Δ and ``yc`` (ny,)
    [m], cell sizes ``dx`` = Δ, ``dy`` [m], nominal half-width ``b0_m`` and the weights ``wband``
    (ny,) of the lateral mean over |y| < b0. Step n is the record's sample n − ``pad``."""

    pad: int
    steps: int
    half_cells: int
    xc: np.ndarray
    yc: np.ndarray
    dx: float
    dy: float
    b0_m: float
    wband: np.ndarray


def _prepare(x_m, normal_force_n, xi, eta, phi_1_m, contact_model, strips, margin, pressure, a_m, b_m, normal,
             roughness_m):  # fmt: skip
    """The moving grid and the padded histories of :func:`local_patch_steps` (None: no contact)."""
    if normal not in LOCAL_NORMALS:
        raise ModelError(f"local wear normal contact {normal!r}: expected one of {', '.join(LOCAL_NORMALS)}")
    kp = normal == "nonhertz_fast"
    exact = normal == "exact"
    if (kp or exact) and (a_m is not None or b_m is not None):
        raise ModelError(
            f"local wear with normal contact {normal!r} takes the patch from its own solution: "
            "prescribed semi-axes a_m, b_m apply to 'hertz' only"
        )
    if pressure not in ("parabolic", "ellipsoidal"):
        raise ModelError(f"local wear pressure {pressure!r}: expected 'parabolic' or 'ellipsoidal'")
    x = np.asarray(x_m, dtype=float)
    n_rec = x.size
    N = np.maximum(np.nan_to_num(np.asarray(normal_force_n, dtype=float)), 0.0)
    if n_rec < 2 or not np.any(N > 0):
        return None
    dx = float(x[1] - x[0])
    if not (dx > 0) or not np.allclose(np.diff(x), dx, rtol=1e-6, atol=1e-12):
        raise ModelError("local wear needs pass samples equally spaced along the rail (fixed dt and speed)")
    # The pass starts from the steady state at its first sample and, for the wear, is continued
    # steadily past its last one: padding with the end states makes every rail sample of the
    # record fully traversed by the patch (no partial-passage ridges at the ends).
    hz = contact_model.hertz
    a = hz.a_unit_m * np.cbrt(N) if a_m is None else np.asarray(a_m, dtype=float)
    b = hz.b_unit_m * np.cbrt(N) if b_m is None else np.asarray(b_m, dtype=float)
    pad = int(np.ceil(2.5 * a.max() / dx)) + 2
    rough = np.zeros(n_rec) if roughness_m is None else np.nan_to_num(np.asarray(roughness_m, dtype=float))
    if rough.shape != (n_rec,):
        raise ModelError(f"local wear roughness has shape {rough.shape}; expected ({n_rec},) at the samples")
    N, a, b, xi, eta, phi_1_m, rough = (
        np.pad(np.asarray(v, dtype=float), pad, mode="edge") for v in (N, a, b, xi, eta, phi_1_m, rough)
    )
    n = N.size
    on = (N > 0) & (a > 0) & (b > 0)
    N = np.where(on, N, 0.0)
    a_mean, b0 = float(np.mean(a[on])), float(hz.b_unit_m * np.cbrt(np.mean(N[on])))
    if 2 * a_mean / dx < MIN_CELLS_ALONG:
        raise ModelError(
            f"local wear: the pass samples are {dx * 1e3:.3f} mm apart, {2 * a_mean / dx:.1f} per contact length "
            f"2a = {2e3 * a_mean:.2f} mm; expected at least {MIN_CELLS_ALONG} (reduce pass.dt_s or "
            "pass.sample_every, or use wear.local: false)"
        )
    half_cells = int(np.ceil(margin * a.max() / dx))
    nx = 2 * half_cells + 1
    xc = (np.arange(nx) - half_cells) * dx
    ymax = margin * b.max()
    dy = 2 * ymax / strips
    yc = -ymax + dy * (np.arange(strips) + 0.5)
    band = np.abs(yc) < b0
    wband = np.where(band, dy, 0.0) / (2 * b0)  # lateral mean over |y| < b0
    grid = MovingGrid(pad, n, half_cells, xc, yc, dx, dy, b0, wband)
    g = contact_model.shear_modulus_pa
    safe_a, safe_b = np.where(on, a, 1.0), np.where(on, b, 1.0)
    l1, l2, l3 = flexibilities(safe_a, safe_b, g, contact_model.c11, contact_model.c22, contact_model.c23)
    flex = np.column_stack([l1, l2, l3, xi, eta, phi_1_m]).astype(float)
    parabolic = pressure == "parabolic"
    return _Prepared(grid, N, a, b, flex, contact_model.friction_coefficient, parabolic, rough, hz, kp, exact)


def local_patch_steps(
    x_m,
    normal_force_n,
    xi,
    eta,
    phi_1_m,
    contact_model,
    strips: int = 15,
    margin: float = 1.15,
    pressure: str = "parabolic",
    chunk: int = 256,
    a_m=None,
    b_m=None,
    normal: str = "hertz",
    roughness_m=None,
    speed_m_s: float | None = None,
):
    """(:class:`MovingGrid`, iterator of (n0, p, |τ|, |slip|)) of the transient patch along the record.

    Arguments as :func:`local_wear_along_rail` (``speed_m_s``: only reported by ``exact``); each
    item holds steps n0 … n0 + m − 1 as arrays (m, nx, ny) of pressure [Pa], traction magnitude
    [Pa] and slip magnitude [-], valid until the next item (the buffers are reused: copy to keep).
    None when the record has no contact.
    """
    prep = _prepare(
        x_m, normal_force_n, xi, eta, phi_1_m, contact_model, strips, margin, pressure, a_m, b_m, normal, roughness_m
    )
    if prep is None:
        return None
    grid, N, a, b, flex, mu, parabolic, rough, hz, kp, exact = prep
    n, xc, yc, dx, dy, half_cells, pad = grid.steps, grid.xc, grid.yc, grid.dx, grid.dy, grid.half_cells, grid.pad
    nx, strips, wband = xc.size, yc.size, grid.wband
    if exact:
        from .local_exact import exact_chunks

        creep = np.ascontiguousarray(flex[:, 3:6])
        v = 1.0 if speed_m_s is None else speed_m_s
        return grid, exact_chunks(contact_model, xc, yc, dx, dy, half_cells, N, creep, rough, v, chunk, pad)

    def chunks():
        tx = np.zeros((nx, strips))
        ty = np.zeros((nx, strips))
        if kp:
            work = np.zeros((5, nx, strips))
            ks = kp_setup(contact_model, xc, yc, dx, dy)
            creep = np.ascontiguousarray(flex[:, 3:6])
            d_guess = hz.penetration(N)  # first approach of the KP load iteration after loss of contact
            state = np.array([0.0, 0.0, 0.0, -1.0, 0.0])
        # one set of output buffers for all chunks: fresh ones would be page-faulted in every time
        bufs = [np.empty((min(chunk, n), nx, strips)) for _ in range(3)]
        for n0 in range(0, n, chunk):
            n1 = min(n, n0 + chunk)
            p_o, t_o, s_o = (v[: n1 - n0] for v in bufs)
            if kp:
                kp_chunk(
                    n0, n1, N, rough, creep, d_guess, half_cells, ks.quad, xc, yc, dx, dy, ks.eps, ks.table,
                    ks.e_star, ks.g, ks.k0, ks.ctab, contact_model.friction_coefficient, tx, ty, work, state,
                    p_o, t_o, s_o,
                )  # fmt: skip
                if state[3] >= 0:
                    raise ModelError(
                        f"local wear (nonhertz_fast): the KP patch reaches the border of the moving grid in "
                        f"{int(state[1])} steps and its load iteration failed in {int(state[2])} (first at rail "
                        f"sample {int(state[3]) - pad}); expected a patch inside ±{margin} Hertz semi-axes "
                        "(raise margin, or reduce the roughness)"
                    )
            else:
                hertz_chunk(
                    n0, n1, N, a, b, flex, mu, dx, dx * dy, xc, yc, parabolic, tx, ty, p_o, t_o, s_o, -1, _NO_LAW,
                    0.0, wband, _NO_DEPTH,
                )  # fmt: skip
            yield n0, p_o, t_o, s_o

    return grid, chunks()


def local_wear_along_rail(
    x_m,
    normal_force_n,
    xi,
    eta,
    phi_1_m,
    contact_model,
    wear_law,
    speed_m_s: float,
    strips: int = 15,
    margin: float = 1.15,
    pressure: str = "parabolic",
    chunk: int = 256,
    a_m=None,
    b_m=None,
    normal: str = "hertz",
    roughness_m=None,
) -> np.ndarray:
    """Wear depth per passage [m] at the rail samples ``x_m`` (n,) of one contact.

    ``normal_force_n``, ``xi``, ``eta``, ``phi_1_m`` (n,) the pass histories at the samples;
    ``contact_model`` a :class:`~corrugation.contact.model.ContactModel` (Hertz constants,
    Kalker coefficients, friction); ``wear_law`` a :class:`~corrugation.wear.base.WearLaw`.
    ``a_m``, ``b_m`` (n,) replace the Hertz semi-axes of N (the growth-rate decomposition
    varies the patch size on its own; ``hertz`` only). ``normal``: ``"hertz"``,
    ``"nonhertz_fast"`` or ``"exact"`` (module docstring); ``roughness_m`` (n,) the rail roughness
    at the samples [m] (positive = rail material added; None: smooth), used by ``nonhertz_fast``
    and ``exact``.
    Raises :class:`ModelError` when the samples are too far apart to resolve the patch, and
    with ``nonhertz_fast`` when the KP patch reaches the border of the moving grid (raise
    ``margin``) or its load iteration fails; with ``exact`` when its patch reaches the grid's
    edge cells or a step does not converge (the error names the rail sample).
    """
    n_rec = np.asarray(x_m).size
    cell = wear_law.cell_law() if normal == "hertz" else None
    if cell is not None:
        # the law inside the compiled patch loop: the same depth as the array route below to
        # round-off (tests/wear/test_local_hertz.py), without its (steps, cells) arrays
        prep = _prepare(
            x_m, normal_force_n, xi, eta, phi_1_m, contact_model, strips, margin, pressure, a_m, b_m, normal, None
        )
        if prep is None:
            return np.zeros(n_rec)
        g = prep.grid
        depth = np.zeros(g.steps)
        nx, ny = g.xc.size, g.yc.size
        tx, ty, scratch = np.zeros((nx, ny)), np.zeros((nx, ny)), np.zeros((1, nx, ny))
        hertz_chunk(
            0, g.steps, prep.N, prep.a, prep.b, prep.flex, prep.mu, g.dx, g.dx * g.dy, g.xc, g.yc, prep.parabolic,
            tx, ty, scratch, scratch, scratch, cell[0], cell[1], float(speed_m_s), g.wband, depth,
        )  # fmt: skip
        return depth[g.pad : g.pad + n_rec]
    out = local_patch_steps(
        x_m, normal_force_n, xi, eta, phi_1_m, contact_model, strips, margin, pressure, chunk, a_m, b_m, normal,
        roughness_m, speed_m_s,
    )  # fmt: skip
    if out is None:
        return np.zeros(n_rec)
    grid, chunks = out
    n, c, dx = grid.steps, grid.half_cells, grid.dx
    depth = np.zeros(n)
    for n0, p_o, t_o, s_o in chunks:
        rate = wear_law.rate(p_o, t_o, s_o, speed_m_s)  # depth per rolled length [m/m]
        _deposit(np.ascontiguousarray(rate), grid.wband, dx, n0, c, depth)
    return depth[grid.pad : grid.pad + n_rec]


@njit(cache=True, nogil=True)
def _deposit(rate, wband, dx, n0, c, depth):
    """depth[n + i − c] += Δ Σ_j rate[n − n0, i, j] w_j: the depth the cells of steps n0 … remove
    over one step (rate [m/m] × the rolled Δ), laterally averaged (w_j), on the rail samples under
    them (cell i at step n over sample n + i − c)."""
    m, nx, ny = rate.shape
    n = depth.size
    for k in range(m):
        for i in range(nx):
            r = n0 + k + i - c
            if 0 <= r < n:
                acc = 0.0
                for j in range(ny):
                    acc += rate[k, i, j] * wband[j]
                depth[r] += acc * dx
