"""What the LLM stages share: which arena a split plans in, and the one way to build their planner.

Training's dev evaluation, `plan_eval` and `evaluate` must plan alike (same planner, prompt, GCD setting and,
for the few-shot adaptations, the same retrieval pool: the training set), so all build it here.
"""
from __future__ import annotations

from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.runner.stage import StageError


def plain(node: Any) -> Any:
    """A config node as plain Python (interpolations resolved); anything else unchanged."""
    return OmegaConf.to_container(node, resolve=True) if isinstance(node, DictConfig) else node


def arena_key(cfg: DictConfig, split: str) -> str:
    """Which arena a split's commands live in (`seen`, `unseen`), or `alfred` (each scene its own world)."""
    if split in cfg.data.commands.splits:
        return str(cfg.data.commands.splits[split].arena)
    if split in cfg.data.operator.eval_splits:
        return str(cfg.data.operator.eval_splits[split].arena)
    if split == cfg.data.operator.train.split:
        return str(cfg.data.operator.train.arena)
    return "alfred"


def llm_planner(cfg: DictConfig, key: str, loaded: Any) -> Any:
    """The LLMPlanner for an arena key (`arena_key`) on an already loaded model, with the configured prompt,
    GCD setting, decoding (`conf/decoding`) and, when the adaptation has a `fewshot` block, its retriever
    over the training examples (`train.data` without the dev slice; never an evaluation split)."""
    from voiceplan.arenas.model import load_arena
    from voiceplan.llm.fewshot import fewshot_k, retriever_for
    from voiceplan.planners.llm import LLMPlanner

    decoding = plain(cfg.decoding)
    arena = None if key == "alfred" else load_arena(cfg.arenas[key])
    fewshot = plain(cfg.adaptation.get("fewshot"))
    try:
        retriever = retriever_for(fewshot, plain(cfg.train)) if fewshot else None
    except (FileNotFoundError, ValueError) as exc:   # no training file yet, or bad retriever settings
        raise StageError(str(exc)) from None
    return LLMPlanner(arena, loaded=loaded, gcd=bool(cfg.adaptation.gcd), prompt_cfg=plain(cfg.prompt),
                      max_new_tokens=int(decoding["max_new_tokens"]), batch_size=int(decoding["batch_size"]),
                      prefix_cache=bool(decoding["prefix_cache"]), fast_forward=bool(decoding["fast_forward"]),
                      grammar=decoding.get("grammar"), retriever=retriever, shots=fewshot_k(fewshot))
