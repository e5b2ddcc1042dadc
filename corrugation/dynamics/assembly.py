"""Assemble the coupled wheelset–track–contact system into the arrays the kernel steps.

Wheelset (frame translating at the rolling speed V, spin Ω = V/r about +y), Eulerian modal
coordinates q with the spin mode kept as a *velocity-only* coordinate (its angle is not a
deformation of a solid of revolution)::

    q̈ + (D + 2ΩG + Φ_jᵀ C_s Φ_j) q̇ + (diag ω² + Ω² C + Φ_jᵀ K_s Φ_j) q
        = Σ_c Φ_cᵀ f_c + Ω² L + gravity + Φ_jᵀ (preload + lateral force) + torque

State X = [q without the spin angle, q̇, drivetrain]; Ẋ = A X + B F + b₀, diagonalised
A = V Λ V⁻¹. The longitudinal condition (``OperatingParams.longitudinal``) decides what holds
the spin: ``torque`` — the torque T on the bare spin or, with a drivetrain, two more states
[φ_c, ω_d] (coupling twist about its steady value [rad], drive speed perturbation referred to
the axle [rad/s])::

    φ̇_c = ω_d − δΩ,   J_m i² ω̇_d = −(k φ_c + c (ω_d − δΩ)),   Q_s += s_Ω (k φ_c + c (ω_d − δΩ))

(δΩ = s_Ω q̇_s the spin-rate perturbation, s_Ω the rotation per unit spin coordinate);
``creepage`` — the spin's row of A, B, b₀ is zero, so q̇_s keeps the steady value of the
prescribed creepage; ``force`` — each wheel's longitudinal force is half the prescribed total
(contact-law columns ``FX_MODE``/``FX_SET``), the torque T = F·r balances it, the spin is free.
Per contact c the wheelset outputs are the surface displacement u = Φ_c q and the material
velocity perturbation v = Φ_c q̇ + Ω 𝒟Φ_c q at the fixed spatial contact point.

Track: real modes (vertical and lateral), η̈ + D η̇ + Ω² η = −Σ_c s(x_c)ᵀ f_c with the full modal
damping matrix D = Φᵀ C Φ (the pads' and ballast's dampers are local, so D is far from diagonal:
keeping only its diagonal errs by 5–20 % on the point receptance and 15–50 % on the transfer
between two wheels, ``tests/track/test_transfer_timedomain.py``). The kernel steps each
direction in its complex first-order modes z (``TrackDirection``): ż = λ z + β(x)ᵀ g, the rail
displacement u(x) = Re Σ γ_u(x) z and velocity Re Σ γ_v(x) z, with β, γ cubic in the element
coordinate like the shapes (stored as polynomial coefficients per element).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..contact.model import ContactModel
from ..errors import ModelError
from ..track.modal import TrackModalModel
from ..wheelset.model import EulerianWheelset
from ..wheelset.rigid import canonicalize_rigid, restrict_modes
from . import contact_law as col
from .contact_frame import rotate_wheelset
from .discretise import conjugate_half, modes_of
from .params import OperatingParams, PassSettings, VehicleParams

#: wheelset output rows per contact: u_x, u_y, u_z, v_x, v_y, v_z
N_OUT_PER_CONTACT = 6


@dataclass
class WheelsetPart:
    """Diagonalised linear wheelset + suspension (see module docstring)."""

    ws: EulerianWheelset
    A: np.ndarray  # (m, m) real state matrix
    B: np.ndarray  # (m, 6) input matrix of the contact forces (fx, fy, fz) × 2
    b0: np.ndarray  # (m,) constant loads
    C: np.ndarray  # (n_out, m) outputs: 6 per contact, then spin rate δΩ, yaw rate
    lam: np.ndarray  # (m,) eigenvalues
    V: np.ndarray  # (m, m) eigenvectors
    Vinv: np.ndarray
    spin_index: int  # index of the spin mode in q
    q_index: np.ndarray  # indices of q entries present as displacement states
    spin_rad_s: float
    K_centred: np.ndarray  # (n, n) vertical + lateral suspension stiffness (acts about the steady state)
    b0_loads: np.ndarray = None  # (m,) the constant loads alone; b0 = b0_loads + spring offset of the steady state
    n_drive: int = 0  # drivetrain states at the end of X: [φ_c, ω_d] (0: none)
    spin_scale: float = 1.0  # rotation [rad] per unit spin coordinate s_Ω

    def __post_init__(self):
        if self.b0_loads is None:
            self.b0_loads = self.b0.copy()

    @property
    def n_mech(self) -> int:
        """States of the wheelset itself, [q without the spin angle, q̇] (before the drivetrain)."""
        return len(self.q_index) + self.ws.n_modes


@dataclass
class TrackDirection:
    """Complex first-order modes of one direction's modal track, state [η; η̇] (2n) ≈ Re(Vw z).

    ``lam`` (n_h,) eigenvalues (one of each conjugate pair, and the real ones); ``Vw`` (2n, n_h)
    their eigenvectors with the pair weight 2 (``discretise.conjugate_half``); ``Vinv`` (n_h, 2n)
    the matching rows of V⁻¹ (z = Vinv [η; η̇]); per rail and element the cubic coefficients
    (2, n_elem, 4, n_h) of the modal input β(x) = Vinv[:, n:] s(x) of a unit force (g = −s F ⇒
    ż = λ z − β F) and of the displacement γ_u = sᵀ Vw[:n] and velocity γ_v = sᵀ Vw[n:] outputs."""

    lam: np.ndarray
    Vw: np.ndarray
    Vinv: np.ndarray
    beta: np.ndarray
    gam_u: np.ndarray
    gam_v: np.ndarray

    @property
    def n_states(self) -> int:
        return len(self.lam)

    @cached_property
    def output_ratio(self) -> np.ndarray:
        """σ (n_h,) with γ_u = σ β at every rail position (units of γ_u / β): the output and input coefficients of a complex mode are proportional
        because D is symmetric (the left eigenvector of the quadratic eigenproblem is the right
        one transposed), and γ_v = λ γ_u. Least squares over the eigenvector rows, which holds
        the pair even where the eigensolver's round-off breaks the exact proportion."""
        n = self.Vw.shape[0] // 2
        if n == 0:
            return np.zeros(0, complex)
        b = self.Vinv[:, n:]  # (n_h, n): β = b s(x)
        g = self.Vw[:n].T  # (n_h, n): γ_u = g s(x)
        return np.einsum("ki,ki->k", np.conj(b), g) / np.einsum("ki,ki->k", np.conj(b), b)

    def proportionality_error(self) -> float:
        """max over modes of ‖γ_u − σ β‖ / ‖γ_u‖ on the coefficient tables (round-off size)."""
        if len(self.lam) == 0:
            return 0.0
        b = self.beta.reshape(-1, len(self.lam))
        g = self.gam_u.reshape(-1, len(self.lam))
        return float(np.max(np.linalg.norm(g - b * self.output_ratio, axis=0) / np.linalg.norm(g, axis=0)))

    def modal_state(self, eta: np.ndarray, eta_dot: np.ndarray) -> np.ndarray:
        """z (n_h,) of the real modal state [η; η̇]."""
        return self.Vinv @ np.concatenate([eta, eta_dot])

    def real_state(self, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(η, η̇) of z (along the last axis)."""
        x = np.real(np.asarray(z) @ self.Vw.T)
        n = self.Vw.shape[0] // 2
        return x[..., :n], x[..., n:]


@dataclass
class TrackPart:
    tm: TrackModalModel
    omega: np.ndarray  # (n_t,)
    zeta: np.ndarray  # (n_t,) diagonal damping ratios (D_ii / 2ω_i)
    idx_z: np.ndarray  # vertical modes
    idx_y: np.ndarray  # lateral modes
    node_x: np.ndarray  # (n_nodes,)
    coef_z: np.ndarray  # (2 rails, n_elem, 4, n_z) cubic coefficients in ξ
    coef_y: np.ndarray  # (2 rails, n_elem, 4, n_y)
    res_x: np.ndarray  # (n_r,) grid of the static correction
    res_z: np.ndarray  # (2, n_r) residual vertical flexibility [m/N] at the contact
    D_z: np.ndarray = None  # (n_z, n_z) modal damping matrix of the vertical modes [1/s]
    D_y: np.ndarray = None  # (n_y, n_y) lateral
    cz: TrackDirection = None  # complex modes of the vertical direction (what the kernel steps)
    cy: TrackDirection = None


@dataclass
class ContactPart:
    models: tuple[ContactModel, ContactModel]
    names: tuple[str, str]  # wheel contact point names
    rails: tuple[str, str]  # rail of each contact
    points: np.ndarray  # (2, 3) wheel contact points [m]
    consts: np.ndarray  # (2, N_CONSTS) per-contact constants, columns named in contact_law


@dataclass
class CoupledSystem:
    wheelset: WheelsetPart
    track: TrackPart
    contact: ContactPart
    vehicle: VehicleParams
    operating: OperatingParams
    settings: PassSettings

    @property
    def speed_m_s(self) -> float:
        return self.operating.speed_m_s


# ----------------------------------------------------------------------------- wheelset
def _rotation_scale(ws, mode: int, axis: np.ndarray) -> float:
    """Rotation angle per unit modal coordinate of a rigid rotation mode about ``axis``."""
    cp = next(iter(ws.contact_points.values()))
    p = cp.xyz
    phi, _ = ws.sampler.sample(p[None])
    lever = np.cross(axis, p)
    return float(phi[0][:, mode] @ lever / (lever @ lever))


def build_wheelset_part(
    ws: EulerianWheelset,
    contact_names,
    vehicle: VehicleParams,
    op: OperatingParams,
    settings: PassSettings,
    frame_gammas=(0.0, 0.0),
) -> WheelsetPart:
    """``frame_gammas`` (2,) [rad]: the contact frames' angles (``contact_frame``): the contact
    force columns of B and the contact output rows of C are in those frames."""
    ws = canonicalize_rigid(ws)
    rigid = np.array([k == "rigid" for k in ws.modes.kind])
    keep = rigid | (ws.modes.f_hz <= settings.wheelset_max_frequency_hz)
    if settings.rigid_wheelset:
        keep = rigid
    # keep degenerate pairs whole
    pair = ws.modes.pair
    keep = keep | np.array([pair[i] >= 0 and keep[pair[i]] for i in range(ws.n_modes)])
    ws = restrict_modes(ws, keep)
    n = ws.n_modes
    s = ws.modes.index_of("spin")
    r_c = float(np.mean([ws.contact_points[c].r for c in contact_names]))
    spin = op.speed_m_s / r_c
    omega_eff = spin if settings.rotation_effects else 0.0

    # suspension at the axle boxes (on the axis)
    yj = vehicle.journal_half_span_m
    pj = np.array([[0.0, yj, 0.0], [0.0, -yj, 0.0]])
    phij, _ = ws.sampler.sample(pj)  # (2, 3, n)
    ks = np.diag([vehicle.longitudinal.stiffness_n_m, vehicle.lateral.stiffness_n_m, vehicle.vertical.stiffness_n_m])
    cs = np.diag([vehicle.longitudinal.damping_ns_m, vehicle.lateral.damping_ns_m, vehicle.vertical.damping_ns_m])
    Ks = sum(phij[j].T @ ks @ phij[j] for j in range(2))
    ks_zy = np.diag([0.0, vehicle.lateral.stiffness_n_m, vehicle.vertical.stiffness_n_m])
    K_centred = sum(phij[j].T @ ks_zy @ phij[j] for j in range(2))
    Cs = sum(phij[j].T @ cs @ phij[j] for j in range(2))
    K = np.diag(ws.omega2) + omega_eff**2 * ws.centripetal + Ks
    Vd = ws.damping_matrix() + 2 * omega_eff * ws.gyro + Cs
    # constant loads: centrifugal, gravity, preload and lateral force at the boxes, torque
    g = vehicle.gravity_m_s2
    b = omega_eff**2 * ws.centrifugal_load.copy()
    b[ws.modes.index_of("translation_z")] -= g * np.sqrt(ws.mass_kg)
    preload = -(vehicle.axle_load_n - ws.mass_kg * g) / 2.0
    for j in range(2):  # journal 0 at +y (left): the yaw moment M as ∓M/(2 y_j) along x
        fx_yaw = (-1.0 if j == 0 else 1.0) * op.yaw_moment_nm / (2.0 * yj)
        b += phij[j].T @ np.array([fx_yaw, op.lateral_force_n / 2.0, preload - op.journal_loads_n[j]])
    spin_scale = _rotation_scale(ws, s, np.array([0.0, 1.0, 0.0]))
    b[s] += axle_torque_nm(op, r_c) * spin_scale
    yaw_scale = _rotation_scale(ws, ws.modes.index_of("yaw"), np.array([0.0, 0.0, 1.0]))

    # state X = [q_{-s}, q̇]: the spin angle is dropped (and with it column s of K and 𝒟Φ)
    qi = np.array([i for i in range(n) if i != s])
    dt = vehicle.drivetrain if (op.longitudinal == "torque" and op.drivetrain) else None
    n_drive = 2 if dt is not None else 0
    m = len(qi) + n + n_drive
    nq = len(qi)
    A = np.zeros((m, m))
    A[:nq, nq : nq + n] = np.eye(n)[qi]
    A[nq : nq + n, :nq] = -K[:, qi]
    A[nq : nq + n, nq : nq + n] = -Vd
    pts = np.array([ws.contact_points[c].xyz for c in contact_names])
    phic, dphic = ws.sampler.sample(pts)  # (2, 3, n)
    B = np.zeros((m, 6))
    for c in range(2):
        B[nq : nq + n, 3 * c : 3 * c + 3] = phic[c].T
    b0 = np.concatenate([np.zeros(nq), b, np.zeros(n_drive)])
    i_s = nq + s
    if op.longitudinal == "creepage":
        # spin held: q̈_s = 0, so q̇_s stays at the steady value of the prescribed creepage
        A[i_s] = 0.0
        B[i_s] = 0.0
        b0[i_s] = 0.0
    if dt is not None:
        _add_drivetrain(A, i_s, m - 2, spin_scale, dt)
    C = np.zeros((2 * N_OUT_PER_CONTACT + 2, m))
    for c in range(2):
        r0 = N_OUT_PER_CONTACT * c
        C[r0 : r0 + 3, :nq] = phic[c][:, qi]
        C[r0 + 3 : r0 + 6, :nq] = omega_eff * dphic[c][:, qi]
        C[r0 + 3 : r0 + 6, nq : nq + n] = phic[c]
    C[-2, i_s] = spin_scale  # δΩ [rad/s]
    C[-1, nq + ws.modes.index_of("yaw")] = yaw_scale  # yaw rate [rad/s]
    B, C = rotate_wheelset(B, C, frame_gammas, N_OUT_PER_CONTACT)
    lam, V, Vinv = modes_of(
        A,
        "wheelset state matrix",
        "; check the suspension stiffnesses (every rigid motion but the spin must be restrained)",
    )
    return WheelsetPart(ws, A, B, b0, C, lam, V, Vinv, s, qi, spin, K_centred, n_drive=n_drive, spin_scale=spin_scale)


def axle_torque_nm(op: OperatingParams, wheel_radius_m: float) -> float:
    """The constant torque on the axle [N·m]: the traction torque (``torque``), the torque of the
    prescribed force T = F·r (``force``), none for ``creepage`` (the held spin takes it)."""
    if op.longitudinal == "force":
        return op.tangential_force_n * wheel_radius_m
    if op.longitudinal == "creepage":
        return 0.0
    return op.traction_torque_nm


def _add_drivetrain(A: np.ndarray, i_s: int, i_phi: int, spin_scale: float, dt) -> None:
    """Couple the drivetrain states [φ_c, ω_d] at ``i_phi`` to the spin velocity row ``i_s``
    (module docstring): coupling torque k φ_c + c (ω_d − s_Ω q̇_s) on both."""
    j = dt.referred_inertia_kg_m2
    k, c = dt.coupling_stiffness_nm_rad, dt.coupling_damping_nms_rad
    i_om = i_phi + 1
    A[i_phi, i_om] = 1.0
    A[i_phi, i_s] = -spin_scale
    A[i_om, i_phi] = -k / j
    A[i_om, i_om] = -c / j
    A[i_om, i_s] = c * spin_scale / j
    A[i_s, i_phi] += spin_scale * k
    A[i_s, i_om] += spin_scale * c
    A[i_s, i_s] -= spin_scale**2 * c


# ----------------------------------------------------------------------------- track
def _cubic_coefficients(tm: TrackModalModel, rail: str, direction: str, modes: np.ndarray) -> np.ndarray:
    """Per element, coefficients c_p (p = 0..3) of s(ξ) = Σ c_p ξ^p for the given modes.

    The Timoshenko (IIE) shape functions are cubic in ξ, so four samples per element
    determine them exactly; sampling ``shape_at`` keeps the track module the only source
    of the interpolation."""
    x = tm.fe.node_x_m
    ne = len(x) - 1
    xis = np.array([0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0])
    pts = (x[:-1, None] + xis[None, :] * np.diff(x)[:, None]).ravel()
    pts = np.clip(pts, x[0], x[-1])
    vals = tm.shape_at(pts, rail, direction)[:, modes].reshape(ne, 4, len(modes))
    vand_inv = np.linalg.inv(np.vander(xis, 4, increasing=True))
    return np.einsum("pk,ekm->epm", vand_inv, vals)


def _track_direction(omega: np.ndarray, D: np.ndarray, coef: np.ndarray) -> TrackDirection:
    """Complex modes of η̈ + D η̇ + diag(ω²) η = g and their per-element input/output coefficients."""
    n = len(omega)
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -np.diag(omega**2)
    A[n:, n:] = -D
    if n == 0:
        e = np.zeros((2, coef.shape[1], 4, 0), complex)
        return TrackDirection(np.zeros(0, complex), np.zeros((0, 0), complex), np.zeros((0, 0), complex), e, e, e)
    lam, V, Vinv = modes_of(A, "the track's first-order form with its modal damping")
    keep, weight = conjugate_half(lam)
    Vw = V[:, keep] * weight[None, :]
    Vi = Vinv[keep]
    flat = coef.reshape(-1, n)  # (rails · elements · 4, n): one matrix product per coefficient set
    shape = coef.shape[:3] + (len(keep),)
    beta = (flat @ Vi[:, n:].T).reshape(shape)
    gam_u = (flat @ Vw[:n]).reshape(shape)
    gam_v = (flat @ Vw[n:]).reshape(shape)
    c = np.ascontiguousarray
    return TrackDirection(lam[keep], Vw, Vi, c(beta), c(gam_u), c(gam_v))


def build_track_part(
    tm: TrackModalModel, rails, x_range, static_correction: bool, lateral: bool, damping: str = "full"
) -> TrackPart:
    """``damping``: ``full`` (the modal damping matrix) or ``diagonal`` (its diagonal only, the
    classical modal-damping approximation, kept to measure what it costs)."""
    if damping not in ("full", "diagonal"):
        raise ModelError(f"track damping {damping!r}: expected 'full' or 'diagonal'")
    omega = np.sqrt(np.maximum(tm.omega2, 0.0))
    idx_z = np.flatnonzero(tm.mode_direction == "z")
    idx_y = np.flatnonzero(tm.mode_direction == "y") if lateral else np.zeros(0, dtype=int)
    coef_z = np.stack([_cubic_coefficients(tm, r, "z", idx_z) for r in rails])
    coef_y = (
        np.stack([_cubic_coefficients(tm, r, "y", idx_y) for r in rails])
        if len(idx_y)
        else np.zeros((2, len(tm.fe.node_x_m) - 1, 4, 0))
    )
    # static correction (residual flexibility of the truncated modes) at the rail nodes over the
    # run, linear in between: at the nodes the beam FE's point flexibility is exact; inside an
    # element it dips by ~1.5 % (cubic interpolation), a discretisation ripple that, followed,
    # would excite the pass at the element-passing frequency V/Δx
    lo, hi = x_range
    nodes = tm.fe.node_x_m
    i0 = max(int(np.searchsorted(nodes, lo)) - 1, 0)
    i1 = min(int(np.searchsorted(nodes, hi)) + 1, len(nodes) - 1)
    res_x = nodes[i0 : i1 + 1]
    if not np.allclose(np.diff(res_x), res_x[1] - res_x[0], rtol=1e-9):
        raise ModelError(
            f"the rail elements over the run [{lo:.3f}, {hi:.3f}] m are not uniform: the pass needs them so"
        )
    res_z = np.zeros((2, len(res_x)))
    if static_correction:
        for i, rail in enumerate(rails):
            res_z[i] = tm.point_residuals(res_x, rail, "z")
    D = tm.damping_matrix if damping == "full" else np.diag(np.diag(tm.damping_matrix))
    D_z, D_y = D[np.ix_(idx_z, idx_z)], D[np.ix_(idx_y, idx_y)]
    cz = _track_direction(omega[idx_z], D_z, coef_z)
    cy = _track_direction(omega[idx_y], D_y, coef_y)
    return TrackPart(
        tm, omega, tm.damping_ratio.copy(), idx_z, idx_y, tm.fe.node_x_m.copy(), coef_z, coef_y, res_x, res_z,
        D_z, D_y, cz, cy,
    )  # fmt: skip


# ----------------------------------------------------------------------------- contact
def frame_gammas(models, settings: PassSettings) -> tuple[float, float]:
    """The contact frames' angles [rad] of the (left, right) contact models: their contact angles,
    or 0 with ``settings.contact_frame = "vertical"``."""
    if settings.contact_frame == "vertical":
        return 0.0, 0.0
    return tuple(float(getattr(m.point, "contact_angle_rad", 0.0)) for m in models)


def build_contact_part(models, names, rails, points, speed_m_s, wheel_radius_m, gammas=(0.0, 0.0)) -> ContactPart:
    """``gammas`` (2,) [rad]: the contact frames' angles (``contact_law.GAMMA``)."""
    consts = np.zeros((2, col.N_CONSTS))
    for c, m in enumerate(models):
        law = m.law.name
        if law not in ("kalker", "she"):
            raise ModelError(
                f"contact {names[c]!r}: creep law {law!r} is not available in the time-domain pass; "
                "use 'she' (Kalker + saturation) or 'kalker' (linear); FASTSIM/Polach serve the "
                "creep-curves and wear post-processing"
            )
        ns = m.params.non_steady
        lag = ns.enabled and ns.model == "lag"
        tau_unit = ns.relaxation_length_factor * m.hertz.a_unit_m / speed_m_s if lag else 0.0
        # spin creepage of a coned/crowned contact: −sin(γ)/r (wheel angular velocity about the normal)
        gamma = getattr(m.point, "contact_angle_rad", 0.0)
        k = consts[c]
        k[col.HERTZ_C] = m.hertz_constant_n_m1_5
        k[col.GAB_UNIT], k[col.C_UNIT] = m._gab_unit, m._c_unit
        k[col.C11], k[col.C22], k[col.C23], k[col.C33] = m.c11, m.c22, m.c23, m.c33
        k[col.MU] = m.friction_coefficient
        k[col.SATURATE] = 1.0 if law == "she" else 0.0
        k[col.TAU_UNIT] = tau_unit
        k[col.PHI0] = -np.sin(gamma) / wheel_radius_m
        k[col.A_UNIT] = m.hertz.a_unit_m
        k[col.TRANSIENT] = 1.0 if ns.enabled and ns.model == "exact_fit" else 0.0
        k[col.GAMMA] = gammas[c]
    return ContactPart(tuple(models), tuple(names), tuple(rails), np.asarray(points), consts)


def assign_rails(ws: EulerianWheelset) -> tuple[tuple[str, str], tuple[str, str]]:
    """Pair the two wheel contact points with the rails by the sign of y (left rail: y > 0)."""
    names = list(ws.contact_points)
    if len(names) != 2:
        raise ModelError(f"wheelset {ws.name!r}: the pass needs exactly two contact points, has {names}")
    ys = [ws.contact_points[n].y for n in names]
    if ys[0] * ys[1] >= 0:
        raise ModelError(f"wheelset {ws.name!r}: contact points must be on either side of y = 0 (got y = {ys})")
    order = sorted(range(2), key=lambda i: -ys[i])  # left (y > 0) first
    names = [names[i] for i in order]
    return (names[0], names[1]), ("left", "right")


def build_coupled(
    ws: EulerianWheelset,
    tm: TrackModalModel,
    contact_models,
    vehicle: VehicleParams,
    op: OperatingParams,
    settings: PassSettings,
    x_range,
) -> CoupledSystem:
    """``contact_models``: (left, right) ContactModel; ``x_range``: (x_min, x_max) of the run [m]."""
    if op.speed_m_s <= 0:
        raise ModelError(f"operating.speed_m_s = {op.speed_m_s}: the pass needs a positive rolling speed")
    names, rails = assign_rails(ws)
    gammas = frame_gammas(contact_models, settings)
    wpart = build_wheelset_part(ws, names, vehicle, op, settings, gammas)
    tpart = build_track_part(tm, rails, x_range, settings.static_correction, settings.lateral, settings.track_damping)
    pts = np.array([wpart.ws.contact_points[n].xyz for n in names])
    r = float(np.mean([wpart.ws.contact_points[n].r for n in names]))
    cpart = build_contact_part(contact_models, names, rails, pts, op.speed_m_s, r, gammas)
    if op.longitudinal == "force":  # each wheel holds half the prescribed longitudinal force
        cpart.consts[:, col.FX_MODE] = 1.0
        cpart.consts[:, col.FX_SET] = op.tangential_force_n / 2.0
    return CoupledSystem(wpart, tpart, cpart, vehicle, op, settings)
