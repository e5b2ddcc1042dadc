"""The naive route: the same coupled equations as one ODE for scipy ``solve_ivp``.

Used as the reference solution in tests and as the comparison in the benchmark. It shares
the assembled matrices with the production path but none of its discretisation: the track
shapes come from ``TrackModalModel.shape_at`` at every evaluation, the creep lag is an ODE
state ḟ = (f_ss − f)/τ, and the contact forces are evaluated from the state (explicitly).
The static correction in series would make that an algebraic loop, so the reference
requires ``settings.static_correction = False``.

State: [X_w (m), η_z, η̇_z, η_y, η̇_y, f_lag (4), x_f (n_f)]; x_f the input-filter states of
``non_steady.model: exact_fit`` (``contact_law.TRANSIENT``), [contact][input N, ξ, η, φ][pole]
(n_f = 2 · 4 · 3, only when a contact has them), ẋ = (u − x)/(τ_i a/V) (frozen without contact).
The contact geometry follows Δy (``contact_law.geometry_shift``) at every evaluation, where the
kernel extrapolates it over the step.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from ..errors import ModelError
from ..roughness_profile import RoughnessProfile
from .assembly import N_OUT_PER_CONTACT, CoupledSystem
from .contact_frame import global_lateral, rail_normal, rail_tangent, track_loads
from .contact_law import (
    FIT,
    FIT_OF_INPUT,
    GAMMA,
    N_FILTERED,
    N_POLES,
    TAU_UNIT,
    TRANSIENT,
    contact_forces_at,
    contact_lag_time,
    filter_output,
    filter_time,
    geometry_shift,
    rotate_by,
)
from .run import filter_inputs, roughness_at, steady_loads
from .steady import contact_law, contact_quantities, lateral_offset, steady_state


def n_filter_states(system: CoupledSystem) -> int:
    """Number of input-filter states of the reference / linearisation state (0 without ``TRANSIENT``)."""
    return 2 * N_FILTERED * N_POLES if np.any(system.contact.consts[:, TRANSIENT] > 0.5) else 0


class ReferenceODE:
    """Right-hand side of the coupled pass for ``solve_ivp`` (see module docstring)."""

    def __init__(self, system: CoupledSystem, roughness: RoughnessProfile, x0: float):
        if np.any(system.track.res_z != 0):
            raise ModelError("the solve_ivp reference needs settings.static_correction = False")
        self.sys, self.rough, self.x0 = system, roughness, x0
        w, tp = system.wheelset, system.track
        self.m = len(w.lam)
        self.nz, self.ny = len(tp.idx_z), len(tp.idx_y)
        self.om_z, self.D_z = tp.omega[tp.idx_z], tp.D_z
        self.om_y, self.D_y = tp.omega[tp.idx_y], tp.D_y
        self.n_evals = 0
        # the operating point: springs centred on the steady state at x0, its angle of attack
        self.steady = steady_state(system, x0, roughness_at(roughness, x0))
        self.b0 = steady_loads(system, self.steady)
        self.eta0 = self.steady.eta0
        self.lagged = bool(np.any(system.contact.consts[:, TAU_UNIT] > 0))
        self.nf = n_filter_states(system)
        self.filtered = system.contact.consts[:, TRANSIENT] > 0.5
        self.fit_tau = FIT[list(FIT_OF_INPUT), 0]  # (N_FILTERED, N_POLES) τ_i of each input
        self.fit_c = FIT[list(FIT_OF_INPUT), 1]
        self.gammas = tuple(float(g) for g in system.contact.consts[:, GAMMA])
        self.dy0 = lateral_offset(system, self.steady, self.steady.eta[:, 0], x0)

    def initial_state(self) -> np.ndarray:
        ss = self.steady
        tp = self.sys.track
        lag = ss.F[[0, 1, 3, 4]]
        uf = filter_inputs(self.sys, ss, roughness_at(self.rough, self.x0))
        xf = np.repeat(uf[:, :, None], N_POLES, axis=2).ravel() if self.nf else np.zeros(0)
        return np.concatenate(
            [ss.X, ss.eta[tp.idx_z, 0], np.zeros(self.nz), ss.eta[tp.idx_y, 0], np.zeros(self.ny), lag, xf]
        )

    def _split(self, u):
        m, nz, ny = self.m, self.nz, self.ny
        X = u[:m]
        ez, vz = u[m : m + nz], u[m + nz : m + 2 * nz]
        o = m + 2 * nz
        ey, vy = u[o : o + ny], u[o + ny : o + 2 * ny]
        return X, ez, vz, ey, vy, u[o + 2 * ny : o + 2 * ny + 4]

    def _filters(self, u) -> np.ndarray:
        """Input-filter states (2, N_FILTERED, N_POLES) (zeros without them)."""
        if not self.nf:
            return np.zeros((2, N_FILTERED, N_POLES))
        return u[len(u) - self.nf :].reshape(2, N_FILTERED, N_POLES)

    def _raw_inputs(self, Fss, q) -> np.ndarray:
        """Inputs (N, ξ, η, φ) (2, N_FILTERED) of the law."""
        return np.column_stack([Fss[[2, 5]], q[:, 1:]])

    def forces(self, t, u):
        """(F (6), steady creep forces (6), contact quantities (2, 4), shapes) at (t, u)."""
        sys = self.sys
        w, tp, cp = sys.wheelset, sys.track, sys.contact
        X, ez, vz, ey, vy, lag = self._split(u)
        x = self.x0 + sys.speed_m_s * t
        sz = np.array([tp.tm.shape_at(x, r, "z")[tp.idx_z] for r in cp.rails])
        sy = np.array([tp.tm.shape_at(x, r, "y")[tp.idx_y] for r in cp.rails])
        g = self.gammas
        rail_n = [rail_normal(g[c], sy[c] @ ey, sz[c] @ ez) for c in range(2)]
        rail_vt = [rail_tangent(g[c], sy[c] @ vy, sz[c] @ vz) for c in range(2)]
        yw = w.C @ X
        q = contact_quantities(sys, yw, rail_n, rail_vt, roughness_at(self.rough, x), self.eta0)
        # the geometry following the lateral motion (``contact_law.geometry_shift``), continuous in time
        dg = np.zeros(2)
        for c in range(2):
            dy = (
                global_lateral(g[c], yw[N_OUT_PER_CONTACT * c + 1], yw[N_OUT_PER_CONTACT * c + 2])
                - sy[c] @ ey
                - self.dy0[c]
            )
            dxi, dphi, dg[c] = geometry_shift(cp.consts[c], dy)
            q[c, 1] += dxi
            q[c, 3] += dphi
        Fss = contact_law(sys, q)
        F = Fss.copy()
        if self.lagged:
            F[[0, 1, 3, 4]] = lag
        if self.nf:
            xf, uin = self._filters(u), self._raw_inputs(Fss, q)
            for c in np.flatnonzero(self.filtered):
                uo = filter_output(uin[c], *xf[c].T, *self.fit_c.T)
                F[3 * c], F[3 * c + 1], _ = contact_forces_at(cp.consts[c], Fss[3 * c + 2], *uo)
        for c in range(2):
            F[3 * c + 1], F[3 * c + 2] = rotate_by(F[3 * c + 1], F[3 * c + 2], dg[c])
        return F, Fss, q, sz, sy

    def __call__(self, t, u):
        self.n_evals += 1
        sys = self.sys
        w, cp = sys.wheelset, sys.contact
        X, ez, vz, ey, vy, lag = self._split(u)
        F, Fss, q, sz, sy = self.forces(t, u)
        dX = w.A @ X + w.B @ F + self.b0
        fy, fz = track_loads(F, self.gammas)
        gz = -(sz.T @ fz)
        gy = -(sy.T @ fy)
        az = gz - self.D_z @ vz - self.om_z**2 * ez
        ay = gy - self.D_y @ vy - self.om_y**2 * ey
        dlag = np.zeros(4)
        for c in range(2):
            tau = contact_lag_time(cp.consts[c], Fss[3 * c + 2])
            if tau > 0:
                dlag[2 * c : 2 * c + 2] = (Fss[3 * c : 3 * c + 2] - lag[2 * c : 2 * c + 2]) / tau
        dxf = np.zeros((2, N_FILTERED, N_POLES))
        if self.nf:
            xf = self._filters(u)
            uin = self._raw_inputs(Fss, q)
            for c in np.flatnonzero(self.filtered):
                tau = filter_time(cp.consts[c], Fss[3 * c + 2], self.fit_tau, sys.speed_m_s)  # (N_FILTERED, N_POLES)
                if Fss[3 * c + 2] > 0:
                    dxf[c] = (uin[c][:, None] - xf[c]) / tau
        return np.concatenate([dX, vz, az, vy, ay, dlag, dxf.ravel()[: self.nf]])


def reference_pass(
    system: CoupledSystem,
    roughness: RoughnessProfile,
    x0: float,
    t_end: float,
    t_eval: np.ndarray,
    method: str = "DOP853",
    rtol: float = 1e-9,
    atol: float = 1e-12,
):
    """Integrate with solve_ivp; returns (sol, ode) where ``ode.forces(t, y)`` recovers the forces."""
    ode = ReferenceODE(system, roughness, x0)
    u0 = ode.initial_state()
    sol = solve_ivp(ode, (0.0, t_end), u0, method=method, rtol=rtol, atol=atol, t_eval=t_eval)
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    return sol, ode
