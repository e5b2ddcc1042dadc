"""Coupled pass: validation against independent solutions (issue 6)."""

from dataclasses import replace

import numpy as np
import pytest
import scipy.sparse.linalg as spla

from corrugation.dynamics.checks import check_time_step
from corrugation.dynamics.reference import reference_pass
from corrugation.dynamics.run import PassStepper, run_pass, steady_loads
from corrugation.dynamics.steady import steady_state
from corrugation.errors import IntegrationError
from corrugation.io.schema_track import load_track
from corrugation.roughness_profile import RoughnessProfile
from corrugation.track.assembly import build_track_fe
from corrugation.track.modal import build_modal_model
from corrugation.wheelset import frf
from corrugation.wheelset.model import ContactPoint

from .conftest import ROOT, VEHICLE, make_system


def _smooth(tm):
    return RoughnessProfile.smooth(0.0, float(tm.fe.node_x_m[-1]), 5e-4)


def test_kernel_matches_solve_ivp_with_second_order_convergence(small_wheelset, small_track):
    """Same equations integrated by scipy solve_ivp (DOP853, rtol 1e-8) with the creep lag as
    an ODE state and shapes from TrackModalModel.shape_at: the production kernel converges to
    it at second order (first-order hold + implicit contact). Measured: 5.5e-4, 1.4e-4,
    3.5e-5 of the static load for dt = 40, 20, 10 µs. Required: order > 1.8, error < 1e-4
    at 10 µs (the reference's own error is < 1e-6)."""
    ws, tm = small_wheelset, small_track
    L = float(tm.fe.node_x_m[-1])
    rough = RoughnessProfile.sinusoid(0.0, L, 5e-4, 0.05, 10e-6)
    T = 0.004
    errs = []
    for dt in (4e-5, 2e-5, 1e-5):
        system, x0 = make_system(
            ws,
            tm,
            torque=2000.0,
            duration=T,
            dt=dt,
            sample_every=int(round(8e-5 / dt)),
            lateral=False,
            static_correction=False,
        )
        res = run_pass(system, rough, x0)
        errs.append(res)
    sol, ode = reference_pass(system, rough, x0, T, errs[-1].t_s, rtol=1e-8, atol=1e-11)
    ref = np.array([ode.forces(t, sol.y[:, k])[0] for k, t in enumerate(sol.t)])
    e = [np.abs(r.normal_force_n[:, 0] - ref[:, 2]).max() / 80e3 for r in errs]
    ex = [np.abs(r.fx_n[:, 0] - ref[:, 0]).max() / np.abs(ref[:, 0]).max() for r in errs]
    assert e[2] < 1e-4 and ex[2] < 1e-4, (e, ex)
    assert np.log2(e[0] / e[1]) > 1.8 and np.log2(e[1] / e[2]) > 1.8, e


def test_static_solution(small_wheelset, small_track):
    """Steady state on smooth rail: the wheel loads split the axle load exactly (equilibrium,
    1e-9), the penetration is Hertz's closed form δ = (N/C)^(2/3), and the rail deflection
    under each wheel equals the full finite-element static solution of the track under the two
    wheel loads (independent sparse solve; the static correction restores the truncated
    modes' flexibility at the contact, the remaining cross-rail residual is < 0.5 %)."""
    ws, tm = small_wheelset, small_track
    system, x0 = make_system(ws, tm, speed=1.0)
    ss = steady_state(system, x0, np.zeros(2))
    N = ss.F[[2, 5]]
    assert N.sum() == pytest.approx(VEHICLE.axle_load_n, rel=1e-9)
    assert N[0] == pytest.approx(N[1], rel=1e-6)
    C = system.contact.models[0].hertz_constant_n_m1_5
    np.testing.assert_allclose(ss.penetration_m, (N / C) ** (2 / 3), rtol=1e-9)
    fe = tm.fe
    K = fe.stiffness.tocsc()
    f = np.zeros(K.shape[0])
    for rail, load in zip(system.contact.rails, N):
        f -= load * fe.interpolation([x0], rail, "z").toarray().ravel()
    u = spla.spsolve(K, f)
    w_fe = np.array([(fe.interpolation([x0], r, "z") @ u)[0] for r in system.contact.rails])
    np.testing.assert_allclose(ss.rail_z_m, w_fe, rtol=5e-3)
    assert np.all(ss.rail_z_m < 0)


