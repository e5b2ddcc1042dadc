"""Vehicle pass: stepping cost per wheelset for 1, 2 and 8 wheelsets, and the bogie's real-time factor.

Every case is the pass of `scenarios/bogie_tangent.yaml` / `scenarios/train_tangent.yaml`
(flexible Vila (2008) wheelsets to 2 kHz, standard ballasted track, 30 m/s, traction, the
scenario's dt) shortened to ``pass.duration_s`` = 0.2 s, stepped by the same kernel
(``kernel_multi``; the single-wheelset pass is its one-wheelset case under a fixed frame):

* ``1 ws``: the bogie's leading wheelset alone (its axle load, drive and track part: the same
  46-bay track and run) through ``run_pass``;
* ``2 ws``: the bogie (two wheelsets and the frame), one window;
* ``8 ws windows``: a two-car train (motor car + trailer car: four bogies) run as a train is
  run, one window per bogie on the 46-bay track, but every bogie stepped (``run_consist_pass``
  steps identical bogies once; here all four are, so the cost is per wheelset simulated);
* ``16 ws windows``: the whole four-car train of ``train_tangent.yaml`` the same way (eight
  bogies, every one stepped);
* ``8 ws one window``: the same eight wheelsets (2.5 m wheelbases, bogie centres 19 m apart,
  26 m cars) and four frames on ONE track long enough for all of them (``LONG_BAYS`` bays):
  the cost of a long shared track (more track modes);
* ``1 ws long track``: the leading wheelset alone on that long track, to separate the cost of
  the track modes from that of the wheelsets.

Stepping time only (``info.extra["stepping_time_s"]``: no model building, steady state or
results), median of 7 runs after one warm-up (numba compilation, propagator caches), all cases
in the same process. The target is a cost per wheelset at most 1.2× that of one wheelset.

Prints a table and ``vehicle pass: per-wheelset cost ratio 2 ws <a>, 8 ws (windows) <b>, 16 ws
(4-car train, windows) <d>, 8 ws (one window) <c>; bogie real-time factor <r>×``.
"""

from __future__ import annotations

import os

# One BLAS thread for the model setup (dense eigen-decompositions of the track part): with two
# threads on a shared 2-core machine OpenBLAS spins against the other load (a 560² eig took 16 s
# instead of 0.26 s). The stepping kernel is single-threaded numba either way.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import statistics  # noqa: E402
import time  # noqa: E402
from dataclasses import replace  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from corrugation.contact.model import ContactModel  # noqa: E402
from corrugation.dynamics.run import run_pass  # noqa: E402
from corrugation.dynamics.run_multi import run_vehicle_pass  # noqa: E402
from corrugation.dynamics.vehicle_system import bogie_frame, build_vehicle_system  # noqa: E402
from corrugation.io.schema_bogie import load_train  # noqa: E402
from corrugation.io.schema_scenario import load_scenario  # noqa: E402
from corrugation.io.schema_track import load_track  # noqa: E402
from corrugation.study.scenario import ScenarioModels, filtered_roughness, operating_of  # noqa: E402
from corrugation.track.assembly import build_track_fe  # noqa: E402
from corrugation.track.modal import build_modal_model  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
BOGIE = ROOT / "scenarios" / "bogie_tangent.yaml"
TRAIN = ROOT / "scenarios" / "train_tangent.yaml"
DURATION_S = 0.2
RUNS = 7
N_BOGIES = 4  # two cars
#: 47.5 m from the first to the eighth axle + 6 m of run + two 7.2 m end zones (absorbing 6 m + 2 bays) ≈ 68 m
LONG_BAYS = 116
TARGET = 1.2


def scenario_of(path, sets=()):
    return load_scenario(path, [f"pass.duration_s={DURATION_S}", *sets])


