"""One pass of several wheelsets on one track (``kernel_multi``): the joint steady state, the
stepper, and the results — one merged :class:`PassResult` of all 2W contacts (named
``ws1.left`` …, what observers record) and one per wheelset (its own positions x − d_w and its
wear, what the growth loop accumulates on the rails).
"""

from __future__ import annotations

import time
import weakref
from dataclasses import dataclass, replace
from types import SimpleNamespace

import numpy as np

from ..errors import IntegrationError
from ..roughness_profile import RoughnessProfile
from . import kernel_multi as km
from . import kernel_track as kt
from .checks import check_time_step
from .contact_frame import to_global, track_loads
from .contact_law import FIT, GAMMA, N_FILTERED, N_POLES
from .discretise import conjugate_half, wheelset_discrete
from .kernel import RoughnessArrays
from .result import ContactInfo, PassInfo, PassResult
from .run import (
    STATUS,
    _q_of,
    check_roughness,
    filter_inputs,
    roughness_at,
    steady_loads,
    step_through,
    wear_along_rail,
)
from .steady import lateral_offset, steady_state, track_shapes
from .vehicle_system import N_JOURNAL, VehicleSystem


@dataclass
class VehiclePassResult:
    """``merged``: all contacts (x_m of the leading wheelset, contact c at x_m − offset_m);
    ``wheelsets``: one PassResult per wheelset (x_m its own contact position, its wear)."""

    merged: PassResult
    wheelsets: tuple[PassResult, ...]
    names: tuple[str, ...]

    @property
    def info(self) -> PassInfo:
        return self.merged.info

    def save(self, out_dir):
        return self.merged.save(out_dir)


def joint_steady(vsys: VehicleSystem, x0: float, roughness: RoughnessProfile, tol: float = 1e-10, max_iter: int = 30):
    """Steady states of all wheelsets on the shared track (lead at ``x0`` [m]): each wheelset's
    steady state with the static rail deflection of the others under its contacts, by
    Gauss–Seidel until no force changes by more than ``tol`` relative. Returns (states, η of the
    track (n_t,) under all loads)."""
    W = vsys.n_wheelsets
    om2 = np.maximum(vsys.track.omega**2, 1e-12)
    shapes = [track_shapes(s, x0 - d) for s, d in zip(vsys.systems, vsys.offset_m)]
    etas = [np.zeros(len(om2)) for _ in range(W)]
    states = [None] * W
    for _ in range(max_iter):
        change = 0.0
        for w, (s, d) in enumerate(zip(vsys.systems, vsys.offset_m)):
            sz, sy = shapes[w]
            others = sum((etas[v] for v in range(W) if v != w), np.zeros(len(om2)))
            ss = steady_state(s, x0 - d, roughness_at(roughness, x0 - d), rail_offset_m=sz @ others)
            if states[w] is not None:
                change = max(change, float(np.max(np.abs(ss.F - states[w].F)) / max(np.max(np.abs(ss.F)), 1.0)))
            else:
                change = np.inf
            states[w] = ss
            fy, fz = track_loads(ss.F, s.contact.consts[:, GAMMA])
            etas[w] = -(sz.T @ fz + sy.T @ fy) / om2
        if change <= tol or W == 1:
            return states, sum(etas)
    raise IntegrationError(
        f"the joint steady state of {W} wheelsets did not converge ({change:.2e} after {max_iter} sweeps)"
    )


_MEMO: dict[int, dict] = {}


def _memo(obj, key, make):
    """``make()`` memoised per (object, key); the entry goes with the object. The parts of a
    system (wheelset, track directions) outlive the per-pass vehicle system that wraps them, so
    a growth study discretises them once, not once per pass."""
    cache = _MEMO.get(id(obj))
    if cache is None:
        cache = _MEMO[id(obj)] = {}
        weakref.finalize(obj, _MEMO.pop, id(obj), None)
    if key not in cache:
        cache[key] = make()
    return cache[key]


