"""The pass in contact frames rotated by the contact angle (``dynamics.contact_frame``).

References: the definition of the frame (orthonormal rotation, forces and displacements as
vectors); the closed-form statics of a frictionless wheelset on two inclined contacts
(N = W / (2 cos γ)); the steady state of the same equations solved by another route (the real
static modal solve) as an equilibrium of the kernel; scipy solve_ivp on the reference ODE (real
modes, shapes evaluated at every call) for the dynamics.
"""

from dataclasses import replace

import numpy as np
import pytest

from corrugation.contact.model import ContactModel
from corrugation.dynamics import contact_frame as cf
from corrugation.dynamics import contact_law as col
from corrugation.dynamics.assembly import build_coupled
from corrugation.dynamics.params import OperatingParams, PassSettings
from corrugation.dynamics.reference import reference_pass
from corrugation.dynamics.run import run_pass
from corrugation.dynamics.steady import steady_state
from corrugation.roughness_profile import RoughnessProfile
from corrugation.study.curve_setup import FixedContactPoint

from .conftest import VEHICLE, contact_models


def tilted_models(gammas, **kw):
    """(left, right) contact models of the pass's contact configuration at contact angles ``gammas``."""
    out = []
    for m, g in zip(contact_models(**kw), gammas):
        point = replace(m.point, contact_angle_rad=g)
        out.append(ContactModel(m.params, geometry=FixedContactPoint(point)))
    return tuple(out)


def tilted_system(ws, tm, gammas, speed=30.0, torque=0.0, duration=0.004, dt=1e-5, frictionless=False, **settings):
    L = float(tm.fe.node_x_m[-1])
    x0 = 0.5 * (L - speed * duration)
    st = PassSettings(dt_s=dt, duration_s=duration, sample_every=4, **settings)
    system = build_coupled(
        ws, tm, tilted_models(gammas), VEHICLE, OperatingParams(speed, torque), st,
        (x0 - 0.05, x0 + speed * duration + 0.05),
    )  # fmt: skip
    if frictionless:
        system.contact.consts[:, col.GAB_UNIT] = 0.0
    return system, x0


def test_frame_is_a_rotation_and_quantities_transform_as_vectors():
    """R is orthonormal with det 1 and maps e_z to the normal n = (0, −sin γ, cos γ) of
    ``ContactPointGeometry``; the track loads are Rᵀ f; the rotated wheelset's contact compliance
    C B is R (C B) Rᵀ per contact block (a second-order tensor). Round-off tolerances."""
    rng = np.random.default_rng(0)
    gammas = (0.7, -0.05)
    for g in gammas:
        R = cf.rotation(g)
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-15)
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-15)
        np.testing.assert_allclose(R[2], [0.0, -np.sin(g), np.cos(g)], atol=1e-16)
    F = rng.normal(size=6)
    fy, fz = cf.track_loads(F, gammas)
    for c, g in enumerate(gammas):
        f_glob = cf.rotation(g).T @ F[3 * c : 3 * c + 3]
        assert fy[c] == pytest.approx(f_glob[1], abs=1e-15) and fz[c] == pytest.approx(f_glob[2], abs=1e-15)
    m = 9
    B, C = rng.normal(size=(m, 6)), rng.normal(size=(14, m))
    Bl, Cl = cf.rotate_wheelset(B, C, gammas)
    G, Gl = C[:12] @ B, Cl[:12] @ Bl
    for c, g in enumerate(gammas):
        R = cf.rotation(g)
        for r0 in (6 * c, 6 * c + 3):
            blk = slice(r0, r0 + 3)
            np.testing.assert_allclose(Gl[blk, 3 * c : 3 * c + 3], R @ G[blk, 3 * c : 3 * c + 3] @ R.T, atol=1e-12)
    np.testing.assert_allclose(Cl[12:], C[12:])


def test_frictionless_inclined_contacts_carry_the_load_along_their_normals(small_wheelset, small_track):
    """Closed form: a wheelset resting frictionless on two contacts inclined at ±γ (a symmetric V)
    carries its axle load W by normal forces N = W / (2 cos γ) whose lateral parts cancel; each
    penetration is Hertz's δ = (N/C)^(2/3). The rails take the vertical W/2 each, so their vertical
    deflection equals that of the untilted contacts (γ = 0) under the same wheel loads. Tolerance
    1e-9 (the steady solve's round-off); the deflection 1e-6 (its own solve)."""
    g = 0.35
    flat, x0 = tilted_system(small_wheelset, small_track, (0.0, 0.0), speed=1.0, frictionless=True)
    tilt, _ = tilted_system(small_wheelset, small_track, (g, -g), speed=1.0, frictionless=True)
    ss0 = steady_state(flat, x0, np.zeros(2))
    ss = steady_state(tilt, x0, np.zeros(2))
    W = VEHICLE.axle_load_n
    np.testing.assert_allclose(ss.F[[2, 5]], W / (2 * np.cos(g)), rtol=1e-9)
    fy, fz = cf.track_loads(ss.F, (g, -g))
    assert abs(fy.sum()) < 1e-9 * W and fz.sum() == pytest.approx(W, rel=1e-9)
    C = tilt.contact.models[0].hertz_constant_n_m1_5
    np.testing.assert_allclose(ss.penetration_m, (ss.F[[2, 5]] / C) ** (2 / 3), rtol=1e-9)
    np.testing.assert_allclose(ss.rail_z_m, ss0.rail_z_m, rtol=1e-6)


