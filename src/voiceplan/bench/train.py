"""Training speed (`make bench` -> reports/bench/train.json): each lever of the training step, one at a time.

Every variant trains the pipeline's model (`conf/model`, SmolLM2-135M by default) with the pipeline's LoRA
recipe on the same real training records (the first examples of the stage's own seeded order), in one process
on one machine, for a few optimizer steps of the same number of examples; the first two steps are a warm-up
and are not timed. It starts from the plain trl path (SFTTrainer's own loss, fp32: what trl runs on a CPU), then the
project's previous path (voiceplan.training.loss, fp32, batch 2 x 4 accumulation), then adds one lever at a
time: bf16 autocast, the shared prefix (voiceplan.training.batching), one micro-batch of 8 instead of 2 x 4,
the rows' pass after the prefix as plain causal attention (voiceplan.training.prefix_attention), one thread.
Model FLOPs are counted on the tokens each variant actually computes (the shared prefix once, padding
included), as 2 (forward) + 2 (input gradients) FLOPs per weight and token for the frozen linear layers, the
LM head on the positions the variant projects, and the attention scores; they are reported as a share of the
GEMM rate measured in the same run at the model's shape. A fixed batch checks that the variants compute the
same loss.
"""
from __future__ import annotations

import dataclasses
import sys
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import torch

# (name, what changes from the previous row); each row inherits the one above it
VARIANTS: tuple[tuple[str, dict[str, Any]], ...] = (
    ("trl_plain", {"trainer": "trl", "dtype": "fp32", "share_prefix": False, "batch_size": 2, "grad_accum": 4,
                   "causal_prefix": False}),
    ("previous_path", {"trainer": "ours"}),
    ("+bf16_autocast", {"dtype": "bf16"}),
    ("+shared_prefix", {"share_prefix": True}),
    ("+micro_batch_8", {"batch_size": 8, "grad_accum": 1}),
    ("+causal_prefix_attention", {"causal_prefix": True}),
    ("+one_thread", {"threads": 1}),
)
GEMM_SHAPE = (600, 576, 1536)


def _say(what: str) -> None:
    print(f"  train bench: {what}", file=sys.stderr, flush=True)


def gemm_gflops(dtype: torch.dtype, threads: int, shape: tuple[int, int, int] = GEMM_SHAPE, reps: int = 20) -> float:
    """Best-of-`reps` GEMM throughput at one of the model's shapes with `threads` threads (GFLOP/s)."""
    from voiceplan.llm.numerics import gemm_seconds

    m, k, n = shape
    return 2 * m * k * n / gemm_seconds(dtype, shape, reps, threads=threads) / 1e9


def model_shape(model: Any) -> dict[str, int]:
    """What the FLOP count needs: frozen linear weights of the decoder, hidden size, layers, vocabulary."""
    config = model.config
    linear = sum(m.weight.numel() for name, m in model.named_modules()
                 if isinstance(m, torch.nn.Linear) and "lm_head" not in name)
    return {"linear_params": int(linear), "hidden": int(config.hidden_size), "layers": int(config.num_hidden_layers),
            "vocab": int(config.vocab_size)}


def step_flops(batch: Mapping[str, int], shape: Mapping[str, int]) -> float:
    """Training FLOPs of one micro-batch: forward + input gradients (the base is frozen), 4 per weight-token."""
    rows, width, prefix, head = batch["rows"], batch["width"], batch["prefix"], batch["head_tokens"]
    own = width - prefix
    tokens = prefix + rows * own
    linear = 4 * shape["linear_params"] * tokens
    lm_head = 4 * shape["hidden"] * shape["vocab"] * head
    # causal attention scores and values: 2 matmuls of 2 FLOPs, about half the pairs, times 2 for backward
    pairs = prefix * prefix / 2 + rows * own * (prefix + own / 2)
    attention = 2 * 2 * 2 * shape["layers"] * shape["hidden"] * pairs
    return float(linear + lm_head + attention)


