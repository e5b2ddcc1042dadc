"""Compiled track sweep of the pass (numba): the modal track's share of one step, in real arithmetic.

The track of one direction is n_h complex first-order modes z (``assembly.TrackDirection``):
ż = λ z − Σ_p a_p(x_p) F_p, a rail output at contact p is Re Σ_k σ_k a_k(x_p) z_k. The input
coefficient a(x) = V⁻¹[:, n:] s(x) and the output coefficient γ(x) = s(x)ᵀ V[:n] of a mode are
proportional (σ_k = γ_k / a_k, constant along the rail) because the modal damping matrix is
symmetric: the left eigenvector of the quadratic eigenproblem (λ² + λD + Ω²) φ = 0 is the
right one transposed (``docs/theory/track.md`` §Complex modes). So one cubic per contact and
mode is evaluated per step, not two.

Arrays are structure-of-arrays (real and imaginary parts apart, the mode index last and
contiguous) so that every loop below is a plain loop over modes that LLVM vectorises: a
step is a handful of passes over a few kB, all in L1.

A step, per direction. The state carried between steps is the free response z_f and the input
u_n = −Σ a_p(x_n) F_p,n of the last step (z = z_f + hφ2 u, formed only when sampled), so that
accepting a step is one pass: z_f,n+1 = e^{λh} z_f,n + (e^{λh} hφ2 + h(φ1 − φ2)) u_n.

* ``sweep`` — the coefficients a_p at the new positions, the new free response, and the outputs
  with every force at its prediction, proj_p = Re Σ σ a_p (z_f + hφ2 u_pred);
* ``compliance`` — the step compliance between the two contacts of a wheelset,
  comp_pq = −Re Σ_k σ_k hφ2_k a_p,k a_q,k (symmetric). Both contacts of a wheelset lie in the same
  element, so comp_pq is a polynomial of degree 6 in ξ per element, tabulated once per step size
  (``compliance_table``): no work per mode and step;
* ``input_sum`` — u = −Σ a_p F_p of the accepted forces, for a sampled state (``outputs``) and
  at the end of a run; during stepping ``sweep`` forms it in the pass that replaces a_p;
* ``outputs`` — the rail outputs of the accepted state under every contact (sampled steps).
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np
from numba import njit

from .kernel import FAST

#: One direction: E (e^{λh}), Q (e^{λh} hφ2 + h(φ1 − φ2)), P2 (hφ2), S (σ, the output the kernel
#: uses), SP2 (σ·hφ2), U (σ of the sampled displacement), each split in real ``r`` and imaginary
#: ``i`` (n_h,); A (2 rails, n_elem, 4, n_h) cubic coefficients in ξ of the input coefficient a;
#: C (n_elem, 3, 7) the step compliances (rails 00, 01, 11) as polynomials in ξ (ascending);
#: R (n_h,) ±1 and sym (1 or 0): on a track symmetric about its centre line every mode is
#: symmetric or antisymmetric, a(rail 1) = R a(rail 0), and the sweep reads one rail's
#: coefficients only (half the memory traffic of the step's largest loop). S2r, S2i: the ratio σ₂/σ
#: of the *other* output's σ₂ (velocity of the vertical direction, displacement of the lateral one)
#: to σ (0 where σ = 0), C2 its compliance table: a contact frame rotated by its contact angle
#: reads both outputs (``contact_frame``, :func:`other_outputs`).
TrackDir = namedtuple("TrackDir", "Er Ei Qr Qi P2r P2i Sr Si SP2r SP2i Ur Ui Ar Ai C R sym S2r S2i C2")

#: a mode is taken as (anti)symmetric between the rails when its two rails' coefficient tables
#: agree to this relative norm (the eigensolver's round-off is ~1e-8 on a symmetric track)
SYMMETRY_TOL = 1e-6


def rail_symmetry(beta: np.ndarray) -> tuple[np.ndarray, float]:
    """(R, err): R_k = ±1 the sign relating mode k's rail-1 coefficients to its rail-0 ones and
    err the largest relative mismatch ‖β₁ − R β₀‖ / max(‖β₀‖, ‖β₁‖) over the modes."""
    n = beta.shape[-1]
    if n == 0:
        return np.ones(0), 0.0
    b0 = beta[0].reshape(-1, n)
    b1 = beta[1].reshape(-1, n)
    R = np.where(np.real(np.sum(np.conj(b0) * b1, axis=0)) >= 0.0, 1.0, -1.0)
    scale = np.maximum(np.linalg.norm(b0, axis=0), np.linalg.norm(b1, axis=0))
    err = np.linalg.norm(b1 - R * b0, axis=0) / np.where(scale > 0, scale, 1.0)
    return R, float(err.max())


def compliance_table(beta: np.ndarray, sp2: np.ndarray) -> np.ndarray:
    """(n_elem, 3, 7) coefficients in ξ of comp_pq(ξ) = −Re Σ_k sp2_k β_p,k(ξ) β_q,k(ξ) for the rail
    pairs (0, 0), (0, 1), (1, 1), from the cubic coefficients ``beta`` (2, n_elem, 4, n_h)."""
    ne = beta.shape[1]
    out = np.zeros((ne, 3, 7))
    for j, (r1, r2) in enumerate(((0, 0), (0, 1), (1, 1))):
        t = -np.real(np.einsum("eik,ejk,k->eij", beta[r1], beta[r2], sp2))
        for i in range(4):
            out[:, j, i : i + 4] += t[:, i, :]
    return out


#: byte alignment of the kernel's per-mode arrays (a cache line: no vector load straddles two)
ALIGN = 64
_LANE = ALIGN // 8  # doubles per cache line


def padded_modes(n: int) -> int:
    """The mode count the kernel works with: n rounded up to whole cache lines (the extra modes
    are zero in every table, so they add nothing to any sum)."""
    return -(-n // _LANE) * _LANE


def _aligned_zeros(shape) -> np.ndarray:
    """Zeros of ``shape`` starting on an ``ALIGN``-byte boundary (NumPy itself aligns to 16)."""
    size = int(np.prod(shape))
    buf = np.zeros(size + _LANE)
    off = (-buf.ctypes.data % ALIGN) // 8
    return buf[off : off + size].reshape(shape)


def _row_stride(n_pad: int, rows: int) -> int:
    """Row stride [doubles] of a block of ``rows`` arrays of n_pad modes: n_pad plus whole cache
    lines, chosen so that no two rows start at the same address modulo 4 kB (the sweep streams a
    dozen of them at once; rows aliasing in the L1 sets or in 4 kB store-to-load checks slowed
    the step by up to 15 %, depending on where the allocator happened to put them)."""
    for skew in range(_LANE, 64 * _LANE, _LANE):
        stride = n_pad + skew
        starts = {(i * stride * 8) % 4096 // ALIGN for i in range(rows)}
        if len(starts) == rows:
            return stride
    return n_pad + _LANE


def _packed(rows: list[np.ndarray], n_pad: int) -> list[np.ndarray]:
    """Copies of equal-length 1-D arrays as the rows of one aligned block, each padded with zeros
    to n_pad (contiguous, ``ALIGN``-aligned views)."""
    stride = _row_stride(n_pad, len(rows))
    block = _aligned_zeros((len(rows), stride))
    out = []
    for i, a in enumerate(rows):
        block[i, : len(a)] = a
        out.append(block[i, :n_pad])
    return out


def _padded_table(a: np.ndarray, n_pad: int) -> np.ndarray:
    """An aligned copy of ``a`` (…, n) with its last axis padded with zeros to n_pad."""
    out = _aligned_zeros(a.shape[:-1] + (n_pad,))
    out[..., : a.shape[-1]] = a
    return out


def track_dir(d, h: float, output: str) -> TrackDir:
    """Arrays of a ``TrackDirection`` ``d`` at step h [s]; ``output`` the rail output the contact
    sees: ``u`` (displacement, vertical) or ``v`` (velocity, lateral). Sampled: displacement.

    The per-mode arrays have ``padded_modes(n)`` entries (zero beyond the n modes): the kernel's
    modal state and work arrays are that long (``empty_work``), the first n entries the modes."""
    from .discretise import phi_functions

    e, p1, p2 = phi_functions(d.lam * h)
    p12, p2 = h * (p1 - p2), h * p2
    su = d.output_ratio
    s = su if output == "u" else d.lam * su
    s2 = d.lam * su if output == "u" else su
    ratio = np.divide(s2, s, out=np.zeros_like(s2), where=np.abs(s) > 0)
    R, err = rail_symmetry(d.beta)
    sym = err <= SYMMETRY_TOL
    # on a symmetric track every use of rail 1 sees exactly R · rail 0, the sweep's own rule
    beta = np.stack([d.beta[0], R * d.beta[0]]) if sym else d.beta
    n_pad = padded_modes(len(d.lam))
    parts = []
    for a in (e, e * p2 + p12, p2, s, s * p2, su):
        parts += [np.real(a), np.imag(a)]
    parts = _packed(parts + [R, np.real(ratio), np.imag(ratio)], n_pad)
    Ar, Ai = _padded_table(beta.real, n_pad), _padded_table(beta.imag, n_pad)
    return TrackDir(
        *parts[:12], Ar, Ai, compliance_table(beta, s * p2), parts[12], int(sym), parts[13], parts[14],
        compliance_table(beta, s2 * p2),
    )  # fmt: skip


@njit(**FAST)
def sweep(d, zfr, zfi, ur, ui, es, xis, f_old, f_pred, anr, ani, wr, wi, proj):
    """Coefficients at the new positions, free response and projections (module docstring).
    In: z_f (zfr, zfi) of the last step, overwritten by the new one; (anr, ani) the coefficients
    a_n of the last step's positions and f_old (2W,) [N] its accepted forces, from which the input
    u_n = −Σ a_n F_n is formed (to ur, ui) in the same pass that overwrites a with the new
    positions' (element and ξ per wheelset: es, xis); f_pred (2W,) [N]. Out: a (anr, ani)
    (2W, n_h), proj (2W,) [m or m/s]; wr, wi (n_h,) σ (z_f + hφ2 u_pred) (:func:`other_outputs`
    reads them)."""
    Er, Ei, Qr, Qi, P2r, P2i, Sr, Si = d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]
    Ar, Ai, R, sym = d[12], d[13], d[15], d[16] == 1
    n = len(zfr)
    W = len(f_pred) // 2
    for w in range(W):
        # both rails of a wheelset share the element: one pass evaluates both cubics. The first
        # wheelset assigns the sums, the others add to them (no separate zeroing pass)
        e = es[w]
        xi = xis[w]
        p, q = 2 * w, 2 * w + 1
        fp, fq = f_pred[p], f_pred[q]
        op, oq = f_old[p], f_old[q]
        keep = 0.0 if w == 0 else 1.0
        if sym:  # rail 1 is R · rail 0: its row of (anr, ani) is not written (consumers use R)
            for k in range(n):
                go = op + R[k] * oq
                ur[k] = keep * ur[k] - anr[p, k] * go
                ui[k] = keep * ui[k] - ani[p, k] * go
                apr = Ar[0, e, 0, k] + xi * (Ar[0, e, 1, k] + xi * (Ar[0, e, 2, k] + xi * Ar[0, e, 3, k]))
                api = Ai[0, e, 0, k] + xi * (Ai[0, e, 1, k] + xi * (Ai[0, e, 2, k] + xi * Ai[0, e, 3, k]))
                anr[p, k] = apr
                ani[p, k] = api
                g = fp + R[k] * fq
                wr[k] = keep * wr[k] - apr * g
                wi[k] = keep * wi[k] - api * g
            continue
        for k in range(n):
            ur[k] = keep * ur[k] - (anr[p, k] * op + anr[q, k] * oq)
            ui[k] = keep * ui[k] - (ani[p, k] * op + ani[q, k] * oq)
            apr = Ar[0, e, 0, k] + xi * (Ar[0, e, 1, k] + xi * (Ar[0, e, 2, k] + xi * Ar[0, e, 3, k]))
            api = Ai[0, e, 0, k] + xi * (Ai[0, e, 1, k] + xi * (Ai[0, e, 2, k] + xi * Ai[0, e, 3, k]))
            aqr = Ar[1, e, 0, k] + xi * (Ar[1, e, 1, k] + xi * (Ar[1, e, 2, k] + xi * Ar[1, e, 3, k]))
            aqi = Ai[1, e, 0, k] + xi * (Ai[1, e, 1, k] + xi * (Ai[1, e, 2, k] + xi * Ai[1, e, 3, k]))
            anr[p, k] = apr
            ani[p, k] = api
            anr[q, k] = aqr
            ani[q, k] = aqi
            wr[k] = keep * wr[k] - (apr * fp + aqr * fq)
            wi[k] = keep * wi[k] - (api * fp + aqi * fq)
    for k in range(n):
        fr = Er[k] * zfr[k] - Ei[k] * zfi[k] + Qr[k] * ur[k] - Qi[k] * ui[k]
        fi = Er[k] * zfi[k] + Ei[k] * zfr[k] + Qr[k] * ui[k] + Qi[k] * ur[k]
        zfr[k] = fr
        zfi[k] = fi
        pr = fr + P2r[k] * wr[k] - P2i[k] * wi[k]
        pi = fi + P2r[k] * wi[k] + P2i[k] * wr[k]
        wr[k] = Sr[k] * pr - Si[k] * pi
        wi[k] = Sr[k] * pi + Si[k] * pr
    _project(anr, ani, wr, wi, R, sym, proj)


@njit(**FAST)
def other_outputs(d, anr, ani, wr, wi, w2r, w2i, proj2):
    """proj2 (2W,): the other output (``S2r``, ``S2i``) under every contact with the forces at their
    predictions, from the sweep's σ (z_f + hφ2 u_pred) in (wr, wi): σ₂ p = (σ₂/σ) σ p. A separate
    pass (rotated contact frames only) keeps the sweep's loops free of a branch."""
    S2r, S2i, R, sym = d[17], d[18], d[15], d[16] == 1
    for k in range(len(wr)):
        w2r[k] = S2r[k] * wr[k] - S2i[k] * wi[k]
        w2i[k] = S2r[k] * wi[k] + S2i[k] * wr[k]
    _project(anr, ani, w2r, w2i, R, sym, proj2)


