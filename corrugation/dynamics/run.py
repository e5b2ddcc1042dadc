"""One coupled pass: discretise, start from the steady state, step the kernel in chunks,
notify observers between chunks, and return a :class:`PassResult`.

``run_pass`` is a function of (system, roughness, wear law): it does not change ``system``
(the steady state's spring offsets and angle of attack are this pass's own), and observers
only watch. The stepping is ``kernel_multi``'s (one wheelset under a fixed frame,
``run_multi``), whose step propagators are memoised per (system, step) outside the system.
"""

from __future__ import annotations

import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ..errors import IntegrationError
from ..roughness_profile import RoughnessProfile
from . import kernel
from .assembly import CoupledSystem
from .checks import check_time_step
from .contact_frame import to_global
from .contact_law import GAMMA, N_FILTERED
from .discretise import conjugate_half
from .result import ContactInfo, PassInfo, PassResult
from .steady import contact_quantities

#: kernel status codes (kernel module docstring) → reason
STATUS = {
    1: "the state became non-finite",
    2: "the implicit contact solution (Newton) did not converge",
    3: "a contact force exceeded 1000 × the static wheel load",
    4: "the contact point left the modelled track",
}


def steady_loads(system: CoupledSystem, ss) -> np.ndarray:
    """Constant loads b0 (m,) of the wheelset state equation with the vertical/lateral springs
    centred on the steady state ``ss`` (the loads alone plus the springs' offset there)."""
    w = system.wheelset
    nq = len(w.q_index)
    b0 = w.b0_loads.copy()
    b0[nq : nq + w.ws.n_modes] += ss.spring_offset
    return b0


def check_roughness(rough: RoughnessProfile, x_start: float, x_end: float) -> None:
    """Refuse roughness that is not finite or does not cover the run."""
    s = rough.s_m
    if s[0] > x_start or s[-1] < x_end:
        raise IntegrationError(
            f"the roughness covers [{s[0]:.3f}, {s[-1]:.3f}] m, not the run [{x_start:.3f}, {x_end:.3f}] m"
        )
    sel = (s >= x_start) & (s <= x_end)
    bad = ~np.isfinite(rough.values_m[:, sel])
    if bad.any():
        rail, i = np.argwhere(bad)[0]
        raise IntegrationError(f"the roughness of rail {rough.rails[rail]!r} is not finite at s = {s[sel][i]:.4f} m")


def roughness_at(rough: RoughnessProfile, x: float) -> np.ndarray:
    return np.array([np.interp(x, rough.s_m, rough.values_m[i]) for i in range(2)])


def filter_inputs(system: CoupledSystem, ss, roughness_at_x) -> np.ndarray:
    """Inputs (N, ξ, η, φ) (2, N_FILTERED) of the contact law at the steady state ``ss``: the
    steady value of every input-filter state (``contact_law.TRANSIENT``)."""
    q = contact_quantities(
        system, system.wheelset.C @ ss.X, ss.rail_n_m, np.zeros(2), np.asarray(roughness_at_x, float), ss.eta0
    )
    out = np.zeros((2, N_FILTERED))
    out[:, 0] = ss.F[[2, 5]]
    out[:, 1:] = q[:, 1:]
    return out


def pass_info(system: CoupledSystem, n_steps: int, x0: float, scenario: str = "", geometry=None) -> PassInfo:
    st = system.settings
    w = system.wheelset
    contacts = tuple(
        ContactInfo(n, r, tuple(p))
        for n, r, p in zip(system.contact.names, system.contact.rails, system.contact.points)
    )
    return PassInfo(
        scenario=scenario,
        speed_m_s=system.speed_m_s,
        spin_rad_s=w.spin_rad_s,
        dt_s=st.dt_s,
        sample_every=st.sample_every,
        duration_s=n_steps * st.dt_s,
        x0_m=x0,
        contacts=contacts,
        n_wheelset_modes=w.ws.n_modes,
        wheelset_mode_f_hz=w.ws.modes.f_hz.copy(),
        geometry=geometry,
    )


