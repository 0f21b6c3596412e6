"""LLMPlannerSpec: everything an LLMPlanner is made of besides its arena and loaded model, read from the
pipeline's configuration in one place.

The registry (`voiceplan plan --planner llm`), every LLM evaluation point, training's dev evaluation and the
benchmark all build their planners from it, so they cannot drift apart (a mismatch of this kind was the bug
fixed in aa38a49). Vary it with `dataclasses.replace` (the benchmark's naive and batch-size variants).
"""
from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.config import plain
from voiceplan.limits import Limits
from voiceplan.llm.decoding import Decoder
from voiceplan.llm.fewshot import fewshot_k, retriever_for
from voiceplan.llm.models import LoadedModel
from voiceplan.planners.base import Planner
from voiceplan.planners.llm.planner import LLMPlanner


@dataclass(frozen=True)
class LLMPlannerSpec:
    """The LLM planner's settings: the adaptation's grammar switch and retrieval block, the prompt, the
    decoding values and the input limits (see LLMPlanner for each)."""

    gcd: bool
    prompt_cfg: Mapping[str, Any]
    max_new_tokens: int = 192
    batch_size: int = 16
    prefix_cache: bool = True
    fast_forward: bool = False
    draft_tokens: int = 0
    draft_plan_tokens: int = 96   # of the drafter's plan, the most tokens checked in one pass
    grammar: Mapping[str, Any] | None = None
    fewshot: Mapping[str, Any] | None = None   # the adaptation's retrieval block (None: no retrieved examples)
    train_cfg: Mapping[str, Any] | None = None  # where retrieval's pool is: train.data without the dev slice
    limits: Limits | None = None
    dtype: str = "auto"           # decoding.dtype: the number format asked for (voiceplan.llm.numerics)

    @classmethod
    def from_cfg(cls, cfg: Any, adaptation: Mapping[str, Any] | None = None,
                 **decoding_overrides: Any) -> "LLMPlannerSpec":
        """The spec of the pipeline config `cfg` (params.yaml or composed conf/) for `adaptation` (default:
        cfg.adaptation); `decoding_overrides` replace `decoding.*` values (batch_size, fast_forward, ...)."""
        adapt = plain(adaptation if adaptation is not None else cfg.adaptation)
        decoding = {**(plain(cfg.decoding) if "decoding" in cfg else {}), **decoding_overrides}
        limits = None
        if "limits" in cfg and cfg.limits is not None:
            known = {f.name for f in dataclasses.fields(Limits)}
            limits = Limits(**{k: int(v) for k, v in plain(cfg.limits).items() if k in known})
        return cls(gcd=bool(adapt.get("gcd")), prompt_cfg=plain(cfg.prompt),
                   max_new_tokens=int(decoding.get("max_new_tokens", 192)),
                   batch_size=int(decoding.get("batch_size", 16)),
                   prefix_cache=bool(decoding.get("prefix_cache", True)),
                   fast_forward=bool(decoding.get("fast_forward", False)),
                   draft_tokens=int(decoding.get("draft_tokens", 0)),
                   draft_plan_tokens=int(decoding.get("draft_plan_tokens", 96)),
                   grammar=decoding.get("grammar"), fewshot=adapt.get("fewshot") or None,
                   train_cfg=plain(cfg.train) if "train" in cfg else None, limits=limits,
                   dtype=str(decoding.get("dtype") or "auto"))

    def build(self, arena: Arena | None, loaded: LoadedModel, drafter: Planner | None = None,
              decoder_class: type[Decoder] = Decoder) -> LLMPlanner:
        """The planner for `arena` (None: ALFRED, each example brings its map) on an already loaded model.
        The retriever (for a `fewshot` block) is built once per process and training file. `drafter`: the
        planner whose plans seed a lone row's drafts (`decoding.draft_plan`, resolved through the registry by
        the caller), so the LLM's own code does not depend on the rule parser. `decoder_class`: a drafting one
        (voiceplan.llm.drafting) where the spec drafts, chosen by the factory."""
        retriever = retriever_for(self.fewshot, self.train_cfg or {}) if self.fewshot else None
        return LLMPlanner(arena, loaded=loaded, gcd=self.gcd, prompt_cfg=self.prompt_cfg,
                          max_new_tokens=self.max_new_tokens, batch_size=self.batch_size,
                          prefix_cache=self.prefix_cache, fast_forward=self.fast_forward,
                          draft_tokens=self.draft_tokens, draft_plan_tokens=self.draft_plan_tokens,
                          grammar=self.grammar,
                          retriever=retriever, shots=fewshot_k(self.fewshot), limits=self.limits,
                          drafter=drafter, dtype=self.dtype, decoder_class=decoder_class)