def _discrete(vsys: VehicleSystem, h: float):
    """Per-wheelset propagators of [contact forces, journal forces] → [contacts, δΩ, yaw, journals],
    the frames' and the track's, memoised per (part, h)."""
    wheel = []
    for s, Bj, Cj in zip(vsys.systems, *_journals(vsys)):
        w = s.wheelset

        def make(w=w, Bj=Bj, Cj=Cj):
            aug = SimpleNamespace(
                lam=w.lam, V=w.V, Vinv=w.Vinv, B=np.hstack([w.B, Bj]), b0=w.b0, C=np.vstack([w.C, Cj])
            )
            return wheelset_discrete(aug, h)

        wheel.append(_memo(w, ("wheelset", h, Bj.shape, Bj.tobytes(), Cj.tobytes(), w.b0.tobytes()), make))
    frames = [
        wheelset_discrete(SimpleNamespace(lam=f.lam, V=f.V, Vinv=f.Vinv, B=f.B, b0=f.b0, C=f.C), h) for f in vsys.frames
    ]
    tp = vsys.track
    tz = _memo(tp.cz, ("track", h, "u"), lambda: kt.track_dir(tp.cz, h, "u"))
    ty = _memo(tp.cy, ("track", h, "v"), lambda: kt.track_dir(tp.cy, h, "v"))
    return wheel, frames, tz, ty


def _journals(vsys: VehicleSystem):
    """The journal-force inputs and journal-motion outputs the kernel needs: none without a frame
    (the single-wheelset pass would otherwise carry 12 output rows it never reads through every
    sampled step)."""
    if vsys.frames:
        return vsys.journal_B, vsys.journal_C
    return (
        tuple(np.zeros((B.shape[0], 0)) for B in vsys.journal_B),
        tuple(np.zeros((0, C.shape[1])) for C in vsys.journal_C),
    )


def _pad(arrs, m, dtype=complex):
    out = np.zeros((len(arrs), m) + arrs[0].shape[1:], dtype=dtype)
    for i, a in enumerate(arrs):
        out[i, : len(a)] = a
    return out


