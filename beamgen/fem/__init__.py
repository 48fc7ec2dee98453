"""Finite-element reference of the beam and tank (scikit-fem): an independent check of the
analytic model with the same boundary conditions, pointwise velocity continuity and the
pressure jump across the beam."""
