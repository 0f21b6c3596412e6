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


def pytest_configure(config):
    """Each test process logs to its own throwaway MLflow store: two xdist workers creating the repository's
    mlflow.db at once race in MLflow's schema migration (a fresh clone has no store yet)."""
    import os
    import tempfile

    worker = os.environ.get("PYTEST_XDIST_WORKER", "main")
    store = Path(tempfile.mkdtemp(prefix=f"voiceplan-mlflow-{worker}-")) / "mlflow.db"
    os.environ["MLFLOW_TRACKING_URI"] = f"sqlite:///{store}"
