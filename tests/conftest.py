import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def alfred_root() -> Path:
    value = os.environ.get("ALFRED_ROOT")
    if not value or not Path(value).is_dir():
        pytest.skip("ALFRED json_2.1.0 not available: set ALFRED_ROOT to run ALFRED tests")
    return Path(value)
