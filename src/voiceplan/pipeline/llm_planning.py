"""What the LLM stages share: the one way to load the trained model and to build their planner (which arena
a split plans in is voiceplan.datasets.splits.arena_key, re-exported here).

Training's dev evaluation and every `evaluate*` point must plan alike (same planner, prompt, GCD setting and,
for the few-shot adaptations, the same retrieval pool: the training set), so all build it here.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.datasets.splits import arena_key
from voiceplan.runner.stage import StageError


def plain(node: Any) -> Any:
    """A config node as plain Python (interpolations resolved); anything else unchanged."""
    return OmegaConf.to_container(node, resolve=True) if isinstance(node, DictConfig) else node


__all__ = ["arena_key", "llm_planner", "load_trained", "plain"]


def llm_planner(cfg: DictConfig, key: str, loaded: Any) -> Any:
    """The LLMPlanner for an arena key (`arena_key`) on an already loaded model, built as every other one is
    (voiceplan.planners.llm.LLMPlannerSpec: the configured prompt, GCD setting, decoding, limits and, when
    the adaptation has a `fewshot` block, its retriever over the training examples, never an evaluation split)."""
    from voiceplan.arenas.model import load_arena
    from voiceplan.planners.llm import LLMPlannerSpec

    arena = None if key == "alfred" else load_arena(cfg.arenas[key])
    try:
        return LLMPlannerSpec.from_cfg(cfg).build(arena, loaded)
    except (FileNotFoundError, ValueError) as exc:   # no training file yet, or bad retriever settings
        raise StageError(str(exc)) from None


def load_trained(cfg: DictConfig, adaptation: Any) -> Any:
    """The pipeline's model with, for a LoRA adaptation, the adapter the `train` stage wrote (train.out_dir),
    in the configured number format and thread count; once per process, whatever the number of splits."""
    from voiceplan.llm.loading import load_or_explain
    from voiceplan.llm.models import ModelUnavailable
    from voiceplan.planners.llm import use_threads

    use_threads(cfg.decoding.get("threads"))
    adapter = Path(cfg.train.out_dir) if adaptation.get("lora") else None
    if adapter is not None and not (adapter / "adapter_config.json").exists():
        raise StageError(f"no trained adapter in {adapter}: run `dvc repro train` first")
    try:
        return load_or_explain(plain(cfg.model), adapter, str(cfg.decoding.dtype))
    except ModelUnavailable as exc:
        raise StageError(str(exc)) from None
