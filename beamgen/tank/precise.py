"""The coupled model's T(omega) again, in high precision: an independent check of a root.

beamgen.tank.operator evaluates T in double precision through the fast path of
beamgen.tank.product (a node's mirror image by a division, the nodes near the ends by Taylor
moments) and batched linear algebra. Here every omega-dependent part of T is computed again
in ball arithmetic (Arb, through python-flint) at ``digits`` digits, the coefficients of each
index from the generated ball twin (generated/tank_green_arb.py, balls that hold the exact
coefficients), and a 4 x 4 solve per index:

- the direct terms: sum_n c_n exp(-q_n r) at the correlation's nodes, against the correlation,
  and the free-space shapes' coefficients against their integrals;
- the reflections: the moments int phi_i exp(-q (y - tip)) and int phi_i exp(-q (H - y)) by
  the end rule, then E^T diag(row) M^-1 S E per index;
- the beam: j omega G_b's modal weights.

Each exp(-q d) at a node within TAYLOR_REACH/max|q| of an end of its segment comes from its
Taylor polynomial about that end, with a ball for the remainder, summed against the rule's
weights once per operator (:class:`_Expansion`); every other node has an exponential of its
own. An exponential below 10**-(working digits) (Re(q) d beyond ``negligible``) is not
computed: it enters as a ball about 0 of radius exp(-Re(q) d0) >= |exp(-q d)|, d0 <= d the
cut, and so does a bottom reflection's row when exp(-q tip) is that small. In the paper's case
four fifths of the correlation's nodes and three fifths of the end rule's are expanded.

The omega-free parts (the steady blocks, the free-space shapes' and the surface images'
integrals, the basis' moments of exp(-beta y), the rules' nodes and weights, the beam's
shapes) are the operator's, taken as exact: this checks the evaluation of the discretised
problem, not the discretisation (beamgen.tank.accuracy estimates that). Each entry of T comes
as a ball that holds the exact value of that evaluation; the residual of a root is
sigma_min/sigma_max of T there.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable
from dataclasses import dataclass

import mpmath
import numpy as np
from flint import acb, acb_mat, arb, ctx

from ..generated_modules import load
from .operator import SIDES, Operator

# Arb's working precision above ``digits``, tried in turn until every ball of T is narrower than
# 10**-digits of max |T_ij|: the sums of a mode near the imaginary axis cancel about ten digits
GUARD_DIGITS = (12, 30, 60)

# What a verified residual needs: T's balls within 10**-20 of max |T_ij| resolve sigma_min/sigma_max
# down to about 1e-20 (:func:`singular_ratio`), four orders below the ratio a double-precision
# root leaves (1e-17 to 1e-12 on Table 1's modes) and twelve below beamgen.tank.certificate's
# SINGULAR. At 20 digits a mode of the paper's case takes 0.028 s, at 30 digits 0.046 s.
VERIFY_DIGITS = 20


class PrecisionLost(ArithmeticError):
    """An entry of T came out as a ball wider than ``digits`` allow."""


def _balls(values: np.ndarray) -> acb_mat:
    """A 2-d array of doubles as a matrix of exact balls (every double is representable)."""
    if values.size == 0:
        return acb_mat(*values.shape)
    if np.iscomplexobj(values):
        return acb_mat([[acb(float(z.real), float(z.imag)) for z in row] for row in values])
    return acb_mat([[acb(float(x)) for x in row] for row in values])


@dataclass(frozen=True)
class _Exact:
    """An operator's omega-free parts as exact balls, made once per operator: every double is
    a ball of radius 0, valid at any working precision."""

    parts: dict
    distances: dict  # "r", "from_tip", "from_top": the doubles
    weights: dict  # per family of distances: the matrices its exponentials are applied to (nodes by rows)
    splits: dict  # (family, reach, precision, digits): its _Split, made on first use
    tip: arb
    end_basis_sums: list  # sum_j |end_basis_ij| per function i: a bound on each moment (|exp| <= 1)
    free: dict
    fixed: dict  # per block: the steady block plus the surface image
    beta_moments: dict  # per block: per index, the two rows of moments of exp(-beta y), exp(-beta (H - y))
    beam_shapes: acb_mat
    beam_frequencies: list
    modal_mass: arb
    rest: dict  # per block of the rest (beamgen.tank.rest): its constant, first- and second-order parts
    rest_integrals: tuple  # the rest's nodes' integrals: per side (nodes, size^2), and their moments' rows

    @classmethod
    def of(cls, operator: Operator) -> _Exact:
        kept = _EXACT.get(operator)
        if kept is None:
            parts = operator.parts()
            end_rule = {"basis": np.asarray(parts["end_basis"]).T}
            kept = cls(parts, {k: np.asarray(parts[k], dtype=float) for k in ("r", "from_tip", "from_top")},
                       {"r": dict(parts["correlation"]), "from_tip": end_rule, "from_top": end_rule}, {},
                       arb(float(parts["tip"])),
                       [arb(float(s)) for s in np.abs(parts["end_basis"]).sum(axis=1) * (1 + 1e-12)],
                       {key: _balls(value) for key, value in parts["free"].items()},
                       {block: _balls(parts["steady"][block] + parts["image"][block]) for block in parts["indices"]},
                       {block: [[[acb(float(x)) for x in row] for row in moments[k]] for k in range(len(moments))]
                        for block, moments in parts["beta_moments"].items()},
                       _balls(parts["beam_shapes"]), [arb(float(w)) for w in parts["beam_frequencies"]],
                       arb(float(parts["modal_mass"])), *_rest_balls(operator))
            _EXACT[operator] = kept
        return kept


_EXACT: weakref.WeakKeyDictionary[Operator, _Exact] = weakref.WeakKeyDictionary()


def _rest_balls(operator: Operator) -> tuple[dict, tuple]:
    """The rest's omega-free parts as exact balls (_Exact.rest, rest_integrals)."""
    rest = operator.rest
    free, moments = rest.integrals
    return ({kind: tuple(_balls(part[kind]) for part in (rest.constant, rest.first, rest.second))
             for kind in rest.kinds},
            ({side: _balls(v) for side, v in free.items()}, _moment_rows(moments)))


