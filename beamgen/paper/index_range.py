"""Which wavenumber indices n can hold a root of the tank model in the search region.

The fluid of index n (beta = n pi/L) has two kinds of root below |omega| ~ nu beta^2; both
follow from the fluid factor of an index that puts no load on the beam (cos(beta x0) = 0),
where D(omega; n) is the in-vacuo determinant times that factor.

Write r = q/beta = sqrt(1 - w), omega = j nu beta^2 w, h = beta H, t = beta a (tip height
above the bottom) and D = beta d = h - t (d the immersion). From psi and phi of (14)-(17),
no slip (B.2), Phi of (25) and the mean of vx(x0, y) over the wetted segment (36)-(38),
den(Phi) times that mean is, up to a factor free of omega,

    g(r) = [(1 + r^2) sinh h - 2 r sinh(r h)] [(sinh(r h) - sinh(r t))/r - sinh h + sinh t]
         + [2 cosh(r h) - (1 + r^2) cosh h] [cosh(r h) - cosh(r t) - cosh h + cosh t]

(tests/test_index_range.py checks this against the generated M9[8, 8]). Keeping only the
exponentials that dominate when t is large (the fields live in a layer of depth 1/beta
under the free surface), g = e^{(1+r)h} (r - 1) B(r)/(4 r) with

    B(r) = -(r - 1)^2 - 2 r e^{-D} + (1 + r^2) e^{-r D}.

In |w| < 0.98, B has no zeros but r = 1 (omega = 0, a double zero of g) and, for D >= 2,
one real r < 1 (studies/default_index_range.py counts them for D from 0.5 to 1000): the *surface
root*, a purely damped mode with decay rate s = nu beta^2 (1 - r^2) ~ 4 nu beta^2 D e^{-D}
for large D. In this limit every other root lies at |omega| >= 0.98 nu beta^2 (the *regular*
roots).

A loaded index (cos(beta x0) != 0) adds the beam's coupling,
D(omega; n) = sin(beta x0) X + cos(beta x0) Y. Its surface root moves with c = cot(beta x0):
measured, below the unloaded one for c < 0 and above it for c > 0 (docs/certification.md, n_max).

Hence the default range (solver.default_n_max): n up to the largest n with
0.4 nu beta_n^2 <= R (the regular roots, a factor 2.4 to spare), and up to the largest n
whose unloaded surface root is at least half the side s0 of the excluded corner around
omega = 0 (below that, the unloaded root and the c < 0 roots are inside the corner). Roots
of loaded indices with c > 0, and the in-vacuo roots that every loaded index repeats
shifted by about K c, are not bounded by this. The solver therefore counts every loaded
index beyond the range up to tail_end (solver.search_tail), and beyond that the
near_node_indices, where by the measured moves such a root could still fall in the region,
up to ten times tail_end; what lies beyond rests on those measurements alone.
"""

from __future__ import annotations

import math

import mpmath

from ..parameters import TankParameters

REGULAR_FRACTION = 0.4  # of nu beta_n^2, below which regular roots are not expected (above;
# studies/default_index_range.py)
INDEX_CAP = 400  # no default range goes beyond this index; the tail is counted up to it at least
# (studies/tail_count.py checks the count against searching index by index up to it)
TAIL_CAP = 20_000  # nor the tail beyond this one


def _beta(parameters: TankParameters, n: int) -> float:
    return n * math.pi / parameters.tank_width  # (17)


def unloaded(parameters: TankParameters, n: int) -> bool:
    """Index n puts no load on the beam: cos(beta_n x0) = 0, the beam on a node line of it,
    to the rounding of beta_n x0 (which grows with it: 1e-12 per radian)."""
    phase = _beta(parameters, n) * parameters.position
    return abs(math.cos(phase)) <= 1e-12 * max(1.0, phase)


def regular_n_max(parameters: TankParameters, radius: float) -> int:
    """Largest n with REGULAR_FRACTION nu beta_n^2 <= radius (at least 1, at most INDEX_CAP)."""
    nu = parameters.kinematic_viscosity
    n = math.floor(parameters.tank_width / math.pi * math.sqrt(radius / (REGULAR_FRACTION * nu)))
    return max(1, min(n, INDEX_CAP))


