"""knotshift in a notebook: the <knot-shift-demo> element as an anywidget.

    from knotshift import KnotShift
    w = KnotShift(preset="fig2")
    w               # shows the figure; drag a knot
    w.state["d"]    # the move, as the figure shows it
"""

from .state import StateError, validate_state
from .widget import KnotShift

__version__ = "0.1.0"
__all__ = ["KnotShift", "StateError", "validate_state", "__version__"]
