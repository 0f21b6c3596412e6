"""The training loss, computed where it counts: the completion (plan) tokens only, in the compute dtype.

trl's SFTTrainer (1.16) already masks the prompt out of the loss, but on this CPU it still (a) runs the model
in fp32 although `bf16=True` (accelerate's autocast is not applied on CPU: `torch.is_autocast_enabled("cpu")`
is false inside `compute_loss`), and (b) computes log-probabilities, entropy and top-1 agreement for every
position of a 700-token sequence when only the ~70 plan tokens are scored. Measured here (SmolLM2-135M, LoRA
r 16 all-linear, batch 2 x 4, ~690 tokens an example, 2 threads): 26.5 s an optimizer step with trl's loss,
12.8 s with this one, the same loss value (1.427 vs 1.426 on the first step).

`CompletionLossTrainer.compute_loss` is the Trainer's documented extension point: it runs the decoder body
under `torch.autocast` when the compute dtype is bf16, projects only the hidden states that predict a label
through the LM head, and returns the same token-mean cross-entropy trl would (sum over the plan tokens of
the accumulated batch divided by their count, `num_items_in_batch`).
"""
from __future__ import annotations

from contextlib import nullcontext
from typing import Any

IGNORE = -100


def shared_prefix_length(input_ids: Any, labels: Any, attention_mask: Any = None) -> int:
    """How many leading tokens every row of the micro-batch shares *before its first scored position*.

    Those tokens (the system text and the arena's map, about 390 of 690 with SmolLM2) are run once at batch 1;
    stopping before the first label keeps every hidden state that predicts a label in the per-row pass.
    """
    rows = input_ids.shape[0]
    if rows < 2:
        return 0
    same = (input_ids == input_ids[:1]).all(dim=0)
    if attention_mask is not None:
        same &= (attention_mask == 1).all(dim=0)
    differs = (~same).nonzero()
    common = int(differs[0]) if len(differs) else int(input_ids.shape[1])
    scored = (labels != IGNORE).any(dim=0).nonzero()
    first_label = int(scored[0]) if len(scored) else int(input_ids.shape[1])
    # hidden state t predicts label t + 1: the prefix ends at the position just before the first label
    return max(0, min(common, first_label - 1))


def _hidden_states(body: Any, inputs: dict[str, Any], prefix: int, causal: bool = True) -> tuple[Any, int]:
    """The decoder's last hidden states from position `prefix` on (all positions when `prefix` is 0).

    With a prefix, it is run once at batch 1 and its KV cache repeated to the batch; the rows' own tokens
    attend to it as they would to their own copy (as plain causal attention: training.prefix_attention). The
    gradient flows back through the repeated cache into the prefix's LoRA activations, so loss and gradients
    equal the whole-example computation (a test checks). `causal=False`: SDPA with transformers' explicit
    mask instead (the path before, kept for the training benchmark's row by row comparison).
    """
    import torch

    ids, mask = inputs["input_ids"], inputs.get("attention_mask")
    if prefix == 0:
        return body(input_ids=ids, attention_mask=mask, use_cache=False).last_hidden_state, 0
    from transformers import DynamicCache

    from voiceplan.training.prefix_attention import prefix_causal_attention

    rows, width = ids.shape
    cache = DynamicCache(config=body.config)
    body(input_ids=ids[:1, :prefix], cache=cache, use_cache=True)
    cache.batch_repeat_interleave(rows)
    positions = torch.arange(prefix, width, device=ids.device).expand(rows, -1)
    if mask is None:
        mask = torch.ones_like(ids)
    plain = prefix_causal_attention(body, mask) if causal else nullcontext()
    with plain:   # right-padded rows after the prefix: plain causal attention
        hidden = body(input_ids=ids[:, prefix:], attention_mask=mask, position_ids=positions, cache=cache,
                      use_cache=True).last_hidden_state
    return hidden, prefix


