"""Planner speed (`make bench` -> reports/bench/planner.json), all measured in one process on
the same commands and adapter: the naive baseline (one command at a time, plain `model.generate`, fp32 and
again in the planner's number format) against the batched planner (bf16 where the CPU has it, shared prefix
cached) without GCD and with GCD at batch sizes 8/16/32/64, the same batch without the prefix cache, and the
latency of every command on the robot's path (batch 1, GCD: plain, with fast-forward, with fast-forward and
prompt-lookup drafts, and with the robot's decoding, conf/decoding/robot.yaml: those and the rule parser's plan
as a guess). It also records
how many output lines change on a rerun with a fresh planner (must be 0: decoding is deterministic) and
between batch sizes (different shapes round differently in bf16), and how often batched and naive agree.
"""
from __future__ import annotations

import dataclasses
import resource
import statistics
import time
from pathlib import Path
from typing import Any

import torch

from voiceplan.bench.quantiles import p90


def _say(what: str) -> None:
    import sys

    print(f"  planner bench: {what}", file=sys.stderr, flush=True)


def _rss_mb() -> float:
    return round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)


def _quantiles(values: list[float]) -> dict[str, float]:
    return {"median_s_per_plan": round(statistics.median(values), 4), "p90_s_per_plan": round(p90(values), 4)}


def _commands(data_dir: Path, n: int, split: str) -> list[Any]:
    from voiceplan.datasets.splits import load_examples

    path = data_dir / "commands" / f"{split}.jsonl"
    return load_examples(path)[:n] if path.is_file() else []


def _naive(loaded: Any, planner: Any, items: list[tuple[list[str], Any]]) -> tuple[list[dict], dict[str, Any]]:
    """One command at a time with transformers' own greedy generate, fp32, no cache reuse, no grammar."""
    stops = sorted(planner.decoder.stop_ids)
    times, records, new_tokens, prompt_tokens = [], [], 0, 0
    for hyps, smap in items:
        start = time.perf_counter()
        ids = torch.tensor([planner.prompt_ids(hyps, smap)])
        with torch.inference_mode():
            out = loaded.model.generate(ids, attention_mask=torch.ones_like(ids), do_sample=False,
                                        max_new_tokens=planner.decoder.max_new_tokens, eos_token_id=stops,
                                        pad_token_id=loaded.tokenizer.pad_token_id)
        new = out[0, ids.shape[1]:].tolist()
        stopped = bool(new) and new[-1] in stops
        text = loaded.tokenizer.decode([t for t in new if t not in stops], skip_special_tokens=True)
        records.append(planner._result(text, stopped, None).to_record(0))
        times.append(time.perf_counter() - start)
        new_tokens += len(new)
        prompt_tokens += ids.shape[1]
    total = sum(times)
    return records, {"plans": len(items), "total_s": round(total, 2), **_quantiles(times),
                     "plans_per_s": round(len(items) / total, 3), "prompt_tokens": prompt_tokens,
                     "new_tokens": new_tokens, "tokens_per_s_overall": round((prompt_tokens + new_tokens) / total, 1),
                     "peak_rss_mb": _rss_mb()}


def _batched(planner: Any, items: list[tuple[list[str], Any]]) -> tuple[list[dict], dict[str, Any]]:
    from voiceplan.llm.decoding import Timings

    planner.decoder.timings = Timings()
    planner.decoder.calls = []
    size = planner.batch_size
    start = time.perf_counter()
    results = planner.plan_batch(items)  # all at once, as evaluation hands them over
    total = time.perf_counter() - start
    records = [r.to_record(0) for r in results]
    t = planner.decoder.timings
    n_batches = len(planner.decoder.calls)
    # a plan's cost: its batch's time shared by the batch's rows
    per_plan = [seconds / rows for rows, seconds in planner.decoder.calls for _ in range(rows)]
    return records, {
        "plans": len(items), "batch_size": size, "batches": n_batches, "total_s": round(total, 2), **_quantiles(per_plan),
        "plans_per_s": round(len(items) / total, 3),
        "prefill_tokens": t.prefill_tokens, "prefix_tokens_reused": t.prefix_reused,
        "prefill_tokens_per_s": round(t.prefill_tokens / t.prefill_s, 1) if t.prefill_s else None,
        "decode_tokens": t.decode_tokens, "decode_steps": t.decode_steps,
        "decode_tokens_per_s": round(t.decode_tokens / t.decode_s, 1) if t.decode_s else None,
        "gcd_s": round(t.grammar_s, 3),
        "gcd_overhead_ms_per_token": round(1000 * t.grammar_s / t.decode_tokens, 3) if t.decode_tokens else None,
        "peak_rss_mb": _rss_mb()}