class VehiclePassStepper:
    """The discretised vehicle system and its state (``kernel_multi``); ``advance(n)`` steps it."""

    def __init__(self, vsys: VehicleSystem, roughness: RoughnessProfile, x0: float, n_steps: int):
        st = vsys.settings
        self.vsys, self.roughness, self.x0 = vsys, roughness, x0
        self.h, self.V = st.dt_s, vsys.speed_m_s
        self.sample_every, self.n_steps = st.sample_every, n_steps
        W = vsys.n_wheelsets
        self.steady, eta = joint_steady(vsys, x0, roughness)
        wheel, frames, self.tz, self.ty = _discrete(vsys, self.h)
        m = max(len(d[0]) for d in wheel)
        E, P1, P2, Bt, b0t, Z, Cw, Sw, wjs = [], [], [], [], [], [], [], [], []
        for s, (e, p1, p2, bt, _, cw, sw), ss, Cj in zip(vsys.systems, wheel, self.steady, _journals(vsys)[1]):
            w = s.wheelset
            keep, _ = conjugate_half(w.lam)
            E.append(e), P1.append(p1), P2.append(p2), Bt.append(bt)
            b0t.append((w.Vinv @ steady_loads(s, ss)).astype(complex)[keep])
            Z.append((w.Vinv @ ss.X).astype(complex)[keep])
            Cw.append(cw.T), Sw.append(sw[:, :6]), wjs.append(Cj @ ss.X)
        self.E, self.P1, self.P2 = _pad(E, m), _pad(P1, m), _pad(P2, m)
        self.Bt, self.b0t, self.Z = _pad(Bt, m), _pad(b0t, m), _pad(Z, m)
        self.Cw = np.ascontiguousarray(np.transpose(_pad(Cw, m), (0, 2, 1)))
        self.Sw = np.ascontiguousarray(np.array(Sw))
        self.wjs = np.array(wjs)
        self.m = m
        # frames: global journal columns / rows per wheelset
        nfr = max(len(frames), 1)
        mf = max([len(f[0]) for f in frames] + [1])
        self.Ef = np.zeros((nfr, mf), complex)
        self.P1f, self.P2f = np.zeros_like(self.Ef), np.zeros_like(self.Ef)
        self.Btf = np.zeros((nfr, mf, N_JOURNAL * W), complex)
        self.Cf = np.zeros((nfr, 6 * W, mf), complex)
        for i, (fp, (e, p1, p2, bt, _, cw, _)) in enumerate(zip(vsys.frames, frames)):
            k = len(e)
            self.Ef[i, :k], self.P1f[i, :k], self.P2f[i, :k] = e, p1, p2
            for loc, w in enumerate(fp.wheelsets):
                self.Btf[i, :k, N_JOURNAL * w : N_JOURNAL * (w + 1)] = bt[:, N_JOURNAL * loc : N_JOURNAL * (loc + 1)]
                self.Cf[i, 6 * w : 6 * w + 6, :k] = cw[6 * loc : 6 * loc + 6]
        self.frame_of = np.asarray(vsys.frame_of, dtype=np.int64)
        tp = vsys.track
        self.Zz = np.ascontiguousarray(tp.cz.modal_state(eta[tp.idx_z], np.zeros(len(tp.idx_z))))
        self.Zy = np.ascontiguousarray(tp.cy.modal_state(eta[tp.idx_y], np.zeros(len(tp.idx_y))))
        self.F = np.concatenate([ss.F for ss in self.steady])
        self.F_prev, self.fss = self.F.copy(), self.F.copy()
        self.eta0 = np.array([ss.eta0 for ss in self.steady])
        self.res_z = np.ascontiguousarray(np.repeat(tp.res_z[None], W, axis=0))
        self.uf = np.ascontiguousarray(
            np.vstack(
                [
                    filter_inputs(s, ss, roughness_at(roughness, x0 - d))
                    for s, ss, d in zip(vsys.systems, self.steady, vsys.offset_m)
                ]
            )
        )
        self.xf = np.ascontiguousarray(np.repeat(self.uf[:, :, None], N_POLES, axis=2))
        self.Zfr = np.zeros((nfr, mf), complex)
        self.fj = np.zeros((W, 6))
        self.fj_prev = np.zeros((W, 6))
        self.wj = np.zeros((W, N_JOURNAL))
        self.f_limit = 1e3 * max(max(s.vehicle.axle_load_n / 2 for s in vsys.systems), 1.0)
        self.dy0 = np.concatenate(
            [lateral_offset(s, ss, eta, x0 - d) for s, ss, d in zip(vsys.systems, self.steady, vsys.offset_m)]
        )
        self.dy = np.zeros(2 * W)
        self.dy_prev = np.zeros(2 * W)
        self.FL = self.F.copy()
        self.rough_vals = np.ascontiguousarray(roughness.values_m)
        self.n_iter = np.zeros(1, dtype=np.int64)
        n = n_steps // self.sample_every
        nc = 2 * W
        self.out = km.MultiSamples(
            t=np.zeros(n), x=np.zeros(n), F=np.zeros((n, 6 * W)), aux=np.zeros((n, 6 * W)),
            creep=np.zeros((n, nc, 3)), uw=np.zeros((n, nc, 3)), ur=np.zeros((n, nc, 3)), rough=np.zeros((n, nc)),
            Z=np.zeros((n, W, m), complex), w=np.zeros((n, W, self.Cw.shape[1])), fj=np.zeros((n, W, 6)),
            dy=np.zeros((n, nc)),
        )  # fmt: skip
        self.done = 0
        self.sampled = 0
        assert N_FILTERED == self.uf.shape[1]

    def _consts(self) -> np.ndarray:
        """The contacts' constants now (read at each advance: an analysis may change them between chunks)."""
        return np.ascontiguousarray(np.vstack([s.contact.consts for s in self.vsys.systems]))

    def track_state(self, direction: str = "z") -> tuple[np.ndarray, np.ndarray]:
        """Real modal track state (η, η̇) of the vertical (``z``) or lateral (``y``) modes now."""
        tp = self.vsys.track
        return tp.cz.real_state(self.Zz) if direction == "z" else tp.cy.real_state(self.Zy)

    def advance(self, k: int) -> int:
        tp = self.vsys.track
        views = km.MultiSamples(*(arr[self.sampled :] for arr in self.out))
        status, reached = km.run_multi(
            k, self.sample_every, self.h, self.V, self.x0, self.done * self.h,
            km.MultiWheelsetArrays(self.E, self.P1, self.P2, self.Bt, self.b0t, self.Cw, self.Sw,
                                   np.asarray(self.vsys.offset_m, float), self.wjs),
            km.MultiTrackArrays(self.tz, self.ty, tp.node_x, tp.res_x[0], tp.res_x[1] - tp.res_x[0], self.res_z),
            km.MultiContactArrays(self._consts(), self.eta0, self.f_limit, FIT, self.dy0),
            RoughnessArrays(self.roughness.s0_m, self.roughness.ds_m, self.rough_vals),
            km.FrameArrays(self.Ef, self.P1f, self.P2f, self.Btf, self.Cf, self.frame_of),
            km.MultiState(self.Z, self.Zz, self.Zy, self.F, self.F_prev, self.fss, self.n_iter, self.xf, self.uf,
                          self.Zfr, self.fj, self.fj_prev, self.wj, self.dy, self.dy_prev, self.FL),
            views,
        )  # fmt: skip
        if status != 0:
            t_fail = (self.done + reached + 1) * self.h
            lead = " (x of the leading wheelset)" if self.vsys.n_wheelsets > 1 else ""
            raise IntegrationError(
                f"pass stopped at t = {t_fail:.6g} s (x = {self.x0 + self.V * t_fail:.4f} m): {STATUS[status]}. "
                f"Time step {self.h:g} s; check the roughness (loss of contact is allowed, a jump of several mm "
                f"or a non-finite value is not), the contact stiffness and pass.dt_s{lead}."
            )
        new = (self.done + k) // self.sample_every - self.done // self.sample_every
        self.done += k
        self.sampled += new
        return new


