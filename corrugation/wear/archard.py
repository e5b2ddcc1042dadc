"""Archard wear with a wear map (regimes by contact pressure and sliding velocity).

Archard: worn volume = k N d / H. Locally, the depth rate is k p v_slip / H [m/s];
per rolled length (÷ V) it is k p |s| / H [m/m] with s = v_slip / V. The coefficient
k switches by regime (Jendel 2002 map; :class:`~.params.ArchardWearMap`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .base import WearLaw, register
from .cell import ARCHARD, archard_cell
from .params import ArchardWearMap


@register("archard")
class Archard(WearLaw):
    def __init__(self, params: ArchardWearMap | None = None):
        self.params = params or ArchardWearMap()
        m = self.params
        v1, v2 = m.velocity_limits_m_s
        self._prm = np.array(
            [
                v1,
                v2,
                m.k_mild,
                m.k_severe,
                m.k_oxidative,
                m.k_seizure,
                m.pressure_limit_ratio * m.hardness_pa,
                m.hardness_pa,
            ],
            dtype=float,
        )

    def coefficient(self, pressure_pa, slip_velocity_m_s):
        """Dimensionless wear coefficient k of the map's regime."""
        m = self.params
        v1, v2 = m.velocity_limits_m_s
        p = np.asarray(pressure_pa, dtype=float)
        v = np.asarray(slip_velocity_m_s, dtype=float)
        k = np.where(v < v1, m.k_mild, np.where(v < v2, m.k_severe, m.k_oxidative))
        return np.where(p >= m.pressure_limit_ratio * m.hardness_pa, m.k_seizure, k)

    def _rate(self, p, t, s, v):
        return self.coefficient(p, s * v) * p * s / self.params.hardness_pa

    def rate(self, pressure_pa, traction_pa, slip, speed_m_s=1.0):
        """:meth:`WearLaw.rate` in one compiled pass when the speed is one number and pressure and
        slip have one shape (the local wear's (steps, cells) arrays): the same operations in the
        same order, so the same numbers, without a dozen temporary arrays."""
        p = np.asarray(pressure_pa, dtype=float)
        s = np.asarray(slip, dtype=float)
        v = np.asarray(speed_m_s, dtype=float)
        if v.ndim != 0 or p.shape != s.shape or p.ndim == 0:
            return super().rate(pressure_pa, traction_pa, slip, speed_m_s)
        out = np.empty(p.shape)
        _rate_kernel(np.ascontiguousarray(p).ravel(), np.ascontiguousarray(s).ravel(), float(v), self._prm, out.ravel())
        return out

    def cell_law(self):
        """(``cell.ARCHARD``, constants): the compiled per-cell form (``wear.cell``)."""
        return ARCHARD, self._prm


@njit(cache=True, nogil=True)
def _rate_kernel(p, s, v, prm, out):
    """``Archard.rate`` element by element (``cell.archard_cell``)."""
    for i in range(p.size):
        out[i] = archard_cell(prm, p[i], s[i], v)