class PassStepper:
    """The discretised system and its state; ``advance(n)`` steps the kernel (``kernel_multi``
    with one wheelset under a fixed frame).

    Samples of every ``sample_every``-th step accumulate in ``out`` (:class:`kernel.Samples`,
    preallocated for the whole pass); the state (wheelset modal ``Z``, forces ``F``, the track by
    :meth:`track_state`) is readable between calls (used by tests and analyses)."""

    def __init__(self, system: CoupledSystem, roughness: RoughnessProfile, x0: float, n_steps: int):
        from .run_multi import VehiclePassStepper
        from .vehicle_system import single_wheelset

        self.system, self.roughness, self.x0 = system, roughness, x0
        self.h, self.V = system.settings.dt_s, system.speed_m_s
        self.sample_every = system.settings.sample_every
        self.n_steps = n_steps
        self._multi = VehiclePassStepper(single_wheelset(system), roughness, x0, n_steps)
        self.steady = self._multi.steady[0]
        mo = self._multi.out
        m = len(conjugate_half(system.wheelset.lam)[0])
        n_out = system.wheelset.C.shape[0]
        self.out = kernel.Samples(
            mo.t, mo.x, mo.F, mo.aux, mo.creep, mo.uw, mo.ur, mo.rough, mo.Z[:, 0, :m], mo.w[:, 0, :n_out], mo.dy
        )
        self.Z = self._multi.Z[0, :m]
        self.F = self._multi.F
        self.n_iter = self._multi.n_iter

    @property
    def done(self) -> int:
        return self._multi.done

    @property
    def f_limit(self) -> float:
        """Force [N] beyond which the pass stops (status 3)."""
        return self._multi.f_limit

    @f_limit.setter
    def f_limit(self, value: float) -> None:
        self._multi.f_limit = float(value)

    @property
    def sampled(self) -> int:
        return self._multi.sampled

    def track_state(self, direction: str = "z") -> tuple[np.ndarray, np.ndarray]:
        """Real modal track state (η, η̇) of the vertical (``z``) or lateral (``y``) modes now."""
        return self._multi.track_state(direction)

    def advance(self, k: int) -> int:
        """Step ``k`` times (k a multiple of sample_every except at the end); returns the number
        of new samples. Raises IntegrationError with the reason if the kernel stops."""
        return self._multi.advance(k)

    def wheelset_state(self) -> np.ndarray:
        """Real wheelset state X = [q_{-s}, q̇] at the current step."""
        w = self.system.wheelset
        keep, weight = conjugate_half(w.lam)
        return np.real((w.V[:, keep] * weight[None, :]) @ self.Z)


def run_pass(
    system: CoupledSystem,
    roughness: RoughnessProfile,
    x0: float,
    wear_law=None,
    observers=(),
    scenario: str = "",
    geometry=None,
    progress: bool = False,
    chunk_steps: int = 2000,
) -> PassResult:
    """Run one pass of ``system.settings.duration_s`` from the steady state at ``x0`` [m]."""
    return run_pass_stepped(system, roughness, x0, wear_law, observers, scenario, geometry, progress, chunk_steps)[0]


def run_pass_stepped(
    system: CoupledSystem,
    roughness: RoughnessProfile,
    x0: float,
    wear_law=None,
    observers=(),
    scenario: str = "",
    geometry=None,
    progress: bool = False,
    chunk_steps: int = 2000,
) -> tuple[PassResult, PassStepper]:
    """:func:`run_pass`, also returning its :class:`PassStepper` (raw kernel samples in ``out``,
    the steady state in ``steady``) for analyses of the kernel's own states."""
    st = system.settings
    n_steps = int(round(st.duration_s / st.dt_s))
    check_time_step(system)
    check_roughness(roughness, x0, x0 + system.speed_m_s * st.duration_s)
    t_wall = time.perf_counter()
    stepper = PassStepper(system, roughness, x0, n_steps)
    info = pass_info(system, n_steps, x0, scenario, geometry)
    for ob in observers:
        ob.on_start(info)
    t_setup = time.perf_counter() - t_wall
    t_step = step_through(
        stepper,
        n_steps,
        st.sample_every,
        observers,
        lambda sl: _chunk(system, kernel.Samples(*sl)),
        progress,
        chunk_steps,
    )
    info.extra.update(
        setup_time_s=t_setup,
        stepping_time_s=t_step,
        n_steps=n_steps,
        contact_iterations_per_step=float(stepper.n_iter[0]) / max(n_steps, 1),
        steady_eta0=stepper.steady.eta0,
        longitudinal=system.operating.longitudinal,
        steady_axle_torque_nm=stepper.steady.axle_torque_nm,
    )
    result = _result(system, info, stepper.out, wear_law, time.perf_counter() - t_wall)
    for ob in observers:
        ob.on_end(result)
    return result, stepper


def step_through(stepper, n_steps: int, sample_every: int, observers, make_chunk, progress: bool, chunk_steps: int):
    """Advance ``stepper`` to ``n_steps`` in chunks of about ``chunk_steps`` (a multiple of
    ``sample_every``), handing each chunk's new samples — ``make_chunk(slices of stepper.out)`` —
    to the observers between chunks; returns the stepping wall time [s]."""
    bar = _progress(n_steps, progress)
    t_step = 0.0
    chunk_steps = max(sample_every, chunk_steps - chunk_steps % sample_every)
    while stepper.done < n_steps:
        k = min(chunk_steps, n_steps - stepper.done)
        first = stepper.sampled
        t0 = time.perf_counter()
        new = stepper.advance(k)
        t_step += time.perf_counter() - t0
        if observers and new:
            chunk = make_chunk([arr[first : first + new] for arr in stepper.out])
            for ob in observers:
                ob.on_samples(chunk)
        bar.update(k)
    bar.close()
    return t_step


def _progress(total: int, enabled: bool):
    from tqdm import tqdm

    return tqdm(total=total, disable=not enabled, unit="step", desc="pass", leave=False)


