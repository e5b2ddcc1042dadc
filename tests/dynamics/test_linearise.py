"""Linearisation of the coupled pass (casadi): Jacobian, decoupling, contact resonance, stability flags.

References and tolerances are stated per test. The system is a reduced one (wheelset modes
≤ 800 Hz, 30-bay track ≤ 1 kHz) so that the file runs in a few seconds.
"""

from __future__ import annotations

import csv
import dataclasses
import json

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from corrugation.contact.model import ContactModel
from corrugation.dynamics.assembly import build_coupled
from corrugation.dynamics.contact_law import C11, HERTZ_C, N_FILTERED, N_POLES
from corrugation.dynamics.linearise import StateLayout, creep_forces_ca, linearise, rhs_function
from corrugation.dynamics.params import OperatingParams, PassSettings, SpringDamperAxis, VehicleParams
from corrugation.dynamics.reference import ReferenceODE
from corrugation.dynamics.run import roughness_at
from corrugation.io.schema_contact import load_contact
from corrugation.io.schema_track import load_track
from corrugation.io.schema_wheelset import load_wheelset
from corrugation.roughness_profile import RoughnessProfile
from corrugation.study.curve_setup import FixedContactPoint
from corrugation.track.assembly import build_track_fe
from corrugation.track.modal import build_modal_model
from corrugation.wheelset.build import build_wheelset

VEHICLE = VehicleParams(
    "test",
    160e3,
    1.0,
    vertical=SpringDamperAxis(1.2e6, 1e4),
    lateral=SpringDamperAxis(5e6, 5e3),
    longitudinal=SpringDamperAxis(1e7, 5e3),
)


@pytest.fixture(scope="module")
def parts():
    ws = build_wheelset(
        load_wheelset("configs/wheelsets/vila2008.yaml", ["mesh.max_element_size_m=0.04", "modes.max_frequency_hz=800"])
    )
    tm = build_modal_model(
        build_track_fe(load_track("configs/tracks/standard_ballasted.yaml", ["bays=30", "modal_cutoff_hz=1000"]))
    )
    cp = load_contact("configs/contact/example.yaml", ["creep_law.name=she"])
    cms = (ContactModel(cp), ContactModel(cp))
    x0 = tm.fe.node_x_m[-1] / 2 - 0.3
    return ws, tm, cms, x0


def _system(parts, torque=2000.0, vehicle=VEHICLE, **settings):
    ws, tm, cms, x0 = parts
    st = PassSettings(static_correction=False, **settings)
    return build_coupled(ws, tm, cms, vehicle, OperatingParams(30.0, torque), st, (x0 - 0.1, x0 + 1.0))


def _with_consts(system, consts):
    """Shallow copy of ``system`` with its own contact-constant array."""
    return dataclasses.replace(system, contact=dataclasses.replace(system.contact, consts=consts))


@pytest.fixture(scope="module")
def standard(parts):
    """Traction 2 kN·m at 30 m/s, SHE law with the creep lag, on 10 µm / 5 cm roughness."""
    x0 = parts[3]
    system = _system(parts)
    rough = RoughnessProfile.sinusoid(0.0, 40.0, 0.0005, 0.05, 10e-6)
    r = roughness_at(rough, x0)
    return system, rough, x0, linearise(system, x0, r)


def _she_closed_form(N, xi, eta, phi, gab_unit, c_unit, c11, c22, c23, c33, mu):
    """Shen–Hedrick–Elkins (1983) as published: linear Kalker forces, resultant F_lin replaced by
    μN(x − x²/3 + x³/27), x = F_lin/μN, for x < 3 and by μN beyond (written out here, not the code)."""
    gab, c = gab_unit * N ** (2 / 3), c_unit * N ** (1 / 3)
    fx, fy = -gab * c11 * xi, -gab * (c22 * eta + c * c23 * phi)
    flin = np.hypot(fx, fy)
    if flin == 0:
        return fx, fy
    x = flin / (mu * N)
    f = mu * N * (x - x**2 / 3 + x**3 / 27) if x < 3 else mu * N
    return fx * f / flin, fy * f / flin


