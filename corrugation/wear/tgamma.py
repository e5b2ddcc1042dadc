"""Frictional-work (T-gamma) wear: wear rate from the frictional power per unit area.

The wear rate K [µg/(m·mm²)] (mass lost per metre rolled per mm² of contact) is a
piecewise-linear function of the wear index Tγ/A [N/mm²] (T tangential force, γ
creepage, A area); locally Tγ/A = |τ| |s| with τ the traction and s the local slip.
Depth per rolled length: K [µg/(m·mm²)] · 1e-9 kg/µg / 1e-6 m²/mm² / ρ = K · 1e-3 / ρ.

Default regimes (Lewis & Dwyer-Joyce 2004, R8T wheel on UIC60 900A rail; used by
Braghin et al. 2006): K = 5.3 x (x < 10.4), 55.0 (10.4 ≤ x < 77.2),
61.9 x − 4778.7 (x ≥ 77.2). The published severe→catastrophic fit starts from ~0
at x = 77.2 (a dip below 55 up to x ≈ 78.1); we keep the published lines and clip
at zero, so wear ≥ 0 always.
"""

from __future__ import annotations

import numpy as np

from .base import WearLaw, register
from .cell import TGAMMA
from .params import TGammaParams


@register("tgamma")
class TGamma(WearLaw):
    def __init__(self, params: TGammaParams | None = None):
        self.params = params or TGammaParams()
        self._upper = np.array([r.upper_limit_n_mm2 for r in self.params.regimes])
        self._slope = np.array([r.slope for r in self.params.regimes])
        self._icpt = np.array([r.intercept for r in self.params.regimes])
        n = len(self._upper)
        self._prm = np.concatenate([[1e-3 / self.params.density_kg_m3, n], self._upper, self._slope, self._icpt])

    def cell_law(self):
        """(``cell.TGAMMA``, constants): the compiled per-cell form (``wear.cell``)."""
        return TGAMMA, self._prm

    def wear_rate_ug_m_mm2(self, wear_index_n_mm2):
        """K [µg/(m·mm²)] at Tγ/A [N/mm²] (≥ 0)."""
        x = np.asarray(wear_index_n_mm2, dtype=float)
        i = np.minimum(np.searchsorted(self._upper, x, side="right"), len(self._upper) - 1)
        return np.maximum(self._slope[i] * x + self._icpt[i], 0.0)

    def _rate(self, p, t, s, v):
        index = t * s * 1e-6  # N/m² → N/mm²
        return self.wear_rate_ug_m_mm2(index) * 1e-3 / self.params.density_kg_m3