def _moment_rows(moments: np.ndarray) -> list:
    """Per wavevector, its rows of moments (2, size) as exact balls."""
    return [[[acb(float(x)) for x in row] for row in moments[i]] for i in range(len(moments))]


def _small(bound: arb) -> acb:
    """A complex ball about 0 that holds every z with |z| <= ``bound``."""
    radius = arb(0, bound.upper())
    return acb(radius, radius)


def _negligible(working_digits: int) -> float:
    """Re(q) d beyond which exp(-q d) is below 10**-working_digits: left to a ball (:func:`_decays`)."""
    return working_digits * math.log(10)


def _decays(q: list[acb], distances: tuple[np.ndarray, list], negligible: float) -> acb_mat:
    """exp(-q_n d_k), index by row and distance by column; where Re(q_n) d_k > ``negligible``,
    the ball about 0 of radius exp(-Re(q_n) cut) (|exp(-q d)| = exp(-Re(q) d) falls with d)."""
    values, balls = distances
    rows = []
    for qn in q:
        real, rate = float(qn.real.mid()), -qn
        cut = negligible / real if real > 0 else math.inf
        tiny = _small((-qn.real * arb(cut)).exp()) if math.isfinite(cut) else None
        rows.append([(rate * b).exp() if d <= cut else tiny for d, b in zip(values, balls)])
    return acb_mat(rows)


# The nodes within TAYLOR_REACH / max|q_n| of either end of their segment (the product rules
# grade towards both ends: in the paper's case 80% of the correlation's and 60% of the end
# rule's nodes) take exp(-q d) from its Taylor polynomial, summed against the rule's weights
# once per operator, so that only the others need an exponential of their own.
TAYLOR_REACH = 0.25


def _taylor_terms(reach: float, working_digits: int) -> int:
    """The smallest M > reach - 1 with reach**M/M! (M + 1)/(M + 1 - reach) <= 10**-working_digits:
    the bound :func:`_remainder` gives on the Taylor polynomial's error for |x| <= reach."""
    terms = max(1, math.floor(reach))
    while (terms * math.log(reach) - math.lgamma(terms + 1) + math.log((terms + 1) / (terms + 1 - reach))
           > -working_digits * math.log(10)):
        terms += 1
    return terms


def _remainder(reach: arb, terms: int) -> arb:
    """A bound on |exp(x) - sum_{m < terms} x**m/m!| for |x| <= reach < terms + 1: the tail
    sum_{m >= terms} reach**m/m!, at most reach**terms/terms! times a geometric series."""
    return reach ** terms / arb(terms).fac() * (terms + 1) / (terms + 1 - reach)