@pytest.fixture(scope="module")
def dense_track():
    """Nearly continuous support: 0.15 m sleeper spacing with pad, ballast and sleeper mass
    per seat scaled by 1/4 (same per-metre values as the standard track)."""
    p = load_track(
        ROOT / "configs/tracks/standard_ballasted.yaml",
        [
            "sleeper.spacing_m=0.15",
            "sleeper.mass_kg=67.5",
            "pad.vertical_stiffness_n_m=8.75e7",
            "pad.vertical_damping_ns_m=7.5e3",
            "ballast.vertical_stiffness_n_m=2.5e7",
            "ballast.vertical_damping_ns_m=2.0e4",
            "pad.lateral_stiffness_n_m=2.0e7",
            "pad.lateral_damping_ns_m=5.0e3",
            "ballast.lateral_stiffness_n_m=1.25e7",
            "ballast.lateral_damping_ns_m=2.0e4",
            "bays=160",
            "elements_per_bay=2",
            "modal_cutoff_hz=1500",
        ],
    )
    return build_modal_model(build_track_fe(p))


def _wheel_receptance_on_suspension(ws, f_hz, spin, names, vehicle):
    """Vertical wheelset receptance at the left contact for in-phase forces on both wheels,
    from the free-free rotating receptances (frf.receptance) coupled with the axle-box springs
    to ground: H_c = H_cc − H_cj (K⁻¹ + H_jj)⁻¹ H_jc (receptance coupling)."""
    cps = dict(ws.contact_points)
    yj = vehicle.journal_half_span_m
    cps["box_l"] = ContactPoint("box_l", 0.0, yj, np.pi)
    cps["box_r"] = ContactPoint("box_r", 0.0, -yj, np.pi)
    w2 = replace(ws, contact_points=cps)
    pts = [names[0], names[1], "box_l", "box_r"]
    H = np.array([[frf.receptance(w2, [f_hz], spin, a, b)[0, 2, 2] for b in pts] for a in pts])
    k = vehicle.vertical.stiffness_n_m + 2j * np.pi * f_hz * vehicle.vertical.damping_ns_m
    Hc = H[:2, :2] - H[:2, 2:] @ np.linalg.solve(np.eye(2) / k + H[2:, 2:], H[2:, :2])
    return Hc[0, 0] + Hc[0, 1]


