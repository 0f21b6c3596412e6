"""Small operator splits made the way the make_operator stage makes them (profile smoke, in a temp folder)."""
from __future__ import annotations

from pathlib import Path

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
from omegaconf import DictConfig

ROOT = Path(__file__).resolve().parents[2]


def smoke_cfg(tmp: Path) -> DictConfig:
    """profile=smoke with every path under `tmp`; ALFRED is left out of the leak check (its tree may be
    absent here; its free-form instructions are checked where the pipeline's data exists)."""
    GlobalHydra.instance().clear()
    with initialize_config_dir(str(ROOT / "conf"), version_base=None):
        cfg = compose("config", overrides=["profile=smoke", f"paths.data={tmp}/data", f"paths.reports={tmp}/reports",
                                           "data.operator.leak_check=[gpsr_train,egpsr_train]"])
    GlobalHydra.instance().clear()
    return cfg


def build(tmp: Path) -> DictConfig:
    from voiceplan.pipeline import generate_commands, make_operator

    cfg = smoke_cfg(tmp)
    generate_commands.run(cfg)
    make_operator.run(cfg)
    return cfg


