"""Shared fixtures: the repository's data directory and the URDFs that PyPI packages ship."""

import pathlib
import sysconfig

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def tx90_urdf() -> pathlib.Path:
    return REPO / "data" / "robots" / "tx90.urdf"


@pytest.fixture(scope="session")
def ur5_urdf() -> pathlib.Path:
    """The UR5 description shipped by the `example-robot-data` wheel (a cmeel package)."""
    site = pathlib.Path(sysconfig.get_paths()["purelib"])
    matches = sorted(site.glob("cmeel.prefix/share/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"))
    assert matches, f"example-robot-data's UR5 URDF not found under {site}"
    return matches[0]
