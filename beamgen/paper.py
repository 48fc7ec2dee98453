"""Published numbers of Abassi, El Baroudi & Razafimahery (2016), for comparison only.

Table 1: "the first 24 coupled natural angular frequencies omega" of the validation case,
the paper's analytic values ("Present") and COMSOL's ("FEM", 585,039 DOF). Nothing in the
solver reads these; they are printed beside what beamgen computes.
"""

TABLE1_PRESENT = (4.90, 18.18, 20.26, 21.11, 24.68, 30.48, 31.59, 39.24, 44.68, 47.65, 50.20, 54.68,
                  56.10, 61.47, 61.90, 64.57, 67.29, 73.47, 79.63, 80.06, 85.67, 87.58, 91.33, 97.44)
TABLE1_FEM = (4.86, 17.91, 20.01, 20.86, 24.50, 30.20, 31.44, 38.91, 44.51, 47.31, 49.72, 54.02,
              55.33, 61.25, 61.36, 64.15, 66.72, 72.99, 79.21, 79.42, 85.41, 87.09, 90.85, 97.10)
