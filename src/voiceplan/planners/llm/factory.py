"""The `llm` family's entry in the planner registry: the one loader of the planning model and the factory
that builds an LLMPlanner from the pipeline's configuration.

Why one loader: the CLI, every evaluation point and the benchmark load the same model the same way (the
prepared checkpoint, the trained adapter when the adaptation uses LoRA, the configured number format and
threads); when each resolved the adapter and the threads itself, three copies could disagree.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from omegaconf import OmegaConf

from voiceplan.arenas.model import Arena
from voiceplan.config import conf_group, pipeline_config, plain
from voiceplan.limits import Limits
from voiceplan.llm.decoding import Decoder
from voiceplan.llm.drafting import DraftingDecoder
from voiceplan.llm.loading import load_or_explain
from voiceplan.llm.models import LoadedModel, ModelUnavailable
from voiceplan.planners.base import Planner
from voiceplan.planners.llm.planner import LLMPlanner
from voiceplan.planners.llm.spec import LLMPlannerSpec


def decoder_class(spec: LLMPlannerSpec) -> type[Decoder]:
    """The decoder a spec plans with: the drafting one (a lone row's guesses, the robot's path) where it
    drafts, else the plain batched one."""
    return DraftingDecoder if spec.draft_tokens > 0 else Decoder


def use_threads(threads: int | None) -> None:
    """torch's thread count for planning (None: leave torch's default)."""
    if threads:
        import torch

        torch.set_num_threads(int(threads))


def adapter_dir(cfg: Any, adaptation: Any, model_name: str) -> Path | None:
    """The trained adapter an adaptation plans with: train.out_dir (stage `train`) when it uses LoRA, else
    None."""
    if not plain(adaptation).get("lora"):
        return None
    return Path(OmegaConf.select(cfg, "train.out_dir") or f"models/{model_name}-lora")


def load_planning_model(cfg: Any, adaptation: Any, *, model: str | Path | None = None,
                        adapter: str | Path | None = None, dtype: str | None = None,
                        threads: int | None = None, untrained_ok: bool = False) -> LoadedModel:
    """The pipeline's model (`cfg.model`, or a prepared checkpoint folder `model`) with, for a LoRA
    adaptation, its adapter (`adapter`, default `adapter_dir`), in the configured number format and thread
    count (`decoding.dtype`, `decoding.threads`; `dtype` and `threads` override them). Anything missing or
    unloadable raises ModelUnavailable, one line naming the stage that makes it; with `untrained_ok` an adapter
    not trained yet means the base model (the benchmark: its times need a model, not a trained one)."""
    model_cfg = plain(cfg.model)
    if model is not None:
        model_cfg = {"name": Path(model).name, "source": str(model), "load_in_4bit": False}
    if adapter is None:
        adapter = adapter_dir(cfg, adaptation, str(model_cfg["name"]))
        if adapter is not None and not (adapter / "adapter_config.json").exists():
            if not untrained_ok:
                raise ModelUnavailable(f"no trained adapter in {adapter}: run `dvc repro train` first")
            adapter = None
    use_threads(threads if threads is not None else OmegaConf.select(cfg, "decoding.threads"))
    return load_or_explain(model_cfg, adapter, str(dtype or OmegaConf.select(cfg, "decoding.dtype") or "auto"))


def llm_planner(arena: Arena | None, *, cfg: Any = None, model: str | Path | None = None,
                adapter: str | Path | None = None, adaptation: Any = None, limits: Limits | None = None,
                drafter: Planner | None = None, **decoding: Any) -> LLMPlanner:
    """The registry's factory: an LLMPlanner as the pipeline builds it (LLMPlannerSpec of `cfg`, default the
    pipeline's configuration) on the model `load_planning_model` loads. `adaptation`: a conf/adaptation name
    or its values (default cfg.adaptation); `limits`: the input bounds (default cfg.limits); `decoding`:
    values over `decoding.*` (the robot's path: conf/decoding/robot.yaml). `drafter`: the planner
    `decoding.draft_plan` names, built by the caller through the registry, so the LLM's own code, and every
    stage that plans with it, does not depend on the rule parser."""
    cfg = cfg if cfg is not None else pipeline_config()
    if adaptation is None:
        adapt = plain(cfg.adaptation)
    elif isinstance(adaptation, str):
        adapt = conf_group("adaptation", adaptation)
    else:
        adapt = plain(adaptation)
    spec = LLMPlannerSpec.from_cfg(cfg, adapt, **decoding)
    if limits is not None:
        spec = dataclasses.replace(spec, limits=limits)
    loaded = load_planning_model(cfg, adapt, model=model, adapter=adapter, dtype=decoding.get("dtype"),
                                 threads=decoding.get("threads"))
    return spec.build(arena, loaded, drafter, decoder_class(spec))
