"""The wear-law contract and the registry that picks a law by name.

A wear law gives the *local* rate of material removal from the rail at a point of
the contact patch, as **wear depth per unit rolled length** [m/m]: the depth a
rail point loses per metre the contact rolls while that point is under it.

Contract of :meth:`WearLaw.rate` (NumPy arrays, broadcastable, SI):

=================  ==========================================  =====
``pressure_pa``    normal pressure                             Pa
``traction_pa``    |tangential traction|                       Pa
``slip``           |local sliding velocity| / rolling speed V  -
``speed_m_s``      rolling speed V                             m/s
=================  ==========================================  =====

Returns an array ≥ 0 (zero where nothing slides). Optionally :meth:`WearLaw.cell_law` gives the
law's compiled per-cell form (``corrugation.wear.cell``), which the local wear's kernel evaluates
inside its loop; a law without one (None, the default) is evaluated on arrays. ``corrugation.wear.assembly``
integrates it over the patch (FASTSIM's distribution, or a uniform patch) into wear
depth per wheel passage across the contact width.

Register with ``@register("name")``; get with ``get_wear_law("name", params)``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = ["WearLaw", "register", "get_wear_law", "wear_law_from_params", "available_wear_laws"]


class WearLaw:
    """Base class; subclasses implement :meth:`_rate`."""

    name: str = ""

    def rate(self, pressure_pa, traction_pa, slip, speed_m_s=1.0):
        """Local wear depth per rolled length [m/m] (see module docstring)."""
        p = np.maximum(np.asarray(pressure_pa, dtype=float), 0.0)
        t = np.abs(np.asarray(traction_pa, dtype=float))
        s = np.abs(np.asarray(slip, dtype=float))
        return np.maximum(self._rate(p, t, s, np.asarray(speed_m_s, dtype=float)), 0.0)

    __call__ = rate

    def cell_law(self):
        """(code, params) of the compiled per-cell form in ``wear.cell``, or None (array route)."""
        return None

    def _rate(self, p, t, s, v):  # pragma: no cover - abstract
        raise NotImplementedError


_REGISTRY: dict[str, type] = {}


def register(name: str) -> Callable[[type], type]:
    def deco(cls):
        cls.name = name
        _REGISTRY[name] = cls
        return cls

    return deco


def wear_law_from_params(params) -> WearLaw:
    """The law named by a :class:`~.params.WearParams`, with its parameters."""
    return get_wear_law(params.law, getattr(params, params.law))


def get_wear_law(name: str, params=None) -> WearLaw:
    """Instantiate law ``name`` with its parameter object (defaults when ``None``)."""
    try:
        cls = _REGISTRY[name]
    except KeyError:
        raise ValueError(f"unknown wear law {name!r}; available: {', '.join(available_wear_laws())}") from None
    return cls() if params is None else cls(params)


def available_wear_laws() -> list[str]:
    return sorted(_REGISTRY)
