"""Standard coupled pass: production integrator vs scipy solve_ivp at equal accuracy.

Standard pass: vila2008 flexible wheelset (modes to 2 kHz), standard ballasted two-rail track,
40 bays, modes to 3 kHz, 0.5 s simulated at 30 m/s with traction and ISO 3095 roughness.
Both routes integrate the same equations (static correction off, as the solve_ivp route
requires). Equal accuracy: on a short window both are compared with a tight solve_ivp
reference (rtol 1e-10); solve_ivp's tolerance is the loosest whose error is not larger than
the production integrator's. solve_ivp is timed on that window (its cost per simulated
second is steady), the production integrator on the whole pass (median of RUNS = 7; solve_ivp median of 3).

Also the complete contact (exact-theory transient fit in the pass, local wear inside the patch):
real-time factor of the stepping and of the whole pass with its wear (target ≥ 3).

Prints ``pass_benchmark: realtime_factor=<x> speedup_vs_solve_ivp=<y> flop_fraction=<z>`` last.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np

from corrugation.contact.model import ContactModel
from corrugation.dynamics.assembly import build_coupled
from corrugation.dynamics.kernel_multi import STEP_ROWS
from corrugation.dynamics.params import OperatingParams, PassSettings
from corrugation.dynamics.reference import reference_pass
from corrugation.dynamics.run import run_pass
from corrugation.growth import roughness as R
from corrugation.io.schema_contact import load_contact
from corrugation.io.schema_track import load_track
from corrugation.io.schema_vehicle import load_vehicle
from corrugation.io.schema_wear import load_wear
from corrugation.io.schema_wheelset import load_wheelset
from corrugation.track.assembly import build_track_fe
from corrugation.track.modal import build_modal_model
from corrugation.wear.base import wear_law_from_params
from corrugation.wheelset.build import build_wheelset

ROOT = Path(__file__).resolve().parents[1]
DT = 4e-5  # production step: accuracy-limited (checks.py allows 9e-5 here)
DT_FINE = 2e-5
RUNS = 7  # timed runs per figure (medians): this machine's speed drifts by up to 1.5× within minutes
T_PASS = 0.5
T_WINDOW = 0.002


def build(duration):
    ws = build_wheelset(load_wheelset(ROOT / "configs/wheelsets/vila2008.yaml", ["modes.max_frequency_hz=2000"]))
    tm = build_modal_model(
        build_track_fe(load_track(ROOT / "configs/tracks/standard_ballasted.yaml", ["bays=40", "modal_cutoff_hz=3000"]))
    )
    cp = load_contact(ROOT / "configs/contact/pass_she.yaml")
    veh = load_vehicle(ROOT / "configs/vehicles/passenger.yaml")
    return ws, tm, cp, veh


def system_for(ws, tm, cp, veh, duration, dt):
    L = float(tm.fe.node_x_m[-1])
    op = OperatingParams(30.0, 4000.0)
    x0 = 0.5 * (L - op.speed_m_s * duration)
    st = PassSettings(dt_s=dt, duration_s=duration, sample_every=5, static_correction=False)
    s = build_coupled(ws, tm, (ContactModel(cp), ContactModel(cp)), veh, op, st, (x0 - 0.1, x0 + 30 * duration + 0.1))
    return s, x0


def flops_per_step(system) -> float:
    """Operation count of one kernel step (a multiply–add counts 2; complex × complex 8, complex ×
    real 4), for the structure of ``kernel_multi`` / ``kernel_track``."""
    m = int(np.sum(system.wheelset.lam.imag >= -1e-9))  # conjugate-half modes
    nt = len(system.track.cz.lam) + len(system.track.cy.lam)  # complex track modes
    # free response (E z 8, P12 u 8, + b0 2), the outputs a step reads (real dots of 2 m), accept
    # (6 inputs, z 8); the other outputs only at sampled steps
    wheel = m * (18 + 4 * len(STEP_ROWS) + 6 * 4 + 8)
    # per mode and direction, one wheelset on a symmetric track: cubic of one rail (2 × 6), input
    # of both rails (6), free response E z_f + Q u (16) + prediction hφ2 u_pred (8) + σ (8),
    # projections (7), the last step's accepted input formed in the same pass (6)
    track = nt * (12 + 6 + 32 + 7 + 6)
    # ~3 Newton iterations: affine outputs (8 × 6), the law for two contacts (~60 each), LU solve
    contact = 3.0 * (8 * 6 * 2 + 2 * 60 + 6 * 6 * 2) + 14 * 10
    return float(wheel + track + contact)


def peak_flops() -> float:
    """One core, AVX2 FMA: 16 double-precision flops per cycle at the nominal clock."""
    mhz = 2000.0
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("cpu MHz"):
                mhz = float(line.split(":")[1])
                break
    except OSError:
        pass
    return 16.0 * mhz * 1e6


def complete_contact(ws, tm, veh, rough) -> tuple[float, float]:
    """Real-time factors (whole pass with its wear, stepping alone) of the standard pass with the
    complete contact: ``non_steady.model: exact_fit`` in the pass and ``wear_model: local``."""
    cp = load_contact(ROOT / "configs/contact/pass_she.yaml", ["non_steady.model=exact_fit"])
    law = wear_law_from_params(load_wear(ROOT / "configs/wear/jendel_archard.yaml"))
    L = float(tm.fe.node_x_m[-1])
    op = OperatingParams(30.0, 4000.0)
    x0 = 0.5 * (L - op.speed_m_s * T_PASS)
    st = PassSettings(dt_s=DT, duration_s=T_PASS, sample_every=5, static_correction=False, wear_model="local")
    s = build_coupled(ws, tm, (ContactModel(cp), ContactModel(cp)), veh, op, st, (x0 - 0.1, x0 + 30 * T_PASS + 0.1))
    run_pass(s, rough, x0, wear_law=law)  # compile / warm
    walls, steps = [], []
    for _ in range(RUNS):
        t0 = time.perf_counter()
        r = run_pass(s, rough, x0, wear_law=law)
        walls.append(time.perf_counter() - t0)
        steps.append(r.info.extra["stepping_time_s"])
    return T_PASS / statistics.median(walls), T_PASS / statistics.median(steps)


def main():
    ws, tm, cp, veh = build(T_PASS)
    L = float(tm.fe.node_x_m[-1])
    rough = R.from_band_levels(*R.iso3095_limit(shortest_m=2e-3), 0.0, L, 5e-4, seed=1)
    system, x0 = system_for(ws, tm, cp, veh, T_PASS, DT)
    n_w = int(np.sum([k != "rigid" for k in system.wheelset.ws.modes.kind]))
    print(
        f"standard pass: {system.wheelset.ws.n_modes} wheelset modes ({n_w} flexible, up to "
        f"{system.wheelset.ws.modes.f_hz.max():.0f} Hz), {system.track.tm.n_modes} track modes "
        f"(40 bays, up to {system.track.tm.f_hz.max():.0f} Hz), dt = {DT:g} s, {T_PASS} s simulated"
    )
    run_pass(system, rough, x0)  # compile / warm
    times = []
    for _ in range(RUNS):
        r = run_pass(system, rough, x0)
        times.append(r.info.extra["stepping_time_s"])
    t_med = statistics.median(times)
    rtf = T_PASS / t_med
    us_step = t_med / r.info.extra["n_steps"] * 1e6
    print(
        f"production (exponential + implicit contact): median of {RUNS} {t_med:.3f} s → {rtf:.2f}× real time, "
        f"{us_step:.2f} µs/step (fastest run {T_PASS / min(times):.2f}×)"
    )
    fine, _ = system_for(ws, tm, cp, veh, T_PASS, DT_FINE)
    run_pass(fine, rough, x0)
    tf = statistics.median([run_pass(fine, rough, x0).info.extra["stepping_time_s"] for _ in range(3)])
    print(f"  at dt = {DT_FINE:g} s: {T_PASS / tf:.2f}× real time")

    # equal accuracy on a short window
    sw, x0w = system_for(ws, tm, cp, veh, T_WINDOW, DT)
    res_k = run_pass(sw, rough, x0w)
    t_eval = res_k.t_s
    sol, ode = reference_pass(sw, rough, x0w, T_WINDOW, t_eval, rtol=1e-10, atol=1e-13)
    ref = np.array([ode.forces(t, sol.y[:, k])[0][2] for k, t in enumerate(sol.t)])
    err_k = np.abs(res_k.normal_force_n[:, 0] - ref).max() / ref.mean()
    chosen = None
    for rtol in (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8):
        t0 = time.perf_counter()
        s2, o2 = reference_pass(sw, rough, x0w, T_WINDOW, t_eval, rtol=rtol, atol=rtol * 1e-3)
        wall = time.perf_counter() - t0
        n2 = np.array([o2.forces(t, s2.y[:, k])[0][2] for k, t in enumerate(s2.t)])
        err = np.abs(n2 - ref).max() / ref.mean()
        print(
            f"  solve_ivp DOP853 rtol {rtol:g}: error {err:.2e} (production {err_k:.2e}), {wall:.2f} s for "
            f"{T_WINDOW * 1e3:g} ms, {o2.n_evals} evaluations"
        )
        if err <= err_k:
            chosen = (rtol, wall)
            break
    rtol, wall = chosen if chosen else (rtol, wall)
    walls = [wall]
    for _ in range(2):
        t0 = time.perf_counter()
        reference_pass(sw, rough, x0w, T_WINDOW, t_eval, rtol=rtol, atol=rtol * 1e-3)
        walls.append(time.perf_counter() - t0)
    rtf_ivp = T_WINDOW / statistics.median(walls)
    speedup = rtf / rtf_ivp
    complete_rtf, complete_step_rtf = complete_contact(ws, tm, veh, rough)
    print(
        f"complete contact (exact-theory transient fit + local wear inside the patch): {complete_step_rtf:.2f}× "
        f"real time stepping, {complete_rtf:.2f}× with the local wear (median of {RUNS})"
    )
    fl = flops_per_step(system)
    frac = fl / (us_step * 1e-6) / peak_flops()
    print(f"solve_ivp at equal accuracy (rtol {rtol:g}): {rtf_ivp:.2e}× real time")
    print(f"flops per step ≈ {fl:.0f}; achieved {fl / us_step * 1e-3:.2f} GFLOP/s of {peak_flops() * 1e-9:.1f} peak")
    print(f"pass_benchmark: realtime_factor={rtf:.2f} speedup_vs_solve_ivp={speedup:.0f} flop_fraction={frac:.3f}")


if __name__ == "__main__":
    main()