def completion_loss(model: Any, inputs: dict[str, Any], *, autocast_dtype: Any = None,
                    num_items_in_batch: Any = None, share_prefix: bool = False,
                    min_prefix: int = 16, causal_prefix: bool = True) -> tuple[Any, Any, Any]:
    """(loss, number of scored tokens, number predicted right) for a causal LM (peft-wrapped or not).

    `labels` follow transformers' convention: IGNORE (-100) where no loss is taken; position t's hidden state
    predicts label t + 1. `share_prefix`: the tokens every row shares before its plan are computed once
    (shared_prefix_length; shorter than `min_prefix` tokens: not worth it); `causal_prefix`: the rows' pass
    after it as plain causal attention (training.prefix_attention), else with the explicit mask.
    """
    import torch
    import torch.nn.functional as F

    from voiceplan.llm.numerics import autocast

    hf_model = model.get_base_model() if hasattr(model, "get_base_model") else model
    body, head = hf_model.base_model, hf_model.get_output_embeddings()
    labels = inputs["labels"]
    device_type = labels.device.type
    prefix = shared_prefix_length(inputs["input_ids"], labels, inputs.get("attention_mask")) if share_prefix else 0
    if prefix < min_prefix:
        prefix = 0
    with autocast(autocast_dtype, device_type):
        hidden, start = _hidden_states(body, inputs, prefix, causal=causal_prefix)
        targets = labels[:, start + 1:]
        scored = targets != IGNORE
        logits = head(hidden[:, :-1][scored])
    logits = logits.float()
    wanted = targets[scored]
    count = scored.sum()
    denominator = num_items_in_batch if num_items_in_batch is not None else count
    loss = F.cross_entropy(logits, wanted, reduction="sum") / torch.as_tensor(denominator).clamp(min=1)
    with torch.no_grad():
        correct = (logits.argmax(dim=-1) == wanted).sum()
    return loss, count, correct


def completion_loss_trainer() -> type:
    """The SFTTrainer subclass (built lazily: importing trl costs seconds, and only training needs it)."""
    from trl import SFTTrainer

    class CompletionLossTrainer(SFTTrainer):
        """SFTTrainer whose loss is `completion_loss` (see the module docstring for why and what it gains).

        With `prefix_groups` (one key per training record, equal keys: an equal prompt start), each micro-batch
        is drawn from one group (voiceplan.training.batching) and its shared prefix is computed once.
        """

        def __init__(self, *args: Any, autocast_dtype: Any = None, prefix_groups: Any = None,
                     batch_seed: int = 0, causal_prefix: bool = True, **kwargs: Any) -> None:
            super().__init__(*args, **kwargs)
            self.autocast_dtype = autocast_dtype
            self.prefix_groups = list(prefix_groups) if prefix_groups is not None else None
            self.batch_seed = int(batch_seed)
            self.causal_prefix = bool(causal_prefix)
            self.batch_sampler: Any = None

        def get_train_dataloader(self) -> Any:
            if self.prefix_groups is None:
                return super().get_train_dataloader()
            from torch.utils.data import DataLoader

            from voiceplan.training.batching import PrefixBatchSampler

            dataset = self._remove_unused_columns(self.train_dataset, description="Training")
            lengths = [len(ids) for ids in dataset["input_ids"]]
            self.batch_sampler = PrefixBatchSampler(self.prefix_groups, lengths, self._train_batch_size,
                                                    seed=self.batch_seed)
            loader = DataLoader(dataset, batch_sampler=self.batch_sampler, collate_fn=self.data_collator,
                                num_workers=0)
            return self.accelerator.prepare(loader)

        def _load_optimizer_and_scheduler(self, checkpoint: str | None) -> None:
            """transformers' loading, and for a checkpoint without AdamW moments (a resume pack) the schedule
            restored too, which transformers would restart (voiceplan.training.resume_pack.restore_schedule)."""
            super()._load_optimizer_and_scheduler(checkpoint)
            from pathlib import Path

            from voiceplan.training.resume_pack import restore_schedule

            if checkpoint is not None and not any(Path(checkpoint).glob("optimizer*")):
                restore_schedule(self.lr_scheduler, checkpoint,
                                 self.args.get_warmup_steps(self.state.max_steps))

        def compute_loss(self, model: Any, inputs: dict[str, Any], return_outputs: bool = False,
                         num_items_in_batch: Any = None) -> Any:
            loss, count, correct = completion_loss(model, inputs, autocast_dtype=self.autocast_dtype,
                                                   num_items_in_batch=num_items_in_batch,
                                                   share_prefix=self.prefix_groups is not None,
                                                   causal_prefix=self.causal_prefix)
            mode = "train" if model.training else "eval"
            if int(count) > 0:      # trl's own metric, so its logs keep the column
                self._metrics[mode]["mean_token_accuracy"].append(float(correct) / float(count))
            if self.args.average_tokens_across_devices and num_items_in_batch is not None:
                loss = loss * self.accelerator.num_processes   # as trl does: DDP averages across ranks
            return (loss, None) if return_outputs else loss

    return CompletionLossTrainer
