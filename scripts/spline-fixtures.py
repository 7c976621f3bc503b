#!/usr/bin/env python3
"""The scipy oracle for the degree-2-5 splines (issue 27): writes tests/spline/fixtures/scipy-degrees.json.

Regenerate (numpy and scipy in a venv of its own, never committed):

    python3 -m venv .venv-fixtures && .venv-fixtures/bin/pip install numpy scipy
    .venv-fixtures/bin/python scripts/spline-fixtures.py

The unit tests read the JSON and need no Python. Conventions, the same as src/spline/spacing.ts
and src/spline/knotVectors.ts:

- parameters: uniform x_i = i; chord x_i = cumulative |P_i - P_{i-1}| / total; centripetal the
  same with the square roots of the chord lengths. A closed curve appends P_0 (x_N = the loop).
- open curves: scipy's default (not-a-knot) knot vector, make_interp_spline(x, P, k); natural ends
  for odd k: _augknt knots and zero derivatives of orders (k+1)/2 ... k-1 at both ends (cubic: the
  second; quintic: the third and fourth), make_interp_spline(x, P, k, bc_type=(l, r)).
- closed curves: make_interp_spline(x, P + [P_0], k, bc_type="periodic") ("scipy" knots). For even
  k scipy's periodic knots are the mid-points but for one: x_0 itself is a knot and the mid-point
  of the closing interval is not, so they are not the cardinal (uniform) ones. The library's
  default for even k puts every knot at a mid-point ("mid" knots); scipy cannot take a periodic
  knot vector (NotImplementedError), so for "mid" the oracle is the dense periodic collocation
  solve with scipy's own B-spline basis (BSpline.design_matrix, columns folded round the loop),
  checked against make_interp_spline where the two knot vectors agree (odd k).
"""

import json
import math
import os

import numpy as np
from scipy.interpolate import BSpline, make_interp_spline

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "tests", "spline", "fixtures", "scipy-degrees.json")
DEGREES = [2, 3, 4, 5]
SPACINGS = ["uniform", "chord", "centripetal"]
COUNTS = [7, 12, 40, 1000]
SAMPLES = 25


def g(v):
    """12 significant digits (0 below 1e-30): the fixture stays small, far inside the tests' 1e-9."""
    return 0.0 if abs(v) < 1e-30 else float(f"{v:.12g}")


def open_knots(n):
    return [
        [round(j + 0.3 * math.sin(1.3 * j), 4), round(math.sin(0.9 * j) + 0.5 * math.cos(0.37 * j), 4)]
        for j in range(n)
    ]


def closed_knots(n):
    pts = []
    for j in range(n):
        th = 2 * math.pi * j / n
        r = 1 + 0.25 * math.sin(3 * th + 0.4) + 0.1 * math.cos(7 * th) + 0.02 * math.sin(11.3 * j)
        pts.append([round(r * math.cos(th), 4), round(r * math.sin(th), 4)])
    return pts


def parameters(p, spacing, closed):
    p = np.asarray(p, dtype=float)
    if closed:
        p = np.vstack([p, p[:1]])
    if spacing == "uniform":
        return np.arange(len(p), dtype=float), p
    d = np.hypot(np.diff(p[:, 0]), np.diff(p[:, 1]))
    if spacing == "centripetal":
        d = np.sqrt(d)
    x = np.concatenate([[0.0], np.cumsum(d)])
    return x / x[-1], p


