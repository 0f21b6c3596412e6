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

from typing import Any

IGNORE = -100


def completion_loss(model: Any, inputs: dict[str, Any], *, autocast_dtype: Any = None,
                    num_items_in_batch: Any = None) -> tuple[Any, Any, Any]:
    """(loss, number of scored tokens, number predicted right) for a causal LM (peft-wrapped or not).

    `labels` follow transformers' convention: IGNORE (-100) where no loss is taken; position t's hidden state
    predicts label t + 1.
    """
    import torch
    import torch.nn.functional as F

    hf_model = model.get_base_model() if hasattr(model, "get_base_model") else model
    body, head = hf_model.base_model, hf_model.get_output_embeddings()
    labels = inputs["labels"]
    device_type = labels.device.type
    with torch.autocast(device_type=device_type, dtype=autocast_dtype or torch.float32,
                        enabled=autocast_dtype is not None):
        hidden = body(input_ids=inputs["input_ids"], attention_mask=inputs.get("attention_mask"),
                      use_cache=False).last_hidden_state
        targets = labels[:, 1:]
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
        """SFTTrainer whose loss is `completion_loss` (see the module docstring for why and what it gains)."""

        def __init__(self, *args: Any, autocast_dtype: Any = None, **kwargs: Any) -> None:
            super().__init__(*args, **kwargs)
            self.autocast_dtype = autocast_dtype

        def compute_loss(self, model: Any, inputs: dict[str, Any], return_outputs: bool = False,
                         num_items_in_batch: Any = None) -> Any:
            loss, count, correct = completion_loss(model, inputs, autocast_dtype=self.autocast_dtype,
                                                   num_items_in_batch=num_items_in_batch)
            mode = "train" if model.training else "eval"
            if int(count) > 0:      # trl's own metric, so its logs keep the column
                self._metrics[mode]["mean_token_accuracy"].append(float(correct) / float(count))
            if self.args.average_tokens_across_devices and num_items_in_batch is not None:
                loss = loss * self.accelerator.num_processes   # as trl does: DDP averages across ranks
            return (loss, None) if return_outputs else loss

    return CompletionLossTrainer
