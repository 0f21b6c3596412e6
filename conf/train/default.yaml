# LoRA fine-tuning (the paper: r = alpha = 16, AdamW 8-bit, lr 2e-4, batch 2 x 4 accumulation,
# early stopping on action success rate every 50 steps). Filled by the LLM issue.
lora_r: 16
lora_alpha: 16
learning_rate: 2.0e-4
batch_size: 2
grad_accum: 4
eval_every: 50
