"""MCAP recording of a coupled pass, as a :class:`~corrugation.dynamics.result.PassObserver`.

One file per pass, JSON-encoded messages with JSON schemas (``jsonschema`` schema encoding),
so Foxglove opens it and plots any field without a custom decoder. Topics and schemas are
documented in ``docs/recording.md``; :data:`SCHEMAS` is the single source for both.

The file is streamed to a temporary file beside the target and moved onto it only by
``on_end`` (atomic: a reader never sees a partial recording). If the pass fails, call
:meth:`McapRecorder.abort` (or use the recorder as a context manager): the temporary file
is closed and removed, and the target is left untouched.

Units: SI throughout (s, m, N, N·m, rad/s). Message ``log_time`` / ``publish_time`` are
absolute times in integer nanoseconds since the Unix epoch: the wall-clock start of the
recording (``start_time_ns``, also in ``/pass/info`` and in the ``corrugation.pass`` metadata
record) plus the sample time ``t_s``, so a viewer shows when the pass ran; the message
fields keep ``t_s`` relative to the start of the pass. Non-finite floats (NaN, ±inf) are written as
JSON ``null`` because JSON has no NaN; readers map ``null`` back to NaN.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import numpy as np

from ..dynamics.result import PassInfo, PassResult
from . import foxglove_scene as fox
from .mcap_schemas import CONTACT_SCALARS, CONTACT_VECTORS, SCHEMAS, TOPIC_SCHEMAS, schema_for_topic  # noqa: F401

PROFILE = "corrugation-pass"
FORMAT_VERSION = 2  # 2: log times anchored to the wall-clock start; Foxglove topics


# Mode shapes dominate the geometry message (k vertices × 3 × n modes); beyond this many
# numbers only the lowest modes that fit are written (``n_modes`` in the message says how many).
MAX_GEOMETRY_VALUES = 3_000_000


def to_ns(t_s: float) -> int:
    """Sample time [s] → MCAP log time [ns] (non-negative integer)."""
    ns = int(round(float(t_s) * 1e9))
    if ns < 0:
        raise ValueError(f"t_s = {t_s} s: MCAP log times must be ≥ 0")
    return ns


def jsonable(x: Any) -> Any:
    """Plain-JSON form of numpy scalars/arrays and nested containers; non-finite → None."""
    if isinstance(x, np.ndarray):
        if x.dtype.kind in "fc":
            if np.all(np.isfinite(x)):
                return x.tolist()
            return jsonable(x.tolist())
        return x.tolist()
    if isinstance(x, (float, np.floating)):
        x = float(x)
        return x if math.isfinite(x) else None
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if x is None or isinstance(x, str):
        return x
    if isinstance(x, Path):
        return str(x)
    return str(x)  # a label for anything else (e.g. enums in ``extra``), never a crash


def _round_sig(a: np.ndarray, digits: int = 7) -> list:
    """Round to ``digits`` significant digits relative to the array's largest magnitude —
    geometry is for display, and short decimals keep the JSON several times smaller."""
    a = np.asarray(a, dtype=float)
    m = float(np.max(np.abs(a[np.isfinite(a)]), initial=0.0))
    if m == 0.0:
        return jsonable(a)
    decimals = digits - 1 - int(math.floor(math.log10(m)))
    return jsonable(np.round(a, decimals))


def _dumps(obj: Any) -> bytes:
    # allow_nan=False: a NaN that slipped through jsonable() is a bug, not invalid JSON on disk
    return json.dumps(obj, allow_nan=False, separators=(",", ":")).encode("utf-8")


class McapRecorder:
    """Record a pass to ``path`` (``.mcap``). Observer protocol: ``on_start`` → ``on_samples``* →
    ``on_end``; on failure ``abort()``. ``chunk_size`` [bytes] and ``compression``
    ("zstd", "lz4" or "none") are passed to the MCAP writer. ``start_time_ns`` [ns since the
    Unix epoch] anchors the log times; default: the wall clock when ``on_start`` is called."""

    def __init__(
        self,
        path: str | os.PathLike,
        *,
        compression: str = "zstd",
        chunk_size: int = 1 << 20,
        start_time_ns: int | None = None,
    ):
        self.path = Path(path)
        self._start_arg = start_time_ns
        self.start_time_ns = 0
        self._lost: set[str] = set()
        self._compression = compression
        self._chunk_size = chunk_size
        self._tmp: Path | None = None
        self._fh = None
        self._writer = None
        self._channels: dict[str, int] = {}
        self._schema_ids: dict[str, int] = {}
        self._info: PassInfo | None = None
        self._n_samples = 0
        self._t_last: float | None = None
        self._seq = 0

    # ---- context manager: abort on exception or if on_end was never reached -------------
    def __enter__(self) -> McapRecorder:
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if self._writer is not None:
            self.abort()

    @property
    def is_open(self) -> bool:
        return self._writer is not None

    # ---- observer protocol --------------------------------------------------------------
    def on_start(self, info: PassInfo) -> None:
        from mcap.writer import CompressionType, Writer

        if self._writer is not None:
            raise RuntimeError("McapRecorder.on_start called twice")
        comp = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}[
            self._compression
        ]
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{self.path.name}.", suffix=".partial", dir=self.path.parent)
        self._tmp = Path(tmp)
        self._fh = os.fdopen(fd, "wb")
        try:
            self._writer = Writer(self._fh, chunk_size=self._chunk_size, compression=comp)
            self._writer.start(profile=PROFILE, library="corrugation")
            self._info = info
            self.start_time_ns = int(time.time_ns() if self._start_arg is None else self._start_arg)
            start_utc = datetime.fromtimestamp(self.start_time_ns / 1e9, tz=timezone.utc).isoformat()
            self._writer.add_metadata(
                "corrugation.pass",
                {
                    "start_time_ns": str(self.start_time_ns),
                    "start_time_utc": start_utc,
                    "scenario": str(info.scenario),
                    "format_version": str(FORMAT_VERSION),
                },
            )
            t0 = 0
            self._write("/pass/info", {**self._info_msg(info), "start_time_ns": self.start_time_ns}, t0)
            if info.geometry is not None:
                self._write("/pass/geometry", self._geometry_msg(info), t0)
            self._write(fox.TOPIC_SCENE, fox.scene_update(info, self.start_time_ns), t0)
            self._write(
                fox.TOPIC_LOG,
                fox.log(
                    self.start_time_ns,
                    fox.LOG_INFO,
                    (
                        f"pass {info.scenario!r} started at {start_utc}: {info.speed_m_s:g} m/s, "
                        f"{info.duration_s:g} s simulated, {len(info.contacts)} contacts"
                    ),
                ),
                t0,
            )
        except BaseException:
            self.abort()
            raise

    def on_samples(self, chunk: dict[str, np.ndarray]) -> None:
        if self._writer is None:
            raise RuntimeError("McapRecorder.on_samples before on_start")
        try:
            self._write_samples(chunk)
        except BaseException:
            self.abort()
            raise

    def on_end(self, result: PassResult) -> None:
        if self._writer is None:
            raise RuntimeError("McapRecorder.on_end before on_start")
        try:
            t_end = self._t_last if self._t_last is not None else 0.0
            ns_end = to_ns(t_end)
            for rail, msg in self._wear_msgs(result).items():
                self._write(f"/wear/{rail}", msg, ns_end)
            self._write(
                "/pass/end",
                {"n_samples": self._n_samples, "t_end_s": jsonable(t_end), "wall_time_s": float(result.wall_time_s)},
                ns_end,
            )
            self._write(
                fox.TOPIC_LOG,
                fox.log(
                    self.start_time_ns + ns_end,
                    fox.LOG_INFO,
                    (
                        f"pass ended: {self._n_samples} samples to t = {t_end:g} s, "
                        f"{float(result.wall_time_s):.2f} s wall time"
                    ),
                ),
                ns_end,
            )
            self._writer.finish()
            self._fh.close()
            # the stream was written to a temporary file beside the target: one rename puts it in place
            os.replace(self._tmp, self.path)
        except BaseException:
            self.abort()
            raise
        self._writer = self._fh = self._tmp = None

    def abort(self) -> None:
        """Close and delete the temporary file (the target path is left as it was)."""
        fh, tmp = self._fh, self._tmp
        self._writer = self._fh = self._tmp = None
        if fh is not None:
            try:
                fh.close()
            except OSError:
                pass
        if tmp is not None:
            tmp.unlink(missing_ok=True)

    # ---- messages -----------------------------------------------------------------------
    def _channel(self, topic: str) -> int:
        ch = self._channels.get(topic)
        if ch is None:
            schema_name = schema_for_topic(topic)
            sid = self._schema_ids.get(schema_name)
            if sid is None:
                sid = self._writer.register_schema(
                    name=schema_name, encoding="jsonschema", data=_dumps(SCHEMAS[schema_name])
                )
                self._schema_ids[schema_name] = sid
            ch = self._writer.register_channel(topic=topic, message_encoding="json", schema_id=sid)
            self._channels[topic] = ch
        return ch

    def _write(self, topic: str, msg: dict, t_ns: int) -> None:
        """Write ``msg`` at pass time ``t_ns`` [ns from the start]; log time = start + t_ns."""
        log_time_ns = self.start_time_ns + t_ns
        self._writer.add_message(
            channel_id=self._channel(topic),
            log_time=log_time_ns,
            publish_time=log_time_ns,
            data=_dumps(msg),
            sequence=self._seq,
        )
        self._seq += 1

    @staticmethod
    def _info_msg(info: PassInfo) -> dict:
        return {
            "format_version": FORMAT_VERSION,
            "scenario": str(info.scenario),
            "speed_m_s": float(info.speed_m_s),
            "spin_rad_s": float(info.spin_rad_s),
            "dt_s": float(info.dt_s),
            "sample_every": int(info.sample_every),
            "duration_s": float(info.duration_s),
            "x0_m": float(info.x0_m),
            "contacts": [_contact_entry(c) for c in info.contacts],
            "n_wheelset_modes": int(info.n_wheelset_modes),
            "wheelset_mode_f_hz": jsonable(np.asarray(info.wheelset_mode_f_hz, dtype=float)),
            "has_geometry": info.geometry is not None,
            "extra": jsonable(dict(info.extra)),
        }

    @staticmethod
    def _geometry_msg(info: PassInfo) -> dict:
        g = info.geometry
        vertices = np.asarray(g.vertices, dtype=float)
        shapes = np.asarray(g.mode_shapes, dtype=float)
        if shapes.ndim == 2:  # (k, 3) for a single mode
            shapes = shapes[:, :, None]
        per_mode = vertices.shape[0] * 3
        n_modes = min(shapes.shape[2], max(0, MAX_GEOMETRY_VALUES // max(per_mode, 1)))
        # vertex-major layout [k][3][n] mirrors WheelsetGeometry.mode_shapes (u = Φ @ q)
        return {
            "vertices": _round_sig(vertices),
            "faces": np.asarray(g.faces, dtype=np.int64).tolist(),
            "n_modes": int(n_modes),
            "mode_shapes": _round_sig(shapes[:, :, :n_modes]),
        }

    def _write_samples(self, chunk: dict[str, np.ndarray]) -> None:
        missing = [k for k in ("t_s", "normal_force_n") if k not in chunk]
        if missing:
            raise KeyError(f"on_samples chunk lacks {missing} (has {sorted(chunk)})")
        t = np.asarray(chunk["t_s"], dtype=float).reshape(-1)
        n = t.shape[0]
        if n == 0:
            return
        x = np.asarray(chunk["x_m"], dtype=float).reshape(n) if "x_m" in chunk else np.full(n, np.nan)
        names = [c.name for c in self._info.contacts]
        per = {k: np.asarray(chunk[k], dtype=float) for k in CONTACT_SCALARS + CONTACT_VECTORS if k in chunk}
        # .tolist() once per field (fast), then index plain lists in the message loop
        lists = {k: jsonable(v) for k, v in per.items()}
        t_l, x_l = t.tolist(), jsonable(x)
        q = jsonable(np.asarray(chunk["q"], dtype=float).reshape(n, -1)) if "q" in chunk else None
        dom = (
            jsonable(np.asarray(chunk["spin_perturbation_rad_s"], dtype=float).reshape(n))
            if "spin_perturbation_rad_s" in chunk
            else None
        )
        info = self._info
        # each contact's own track position: x_m is the leading wheelset's, a trailing one's is x_m − offset_m
        offsets = [float(c.offset_m or 0.0) for c in info.contacts]
        x_c = {0.0: x_l, **{d: jsonable(x - d) for d in set(offsets) if d != 0.0}}
        frames = fox.wheelset_frames(info)
        for i in range(n):
            ns = to_ns(t_l[i])
            for j, name in enumerate(names):
                msg = {"t_s": t_l[i], "x_m": x_c[offsets[j]][i]}
                for k, v in lists.items():
                    msg[k] = v[i][j]
                self._write(f"/contact/{name}", msg, ns)
                self._log_contact_loss(name, msg.get("normal_force_n"), t_l[i], ns)
            for frame, offset, cx in frames:
                xi = x_c[offset][i]
                self._write(
                    fox.TOPIC_TF,
                    fox.frame_transform(
                        self.start_time_ns + ns, xi if xi is not None else math.nan, t_l[i], info.spin_rad_s, cx, frame
                    ),
                    ns,
                )
            if q is not None or dom is not None:
                msg = {"t_s": t_l[i]}
                if q is not None:
                    msg["q"] = q[i]
                if dom is not None:
                    msg["spin_perturbation_rad_s"] = dom[i]
                self._write("/wheelset/modal", msg, ns)
        self._n_samples += n
        self._t_last = t_l[-1]

    def _log_contact_loss(self, name: str, normal_n, t_s: float, ns: int) -> None:
        """A warning on /foxglove/log the first time a contact opens (N ≤ 0) or N is not finite."""
        if name in self._lost or (normal_n is not None and normal_n > 0.0):
            return
        self._lost.add(name)
        what = "loss of contact (N = 0)" if normal_n is not None else "non-finite normal force"
        self._write(
            fox.TOPIC_LOG,
            fox.log(self.start_time_ns + ns, fox.LOG_WARNING, f"contact {name!r}: {what} at t = {t_s:g} s"),
            ns,
        )

    def _wear_msgs(self, result: PassResult) -> dict[str, dict]:
        """One message per rail; contacts on the same rail add their wear depths."""
        s = np.asarray(result.wear_s_m, dtype=float)
        depth = np.asarray(result.wear_depth_m, dtype=float)
        if s.size == 0 or depth.size == 0:
            return {}
        depth = depth.reshape(-1, s.size)
        out: dict[str, dict] = {}
        sums: dict[str, np.ndarray] = {}
        for j, c in enumerate(self._info.contacts[: depth.shape[0]]):
            sums[c.rail] = sums.get(c.rail, 0.0) + depth[j]
            out.setdefault(c.rail, {"rail": c.rail, "contacts": []})["contacts"].append(c.name)
        for rail, msg in out.items():
            msg["s_m"] = jsonable(s)
            msg["wear_depth_m"] = jsonable(sums[rail])
        return out


def _contact_entry(c) -> dict:
    """A ``/pass/info`` contact; ``wheelset`` / ``offset_m`` only for a pass that names its
    wheelsets, so single-wheelset recordings keep their layout (readers default them to "", 0)."""
    out = {"name": c.name, "rail": c.rail, "wheel_point_m": jsonable(list(c.wheel_point_m))}
    if c.wheelset or c.offset_m:
        out["wheelset"] = str(c.wheelset)
        out["offset_m"] = float(c.offset_m)
    return out


_SAMPLE_FIELDS = ("t_s", "x_m") + CONTACT_SCALARS + CONTACT_VECTORS + ("q", "spin_perturbation_rad_s")


def result_chunk(result: PassResult, start: int = 0, stop: int | None = None) -> dict[str, np.ndarray]:
    """Samples ``start:stop`` of a finished result, in the form ``on_samples`` receives."""
    return {k: getattr(result, k)[start:stop] for k in _SAMPLE_FIELDS if getattr(result, k) is not None}


def write_pass_mcap(result: PassResult, path: str | os.PathLike, *, chunk_samples: int = 4096, **kw) -> Path:
    """Record a finished :class:`PassResult` to ``path`` (as the observer would have, live)."""
    rec = McapRecorder(path, **kw)
    with rec:
        rec.on_start(result.info)
        n = len(result.t_s)
        for a in range(0, n, chunk_samples):
            rec.on_samples(result_chunk(result, a, a + chunk_samples))
        rec.on_end(result)
    return Path(path)
