"""The local frame of each contact in the pass: the normal rotated about +x by the contact angle γ.

Axes: x along the track, y lateral (the left rail at y > 0), z up. The frame of a contact of
contact angle γ (``contact_law.GAMMA``, the rotation of ``ContactPointGeometry``: a flange
contact of the left wheel has γ > 0, of the right wheel γ < 0) is::

    e_x = (1, 0, 0),   e_t = (0, cos γ, sin γ),   e_n = (0, −sin γ, cos γ)

e_n is the normal of the rail's surface at the contact, pointing into the wheel: a normal force
N > 0 pushes the wheel away from the rail. Each contact's forces in the pass are (f_x, f_t, N)
in this frame; on the wheel and the rail they act as the global vector f = f_x e_x + f_t e_t + N e_n
(the rail takes −f), i.e. f_y = f_t cos γ − N sin γ, f_z = f_t sin γ + N cos γ.

What the contact law sees is the relative motion projected on the frame: the penetration along
e_n, the lateral creepage along e_t, the spin about e_n::

    δ = e_n·(w_rail − u_wheel) + r cos γ,   η = e_t·(v_wheel − v_rail)/V,   φ = φ0 + e_n·δω/V

with δω = (0, δΩ, ψ̇) the wheelset's angular velocity perturbation (spin rate, yaw rate) and r
the vertical roughness of the rail head (its normal component r cos γ). At γ = 0 all of it is the
vertical-normal pass. The wheelset's input and output matrices are rotated once at assembly
(:func:`rotate_wheelset`); the track, whose vertical and lateral modes are apart, takes the global
components (:func:`track_loads`) and gives its outputs to :func:`rail_normal` /
:func:`rail_tangent`. The frame is fixed for a pass (the Eulerian contact point does not move):
the geometry of a curving solution, not one that follows the wheelset's lateral vibration.

The functions are plain arithmetic on their arguments, so NumPy arrays, floats and casadi
expressions all pass through.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "rotation",
    "track_loads",
    "rail_normal",
    "rail_tangent",
    "spin_about_normal",
    "global_lateral",
    "rotate_wheelset",
    "to_global",
]


def rotation(gamma: float) -> np.ndarray:
    """R (3, 3) whose rows are e_x, e_t, e_n in global components: f_local = R f_global."""
    c, s = math.cos(gamma), math.sin(gamma)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])


def track_loads(F, gammas):
    """Global lateral and vertical force components (fy (2,), fz (2,)) [N] of the contact forces
    F = (f_x, f_t, N) × 2 on the wheels (what the rails take with the opposite sign)."""
    fy = [F[3 * c + 1] * math.cos(g) - F[3 * c + 2] * math.sin(g) for c, g in enumerate(gammas)]
    fz = [F[3 * c + 1] * math.sin(g) + F[3 * c + 2] * math.cos(g) for c, g in enumerate(gammas)]
    if isinstance(F, np.ndarray):
        return np.array(fy), np.array(fz)
    return fy, fz


def rail_normal(gamma: float, w_y, w_z):
    """The rail's displacement along e_n [m] from its lateral w_y and vertical w_z [m]."""
    return w_z * math.cos(gamma) - w_y * math.sin(gamma)


def rail_tangent(gamma: float, v_y, v_z):
    """The rail's velocity along e_t [m/s] from its lateral v_y and vertical v_z [m/s]."""
    return v_y * math.cos(gamma) + v_z * math.sin(gamma)


def global_lateral(gamma: float, u_t, u_n):
    """The global lateral component e_y·u of a vector with contact-frame components (u_t, u_n) (the
    x component does not enter): cos γ u_t − sin γ u_n (floats, arrays or casadi expressions)."""
    return math.cos(gamma) * u_t - math.sin(gamma) * u_n


def spin_about_normal(gamma: float, spin_rate, yaw_rate):
    """ω_n = e_n·(0, δΩ, ψ̇) [rad/s]: the spin the contact sees of the wheelset's spin-rate and
    yaw-rate perturbations [rad/s]."""
    return yaw_rate * math.cos(gamma) - spin_rate * math.sin(gamma)


def to_global(vectors, gammas):
    """Per contact 3-vectors in the contact frame, (..., 6) as (x, t, n) × 2, in global
    components (x, y, z) × 2 (e.g. a sampled wheel displacement)."""
    v = np.array(vectors, dtype=float, copy=True)
    for c, g in enumerate(gammas):
        v[..., 3 * c : 3 * c + 3] = v[..., 3 * c : 3 * c + 3] @ rotation(g)
    return v


def rotate_wheelset(B: np.ndarray, C: np.ndarray, gammas, rows_per_contact: int = 6) -> tuple[np.ndarray, np.ndarray]:
    """The wheelset's contact-force input columns and contact output rows in the contact frames.

    ``B`` (m, 3·2): columns (f_x, f_y, f_z) per contact → (f_x, f_t, N); ``C`` rows
    (u_x, u_y, u_z, v_x, v_y, v_z) per contact → (u_x, u_t, u_n, v_x, v_t, v_n). Other rows and
    columns are kept. Global f = Rᵀ f_local, so B_local = B Rᵀ; u_local = R u, so C_local = R C."""
    B = B.copy()
    C = C.copy()
    for c, g in enumerate(gammas):
        R = rotation(g)
        B[:, 3 * c : 3 * c + 3] = B[:, 3 * c : 3 * c + 3] @ R.T
        r0 = rows_per_contact * c
        C[r0 : r0 + 3] = R @ C[r0 : r0 + 3]
        C[r0 + 3 : r0 + 6] = R @ C[r0 + 3 : r0 + 6]
    return B, C
