"""The stage runner: one thin Hydra app per stage, run by DVC against params.yaml or by hand against conf/.

`python stages/X.py --from-params` (what dvc.yaml runs) reads params.yaml, which DVC composed from conf/;
`python stages/X.py profile=smoke` composes conf/ directly, and `-m` sweeps (Hydra multirun). Either way
no Hydra output folder is written into the work tree for single runs.

Before the stage's function runs, the hidden temp files that a killed earlier run left under the data
and reports folders are removed (voiceplan.io.remove_stale_temps): DVC would otherwise find an unknown
file inside a directory output and `dvc checkout` would refuse to overwrite it. A multirun's points go through the configured
Hydra launcher (`hydra/launcher=basic|joblib|submitit_local|submitit_slurm|slurm_example`), under an absolute
sweep dir (submitit keeps its job folders there), with one MLflow parent run per sweep.
"""
from __future__ import annotations

import logging
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from omegaconf import DictConfig

from voiceplan.io import remove_stale_temps
from voiceplan.paths import project_root

log = logging.getLogger("voiceplan")

QUIET = ["hydra.output_subdir=null", "hydra/job_logging=stdout", "hydra/hydra_logging=disabled"]


class StageError(Exception):
    """A failure the user can fix (missing data, bad config): reported in one line, exit code 1."""


def clean_stale_outputs(cfg: DictConfig) -> None:
    """Remove temp files of killed writers under the folders stages write (cfg.paths, default data/ reports/)."""
    paths = cfg.get("paths") or {}
    root = project_root()
    folders = [root / str(paths.get(key, key)) for key in ("data", "reports")]
    for path in remove_stale_temps(*folders):
        log.warning("removed %s, a temp file left by a killed run", os.path.relpath(path, root))


def run_stage(fn: Callable[[DictConfig], Any]) -> None:
    import hydra

    argv = sys.argv[1:]
    root = project_root()
    if "--from-params" in argv:
        argv.remove("--from-params")
        config_path, config_name = str(root), "params"
    else:
        config_path, config_name = str(root / "conf"), "config"
    multirun = "-m" in argv or "--multirun" in argv
    # the job is named after the stage script (not this module, where hydra.main is called)
    extra = [*QUIET, f"hydra.job.name={Path(sys.argv[0]).stem}"] + ([] if multirun else ["hydra.run.dir=."])
    if multirun:
        # an absolute sweep dir: submitit's job folders and logs live there, whatever cwd a job gets
        if not any(a.startswith("hydra.sweep.dir=") for a in argv):
            extra.append(f"hydra.sweep.dir={root}/multirun/${{now:%Y-%m-%d_%H-%M-%S}}")
        # one MLflow parent run per sweep, whatever the launcher (basic, joblib, submitit)
        extra.append("+hydra.callbacks.sweep_run._target_=voiceplan.tracking.sweep.SweepRun")
    sys.argv = [sys.argv[0], *argv, *extra]

    def _main(cfg: DictConfig) -> Any:
        clean_stale_outputs(cfg)
        try:
            return fn(cfg)
        except StageError as exc:
            print(f"error: {exc}", file=sys.stderr)
            sys.exit(1)

    hydra.main(version_base=None, config_path=config_path, config_name=config_name)(_main)()
