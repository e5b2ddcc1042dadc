"""The contact of the coupled pass, written once: the per-contact constants and the law.

``ContactPart.consts`` (2, N_CONSTS) holds one row of constants per contact; the columns
are named by the integer constants below (numba treats module-level ints as compile-time
constants, so the kernel indexes by name at no cost). Nothing outside this module indexes
``consts`` by number.

``contact_quantities`` (δ, ξ, η, φ) and ``contact_forces`` (fx, fy, N, mz) are the one
definition used by the kernel (compiled by numba, :func:`laws_for`), the steady state and the
reference ODE (floats: the functions of this module as they are) and the linearisation (casadi,
:func:`laws_for`). The laws themselves are
``corrugation.contact.laws.scalar``.

===============  =======================================================  ========
column           meaning                                                  unit
===============  =======================================================  ========
``HERTZ_C``      Hertz constant C of N = C δ^1.5                          N/m^1.5
``GAB_UNIT``     G a b at N = 1 N (scales as N^(2/3))                     N
``C_UNIT``       c = √(ab) at N = 1 N (scales as N^(1/3))                 m
``C11``–``C33``  Kalker coefficients C11, C22, C23, C33                   -
``MU``           friction coefficient                                     -
``SATURATE``     1.0: SHE saturation, 0.0: linear Kalker                  -
``TAU_UNIT``     creep-lag time at N = 1 N (scales as N^(1/3)); 0: no lag s
``PHI0``         spin creepage of the coned/crowned contact −sin γ / r    1/m
``A_UNIT``       semi-axis a at N = 1 N                                   m
``XI0``          steady longitudinal creepage offset of this contact      -
``ETA0C``        steady lateral creepage offset of this contact           -
``FX_MODE``      1.0: prescribed tangential force (``FX_SET``), 0.0: law  -
``FX_SET``       prescribed longitudinal force on the wheel               N
``TRANSIENT``    1.0: the law's inputs filtered by the exact-theory fit   -
``GAMMA``        contact angle γ of the contact frame (normal about +x)   rad
``DXI_DY``       ∂ξ/∂Δy of the contact geometry (−(dr/dy)/r + 1/R)        1/m
``DPHI_DY``      ∂φ0/∂Δy of the contact geometry                          1/m²
``DGAMMA_DY``    dγ/dy: the contact normal's rotation per Δy              rad/m
===============  =======================================================  ========

``XI0`` / ``ETA0C`` carry creepages that the rigid-body states of the pass do not produce
(e.g. the rolling-radius difference and angle of attack of a curving solution); they are 0
on tangent track. ``FX_MODE`` = 1 is the longitudinal condition ``force``: the longitudinal
creep force is the prescribed ``FX_SET`` (bounded by μN) whatever the creepage, which then
follows from the wheelset's spin freely (no creep damping of the spin).

``GAMMA`` is the rotation of the contact frame (:mod:`.contact_frame`): the forces of a contact
are (f_x, f_t, N) in that frame and :func:`contact_quantities` takes the wheel's and the rail's
motion projected on it (0: the vertical normal of a flat or centred contact).

``DXI_DY``, ``DPHI_DY``, ``DGAMMA_DY`` make the contact geometry follow the wheelset's lateral motion
(:func:`geometry_shift`, :func:`rotate_by`): Δy is the lateral displacement of the wheel's contact
point relative to the rail's, along the global y, from its value in the steady state. To first order
in Δy the rolling radius moves by (dr/dy) Δy (ξ += ``DXI_DY`` Δy), the spin creepage −sin γ / r
(− cos γ / R in a curve) with γ and r (φ += ``DPHI_DY`` Δy), and the contact normal turns by
Δγ = ``DGAMMA_DY`` Δy: the law's forces (f_t, N), which act along the turned frame, have in the
frame of ``GAMMA`` the components (f_t − N Δγ, N + f_t Δγ) — the gravitational stiffness of the
profiles. The penetration along the normal is unchanged to first order (the frame projection of
the lateral motion is in ``contact_quantities``). All 0: the geometry frozen at the operating point
(flat treads, tangent track without profiles).

``TRANSIENT`` = 1 is ``non_steady.model: exact_fit``: instead of lagging the law's output
(``TAU_UNIT``, then 0), the law's *inputs* are filtered, F = law(N_f, ξ_f, η_f, φ_f) with
N_f = H_N(p) N and ξ_f, η_f, φ_f = H_ξ(p) (ξ, η, φ), p = s a/V, a the current semi-axis, H the
rational fits of the exact transient theory (:data:`FIT`, from
``corrugation.contact.transient_exact_fit``): H(p) = d + Σ_i c_i/(1 + τ_i p), d = 1 − Σ c_i, each
term a first-order lag of relaxation time τ_i a/V (:func:`filter_time`) whose state x_i follows
ẋ_i = (u − x_i)/(τ_i a/V); :func:`filter_output` is u_f = d u + Σ c_i x_i. The normal force
itself (Hertz) and the traction bound's on/off follow the unfiltered N
(:func:`contact_forces_at`). Kernel (exact first-order-hold steps), reference ODE and
linearisation (states [contact][input N, ξ, η, φ][pole]) share these.
"""

