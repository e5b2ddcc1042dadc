"""Time-domain track of the multi-wheelset pass kernel: transfer between two wheels on one rail.

Two wheelsets (W = 2) fixed in space at A and B = A + 2.5 m (a bogie wheelbase), both off the
sleepers and on rail nodes (0.4 m and 0.5 m past a sleeper: at the nodes the beam FE's point
flexibility is exact, and the pass's static correction is the FE's own there). A harmonic rail force at contact p = 0 (wheelset 0,
left rail) is stepped through the kernel's own track functions, called per step as in
``kernel_multi.run_multi``: ``build_track_part`` (complex first-order modes of the modal track,
``TrackDirection``), ``kernel_track.track_dir`` (exact first-order-hold propagators of the
complex modes, the input coefficients, the output ratio σ = γ/β and the tabulated step
compliances), ``kernel_track.sweep`` (free response with the old forces of all four contacts,
inputs/outputs at the contacts), ``compliance`` (step compliance of each wheelset's own two
contacts) and ``input_sum`` (the accepted step). At A (p = 0) the point receptance from
the kernel's affine form (own compliance, minus the own-force static correction ``res_z``
vertically); at B (p = 2, the left contact of wheelset 1) the transfer from the stepped state
(``outputs``), no correction (the kernel corrects the own force only). Vertical outputs are displacement (γ_u), lateral are velocity (γ_v, what the creepage
sees), compared with iω·α. Amplitude and phase: DFT over a whole number of periods after the
transient. Standard ballasted track, 40 bays, the config's 3 kHz cut-off, h = 1e-5 s.

References and what each test shows:

* ``test_stepping_reproduces_the_modal_track`` — the closed-form modal receptance of the same
  model (``TrackModalModel.receptance``: same truncated basis, same damping — the full matrix D, or
  its diagonal — same own-force correction). First-order hold of a sampled sinusoid filters the
  force by sinc²(ωh/2) (Fourier transform of the hat function), the instantaneous static
  correction is not filtered; with that factor the stepped result is the closed form to < 1e-5
  (measured ≤ 1.2e-7, both dampings, both directions), without it to ≈ (ωh)²/12 · |α_modal/α|
  (6.1e-4 at 1360 Hz; measured 6.8e-4 vertical, 2.1e-4 lateral). This checks the complex-mode stepping,
  including the 8 vertical and 20 lateral real (overdamped) modes of the full-damping track.
* ``test_time_domain_track_vs_fe`` (the must-show) — the direct FE solve ``fe_receptance`` (full
  viscous damping, no truncation), 3 % in magnitude and 3° in phase. Measured |α_td/α_FE| − 1
  (phase) at 160, 220, 600, 780, 840, 1180, 1360 Hz: point at A +0.06 (−0.0°), +0.23 (+0.0°),
  −0.88 (−0.8°), −1.12 (−0.7°), −1.23 (−0.7°), −0.12 (−0.8°), +0.00 % (−2.4°); transfer A → B
  +1.07 (+0.1°), −2.17 (+2.2°), +0.23 (−0.3°), −0.16 (−1.7°), +0.77 (−1.6°), −2.98 (+1.4°),
  −2.40 % (−2.9°). Lateral mobility at 400 / 800 Hz: transfer +0.18 (−0.6°) / +1.49 % (−1.6°);
  point +0.65 (−1.2°) / +5.19 % (−3.4°) — strict xfail, because the kernel has no lateral static
  correction (``test_lateral_point_with_static_correction``: adding iω·res_y(A), res_y = 1.07e-10
  m/N, gives −0.11 / +0.31 %, −0.2° / −0.6°).
* ``test_diagonal_damping_misses_the_transfer`` — regression guard: the same stepping with
  ``damping="diagonal"`` (the classical modal-damping approximation the kernel used before) is
  off by > 10 %. Measured: transfer −16 to −51 % vertical (phase up to 29°), −45 / −66 % lateral;
  point −4.5 to −19 % vertical, −8.5 / −12.8 % lateral. The pad and ballast dampers are local and
  strongly non-proportional; the off-diagonal modal damping carries the coupling between A and B.

Tolerances. Magnitude 3 %: the accuracy the project asks of the modal track against FE. The transfer
is limited by the omitted cross residual (static_residual(A → B) = −7.2e-12 m/N vertical,
−5.3e-12 lateral, against a point residual of 1.2e-10 m/N): 1.1–4.2 % of |α_AB| at 160–840 Hz,
4.6–4.8 % at 1180–1360 Hz vertical, 0.3–1.0 % lateral; ``test_frequencies_avoid_resonances``
keeps it < 5 %. A complex error of relative size 5 % rotates the phase by up to asin(0.05) =
2.9°, hence 3° (largest measured: 2.9°, vertical transfer at 1360 Hz, where the complex error
|α_td/α_FE − 1| is 5.6 %: the cross residual plus the dynamic part of the truncated modes; the
margin there is small, and 1180 Hz is at −2.98 % in magnitude: the omitted cross residual is
what a stricter test would have to add).
Between ~250 and ~500 Hz the vertical |α_AB| falls to 1e-11 (transfer antiresonance near 330 Hz)
and the omitted residual is 30–40 % of it: excluded.

Frequency choice: at least 5 % away from every local extremum of |α| (point and transfer, FE
curve 80–1600 Hz) and from the pinned-pinned frequency (``identify_resonances``), and |res_AB| <
5 % of |α_AB| (checked by ``test_frequencies_avoid_resonances``).
"""