@dataclass(frozen=True)
class _Split:
    """One family of node distances d_k (in [0, span]) split for :class:`_Expansion`: ``near``
    (d <= reach, expanded about 0), ``mirrored`` (span - d <= reach, expanded about span) and
    ``far``; per weight matrix L (nodes by columns), sum_k d_k**m/m! L_k, the same of
    (span - d_k), and L's far rows, as balls."""

    reach: float
    span: float
    terms: int
    far: tuple[np.ndarray, list]
    weights: dict  # name: (near moments (terms, columns), mirrored moments, far rows (far, columns))

    @classmethod
    def of(cls, distances: np.ndarray, weights: dict, reach: float, terms: int) -> _Split:
        span = float(distances.max())
        near = distances <= reach
        mirrored = ~near & (span - distances <= reach)
        far = ~near & ~mirrored

        def powers(values: list) -> acb_mat:  # (terms, nodes): d**m/m!
            columns = []
            for d in values:
                column, v = [], acb(1)
                for m in range(terms):
                    column.append(v)
                    v = v * d / (m + 1)
                columns.append(column)
            return acb_mat(terms, len(values), [columns[k][m] for m in range(terms) for k in range(len(values))])

        p_near = powers([arb(float(d)) for d in distances[near]])
        p_mirrored = powers([arb(span) - arb(float(d)) for d in distances[mirrored]])
        moments = {name: (p_near * _balls(w[near]), p_mirrored * _balls(w[mirrored]), _balls(w[far]))
                   for name, w in weights.items()}
        return cls(reach, span, terms, (distances[far], [arb(float(d)) for d in distances[far]]), moments)


def _powers(first: acb, ratio: acb, terms: int) -> list:
    """first, first ratio, ..., first ratio**(terms - 1)."""
    out = [first]
    for _ in range(1, terms):
        out.append(out[-1] * ratio)
    return out


class _Expansion:
    """exp(-q_n d_k) for one list of q over one :class:`_Split`, never formed whole: applied to
    the split's weights. Near 0 it is sum_m (-q_n)**m d**m/m!, near the span exp(-q_n span)
    sum_m q_n**m (span - d)**m/m!, each with its remainder (:func:`_remainder`, |q_n| reach
    at most TAYLOR_REACH) as a ball on the m = 0 term; elsewhere the exponentials of
    :func:`_decays`, cut at ``negligible`` as there."""

    def __init__(self, split: _Split, q: list[acb], negligible: float) -> None:
        self.split = split
        near, mirrored = [], []
        for qn in q:
            error = _remainder(qn.abs_upper() * arb(split.reach), split.terms)
            row = _powers(acb(1), -qn, split.terms)
            near.append([row[0] + _small(error), *row[1:]])
            if float(qn.real.mid()) * (split.span - split.reach) > negligible:  # all below the cut
                bound = (-qn.real * (arb(split.span) - arb(split.reach))).exp()
                mirrored.append([_small(bound)] + [acb(0)] * (split.terms - 1))
                continue
            at_span = (-qn * arb(split.span)).exp()
            row = _powers(at_span, qn, split.terms)
            mirrored.append([row[0] + _small(at_span.abs_upper() * error), *row[1:]])
        self.near, self.mirrored = acb_mat(near), acb_mat(mirrored)
        self.far = _decays(q, split.far, negligible) if split.far[0].size else acb_mat(len(q), 0)

    def times(self, name: str, left: acb_mat | None = None) -> acb_mat:
        """left X L, X_nk = exp(-q_n d_k), L the split's weights ``name``; left None: X L."""
        near, mirrored, far = self.split.weights[name]
        if left is None:
            return self.near * near + self.mirrored * mirrored + self.far * far
        return (left * self.near) * near + (left * self.mirrored) * mirrored + (left * self.far) * far


