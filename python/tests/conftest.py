"""Shared fixtures: where the repository and the built fieldcov binary are (set by ctest, see
python/CMakeLists.txt; derived from this file's place when run by hand)."""

import os
import pathlib
import shutil

import pytest


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: over a few seconds (ctest python_slow, label slow)")


ROOT = pathlib.Path(os.environ.get("FIELDCOV_SOURCE_DIR",
                                   pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def paper():
    return str(ROOT / "scenarios" / "paper-12x12.toml")


@pytest.fixture(scope="session")
def random_field():
    return str(ROOT / "scenarios" / "random-12x12.toml")


@pytest.fixture(scope="session")
def fieldcov_bin():
    path = os.environ.get("FIELDCOV_BIN") or shutil.which("fieldcov")
    if not path or not os.path.exists(path):
        pytest.fail("the fieldcov binary is needed: set FIELDCOV_BIN (ctest does)")
    return path
