"""The coupled time-domain pass: wheelset ⇄ contact ⇄ track, its steady state and linearisation.

=================  ==============================================================
``params``         frozen SI parameters of a pass (vehicle, operating point, settings)
``assembly``       the coupled system: diagonalised wheelset, track modes, contact parts
``contact_law``    the per-contact constant columns, contact quantities and forces,
                   written once for the kernel, the steady state and the linearisation
``discretise``     exact per-mode step propagators (first-order hold)
``checks``         does the time step resolve the model (contact resonance, modes)?
``steady``         steady state with the track frozen at one position
``kernel``         compiled (numba) pieces of the kernel: contact law step, small solve
``kernel_multi``   the stepping kernel (numba): W ≥ 1 wheelsets, shared track, frames
``kernel_track``   the kernel's track sweep: complex modes in real arrays, tabulated
                   step compliances, one rail's coefficients on a symmetric track
``vehicle_system`` several wheelsets on one track, their offsets, bogie frames
``run``            one pass of one wheelset: steady start, kernel chunks → ``PassResult``
``run_multi``      a pass of several wheelsets: joint steady state, merged results
``result``         ``PassResult``, ``PassInfo``, ``WheelsetGeometry``, observer protocol
``reference``      the same equations as one ODE for ``solve_ivp`` (test reference)
``linearise``      casadi Jacobian at the steady state, eigenvalues, participation
``stability``      the eigenvalue table of a linearised pass, unstable flags, files
``plots``          figures of a pass and of a linearised pass
=================  ==============================================================

Physics only: nothing here imports ``corrugation.io``, ``corrugation.cli`` or the study
layer ``corrugation.study`` (checked by ``tests/test_architecture.py``).
"""
