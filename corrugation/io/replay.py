"""Replay a pass recording (MCAP, see ``docs/recording.md``) into a Rerun ``.rrd`` file.

Reading (:func:`read_pass_mcap`) turns the JSON messages back into arrays; writing
(:func:`replay_to_rrd`) logs them with ``rerun-sdk`` column-wise (``send_columns``), into a
file sink only — no viewer, no network. Entity paths (all on the timeline ``time`` [s]):

- ``/world`` — track axes (x forward, y left, z up), metres; static view coordinates.
- ``/world/wheelset`` — Mesh3D, vertices + amplify·(mode_shapes @ q) (if geometry recorded).
- ``/world/orbit/<contact>/point`` — Points3D, wheel contact point = nominal point +
  amplify·wheel displacement, one per sample (the default view shows all history: a trail).
- ``/world/orbit/<contact>/trail`` — LineStrips3D, the growing orbit (rows decimated to a budget).
- ``/world/rail/<contact>/point`` — Points3D, rail head under the contact, same amplification.
- ``/forces/<contact>/{normal_force_n,fx_n,fy_n,mz_nm}`` — Scalars [N, N·m].
- ``/creepage/<contact>/{xi,eta,phi_1_m}`` — Scalars [-, -, 1/m].
- ``/roughness/<contact>`` — Scalars [m].
- ``/displacement/<contact>/{wheel,rail}_{x,y,z}_m`` — Scalars [m] (not amplified).
- ``/displacement/<contact>/lateral_shift_m`` — Scalars [m]: the wheel's contact point across its rail
  from the steady state, what the contact geometry follows (recordings since the geometry follows).
- ``/wheelset/spin_perturbation_rad_s`` — Scalars [rad/s].
- ``/wear/<rail>`` — static BarChart of wear depth [m] along s [m].

A pass with several wheelsets (a bogie, a train: contacts ``ws1.left``, ``ws1.right``,
``ws2.left`` …, each with its ``wheelset`` and ``offset_m`` in ``/pass/info``) draws every
wheelset in axes riding with the leading one (a wheelset at track position x_m − offset_m sits
at x = −offset_m; the one-wheelset view above is the case offset 0):

- ``/world/wheelsets/<ws>`` — static Transform3D, translation (−offset_m, 0, 0).
- ``/world/wheelsets/<ws>/mesh`` — Mesh3D deformed by the wheelset's own block of ``q``.
- ``/world/wheelsets/<ws>/orbit/<point>/{point,trail}``, ``/world/wheelsets/<ws>/rail/<point>/point``
  — as above, ``<point>`` the contact name without the ``<ws>.`` prefix (``left``).
- ``/wheelsets/<ws>/x_m`` — Scalars, the wheelset's contact position along the track [m].
- the series ``/forces``, ``/creepage``, ``/roughness``, ``/displacement`` per full contact name
  (``/forces/ws1.left/normal_force_n``); ``/wheelset/spin_perturbation_rad_s`` is the leading wheelset's.
"""

from __future__ import annotations

import json
import math
import os
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import CorrugationError
from ..fileio import atomic_write
from .mcap_recorder import CONTACT_SCALARS, CONTACT_VECTORS
from .mcap_schemas import wheelset_groups

MCAP_MAGIC = b"\x89MCAP0\r\n"

# Size budgets of the .rrd (numbers of 3-D points, 12 bytes each): the growing trail costs
# O(rows × length) per contact and the deformed mesh O(frames × vertices); beyond these, rows
# are decimated further (orbit points and all series stay at the full sample rate). With the
# 0.2 s example pass (2000 samples, a 3768-vertex mesh) this gives 53 mesh frames, 50 trail
# rows per contact and a file of a few MB instead of ~48 MB.
TRAIL_POINT_BUDGET = 50_000
MESH_VERTEX_BUDGET = 200_000


