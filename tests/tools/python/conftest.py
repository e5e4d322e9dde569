# The usv module's pytest suite (docs/python.md), run by CTest with PYTHONPATH=build/python.
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def binary_dir():
    path = os.environ.get("USV_BINARY_DIR")
    if not path:
        pytest.fail("USV_BINARY_DIR is not set (run the suite through ctest)")
    return pathlib.Path(path)


@pytest.fixture(scope="session")
def repo_root():
    return ROOT