def test_creep_law_back_ends_match_closed_form():
    """The one contact law (``contact.laws.scalar``) in its three back ends — floats, numba (the
    kernel's) and casadi — against the SHE closed form written out above, to round-off (1e-12
    rel) in the linear, saturating and full-slip (x > 3) ranges and with no contact (N = 0)."""
    import casadi as ca

    from corrugation.contact.laws.scalar import linear_she_scalar
    from corrugation.dynamics import kernel

    k = (1446.4, 1.338e-4, 4.617, 4.169, 1.878, 0.832, 0.3)
    s = ca.SX.sym("s", 4)
    f = ca.Function("f", [s], list(creep_forces_ca(s[0], s[1], s[2], s[3], *k, True)))
    for N, xi, eta, phi in [(8e4, 1e-4, 0.0, 0.0), (8e4, 1e-3, -5e-4, 0.1), (8e4, 2e-2, 1e-2, 0.0), (1e3, 0, 0, 0)]:
        ref = _she_closed_form(N, xi, eta, phi, *k)
        for got in (
            linear_she_scalar(N, xi, eta, phi, *k, True)[:2],
            kernel._LAW.linear_she_scalar(N, xi, eta, phi, *k, True)[:2],
            [float(v) for v in f([N, xi, eta, phi])][:2],
        ):
            np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-9)
    for got in (
        linear_she_scalar(0.0, 1e-3, 1e-3, 0.1, *k, True),
        kernel._LAW.linear_she_scalar(0.0, 1e-3, 1e-3, 0.1, *k, True),
    ):
        assert tuple(got) == (0.0, 0.0, 0.0)


@pytest.fixture(scope="module")
def exact_fit(parts):
    """As ``standard`` with ``non_steady.model: exact_fit`` (input filters instead of the lag)."""
    ws, tm, _, x0 = parts
    cp = load_contact("configs/contact/example.yaml", ["creep_law.name=she", "non_steady.model=exact_fit"])
    system = _system((ws, tm, (ContactModel(cp), ContactModel(cp)), x0))
    rough = RoughnessProfile.sinusoid(0.0, 40.0, 0.0005, 0.05, 10e-6)
    return system, rough, x0, linearise(system, x0, roughness_at(rough, x0))


@pytest.fixture(scope="module")
def tilted(parts):
    """As ``standard`` with the contact frames rotated by contact angles 0.6 rad (left, a flange-like
    contact) and −0.05 rad (right, ``dynamics.contact_frame``): the rails' lateral and vertical
    motion both enter every contact."""
    ws, tm, cms, x0 = parts
    tilted_cms = tuple(
        ContactModel(m.params, geometry=FixedContactPoint(dataclasses.replace(m.point, contact_angle_rad=g)))
        for m, g in zip(cms, (0.6, -0.05))
    )
    system = _system((ws, tm, tilted_cms, x0))
    rough = RoughnessProfile.sinusoid(0.0, 40.0, 0.0005, 0.05, 10e-6)
    return system, rough, x0, linearise(system, x0, roughness_at(rough, x0))


