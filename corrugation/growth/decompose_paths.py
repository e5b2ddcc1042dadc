"""Why a band grows, by dynamic path: the change of the contact kinematics split by the part of
the system it comes through, and the wear change of each part.

The contact quantities of the pass (``dynamics.contact_law.contact_quantities``) are sums,

    δ = w_rail,z + r − u_z         (penetration [m])
    ξ = v_x / V,   η = (v_y − ẇ_rail,y)/V + η₀,   φ = φ₀ + ψ̇ / V

and the wheelset outputs u_z, v_x, v_y, ψ̇ are sums over the wheelset's states,
y = C X = Σ_group C[:, group] X[group] (X = Re(V Z), the modal samples mapped to the physical
state [q without spin, q̇, drivetrain…]). So the change Δy that a roughness harmonic makes
splits *exactly* into

================  ==============================================================
path              part of Δδ, Δξ, Δη, Δφ
================  ==============================================================
roughness         Δr (the input itself, in δ)
vertical_track    Δw_rail,z (modal rail displacement + static correction, in δ)
lateral_track     −Δẇ_rail,y / V (in η; Δη minus the wheelset's part)
wheelset_rigid    rigid-body modes but the spin (bounce, roll, lateral, yaw): −Δu_z, Δv/V, Δψ̇/V
wheelset_elastic  flexible modes: −Δu_z, Δv_x/V, Δv_y/V
spin_drivetrain   rigid spin rate and any drivetrain states beyond [q, q̇]: Δv_x/V, …
================  ==============================================================

Each path's wear change re-evaluates the contact law with only that path's Δy,

    N_p = N₀ + N(δ₀ + Δδ_p) − N(δ₀),   (a, b)_p = Hertz(N_p),
    F_p = F₀ + L[F_ss(y₀ + Δy_p)] − L[F_ss(y₀)]     (L: the creep-force lag, τ ∝ N_p^⅓),
    ξ_p = ξ₀ + Δξ_p, …

and δw_p = W(histories_p) − W(base). To first order the contact law is linear in Δy, so
Σ_p δw_p = δw: the split is additive and exact to first order; the residual (second order in the
amplitude, plus the lag re-evaluated at the sample step instead of the integration step) is
reported as the paths' closure error.
"""

from __future__ import annotations

import numpy as np

from ..dynamics import contact_law as col
from ..dynamics.discretise import conjugate_half
from ..dynamics.run import _chunk, patch_semi_axes

__all__ = ["PATHS", "WHEELSET_GROUPS", "state_groups", "creepage_offsets", "kinematics", "histories", "path_histories"]

WHEELSET_GROUPS = ("wheelset_rigid", "wheelset_elastic", "spin_drivetrain")
PATHS = ("roughness", "vertical_track", "lateral_track") + WHEELSET_GROUPS
OUT_W = 6  # wheelset outputs per contact: u_x, u_y, u_z, v_x, v_y, v_z (kernel_multi.OUT_W)


def _np_pos_pow(x, p):
    x = np.asarray(x, dtype=float)
    return np.where(x > 0.0, np.abs(x) ** p, 0.0)


def _np_select(cond, a, b):
    return np.where(cond, a, b)


_LAW = col.laws_for({"pos_pow": _np_pos_pow, "norm2": np.hypot, "select": _np_select})


def state_groups(wheelset) -> dict:
    """{group: indices into X} of a ``dynamics.assembly.WheelsetPart``: X = [q without the spin
    angle (``q_index``), q̇ (n modes), drivetrain states (any beyond)]."""
    ws = wheelset.ws
    qi = np.asarray(wheelset.q_index)
    n = ws.n_modes
    m = wheelset.A.shape[0]
    rigid = np.array([k == "rigid" for k in ws.modes.kind])
    spin = wheelset.spin_index
    mode_of = np.concatenate([qi, np.arange(n)])  # mode of each [q, q̇] state
    idx = np.arange(len(mode_of))
    groups = {
        "wheelset_rigid": idx[rigid[mode_of] & (mode_of != spin)],
        "wheelset_elastic": idx[~rigid[mode_of]],
        "spin_drivetrain": np.concatenate([idx[mode_of == spin], np.arange(len(mode_of), m)]).astype(int),
    }
    return groups


