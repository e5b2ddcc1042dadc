"""Exact per-mode discretisation of the linear parts for the kernel (first-order hold)."""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla

from ..errors import ModelError


def phi_functions(z: np.ndarray):
    """(e^z, φ1, φ2) elementwise (complex), series for small |z|."""
    z = np.asarray(z, dtype=complex)
    e = np.exp(z)
    small = np.abs(z) < 1e-4
    zs = np.where(small, 1.0, z)
    p1 = np.where(small, 1 + z / 2 + z * z / 6, (e - 1) / zs)
    p2 = np.where(small, 0.5 + z / 6 + z * z / 24, (e - 1 - z) / (zs * zs))
    return e, p1, p2


def conjugate_half(lam: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices keeping one eigenvalue of each complex-conjugate pair (Im > 0) and the real
    ones, with output weights 2 and 1: for a real system Re(Σ_all c z) = Re(Σ_kept w c z)."""
    tol = 1e-9 * max(1.0, float(np.max(np.abs(lam))))
    keep = np.flatnonzero((lam.imag > tol) | (np.abs(lam.imag) <= tol))
    weight = np.where(lam[keep].imag > tol, 2.0, 1.0)
    return keep, weight


def wheelset_discrete(part, h: float):
    """E, P1 = hφ1, P2 = hφ2, Bt = V⁻¹B, b0t = V⁻¹b0, Cw = CV (weighted), Sw = Re(CV diag(P2) V⁻¹B),
    restricted to one member of each conjugate pair (see :func:`conjugate_half`)."""
    e, p1, p2 = phi_functions(part.lam * h)
    P1, P2 = h * p1, h * p2
    Bt = part.Vinv @ part.B
    b0t = part.Vinv @ part.b0
    Cw = part.C @ part.V
    Sw = np.real(Cw @ (P2[:, None] * Bt))
    keep, weight = conjugate_half(part.lam)
    Cw_half = Cw[:, keep] * weight[None, :]
    return (
        e[keep],
        P1[keep],
        P2[keep],
        Bt[keep].astype(complex),
        b0t[keep].astype(complex),
        np.ascontiguousarray(Cw_half.astype(complex)),
        Sw,
    )


def track_discrete(omega: np.ndarray, zeta: np.ndarray, h: float):
    """Per mode (n, 2, 2) E and (n, 2) Γ1, Γ2 of η̈ + 2ζωη̇ + ω²η = g with g linear over the step
    (Van Loan: expm of the augmented matrix [[A, b, 0], [0, 0, 1/h], [0, 0, 0]]·h)."""
    n = len(omega)
    M = np.zeros((n, 4, 4))
    M[:, 0, 1] = 1.0
    M[:, 1, 0] = -(omega**2)
    M[:, 1, 1] = -2 * zeta * omega
    M[:, 1, 2] = 1.0
    M[:, 2, 3] = 1.0 / h
    X = sla.expm(M * h)
    return np.ascontiguousarray(X[:, :2, :2]), np.ascontiguousarray(X[:, :2, 2]), np.ascontiguousarray(X[:, :2, 3])


def modes_of(A: np.ndarray, what: str, hint: str = "") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(λ, V, V⁻¹) of a first-order state matrix A, refused (ModelError naming ``what``, with
    ``hint``) when the eigenvectors are (nearly) defective: ‖V‖‖V⁻¹‖ (Frobenius, an upper bound of
    the condition number at the cost of the inverse every caller needs) above 1e10."""
    lam, V = sla.eig(A)
    Vinv = np.linalg.inv(V)
    cond = np.linalg.norm(V) * np.linalg.norm(Vinv)
    if not np.isfinite(cond) or cond > 1e10:
        raise ModelError(f"{what} is (nearly) defective (eigenvector condition {cond:.3g}){hint}")
    return lam, V, Vinv
