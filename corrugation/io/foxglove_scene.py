"""Foxglove messages of a pass recording: the 3-D scene, the wheelset frame, the log.

With these topics a pass ``.mcap`` opens in Foxglove's 3-D panel (wheelset mesh rolling
along two rails) as well as in its Plot and Log panels. Messages are JSON, declared with
compact JSON Schemas named after the Foxglove message types (``foxglove.SceneUpdate``,
``foxglove.FrameTransform``, ``foxglove.Log``): Foxglove recognises a schema by that name
and the field names and layout below follow its published message definitions
(docs.foxglove.dev, "Message schemas"). Only the fields we write are declared.

Frames: ``track`` (fixed; x along the track, y left, z up, origin on the track centre line
at axle height, so the rail heads are at the contact height z ≈ −r) and ``wheelset``
(child of ``track``; translated to the contact position x_m(t) and turned by the spin
angle Ω·t about +y, the rolling direction for forward travel). A pass with several wheelsets
(a bogie, a train) has one such frame per wheelset, ``wheelset.<name>`` (e.g. ``wheelset.ws1``),
at its own position x_m(t) − offset_m. Units: metres, seconds.
"""

from __future__ import annotations

import math

import numpy as np

TOPIC_SCENE = "/foxglove/scene"
TOPIC_TF = "/foxglove/tf"
TOPIC_LOG = "/foxglove/log"
FRAME_TRACK = "track"
FRAME_WHEELSET = "wheelset"

# display sizes of the rail heads [m] (a UIC 60 head is about 72 mm wide)
RAIL_HEAD_WIDTH_M = 0.072
RAIL_HEAD_HEIGHT_M = 0.03
RAIL_MARGIN_M = 1.0  # rail drawn this far beyond the first and last contact position

LOG_INFO, LOG_WARNING, LOG_ERROR = 2, 3, 4  # foxglove.LogLevel values

_INT = {"type": "integer"}
_NUMBER = {"type": "number"}
_STR = {"type": "string"}


def _o(props: dict, title: str | None = None) -> dict:
    out = {"type": "object", "properties": props, "required": list(props)}
    if title:
        out = {"$schema": "https://json-schema.org/draft/2020-12/schema", "title": title, **out}
    return out


_TIME = _o({"sec": {"type": "integer", "minimum": 0}, "nsec": {"type": "integer", "minimum": 0, "maximum": 999999999}})
_DURATION = _o({"sec": _INT, "nsec": {"type": "integer", "minimum": 0, "maximum": 999999999}})
_VEC3 = _o({"x": _NUMBER, "y": _NUMBER, "z": _NUMBER})
_QUAT = _o({"x": _NUMBER, "y": _NUMBER, "z": _NUMBER, "w": _NUMBER})
_POSE = _o({"position": _VEC3, "orientation": _QUAT})
_COLOR = _o({"r": _NUMBER, "g": _NUMBER, "b": _NUMBER, "a": _NUMBER})
_CUBE = _o({"pose": _POSE, "size": _VEC3, "color": _COLOR})
_TRIANGLES = _o(
    {
        "pose": _POSE,
        "points": {"type": "array", "items": _VEC3},
        "color": _COLOR,
        "colors": {"type": "array", "items": _COLOR},
        "indices": {"type": "array", "items": _INT},
    }
)
_ENTITY = _o(
    {
        "timestamp": _TIME,
        "frame_id": _STR,
        "id": _STR,
        "lifetime": _DURATION,
        "frame_locked": {"type": "boolean"},
        "metadata": {"type": "array", "items": _o({"key": _STR, "value": _STR})},
        "cubes": {"type": "array", "items": _CUBE},
        "triangles": {"type": "array", "items": _TRIANGLES},
    }
)

SCHEMAS: dict[str, dict] = {
    "foxglove.SceneUpdate": _o(
        {"deletions": {"type": "array"}, "entities": {"type": "array", "items": _ENTITY}}, "foxglove.SceneUpdate"
    ),
    "foxglove.FrameTransform": _o(
        {"timestamp": _TIME, "parent_frame_id": _STR, "child_frame_id": _STR, "translation": _VEC3, "rotation": _QUAT},
        "foxglove.FrameTransform",
    ),
    "foxglove.Log": _o(
        {
            "timestamp": _TIME,
            "level": {"type": "integer", "minimum": 0, "maximum": 5},
            "message": _STR,
            "name": _STR,
            "file": _STR,
            "line": {"type": "integer", "minimum": 0},
        },
        "foxglove.Log",
    ),
}
TOPIC_SCHEMAS = {TOPIC_SCENE: "foxglove.SceneUpdate", TOPIC_TF: "foxglove.FrameTransform", TOPIC_LOG: "foxglove.Log"}


def stamp(ns: int) -> dict:
    """Foxglove time {sec, nsec} of an absolute time in integer nanoseconds."""
    sec, nsec = divmod(int(ns), 1_000_000_000)
    return {"sec": sec, "nsec": nsec}


def _vec(p) -> dict:
    return {"x": float(p[0]), "y": float(p[1]), "z": float(p[2])}


