"""The track sweep of the pass kernel (``dynamics/kernel_track.py``) against what it relies on.

References:

* ``test_output_proportional_to_input`` — the derivation in ``docs/theory/track.md`` §Complex
  modes: with symmetric D and Ω² the left eigenvector's velocity half is the right
  eigenvector's displacement half, so γ_u = σ β mode by mode. Checked on the coefficient
  tables built independently from V and V⁻¹ (``assembly._track_direction``): 1e-5 relative,
  above the eigensolver round-off (measured 1.3e-8 vertical, 1.5e-6 lateral) and far below
  any physical effect. γ_v = λ γ_u is the eigenvector's own structure, to 1e-12.
* ``test_symmetric_track_modes`` — on a track symmetric about its centre line each mode is
  symmetric or antisymmetric between the rails (the symmetry group of the model); the sweep's
  one-rail path relies on it. Mismatch below the kernel's tolerance 1e-6 (measured 5e-8).
* ``test_symmetric_path_equals_general_path`` — the one-rail path (sweep, accepted input,
  sampled outputs) against the two-rail loop on the same (symmetrised) tables: equal to
  round-off (1e-12 relative).
* ``test_compliance_table_equals_mode_sum`` — the degree-6 polynomial table against the direct
  sum −Re Σ σ hφ2 β_p β_q over the modes at random ξ: 1e-10 relative (round-off of a
  polynomial in ξ ∈ [0, 1] with coefficients of one magnitude).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from corrugation.dynamics import kernel_track as kt
from corrugation.dynamics.assembly import build_track_part
from corrugation.io.schema_track import load_track
from corrugation.track import build_modal_model, build_track_fe

ROOT = Path(__file__).resolve().parents[2]
H_S = 4e-5


@pytest.fixture(scope="module")
def part():
    tm = build_modal_model(build_track_fe(load_track(ROOT / "configs/tracks/standard_ballasted.yaml", ["bays=40"])))
    x = tm.fe.node_x_m
    return build_track_part(tm, ("left", "right"), (x[0] + 1.0, x[-1] - 1.0), False, True)


def _cubic(c, rl, e, xi):
    return np.einsum("jk,j->k", c[rl, e], xi ** np.arange(4))


def test_output_proportional_to_input(part):
    for d in (part.cz, part.cy):
        assert d.proportionality_error() < 1e-5
        n = len(d.lam)
        b = d.beta.reshape(-1, n)
        gv = d.gam_v.reshape(-1, n)
        gu = d.gam_u.reshape(-1, n)
        assert np.max(np.abs(gv - d.lam * gu)) <= 1e-12 * np.max(np.abs(gv))
        assert np.max(np.abs(gu - d.output_ratio * b)) <= 1e-5 * np.max(np.abs(gu))


def test_symmetric_track_modes(part):
    for d in (part.cz, part.cy):
        R, err = kt.rail_symmetry(d.beta)
        assert err < kt.SYMMETRY_TOL
        assert set(np.unique(R)) <= {-1.0, 1.0}
        assert kt.track_dir(d, H_S, "u").sym == 1


def _sweep(td, n, es, xis, f):
    zfr, zfi, anr, ani, wr, wi, ur, ui = kt.empty_work(len(f), n)
    rng = np.random.default_rng(3)
    zfr[:], zfi[:] = rng.normal(size=(2, n)) * 1e-6
    for p in range(len(f)):  # the last step's coefficients, a bay further on (as run_multi starts)
        kt.coefficients(td, p % 2, es[p // 2] - 1, xis[p // 2], anr, ani, p)
    proj = np.empty(len(f))
    kt.sweep(td, zfr, zfi, ur, ui, es, xis, 0.9 * f, f, anr, ani, wr, wi, proj)
    kt.input_sum(td, anr, ani, f, ur, ui)
    outs = np.empty(len(f))
    kt.outputs(td, td.Ur, td.Ui, anr, ani, zfr, zfi, ur, ui, outs)
    return proj, zfr, ur, outs


def test_symmetric_path_equals_general_path(part):
    d = part.cz
    td = kt.track_dir(d, H_S, "u")
    general = td._replace(sym=0)  # same symmetrised tables, the two-rail loop
    es, xis = np.array([5, 17]), np.array([0.3, 0.8])
    f = np.array([7.1e4, 6.9e4, 7.0e4, 7.2e4])
    a = _sweep(td, len(td.Er), es, xis, f)
    b = _sweep(general, len(td.Er), es, xis, f)
    for x, y in zip(a, b):
        np.testing.assert_allclose(x, y, rtol=1e-12, atol=1e-12 * np.max(np.abs(y)))


def test_other_output_equals_the_other_directions_table(part):
    """A rotated contact frame reads the other output of each direction (``other_outputs``, ``C2``:
    velocity of a displacement table and vice versa): its projection and compliance must equal the
    sweep's of the table built for that output, on the same state and forces (round-off)."""
    d = part.cz
    es, xis = np.array([5, 17]), np.array([0.3, 0.8])
    f = np.array([7.1e4, 6.9e4, 7.0e4, 7.2e4])
    for out, other in (("u", "v"), ("v", "u")):
        ta, tb = kt.track_dir(d, H_S, out), kt.track_dir(d, H_S, other)
        n = len(ta.Er)
        res = []
        for td, two in ((ta, True), (tb, False)):
            zfr, zfi, anr, ani, wr, wi, ur, ui = kt.empty_work(len(f), n)
            zfr[:], zfi[:] = np.random.default_rng(3).normal(size=(2, n)) * 1e-6
            for p in range(len(f)):
                kt.coefficients(td, p % 2, es[p // 2] - 1, xis[p // 2], anr, ani, p)
            proj, proj2 = np.empty(len(f)), np.full(len(f), np.nan)
            w2r, w2i = np.zeros(n), np.zeros(n)
            kt.sweep(td, zfr, zfi, ur, ui, es, xis, 0.9 * f, f, anr, ani, wr, wi, proj)
            if two:
                kt.other_outputs(td, anr, ani, wr, wi, w2r, w2i, proj2)
            comp = np.empty((len(f), 2))
            kt.compliance(td, es, xis, comp, two)
            res.append((proj2 if two else proj, comp))
        np.testing.assert_allclose(res[0][0], res[1][0], rtol=1e-12, atol=1e-14 * np.max(np.abs(res[1][0])))
        np.testing.assert_allclose(res[0][1], res[1][1], rtol=1e-12)


def test_compliance_table_equals_mode_sum(part):
    rng = np.random.default_rng(1)
    for d, out in ((part.cz, "u"), (part.cy, "v")):
        td = kt.track_dir(d, H_S, out)
        beta = np.stack([td.Ar[r] + 1j * td.Ai[r] for r in range(2)])
        sp2 = td.SP2r + 1j * td.SP2i
        es = rng.integers(0, beta.shape[1], 6)
        xis = rng.random(6)
        comp = np.empty((12, 2))
        kt.compliance(td, es, xis, comp)
        for w, (e, xi) in enumerate(zip(es, xis)):
            b = [_cubic(beta, r, e, xi) for r in range(2)]
            for p in range(2):
                for q in range(2):
                    ref = -np.real(np.sum(sp2 * b[p] * b[q]))
                    assert comp[2 * w + p, q] == pytest.approx(ref, rel=1e-10)
