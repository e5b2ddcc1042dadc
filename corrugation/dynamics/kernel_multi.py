"""Compiled stepping kernel of a pass with several wheelsets on one track (numba).

The scheme of ``kernel`` (exponential first-order-hold propagators for every linear part, an
implicit chord-Newton solve of the contact forces at the end of the step) for W wheelsets of
two contacts each, running at fixed distances ``offset_m`` behind the leading one
(contact of wheelset w at x − d_w), on one modal two-rail track:

* the track's modal state carries the interaction between the wheelsets: its free response
  takes the forces of all 2W contacts, and the step compliance between every pair of contacts
  (Σ_k s_k(x_a) s_k(x_b) G2_k) enters the implicit solve, which is therefore the exact
  coupled solve of all 6W forces. Its Newton uses a block-diagonal (per-wheelset 6×6)
  chord Jacobian: the cross-wheelset compliance through the track within one step is
  orders of magnitude below the Hertz compliance, so the block iteration converges as fast;
* the bogie frames couple their wheelsets through the primary suspension, *explicitly*: each
  wheelset's journal-force input (the frame's part of the axle-box spring and damper forces)
  varies linearly over the step to an extrapolated end value, then each frame (its own
  diagonalised first-order system, inputs the journal motion of its wheelsets) is stepped with
  the wheelsets' actual motion and gives the journal forces of the next step. The coupling is
  at the suspension frequencies (≤ 100 Hz, ωh ≤ 10⁻²), so the staggering is second-order
  accurate and stable (``docs/theory/vehicles.md``). A wheelset of frame index −1 hangs on a
  fixed frame (the single-wheelset pass).

The single-wheelset pass is W = 1 without a frame. Status codes as in ``kernel``.

Per wheelset the wheelset outputs (rows of ``Cw``) are: 6 per contact (u_x, u_y, u_z, v_x,
v_y, v_z) for the two contacts, δΩ, yaw rate, then the journal motion (u of the two
journals × 3 directions, then their velocities); the wheelset's input columns (``Bt``) are the
6 contact forces, then the 6 journal forces (journal 0 x, y, z, journal 1 x, y, z).
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from . import kernel_track as kt
from .contact_law import DGAMMA_DY, DPHI_DY, DXI_DY, ETA0C, GAMMA, N_FILTERED, N_POLES, PHI0, TRANSIENT, XI0
from .kernel import _LAW, FAST, _contact_law, _element, _interp_uniform, _invert, _quantities

_geometry_shift = _LAW.geometry_shift
_rotate_by = _LAW.rotate_by

#: Stacked wheelset propagators, W wheelsets padded to m states: E, P1, P2 (W, m), Bt (W, m, 12),
#: b0t (W, m), Cw (W, n_out, m), Sw (W, n_out, 6) output compliance of the contact forces,
#: offset (W,) [m] distance behind the leading wheelset, wjs (W, 12) the steady journal motion.
MultiWheelsetArrays = namedtuple("MultiWheelsetArrays", "E P1 P2 Bt b0t Cw Sw offset wjs")
#: Track: tz, ty the complex modes of each direction (``kernel_track.TrackDir``: vertical output
#: the displacement, lateral the velocity, what the creepage sees); node_x (n_nodes,) [m]; static
#: correction res_z (W, 2, n_r) [m/N] of each wheelset's contacts on the grid res_x0 + i·res_dx
#: (at x − d_w).
MultiTrackArrays = namedtuple("MultiTrackArrays", "tz ty node_x res_x0 res_dx res_z")
#: Contact: consts (2W, N_CONSTS), eta0 (W,) steady lateral creepage offsets, f_limit [N], fit,
#: dy0 (2W,) [m] each contact's lateral wheel-minus-rail displacement in the steady state (the
#: reference of the geometry's Δy, ``contact_law.geometry_shift``).
MultiContactArrays = namedtuple("MultiContactArrays", "consts eta0 f_limit fit dy0")
#: Frames (n_f ≥ 1 rows, unused when no wheelset has a frame): Ef, P1f, P2f (n_f, mf),
#: Btf (n_f, mf, 12 W) input of the journal motion of every wheelset (zero for the others'),
#: Cf (n_f, 6 W, mf) journal forces on every wheelset, frame_of (W,) int64 (−1: fixed frame).
FrameArrays = namedtuple("FrameArrays", "Ef P1f P2f Btf Cf frame_of")
#: State (in place): Z (W, m), Zz, Zy (n_h,) complex track modal states, F, F_prev, fss (6W), n_iter (1,), xf (2W, N_FILTERED,
#: N_POLES), uf (2W, N_FILTERED), Zf_frame (n_f, mf) frame modal states, fj, fj_prev (W, 6)
#: journal forces now and a step before, wj (W, 12) journal motion perturbation now; dy, dy_prev
#: (2W,) [m] the contacts' Δy now and a step before, FL (6W) the law's forces (before the geometry's
#: rotation ``contact_law.rotate_by``: the creep lag's state; = F without it).
MultiState = namedtuple("MultiState", "Z Zz Zy F F_prev fss n_iter xf uf Zfr fj fj_prev wj dy dy_prev FL")
#: Samples: t, x (n,) leading contact position, F, aux (n, 6W), creep, uw, ur (n, 2W, 3),
#: rough (n, 2W), Z (n, W, m), w (n, W, n_out), fj (n, W, 6) journal forces from the frames, dy (n, 2W)
#: [m] the contacts' Δy (formed by the rotated build; 0 in the vertical-normal pass).
MultiSamples = namedtuple("MultiSamples", "t x F aux creep uw ur rough Z w fj dy")

OUT_W = 6
N_JOURNAL = 12  # journal outputs per wheelset: u (2 × 3), v (2 × 3)
#: wheelset output rows a step needs: u_z, v_x, v_y of each contact and the yaw rate
STEP_ROWS = (2, 3, 4, OUT_W + 2, OUT_W + 3, OUT_W + 4, 13)


@njit(inline="always", **FAST)
def _track_loads(F, cg, sg, fz, fy, rotated=True):
    """The global vertical fz and lateral fy (2W,) [N] of the contact forces F = (f_x, f_t, N) per
    contact in their frames (``contact_frame.track_loads``; cg, sg: cos γ, sin γ per contact);
    ``rotated`` False: every γ is 0."""
    for p in range(len(fz)):
        ft = F[3 * p + 1]
        n = F[3 * p + 2]
        if rotated:
            fz[p] = sg[p] * ft + cg[p] * n
            fy[p] = cg[p] * ft - sg[p] * n
        else:
            fz[p] = n
            fy[p] = ft


@njit(inline="always", **FAST)
def _turn(F, law, dg, w):
    """Wheelset w's contact forces F (f_x, f_t, N per contact) turned in place by each contact's Δγ =
    dg[p] (``contact_law.rotate_by``); the law's own (f_x, f_t, N) kept in ``law``."""
    for c in range(2):
        p = 2 * w + c
        for a in range(3):
            law[3 * p + a] = F[3 * p + a]
        F[3 * p + 1], F[3 * p + 2] = _rotate_by(law[3 * p + 1], law[3 * p + 2], dg[p])