def _counting(trainer_cls: type, own_loss: bool) -> type:
    """The trainer class, recording the shape of every micro-batch it computes."""
    from voiceplan.training.loss import IGNORE, shared_prefix_length

    class Counting(trainer_cls):  # type: ignore[misc, valid-type]
        batches: list[dict[str, int]]

        def compute_loss(self, model: Any, inputs: dict[str, Any], *args: Any, **kwargs: Any) -> Any:
            ids, labels = inputs["input_ids"], inputs["labels"]
            rows, width = ids.shape
            prefix = 0
            if own_loss and getattr(self, "prefix_groups", None) is not None:
                prefix = shared_prefix_length(ids, labels, inputs.get("attention_mask"))
                prefix = prefix if prefix >= 16 else 0
            scored = int((labels[:, 1:] != IGNORE).sum())
            real = int(inputs["attention_mask"].sum()) if "attention_mask" in inputs else rows * width
            self.batches.append({"rows": rows, "width": width, "prefix": prefix, "real_tokens": real,
                                 "scored": scored, "head_tokens": scored if own_loss else rows * width})
            return super().compute_loss(model, inputs, *args, **kwargs)

    Counting.batches = []
    return Counting


class _StepClock:
    """A TrainerCallback timing each optimizer step (wall clock)."""

    def __init__(self) -> None:
        from transformers import TrainerCallback

        clock = self

        class Callback(TrainerCallback):
            def on_step_begin(self, args: Any, state: Any, control: Any, **kw: Any) -> None:
                clock.started = time.perf_counter()

            def on_step_end(self, args: Any, state: Any, control: Any, **kw: Any) -> None:
                clock.seconds.append(time.perf_counter() - clock.started)

        self.started = 0.0
        self.seconds: list[float] = []
        self.callback = Callback()


def _run_variant(settings: Mapping[str, Any], model_cfg: Mapping[str, Any], records: list[dict[str, str]],
                 spec: Any, steps: int, work_dir: str, seed: int, warmup: int) -> dict[str, Any]:
    from datasets import Dataset
    from trl import SFTTrainer

    from voiceplan.llm.models import load_model
    from voiceplan.training.loss import completion_loss_trainer
    from voiceplan.training.sft import lora_config, sft_config

    threads = int(settings.get("threads") or torch.get_num_threads())
    torch.set_num_threads(threads)
    spec = dataclasses.replace(spec, batch_size=int(settings["batch_size"]), grad_accum=int(settings["grad_accum"]),
                               max_steps=steps, eval_every=10_000, share_prefix=bool(settings["share_prefix"]))
    bf16 = settings["dtype"] == "bf16"
    loaded = load_model(model_cfg, dtype="fp32")
    shape = model_shape(loaded.model)
    clock = _StepClock()
    ours = settings["trainer"] == "ours"
    kwargs: dict[str, Any] = dict(
        model=loaded.model, processing_class=loaded.tokenizer, peft_config=lora_config(spec),
        args=sft_config(spec, work_dir=Path(work_dir), bf16=bf16, cuda=False, four_bit=False,
                        seed=seed),
        train_dataset=Dataset.from_list([{"prompt": r["prompt"], "completion": r["completion"]} for r in records]),
        callbacks=[clock.callback])
    if ours:
        cls = _counting(completion_loss_trainer(), own_loss=True)
        kwargs.update(autocast_dtype=torch.bfloat16 if bf16 else None, batch_seed=seed,
                      causal_prefix=bool(settings["causal_prefix"]),
                      prefix_groups=[r["group"] for r in records] if spec.share_prefix else None)
    else:
        cls = _counting(SFTTrainer, own_loss=False)
    cls.batches = []
    trainer = cls(**kwargs)
    trainer.args.save_strategy = "no"
    result = trainer.train()
    skip = warmup if len(clock.seconds) > warmup else 0
    per_step = clock.seconds[skip:]
    micro = spec.batch_size * spec.grad_accum
    timed_batches = cls.batches[skip * spec.grad_accum:]
    seconds = sum(per_step)
    computed = sum(b["prefix"] + b["rows"] * (b["width"] - b["prefix"]) for b in timed_batches)
    flops = sum(step_flops(b, shape) for b in timed_batches)
    padded = sum(b["rows"] * b["width"] for b in timed_batches)
    real = sum(b["real_tokens"] for b in timed_batches)
    losses = [h["loss"] for h in trainer.state.log_history if "loss" in h]
    return {"settings": dict(settings), "threads": threads, "timed_steps": len(per_step),
            "s_per_step": round(seconds / len(per_step), 2), "examples_per_step": micro,
            "examples_per_s": round(micro * len(per_step) / seconds, 3),
            "tokens_per_s": round(real / seconds, 1), "computed_tokens_per_s": round(computed / seconds, 1),
            "padding_share": round(1 - real / padded, 4) if padded else 0.0,
            "model_gflops_per_s": round(flops / seconds / 1e9, 1), "_flops": flops, "_seconds": seconds,
            "first_loss": round(losses[0], 4) if losses else None, "steps": int(result.global_step),
            "warmup_s_per_step": [round(x, 2) for x in clock.seconds[:skip]]}


