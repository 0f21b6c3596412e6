"""LoRA supervised fine-tuning with trl's SFTTrainer, resumable from the last checkpoint.

The recipe is `conf/train` (the paper's: r = alpha = 16 on all linear projections, lr 2e-4, batch 2 x 4
accumulation); the loss is on the completion (the plan) only; bf16 autocast where
`voiceplan.llm.numerics` finds bf16 units; 8-bit AdamW for a 4-bit model on CUDA as in the paper. The
adapter is trained the same way for `lora` and `lora_gcd` (GCD is inference-only), but the dev evaluation
that picks the kept checkpoint and stops the run decodes with the adaptation's GCD setting, so `gcd` is in the
checkpoint fingerprint and the two may keep different checkpoints. The loss itself is
voiceplan.training.loss (plan tokens only, under autocast: twice as fast a step on CPU as trl's own).
"""
from __future__ import annotations

import logging
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from voiceplan.training.callback import STATE_FILE, ActionSuccessCallback, EarlyStoppingState
from voiceplan.training.checkpoints import last_checkpoint
from voiceplan.training.memory import ReleaseMemoryCallback

log = logging.getLogger("voiceplan.training")


@dataclass
class TrainSpec:
    """The knobs of `conf/train` that shape the optimisation (see conf/train/default.yaml for each one)."""

    lora_r: int = 16
    lora_alpha: int = 16
    lora_dropout: float = 0.0
    target_modules: str | list[str] = "all-linear"
    learning_rate: float = 2e-4
    lr_scheduler: str = "linear"
    warmup_steps: int = 0
    weight_decay: float = 0.0
    batch_size: int = 2
    grad_accum: int = 4
    optim: str = "auto"
    max_length: int = 1536
    gradient_checkpointing: str | bool = "auto"
    dtype: str = "auto"
    threads: int | None = None
    eval_every: int = 50
    save_every: int | None = None  # checkpoints between evaluations too (a session can stop with less lost)
    patience: int = 5
    min_delta: float = 0.0
    max_epochs: float = 50.0
    max_steps: int | None = None
    budget_minutes: float | None = None
    save_total_limit: int = 2
    share_prefix: bool = True      # micro-batches from one prompt-prefix group, the prefix run once (batching.py)
    init_adapter: str | None = None  # warm start: train on from this adapter's weights (its r, alpha, modules)
    lora_layers: int | None = None   # LoRA on the top N decoder layers only (null: all); backward stops below them
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_cfg(cls, cfg: Mapping[str, Any]) -> "TrainSpec":
        known = set(cls.__dataclass_fields__) - {"extra"}
        values = {k: v for k, v in cfg.items() if k in known}
        if isinstance(values.get("target_modules"), Sequence) and not isinstance(values["target_modules"], str):
            values["target_modules"] = list(values["target_modules"])
        return cls(**values, extra={k: v for k, v in cfg.items() if k not in known})


@dataclass
class TrainOutcome:
    steps: int
    seconds: float
    best_step: int
    best_action_success: float
    stopped: str | None
    resumed_from: int | None
    curve: list[dict[str, Any]]
    losses: list[dict[str, Any]]
    best_adapter: Path
    n_train: int
    trainable_params: int


def top_layers(n_layers: int, lora_layers: int | None) -> list[int] | None:
    """The decoder layers LoRA trains: the top `lora_layers` of `n_layers` (None: every layer).

    Why the top: the base model is frozen, so with no adapter below layer k autograd has nothing to send a
    gradient to there, and the backward pass stops at layer k by itself (no input gradients are asked for on
    CPU: activation checkpointing is off there, `use_gradient_checkpointing`)."""
    if lora_layers is None:
        return None
    if not 1 <= int(lora_layers) <= n_layers:
        raise ValueError(f"train.lora_layers must be between 1 and the model's {n_layers} layers, got {lora_layers}")
    return list(range(n_layers - int(lora_layers), n_layers))


def linear_module_names(model: Any) -> list[str]:
    """The names of `model`'s linear projections below the LM head (what peft's `all-linear` means), spelled
    out: peft takes `layers_to_transform` only with a list of module names."""
    import torch

    return sorted({name.rsplit(".", 1)[-1] for name, module in model.named_modules()
                   if isinstance(module, torch.nn.Linear) and ".layers." in name})


def lora_config(spec: TrainSpec, model: Any = None) -> "LoraConfig":
    from peft import LoraConfig

    if spec.lora_layers is None or model is None:
        return LoraConfig(r=spec.lora_r, lora_alpha=spec.lora_alpha, lora_dropout=spec.lora_dropout,
                          target_modules=spec.target_modules, bias="none", task_type="CAUSAL_LM")
    modules = linear_module_names(model) if spec.target_modules == "all-linear" else spec.target_modules
    return LoraConfig(r=spec.lora_r, lora_alpha=spec.lora_alpha, lora_dropout=spec.lora_dropout,
                      target_modules=modules, bias="none", task_type="CAUSAL_LM",
                      layers_to_transform=top_layers(int(model.config.num_hidden_layers), spec.lora_layers))


