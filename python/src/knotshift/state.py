"""The widget's state as plain data, checked as the element checks it.

Mirrors src/formats/plainState.ts (`fromPlain`) and its English sentences (src/i18n/en.ts,
`plainState`), in the same order, so the kernel refuses what the element would refuse, with the
same words. Knots are in the paper's order: an open curve's P_1…P_{n−1}, a closed one's P_0…P_n.
"""

import json
import math
from numbers import Integral, Real

from traitlets import TraitError

KEYS = ("curve", "knots", "k", "d", "mode", "end", "compare")
#: The three choices, their allowed values (the first is the default, left out of a state).
CHOICES = {
    "mode": ("knot", "control"),
    "end": ("paper", "natural", "not-a-knot"),
    "compare": ("none", "catmull-rom"),
}
#: src/model/limits.ts MAX_KNOTS.
MAX_KNOTS = 100_000


class StateError(TraitError, ValueError):
    """A state the widget cannot draw; the sentence says what is wrong."""


def _finite(v):
    return isinstance(v, Real) and not isinstance(v, bool) and math.isfinite(v)


def _whole(v):
    if isinstance(v, bool) or not isinstance(v, Real):
        return False
    return isinstance(v, Integral) or (math.isfinite(v) and float(v).is_integer())


def _show(v):
    s = v if isinstance(v, str) else json.dumps(v, default=str)
    return s[:30] + "…" if len(s) > 30 else s


def min_knots(curve, end="paper"):
    """The fewest knots a curve takes (src/spline/indexing.ts minKnots)."""
    return 3 if curve == "closed" else 4 if end == "not-a-knot" else 2


def knot_range(curve, count):
    """The paper indices a knot of a curve of `count` knots may have: open 1…count, closed 0…count−1."""
    return (1, count) if curve == "open" else (0, count - 1)


def validate_state(value):
    """The state as the widget keeps it, or a StateError (a ValueError) saying what is wrong.

    Takes {curve, knots, k?, d?, mode?, end?, compare?} with knots as [x, y] pairs (or a flat
    [x0, y0, …] list) and returns a new dict: knots as [x, y] pairs of floats, k an int or None,
    d two floats, and mode, end, compare only where they differ from their defaults.
    """
    if not isinstance(value, dict):
        raise StateError("A state must be an object {curve, knots, k, d}.")
    for key in value:
        if key not in KEYS:
            raise StateError(
                f'Unknown key "{_show(str(key))}" in the state '
                "(known: curve, knots, k, d, mode, end, compare)."
            )
    curve = value.get("curve")
    if curve not in ("open", "closed"):
        raise StateError('curve must be "open" or "closed".')
    raw = value.get("knots")
    if not isinstance(raw, (list, tuple)):
        raise StateError("knots must be an array of [x, y] pairs.")
    pairs = len(raw) > 0 and isinstance(raw[0], (list, tuple))
    if not pairs and len(raw) % 2 != 0:
        raise StateError(f"knots must hold whole points: {len(raw)} numbers is odd.")
    count = len(raw) if pairs else len(raw) // 2
    if count > MAX_KNOTS:
        raise StateError(f"Too many knots: {count} (at most {MAX_KNOTS}).")
    fewest = min_knots(curve)
    if count < fewest:
        article = "An open" if curve == "open" else "A closed"
        raise StateError(f"{article} curve needs at least {fewest} knots (got {count}).")
    first = 1 if curve == "open" else 0
    knots = []
    for j in range(count):
        p = raw[j] if pairs else raw[2 * j : 2 * j + 2]
        if not isinstance(p, (list, tuple)) or len(p) != 2 or not all(map(_finite, p)):
            raise StateError(f"Knot {j + first} must be two finite numbers [x, y].")
        knots.append([float(p[0]), float(p[1])])
    chosen = {}
    for key, allowed in CHOICES.items():
        if key not in value:
            continue
        v = value[key]
        if not isinstance(v, str) or v not in allowed:
            raise StateError(f'{key} must be one of {", ".join(allowed)} (got "{_show(v)}").')
        chosen[key] = v
    end = chosen.get("end", "paper")
    if curve == "closed" and end != "paper":
        raise StateError(
            'end must be "paper" for a closed curve (other ends are only for an open curve).'
        )
    if count < min_knots(curve, end):
        raise StateError(
            f"The {end} end condition needs at least {min_knots(curve, end)} knots "
            f"(this curve has {count})."
        )
    lo, hi = knot_range(curve, count)
    k = value.get("k")
    if k is not None and (not _whole(k) or not lo <= k <= hi):
        raise StateError(f"k must be null or a whole number from {lo} to {hi} for this curve.")
    d = [0.0, 0.0]
    if "d" in value:
        dv = value.get("d")
        if not isinstance(dv, (list, tuple)) or len(dv) != 2 or not all(map(_finite, dv)):
            raise StateError("d must be two finite numbers [dx, dy].")
        d = [float(dv[0]), float(dv[1])]
        if k is None and d != [0.0, 0.0]:
            raise StateError("d (the move) needs k (the moved knot).")
    out = {"curve": curve, "knots": knots, "k": None if k is None else int(k), "d": d}
    for key, allowed in CHOICES.items():
        if chosen.get(key, allowed[0]) != allowed[0]:
            out[key] = chosen[key]
    return out