def fixed_batch_losses(model_cfg: Mapping[str, Any], records: list[dict[str, str]], spec: Any,
                       seed: int) -> dict[str, float]:
    """One collated micro-batch of 8 examples of one prefix group: the loss of every way to compute it."""
    from datasets import Dataset

    from voiceplan.llm.models import load_model
    from voiceplan.training.loss import completion_loss, completion_loss_trainer
    from voiceplan.training.sft import lora_config, sft_config

    group = records[0]["group"]
    chosen = [r for r in records if r["group"] == group][:8]
    loaded = load_model(model_cfg, dtype="fp32")
    trainer = completion_loss_trainer()(
        model=loaded.model, processing_class=loaded.tokenizer, peft_config=lora_config(spec),
        args=sft_config(dataclasses.replace(spec, max_steps=1), work_dir=Path("/tmp/vp-bench"),
                        bf16=False, cuda=False, four_bit=False, seed=seed),
        train_dataset=Dataset.from_list([{"prompt": r["prompt"], "completion": r["completion"]} for r in chosen]))
    batch = trainer.data_collator([trainer.train_dataset[i] for i in range(len(chosen))])
    batch = {k: v for k, v in batch.items() if k in ("input_ids", "attention_mask", "labels")}
    model = trainer.model.eval()
    out: dict[str, float] = {}
    with torch.no_grad():
        out["trl_fp32"] = float(model(**batch).loss)
        for dtype, name in ((None, "fp32"), (torch.bfloat16, "bf16")):
            for share, causal in ((False, False), (True, False), (True, True)):
                loss, _, _ = completion_loss(model, batch, autocast_dtype=dtype, share_prefix=share,
                                             causal_prefix=causal)
                suffix = ("_shared_prefix" if share else "") + ("_causal" if causal else "")
                out[f"ours_{name}{suffix}"] = float(loss)
    return {k: round(v, 6) for k, v in out.items()}