@pytest.mark.parametrize("rotation", [True, False])
def test_linear_coupling_matches_receptances(small_wheelset, dense_track, rotation):
    """Small in-phase harmonic roughness r of wavelength λ on both rails (1 µm, tapered in),
    v = 10 m/s, tangential forces off: the steady contact-force amplitude equals
    r / |α_wheel + α_contact + α_rail| at f = v/λ. α_wheel: the rotating (or non-rotating)
    wheelset receptance from frf.receptance, coupled with the axle-box springs; α_contact =
    1/k_Hertz at the static load; α_rail: the track receptance R(L,L) + R(L,R) of the same
    modal model (its full modal damping matrix, static correction), averaged over the contact position
    within a bay (a point receptance is 1.5 % off at 400 Hz). The response to the roughness is the
    difference with a smooth-rail run (removes the sleeper-passing response of the 0.15 m
    supports); wavelengths avoid the sleeper-passing harmonics. Issue tolerance: 3 %;
    measured within 0.5 %."""
    ws, tm = small_wheelset, dense_track
    v, amp, T = 10.0, 1e-6, 0.25
    L = float(tm.fe.node_x_m[-1])
    for lam in (0.028, 0.045, 0.07):
        f = v / lam
        system, x0 = make_system(
            ws,
            tm,
            speed=v,
            duration=T,
            dt=2e-5,
            sample_every=2,
            frictionless=True,
            lag=False,
            rotation_effects=rotation,
        )
        rough = RoughnessProfile.sinusoid(0.0, L, 2e-4, lam, amp)
        ramp = np.clip((rough.s_m - x0) / (0.3 * v * T), 0, 1)
        rough = rough.with_values(rough.values_m * (ramp * ramp * (3 - 2 * ramp))[None, :])
        res = run_pass(system, rough, x0)
        res0 = run_pass(system, rough.with_values(0 * rough.values_m), x0)
        sel = res.t_s > 0.12
        t, n = res.t_s[sel], res.normal_force_n[sel, 0] - res0.normal_force_n[sel, 0]
        M = np.column_stack([np.cos(2 * np.pi * f * t), np.sin(2 * np.pi * f * t), np.ones_like(t)])
        coef, *_ = np.linalg.lstsq(M, n, rcond=None)
        got = np.hypot(coef[0], coef[1])
        spin = system.wheelset.spin_rad_s if rotation else 0.0
        hw = _wheel_receptance_on_suspension(ws, f, spin, system.contact.names, VEHICLE)
        kc = float(system.contact.models[0].stiffness(VEHICLE.axle_load_n / 2))
        # the moving contact sees the receptance averaged over its position within a bay
        xs = x0 + 0.5 * v * T + 0.15 * np.arange(8) / 8
        hr = np.mean(
            [
                tm.receptance([f], x, x, "left", "left", "z", residual=True)[0]
                + tm.receptance([f], x, x, "right", "left", "z", residual=True)[0]
                for x in xs
            ]
        )
        expected = amp / abs(hw + 1 / kc + hr)
        assert got == pytest.approx(expected, rel=0.03), (lam, got, expected)


def test_sleeper_passing_frequency(small_wheelset, small_track):
    """Smooth rail on discrete supports (0.6 m): the normal force varies at the sleeper-passing
    frequency v/spacing = 50 Hz at 30 m/s (parametric excitation), resolved to the FFT bin."""
    ws, tm = small_wheelset, small_track
    system, x0 = make_system(ws, tm, speed=30.0, duration=0.2, dt=2e-5, sample_every=5)
    res = run_pass(system, _smooth(tm), x0)
    n = res.normal_force_n[:, 0] - res.normal_force_n[:, 0].mean()
    spec = np.abs(np.fft.rfft(n * np.hanning(len(n))))
    freqs = np.fft.rfftfreq(len(n), res.t_s[1] - res.t_s[0])
    assert freqs[np.argmax(spec[1:]) + 1] == pytest.approx(30.0 / 0.6, abs=1.0 / 0.2)