from __future__ import annotations

import types

import numpy as np

from ..contact import transient_exact_fit
from ..contact.laws import scalar
from ..contact.laws.scalar import lag_time, linear_she_scalar, normal_force, pos_pow, select

HERTZ_C = 0
GAB_UNIT = 1
C_UNIT = 2
C11 = 3
C22 = 4
C23 = 5
C33 = 6
MU = 7
SATURATE = 8
TAU_UNIT = 9
PHI0 = 10
A_UNIT = 11
XI0 = 12
ETA0C = 13
FX_MODE = 14
FX_SET = 15
TRANSIENT = 16
GAMMA = 17
DXI_DY = 18
DPHI_DY = 19
DGAMMA_DY = 20
N_CONSTS = 21

#: filtered inputs of the law per contact (``TRANSIENT``): N, ξ, η, φ; which fit each uses
N_FILTERED = 4
FIT_LOAD = 0
FIT_CREEPAGE = 1
FIT_OF_INPUT = (FIT_LOAD, FIT_CREEPAGE, FIT_CREEPAGE, FIT_CREEPAGE)
N_POLES = len(transient_exact_fit.FIT["creepage"][0])
#: (2 fits: load, creepage; 2 rows: τ_i [-], c_i [-]; N_POLES) of ``transient_exact_fit.FIT``
FIT = np.array([transient_exact_fit.FIT["load"], transient_exact_fit.FIT["creepage"]], dtype=float)
if FIT.shape != (2, 2, 3):  # filter_output and the kernel are written for three poles
    raise ImportError(f"transient_exact_fit.FIT: expected 3 poles per input, got shape {FIT.shape}")

#: column names in order (for tables and checks)
CONTACT_FIELDS = (
    "hertz_c",
    "gab_unit",
    "c_unit",
    "c11",
    "c22",
    "c23",
    "c33",
    "mu",
    "saturate",
    "tau_unit",
    "phi0",
    "a_unit",
    "xi0",
    "eta0c",
    "fx_mode",
    "fx_set",
    "transient",
    "gamma",
    "dxi_dy",
    "dphi_dy",
    "dgamma_dy",
)


def contact_quantities(u_z, v_x, v_y, rail_z, rail_vy, rough, spin_rate, speed, xi0, eta0, phi0):
    """(δ, ξ, η, φ) of one contact: penetration δ = w_rail + r − u_z [m]; creepages
    ξ = v_x/V + ξ0, η = (v_y − ẇ_rail,y)/V + η0 [-]; spin φ = φ0 + ω_n/V [1/m].

    Every input is a component in the contact frame (``GAMMA``, :mod:`.contact_frame`): ``z`` the
    normal n, ``y`` the lateral tangent t (the global axes at γ = 0). u_z, v_x, v_y: wheel surface
    normal displacement [m] and material velocity perturbation along x and t [m/s]; rail_z,
    rail_vy: rail displacement along n [m] and velocity along t [m/s]; rough: roughness along n
    [m]; spin_rate: the perturbation ω_n of the wheel's angular velocity about n [rad/s]; speed V
    [m/s]; ξ0: the XI0 column; η0: lateral creepage offset (angle of attack of the steady state
    plus the ETA0C column); φ0: the PHI0 column. Offsets 0 give the affine (compliance) part."""
    return rail_z + rough - u_z, v_x / speed + xi0, (v_y - rail_vy) / speed + eta0, phi0 + spin_rate / speed


def geometry_shift(k, dy):
    """(Δξ, Δφ [1/m], Δγ [rad]) of one contact whose wheel has moved by Δy = ``dy`` [m] across its
    rail from the steady state (``DXI_DY``, ``DPHI_DY``, ``DGAMMA_DY``; module docstring)."""
    return k[DXI_DY] * dy, k[DPHI_DY] * dy, k[DGAMMA_DY] * dy


