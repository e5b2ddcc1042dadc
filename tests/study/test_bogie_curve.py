"""A whole bogie in a curve: both wheelsets of the quasi-static bogie curving solution in one pass.

References: the curving solution (``corrugation.curving``, an independent solver on the S1002/60E1
geometry with the bogie's own equilibrium): each wheelset of the pass must take its own curving
contacts over and its steady state carry them, as the single-wheelset pass does
(tests/study/test_curve_pass.py); the wheelsets share the rails, so the joint steady state includes
each one's rail deflection under the other.
"""

import json
from pathlib import Path

import pytest

from corrugation.cli import main
from corrugation.dynamics import contact_law as col
from corrugation.dynamics.run_multi import joint_steady
from corrugation.errors import ConfigError
from corrugation.io.schema_scenario import load_scenario
from corrugation.study.scenario import ScenarioModels

ROOT = Path(__file__).resolve().parents[2]
BOGIE = ROOT / "scenarios" / "bogie_curve_r300.yaml"


@pytest.fixture(scope="module")
def models():
    return ScenarioModels.build(load_scenario(BOGIE, ["pass.rigid_wheelset=true"]))


def test_each_wheelset_carries_its_own_curving_contacts(models):
    """Leading wheelset: flange contact on the high rail (γ > 0.6 rad); trailing: tread contacts on both
    rails (|γ| < 0.1 rad), as the bogie curving solves them. Each wheelset's contact constants are its
    own curving's, and the joint steady state of the pass (rigid wheelsets, the rails shared) carries
    each wheelset's curving forces: N to 0.1 % (measured 0.024 % on the leading flange, < 0.001 %
    elsewhere), f_t to 0.5 % of the contact's μN (the trailing wheelset's lateral creep forces are
    1–2 kN, so the bound is on the contact's force scale, not on f_t itself; measured 0.1 % leading,
    1e-6 trailing), f_x to 3 % (measured 1.3 % on the flange: the curving's own rolling radii, as the
    single pass). With the flexible wheelset (the scenario's) the trailing wheelset's lateral
    forces move by ±0.85 kN, equal and opposite: the axle bends under its longitudinal forces (−32 /
    +19 kN) and yaws each wheel elastically, which the rigid curving cannot have."""
    setups = models.curve_setups()
    assert len(setups) == 2
    lead, trail = setups
    assert lead.contacts[0].gamma_rad > 0.6 and all(abs(c.gamma_rad) < 0.1 for c in trail.contacts)
    cs, x0 = models.pass_system()
    (window,) = cs.windows
    vsys = window.system
    for s, setup in zip(vsys.systems, setups):
        k = s.contact.consts
        for row, c in zip(k, setup.contacts):
            assert row[col.PHI0] == c.phi_1_m and row[col.XI0] == c.xi and row[col.ETA0C] == c.eta
            assert row[col.GAMMA] == c.gamma_rad
    states, _ = joint_steady(vsys, x0, models.initial_roughness())
    mu = models.contact_params.friction_coefficient
    for ss, setup in zip(states, setups):
        for c, cc in enumerate(setup.contacts):
            assert ss.F[3 * c + 2] == pytest.approx(cc.normal_force_n, rel=1e-3)
            assert abs(ss.F[3 * c + 1] - cc.ft_n) < 5e-3 * mu * cc.normal_force_n
            assert ss.F[3 * c] == pytest.approx(cc.fx_n, rel=3e-2)
    # the leading flange contact is on the tread–flange jump (frozen geometry), the trailing treads follow
    assert [r.smooth for r in lead.rates] == [False, True]
    assert all(r.smooth for r in trail.rates)