@dataclass
class ContactSeries:
    """Time histories of one contact, read back from ``/contact/<name>`` (NaN where null)."""

    name: str
    t_s: np.ndarray
    x_m: np.ndarray
    scalars: dict[str, np.ndarray] = field(default_factory=dict)  # CONTACT_SCALARS present
    vectors: dict[str, np.ndarray] = field(default_factory=dict)  # (n, 3) CONTACT_VECTORS present


@dataclass
class PassRecording:
    """Content of a pass MCAP: the raw info/geometry/wear messages and arrays per contact."""

    path: Path
    info: dict
    contacts: dict[str, ContactSeries]
    modal_t_s: np.ndarray
    q: np.ndarray  # (n, n_modes), empty if not recorded
    spin_perturbation_rad_s: np.ndarray
    geometry: dict | None = None  # vertices (k,3), faces (f,3), mode_shapes (k,3,m) arrays
    wear: dict[str, dict] = field(default_factory=dict)  # rail -> {"s_m", "wear_depth_m", "contacts"}
    end: dict | None = None
    topics: dict[str, int] = field(default_factory=dict)  # topic -> message count


def _arr(v, shape_tail=()) -> np.ndarray:
    # None (non-finite on write) -> NaN; numpy does this for dtype=float
    a = np.array(v, dtype=float)
    return a.reshape((-1,) + shape_tail) if shape_tail else a


def read_pass_mcap(path: str | os.PathLike) -> PassRecording:
    """Read a pass recording; raises :class:`CorrugationError` for a missing file, a file that
    is not MCAP, or an MCAP that is not a corrugation pass recording."""
    from mcap.exceptions import McapError
    from mcap.reader import make_reader

    path = Path(path)
    if not path.is_file():
        raise CorrugationError(f"{path}: no such recording file (expected a pass .mcap)")
    with open(path, "rb") as fh:
        magic = fh.read(len(MCAP_MAGIC))
    if magic != MCAP_MAGIC:
        raise CorrugationError(
            f"{path}: not an MCAP file (it does not start with the MCAP magic bytes); "
            "expected a pass recording written by `corrugation pass`"
        )
    raw: dict[str, list] = {}
    topics: dict[str, int] = {}
    try:
        with open(path, "rb") as fh:
            reader = make_reader(fh)
            for _schema, channel, message in reader.iter_messages(log_time_order=True):
                if channel.message_encoding != "json":
                    continue
                topics[channel.topic] = topics.get(channel.topic, 0) + 1
                raw.setdefault(channel.topic, []).append(json.loads(message.data))
    except (McapError, EOFError, ValueError, OSError, struct.error) as exc:
        raise CorrugationError(
            f"{path}: corrupt or truncated MCAP file ({type(exc).__name__}: {exc}); "
            "the recorder only renames complete files into place, so it was cut or altered later"
        ) from None
    if "/pass/info" not in raw:
        raise CorrugationError(f"{path}: MCAP file without a /pass/info message — not a corrugation pass recording")
    info = raw["/pass/info"][0]

    contacts = {}
    for c in info.get("contacts", []):
        msgs = raw.get(f"/contact/{c['name']}", [])
        cs = ContactSeries(c["name"], _arr([m["t_s"] for m in msgs]), _arr([m.get("x_m") for m in msgs]))
        for k in CONTACT_SCALARS:
            if msgs and k in msgs[0]:
                cs.scalars[k] = _arr([m.get(k) for m in msgs])
        for k in CONTACT_VECTORS:
            if msgs and k in msgs[0]:
                cs.vectors[k] = _arr([m.get(k) for m in msgs], (3,))
        contacts[c["name"]] = cs

    modal = raw.get("/wheelset/modal", [])
    q = _arr([m["q"] for m in modal]) if modal and "q" in modal[0] else np.zeros((len(modal), 0))
    dom = (
        _arr([m.get("spin_perturbation_rad_s") for m in modal])
        if modal and "spin_perturbation_rad_s" in modal[0]
        else np.zeros(0)
    )

    geometry = None
    if raw.get("/pass/geometry"):
        g = raw["/pass/geometry"][0]
        v = _arr(g["vertices"], (3,))
        shapes = np.array(g["mode_shapes"], dtype=float).reshape(v.shape[0], 3, int(g["n_modes"]))
        geometry = {"vertices": v, "faces": np.array(g["faces"], dtype=np.int64).reshape(-1, 3), "mode_shapes": shapes}
    wear = {}
    for topic, msgs in raw.items():
        if topic.startswith("/wear/"):
            m = msgs[-1]
            wear[m.get("rail", topic[len("/wear/") :])] = {
                "s_m": _arr(m["s_m"]),
                "wear_depth_m": _arr(m["wear_depth_m"]),
                "contacts": m.get("contacts", []),
            }
    end = raw["/pass/end"][-1] if raw.get("/pass/end") else None
    return PassRecording(path, info, contacts, _arr([m["t_s"] for m in modal]), q, dom, geometry, wear, end, topics)


