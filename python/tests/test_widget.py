"""KnotShift: its traits, their sync, and a bad state refused with the state kept."""

import importlib

import pytest
import traitlets

import knotshift
from knotshift import KnotShift
from knotshift.widget import BUNDLE

STATE = {"curve": "closed", "knots": [[0, 0], [10, 0], [10, 10], [0, 10]], "k": 2, "d": [1, -2]}


def test_the_four_attribute_traits_and_state_are_synced():
    w = KnotShift(preset="fig2", panels="figure,table1", lang="ja", exercise="basics")
    assert (w.preset, w.panels, w.lang, w.exercise) == ("fig2", "figure,table1", "ja", "basics")
    for name in ("state", "preset", "panels", "lang", "exercise"):
        assert w.trait_metadata(name, "sync"), name
    assert w.state is None
    assert set(w.get_state(["preset", "state"])) == {"preset", "state"}


def test_unset_attributes_are_none():
    w = KnotShift()
    assert (w.preset, w.panels, w.lang, w.exercise, w.state) == (None, None, None, None, None)


def test_a_state_is_kept_normalised_and_notifies():
    w = KnotShift(state=STATE)
    assert w.state["d"] == [1.0, -2.0] and w.state["knots"][1] == [10.0, 0.0]
    seen = []
    w.observe(lambda change: seen.append(change["new"]["d"]), names="state")
    w.state = {**w.state, "d": [3, 4]}
    assert seen == [[3.0, 4.0]]


def test_a_bad_state_raises_value_error_and_keeps_the_state():
    w = KnotShift(state=STATE)
    before = w.state
    with pytest.raises(ValueError, match=r"^k must be null or a whole number from 0 to 3 for this curve\.$"):
        w.state = {**STATE, "k": 9}
    with pytest.raises(ValueError, match=r"^Knot 0 must be two finite numbers \[x, y\]\.$"):
        w.state = {**STATE, "knots": [[0, "x"], [1, 1], [2, 2]]}
    assert w.state == before


def test_a_bad_state_at_construction_raises_value_error():
    with pytest.raises(ValueError, match=r'^curve must be "open" or "closed"\.$'):
        KnotShift(state={**STATE, "curve": "spiral"})


def test_a_trait_of_the_wrong_type_is_refused():
    with pytest.raises(traitlets.TraitError):
        KnotShift(panels=3)


def test_the_front_end_is_the_built_element():
    text = BUNDLE.read_text(encoding="utf-8")
    assert "knot-shift-demo" in text and "knotshift-change" in text
    # One file: anywidget imports it from a blob URL, where relative chunks would not resolve.
    assert "./chunks/" not in text and 'from"./' not in text
    assert str(KnotShift._esm) == text


def test_without_the_front_end_it_says_to_build(monkeypatch, tmp_path):
    monkeypatch.setattr(knotshift.widget, "BUNDLE", tmp_path / "missing.js")
    with pytest.raises(RuntimeError, match=r"run `npm run build` in the repository root first"):
        KnotShift()


def test_the_module_imports_without_the_front_end(monkeypatch, tmp_path):
    import pathlib

    real = pathlib.Path.is_file
    monkeypatch.setattr(pathlib.Path, "is_file", lambda p: False if p.name == "knotshift-widget.js" else real(p))
    module = importlib.reload(knotshift.widget)
    try:
        assert "npm run build" in str(module.KnotShift._esm)
    finally:
        monkeypatch.undo()
        importlib.reload(knotshift.widget)
