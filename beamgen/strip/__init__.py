"""The strip model: Sader's hydrodynamic function of a thin blade (J. Appl. Phys. 84, 64,
1998) loading the wetted segment of a partly immersed cantilever in open fluid.

model (the frozen problem, its fixed points, continuation and order certificate, shapes),
hydrodynamic (Gamma), identify (fluid density and viscosity from measured resonances).
"""