@njit(**FAST)
def _re_dot(C, Z):
    acc = 0.0
    for k in range(len(Z)):
        acc += C[k].real * Z[k].real - C[k].imag * Z[k].imag
    return acc


@njit(inline="always", **FAST)
def _modal_input(Bt, c0, f, f0, w, out):
    """out[w] = Σ_j Bt[w, :, c0 + j] f[f0 + j] (j < 6): the modal input of six of wheelset w's
    forces, its contact forces (c0 = 0, f = F, f0 = 6w) or its journal forces (c0 = 6)."""
    for k in range(Bt.shape[1]):
        u = 0.0 + 0.0j
        for j in range(6):
            u += Bt[w, k, c0 + j] * f[f0 + j]
        out[w, k] = u


@njit(**FAST)
def _wheelset_input(Bt, F, w, uw):
    """uw[w]: the modal input of wheelset w's six contact forces (F flat, 6 per wheelset)."""
    _modal_input(Bt, 0, F, 6 * w, w, uw)


@njit(**FAST)
def _journal_input(Bt, fj, w, uj):
    """uj[w]: the modal input of wheelset w's six journal forces (fj (W, 6))."""
    _modal_input(Bt, 6, fj[w], 0, w, uj)


@njit(**FAST)
def run_multi(n_steps, sample_every, h, V, x0, t0, wheelsets, track, contact, roughness, frames, state, samples):
    """Advance ``n_steps`` of h [s] at V [m/s] from t0 [s]; leading contacts at x0 + V t, wheelset w
    at x0 + V t − offset[w]. Arguments as the named tuples above (``roughness``:
    ``kernel.RoughnessArrays``). Returns (status, steps done)."""
    Zz, Zy = state[1], state[2]
    tdz, tdy = track[0], track[1]
    nc = 2 * wheelsets[0].shape[0]
    nz, ny = len(tdz[0]), len(tdy[0])  # the padded mode counts (``kernel_track.track_dir``)
    wz = kt.empty_work(nc, nz)
    wy = kt.empty_work(nc, ny)
    zz = (np.zeros(nz), np.zeros(nz))
    zy = (np.zeros(ny), np.zeros(ny))
    for k in range(len(Zz)):
        zz[0][k] = Zz[k].real
        zz[1][k] = Zz[k].imag
    for k in range(len(Zy)):
        zy[0][k] = Zy[k].real
        zy[1][k] = Zy[k].imag
    cg = np.empty(nc)
    kc = contact[0]
    sg = np.empty(nc)
    rotated = False
    for p in range(nc):
        cg[p] = math.cos(contact[0][p, GAMMA])
        sg[p] = math.sin(contact[0][p, GAMMA])
        if sg[p] != 0.0 or kc[p, DXI_DY] != 0.0 or kc[p, DPHI_DY] != 0.0 or kc[p, DGAMMA_DY] != 0.0:
            rotated = True
    args = (n_steps, sample_every, h, V, x0, t0, wheelsets, track, contact, roughness, frames, state, zz, zy, wz, wy)
    out = _run_rotated(*args, samples) if rotated else _run_vertical(*args, samples)
    # the carried (z_f, u) back to the modal state, u of the last accepted forces (the coefficients
    # are those of the last sweep: consistent with F unless the run stopped inside a step)
    F = state[3]
    fz = np.empty(nc)
    fy = np.empty(nc)
    _track_loads(F, cg, sg, fz, fy)
    kt.input_sum(tdz, wz[2], wz[3], fz, wz[6], wz[7])
    kt.input_sum(tdy, wy[2], wy[3], fy, wy[6], wy[7])
    kt.state(tdz, wz[0], wz[1], wz[6], wz[7], zz[0], zz[1])
    kt.state(tdy, wy[0], wy[1], wy[6], wy[7], zy[0], zy[1])
    for k in range(len(Zz)):
        Zz[k] = complex(zz[0][k], zz[1][k])
    for k in range(len(Zy)):
        Zy[k] = complex(zy[0][k], zy[1][k])
    return out