def warm_start(model: Any, adapter: str | Path, spec: TrainSpec) -> Any:
    """`model` with the LoRA adapter at `adapter` loaded trainable: a retrain that starts from a trained
    planner instead of from zero (docs/training.md, the warm-start probe). The adapter's own r, alpha and
    modules apply; `lora_layers` cannot narrow an adapter that has every layer. Errors name the adapter."""
    import torch
    from peft import PeftModel

    path = Path(adapter)
    if not (path / "adapter_config.json").is_file():
        raise FileNotFoundError(f"train.init_adapter: no adapter at {path} (adapter_config.json missing)")
    if spec.lora_layers is not None:
        raise ValueError("train.init_adapter and train.lora_layers: a warm start keeps the adapter's layers; set one")
    peft_model = PeftModel.from_pretrained(model, str(path), is_trainable=True)
    for param in peft_model.parameters():   # the shipped adapter is bf16; its weights train in fp32
        if param.requires_grad and param.dtype != torch.float32:
            param.data = param.data.float()
    return peft_model


def use_gradient_checkpointing(spec: TrainSpec, cuda: bool) -> bool:
    """`auto`: on with CUDA (memory is the limit there), off on CPU (a probe: ≈ 40 % slower, no gain)."""
    if spec.gradient_checkpointing == "auto":
        return cuda
    return bool(spec.gradient_checkpointing)


def pick_optim(spec: TrainSpec, cuda: bool, four_bit: bool) -> str:
    if spec.optim != "auto":
        return spec.optim
    return "adamw_8bit" if cuda and four_bit else "adamw_torch"


def sft_config(spec: TrainSpec, *, work_dir: Path, bf16: bool, cuda: bool, four_bit: bool, seed: int) -> "SFTConfig":
    from trl import SFTConfig

    return SFTConfig(
        output_dir=str(work_dir),
        per_device_train_batch_size=spec.batch_size,
        gradient_accumulation_steps=spec.grad_accum,
        learning_rate=spec.learning_rate,
        lr_scheduler_type=spec.lr_scheduler,
        warmup_steps=spec.warmup_steps,
        weight_decay=spec.weight_decay,
        num_train_epochs=spec.max_epochs,
        max_steps=spec.max_steps if spec.max_steps else -1,
        optim=pick_optim(spec, cuda, four_bit),
        bf16=bf16,
        use_cpu=not cuda,
        activation_checkpointing=use_gradient_checkpointing(spec, cuda),
        completion_only_loss=True,
        max_length=None,               # over-long records are dropped before, never truncated (the plan is at the end)
        logging_steps=1,
        save_strategy="steps",
        save_steps=spec.save_every or spec.eval_every,
        save_total_limit=spec.save_total_limit,
        eval_strategy="no",            # the callback evaluates: planning + simulation, not a loss
        report_to="none",              # MLflow logging is ours (nested under the stage's run)
        restore_callback_states_from_checkpoint=False,   # our callback restores its own state
        seed=seed,
        data_seed=seed,
        dataloader_num_workers=0,
        disable_tqdm=True,
    )


def drop_long(records: Sequence[Mapping[str, str]], tokenizer: Any, max_length: int) -> tuple[list[dict[str, str]], int]:
    """Records whose prompt + completion fit `max_length` tokens, and how many did not (truncation would cut
    the plan off, which is worse than leaving the example out)."""
    texts = [r["prompt"] + r["completion"] for r in records]
    lengths = [len(ids) for start in range(0, len(texts), 1024)     # one batched call a chunk: the fast
               for ids in tokenizer(texts[start:start + 1024], add_special_tokens=False)["input_ids"]]  # tokenizer's own threads
    kept = [dict(r) for r, n in zip(records, lengths) if n <= max_length]
    return kept, len(records) - len(kept)


def resume_state(work_dir: Path, best_dir: Path) -> tuple[Path | None, EarlyStoppingState | None]:
    """The checkpoint to resume from and its early-stopping state (None, None: start afresh).

    A kill between keeping a new best adapter and the next checkpoint leaves the best adapter newer than the
    checkpoint's state; its own record (`best.json`) then wins, since that adapter and its score are real.
    """
    import json

    checkpoint = last_checkpoint(work_dir, STATE_FILE)
    if checkpoint is None:
        return None, None
    state = EarlyStoppingState.load(checkpoint)
    record = best_dir.parent / f"{best_dir.name}.json"
    if record.exists() and best_dir.exists():
        kept = json.loads(record.read_text(encoding="utf-8"))
        if int(kept["step"]) > state.best_step:
            state.best, state.best_step = float(kept["action_success"]), int(kept["step"])
    return checkpoint, state


