"""Parameters of a bogie (SI, frozen). Axes: x forward, y left, z up; origin at the bogie
centre on the rail plane."""

from __future__ import annotations

from dataclasses import dataclass

from ..dynamics.params import DrivetrainParams, SpringDamperAxis


@dataclass(frozen=True)
class AxleParams:
    """One axle of a bogie: its position and what drives it.

    ``x_m``: longitudinal position of the axle from the bogie centre [m] (+ forward);
    ``wheelset_mass_kg``: the wheelset's mass [kg]; ``drivetrain``: the traction drive, or
    None for a trailer axle.
    """

    x_m: float
    wheelset_mass_kg: float
    drivetrain: DrivetrainParams | None = None


@dataclass(frozen=True)
class SecondaryParams:
    """Secondary suspension of a bogie: one spring-damper per side and direction at (0, ±half_span,
    height) from the bogie centre on the rail plane [m], to the carbody. In a pass the carbody is
    taken as inertial (its modes, ≤ 2 Hz, are far below a pass's frequencies)."""

    vertical: SpringDamperAxis
    lateral: SpringDamperAxis
    longitudinal: SpringDamperAxis
    half_span_m: float
    height_m: float


@dataclass(frozen=True)
class BogieParams:
    """A bogie frame on its axles through the primary suspension, loaded by the carbody.

    ``frame_mass_kg`` and ``frame_inertia_kg_m2`` (roll I_x, pitch I_y, yaw I_z about the
    frame's centre of mass) [kg, kg·m²]; ``frame_height_m``: height of that centre above the
    rail plane [m]; ``axles``: the axles (two for a two-axle bogie); ``primary_*``: the
    spring-damper of one axle box per direction; ``box_half_span_m``: |y| of the axle boxes
    [m]; ``wheel_half_span_m``: |y| of the wheel–rail contacts [m] (≈ 0.75 m);
    ``carbody_load_n``: the carbody's weight share on this bogie, through the secondary
    suspension at the pivot [N]; ``pivot_height_m``: height of the pivot (where the carbody's
    longitudinal reaction acts) above the rail plane [m]; ``gravity_m_s2`` [m/s²];
    ``secondary``: the secondary suspension (needed by a pass; the statics take the carbody
    share as a force).
    """

    name: str
    frame_mass_kg: float
    frame_inertia_kg_m2: tuple[float, float, float]
    frame_height_m: float
    axles: tuple[AxleParams, ...]
    primary_vertical: SpringDamperAxis
    primary_lateral: SpringDamperAxis
    primary_longitudinal: SpringDamperAxis
    box_half_span_m: float
    wheel_half_span_m: float
    carbody_load_n: float
    pivot_height_m: float
    gravity_m_s2: float = 9.81
    secondary: SecondaryParams | None = None

    @property
    def driven(self) -> bool:
        """Has at least one driven axle (a motor bogie)."""
        return any(a.drivetrain is not None for a in self.axles)

    @property
    def wheelbase_m(self) -> float:
        """Distance between the outermost axles [m]."""
        xs = [a.x_m for a in self.axles]
        return max(xs) - min(xs)

    @property
    def total_load_n(self) -> float:
        """Weight on the rails: carbody share + frame + wheelsets [N]."""
        m = self.frame_mass_kg + sum(a.wheelset_mass_kg for a in self.axles)
        return self.carbody_load_n + m * self.gravity_m_s2


@dataclass(frozen=True)
class RailVehicleParams:
    """One vehicle of a train: its two bogies (front, rear), the distance between their centres
    and its length over the couplers [m]; the bogies sit symmetrically about the vehicle's centre."""

    name: str
    bogies: tuple[BogieParams, BogieParams]
    bogie_centre_distance_m: float
    length_m: float


@dataclass(frozen=True)
class TrainParams:
    """A train: vehicles front to back, coupled end to end."""

    name: str
    vehicles: tuple[RailVehicleParams, ...]

    def bogie_positions(self) -> list[tuple[BogieParams, float]]:
        """(bogie, x of its centre [m]) front to back; x = 0 at the front coupler, negative behind."""
        out, front = [], 0.0
        for v in self.vehicles:
            centre = front - v.length_m / 2
            out.append((v.bogies[0], centre + v.bogie_centre_distance_m / 2))
            out.append((v.bogies[1], centre - v.bogie_centre_distance_m / 2))
            front -= v.length_m
        return out