def vehicle_pass_info(vsys: VehicleSystem, n_steps: int, x0: float, scenario: str = "", geometry=None) -> PassInfo:
    st = vsys.settings
    contacts = tuple(
        ContactInfo(f"{name}.{r}", r, tuple(p), wheelset=name, offset_m=float(d))
        for s, name, d in zip(vsys.systems, vsys.names, vsys.offset_m)
        for r, p in zip(s.contact.rails, s.contact.points)
    )
    w = vsys.systems[0].wheelset
    return PassInfo(
        scenario=scenario, speed_m_s=vsys.speed_m_s, spin_rad_s=w.spin_rad_s, dt_s=st.dt_s,
        sample_every=st.sample_every, duration_s=n_steps * st.dt_s, x0_m=x0, contacts=contacts,
        n_wheelset_modes=w.ws.n_modes, wheelset_mode_f_hz=w.ws.modes.f_hz.copy(), geometry=geometry,
    )  # fmt: skip


def _wheelset_chunk(vsys: VehicleSystem, o: km.MultiSamples, w: int) -> dict:
    s = vsys.systems[w]
    nw = len(s.wheelset.lam)
    keep, _ = conjugate_half(s.wheelset.lam)
    F = o.F[:, 6 * w : 6 * w + 6]
    sl = slice(2 * w, 2 * w + 2)
    return {
        "t_s": o.t,
        "x_m": o.x - vsys.offset_m[w],
        "normal_force_n": F[:, [2, 5]],
        "fx_n": F[:, [0, 3]],
        "fy_n": F[:, [1, 4]],
        "mz_nm": o.aux[:, 6 * w : 6 * w + 6][:, [2, 5]],
        "xi": o.creep[:, sl, 0],
        "eta": o.creep[:, sl, 1],
        "phi_1_m": o.creep[:, sl, 2],
        # the kernel's wheel rows are in the contact frames: the recorded displacement is global
        "wheel_disp_m": to_global(o.uw[:, sl].reshape(len(o.t), 6), s.contact.consts[:, GAMMA]).reshape(-1, 2, 3),
        "rail_disp_m": o.ur[:, sl],
        "roughness_m": o.rough[:, sl],
        "q": _q_of(s, o.Z[:, w, : len(keep)]) if nw else np.zeros((len(o.t), 0)),
        "spin_perturbation_rad_s": o.w[:, w, 12],
        "lateral_shift_m": o.dy[:, sl],
    }