def test_bogie_curve_scenario_runs_end_to_end(tmp_path):
    """`corrugation run scenarios/bogie_curve_r300.yaml` (one update): both rails' spectra, both
    wheelsets' wear (the leading one's flange and braking creepage wear the rails most), and the
    curving of both pass wheelsets in the summary."""
    out = tmp_path / "b"
    assert main(["run", str(BOGIE), "--out", str(out), "--no-record", "--quiet", "--set", "growth.updates=1"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary["curve"]["pass_wheelsets"]) == {"ws1", "ws2"}
    assert summary["curve"]["pass_wheelsets"]["ws1"]["wheelset"] == "leading"
    assert summary["curve"]["pass_wheelsets"]["ws2"]["wheelset"] == "trailing"
    wear = {w["wheelset"]: float(w["share"]) for w in summary["wheelset_wear"]}
    assert set(wear) == {"ws1", "ws2"} and wear["ws1"] > wear["ws2"] > 0
    rails = {ln.split(",")[2] for ln in (out / "spectra.csv").read_text().splitlines()[1:]}
    assert rails == {"left", "right"}


def test_curve_refuses_a_bogie_with_driven_and_trailer_axles(tmp_path):
    """The curving applies one longitudinal force to every axle of a bogie: a bogie whose axles are
    partly driven cannot be braked in a curve (the error names the bogie)."""
    veh = (ROOT / "configs/vehicles/bogie_motor_passenger.yaml").read_text()
    first = veh.index("    drivetrain:")
    mixed = tmp_path / "mixed.yaml"
    mixed.write_text(veh[:first] + veh[veh.index("\n", first) + 1 :].replace("name: bogie_motor", "name: mixed", 1))
    text = BOGIE.read_text().replace("../configs", str(ROOT / "configs"))
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace(str(ROOT / "configs/vehicles/bogie_motor_passenger.yaml"), str(mixed)))
    with pytest.raises(ConfigError, match="driven and trailer axles"):
        ScenarioModels.build(load_scenario(bad))


def test_trailer_bogie_rolls_free_in_a_curve(tmp_path):
    """A trailer bogie under a braked operating point curves rolling free, as its axles run in the
    pass: Σ f_x r = 0 on each wheelset (to the solver's residual, 1e-6 of the largest f_x in metres),
    the leading wheelset nearer the flange than the trailing."""
    text = BOGIE.read_text().replace("../configs", str(ROOT / "configs"))
    p = tmp_path / "trailer.yaml"
    p.write_text(text.replace("bogie_motor_passenger.yaml", "bogie_trailer_passenger.yaml"))
    m = ScenarioModels.build(load_scenario(p, ["pass.rigid_wheelset=true"]))
    lead, trail = m.curve_setups()
    for setup in (lead, trail):
        torque = sum(c.fx_n * c.rolling_radius_m for c in setup.wheelset.contacts)
        assert abs(torque) < 1e-6 * max(abs(c.fx_n) for c in setup.wheelset.contacts)
    assert lead.contacts[0].gamma_rad > trail.contacts[0].gamma_rad


def test_train_bogies_curve_each_on_its_own(tmp_path):
    """A train in the curve: every bogie window's wheelsets take the curving of their own bogie — the
    motor bogies braked (Σ f_x r = −6 kN·m per axle, the solver's residual 1e-6), the trailer bogies
    rolling free (Σ f_x r = 0) — and the summary lists all 16 wheelsets."""
    text = BOGIE.read_text().replace("../configs", str(ROOT / "configs"))
    p = tmp_path / "train.yaml"
    p.write_text(text.replace("bogie_motor_passenger.yaml", "train_emu4.yaml"))
    m = ScenarioModels.build(load_scenario(p, ["pass.rigid_wheelset=true"]))
    cs, _ = m.pass_system()
    assert cs.kind == "train" and len(cs.windows) == 2  # the motor and the trailer bogie
    for win in cs.windows:
        bogie_name = win.system.systems[0].vehicle.name.split(".")[0]
        setups = m.curve_setups(None, next(b for b, _ in m.consist.bogie_positions() if b.name == bogie_name))
        driven = bogie_name.startswith("bogie_motor")
        for s, setup in zip(win.system.systems, setups):
            assert s.contact.consts[0, col.XI0] == setup.contacts[0].xi
            torque = sum(c.fx_n * c.rolling_radius_m for c in setup.wheelset.contacts)
            assert torque == pytest.approx(-6000.0 if driven else 0.0, abs=6e-3)
    assert len(m.curve_summary()["pass_wheelsets"]) == 16
