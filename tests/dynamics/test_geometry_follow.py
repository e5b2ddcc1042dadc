"""The contact geometry following the wheelset's lateral motion (``contact_law.geometry_shift``).

References: the rotation of a vector between two frames (``contact_frame.rotation``) for the
force's first-order turn; Klingel's (1883) kinematic wavelength of a coned wheelset,
λ_K = 2π √(r0 b / λ), for the rolling-radius term and its sign (the linearised pass's kinematic
mode); the closed-form gravitational stiffness N dγ/dy of a frictionless contact; scipy
solve_ivp on the reference ODE (continuous geometry) for the kernel's extrapolated one, with its
convergence order.
"""

from dataclasses import replace

import numpy as np
import pytest

from corrugation.dynamics import contact_frame as cf
from corrugation.dynamics import contact_law as col
from corrugation.dynamics.assembly import build_coupled
from corrugation.dynamics.linearise import linearise
from corrugation.dynamics.params import OperatingParams, PassSettings, SpringDamperAxis
from corrugation.dynamics.reference import ReferenceODE, reference_pass
from corrugation.dynamics.run import run_pass
from corrugation.roughness_profile import RoughnessProfile

from .conftest import VEHICLE, contact_models
from .test_contact_frame import tilted_models

#: a free wheelset: primary lateral and longitudinal springs 1 kN/m (four orders below the creep
#: forces' ~1e7 N per unit creepage), so that only the creep forces guide it
FREE = replace(VEHICLE, lateral=SpringDamperAxis(1e3, 0.0), longitudinal=SpringDamperAxis(1e3, 0.0))


def test_rotate_by_is_the_first_order_rotation_between_frames():
    """(f_t, N) of a frame turned by Δγ, expressed in the frame of γ: R(γ) R(γ + Δγ)ᵀ f exactly;
    ``rotate_by`` is its first order, so the error falls as Δγ² (measured order 2.00 over
    Δγ = 1e-2 … 1e-4; bound 1.9–2.1) and is below Δγ² |f| everywhere."""
    f = np.array([3e3, -8e3, 6e4])  # (f_x, f_t, N) in the turned frame
    for gamma in (0.0, 0.6, -0.05):
        errs = []
        steps = np.array([1e-2, 1e-3, 1e-4])
        for dg in steps:
            exact = cf.rotation(gamma) @ cf.rotation(gamma + dg).T @ f
            ft, n = col.rotate_by(f[1], f[2], dg)
            err = np.hypot(ft - exact[1], n - exact[2])
            assert exact[0] == pytest.approx(f[0], abs=1e-9)
            assert err <= dg**2 * np.linalg.norm(f)
            errs.append(err)
        order = np.diff(np.log(errs)) / np.diff(np.log(steps))
        assert np.all((order > 1.9) & (order < 2.1)), order


def _coned(ws, tm, speed, conicity, vehicle=FREE):
    """Rigid wheelset on flat contacts (γ = 0) whose rolling radii follow r = r0 ± λ Δy (left +)."""
    L = float(tm.fe.node_x_m[-1])
    x0 = L / 2
    st = PassSettings(static_correction=False, rigid_wheelset=True, lateral=True)
    system = build_coupled(
        ws, tm, contact_models(lag=False), vehicle, OperatingParams(speed, 0.0), st, (x0 - 0.1, x0 + 0.1)
    )
    r0, b = -float(system.contact.points[0][2]), float(system.contact.points[0][1])
    system.contact.consts[0, col.DXI_DY] = -conicity / r0
    system.contact.consts[1, col.DXI_DY] = conicity / r0
    return system, x0, r0, b


def _kinematic_mode(lin):
    """The oscillatory eigenvalues below 10 Hz in which the rigid lateral and yaw motion dominate."""
    out = []
    for i, lam in enumerate(lin.eigenvalues):
        if lam.imag > 0 and lam.imag / (2 * np.pi) < 10.0:
            labels = dict(lin.dominant(i, share=0.2))
            if "wheelset rigid translation_y" in labels and "wheelset rigid yaw" in labels:
                out.append(lam)
    return out