def _make_run(rotated: bool):
    """The stepping loop of ``run_multi``, specialised on ``rotated`` (a compile-time constant of the
    closure): True when some contact frame is rotated (``contact_law.GAMMA`` ≠ 0) or the geometry
    follows the lateral motion (``DXI_DY``, ``DPHI_DY``, ``DGAMMA_DY``), which reads the track's other
    outputs, δΩ, the frames' mixing and the contacts' Δy; False compiles the vertical-normal pass
    without that work (measured 4–5 % of its step otherwise).

    The geometry is explicit in the step: its shifts use Δy extrapolated to the step's end from the
    last two steps (2 Δy_n − Δy_{n−1}, second order like the journal forces' hold), the forces stay
    implicit. Δy varies at the wheelset's lateral dynamics, and the shifts' stiffnesses (creep
    coefficient × ∂ξ/∂y, N dγ/dy) stay well below the Hertz contact's, which is implicit: a curve's
    rates follow only where |dγ/dy| ≤ 500 rad/m (``study.curve_setup.MAX_TURN_RAD`` over its ±0.1 mm
    stencil), N dγ/dy ≤ 5e7 N/m at 100 kN; the kernel test runs 2.4e7 N/m stably at second order
    (``docs/theory/pass.md`` §1.3)."""

    @njit(**FAST)
    def _run(
        n_steps,
        sample_every,
        h,
        V,
        x0,
        t0,
        wheelsets,
        track,
        contact,
        roughness,
        frames,
        state,
        zz,
        zy,
        wz,
        wy,
        samples,
    ):
        """``run_multi`` with the track states split in real and imaginary parts (zz, zy) and the
        directions' work arrays (``kernel_track.empty_work``: the carried z_f and u among them)."""
        E, P1, P2, Bt, b0t, Cw, Sw, offset, wjs = wheelsets
        tdz, tdy, node_x, res_x0, res_dx, res_z = track
        zzr, zzi = zz
        zyr, zyi = zy
        consts, eta0, f_limit, fit, dy0 = contact
        rough_s0, rough_ds, rough = roughness
        Ef, P1f, P2f, Btf, Cf, frame_of = frames
        Z, _, _, F, F_prev, fss, n_iter, xf, uf, Zfr, fj, fj_prev, wj, dy, dy_prev, FL = state
        o_t, o_x, o_F, o_aux, o_creep, o_uw, o_ur, o_rough, o_Z, o_w, o_fj, o_dy = samples
        W, m = E.shape
        nc = 2 * W
        nf = 6 * W
        ny8 = 8 * W
        n_out = Cw.shape[1]
        i_spin, i_yaw, i_j = 12, 13, 14  # wheelset output rows (module docstring): δΩ, yaw rate, first journal row
        n_fr, mf = Ef.shape
        any_frame = False
        for w in range(W):
            if frame_of[w] >= 0:
                any_frame = True
        zfrz, zfiz, anrz, aniz, wrz, wiz, urz, uiz = wz
        zfry, zfiy, anry, aniy, wry, wiy, ury, uiy = wy
        Zf = np.empty((W, m), dtype=np.complex128)
        ywf = np.zeros((W, n_out))
        # the contact frames (``contact_frame``): cos γ, sin γ per contact; the rotated build also reads
        # the track's other outputs (vertical velocity, lateral displacement) and δΩ
        cgp = np.empty(nc)
        sgp = np.empty(nc)
        for p in range(nc):
            cgp[p] = math.cos(consts[p, GAMMA])
            sgp[p] = math.sin(consts[p, GAMMA])
        projz2 = np.zeros(nc)
        projy2 = np.zeros(nc)
        compz2 = np.zeros((nc, 2))
        compy2 = np.zeros((nc, 2))
        w2z = (np.zeros(len(zzr)), np.zeros(len(zzr)))
        w2y = (np.zeros(len(zyr)), np.zeros(len(zyr)))
        # the geometry's shifts at the step's end (extrapolated Δy): creepage, spin, normal's turn
        gxi = np.zeros(nc)
        gphi = np.zeros(nc)
        gdg = np.zeros(nc)
        ty2s = np.zeros(nc)  # the rail's lateral displacement's free part per contact (for Δy)
        Fr = np.zeros(nf)  # the law's forces before the geometry's turn (rotated build: Ft is turned)
        Frt = np.empty(nf)
        projz = np.empty(nc)
        projy = np.empty(nc)
        compz = np.empty((nc, 2))
        compy = np.empty((nc, 2))
        f_old_z = np.empty(nc)
        f_old_y = np.empty(nc)
        f_pred_z = np.empty(nc)
        f_pred_y = np.empty(nc)
        Fp = np.empty(nf)
        es = np.empty(W, dtype=np.int64)
        xis = np.empty(W)
        rz = np.empty(nc)
        rres = np.empty(nc)
        y = np.empty(ny8)
        yf = np.empty(ny8)
        ysave = np.empty(ny8)
        Sblk = np.empty((W, 8, 6))
        Fn = np.empty(nf)
        Ft = np.empty(nf)
        Ftmp = np.empty(nf)
        aux = np.empty(nf)
        auxt = np.empty(nf)
        res = np.empty(6)
        dxv = np.empty(6)
        Jf = np.empty((6, 6))  # the chord Jacobian of one wheelset (overwritten by its LU)
        Ji = np.empty((W, 6, 6))  # its inverse per wheelset
        piv = np.zeros(6, dtype=np.int64)
        col = np.empty(6)
        xf_new = np.empty_like(xf)
        xf_tmp = np.empty_like(xf)
        wj_new = np.empty((W, N_JOURNAL))
        ZF_new = np.empty(mf, dtype=np.complex128)
        have_jac = False
        P12 = P1 - P2
        Pb = P1 * b0t
        # the contact forces' modal input of the last accepted step (the next free response's) and
        # the outputs' real and imaginary parts apart, so that the output sums vectorise
        uw = np.empty((W, m), dtype=np.complex128)
        for w in range(W):
            _wheelset_input(Bt, F, w, uw)
        CwR = np.empty((W, n_out, m))
        CwI = np.empty((W, n_out, m))
        for w in range(W):
            for r in range(n_out):
                for k in range(m):
                    CwR[w, r, k] = Cw[w, r, k].real
                    CwI[w, r, k] = Cw[w, r, k].imag
        # the journal forces' modal input now (uj) and a step before (uj_prev): the first-order hold
        # to the extrapolated end value 2 f_j − f_j,prev is then 2 uj − uj_prev (linear), one
        # six-term sum per mode and step instead of two
        uj = np.zeros((W, m), dtype=np.complex128)
        uj_prev = np.zeros((W, m), dtype=np.complex128)
        for w in range(W):
            if frame_of[w] >= 0:
                _journal_input(Bt, fj, w, uj)
                _journal_input(Bt, fj_prev, w, uj_prev)
        ZfR = np.empty(m)
        ZfI = np.empty(m)
        ury_s = np.empty(nc)  # sampled rail outputs under the contacts (lateral, vertical)
        urz_s = np.empty(nc)
        x_start = x0 + V * t0
        for w in range(W):
            e0, xi0 = _element(node_x, x_start - offset[w])
            for rr in range(2):
                kt.coefficients(tdz, rr, e0, xi0, anrz, aniz, 2 * w + rr)
                kt.coefficients(tdy, rr, e0, xi0, anry, aniy, 2 * w + rr)
        _track_loads(F, cgp, sgp, f_old_z, f_old_y, rotated)
        kt.input_sum(tdz, anrz, aniz, f_old_z, urz, uiz)
        kt.input_sum(tdy, anry, aniy, f_old_y, ury, uiy)
        kt.free_of_state(tdz, zzr, zzi, urz, uiz, zfrz, zfiz)
        kt.free_of_state(tdy, zyr, zyi, ury, uiy, zfry, zfiy)
        ns = 0
        for step in range(n_steps):
            t1 = t0 + (step + 1) * h
            x1 = x0 + V * t1
            for w in range(W):
                xw = x1 - offset[w]
                if xw < node_x[0] or xw > node_x[-1]:
                    return 4, step
                es[w], xis[w] = _element(node_x, xw)
            # ---- wheelsets: free response with F_n and the journal forces (first-order hold to the
            # extrapolated end value; the contact forces' end value is added after the solve)
            for w in range(W):
                if frame_of[w] >= 0:
                    for k in range(m):
                        u0 = uj[w, k]
                        zf = E[w, k] * Z[w, k] + P12[w, k] * (uw[w, k] + u0) + P2[w, k] * (2.0 * u0 - uj_prev[w, k])
                        Zf[w, k] = zf + Pb[w, k]
                else:
                    for k in range(m):
                        Zf[w, k] = E[w, k] * Z[w, k] + P12[w, k] * uw[w, k] + Pb[w, k]
                for k in range(m):
                    ZfR[k] = Zf[w, k].real
                    ZfI[k] = Zf[w, k].imag
                for r in STEP_ROWS:  # the outputs the contact quantities read (sampling takes all)
                    cr = CwR[w, r]
                    ci = CwI[w, r]
                    acc = 0.0
                    for k in range(m):
                        acc += cr[k] * ZfR[k] - ci[k] * ZfI[k]
                    ywf[w, r] = acc
                if rotated:  # δΩ: the spin about a tilted normal; u_t of the contacts: their Δy
                    for r in (i_spin, 1, OUT_W + 1):
                        acc = 0.0
                        for k in range(m):
                            acc += CwR[w, r, k] * ZfR[k] - CwI[w, r, k] * ZfI[k]
                        ywf[w, r] = acc
            # ---- track: one free response with all old forces; the outputs with every force at its
            # linear prediction, the implicit solve then corrects each wheelset's own (the coupling of
            # two wheelsets through the rail within one step is second order in h: module docstring)
            for j in range(nf):
                Fp[j] = 2.0 * F[j] - F_prev[j]
                if j % 3 == 2 and Fp[j] < 0.0:
                    Fp[j] = 0.0
            _track_loads(Fp, cgp, sgp, f_pred_z, f_pred_y, rotated)
            kt.sweep(tdz, zfrz, zfiz, urz, uiz, es, xis, f_old_z, f_pred_z, anrz, aniz, wrz, wiz, projz)
            kt.sweep(tdy, zfry, zfiy, ury, uiy, es, xis, f_old_y, f_pred_y, anry, aniy, wry, wiy, projy)
            kt.compliance(tdz, es, xis, compz)
            kt.compliance(tdy, es, xis, compy)
            if rotated:
                kt.other_outputs(tdz, anrz, aniz, wrz, wiz, w2z[0], w2z[1], projz2)
                kt.other_outputs(tdy, anry, aniy, wry, wiy, w2y[0], w2y[1], projy2)
                kt.compliance(tdz, es, xis, compz2, True)
                kt.compliance(tdy, es, xis, compy2, True)
            if rotated:  # the geometry at the step's end, Δy extrapolated (``_make_run``)
                for p in range(nc):
                    gxi[p], gphi[p], gdg[p] = _geometry_shift(consts[p], 2.0 * dy[p] - dy_prev[p])
            for w in range(W):
                xw = x1 - offset[w]
                for c in range(2):
                    rz[2 * w + c] = _interp_uniform(rough_s0, rough_ds, rough[c], xw)
                    rres[2 * w + c] = _interp_uniform(res_x0, res_dx, res_z[w, c], xw)
            # ---- contact quantities y = y_free + S_w·(F_w − F_w,pred) per wheelset: S_w its own compliance
            # (wheelset and track), y_free its outputs with the rail at every force's prediction. Each
            # contact p reads its frame (``contact_frame``): the rail along its normal n_p and tangent
            # t_p, of the global loads (g_z, g_y) of force component j of contact q
            for w in range(W):
                for c in range(2):
                    p = 2 * w + c
                    base = OUT_W * c
                    r4 = 4 * c
                    for j in range(6):
                        if rotated:
                            q = j // 3
                            a = j % 3
                            pq = 2 * w + q
                            gz = 0.0
                            gy = 0.0
                            if a == 1:
                                gz = sgp[pq]
                                gy = cgp[pq]
                            elif a == 2:
                                gz = cgp[pq]
                                gy = -sgp[pq]
                            czu = compz[p, q] - rres[p] if q == c else compz[p, q]
                            cn = cgp[p] * czu * gz - sgp[p] * compy2[p, q] * gy
                            ct = cgp[p] * compy[p, q] * gy + sgp[p] * compz2[p, q] * gz
                            sp = cgp[p] * Sw[w, i_yaw, j] - sgp[p] * Sw[w, i_spin, j]
                        else:
                            q = j // 3
                            cn = compz[p, q] if j % 3 == 2 else 0.0
                            ct = compy[p, q] if j % 3 == 1 else 0.0
                            if j % 3 == 2 and q == c:
                                cn -= rres[p]
                            sp = Sw[w, i_yaw, j]
                        d, xi, et, ph = _quantities(
                            Sw[w, base + 2, j], Sw[w, base + 3, j], Sw[w, base + 4, j], cn, ct, 0.0, sp, V, 0.0, 0.0, 0.0,
                        )  # fmt: skip
                        Sblk[w, r4, j] = d
                        Sblk[w, r4 + 1, j] = xi
                        Sblk[w, r4 + 2, j] = et
                        Sblk[w, r4 + 3, j] = ph
                    # the track part of the outputs was taken at the predicted forces: remove it here
                    # (the implicit part S_w F adds it back at the solved forces)
                    tz = 0.0
                    ty = 0.0
                    for j in range(2):
                        tz -= compz[p, j] * f_pred_z[2 * w + j]
                        ty -= compy[p, j] * f_pred_y[2 * w + j]
                    xi0p = consts[p, XI0]
                    phi0p = consts[p, PHI0]
                    if rotated:
                        tz2 = 0.0
                        ty2 = 0.0
                        for j in range(2):
                            tz2 -= compz2[p, j] * f_pred_z[2 * w + j]
                            ty2 -= compy2[p, j] * f_pred_y[2 * w + j]
                        ty2s[p] = projy2[p] + ty2
                        rail_n = cgp[p] * (projz[p] + tz) - sgp[p] * ty2s[p]
                        rail_t = cgp[p] * (projy[p] + ty) + sgp[p] * (projz2[p] + tz2)
                        r_n = cgp[p] * rz[p]
                        spin = cgp[p] * ywf[w, i_yaw] - sgp[p] * ywf[w, i_spin]
                        xi0p += gxi[p]
                        phi0p += gphi[p]
                    else:
                        rail_n = projz[p] + tz
                        rail_t = projy[p] + ty
                        r_n = rz[p]
                        spin = ywf[w, i_yaw]
                    d, xi, et, ph = _quantities(
                        ywf[w, base + 2], ywf[w, base + 3], ywf[w, base + 4], rail_n, rail_t, r_n, spin, V,
                        xi0p, eta0[w] + consts[p, ETA0C], phi0p,
                    )  # fmt: skip
                    yf[4 * p] = d
                    yf[4 * p + 1] = xi
                    yf[4 * p + 2] = et
                    yf[4 * p + 3] = ph
            for r in range(ny8):
                if not math.isfinite(yf[r]):
                    return 1, step
            # ---- chord-Newton on all forces with the per-wheelset block Jacobian
            if step % 64 == 0:
                have_jac = False
            for j in range(nf):
                Fn[j] = Fp[j]
            converged = False
            for it in range(40):
                for w in range(W):
                    for r in range(8):
                        acc = yf[8 * w + r]
                        for j in range(6):
                            acc += Sblk[w, r, j] * Fn[6 * w + j]
                        y[8 * w + r] = acc
                scale = 1.0
                err = 0.0
                for w in range(W):
                    if rotated:  # the lag's previous forces are the law's (``MultiState.FL``); Ft turned
                        _contact_law(y, FL, fss, consts, h, V, fit, xf, uf, Ft, aux, xf_new, w)
                        _turn(Ft, Fr, gdg, w)
                    else:
                        _contact_law(y, F, fss, consts, h, V, fit, xf, uf, Ft, aux, xf_new, w)
                for j in range(nf):
                    scale = max(scale, abs(Ft[j]))
                    err = max(err, abs(Fn[j] - Ft[j]))
                n_iter[0] += 1
                if err <= 1e-7 * scale:
                    converged = True
                    break
                recompute = not have_jac or it >= 2
                have_jac = True
                for w in range(W):
                    o6 = 6 * w
                    if recompute:
                        for j in range(6):
                            dF = 1e-7 * max(abs(Fn[o6 + j]), 1.0)
                            for r in range(8):
                                ysave[8 * w + r] = y[8 * w + r] + Sblk[w, r, j] * dF
                            if rotated:
                                _contact_law(ysave, FL, fss, consts, h, V, fit, xf, uf, Ftmp, auxt, xf_tmp, w)
                                _turn(Ftmp, Frt, gdg, w)
                            else:
                                _contact_law(ysave, F, fss, consts, h, V, fit, xf, uf, Ftmp, auxt, xf_tmp, w)
                            for r in range(6):
                                Jf[r, j] = (1.0 if r == j else 0.0) - (Ftmp[o6 + r] - Ft[o6 + r]) / dF
                        _invert(Jf, piv, col, dxv, Ji[w])
                    for r in range(6):
                        res[r] = Ft[o6 + r] - Fn[o6 + r]
                    for r in range(6):
                        acc = 0.0
                        for j in range(6):
                            acc += Ji[w, r, j] * res[j]
                        Fn[o6 + r] += acc
            if not converged:
                return 2, step
            for j in range(nf):
                if not math.isfinite(Fn[j]):
                    return 1, step
                if abs(Fn[j]) > f_limit:
                    return 3, step
            # ---- accept: wheelsets, track, forces, filter states
            for w in range(W):
                _wheelset_input(Bt, Fn, w, uw)
                for k in range(m):
                    Z[w, k] = Zf[w, k] + P2[w, k] * uw[w, k]
            _track_loads(
                Fn, cgp, sgp, f_old_z, f_old_y, rotated
            )  # the next sweep forms their track input (``kernel_track``)
            for j in range(nf):
                F_prev[j] = F[j]
                F[j] = Fn[j]
                fss[j] = aux[j]
            if rotated:  # the law's forces (the lag's state) and each contact's Δy at the step's end
                for j in range(nf):
                    FL[j] = Fr[j]
                for w in range(W):
                    for c in range(2):
                        p = 2 * w + c
                        base = OUT_W * c
                        ut = ywf[w, base + 1]
                        un = ywf[w, base + 2]
                        for j in range(6):
                            ut += Sw[w, base + 1, j] * Fn[6 * w + j]
                            un += Sw[w, base + 2, j] * Fn[6 * w + j]
                        ry = ty2s[p]
                        for j in range(2):
                            ry += compy2[p, j] * f_old_y[2 * w + j]
                        dy_prev[p] = dy[p]
                        dy[p] = cgp[p] * ut - sgp[p] * un - ry - dy0[p]
            for p in range(nc):
                if consts[p, TRANSIENT] > 0.5:
                    if rotated:
                        uf[p, 0] = Fr[3 * p + 2]  # the law's N, before the geometry's turn
                    else:
                        uf[p, 0] = Ft[3 * p + 2]
                    for j in range(1, N_FILTERED):
                        uf[p, j] = y[4 * p + j]
                    for j in range(N_FILTERED):
                        for i in range(N_POLES):
                            xf[p, j, i] = xf_new[p, j, i]
            # ---- frames: stepped with the wheelsets' actual journal motion, give the next journal forces
            if any_frame:
                for w in range(W):
                    for k in range(m):
                        ZfR[k] = Z[w, k].real
                        ZfI[k] = Z[w, k].imag
                    for r in range(N_JOURNAL):
                        cr = CwR[w, i_j + r]
                        ci = CwI[w, i_j + r]
                        acc = 0.0
                        for k in range(m):
                            acc += cr[k] * ZfR[k] - ci[k] * ZfI[k]
                        wj_new[w, r] = acc - wjs[w, r]
                for fr in range(n_fr):
                    for k in range(mf):
                        u0 = 0.0 + 0.0j
                        u1 = 0.0 + 0.0j
                        for w in range(W):
                            if frame_of[w] == fr:
                                for r in range(N_JOURNAL):
                                    b = Btf[fr, k, N_JOURNAL * w + r]
                                    u0 += b * wj[w, r]
                                    u1 += b * wj_new[w, r]
                        ZF_new[k] = Ef[fr, k] * Zfr[fr, k] + (P1f[fr, k] - P2f[fr, k]) * u0 + P2f[fr, k] * u1
                    for k in range(mf):
                        Zfr[fr, k] = ZF_new[k]
                for w in range(W):
                    for r in range(N_JOURNAL):
                        wj[w, r] = wj_new[w, r]
                    fr = frame_of[w]
                    for j in range(6):
                        fj_prev[w, j] = fj[w, j]
                        fj[w, j] = _re_dot(Cf[fr, 6 * w + j], Zfr[fr]) if fr >= 0 else 0.0
                    if fr >= 0:
                        for k in range(m):
                            uj_prev[w, k] = uj[w, k]
                        _journal_input(Bt, fj, w, uj)
            if (step + 1) % sample_every == 0 and ns < len(o_t):
                o_t[ns] = t1
                o_x[ns] = x1
                kt.input_sum(tdz, anrz, aniz, f_old_z, urz, uiz)
                kt.input_sum(tdy, anry, aniy, f_old_y, ury, uiy)
                kt.outputs(tdy, tdy.Ur, tdy.Ui, anry, aniy, zfry, zfiy, ury, uiy, ury_s)
                kt.outputs(tdz, tdz.Ur, tdz.Ui, anrz, aniz, zfrz, zfiz, urz, uiz, urz_s)
                for j in range(nf):
                    o_F[ns, j] = Fn[j]
                    o_aux[ns, j] = aux[j]
                for w in range(W):
                    for k in range(m):
                        ZfR[k] = Z[w, k].real
                        ZfI[k] = Z[w, k].imag
                    for r in range(n_out):
                        acc = 0.0
                        for k in range(m):
                            acc += CwR[w, r, k] * ZfR[k] - CwI[w, r, k] * ZfI[k]
                        o_w[ns, w, r] = acc
                    for k in range(m):
                        o_Z[ns, w, k] = Z[w, k]
                        if not (math.isfinite(Z[w, k].real) and math.isfinite(Z[w, k].imag)):
                            return 1, step
                    for j in range(6):
                        o_fj[ns, w, j] = fj[w, j]
                    for c in range(2):
                        p = 2 * w + c
                        o_creep[ns, p, 0] = y[4 * p + 1]
                        o_creep[ns, p, 1] = y[4 * p + 2]
                        o_creep[ns, p, 2] = y[4 * p + 3]
                        o_rough[ns, p] = rz[p]
                        if rotated:
                            o_dy[ns, p] = dy[p]
                        for a in range(3):
                            o_uw[ns, p, a] = o_w[ns, w, OUT_W * c + a]
                        o_ur[ns, p, 0] = 0.0
                        o_ur[ns, p, 1] = ury_s[p]
                        o_ur[ns, p, 2] = urz_s[p] - rres[p] * f_old_z[p]
                ns += 1
        return 0, n_steps

    return _run


_run_vertical = _make_run(False)
_run_rotated = _make_run(True)
