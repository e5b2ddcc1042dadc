"""Bogies and trains of a scenario: the track windows a pass runs, and how their results combine.

A bogie is one window: its wheelsets on one stretch of the modal track, coupled through the
rails and through the frame (``dynamics.vehicle_system``). A train is a sequence of bogies;
each runs on its own window over the same stretch of rail (the rails couple the wheelsets of a
bogie 2–3 m apart, not bogies 7 m and more apart: ``docs/theory/vehicles.md``), and bogies
equal in every parameter run once and count as many times as they occur. Wheelsets are named
``ws1``, ``ws2`` … front to back over the whole consist.

Static loads: each bogie's frame equilibrium (``vehicle.statics``) on the track's static point
flexibility, with the longitudinal forces of the driven axles (T/r or the prescribed force;
zero with a held creepage, whose force the statics do not know before the pass); the frame's
and the carbody's weights and the axle loads then feed each wheelset's steady state.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..dynamics.params import OperatingParams, VehicleParams
from ..dynamics.run_multi import VehiclePassResult, run_vehicle_pass
from ..dynamics.vehicle_system import VehicleSystem, bogie_frame, build_vehicle_system
from ..errors import ConfigError
from ..vehicle.params import BogieParams
from ..vehicle.statics import bogie_static_loads


@dataclass
class ConsistWindow:
    """One window (a bogie) and the wheelset names of every bogie of the consist it stands for."""

    system: VehicleSystem
    copies: tuple[tuple[str, ...], ...]


@dataclass
class ConsistSystem:
    """What a pass of a bogie or a train runs: its windows (each a :class:`VehicleSystem`)."""

    windows: tuple[ConsistWindow, ...]
    kind: str  # "bogie" | "train"
    names: tuple[str, ...]  # every wheelset of the consist, front to back

    @property
    def first(self):
        """The leading wheelset's coupled system (speed, settings, contact models)."""
        return self.windows[0].system.systems[0]

    @property
    def speed_m_s(self) -> float:
        return self.first.speed_m_s

    @property
    def settings(self):
        return self.first.settings

    @property
    def contact(self):
        return self.first.contact

    @property
    def wheelset(self):
        return self.first.wheelset

    @property
    def vehicle(self):
        return self.first.vehicle

    @property
    def track(self):
        return self.first.track

    @property
    def operating(self):
        return self.first.operating

    @property
    def n_wheelsets(self) -> int:
        return len(self.names)

    @property
    def window_length_m(self) -> float:
        return max(float(np.max(w.system.offset_m)) for w in self.windows)


def consist_length_m(consist) -> float:
    """Longest window (largest distance between the first and last axle of a bogie) [m]."""
    bogies = [consist] if isinstance(consist, BogieParams) else [b for v in consist.vehicles for b in v.bogies]
    return max(b.wheelbase_m for b in bogies)


def trailing_operating(op: OperatingParams) -> OperatingParams:
    """A trailer axle at the same speed: free rolling (no torque, no drive)."""
    return replace(op, longitudinal="torque", traction_torque_nm=0.0, tangential_force_n=0.0, creepage=0.0)


def _axle_force_n(op: OperatingParams, wheel_radius_m: float) -> float:
    if op.longitudinal == "force":
        return op.tangential_force_n
    if op.longitudinal == "torque":
        return op.traction_torque_nm / wheel_radius_m
    return 0.0


def point_flexibility_m_n(tm, x_m: float) -> float:
    """Static vertical flexibility of the left rail at x [m/N] (modal sum + residual): the wheel
    support of the bogie statics."""
    s = tm.shape_at(x_m, "left", "z")
    sel = tm.mode_direction == "z"
    modal = float(np.sum((s * s / np.maximum(tm.omega2, 1e-12))[sel]))
    return modal + float(tm.static_residual(x_m, [x_m], "left", "left", "z")[0])


