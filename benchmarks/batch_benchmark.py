"""Batch throughput: the same scenarios on 1 and on 2 worker processes, in the same run.

Eight copies of `scenarios/quickstart.yaml` (different roughness seeds, 2 updates each, no
recordings) through `study.batch.run_batch` with the local process pool, workers = 1 then 2,
median of 3 batches each. Throughput = scenarios per second of batch wall time (process start,
imports and numba cache loads included: what a user's batch pays).

Prints ``batch_benchmark: one_worker_s=<a> two_workers_s=<b> speedup=<a/b>``; the target is
speedup ≥ 1.8 on 2 workers.
"""

from __future__ import annotations

import re
import statistics
import tempfile
import time
from pathlib import Path

from corrugation.study.batch import run_batch

ROOT = Path(__file__).resolve().parents[1]
N_SCENARIOS = 8
RUNS = 3
OVERRIDES = ["growth.updates=2", "growth.passes_per_update=50000"]


def scenarios(d: Path) -> list[Path]:
    text = (ROOT / "scenarios" / "quickstart.yaml").read_text()
    text = text.replace("../configs/", f"{ROOT / 'configs'}/")
    paths = []
    for k in range(N_SCENARIOS):
        p = d / f"quickstart_{k}.yaml"
        p.write_text(re.sub(r"seed: \d+", f"seed: {k + 1}", text))
        paths.append(p)
    return paths


def timed(paths, workers: int, out: Path) -> float:
    t0 = time.perf_counter()
    res = run_batch(paths, out, OVERRIDES, workers=workers)
    wall = time.perf_counter() - t0
    bad = [o for o in res if not o.ok]
    if bad:
        raise SystemExit(f"batch_benchmark: {len(bad)} scenario(s) failed: {bad[0].message}")
    return wall


def main() -> None:
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        paths = scenarios(d)
        timed(paths[:1], 1, d / "warm")  # numba cache, model caches on disk
        out = {}
        for workers in (1, 2):
            walls = [timed(paths, workers, d / f"w{workers}_{r}") for r in range(RUNS)]
            out[workers] = statistics.median(walls)
            print(
                f"{workers} worker(s): median {out[workers]:.2f} s for {N_SCENARIOS} scenarios "
                f"({', '.join(f'{w:.2f}' for w in walls)}), {N_SCENARIOS / out[workers]:.3f} scenarios/s"
            )
    print(f"batch_benchmark: one_worker_s={out[1]:.2f} two_workers_s={out[2]:.2f} speedup={out[1] / out[2]:.2f}")


if __name__ == "__main__":
    main()
