"""Recording and replay of a pass with several wheelsets (a bogie): every wheelset's contacts,
deformed mesh and Foxglove frame at its own place, x_m − offset_m along the track.

Synthetic two-wheelset pass (no physics, built from the single-wheelset ``synthetic_result``):
the trailing wheelset ``ws2`` runs OFFSET_M behind ``ws1`` with its own, different data (half
the displacements, the opposite modal coordinates), so a mix-up of blocks or contacts shows.
The expected values are the recorded ones by construction (amplified as the replay documents);
tolerances are those of float32 storage in Rerun.
"""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from corrugation.dynamics.result import ContactInfo
from corrugation.io.mcap_recorder import SCHEMAS, write_pass_mcap
from corrugation.io.mcap_schemas import wheelset_groups
from corrugation.io.replay import read_pass_mcap, replay_to_rrd

from .test_mcap_recorder import read_all, synthetic_result, validate
from .test_replay import column, load_rrd

N = 120
OFFSET_M = 2.5  # the bogie wheelbase of scenarios/bogie_tangent.yaml
AMPLIFY = 1e4
F32_ATOL = 1e-5  # float32 (7 digits) on positions of a few metres


def bogie_result(n: int = N):
    """Two wheelsets side by side as a multi-wheelset pass lays them out: contacts ws1.left,
    ws1.right, ws2.left, ws2.right; per-contact arrays (n, 4); q = [q_ws1 | q_ws2]."""
    one = synthetic_result(n=n)
    contacts = tuple(
        ContactInfo(f"{ws}.{c.name}", c.rail, c.wheel_point_m, wheelset=ws, offset_m=off)
        for ws, off in (("ws1", 0.0), ("ws2", OFFSET_M))
        for c in one.info.contacts
    )
    per_contact = {}
    for k in ("normal_force_n", "fx_n", "fy_n", "mz_nm", "xi", "eta", "phi_1_m", "roughness_m"):
        a = getattr(one, k)
        per_contact[k] = np.concatenate([a, 0.9 * a], axis=1)
    for k in ("wheel_disp_m", "rail_disp_m"):
        a = getattr(one, k)
        per_contact[k] = np.concatenate([a, 0.5 * a], axis=1)
    return replace(
        one,
        info=replace(one.info, contacts=contacts, scenario="synthetic bogie"),
        q=np.concatenate([one.q, -0.5 * one.q], axis=1),
        wear_depth_m=np.vstack([one.wear_depth_m, 0.9 * one.wear_depth_m]),
        **per_contact,
    )


@pytest.fixture(scope="module")
def bogie(tmp_path_factory):
    res = bogie_result()
    path = tmp_path_factory.mktemp("bogie") / "pass.mcap"
    write_pass_mcap(res, path, start_time_ns=1_000_000_000)
    return res, path


def static_column(chunks, name):
    out = []
    for c in chunks:
        if c.is_static:
            rb = c.to_record_batch()
            for i, f in enumerate(rb.schema):
                if f.name.endswith(name):
                    out.extend(rb.column(i).to_pylist())
    return out