def bogie_window(
    models, bogie: BogieParams, op: OperatingParams, names, x_range, contact_models, curve=None
) -> VehicleSystem:
    """The window of one bogie at the operating point ``op`` (driven axles; trailer axles roll free).

    ``curve``: the curving's :class:`~.curve_setup.CurveSetup` of each axle (front first), or None on
    tangent track: each wheelset then takes its own curving contacts, creepages and geometry rates and
    its axle boxes the loads of its curving contact forces (``CurveSetup.pass_loads`` at the axle load
    of the bogie's statics and its box span), as the single-wheelset pass on a curve does."""
    ws = models.wheelset
    r0 = float(np.mean([abs(cp.r) for cp in ws.contact_points.values()]))
    bogie_m = replace(bogie, axles=tuple(replace(a, wheelset_mass_kg=ws.mass_kg) for a in bogie.axles))
    ops = [op if a.drivetrain is not None else trailing_operating(op) for a in bogie.axles]
    forces = [_axle_force_n(o, r0) for o in ops]
    H = point_flexibility_m_n(models.track, 0.5 * (x_range[0] + x_range[1]))
    st = bogie_static_loads(bogie_m, H, forces)
    vehicles = [
        VehicleParams(
            f"{bogie.name}.{n}", float(st.axle_loads_n[i]), bogie.box_half_span_m, bogie.primary_vertical,
            bogie.primary_lateral, bogie.primary_longitudinal, bogie.gravity_m_s2, a.drivetrain,
        )
        for i, (a, n) in enumerate(zip(bogie.axles, names))
    ]  # fmt: skip
    xs = [a.x_m for a in bogie.axles]
    order = np.argsort(xs)[::-1]  # front first
    if list(order) != list(range(len(xs))):
        raise ConfigError(f"bogie {bogie.name!r}: list the axles front first (x_m decreasing), got x = {xs} m")
    offsets = [max(xs) - x for x in xs]
    frame = bogie_frame(bogie, tuple(range(len(xs))), r0)
    n = len(xs)
    cms = [contact_models] * n
    if curve is not None:
        cms = [c.contact_models(contact_models[0].params) for c in curve]
        ops = [replace(o, **models.curve_pass_loads(c, v)) for o, c, v in zip(ops, curve, vehicles)]
    vsys = build_vehicle_system(
        [ws] * n, models.track, cms, vehicles, ops, models.settings(), x_range, offsets, names, frames=(frame,)
    )
    if curve is not None:
        from .curve_setup import apply_curve_consts

        for s, c in zip(vsys.systems, curve):
            apply_curve_consts(s.contact.consts, c)
    return vsys


def build_consist(models, consist, op: OperatingParams, x_range, contact_models, curve=None) -> ConsistSystem:
    """The windows of a bogie or a train at ``op``; ``curve``: a bogie's curving setups ``curve(bogie)``
    (:func:`bogie_window`), None on tangent track."""
    bogies = [consist] if isinstance(consist, BogieParams) else [b for b, _ in consist.bogie_positions()]
    names, k = [], 1
    for b in bogies:
        names.append(tuple(f"ws{k + i}" for i in range(len(b.axles))))
        k += len(b.axles)
    groups: dict = {}
    for b, nm in zip(bogies, names):
        groups.setdefault(b, []).append(nm)
    windows = tuple(
        ConsistWindow(
            bogie_window(models, b, op, copies[0], x_range, contact_models, None if curve is None else curve(b)),
            tuple(copies),
        )
        for b, copies in groups.items()
    )
    kind = "bogie" if isinstance(consist, BogieParams) else "train"
    return ConsistSystem(windows, kind, tuple(n for nm in names for n in nm))


