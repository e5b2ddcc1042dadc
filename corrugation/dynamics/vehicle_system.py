"""Several wheelsets on one track: the per-wheelset coupled parts, their spacing and bogie frames.

Each wheelset is the coupled system of ``assembly`` (its diagonalised Eulerian model, its two
contacts) with its own static axle load, drive and longitudinal condition; all of them share
one :class:`~corrugation.dynamics.assembly.TrackPart` built over the stretch the whole group
covers. Wheelset w runs ``offset_m[w]`` behind the leading one (0 for the leading).

A bogie frame is a rigid body (6 DOF about its centre of mass: x, y, z, roll, pitch, yaw) on
the primary suspension of its wheelsets' axle boxes and on the secondary suspension (springs
to a carbody that is taken as inertial at the frequencies of a pass, ≥ 2 Hz). Its state is a
perturbation about the static equilibrium (``corrugation.vehicle.statics`` gives the load
split): the wheelset's own spring terms (−K u_wheelset) are in its state matrix already (the
single-wheelset pass hangs the wheelset on a fixed frame), the frame adds the journal forces
K u_frame + C v_frame at the axle boxes and receives K u_box + C v_box. A point r of the frame
(relative to its centre of mass) moves by u = t + θ × r = T(r) [t; θ].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ModelError
from .assembly import CoupledSystem, WheelsetPart
from .discretise import modes_of

#: journal outputs per wheelset: u of journals 0, 1 (3 each), then their velocities
N_JOURNAL = 12


@dataclass
class FramePart:
    """Diagonalisable first-order model of one bogie frame: ẋ = A x + B w, journal forces f = C x.

    ``wheelsets``: indices (in the vehicle system) of its wheelsets; w stacks their journal
    motion (N_JOURNAL each, the wheelset output order); f stacks 6 journal forces per wheelset
    (journal 0 x, y, z, journal 1 x, y, z) [N]."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    lam: np.ndarray
    V: np.ndarray
    Vinv: np.ndarray
    wheelsets: tuple[int, ...]
    b0: np.ndarray = None

    def __post_init__(self):
        if self.b0 is None:
            self.b0 = np.zeros(len(self.lam))


@dataclass
class VehicleSystem:
    """W wheelsets (``systems``, sharing one track part) at ``offset_m`` behind the leading one,
    named ``names`` (``ws1`` …), and the bogie frames coupling them (``frame_of[w]`` = index in
    ``frames``, −1 for a wheelset under a fixed frame)."""

    systems: tuple[CoupledSystem, ...]
    names: tuple[str, ...]
    offset_m: np.ndarray
    frames: tuple[FramePart, ...]
    frame_of: np.ndarray
    journal_B: tuple[np.ndarray, ...]  # per wheelset (m, 6): journal force inputs
    journal_C: tuple[np.ndarray, ...]  # per wheelset (12, m): journal motion outputs

    @property
    def n_wheelsets(self) -> int:
        return len(self.systems)

    @property
    def speed_m_s(self) -> float:
        return self.systems[0].speed_m_s

    @property
    def track(self):
        return self.systems[0].track

    @property
    def settings(self):
        return self.systems[0].settings


