"""Bogie and train scenarios end to end (`corrugation run`), their outputs, and what they refuse."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from corrugation.cli import main

ROOT = Path(__file__).resolve().parents[2]
BOGIE = str(ROOT / "scenarios" / "bogie_tangent.yaml")
TRAIN = str(ROOT / "scenarios" / "train_tangent.yaml")
# coarser models and a shorter pass keep the end-to-end runs to seconds; the physics is the same
QUICK = [
    "--set", "wheelset.set.mesh.max_element_size_m=0.04",
    "--set", "wheelset.set.modes.max_frequency_hz=900",
    "--set", "pass.wheelset_max_frequency_hz=900",
    "--set", "track.set.modal_cutoff_hz=1500",
    "--set", "pass.duration_s=0.12",
    "--set", "growth.updates=2",
    "--quiet",
]  # fmt: skip


def _csv(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


@pytest.fixture(scope="module")
def bogie_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("bogie")
    assert main(["run", BOGIE, "--out", str(out)] + QUICK) == 0
    return out


def test_bogie_run_end_to_end(bogie_run):
    """Both wheelsets wear the rail, passes are counted per axle, the recorded pass names every
    contact `<wheelset>.<side>`."""
    out = bogie_run
    summary = json.loads((out / "summary.json").read_text())
    assert summary["axles_per_pass"] == 2
    assert summary["passes_total"] == pytest.approx(2 * 2 * 2.5e4)  # updates × axles × bogie passages
    wear = _csv(out / "wheelset_wear.csv")
    assert [r["wheelset"] for r in wear] == ["ws1", "ws2"]
    assert sum(float(r["share"]) for r in wear) == pytest.approx(1.0, abs=1e-5)
    assert all(float(r["mean_depth_left_m"]) > 0 for r in wear)
    passed = json.loads((out / "pass_first" / "summary.json").read_text())
    assert [c["name"] for c in passed["contacts"]] == ["ws1.left", "ws1.right", "ws2.left", "ws2.right"]
    assert passed["extra"]["n_wheelsets"] == 2
    loads = passed["extra"]["steady_normal_force_n"]
    assert sum(loads["ws1"]) < sum(loads["ws2"])  # traction unloads the leading axle
    assert (out / "pass_first" / "pass.mcap").stat().st_size > 0


def test_train_run_end_to_end(tmp_path):
    """Sixteen wheelsets; the motor and trailer bogie types run once each per update."""
    assert main(["run", TRAIN, "--out", str(tmp_path)] + QUICK[:-3] + ["--set", "growth.updates=1", "--quiet"]) == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["axles_per_pass"] == 16
    wear = _csv(tmp_path / "wheelset_wear.csv")
    assert [r["wheelset"] for r in wear] == [f"ws{i}" for i in range(1, 17)]
    passed = json.loads((tmp_path / "pass_first" / "summary.json").read_text())
    assert len(passed["contacts"]) == 32
    assert passed["extra"]["windows_run"] == 2
    # Mc-T-T-Mc: the motor bogies' wheelsets (1–4, 13–16) alike, the trailers' (5–12) alike
    share = [float(r["share"]) for r in wear]
    assert share[0] == pytest.approx(share[12], rel=1e-9)
    assert share[4] == pytest.approx(share[8], rel=1e-9)


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--set", "vehicle.set.secondary_suspension=null"], "secondary_suspension"),
        (["--set", "pass.duration_s=0.06"], "wheelbase"),
    ],
)
def test_bogie_bad_input_is_one_line(tmp_path, capsys, extra, message):
    """A bogie without its secondary suspension, or a pass shorter than the wheelbase: one message, exit 2."""
    code = main(["run", BOGIE, "--out", str(tmp_path)] + QUICK[:-1] + extra)
    err = capsys.readouterr().err
    assert code == 2
    assert message in err and "Traceback" not in err


def test_decompose_refuses_a_bogie(tmp_path, capsys):
    code = main(["growth-rate", BOGIE, "--decompose", "--out", str(tmp_path)] + QUICK)
    err = capsys.readouterr().err
    assert code == 2 and "wheelsets" in err


def test_traffic_mix_names_vehicles(tmp_path):
    """A traffic mix of a lone coach wheelset (its own vehicle file) and the scenario's bogie:
    each entry runs its vehicle and the passages are counted per axle (1 and 2)."""
    mix = (
        "growth.traffic=[{passes_per_update: 1000, vehicle: ../configs/vehicles/passenger.yaml}, "
        "{passes_per_update: 500}]"
    )
    assert (
        main(
            ["run", BOGIE, "--out", str(tmp_path), "--set", mix] + QUICK[:-3] + ["--set", "growth.updates=1", "--quiet"]
        )
        == 0
    )
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["axles_per_pass"] == [1, 2]
    assert summary["passes_total"] == pytest.approx(1000 * 1 + 500 * 2)
