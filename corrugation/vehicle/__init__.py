"""Vehicles above the wheelsets: bogie frames, primary suspension, the carbody's load.

==============  ==================================================================
``params``      :class:`BogieParams`, :class:`AxleParams`, :class:`SecondaryParams`,
                :class:`TrainParams` (frozen, SI)
``statics``     static equilibrium of a bogie on its wheels: wheel loads, frame
                attitude (:func:`bogie_static_loads`, :class:`BogieStatics`)
==============  ==================================================================

Physics only: nothing here imports ``corrugation.io``, ``corrugation.cli`` or
``corrugation.study``. The coupled pass of several wheelsets builds on these
(``corrugation.dynamics.vehicle_system``, ``docs/theory/vehicles.md``).
"""

from .params import AxleParams, BogieParams, RailVehicleParams, SecondaryParams, TrainParams
from .statics import BogieStatics, bogie_static_loads

__all__ = [
    "AxleParams", "BogieParams", "BogieStatics", "RailVehicleParams", "SecondaryParams", "TrainParams",
    "bogie_static_loads",
]  # fmt: skip
