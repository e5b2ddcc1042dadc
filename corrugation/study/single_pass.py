"""One coupled pass of a scenario, optionally recorded: the one way a pass is run and saved.

Used by ``corrugation pass`` and by the growth study (its ``pass_first/`` and ``pass_last/``
recordings), so both write the same files: ``pass.npz``, ``summary.json``, the PNG plots and,
when recording, ``pass.mcap`` and ``pass.rrd`` with the wheelset surface mesh for the replay.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..dynamics.assembly import CoupledSystem
from ..dynamics.result import PassResult, WheelsetGeometry
from ..dynamics.run import run_pass
from ..roughness_profile import RoughnessProfile
from ..wheelset.surface import revolved_surface


@dataclass(frozen=True)
class RecordedPass:
    """A pass and the files written for it (empty when nothing was saved)."""

    result: PassResult
    written: list[Path] = field(default_factory=list)
    mcap_path: Path | None = None


def pass_geometry(system: CoupledSystem) -> WheelsetGeometry | None:
    """The wheelset's revolved surface with its mode shapes (None if the model has no meridian mesh)."""
    surf = revolved_surface(system.wheelset.ws)
    return WheelsetGeometry(*surf) if surf is not None else None


def run_scenario_pass(
    system: CoupledSystem,
    roughness: RoughnessProfile,
    x0: float,
    wear_law=None,
    *,
    out_dir=None,
    record: bool = True,
    scenario: str = "",
    amplify: float = 1.0e4,
    progress: bool = False,
    optional_outputs: bool = False,
) -> RecordedPass:
    """Run one pass from ``x0`` [m]; with ``out_dir``, save it there (and record it if ``record``).

    ``amplify``: displacement amplification of the replay. Without ``out_dir`` this is
    :func:`~corrugation.dynamics.run.run_pass` and nothing is written. A failing recording
    (full disk, recorder error) is a warning and the pass goes on without it
    (:mod:`corrugation.io.recording`); with ``optional_outputs`` (the growth study's
    recordings) so is a failure to write the other files of the pass. A bogie or train
    (``consist.ConsistSystem``) runs each of its windows; ``result`` is then a
    ``consist.ConsistPassResult`` whose merged view is what is saved and recorded."""
    from .consist import ConsistSystem

    if isinstance(system, ConsistSystem):
        return _run_consist(
            system, roughness, x0, wear_law, out_dir, record, scenario, amplify, progress, optional_outputs
        )
    if out_dir is None:
        return RecordedPass(run_pass(system, roughness, x0, wear_law, scenario=scenario, progress=progress))
    from ..io.mcap_recorder import McapRecorder
    from ..io.pass_outputs import save_pass_outputs
    from ..io.recording import GuardedObserver, guarded

    out = Path(out_dir)
    geometry = pass_geometry(system)
    mcap_path = out / "pass.mcap" if record else None
    if mcap_path is None:
        result = run_pass(system, roughness, x0, wear_law, scenario=scenario, geometry=geometry, progress=progress)
    else:

        def make():
            out.mkdir(parents=True, exist_ok=True)
            return McapRecorder(mcap_path)

        rec = GuardedObserver.create(make, f"the recording {mcap_path}")
        try:
            result = run_pass(
                system,
                roughness,
                x0,
                wear_law,
                observers=[rec],
                scenario=scenario,
                geometry=geometry,
                progress=progress,
            )
        except BaseException:
            rec.abort()  # an interrupted pass leaves no partial recording
            raise
        if not rec.ok:
            mcap_path = None
        else:  # the recorder renames its private mkstemp file into place: make it readable like the rest
            from ..fileio import ordinary_mode

            ordinary_mode(mcap_path)

    def save() -> list[Path]:
        out.mkdir(parents=True, exist_ok=True)
        files = [result.save(out)] + ([mcap_path] if mcap_path is not None else [])
        return files + save_pass_outputs(result, out, mcap_path, amplify=amplify)

    if optional_outputs:
        written = guarded(f"the pass outputs in {out}", save) or []
    else:
        written = save()
    return RecordedPass(result, written, mcap_path)


def _run_consist(cs, roughness, x0, wear_law, out_dir, record, scenario, amplify, progress, optional_outputs):
    """A bogie's or a train's pass: every window runs, then the merged result (all wheelsets) is
    saved and, when recording, replayed into the recorder (an observer of the merged samples)."""
    from .consist import run_consist_pass

    res = run_consist_pass(cs, roughness, x0, wear_law, scenario=scenario, progress=progress)
    if out_dir is None:
        return RecordedPass(res)
    from ..io.mcap_recorder import McapRecorder
    from ..io.pass_outputs import save_pass_outputs
    from ..io.recording import GuardedObserver, guarded

    out = Path(out_dir)
    merged = res.merged
    geometry = pass_geometry(cs.first)
    if geometry is not None:
        from dataclasses import replace

        merged = replace(merged, info=replace(merged.info, geometry=geometry))
        res.merged = merged
    mcap_path = out / "pass.mcap" if record else None
    if mcap_path is not None:

        def make():
            out.mkdir(parents=True, exist_ok=True)
            return McapRecorder(mcap_path)

        rec = GuardedObserver.create(make, f"the recording {mcap_path}")
        try:
            rec.on_start(merged.info)
            rec.on_samples(merged_samples(merged))
            rec.on_end(merged)
        except BaseException:
            rec.abort()
            raise
        if not rec.ok:
            mcap_path = None
        else:
            from ..fileio import ordinary_mode

            ordinary_mode(mcap_path)

    def save() -> list[Path]:
        out.mkdir(parents=True, exist_ok=True)
        files = [merged.save(out)] + ([mcap_path] if mcap_path is not None else [])
        return files + save_pass_outputs(merged, out, mcap_path, amplify=amplify)

    written = (guarded(f"the pass outputs in {out}", save) or []) if optional_outputs else save()
    return RecordedPass(res, written, mcap_path)


def merged_samples(result: PassResult) -> dict:
    """The observers' chunk of a whole PassResult (its sample fields)."""
    keys = (
        "t_s", "x_m", "normal_force_n", "fx_n", "fy_n", "mz_nm", "xi", "eta", "phi_1_m", "wheel_disp_m",
        "rail_disp_m", "roughness_m", "q", "spin_perturbation_rad_s",
    )  # fmt: skip
    return {k: getattr(result, k) for k in keys}


def wear_contributions(result, passes: float):
    """(s [m], depth per passage (2, n_s) [m], passages) of every wheelset of a pass result: one
    for a single wheelset, one per wheelset of a bogie or a train (each passes once per vehicle pass)."""
    from .consist import ConsistPassResult

    if isinstance(result, ConsistPassResult):
        return [(r.wear_s_m, r.wear_depth_m, passes) for _, r in result.wheelset_results()]
    return [(result.wear_s_m, result.wear_depth_m, passes)]


def merged_result(result) -> PassResult:
    """The PassResult of all contacts (a single wheelset's result is its own)."""
    return getattr(result, "merged", result)


def wear_of_pass(result):
    """(s [m], depth per vehicle passage (2, n_s) [m]) of a pass: a bogie's or train's wheelsets
    summed on the leading wheelset's grid (each counts once per vehicle passage)."""
    parts = wear_contributions(result, 1.0)
    s = parts[0][0]
    depth = sum(np.array([np.interp(s, ws, d) for d in wd]) for ws, wd, _ in parts)
    return s, depth
