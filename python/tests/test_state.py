"""validate_state: the element's rules (src/formats/plainState.ts) and sentences, from Python."""

import math

import pytest

from knotshift import StateError, validate_state

FIG2 = {
    "curve": "open",
    "knots": [[10 + 8 * j, round(50 + 18 * math.sin(0.62 * j + 0.3), 2)] for j in range(11)],
    "k": 6,
    "d": [0, 14],
}


def test_a_good_state_comes_back_normalised():
    s = validate_state(FIG2)
    assert s["curve"] == "open" and s["k"] == 6 and s["d"] == [0.0, 14.0]
    assert s["knots"][0] == [10.0, FIG2["knots"][0][1]]
    assert all(isinstance(v, float) for p in s["knots"] for v in p)
    assert list(s) == ["curve", "knots", "k", "d"]
    assert validate_state(s) == s


def test_the_input_is_not_touched():
    given = {**FIG2, "knots": [list(p) for p in FIG2["knots"]]}
    validate_state(given)
    assert given == FIG2


def test_flat_knots_and_defaults():
    s = validate_state({"curve": "closed", "knots": [0, 0, 10, 0, 5, 8]})
    assert s == {"curve": "closed", "knots": [[0, 0], [10, 0], [5, 8]], "k": None, "d": [0, 0]}


def test_choices_kept_only_off_their_defaults():
    s = validate_state({**FIG2, "mode": "control", "end": "paper", "compare": "catmull-rom"})
    assert s["mode"] == "control" and s["compare"] == "catmull-rom" and "end" not in s


def test_whole_floats_are_indices():
    assert validate_state({**FIG2, "k": 6.0})["k"] == 6


def test_a_state_error_is_a_value_error():
    assert issubclass(StateError, ValueError)


@pytest.mark.parametrize(
    ("change", "sentence"),
    [
        ("not a dict", "A state must be an object {curve, knots, k, d}."),
        ({"colour": 1}, 'Unknown key "colour" in the state (known: curve, knots, k, d, mode, end, compare).'),
        ({"curve": "loop"}, 'curve must be "open" or "closed".'),
        ({"knots": "0,0"}, "knots must be an array of [x, y] pairs."),
        ({"knots": [1, 2, 3]}, "knots must hold whole points: 3 numbers is odd."),
        ({"knots": [[0, 0]], "k": None, "d": [0, 0]}, "An open curve needs at least 2 knots (got 1)."),
        ({"curve": "closed", "knots": [[0, 0], [1, 1]], "k": 0}, "A closed curve needs at least 3 knots (got 2)."),
        ({"knots": [[0, 0], [1, float("nan")]]}, "Knot 2 must be two finite numbers [x, y]."),
        ({"knots": [[0, 0], [1, "2"]]}, "Knot 2 must be two finite numbers [x, y]."),
        ({"knots": [[0, 0], [1, True]]}, "Knot 2 must be two finite numbers [x, y]."),
        ({"curve": "closed", "knots": [[0, 0], [1, 1], [2]], "k": 0}, "Knot 2 must be two finite numbers [x, y]."),
        ({"mode": "slide"}, 'mode must be one of knot, control (got "slide").'),
        ({"end": 3}, 'end must be one of paper, natural, not-a-knot (got "3").'),
        ({"curve": "closed", "k": 0, "end": "natural"}, 'end must be "paper" for a closed curve (other ends are only for an open curve).'),
        ({"knots": [[0, 0], [1, 1], [2, 0]], "k": 1, "end": "not-a-knot"}, "The not-a-knot end condition needs at least 4 knots (this curve has 3)."),
        ({"k": 0}, "k must be null or a whole number from 1 to 11 for this curve."),
        ({"k": 12}, "k must be null or a whole number from 1 to 11 for this curve."),
        ({"k": 6.5}, "k must be null or a whole number from 1 to 11 for this curve."),
        ({"k": True}, "k must be null or a whole number from 1 to 11 for this curve."),
        ({"curve": "closed", "k": 11}, "k must be null or a whole number from 0 to 10 for this curve."),
        ({"d": [0, float("inf")]}, "d must be two finite numbers [dx, dy]."),
        ({"d": [1]}, "d must be two finite numbers [dx, dy]."),
        ({"d": None}, "d must be two finite numbers [dx, dy]."),
        ({"k": None}, "d (the move) needs k (the moved knot)."),
    ],
)
def test_a_bad_state_is_refused_with_the_elements_sentence(change, sentence):
    bad = change if not isinstance(change, dict) else {**FIG2, **change}
    with pytest.raises(ValueError) as e:
        validate_state(bad)
    assert str(e.value) == sentence