def _decimate(n: int, every: int, budget_rows: int | None = None) -> np.ndarray:
    """Indices 0, every, 2·every, ... (and the last sample), thinned to ``budget_rows``."""
    step = max(1, int(every))
    if budget_rows is not None and budget_rows > 0:
        step = max(step, int(math.ceil(n / budget_rows)))
    idx = np.arange(0, n, step)
    if n and idx[-1] != n - 1:
        idx = np.append(idx, n - 1)
    return idx


def _blueprint():
    import rerun as rr
    import rerun.blueprint as rrb

    # all history up to the cursor: the per-sample orbit points accumulate into a trail
    history = rr.VisibleTimeRange(
        "time", start=rr.TimeRangeBoundary.infinite(), end=rr.TimeRangeBoundary.cursor_relative()
    )
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(origin="/world", name="orbits & wheelset", time_ranges=[history]),
            rrb.Vertical(
                rrb.TimeSeriesView(origin="/forces", name="contact forces"),
                rrb.TimeSeriesView(origin="/creepage", name="creepages"),
                rrb.TimeSeriesView(origin="/roughness", name="roughness under each wheel"),
            ),
        ),
        collapse_panels=True,
    )


def replay_to_rrd(
    mcap_path: str | os.PathLike,
    rrd_path: str | os.PathLike | None = None,
    *,
    amplify: float = 1e4,
    every: int = 1,
    blueprint: bool = True,
) -> Path:
    """Write a Rerun recording of the pass recorded in ``mcap_path``.

    ``rrd_path`` defaults to ``mcap_path`` with suffix ``.rrd``; ``amplify`` [-] scales the
    wheel/rail displacements and the wheelset deformation in the 3-D view (forces and the
    ``/displacement`` series are not scaled); ``every`` logs one sample in ``every``. The file
    is written atomically. Returns the .rrd path."""
    if not (math.isfinite(amplify)):
        raise CorrugationError(f"--amplify {amplify}: expected a finite number")
    if int(every) < 1:
        raise CorrugationError(f"--every {every}: expected an integer ≥ 1")
    rec_data = read_pass_mcap(mcap_path)
    out = Path(rrd_path) if rrd_path is not None else Path(mcap_path).with_suffix(".rrd")
    atomic_write(out, lambda p: _write_rrd(rec_data, p, float(amplify), int(every), blueprint))
    return out