def _expansion(exact: _Exact, family: str, q: list[acb], digits: int, guard: int) -> _Expansion:
    """:class:`_Expansion` of the distances ``family`` at digits + guard // 2 digits, its cut
    and its remainders at the full working precision's. Half the guard digits serve: the sums
    that cancel are the coefficients' and the 4 x 4 solves', not these; the bound on T's balls
    checks it. The reach is TAYLOR_REACH / max|q_n| rounded down to a power of 4, so that
    nearby omegas (and the series' indices and the rest's nodes) share the split (made once per
    operator, reach and precision)."""
    largest = max(float(qn.abs_upper()) for qn in q)
    reach = 4.0 ** math.floor(math.log(TAYLOR_REACH / largest, 4))
    with ctx.workdps(digits + guard // 2):
        key = (family, reach, ctx.prec, digits + guard)
        split = exact.splits.get(key)
        if split is None:
            split = exact.splits[key] = _Split.of(exact.distances[family], exact.weights[family], reach,
                                                   _taylor_terms(TAYLOR_REACH, digits + guard))
        return _Expansion(split, q, _negligible(digits + guard))


def guarded(evaluate: Callable[[int], acb_mat]) -> acb_mat:
    """``evaluate(guard)`` at each of GUARD_DIGITS in turn: the first whose balls are narrow
    enough (PrecisionLost if none)."""
    for guard in GUARD_DIGITS:
        try:
            return evaluate(guard)
        except PrecisionLost as lost:
            error = lost
    raise error


def check_narrow(T: acb_mat, omega: complex, digits: int, guard: int) -> None:
    """PrecisionLost unless every ball of T is narrower than 10**-digits of max |T_ij|."""
    entries = T.entries()
    largest = max(abs(e).mid() for e in entries)
    widest = max(max(e.real.rad(), e.imag.rad()) for e in entries)
    if widest > largest * arb(10) ** -digits:
        raise PrecisionLost(f"T at omega = {omega}: a ball of radius {float(widest):.3g} against "
                            f"max |T_ij| = {float(largest):.3g} at {digits + guard} digits")


def matrix(operator: Operator, omega: complex, digits: int = VERIFY_DIGITS) -> acb_mat:
    """T(omega) as balls at ``digits`` digits, components (x, y) as in Operator.matrix: each
    ball narrower than 10**-digits of max |T_ij| (PrecisionLost if no GUARD_DIGITS gives it)."""
    return guarded(lambda guard: _matrix(operator, omega, digits, guard))


def exponential_sum(exact: _Exact, q: list[acb], stokes: dict[str, acb_mat], moments: list,
                    reflections: list[acb_mat], digits: int, guard: int) -> acb_mat:
    """The Galerkin matrix of the terms in exp(-q_k ...) summed over the indices k: the Stokes
    terms c_k exp(-q_k |y - s|) against the correlation of each side (``stokes``: side -> the
    row of c_k), and the reflections E_k^T Q_k E_k (``reflections``: Q_k, 4 x 4), E_k the
    moments of exp(-beta y), exp(-beta (H - y)) (``moments``: per k its two rows, free of
    omega), exp(-q y) and exp(-q (H - y)) by the end rule. Within Arb's working precision."""
    size = exact.beam_shapes.nrows()
    negligible = _negligible(digits + guard)
    decays = _expansion(exact, "r", q, digits, guard)  # exp(-q_n r_k), applied to both sides' rows
    entries = sum((decays.times(side, c) for side, c in stokes.items()), acb_mat(1, size * size))
    value = acb_mat(size, size, entries.entries())
    # the end rule's moments of exp(-q (y - tip)) for the indices whose bottom reflection
    # exp(-q tip) is not negligible, and of exp(-q (H - y)) for all, all indices at once
    tip = float(exact.parts["tip"])
    bottoms = [(-qn * exact.tip).exp() for qn in q]
    felt = [k for k, qn in enumerate(q) if float(qn.real.mid()) * tip <= negligible]
    ups = (_expansion(exact, "from_tip", [q[k] for k in felt], digits, guard).times("basis").tolist()
           if felt else [])  # per felt index, its row of moments
    downs = _expansion(exact, "from_top", q, digits, guard).times("basis").tolist()
    column = {k: i for i, k in enumerate(felt)}
    for k, Q in enumerate(reflections):
        bottom = ([bottoms[k] * x for x in ups[column[k]]] if k in column
                  else [_small(bottoms[k].abs_upper() * total) for total in exact.end_basis_sums])
        E = acb_mat([*moments[k], bottom, downs[k]])
        value += E.transpose() * Q * E
    return value


def fluid_block(operator: Operator, block: str, omega: complex, digits: int, guard: int) -> acb_mat:
    """The fluid kernel's block ``block`` of T (Operator.fluid_block) as balls, within Arb's
    working precision (set by the caller): the steady sum and surface image, the direct terms
    of each index and their reflections."""
    exact = _Exact.of(operator)
    p = operator.parameters
    module = load("tank_green_arb")
    arguments = p.as_arguments()
    w = complex(omega)
    j_omega_over_nu = acb(0, 1) * acb(w) * arb(p.rho_fluid) / arb(p.viscosity)
    a, b = block
    ns = [int(n) for n in exact.parts["indices"][block]]
    inputs = [module.prepare(w, n, *arguments) for n in ns]  # shared by the index's functions

    def coefficients(name: str, k: int):
        return getattr(module, name)(w, ns[k], *arguments, prepared=inputs[k])

    q = [((arb.pi() * n / arb(p.tank_width)) ** 2 + j_omega_over_nu).sqrt() for n in ns]
    value = exact.fixed[block]
    stokes = {}
    for side in SIDES:
        stokes[side] = acb_mat([[coefficients(f"direct_{block}_{side}_stokes", k) for k in range(len(ns))]])
        free = acb_mat([[x for k in range(len(ns)) for x in coefficients(f"direct_{block}_{side}_free", k)]])
        value = value + acb_mat(value.nrows(), value.ncols(), (free * exact.free[(block, side)]).entries())
    reflections = []
    for k in range(len(ns)):
        row = coefficients(f"reflection_row_{a}", k)
        P = coefficients("reflection_matrix", k).solve(coefficients(f"reflection_source_{b}", k))
        reflections.append(acb_mat([[row[i] * P[i, j] for j in range(4)] for i in range(4)]))
    value += exponential_sum(exact, q, stokes, exact.beta_moments[block], reflections, digits, guard)
    return value + _rest(operator, block, w, j_omega_over_nu, digits, guard) if block in operator.rest.kinds else value


def _rest(operator: Operator, block: str, omega: complex, j_omega_over_nu: acb, digits: int, guard: int) -> acb_mat:
    """The block's rest beyond n_max (beamgen.tank.rest) as balls: its constant and its first- and
    second-order parts (omega-free, exact) and, at the grid's wavenumbers below the cut, the whole terms
    weighted by c_j k_j (the doubles of the fast path, exact)."""
    rest, exact = operator.rest, _Exact.of(operator)
    constant, first, second = exact.rest[block]
    value = constant + j_omega_over_nu * first + j_omega_over_nu**2 * second
    k = rest.wavenumbers
    if k.size:
        free, moments = exact.rest_integrals
        value += wavevector_row(operator, ("poloidal", "toroidal"), block, omega, j_omega_over_nu,
                                [float(x) for x in k], rest.node_weights[block], None, free, moments, digits, guard)
    return value


def wavevector_row(operator: Operator, systems: tuple[str, str], kernel: str, omega: complex, j_omega_over_nu: acb,
                   ks: list[float], along: np.ndarray, across: np.ndarray | None, free: dict[str, np.ndarray],
                   moments: np.ndarray | list, digits: int, guard: int) -> acb_mat:
    """sum over the wavevectors ``ks`` of along G_p(k) + across G_t(k) (beamgen.plate.terms.wavevector_sums'
    row) on ``operator``'s rules, G_p the poloidal block ``kernel`` (a, b) and G_t the toroidal
    kernel (``across`` None: none) of generated/plate_green_arb.py, with the reflection systems
    ``systems`` (plate.terms.systems), as balls (size, size); ``free`` and ``moments``: the
    integrals of exp(-k |y - s|) and exp(-k y), exp(-k (H - y)) at ``ks`` (plate.terms.free_integrals,
    steady_moments: per side (K, size^2); (K, 2, size))."""
    exact = _Exact.of(operator)
    module = load("plate_green_arb")
    arguments = operator.parameters.as_arguments()
    size = operator.resolution.size
    a, b = kernel
    inputs = [module.prepare(omega, k, *arguments) for k in ks]

    def f(name: str, i: int):
        return getattr(module, name)(omega, ks[i], *arguments, prepared=inputs[i])

    q = [(arb(k) ** 2 + j_omega_over_nu).sqrt() for k in ks]
    shares = [(arb(float(along[i])), None if across is None else arb(float(across[i]))) for i in range(len(ks))]
    stokes, value = {}, acb_mat(size, size)
    for side in SIDES:
        row = []
        for i, (w_p, w_t) in enumerate(shares):
            c = w_p * f(f"poloidal_{a}{b}_{side}_stokes", i)
            row.append(c if w_t is None else c + w_t * f("toroidal_stokes", i))
        stokes[side] = acb_mat([row])
        coefficients = acb_mat([[w_p * f(f"poloidal_{a}{b}_{side}_free", i)[0] for i, (w_p, _) in enumerate(shares)]])
        integrals = free[side] if isinstance(free[side], acb_mat) else _balls(free[side])  # (indices, size^2)
        value += acb_mat(size, size, (coefficients * integrals).entries())
    reflections = []
    poloidal, toroidal = systems
    for i, (w_p, w_t) in enumerate(shares):
        P = f(f"{poloidal}_matrix", i).solve(f(f"{poloidal}_source_{b}", i))
        R = f(f"poloidal_row_{a}", i)
        Q = acb_mat([[w_p * R[r] * P[r, c] for c in range(4)] for r in range(4)])
        if w_t is not None:
            P_t = f(f"{toroidal}_matrix", i).solve(f(f"{toroidal}_source", i))  # (2, 4): on rows 2, 3
            for r in range(2):
                for c in range(4):
                    Q[2 + r, c] += w_t * P_t[r, c]
        reflections.append(Q)
    rows = moments if isinstance(moments, list) else _moment_rows(moments)
    return value + exponential_sum(exact, q, stokes, rows, reflections, digits, guard)


def beam_block(operator: Operator, omega: complex) -> acb_mat:
    """j omega G_b's Galerkin matrix, the cantilever's modal sum (beamgen.tank.beam), as balls."""
    exact = _Exact.of(operator)
    W = acb(complex(omega))
    weights = [acb(0, 1) * W / (exact.modal_mass * (wk ** 2 - W**2)) for wk in exact.beam_frequencies]
    shapes = exact.beam_shapes
    weighted = acb_mat([[shapes[i, m] * wm for m, wm in enumerate(weights)] for i in range(shapes.nrows())])
    return weighted * shapes.transpose()


def _matrix(operator: Operator, omega: complex, digits: int, guard: int) -> acb_mat:
    """:func:`matrix` at Arb's working precision digits + guard."""
    size = operator.resolution.size
    with ctx.workdps(digits + guard):
        T = acb_mat(2 * size, 2 * size)
        for block in _Exact.of(operator).parts["indices"]:
            value = fluid_block(operator, block, omega, digits, guard)
            if block == "xx":
                value += beam_block(operator, omega)
            rows = 0 if block[0] == "x" else size
            cols = 0 if block[1] == "x" else size
            for i in range(size):
                for j in range(size):
                    T[rows + i, cols + j] = value[i, j]
        check_narrow(T, omega, digits, guard)
    return T


def as_mpmath(T: acb_mat) -> mpmath.matrix:
    """The balls' midpoints as an mpmath matrix, exactly (mpmath's working precision aside)."""
    out = mpmath.matrix(T.nrows(), T.ncols())
    for i in range(T.nrows()):
        for j in range(T.ncols()):
            entry = T[i, j]
            out[i, j] = mpmath.mpc(*(mpmath.mpf(tuple(int(x) for x in part.mid().man_exp()))
                                     for part in (entry.real, entry.imag)))
    return out


def singular_ratio(T: acb_mat, digits: int) -> float:
    """sigma_min/sigma_max of the balls' midpoints: the eigenvalues of the Hermitian T^H T by
    Arb's QR iteration at 2 digits + GUARD_DIGITS[0] digits, so that the squaring costs none of
    the ``digits`` to which T's balls hold it: a ratio is resolved down to about 10**-digits."""
    size = T.nrows()
    with ctx.workdps(2 * digits + GUARD_DIGITS[0]):
        mid = acb_mat(size, size, [e.mid() for e in T.entries()])
        values = [abs(e.real).mid() for e in (mid.conjugate().transpose() * mid).eig(algorithm="approx")]
        return float((min(values) / max(values)).sqrt())


def residual(operator: Operator, omega: complex, digits: int = VERIFY_DIGITS) -> float:
    """sigma_min/sigma_max of :func:`matrix` at ``omega`` (:func:`singular_ratio`): at a mode,
    the distance to a singular T in units of its size, computed without the double-precision
    fast path."""
    return singular_ratio(matrix(operator, omega, digits), digits)
