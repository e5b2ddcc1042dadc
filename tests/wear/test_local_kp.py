"""Local wear with the Kik–Piotrowski normal contact (``local_normal: nonhertz_fast``)."""

import copy
from pathlib import Path

import numpy as np
import pytest

from corrugation.contact.kalker import kalker_coefficients
from corrugation.contact.model import ContactModel
from corrugation.contact.patch import ContactMaterials, ContactProblem, PotentialContactGrid, get_patch_solver
from corrugation.contact.patch.kp_normal import hertz_penetration_factor, kp_normal
from corrugation.errors import ModelError
from corrugation.io.schema_contact import load_contact
from corrugation.wear.base import get_wear_law
from corrugation.wear.local import local_patch_steps, local_wear_along_rail

from .pass_wear_inputs import local_wear_system, rough_and_smooth_histories

ROOT = Path(__file__).resolve().parents[2]
CM = ContactModel(load_contact(ROOT / "configs" / "contact" / "pass_she.yaml"))
V = 30.0
KP = {"normal": "nonhertz_fast"}


def _steps(*args, **kw):
    grid, chunks = local_patch_steps(*args, **kw)
    # each item's arrays are reused by the next (``local_patch_steps``): copied as they come
    p, t, s = (np.concatenate(v) for v in zip(*((c[1].copy(), c[2].copy(), c[3].copy()) for c in chunks)))
    return grid, p, t, s


def test_kp_pressure_on_the_moving_grid_equals_the_nonhertz_fast_solver_on_a_rough_rail():
    """Independent implementation: the registry solver ``nonhertz_fast`` stepped in Python on the
    same cells, its gap built here for a rail harmonic r(s) = r0 sin(2πs/λ), λ = 13 mm ≈ 2a: nominal
    gap A x² + B y² minus the rail sample at each cell's position x_n + x_i, minimum shifted to 0; the
    same ε (Hertz area, nominal curvatures), rolled Δ per step from a virgin surface. Pressure and
    traction agree to 1e-8 of their maxima, slip to 1e-7 (observed 2e-10 and 5e-9): both stop the
    load iteration at 1e-10 · N from different first approaches; the slip, a traction difference
    over a cell, amplifies it."""
    n, dx = 160, 0.5e-3
    x = np.arange(n) * dx
    lam, r0 = 13e-3, 4e-6  # 2a = 13.3 mm at 80 kN; r0 ≈ 10 % of the virtual penetration ε δ
    r = r0 * np.sin(2 * np.pi * x / lam)
    N = 8e4 * (1 + 0.2 * np.sin(2 * np.pi * x / 0.05))
    xi, eta, phi = np.full(n, -2e-3), np.full(n, 5e-4), np.full(n, 0.1)
    grid, p, t, s = _steps(x, N, xi, eta, phi, CM, roughness_m=r, **KP)
    pad, xc, yc = grid.pad, grid.xc, grid.yc
    g = PotentialContactGrid(x_m=xc, y_m=yc, dx=grid.dx, dy=grid.dy)
    xg, yg = g.mesh()
    A, B = CM.point.curvature_x_1_m, CM.point.curvature_y_1_m
    eps = hertz_penetration_factor(2 * A, 2 * B, CM.e_star_pa)
    solver = get_patch_solver("nonhertz_fast", penetration_factor=eps, min_cells=4)
    mats = ContactMaterials(2.1e11, 0.3, 2.1e11, 0.3)
    prev = None
    worst = np.zeros((2, 3))  # (converged, stopped at the iteration limit) × (p, τ, s) relative errors
    for k in range(grid.steps):  # every step, the padding included (roughness: the end values)
        j = min(max(k - pad, 0), n - 1)
        # rail sample under each cell, from its position x_k + x_i along the rail
        s_rail = x[0] + (k - pad) * dx + xc
        under = np.clip(np.rint((s_rail - x[0]) / dx).astype(int), 0, n - 1)
        gap = A * xg**2 + B * yg**2 - r[under][:, None]
        gap -= gap.min()
        prob = ContactProblem(g, gap, mats, CM.friction_coefficient, normal_force_n=float(N[j]), xi=float(xi[j]),
                              eta=float(eta[j]), phi=float(phi[j]), speed_m_s=V)  # fmt: skip
        sol = solver.step(prob, prev, grid.dx)
        prev = sol
        pm = sol.pressure_pa.max()
        tm = np.hypot(sol.traction_x_pa, sol.traction_y_pa)
        sm = np.hypot(sol.slip_x, sol.slip_y)
        err = (
            np.max(np.abs(p[k] - sol.pressure_pa)) / pm,
            np.max(np.abs(t[k] - tm)) / (CM.friction_coefficient * pm),
            np.max(np.abs(s[k] - sm)) / max(sm.max(), 1e-9),
        )
        row = 0 if sol.converged else 1
        worst[row] = np.maximum(worst[row], err)
    # steps that end at the iteration limit (N(δ) jumps where a cell enters) follow the same path
    assert np.all(worst[:, 0] <= 1e-8) and np.all(worst[:, 1:] <= 1e-7)
    # the roughness matters: the peak pressure departs from the smooth rail's by more than 5 %
    _, p_smooth, _, _ = _steps(x, N, xi, eta, phi, CM, **KP)
    core = slice(pad, pad + n)
    assert np.max(np.abs(p[core].max(axis=(1, 2)) / p_smooth[core].max(axis=(1, 2)) - 1)) > 0.05


