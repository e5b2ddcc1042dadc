"""``corrugation stability SCENARIO.yaml --out DIR``: eigenvalues of the linearised coupled pass."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import CorrugationError

NAME = "stability"
HELP = "eigenvalues of the linearised coupled pass (casadi Jacobian); flags unstable (self-excited) modes"
DESCRIPTION = (
    "Linearises the coupled wheelset–contact–track equations at the steady state of the scenario's "
    "operating point, with the track frozen at one position (sleeper-passing time dependence not "
    "included), and reports eigenvalues, frequencies, damping ratios and the participating state "
    "groups of each mode. Writes DIR/eigenvalues.csv, DIR/summary.json and DIR/stability.png. "
    "The linearisation uses the solve_ivp reference equations, so the static correction of the "
    "track is switched off (pass.static_correction=false is applied)."
)


def add_arguments(p) -> None:
    p.add_argument("scenario", help="scenario YAML (scenarios/*.yaml)")
    p.add_argument(
        "--x-m",
        type=float,
        default=None,
        help="position along the track where the track is frozen [m] (default: the pass start x0)",
    )
    p.add_argument(
        "--fmax",
        type=float,
        default=3000.0,
        help="highest damped frequency listed [Hz] (unstable modes are always listed)",
    )
    p.add_argument(
        "--zeta-tol", type=float, default=1e-6, help="flag a mode unstable when its damping ratio is below −ZETA_TOL"
    )
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help="override a scenario field, e.g. --set operating.speed_m_s=40 (repeatable)",
    )
    p.add_argument("--rows", type=int, default=25, help="rows of the table printed (all are written)")
    p.add_argument("--out", required=True, help="output directory")


def _build(path: str, overrides: list[str]):
    """(system, roughness, x0, name) from the scenario: the ``load_pass_scenario`` contract when the
    schema module provides it, else the ``load_scenario`` + ``ScenarioModels`` route of ``pass``."""
    from ..io import schema_scenario

    overrides = list(overrides) + ["pass.static_correction=false"]
    if hasattr(schema_scenario, "load_pass_scenario"):
        sc = schema_scenario.load_pass_scenario(path, overrides)
        system, rough, x0 = sc.build_system()
        name = getattr(getattr(sc, "schema", sc), "name", Path(path).stem)
        return system, rough, x0, name
    from ..study.scenario import ScenarioModels

    sc = schema_scenario.load_scenario(path, overrides)
    models = ScenarioModels.build(sc)
    if models.consist is not None:
        raise CorrugationError(
            f"{path}: stability linearises one wheelset's pass; the vehicle is a {models.window_kind()} "
            "(use a one-wheelset vehicle file)"
        )
    system, x0 = models.pass_system()
    return system, models.initial_roughness(), x0, sc.schema.name


def run(args) -> int:
    from ..cli.common import out_dir
    from ..dynamics.linearise import linearise
    from ..dynamics.plots import stability_figure
    from ..dynamics.run import roughness_at
    from ..fileio import atomic_savefig

    if not args.fmax > 0:
        raise CorrugationError(f"--fmax {args.fmax:g}: expected a positive frequency [Hz]")
    if not args.zeta_tol >= 0:
        raise CorrugationError(f"--zeta-tol {args.zeta_tol:g}: expected ≥ 0")
    system, rough, x0, name = _build(args.scenario, args.overrides)
    x = x0 if args.x_m is None else float(args.x_m)
    xs = system.track.node_x
    if not xs[0] < x < xs[-1]:
        raise CorrugationError(f"--x-m {x:g}: outside the track ({xs[0]:g}, {xs[-1]:g}) m")
    lin = linearise(system, x, roughness_at(rough, x))
    res = lin.stability(fmax_hz=args.fmax, zeta_tol=args.zeta_tol, scenario=name)
    out = out_dir(args.out)
    paths = list(res.save(out).values())
    fig = stability_figure(res)
    paths.append(atomic_savefig(out / "stability.png", fig, dpi=110))
    n_osc = int(np.count_nonzero(res.f_hz > 0))
    print(
        f"scenario {name!r}: {lin.J.shape[0]} states, track frozen at x = {x:.3f} m, v = {system.speed_m_s:g} m/s; "
        f"{len(res.f_hz)} eigenvalues up to {args.fmax:g} Hz ({n_osc} oscillatory)"
    )
    print(res.table_text(args.rows))
    if res.n_unstable:
        print(f"UNSTABLE: {res.n_unstable} mode(s)")
        for r in res.rows():
            if r["unstable"]:
                print(
                    f"  f = {r['f_hz']:.2f} Hz, Re λ = {r['re']:.4g} 1/s, ζ = {r['damping_ratio']:.3g}: {r['dominant']}"
                )
    else:
        print("stable: every eigenvalue has Re λ < 0")
    print(f"results in {Path(out).resolve()}:")
    for p in paths:
        print(f"  {Path(p).name}")
    return 0
