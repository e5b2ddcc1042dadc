"""Linearised growth-rate spectrum: its probe passes in threads against one after another.

Runs ``corrugation growth-rate`` on `scenarios/quickstart.yaml` (15 bands × 3 probes = 45 small-
amplitude passes plus the base pass, each 0.2 s at 30 m/s) twice in the same process: the probes
run one after another (``workers=1``, the route before this benchmark) and in one thread per core
(the default; the stepping kernel releases the GIL). Median of 3 runs each after one warm-up
(numba compilation, model caches). The two give the same rates (the same passes): checked here
to 1e-9 dB.

Prints ``growth_rate_benchmark: serial_s=<a> threaded_s=<b> speedup=<a/b> workers=<n>``.
"""

from __future__ import annotations

import os
import statistics
import tempfile
import time
from pathlib import Path
from unittest import mock

import numpy as np

from corrugation.growth import linear
from corrugation.study.growth_rate_run import run_growth_rate

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "quickstart.yaml"
RUNS = 3


def _run(workers):
    original = linear.linear_growth

    def patched(*a, **k):
        return original(*a, **dict(k, workers=workers))

    with tempfile.TemporaryDirectory() as d, mock.patch("corrugation.growth.linear.linear_growth", patched):
        t0 = time.perf_counter()
        run_growth_rate(SCENARIO, d)
        dt = time.perf_counter() - t0
        rows = (Path(d) / "growth_rate_linear.csv").read_text().splitlines()[1:]
    return dt, np.array([float(r.split(",")[2]) for r in rows])


def main() -> int:
    n = os.cpu_count() or 1
    _run(1)  # warm-up: compilation, caches
    serial = [_run(1) for _ in range(RUNS)]
    threaded = [_run(n) for _ in range(RUNS)]
    assert np.allclose(serial[0][1], threaded[0][1], atol=1e-9), "threaded probes changed the rates"
    a = statistics.median(t for t, _ in serial)
    b = statistics.median(t for t, _ in threaded)
    print(f"{'route':<10} {'median s':>9}  runs")
    print(f"{'serial':<10} {a:9.2f}  {', '.join(f'{t:.2f}' for t, _ in serial)}")
    print(f"{'threaded':<10} {b:9.2f}  {', '.join(f'{t:.2f}' for t, _ in threaded)}")
    print(f"growth_rate_benchmark: serial_s={a:.2f} threaded_s={b:.2f} speedup={a / b:.2f} workers={n}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