@pytest.mark.parametrize("speed", [5.0, 20.0])
def test_coned_wheelset_has_klingels_kinematic_wavelength(small_wheelset, small_track, speed):
    """A free coned wheelset (λ = 0.2, contacts at b = ±0.75 m, r0 = 0.46 m) rolls in a sinusoid of
    wavelength λ_K = 2π √(r0 b / λ) = 8.25 m (Klingel 1883; Wickens 2003, *Fundamentals of Rail
    Vehicle Dynamics*, §2): the linearised pass has one lateral–yaw oscillation at V / λ_K. This is
    the rolling-radius term ξ −= (dr/dy) Δy / r with the Eulerian wheelset's yaw and lateral creepage;
    with the wrong sign the pair would be real (divergent), without it there is no such mode.
    Tolerance 1e-3: the kinematic limit neglects the wheelset's inertia against the creep forces,
    a correction ∝ V² (measured −4e-6 at 5 m/s, −4.4e-4 at 20 m/s)."""
    system, x0, r0, b = _coned(small_wheelset, small_track, speed, 0.2)
    f_klingel = speed / (2 * np.pi * np.sqrt(r0 * b / 0.2))
    modes = _kinematic_mode(linearise(system, x0))
    assert len(modes) == 1, modes
    f = modes[0].imag / (2 * np.pi)
    assert f == pytest.approx(f_klingel, rel=1e-3), (f, f_klingel)
    # the free wheelset's kinematic mode is (weakly) unstable: Wickens's result for zero suspension
    assert modes[0].real > 0
    # without the geometry there is no kinematic oscillation
    system.contact.consts[:, col.DXI_DY] = 0.0
    assert _kinematic_mode(linearise(system, x0)) == []


def test_contact_angle_rate_is_a_gravitational_stiffness(small_wheelset, small_track):
    """Frictionless contacts (G a b = 0) at γ = 0 with dγ/dy = 40 rad/m: moving the rail laterally
    under the wheel by δ (Δy = −δ) turns each normal by −40 δ, so the rail pushes the wheel with
    f_t = N dγ/dy δ (the gravitational stiffness N dγ/dy per contact, restoring), N unchanged to
    first order. Reference: that closed form; tolerance 1e-6 relative (δ = 1 µm: second-order terms
    are 4e-5 δ relative)."""
    ws, tm = small_wheelset, small_track
    L = float(tm.fe.node_x_m[-1])
    x0 = L / 2
    st = PassSettings(static_correction=False, lateral=True)
    system = build_coupled(ws, tm, contact_models(), VEHICLE, OperatingParams(30.0, 0.0), st, (x0 - 0.1, x0 + 0.1))
    system.contact.consts[:, col.GAB_UNIT] = 0.0
    system.contact.consts[:, col.DGAMMA_DY] = 40.0
    ode = ReferenceODE(system, RoughnessProfile.sinusoid(0.0, L, 5e-4, 0.05, 0.0), x0)
    u0 = ode.initial_state()
    F0 = ode.forces(0.0, u0)[0]
    tp = system.track
    m, nz = ode.m, ode.nz
    sy = np.array([tp.tm.shape_at(x0, r, "y")[tp.idx_y] for r in system.contact.rails])
    k = int(np.argmax(np.abs(sy[0])))  # the lateral mode most under the left wheel
    u = u0.copy()
    u[m + 2 * nz + k] += 1e-6 / sy[0, k]  # the left rail moves 1 µm laterally
    F = ode.forces(0.0, u)[0]
    for c in range(2):
        delta = 1e-6 * sy[c, k] / sy[0, k]
        expected = F0[3 * c + 2] * 40.0 * delta
        assert F[3 * c + 1] - F0[3 * c + 1] == pytest.approx(expected, rel=1e-6, abs=1e-9 * F0[3 * c + 2])
        assert F[3 * c + 2] == pytest.approx(F0[3 * c + 2], rel=1e-9)
    assert abs(F[1] - F0[1]) > 1.0  # the left contact does feel it: 40 rad/m × 1 µm × 80 kN ≈ 3 N


