"""Linearisation of the coupled pass with casadi: state matrix, eigenvalues, stability.

The equations are those of :class:`~corrugation.dynamics.reference.ReferenceODE` (same
state layout [X_w, η_z, η̇_z, η_y, η̇_y, f_lag (4), x_f (n_f)], same contact law, same creep lag
or input filters of ``non_steady.model: exact_fit``),
written once more with casadi SX expressions so that casadi differentiates them exactly
(algorithmic differentiation, no finite-difference step). The operating point is the
steady state of :func:`~corrugation.dynamics.steady.steady_state`.

Frozen track. The contact points move along the rail, x = x0 + V t, so the track shapes
s(x) under the wheels and hence the coupled equations depend on time (sleeper passing
makes the system periodic with period spacing / V). The linearisation *freezes* x at
``x_m``: the shapes are evaluated there and held constant, which gives a time-invariant
system whose eigenvalues are the "instantaneous" ones at that position. Parametric
(Floquet) effects of the sleeper passing are therefore not captured; evaluating at
mid-span and above a sleeper brackets the variation.

Units: eigenvalues λ [1/s]; f_hz = |Im λ| / 2π is the damped frequency [Hz] (0 for a real
eigenvalue), f_natural_hz = |λ| / 2π, damping ratio ζ = −Re λ / |λ| [-].

Participation of the state groups in a mode: the dimensionless participation factors
p_k = |w_k v_k| (left eigenvector w, right eigenvector v, normalised so that wᵀv = 1;
Pérez-Arriaga et al. 1982), summed over the states of each group (a wheelset mode pair,
the vertical or lateral track modes, the creep lag) and normalised to sum 1. They are
independent of the states' units, unlike eigenvector magnitudes.

This module must not import ``corrugation.io``, ``corrugation.cli`` or ``corrugation.study``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import numpy as np
import scipy.linalg as sla

from .assembly import N_OUT_PER_CONTACT, CoupledSystem
from .contact_frame import global_lateral, rail_normal, rail_tangent, spin_about_normal, track_loads
from .contact_law import ETA0C, FIT, FIT_OF_INPUT, GAMMA, N_FILTERED, N_POLES, PHI0, TAU_UNIT, TRANSIENT, XI0, laws_for
from .reference import n_filter_states
from .run import filter_inputs, steady_loads
from .stability import StabilityResult
from .steady import lateral_offset, steady_state


# ----------------------------------------------------------------------------- contact law in casadi
def _pos_pow(x, p: float):
    """x^p for x > 0, 0 otherwise; both branches finite so the derivative never is 0·∞ (NaN)."""
    pos = x > 0
    return ca.if_else(pos, ca.if_else(pos, x, 1.0) ** p, 0.0)


def _norm2(a, b):
    """√(a² + b²), with a zero derivative (not 0·∞) at a = b = 0."""
    f2 = a * a + b * b
    return ca.if_else(f2 > 0, ca.sqrt(ca.if_else(f2 > 0, f2, 1.0)), 0.0)


#: the contact law of ``contact_law`` / ``contact.laws.scalar`` on casadi SX expressions
CA = laws_for({"pos_pow": _pos_pow, "norm2": _norm2, "select": ca.if_else})


def normal_force_ca(delta, hertz_c: float):
    """Hertz N = C max(δ, 0)^1.5 [N] for penetration δ [m] (the shared ``normal_force``)."""
    return CA.normal_force(delta, hertz_c)


def creep_forces_ca(N, xi, eta, phi, gab_unit, c_unit, c11, c22, c23, c33, mu, saturate: bool):
    """(fx, fy, mz) on the wheel [N, N, N·m]: the shared
    :func:`~corrugation.contact.laws.scalar.linear_she_scalar` on casadi expressions."""
    return CA.linear_she_scalar(N, xi, eta, phi, gab_unit, c_unit, c11, c22, c23, c33, mu, saturate)


# ----------------------------------------------------------------------------- state layout
@dataclass(frozen=True)
class StateLayout:
    """Index ranges of the ReferenceODE state (m wheelset, nz / ny track modes, 4 lag forces,
    nf input-filter states)."""

    m: int
    nz: int
    ny: int
    nf: int = 0

    @classmethod
    def of(cls, system: CoupledSystem) -> StateLayout:
        w, tp = system.wheelset, system.track
        return cls(len(w.lam), len(tp.idx_z), len(tp.idx_y), n_filter_states(system))

    @property
    def n(self) -> int:
        return self.m + 2 * self.nz + 2 * self.ny + 4 + self.nf

    @property
    def lag(self) -> slice:
        o = self.m + 2 * self.nz + 2 * self.ny
        return slice(o, o + 4)

    def filters(self, u):
        """The input-filter states as [contact][input][pole] (nested lists of u's entries)."""
        o = self.lag.stop
        return [
            [[u[o + (c * N_FILTERED + j) * N_POLES + i] for i in range(N_POLES)] for j in range(N_FILTERED)]
            for c in range(2)
        ]

    def split(self, u):
        m, nz, ny = self.m, self.nz, self.ny
        o = m + 2 * nz
        return (
            u[:m],
            u[m : m + nz],
            u[m + nz : o],
            u[o : o + ny],
            u[o + ny : o + 2 * ny],
            u[o + 2 * ny : o + 2 * ny + 4],
        )


def _rhs_expr(system: CoupledSystem, x_m: float, roughness_at_x, u, op: OperatingPoint):
    """casadi expression of ReferenceODE.__call__ at frozen position ``x_m`` for state ``u``."""
    w, tp, cp = system.wheelset, system.track, system.contact
    lay = StateLayout.of(system)
    X, ez, vz, ey, vy, lag = lay.split(u)
    sz = np.array([tp.tm.shape_at(x_m, r, "z")[tp.idx_z] for r in cp.rails]).reshape(2, lay.nz)
    sy = np.array([tp.tm.shape_at(x_m, r, "y")[tp.idx_y] for r in cp.rails]).reshape(2, lay.ny)
    rough = np.asarray(roughness_at_x, dtype=float)
    V = system.speed_m_s
    yw = ca.mtimes(ca.DM(w.C), X)
    Fss, inputs, turn = [], [], []
    for c in range(2):
        b = N_OUT_PER_CONTACT * c
        k = cp.consts[c]
        g = float(k[GAMMA])
        # the geometry following the lateral motion (``contact_law.geometry_shift``), as the reference
        dy = global_lateral(g, yw[b + 1], yw[b + 2]) - ca.dot(ca.DM(sy[c]), ey) - op.dy0[c]
        dxi, dphi, dg = CA.geometry_shift(k, dy)
        turn.append(dg)
        q = CA.contact_quantities(
            yw[b + 2],
            yw[b + 3],
            yw[b + 4],
            rail_normal(g, ca.dot(ca.DM(sy[c]), ey), ca.dot(ca.DM(sz[c]), ez)),
            rail_tangent(g, ca.dot(ca.DM(sy[c]), vy), ca.dot(ca.DM(sz[c]), vz)),
            rough[c] * math.cos(g),
            spin_about_normal(g, yw[-2], yw[-1]),
            V,
            k[XI0] + dxi,
            op.eta0 + k[ETA0C],
            k[PHI0] + dphi,
        )
        fx, fy, N, _ = CA.contact_forces(k, *q)
        Fss += [fx, fy, N]
        inputs.append([N, q[1], q[2], q[3]])
    F = list(Fss)
    lagged = _lagged(system)
    if lagged:  # as the reference: lag states are the tangential forces
        F[0], F[1], F[3], F[4] = lag[0], lag[1], lag[2], lag[3]
    dxf = []
    if lay.nf:  # as the reference: the law of the filtered inputs, the filter states' rates
        xf = lay.filters(u)
        for c in range(2):
            k = cp.consts[c]
            on = k[TRANSIENT] > 0.5
            uo = []
            for j in range(N_FILTERED):
                f = FIT_OF_INPUT[j]
                uo.append(CA.filter_output(inputs[c][j], *xf[c][j], *(float(v) for v in FIT[f, 1])))
                for i in range(N_POLES):
                    tau = CA.filter_time(k, inputs[c][0], float(FIT[f, 0, i]), V)
                    tau_safe = ca.if_else(tau > 0, tau, 1.0)
                    rate = ca.if_else(tau > 0, (inputs[c][j] - xf[c][j][i]) / tau_safe, 0.0)
                    dxf.append(rate if on else ca.SX(0.0))
            if on:
                F[3 * c], F[3 * c + 1], _ = CA.contact_forces_at(k, inputs[c][0], *uo)
    for c in range(2):
        F[3 * c + 1], F[3 * c + 2] = CA.rotate_by(F[3 * c + 1], F[3 * c + 2], turn[c])
    Fv = ca.vertcat(*F)
    dX = ca.mtimes(ca.DM(w.A), X) + ca.mtimes(ca.DM(w.B), Fv) + ca.DM(op.b0)
    om_z, om_y = tp.omega[tp.idx_z], tp.omega[tp.idx_y]
    fy_t, fz_t = track_loads(F, [float(g) for g in cp.consts[:, GAMMA]])
    gz = -ca.mtimes(ca.DM(sz.T), ca.vertcat(*fz_t))
    gy = -ca.mtimes(ca.DM(sy.T), ca.vertcat(*fy_t))
    az = gz - ca.mtimes(ca.DM(tp.D_z), vz) - ca.DM(om_z**2) * ez
    ay = gy - ca.mtimes(ca.DM(tp.D_y), vy) - ca.DM(om_y**2) * ey
    dlag = []
    for c in range(2):
        tau = CA.contact_lag_time(cp.consts[c], Fss[3 * c + 2])
        tau_safe = ca.if_else(tau > 0, tau, 1.0)
        for j in range(2):
            dlag.append(ca.if_else(tau > 0, (Fss[3 * c + j] - lag[2 * c + j]) / tau_safe, 0.0))
    return ca.vertcat(dX, vz, az, vy, ay, *dlag, *dxf), Fv


def _lagged(system: CoupledSystem) -> bool:
    return bool(np.any(system.contact.consts[:, TAU_UNIT] > 0))


@dataclass(frozen=True)
class OperatingPoint:
    """Where the system is linearised: ReferenceODE state ``u0``, the constant loads ``b0`` of the
    wheelset state equation (springs centred there) and the lateral creepage offset ``eta0`` [-]."""

    u0: np.ndarray
    b0: np.ndarray
    eta0: float
    #: (2,) [m] each contact's lateral wheel-minus-rail displacement there (the geometry's Δy = 0)
    dy0: tuple[float, float] = (0.0, 0.0)


def rhs_function(
    system: CoupledSystem, x_m: float, roughness_at_x=(0.0, 0.0), op: OperatingPoint | None = None
) -> ca.Function:
    """casadi Function ``f(u) -> (u̇, J, F)`` of the coupled equations, track frozen at ``x_m`` [m];
    F: the contact forces acting on the wheels, (fx, fy, N) × 2 [N] (lagged fx, fy when the lag is on).
    ``op``: the operating point's loads and angle of attack (default: the steady state at ``x_m``)."""
    if op is None:
        op = operating_state(system, x_m, roughness_at_x)
    lay = StateLayout.of(system)
    u = ca.SX.sym("u", lay.n)
    expr, F = _rhs_expr(system, x_m, roughness_at_x, u, op)
    return ca.Function("coupled_rhs", [u], [expr, ca.jacobian(expr, u), F], ["u"], ["udot", "J", "F"])


def operating_state(system: CoupledSystem, x_m: float, roughness_at_x=(0.0, 0.0)) -> OperatingPoint:
    """Steady state at ``x_m`` as an :class:`OperatingPoint` (state as ``ReferenceODE.initial_state``)."""
    ss = steady_state(system, x_m, np.asarray(roughness_at_x, dtype=float))
    tp = system.track
    u0 = np.concatenate(
        [
            ss.X,
            ss.eta[tp.idx_z, 0],
            np.zeros(len(tp.idx_z)),
            ss.eta[tp.idx_y, 0],
            np.zeros(len(tp.idx_y)),
            ss.F[[0, 1, 3, 4]],
            np.repeat(filter_inputs(system, ss, roughness_at_x)[:, :, None], N_POLES, axis=2).ravel()
            if n_filter_states(system)
            else np.zeros(0),
        ]
    )
    dy0 = lateral_offset(system, ss, ss.eta[:, 0], x_m)
    return OperatingPoint(u0, steady_loads(system, ss), float(ss.eta0), (float(dy0[0]), float(dy0[1])))


# ----------------------------------------------------------------------------- groups of states
def state_groups(system: CoupledSystem) -> tuple[list[str], np.ndarray]:
    """(labels, group index of each state). Wheelset: one group per mode (flexible degenerate pairs
    together, both displacement and velocity states), labelled by the mode table; then "track z",
    "track y", "creep lag <contact>"."""
    w = system.wheelset
    modes = w.ws.modes
    n = w.ws.n_modes
    nq = len(w.q_index)
    lay = StateLayout.of(system)
    labels: list[str] = []
    mode_group = -np.ones(n, dtype=int)
    for i in range(n):
        if mode_group[i] >= 0:
            continue
        rigid = modes.kind[i] == "rigid" and bool(modes.rigid_motion)
        if rigid:
            lab = f"wheelset rigid {modes.rigid_motion[i]}"
        else:
            lab = f"wheelset {modes.kind[i]} n={int(modes.harmonic_n[i])} {modes.f_hz[i]:.0f} Hz"
        while lab in labels:
            lab += "'"
        labels.append(lab)
        mode_group[i] = len(labels) - 1
        # a flexible cos/sin pair is one travelling-wave mode of the rotating wheel; the rigid
        # pairs (translation_z/x, roll/yaw) are distinct canonical motions and stay apart
        p = modes.pair[i] if len(modes.pair) else -1
        if p >= 0 and mode_group[p] < 0 and not rigid:
            mode_group[p] = mode_group[i]
    g = np.zeros(lay.n, dtype=int)
    g[:nq] = mode_group[w.q_index]
    g[nq : w.n_mech] = mode_group
    if w.n_drive:
        labels.append("drivetrain")
        g[w.n_mech : lay.m] = len(labels) - 1
    o = lay.m
    for name, cnt in (("track z", lay.nz), ("track y", lay.ny)):
        labels.append(name)
        g[o : o + 2 * cnt] = len(labels) - 1
        o += 2 * cnt
    for c, cname in enumerate(system.contact.names):
        labels.append(f"creep lag {cname}")
        g[o + 2 * c : o + 2 * c + 2] = len(labels) - 1
    per = N_FILTERED * N_POLES
    for c, cname in enumerate(system.contact.names if lay.nf else ()):
        labels.append(f"contact filter {cname}")
        g[lay.lag.stop + per * c : lay.lag.stop + per * (c + 1)] = len(labels) - 1
    return labels, g


def track_mode_of_state(system: CoupledSystem) -> tuple[np.ndarray, np.ndarray]:
    """(track mode index or −1, its frequency [Hz]) per state, to name the track mode in a group."""
    tp = system.track
    lay = StateLayout.of(system)
    idx = -np.ones(lay.n, dtype=int)
    o = lay.m
    for modes in (tp.idx_z, tp.idx_y):
        idx[o : o + len(modes)] = modes
        idx[o + len(modes) : o + 2 * len(modes)] = modes
        o += 2 * len(modes)
    f = np.where(idx >= 0, tp.omega[np.maximum(idx, 0)] / (2 * np.pi), np.nan)
    return idx, f


# ----------------------------------------------------------------------------- linearisation
@dataclass
class Linearisation:
    """Linearised coupled system at the steady state, track frozen at ``x_m``.

    ``J`` (n, n) [1/s and mixed units of the state] = ∂u̇/∂u at ``u0``; ``active``: the states in
    the eigen-analysis (the creep-lag states are left out when the lag is switched off, their
    rows are then zero and they would only add λ = 0); ``eigenvalues`` [1/s] and
    ``right``/``left`` eigenvectors and ``participation`` (n_eig, n_groups) of those; ``residual`` = max |u̇(u0)| relative to the
    scale of the terms (≈ 0 at a true steady state)."""

    x_m: float
    speed_m_s: float
    J: np.ndarray
    u0: np.ndarray
    active: np.ndarray
    eigenvalues: np.ndarray
    right: np.ndarray
    left: np.ndarray  # left eigenvectors, scaled so that leftᴴ right = 1 per eigenvalue
    participation: np.ndarray
    group_labels: list[str]
    group_of_state: np.ndarray
    track_mode_f_hz: np.ndarray
    residual: float
    forces_n: np.ndarray
    operating: OperatingPoint

    @property
    def f_hz(self) -> np.ndarray:
        """Damped frequency |Im λ|/2π [Hz]."""
        return np.abs(self.eigenvalues.imag) / (2 * np.pi)

    @property
    def f_natural_hz(self) -> np.ndarray:
        return np.abs(self.eigenvalues) / (2 * np.pi)

    @property
    def damping_ratio(self) -> np.ndarray:
        mag = np.abs(self.eigenvalues)
        return np.where(mag > 0, -self.eigenvalues.real / np.where(mag > 0, mag, 1.0), 0.0)

    def dominant(self, i: int, share: float = 0.1, at_most: int = 3) -> list[tuple[str, float]]:
        """Groups with participation ≥ ``share`` in eigenvalue ``i``, largest first (at least one)."""
        p = self.participation[i]
        order = np.argsort(-p)
        out = [(self.group_labels[j], float(p[j])) for j in order[:at_most] if p[j] >= share]
        return out or [(self.group_labels[order[0]], float(p[order[0]]))]

    def dominant_text(self, i: int) -> str:
        parts = []
        for lab, p in self.dominant(i):
            if lab.startswith("track"):
                fm = self._main_track_mode_hz(i, lab)
                lab = f"{lab} (mode {fm:.0f} Hz)"
            parts.append(f"{lab} {p:.2f}")
        return "; ".join(parts)

    def _main_track_mode_hz(self, i: int, label: str) -> float:
        g = self.group_labels.index(label)
        states = np.flatnonzero(self.group_of_state[self.active] == g)
        pf = self._state_participation(i)[states]
        return float(self.track_mode_f_hz[self.active][states[np.argmax(pf)]])

    def _state_participation(self, i: int) -> np.ndarray:
        return np.abs(self.left[:, i].conj() * self.right[:, i])

    def stability(self, fmax_hz: float = np.inf, zeta_tol: float = 1e-6, scenario: str = "") -> StabilityResult:
        """Table of the modes up to ``fmax_hz`` (one of each conjugate pair) with unstable flags.

        Unstable: Re λ > max(ζ_tol |λ|, 1e3 ε ‖J‖) — a damping ratio below −ζ_tol, with a floor at
        the eigenvalue round-off (ε ‖J‖) so numerically zero eigenvalues are not flagged.
        Unstable eigenvalues above ``fmax_hz`` are kept in the table too."""
        lam = self.eigenvalues
        # Frobenius norm: a cheap upper bound of ‖J‖₂
        j_norm = np.linalg.norm(self.J[np.ix_(self.active, self.active)])
        tol = np.maximum(zeta_tol * np.abs(lam), 1e3 * np.finfo(float).eps * j_norm)
        unstable = lam.real > tol
        keep = (lam.imag >= 0) & ((self.f_hz <= fmax_hz) | unstable)
        idx = np.flatnonzero(keep)
        idx = idx[np.lexsort((lam.real[idx], self.f_hz[idx]))]
        return StabilityResult(
            scenario=scenario,
            x_m=self.x_m,
            speed_m_s=self.speed_m_s,
            fmax_hz=float(fmax_hz),
            zeta_tol=zeta_tol,
            eigenvalues=lam[idx],
            f_hz=self.f_hz[idx],
            f_natural_hz=self.f_natural_hz[idx],
            damping_ratio=self.damping_ratio[idx],
            unstable=unstable[idx],
            dominant=[self.dominant_text(i) for i in idx],
            participation=self.participation[idx],
            group_labels=list(self.group_labels),
            n_states=len(self.active),
            residual=self.residual,
            forces_n=self.forces_n.copy(),
        )


def linearise(
    system: CoupledSystem, x_m: float, roughness_at_x=(0.0, 0.0), operating: OperatingPoint | None = None
) -> Linearisation:
    """Linearise the coupled pass at the steady state with the track frozen at ``x_m`` [m].

    ``roughness_at_x``: roughness [m] (left, right) under the wheels there; ``operating``: the
    operating point (e.g. ``Linearisation.operating`` of an earlier call) instead of the steady
    state at ``x_m``. ``system`` is not changed."""
    if np.any(system.track.res_z != 0):
        from ..errors import ModelError

        raise ModelError(
            "the linearisation uses the ReferenceODE equations: build with settings.static_correction = False"
        )
    op = operating_state(system, x_m, roughness_at_x) if operating is None else operating
    u0 = op.u0
    fun = rhs_function(system, x_m, roughness_at_x, op)
    f0, J, forces = (np.array(v) for v in fun(u0))
    f0, forces = f0.ravel(), forces.ravel()
    labels, groups = state_groups(system)
    _, tf = track_mode_of_state(system)
    lagged = _lagged(system)
    n = len(u0)
    lay = StateLayout.of(system)
    # lag states out without the lag; filter states of contacts without TRANSIENT out too
    keep = np.ones(n, dtype=bool)
    keep[lay.lag] = lagged
    per = N_FILTERED * N_POLES
    for c in range(2 if lay.nf else 0):
        keep[lay.lag.stop + per * c : lay.lag.stop + per * (c + 1)] = system.contact.consts[c, TRANSIENT] > 0.5
    active = np.flatnonzero(keep)
    Ja = J[np.ix_(active, active)]
    lam, wl, vr = sla.eig(Ja, left=True, right=True)
    # normalise so that wᴴ v = 1 per eigenvalue, then p_k = |w̄_k v_k|
    scale = np.einsum("ki,ki->i", wl.conj(), vr)
    wl = wl / scale.conj()[None, :]
    pstate = np.abs(wl.conj() * vr)
    ga = groups[active]
    P = np.zeros((len(lam), len(labels)))
    for g in range(len(labels)):
        P[:, g] = pstate[ga == g].sum(axis=0)
    P /= np.maximum(P.sum(axis=1, keepdims=True), 1e-300)
    # residual of the operating point, relative to the size of the largest term in each row
    term = np.abs(J) @ np.abs(u0) + 1e-30
    residual = float(np.max(np.abs(f0) / np.maximum(term, term.max() * 1e-12)))
    return Linearisation(
        float(x_m), system.speed_m_s, J, u0, active, lam, vr, wl, P, labels, groups, tf, residual, forces, op
    )
