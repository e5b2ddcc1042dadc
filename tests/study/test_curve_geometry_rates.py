"""The rates of the contact geometry that the pass follows on a curve (``curve_setup.geometry_rates``).

References: the conical wheelset's closed forms (r = r0 ± λ y, constant contact angle); on
S1002/60E1 in the R = 300 m curve, the behaviour of a difference quotient across a jump (it grows
as 1/step) against one on a smooth branch (it converges).
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from corrugation.curving import CurveParams, RunningGear, solve_curving
from corrugation.curving.geometry import ConicalGeometry
from corrugation.dynamics import contact_law as col
from corrugation.io.schema_scenario import load_scenario
from corrugation.study.curve_setup import MAX_TURN_RAD, geometry_rates
from corrugation.study.scenario import ScenarioModels

ROOT = Path(__file__).resolve().parents[2]
R300 = ROOT / "scenarios" / "metro_curve_r300.yaml"
R0, E, LAM = 0.46, 0.75, 0.1


def test_conical_rates_are_the_closed_form():
    """Conical treads: dr/dy = ±λ (high +), dγ/dy = 0, dξ/dy = 1/R − (1 + ε) (dr/dy)/r0 (the
    curving's ξ = (R + y ± e)/R − (1 + ε) r/r0 with e fixed), dφ/dy = sin γ (dr/dy)/r² (φ = −sin γ/r
    without the curve's yaw rate). Tolerance 1e-9 relative: r and ξ are linear in y (round-off), the
    central difference of 1/r errs by (h/r)² ≈ 5e-8 of a term that is itself 1e-2 of the rates'."""
    radius = 1000.0
    geom = ConicalGeometry(LAM, E, R0)
    res = solve_curving(
        geom,
        CurveParams(radius, cant_m=0.1, speed_m_s=15.0),
        RunningGear(cg_height_m=0.0),
        1,
        "kalker",
        yaw_rate_spin=False,
    )
    ws = res.wheelsets[0]
    for c in ws.contacts:
        sg = 1.0 if c.side == "high" else -1.0
        g = geometry_rates(geom, ws, c, radius, R0, yaw_rate_spin=res.meta["yaw_rate_spin"])
        assert g.rolling_radius == pytest.approx(sg * LAM, rel=1e-9)
        assert g.gamma_rad_m == 0.0 and g.smooth
        assert g.xi_1_m == pytest.approx(1.0 / radius - (1.0 + ws.spin_creepage) * sg * LAM / R0, rel=1e-9)
        r, gam = c.rolling_radius_m, c.gamma_rad
        assert g.phi_1_m2 == pytest.approx(math.sin(gam) * sg * LAM / r**2, rel=1e-6)


@pytest.fixture(scope="module")
def r300():
    return ScenarioModels.build(load_scenario(R300, ["pass.rigid_wheelset=true"]))


def test_high_rail_contact_sits_on_the_tread_flange_jump(r300):
    """R = 300 m, S1002/60E1: the high wheel's contact (γ = 0.70 rad, the load centroid of a conformal
    flange-root contact) turns by ≈ 0.75 rad within ±0.1 mm of the curving's position, so its
    difference quotient dγ/dy grows as 1/step (a jump, measured 3.7e3 → 7.2e3 → 1.2e4 rad/m at 0.1,
    0.05, 0.025 mm: ratio ≥ 1.5 per halving is required here) — no first-order expansion exists and
    the pass keeps that contact frozen. The low wheel's tread contact is smooth: its quotient stays
    (within the semi-Hertzian centroid's noise, 30 %) as the step halves, and it follows."""
    cs = r300.curve_setup()
    hi, lo = cs.contacts
    ws = cs.wheelset
    r0 = r300.curve_geometry.nominal_radius_m
    q = [geometry_rates(r300.curve_geometry, ws, hi, 300.0, r0, h) for h in (1e-4, 5e-5, 2.5e-5)]
    assert all(abs(g.turn_rad) > MAX_TURN_RAD for g in q)
    assert q[1].gamma_rad_m > 1.5 * q[0].gamma_rad_m and q[2].gamma_rad_m > 1.5 * q[1].gamma_rad_m
    p = [geometry_rates(r300.curve_geometry, ws, lo, 300.0, r0, h) for h in (1e-4, 5e-5)]
    assert all(g.smooth for g in p)
    assert p[1].gamma_rad_m == pytest.approx(p[0].gamma_rad_m, rel=0.3)
    assert p[1].rolling_radius == pytest.approx(p[0].rolling_radius, rel=0.3)
    # what the pass takes: the high contact frozen, the low one following
    assert not cs.rates[0].smooth and cs.rates[1].smooth
    system, _ = r300.pass_system()
    k = system.contact.consts
    assert np.all(k[0, [col.DXI_DY, col.DPHI_DY, col.DGAMMA_DY]] == 0.0)
    assert k[1, col.DXI_DY] == cs.rates[1].xi_1_m and k[1, col.DGAMMA_DY] == cs.rates[1].gamma_rad_m
    summary = cs.summary()
    json.dumps(summary)
    assert summary["contact_geometry"] == "follow"
    assert summary["geometry_rates"]["left"]["follows"] is False
    assert summary["geometry_rates"]["right"]["follows"] is True


def test_frozen_geometry_writes_no_rates():
    m = ScenarioModels.build(load_scenario(R300, ["pass.rigid_wheelset=true", "curve.contact_geometry=frozen"]))
    system, _ = m.pass_system()
    assert np.all(system.contact.consts[:, [col.DXI_DY, col.DPHI_DY, col.DGAMMA_DY]] == 0.0)
    assert m.curve_setup().summary()["contact_geometry"] == "frozen"
    assert m.curve_setup().summary()["geometry_rates"] is None
