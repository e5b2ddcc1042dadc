"""Steady state of the coupled system with the track frozen at one position.

The static loads on the wheelset (weight, suspension preload, lateral force, driving
torque) are carried by the contacts; the vertical and lateral primary springs act about
this steady position (their force there is zero, an offset added to the constant loads
makes it so), the longitudinal springs carry the traction reaction T/r.

Unknowns: the six contact forces F, the steady spin-rate perturbation q̇_s (creepage of
a driving torque), a lateral creepage offset η0 (angle of attack carrying the lateral
force) and the rigid vertical translation and roll, which the contacts fix. The other
coordinates follow linearly; the track from ω²η = g(F) plus the static correction.
Equations: the contact law (6), and the spin, lateral, vertical and roll equations.

Longitudinal condition (``OperatingParams.longitudinal``): ``torque`` balances the spin
equation with the torque (a drivetrain sits at its steady point: coupling twist 0, drive
speed = the wheel's); ``creepage`` replaces the spin equation by "the mean longitudinal
creepage of the two contacts is the prescribed one" (the spin rate is then held); ``force`` holds each wheel's longitudinal force at half the prescribed total (contact-law
columns ``FX_MODE``/``FX_SET``, set by the assembly) and replaces the spin equation, which the
torque T = F·r then balances identically, by "the creep law gives that force at the mean
creepage of the two contacts" (the spin rate is free in the pass and keeps this value).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import fsolve

from ..errors import IntegrationError
from .assembly import N_OUT_PER_CONTACT, CoupledSystem, axle_torque_nm
from .contact_frame import global_lateral, rail_normal, rotation, spin_about_normal, track_loads
from .contact_law import ETA0C, FX_MODE, FX_SET, GAB_UNIT, GAMMA, HERTZ_C, MU, PHI0, XI0, contact_forces
from .contact_law import contact_quantities as _quantities


@dataclass(frozen=True)
class SteadyState:
    X: np.ndarray  # wheelset state [q_{-s}, q̇]
    eta: np.ndarray  # (n_t, 2) track [η, η̇ = 0]
    F: np.ndarray  # (6,) forces on the wheels (fx, fy, N) × 2
    eta0: float  # lateral creepage offset (angle of attack) [-]
    spring_offset: np.ndarray  # (n,) constant load making the centred springs force-free here
    penetration_m: np.ndarray
    rail_z_m: np.ndarray  # (2,) rail vertical deflection under each wheel
    wheel_z_m: np.ndarray  # (2,) wheel surface displacement along each contact's normal (vertical at γ = 0)
    rail_n_m: np.ndarray  # (2,) rail displacement along each contact's normal (= rail_z_m at γ = 0)
    axle_torque_nm: float = 0.0  # torque the contacts' longitudinal forces balance, r Σ fx [N·m]


def track_shapes(system: CoupledSystem, x: float):
    tm = system.track.tm
    rails = system.contact.rails
    sz = np.array([tm.shape_at(x, r, "z") for r in rails])
    sy = np.array([tm.shape_at(x, r, "y") for r in rails])
    if not system.settings.lateral:
        sy = np.zeros_like(sy)
    return sz, sy


def lateral_offset(system, ss, eta: np.ndarray, x: float) -> np.ndarray:
    """Each contact's lateral displacement of the wheel's contact point minus the rail's, along the
    global y [m] (2,), in the steady state ``ss`` with the track at η (n_t,) and the contact at x
    [m]: the reference of the geometry's Δy (``contact_law.geometry_shift``)."""
    _, sy = track_shapes(system, x)
    yw = system.wheelset.C @ ss.X
    b = N_OUT_PER_CONTACT
    return np.array(
        [
            global_lateral(float(g), yw[b * c + 1], yw[b * c + 2]) - sy[c] @ eta
            for c, g in enumerate(system.contact.consts[:, GAMMA])
        ]
    )


def contact_quantities(system: CoupledSystem, yw, rail_n, rail_vt, rough, eta0=0.0) -> np.ndarray:
    """(δ, ξ, η, φ) per contact (2, 4), as in the kernel (``contact_law.contact_quantities``).

    ``yw``: the wheelset outputs (contact rows in the contact frames, then δΩ, yaw rate); rail_n
    (2,) [m] the rails' displacement along each contact's normal, rail_vt (2,) [m/s] their
    velocity along its tangent (``contact_frame.rail_normal`` / ``rail_tangent``); rough (2,) [m]
    the vertical roughness under the contacts."""
    V = system.speed_m_s
    out = np.zeros((2, 4))
    for c in range(2):
        b = N_OUT_PER_CONTACT * c
        k = system.contact.consts[c]
        g = k[GAMMA]
        out[c] = _quantities(
            yw[b + 2], yw[b + 3], yw[b + 4], rail_n[c], rail_vt[c], rough[c] * math.cos(g),
            spin_about_normal(g, yw[-2], yw[-1]), V, k[XI0], eta0 + k[ETA0C], k[PHI0],
        )  # fmt: skip
    return out