def train_models(base: ScenarioModels, sets=()) -> ScenarioModels:
    """The train scenario's models reusing the bogie's wheelset (the same file and settings;
    building it is most of the setup) and its track when the train's is the same."""
    sc = scenario_of(TRAIN, sets)
    same_dir = sc.base == base.scenario.base
    if not (same_dir and sc.schema.wheelset == base.scenario.schema.wheelset):
        raise RuntimeError("the train and bogie scenarios no longer share their wheelset: build it anew")
    if same_dir and sc.schema.track == base.scenario.schema.track:
        tm = base.track
    else:
        tm = build_modal_model(build_track_fe(load_track(*sc.ref(sc.schema.track))))
    p, vehicle_sets = sc.ref(sc.schema.vehicle)
    # ``vehicle`` (the lead axle of the single-wheelset path) is not used by the consist's windows
    return replace(base, scenario=sc, track=tm, consist=load_train(p, vehicle_sets), _curve_cache={})


def roughness_for(models, system, x_range):
    """The scenario's roughness through the patch filter over the whole stretch the contacts cover."""
    return filtered_roughness(models.initial_roughness(), x_range, models.patch_filter_gain(system))


def median_stepping(workload) -> tuple[float, int, list[float]]:
    """(median stepping time [s], simulated steps, the runs) of ``workload() -> [results]`` after a warm-up."""
    workload()
    runs, n_steps = [], 0
    for _ in range(RUNS):
        res = workload()
        runs.append(sum(r.info.extra["stepping_time_s"] for r in res))
        n_steps = int(res[0].info.extra["n_steps"])  # simulated steps (each window steps them all)
    return statistics.median(runs), n_steps, runs


def bogie_cases(models):
    cs, x0 = models.pass_system()
    vsys = cs.windows[0].system
    x_range = (x0 - float(np.max(vsys.offset_m)) - 0.05, x0 + cs.speed_m_s * DURATION_S + 0.05)
    rough = roughness_for(models, cs, x_range)
    lead = vsys.systems[0]  # the leading wheelset's coupled system on the bogie's track part
    info = f"{models.track.n_modes} track modes ({float(models.track.fe.node_x_m[-1]):.1f} m of track)"
    return {
        "1 ws": (1, info, lambda: [run_pass(lead, rough, x0)]),
        "2 ws (bogie)": (2, info, lambda: [run_vehicle_pass(vsys, rough, x0)]),
    }


def train_windows(base, n_bogies=None):
    """The train's models and the window of each bogie of its first ``n_bogies`` bogies (all when
    None), front to back."""
    models = train_models(base)
    cs, x0 = models.pass_system()
    window_of = {c[0]: w.system for w in cs.windows for c in w.copies}  # by the bogie's first wheelset name
    seq, k = [], 0
    for b, _ in models.consist.bogie_positions()[:n_bogies]:
        seq.append(window_of[f"ws{k + 1}"])
        k += len(b.axles)
    return models, cs, x0, seq


def train_windows_case(models, cs, x0, seq):
    """The bogies of ``seq``, each on its own window, every bogie stepped."""
    behind = max(float(np.max(v.offset_m)) for v in seq)
    x_range = (x0 - behind - 0.05, x0 + cs.speed_m_s * DURATION_S + 0.05)
    rough = roughness_for(models, cs, x_range)
    n_ws = sum(v.n_wheelsets for v in seq)
    info = f"{len(seq)} windows × {models.track.n_modes} track modes ({len(cs.windows)} distinct bogies)"
    return n_ws, info, lambda: [run_vehicle_pass(v, rough, x0) for v in seq]


