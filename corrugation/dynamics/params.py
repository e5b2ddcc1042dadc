"""Parameters of a coupled pass (SI, frozen)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class SpringDamperAxis:
    """Linear spring-damper: stiffness [N/m], viscous damping [N·s/m]."""

    stiffness_n_m: float
    damping_ns_m: float = 0.0


@dataclass(frozen=True)
class DrivetrainParams:
    """Traction drive of one axle: motor rotor → gear → torsional coupling → axle.

    ``motor_inertia_kg_m2``: rotor (and pinion) polar inertia J_m on the motor side [kg·m²];
    ``gear_ratio``: motor speed / axle speed i [-]; ``coupling_stiffness_nm_rad`` k and
    ``coupling_damping_nms_rad`` c: torsional stiffness [N·m/rad] and damping [N·m·s/rad] of
    the coupling (and gear mesh) referred to the axle. The motor delivers a constant torque;
    the axle sees it through the coupling, so the rotor's inertia J_m i² (referred to the
    axle) and the coupling filter the torque the contacts feel.
    """

    motor_inertia_kg_m2: float
    gear_ratio: float
    coupling_stiffness_nm_rad: float
    coupling_damping_nms_rad: float = 0.0

    @property
    def referred_inertia_kg_m2(self) -> float:
        """Rotor inertia referred to the axle, J_m i² [kg·m²]."""
        return self.motor_inertia_kg_m2 * self.gear_ratio**2


@dataclass(frozen=True)
class VehicleParams:
    """Static load and primary suspension of one wheelset, suspension to a fixed bogie frame.

    ``axle_load_n``: static vertical load of the axle on the rails (wheelset weight
    included); the suspension preload is (axle_load − m g)/2 per axle box, downwards.
    The axle boxes are on the axle axis at y = ±``journal_half_span_m``.
    """

    name: str
    axle_load_n: float
    journal_half_span_m: float
    vertical: SpringDamperAxis
    lateral: SpringDamperAxis
    longitudinal: SpringDamperAxis
    gravity_m_s2: float = 9.81
    drivetrain: DrivetrainParams | None = None


#: longitudinal conditions of the wheelset (``OperatingParams.longitudinal``)
LONGITUDINAL = ("torque", "creepage", "force")


@dataclass(frozen=True)
class OperatingParams:
    """Operating point: rolling speed [m/s], the longitudinal condition, a steady lateral force
    on the wheelset centre [N] (curving, + towards +y).

    ``longitudinal`` says what holds the wheelset's spin:

    * ``"torque"``: a driving torque ``traction_torque_nm`` on the axle [N·m] (+ accelerates
      the spin, i.e. traction), through the vehicle's drivetrain when it has one (and
      ``drivetrain`` is True), else applied on the bare wheelset; the spin is free.
    * ``"creepage"``: the rigid spin rate is held at the value of the longitudinal creepage
      ``creepage`` [-] (an infinitely stiff, infinitely heavy drive); the torque follows.
    * ``"force"``: the longitudinal creep force of each wheel is held at half of
      ``tangential_force_n`` [N] (the wheelset's total), in the same sign convention as the
      torque (on a symmetric wheelset the steady state of ``torque`` with T = F·r is the same);
      the creepage follows.

    ``journal_loads_n`` (left, right) [N]: vertical loads on the two axle boxes in addition to the
    vehicle's equal share of the axle load, + downwards (a curving solution's load transfer and
    the vertical its contact forces carry, ``study.curve_setup``). ``yaw_moment_nm`` [N·m]: a
    moment about +z on the wheelset, as opposite longitudinal forces at the axle boxes (the yaw
    reaction of a curving solution's suspension, so that the pass's primary springs do not yaw the
    wheelset a second time).
    """

    speed_m_s: float
    traction_torque_nm: float = 0.0
    lateral_force_n: float = 0.0
    longitudinal: str = "torque"
    creepage: float = 0.0
    tangential_force_n: float = 0.0
    drivetrain: bool = True
    journal_loads_n: tuple[float, float] = (0.0, 0.0)
    yaw_moment_nm: float = 0.0

    def __post_init__(self):
        if self.longitudinal not in LONGITUDINAL:
            raise ValueError(f"longitudinal = {self.longitudinal!r}; expected one of {LONGITUDINAL}")


@dataclass(frozen=True)
class PassSettings:
    """Numerics of a pass.

    ``wheelset_max_frequency_hz``: flexible wheelset modes kept (rigid modes always);
    ``rigid_wheelset``: keep only the rigid-body modes (the rigid-wheelset variant);
    ``rotation_effects``: include gyroscopic/centripetal terms (False: Ω = 0 in the wheelset
    matrices, the non-rotating flexible wheelset); ``lateral``: couple lateral rail modes;
    ``wear_model``: ``"resultant"`` (patch-averaged wear from the resultant forces, the cheap
    estimate) or ``"local"`` (transient simplified theory inside the patch, wear accumulated
    on rail material points, ``wear.local``) with ``wear_strips`` strips across the patch;
    ``local_normal``: the normal contact of the local wear, ``"hertz"`` (the ellipse of N on the
    nominal geometry), ``"nonhertz_fast"`` (Kik–Piotrowski on the nominal gap plus the rail
    roughness the pass saw, ``wear.local_kp``) or ``"exact"`` (Kalker's exact transient rolling
    contact, normal and tangential, on that gap, ``wear.local_exact``; slow, for short passes).
    ``track_damping``: ``"full"`` (the track's modal damping matrix, stepped in complex modes) or
    ``"diagonal"`` (its diagonal only, the classical modal-damping approximation).
    ``contact_frame``: ``"normal"`` (each contact's forces and relative motion in its own frame,
    the normal rotated by the contact angle, ``dynamics.contact_frame``) or ``"vertical"`` (the
    normal vertical whatever the contact angle, the shortcut kept to measure what it costs; the
    same on a contact of angle 0).
    """

    dt_s: float = 2.0e-5
    duration_s: float = 0.2
    x0_m: float | None = None
    sample_every: int = 5
    wheelset_max_frequency_hz: float = 2000.0
    rigid_wheelset: bool = False
    rotation_effects: bool = True
    lateral: bool = True
    static_correction: bool = True
    wear_model: str = "resultant"
    wear_strips: int = 15
    local_normal: str = "hertz"
    track_damping: str = "full"
    contact_frame: str = "normal"

    def __post_init__(self):
        if self.contact_frame not in ("normal", "vertical"):
            raise ValueError(f"contact_frame = {self.contact_frame!r}; expected 'normal' or 'vertical'")
