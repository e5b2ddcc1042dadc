"""Several wheelsets on one track: bogie statics, the shared track, the frame, the limits.

References (each test names its own): the hand calculation of frame equilibrium; the direct FE
static solve of the track with all wheel loads; the single-wheelset pass (an independent run of
the same kernel with one wheelset); the monolithic linear system of the two wheelsets and the
frame integrated by scipy's DOP853 (independent of the kernel's staggered frame coupling).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse.linalg as spla
from scipy.integrate import solve_ivp

from corrugation.dynamics.run import run_pass, steady_loads
from corrugation.dynamics.run_multi import joint_steady, run_vehicle_pass
from corrugation.dynamics.vehicle_system import VehicleSystem
from corrugation.io.schema_scenario import load_scenario
from corrugation.roughness_profile import RoughnessProfile
from corrugation.study.scenario import ScenarioModels

ROOT = Path(__file__).resolve().parents[2]
SMALL = [
    "wheelset.set.mesh.max_element_size_m=0.04",
    "wheelset.set.modes.max_frequency_hz=900",
    "track.set.bays=40",
    "track.set.modal_cutoff_hz=1000",
    "pass.wheelset_max_frequency_hz=900",
    "pass.duration_s=0.02",
    "pass.dt_s=2e-5",
    "pass.sample_every=1",
]


@pytest.fixture(scope="module")
def bogie():
    sc = load_scenario(ROOT / "scenarios/bogie_tangent.yaml", SMALL)
    models = ScenarioModels.build(sc)
    cs, x0 = models.pass_system()
    return models, cs.windows[0].system, x0


def _hand_axle_loads(models, vsys):
    """Frame equilibrium by hand (Iwnicki (ed.), Handbook of Railway Vehicle Dynamics, 2006, ch. 3):
    axle i carries (P + m_f g)/2 + m_w g ∓ h ΣF / w, F = T/r per driven axle (leading unloaded)."""
    b = models.consist
    g = b.gravity_m_s2
    r = float(np.mean([abs(c.r) for c in models.wheelset.contact_points.values()]))
    F = sum(s.operating.traction_torque_nm / r for s in vsys.systems)
    share = (b.carbody_load_n + b.frame_mass_kg * g) / 2 + models.wheelset.mass_kg * g
    dq = b.pivot_height_m * F / b.wheelbase_m
    return np.array([share - dq, share + dq])


def test_bogie_load_split_matches_frame_equilibrium(bogie):
    """The joint steady state of the bogie's wheelsets on the shared track: each axle's wheel loads
    sum to the hand calculation within 1e-6 relative (the steady solve's tolerance is 1e-8 of
    the wheel load; the track flexibility does not enter a two-axle split, statically determinate)."""
    models, vsys, x0 = bogie
    rough = RoughnessProfile.smooth(0.0, float(models.track.fe.node_x_m[-1]), 5e-4)
    states, _ = joint_steady(vsys, x0, rough)
    got = np.array([ss.F[2] + ss.F[5] for ss in states])
    assert got == pytest.approx(_hand_axle_loads(models, vsys), rel=1e-6)
    assert got[0] < got[1]  # traction unloads the leading axle


def test_bogie_track_deflection_matches_fe_static_solve(bogie):
    """The rail deflection under the four wheels in the joint steady state against the direct FE
    static solve (sparse LU of the full stiffness) with the four steady wheel loads. The pass's
    track is the modal sum plus each contact's own residual flexibility; the only difference is the
    residual flexibility between different contacts (the cross terms the kernel omits), so
    rail_z − Σ_{j≠i} res_ij N_j must equal the FE deflection to round-off (1e-7 relative; wheels on
    rail nodes, where the pass's residual is the FE's own), and the
    omitted cross terms themselves are below 1 % of the deflection (0.73 % at this 1 kHz cut-off,
    tests/track/test_multi_load_static.py)."""
    models, vsys, x0 = bogie
    tm = models.track
    fe = tm.fe
    rough = RoughnessProfile.smooth(0.0, float(fe.node_x_m[-1]), 5e-4)
    # wheels on rail nodes: the pass's residual flexibility is the FE's there (between nodes it is
    # interpolated from them, smoothing the FE's element ripple: assembly.build_track_part)
    x0 = float(fe.node_x_m[np.argmin(np.abs(fe.node_x_m - x0))])
    states, _ = joint_steady(vsys, x0, rough)
    wheels = [(x0 - d, r) for d in vsys.offset_m for r in ("left", "right")]
    N = np.concatenate([ss.F[[2, 5]] for ss in states])
    rail = np.concatenate([ss.rail_z_m for ss in states])
    f = -sum(n * fe.point_force(x, r, "z") for n, (x, r) in zip(N, wheels))
    u = spla.spsolve(fe.stiffness.tocsc(), f)
    w_fe = np.array([(fe.interpolation([x], r, "z") @ u)[0] for x, r in wheels])
    cross = np.zeros(4)
    for i, (x, r) in enumerate(wheels):
        for j, (x2, r2) in enumerate(wheels):
            if j != i:
                cross[i] -= tm.static_residual(x2, [x], r2, r, "z")[0] * N[j]
    assert rail + cross == pytest.approx(w_fe, rel=1e-7)
    assert np.max(np.abs(cross / w_fe)) < 0.01


def _rough(models, seed=3):
    L = float(models.track.fe.node_x_m[-1])
    s = np.arange(0.0, L, 5e-4)
    rng = np.random.default_rng(seed)
    vals = np.zeros((2, len(s)))
    for lam in (0.04, 0.063, 0.1, 0.25):  # a few micrometre-sized sinusoids, random phases
        vals += 5e-6 * np.sin(2 * np.pi * s / lam + rng.uniform(0, 2 * np.pi, (2, 1)))
    return RoughnessProfile(s[0], s[1] - s[0], vals)


def test_far_apart_wheelsets_without_frame_are_single_wheelsets():
    """Zero frame coupling (no frame) and the wheelbase → ∞: the leading wheelset tends to the
    single-wheelset pass of the same system. Reference: that single pass (run alone on the same
    track); the difference is what the other wheelset sends through the rail, which decays with the
    distance (measured on this track, max |ΔN| / range of N: 9.7 % at 2.5 m, 1.8 % at 8 m, 0.44 % at
    18 m). Asserted: monotonic decay and below 1 % at 18 m."""
    from corrugation.dynamics.vehicle_system import build_vehicle_system

    sc = load_scenario(ROOT / "scenarios/bogie_tangent.yaml", SMALL + ["track.set.bays=90"])
    models = ScenarioModels.build(sc)
    cs, x0 = models.pass_system()
    vsys = cs.windows[0].system
    rough = _rough(models)
    lead = vsys.systems[0]
    dev = []
    for d in (2.5, 8.0, 18.0):
        two = build_vehicle_system(
            [models.wheelset] * 2, models.track, [lead.contact.models] * 2, [s.vehicle for s in vsys.systems],
            [s.operating for s in vsys.systems], lead.settings, (x0 - d - 0.05, x0 + 0.65), [0.0, d],
        )  # fmt: skip
        one = run_pass(two.systems[0], rough, x0).normal_force_n
        got = run_vehicle_pass(two, rough, x0).wheelsets[0].normal_force_n
        dev.append(np.max(np.abs(got - one)) / np.ptp(one))
    assert dev[0] > dev[1] > dev[2]
    assert dev[2] < 0.01


def test_frame_of_huge_mass_is_the_fixed_frame(bogie):
    """A frame 10⁹ times heavier does not move: the journal forces it passes are zero and the pass
    is the no-frame pass (relative 1e-6 of the force fluctuation: the frame's motion scales as 1/m)."""
    models, vsys, x0 = bogie
    rough = _rough(models)
    f = vsys.frames[0]
    from corrugation.dynamics.vehicle_system import bogie_frame

    b = models.consist
    heavy = replace(
        b, frame_mass_kg=b.frame_mass_kg * 1e9, frame_inertia_kg_m2=tuple(i * 1e9 for i in b.frame_inertia_kg_m2)
    )
    r0 = float(np.mean([abs(c.r) for c in models.wheelset.contact_points.values()]))
    heavy_frame = bogie_frame(heavy, f.wheelsets, r0)
    a = run_vehicle_pass(replace(vsys, frames=(heavy_frame,)), rough, x0).merged.normal_force_n
    b_ = run_vehicle_pass(replace(vsys, frames=(), frame_of=np.full(2, -1)), rough, x0).merged.normal_force_n
    assert np.max(np.abs(a - b_)) <= 1e-6 * np.ptp(b_)


def test_staggered_frame_coupling_matches_the_monolithic_system(bogie):
    """The kernel couples the frame explicitly (journal forces extrapolated over a step, the frame
    then stepped with the wheelsets' motion). Reference: the monolithic linear system of both
    wheelsets and the frame (their state matrices, the journal couplings) driven by the pass's
    own contact forces (linear between samples, as the kernel's first-order hold), integrated by
    DOP853 (rtol 1e-9). A long-wavelength roughness (50 µm, 1.2 m at 30 m/s: 25 Hz, near the bogie's
    modes) makes the frame work (journal force swing 60 N). The journal forces must agree within
    1e-4 of their swing: the staggering error is O(h²ω²) with ω ≤ 2π·100 Hz, ~1e-4; measured
    2.8e-6."""
    models, vsys, x0 = bogie
    L = float(models.track.fe.node_x_m[-1])
    rough = RoughnessProfile.sinusoid(0.0, L, 5e-4, 1.2, 5e-5)
    st = replace(vsys.settings, duration_s=0.06, sample_every=1)
    systems = tuple(replace(s, settings=st) for s in vsys.systems)
    v = VehicleSystem(systems, vsys.names, vsys.offset_m, vsys.frames, vsys.frame_of, vsys.journal_B, vsys.journal_C)
    res = run_vehicle_pass(v, rough, x0)
    stp = res.stepper
    t = np.concatenate([[0.0], stp.out.t])
    F = np.vstack([np.concatenate([ss.F for ss in stp.steady]), stp.out.F])
    fr = v.frames[0]
    ms = [s.wheelset.A.shape[0] for s in v.systems]
    b0 = [steady_loads(s, ss) for s, ss in zip(v.systems, stp.steady)]
    wjs = [Cj @ ss.X for Cj, ss in zip(v.journal_C, stp.steady)]

    def rhs(tt, u):
        Fi = np.array([np.interp(tt, t, F[:, j]) for j in range(F.shape[1])])
        xf = u[sum(ms) :]
        out, o, wj = [], 0, []
        for w, s in enumerate(v.systems):
            X = u[o : o + ms[w]]
            fj = fr.C[6 * w : 6 * w + 6] @ xf
            out.append(s.wheelset.A @ X + s.wheelset.B @ Fi[6 * w : 6 * w + 6] + v.journal_B[w] @ fj + b0[w])
            wj.append(v.journal_C[w] @ X - wjs[w])
            o += ms[w]
        out.append(fr.A @ xf + fr.B @ np.concatenate(wj))
        return np.concatenate(out)

    u0 = np.concatenate([ss.X for ss in stp.steady] + [np.zeros(12)])
    sol = solve_ivp(rhs, (0.0, t[-1]), u0, method="DOP853", t_eval=t[1:], rtol=1e-9, atol=1e-14, max_step=2e-4)
    assert sol.success
    fj_ref = np.array([[fr.C[6 * w : 6 * w + 6] @ sol.y[sum(ms) :, k] for w in range(2)] for k in range(len(t) - 1)])
    fj = stp.out.fj
    scale = np.ptp(fj_ref, axis=0).max()
    assert scale > 20.0  # the frame works (journal force swing [N])
    assert np.max(np.abs(fj - fj_ref)) < 1e-4 * scale


def _monolithic_matrix(v: VehicleSystem) -> np.ndarray:
    """State matrix of the wheelsets and the frame coupled exactly (no contact, no track)."""
    fr = v.frames[0]
    ms = [s.wheelset.A.shape[0] for s in v.systems]
    n = sum(ms) + fr.A.shape[0]
    A = np.zeros((n, n))
    o = np.cumsum([0] + ms)
    for w, s in enumerate(v.systems):
        A[o[w] : o[w + 1], o[w] : o[w + 1]] = s.wheelset.A
        A[o[w] : o[w + 1], o[-1] :] = v.journal_B[w] @ fr.C[6 * w : 6 * w + 6]
        A[o[-1] :, o[w] : o[w + 1]] = fr.B[:, 12 * w : 12 * w + 12] @ v.journal_C[w]
    A[o[-1] :, o[-1] :] = fr.A
    return A


def test_bogie_bounce_frequencies_match_the_hand_model():
    """Sign and geometry of the frame coupling. Reference: the two-degree-of-freedom bounce model
    by hand (frame m_f on the secondary 2k_s and the four primary springs k_p to the two rigid
    wheelsets 2m_w moving together: K = [[2k_s + 4k_p, −4k_p], [−4k_p, 4k_p]]), undamped; by the
    bogie's fore–aft symmetry bounce decouples from pitch, so both of its frequencies must be
    eigenfrequencies of the assembled wheelsets + frame (rigid wheelsets, dampers 0) to 1e-6."""
    zero = [f"vehicle.set.{k}.damping_ns_m=0" for k in (
        "primary_suspension.vertical", "primary_suspension.lateral", "primary_suspension.longitudinal",
        "secondary_suspension.vertical", "secondary_suspension.lateral", "secondary_suspension.longitudinal",
    )]  # fmt: skip
    sc = load_scenario(
        ROOT / "scenarios/bogie_tangent.yaml",
        SMALL + zero + ["pass.rigid_wheelset=true", "wheelset.set.modes.damping_ratio=0"],
    )
    models = ScenarioModels.build(sc)
    v = models.pass_system()[0].windows[0].system
    lam = np.linalg.eigvals(_monolithic_matrix(v))
    f_all = np.abs(lam.imag) / (2 * np.pi)
    b = models.consist
    kp, ks = b.primary_vertical.stiffness_n_m, b.secondary.vertical.stiffness_n_m
    M = np.diag([b.frame_mass_kg, 2 * models.wheelset.mass_kg])
    K = np.array([[2 * ks + 4 * kp, -4 * kp], [-4 * kp, 4 * kp]])
    f_hand = np.sqrt(np.linalg.eigvals(np.linalg.solve(M, K))) / (2 * np.pi)
    # undamped but for the drive couplings' torsional damping (spin, not bounce)
    assert np.all(lam.real <= 1e-9 * np.abs(lam).max())
    for f in f_hand:
        assert np.min(np.abs(f_all - f)) < 1e-6 * f, (f, np.sort(f_all)[:12])