def _write_rrd(data: PassRecording, path: Path, amplify: float, every: int, blueprint: bool) -> None:
    import rerun as rr

    info = data.info
    rec = rr.RecordingStream("corrugation", recording_id=f"pass:{data.path.name}", send_properties=True)
    try:
        rec.save(str(path), default_blueprint=_blueprint() if blueprint else None)
        rec.send_recording_name(f"{info.get('scenario', 'pass')} ({data.path.name})")
        rec.send_property(
            "pass",
            rr.AnyValues(
                scenario=str(info.get("scenario", "")),
                speed_m_s=float(info.get("speed_m_s", 0.0)),
                spin_rad_s=float(info.get("spin_rad_s", 0.0)),
                dt_s=float(info.get("dt_s", 0.0)),
                amplify=amplify,
                every=every,
            ),
        )
        rec.log("/world", rr.ViewCoordinates.FLU, static=True)
        contacts = info.get("contacts", [])
        groups = wheelset_groups(contacts)
        if len(groups) <= 1:  # one wheelset: the original layout
            for c in contacts:
                _log_contact(rec, data.contacts[c["name"]], np.array(c["wheel_point_m"], dtype=float), amplify, every)
            _log_wheelset(rec, data, amplify, every)
        else:
            _log_wheelsets(rec, data, groups, amplify, every)
        if data.spin_perturbation_rad_s.size:
            idx = _decimate(data.modal_t_s.size, every)
            _scalars(rec, "/wheelset/spin_perturbation_rad_s", data.modal_t_s[idx], data.spin_perturbation_rad_s[idx])
        for rail, w in data.wear.items():
            rec.log(
                f"/wear/{rr.escape_entity_path_part(rail)}",
                rr.BarChart(w["wear_depth_m"], abscissa=w["s_m"]),
                static=True,
            )
        rec.flush()
    finally:
        rec.disconnect()  # closes the file sink (footer written) before the rename


def _time(t):
    import rerun as rr

    return [rr.TimeColumn("time", duration=np.asarray(t, dtype=float))]


def _scalars(rec, entity: str, t, y) -> None:
    import rerun as rr

    rec.send_columns(entity, indexes=_time(t), columns=rr.Scalars.columns(scalars=np.asarray(y, dtype=float)))


def _log_wheelsets(rec, data: PassRecording, groups, amplify: float, every: int) -> None:
    """Every wheelset of a bogie or train under ``/world/wheelsets/<ws>``, at x = −offset_m."""
    import rerun as rr

    contacts = data.info["contacts"]
    n_ws = len(groups)
    n_cols = data.q.shape[1] if data.q.ndim == 2 else 0
    n_modes = int(data.info.get("n_wheelset_modes", 0) or 0)
    if n_modes * n_ws != n_cols:  # q holds the wheelsets' blocks side by side, whatever the header says
        n_modes = n_cols // n_ws
    for k, (ws, offset, idx) in enumerate(groups):
        part = rr.escape_entity_path_part(ws)
        base = f"/world/wheelsets/{part}"
        rec.log(base, rr.Transform3D(translation=[-offset if offset else 0.0, 0.0, 0.0]), static=True)
        for j in idx:
            c = contacts[j]
            local = c["name"][len(ws) + 1 :] if c["name"].startswith(f"{ws}.") else c["name"]
            cs = data.contacts[c["name"]]
            point = np.array(c["wheel_point_m"], dtype=float)
            _log_contact(rec, cs, point, amplify, every, world=base, local=local, share=n_ws)
        first = data.contacts[contacts[idx[0]]["name"]]
        if first.t_s.size:
            rows = _decimate(first.t_s.size, every)
            _scalars(rec, f"/wheelsets/{part}/x_m", first.t_s[rows], first.x_m[rows])
        cols = slice(k * n_modes, (k + 1) * n_modes)
        _log_wheelset(rec, data, amplify, every, entity=f"{base}/mesh", q_cols=cols, share=n_ws)


