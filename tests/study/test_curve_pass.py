"""The curve in the pass: the pass's contacts and steady state carry the quasi-static curving solution.

References: the curving solution itself (corrugation.curving, validated in tests/curving) — the pass must
take its contact geometry and creepages over unchanged; and the structure of the pass's steady state
(dynamics/steady.py): its spin-rate and lateral offset η0 add the same creepage to both contacts, so the
differences ξ_high − ξ_low and η_high − η_low of the curving solution are kept exactly.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from corrugation.cli import main
from corrugation.dynamics import contact_law as col
from corrugation.dynamics.steady import contact_quantities, steady_state
from corrugation.errors import ConfigError
from corrugation.io.schema_scenario import load_scenario
from corrugation.study.scenario import ScenarioModels

ROOT = Path(__file__).resolve().parents[2]
R300 = ROOT / "scenarios" / "metro_curve_r300.yaml"


@pytest.fixture(scope="module")
def models():
    """The R = 300 m scenario with a rigid wheelset (the model build dominates the test time)."""
    return ScenarioModels.build(load_scenario(R300, ["pass.rigid_wheelset=true"]))


def test_pass_contacts_take_the_curving_geometry_and_creepages(models):
    """PHI0, XI0, ETA0C are the curving spin and creepages of the (high, low) contacts; the pass's contact law at
    the curving state (normal load, creepages) gives the curving creep forces. Tolerance 1e-3 relative on the
    forces: the curving Hertz patch comes from a log-interpolated table (< 1e-4 on a, b), the pass's from the
    exact Hertz solution at the same relative curvatures."""
    cs = models.curve_setup()
    system, _ = models.pass_system()
    k = system.contact.consts
    hi, lo = cs.contacts
    assert hi.side == "high" and lo.side == "low" and hi.contact_angle_rad > 0.6  # flange contact on the high rail
    for row, c in zip(k, cs.contacts):
        assert row[col.PHI0] == c.phi_1_m and row[col.XI0] == c.xi and row[col.ETA0C] == c.eta
        delta = (c.normal_force_n / row[col.HERTZ_C]) ** (2 / 3)
        fx, fy, n, _ = col.contact_forces(row, delta, c.xi, c.eta, c.phi_1_m)
        assert n == pytest.approx(c.normal_force_n, rel=1e-9)
        assert fx == pytest.approx(c.fx_n, rel=1e-3) and fy == pytest.approx(c.ft_n, rel=1e-3)
    # the contact frames are the curving's (contact_frame: normal), the axle boxes carry what all the
    # curving's contact forces carry laterally, the flange's normal force among them
    np.testing.assert_array_equal(k[:, col.GAMMA], [hi.gamma_rad, lo.gamma_rad])
    assert system.operating.lateral_force_n == pytest.approx(-(hi.fy_track_n + lo.fy_track_n))


def test_pass_steady_state_carries_the_curving_contact_forces(models):
    """The pass's steady state (rigid wheelset, contact frames rotated by the contact angles) against
    the quasi-static curving solution, an independent solver on the S1002/60E1 profile geometry
    with its own wheelset equilibrium: with the curving's lateral force and load transfer at the
    axle boxes (``CurveSetup.pass_loads``) the normal forces agree to 0.1 % (measured 0.017 % high,
    0.0002 % low) and the lateral creep forces to 0.5 % (0.05 %, 0.12 %). The longitudinal forces to
    3 % (measured 1.4 % on the high rail): the curving balances the braking torque with each
    contact's own rolling radius (the flange contact's is larger), the pass at the wheelset's
    nominal radius. With vertical normals (the shortcut) the pass put 48 and 72 kN on the wheels
    instead of 62 and 58 kN."""
    cs = models.curve_setup()
    system, x0 = models.pass_system()
    ss = steady_state(system, x0, np.zeros(2))
    q = contact_quantities(system, system.wheelset.C @ ss.X, ss.rail_n_m, np.zeros(2), np.zeros(2), ss.eta0)
    for c, cc in enumerate(cs.contacts):
        assert ss.F[3 * c + 2] == pytest.approx(cc.normal_force_n, rel=1e-3)
        assert ss.F[3 * c + 1] == pytest.approx(cc.ft_n, rel=5e-3)
        assert ss.F[3 * c] == pytest.approx(cc.fx_n, rel=3e-2)
        # and so the creepages: η to 1 % (measured 0.13 %, 0.18 %), ξ to 3 % (1.3 %, 0.36 %: the radii)
        assert q[c, 2] == pytest.approx(cc.eta, rel=1e-2)
        assert q[c, 1] == pytest.approx(cc.xi, rel=3e-2)


def test_pass_steady_state_keeps_the_curving_creepage_differences(models):
    """Steady state of the pass (rigid wheelset) at its start: ξ_high − ξ_low equals the curving's, and each
    contact's η and φ are the curving's plus what the pass's own rigid motion adds in that contact's frame:
    η = ETA0C + η0 + v_t/V (v_t the Eulerian material velocity along the contact's tangent), φ = PHI0 +
    (cos γ ψ̇ − sin γ δΩ)/V. Tolerance 1e-9 (round-off of the steady solve).
    The curving's suspension yaw reaction is applied at the axle boxes (``CurveSetup.pass_loads``), so the pass's
    primary springs do not yaw the wheelset a second time under the unequal longitudinal forces (which the
    curving's angle of attack in ETA0C already answers): the material velocity of what static yaw remains is
    v_t/V = 1.6e-6 and 2.1e-6 at the two contacts (9.6e-4 without that moment), η0 = 9e-6 against η = −8.2e-3
    and −6.3e-3 (−7.9e-4 without). Bounds: |v_t|/V < 1e-5, |η0| < 0.01 |η|."""
    cs = models.curve_setup()
    system, x0 = models.pass_system()
    ss = steady_state(system, x0, np.zeros(2))
    yw = system.wheelset.C @ ss.X
    q = contact_quantities(system, yw, ss.rail_n_m, np.zeros(2), np.zeros(2), ss.eta0)
    V = system.speed_m_s
    hi, lo = cs.contacts
    assert q[0, 1] - q[1, 1] == pytest.approx(hi.xi - lo.xi, abs=1e-9)
    for c, cc in enumerate((hi, lo)):
        vt = yw[6 * c + 4] / V
        assert q[c, 2] == pytest.approx(cc.eta + ss.eta0 + vt, abs=1e-9)
        assert abs(vt) < 1e-5
        g = cc.gamma_rad
        spin = (np.cos(g) * yw[-1] - np.sin(g) * yw[-2]) / V
        assert q[c, 3] == pytest.approx(cc.phi_1_m + spin, abs=1e-9)
    assert abs(ss.eta0) < 0.01 * abs(hi.eta)


def test_curve_scenario_errors(tmp_path):
    """A lateral force next to a curve, unknown curve keys and a trailing wheelset without a bogie are errors that
    name the field."""
    text = R300.read_text()
    bad = tmp_path / "bad.yaml"
    for edit, needle in (
        (("traction_torque_nm: -6000.0}", "traction_torque_nm: -6000.0, lateral_force_n: 1000.0}"), "lateral_force_n"),
        (("creep_law: she", "creep_law: she\n  banking: 3"), "curve.banking"),
        (("wheelset: leading", "wheelset: trailing"), None),
    ):
        t = text.replace("../configs", str(ROOT / "configs")).replace(*edit)
        if needle is None:
            t, needle = t.replace("wheelsets: 2", "wheelsets: 1"), "trailing"
        bad.write_text(t)
        with pytest.raises(ConfigError, match=needle):
            load_scenario(bad)


@pytest.mark.slow
def test_curve_scenario_runs_end_to_end(tmp_path):
    """`corrugation run scenarios/metro_curve_r300.yaml`: growth spectra of the high (left) and the low (right)
    rail and the curving result in the summary."""
    out = tmp_path / "r"
    assert main(["run", str(R300), "--out", str(out)]) == 0
    lines = (out / "spectra.csv").read_text().splitlines()
    rails = {ln.split(",")[2] for ln in lines[1:]}
    assert rails == {"left", "right"}
    summary = json.loads((out / "summary.json").read_text())
    curve = summary["curve"]
    assert curve["high_rail"] == "left" and curve["wheelset"] == "leading"
    assert 0.004 < curve["yaw_rad"] < 0.0125 and curve["contacts"]["left"]["contact_angle_rad"] > 0.6
    # the axle-box loads the pass applied: the lateral force of all the curving's contact forces (the flange's
    # normal force pushes the wheelset towards the low rail), the load transfer, the yaw reaction
    box = curve["pass_axle_box"]
    fy_all = sum(
        -c["normal_force_n"] * np.sin(g) + c["ft_n"] * np.cos(g)
        for c, g in (
            (curve["contacts"][s], curve["contacts"][s]["contact_angle_rad"] * sg)
            for s, sg in (("left", 1), ("right", -1))
        )
    )
    assert box["lateral_force_n"] == pytest.approx(-fy_all, rel=1e-9)
    assert len(box["vertical_loads_n"]) == 2 and box["yaw_moment_nm"] != 0.0


def test_metro_curve_braking_scenario_curving():
    """scenarios/metro_curve_braking.yaml: its curve solves (R = 500 m, braking) and the curving wheelset's
    longitudinal creep forces carry the braking torque: Σ fx r = T (−6 kN·m; tolerance 1e-6 relative, the
    solver's residual); the low rail is the right rail."""
    from corrugation.io.schema_contact import load_contact
    from corrugation.io.schema_vehicle import load_vehicle
    from corrugation.study.curve_setup import curve_geometry, solve_curve
    from corrugation.study.scenario import operating_of

    sc = load_scenario(ROOT / "scenarios" / "metro_curve_braking.yaml")
    (cs,) = solve_curve(
        sc.schema.curve,
        curve_geometry(sc.schema.curve, sc.base, str(sc.path)),
        load_vehicle(sc.ref(sc.schema.vehicle)[0]),
        load_contact(sc.ref(sc.schema.contact)[0]),
        operating_of(sc),
        str(sc.path),
    )
    ws = cs.wheelset
    torque = sum(c.fx_n * c.rolling_radius_m for c in ws.contacts)
    assert torque == pytest.approx(-6000.0, rel=1e-6)
    assert cs.summary()["low_rail"] == "right" and cs.contacts[1].side == "low"
