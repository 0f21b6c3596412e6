"""Fine-tuning the LLM planner: training records and the dev slice (data), LoRA SFT with resume (sft),
early stopping on dev action success (callback), checkpoints kept outside the DVC outputs (checkpoints)."""