@njit(inline="always", **FAST)
def _project(anr, ani, wr, wi, R, sym, proj):
    """proj_p = Re Σ_k a_p,k (wr + i wi)_k for every contact p (2W,)."""
    n = len(wr)
    for w in range(len(proj) // 2):
        p, q = 2 * w, 2 * w + 1
        s_p = 0.0
        s_q = 0.0
        if sym:
            for k in range(n):
                v = anr[p, k] * wr[k] - ani[p, k] * wi[k]
                s_p += v
                s_q += R[k] * v
        else:
            for k in range(n):
                s_p += anr[p, k] * wr[k] - ani[p, k] * wi[k]
                s_q += anr[q, k] * wr[k] - ani[q, k] * wi[k]
        proj[p] = s_p
        proj[q] = s_q


@njit(**FAST)
def compliance(d, es, xis, comp, other=False):
    """comp (2W, 2): the step compliance of each contact with its own wheelset's two, from the
    table (module docstring) at each wheelset's element and ξ; ``other``: of the other output
    (``S2r``, ``C2``)."""
    C = d[19] if other else d[14]
    for w in range(len(es)):
        e = es[w]
        xi = xis[w]
        for j in range(3):
            acc = C[e, j, 6]
            for m in range(5, -1, -1):
                acc = acc * xi + C[e, j, m]
            if j == 0:
                comp[2 * w, 0] = acc
            elif j == 1:
                comp[2 * w, 1] = acc
                comp[2 * w + 1, 0] = acc
            else:
                comp[2 * w + 1, 1] = acc


@njit(**FAST)
def input_sum(d, anr, ani, f, ur, ui):
    """u = −Σ_p a_p F_p (n_h,): the modal input of the forces f (2W,) [N]; accepting a step."""
    R, sym = d[15], d[16] == 1
    n = len(ur)
    for k in range(n):
        ur[k] = 0.0
        ui[k] = 0.0
    for w in range(len(f) // 2):
        p, q = 2 * w, 2 * w + 1
        fp, fq = f[p], f[q]
        if sym:
            for k in range(n):
                g = fp + R[k] * fq
                ur[k] -= anr[p, k] * g
                ui[k] -= ani[p, k] * g
        else:
            for k in range(n):
                ur[k] -= anr[p, k] * fp + anr[q, k] * fq
                ui[k] -= ani[p, k] * fp + ani[q, k] * fq


@njit(**FAST)
def free_of_state(d, zr, zi, ur, ui, zfr, zfi):
    """z_f = z − hφ2 u: the carried free response of a state z with the input u (start of a run)."""
    P2r, P2i = d[4], d[5]
    for k in range(len(zr)):
        zfr[k] = zr[k] - (P2r[k] * ur[k] - P2i[k] * ui[k])
        zfi[k] = zi[k] - (P2r[k] * ui[k] + P2i[k] * ur[k])


@njit(**FAST)
def state(d, zfr, zfi, ur, ui, zr, zi):
    """z = z_f + hφ2 u: the modal state after the accepted step."""
    P2r, P2i = d[4], d[5]
    for k in range(len(zr)):
        zr[k] = zfr[k] + P2r[k] * ur[k] - P2i[k] * ui[k]
        zi[k] = zfi[k] + P2r[k] * ui[k] + P2i[k] * ur[k]


@njit(**FAST)
def outputs(d, Sr, Si, anr, ani, zfr, zfi, ur, ui, out):
    """out (2W,) = Re Σ_k σ_k a_k z_k at every contact, z = z_f + hφ2 u (a from the last sweep):
    the rail outputs of the state after the accepted step (σ = ``Sr``, ``Si``: which output).
    z is formed once per mode; on a symmetric track each wheelset's two contacts come from one
    coefficient row."""
    P2r, P2i, R, sym = d[4], d[5], d[15], d[16] == 1
    n = len(zfr)
    for p in range(len(out)):
        out[p] = 0.0
    for w in range(len(out) // 2):
        p, q = 2 * w, 2 * w + 1
        s_p = 0.0
        s_q = 0.0
        for k in range(n):
            zr = zfr[k] + P2r[k] * ur[k] - P2i[k] * ui[k]
            zi = zfi[k] + P2r[k] * ui[k] + P2i[k] * ur[k]
            wr = Sr[k] * zr - Si[k] * zi  # σ z: the coefficient of Re(a · σ z)
            wi = Sr[k] * zi + Si[k] * zr
            v = anr[p, k] * wr - ani[p, k] * wi
            s_p += v
            if sym:
                s_q += R[k] * v
            else:
                s_q += anr[q, k] * wr - ani[q, k] * wi
        out[p] = s_p
        out[q] = s_q


@njit(**FAST)
def coefficients(d, rl, e, xi, anr, ani, p):
    """a at (rail rl, element e, ξ) into row p of (anr, ani)."""
    Ar, Ai = d[12], d[13]
    for k in range(Ar.shape[3]):
        anr[p, k] = Ar[rl, e, 0, k] + xi * (Ar[rl, e, 1, k] + xi * (Ar[rl, e, 2, k] + xi * Ar[rl, e, 3, k]))
        ani[p, k] = Ai[rl, e, 0, k] + xi * (Ai[rl, e, 1, k] + xi * (Ai[rl, e, 2, k] + xi * Ai[rl, e, 3, k]))


@njit(**FAST)
def empty_work(nc, n):
    """Work arrays of one direction: zfr, zfi, anr, ani, wr, wi, ur, ui."""
    z = np.zeros
    return z(n), z(n), z((nc, n)), z((nc, n)), z(n), z(n), z(n), z(n)
