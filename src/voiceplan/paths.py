"""Where the project is: its root, its conf/ folder, its tracking store.

The lowest layer (standard library only), so tracking, the stage runner and the arenas all find the
checkout the same way, also from inside a queued DVC experiment's temporary copy.
"""
from __future__ import annotations

import os
from pathlib import Path


def _root_above(start: Path) -> Path | None:
    for parent in (start, *start.parents):
        if (parent / "dvc.yaml").exists() and (parent / "conf").is_dir():
            return parent
    return None


def project_root() -> Path:
    """The checkout holding dvc.yaml and conf/: the nearest such folder above the cwd (else the cwd)."""
    here = Path.cwd().resolve()
    return _root_above(here) or here


def conf_dir() -> Path:
    """The project's `conf/` folder: $VOICEPLAN_CONF, else that of the checkout above the cwd, else that of
    the checkout this (editable) install lives in."""
    if os.environ.get("VOICEPLAN_CONF"):
        return Path(os.environ["VOICEPLAN_CONF"])
    for start in (Path.cwd().resolve(), Path(__file__).resolve()):
        root = _root_above(start)
        if root is not None:
            return root / "conf"
    raise FileNotFoundError("cannot find the voiceplan conf/ folder; set VOICEPLAN_CONF")


def tracking_root() -> Path:
    """The repository whose mlflow.db collects runs.

    Queued `dvc exp run` executes in a temporary copy; DVC sets DVC_ROOT to the parent repository
    there, so runs land in one store instead of vanishing with the copy.
    """
    if os.environ.get("DVC_ROOT"):
        return Path(os.environ["DVC_ROOT"]).resolve()
    return project_root()