@pytest.mark.parametrize("case", ["standard", "exact_fit", "tilted"])
def test_jacobian_equals_central_differences_of_reference_ode(case, request):
    """Reference: central differences of ``ReferenceODE.__call__`` (x0 = the frozen position, t = 0,
    so the shapes are those at x). Step 1e-6 of each state's scale: truncation O(h²) ~1e-12 and
    round-off ε/h ~1e-10 relative, so 1e-6 is a safe bound while a wrong term (sign, factor,
    missing convective term, lag or input filter) would show at O(1). Both non-steady models:
    the creep lag and the input filters of the exact-theory fit (24 more states); and contact frames
    tilted by their contact angles."""
    system, rough, x0, lin = request.getfixturevalue(case)
    if case == "exact_fit":
        assert len(lin.u0) == len(request.getfixturevalue("standard")[3].u0) + 24
    ode = ReferenceODE(system, rough, x0)
    u0 = lin.u0
    np.testing.assert_allclose(
        ode(0.0, u0),
        rhs_function(system, x0, roughness_at(rough, x0))(u0)[0].full().ravel(),
        atol=1e-9 * np.abs(lin.J).max(),
    )
    # step per state from its effect on the contact quantities (δ, ξ, η, φ), which are linear in
    # the state: perturb δ by 1e-6 δ0 and the creepages by 1e-8 (saturation sets in at ~6e-3, so
    # the O(h²) truncation is ~1e-11 and round-off ε/h ~1e-9 relative); states that do not reach
    # the contact enter linearly and take 1e-6 of their size (or of 1).
    q0 = ode.forces(0.0, u0)[2]
    target = np.array([1e-6 * q0[:, 0].max(), 1e-8, 1e-8, 1e-8])
    h = np.zeros(len(u0))
    for j in range(len(u0)):
        e = np.zeros(len(u0))
        e[j] = 1.0
        G = np.abs(ode.forces(0.0, u0 + e)[2] - q0).max(axis=0)
        hj = np.min(np.where(G > 0, target / np.where(G > 0, G, 1.0), np.inf))
        h[j] = hj if np.isfinite(hj) else 1e-6 * max(abs(u0[j]), 1.0)
    # input-filter states act on the law as its inputs (N, ξ, η, φ) do: creepage ones take 1e-8 too
    lay = StateLayout.of(system)
    for j in range(lay.lag.stop, lay.n):
        if (j - lay.lag.stop) // N_POLES % N_FILTERED > 0:
            h[j] = 1e-8
    Jfd = np.zeros_like(lin.J)
    for j in range(len(u0)):
        e = np.zeros(len(u0))
        e[j] = h[j]
        Jfd[:, j] = (ode(0.0, u0 + e) - ode(0.0, u0 - e)) / (2 * h[j])
    D = np.abs(lin.J - Jfd)
    row_err = D.max(axis=1) / np.maximum(np.abs(lin.J).max(axis=1), 1e-300)
    col_err = D.max(axis=0) / np.maximum(np.abs(lin.J).max(axis=0), 1e-300)
    print(f"FD check: max row rel err {row_err.max():.2e}, max column rel err {col_err.max():.2e}")
    assert row_err.max() < 1e-6, f"row {row_err.argmax()}: rel err {row_err.max():.2e}"
    assert col_err.max() < 1e-6, f"column {col_err.argmax()}: rel err {col_err.max():.2e}"
    assert lin.residual < 1e-9  # the steady state is an equilibrium of the same equations


def test_without_contact_eigenvalues_are_wheelset_and_track(standard):
    """Contact removed (Hertz constant 0 → no forces): J is block diagonal, so its spectrum must be
    eig(A_wheelset) ∪ {−ζω ± ω√(ζ²−1)} of each track mode ∪ {0 ×4} (lag states with τ = 0).
    Reference: the wheelset's own eigenvalues (``WheelsetPart.lam``) and the track closed form;
    tolerance 1e-8 |λ| + 1e-6 1/s (eigenvalue round-off ε‖J‖ with ‖J‖ ~ 1e8)."""
    system, rough, x0, lin = standard
    consts = system.contact.consts.copy()
    consts[:, HERTZ_C] = 0.0
    free = linearise(_with_consts(system, consts), x0, roughness_at(rough, x0), operating=lin.operating)
    tp = system.track
    lam_track = []
    for idx, D in ((tp.idx_z, tp.D_z), (tp.idx_y, tp.D_y)):
        n = len(idx)  # each direction's modal track [[0, I], [−Ω², −D]] on its own
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.diag(tp.omega[idx] ** 2), -D]])
        lam_track.append(np.linalg.eigvals(A))
    expected = np.concatenate([system.wheelset.lam, *lam_track, np.zeros(4)])
    got = free.eigenvalues
    assert len(got) == len(expected)
    cost = np.abs(expected[:, None] - got[None, :])
    r, c = linear_sum_assignment(cost)
    err = cost[r, c] / (1e-8 * np.abs(expected[r]) + 1e-6)
    assert err.max() < 1.0, f"λ = {expected[r][err.argmax()]:.6g}: off by {cost[r, c][err.argmax()]:.3g}"