def contact_law(system: CoupledSystem, quantities: np.ndarray, consts: np.ndarray | None = None) -> np.ndarray:
    """Steady forces (fx, fy, N) × 2 on the wheels (``contact_law.contact_forces``) with the
    system's constants or ``consts``."""
    consts = system.contact.consts if consts is None else consts
    F = np.zeros(6)
    for c in range(2):
        fx, fy, N, _ = contact_forces(consts[c], *quantities[c])
        F[3 * c : 3 * c + 3] = fx, fy, N
    return F


def frictionless(system: CoupledSystem) -> bool:
    """No tangential forces at all (zero creep coefficients or friction): spin and angle of
    attack are then not determined by the contacts."""
    k = system.contact.consts
    return bool(np.all((k[:, GAB_UNIT] == 0.0) | (k[:, MU] == 0.0)))


def steady_state(
    system: CoupledSystem, x: float, roughness_at_x: np.ndarray, rail_offset_m: np.ndarray | None = None
) -> SteadyState:
    """Steady state at ``x`` [m]; ``rail_offset_m`` (2,) [m]: a static rail deflection under the two
    contacts from other loads (the other wheelsets of a bogie on the same track), added to this
    wheelset's own."""
    w = system.wheelset
    modes = w.ws.modes
    n = w.ws.n_modes
    nq = len(w.q_index)
    s, iz, ir, iy = (modes.index_of(k) for k in ("spin", "translation_z", "roll", "translation_y"))
    mode = system.operating.longitudinal
    K_full = np.zeros((n, n))
    K_full[:, w.q_index] = -w.A[nq : nq + n, :nq]
    K0 = K_full - w.K_centred  # springs centred: no static stiffness in y, z
    Vd = -w.A[nq : nq + n, nq : nq + n].copy()
    if w.n_drive:  # the coupling's damping on the spin: no torque at the steady point (ω_d = δΩ)
        Vd[s, s] -= w.A[nq + s, w.n_mech + 1] * w.spin_scale
    Bd, bd = w.B[nq : nq + n], w.b0_loads[nq : nq + n]
    law_consts = system.contact.consts.copy()
    law_consts[:, FX_MODE] = 0.0  # the creep law itself (for the creepage of a prescribed force)
    vx_s = float(np.mean([w.C[N_OUT_PER_CONTACT * c + 3, nq + s] for c in range(2)]))
    qs_target = system.operating.creepage * system.speed_m_s / vx_s if mode == "creepage" else 0.0
    R = np.array([i for i in range(n) if i not in (s, iz, ir, iy)])
    KRR = K0[np.ix_(R, R)]
    sz, sy = track_shapes(system, x)
    tp = system.track
    res = np.array([np.interp(x, tp.res_x, tp.res_z[c]) for c in range(2)])
    om2 = np.maximum(tp.omega**2, 1e-12)
    q_load = system.vehicle.axle_load_n / 2
    offset = np.zeros(2) if rail_offset_m is None else np.asarray(rail_offset_m, dtype=float)
    gammas = tuple(float(g) for g in system.contact.consts[:, GAMMA])

    def states(F, qs_dot, qz, qr):
        q = np.zeros(n)
        q[iz], q[ir] = qz, qr
        q_dot = np.zeros(n)
        q_dot[s] = qs_dot
        rhs = (Bd @ F + bd - Vd @ q_dot - K0 @ q)[R]
        q[R] = np.linalg.solve(KRR, rhs)
        fy, fz = track_loads(F, gammas)
        eta = -(sz.T @ fz + sy.T @ fy) / om2
        wz = sz @ eta - res * fz + offset
        rail_n = np.array([rail_normal(g, wy_c, wz_c) for g, wy_c, wz_c in zip(gammas, sy @ eta, wz)])
        return q, q_dot, eta, wz, rail_n

    def unpack(u):
        return u[:6] * q_load, u[6], u[7] * 1e-3, u[8] * 1e-3, u[9] * 1e-3

    def quantities_of(u):
        F, qs_dot, eta0, qz, qr = unpack(u)
        q, q_dot, eta, wz, rail_n = states(F, qs_dot, qz, qr)
        quant = contact_quantities(system, w.C @ full_state(q, q_dot), rail_n, np.zeros(2), roughness_at_x, eta0)
        return F, q, q_dot, quant

    def seat(u):
        """u with the rigid vertical and roll (u[8], u[9]) that give each contact its Hertz approach
        at u's normal forces: the penetrations are linear in them at fixed forces, so one solve."""
        target = np.array(
            [
                (max(u[3 * c + 2] * q_load, 1e-3 * q_load) / system.contact.consts[c, HERTZ_C]) ** (2 / 3)
                for c in range(2)
            ]
        )
        d0 = quantities_of(u)[3][:, 0]
        J = np.zeros((2, 2))
        for i in range(2):
            du = u.copy()
            du[8 + i] += 1.0
            J[:, i] = quantities_of(du)[3][:, 0] - d0
        out = u.copy()
        out[8:10] += np.linalg.solve(J, target - d0)
        return out

    def residual(u):
        F, q, q_dot, quant = quantities_of(u)
        r_law = (contact_law(system, quant) - F) / q_load
        bal = (Bd @ F + bd - Vd @ q_dot - K0 @ q)[[s, iz, ir, iy]]
        scale = np.abs(Bd[[s, iz, ir, iy]]).max(axis=1) * q_load + 1e-30
        bal = bal / scale
        if mode == "creepage":  # the held spin replaces the spin equation: mean ξ = prescribed
            xi0 = system.operating.creepage
            bal[0] = (np.mean(quant[:, 1]) - xi0) / (abs(xi0) + 1e-9)
        elif mode == "force":  # the force is held: the law's force at the creepage sets the spin
            fx_law = contact_law(system, quant, law_consts)[[0, 3]]
            bal[0] = (np.mean(fx_law) - np.mean(system.contact.consts[:, FX_SET])) / q_load
        return np.concatenate([r_law, bal])

    def full_state(q, q_dot):
        drive = [0.0, w.spin_scale * q_dot[s]] if w.n_drive else []
        return np.concatenate([q[w.q_index], q_dot, drive])

    r_c = float(np.mean(np.abs(system.contact.points[:, 2])))
    fx0 = axle_torque_nm(system.operating, r_c) / (2 * r_c)
    fy0 = -system.operating.lateral_force_n / 2
    # vertical start: sink the wheelset by the rail deflection + Hertz approach at the static load
    m0 = system.contact.models[0]
    delta0 = (q_load / m0.hertz_constant_n_m1_5) ** (2 / 3)
    # the vertical of contact 0's frame rows (u_t, u_n): e_z = sin γ e_t + cos γ e_n
    row_z = math.sin(gammas[0]) * w.C[1, :nq] + math.cos(gammas[0]) * w.C[2, :nq]
    phi_z = row_z[list(w.q_index).index(iz)] if iz in w.q_index else 1.0
    rail0 = float(np.mean(sz @ (-(sz.T @ np.full(2, q_load)) / om2) + offset))
    qz0 = (rail0 - delta0) / phi_z
    # the start forces (fx0, fy0, Q) of each wheel in its contact frame
    u0 = np.concatenate([rotation(g) @ np.array([fx0, fy0, q_load]) for g in gammas]) / q_load
    if mode == "creepage":
        fx0 = contact_forces(law_consts[0], delta0, system.operating.creepage, 0.0, law_consts[0, PHI0])[0]
        u0[[0, 3]] = fx0 / q_load
    u0 = np.concatenate([u0, [qs_target, 0.0, qz0 * 1e3, 0.0]])
    if any(g != 0.0 for g in gammas):
        # a tilted normal also sees the rail's lateral deflection under the start forces, which
        # can open a contact at the vertical start: seat both wheels on their rails first
        u0 = seat(u0)
    if frictionless(system):
        # spin rate and angle of attack stay 0; solve forces and the rigid z/roll only
        free = np.array([0, 1, 2, 3, 4, 5, 8, 9])

        def reduced(v):
            u = u0.copy()
            u[free] = v
            return residual(u)[[0, 1, 2, 3, 4, 5, 7, 8]]

        v, info, ier, msg = fsolve(reduced, u0[free], full_output=True, xtol=1e-13)
        sol = u0.copy()
        sol[free] = v
        ok = np.max(np.abs(reduced(v))) <= 1e-8
    else:
        sol, info, ier, msg = fsolve(residual, u0, full_output=True, xtol=1e-13)
        ok = np.max(np.abs(residual(sol))) <= 1e-8
    if not ok:
        raise IntegrationError(
            f"no steady state found at x = {x:.3f} m ({msg.strip()}); the traction torque or the "
            "lateral force may exceed the adhesion limit μN"
        )
    F, qs_dot, eta0, qz, qr = unpack(sol)
    q, q_dot, eta, wz, rail_n = states(F, qs_dot, qz, qr)
    X = full_state(q, q_dot)
    yw = w.C @ X
    quant = contact_quantities(system, yw, rail_n, np.zeros(2), roughness_at_x, eta0)
    eta2 = np.zeros((len(eta), 2))
    eta2[:, 0] = eta
    return SteadyState(
        X,
        eta2,
        F,
        float(eta0),
        w.K_centred @ q,
        quant[:, 0],
        wz,
        np.array([yw[2], yw[N_OUT_PER_CONTACT + 2]]),
        rail_n,
        axle_torque_nm=float(r_c * (F[0] + F[3])),
    )
