"""Every symbol of the derivations, defined once with one set of assumptions.

Names of the physical parameters are those of the CLI/TOML contract (SI units).
"""

from __future__ import annotations

import sympy as sp

# Parameters of the tank model, in the order of the generated functions' signatures.
E = sp.Symbol("E", positive=True)  # Young's modulus (Pa)
rho_beam = sp.Symbol("rho_beam", positive=True)  # beam density (kg/m^3)
width = sp.Symbol("width", positive=True)  # beam width (m)
thickness = sp.Symbol("thickness", positive=True)  # beam thickness (m)
length = sp.Symbol("length", positive=True)  # clamp to free tip (m)
rho_fluid = sp.Symbol("rho_fluid", positive=True)  # fluid density (kg/m^3)
viscosity = sp.Symbol("viscosity", positive=True)  # dynamic viscosity eta (Pa s)
immersion = sp.Symbol("immersion", positive=True)  # submerged length from the tip (m)
tank_width = sp.Symbol("tank_width", positive=True)  # L of the paper (m)
tank_depth = sp.Symbol("tank_depth", positive=True)  # fluid depth (m)
position = sp.Symbol("position", positive=True)  # x0, beam axis in the tank (m)
# Length that turns the stress sigma_xx into a load per unit length (m); see the
# "Units of the load" erratum: width for a dimensionally consistent model, 1 m for the
# paper's equation (31) taken literally.
load_width = sp.Symbol("load_width", positive=True)

TANK_PARAMETERS = (
    E, rho_beam, width, thickness, length, rho_fluid, viscosity,
    immersion, tank_width, tank_depth, position, load_width,
)

# Independent variables.
omega = sp.Symbol("omega")  # complex angular frequency, time factor exp(+j omega t)
n = sp.Symbol("n", integer=True, positive=True)  # fluid wavenumber index, beta = n pi / L
x = sp.Symbol("x", real=True)
y = sp.Symbol("y", real=True)

# Derived parameters, kept as symbols so that the derivation's rational coefficients stay
# small; the generated code assigns them from DERIVED below before anything else.
beta = sp.Symbol("beta", positive=True)  # fluid wavenumber n pi / L, (17)
nu = sp.Symbol("nu", positive=True)  # kinematic viscosity eta/rho
EI = sp.Symbol("EI", positive=True)  # flexural rigidity E*width*thickness^3/12
mass = sp.Symbol("mass", positive=True)  # rho_s S, mass per unit length

DERIVED = {
    beta: n * sp.pi / tank_width,
    nu: viscosity / rho_fluid,
    EI: E * width * thickness**3 / 12,
    mass: rho_beam * width * thickness,
}

# Branch-carrying auxiliaries: the generated code computes them from omega.
Omega = sp.Symbol("Omega")  # flexural wavenumber, Omega**4 = rho_beam S omega**2/(E I)  (34)
q = sp.Symbol("q")  # q**2 = beta**2 + j omega/nu, so the paper's delta = j q       (17)
delta = sp.Symbol("delta")  # the paper's delta, delta**2 = alpha**2 - beta**2       (17)

# Fluid amplitudes of (14)-(15) and beam coefficients of (32)-(33).
A, B, C, D = sp.symbols("A B C D")
Phi_ = sp.Symbol("Phi")  # stands for Phi (25) until it is substituted
X1 = sp.symbols("A1 B1 C1 D1")
X2 = sp.symbols("A2 B2 C2 D2")

# Derivatives of the branch-carrying auxiliaries, valid on any branch:
# d(Omega)/d(omega) = Omega/(2 omega) from Omega**4 = mass omega**2/EI, and
# d(q)/d(omega) = j/(2 nu q) from q**2 = beta**2 + j omega/nu.
dOmega = sp.Symbol("dOmega")
dq = sp.Symbol("dq")

# The strip model (a beam in open fluid, Sader 1998): its hydrodynamic function in the
# exp(+j omega t) convention, hydro = conj(Gamma_Sader) at real omega, given as two real
# inputs, and the wet segment's wavenumber ratio (principal fourth root, Re(r^4) > 0 since
# Re(Gamma) > 0): K_wet = wet_ratio * Omega.
hydro_re = sp.Symbol("hydro_re", real=True)
hydro_im = sp.Symbol("hydro_im", real=True)
wet_ratio = sp.Symbol("wet_ratio")

STRIP_PARAMETERS = (E, rho_beam, width, thickness, length, rho_fluid, immersion, hydro_re, hydro_im)

STRIP_DERIVED = {
    EI: E * width * thickness**3 / 12,
    mass: rho_beam * width * thickness,
    # (pi/4) rho b^2 Gamma per unit length adds to the mass per unit length (Sader 1998, Eq. 9)
    wet_ratio: (1 + sp.pi / 4 * rho_fluid * width**2 * (hydro_re + sp.I * hydro_im) / mass) ** sp.Rational(1, 4),
}