def test_the_steady_state_in_tilted_frames_is_an_equilibrium_of_the_kernel(small_wheelset, small_track):
    """On a smooth rail at walking speed the pass started at the steady state stays near it: the
    steady state solves the static track by its real modes (ω²η = g) at the start position, the
    kernel steps the complex modes with the frames' mixing of vertical and lateral outputs and
    compliances. A wrong sign or a missing cross term would put the rail's lateral deflection
    (~0.1 mm under these loads) into the penetration and move the normal force by its own size.
    What remains is the quasi-static drift over the 2 mm run and the start transient of the
    suspension, measured 8.4 N (1.05e-4 of the static load) with untilted contacts and 8.5 N tilted:
    required < 2e-4 of the static load for both."""
    q = VEHICLE.axle_load_n / 2
    rough = RoughnessProfile.smooth(0.0, float(small_track.fe.node_x_m[-1]), 5e-4)
    for gammas in ((0.0, 0.0), (0.6, -0.05)):
        system, x0 = tilted_system(small_wheelset, small_track, gammas, speed=0.5, torque=2000.0, lateral=True)
        ss = steady_state(system, x0, np.zeros(2))
        res = run_pass(system, rough, x0)
        F = np.column_stack([res.fx_n, res.fy_n, res.normal_force_n])[:, [0, 2, 4, 1, 3, 5]]
        dev = np.abs(F - ss.F).max()
        assert dev < 2e-4 * q, (gammas, dev)


def test_kernel_matches_solve_ivp_in_tilted_frames(small_wheelset, small_track):
    """Flange-like left contact (γ = 0.6 rad) and a tread contact (−0.05 rad), lateral rail modes
    on, traction, 10 µm at 5 cm: the production kernel against scipy DOP853 (rtol 1e-8) on the
    reference ODE. Tolerance 1e-4 of the static load on N and of the largest force on the tangential
    ones at 10 µs, the bound of the untilted test (its measured error 3.5e-5 is the kernel's
    second-order step error)."""
    ws, tm = small_wheelset, small_track
    L = float(tm.fe.node_x_m[-1])
    rough = RoughnessProfile.sinusoid(0.0, L, 5e-4, 0.05, 10e-6)
    system, x0 = tilted_system(ws, tm, (0.6, -0.05), torque=2000.0, static_correction=False, lateral=True)
    res = run_pass(system, rough, x0)
    sol, ode = reference_pass(system, rough, x0, system.settings.duration_s, res.t_s, rtol=1e-8, atol=1e-11)
    ref = np.array([ode.forces(t, sol.y[:, k])[0] for k, t in enumerate(sol.t)])
    q = VEHICLE.axle_load_n / 2
    for c in range(2):
        e_n = np.abs(res.normal_force_n[:, c] - ref[:, 3 * c + 2]).max() / q
        e_t = np.abs(res.fy_n[:, c] - ref[:, 3 * c + 1]).max() / np.abs(ref[:, 3 * c + 1]).max()
        e_x = np.abs(res.fx_n[:, c] - ref[:, 3 * c]).max() / np.abs(ref[:, 3 * c]).max()
        print(f"contact {c}: error N {e_n:.2e}, f_t {e_t:.2e}, f_x {e_x:.2e}")
        assert e_n < 1e-4 and e_t < 1e-4 and e_x < 1e-4, (c, e_n, e_t, e_x)
    # the forces do vary: the check is not of a constant
    assert np.ptp(ref[:, 2]) > 1e-2 * q


def test_vertical_frame_setting_is_the_untilted_pass(small_wheelset, small_track):
    """``contact_frame: vertical`` keeps the normal vertical whatever the contact angle: the same
    matrices and constants as contact models of angle 0 (the spin offset PHI0 = −sin γ / r aside,
    which belongs to the contact, not to the frame)."""
    a, _ = tilted_system(small_wheelset, small_track, (0.6, -0.05), contact_frame="vertical")
    b, _ = tilted_system(small_wheelset, small_track, (0.0, 0.0))
    np.testing.assert_array_equal(a.wheelset.B, b.wheelset.B)
    np.testing.assert_array_equal(a.wheelset.C, b.wheelset.C)
    assert np.all(a.contact.consts[:, col.GAMMA] == 0.0)
    c, _ = tilted_system(small_wheelset, small_track, (0.6, -0.05))
    np.testing.assert_array_equal(c.contact.consts[:, col.GAMMA], [0.6, -0.05])
