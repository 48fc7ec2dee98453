"""Symbolic derivations (SymPy). Imported only by regeneration and by the tests.

The runtime (`beamgen.solve`, the CLI's solving commands) never imports this package.
"""
