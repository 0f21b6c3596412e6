"""LLMPlanner: the `llm` entry of voiceplan.planners (hypotheses + semantic map -> the model's JSON plan).

The prompt is the paper's (voiceplan.llm.prompt), with a `retriever` also the `shots` training commands most
like the first hypothesis and their plans (the few-shot adaptations, voiceplan.llm.fewshot); with `gcd` the
answer is constrained to the arena's plan grammar (voiceplan.llm.grammar), so it always parses and names only
known things; without it, an answer that is not a plan becomes the empty plan with reason "unparseable: ..."
and is scored `invalid`.
Commands are planned in batches sorted by prompt length, the shared prompt start read once
(voiceplan.llm.decoding). Before any prompt is rendered each request passes the check every planner shares
(voiceplan.planners.request: map shape, size limits, empty commands); a rendered prompt over
`limits.max_prompt_tokens` is refused too. A refused request costs only its own result, never the batch.
"""
from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.limits import Limits, default_limits
from voiceplan.llm.decoding import Decoder, common_prefix
from voiceplan.llm.fewshot import Retriever, Shot, fewshot_k, retriever_for
from voiceplan.llm.loading import load_or_explain
from voiceplan.llm.models import LoadedModel
from voiceplan.llm.prompt import bound_hypotheses, end_of_turn, plan_text, render_prompt
from voiceplan.planners.base import Planner, PlanResult
from voiceplan.planners.request import refusal
from voiceplan.plans.parse import PlanError, parse_plan

EMPTY_ANSWER = "the model answered with the empty plan: please repeat the command"


class LLMPlanner:
    """Implements voiceplan.planners.base.Planner with a (possibly LoRA-adapted) causal LM."""

    name = "llm"

    def __init__(self, arena: Arena | None, *, loaded: LoadedModel, gcd: bool, prompt_cfg: Mapping[str, Any],
                 max_new_tokens: int = 192, batch_size: int = 16, prefix_cache: bool = True,
                 fast_forward: bool = False, draft_tokens: int = 0, grammar: Mapping[str, Any] | None = None,
                 retriever: Retriever | None = None, shots: int = 0, limits: Limits | None = None,
                 drafter: Planner | None = None, draft_plan_tokens: int = 96) -> None:
        self.arena = arena
        self.drafter = drafter   # a cheap planner whose plan is checked as a guess (batch 1 with drafts only)
        self.limits = limits or default_limits()
        self.retriever = retriever
        self.shots = max(0, int(shots)) if retriever is not None else 0
        self.loaded = loaded
        self.gcd = gcd
        self.prompt_cfg = dict(prompt_cfg)
        self.batch_size = max(1, int(batch_size))
        tok = loaded.tokenizer
        self.decoder = Decoder(loaded.model, tok, stop_ids=stop_ids(tok), max_new_tokens=int(max_new_tokens),
                               prefix_cache=prefix_cache, fast_forward=fast_forward,
                               draft_tokens=max(0, int(draft_tokens)),
                               hint_tokens=max(0, int(draft_plan_tokens)))
        options = dict(grammar or {})
        # the grammar's bounds on free text, applied without GCD too (after parsing): a `say` is what a command
        # can ask, not a speech a transcript dictates
        self.text_bounds = {"text": int(options.get("text_max_chars", 80)),
                            "object_info": int(options.get("info_max_chars", 40)),
                            "person_info": int(options.get("info_max_chars", 40))}
        self.grammar = None
        if gcd:
            from voiceplan.llm.grammar import grammar_for

            self.grammar = grammar_for(arena, loaded.model, tok, grammar)
        self.shared_prefix = shared_prompt_prefix(tok, self.prompt_cfg)

    def examples_for(self, hypotheses: list[str]) -> list[Shot]:
        """The in-context examples for a command: the shots nearest its first hypothesis (as the model sees it:
        bounded), none without a retriever."""
        if not self.shots or self.retriever is None:
            return []
        hyps = bound_hypotheses(hypotheses, self.prompt_cfg).hypotheses
        return self.retriever.nearest(hyps[0] if hyps else "", self.shots)

    def prompt_ids(self, hypotheses: list[str], semantic_map: Mapping[str, Any] | None) -> list[int]:
        text = render_prompt(self.loaded.tokenizer, hypotheses, semantic_map, self.prompt_cfg,
                             shots=self.examples_for(hypotheses))
        return self.loaded.tokenizer(text, add_special_tokens=False)["input_ids"]

    def plan(self, hypotheses: list[str], semantic_map: Mapping[str, Any] | None = None) -> PlanResult:
        return self.plan_batch([(hypotheses, semantic_map)])[0]

    def plan_batch(self, items: Sequence[tuple[list[str], Mapping[str, Any] | None]]) -> list[PlanResult]:
        """Plans in input order; batches are formed longest prompt first so rows of a batch pad little. A
        request the input check refuses, or whose prompt is too long, gets its refusal and is not decoded."""
        results: list[PlanResult | None] = [None] * len(items)
        notes: dict[int, str | None] = {}
        prompts: dict[int, list[int]] = {}
        for i, (hypotheses, semantic_map) in enumerate(items):
            hyps = [hypotheses] if isinstance(hypotheses, str) else hypotheses
            why = refusal(hyps, semantic_map, self.limits)
            if why is not None:
                results[i] = PlanResult(reason=why)
                continue
            ids = self.prompt_ids(list(hyps), semantic_map)
            if len(ids) > self.limits.max_prompt_tokens:
                results[i] = PlanResult(reason=f"the prompt has {len(ids)} tokens, over the limit of "
                                               f"{self.limits.max_prompt_tokens} (max_prompt_tokens in conf/limits)")
                continue
            notes[i], prompts[i] = bound_hypotheses(list(hyps), self.prompt_cfg).note, ids
        order = sorted(prompts, key=lambda i: -len(prompts[i]))
        for start in range(0, len(order), self.batch_size):
            chunk = order[start:start + self.batch_size]
            hint = self.hint_ids(*items[chunk[0]]) if len(chunk) == 1 else None
            answers = self.decoder.generate([prompts[i] for i in chunk], self.grammar, self.shared_prefix, hint)
            for i, answer in zip(chunk, answers):
                results[i] = self._result(answer.text, answer.stopped, notes[i])
        return [r for r in results if r is not None]

    def hint_ids(self, hypotheses: list[str] | str, semantic_map: Mapping[str, Any] | None) -> list[int] | None:
        """The drafter's plan for a command as the model would write it (token ids), for a lone row that drafts;
        None without a drafter, without drafts, or when the drafter finds no plan. Only a guess: the decoder
        keeps the model's own choices (voiceplan.llm.decoding)."""
        if self.drafter is None or self.decoder.draft_tokens <= 0:
            return None
        hyps = [hypotheses] if isinstance(hypotheses, str) else list(hypotheses)
        try:
            guess = self.drafter.plan(hyps, dict(semantic_map) if semantic_map is not None else None)
        except Exception:   # a guess that fails costs speed only, never the model's plan
            return None
        if not guess.actions:
            return None
        return self.loaded.tokenizer(plan_text(guess.plan), add_special_tokens=False)["input_ids"]

    def _result(self, text: str, stopped: bool, note: str | None) -> PlanResult:
        try:
            plan = parse_plan(text.strip())
        except PlanError as exc:
            why = str(exc) if stopped else f"no end of plan within {self.decoder.max_new_tokens} tokens ({exc})"
            return PlanResult(reason=_with_note(f"unparseable: {why}", note), invalid=True)
        if plan.is_empty:
            return PlanResult(reason=_with_note(EMPTY_ANSWER, note))
        over = self._over_text_bound(plan.actions)
        if over is not None:
            return PlanResult(reason=_with_note(f"unparseable: {over}", note), invalid=True)
        return PlanResult(actions=list(plan.actions), note=note)

    def _over_text_bound(self, actions: Sequence[Any]) -> str | None:
        """Which free-text field is longer than the grammar allows (None: all within); GCD cannot write one."""
        for n, action in enumerate(actions):
            for key, limit in self.text_bounds.items():
                value = getattr(action, key, None)
                if isinstance(value, str) and len(value) > limit:
                    return (f"actions.{n}.{key} has {len(value)} characters, over the grammar's bound of {limit} "
                            "(decoding.grammar)")
        return None