def merged_chunk(vsys: VehicleSystem, o: km.MultiSamples) -> dict:
    """All contacts side by side (the observers' chunk): per-contact arrays (n, 2W), q (n, W·n_modes)
    of the wheelsets in order, the spin perturbation of the leading wheelset."""
    parts = [_wheelset_chunk(vsys, o, w) for w in range(vsys.n_wheelsets)]
    out = {"t_s": o.t, "x_m": o.x}
    for key in parts[0]:
        if key in ("t_s", "x_m"):
            continue
        if key == "spin_perturbation_rad_s":
            out[key] = parts[0][key]
        else:
            out[key] = np.concatenate([p[key] for p in parts], axis=1)
    return out


def run_vehicle_pass(
    vsys: VehicleSystem,
    roughness: RoughnessProfile,
    x0: float,
    wear_law=None,
    observers=(),
    scenario: str = "",
    geometry=None,
    progress: bool = False,
    chunk_steps: int = 2000,
) -> VehiclePassResult:
    """One pass of ``settings.duration_s`` from the joint steady state, leading contacts at ``x0`` [m]."""
    st = vsys.settings
    n_steps = int(round(st.duration_s / st.dt_s))
    for s in vsys.systems:
        check_time_step(s)
    d_max = float(np.max(vsys.offset_m))
    check_roughness(roughness, x0 - d_max, x0 + vsys.speed_m_s * st.duration_s)
    t_wall = time.perf_counter()
    stepper = VehiclePassStepper(vsys, roughness, x0, n_steps)
    info = vehicle_pass_info(vsys, n_steps, x0, scenario, geometry)
    for ob in observers:
        ob.on_start(info)
    t_setup = time.perf_counter() - t_wall
    t_step = step_through(
        stepper, n_steps, st.sample_every, observers, lambda sl: merged_chunk(vsys, km.MultiSamples(*sl)), progress,
        chunk_steps,
    )  # fmt: skip
    info.extra.update(
        setup_time_s=t_setup,
        stepping_time_s=t_step,
        n_steps=n_steps,
        n_wheelsets=vsys.n_wheelsets,
        contact_iterations_per_step=float(stepper.n_iter[0]) / max(n_steps, 1),
        steady_eta0=[ss.eta0 for ss in stepper.steady],
        steady_normal_force_n=[ss.F[[2, 5]].tolist() for ss in stepper.steady],
        longitudinal=vsys.systems[0].operating.longitudinal,
        steady_axle_torque_nm=[ss.axle_torque_nm for ss in stepper.steady],
    )
    wall = time.perf_counter() - t_wall
    per = []
    for w, s in enumerate(vsys.systems):
        c = _wheelset_chunk(vsys, stepper.out, w)
        s_grid, depth = wear_along_rail(s, c, wear_law)
        wi = replace(info, contacts=info.contacts[2 * w : 2 * w + 2], x0_m=x0 - float(vsys.offset_m[w]))
        per.append(PassResult(info=wi, wear_s_m=s_grid, wear_depth_m=depth, wall_time_s=wall, **c))
    merged = PassResult(
        info=info,
        wear_s_m=per[0].wear_s_m,
        wear_depth_m=np.vstack(
            [
                np.array([np.interp(per[0].wear_s_m, p.wear_s_m, d, left=0.0, right=0.0) for d in p.wear_depth_m])
                for p in per
            ]
        ),
        wall_time_s=wall,
        **merged_chunk(vsys, stepper.out),
    )
    result = VehiclePassResult(merged, tuple(per), vsys.names)
    for ob in observers:
        ob.on_end(merged)
    result.stepper = stepper
    return result
