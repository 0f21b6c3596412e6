"""The operator tests' shared data: built once per session."""
from __future__ import annotations

import pytest
from omegaconf import DictConfig

from operator_smoke import build


@pytest.fixture(scope="session")
def operator_data(tmp_path_factory) -> DictConfig:
    """The smoke profile's generated splits and operator splits, built once per session."""
    return build(tmp_path_factory.mktemp("operator"))