from pathlib import Path

import numpy as np
import pytest
from scipy.signal import find_peaks

from corrugation.dynamics import kernel_track as kt
from corrugation.dynamics.assembly import build_track_part
from corrugation.dynamics.kernel import _interp_uniform
from corrugation.io.schema_track import load_track
from corrugation.track import build_modal_model, build_track_fe
from corrugation.track.receptance import fe_receptance, identify_resonances, midspan_x_m, sleeper_x_m

ROOT = Path(__file__).resolve().parents[2]
H_S = 1e-5
WHEELBASE_M = 2.5
# multiples of 20 Hz: a 50 ms window holds a whole number of periods of each
F_Z_HZ = np.array([160.0, 220.0, 600.0, 780.0, 840.0, 1180.0, 1360.0])
F_Y_HZ = np.array([400.0, 800.0])
N_WINDOW = 5000  # 50 ms at 1e-5 s
# slowest complex mode of the full-damping track decays with 1/|Re λ| = 5.3 ms vertical, 12.9 ms
# lateral (an overdamped ballast mode): 100 ms leaves < 5e-4 of the transient (checked against a
# second window)
N_SETTLE = 10000
MAG_TOL, PHASE_TOL_DEG = 0.03, 3.0
N_CONTACTS = 4  # W = 2 wheelsets × 2 rails, contact p = 2w + rail
P_A, P_B = 0, 2  # left-rail contacts of wheelset 0 (at A) and wheelset 1 (at B)


@pytest.fixture(scope="module")
def setup():
    tm = build_modal_model(
        build_track_fe(load_track(ROOT / "configs/tracks/standard_ballasted.yaml", ["bays=40"]))
    )  # default cut-off of the config: 3 kHz
    fe = tm.fe
    xa = 0.5 * fe.node_x_m[-1] + 0.15 - 0.5 * WHEELBASE_M  # on a rail node (the FE is exact there)
    xb = xa + WHEELBASE_M
    es, xis = fe.element_at([xa, xb])
    x_range = (xa - 1.0, xb + 1.0)
    # the static correction does not depend on the damping: one grid serves both models
    parts = {
        "full": build_track_part(tm, ("left", "right"), x_range, True, True, damping="full"),
        "diagonal": build_track_part(tm, ("left", "right"), x_range, False, True, damping="diagonal"),
    }
    tp = parts["full"]
    res_a = _interp_uniform(tp.res_x[0], tp.res_x[1] - tp.res_x[0], tp.res_z[0], xa)
    return dict(tm=tm, fe=fe, xa=xa, xb=xb, es=es.astype(np.int64), xis=xis.astype(float), parts=parts, res_a=res_a)


