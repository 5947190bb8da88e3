"""What the Python module's tests share: the CLI and the source tree, and pygmo's tutorial
problems."""

import os
import pathlib

import pytest


@pytest.fixture
def cli():
    return os.environ["COLUMBA_CLI"]


@pytest.fixture
def source_dir():
    return pathlib.Path(os.environ["COLUMBA_SOURCE_DIR"])
