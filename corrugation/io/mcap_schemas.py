"""JSON Schemas of the pass-recording topics (``docs/recording.md``): the single source for
the recorder, the reader and the tests. ``corrugation.*`` schemas carry the pass data;
``foxglove.*`` schemas (from :mod:`.foxglove_scene`) the 3-D scene, the wheelset frame and
the log, so Foxglove's 3-D and Log panels show the pass.
"""

from __future__ import annotations

from . import foxglove_scene
from .foxglove_scene import wheelset_groups  # noqa: F401  (the recording's wheelset layout, for readers)

# Fields of a contact sample, (PassResult / chunk field name, per-contact shape).
CONTACT_SCALARS = (
    "normal_force_n", "fx_n", "fy_n", "mz_nm", "xi", "eta", "phi_1_m", "roughness_m", "lateral_shift_m",
)  # fmt: skip
CONTACT_VECTORS = ("wheel_disp_m", "rail_disp_m")

_NUM = {"type": ["number", "null"]}
_VEC3 = {"type": "array", "items": _NUM, "minItems": 3, "maxItems": 3}
_NUMS = {"type": "array", "items": _NUM}


def _obj(title: str, props: dict, required: list[str] | None = None) -> dict:
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": title,
        "type": "object",
        "properties": props,
        "required": list(props) if required is None else required,
    }


SCHEMAS: dict[str, dict] = {
    **foxglove_scene.SCHEMAS,
    "corrugation.PassInfo": _obj(
        "corrugation.PassInfo",
        {
            "format_version": {"type": "integer"},
            "start_time_ns": {"type": "integer", "minimum": 0},
            "scenario": {"type": "string"},
            "speed_m_s": {"type": "number"},
            "spin_rad_s": {"type": "number"},
            "dt_s": {"type": "number"},
            "sample_every": {"type": "integer"},
            "duration_s": {"type": "number"},
            "x0_m": {"type": "number"},
            "contacts": {
                "type": "array",
                "items": {
                    "type": "object",
                    "properties": {
                        "name": {"type": "string"},
                        "rail": {"type": "string"},
                        "wheel_point_m": _VEC3,
                        # multi-wheelset passes only (absent: one wheelset, offset 0)
                        "wheelset": {"type": "string"},
                        "offset_m": {"type": "number"},
                    },
                    "required": ["name", "rail", "wheel_point_m"],
                },
            },
            "n_wheelset_modes": {"type": "integer"},
            "wheelset_mode_f_hz": _NUMS,
            "has_geometry": {"type": "boolean"},
            "extra": {"type": "object"},
        },
    ),
    "corrugation.WheelsetGeometry": _obj(
        "corrugation.WheelsetGeometry",
        {
            "vertices": {"type": "array", "items": _VEC3},
            "faces": {
                "type": "array",
                "items": {"type": "array", "items": {"type": "integer"}, "minItems": 3, "maxItems": 3},
            },
            "n_modes": {"type": "integer"},
            "mode_shapes": {"type": "array", "items": {"type": "array", "items": _NUMS, "minItems": 3, "maxItems": 3}},
        },
    ),
    "corrugation.ContactSample": _obj(
        "corrugation.ContactSample",
        {
            "t_s": {"type": "number"},
            "x_m": _NUM,
            **{k: _NUM for k in CONTACT_SCALARS},
            **{k: _VEC3 for k in CONTACT_VECTORS},
        },
        required=["t_s", "x_m", "normal_force_n"],
    ),
    "corrugation.WheelsetModal": _obj(
        "corrugation.WheelsetModal",
        {
            "t_s": {"type": "number"},
            "q": _NUMS,
            "spin_perturbation_rad_s": _NUM,
        },
        required=["t_s"],
    ),
    "corrugation.RailWear": _obj(
        "corrugation.RailWear",
        {
            "rail": {"type": "string"},
            "contacts": {"type": "array", "items": {"type": "string"}},
            "s_m": _NUMS,
            "wear_depth_m": _NUMS,
        },
    ),
    "corrugation.PassEnd": _obj(
        "corrugation.PassEnd",
        {
            "n_samples": {"type": "integer"},
            "t_end_s": _NUM,
            "wall_time_s": {"type": "number"},
        },
    ),
}

# Topic -> schema name; per-contact / per-rail topics are prefixes.
TOPIC_SCHEMAS = {
    "/pass/info": "corrugation.PassInfo",
    "/pass/geometry": "corrugation.WheelsetGeometry",
    "/contact/": "corrugation.ContactSample",
    "/wheelset/modal": "corrugation.WheelsetModal",
    "/wear/": "corrugation.RailWear",
    "/pass/end": "corrugation.PassEnd",
    **foxglove_scene.TOPIC_SCHEMAS,
}


def schema_for_topic(topic: str) -> str:
    """Schema name of a topic (per-contact and per-rail topics share one schema)."""
    if topic in TOPIC_SCHEMAS:
        return TOPIC_SCHEMAS[topic]
    for prefix, name in TOPIC_SCHEMAS.items():
        if prefix.endswith("/") and topic.startswith(prefix) and len(topic) > len(prefix):
            return name
    raise KeyError(f"no schema for topic {topic!r}")
