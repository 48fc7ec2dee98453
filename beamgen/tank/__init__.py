"""The coupled tank model: the paper's geometry with no slip on both faces of the beam and
every fluid wavenumber coupled through it.

operator (the Galerkin operator T(omega) = K + j omega G_b on the wetted segment, from the
generated kernel in generated/tank_green.py), beam (the clamped-free cantilever's compliance
per unit depth), model (the entire characteristic F that cancels T's poles), locate (contour
estimates of the zeros), solver (certified modes in a box).
"""
