"""The package's version is the repository's (package.json), where the repository is beside it."""

import json
from pathlib import Path

import pytest

import knotshift

PACKAGE_JSON = Path(__file__).resolve().parents[2] / "package.json"


@pytest.mark.skipif(not PACKAGE_JSON.is_file(), reason="not in the repository")
def test_version_matches_package_json():
    assert knotshift.__version__ == json.loads(PACKAGE_JSON.read_text())["version"]
    pyproject = (PACKAGE_JSON.parent / "python" / "pyproject.toml").read_text()
    assert f'version = "{knotshift.__version__}"' in pyproject