def fluid_factor(r: mpmath.mpc, h: mpmath.mpf, t: mpmath.mpf) -> mpmath.mpc:
    """g(r) of the module docstring: den(Phi) times the mean of vx over the wetted segment
    for an unloaded index, (14)-(17), (25), (36)-(38), up to a factor free of omega.

    Multiplied out, with the products of equal growth combined exactly (cosh^2 - sinh^2 = 1,
    cosh h cosh t - sinh h sinh t = cosh D), so that no two terms of size e^{2h} cancel:
    what is left to cancellation is the e^{(1+r)h} group, whose sum is of order (1 - r)^3."""
    sh, ch = mpmath.sinh, mpmath.cosh
    D = h - t
    return ((3 + r**2) - (1 + r**2) * ch(D) - 2 * ch(r * D)
            + (1 + r**2) * (ch(h) * ch(r * t) - sh(h) * sh(r * t) / r)
            + 2 * (ch(r * h) * ch(t) - r * sh(r * h) * sh(t))
            + ((1 + r**2) / r + 2 * r) * sh(h) * sh(r * h) - (3 + r**2) * ch(h) * ch(r * h))


def asymptotic_surface_rate(parameters: TankParameters, n: int) -> float:
    """4 nu beta^2 D e^{-D}: the surface root's decay rate (1/s) for large D = beta d."""
    nu = parameters.kinematic_viscosity
    beta = _beta(parameters, n)
    D = beta * parameters.immersion
    return 4 * nu * beta**2 * D * math.exp(-D)


SCAN_POINTS = 12  # log-spaced samples of g/w^2 per index, at which sign changes are sought
W_TOP = 0.98  # B has no zero but the surface root in 0 < w < W_TOP (module docstring)


def surface_rates(parameters: TankParameters, n: int, low: float, high: float) -> list[float]:
    """Decay rates s (1/s) in [low, high] of index n's surface roots, omega = j s: the zeros
    of g(sqrt(1 - w))/w^2 for real w = s/(nu beta^2) in (0, W_TOP), located by sign changes
    on a log-spaced grid and refined in its bracket (Illinois) in mpmath."""
    nu = parameters.kinematic_viscosity
    beta = _beta(parameters, n)
    w_low, w_high = low / (nu * beta**2), min(high / (nu * beta**2), W_TOP)
    if not 0 < w_low < w_high:
        return []
    h = beta * parameters.tank_depth
    t = beta * (parameters.tank_depth - parameters.immersion)
    # near its root g is about e^{(1+r)h} e^{-D} (1 - r)^2, (1 - r) ~ w/2, from terms of e^{(1+r)h}
    lost = beta * parameters.immersion + 3 * math.log(2 / w_low)
    with mpmath.workdps(30 + int(lost / math.log(10))):
        def reduced(w):
            r = mpmath.sqrt(1 - w)
            return fluid_factor(r, h, t) / (w**2 * mpmath.exp((1 + r) * h))  # of order e^{-D}

        grid = [mpmath.mpf(w_low) * (w_high / w_low) ** (k / (SCAN_POINTS - 1)) for k in range(SCAN_POINTS)]
        values = [reduced(w) for w in grid]
        rates = []
        for a, b, fa, fb in zip(grid, grid[1:], values, values[1:]):
            if mpmath.sign(fa) * mpmath.sign(fb) < 0:
                w = mpmath.findroot(reduced, (a, b), solver="illinois", verify=False)
                if not a <= w <= b:
                    raise ArithmeticError(f"surface root of n = {n} left its bracket [{a}, {b}]")
                rates.append(float(nu * beta**2 * w))
        return rates