def _geometric_system(ws, tm, dt, sample_every, rates=True):
    """Tilted contacts (γ = 0.6 / −0.05 rad, as the contact-frame test), traction, lateral rail modes,
    and large geometry rates (ξ, φ, γ per metre of Δy) so that the geometry changes the forces well
    beyond the kernel's step error."""
    speed, duration = 30.0, 0.004
    L = float(tm.fe.node_x_m[-1])
    x0 = 0.5 * (L - speed * duration)
    st = PassSettings(dt_s=dt, duration_s=duration, sample_every=sample_every, static_correction=False, lateral=True)
    system = build_coupled(
        ws, tm, tilted_models((0.6, -0.05)), VEHICLE, OperatingParams(speed, 2000.0), st,
        (x0 - 0.05, x0 + speed * duration + 0.05),
    )  # fmt: skip
    if rates:
        k = system.contact.consts
        k[:, col.DXI_DY] = (-3.0, 0.5)
        k[:, col.DPHI_DY] = (-400.0, -30.0)
        k[:, col.DGAMMA_DY] = (300.0, 40.0)
    return system, x0


def test_kernel_follows_the_geometry_as_solve_ivp_at_second_order(small_wheelset, small_track):
    """The kernel's geometry is explicit (Δy extrapolated over the step), the reference ODE's
    continuous: against scipy DOP853 (rtol 1e-8) the kernel's largest force error at dt = 20, 10,
    5 µs falls at second order (measured f_x of the tilted contact 4.4e-4, 1.2e-4, 3.3e-5 of its
    maximum: order 1.9; bound ≥ 1.7) and is 1e-4 of the static load or less at 5 µs on every
    component. The geometry does matter here: it changes f_x by 7 % of its maximum and f_t by 0.6 %
    (reference with and without it), so a kernel without it would fail by far."""
    ws, tm = small_wheelset, small_track
    L = float(tm.fe.node_x_m[-1])
    rough = RoughnessProfile.sinusoid(0.0, L, 5e-4, 0.05, 10e-6)
    system, x0 = _geometric_system(ws, tm, 2e-5, 4)
    coarse = run_pass(system, rough, x0)
    sol, ode = reference_pass(system, rough, x0, system.settings.duration_s, coarse.t_s, rtol=1e-8, atol=1e-11)
    ref = np.array([ode.forces(t, sol.y[:, k])[0] for k, t in enumerate(sol.t)])
    q = VEHICLE.axle_load_n / 2
    errs = []
    for dt, every in ((2e-5, 4), (1e-5, 8), (5e-6, 16)):
        s, _ = _geometric_system(ws, tm, dt, every)
        res = run_pass(s, rough, x0)
        np.testing.assert_allclose(res.t_s, coarse.t_s, rtol=1e-12)
        e = []
        for c in range(2):
            e += [
                np.abs(res.normal_force_n[:, c] - ref[:, 3 * c + 2]).max() / q,
                np.abs(res.fy_n[:, c] - ref[:, 3 * c + 1]).max() / np.abs(ref[:, 3 * c + 1]).max(),
                np.abs(res.fx_n[:, c] - ref[:, 3 * c]).max() / np.abs(ref[:, 3 * c]).max(),
            ]
        errs.append(e)
        assert np.abs(res.lateral_shift_m).max() > 1e-6  # the contacts do move across the rails
    errs = np.array(errs)
    print("errors (dt 20, 10, 5 µs; N, f_t, f_x per contact):\n", errs)
    worst = errs.max(axis=1)
    order = np.log(worst[0] / worst[2]) / np.log(4.0)
    assert order >= 1.7, (order, worst)
    assert errs[2].max() < 1e-4, errs[2]
    # the geometry's own effect on the reference, for scale
    flat, _ = _geometric_system(ws, tm, 2e-5, 4, rates=False)
    sol0, ode0 = reference_pass(flat, rough, x0, flat.settings.duration_s, coarse.t_s, rtol=1e-8, atol=1e-11)
    ref0 = np.array([ode0.forces(t, sol0.y[:, k])[0] for k, t in enumerate(sol0.t)])
    effect_x = np.abs(ref[:, 0] - ref0[:, 0]).max() / np.abs(ref0[:, 0]).max()
    assert effect_x > 100 * errs[2][2], (effect_x, errs[2][2])
