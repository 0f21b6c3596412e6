"""Where the project is, also from inside a queued DVC experiment's temporary copy."""
from __future__ import annotations

import os
from pathlib import Path


def project_root() -> Path:
    """The checkout holding dvc.yaml and conf/: the nearest such folder above the cwd."""
    here = Path.cwd().resolve()
    for parent in (here, *here.parents):
        if (parent / "dvc.yaml").exists() and (parent / "conf").is_dir():
            return parent
    return here


def tracking_root() -> Path:
    """The repository whose mlflow.db collects runs.

    Queued `dvc exp run` executes in a temporary copy; DVC sets DVC_ROOT to the parent repository
    there, so runs land in one store instead of vanishing with the copy.
    """
    if os.environ.get("DVC_ROOT"):
        return Path(os.environ["DVC_ROOT"]).resolve()
    return project_root()
