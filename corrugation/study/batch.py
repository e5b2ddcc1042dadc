"""Batch runs: one growth study per scenario file, in parallel, failures isolated.

``run_batch(paths, out)`` runs ``run_growth(path, out/<stem>, overrides)`` for every
scenario on a local process pool or on a Dask distributed cluster and returns one
:class:`Outcome` per scenario (in the order of ``paths``). A scenario that raises is
reported as ``failed`` with its message, and its traceback is kept in
``out/<stem>/error.txt``; the other scenarios still run. ``write_batch_summary`` writes
``out/batch_summary.csv`` and ``out/batch_summary.json``. ``run_jobs`` is the general form:
any list of (scenario, results directory, overrides) jobs, e.g. the points of a parameter
sweep (``corrugation.study.sweep``), with the same isolation, executors and resume.

The growth study is a pure function of (scenario, overrides) → results directory, so a
batch only has to ship paths to workers and collect small dicts back; nothing large
crosses process boundaries.

The study function is named by a ``"module:function"`` string (``DEFAULT_RUNNER``),
resolved inside the worker: workers started with *spawn* (ours and Dask's) import
it themselves, and tests can point batches at a fake study by replacing the string.
"""

from __future__ import annotations

import csv
import glob
import io
import os
import time
import traceback
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from importlib import import_module
from pathlib import Path

from ..errors import ConfigError, CorrugationError
from ..fileio import atomic_write, atomic_write_json, atomic_write_text

DEFAULT_RUNNER = "corrugation.study.growth_run:run_growth"
EXECUTORS = ("local", "dask")
DASK_CONNECT_TIMEOUT_S = 30.0  # a scheduler that does not answer within this is reported, not waited on
SUMMARY_COLUMNS = (
    "scenario",
    "status",
    "wall_time_s",
    "rail",
    "wavelength_m",
    "frequency_hz",
    "growth_db_per_1e5_passes",
    "error",
)


@dataclass
class Outcome:
    """What one scenario of a batch gave. Dominant-band fields are those of the fastest-
    growing band over all rails (``None`` when the run failed or reported none).

    wall_time_s: seconds of the study call in its worker; wavelength_m [m];
    frequency_hz [Hz]; growth_db_per_1e5_passes [dB per 10⁵ passes].
    """

    scenario: str  # file stem, also the name of the results directory
    path: str
    out_dir: str
    status: str  # "complete" | "failed"
    wall_time_s: float
    rail: str | None = None
    wavelength_m: float | None = None
    frequency_hz: float | None = None
    growth_db_per_1e5_passes: float | None = None
    error: str = ""

    @property
    def ok(self) -> bool:
        return self.status == "complete"


# --------------------------------------------------------------------------- inputs
def expand_scenarios(patterns: str | Iterable[str]) -> list[Path]:
    """Scenario files matching the glob pattern(s), sorted, de-duplicated.

    Raises ConfigError when nothing matches or when two files share a stem (their
    results directories ``out/<stem>`` would collide).
    """
    if isinstance(patterns, (str, os.PathLike)):
        patterns = [patterns]
    found: set[Path] = set()
    patterns = [str(p) for p in patterns]
    for pat in patterns:
        found.update(Path(p).resolve() for p in glob.glob(os.path.expanduser(pat), recursive=True) if Path(p).is_file())
    if not found:
        raise ConfigError(
            f"no scenario file matches {' '.join(repr(p) for p in patterns)} "
            "(expected a glob such as 'scenarios/*.yaml'; quote it so the shell does not expand it)"
        )
    paths = sorted(found)
    by_stem: dict[str, list[Path]] = {}
    for p in paths:
        by_stem.setdefault(p.stem, []).append(p)
    clashes = {s: ps for s, ps in by_stem.items() if len(ps) > 1}
    if clashes:
        detail = "; ".join(f"{s}: " + ", ".join(map(str, ps)) for s, ps in clashes.items())
        raise ConfigError(f"scenario files share a name, their results directories would collide: {detail}")
    return paths


def resolve_runner(runner: str | Callable) -> Callable:
    """The study function from a ``"module:function"`` string (or the callable itself)."""
    if callable(runner):
        return runner
    mod, _, fn = str(runner).partition(":")
    try:
        return getattr(import_module(mod), fn)
    except (ImportError, AttributeError) as exc:
        raise CorrugationError(f"growth study function {runner!r} not found: {exc}") from exc