def test_input_filter_eigenvalues_are_its_relaxation_rates(exact_fit):
    """``exact_fit`` without friction (G a b = 0: the filtered inputs reach no force, so the filter
    states feed nothing back): the spectrum contains each pole's rate −V/(τ_i a(N0)) once per
    contact and filtered input (4 inputs × 3 poles × 2 contacts), a(N0) the Hertz semi-axis at
    the operating point's normal force. Reference: that closed form with the fitted τ_i; tolerance
    1e-9 relative (eigenvalue round-off of a triangular block)."""
    from corrugation.dynamics.contact_law import FIT, FIT_OF_INPUT, GAB_UNIT

    system, rough, x0, lin = exact_fit
    consts = system.contact.consts.copy()
    consts[:, GAB_UNIT] = 0.0
    free = linearise(_with_consts(system, consts), x0, roughness_at(rough, x0), operating=lin.operating)
    V = system.speed_m_s
    expected = []
    for c, model in enumerate(system.contact.models):
        a = float(model.hertz.semi_axes(lin.forces_n[3 * c + 2])[0])
        expected += [-V / (FIT[FIT_OF_INPUT[j], 0, i] * a) for j in range(N_FILTERED) for i in range(N_POLES)]
    got = free.eigenvalues
    for lam in expected:
        assert np.min(np.abs(got - lam)) <= 1e-9 * abs(lam), lam
    labels = free.group_labels
    assert sum(lab.startswith("contact filter") for lab in labels) == 2


class _OneModeTrack:
    """A track with one vertical mode of unit modal mass, shape ``s`` [m] under both wheels."""

    def __init__(self, s):
        self.s = s

    def shape_at(self, x_m, rail, direction):
        return np.array([self.s if direction == "z" else 0.0])


def test_contact_resonance_of_rigid_wheelset_on_one_track_mode(parts):
    """Rigid wheelset (mass M) on two linearised Hertz springs k_H = 1.5 C^(2/3) N^(1/3) over a
    single symmetric track mode (unit modal mass, shape s under both wheels: under in-phase
    loading each wheel sees a rail mass 1/(2s²) and stiffness ω_t²/(2s²)); no damping. The in-phase vertical motion
    decouples exactly (roll sees the antisymmetric part only, creep forces do not enter δ), so
    the two roots of det(K − ω² M) = 0 with M = diag(M_w, 1),
    K = [[2k_s + 2k_H, −2k_H s], [−2k_H s, ω_t² + 2k_H s²]] are eigenvalues of J.
    Closed form vs eigen-solver: 1e-7 relative (round-off)."""
    veh = dataclasses.replace(VEHICLE, vertical=SpringDamperAxis(1.2e6, 0.0))
    system = _system(parts, torque=0.0, vehicle=veh, rigid_wheelset=True, lateral=False)
    omega_t, s = 2 * np.pi * 150.0, 1.0 / np.sqrt(2 * 120.0)  # 150 Hz mode, 120 kg rail mass per wheel
    tp = system.track
    system = dataclasses.replace(
        system,
        track=dataclasses.replace(
            tp,
            tm=_OneModeTrack(s),
            omega=np.array([omega_t]),
            zeta=np.zeros(1),
            idx_z=np.array([0]),
            idx_y=np.zeros(0, dtype=int),
            D_z=np.zeros((1, 1)),
            D_y=np.zeros((0, 0)),
        ),
    )
    lin = linearise(system, parts[3])
    N = lin.forces_n[[2, 5]]
    np.testing.assert_allclose(N, VEHICLE.axle_load_n / 2, rtol=1e-9)
    C = system.contact.consts[0, HERTZ_C]
    kH = 1.5 * C ** (2 / 3) * N[0] ** (1 / 3)
    Mw, ks = system.wheelset.ws.mass_kg, veh.vertical.stiffness_n_m
    K = np.array([[2 * ks + 2 * kH, -2 * kH * s], [-2 * kH * s, omega_t**2 + 2 * kH * s**2]])
    w2 = np.sort(np.linalg.eigvals(np.diag([1 / Mw, 1.0]) @ K).real)
    f_closed = np.sqrt(w2) / (2 * np.pi)
    for f in f_closed:
        lam = lin.eigenvalues[np.argmin(np.abs(lin.eigenvalues - 2j * np.pi * f))]
        assert abs(lam - 2j * np.pi * f) < 1e-7 * 2 * np.pi * f, (f, lam / (2 * np.pi))
    # the upper root is the contact resonance: well above both the wheel-on-Hertz and the rail mode
    assert f_closed[1] > 150.0


def test_standard_case_is_stable(standard):
    """SHE law (no falling friction), traction, creep lag: every eigenvalue has Re λ < 0
    (flag tolerance ζ < −1e-6). Reference: the physics — no self-excitation source."""
    res = standard[3].stability(fmax_hz=3000.0)
    assert res.n_unstable == 0, res.table_text(0)
    osc = res.f_hz > 0
    assert res.damping_ratio[osc].min() > 0


