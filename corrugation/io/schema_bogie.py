"""YAML schema of a bogie (frame, axles, primary suspension, carbody load) → BogieParams."""

from __future__ import annotations

from pydantic import Field, model_validator

from ..errors import ConfigError
from ..vehicle.params import AxleParams, BogieParams, RailVehicleParams, SecondaryParams, TrainParams
from .config import StrictModel, load_config, load_yaml
from .schema_vehicle import DrivetrainSchema, SpringDamperSchema, SuspensionSchema


class FrameInertiaSchema(StrictModel):
    roll: float = Field(gt=0, le=1e5, description="roll inertia I_x about the frame's centre of mass [kg·m²]")
    pitch: float = Field(gt=0, le=1e5, description="pitch inertia I_y [kg·m²]")
    yaw: float = Field(gt=0, le=1e5, description="yaw inertia I_z [kg·m²]")


class FrameSchema(StrictModel):
    mass_kg: float = Field(gt=0, le=2e4, description="frame mass (with what it carries rigidly) [kg]")
    inertia_kg_m2: FrameInertiaSchema
    height_m: float = Field(gt=0, le=2.0, description="height of the frame's centre of mass above the rails [m]")


class AxleSchema(StrictModel):
    x_m: float = Field(ge=-5.0, le=5.0, description="axle position from the bogie centre, + forward [m]")
    wheelset_mass_kg: float = Field(gt=0, le=5000, description="wheelset mass [kg]")
    drivetrain: DrivetrainSchema | None = Field(default=None, description="traction drive (none: trailer axle)")


class SecondarySchema(StrictModel):
    """Secondary suspension, one spring-damper per side and direction, to the carbody."""

    vertical: SpringDamperSchema
    lateral: SpringDamperSchema
    longitudinal: SpringDamperSchema
    half_span_m: float = Field(gt=0, le=2.0, description="|y| of the secondary springs [m]")
    height_m: float = Field(gt=0, le=3.0, description="height of the secondary springs above the rails [m]")

    def to_params(self) -> SecondaryParams:
        return SecondaryParams(
            self.vertical.to_params(), self.lateral.to_params(), self.longitudinal.to_params(), self.half_span_m,
            self.height_m,
        )  # fmt: skip


class BogieSchema(StrictModel):
    name: str = Field(min_length=1, description="bogie name")
    kind: str = Field(pattern="^bogie$", description="'bogie' (a single-wheelset vehicle file has no kind)")
    source: str = ""
    description: str = ""
    frame: FrameSchema
    axles: list[AxleSchema] = Field(min_length=1, max_length=4, description="the axles, front first")
    primary_suspension: SuspensionSchema
    box_half_span_m: float = Field(gt=0, le=2.0, description="|y| of the axle boxes [m]")
    wheel_half_span_m: float = Field(gt=0, le=1.0, description="|y| of the wheel–rail contacts [m]")
    carbody_load_n: float = Field(ge=0, le=1e6, description="carbody weight share on this bogie [N]")
    pivot_height_m: float = Field(gt=0, le=3.0, description="height of the pivot above the rails [m]")
    gravity_m_s2: float = Field(default=9.81, gt=0, description="gravitational acceleration [m/s²]")
    secondary_suspension: SecondarySchema | None = Field(
        default=None, description="secondary suspension to the carbody (a pass needs it; the statics do not)"
    )

    @model_validator(mode="after")
    def _distinct_axles(self):
        xs = sorted(a.x_m for a in self.axles)
        if any(b - a < 0.5 for a, b in zip(xs, xs[1:])):
            raise ValueError(f"axles at x = {xs} m: expected axles at least 0.5 m apart")
        return self

    def to_params(self) -> BogieParams:
        s = self.primary_suspension
        i = self.frame.inertia_kg_m2
        return BogieParams(
            self.name,
            self.frame.mass_kg,
            (i.roll, i.pitch, i.yaw),
            self.frame.height_m,
            tuple(
                AxleParams(a.x_m, a.wheelset_mass_kg, a.drivetrain.to_params() if a.drivetrain else None)
                for a in self.axles
            ),
            s.vertical.to_params(),
            s.lateral.to_params(),
            s.longitudinal.to_params(),
            self.box_half_span_m,
            self.wheel_half_span_m,
            self.carbody_load_n,
            self.pivot_height_m,
            self.gravity_m_s2,
            self.secondary_suspension.to_params() if self.secondary_suspension else None,
        )


def load_bogie(path, overrides=()) -> BogieParams:
    return load_config(path, BogieSchema, overrides).to_params()


class RailVehicleSchema(StrictModel):
    name: str = Field(min_length=1, description="vehicle name")
    bogies: list[str] = Field(
        min_length=2, max_length=2, description="front and rear bogie files (relative to this file)"
    )
    bogie_centre_distance_m: float = Field(gt=2.0, le=40.0, description="distance between the bogie centres [m]")
    length_m: float = Field(gt=2.0, le=60.0, description="vehicle length over the couplers [m]")
    count: int = Field(default=1, ge=1, le=20, description="how many such vehicles follow each other")


class TrainSchema(StrictModel):
    name: str = Field(min_length=1, description="train name")
    kind: str = Field(pattern="^train$", description="'train'")
    source: str = ""
    description: str = ""
    vehicles: list[RailVehicleSchema] = Field(min_length=1, max_length=20, description="the vehicles, front first")

    @model_validator(mode="after")
    def _fits(self):
        for v in self.vehicles:
            if v.bogie_centre_distance_m >= v.length_m:
                raise ValueError(
                    f"vehicle {v.name!r}: bogie_centre_distance_m {v.bogie_centre_distance_m} must be below its "
                    f"length_m {v.length_m}"
                )
        return self


def load_train(path, overrides=()) -> TrainParams:
    """A train file and the bogie files it names (paths relative to it)."""
    from pathlib import Path

    path = Path(path)
    t = load_config(path, TrainSchema, overrides)
    cache: dict = {}

    def bogie(rel: str) -> BogieParams:
        p = (path.parent / rel).resolve()
        if p not in cache:
            if not p.is_file():
                raise ConfigError(f"{path}: bogie file {rel!r} not found ({p})")
            cache[p] = load_bogie(p)
        return cache[p]

    vehicles = []
    for v in t.vehicles:
        rv = RailVehicleParams(v.name, (bogie(v.bogies[0]), bogie(v.bogies[1])), v.bogie_centre_distance_m, v.length_m)
        vehicles.extend([rv] * v.count)
    return TrainParams(t.name, tuple(vehicles))


def vehicle_kind(path) -> str:
    """'bogie', 'train' or 'wheelset' (a single-wheelset vehicle file has no ``kind``)."""
    data, _ = load_yaml(path)
    kind = data.get("kind", "wheelset") if isinstance(data, dict) else "wheelset"
    return kind if kind in ("bogie", "train") else "wheelset"


def load_any_vehicle(path, overrides=()):
    """A vehicle file of any kind: VehicleParams (one wheelset), BogieParams or TrainParams."""
    kind = vehicle_kind(path)
    if kind == "bogie":
        return load_bogie(path, overrides)
    if kind == "train":
        return load_train(path, overrides)
    from .schema_vehicle import load_vehicle

    return load_vehicle(path, overrides)