def train_one_window_cases(base, seq):
    """The first two cars' eight wheelsets and four frames on one long track. Axle loads and
    drives are those of the bogie windows ``seq`` (bogie statics on the 46-bay track: the
    point flexibility away from the track ends is the same on the long track)."""
    models = train_models(base, [f"track.set.bays={LONG_BAYS}"])
    op = operating_of(models.scenario)
    cms = (ContactModel(models.contact_params), ContactModel(models.contact_params))
    bogies = models.consist.bogie_positions()[:N_BOGIES]
    axle_x = [c + a.x_m for b, c in bogies for a in b.axles]
    offsets = [axle_x[0] - x for x in axle_x]
    behind, length = offsets[-1], op.speed_m_s * DURATION_S
    fe = models.track.fe
    L = float(fe.node_x_m[-1])
    margin = fe.params.boundary.length_m + 2 * fe.params.sleeper.spacing_m
    x0 = 0.5 * (L - length + behind)
    if x0 - behind < margin or x0 + length > L - margin:
        raise RuntimeError(f"{LONG_BAYS} bays ({L:.1f} m) are too short for {behind:.1f} m of axles")
    x_range = (x0 - behind - 0.05, x0 + length + 0.05)
    ws = models.wheelset
    r0 = float(np.mean([abs(cp.r) for cp in ws.contact_points.values()]))
    vehicles, ops, frames, k = [], [], [], 0
    for (b, _), win in zip(bogies, seq):
        n = len(b.axles)
        vehicles += [s.vehicle for s in win.systems]
        ops += [s.operating for s in win.systems]
        frames.append(bogie_frame(b, tuple(range(k, k + n)), r0))
        k += n
    vsys = build_vehicle_system(
        [ws] * k, models.track, [cms] * k, vehicles, ops, models.settings(), x_range, offsets, frames=tuple(frames)
    )
    rough = roughness_for(models, vsys.systems[0], x_range)
    info = f"{models.track.n_modes} track modes ({L:.1f} m of track, axles over {behind:.1f} m)"
    lead = vsys.systems[0]
    return {
        "8 ws (one window)": (k, info, lambda: [run_vehicle_pass(vsys, rough, x0)]),
        "1 ws (long track)": (1, info, lambda: [run_pass(lead, rough, x0)]),
    }


def main() -> None:
    print(f"load average before: {' '.join(f'{v:.2f}' for v in os.getloadavg())} ({os.cpu_count()} cores)")
    t0 = time.perf_counter()
    base = ScenarioModels.build(scenario_of(BOGIE))
    print(f"bogie models built in {time.perf_counter() - t0:.0f} s", flush=True)
    cases = bogie_cases(base)
    t0 = time.perf_counter()
    train = train_windows(base, N_BOGIES)
    cases["8 ws (windows)"] = train_windows_case(*train)
    cases["16 ws (windows)"] = train_windows_case(*train_windows(base))
    print(f"train windows built in {time.perf_counter() - t0:.0f} s", flush=True)
    t0 = time.perf_counter()
    cases.update(train_one_window_cases(base, train[3]))
    print(f"long-track window (8 wheelsets) built in {time.perf_counter() - t0:.0f} s", flush=True)
    rows = {}
    for name, (n_ws, info, workload) in cases.items():
        t, n_steps, runs = median_stepping(workload)
        rows[name] = (n_ws, info, t, n_steps, runs)
        print(
            f"{name:>18}: median {t:.3f} s over {RUNS} runs ({', '.join(f'{r:.3f}' for r in runs)}); {info}",
            flush=True,
        )
    _, _, t1, s1, _ = rows["1 ws"]
    per_ws_1 = t1 / s1 * 1e6
    print()
    print(f"{'case':>18} {'wheelsets':>9} {'stepping s':>10} {'µs/step':>9} {'µs/step/ws':>10} {'ratio':>6} {'RTF':>6}")
    ratio = {}
    for name, (n_ws, _, t, n_steps, _) in rows.items():
        us_step = t / n_steps * 1e6  # per simulated step of the whole group (all its windows)
        us_ws = us_step / n_ws
        ratio[name] = us_ws / per_ws_1
        rtf = DURATION_S / t
        print(f"{name:>18} {n_ws:>9} {t:>10.3f} {us_step:>9.1f} {us_ws:>10.2f} {ratio[name]:>6.2f} {rtf:>6.2f}")
    print(
        f"per simulated step of the whole group; ratio = µs/step/ws over that of '1 ws' (target ≤ {TARGET}); "
        f"RTF = {DURATION_S} s simulated / stepping time"
    )
    print(f"load average after: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")
    rtf_bogie = DURATION_S / rows["2 ws (bogie)"][2]
    print(
        f"vehicle pass: per-wheelset cost ratio 2 ws {ratio['2 ws (bogie)']:.2f}, 8 ws (windows) "
        f"{ratio['8 ws (windows)']:.2f}, 16 ws (4-car train, windows) {ratio['16 ws (windows)']:.2f}, "
        f"8 ws (one window) {ratio['8 ws (one window)']:.2f}; "
        f"bogie real-time factor {rtf_bogie:.2f}×"
    )


if __name__ == "__main__":
    main()
