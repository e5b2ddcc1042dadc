"""The compiled per-cell wear laws (``wear/cell.py``) against the laws' NumPy form.

Reference: ``WearLaw.rate`` of the base class (NumPy arrays: max(p, 0), |τ|, |s|, the law's
``_rate``, max(·, 0)), the form the published coefficients are tested in
(``tests/wear/test_laws.py``). The cell forms are the same operations in the same order, so they
agree to round-off (T-gamma divides by ρ after a different grouping of the constant: 1e-15). The
inputs span every regime: Archard's three sliding-velocity regimes and seizure above the pressure
limit, T-gamma's three index regimes, negative pressures and signed slips and tractions.
"""

from __future__ import annotations

import numpy as np
import pytest

from corrugation.wear.base import WearLaw, get_wear_law
from corrugation.wear.cell import cell_rate

V = 30.0


def _inputs(n=4000, seed=7):
    rng = np.random.default_rng(seed)
    p = rng.uniform(-2e8, 3.5e9, n)  # Pa: past the Jendel map's pressure limit (0.8 H ≈ 2.8 GPa)
    t = rng.uniform(-3e9, 3e9, n)  # Pa: the T-gamma index |τ s| up to 120 N/mm², past its last limit
    s = rng.uniform(-0.04, 0.04, n)  # sliding speed |s| V up to 1.2 m/s: all three Archard regimes
    s[::7] = 0.0
    return p, t, s


@pytest.mark.parametrize("name", ["archard", "tgamma"])
def test_cell_rate_equals_the_numpy_law(name):
    law = get_wear_law(name)
    code, prm = law.cell_law()
    p, t, s = _inputs()
    ref = WearLaw.rate(law, p, t, s, V)
    got = np.array([cell_rate(code, prm, p[i], t[i], s[i], V) for i in range(p.size)])
    np.testing.assert_allclose(got, ref, rtol=1e-15, atol=0)
    if name == "archard":
        sv = np.abs(s) * V
        v1, v2 = law.params.velocity_limits_m_s
        seize = p >= law.params.pressure_limit_ratio * law.params.hardness_pa
        assert (sv < v1).any() and ((sv >= v1) & (sv < v2)).any() and (sv >= v2).any() and seize.any()
    else:
        index = np.abs(t * s) * 1e-6
        assert (index < 10.4).any() and ((index >= 10.4) & (index < 77.2)).any() and (index >= 77.2).any()