def _with_note(reason: str, note: str | None) -> str:
    return f"{reason} ({note})" if note else reason


def stop_ids(tokenizer: Any) -> frozenset[int]:
    """Where a plan ends: the chat template's end-of-turn token and the tokenizer's eos."""
    ids = set(tokenizer(end_of_turn(tokenizer), add_special_tokens=False)["input_ids"][:1])
    if tokenizer.eos_token_id is not None:
        ids.add(int(tokenizer.eos_token_id))
    return frozenset(ids)


def shared_prompt_prefix(tokenizer: Any, prompt_cfg: Mapping[str, Any]) -> list[int]:
    """The token prefix every prompt shares (the system text and the start of the user turn), found by
    rendering two unlike prompts: it follows the chat template, whatever the model."""
    a = render_prompt(tokenizer, ["a"], {"rooms": []}, prompt_cfg)
    b = render_prompt(tokenizer, ["zz yy"], None, prompt_cfg)
    ids_a = tokenizer(a, add_special_tokens=False)["input_ids"]
    ids_b = tokenizer(b, add_special_tokens=False)["input_ids"]
    return ids_a[:common_prefix([ids_a, ids_b])]


# --- the `llm` factory: a planner from the pipeline's configuration -------------------------------------

def use_threads(threads: int | None) -> None:
    """torch's thread count for planning (None: leave torch's default)."""
    if threads:
        import torch

        torch.set_num_threads(int(threads))


def pipeline_config() -> Any:
    """The pipeline's configuration: params.yaml beside conf/ (what DVC ran), else conf/ composed."""
    from omegaconf import OmegaConf

    from voiceplan.paths import conf_dir

    params = conf_dir().parent / "params.yaml"
    if params.is_file():
        return OmegaConf.load(params)
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(conf_dir()), version_base=None):
        return compose("config")


