"""The one reader of the pipeline's configuration: params.yaml (what DVC ran) or `conf/` composed, one option
of a conf group by name, and config nodes as plain data.

Why one module: the CLI, the stages, training and the benchmarks each read configuration; when each did it
its own way (seven places), an option chosen by name in one (`--adaptation lora_gcd`) could mean something
else in another. Everything here reads files only: no model, no planner.
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from omegaconf import OmegaConf

from voiceplan.paths import conf_dir


def plain(node: Any) -> Any:
    """A config node (DictConfig or ListConfig) as plain Python, interpolations resolved; anything else
    unchanged."""
    return OmegaConf.to_container(node, resolve=True) if OmegaConf.is_config(node) else node


def pipeline_config() -> Any:
    """The pipeline's configuration: params.yaml beside conf/ (what DVC ran), else conf/ composed."""
    params = conf_dir().parent / "params.yaml"
    if params.is_file():
        return OmegaConf.load(params)
    return composed()


def composed(overrides: Sequence[str] = ()) -> Any:
    """conf/ composed as `dvc exp run` composes it, with Hydra `overrides` (`["asr=base"]`); a missing option
    is a ValueError naming it. Hydra's global state is cleared before and after, so callers never see it."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra
    from hydra.errors import MissingConfigException

    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(conf_dir().resolve()), version_base=None):
            return compose("config", overrides=list(overrides))
    except MissingConfigException as exc:
        raise ValueError(str(exc)) from None
    finally:
        GlobalHydra.instance().clear()


def conf_options(group: str) -> list[str]:
    """The option names a conf group defines (`conf_options("adaptation")`: none, gcd, lora, ...)."""
    return sorted(p.stem for p in (conf_dir() / group).glob("*.yaml"))


def conf_group(group: str, name: str) -> dict[str, Any]:
    """One option of a conf/ group by name (`conf_group("adaptation", "lora_gcd")`), as plain data; for the CLI
    and for dvc.yaml matrix points that name one (a matrix can only override values in params.yaml)."""
    import yaml

    path = conf_dir() / group / f"{name}.yaml"
    if not path.is_file():
        raise ValueError(f"unknown {group} {name!r}; known: {', '.join(conf_options(group))}")
    return yaml.safe_load(path.read_text(encoding="utf-8"))


def option_values(group: str, name: str) -> dict[str, Any]:
    """An option's own values, without its Hydra `defaults` list: what it sets over the group's default
    (conf/decoding/robot.yaml: how the robot's path decodes one command at a time)."""
    values = conf_group(group, name)
    values.pop("defaults", None)
    return values