def natural_bc(k):
    orders = range((k + 1) // 2, k)
    zero = np.zeros(2)
    return ([(o, zero) for o in orders], [(o, zero) for o in orders])


def open_spline(x, p, k, end):
    if end == "natural":
        return make_interp_spline(x, p, k, bc_type=natural_bc(k))
    return make_interp_spline(x, p, k)


def cyclic_knots(x, k, seam):
    """tau_0 .. tau_{N-1} in one period: the data (odd k) or mid-points (even k)."""
    big_n = len(x) - 1
    if k % 2 == 1:
        return x[:-1].copy()
    mid = (x[:-1] + x[1:]) / 2  # mu_0 .. mu_{N-1}
    if seam == "scipy":
        mid[-1] = x[-1]  # scipy's periodic knots: x_N (= x_0 + T) instead of the last mid-point
    # the period starts at mu_{-1} = mu_{N-1} - T
    return np.concatenate([[mid[-1] - (x[-1] - x[0])], mid[:-1]])[:big_n]


def periodic_design(x, k, seam, at):
    """Rows: the folded periodic basis at the points `at`; column s is the B-spline on tau_s ... tau_{s+k+1}."""
    big_n = len(x) - 1
    period = x[-1] - x[0]
    tau = cyclic_knots(x, k, seam)
    idx = np.arange(-k - 1, big_n + k + 1)
    t = tau[idx % big_n] + np.floor_divide(idx, big_n) * period
    dm = BSpline.design_matrix(np.asarray(at), t, k).toarray()  # columns s = -k-1 ... N-1
    folded = np.zeros((len(at), big_n))
    for c in range(dm.shape[1]):
        folded[:, (c - k - 1) % big_n] += dm[:, c]
    return folded


def centre_offset(k):
    """Our label l of the B-spline centred at x_l is s + offset (s: first knot index)."""
    return (k + 1) // 2 if k % 2 == 1 else k // 2


def closed_dense(x, p, k, seam, at):
    """Coefficients (in base labelling s) and the curve at `at`, by the dense periodic solve."""
    period = x[-1] - x[0]
    g_mat = periodic_design(x, k, seam, x[:-1])
    c = np.linalg.solve(g_mat, p[:-1])
    lo = x[0] if k % 2 == 1 else cyclic_knots(x, k, seam)[0]
    wrapped = lo + np.mod(np.asarray(at) - lo, period)
    return c, periodic_design(x, k, seam, wrapped) @ c


def sample_points(x, m=SAMPLES):
    return x[0] + (x[-1] - x[0]) * np.arange(m) / (m - 1)


def curve_case(curve, k, spacing, count, end, knots):
    x, p = parameters(knots, spacing, curve == "closed")
    u = sample_points(x)
    u[-1] = x[-1]
    if curve == "open":
        pts = open_spline(x, p, k, end)(u)
    elif end == "scipy" or k % 2 == 1:
        spl = make_interp_spline(x, p, k, bc_type="periodic")
        pts = spl(u)
        if k % 2 == 1:  # the two oracles agree where the knot vectors do
            _, dense = closed_dense(x, p, k, "mid", u)
            assert np.max(np.abs(dense - pts)) < 1e-10, (curve, k, spacing, count)
    else:
        _, pts = closed_dense(x, p, k, "mid", u)
    return {
        "curve": curve,
        "degree": k,
        "spacing": spacing,
        "end": end,
        "count": count,
        "points": [[g(a), g(b)] for a, b in pts],
    }


def open_matrix(x, k, end):
    """scipy's collocation matrix, derivative rows first and last as make_interp_spline orders them."""
    if end == "natural":
        t = np.r_[(x[0],) * k, x, (x[-1],) * k]
    else:
        spl = make_interp_spline(x, np.zeros(len(x)), k)
        t = spl.t
    nt = len(t) - k - 1
    rows = []
    orders = list(range((k + 1) // 2, k)) if end == "natural" else []

    def deriv_row(at, nu):
        row = []
        for j in range(nt):
            e = np.zeros(nt)
            e[j] = 1
            row.append(BSpline(t, e, k).derivative(nu)(at))
        return row

    for nu in orders:
        rows.append(deriv_row(x[0], nu))
    rows.extend(BSpline.design_matrix(x, t, k).toarray())
    for nu in orders:
        rows.append(deriv_row(x[-1], nu))
    return np.array(rows), len(orders)


def open_multipliers(x, k, end, j):
    a, nleft = open_matrix(x, k, end)
    e = np.zeros(len(a))
    e[nleft + j] = 1
    return np.linalg.solve(a, e)


def closed_multipliers(x, k, seam, j):
    """m_l (our centre labelling) for a unit move of knot j: a column of the dense inverse."""
    big_n = len(x) - 1
    inv = np.linalg.inv(periodic_design(x, k, seam, x[:-1]))
    col = inv[:, j]
    off = centre_offset(k)
    return [col[(l - off) % big_n] for l in range(big_n)]


def euler_frobenius(k):
    """The centre row of the cardinal B-spline, its polynomial and numpy's roots of modulus < 1."""
    t = np.arange(k + 2, dtype=float)
    b = BSpline.basis_element(t, extrapolate=False)
    centre = (k + 1) / 2
    half = k // 2
    row = [float(np.nan_to_num(b(centre + j))) for j in range(-half, half + 1)]
    roots = np.roots(row)
    inside = sorted([float(r.real) for r in roots if abs(r) < 1], key=lambda r: -abs(r))
    return {"degree": k, "row": row, "roots": inside}


def main():
    knot_sets = {
        "open": {str(n): open_knots(n) for n in COUNTS},
        "closed": {str(n): closed_knots(n) for n in [4] + COUNTS},
    }
    curves = []
    for k in DEGREES:
        for spacing in SPACINGS:
            for n in COUNTS:
                ends = ["not-a-knot"] + (["natural"] if k % 2 == 1 else [])
                for end in ends:
                    curves.append(curve_case("open", k, spacing, n, end, knot_sets["open"][str(n)]))
            for n in [4] + COUNTS:
                for seam in ["mid"] + (["scipy"] if k % 2 == 0 else []):
                    curves.append(curve_case("closed", k, spacing, n, seam, knot_sets["closed"][str(n)]))

    multipliers = []
    for k in DEGREES:
        for n in [7, 12, 40]:
            x = np.arange(n, dtype=float)
            for end in ["not-a-knot"] + (["natural"] if k % 2 == 1 else []):
                for j in [0, 1, 2, n // 2, n - 1]:
                    m = open_multipliers(x, k, end, j)
                    multipliers.append(
                        {"curve": "open", "degree": k, "spacing": "uniform", "end": end,
                         "count": n, "k": j, "m": [g(v) for v in m]}
                    )
        for n in [4, 5, 12, 40, 1000]:
            x = np.arange(n + 1, dtype=float)
            for seam in ["mid"] + (["scipy"] if k % 2 == 0 and n <= 40 else []):
                j = min(3, n - 1)
                m = closed_multipliers(x, k, seam, j)
                multipliers.append(
                    {"curve": "closed", "degree": k, "spacing": "uniform", "end": seam,
                     "count": n, "k": j, "m": [g(v) for v in m]}
                )
        # the linear response at chord and centripetal parameters
        for spacing in ["chord", "centripetal"]:
            x, _ = parameters(open_knots(12), spacing, False)
            m = open_multipliers(x, k, "not-a-knot", 5)
            multipliers.append({"curve": "open", "degree": k, "spacing": spacing, "end": "not-a-knot",
                                "count": 12, "k": 5, "m": [g(v) for v in m]})
            x, _ = parameters(closed_knots(12), spacing, True)
            m = closed_multipliers(x, k, "mid", 5)
            multipliers.append({"curve": "closed", "degree": k, "spacing": spacing, "end": "mid",
                                "count": 12, "k": 5, "m": [g(v) for v in m]})

    # moves with non-uniform spacing: the parameters are recomputed from the moved knots
    moves = []
    for k in DEGREES:
        for spacing in ["chord", "centripetal"]:
            for curve in ["open", "closed"]:
                knots = (open_knots if curve == "open" else closed_knots)(12)
                j, d = 5, [0.3, -0.45]
                moved = [list(q) for q in knots]
                moved[j] = [moved[j][0] + d[0], moved[j][1] + d[1]]
                end = "not-a-knot" if curve == "open" else "mid"
                case = curve_case(curve, k, spacing, 12, end, moved)
                moves.append({"curve": curve, "degree": k, "spacing": spacing, "end": end,
                              "count": 12, "k": j, "d": d, "after": case["points"]})

    fixture = {
        "generator": "scripts/spline-fixtures.py",
        "scipy": __import__("scipy").__version__,
        "numpy": np.__version__,
        "samples": SAMPLES,
        "knots": knot_sets,
        "eulerFrobenius": [euler_frobenius(k) for k in DEGREES],
        "curves": curves,
        "multipliers": multipliers,
        "moves": moves,
    }
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as f:
        json.dump(fixture, f, separators=(",", ":"))
        f.write("\n")
    print(f"wrote {os.path.relpath(OUT)}: {os.path.getsize(OUT) / 1000:.0f} kB, {len(curves)} curves, "
          f"{len(multipliers)} multiplier columns, {len(moves)} moves")


if __name__ == "__main__":
    main()
