"""Refuses to build a wheel without the widget's front end, with the command that makes it."""

from pathlib import Path

from hatchling.builders.hooks.plugin.interface import BuildHookInterface

BUNDLE = Path("src/knotshift/static/knotshift-widget.js")


class CustomBuildHook(BuildHookInterface):
    """Checks that `npm run build` has written the ES module the wheel carries."""

    def initialize(self, version, build_data):
        if not (Path(self.root) / BUNDLE).is_file():
            raise RuntimeError(
                f"knotshift: {BUNDLE} (the widget's front end) is missing: "
                "run `npm run build` in the repository root first, then install again."
            )
