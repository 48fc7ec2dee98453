"""The 3-D FEM's values for the paper's beam in the cube tank (tank_length = tank_width), the
reference the plate model is set beside (`beamgen reproduce --model plate`, studies/plate.py).
They come from beamgen's own FEM (`--model fem3d`), as docs/three_d.md reports them
(`python studies/three_d.py cube`)."""

from __future__ import annotations

# beam modes 1-2 on the finest mesh: order 4, 12 elements across, 5 grading levels (rad/s)
BEAM_MODES = (295.050 + 60.259j, 3249.514 + 121.040j)
# the 6 slowest fluid modes' decay rates (1/s), omega = j s, per symmetry class, at orders 2, 3 and 4
# (8 elements across, 4 grading levels)
FLUID_MODES = {"beam": ((3.82946,), (3.82434,), (3.82354,)),
               "odd_z": ((5.16654, 5.84670), (5.16416, 5.84075), (5.16406, 5.83983)),
               "odd_x": ((9.34313,), (9.33380,), (9.33363,)),
               "odd_xz": ((3.73962, 10.13661), (3.73643, 10.13060), (3.73612, 10.13033))}
# a box of decay rates (1/s) about each class's modes above, holding no other of the class
FLUID_BOXES = {"beam": (3.0, 7.0), "odd_z": (3.0, 7.0), "odd_x": (8.5, 10.0), "odd_xz": (3.0, 11.0)}

__all__ = ["BEAM_MODES", "FLUID_BOXES", "FLUID_MODES"]
