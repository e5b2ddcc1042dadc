"""The compiled Hertz moving-grid steps of the local wear (``wear/local_hertz.py``) against the
general patch kernels they specialise, and the wear law evaluated inside them against the array
route (NumPy law on the stored fields, deposit written out in the test).

Reference: ``contact.patch.simplified`` — ``ellipse_pressure_kernel`` (pressure of a Hertz
ellipse anywhere on a grid) and ``transient_kernel`` (Kalker's transient simplified theory for any
rolled distance, with interpolation of the source traction), stepped here in Python with the
moving grid's arguments (centred ellipse, rolled = Δ), as the local wear did before it had its
own kernel. Same operations up to the order of floating-point rounding (1/a multiplied instead of
dividing by a; |τ| = μp taken directly when clipped): 1e-12 of each field's maximum. The record
varies the load by ±30 % (the patch size changes cell by cell), loses contact for 10 steps, and
has creepages large enough that about half the cells in contact slide.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from corrugation.contact.laws.fastsim import flexibilities
from corrugation.contact.model import ContactModel
from corrugation.contact.patch.simplified import ellipse_pressure_kernel, transient_kernel
from corrugation.io.schema_contact import load_contact
from corrugation.wear.base import WearLaw, get_wear_law
from corrugation.wear.local import local_patch_steps, local_wear_along_rail
from corrugation.wear.local_hertz import hertz_chunk

ROOT = Path(__file__).resolve().parents[2]
CM = ContactModel(load_contact(ROOT / "configs" / "contact" / "pass_she.yaml"))


def _record(n=600, dx=0.75e-3, strips=15, margin=1.15):
    x = np.arange(n) * dx
    N = 75e3 * (1 + 0.3 * np.sin(x / 0.01))
    N[200:210] = 0.0
    hz = CM.hertz
    a, b = hz.a_unit_m * np.cbrt(N), hz.b_unit_m * np.cbrt(N)
    on = N > 0
    l1, l2, l3 = flexibilities(np.where(on, a, 1.0), np.where(on, b, 1.0), CM.shear_modulus_pa, CM.c11, CM.c22, CM.c23)
    xi = -3e-3 * (1 + 0.5 * np.cos(x / 0.02))
    flex = np.column_stack([l1, l2, l3, xi, 1e-3 * np.ones(n), 0.5 * np.ones(n)])
    half = int(math.ceil(margin * a.max() / dx))
    xc = (np.arange(2 * half + 1) - half) * dx
    ymax = margin * b.max()
    dy = 2 * ymax / strips
    yc = -ymax + dy * (np.arange(strips) + 0.5)
    return N, a, b, flex, dx, dy, xc, yc


def _general(N, a, b, flex, dx, dy, xc, yc, parabolic):
    """The moving grid stepped with the general kernels (module docstring)."""
    nx, ny = xc.size, yc.size
    tx, ty = np.zeros((nx, ny)), np.zeros((nx, ny))
    p, lead, half = np.zeros((nx, ny)), np.zeros((nx, ny)), np.zeros(ny)
    work, stick = np.zeros((5, nx, ny)), np.zeros((nx, ny), dtype=bool)
    cre = np.array([0.0, 0.0, 0.0, CM.friction_coefficient, dx, dx * dy])
    out = np.zeros((3, N.size, nx, ny))
    for n in range(N.size):
        if N[n] > 0:
            ellipse_pressure_kernel(xc, yc, 0.0, 0.0, a[n], b[n], N[n], dx * dy, parabolic, p, lead, half)
        else:
            p[:], lead[:] = 0.0, 0.0
        cre[:3] = flex[n, 3:6]
        fl = np.repeat(flex[n, :3, None], ny, axis=1)
        transient_kernel(tx, ty, dx, p, lead, xc, yc, cre, fl, work, stick)
        out[0, n], out[1, n], out[2, n] = p, np.hypot(work[0], work[1]), np.hypot(work[2], work[3])
        tx, ty = work[0].copy(), work[1].copy()
    return out, tx, ty


@pytest.mark.parametrize("parabolic", [True, False])
def test_hertz_chunk_equals_the_general_patch_kernels(parabolic):
    N, a, b, flex, dx, dy, xc, yc = _record()
    ref, tx_ref, ty_ref = _general(N, a, b, flex, dx, dy, xc, yc, parabolic)
    nx, ny = xc.size, yc.size
    tx, ty = np.zeros((nx, ny)), np.zeros((nx, ny))
    got = np.zeros_like(ref)
    for n0 in range(0, N.size, 128):  # in chunks, the tractions carried between them
        n1 = min(N.size, n0 + 128)
        hertz_chunk(
            n0, n1, N, a, b, flex, CM.friction_coefficient, dx, dx * dy, xc, yc, parabolic, tx, ty,
            got[0, n0:n1], got[1, n0:n1], got[2, n0:n1], -1, np.zeros(1), 0.0, np.zeros(ny), np.zeros(0),
        )  # fmt: skip
    sliding = ref[2] > 0
    in_contact = ref[0] > 0
    assert 0.3 < sliding.sum() / in_contact.sum() < 0.9  # the record exercises both regimes
    for k in range(3):
        np.testing.assert_allclose(got[k], ref[k], rtol=0, atol=1e-12 * np.abs(ref[k]).max())
    np.testing.assert_allclose(tx, tx_ref, rtol=0, atol=1e-12 * np.abs(tx_ref).max())
    np.testing.assert_allclose(ty, ty_ref, rtol=0, atol=1e-12 * np.abs(ty_ref).max())


def _array_route_depth(x, N, xi, eta, phi, law, v):
    """Depth by the array route, written out here: the patch fields of every step
    (``local_patch_steps``), the law's NumPy ``rate`` on them, and the deposit of
    Δ Σ_j rate w_j on the rail sample under each cell (cell i at step n over sample n + i − c)."""
    grid, chunks = local_patch_steps(x, N, xi, eta, phi, CM)
    depth = np.zeros(grid.steps)
    c = grid.half_cells
    for n0, p, t, s in chunks:
        rate = WearLaw.rate(law, p, t, s, v)  # the base class's NumPy form, not a compiled one
        col = (rate * grid.dx) @ grid.wband
        for k in range(col.shape[0]):
            for i in range(col.shape[1]):
                r = n0 + k + i - c
                if 0 <= r < grid.steps:
                    depth[r] += col[k, i]
    return depth[grid.pad : grid.pad + x.size]


@pytest.mark.parametrize("law_name", ["archard", "tgamma"])
def test_law_inside_the_kernel_equals_the_array_route(law_name):
    """``local_wear_along_rail`` with a law that has a compiled per-cell form (``wear.cell``)
    evaluates it inside the kernel and deposits directly; against the array route written out
    above: 1e-12 of the largest depth (round-off of the summation order). The record: 0.75 mm
    samples, load ±20 %, ξ from −0.2 % to −1.8 %: local sliding speeds from 0 to 0.8 m/s cross both
    Archard velocity limits (0.2, 0.7 m/s) and the T-gamma index reaches its second regime (> 10.4
    N/mm²)."""
    n = 900
    x = np.arange(n) * 0.75e-3
    N = 80e3 * (1 + 0.2 * np.sin(x / 0.012))
    xi = -1e-2 * (1 + 0.8 * np.sin(x / 0.05))
    eta, phi = 1e-3 * np.ones(n), 0.3 * np.ones(n)
    law = get_wear_law(law_name)
    assert law.cell_law() is not None
    got = local_wear_along_rail(x, N, xi, eta, phi, CM, law, 30.0)
    ref = _array_route_depth(x, N, xi, eta, phi, law, 30.0)
    assert ref.max() > 0
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12 * ref.max())