def _latency(planner: Any, items: list[tuple[list[str], Any]]) -> tuple[list[dict], dict[str, Any]]:
    """One command at a time through `planner.plan` (the robot's path), with the plans it made: the latency
    quantiles, the model passes after the prompt's own (`passes` in all; per command: the median, and how
    many commands needed none, their whole plan checked in the prompt's pass)."""
    times, records, passes = [], [], []
    timings = planner.decoder.timings
    for hyps, smap in items:
        before = timings.decode_steps
        start = time.perf_counter()
        records.append(planner.plan(hyps, smap).to_record(0))
        times.append(time.perf_counter() - start)
        passes.append(timings.decode_steps - before)
    return records, {"commands": len(items), "p50_s": round(statistics.median(times), 3),
                     "p90_s": round(p90(times), 3),
                     "passes": sum(passes), "passes_per_command_median": statistics.median(passes),
                     "commands_without_a_pass": sum(n == 0 for n in passes)}


def _agreement(a: list[dict], b: list[dict]) -> float:
    return round(sum(x["actions"] == y["actions"] for x, y in zip(a, b)) / max(1, len(a)), 4)


def _changed(a: list[dict], b: list[dict]) -> int:
    """Commands whose whole output line (actions, reason, note) differs."""
    return sum(x != y for x, y in zip(a, b))