def rotate_by(ft, n, dgamma):
    """The law's (f_t, N) [N] of a contact whose normal has turned by Δγ [rad] about +x, as components
    in the frame of ``GAMMA`` (first order in Δγ): (f_t − N Δγ, N + f_t Δγ)."""
    return ft - n * dgamma, n + ft * dgamma


def contact_forces(k, delta, xi, eta, phi):
    """Steady (fx, fy, N, mz) [N, N, N, N·m] on the wheel of one contact with constants row ``k``."""
    n = normal_force(delta, k[HERTZ_C])
    fx, fy, mz = contact_forces_at(k, n, n, xi, eta, phi)
    return fx, fy, n, mz


def contact_forces_at(k, n, n_law, xi, eta, phi):
    """(fx, fy, mz) [N, N, N·m] of the creep law at normal force ``n_law`` (the filtered N_f of
    ``TRANSIENT``, else ``n``) and creepages ξ, η, φ; zero unless the normal force ``n`` > 0."""
    fx, fy, mz = linear_she_scalar(
        n_law, xi, eta, phi, k[GAB_UNIT], k[C_UNIT], k[C11], k[C22], k[C23], k[C33], k[MU], k[SATURATE] > 0.5
    )
    # prescribed longitudinal force (condition "force"), bounded by the adhesion limit μN
    bound = k[MU] * n
    fset = select(k[FX_SET] > bound, bound, select(k[FX_SET] < -bound, -bound, k[FX_SET]))
    on = n > 0.0
    fx = select(k[FX_MODE] > 0.5, select(on, fset, 0.0), fx)
    return select(on, fx, 0.0), select(on, fy, 0.0), select(on, mz, 0.0)


def contact_lag_time(k, normal_force_n):
    """Creep-lag time τ [s] of one contact at normal force N (0: no lag)."""
    return lag_time(normal_force_n, k[TAU_UNIT])


def filter_time(k, normal_force_n, tau_dimensionless, speed):
    """Relaxation time τ_i a/V [s] of one pole of the input filter (``TRANSIENT``), a the semi-axis
    at the normal force [N] (0 without contact); ``tau_dimensionless`` τ_i [-], speed V [m/s]."""
    return filter_time_of_root(k, pos_pow(normal_force_n, 1.0 / 3.0), tau_dimensionless, speed)


def filter_time_of_root(k, cube_root_n, tau_dimensionless, speed):
    """:func:`filter_time` from ∛N (0 without contact): a ∝ N^⅓, τ_i a/V = (τ_i a_unit/V) ∛N. The
    kernel forms ∛N once for all poles of a contact."""
    return tau_dimensionless * k[A_UNIT] / speed * cube_root_n


def filter_output(u, x0, x1, x2, c0, c1, c2):
    """u_f = (1 − Σ c_i) u + Σ c_i x_i of a three-pole input filter (``TRANSIENT``)."""
    return (1.0 - c0 - c1 - c2) * u + c0 * x0 + c1 * x1 + c2 * x2


_OWN = (
    "contact_quantities",
    "geometry_shift",
    "rotate_by",
    "contact_forces_at",
    "contact_forces",
    "contact_lag_time",
    "filter_time_of_root",
    "filter_time",
    "filter_output",
)


def laws_for(primitives: dict, wrap=None) -> types.SimpleNamespace:
    """This module's functions and the scalar laws bound to a back end's ``primitives``
    (see :func:`corrugation.contact.laws.scalar.instantiate`), each wrapped by ``wrap``."""
    base = scalar.instantiate(primitives, wrap)
    wrap = wrap or (lambda f: f)
    ns = {k: v for k, v in globals().items() if isinstance(v, int) and k.isupper()}
    ns.update(normal_force=base.normal_force, linear_she_scalar=base.linear_she_scalar, lag_time=base.lag_time)
    ns["select"] = wrap(primitives["select"])
    ns["pos_pow"] = wrap(primitives["pos_pow"])
    out = dict(vars(base))
    for name in _OWN:
        f = globals()[name]
        g = types.FunctionType(f.__code__, ns, f.__name__, f.__defaults__)
        g.__doc__, g.__qualname__, g.__module__ = f.__doc__, f.__qualname__, f.__module__
        ns[name] = out[name] = wrap(g)
    return types.SimpleNamespace(**out)