def conf_group(group: str, name: str) -> dict[str, Any]:
    """One option of a conf/ group by name (`conf_group("adaptation", "lora_gcd")`), as plain data; the one
    loader of a group option by name, for the CLI and for dvc.yaml matrix points that name one."""
    import yaml

    from voiceplan.paths import conf_dir

    path = conf_dir() / group / f"{name}.yaml"
    if not path.is_file():
        known = sorted(p.stem for p in (conf_dir() / group).glob("*.yaml"))
        raise ValueError(f"unknown {group} {name!r}; known: {', '.join(known)}")
    return yaml.safe_load(path.read_text(encoding="utf-8"))


@dataclass(frozen=True)
class LLMPlannerSpec:
    """Everything an LLMPlanner is made of besides its arena and loaded model, read from the configuration in
    one place: the registry (`voiceplan plan --planner llm`), every LLM stage (training's dev evaluation,
    every `evaluate*` point) and the benchmark all build their planners from it, so they
    cannot drift apart (a mismatch of this kind was the bug fixed in aa38a49). Vary it with
    `dataclasses.replace` (the benchmark's naive and batch-size variants)."""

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

    @classmethod
    def from_cfg(cls, cfg: Any, adaptation: Mapping[str, Any] | None = None,
                 **decoding_overrides: Any) -> "LLMPlannerSpec":
        """The spec of the pipeline config `cfg` (params.yaml or composed conf/) for `adaptation` (default:
        cfg.adaptation); `decoding_overrides` replace `decoding.*` values (batch_size, fast_forward, ...)."""
        from omegaconf import OmegaConf

        def plain(node: Any) -> Any:
            return OmegaConf.to_container(node, resolve=True) if OmegaConf.is_config(node) else node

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
                   train_cfg=plain(cfg.train) if "train" in cfg else None, limits=limits)

    def build(self, arena: Arena | None, loaded: LoadedModel, drafter: Planner | None = None) -> LLMPlanner:
        """The planner for `arena` (None: ALFRED, each example brings its map) on an already loaded model.
        The retriever (for a `fewshot` block) is built once per process and training file. `drafter`: the
        planner whose plans seed a lone row's drafts (`decoding.draft_plan`, resolved by the caller: see
        `llm_planner`)."""
        retriever = retriever_for(self.fewshot, self.train_cfg or {}) if self.fewshot else None
        return LLMPlanner(arena, loaded=loaded, gcd=self.gcd, prompt_cfg=self.prompt_cfg,
                          max_new_tokens=self.max_new_tokens, batch_size=self.batch_size,
                          prefix_cache=self.prefix_cache, fast_forward=self.fast_forward,
                          draft_tokens=self.draft_tokens, draft_plan_tokens=self.draft_plan_tokens,
                          grammar=self.grammar,
                          retriever=retriever, shots=fewshot_k(self.fewshot), limits=self.limits,
                          drafter=drafter)


def robot_decoding() -> dict[str, Any]:
    """conf/decoding/robot.yaml's own values (over the pipeline's decoding): how one command at a time is
    decoded on the robot's path, for the CLI's single command and the benchmark's batch-1 latency."""
    values = conf_group("decoding", "robot")
    values.pop("defaults", None)
    return values


def llm_planner(arena: Arena | None, *, model: str | Path | None = None, adapter: str | Path | None = None,
                adaptation: str | None = None, cfg: Any = None, limits: Limits | None = None,
                drafter: Planner | None = None, **overrides: Any) -> LLMPlanner:
    """The registry's factory: an LLMPlanner as the pipeline builds it (LLMPlannerSpec), on the prepared
    default model (models/<model.name>), with the trained adapter when the adaptation uses LoRA
    (train.out_dir). `model` (a prepared checkpoint folder) and `adapter` override those; a missing or
    unloadable one raises ModelUnavailable (one line naming its stage). `limits`: the input bounds (default
    conf/limits); `overrides`: decoding values. `drafter`: the planner `decoding.draft_plan` names, built by
    the caller (the CLI and the benchmark, through the registry), so the LLM's own code, and every stage that
    plans with it, does not depend on the rule parser."""
    from omegaconf import OmegaConf

    cfg = cfg if cfg is not None else pipeline_config()
    adapt = conf_group("adaptation", adaptation) if adaptation else OmegaConf.to_container(cfg.adaptation,
                                                                                           resolve=True)
    model_cfg = OmegaConf.to_container(cfg.model, resolve=True)
    if model is not None:
        model_cfg = {"name": Path(model).name, "source": str(model), "load_in_4bit": False}
    if adapter is None and adapt.get("lora"):
        adapter = OmegaConf.select(cfg, "train.out_dir") or f"models/{model_cfg['name']}-lora"
    spec = LLMPlannerSpec.from_cfg(cfg, adapt, **overrides)
    if limits is not None:
        spec = dataclasses.replace(spec, limits=limits)
    use_threads(overrides.get("threads", OmegaConf.select(cfg, "decoding.threads")))
    dtype = overrides.get("dtype", OmegaConf.select(cfg, "decoding.dtype")) or "auto"
    loaded = load_or_explain(model_cfg, adapter, str(dtype))
    return spec.build(arena, loaded, drafter)
