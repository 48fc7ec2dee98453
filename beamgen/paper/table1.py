"""Published numbers of Abassi, El Baroudi & Razafimahery (2016), for comparison only.

Table 1: "the first 24 coupled natural angular frequencies omega" of the validation case,
the paper's analytic values ("Present") and COMSOL's ("FEM", 585,039 DOF). Nothing in the
solver reads these; they are printed beside what beamgen computes.
"""

TABLE1_PRESENT = (4.90, 18.18, 20.26, 21.11, 24.68, 30.48, 31.59, 39.24, 44.68, 47.65, 50.20, 54.68,
                  56.10, 61.47, 61.90, 64.57, 67.29, 73.47, 79.63, 80.06, 85.67, 87.58, 91.33, 97.44)
TABLE1_FEM = (4.86, 17.91, 20.01, 20.86, 24.50, 30.20, 31.44, 38.91, 44.51, 47.31, 49.72, 54.02,
              55.33, 61.25, 61.36, 64.15, 66.72, 72.99, 79.21, 79.42, 85.41, 87.09, 90.85, 97.10)

# The errata found in the paper's equations (docs/paper_review.md, "Errata of the paper"), each with the test
# that shows it.
ERRATA = (
    ("Units of the load", "sigma_xx (Pa) is used as a load per unit length; beamgen writes load_width * "
     "sigma_xx (default: the width); load_width = 1 m is the printed equation, 217x the coupling",
     "tests/test_errata.py"),
    ("The shear-free surface is not imposed", "Phi (25) comes from sigma_yy = 0 alone; sigma_xy(L) = 0 "
     "is left with a relative residual of 4.3e-2 at omega = 5j, n = 1", "tests/test_errata.py"),
    ("The beam at the centre", "x0 = L/2 decouples every odd n exactly and makes (38) divide by zero "
     "for even n", "tests/test_errata.py"),
    ("False zeros of det M", "the removable poles of (32) give det M zeros where D is not zero "
     "(Omega^4 = delta^4, lambda^4), and Upsilon = 0 gives poles", "tests/test_errata.py"),
    ("Velocity continuity only in the mean", "(36) is imposed as its integral (38), not pointwise",
     "tests/test_beam_derivation.py"),
    ("No jump across the beam", "the load is sigma_xx inside one smooth field; the two sides of the "
     "beam do not enter separately", "tests/test_errata.py"),
)