def _richardson(values):
    """Limit of a sequence on grids halved each time (Richardson, observed order)."""
    d1, d2 = values[1] - values[0], values[2] - values[1]
    order = np.log2(d1 / d2)
    return values[2] + d2 / (2**order - 1)


@pytest.mark.parametrize("xi0", [-1e-3, -3e-3])
def test_smooth_rail_kp_local_wear_equals_hertz_local_wear_on_the_kp_ellipse(xi0):
    """Reference: the Hertz local wear (ellipsoidal pressure, the profile KP puts on its virtual
    ellipse) on the ellipse the KP model gives on a smooth rail. With the calibrated ε the KP patch
    has the Hertz *area* (measured on the grid: 0.2–0.5 %, asserted 1 %), but its axes follow the gap's
    curvatures, a/b = √(B/A) = 1.238 instead of Hertz's 1.329 (a 3.5 % shorter, b 3.6 % wider;
    Kalker's coefficients at that a/b). On that ellipse the two agree within 2 % in the Richardson
    limit of three halvings (both first order; measured 1.3–1.4 %: nonhertz_fast's strip-wise
    flexibilities L ∝ a_j against the uniform L of the Hertz path, plus ~1 % extrapolation error),
    against 3.5–4.2 % from plain Hertz: the shape of the KP patch is what separates them."""
    law = get_wear_law("tgamma")
    A, B = CM.point.curvature_x_1_m, CM.point.curvature_y_1_m
    ratio = np.sqrt(B / A)
    a_h, b_h = (float(v) for v in CM.hertz.semi_axes(8e4))
    a_k, b_k = np.sqrt(a_h * b_h * ratio), np.sqrt(a_h * b_h / ratio)
    cm_k = copy.copy(CM)
    cm_k.c11, cm_k.c22, cm_k.c23 = (float(c) for c in kalker_coefficients(ratio, CM.poisson_ratio))
    # KP area on a grid of the local-wear cells (fine level) against π a b
    g = PotentialContactGrid.uniform(121, 60, 1.15 * a_h, 1.15 * b_h)
    xg, yg = g.mesh()
    kp = kp_normal(
        g, A * xg**2 + B * yg**2, CM.e_star_pa, 8e4, eps=hertz_penetration_factor(2 * A, 2 * B, CM.e_star_pa)
    )
    assert kp.area_m2 == pytest.approx(np.pi * a_h * b_h, rel=0.01)
    on_kp, on_hertz, local_kp = [], [], []
    for dx, strips in ((0.5e-3, 15), (0.25e-3, 30), (0.125e-3, 60)):
        n = int(0.06 / dx)
        x = np.arange(n) * dx
        z = np.zeros(n)
        args = (x, np.full(n, 8e4), np.full(n, xi0), z, z)
        kw = {"strips": strips, "pressure": "ellipsoidal"}
        on_kp.append(local_wear_along_rail(*args, cm_k, law, V, a_m=np.full(n, a_k), b_m=np.full(n, b_k), **kw)[n // 2])
        on_hertz.append(local_wear_along_rail(*args, CM, law, V, **kw)[n // 2])
        d = local_wear_along_rail(*args, CM, law, V, strips=strips, **KP)
        assert np.allclose(d, d[n // 2], rtol=1e-9, atol=0)  # steady input: uniform depth
        local_kp.append(d[n // 2])
    lim_kp, lim_ref, lim_hertz = (_richardson(v) for v in (local_kp, on_kp, on_hertz))
    assert lim_kp == pytest.approx(lim_ref, rel=0.02)
    assert abs(lim_kp / lim_ref - 1) < abs(lim_kp / lim_hertz - 1)


def test_kp_worn_volume_equals_rate_integrated_over_patch_and_time():
    """Mass balance (pattern of test_local.py): the wear rate of the KP patch integrated over the
    cells with |y| < b0 and over the record's steps, Σ rate·Δs·dA, equals Σ depth·2b0·Δs on the rail
    points. Load and roughness (harmonic λ = 13 mm ≈ 2a) vary only in the middle of the record, so the
    steady ends deposit as much outside the record as the steady continuation deposits inside
    (translation invariance): the balance is exact, up to the summation order (observed 2e-16,
    asserted 1e-9). The fields are the local wear's own (``local_patch_steps``); that they are the
    ``nonhertz_fast`` solver's is the test above."""
    law = get_wear_law("tgamma")
    n, dx = 400, 0.5e-3
    x = np.arange(n) * dx
    window = np.where((x > 0.04) & (x < 0.16), np.sin(np.pi * (x - 0.04) / 0.12) ** 2, 0.0)
    N = 8e4 * (1 + 0.3 * window * np.sin(2 * np.pi * x / 0.03))
    r = 3e-6 * window * np.sin(2 * np.pi * x / 13e-3)
    xi = np.full(n, -3e-3)
    z = np.zeros(n)
    d = local_wear_along_rail(x, N, xi, z, z, CM, law, V, roughness_m=r, **KP)
    grid, p, t, s = _steps(x, N, xi, z, z, CM, roughness_m=r, **KP)
    vol_rail = np.sum(d) * 2 * grid.b0_m * dx
    rec = slice(grid.pad, grid.pad + n)
    band = np.abs(grid.yc) < grid.b0_m
    vol = np.sum(law.rate(p[rec], t[rec], s[rec], V)[:, :, band]) * dx * grid.dx * grid.dy
    assert vol_rail == pytest.approx(vol, rel=1e-9)
    # and the roughness changes the wear (else the balance would not involve it)
    d0 = local_wear_along_rail(x, N, xi, z, z, CM, law, V, **KP)
    assert np.max(np.abs(d - d0)) > 0.05 * np.max(d0)


def test_pass_wear_threads_the_roughness_the_pass_saw():
    """Through the pass's wear assembly (``dynamics.run.wear_along_rail``): with ``local_normal:
    nonhertz_fast`` the depth is the KP local wear of the pass histories *with* their
    ``roughness_m`` (exact: same computation), which differs from the smooth rail's by more than
    5 %; with ``hertz`` the roughness does not enter (exact equality with and without it)."""
    from corrugation.dynamics.run import wear_along_rail

    law = get_wear_law("tgamma")
    n = 300
    c = rough_and_smooth_histories(n)
    x, r = c["x_m"], c["roughness_m"][:, 0]

    def system(normal):
        return local_wear_system(CM, V, normal)

    s, d = wear_along_rail(system("nonhertz_fast"), c, law)
    z = np.zeros(n)
    ref = local_wear_along_rail(x, np.full(n, 8e4), np.full(n, -3e-3), z, z, CM, law, V, roughness_m=r, **KP)
    assert np.array_equal(s, x) and np.allclose(d[0], ref, rtol=1e-12, atol=0)
    assert np.max(np.abs(d[0] - d[1])) > 0.05 * np.max(d[1])  # rail 1 smooth
    _, dh = wear_along_rail(system("hertz"), c, law)
    assert np.array_equal(dh[0], dh[1])


def test_unknown_normal_and_prescribed_axes_are_refused():
    x = np.arange(100) * 0.5e-3
    z = np.zeros(100)
    args = (x, np.full(100, 8e4), np.full(100, -3e-3), z, z, CM, get_wear_law("tgamma"), V)
    with pytest.raises(ModelError, match="expected one of hertz, nonhertz_fast"):
        local_wear_along_rail(*args, normal="kp")
    with pytest.raises(ModelError, match="apply to 'hertz' only"):
        local_wear_along_rail(*args, a_m=np.full(100, 6e-3), b_m=np.full(100, 5e-3), **KP)
    # the KP patch is 3.6 % wider than Hertz's (a/b = √(B/A)): a grid of exactly ±b_Hertz truncates it
    with pytest.raises(ModelError, match="reaches the border of the moving grid"):
        local_wear_along_rail(*args, margin=1.0, **KP)