# --------------------------------------------------------------------------- one scenario
def run_one(
    path: str,
    out_dir: str,
    overrides: Sequence[str] = (),
    runner: str | Callable = DEFAULT_RUNNER,
    resume: bool = False,
) -> Outcome:
    """Run one scenario, never raising for a failed study: the failure becomes the outcome.

    Executed inside the worker process. Any exception of the study (user error or bug)
    is caught, because one bad scenario must not stop a batch; the full traceback goes
    to ``out_dir/error.txt`` so a bug stays debuggable.
    """
    out = Path(out_dir)
    stem = Path(path).stem
    t0 = time.perf_counter()
    try:
        out.mkdir(parents=True, exist_ok=True)
        # A stale error.txt from an earlier batch into the same directory would mislead.
        (out / "error.txt").unlink(missing_ok=True)
        result = resolve_runner(runner)(str(path), str(out), overrides=tuple(overrides), resume=resume, progress=False)
        summary = getattr(result, "summary", None) or {}
        summary = summary.to_dict() if hasattr(summary, "to_dict") else dict(summary)
        status = summary.get("status", "complete")
        if status != "complete":
            raise CorrugationError(f"the study ended with status {status!r}, expected 'complete'")
    except Exception as exc:  # noqa: BLE001 - isolation is the point, see docstring
        wall = time.perf_counter() - t0
        return failed_outcome(path, out, exc, wall, traceback.format_exc())
    wall = time.perf_counter() - t0
    return Outcome(
        scenario=stem,
        path=str(path),
        out_dir=str(out),
        status="complete",
        wall_time_s=wall,
        **fastest_band(summary.get("dominant")),
    )


def failed_outcome(path: str, out: Path, exc: BaseException, wall_time_s: float, tb: str | None = None) -> Outcome:
    """Outcome of a failed scenario; writes ``out/error.txt`` (message + traceback)."""
    msg = f"{type(exc).__name__}: {exc}" if not isinstance(exc, CorrugationError) else str(exc)
    msg = " ".join(msg.split()) or type(exc).__name__  # one line for the summary table
    if tb is None:
        tb = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
    try:
        atomic_write_text(Path(out) / "error.txt", f"scenario: {path}\nerror: {msg}\n\n{tb}")
    except OSError:
        pass  # the outcome still carries the message; a full disk must not hide it
    return Outcome(
        scenario=Path(path).stem, path=str(path), out_dir=str(out), status="failed", wall_time_s=wall_time_s, error=msg
    )


def fastest_band(dominant) -> dict:
    """Fields of the fastest-growing entry of summary.json's ``dominant`` list ({} if none)."""
    best = None
    for d in dominant or []:
        try:
            g = float(d["growth_db_per_1e5_passes"])
        except (KeyError, TypeError, ValueError):
            continue
        if best is None or g > best[0]:
            best = (g, d)
    if best is None:
        return {}
    g, d = best

    def num(key):
        v = d.get(key)
        return None if v is None else float(v)

    return {
        "rail": None if d.get("rail") is None else str(d["rail"]),
        "wavelength_m": num("wavelength_m"),
        "frequency_hz": num("frequency_hz"),
        "growth_db_per_1e5_passes": g,
    }