def _outputs_by_group(wheelset, Z: np.ndarray) -> dict:
    """{group: outputs (n_t, n_out)} with Σ_groups = the kernel's outputs w = Re(C V Z)."""
    keep, weight = conjugate_half(wheelset.lam)
    X = np.real(Z @ (wheelset.V[:, keep] * weight[None, :]).T)  # (n_t, m)
    return {g: X[:, i] @ wheelset.C[:, i].T for g, i in state_groups(wheelset).items()}


def creepage_offsets(system) -> tuple[np.ndarray, np.ndarray]:
    """Per-contact constant creepage offsets (ξ₀, η₀c) (2,) [-] of the contact law: the
    ``XI0`` / ``ETA0C`` columns where the law has them (a curving solution's creepages), else 0."""
    consts = system.contact.consts
    cols = [getattr(col, name, None) for name in ("XI0", "ETA0C")]
    return tuple(consts[:, i].astype(float) if i is not None else np.zeros(2) for i in cols)


def kinematics(system, samples, eta0: float = 0.0) -> dict:
    """Contact kinematics of a pass from its samples: ``delta`` (n_t, 2) [m], ``xi``, ``eta``
    [-], ``phi`` [1/m], and their parts per path (``parts[path][quantity]``, each (n_t, 2)),
    the wheelset's parts from its state groups, the lateral track's as η − η₀ minus the
    wheelset's part (η₀ [-] the pass's steady lateral creepage offset). Σ_paths parts = the
    quantity minus its constant offsets (ξ₀, η₀ + η₀c, φ₀; :func:`creepage_offsets`)."""
    V = system.speed_m_s
    wg = _outputs_by_group(system.wheelset, samples.Z)
    zeros = np.zeros((len(samples.t), 2))
    cols = [OUT_W * c for c in range(2)]
    uz = {g: w[:, [b + 2 for b in cols]] for g, w in wg.items()}
    vx = {g: w[:, [b + 3 for b in cols]] for g, w in wg.items()}
    vy = {g: w[:, [b + 4 for b in cols]] for g, w in wg.items()}
    yaw = {g: np.repeat(w[:, -1:], 2, axis=1) for g, w in wg.items()}
    eta = samples.creep[:, :, 1]
    _, eta0c = creepage_offsets(system)
    parts = {
        "roughness": {"delta": samples.rough, "xi": zeros, "eta": zeros, "phi": zeros},
        "vertical_track": {"delta": samples.ur[:, :, 2], "xi": zeros, "eta": zeros, "phi": zeros},
        "lateral_track": {
            "delta": zeros,
            "xi": zeros,
            "eta": eta - eta0 - eta0c[None, :] - sum(vy.values()) / V,
            "phi": zeros,
        },
    }
    for g in WHEELSET_GROUPS:
        parts[g] = {"delta": -uz[g], "xi": vx[g] / V, "eta": vy[g] / V, "phi": yaw[g] / V}
    total = {q: sum(parts[p][q] for p in PATHS) for q in ("delta", "xi", "eta", "phi")}
    return {
        "delta": total["delta"],
        "xi": samples.creep[:, :, 0],
        "eta": eta,
        "phi": samples.creep[:, :, 2],
        "parts": parts,
    }


def _lag(fss: np.ndarray, tau: np.ndarray, h: float, f0: np.ndarray) -> np.ndarray:
    """The kernel's creep lag ḟ = (f_ss − f)/τ with f_ss linear over each step h [s] (exact for
    that), on sampled histories (n_t, 2); τ [s] at the step's end, τ = 0: no lag."""
    f = np.empty_like(fss)
    f[0] = f0
    for n in range(len(fss) - 1):
        t = tau[n + 1]
        lagged = t > 0.0
        r = h / np.where(lagged, t, 1.0)
        e = np.exp(-r)
        w = 1.0 - (1.0 - e) / r
        g = e * f[n] + (1.0 - e) * fss[n] + w * (fss[n + 1] - fss[n])
        f[n + 1] = np.where(lagged, g, fss[n + 1])
    return f


def _law(system, delta, xi, eta, phi):
    """(N, fx_ss, fy_ss) (n_t, 2) of the pass's contact law at the kinematics given."""
    out = [np.zeros_like(delta) for _ in range(3)]
    for c in range(2):
        k = system.contact.consts[c]
        fx, fy, N, _ = _LAW.contact_forces(k, delta[:, c], xi[:, c], eta[:, c], phi[:, c])
        out[0][:, c], out[1][:, c], out[2][:, c] = N, fx, fy
    return out


