"""Typed result of one coupled pass, and the observer protocol of the pass driver.

Arrays are sampled every ``PassInfo.sample_every`` integrator steps; contact index 0/1 is
the order of ``PassInfo.contacts`` (each contact names its wheel point and its rail).
Units: SI. Forces are those **on the wheel** from the rail, in each contact's frame
(``dynamics.contact_frame``: x forward, the tangent t = (0, cos γ, sin γ), the normal
n = (0, −sin γ, cos γ) rotated by the contact angle γ; the track axes y left, z up at γ = 0):
``fy_n`` is the lateral creep force along t, ``normal_force_n`` ≥ 0 (compression) along n. Wheel/rail
displacements are perturbations of the surface points at the contact in track axes (wheel: fixed
spatial point of the Eulerian model; rail: the rail head under the moving contact), in metres.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol

import numpy as np


@dataclass(frozen=True)
class ContactInfo:
    name: str  # wheel contact point name (e.g. "left")
    rail: str  # rail it runs on ("left" / "right")
    wheel_point_m: tuple  # (x, y, z) spatial point of the wheel surface in wheelset axes [m]
    wheelset: str = ""  # the wheelset it belongs to ("ws1" …; "" for a single-wheelset pass)
    offset_m: float = 0.0  # distance behind the leading wheelset: this contact is at x_m − offset_m


@dataclass(frozen=True)
class WheelsetGeometry:
    """What a viewer needs to draw the deformed wheelset: meridian mesh and mode shapes at
    the revolved surface vertices (``vertices`` (k, 3) [m] in wheelset axes, ``faces`` (f, 3)
    triangle indices, ``mode_shapes`` (k, 3, n_modes) [m/√kg] so that u = mode_shapes @ q)."""

    vertices: np.ndarray
    faces: np.ndarray
    mode_shapes: np.ndarray


@dataclass(frozen=True)
class PassInfo:
    """Static description of a pass, known before it starts."""

    scenario: str
    speed_m_s: float
    spin_rad_s: float
    dt_s: float
    sample_every: int
    duration_s: float
    x0_m: float  # contact position along the track at t = 0
    contacts: tuple[ContactInfo, ...]
    n_wheelset_modes: int
    wheelset_mode_f_hz: np.ndarray
    geometry: WheelsetGeometry | None = None
    extra: dict = field(default_factory=dict)


@dataclass(frozen=True)
class PassResult:
    """Time histories of a pass (n_t samples, n_c = 2 contacts) and the wear along each rail."""

    info: PassInfo
    t_s: np.ndarray  # (n_t,)
    x_m: np.ndarray  # (n_t,) contact position along the track
    normal_force_n: np.ndarray  # (n_t, n_c)
    fx_n: np.ndarray  # (n_t, n_c) longitudinal creep force on the wheel
    fy_n: np.ndarray  # (n_t, n_c) lateral creep force on the wheel (along the contact's tangent)
    mz_nm: np.ndarray  # (n_t, n_c) spin creep moment
    xi: np.ndarray  # (n_t, n_c) longitudinal creepage [-]
    eta: np.ndarray  # (n_t, n_c) lateral creepage [-]
    phi_1_m: np.ndarray  # (n_t, n_c) spin creepage [1/m]
    wheel_disp_m: np.ndarray  # (n_t, n_c, 3) wheel surface displacement at the contact
    rail_disp_m: np.ndarray  # (n_t, n_c, 3) rail head displacement under the contact
    roughness_m: np.ndarray  # (n_t, n_c) roughness under each wheel (after filtering)
    q: np.ndarray  # (n_t, n_wheelset_modes) Eulerian modal coordinates
    spin_perturbation_rad_s: np.ndarray  # (n_t,) δΩ
    wear_s_m: np.ndarray  # (n_s,) grid along the track
    wear_depth_m: np.ndarray  # (n_c, n_s) wear depth per pass (positive = removed)
    wall_time_s: float = 0.0
    #: (n_t, n_c) Δy [m]: the wheel's contact point across its rail from the steady state, what the
    #: contact geometry follows (formed whenever a frame is tilted or a rate is set, a diagnostic
    #: of a frozen geometry too; 0 in the vertical-normal pass; None from results written before it existed)
    lateral_shift_m: np.ndarray | None = None

    @property
    def n_contacts(self) -> int:
        return self.normal_force_n.shape[1]

    def save(self, out_dir) -> Path:
        """Write ``pass.npz`` (all arrays) atomically; returns its path."""
        from ..fileio import atomic_write

        arrays = {
            k: getattr(self, k)
            for k in (
                "t_s",
                "x_m",
                "normal_force_n",
                "fx_n",
                "fy_n",
                "mz_nm",
                "xi",
                "eta",
                "phi_1_m",
                "wheel_disp_m",
                "rail_disp_m",
                "roughness_m",
                "q",
                "spin_perturbation_rad_s",
                "wear_s_m",
                "wear_depth_m",
                "lateral_shift_m",
            )
            if getattr(self, k) is not None
        }
        path = Path(out_dir) / "pass.npz"

        def write(p):
            with open(p, "wb") as fh:  # closed before the rename (and on error)
                np.savez_compressed(fh, **arrays)

        atomic_write(path, write)
        return path


class PassObserver(Protocol):
    """Attached to a pass by the driver; never called from inside the physics kernels.

    ``on_start`` once before stepping; ``on_samples`` with each chunk of new samples (slices
    of the arrays a PassResult will hold, as a dict of the same field names plus ``t_s``);
    ``on_end`` with the complete result. Observers must not modify what they receive."""

    def on_start(self, info: PassInfo) -> None: ...

    def on_samples(self, chunk: dict[str, np.ndarray]) -> None: ...

    def on_end(self, result: PassResult) -> None: ...