def _pose(p=(0.0, 0.0, 0.0)) -> dict:
    return {"position": _vec(p), "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}


def _entity(ns: int, frame: str, ident: str, *, cubes=(), triangles=(), locked: bool = False, meta=None) -> dict:
    return {
        "timestamp": stamp(ns),
        "frame_id": frame,
        "id": ident,
        "lifetime": {"sec": 0, "nsec": 0},
        "frame_locked": locked,
        "metadata": [{"key": k, "value": str(v)} for k, v in (meta or {}).items()],
        "cubes": list(cubes),
        "triangles": list(triangles),
    }


def wheelset_groups(contacts) -> list[tuple[str, float, list[int]]]:
    """The wheelsets of a pass from its contact list, in order of first appearance (the order
    of their blocks in ``q``): ``(name, offset_m, contact indices)``. ``contacts`` holds
    :class:`~corrugation.dynamics.result.ContactInfo` or ``/pass/info`` contact entries; an
    entry without ``wheelset`` / ``offset_m`` (a recording before multi-wheelset passes)
    belongs to the wheelset ``""`` at offset 0."""
    groups: dict[str, tuple[float, list[int]]] = {}
    for j, c in enumerate(contacts):
        if isinstance(c, dict):
            name, offset = c.get("wheelset") or "", c.get("offset_m") or 0.0
        else:
            name, offset = getattr(c, "wheelset", "") or "", getattr(c, "offset_m", 0.0) or 0.0
        groups.setdefault(str(name), (float(offset), []))[1].append(j)
    return [(name, off, idx) for name, (off, idx) in groups.items()]


def wheelset_frames(info) -> list[tuple[str, float, float]]:
    """(frame id, offset_m behind the leading wheelset, contact point x in wheelset axes) per
    wheelset: the single frame ``wheelset`` for a one-wheelset pass, else ``wheelset.<name>``."""
    groups = wheelset_groups(info.contacts)
    if not groups:
        return [(FRAME_WHEELSET, 0.0, 0.0)]
    many = len(groups) > 1
    return [
        (f"{FRAME_WHEELSET}.{name}" if many else FRAME_WHEELSET, off, float(info.contacts[idx[0]].wheel_point_m[0]))
        for name, off, idx in groups
    ]


def scene_update(info, ns: int) -> dict:
    """The static scene at the start: one rail head per rail (along the whole run of every
    wheelset) and, if the pass has geometry, the undeformed wheelset surface in each wheelset's
    frame (entity ``wheelset``, or ``wheelset.<name>`` per wheelset of a bogie or train)."""
    entities = []
    frames = wheelset_frames(info)
    back = max(off for _f, off, _cx in frames)  # the last wheelset starts this far behind x0
    x0 = float(info.x0_m) - back
    x1 = float(info.x0_m) + float(info.speed_m_s) * float(info.duration_s)
    length = abs(x1 - x0) + 2 * RAIL_MARGIN_M
    rails: dict[str, tuple[float, float]] = {}
    for c in info.contacts:
        rails.setdefault(c.rail, (float(c.wheel_point_m[1]), float(c.wheel_point_m[2])))
    cubes = [
        {
            "pose": _pose((0.5 * (x0 + x1), y, z - 0.5 * RAIL_HEAD_HEIGHT_M)),
            "size": _vec((length, RAIL_HEAD_WIDTH_M, RAIL_HEAD_HEIGHT_M)),
            "color": {"r": 0.55, "g": 0.5, "b": 0.45, "a": 1.0},
        }
        for y, z in rails.values()
    ]
    entities.append(_entity(ns, FRAME_TRACK, "rails", cubes=cubes, meta={"rails": ",".join(rails)}))
    g = info.geometry
    if g is not None:
        v = np.asarray(g.vertices, dtype=float)
        tri = {
            "pose": _pose(),
            "points": [_vec(p) for p in np.round(v, 6)],
            "color": {"r": 0.6, "g": 0.6, "b": 0.68, "a": 1.0},
            "colors": [],
            "indices": np.asarray(g.faces, dtype=np.int64).reshape(-1).tolist(),
        }
        for frame, off, _cx in frames:
            meta = {"scenario": info.scenario} if len(frames) == 1 else {"scenario": info.scenario, "offset_m": off}
            entities.append(_entity(ns, frame, frame, triangles=[tri], locked=True, meta=meta))
    return {"deletions": [], "entities": entities}


def frame_transform(
    ns: int, x_m: float, t_s: float, spin_rad_s: float, contact_x_m: float = 0.0, frame: str = FRAME_WHEELSET
) -> dict:
    """Pose of a wheelset ``frame`` in ``track`` at time ``t_s`` [s]: translation to its
    contact position ``x_m`` [m] (minus the contact point's x in wheelset axes) and rotation
    by Ω·t about +y (quaternion (0, sin θ/2, 0, cos θ/2))."""
    x = float(x_m) - float(contact_x_m) if math.isfinite(float(x_m)) else 0.0
    half = 0.5 * float(spin_rad_s) * float(t_s)
    return {
        "timestamp": stamp(ns),
        "parent_frame_id": FRAME_TRACK,
        "child_frame_id": frame,
        "translation": {"x": x, "y": 0.0, "z": 0.0},
        "rotation": {"x": 0.0, "y": math.sin(half), "z": 0.0, "w": math.cos(half)},
    }


def log(ns: int, level: int, message: str, name: str = "corrugation.pass") -> dict:
    """A foxglove.Log message (``level``: LOG_INFO, LOG_WARNING, LOG_ERROR)."""
    return {"timestamp": stamp(ns), "level": int(level), "message": str(message), "name": name, "file": "", "line": 0}