def _tau(system, N):
    """Creep-lag time τ [s] (n_t, 2) at the normal forces N (``contact_law.contact_lag_time``)."""
    return np.column_stack([_LAW.contact_lag_time(system.contact.consts[c], N[:, c]) for c in range(2)])


def histories(system, samples) -> dict:
    """The wear law's input histories of a pass (``dynamics.run`` chunk fields) with the Hertz
    semi-axes ``a_m``, ``b_m``."""
    c = dict(_chunk(system, samples))
    ab = [patch_semi_axes(m, c["normal_force_n"][:, k]) for k, m in enumerate(system.contact.models)]
    c["a_m"] = np.column_stack([a for a, _ in ab])
    c["b_m"] = np.column_stack([b for _, b in ab])
    return c


def _lag_sampled(fss: np.ndarray, tau: np.ndarray, dt: float, every: int, f0: np.ndarray) -> np.ndarray:
    """:func:`_lag` of histories sampled every ``every`` steps of ``dt`` [s], stepped at ``dt`` on
    a cubic interpolant of f_ss (τ linear), as the kernel steps it; returned at the samples."""
    if every == 1 or len(fss) < 4:
        return _lag(fss, tau, dt * every, f0)
    from scipy.interpolate import CubicSpline

    k = np.arange(len(fss))
    fine = np.arange((len(fss) - 1) * every + 1) / every
    tau_f = np.column_stack([np.interp(fine, k, tau[:, j]) for j in range(tau.shape[1])])
    return _lag(CubicSpline(k, fss, axis=0)(fine), tau_f, dt, f0)[::every]


def path_histories(system, base_samples, pert_samples, base_hist: dict, eta0=(0.0, 0.0)) -> dict:
    """{path: wear-input histories} of the base pass with only that path's share of the
    perturbed pass's kinematic change (module docstring); ``eta0`` the steady lateral creepage
    offsets [-] of the two passes (a change of it is no path's: it stays in the residual)."""
    st = system.settings
    k0, k1 = kinematics(system, base_samples, eta0[0]), kinematics(system, pert_samples, eta0[1])
    q = ("delta", "xi", "eta", "phi")
    y0 = [k0[n] for n in q]
    N_ref, fx_ref, fy_ref = _law(system, *y0)
    N0 = base_hist["normal_force_n"]
    F0 = base_samples.F
    # every path's forces and the reference (the base kinematics) lagged in one sweep
    fss, tau, f0 = [fx_ref, fy_ref], [_tau(system, N0)] * 2, [F0[0, [0, 3]], F0[0, [1, 4]]]
    dys, Ns = {}, {}
    for p in PATHS:
        dy = dys[p] = [k1["parts"][p][n] - k0["parts"][p][n] for n in q]
        N_p, fx_p, fy_p = _law(system, *(a + d for a, d in zip(y0, dy)))
        N = Ns[p] = N0 + N_p - N_ref
        fss += [fx_p, fy_p]
        tau += [_tau(system, N)] * 2
        f0 += [F0[0, [0, 3]], F0[0, [1, 4]]]
    lagged = _lag_sampled(np.hstack(fss), np.hstack(tau), st.dt_s, st.sample_every, np.concatenate(f0))
    lagged = lagged.reshape(len(lagged), -1, 2)  # (n_t, 2 + 2·paths, contact)
    out = {}
    for i, p in enumerate(PATHS):
        hist = dict(base_hist)
        N, dy = Ns[p], dys[p]
        hist["normal_force_n"] = N
        ab = [patch_semi_axes(m, N[:, k]) for k, m in enumerate(system.contact.models)]
        hist["a_m"] = np.column_stack([a for a, _ in ab])
        hist["b_m"] = np.column_stack([b for _, b in ab])
        hist["fx_n"] = base_hist["fx_n"] + lagged[:, 2 + 2 * i] - lagged[:, 0]
        hist["fy_n"] = base_hist["fy_n"] + lagged[:, 3 + 2 * i] - lagged[:, 1]
        hist["xi"] = base_hist["xi"] + dy[1]
        hist["eta"] = base_hist["eta"] + dy[2]
        hist["phi_1_m"] = base_hist["phi_1_m"] + dy[3]
        out[p] = hist
    return out