# --------------------------------------------------------------------------- executors
def run_batch(
    paths: Sequence[str | Path],
    out: str | Path,
    overrides: Sequence[str] = (),
    *,
    executor: str = "local",
    workers: int | None = None,
    address: str | None = None,
    runner: str | Callable | None = None,
    resume: bool = False,
    on_done: Callable[[Outcome, int, int], None] | None = None,
) -> list[Outcome]:
    """Run every scenario into ``out/<stem>``; outcomes in the order of ``paths``.

    executor: "local" (process pool of ``workers`` processes, default os.cpu_count()) or
    "dask" (``distributed.Client(address)``, or a LocalCluster of ``workers`` single-
    threaded worker processes when no address is given). With a remote cluster, the
    scenario files and ``out`` must be on a file system the workers share.
    on_done(outcome, n_done, n_total) is called in this process as each scenario ends.
    """
    _check_options(executor, workers, address)
    out = Path(out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    jobs = [(Path(p), out / Path(p).stem, tuple(overrides)) for p in paths]
    return run_jobs(
        jobs, executor=executor, workers=workers, address=address, runner=runner, resume=resume, on_done=on_done
    )


def run_jobs(
    jobs: Sequence[tuple[str | Path, str | Path, Sequence[str]]],
    *,
    executor: str = "local",
    workers: int | None = None,
    address: str | None = None,
    runner: str | Callable | None = None,
    resume: bool = False,
    on_done: Callable[[Outcome, int, int], None] | None = None,
) -> list[Outcome]:
    """Run (scenario path, results directory, overrides) jobs; outcomes in the order of ``jobs``.

    Options as for :func:`run_batch`. The results directories must differ (ConfigError)."""
    _check_options(executor, workers, address)
    runner = DEFAULT_RUNNER if runner is None else runner
    # Absolute paths: workers may run in another working directory (Dask).
    jobs = [(str(Path(p).resolve()), str(Path(o).resolve()), tuple(ov)) for p, o, ov in jobs]
    if len({o for _, o, _ in jobs}) != len(jobs):
        raise ConfigError("two jobs of a batch share a results directory")
    if not jobs:
        return []
    for _, o, _ in jobs:
        Path(o).parent.mkdir(parents=True, exist_ok=True)
    workers = int(workers or os.cpu_count() or 1)
    args = (runner, resume)
    if executor == "dask":
        results = _run_dask(jobs, args, workers, address, on_done)
    else:
        results = _run_local(jobs, args, workers, on_done)
    return [results[j[1]] for j in jobs]


def _check_options(executor, workers, address) -> None:
    if executor not in EXECUTORS:
        raise CorrugationError(f"executor {executor!r}: expected one of {', '.join(EXECUTORS)}")
    if workers is not None and int(workers) < 1:
        raise CorrugationError(f"workers {workers}: expected a positive number of processes")
    if address and executor != "dask":
        raise CorrugationError("--address is for the dask executor: add --executor dask")


def _notify(on_done, outcome, results, total):
    if on_done is not None:
        on_done(outcome, len(results), total)


#: the thread-count variables of the BLAS and OpenMP runtimes numpy and scipy may load
_BLAS_THREAD_VARS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


@contextmanager
def _blas_threads(n: int):
    """Spawned workers inherit the environment: cap each one's BLAS threads at ``n`` so that
    workers × threads ≤ cores (an eigensolver with 2 threads in each of 2 workers makes 4
    busy threads on 2 cores, and the spinning BLAS threads slow the other worker's pass). A
    variable the user set is kept."""
    saved = {k: os.environ.get(k) for k in _BLAS_THREAD_VARS}
    for k in _BLAS_THREAD_VARS:
        os.environ.setdefault(k, str(n))
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _run_local(jobs, args, workers, on_done) -> dict[str, Outcome]:
    import multiprocessing as mp

    # spawn, not fork: the parent may hold threads (numba, tqdm, a Dask client) whose
    # locks a forked child would inherit mid-use; spawn behaves the same on every OS.
    ctx = mp.get_context("spawn")
    results: dict[str, Outcome] = {}
    broken: list[tuple[str, str]] = []
    n_proc = min(workers, len(jobs))
    with (
        _blas_threads(max(1, (os.cpu_count() or 1) // n_proc)),
        ProcessPoolExecutor(max_workers=n_proc, mp_context=ctx) as pool,
    ):
        futs = {pool.submit(run_one, p, o, ov, *args): (p, o, ov) for p, o, ov in jobs}
        for fut in as_completed(futs):
            p, o, ov = futs[fut]
            try:
                res = fut.result()
            except BrokenProcessPool:
                broken.append((p, o, ov))  # a worker died (crash, OOM kill): retried below
                continue
            except Exception as exc:  # noqa: BLE001 - e.g. an unpicklable result
                res = failed_outcome(p, Path(o), exc, 0.0)
            results[o] = res
            _notify(on_done, res, results, len(jobs))
    if broken:
        # A dead worker breaks the whole pool and fails every pending future with it;
        # rerun those each in a pool of its own so only the culprit fails again.
        def isolated(job):
            p, o, ov = job
            t0 = time.perf_counter()
            try:
                with ProcessPoolExecutor(max_workers=1, mp_context=ctx) as one:
                    return one.submit(run_one, p, o, ov, *args).result()
            except Exception as exc:  # noqa: BLE001
                return failed_outcome(
                    p,
                    Path(o),
                    RuntimeError(f"the worker process died ({type(exc).__name__}: {exc}); crash or out of memory?"),
                    time.perf_counter() - t0,
                    tb="",
                )

        with ThreadPoolExecutor(max_workers=min(workers, len(broken))) as threads:
            for job, res in zip(broken, threads.map(isolated, broken)):
                results[job[1]] = res
                _notify(on_done, res, results, len(jobs))
    return results


def _import_distributed():
    try:
        import dask
        import distributed
    except ImportError as exc:
        raise CorrugationError(
            "--executor dask needs Dask distributed, which is not installed: pip install 'dask[distributed]'"
        ) from exc
    return dask, distributed


def _run_dask(jobs, args, workers, address, on_done) -> dict[str, Outcome]:
    dask, distributed = _import_distributed()
    cluster = None
    try:
        if address:
            try:
                client = distributed.Client(address, timeout=f"{DASK_CONNECT_TIMEOUT_S}s")
            except (OSError, TimeoutError, ValueError) as exc:
                raise CorrugationError(f"cannot connect to the Dask scheduler at {address!r}: {exc}") from exc
        else:
            # Non-daemonic workers. The built-in growth study runs the passes of an update in
            # threads and would not need it, but a study function given as ``runner`` may start
            # a process pool of its own, and daemonic processes cannot have children.
            with dask.config.set({"distributed.worker.daemon": False}):
                cluster = distributed.LocalCluster(
                    n_workers=min(workers, len(jobs)), threads_per_worker=1, processes=True, dashboard_address=":0"
                )
                client = distributed.Client(cluster)
        results: dict[str, Outcome] = {}
        with client:
            # pure=False: a rerun of the same scenario is new work, never a cached result.
            futs = [
                client.submit(
                    run_one, p, o, ov, *args, pure=False, key=f"corrugation-{Path(o).name}-{os.urandom(4).hex()}"
                )
                for p, o, ov in jobs
            ]
            by_key = {f.key: job for f, job in zip(futs, jobs)}
            for fut in distributed.as_completed(futs):
                p, o, _ov = by_key[fut.key]
                try:
                    res = fut.result()
                except Exception as exc:  # noqa: BLE001 - KilledWorker, lost connection...
                    res = failed_outcome(p, Path(o), exc, 0.0)
                results[o] = res
                _notify(on_done, res, results, len(jobs))
        return results
    finally:
        if cluster is not None:
            cluster.close()


# --------------------------------------------------------------------------- summary
def summary_rows(outcomes: Sequence[Outcome]) -> list[dict]:
    return [{k: getattr(o, k) for k in SUMMARY_COLUMNS} for o in outcomes]


def write_batch_summary(out: str | Path, outcomes: Sequence[Outcome], meta: dict | None = None) -> tuple[Path, Path]:
    """Write ``out/batch_summary.csv`` (one row per scenario, SUMMARY_COLUMNS) and
    ``out/batch_summary.json`` (meta + counts + every outcome). Returns both paths."""
    out = Path(out)
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=SUMMARY_COLUMNS, lineterminator="\n")
    w.writeheader()
    for row in summary_rows(outcomes):
        w.writerow({k: ("" if v is None else v) for k, v in row.items()})
    csv_path = atomic_write(out / "batch_summary.csv", lambda p: p.write_text(buf.getvalue(), encoding="utf-8"))
    doc = dict(meta or {})
    doc.update(
        n_scenarios=len(outcomes),
        n_complete=sum(o.ok for o in outcomes),
        n_failed=sum(not o.ok for o in outcomes),
        scenarios=[asdict(o) for o in outcomes],
    )
    json_path = atomic_write_json(out / "batch_summary.json", doc)
    return csv_path, json_path


def format_table(outcomes: Sequence[Outcome]) -> str:
    """The batch summary as an aligned text table (wavelength in mm, for reading)."""
    head = ["scenario", "status", "wall [s]", "rail", "λ [mm]", "f [Hz]", "growth [dB/1e5]", "error"]

    def fmt(v, spec):
        return "" if v is None else format(v, spec)

    rows = [
        [
            o.scenario,
            o.status,
            f"{o.wall_time_s:.1f}",
            o.rail or "",
            fmt(None if o.wavelength_m is None else o.wavelength_m * 1e3, ".1f"),
            fmt(o.frequency_hz, ".1f"),
            fmt(o.growth_db_per_1e5_passes, ".3g"),
            _clip(o.error, 70),
        ]
        for o in outcomes
    ]
    widths = [max(len(r[i]) for r in [head, *rows]) for i in range(len(head))]
    lines = ["  ".join(c.ljust(wd) for c, wd in zip(r, widths)).rstrip() for r in [head, *rows]]
    lines.insert(1, "  ".join("-" * wd for wd in widths))
    return "\n".join(lines)


def _clip(text: str, n: int) -> str:
    return text if len(text) <= n else text[: n - 1] + "…"


__all__ = [
    "DEFAULT_RUNNER",
    "EXECUTORS",
    "Outcome",
    "expand_scenarios",
    "run_batch",
    "run_jobs",
    "run_one",
    "write_batch_summary",
    "format_table",
    "fastest_band",
    "resolve_runner",
]
