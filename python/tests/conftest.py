"""Shared by the Python tests: the package under test (build/python on PYTHONPATH, set by CTest)
and the repository's test data."""

import os
import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

SOURCE_DIR = pathlib.Path(os.environ.get("PHOTOGONIO_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def reference_data(name):
    """A file of tests/data (published reference tables, see its README)."""
    return SOURCE_DIR / "tests" / "data" / name


@pytest.fixture
def source_dir():
    return SOURCE_DIR