def _step(d, output, es, xis, f_hz, res_own):
    """Step a rail force P(t) = sin(ωt) at contact A (the kernel's wheel force F_A = −P, the other
    three contact forces zero) through ``kernel_track`` as ``run_multi`` calls it: ``sweep`` (the
    outputs with every force at its linear prediction 2F_n − F_{n−1}), ``compliance`` (the implicit
    part corrects the own wheelset's: y_A = proj_A + Σ_j comp_Aj (F − F_pred) − res·F_A) and
    ``input_sum`` (the accepted step); at B, a contact of the other wheelset, the response is the
    stepped state's (what the kernel carries into the next step and samples: ``outputs``). Returns
    the complex response (A, B) per unit P and the change between the last two windows."""
    td = kt.track_dir(d, H_S, output)
    zfr, zfi, anr, ani, wr, wi, ur, ui = kt.empty_work(N_CONTACTS, len(td.Er))
    proj, comp = np.empty(N_CONTACTS), np.empty((N_CONTACTS, 2))
    n_steps = N_SETTLE + 2 * N_WINDOW
    t = H_S * np.arange(n_steps + 1)
    F = -np.sin(2 * np.pi * f_hz * t)
    f_new, f_pred, f_old = np.zeros(N_CONTACTS), np.zeros(N_CONTACTS), np.zeros(N_CONTACTS)
    y = np.empty((n_steps, 2))
    own = 2 * (P_A // 2)
    outs = np.empty(N_CONTACTS)
    for k in range(n_steps):
        f_old[:] = f_new  # the last step's accepted forces: the sweep forms their track input
        f_new[P_A] = F[k + 1]
        f_pred[P_A] = 2 * F[k] - F[k - 1] if k > 0 else F[k]
        kt.sweep(td, zfr, zfi, ur, ui, es, xis, f_old, f_pred, anr, ani, wr, wi, proj)
        kt.compliance(td, es, xis, comp)
        y_a = proj[P_A] + sum(comp[P_A, j] * (f_new[own + j] - f_pred[own + j]) for j in range(2))
        kt.input_sum(td, anr, ani, f_new, ur, ui)
        kt.outputs(td, td.Sr, td.Si, anr, ani, zfr, zfi, ur, ui, outs)
        y_b = outs[P_B]
        y[k] = y_a - res_own * F[k + 1], y_b
    # the implicit output of the own contact is the updated state's: a mismatch would mean the step
    # compliance is wrong
    state = outs[P_A] - res_own * F[-1]
    assert state == pytest.approx(y[-1, 0], rel=1e-9, abs=1e-22)

    def dft(lo):
        sl = slice(lo, lo + N_WINDOW)
        e = np.exp(-2j * np.pi * f_hz * t[1:][sl])
        return (y[sl] * e[:, None]).sum(axis=0) / (-F[1:][sl] * e).sum()

    a1, a2 = dft(N_SETTLE), dft(N_SETTLE + N_WINDOW)
    return a2, float(np.max(np.abs(a2 / a1 - 1)))


def _stepped(s, damping):
    tp = s["parts"][damping]
    z = [_step(tp.cz, "u", s["es"], s["xis"], f, s["res_a"]) for f in F_Z_HZ]
    y = [_step(tp.cy, "v", s["es"], s["xis"], f, 0.0) for f in F_Y_HZ]
    return {
        "z": (np.array([a for a, _ in z]), max(dd for _, dd in z)),
        "y": (np.array([a for a, _ in y]), max(dd for _, dd in y)),
    }


@pytest.fixture(scope="module")
def stepped(setup):
    return {dmp: _stepped(setup, dmp) for dmp in ("full", "diagonal")}


def _fe(setup, direction, f_hz):
    """FE (A, B) response (n_f, 2) in the kernel's output quantity (velocity for lateral)."""
    a = fe_receptance(setup["fe"], f_hz, setup["xa"], [setup["xa"], setup["xb"]], direction)
    return a * (2j * np.pi * f_hz[:, None]) if direction == "y" else a


def _errors(a, ref):
    r = a / ref
    return np.abs(r) - 1, np.degrees(np.angle(r))


@pytest.mark.parametrize("damping", ["full", "diagonal"])
@pytest.mark.parametrize("direction", ["z", "y"])
def test_stepping_reproduces_the_modal_track(setup, stepped, direction, damping):
    """Stepped complex modes vs the closed-form modal receptance of the same model (same basis,
    same damping matrix, own-force correction at A only) with the first-order-hold factor."""
    s, tm = setup, setup["tm"]
    f = F_Z_HZ if direction == "z" else F_Y_HZ
    a, decay = stepped[damping][direction]
    # the last two windows agree: harmonic steady state (measured ≤ 1.8e-6, lateral, full damping)
    assert decay < 1e-4
    xa, xb = s["xa"], s["xb"]
    diagonal = damping == "diagonal"
    modal = np.stack(
        [tm.receptance(f, xa, x, "left", "left", direction, diagonal=diagonal, residual=False) for x in (xa, xb)],
        axis=1,
    )
    res = np.array([s["res_a"] if direction == "z" else 0.0, 0.0])
    w = 2 * np.pi * f
    hold = np.sinc(w * H_S / (2 * np.pi)) ** 2  # first-order hold of the sampled force, sinc²(ωh/2)
    scale = 1j * w[:, None] if direction == "y" else 1.0
    exact = (modal * hold[:, None] + res[None, :]) * scale
    assert np.max(np.abs(a / exact - 1)) < 1e-5  # measured ≤ 1.2e-7
    # what the hold costs: (ωh)²/12 · |α_modal/α| — 6.1e-4 at 1360 Hz, h = 1e-5 s, more at the point
    # where the unfiltered residual partly cancels the modal part (measured 6.8e-4)
    assert np.max(np.abs(a / ((modal + res[None, :]) * scale) - 1)) < 1e-3


@pytest.mark.parametrize(
    "direction, output",
    [
        ("z", "point"),
        ("z", "transfer"),
        ("y", "transfer"),
        pytest.param(
            "y",
            "point",
            marks=pytest.mark.xfail(
                strict=True,
                raises=AssertionError,
                reason="the kernel has no lateral static correction: point mobility +5.2 % at 800 Hz "
                "(0.31 % with it, test_lateral_point_with_static_correction)",
            ),
        ),
    ],
)
def test_time_domain_track_vs_fe(setup, stepped, direction, output):
    """The must-show: the kernel's full-damping track, stepped, against the direct FE solve."""
    f = F_Z_HZ if direction == "z" else F_Y_HZ
    j = 0 if output == "point" else 1
    mag, ph = _errors(stepped["full"][direction][0][:, j], _fe(setup, direction, f)[:, j])
    assert np.max(np.abs(mag)) < MAG_TOL
    assert np.max(np.abs(ph)) < PHASE_TOL_DEG


def test_lateral_point_with_static_correction(setup, stepped):
    """Diagnosis of the lateral xfail: adding the own-force lateral residual iω·res_y(A) to the
    stepped mobility brings it within budget, so the missing lateral correction is the whole miss."""
    s = setup
    w = 2 * np.pi * F_Y_HZ
    res_y = s["tm"].static_residual(s["xa"], [s["xa"]], "left", "left", "y")[0]
    a = stepped["full"]["y"][0][:, 0] + 1j * w * res_y
    mag, ph = _errors(a, _fe(s, "y", F_Y_HZ)[:, 0])
    assert np.max(np.abs(mag)) < MAG_TOL  # measured ≤ 0.31 %
    assert np.max(np.abs(ph)) < PHASE_TOL_DEG  # measured ≤ 0.34°


@pytest.mark.parametrize("direction", ["z", "y"])
def test_diagonal_damping_misses_the_transfer(setup, stepped, direction):
    """Regression guard of why the kernel steps the full damping matrix: with only its diagonal
    (``damping="diagonal"``) the same stepped track misses the FE transfer A → B by far more than
    the budget (measured 16–51 % vertical, 45–66 % lateral at every check frequency)."""
    f = F_Z_HZ if direction == "z" else F_Y_HZ
    mag, _ = _errors(stepped["diagonal"][direction][0][:, 1], _fe(setup, direction, f)[:, 1])
    assert np.max(np.abs(mag)) > 0.10


@pytest.mark.parametrize("direction", ["z", "y"])
def test_frequencies_avoid_resonances(setup, direction):
    """The check frequencies are ≥ 5 % from every extremum of the FE |α| (point, transfer) and the
    pinned-pinned frequency, and the omitted cross residual is < 5 % of |α_AB| there."""
    s, fe = setup, setup["fe"]
    f = F_Z_HZ if direction == "z" else F_Y_HZ
    grid = np.geomspace(80.0, 1600.0, 300)
    a = fe_receptance(fe, grid, s["xa"], [s["xa"], s["xb"]], direction)
    xs, xm = sleeper_x_m(fe), midspan_x_m(fe)
    rs = identify_resonances(
        grid, fe_receptance(fe, grid, xs, [xs], direction)[:, 0], fe_receptance(fe, grid, xm, [xm], direction)[:, 0]
    )
    marks = [rs.pinned_pinned_hz] if rs.pinned_pinned_hz else []
    for j in range(2):
        for sign in (1, -1):
            marks += list(grid[find_peaks(sign * np.log(np.abs(a[:, j])))[0]])
    marks = np.array(marks)
    assert np.min(np.abs(f[:, None] / marks[None, :] - 1)) > 0.05
    cross = s["tm"].static_residual(s["xa"], [s["xb"]], "left", "left", direction)[0]
    assert np.max(np.abs(cross) / np.abs(fe_receptance(fe, f, s["xa"], [s["xb"]], direction)[:, 0])) < 0.05
