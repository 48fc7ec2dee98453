"""The 3-D plate model (``--model plate``): a plate centred in a slip-walled tank, its force
density on the wetted rectangle expanded in a tensor basis, the tank's Green's function a
double series (beamgen.derive.plate_green)."""