def test_info_carries_wheelset_and_offset_and_messages_validate(bogie):
    res, path = bogie
    msgs, _ = read_all(path)
    for schema, ch, _m, d in msgs:
        validate(d, SCHEMAS[schema.name], ch.topic)
    rec = read_pass_mcap(path)
    assert [(c["name"], c["wheelset"], c["offset_m"]) for c in rec.info["contacts"]] == [
        ("ws1.left", "ws1", 0.0),
        ("ws1.right", "ws1", 0.0),
        ("ws2.left", "ws2", OFFSET_M),
        ("ws2.right", "ws2", OFFSET_M),
    ]
    assert wheelset_groups(rec.info["contacts"]) == [("ws1", 0.0, [0, 1]), ("ws2", OFFSET_M, [2, 3])]
    # each contact sample carries that contact's own track position
    np.testing.assert_array_equal(rec.contacts["ws1.right"].x_m, res.x_m)
    np.testing.assert_allclose(rec.contacts["ws2.left"].x_m, res.x_m - OFFSET_M, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(rec.contacts["ws2.right"].vectors["wheel_disp_m"], res.wheel_disp_m[:, 3])
    assert rec.q.shape == (N, 4)


def test_rrd_draws_both_wheelsets_at_their_offsets(bogie, tmp_path):
    res, path = bogie
    _store, temporal, static, chunks = load_rrd(replay_to_rrd(path, tmp_path / "b.rrd", amplify=AMPLIFY))
    g = res.info.geometry
    n_modes = res.info.n_wheelset_modes
    for k, (ws, off) in enumerate((("ws1", 0.0), ("ws2", OFFSET_M))):
        base = f"/world/wheelsets/{ws}"
        # the wheelset's frame: riding with the leading wheelset, this one OFFSET_M behind it
        t = np.array(static_column(chunks[base], "Transform3D:translation"), dtype=float).reshape(3)
        np.testing.assert_allclose(t, [-off, 0.0, 0.0], rtol=0, atol=1e-12)
        assert {base, f"{base}/mesh"} <= static
        # its own mesh, deformed by its own block of q
        verts = np.array(column(chunks[f"{base}/mesh"], "Mesh3D:vertex_positions")).reshape(N, 4, 3)
        q = res.q[:, k * n_modes : (k + 1) * n_modes]
        expect = g.vertices[None] + AMPLIFY * np.einsum("kdm,tm->tkd", g.mode_shapes, q)
        np.testing.assert_allclose(verts, expect, rtol=0, atol=F32_ATOL)
        for j, side in enumerate(("left", "right")):
            c = 2 * k + j
            assert temporal[f"{base}/orbit/{side}/point"] == N and f"{base}/orbit/{side}/trail" in temporal
            pts = np.array(column(chunks[f"{base}/orbit/{side}/point"], "Points3D:positions")).reshape(-1, 3)
            expect = np.array(res.info.contacts[c].wheel_point_m) + AMPLIFY * res.wheel_disp_m[:, c]
            np.testing.assert_allclose(pts, expect, rtol=0, atol=F32_ATOL)
            normal = np.array(column(chunks[f"/forces/{ws}.{side}/normal_force_n"], "Scalars:scalars")).ravel()
            np.testing.assert_allclose(normal, res.normal_force_n[:, c])
            assert temporal[f"/roughness/{ws}.{side}"] == N
        x = np.array(column(chunks[f"/wheelsets/{ws}/x_m"], "Scalars:scalars")).ravel()
        np.testing.assert_allclose(x, res.x_m - off, rtol=0, atol=1e-12)
    # the two meshes differ (q_ws2 = −q_ws1 / 2): the blocks were not mixed up
    m1 = np.array(column(chunks["/world/wheelsets/ws1/mesh"], "Mesh3D:vertex_positions"))
    m2 = np.array(column(chunks["/world/wheelsets/ws2/mesh"], "Mesh3D:vertex_positions"))
    assert np.max(np.abs(m1 - m2)) > 1e-3
    # the one-wheelset layout is not drawn for a bogie
    assert not any(p.startswith(("/world/wheelset/", "/world/orbit")) or p == "/world/wheelset" for p in temporal)


def test_foxglove_frames_and_scene_per_wheelset(bogie):
    from corrugation.io import foxglove_scene as fox

    res, path = bogie
    msgs, _ = read_all(path)
    tf: dict[str, list] = {}
    scene = None
    for _s, ch, _m, d in msgs:
        if ch.topic == fox.TOPIC_TF:
            tf.setdefault(d["child_frame_id"], []).append(d["translation"]["x"])
        elif ch.topic == fox.TOPIC_SCENE:
            scene = d
    assert sorted(tf) == ["wheelset.ws1", "wheelset.ws2"]
    np.testing.assert_allclose(tf["wheelset.ws1"], res.x_m, rtol=0, atol=1e-12)
    np.testing.assert_allclose(tf["wheelset.ws2"], res.x_m - OFFSET_M, rtol=0, atol=1e-12)
    rails, *wheelsets = scene["entities"]
    assert [(e["id"], e["frame_id"]) for e in wheelsets] == [
        ("wheelset.ws1", "wheelset.ws1"),
        ("wheelset.ws2", "wheelset.ws2"),
    ]
    # the rails reach from the trailing wheelset's start to the leading one's end, plus margins
    x_start, x_end = res.info.x0_m - OFFSET_M, res.info.x0_m + res.info.speed_m_s * res.info.duration_s
    for c in rails["cubes"]:
        assert c["size"]["x"] == pytest.approx(x_end - x_start + 2 * fox.RAIL_MARGIN_M)
        assert c["pose"]["position"]["x"] == pytest.approx(0.5 * (x_start + x_end))


def test_single_wheelset_recording_keeps_its_layout(tmp_path):
    """A one-wheelset pass writes contacts without wheelset/offset (as recordings did before
    bogies) and replays to the original entity paths."""
    res = synthetic_result(n=30)
    path = write_pass_mcap(res, tmp_path / "one.mcap")
    info = read_pass_mcap(path).info
    assert all(set(c) == {"name", "rail", "wheel_point_m"} for c in info["contacts"])
    assert wheelset_groups(info["contacts"]) == [("", 0.0, [0, 1])]
    _store, temporal, static, _chunks = load_rrd(replay_to_rrd(path))
    assert temporal["/world/wheelset"] == 30 and temporal["/world/orbit/left/point"] == 30
    assert not any("wheelsets" in p for p in set(temporal) | static)
    tf = [d["child_frame_id"] for _s, ch, _m, d in read_all(path)[0] if ch.topic == "/foxglove/tf"]
    assert set(tf) == {"wheelset"} and len(tf) == 30
    scene = next(json.loads(m.data) for _s, ch, m, _d in read_all(path)[0] if ch.topic == "/foxglove/scene")
    assert [e["id"] for e in scene["entities"]] == ["rails", "wheelset"]
