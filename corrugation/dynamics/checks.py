"""Checks before a pass: does the time step resolve what the model contains?

The exponential integrator is exact for each linear mode whatever the step, so the step is
limited by how well the *inputs* (contact forces) are represented over a step:

- the contact resonance f_c = (1/2π)·√(k_H (1/m_w + 1/m_r)), with k_H the linearised
  Hertz stiffness at the static load and m_w, m_r the high-frequency effective masses of
  the retained wheel and rail modes at the contact (1/m = Σ_k φ_k(x_c)²): at least
  ``STEPS_PER_CONTACT_PERIOD`` steps per period;
- the highest retained mode: at least ``STEPS_PER_MODE_PERIOD`` steps per period.
"""

from __future__ import annotations

import numpy as np

from ..errors import IntegrationError
from .contact_law import GAMMA

STEPS_PER_CONTACT_PERIOD = 8
STEPS_PER_MODE_PERIOD = 3


def contact_resonance_hz(system) -> float:
    """Along each contact's normal (``contact_frame``): 1/m = Σ_k (e_n·φ_k)² for wheel and rail."""
    w, tp, cp = system.wheelset, system.track, system.contact
    ws = w.ws
    phic, _ = ws.sampler.sample(cp.points)
    g = cp.consts[:, GAMMA]
    phin = np.cos(g)[:, None] * phic[:, 2, :] - np.sin(g)[:, None] * phic[:, 1, :]
    inv_mw = float(np.max(np.sum(phin**2, axis=1)))
    x_mid = 0.5 * (tp.res_x[0] + tp.res_x[-1])
    sz = np.array([tp.tm.shape_at(x_mid, r, "z")[tp.idx_z] for r in cp.rails])
    sy = np.array([tp.tm.shape_at(x_mid, r, "y")[tp.idx_y] for r in cp.rails])
    inv_mr = float(np.max(np.cos(g) ** 2 * np.sum(sz**2, axis=1) + np.sin(g) ** 2 * np.sum(sy**2, axis=1)))
    n_static = system.vehicle.axle_load_n / 2
    k_h = max(float(m.stiffness(n_static)) for m in cp.models)
    return float(np.sqrt(k_h * (inv_mw + inv_mr)) / (2 * np.pi))


def highest_mode_hz(system) -> float:
    w = system.wheelset
    f_w = float(np.max(np.abs(w.lam.imag))) / (2 * np.pi)
    f_t = float(np.max(system.track.omega)) / (2 * np.pi)
    return max(f_w, f_t)


def check_time_step(system) -> dict:
    """Raise IntegrationError if ``settings.dt_s`` is too long; return the figures otherwise."""
    dt = system.settings.dt_s
    f_c = contact_resonance_hz(system)
    f_m = highest_mode_hz(system)
    need_c = 1.0 / (STEPS_PER_CONTACT_PERIOD * f_c)
    need_m = 1.0 / (STEPS_PER_MODE_PERIOD * f_m)
    if dt > need_c:
        raise IntegrationError(
            f"pass.dt_s = {dt:g} s does not resolve the wheel–rail contact resonance at {f_c:.0f} Hz "
            f"(linearised Hertz stiffness on the retained wheel and rail modes): it needs "
            f"dt ≤ {need_c:.3g} s ({STEPS_PER_CONTACT_PERIOD} steps per period). Reduce pass.dt_s, or lower "
            f"the retained mode cut-offs (pass.wheelset_max_frequency_hz, track modal_cutoff_hz)."
        )
    if dt > need_m:
        raise IntegrationError(
            f"pass.dt_s = {dt:g} s does not resolve the highest retained mode at {f_m:.0f} Hz: it needs "
            f"dt ≤ {need_m:.3g} s ({STEPS_PER_MODE_PERIOD} steps per period). Reduce pass.dt_s or the mode cut-offs."
        )
    return {"contact_resonance_hz": f_c, "highest_mode_hz": f_m, "dt_limit_s": min(need_c, need_m)}