def surface_n_max(parameters: TankParameters, low: float, high: float) -> int:
    """Largest n <= INDEX_CAP with an (unloaded) surface root in [low, high] (0 if none).
    Indices whose asymptotic rate is below low/10 and falling (D > 3) end the scan."""
    last = 0
    for n in range(1, INDEX_CAP + 1):
        if asymptotic_surface_rate(parameters, n) < low / 10 and _beta(parameters, n) * parameters.immersion > 3:
            break
        if surface_rates(parameters, n, low, high):
            last = n
    return last


def centred(parameters: TankParameters) -> bool:
    """The beam at x0 = L/2: every index is unloaded (odd n) or has cot(beta_n x0) infinite."""
    return abs(parameters.position - parameters.tank_width / 2) <= 1e-12 * parameters.tank_width


# Of nu beta^2: the tail is counted at least up to the largest n with LOADED_FRACTION
# nu beta_n^2 <= R. A loaded index's purely damped root has |omega| >= 0.0405 nu beta^2 for
# 1 <= c <= 100 in every case measured (n = 10..100, immersed 3, 6, 10.2 and 18 mm;
# `studies/near_node_slopes.py`); 0.02 leaves 2 to spare. Smaller c is left to the near-node
# indices below.
LOADED_FRACTION = 0.02


def tail_end(parameters: TankParameters, radius: float) -> int:
    """The last index of the counted tail (solver.search_tail): INDEX_CAP, or the largest n
    with LOADED_FRACTION nu beta_n^2 <= R where that is larger (at most TAIL_CAP)."""
    nu = parameters.kinematic_viscosity
    n = math.floor(parameters.tank_width / math.pi * math.sqrt(radius / (LOADED_FRACTION * nu)))
    return max(INDEX_CAP, min(n, TAIL_CAP))


def index_range_basis(parameters: TankParameters, given: bool) -> str:
    """What the completeness of the searched indices rests on (the certificate's
    ``index_range``): "none" in vacuo (no index); "given" for a user's n_max (indices
    beyond it are not searched); otherwise every loaded index to tail_end is counted
    (solver.search_tail), and beyond it "counted+evidence" with the beam at the centre
    (each index is unloaded, root-free by the fluid factor above, or has cot(beta_n x0)
    infinite, root-free in every case searched) or "counted+margin" off centre (the near-node
    indices are counted to 10 tail_end; LOADED_FRACTION and the criterion that picks them
    are margins over measured moves, not bounds)."""
    if parameters.immersion == 0:
        return "none"
    if given:
        return "given"
    if centred(parameters):
        return "counted+evidence"
    return "counted+margin"


# |c| nu beta^2 / R below which a loaded index may hold a root (docs/certification.md, n_max). The smallest
# measured |omega|/(c nu beta^2) of such a root is 0.035 (n = 20, immersed 3 mm, c = 0.5;
# `studies/near_node_slopes.py`), so the factor needs to be above 29; 60 leaves 2.1 to spare.
# (It was 10, which missed the root 32.67j of n = 30, c = 0.19, in a region of reach
# 35 rad/s: 0.077 of c nu beta^2.)
NEAR_NODE_FACTOR = 60.0


def near_node_indices(parameters: TankParameters, radius: float, start: int, stop: int) -> list[int]:
    """Loaded indices n in (start, stop] whose node line passes close to the beam,
    |cot(beta_n x0)| <= NEAR_NODE_FACTOR R/(nu beta_n^2): where the measured moves of a
    loaded index's roots with c = cot(beta_n x0) (0.035-3.4 c nu beta^2 for the surface root,
    K c with K >= nu beta^2/10 for the in-vacuo roots) could bring one into |omega| <= R."""
    nu = parameters.kinematic_viscosity
    found = []
    for n in range(start + 1, stop + 1):
        if unloaded(parameters, n):
            continue  # its roots are the surface root and in-vacuo copies
        beta = _beta(parameters, n)
        bound = NEAR_NODE_FACTOR * radius / (nu * beta**2)
        if abs(math.cos(beta * parameters.position)) <= bound * abs(math.sin(beta * parameters.position)):
            found.append(n)  # |cot| <= bound, written without dividing by sin
    return found
