"""The widget: a <knot-shift-demo> whose state is a traitlet synced both ways."""

from pathlib import Path

import anywidget
import traitlets

from .state import validate_state

#: The element with every part in one ES module (vite.lib.config.ts mode `widget`).
BUNDLE = Path(__file__).parent / "static" / "knotshift-widget.js"

MISSING = (
    f"knotshift: the widget's front end {BUNDLE} is missing. It is built from the repository: "
    "run `npm run build` in the repository root first, then `pip install ./python` again."
)

# A page that somehow loads the class without the file is told the same, in the output area.
_PLACEHOLDER = (
    "export default { render({ el }) { el.textContent = %r; } };" % MISSING
)


class KnotShift(anywidget.AnyWidget):
    """Drag a knot of a uniform cubic B-spline and watch the control points respond.

    `state` is the figure as plain data (curve, knots as [x, y] pairs in paper order, the moved
    knot k and the move d, and mode, end, compare where they differ from their defaults): a drag
    sets it, and assigning a new dict redraws. `preset`, `panels`, `lang` and `exercise` are the
    element's attributes of the same names.
    """

    _esm = BUNDLE if BUNDLE.is_file() else _PLACEHOLDER

    #: The figure, as the element's `state` property; None until the widget has drawn it (from
    #: `preset`, or Fig. 2) unless given.
    state = traitlets.Dict(default_value=None, allow_none=True).tag(sync=True)
    #: A starting figure by name (fig2, fig3, circle, …), as the element's `preset` attribute.
    preset = traitlets.Unicode(None, allow_none=True).tag(sync=True)
    #: The parts to show, a comma list (figure, table1, table2, decay, …).
    panels = traitlets.Unicode(None, allow_none=True).tag(sync=True)
    #: The widget's language (en, ja); unset: the notebook's.
    lang = traitlets.Unicode(None, allow_none=True).tag(sync=True)
    #: An exercise set to start (its id).
    exercise = traitlets.Unicode(None, allow_none=True).tag(sync=True)

    def __init__(self, **kwargs):
        if not BUNDLE.is_file():
            raise RuntimeError(MISSING)
        super().__init__(**kwargs)

    @traitlets.validate("state")
    def _valid_state(self, proposal):
        value = proposal["value"]
        if value is None:
            return None
        # A StateError (a ValueError) leaves the current state as it was.
        return validate_state(value)