def test_negative_creep_slope_is_flagged(parts, tmp_path):
    """Artificial negative slope: C11 → −C11 in a copy of the contact constants (a falling
    creep curve at ξ ≈ 0, no traction so the steady state is unchanged). The longitudinal creep
    force then feeds energy into the spin/torsion motion: the linearisation must flag unstable
    eigenvalues, and they must be dominated by the wheelset spin / torsion / longitudinal
    groups; the result files carry the flags."""
    system = _system(parts, torque=0.0)
    x0 = parts[3]
    base = linearise(system, x0)
    assert base.stability().n_unstable == 0
    consts = system.contact.consts.copy()
    consts[:, C11] *= -1.0
    res = linearise(_with_consts(system, consts), x0, operating=base.operating).stability(fmax_hz=3000.0)
    assert res.n_unstable >= 1
    dom = " ".join(d for d, u in zip(res.dominant, res.unstable) if u)
    assert "spin" in dom or "torsion" in dom
    paths = res.save(tmp_path)
    rows = list(csv.DictReader(open(paths["eigenvalues"])))
    assert list(rows[0]) == ["index", "re", "im", "f_hz", "damping_ratio", "unstable", "dominant"]
    assert sum(int(r["unstable"]) for r in rows) == res.n_unstable
    summary = json.loads(paths["summary"].read_text())
    assert summary["n_unstable"] == res.n_unstable and not summary["stable"]
    assert all(u["re"] > 0 for u in summary["unstable"])


def test_stability_figure(standard):
    from corrugation.dynamics.plots import stability_figure

    res = standard[3].stability(fmax_hz=3000.0)
    fig = stability_figure(res)
    assert len(fig.axes) == 2
    assert "Hz" in fig.axes[1].get_xlabel()


def _light_scenario(tmp_path):
    """pass_example with a coarse wheelset (≤ 800 Hz) and a 30-bay track (≤ 1 kHz), for speed."""
    from pathlib import Path

    cfg = Path("configs").resolve()
    text = f"""
name: stability_light
wheelset: {{path: {cfg}/wheelsets/vila2008.yaml, set: {{mesh.max_element_size_m: 0.04, modes.max_frequency_hz: 800}}}}
track: {{path: {cfg}/tracks/standard_ballasted.yaml, set: {{bays: 30, modal_cutoff_hz: 1000}}}}
contact: {cfg}/contact/pass_she.yaml
vehicle: {cfg}/vehicles/passenger.yaml
operating: {{speed_m_s: 30.0, traction_torque_nm: 3000.0}}
pass: {{duration_s: 0.05, wheelset_max_frequency_hz: 800}}
roughness: {{kind: sinusoid, wavelength_m: 0.05, amplitude_m: 5.0e-6}}
"""
    path = tmp_path / "scenario.yaml"
    path.write_text(text)
    return path


@pytest.mark.slow
def test_cli_stability_writes_table_summary_and_plot(tmp_path, capsys):
    """``corrugation stability`` on a scenario: exit 0, the three files, a stable standard case,
    listed frequencies ≤ --fmax (no unstable ones above it here)."""
    from corrugation.cli import main

    out = tmp_path / "out"
    rc = main(["stability", str(_light_scenario(tmp_path)), "--fmax", "2000", "--out", str(out)])
    assert rc == 0
    printed = capsys.readouterr().out
    assert "stable" in printed and "eigenvalues.csv" in printed
    summary = json.loads((out / "summary.json").read_text())
    assert summary["stable"] and summary["n_unstable"] == 0 and summary["operating_point_residual"] < 1e-9
    rows = list(csv.DictReader(open(out / "eigenvalues.csv")))
    assert len(rows) == summary["n_eigenvalues_listed"] > 50
    assert max(float(r["f_hz"]) for r in rows) <= 2000.0
    assert (out / "stability.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_cli_stability_position_outside_track_is_an_error(tmp_path, capsys):
    from corrugation.cli import main

    rc = main(["stability", str(_light_scenario(tmp_path)), "--x-m", "1e4", "--out", str(tmp_path / "o")])
    assert rc == 2
    assert "--x-m" in capsys.readouterr().err