def bench_planner(data_dir: Path, n: int = 64, split: str = "gpsr2024_unseen", cfg: Any = None,
                  sizes: tuple[int, ...] = (8, 16, 32, 64)) -> dict[str, Any]:
    """See the module doc. The model and adapter are the pipeline's (adapter only where trained)."""
    from omegaconf import OmegaConf

    from voiceplan.arenas.model import load_arena
    from voiceplan.config import option_values, pipeline_config
    from voiceplan.llm.fewshot import fewshot_k
    from voiceplan.llm.models import ModelUnavailable
    from voiceplan.llm.numerics import choose_dtype
    from voiceplan.planners.llm.factory import adapter_dir, decoder_class, load_planning_model
    from voiceplan.planners.llm.spec import LLMPlannerSpec
    from voiceplan.planners.registry import draft_planner

    examples = _commands(data_dir, n, split)
    if not examples:
        return {"skipped": f"no {split} commands under {data_dir}: run `make repro` first"}
    cfg = cfg if cfg is not None else pipeline_config()
    model_cfg = OmegaConf.to_container(cfg.model, resolve=True)
    adapter = adapter_dir(cfg, cfg.adaptation, str(model_cfg["name"]))
    adapter = adapter if adapter is not None and (adapter / "adapter_config.json").is_file() else None
    decoding = OmegaConf.to_container(cfg.decoding, resolve=True)
    arena = load_arena(cfg.arenas[cfg.data.commands.splits[split].arena])
    items = [(e.hypotheses or [e.command], e.map) for e in examples]
    base = LLMPlannerSpec.from_cfg(cfg)   # the pipeline's planner; each path below changes only what it names

    def planner(loaded: Any, drafter: Any = None, **changes: Any) -> Any:
        spec = dataclasses.replace(base, **{"fast_forward": False, **changes})
        return spec.build(arena, loaded, drafter, decoder_class(spec))
    choice = choose_dtype(str(decoding["dtype"]))
    compute = str(choice.dtype).removeprefix("torch.")
    try:
        fp32 = load_planning_model(cfg, cfg.adaptation, dtype="fp32", untrained_ok=True)
    except ModelUnavailable as exc:
        return {"skipped": str(exc)}
    result: dict[str, Any] = {"model": model_cfg["name"], "adapter": str(adapter) if adapter else "none (untrained base model)",
                              "adaptation": str(OmegaConf.select(cfg, "adaptation.name")),
                              "retrieved_examples": fewshot_k(base.fewshot) if base.fewshot else 0,
                              "split": split, "threads": torch.get_num_threads(), "compute_dtype": compute,
                              "dtype_choice": choice.record()}
    _say("naive fp32, one at a time")
    naive_planner = planner(fp32, gcd=False, batch_size=1, prefix_cache=False)
    naive_records, result["naive_fp32_one_at_a_time"] = _naive(fp32, naive_planner, items)
    size = int(decoding["batch_size"])
    # batching alone, in the same number format as naive: bf16 rounds a row's logits differently with its
    # batch's shape, fp32 does not (enough to flip a greedy choice), so this is the batched code's own agreement
    _say(f"batched {size}, no GCD, fp32")
    plain_fp32_records, result["batched_fp32"] = _batched(planner(fp32, gcd=False, batch_size=size), items)
    del fp32, naive_planner
    loaded = load_planning_model(cfg, cfg.adaptation, dtype=compute, untrained_ok=True)
    if compute != "float32":
        # the same generate in the planner's number format: what batching alone changes (agreement below)
        _say(f"naive {compute}, one at a time")
        naive_same = planner(loaded, gcd=False, batch_size=1, prefix_cache=False)
        naive_same_records, result[f"naive_{compute}_one_at_a_time"] = _naive(loaded, naive_same, items)
    else:
        naive_same_records = naive_records
    _say(f"batched {size}, no GCD")
    plain = planner(loaded, gcd=False, batch_size=size)
    plain_records, result["batched"] = _batched(plain, items)
    by_size: dict[int, list[dict]] = {}
    sweep: dict[str, Any] = {}
    naive_s = result["naive_fp32_one_at_a_time"]["total_s"]
    for b in sizes:
        _say(f"batched {b}, GCD")
        gcd = planner(loaded, gcd=True, batch_size=b)
        by_size[b], row = _batched(gcd, items)
        sweep[str(b)] = {**row, "speedup_vs_naive_fp32": round(naive_s / row["total_s"], 2)}
    result["batched_gcd_by_batch_size"] = sweep
    result["batched_gcd"] = sweep.get(str(size)) or _batched(planner(loaded, gcd=True, batch_size=size), items)[1]
    gcd_records = by_size.get(size) or by_size[sizes[0]]
    _say(f"batched {size}, GCD, again (a fresh planner: is a rerun byte-identical?)")
    again, _ = _batched(planner(loaded, gcd=True, batch_size=size), items)
    _say(f"batched {size}, GCD, no prefix cache")
    no_prefix = planner(loaded, gcd=True, batch_size=size, prefix_cache=False)
    _, result["batched_gcd_no_prefix_cache"] = _batched(no_prefix, items)
    _say("batch 1 (GCD; then with fast-forward), every command")
    one_records, result["deployed_batch1_gcd_latency"] = _latency(
        planner(loaded, gcd=True, batch_size=1), items)
    ff_planner = planner(loaded, gcd=True, batch_size=1, fast_forward=True)
    ff_records, result["deployed_batch1_gcd_fast_forward_latency"] = _latency(ff_planner, items)
    robot = option_values("decoding", "robot")   # conf/decoding/robot.yaml: fast-forward, prompt-lookup drafts, a guessed plan
    plan_drafts = robot.pop("draft_plan", None)
    _say(f"batch 1, GCD, fast-forward and prompt lookup ({robot}), every command")
    lookup_planner = planner(loaded, gcd=True, batch_size=1, **robot)
    lookup_records, latency = _latency(lookup_planner, items)
    result["deployed_batch1_gcd_lookup_latency"] = {**latency, "decoding": robot}
    _say(f"batch 1, GCD, the robot's decoding (also the {plan_drafts} planner's plan as a guess), every command")
    robot_planner = planner(loaded, drafter=draft_planner(plan_drafts, arena), gcd=True,
                            batch_size=1, **robot)
    robot_records, latency = _latency(robot_planner, items)
    result["deployed_batch1_gcd_robot_latency"] = {**latency, "decoding": {**robot, "draft_plan": plan_drafts}}
    best = max(sweep.values(), key=lambda r: r["plans_per_s"])
    result["speedup"] = round(naive_s / result["batched_gcd"]["total_s"], 2)
    result["speedup_best_batch_size"] = {"batch_size": best["batch_size"],
                                         "vs_naive_fp32": round(naive_s / best["total_s"], 2)}
    if compute != "float32":
        same_s = result[f"naive_{compute}_one_at_a_time"]["total_s"]
        result["speedup_best_batch_size"][f"vs_naive_{compute}"] = round(same_s / best["total_s"], 2)
    result["speedup_without_gcd"] = round(naive_s / result["batched"]["total_s"], 2)
    result["agreement_with_naive"] = {"batched_fp32_vs_naive_fp32": _agreement(naive_records, plain_fp32_records),
                                      "batched_vs_naive_fp32": _agreement(naive_records, plain_records),
                                      f"batched_vs_naive_{compute}": _agreement(naive_same_records, plain_records),
                                      "batched_gcd_vs_naive_fp32": _agreement(naive_records, gcd_records)}
    result["determinism"] = {
        "rerun_changed_lines": _changed(gcd_records, again),
        "changed_vs_batch_16": {f"batch_{b}": _changed(by_size[16], recs)
                                for b, recs in (("1", one_records), ("1_fast_forward", ff_records),
                                                ("1_lookup", lookup_records), ("1_robot", robot_records),
                                                *((str(k), v) for k, v in by_size.items() if k != 16))}
        if 16 in by_size else {},
        "commands": len(items)}
    result["parseable_share"] = {name: round(sum(not r.get("reason", "").startswith("unparseable") for r in recs)
                                             / len(recs), 4)
                                 for name, recs in (("naive", naive_records), ("batched", plain_records),
                                                    ("batched_gcd", gcd_records))}
    # what was planned: a benchmark of empty answers times prefill alone
    result["plans"] = {name: {"empty_share": round(sum(not r["actions"] for r in recs) / len(recs), 4),
                              "mean_actions": round(sum(len(r["actions"]) for r in recs) / len(recs), 2)}
                       for name, recs in (("naive", naive_records), ("batched_gcd", gcd_records))}
    result["peak_rss_mb"] = _rss_mb()
    return result
