"""A 100-update growth study of the quickstart size, whole workload on this machine's 2 cores.

`scenarios/quickstart.yaml` (flexible Vila wheelset, 40-bay standard track, 0.2 s passes at
dt = 2e-5 s, resultant-force wear) with 100 roughness updates of 4·10³ passages (the
quickstart's 4·10⁵ passages in all: the roughness stays in the linear regime), no recordings,
through `study.growth_run.run_growth` in this process, median of 3 after one warm-up run (numba
cache, model build). Reports the wall time of the study, the time per update and the share of
the model build (setup), for the target of < 2 minutes.

Prints ``growth_study_benchmark: wall_s=<w> per_update_s=<u> setup_s=<s>``.
"""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path

from corrugation.study.growth_run import run_growth

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "quickstart.yaml"
UPDATES = 100
OVERRIDES = [f"growth.updates={UPDATES}", "growth.passes_per_update=4000"]
RUNS = 3


def timed(out: Path, overrides) -> float:
    t0 = time.perf_counter()
    run_growth(SCENARIO, out, overrides, record=False)
    return time.perf_counter() - t0


def main() -> None:
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        timed(d / "warm", OVERRIDES)
        walls = [timed(d / f"run{k}", OVERRIDES) for k in range(RUNS)]
        # the same study with one update: model build, steady state, outputs (the fixed part)
        fixed = statistics.median(timed(d / f"one{k}", ["growth.updates=1"]) for k in range(RUNS))
    wall = statistics.median(walls)
    per_update = (wall - fixed) / (UPDATES - 1)
    print(f"{UPDATES} updates: median {wall:.2f} s over {RUNS} runs ({', '.join(f'{w:.2f}' for w in walls)})")
    print(f"one update: {fixed:.2f} s (model build, steady state, outputs); {per_update:.3f} s per further update")
    print(f"growth_study_benchmark: wall_s={wall:.2f} per_update_s={per_update:.3f} setup_s={fixed:.2f}")


if __name__ == "__main__":
    main()