def journal_io(part: WheelsetPart, half_span_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Input columns of the journal forces (m, 6) and the journal-motion output rows (12, m) of a
    wheelset part: journals on the axle axis at y = ±half_span (journal 0 at +y)."""
    ws = part.ws
    pj = np.array([[0.0, half_span_m, 0.0], [0.0, -half_span_m, 0.0]])
    phij, _ = ws.sampler.sample(pj)  # (2, 3, n)
    n, nq = ws.n_modes, len(part.q_index)
    m = part.A.shape[0]
    B = np.zeros((m, 6))
    C = np.zeros((N_JOURNAL, m))
    for j in range(2):
        B[nq : nq + n, 3 * j : 3 * j + 3] = phij[j].T
        C[3 * j : 3 * j + 3, :nq] = phij[j][:, part.q_index]
        C[6 + 3 * j : 9 + 3 * j, nq : nq + n] = phij[j]
    if not np.any(part.A[nq + part.spin_index]):  # the held spin (condition "creepage") takes no load
        B[nq + part.spin_index] = 0.0
    return B, C


def _skew(r) -> np.ndarray:
    x, y, z = r
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def point_map(r) -> np.ndarray:
    """T (3, 6): displacement of the frame point r (from the centre of mass) per [t; θ]."""
    return np.hstack([np.eye(3), -_skew(r)])


def build_frame_part(
    mass_kg: float,
    inertia_kg_m2,
    boxes: list[list[np.ndarray]],
    primary,
    secondary,
    frame_height_m: float,
    wheelsets: tuple[int, ...],
) -> FramePart:
    """Frame model. ``boxes[i]`` = the two axle-box points (x, y, z) [m] of wheelset i (journal 0,
    then 1) from the bogie centre on the rail plane; ``primary`` = (longitudinal, lateral,
    vertical) spring-dampers per box; ``secondary`` (``vehicle.params.SecondaryParams``);
    ``frame_height_m`` the centre of mass above the rail plane."""
    M = np.diag([mass_kg] * 3 + list(inertia_kg_m2))
    kp = np.diag([a.stiffness_n_m for a in primary])
    cp = np.diag([a.damping_ns_m for a in primary])
    cg = np.array([0.0, 0.0, frame_height_m])
    K = np.zeros((6, 6))
    Cd = np.zeros((6, 6))
    nw = len(boxes)
    B = np.zeros((12, N_JOURNAL * nw))
    C = np.zeros((6 * nw, 12))
    for i, pts in enumerate(boxes):
        for j, p in enumerate(pts):
            T = point_map(np.asarray(p) - cg)
            K += T.T @ kp @ T
            Cd += T.T @ cp @ T
            # generalised force K u_box + C v_box; u_box rows 3j.., v_box rows 6 + 3j.. of w
            B[6:, N_JOURNAL * i + 3 * j : N_JOURNAL * i + 3 * j + 3] = np.linalg.solve(M, T.T @ kp)
            B[6:, N_JOURNAL * i + 6 + 3 * j : N_JOURNAL * i + 9 + 3 * j] = np.linalg.solve(M, T.T @ cp)
            C[6 * i + 3 * j : 6 * i + 3 * j + 3, :6] = kp @ T
            C[6 * i + 3 * j : 6 * i + 3 * j + 3, 6:] = cp @ T
    ks = np.diag(
        [secondary.longitudinal.stiffness_n_m, secondary.lateral.stiffness_n_m, secondary.vertical.stiffness_n_m]
    )
    cs = np.diag([secondary.longitudinal.damping_ns_m, secondary.lateral.damping_ns_m, secondary.vertical.damping_ns_m])
    for side in (1.0, -1.0):
        T = point_map(np.array([0.0, side * secondary.half_span_m, secondary.height_m]) - cg)
        K += T.T @ ks @ T
        Cd += T.T @ cs @ T
    A = np.zeros((12, 12))
    A[:6, 6:] = np.eye(6)
    A[6:, :6] = -np.linalg.solve(M, K)
    A[6:, 6:] = -np.linalg.solve(M, Cd)
    lam, V, Vinv = modes_of(
        A, "bogie frame state matrix", "; every frame motion must be restrained by the primary or secondary suspension"
    )
    return FramePart(A, B, C, lam, V, Vinv, tuple(wheelsets))


def build_vehicle_system(
    wheelsets,
    tm,
    contact_models,
    vehicles,
    operatings,
    settings,
    x_range,
    offsets_m,
    names=None,
    frames=(),
) -> VehicleSystem:
    """Assemble W wheelsets on the track ``tm``.

    Per wheelset: ``wheelsets[w]`` (EulerianWheelset), ``contact_models[w]`` (left, right),
    ``vehicles[w]`` (its VehicleParams: axle load, axle-box springs, drive), ``operatings[w]``
    (OperatingParams at the common speed), ``offsets_m[w]`` ≥ 0 [m] behind the leading wheelset.
    ``x_range`` (x_min, x_max) [m]: the stretch every contact covers during the pass. ``frames``:
    :class:`FramePart` objects (``FramePart.wheelsets`` = indices here); wheelsets of no frame
    hang on a fixed frame."""
    from . import contact_law as col
    from .assembly import assign_rails, build_contact_part, build_track_part, build_wheelset_part, frame_gammas

    W = len(wheelsets)
    speeds = {op.speed_m_s for op in operatings}
    if len(speeds) != 1 or next(iter(speeds)) <= 0:
        raise ModelError(f"the wheelsets of a vehicle run at one positive speed; got {sorted(speeds)} m/s")
    offsets = np.asarray(offsets_m, dtype=float)
    if offsets.shape != (W,) or np.any(offsets < 0) or not np.all(np.isfinite(offsets)):
        raise ModelError(f"wheelset offsets must be {W} finite distances ≥ 0 m behind the leading one; got {offsets}")
    names = tuple(names) if names is not None else tuple(f"ws{i + 1}" for i in range(W))
    systems, jB, jC = [], [], []
    tpart = None
    for w in range(W):
        cn, rails = assign_rails(wheelsets[w])
        if tpart is None:
            tpart = build_track_part(
                tm, rails, x_range, settings.static_correction, settings.lateral, settings.track_damping
            )
        gammas = frame_gammas(contact_models[w], settings)
        wpart = build_wheelset_part(wheelsets[w], cn, vehicles[w], operatings[w], settings, gammas)
        pts = np.array([wpart.ws.contact_points[n].xyz for n in cn])
        r = float(np.mean([wpart.ws.contact_points[n].r for n in cn]))
        cpart = build_contact_part(contact_models[w], cn, rails, pts, operatings[w].speed_m_s, r, gammas)
        if operatings[w].longitudinal == "force":
            cpart.consts[:, col.FX_MODE] = 1.0
            cpart.consts[:, col.FX_SET] = operatings[w].tangential_force_n / 2.0
        systems.append(CoupledSystem(wpart, tpart, cpart, vehicles[w], operatings[w], settings))
        B, C = journal_io(wpart, vehicles[w].journal_half_span_m)
        jB.append(B)
        jC.append(C)
    frame_of = np.full(W, -1, dtype=np.int64)
    for i, f in enumerate(frames):
        for w in f.wheelsets:
            if frame_of[w] >= 0:
                raise ModelError(f"wheelset {names[w]} is in two bogie frames")
            frame_of[w] = i
    return VehicleSystem(tuple(systems), names, offsets, tuple(frames), frame_of, tuple(jB), tuple(jC))


def bogie_frame(bogie, wheelset_indices, axle_height_m: float) -> FramePart:
    """The :class:`FramePart` of ``bogie`` (``vehicle.params.BogieParams`` with its secondary
    suspension) on the wheelsets ``wheelset_indices`` (one per axle, in the bogie's axle order),
    axle boxes at the axle height [m] (the wheel radius)."""
    secondary = bogie.secondary
    if secondary is None:
        raise ModelError(f"bogie {bogie.name!r}: a pass needs its secondary_suspension (the frame's support)")
    if len(wheelset_indices) != len(bogie.axles):
        raise ModelError(f"bogie {bogie.name!r} has {len(bogie.axles)} axles, got {len(wheelset_indices)} wheelsets")
    boxes = [
        [np.array([ax.x_m, side * bogie.box_half_span_m, axle_height_m]) for side in (1.0, -1.0)] for ax in bogie.axles
    ]
    primary = (bogie.primary_longitudinal, bogie.primary_lateral, bogie.primary_vertical)
    return build_frame_part(
        bogie.frame_mass_kg, bogie.frame_inertia_kg_m2, boxes, primary, secondary, bogie.frame_height_m,
        tuple(wheelset_indices),
    )  # fmt: skip


def single_wheelset(system: CoupledSystem) -> VehicleSystem:
    """The one-wheelset vehicle of ``system`` (under its fixed frame): what the single pass steps."""
    m = system.wheelset.A.shape[0]
    return VehicleSystem(
        (system,),
        ("",),
        np.zeros(1),
        (),
        np.full(1, -1, dtype=np.int64),
        (np.zeros((m, 6)),),
        (np.zeros((N_JOURNAL, m)),),
    )
