"""Rail wear laws: wear depth per unit rolled length, integrated over the contact patch.

=============== ============================================================
``params``      frozen parameters: Archard wear map, T-gamma regimes
``base``        the wear-law contract and the registry (``get_wear_law``)
``archard``     Archard with a Jendel-type wear map (regimes by p and v_slip)
``tgamma``      frictional-work (T-gamma) law, Lewis & Dwyer-Joyce coefficients
``assembly``    depth per wheel passage from FASTSIM's distribution or a patch
``cell``        compiled per-cell forms of the laws (evaluated inside the patch kernel)
``local``       wear on rail material points from the transient patch (moving grid)
``local_hertz`` its compiled Hertz moving-grid steps, the law and deposit inside the loop
``local_kp``    its Kik–Piotrowski normal contact (``pass.local_normal: nonhertz_fast``)
``local_exact`` its exact transient contact (``pass.local_normal: exact``)
=============== ============================================================

Physics only: nothing here imports ``corrugation.io``, ``corrugation.cli`` or ``corrugation.study``.
"""

from .archard import Archard
from .assembly import WearResult, wear_from_distribution, wear_from_forces
from .base import WearLaw, available_wear_laws, get_wear_law, register, wear_law_from_params
from .params import ArchardWearMap, TGammaParams, TGammaRegime, WearParams
from .tgamma import TGamma

__all__ = [
    "Archard",
    "TGamma",
    "WearLaw",
    "available_wear_laws",
    "get_wear_law",
    "register",
    "wear_law_from_params",
    "WearResult",
    "wear_from_distribution",
    "wear_from_forces",
    "ArchardWearMap",
    "TGammaParams",
    "TGammaRegime",
    "WearParams",
]