def train_adapter(loaded: Any, records: Sequence[Mapping[str, str]], spec: TrainSpec, *, work_dir: str | Path,
                  evaluate: Any, seed: int, compute_dtype: Any = None, log_metrics: Any = None) -> TrainOutcome:
    """Fine-tune a LoRA adapter on `loaded.model`; resumes from the newest complete checkpoint in `work_dir`.

    `evaluate(model) -> {"action_success", ...}` scores the dev slice (callback.DevEvaluator);
    `compute_dtype`: torch.bfloat16 for a bf16 autocast, None for fp32 (chosen by training.run, once).
    """
    import torch
    from datasets import Dataset

    from voiceplan.training.loss import completion_loss_trainer

    work_dir = Path(work_dir)
    best_dir = work_dir / "best"
    cuda = torch.cuda.is_available()
    bf16 = compute_dtype == torch.bfloat16
    four_bit = bool(getattr(loaded.model, "is_loaded_in_4bit", False))
    checkpoint, state = resume_state(work_dir, best_dir)
    budget_s = spec.budget_minutes * 60 if spec.budget_minutes else None
    if state is not None and state.stopped == "budget" and (budget_s is None or state.elapsed_s < budget_s):
        state.stopped = None            # a larger budget than the one that stopped it: train on
    if state is not None and state.stopped:
        # training already ended (only the stage's outputs were lost): nothing left to train
        log.info("training in %s already stopped (%s) at step %d", work_dir, state.stopped,
                 state.curve[-1]["step"] if state.curve else 0)
        return _outcome(state, steps=state.curve[-1]["step"] if state.curve else 0, resumed=_step_of(checkpoint),
                        best_dir=best_dir, n_train=len(records), trainable=0)
    callback = ActionSuccessCallback(
        evaluate, eval_every=spec.eval_every, patience=spec.patience, best_dir=best_dir, min_delta=spec.min_delta,
        budget_s=budget_s, state=state, log_metrics=log_metrics)
    if log_metrics and state is not None:      # the new MLflow run shows the whole curve, not only its part
        for entry in state.losses:
            log_metrics({"loss": entry["loss"], "learning_rate": entry["learning_rate"]}, entry["step"])
        for entry in state.curve:
            log_metrics({k: float(v) for k, v in entry.items() if k.startswith("dev_")}, entry["step"])
    groups = [r.get("group", "") for r in records] if spec.share_prefix else None
    if spec.init_adapter:   # warm start (on a resume the checkpoint's weights then replace the loaded ones)
        model, peft_config = warm_start(loaded.model, spec.init_adapter, spec), None
    else:
        model, peft_config = loaded.model, lora_config(spec, loaded.model)
    trainer = completion_loss_trainer()(
        model=model,
        autocast_dtype=compute_dtype if bf16 else None,
        prefix_groups=groups,
        batch_seed=seed,
        args=sft_config(spec, work_dir=work_dir, bf16=bf16, cuda=cuda, four_bit=four_bit, seed=seed),
        train_dataset=Dataset.from_list([{"prompt": r["prompt"], "completion": r["completion"]} for r in records]),
        processing_class=loaded.tokenizer,
        peft_config=peft_config,
        callbacks=[callback, ReleaseMemoryCallback()],
    )
    trainable = sum(p.numel() for p in trainer.model.parameters() if p.requires_grad)
    started = time.monotonic()
    result = trainer.train(resume_from_checkpoint=str(checkpoint) if checkpoint else None)
    log.info("trained %d steps in %.0f s (this run)", result.global_step, time.monotonic() - started)
    if callback.state.stopped is None:
        callback.state.stopped = "max_steps"
    return _outcome(callback.state, steps=result.global_step, resumed=_step_of(checkpoint), best_dir=best_dir,
                    n_train=len(records), trainable=trainable)


def _step_of(checkpoint: Path | None) -> int | None:
    return int(checkpoint.name.split("-")[-1]) if checkpoint else None


def _outcome(state: EarlyStoppingState, *, steps: int, resumed: int | None, best_dir: Path, n_train: int,
             trainable: int) -> TrainOutcome:
    return TrainOutcome(steps=steps, seconds=round(state.elapsed_s, 2), best_step=state.best_step,
                        best_action_success=state.best, stopped=state.stopped, resumed_from=resumed,
                        curve=list(state.curve), losses=list(state.losses), best_adapter=best_dir,
                        n_train=n_train, trainable_params=trainable)