def _log_contact(
    rec,
    cs: ContactSeries,
    point: np.ndarray,
    amplify: float,
    every: int,
    *,
    world: str = "/world",
    local: str | None = None,
    share: int = 1,
) -> None:
    """One contact's series (under its full name) and its orbit / rail points under
    ``<world>/orbit/<local>`` and ``<world>/rail/<local>``; ``share`` wheelsets split the trail budget."""
    import rerun as rr

    n = cs.t_s.size
    if n == 0:
        return
    name = rr.escape_entity_path_part(cs.name)  # a name with "/" or spaces stays one path part
    where = rr.escape_entity_path_part(cs.name if local is None else local)
    idx = _decimate(n, every)
    t = cs.t_s[idx]
    for k, y in cs.scalars.items():
        if k == "roughness_m":
            _scalars(rec, f"/roughness/{name}", t, y[idx])
        elif k == "lateral_shift_m":  # the contact point across the rail (what the geometry follows)
            _scalars(rec, f"/displacement/{name}/lateral_shift_m", t, y[idx])
        else:
            group = "creepage" if k in ("xi", "eta", "phi_1_m") else "forces"
            _scalars(rec, f"/{group}/{name}/{k}", t, y[idx])
    for k, v in cs.vectors.items():
        who = k.split("_")[0]  # wheel / rail
        for a, axis in enumerate("xyz"):
            _scalars(rec, f"/displacement/{name}/{who}_{axis}_m", t, v[idx, a])
    if "wheel_disp_m" in cs.vectors:
        pts = point + amplify * np.nan_to_num(cs.vectors["wheel_disp_m"][idx])
        rec.send_columns(
            f"{world}/orbit/{where}/point",
            indexes=_time(t),
            columns=rr.Points3D.columns(positions=pts).partition([1] * len(idx)),
        )
        rec.log(f"{world}/orbit/{where}/point", rr.Points3D.from_fields(radii=[-3.0]), static=True)  # 3 ui px
        _log_trail(rec, f"{world}/orbit/{where}/trail", t, pts, budget=TRAIL_POINT_BUDGET // max(share, 1))
    if "rail_disp_m" in cs.vectors:
        pts = point + amplify * np.nan_to_num(cs.vectors["rail_disp_m"][idx])
        rec.send_columns(
            f"{world}/rail/{where}/point",
            indexes=_time(t),
            columns=rr.Points3D.columns(positions=pts).partition([1] * len(idx)),
        )


def _log_trail(rec, entity: str, t: np.ndarray, pts: np.ndarray, budget: int = TRAIL_POINT_BUDGET) -> None:
    """Growing LineStrips3D: row i holds points 0..i (of a row subset fitting ``budget`` points)."""
    import rerun as rr

    n = len(t)
    # rows × mean length ≈ rows · n / 2 ≤ budget
    rows = _decimate(n, 1, budget_rows=max(1, int(2 * budget / max(n, 1))))
    strips = [pts[: i + 1] for i in rows]
    rec.send_columns(entity, indexes=_time(t[rows]), columns=rr.LineStrips3D.columns(strips=strips))


def _log_wheelset(
    rec,
    data: PassRecording,
    amplify: float,
    every: int,
    *,
    entity: str = "/world/wheelset",
    q_cols: slice = slice(None),
    share: int = 1,
) -> None:
    """The deformed mesh at ``entity``, by the modal coordinates ``q[:, q_cols]`` (one wheelset's
    block); ``share`` wheelsets split the mesh budget."""
    import rerun as rr

    g = data.geometry
    if g is None:
        return
    v0, faces, shapes = g["vertices"], g["faces"], g["mode_shapes"]
    # only topology and colour are static: static components shadow temporal ones in Rerun
    rec.log(
        entity,
        rr.Mesh3D.from_fields(triangle_indices=faces, albedo_factor=[0.6, 0.6, 0.65, 1.0]),
        static=True,
    )
    q_all = data.q[:, q_cols] if data.q.ndim == 2 else np.zeros((0, 0))
    m = min(shapes.shape[2], q_all.shape[1])
    n = data.modal_t_s.size
    if m == 0 or n == 0:
        rec.set_time("time", duration=0.0)
        rec.log(entity, rr.Mesh3D.from_fields(vertex_positions=v0))
        return
    budget = MESH_VERTEX_BUDGET // max(share, 1)
    idx = _decimate(n, every, budget_rows=max(1, budget // max(v0.shape[0], 1)))
    q = np.nan_to_num(q_all[idx, :m])  # (r, m)
    u = np.einsum("kdm,rm->rkd", shapes[:, :, :m], q)  # (r, k, 3)
    verts = v0[None] + amplify * u
    rec.send_columns(
        entity,
        indexes=_time(data.modal_t_s[idx]),
        columns=rr.Mesh3D.columns(vertex_positions=verts.reshape(-1, 3)).partition([v0.shape[0]] * len(idx)),
    )