def _q_of(system: CoupledSystem, Z: np.ndarray) -> np.ndarray:
    w = system.wheelset
    keep, weight = conjugate_half(w.lam)
    X = np.real(Z @ (w.V[:, keep] * weight[None, :]).T)
    q = np.zeros((len(Z), w.ws.n_modes))
    q[:, w.q_index] = X[:, : len(w.q_index)]
    return q


def _chunk(system: CoupledSystem, o: kernel.Samples) -> dict:
    """Kernel samples → the PassResult fields (the observers' chunk): forces per contact, creepages,
    displacements, modal coordinates q and the spin perturbation."""
    return {
        "t_s": o.t,
        "x_m": o.x,
        "normal_force_n": o.F[:, [2, 5]],
        "fx_n": o.F[:, [0, 3]],
        "fy_n": o.F[:, [1, 4]],
        "mz_nm": o.aux[:, [2, 5]],
        "xi": o.creep[:, :, 0],
        "eta": o.creep[:, :, 1],
        "phi_1_m": o.creep[:, :, 2],
        # the kernel's wheel rows are in the contact frames: the recorded displacement is global
        "wheel_disp_m": to_global(o.uw.reshape(len(o.t), 6), system.contact.consts[:, GAMMA]).reshape(-1, 2, 3),
        "rail_disp_m": o.ur,
        "roughness_m": o.rough,
        "q": _q_of(system, o.Z),
        "spin_perturbation_rad_s": o.w[:, -2],
        "lateral_shift_m": o.dy,
    }


def _result(system: CoupledSystem, info: PassInfo, out: kernel.Samples, wear_law, wall: float) -> PassResult:
    c = _chunk(system, out)
    s_grid, depth = wear_along_rail(system, c, wear_law)
    return PassResult(info=info, wear_s_m=s_grid, wear_depth_m=depth, wall_time_s=wall, **c)


def patch_semi_axes(contact_model, normal_force_n):
    """Hertz semi-axes (a, b) [m] of a contact at the normal forces [N] (zero in loss of contact)."""
    n13 = np.cbrt(np.maximum(normal_force_n, 0.0))
    return contact_model.hertz.a_unit_m * n13, contact_model.hertz.b_unit_m * n13


def wear_along_rail(system: CoupledSystem, c: dict, wear_law):
    """Wear depth per pass [m] along each rail at the sample positions.

    ``c`` holds the pass histories (``x_m``, ``normal_force_n``, ``fx_n``, ``fy_n``, ``xi``,
    ``eta``, each (n_t, n_c)); optional ``a_m``, ``b_m`` replace the Hertz semi-axes of the
    normal force (the growth-rate decomposition varies the patch size on its own).

    The wear law gives the patch-averaged depth of one passage of the contact over a rail
    point (rate × chord, averaged over the width); a rail point is worn during the whole
    transit of the patch, so the history is averaged with the semi-ellipse chord kernel over
    ±a (``wear.passage``: transform 2J1(κ)/κ, normalised at the record ends)."""
    x = c["x_m"]
    depth = np.zeros((2, len(x)))
    if wear_law is None or len(x) == 0:
        return x.copy(), depth
    from ..wear.assembly import wear_from_forces
    from ..wear.passage import smooth_over_patch

    V = system.speed_m_s
    if system.settings.wear_model == "local":
        return _local_wear(system, c, wear_law)
    for k, m in enumerate(system.contact.models):
        N = c["normal_force_n"][:, k]
        a, b = (c["a_m"][:, k], c["b_m"][:, k]) if "a_m" in c else patch_semi_axes(m, N)
        wr = wear_from_forces(wear_law, c["fx_n"][:, k], c["fy_n"][:, k], c["xi"][:, k], c["eta"][:, k], a, b, N, V)
        d = np.asarray(wr.mean_depth_m, dtype=float)
        dx = x[1] - x[0] if len(x) > 1 else 1.0
        a_med = float(np.median(a[a > 0])) if np.any(a > 0) else 0.0
        depth[k] = smooth_over_patch(d, dx, a_med)
    return x.copy(), depth


def _local_wear(system: CoupledSystem, c: dict, wear_law):
    """Local wear of both contacts (``wear.local``) on a common fine rail grid."""
    from ..wear.local import local_wear_resampled

    st = system.settings
    keys = ("normal_force_n", "xi", "eta", "phi_1_m") + (("a_m", "b_m") if "a_m" in c else ())
    if st.local_normal in ("nonhertz_fast", "exact"):
        keys += ("roughness_m",)  # the roughness the pass saw enters the KP / exact gap

    def one(k):
        h = {key: c[key][:, k] for key in keys}
        m = system.contact.models[k]
        return local_wear_resampled(
            c["x_m"], h, m, wear_law, system.speed_m_s, strips=st.wear_strips, normal=st.local_normal
        )

    # the two contacts' patches are independent and their kernels release the GIL: one thread each
    with ThreadPoolExecutor(max_workers=2) as pool:
        grids, depths = zip(*pool.map(one, range(len(system.contact.models))))
    s = grids[0] if len(grids[0]) >= len(grids[1]) else grids[1]
    return s.copy(), np.array([np.interp(s, g, d) for g, d in zip(grids, depths)])
