"""Small operator splits made the way the make_operator stage makes them (profile smoke, in a temp folder)."""
from __future__ import annotations

import os
from pathlib import Path

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
from omegaconf import DictConfig

ROOT = Path(__file__).resolve().parents[2]


def with_alfred() -> bool:
    """ALFRED's tree is there (ALFRED_ROOT): its training split joins the leak check."""
    return bool(os.environ.get("ALFRED_ROOT")) and Path(os.environ["ALFRED_ROOT"]).is_dir()


def smoke_cfg(tmp: Path) -> DictConfig:
    """profile=smoke with every path under `tmp`; without ALFRED's tree, alfred_train leaves the leak check."""
    overrides = ["profile=smoke", f"paths.data={tmp}/data", f"paths.reports={tmp}/reports"]
    if not with_alfred():
        overrides.append("data.operator.leak_check=[gpsr_train,egpsr_train]")
    GlobalHydra.instance().clear()
    with initialize_config_dir(str(ROOT / "conf"), version_base=None):
        cfg = compose("config", overrides=overrides)
    GlobalHydra.instance().clear()
    return cfg


def build(tmp: Path) -> DictConfig:
    from voiceplan.pipeline import convert_alfred, generate_commands, make_operator

    cfg = smoke_cfg(tmp)
    generate_commands.run(cfg)
    if with_alfred():
        convert_alfred.run(cfg)
    make_operator.run(cfg)
    return cfg