def bench_training(cfg: Any = None, n_examples: int = 64, steps: int = 5, warmup: int = 2) -> dict[str, Any]:
    """See the module doc: `steps` optimizer steps of 8 examples per variant, the first `warmup` untimed: a
    run's first two steps took 14.5 s where the steady state was 9.1-10.2 s (first allocations of each
    activation size, oneDNN's kernels for new shapes), and a long run lives in the steady state."""
    from omegaconf import OmegaConf

    from voiceplan.llm.fewshot import fewshot_k
    from voiceplan.llm.models import ModelUnavailable, check_available, pick_dtype
    from voiceplan.llm.numerics import choose_dtype
    from voiceplan.config import pipeline_config
    from voiceplan.training.data import load_training_data, retrieved_shots, to_records
    from voiceplan.training.sft import TrainSpec, drop_long

    cfg = cfg if cfg is not None else pipeline_config()
    model_cfg = OmegaConf.to_container(cfg.model, resolve=True)
    try:
        check_available(model_cfg)
        data = load_training_data(cfg.train.data, dev_per_split=int(cfg.train.dev.per_split),
                                  seed=int(cfg.train.dev.seed))
    except (ModelUnavailable, FileNotFoundError) as exc:
        return {"skipped": str(exc)}
    from transformers import AutoTokenizer

    from voiceplan.llm.models import weights_dir

    tokenizer = AutoTokenizer.from_pretrained(weights_dir(model_cfg))
    spec = TrainSpec.from_cfg(OmegaConf.to_container(cfg.train, resolve=True))
    import random

    pool = random.Random(int(cfg.seed)).sample(data.train, min(len(data.train), 4 * n_examples))
    prompt_cfg = OmegaConf.to_container(cfg.prompt, resolve=True)
    fewshot = OmegaConf.to_container(cfg.train.fewshot, resolve=True) if cfg.train.get("fewshot") else None
    # the recipe's own prompts: with train.fewshot (profile full) each carries the k nearest training plans,
    # retrieved from the whole training split as the train stage does (training.run)
    shots = retrieved_shots(pool, data.train, fewshot, prompt_cfg) if fewshot else None
    records, _ = drop_long(to_records(pool, tokenizer, prompt_cfg, shots=shots), tokenizer, spec.max_length)
    # the examples of the largest prefix group, as a long run's micro-batches are
    groups: dict[str, list[dict[str, str]]] = {}
    for r in records:
        groups.setdefault(r["group"], []).append(r)
    records = max(groups.values(), key=len)[:n_examples]
    threads = torch.get_num_threads()
    result: dict[str, Any] = {"model": model_cfg["name"], "examples": len(records), "steps_per_variant": steps,
                              "retrieved_examples": fewshot_k(fewshot) if fewshot else 0,
                              "prompt_tokens_mean": round(sum(len(tokenizer(r["prompt"])["input_ids"])
                                                              for r in records) / max(1, len(records)), 1),
                              "untimed_warmup_steps": warmup,
                              "dtype_auto": choose_dtype("auto").record(),
                              "auto_compute_dtype": str(pick_dtype("auto")).removeprefix("torch."),
                              "threads_default": threads, "lora_r": spec.lora_r}
    _say("GEMM rate at the model's shape")
    rates = {f"{name}_{t}_threads": round(gemm_gflops(dt, t), 1)
             for name, dt in (("fp32", torch.float32), ("bf16", torch.bfloat16)) for t in sorted({1, threads})}
    result["gemm_gflops_per_s"] = {"shape": list(GEMM_SHAPE), **rates}
    settings: dict[str, Any] = {}
    variants: dict[str, Any] = {}
    for name, change in VARIANTS:
        settings = {**settings, **change}
        _say(f"{name}: {settings}")
        row = _run_variant(settings, model_cfg, records, spec, steps, f"/tmp/vp-train-bench-{name}", int(cfg.seed),
                           warmup)
        rate = rates[f"{settings['dtype']}_{row['threads']}_threads"]
        row["share_of_gemm_rate"] = round(row.pop("_flops") / row.pop("_seconds") / 1e9 / rate, 3)
        variants[name] = row
        torch.set_num_threads(threads)
    result["variants"] = variants
    base = variants["previous_path"]["examples_per_s"]
    result["speedup_vs_previous_path"] = {k: round(v["examples_per_s"] / base, 2) for k, v in variants.items()}
    _say("the loss of one fixed batch, every way")
    result["fixed_batch_loss"] = fixed_batch_losses(model_cfg, records, spec, int(cfg.seed))
    return result
