"""Modal model of the finite track: the form the coupled time-domain pass steps.

Real modes of the undamped FE track up to ``cutoff_hz`` (mass-normalised:
Φᵀ M Φ = I, Φᵀ K Φ = diag ω²). In modal coordinates q (u ≈ Φ q)::

    q̈ + D q̇ + diag(ω²) q = Φᵀ f,   D = Φᵀ C Φ  (dense, non-proportional pads/ballast)

``damping_ratio`` = diag(D) / (2ω) is the cheapest (diagonal) approximation.
Rail displacement at a point x is ``shape_at(x, rail, direction) @ q``, evaluated with
the beam element's shape functions (continuous across element and sleeper
boundaries); a point force F at x enters as ``generalised_force(x, ..., F)`` =
shape_at(x)ᵀ F.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from ..errors import ModelError
from . import beam
from .assembly import TrackFE, _section, decoupled_blocks, rail_index


@dataclass(frozen=True, eq=False)
class TrackModalModel:
    """Truncated modal model of a :class:`~corrugation.track.assembly.TrackFE`.

    Attributes: ``omega2`` (n,) [rad²/s²], ``modes`` Φ (n_dof, n) mass-normalised,
    ``damping_matrix`` D (n, n) [1/s], ``damping_ratio`` (n,) [-], ``mode_direction``
    (n,) 'z' or 'y' (vertical and lateral are uncoupled), ``cutoff_hz``.
    """

    fe: TrackFE
    omega2: np.ndarray
    modes: np.ndarray
    damping_matrix: np.ndarray
    damping_ratio: np.ndarray
    mode_direction: np.ndarray
    cutoff_hz: float

    @property
    def n_modes(self) -> int:
        return len(self.omega2)

    @property
    def f_hz(self) -> np.ndarray:
        return np.sqrt(np.maximum(self.omega2, 0.0)) / (2 * np.pi)

    # ---------------------------------------------------------------- moving point
    def _nodal(self, rail, direction):
        key = (rail_index(rail), direction)
        cache = self.__dict__.setdefault("_nodal_cache", {})
        if key not in cache:
            w = self.modes[self.fe.rail_dofs(rail, direction, "w")]
            t = self.modes[self.fe.rail_dofs(rail, direction, "theta")]
            cache[key] = (np.ascontiguousarray(w), np.ascontiguousarray(t))
        return cache[key]

    def _shape(self, x_m, rail, direction, derivative):
        scalar = np.ndim(x_m) == 0
        e, xi = self.fe.element_at(x_m)
        x_nodes = self.fe.node_x_m
        le = x_nodes[e + 1] - x_nodes[e]
        ei, kga = _section(self.fe.params, direction)
        phi = 12.0 * ei / (kga * le**2) if np.isfinite(kga) else np.zeros_like(le)
        fn = beam.displacement_shape_dx if derivative else beam.displacement_shape
        n = _shape_rows(fn, xi, le, phi)
        pw, pt = self._nodal(rail, direction)
        out = n[:, 0:1] * pw[e] + n[:, 1:2] * pt[e] + n[:, 2:3] * pw[e + 1] + n[:, 3:4] * pt[e + 1]
        return out[0] if scalar else out

    def shape_at(self, x_m, rail, direction: str) -> np.ndarray:
        """Rail displacement [m] per unit modal coordinate at x [m]: (n,) or (n_x, n)."""
        return self._shape(x_m, rail, direction, False)

    def shape_dx_at(self, x_m, rail, direction: str) -> np.ndarray:
        """d/dx of :meth:`shape_at` [1/m] (for the convective term v·∂w/∂x of a moving point)."""
        return self._shape(x_m, rail, direction, True)

    def generalised_force(self, x_m, rail, direction: str, force_n) -> np.ndarray:
        """Modal force (n,) [N per unit modal coordinate] of point forces F [N] at x [m]."""
        s = self.shape_at(np.atleast_1d(x_m), rail, direction)
        return s.T @ np.broadcast_to(np.asarray(force_n, dtype=float), (s.shape[0],))

    def displacement(self, q, x_m, rail, direction: str):
        """Rail displacement [m] at x for modal coordinates q (n,)."""
        return self.shape_at(x_m, rail, direction) @ q

    # ---------------------------------------------------------------- truncation
    def static_residual(self, x_force_m, x_resp_m, rail_force, rail_resp, direction: str) -> np.ndarray:
        """Residual flexibility [m/N] of the modes above the cut-off, (n_resp,).

        Full-FE static transfer flexibility H_r K⁻¹ H_fᵀ minus its modal sum
        Σ s_r s_f / ω². Added as a quasi-static spring in series at a contact point it
        restores the static deflection the truncated modes miss (static correction).
        """
        x_resp = np.atleast_1d(np.asarray(x_resp_m, dtype=float))
        fe = self.fe
        block, lu = self._static_lu(direction)
        hf = fe.interpolation([float(x_force_m)], rail_force, direction)[:, block].toarray().ravel()
        hr = fe.interpolation(x_resp, rail_resp, direction)[:, block]
        full = hr @ lu.solve(hf)
        sf = self.shape_at(float(x_force_m), rail_force, direction)
        sr = self.shape_at(x_resp, rail_resp, direction)
        return full - sr @ (sf / self.omega2)

    def point_residuals(self, x_m, rail, direction: str) -> np.ndarray:
        """Own residual flexibility [m/N] at each x (n_x,): :meth:`static_residual` with the force
        and the response at the same point, for many points in one multi-right-hand-side solve."""
        x = np.atleast_1d(np.asarray(x_m, dtype=float))
        block, lu = self._static_lu(direction)
        h = self.fe.interpolation(x, rail, direction)[:, block]
        full = np.einsum("ij,ji->i", h.toarray(), lu.solve(h.T.toarray()))
        s = self.shape_at(x, rail, direction)
        return full - np.einsum("ij,ij->i", s, s / self.omega2)

    def _static_lu(self, direction):
        import scipy.sparse.linalg as spla

        cache = self.__dict__.setdefault("_lu_cache", {})
        if direction not in cache:
            probe = self.fe.rail_dofs(0, direction)[0]
            block = next(b for b in decoupled_blocks(self.fe) if probe in b)
            cache[direction] = (block, spla.splu(self.fe.stiffness[block][:, block].tocsc(), permc_spec="COLAMD"))
        return cache[direction]

    # ---------------------------------------------------------------- frequency domain
    def receptance(
        self, f_hz, x_force_m, x_resp_m, rail_force, rail_resp, direction: str, diagonal=False, residual=False
    ):
        """Modal receptance [m/N] (n_f,) between two points, same direction.

        ``diagonal`` uses only ``damping_ratio`` (the diagonal approximation);
        ``residual`` adds :meth:`static_residual` (static correction of truncation).
        """
        a = self.shape_at(float(x_force_m), rail_force, direction)
        b = self.shape_at(float(x_resp_m), rail_resp, direction)
        sel = np.flatnonzero(self.mode_direction == direction)
        a, b = a[sel], b[sel]
        w2 = self.omega2[sel]
        out = np.empty(len(np.atleast_1d(f_hz)), dtype=complex)
        if diagonal:
            zeta = self.damping_ratio[sel]
            for i, f in enumerate(np.atleast_1d(f_hz)):
                w = 2 * np.pi * f
                out[i] = np.sum(a * b / (w2 - w * w + 2j * zeta * np.sqrt(w2) * w))
            return out + (
                self.static_residual(x_force_m, x_resp_m, rail_force, rail_resp, direction)[0] if residual else 0.0
            )
        d = self.damping_matrix[np.ix_(sel, sel)]
        for i, f in enumerate(np.atleast_1d(f_hz)):
            w = 2 * np.pi * f
            z = np.diag(w2 - w * w) + 1j * w * d
            out[i] = b @ np.linalg.solve(z, a)
        if residual:
            out += self.static_residual(x_force_m, x_resp_m, rail_force, rail_resp, direction)[0]
        return out


def _shape_rows(fn, xi, le, phi):
    """Shape-function rows (n_x, 4) for per-point element length and shear parameter."""
    out = np.empty((len(xi), 4))
    for length, ph in {(float(a), float(b)) for a, b in zip(le, phi)}:
        sel = (le == length) & (phi == ph)
        out[sel] = fn(xi[sel], length, ph)
    return out


def build_modal_model(fe: TrackFE, cutoff_hz: float | None = None) -> TrackModalModel:
    """Undamped real modes of ``fe`` below ``cutoff_hz`` (default params.modal_cutoff_hz)."""
    cutoff = fe.params.modal_cutoff_hz if cutoff_hz is None else cutoff_hz
    lam_max = (2 * np.pi * cutoff) ** 2
    vals, vecs, dirs = [], [], []
    n_dof = fe.n_dof
    z_dofs = set(fe.rail_dofs(0, "z").tolist())
    for block in decoupled_blocks(fe):
        k = fe.stiffness[block][:, block].toarray()
        m = fe.mass[block][:, block].toarray()
        # dense generalised eigh restricted to the wanted window: exact and fast at this size
        w2, v = sla.eigh(k, m, subset_by_value=(-np.inf, lam_max))
        full = np.zeros((n_dof, len(w2)))
        full[block] = v
        vals.append(w2)
        vecs.append(full)
        dirs.append(np.full(len(w2), "z" if z_dofs & set(block.tolist()) else "y"))
    omega2 = np.concatenate(vals)
    if omega2.size == 0:
        raise ModelError(f"no track mode below modal_cutoff_hz = {cutoff:g} Hz")
    order = np.argsort(omega2)
    omega2 = omega2[order]
    phi = np.concatenate(vecs, axis=1)[:, order]
    direction = np.concatenate(dirs)[order]
    if omega2[0] <= 0:
        raise ModelError("the track has a zero-frequency mode: it is not supported (check stiffnesses)")
    d = phi.T @ (fe.damping @ phi)
    d = 0.5 * (d + d.T)
    zeta = np.diag(d) / (2 * np.sqrt(omega2))
    return TrackModalModel(
        fe=fe,
        omega2=omega2,
        modes=phi,
        damping_matrix=d,
        damping_ratio=zeta,
        mode_direction=direction,
        cutoff_hz=float(cutoff),
    )