@dataclass
class ConsistPassResult:
    """The windows' results (``window_results[i]`` for ``windows[i]``) and the consist's merged view."""

    system: ConsistSystem
    window_results: tuple[VehiclePassResult, ...]
    merged: object  # PassResult of every wheelset of the consist (copies repeated, renamed)

    @property
    def info(self):
        return self.merged.info

    def wheelset_results(self):
        """(name, PassResult) of every wheelset of the consist, front to back."""
        out = {}
        for win, res in zip(self.system.windows, self.window_results):
            for copy in win.copies:
                for name, r in zip(copy, res.wheelsets):
                    out[name] = r
        return [(n, out[n]) for n in self.system.names]

    def save(self, out_dir):
        return self.merged.save(out_dir)


def merge_consist(cs: ConsistSystem, results) -> object:
    """One PassResult with the contacts of every wheelset of the consist (a copy's contacts named
    after it), the leading position of its window."""
    from ..dynamics.result import PassResult

    infos, parts = [], []
    for win, res in zip(cs.windows, results):
        m = res.merged
        for copy in win.copies:
            rename = dict(zip(win.system.names, copy))
            for c in m.info.contacts:
                infos.append(replace(c, name=f"{rename[c.wheelset]}.{c.rail}", wheelset=rename[c.wheelset]))
            parts.append(m)
    order = sorted(range(len(infos)), key=lambda i: cs.names.index(infos[i].wheelset))
    first = results[0].merged
    cat = {}
    for key in ("normal_force_n", "fx_n", "fy_n", "mz_nm", "xi", "eta", "phi_1_m", "roughness_m"):
        cat[key] = np.concatenate([getattr(p, key) for p in parts], axis=1)[:, order]
    for key in ("wheel_disp_m", "rail_disp_m"):
        cat[key] = np.concatenate([getattr(p, key) for p in parts], axis=1)[:, order]
    if all(p.lateral_shift_m is not None for p in parts):
        cat["lateral_shift_m"] = np.concatenate([p.lateral_shift_m for p in parts], axis=1)[:, order]
    wear = np.concatenate(
        [np.array([np.interp(first.wear_s_m, p.wear_s_m, d) for d in p.wear_depth_m]) for p in parts], axis=0
    )[order]
    q = np.concatenate([p.q for p in parts], axis=1)
    info = replace(first.info, contacts=tuple(infos[i] for i in order))
    info = replace(info, extra=dict(first.info.extra))
    info.extra.update(
        n_wheelsets=cs.n_wheelsets,
        consist=cs.kind,
        windows_run=len(results),
        stepping_time_s=sum(r.info.extra["stepping_time_s"] for r in results),
        setup_time_s=sum(r.info.extra["setup_time_s"] for r in results),
        steady_normal_force_n={
            n: f for win, r in zip(cs.windows, results) for copy in win.copies
            for n, f in zip(copy, r.info.extra["steady_normal_force_n"])
        },
    )  # fmt: skip
    return PassResult(
        info=info, t_s=first.t_s, x_m=first.x_m, q=q, spin_perturbation_rad_s=first.spin_perturbation_rad_s,
        wear_s_m=first.wear_s_m, wear_depth_m=wear, wall_time_s=sum(r.merged.wall_time_s for r in results), **cat,
    )  # fmt: skip


def run_consist_pass(
    cs: ConsistSystem,
    roughness,
    x0: float,
    wear_law=None,
    scenario: str = "",
    progress=False,
    workers: int | None = None,
):
    """Run every window once from ``x0`` [m] (leading axle of each bogie) → :class:`ConsistPassResult`.

    The windows are independent passes: they run in ``workers`` threads (default: one per core,
    at most one per window; the stepping kernel releases the GIL)."""
    import os
    from concurrent.futures import ThreadPoolExecutor

    def one(w):
        return run_vehicle_pass(w.system, roughness, x0, wear_law, scenario=scenario, progress=progress)

    n = min(len(cs.windows), workers or os.cpu_count() or 1)
    if n <= 1:
        results = tuple(map(one, cs.windows))
    else:
        with ThreadPoolExecutor(max_workers=n) as pool:
            results = tuple(pool.map(one, cs.windows))
    return ConsistPassResult(cs, results, merge_consist(cs, results))
