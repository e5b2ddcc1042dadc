"""corrugation pass SCENARIO.yaml --out DIR: one coupled pass, recorded and replayable."""

from __future__ import annotations

import math
import time
from pathlib import Path

from ..errors import CorrugationError
from .common import out_dir

NAME = "pass"
HELP = "one coupled pass (wheelset ⇄ contact ⇄ track): summary.json, pass.mcap, pass.rrd, PNG plots"


def add_arguments(p):
    p.add_argument("scenario", help="scenario YAML")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help="override a scenario field, e.g. --set operating.speed_m_s=40 (repeatable)",
    )
    p.add_argument("--no-record", action="store_true", help="skip the MCAP/Rerun recordings")
    p.add_argument("--amplify", type=float, default=1.0e4, help="displacement amplification in the replay")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def run(args) -> int:
    from ..fileio import remove_temp_files
    from ..io.pass_outputs import loss_of_contact_warning
    from ..io.schema_scenario import load_scenario
    from ..study.scenario import ScenarioModels, filtered_roughness
    from ..study.single_pass import merged_result, run_scenario_pass

    if not math.isfinite(args.amplify):
        raise CorrugationError(f"--amplify {args.amplify}: expected a finite number")
    t0 = time.perf_counter()
    sc = load_scenario(args.scenario, args.overrides)
    out = out_dir(args.out)  # an unusable --out fails now, not after the pass
    remove_temp_files(out)  # what a killed earlier pass left half-written
    if args.no_record:  # recordings of an earlier pass would pose as this one's
        for stale in ("pass.mcap", "pass.rrd"):
            (out / stale).unlink(missing_ok=True)
    print(f"building models of {sc.schema.name!r} (wheelset modes, track modes, contact)…", flush=True)
    models = ScenarioModels.build(sc)
    system, x0 = models.pass_system()
    # the pass sees the roughness through the contact-patch filter, as in `run` and `growth-rate`
    rough = filtered_roughness(
        models.initial_roughness(), models.run_range(system.speed_m_s), models.patch_filter_gain(system)
    )
    n_ws = getattr(system, "n_wheelsets", 1)
    group = f"{n_ws} wheelsets of " if n_ws > 1 else ""
    print(
        f"scenario {sc.schema.name!r}: {group}{system.wheelset.ws.n_modes} wheelset modes, "
        f"{system.track.tm.n_modes} track modes, built in {time.perf_counter() - t0:.1f} s"
    )
    done = run_scenario_pass(
        system,
        rough,
        x0,
        models.wear_law,
        out_dir=out,
        record=not args.no_record,
        scenario=sc.schema.name,
        amplify=args.amplify,
        progress=not args.quiet,
    )
    result = merged_result(done.result)
    e = result.info.extra
    rt = result.info.duration_s / max(e["stepping_time_s"], 1e-12)
    n = result.normal_force_n
    print(
        f"pass: {e['n_steps']} steps of {result.info.dt_s:g} s in {e['stepping_time_s']:.2f} s "
        f"({rt:.1f}× real time); normal force {n.mean():.0f} N mean, {n.min():.0f}–{n.max():.0f} N"
    )
    lost = loss_of_contact_warning(result)
    if lost:
        print(f"warning: {lost}")
    print(f"results in {Path(out).resolve()}:")
    for p in done.written:
        print(f"  {Path(p).name}")
    return 0