def test_energy_balance_without_damping(small_wheelset, small_track):
    """Damping off (wheelset, suspension, track), no roughness, tangential forces off: the total
    energy (wheelset ½q̇² + ½qᵀK(Ω)q − bᵀq, gyroscopic terms do no work; track ½(η̇² + ω²η²);
    Hertz ⅖Cδ^(5/2)) changes only by the work of the moving contact ∫Σ N v ∂w_rail/∂x dt.
    The residual after 0.05 s must stay below 1e-3 of the energy exchanged (second-order,
    non-symplectic scheme: drift ∝ dt²)."""
    ws = replace(small_wheelset, damping_ratio=np.zeros_like(small_wheelset.damping_ratio))
    tm = replace(
        small_track,
        damping_ratio=np.zeros_like(small_track.damping_ratio),
        damping_matrix=np.zeros_like(small_track.damping_matrix),
    )
    veh = replace(
        VEHICLE,
        vertical=replace(VEHICLE.vertical, damping_ns_m=0.0),
        lateral=replace(VEHICLE.lateral, damping_ns_m=0.0),
        longitudinal=replace(VEHICLE.longitudinal, damping_ns_m=0.0),
    )
    system, x0 = make_system(
        ws,
        tm,
        speed=30.0,
        duration=0.05,
        dt=1e-5,
        sample_every=1,
        frictionless=True,
        lag=False,
        vehicle=veh,
        static_correction=False,
        lateral=False,
    )
    n_steps = 5000
    stepper = PassStepper(system, _smooth(tm), x0, n_steps)
    w, tp = system.wheelset, system.track
    nq = len(w.q_index)
    K = -w.A[nq:, :nq][w.q_index]
    b = steady_loads(system, stepper.steady)[nq:][w.q_index]
    om2 = tp.omega[tp.idx_z] ** 2
    C = system.contact.models[0].hertz_constant_n_m1_5

    def energy():
        X = stepper.wheelset_state()
        q, qd = X[:nq], X[nq:]
        e_w = 0.5 * qd @ qd + 0.5 * q @ K @ q - b @ q
        eta, eta_dot = stepper.track_state("z")
        e_t = 0.5 * np.sum(eta_dot**2 + om2 * eta**2)
        x = x0 + stepper.V * stepper.done * stepper.h
        sz = np.array([tm.shape_at(x, r, "z")[tp.idx_z] for r in system.contact.rails])
        u = np.array([w.C[6 * c + 2] @ X for c in range(2)])
        delta = np.maximum(sz @ eta - u, 0.0)
        e_h = np.sum(0.4 * C * delta**2.5)
        slope = np.array([tm.shape_dx_at(x, r, "z")[tp.idx_z] for r in system.contact.rails]) @ eta
        power = np.sum(stepper.F[[2, 5]] * stepper.V * slope)
        return e_w + e_t + e_h, power

    e0, p_prev = energy()
    work, hist = 0.0, []
    for _ in range(n_steps):
        stepper.advance(1)
        e, p = energy()
        work += 0.5 * (p + p_prev) * stepper.h
        p_prev = p
        hist.append((e - e0, work))
    hist = np.array(hist)
    exchanged = np.abs(hist[:, 1]).max()
    assert exchanged > 0
    assert np.abs(hist[:, 0] - hist[:, 1]).max() < 1e-3 * exchanged


def test_loss_of_contact_on_a_large_roughness_step(small_wheelset, small_track):
    """A 1 mm step down in both rails: the wheels fly (normal force exactly 0), land and roll
    on; no NaN, contact restored at the end."""
    ws, tm = small_wheelset, small_track
    system, x0 = make_system(ws, tm, speed=30.0, duration=0.04, dt=1e-5, sample_every=1)
    rough = _smooth(tm)
    step_at = x0 + 0.3
    rough = rough.with_values(np.where(rough.s_m > step_at, -1e-3, 0.0)[None, :].repeat(2, axis=0))
    res = run_pass(system, rough, x0)
    n = res.normal_force_n
    assert np.all(np.isfinite(n)) and np.all(np.isfinite(res.q))
    assert np.any(n[:, 0] == 0.0) and np.any(n[:, 1] == 0.0)
    assert n[-1, 0] > 0 and n[-1, 1] > 0


def test_time_step_check_explains_itself(small_wheelset, small_track):
    """A step longer than the contact resonance allows is refused before the run, with the
    frequency and the step needed in the message."""
    system, x0 = make_system(small_wheelset, small_track, dt=5e-4)
    with pytest.raises(IntegrationError, match="contact resonance at .* Hz .* needs dt ≤"):
        check_time_step(system)


def test_non_finite_roughness_stops_with_a_reason(small_wheelset, small_track):
    ws, tm = small_wheelset, small_track
    system, x0 = make_system(ws, tm, duration=0.01)
    rough = _smooth(tm)
    vals = rough.values_m.copy()
    vals[:, np.searchsorted(rough.s_m, x0 + 0.1) :] = np.nan
    with pytest.raises(IntegrationError, match="roughness of rail 'left' is not finite at s = "):
        run_pass(system, rough.with_values(vals), x0)
    # and the kernel itself stops on non-finite contact quantities (e.g. a bad input that got past)
    from corrugation.dynamics.run import PassStepper

    st = PassStepper(system, rough.with_values(vals), x0, 1000)
    with pytest.raises(IntegrationError, match="the state became non-finite"):
        st.advance(1000)
